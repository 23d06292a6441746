# trackaudit - build, test and benchmark.
#
#   make audit      build, then audit every track in tracks/ into reports/ (the main job)
#   make check      build and run every test
#   make sanitize   build and run the tests under ASan + UBSan
#   make tsan       the threaded audit under ThreadSanitizer (--jobs 1 and 4 byte-identical)
#   make bench      benchmarks (simulation cost, sweep, full audit)
#   make deps       install the Debian packages the project needs (as root)
#   make fuzz       libFuzzer harnesses (tests/fuzz/) under ASan + UBSan, FUZZ_SECONDS each
#   make valgrind   the tests and the command line under valgrind's leak checker
#
# Every build target depends on `deps`, so a fresh Debian 12 machine needs
# nothing by hand.

CC       ?= gcc
BUILD    ?= build
OPT      ?= -O2
CPPFLAGS += -Iinclude -D_DEFAULT_SOURCE
WARN     := -std=c11 -Wall -Wextra -Wpedantic -Werror
CFLAGS   += $(WARN) $(OPT) -g -pthread
# each object and program also writes the headers it read (TARGET.d, included
# below); a target whose .d is missing (never built, or built before it had one)
# is rebuilt, so a changed header can never leave a stale object behind
DEPFLAGS  = -MMD -MP -MF $@.d -MT $@
.SECONDEXPANSION:
# SUNDIALS 6.4 (libsundials-dev) ships no pkg-config file.
LDLIBS   += -lsundials_cvode -lsundials_nvecserial -lnlopt -lfyaml -lm
TEST_LDLIBS = -lcmocka

DEB_PACKAGES = libsundials-dev libnlopt-dev libfyaml-dev libcmocka-dev

