# trackaudit - build, test, benchmark, install.
#
#   make            build the program and the library (any system with the libraries)
#   make audit      build, then audit every track in tracks/ into reports/ (the main job)
#   make check      build and run the tests (a fixed sample of the big matrices: about
#                   90 s of CPU, 2 items at a time; T=test_ride runs one; make -j2 check)
#   make check-full every test in full (the browser suite, the big matrices)
#   make install    the program, library, headers, trackaudit.pc, man page, rules and
#                   tracks (PREFIX=/usr/local, DESTDIR, BINDIR, MANDIR, DATADIR, ...)
#   make uninstall  remove what install installed
#   make dist       trackaudit-VERSION.tar.gz, the source that builds and tests on its own
#   make distcheck  the tarball builds, installs and passes a quick subset of the tests
#   make coverage   the tests with gcov, then line coverage per source file
#   make sanitize   build and run the tests under ASan + UBSan
#   make tsan       the threaded audit under ThreadSanitizer (--jobs 1 and 4 byte-identical)
#   make bench      one table of the benchmarks against their targets (quick, CI)
#   make bench-full every benchmark at full size, with the old figures (BENCH_BASE)
#   make deps       install the Debian packages the project needs (as root)
#   make fuzz       libFuzzer harnesses (tests/fuzz/) under ASan + UBSan, FUZZ_SECONDS each
#   make valgrind   the tests and the command line under valgrind's leak checker
#
# `make deps` (dpkg and apt-get) runs only for the goals that call it: audit,
# check, sanitize, tsan, bench, reports, valgrind, fuzz, coverage, distcheck; so
# a fresh Debian 12 machine needs nothing by hand, and `make` or `make install`
# works on any system where the libraries are installed.
#
# What a make user may set: CC, CFLAGS (placed last, so they win), CPPFLAGS,
# LDFLAGS, LDLIBS; WERROR=1 makes warnings errors (the default when CI=true, and
# .ci/run sets it); PKG_CONFIG; SUNDIALS_CFLAGS and SUNDIALS_LIBS (SUNDIALS 6.4
# ships no pkg-config file); SUNDIALS_O2=0 (the system's SUNDIALS, not the -O2 build).

VERSION  := $(shell cat VERSION)
BUILD    ?= build
OPT      ?= -O2
WERROR   ?= $(if $(filter true 1,$(CI)),1,0)
WARN     := -std=c11 -Wall -Wextra -Wpedantic $(if $(filter 1,$(WERROR)),-Werror)
# the libraries' flags from pkg-config where they ship a .pc file (NLopt,
# libfyaml, cmocka), else the plain -l flags
PKG_CONFIG ?= pkg-config
pkg_config = $(shell $(PKG_CONFIG) --silence-errors $(1) 2>/dev/null)
PC_CFLAGS  := $(call pkg_config,--cflags nlopt libfyaml)
NLOPT_LIBS := $(or $(call pkg_config,--libs nlopt),-lnlopt)
FYAML_LIBS := $(or $(call pkg_config,--libs libfyaml),-lfyaml)
CMOCKA_LIBS:= $(or $(call pkg_config,--libs cmocka),-lcmocka)
# An -O2 build of the installed SUNDIALS version (CVODE and the serial vector,
# static) from Debian's own source package: Debian 12's library is compiled
# without optimisation, and CVODE is about 40% of the audit's instructions
# (issue 28).  `make deps` runs tools/sundials_o2.sh, whose
# $(SUNDIALS_O2_DIR)/sundials.mk sets SUNDIALS_CFLAGS and SUNDIALS_LIBS when the
# build and its check passed, and nothing when anything failed: then the system
# library, as without it.  SUNDIALS_O2=0, or SUNDIALS_LIBS given, skip it.
SUNDIALS_O2     ?= 1
SUNDIALS_O2_DIR ?= $(CURDIR)/build/sundials-o2
SUNDIALS_O2_USE := $(if $(filter 1,$(SUNDIALS_O2)),$(if $(filter undefined,$(origin SUNDIALS_LIBS)),1))
ifeq ($(SUNDIALS_O2_USE),1)
-include $(SUNDIALS_O2_DIR)/sundials.mk
endif
SUNDIALS_SYS_LIBS := -lsundials_cvode -lsundials_nvecserial
SUNDIALS_CFLAGS ?=
SUNDIALS_LIBS   ?= $(SUNDIALS_SYS_LIBS)
# The project's own flags come first and the user's after them (`make
# CFLAGS=-O0` keeps -std=c11 and the warnings); the recipes use the usual names.
override CPPFLAGS := -Iinclude -D_DEFAULT_SOURCE $(SUNDIALS_CFLAGS) $(PC_CFLAGS) $(CPPFLAGS)
override CFLAGS   := $(WARN) $(OPT) -g -pthread $(CFLAGS)
# each object and program also writes the headers it read (TARGET.d, included
# below); a target whose .d is missing (never built, or built before it had one)
# is rebuilt, so a changed header can never leave a stale object behind
DEPFLAGS  = -MMD -MP -MF $@.d -MT $@
.SECONDEXPANSION:
override LDLIBS   := $(SUNDIALS_LIBS) $(NLOPT_LIBS) $(FYAML_LIBS) -lm $(LDLIBS)
TEST_LDLIBS = $(CMOCKA_LIBS)

