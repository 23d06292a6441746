/*
 * test_regress.c - every input the fuzzers (tests/fuzz/) ever broke, replayed.
 *
 * tests/data/regress/ holds one file per crash, hang, leak or sanitizer report,
 * named by the harness that found it: track-* go through ta_track_load, rules-*
 * through ta_rules_load, options-* through opts_parse (options_input.h).
 * Oracle: the call returns (an alarm turns a hang into a failure); a loader
 * error carries at least one diagnostic; NAME.expect, when present, lists text
 * that must appear in one diagnostic line each.  Leaks show under make sanitize
 * and make valgrind.  Plus exact checks of the two loader fixes they led to.
 */
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "options_input.h"
#include "ta_model.h"
#include "test_files.h"
#include "test_util.h"

#define REGRESS_DIR "tests/data/regress"
#define SECONDS_PER_FILE 30   /* generous for sanitizer and valgrind builds */

static int replay_loader(const char *name, const char *path, bool track)
{
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st;
    if (track) {
        ta_track t;
        st = ta_track_load(path, &t, &d);
        if (st == TA_OK)
            ta_track_free(&t);
    } else {
        ta_rules r;
        st = ta_rules_load(path, &r, &d);
        if (st == TA_OK)
            ta_rules_free(&r);
    }
    int failures = 0;
    if (st != TA_OK && d.count == 0) {
        print_error("%s: status %d without a diagnostic\n", name, (int)st);
        failures++;
    }
    char expect_path[600];
    snprintf(expect_path, sizeof expect_path, "%s/%s.expect", REGRESS_DIR, name);
    failures += check_expect(name, expect_path, &d, false);
    ta_diag_free(&d);
    return failures;
}

static int replay_options(const char *name, const char *path)
{
    size_t len;
    char *buf = slurp(path, &len);
    if (!buf) {
        print_error("%s: cannot read\n", name);
        return 1;
    }
    fflush(stderr);
    int saved = dup(2), null = open("/dev/null", O_WRONLY);
    if (saved >= 0 && null >= 0)
        dup2(null, 2);   /* the parser's error line is expected; keep the log clean */
    int bad = opts_run_input((const unsigned char *)buf, len);
    fflush(stderr);
    if (saved >= 0) {
        dup2(saved, 2);
        close(saved);
    }
    if (null >= 0)
        close(null);
    free(buf);
    if (bad)
        print_error("%s: a parsed value is outside its range\n", name);
    return bad;
}

static void test_regress_corpus(void **state)
{
    (void)state;
    DIR *dir = opendir(REGRESS_DIR);
    assert_non_null(dir);
    int files = 0, failures = 0;
    struct dirent *e;
    while ((e = readdir(dir)) != NULL) {
        const char *name = e->d_name;
        if (name[0] == '.' || ends_with(name, ".expect"))
            continue;
        char path[600];
        snprintf(path, sizeof path, "%s/%s", REGRESS_DIR, name);
        alarm(SECONDS_PER_FILE);   /* SIGALRM ends the program: a hang fails the suite */
        if (!strncmp(name, "track-", 6))
            failures += replay_loader(name, path, true);
        else if (!strncmp(name, "rules-", 6))
            failures += replay_loader(name, path, false);
        else if (!strncmp(name, "options-", 8))
            failures += replay_options(name, path);
        else {
            print_error("%s: name must start with track-, rules- or options-\n", name);
            failures++;
        }
        alarm(0);
        files++;
    }
    closedir(dir);
    print_message("regress: %d files replayed\n", files);
    assert_true(files > 0);
    assert_int_equal(failures, 0);
}

/* ---- the fixes themselves ----------------------------------------------------------- */

static const char TRACK_HEAD[] = "turns:\n"
                                 "  - name: '1'\n"
                                 "    sections:\n"
                                 "      - {id: a, turn_radius: 38, fillet_radius: 0.125, in_bend: true,"
                                 " exit_wall_height: 1}\n";

static char *parse_name(const char *name_line, ta_status *st)
{
    char doc[1024];
    snprintf(doc, sizeof doc, "%s%s", name_line, TRACK_HEAD);
    ta_track t;
    ta_diag_list d;
    ta_diag_init(&d);
    *st = ta_track_parse("t.yaml", doc, strlen(doc), &t, &d);
    char *name = NULL;
    if (*st == TA_OK) {
        name = strdup(t.name);
        ta_track_free(&t);
    } else {
        char *out = render(&d);
        print_message("%s", out ? out : "");
        free(out);
    }
    ta_diag_free(&d);
    return name;
}

/* YAML 1.2 section 7.3.2: '' is one quote; a line break folds to a space, an
 * empty line to a newline; CR LF is one line break.  libfyaml 0.7.12 lost text
 * after five or more '' (and leaked); the loader now decodes these itself. */