LIB_SRC  := $(sort $(wildcard src/*/*.c))
LIB_SRC  := $(filter-out src/cli/%,$(LIB_SRC))
CLI_SRC  := $(sort $(wildcard src/cli/*.c))
TEST_SRC := $(sort $(wildcard tests/test_*.c))
BENCH_SRC:= $(sort $(wildcard tests/bench/*.c))

LIB_OBJ  := $(patsubst %.c,$(BUILD)/%.o,$(LIB_SRC))
CLI_OBJ  := $(patsubst %.c,$(BUILD)/%.o,$(CLI_SRC))
TESTS    := $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRC))
BENCHES  := $(patsubst tests/bench/%.c,$(BUILD)/bench/%,$(BENCH_SRC))
LIB      := $(BUILD)/libtrackaudit.a
BIN      := $(BUILD)/trackaudit
DEPS_OK  := $(BUILD)/.deps-ok


.PHONY: tsan
.PHONY: all deps audit check sanitize bench clean fuzz fuzz-build fuzz-deps valgrind valgrind-deps
all: $(BIN) $(LIB)

# --- dependencies -----------------------------------------------------------
deps: $(DEPS_OK)
$(DEPS_OK):
	@missing=""; for p in $(DEB_PACKAGES); do \
	  dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null || exit 1; \
	  else \
	    echo "missing Debian packages; run as root:"; \
	    echo "  apt-get update && apt-get install -y$$missing"; exit 1; \
	  fi; \
	fi
	@mkdir -p $(BUILD) && touch $@

# --- library, program, tests --------------------------------------------------
$(BUILD)/%.o: %.c $$@.d | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(DEPFLAGS) -c $< -o $@

$(LIB): $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BIN): $(CLI_OBJ) $(LIB)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJ) $(LIB) $(LDLIBS)

$(BUILD)/tests/%: tests/%.c $$@.d $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(CFLAGS) $(DEPFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS) $(TEST_LDLIBS)

# The regression test also replays command-line parser inputs: it links options.o.
OPTIONS_OBJ := $(BUILD)/src/cli/options.o $(BUILD)/src/cli/cli_error.o
$(BUILD)/tests/test_regress: tests/test_regress.c $$@.d $(OPTIONS_OBJ) $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests -Itests/fuzz -Isrc/cli $(CFLAGS) $(DEPFLAGS) $(LDFLAGS) -o $@ $< $(OPTIONS_OBJ) \
	  $(LIB) $(LDLIBS) $(TEST_LDLIBS)

# The white-box test of the SVG helpers reads their internal header.
$(BUILD)/tests/test_svg_plot: tests/test_svg_plot.c $$@.d $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests -Isrc/report $(CFLAGS) $(DEPFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS) $(TEST_LDLIBS)

$(BUILD)/bench/%: tests/bench/%.c $$@.d $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(DEPFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS)

# --- the main job -------------------------------------------------------------
# trackaudit exits 1 when a section FAILS: that is a verdict, not a build
# failure, so only 2 (bad input) and 3 (numerical failure) fail this target.
audit: $(BIN)
	@$(REPORTS_DATE) ./$(BIN) audit; rc=$$?; \
	if [ $$rc -eq 1 ]; then echo "(trackaudit exit status 1: at least one section FAILS)"; fi; \
	[ $$rc -le 1 ]

# --- committed reports ----------------------------------------------------------
# The reports' date is SOURCE_DATE_EPOCH when set, else tools/reports_epoch.sh's:
# in a git checkout with unchanged inputs, the time of the inputs' last commit, so
# that `make audit` on a fresh clone rewrites reports/ byte for byte; else now.
# `make reports` rebuilds reports/ from scratch (no report of a removed track
# stays); commit the result.  tests/cli_reports.sh fails when reports/ is out of
# date.  After committing a change to tracks/ or rules/, run it again: the date
# is the new commit's.
REPORTS_DATE = SOURCE_DATE_EPOCH=$${SOURCE_DATE_EPOCH:-$$(sh tools/reports_epoch.sh)}
.PHONY: reports
reports: $(BIN)
	rm -rf reports && mkdir reports
	$(REPORTS_DATE) ./$(BIN) audit --quiet >/dev/null; test $$? -le 1

# --- tests --------------------------------------------------------------------
# Each tests/test_*.c is a cmocka program; tests/*.sh drive the command line.
check: $(TESTS) $(BIN)
	@BIN=$(BIN) BUILD=$(BUILD) sh tests/run_all.sh $(TESTS)

# ThreadSanitizer on the threaded audit: the threads test and the command line
# with --jobs 1 and --jobs 4, whose reports must be byte-identical.
TSAN_BUILD := build/tsan
tsan:
	$(MAKE) BUILD=$(TSAN_BUILD) OPT="-O1 -fsanitize=thread -fno-omit-frame-pointer" LDFLAGS="-fsanitize=thread" \
	  $(TSAN_BUILD)/tests/test_worst_case $(TSAN_BUILD)/trackaudit
	TSAN_OPTIONS="halt_on_error=1 exitcode=66" ./$(TSAN_BUILD)/tests/test_worst_case >/dev/null
	@set -e; for j in 1 4; do rc=0; TSAN_OPTIONS="halt_on_error=1 exitcode=66" SOURCE_DATE_EPOCH=1704067200 \
	  ./$(TSAN_BUILD)/trackaudit audit tracks/*.yaml --jobs $$j --format json -o $(TSAN_BUILD)/jobs$$j.json || rc=$$?; \
	  [ $$rc -le 1 ] || { echo "tsan: trackaudit --jobs $$j exited $$rc"; exit 1; }; done; \
	cmp $(TSAN_BUILD)/jobs1.json $(TSAN_BUILD)/jobs4.json && echo "tsan: no data races; --jobs 1 and 4 give the same report"

sanitize:
	$(MAKE) BUILD=build/sanitize OPT="-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all" \
	  LDFLAGS="-fsanitize=address,undefined" check

# BENCH_BASE=COMMIT (default: the last commit before ensembles) also builds that
# commit's library from git into build/bench-base and runs the same benchmark
# sources against it first (on that commit's tracks and rules, which the current
# audit then runs too), so old and new figures come from one run.
# BENCH_BASE= (empty) runs the current code only.
BENCH_BASE ?= 47c0bd9
BASE_DIR := build/bench-base
bench: $(BENCHES) $(BIN)
	@if [ -n "$(BENCH_BASE)" ] && git cat-file -e "$(BENCH_BASE)^{commit}" 2>/dev/null; then \
	  rm -rf $(BASE_DIR)/src && mkdir -p $(BASE_DIR)/src && \
	  git archive "$(BENCH_BASE)" include src Makefile tracks rules | tar -x -C $(BASE_DIR)/src && \
	  $(MAKE) -s -C $(BASE_DIR)/src BUILD=build build/libtrackaudit.a >/dev/null && \
	  echo "== before: $(BENCH_BASE) ($$(git log -1 --format=%s $(BENCH_BASE)))"; \
	  for b in $(BENCH_SRC); do n=$$(basename $$b .c); rm -f $(BASE_DIR)/$$n; \
	    if $(CC) -I$(BASE_DIR)/src/include -D_DEFAULT_SOURCE $(CFLAGS) -o $(BASE_DIR)/$$n $$b \
	         $(BASE_DIR)/src/build/libtrackaudit.a $(LDLIBS) 2>/dev/null; then \
	      (cd $(BASE_DIR)/src && ../$$n) || exit 1; \
	    else echo "($$n: not available in $(BENCH_BASE))"; fi; done; \
	  echo "== now, on $(BENCH_BASE)'s tracks and rules (the same work as above)"; \
	  (cd $(BASE_DIR)/src && $(CURDIR)/$(BUILD)/bench/bench_audit) || exit 1; \
	  echo "== now: $$(git describe --always --dirty), this checkout's tracks and rules"; fi
	@for b in $(BENCHES); do ./$$b || exit 1; done

# --- fuzzing -------------------------------------------------------------------
# Each tests/fuzz/fuzz_NAME.c is a libFuzzer harness, built with clang, ASan and
# UBSan into build/fuzz/ and run for FUZZ_SECONDS on a corpus in
# build/fuzz/corpus/NAME seeded from tracks/, rules/, tests/data/ and
# tests/fuzz/seeds/ (the corpus is generated, never committed).  A crash, hang
# or sanitizer report stops the run and leaves the input in build/fuzz/artifacts/;
# it then belongs in tests/data/regress/ with a fix.  `make -j2 fuzz` runs two at once.
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 60
FUZZ_BUILD   := build/fuzz
FUZZ_SAN     := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_CFLAGS  := $(WARN) -O1 -g $(FUZZ_SAN) -fsanitize=fuzzer-no-link
FUZZ_NAMES   := track rules options profile_csv
FUZZ_BINS    := $(patsubst %,$(FUZZ_BUILD)/fuzz_%,$(FUZZ_NAMES))
FUZZ_LIB_OBJ := $(patsubst %.c,$(FUZZ_BUILD)/obj/%.o,$(LIB_SRC))
FUZZ_OPTS    := -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -print_final_stats=1

fuzz-deps: $(DEPS_OK)
	@if ! command -v $(FUZZ_CC) >/dev/null 2>&1 || ! dpkg -s libclang-rt-14-dev >/dev/null 2>&1; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing: clang-14 libclang-rt-14-dev"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang-14 libclang-rt-14-dev >/dev/null || exit 1; \
	    command -v clang >/dev/null 2>&1 || ln -s /usr/bin/clang-14 /usr/local/bin/clang; \
	  else \
	    echo "clang with libFuzzer is missing; run as root:"; \
	    echo "  apt-get update && apt-get install -y clang-14 libclang-rt-14-dev"; exit 1; \
	  fi; \
	fi

$(FUZZ_BUILD)/obj/%.o: %.c $$@.d | fuzz-deps
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(CPPFLAGS) -Isrc/cli -Itests/fuzz $(FUZZ_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(FUZZ_BUILD)/fuzz_options: $(FUZZ_BUILD)/obj/tests/fuzz/fuzz_options.o $(FUZZ_BUILD)/obj/src/cli/options.o \
                             $(FUZZ_BUILD)/obj/src/cli/cli_error.o $(FUZZ_LIB_OBJ)
	$(FUZZ_CC) $(FUZZ_SAN) -fsanitize=fuzzer -o $@ $^ $(LDLIBS)

$(FUZZ_BUILD)/fuzz_%: $(FUZZ_BUILD)/obj/tests/fuzz/fuzz_%.o $(FUZZ_LIB_OBJ)
	$(FUZZ_CC) $(FUZZ_SAN) -fsanitize=fuzzer -o $@ $^ $(LDLIBS)

.PRECIOUS: $(FUZZ_BUILD)/obj/%.o
fuzz-build: $(FUZZ_BINS)

fuzz-run-%: $(FUZZ_BUILD)/fuzz_%
	@mkdir -p $(FUZZ_BUILD)/corpus/$* $(FUZZ_BUILD)/artifacts
	@case $* in \
	  track) cp tracks/*.yaml tests/data/bad/track-*.yaml $(FUZZ_BUILD)/corpus/$*/ ;; \
	  rules) cp rules/*.yaml tests/data/bad/rules-*.yaml $(FUZZ_BUILD)/corpus/$*/ ;; \
	  profile_csv) cp tracks/profiles/*.csv tests/data/profiles/*.csv $(FUZZ_BUILD)/corpus/$*/ ;; \
	esac; \
	if [ -d tests/data/regress ]; then cp tests/data/regress/$*-* $(FUZZ_BUILD)/corpus/$*/ 2>/dev/null; fi; \
	if [ -d tests/fuzz/seeds/$* ]; then cp tests/fuzz/seeds/$*/* $(FUZZ_BUILD)/corpus/$*/; fi; \
	case $* in options) extra="-dict=tests/fuzz/options.dict -close_fd_mask=2" ;; \
	  profile_csv) extra= ;; \
	  *) extra=-dict=tests/fuzz/yaml.dict ;; esac; \
	echo "fuzz_$*: $(FUZZ_SECONDS) s"; \
	./$< $(FUZZ_OPTS) $$extra -artifact_prefix=$(FUZZ_BUILD)/artifacts/$*- \
	  $(FUZZ_BUILD)/corpus/$* 2>$(FUZZ_BUILD)/fuzz_$*.log; rc=$$?; \
	grep -E '^stat::number_of_executed_units|^#[0-9]+ *DONE' $(FUZZ_BUILD)/fuzz_$*.log | sed 's/^/fuzz_$*: /'; \
	if [ $$rc -ne 0 ]; then tail -40 $(FUZZ_BUILD)/fuzz_$*.log; echo "fuzz_$*: FAILED (see $(FUZZ_BUILD)/fuzz_$*.log)"; exit 1; fi