# the libraries, then what the tests run (tests/cli_*.sh: `need TOOL` skips a
# suite without its tool, and fails under CI=true): the browser of
# cli_report_html.sh, man of cli_man.sh, strace of cli_files.sh, nm of
# cli_cycles.sh, python3 of the JSON and PNG checks
DEB_PACKAGES = libsundials-dev libnlopt-dev libfyaml-dev libcmocka-dev pkg-config \
               chromium man-db strace python3 binutils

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
# Objects wait for the package check (order-only prerequisite $(DEPS_OK)) only
# when a goal that calls deps was asked for; otherwise DEPS_OK is empty.
DEPS_STAMP := $(BUILD)/.deps-ok
DEPS_GOALS := deps audit check check-full check-quick sanitize tsan bench bench-full reports valgrind coverage distcheck
DEPS_OK    := $(if $(filter $(DEPS_GOALS),$(MAKECMDGOALS)),$(DEPS_STAMP))


.PHONY: tsan FORCE
.PHONY: all deps audit check check-full check-quick sanitize bench bench-full clean fuzz fuzz-smoke fuzz-build fuzz-deps valgrind valgrind-deps
.PHONY: install uninstall dist distcheck coverage
all: $(BIN) $(LIB)

# --- dependencies -----------------------------------------------------------
# Without dpkg (not Debian) it only says what the build needs.
deps: $(DEPS_STAMP)
# checked again when the Makefile (its package list) changes
$(DEPS_STAMP): Makefile
	@if ! command -v dpkg >/dev/null 2>&1; then \
	  echo "make deps: no dpkg; the build needs SUNDIALS 6 (CVODE), NLopt, libfyaml and cmocka installed"; \
	  mkdir -p $(BUILD) && touch $@; exit 0; fi; \
	missing=""; for p in $(DEB_PACKAGES); do \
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

# The -O2 SUNDIALS (see SUNDIALS_O2 above), made at make's start by the goals
# that call deps, after the packages; never a failure (the script exits 0).
ifeq ($(SUNDIALS_O2_USE)$(if $(DEPS_OK),1),11)
$(SUNDIALS_O2_DIR)/sundials.mk: | $(DEPS_STAMP)
	@sh tools/sundials_o2.sh $(SUNDIALS_O2_DIR)
endif
# The SUNDIALS flags in use: objects and programs are rebuilt when they change.
$(BUILD)/sundials.flags: FORCE
	@mkdir -p $(dir $@)
	@printf '%s\n' '$(SUNDIALS_CFLAGS)' '$(SUNDIALS_LIBS)' >$@.new; \
	if cmp -s $@.new $@; then rm -f $@.new; else mv -f $@.new $@; fi
$(LIB_OBJ) $(CLI_OBJ) $(BIN) $(TESTS) $(BENCHES): $(BUILD)/sundials.flags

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

# The white-box test of the SVG helpers reads their internal header; the
# figures' test, the track figures' writer (ride_report.h).
$(BUILD)/tests/test_svg_plot $(BUILD)/tests/test_figures: $(BUILD)/tests/%: tests/%.c $$@.d $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests -Isrc/report $(CFLAGS) $(DEPFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS) $(TEST_LDLIBS)