static void test_single_quoted(void **state)
{
    (void)state;
    static const struct {
        const char *yaml, *value;
    } cases[] = {
        {"name: 'it''s'\n", "it's"},
        {"name: ':a''''a    ba'\n", ":a''a    ba"},
        {"name: '''''''''''''''x'\n", "'''''''x"},
        {"name: 'one\n  two'\n", "one two"},
        {"name: 'one  \n\n   two'\n", "one\ntwo"},
        {"name: 'one\r\n  two'\n", "one two"},
        {"name: ''\n", ""},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        ta_status st;
        char *name = parse_name(cases[i].yaml, &st);
        if (cases[i].value[0] == '\0') {
            assert_int_equal(st, TA_ERR_INPUT);   /* the name must not be empty */
            continue;
        }
        assert_int_equal(st, TA_OK);
        assert_non_null(name);
        if (strcmp(name, cases[i].value) != 0) {
            print_error("case %zu: got '%s', expected '%s'\n", i, name, cases[i].value);
            fail();
        }
        free(name);
    }
}

/* The input must be UTF-8 (libfyaml 0.7.12 loops forever on a malformed byte in
 * a directive) without control characters (it crashes after a NUL in a complex
 * key); either is one error with its line and column. */
static void test_utf8(void **state)
{
    (void)state;
    static const char *bad[] = {"%\xff\n", "name: x\xc0\x80\n", "name: \xed\xa0\x80\n", "name: \xf4\x90\x80\x80\n",
                                "name: caf\xc3\n", "\xfe\xff"};
    static const char *control[] = {"? S:\t", "name: a\x01", "name: \x1b[0m", "name: a\x7f", "name: \xc2\x9b",
                                    "name: \xef\xbf\xbf"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        ta_track t;
        ta_diag_list d;
        ta_diag_init(&d);
        alarm(SECONDS_PER_FILE);
        assert_int_equal(ta_track_parse("t.yaml", bad[i], strlen(bad[i]), &t, &d), TA_ERR_INPUT);
        alarm(0);
        assert_int_equal(d.count, 1);
        assert_non_null(strstr(d.items[0].message, "not valid UTF-8"));
        assert_true(d.items[0].line >= 1);
        ta_diag_free(&d);
    }
    for (size_t i = 0; i < sizeof control / sizeof control[0]; i++) {
        ta_track t;
        ta_diag_list d;
        ta_diag_init(&d);
        char doc[64];
        size_t n = strlen(control[i]);
        memcpy(doc, control[i], n);
        doc[n] = i == 0 ? '\0' : '\n';   /* the first: the NUL byte itself */
        assert_int_equal(ta_track_parse("t.yaml", doc, n + 1, &t, &d), TA_ERR_INPUT);
        assert_int_equal(d.count, 1);
        assert_non_null(strstr(d.items[0].message, "is not allowed in YAML"));
        ta_diag_free(&d);
    }
    ta_status st;
    char *name = parse_name("name: \"Caf\xc3\xa9 \xf0\x9f\x9b\xb7\"\n", &st);   /* well-formed multi-byte text */
    assert_int_equal(st, TA_OK);
    assert_string_equal(name, "Caf\xc3\xa9 \xf0\x9f\x9b\xb7");
    free(name);
}

/* Explicit keys ('? ') are refused before libfyaml (0.7.12 double-frees on
 * "? a:\t- b"); a '?' in text is not one. */
static void test_explicit_keys(void **state)
{
    (void)state;
    static const char *refused[] = {"? name\n: x\n", "- ? a\n", "name: ? a\n", "  ?\tname: x\n", "?"};
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++) {
        ta_track t;
        ta_diag_list d;
        ta_diag_init(&d);
        assert_int_equal(ta_track_parse("t.yaml", refused[i], strlen(refused[i]), &t, &d), TA_ERR_INPUT);
        assert_int_equal(d.count, 1);
        assert_non_null(strstr(d.items[0].message, "explicit keys"));
        ta_diag_free(&d);
    }
    static const struct {
        const char *yaml, *value;
    } kept[] = {
        {"name: Safe? Yes\n", "Safe? Yes"},
        {"name: \"a ? b\"\n", "a ? b"},
        {"name: what?\n", "what?"},
        {"name: '?x'\n", "?x"},
    };
    for (size_t i = 0; i < sizeof kept / sizeof kept[0]; i++) {
        ta_status st;
        char *name = parse_name(kept[i].yaml, &st);
        assert_int_equal(st, TA_OK);
        assert_string_equal(name, kept[i].value);
        free(name);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_regress_corpus),
        cmocka_unit_test(test_single_quoted),
        cmocka_unit_test(test_utf8),
        cmocka_unit_test(test_explicit_keys),
    };
    return cmocka_run_group_tests_name("regress", tests, NULL, NULL);
}