fuzz: $(patsubst %,fuzz-run-%,$(FUZZ_NAMES))

# --- valgrind -------------------------------------------------------------------
# The cmocka programs and the command line on a few inputs under memcheck: any
# error or definitely lost byte fails.
VALGRIND := valgrind -q --leak-check=full --errors-for-leak-kinds=definite --error-exitcode=1

valgrind-deps:
	@command -v valgrind >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing: valgrind"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind >/dev/null || exit 1; \
	  else echo "valgrind is missing; run as root: apt-get update && apt-get install -y valgrind"; exit 1; fi; }

# Exit codes are checked exactly: memcheck's own failure is exit 1.
VG_CLI = rc=0; $(VALGRIND) ./$(BIN)

valgrind: valgrind-deps $(TESTS) $(BIN)
	@set -e; for t in $(TESTS); do echo "valgrind: $$t"; $(VALGRIND) ./$$t >/dev/null; done
	@set -e; echo "valgrind: trackaudit on a few inputs"; \
	$(VG_CLI) audit --format json -o $(BUILD)/valgrind-audit.json tracks/whistler-2010-after.yaml || rc=$$?; [ $$rc -eq 0 ]; \
	$(VG_CLI) audit --format text tracks/example-design.yaml >/dev/null || rc=$$?; [ $$rc -eq 1 ]; \
	$(VG_CLI) simulate --turn-radius 38 --fillet-radius 0.125 --speed 40 --angle 8 --format csv >/dev/null || rc=$$?; [ $$rc -eq 0 ]; \
	$(VG_CLI) sweep --turn-radius 38 --fillet-radius 0.125 --speed 40 --format json >/dev/null || rc=$$?; [ $$rc -eq 0 ]; \
	$(VG_CLI) critical --turn-radius 38 --fillet-radius 0.125 --speed 40 --wall-height 1 >/dev/null || rc=$$?; [ $$rc -eq 0 ]; \
	$(VG_CLI) simulate --turn-radius 500 --fillet-radius 0.3 --speed 1 --friction 0.2 --angle 45 2>/dev/null || rc=$$?; [ $$rc -eq 3 ]; \
	$(VG_CLI) validate tracks/*.yaml rules/*.yaml >/dev/null || rc=$$?; [ $$rc -eq 0 ]; \
	$(VG_CLI) validate tests/data/bad/track-many-errors.yaml tests/data/regress/track-nul-in-complex-key.yaml \
	  2>/dev/null || rc=$$?; [ $$rc -eq 2 ]; \
	$(VG_CLI) sweep --turn-radius 38 --speed 40 2>/dev/null || rc=$$?; [ $$rc -eq 2 ]; \
	$(VG_CLI) speed tracks/example-design.yaml --format json >/dev/null || rc=$$?; [ $$rc -eq 0 ]; \
	$(VG_CLI) calibrate tracks/example-design.yaml --format json >/dev/null || rc=$$?; [ $$rc -eq 0 ]; \
	$(VG_CLI) calibrate tests/data/speed/too-fast-splits.yaml 2>/dev/null || rc=$$?; [ $$rc -eq 3 ]; \
	$(VG_CLI) audit --rules rules/homologation.yaml --format md -o $(BUILD)/valgrind-h.md tracks/example-design.yaml \
	  >/dev/null || rc=$$?; [ $$rc -eq 1 ]; \
	echo "valgrind: 0 errors, 0 bytes definitely lost"

clean:
	rm -rf $(BUILD)

# the headers each object and program read, as its compiler wrote them (DEPFLAGS);
# named here (not only by a pattern) so that a missing one counts as changed
DEP_FILES := $(addsuffix .d,$(LIB_OBJ) $(CLI_OBJ) $(TESTS) $(BENCHES) $(FUZZ_LIB_OBJ) \
               $(patsubst %,$(FUZZ_BUILD)/obj/tests/fuzz/fuzz_%.o,$(FUZZ_NAMES)) $(FUZZ_BUILD)/obj/src/cli/options.o \
               $(FUZZ_BUILD)/obj/src/cli/cli_error.o)
$(DEP_FILES): ;
-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