# The ride's white-box tests read src/ride's internal header (the surface),
# and so does the Whistler-like reconstruction's (its rides, one engine).
$(BUILD)/tests/test_ride%: tests/test_ride%.c $$@.d $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests -Isrc/ride $(CFLAGS) $(DEPFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS) $(TEST_LDLIBS)
$(BUILD)/tests/test_whistler_like: tests/test_whistler_like.c $$@.d $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests -Isrc/ride $(CFLAGS) $(DEPFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS) $(TEST_LDLIBS)

# Allocation-failure injection (tests/test_alloc.c): ld's --wrap sends the
# library's calls to these allocators through the test's counting wrappers.
# It links the system's shared SUNDIALS (the same version as the -O2 build):
# on a static CVODE --wrap would also catch CVODE's calls inside itself.
ALLOC_WRAP := malloc calloc realloc free N_VNew_Serial N_VClone SUNContext_Create SUNContext_Free \
  CVodeCreate CVodeFree CVodeInit CVodeRootInit CVodeGetReturnFlagName SUNNonlinSol_FixedPoint SUNNonlinSolFree \
  nlopt_create nlopt_destroy nlopt_optimize nlopt_add_inequality_constraint nlopt_set_initial_step \
  nlopt_set_xtol_abs1
$(BUILD)/tests/test_alloc: tests/test_alloc.c $$@.d $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(CFLAGS) $(DEPFLAGS) $(LDFLAGS) $(patsubst %,-Wl$(comma)--wrap=%,$(ALLOC_WRAP)) \
	  -o $@ $< $(LIB) $(subst $(SUNDIALS_LIBS),$(SUNDIALS_SYS_LIBS),$(LDLIBS)) $(TEST_LDLIBS)
comma := ,

# The output set's test sees (and fails) fsync and rename through ld's --wrap.
$(BUILD)/tests/test_output: tests/test_output.c $$@.d $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(CFLAGS) $(DEPFLAGS) $(LDFLAGS) -Wl,--wrap=fsync -Wl,--wrap=rename \
	  -o $@ $< $(LIB) $(LDLIBS) $(TEST_LDLIBS)

# Files of src/ that call or include each other in a loop (tools/include_cycles.sh).
.PHONY: cycles
cycles: $(LIB_OBJ) $(CLI_OBJ)
	tools/include_cycles.sh $(BUILD)

$(BUILD)/bench/%: tests/bench/%.c $$@.d $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(DEPFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS)

# --- version and data directory ---------------------------------------------------
# One generated header holds what the build compiles in: the version (the
# VERSION file) and the data directory the installed program searches
# ($(PKGDATADIR), src/cli/datadir.h).  It is rewritten only when a value
# changes, so that `make install PREFIX=/usr` rebuilds datadir.o alone.
$(BUILD)/ta_build.h: FORCE
	@mkdir -p $(dir $@)
	@case '$(VERSION)$(PKGDATADIR)' in *'"'*|*'\'*) echo "VERSION and DATADIR may not hold \" or \\"; exit 1;; esac; \
	printf '/* generated by the Makefile: do not edit */\n#define TA_BUILD_VERSION "%s"\n#define TA_BUILD_DATADIR "%s"\n' \
	  '$(VERSION)' '$(PKGDATADIR)' >$@.new; \
	if cmp -s $@.new $@; then rm -f $@.new; else mv -f $@.new $@; fi
$(BUILD)/src/cli/datadir.o: $(BUILD)/ta_build.h
$(BUILD)/src/cli/datadir.o: override CPPFLAGS += -I$(BUILD)
FORCE:

# --- the main job -------------------------------------------------------------
# trackaudit exits 1 when a section FAILS: that is a verdict, not a build
# failure, so only 2 (bad input) and 3 (numerical failure) fail this target.
audit: deps $(BIN)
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
reports: deps $(BIN)
	rm -rf reports && mkdir reports
	$(REPORTS_DATE) ./$(BIN) audit --quiet >/dev/null; test $$? -le 1

