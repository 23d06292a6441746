# trackaudit - build, test and benchmark.
#
#   make audit      build, then audit every track in tracks/ into reports/ (the main job)
#   make check      build and run every test
#   make sanitize   build and run the tests under ASan + UBSan
#   make bench      benchmarks (simulation cost, sweep, full audit)
#   make deps       install the Debian packages the project needs (as root)
#
# Every build target depends on `deps`, so a fresh Debian 12 machine needs
# nothing by hand.

CC       ?= gcc
BUILD    ?= build
OPT      ?= -O2
CPPFLAGS += -Iinclude -D_DEFAULT_SOURCE
CFLAGS   += -std=c11 -Wall -Wextra -Wpedantic -Werror $(OPT) -g -pthread
# SUNDIALS 6.4 (libsundials-dev) ships no pkg-config file.
LDLIBS   += -lsundials_cvode -lsundials_nvecserial -lnlopt -lfyaml -lm
TEST_LDLIBS = -lcmocka

DEB_PACKAGES = libsundials-dev libnlopt-dev libfyaml-dev libcmocka-dev pkg-config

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

.PHONY: all deps audit check sanitize bench clean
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
$(BUILD)/%.o: %.c $(wildcard include/*.h src/*/*.h) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(LIB): $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BIN): $(CLI_OBJ) $(LIB)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJ) $(LIB) $(LDLIBS)

$(BUILD)/tests/%: tests/%.c tests/test_util.h $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(CFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS) $(TEST_LDLIBS)

$(BUILD)/bench/%: tests/bench/%.c $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS)

# --- the main job -------------------------------------------------------------
# trackaudit exits 1 when a section FAILS: that is a verdict, not a build
# failure, so only 2 (bad input) and 3 (numerical failure) fail this target.
audit: $(BIN)
	@./$(BIN) audit; rc=$$?; \
	if [ $$rc -eq 1 ]; then echo "(trackaudit exit status 1: at least one section FAILS)"; fi; \
	[ $$rc -le 1 ]

# --- committed reports ----------------------------------------------------------
# reports/ for every track in tracks/, dated REPORTS_EPOCH (SOURCE_DATE_EPOCH) so
# that regenerating them changes nothing unless a result does; commit the result.
# tests/cli_reports.sh fails when reports/ is out of date.
REPORTS_EPOCH = 1704067200
.PHONY: reports
reports: $(BIN)
	rm -rf reports && mkdir reports
	SOURCE_DATE_EPOCH=$(REPORTS_EPOCH) ./$(BIN) audit --quiet >/dev/null; test $$? -le 1

# --- tests --------------------------------------------------------------------
# Each tests/test_*.c is a cmocka program; tests/*.sh drive the command line.
check: $(TESTS) $(BIN)
	@BIN=$(BIN) BUILD=$(BUILD) sh tests/run_all.sh $(TESTS)

sanitize:
	$(MAKE) BUILD=build/sanitize OPT="-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all" \
	  LDFLAGS="-fsanitize=address,undefined" check

bench: $(BENCHES) $(BIN)
	@for b in $(BENCHES); do ./$$b || exit 1; done

clean:
	rm -rf build