# --- tests --------------------------------------------------------------------
# Each tests/test_*.c is a cmocka program; tests/cli_*.sh drive the command line.
# Every one is an item (test_ride, cli_edges), run on its own, output into
# $(BUILD)/check/ITEM.log, its time printed; `make check` runs them CHECK_JOBS
# at a time (2; `make -j2 check` uses make's own jobs), then prints the output
# of each one that failed.  T=ITEM... runs only those (`make check T=test_ride`).
# `make check-full` (TA_CHECK_FULL=1) adds the big matrices: the browser suite,
# the survey matrix's every seed and audit, the ride resumed every 3.7 m; `make
# check` runs a fixed seeded sample of them (tests/test_util.h).
CHECK_JOBS   ?= 2
CHECK_SUITES := $(filter-out tests/cli_lib.sh,$(sort $(wildcard tests/cli_*.sh)))
CHECK_ALL    := $(notdir $(TESTS)) $(basename $(notdir $(CHECK_SUITES)))
CHECK_FULL_ONLY := cli_report_html
# The longest items start first (longest processing time first: the two lanes
# of -j2 then end together, none left alone with a long item at the end), in
# the order of their CPU time (build/check/*.rc, the third field) under make
# check and under make check-full; the others after them.
CHECK_FIRST      := cli_ride_audit test_envelope_search test_recontact test_profile_entry cli_output \
                    test_ride_nominal cli_report_csv test_alloc cli_ride test_ride_audit cli_install \
                    test_profile_survey cli_audit cli_robust cli_files test_warm_start cli_cycles
CHECK_FIRST_FULL := cli_ride_audit test_envelope_search test_alloc test_profile_survey test_warm_start \
                    cli_report_html test_ride_nominal cli_output cli_ride cli_audit test_ride_audit
check_first   = $(if $(filter 1,$(TA_CHECK_FULL)),$(CHECK_FIRST_FULL),$(CHECK_FIRST))
check_order   = $(filter $(1),$(check_first)) $(filter-out $(check_first),$(1))
T ?=
check_items   = $(or $(T),$(call check_order,$(if $(filter 1,$(TA_CHECK_FULL)),$(CHECK_ALL),$(filter-out $(CHECK_FULL_ONLY),$(CHECK_ALL)))))
check_needs   = $(if $(T),$(filter $(addprefix $(BUILD)/tests/,$(T)),$(TESTS)) $(if $(filter cli_%,$(T)),$(LIB)),$(TESTS))
# a make given no -j runs the items CHECK_JOBS at a time; under make -jN its jobs
check_jobs    = $(if $(findstring jobserver,$(MAKEFLAGS)),,-j$(CHECK_JOBS))
CHECK_ENV     = BIN=$(BIN) BUILD=$(BUILD) MAKE_OPT='$(OPT)' MAKE_LDFLAGS='$(LDFLAGS)' TA_CHECK_FULL=$(TA_CHECK_FULL)
TA_CHECK_FULL ?= 0
check: deps $$(check_needs) $(BIN)
	@bad=$$(for t in $(T); do case " $(CHECK_ALL) " in *" $$t "*) ;; *) echo $$t;; esac; done); \
	if [ -n "$$bad" ]; then echo "make check: no such test: $$bad (the items: $(CHECK_ALL))"; exit 2; fi
	@rm -rf $(BUILD)/check && mkdir -p $(BUILD)/check
	@$(MAKE) --no-print-directory $(check_jobs) $(addprefix check-item-,$(check_items)) TA_CHECK_FULL=$(TA_CHECK_FULL)
	@sh tests/run_all.sh --summary $(BUILD)/check $(check_items)
# check-full (CI) also compiles the benchmarks, so that an API change cannot
# leave `make bench` broken unseen (they are run by make bench, not here)
check-full: $(BENCHES)
	@$(MAKE) --no-print-directory check TA_CHECK_FULL=1
check-item-%: FORCE
	@$(CHECK_ENV) sh tests/run_all.sh --one $* $(BUILD)/check

# ThreadSanitizer on the threaded audit: the threads test and the command line
# with --jobs 1 and --jobs 4, whose reports must be byte-identical.
TSAN_BUILD := build/tsan
tsan: deps
	$(MAKE) BUILD=$(TSAN_BUILD) OPT="-O1 -fsanitize=thread -fno-omit-frame-pointer $(ASSERTS)" LDFLAGS="-fsanitize=thread" \
	  $(TSAN_BUILD)/tests/test_worst_case $(TSAN_BUILD)/trackaudit
	TSAN_OPTIONS="halt_on_error=1 exitcode=66" ./$(TSAN_BUILD)/tests/test_worst_case >/dev/null
	@set -e; for j in 1 4; do rc=0; TSAN_OPTIONS="halt_on_error=1 exitcode=66" SOURCE_DATE_EPOCH=1704067200 \
	  ./$(TSAN_BUILD)/trackaudit audit tracks/*.yaml --jobs $$j --format json -o $(TSAN_BUILD)/jobs$$j.json || rc=$$?; \
	  [ $$rc -le 1 ] || { echo "tsan: trackaudit --jobs $$j exited $$rc"; exit 1; }; done; \
	cmp $(TSAN_BUILD)/jobs1.json $(TSAN_BUILD)/jobs4.json && echo "tsan: no data races; --jobs 1 and 4 give the same report"

# The sanitizer, coverage and tsan builds check the internal invariants
# (src/base/ta_assert.h: TA_ASSERT); the plain build compiles them out.
ASSERTS := -DTA_ASSERTS
sanitize: deps
	$(MAKE) BUILD=build/sanitize OPT="-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all $(ASSERTS)" \
	  LDFLAGS="-fsanitize=address,undefined" check

# BENCH_BASE=COMMIT (default: the last commit before ensembles) also builds that
# commit's library from git into build/bench-base and runs the same benchmark
# sources against it first (on that commit's tracks and rules, which the current
# audit then runs too), so old and new figures come from one run.
# BENCH_BASE= (empty) runs the current code only.
BENCH_BASE ?= 47c0bd9
BASE_DIR := build/bench-base
# make bench: the smoke run for CI (BENCH_QUICK sizes, under 30 s): ONE table of
# benchmark, median, previous figure (tests/bench/previous.tsv), target, met?,
# with the core count and load (tests/bench/table.sh).
bench: deps $(BENCHES) $(BIN)
	@sh tests/bench/table.sh $(BUILD)/bench

# make bench-full: every benchmark at full size, against BENCH_BASE too.
bench-full: deps $(BENCHES) $(BIN)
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

fuzz-deps: $(DEPS_STAMP)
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
# CI's smoke run: every harness for FUZZ_SMOKE_SECONDS in all (30: 7 s each of 4)
FUZZ_SMOKE_SECONDS ?= 30
fuzz-smoke:
	@$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=$$(( $(FUZZ_SMOKE_SECONDS) / $(words $(FUZZ_NAMES)) ))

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

valgrind: deps valgrind-deps $(TESTS) $(BIN)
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
	$(VG_CLI) audit --rules rules/homologation-point-mass.yaml --format md -o $(BUILD)/valgrind-h.md tests/data/tracks/example-point-mass.yaml \
	  >/dev/null || rc=$$?; [ $$rc -eq 1 ]; \
	echo "valgrind: 0 errors, 0 bytes definitely lost"

# --- install (GNU conventions) ----------------------------------------------------
# `make install PREFIX=/usr DESTDIR=/tmp/stage`: PREFIX is compiled in (the data
# directory), DESTDIR is not.  Set on the command line, not from the
# environment (a PREFIX exported by another tool is not taken).
PREFIX       = /usr/local
EXEC_PREFIX  = $(PREFIX)
BINDIR       = $(EXEC_PREFIX)/bin
LIBDIR       = $(EXEC_PREFIX)/lib
INCLUDEDIR   = $(PREFIX)/include
DATAROOTDIR  = $(PREFIX)/share
DATADIR      = $(DATAROOTDIR)
MANDIR       = $(DATAROOTDIR)/man
DOCDIR       = $(DATAROOTDIR)/doc/trackaudit
PKGCONFIGDIR = $(LIBDIR)/pkgconfig
PKGDATADIR   = $(DATADIR)/trackaudit
INSTALL      = install

# the installed API: include/ holds only it, trackaudit.h and the (at most 11)
# headers it includes, each needing only the C and POSIX headers; the internal
# headers live in src/ beside their code (issue 27, tests/cli_install.sh)
INST_HEADERS  := $(sort $(wildcard include/*.h))
INST_RULES    := $(sort $(wildcard rules/*.yaml))
INST_TRACKS   := $(sort $(wildcard tracks/*.yaml)) tracks/README.md
INST_PROFILES := $(sort $(wildcard tracks/profiles/*.csv))
INST_DOCS     := README.md LICENSE doc/physics.md
# the directories that are trackaudit's own (uninstall removes them when empty)
INST_OWN_DIRS  = $(PKGDATADIR)/tracks/profiles $(PKGDATADIR)/tracks $(PKGDATADIR)/rules $(PKGDATADIR) \
                 $(INCLUDEDIR)/trackaudit $(DOCDIR)

# trackaudit.pc: the library is static, so Libs and Requires carry what it
# links against; NLopt and libfyaml by name when pkg-config knows them.  Cflags
# is the include directory alone: no installed header includes SUNDIALS's.
PC_REQUIRES := $(if $(call pkg_config,--exists nlopt libfyaml && echo yes),nlopt libfyaml)
PC_SUNDIALS  = $(if $(SUNDIALS_O2_VERSION),$(SUNDIALS_SYS_LIBS),$(SUNDIALS_LIBS)) # never the build tree's
PC_LIBS      = $(PC_SUNDIALS) $(if $(PC_REQUIRES),,$(NLOPT_LIBS) $(FYAML_LIBS)) -lm -pthread
$(BUILD)/trackaudit.pc: trackaudit.pc.in FORCE
	@mkdir -p $(dir $@)
	@sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|' \
	  -e 's|@VERSION@|$(VERSION)|' -e 's|@REQUIRES@|$(PC_REQUIRES)|' -e 's|@LIBS@|$(PC_LIBS)|' \
	  trackaudit.pc.in >$@.new; \
	if cmp -s $@.new $@; then rm -f $@.new; else mv -f $@.new $@; fi

install: $(BIN) $(LIB) $(BUILD)/trackaudit.pc
	$(INSTALL) -d "$(DESTDIR)$(BINDIR)" "$(DESTDIR)$(LIBDIR)" "$(DESTDIR)$(PKGCONFIGDIR)" \
	  "$(DESTDIR)$(INCLUDEDIR)/trackaudit" "$(DESTDIR)$(MANDIR)/man1" "$(DESTDIR)$(DOCDIR)" \
	  "$(DESTDIR)$(PKGDATADIR)/rules" "$(DESTDIR)$(PKGDATADIR)/tracks/profiles"
	$(INSTALL) -m 755 $(BIN) "$(DESTDIR)$(BINDIR)/trackaudit"
	$(INSTALL) -m 644 $(LIB) "$(DESTDIR)$(LIBDIR)/libtrackaudit.a"
	$(INSTALL) -m 644 $(BUILD)/trackaudit.pc "$(DESTDIR)$(PKGCONFIGDIR)/trackaudit.pc"
	$(INSTALL) -m 644 $(INST_HEADERS) "$(DESTDIR)$(INCLUDEDIR)/trackaudit"
	$(INSTALL) -m 644 doc/trackaudit.1 "$(DESTDIR)$(MANDIR)/man1/trackaudit.1"
	$(INSTALL) -m 644 $(INST_DOCS) "$(DESTDIR)$(DOCDIR)"
	$(INSTALL) -m 644 $(INST_RULES) "$(DESTDIR)$(PKGDATADIR)/rules"
	$(INSTALL) -m 644 $(INST_TRACKS) "$(DESTDIR)$(PKGDATADIR)/tracks"
	$(INSTALL) -m 644 $(INST_PROFILES) "$(DESTDIR)$(PKGDATADIR)/tracks/profiles"

uninstall:
	rm -f "$(DESTDIR)$(BINDIR)/trackaudit" "$(DESTDIR)$(LIBDIR)/libtrackaudit.a" \
	  "$(DESTDIR)$(PKGCONFIGDIR)/trackaudit.pc" "$(DESTDIR)$(MANDIR)/man1/trackaudit.1"
	@set -e; for f in $(notdir $(INST_HEADERS)); do rm -f "$(DESTDIR)$(INCLUDEDIR)/trackaudit/$$f"; done; \
	for f in $(notdir $(INST_DOCS)); do rm -f "$(DESTDIR)$(DOCDIR)/$$f"; done; \
	for f in $(INST_RULES) $(INST_TRACKS) $(INST_PROFILES); do rm -f "$(DESTDIR)$(PKGDATADIR)/$$f"; done; \
	for d in $(INST_OWN_DIRS); do \
	  if [ -d "$(DESTDIR)$$d" ] && ! rmdir "$(DESTDIR)$$d" 2>/dev/null; then \
	    echo "uninstall: $(DESTDIR)$$d holds files trackaudit did not install: left in place"; fi; done

# --- source tarball ---------------------------------------------------------------
# The files git tracks (outside git, as in an unpacked tarball: every file but
# $(BUILD)/ and tarballs), as trackaudit-VERSION/, with sorted names, fixed
# owner and modes, and the date of the last commit (SOURCE_DATE_EPOCH when set):
# the same tree gives the same bytes.  distcheck unpacks it in a fresh
# directory, builds it, installs it (tests/cli_install.sh), runs a quick subset
# of the tests (CHECK_QUICK; DISTCHECK_GOAL=check for all of them) and checks
# that its own `make dist` gives the same tarball.
DIST_NAME := trackaudit-$(VERSION)
DIST_TAR  := $(DIST_NAME).tar.gz
DIST_DATE  = $${SOURCE_DATE_EPOCH:-$$(git log -1 --format=%ct 2>/dev/null || stat -c %Y VERSION)}
DISTCHECK_GOAL ?= check-quick
dist:
	@set -e; \
	if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then files=$$(git ls-files); \
	else files=$$(find . -path ./$(BUILD) -prune -o -path ./.git -prune -o -type f ! -name '*.tar.gz' -print \
	  | sed 's|^\./||'); fi; \
	files=$$(printf '%s\n' $$files | LC_ALL=C sort); \
	LC_ALL=C tar --sort=name --owner=0 --group=0 --numeric-owner --mode='u+rw,go=rX' --mtime="@$(DIST_DATE)" \
	  --transform 's|^|$(DIST_NAME)/|' -cf - $$files | gzip -9n >$(DIST_TAR).new; \
	mv -f $(DIST_TAR).new $(DIST_TAR); \
	echo "dist: $(DIST_TAR) ($$(echo $$files | wc -w) files, $$(wc -c <$(DIST_TAR)) bytes)"

distcheck: dist
	@set -e; d=$$(mktemp -d); trap 'rm -rf "$$d"' EXIT; \
	tar -xzf $(DIST_TAR) -C "$$d"; cd "$$d/$(DIST_NAME)"; \
	echo "distcheck: building and testing $(DIST_TAR) in $$d ($(DISTCHECK_GOAL))"; \
	$(MAKE) --no-print-directory $(DISTCHECK_GOAL); \
	$(MAKE) --no-print-directory -s dist >/dev/null; \
	cmp $(DIST_TAR) $(CURDIR)/$(DIST_TAR) || { echo "distcheck: the tarball's own make dist differs"; exit 1; }; \
	echo "distcheck: $(DIST_TAR) builds, installs, passes $(DISTCHECK_GOAL) and reproduces itself"

# The quick subset: the loaders' test, the command line's arguments, the
# committed reports, the install.
CHECK_QUICK_TESTS  := $(BUILD)/tests/test_loaders
CHECK_QUICK_SUITES := tests/cli_args.sh tests/cli_reports.sh tests/cli_install.sh tests/cli_man.sh
check-quick: deps $(CHECK_QUICK_TESTS) $(BIN)
	@BIN=$(BIN) BUILD=$(BUILD) MAKE_OPT='$(OPT)' MAKE_LDFLAGS='$(LDFLAGS)' SUITES="$(CHECK_QUICK_SUITES)" \
	  sh tests/run_all.sh $(CHECK_QUICK_TESTS)

# --- coverage ---------------------------------------------------------------------
# Every test (make check) built with gcov's counters into build/coverage, then
# the executed share of each source file's lines (tools/coverage.sh).
COV_BUILD := build/coverage
coverage: deps
	@find $(COV_BUILD) -name '*.gcda' -delete 2>/dev/null || true
	$(MAKE) --no-print-directory BUILD=$(COV_BUILD) OPT="-O1 --coverage -fprofile-update=atomic $(ASSERTS)" \
	  LDFLAGS="--coverage" check
	@sh tools/coverage.sh $(COV_BUILD)

clean:
	rm -rf $(BUILD)
	rm -f $(DIST_TAR)

# the headers each object and program read, as its compiler wrote them (DEPFLAGS);
# named here (not only by a pattern) so that a missing one counts as changed
DEP_FILES := $(addsuffix .d,$(LIB_OBJ) $(CLI_OBJ) $(TESTS) $(BENCHES) $(FUZZ_LIB_OBJ) \
               $(patsubst %,$(FUZZ_BUILD)/obj/tests/fuzz/fuzz_%.o,$(FUZZ_NAMES)) $(FUZZ_BUILD)/obj/src/cli/options.o \
               $(FUZZ_BUILD)/obj/src/cli/cli_error.o)
$(DEP_FILES): ;
-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
