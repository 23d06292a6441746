/*
 * test_loaders.c - the track and rules loaders.
 *
 * Oracles: the shipped data files against the numbers they cite (the paper's
 * Table 1, the FIL and Coroner's reports as the paper quotes them, the FIBT 2007
 * rules); and the bad-file corpus in tests/data/bad/, where each NAME.yaml has a
 * NAME.expect listing, one per line, text that must appear in one of the printed
 * diagnostic lines (blank lines and lines starting with '#' are ignored).
 * Run from the repository root (as `make check` does).
 */
#include <dirent.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ta_model.h"
#include "test_files.h"
#include "test_util.h"

#define BAD_DIR "tests/data/bad"
#define EXACT 0.0   /* values copied from a file compare exactly */

/* ---- helpers ------------------------------------------------------------------ */

/* ---- the shipped files ----------------------------------------------------------- */

static void test_whistler_2010(void **state)
{
    (void)state;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_track t;
    ta_status st = ta_track_load("tracks/whistler-2010.yaml", &t, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    assert_int_equal(d.count, 0);
    assert_string_equal(t.file, "tracks/whistler-2010.yaml");
    assert_string_equal(t.name, "Whistler Sliding Centre");
    assert_true(t.n_sources >= 1);
    assert_true(t.has_design_max);
    assert_true(t.has_measured_max);
    expect_near("design_max [Coroner's report via paper, 136.3 km/h]", "file", t.design_max_mps, 37.86, EXACT);
    expect_near("measured_max [Coroner's report via paper, 154 km/h]", "file", t.measured_max_mps, 42.78, EXACT);
    assert_int_equal(t.n_sections, 1);
    const ta_section *s = &t.sections[0];
    assert_string_equal(s->id, "exit-inside");
    assert_string_equal(s->turn, "16");
    expect_near("R", "paper, Table 1", s->turn_radius_m, 38.0, EXACT);
    expect_near("r", "paper, Table 1 / Fig. 3a", s->fillet_radius_m, 0.125, EXACT);
    expect_near("beta", "paper, Table 1", s->slope_rad, 0.0, EXACT);
    assert_true(s->in_bend);
    expect_near("h_w", "paper, Table 1", s->exit_wall_height_m, 1.0, EXACT);
    assert_true(s->has_exit_wall_distance);
    expect_near("d", "paper, Table 1", s->exit_wall_distance_m, 23.4, EXACT);
    assert_true(s->has_speed);
    expect_near("s0", "paper, Methods", s->speed_mps, 39.81, EXACT);
    expect_near("tol R", "none given", s->tol.turn_radius_m, 0.0, EXACT);
    expect_near("tol r", "none given", s->tol.fillet_radius_m, 0.0, EXACT);
    assert_true(s->line > 0 && s->col > 0);
    ta_track_free(&t);
    ta_diag_free(&d);
}

static void test_whistler_2010_after(void **state)
{
    (void)state;
    ta_track t;
    assert_int_equal(ta_track_load("tracks/whistler-2010-after.yaml", &t, NULL), TA_OK);
    assert_int_equal(t.n_sections, 1);
    const ta_section *s = &t.sections[0];
    assert_string_equal(s->id, "exit-inside");
    assert_string_equal(s->turn, "16");
    expect_near("r", "FIL report: squared off", s->fillet_radius_m, 0.0, EXACT);
    expect_near("h_w", "Table 1 + FIL report 2.26 m", s->exit_wall_height_m, 3.26, EXACT);
    expect_near("R", "paper, Table 1", s->turn_radius_m, 38.0, EXACT);
    expect_near("d", "paper, Table 1", s->exit_wall_distance_m, 23.4, EXACT);
    expect_near("s0", "paper, Methods", s->speed_mps, 39.81, EXACT);
    assert_true(s->in_bend);
    expect_near("measured_max", "Coroner's report", t.measured_max_mps, 42.78, EXACT);
    ta_track_free(&t);
}

static void test_rules_containment(void **state)
{
    (void)state;
    ta_rules r;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_rules_load("rules/containment.yaml", &r, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    assert_string_equal(r.name, "trackaudit containment");
    assert_int_equal(r.speed_basis, TA_SPEED_MEASURED_MAX);
    expect_near("factor", "file", r.speed_factor, 1.0, EXACT);
    expect_near("angle min", "file", r.angle_min_deg, 0.5, EXACT);
    expect_near("angle max", "file", r.angle_max_deg, 12.0, EXACT);
    assert_int_equal(r.criterion, TA_CRITERION_ZENITH);
    expect_near("margin", "file", r.margin_m, 0.0, EXACT);
    expect_near("com_fraction", "file", r.com_fraction, 1.0, EXACT);
    expect_near("friction", "file", r.friction_coeff, 0.0, EXACT);
    assert_false(r.bend_fillets_allowed);
    assert_false(r.has_straight_fillet_radius);
    ta_rules_free(&r);
    ta_diag_free(&d);
}

static void test_rules_fibt(void **state)
{
    (void)state;
    ta_rules r;
    assert_int_equal(ta_rules_load("rules/fibt-2007.yaml", &r, NULL), TA_OK);
    assert_int_equal(r.speed_basis, TA_SPEED_DESIGN_MAX);
    assert_int_equal(r.criterion, TA_CRITERION_NONE);
    assert_true(r.bend_fillets_allowed);
    assert_true(r.has_straight_fillet_radius);
    expect_near("straight radius", "FIBT 2007, 16.14", r.straight_fillet_radius_m, 0.10, EXACT);
    expect_near("straight tolerance", "FIBT 2007 (none)", r.straight_fillet_tolerance_m, 0.0, EXACT);
    expect_near("angle min", "file", r.angle_min_deg, 0.5, EXACT);
    expect_near("angle max", "file", r.angle_max_deg, 12.0, EXACT);
    expect_near("factor (default)", "README", r.speed_factor, 1.0, EXACT);
    expect_near("com_fraction (default)", "README", r.com_fraction, 1.0, EXACT);
    ta_rules_free(&r);
}

/* ---- the bad-file corpus ------------------------------------------------------------ */

static int check_bad_file(const char *name)
{
    char path[512], expect_path[512];
    snprintf(path, sizeof path, "%s/%s", BAD_DIR, name);
    snprintf(expect_path, sizeof expect_path, "%.*s.expect", (int)(strlen(path) - 5), path);

    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st;
    bool zeroed;
    if (!strncmp(name, "rules-", 6)) {
        ta_rules r, zero;
        memset(&zero, 0, sizeof zero);
        st = ta_rules_load(path, &r, &d);
        zeroed = !memcmp(&r, &zero, sizeof r);
        ta_rules_free(&r);
    } else {
        ta_track t, zero;
        memset(&zero, 0, sizeof zero);
        st = ta_track_load(path, &t, &d);
        zeroed = !memcmp(&t, &zero, sizeof t);
        ta_track_free(&t);
    }
    int failures = 0;
    if (st != TA_ERR_INPUT && st != TA_ERR_IO) {
        print_error("%s: status %d, expected TA_ERR_INPUT\n", name, st);
        failures++;
    }
    if (!zeroed) {
        print_error("%s: output struct not zeroed after an error\n", name);
        failures++;
    }
    failures += check_expect(name, expect_path, &d, true);
    ta_diag_free(&d);
    return failures;
}

static void test_bad_corpus(void **state)
{
    (void)state;
    DIR *dir = opendir(BAD_DIR);
    assert_non_null(dir);
    int files = 0, failures = 0, tracks = 0, rules = 0;
    struct dirent *e;
    while ((e = readdir(dir)) != NULL) {
        if (!ends_with(e->d_name, ".yaml"))
            continue;
        bool is_track = !strncmp(e->d_name, "track-", 6), is_rules = !strncmp(e->d_name, "rules-", 6);
        if (!is_track && !is_rules) {
            print_error("%s: name must start with track- or rules-\n", e->d_name);
            failures++;
            continue;
        }
        tracks += is_track;
        rules += is_rules;
        files++;
        failures += check_bad_file(e->d_name);
    }
    closedir(dir);
    if (files < 30) {
        print_error("only %d bad files in %s (want at least 30)\n", files, BAD_DIR);
        failures++;
    }
    if (failures)
        fail_msg("%d failures in the bad-file corpus (%d files)", failures, files);
    assert_true(tracks > 0 && rules > 0);
}

/* ---- other failures --------------------------------------------------------------------- */

static void test_missing_file(void **state)
{
    (void)state;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_track t;
    assert_int_equal(ta_track_load("tracks/no-such-track.yaml", &t, &d), TA_ERR_IO);
    assert_null(t.sections);
    assert_int_equal(d.count, 1);
    assert_int_equal(d.items[0].line, 0);
    assert_int_equal(d.items[0].col, 0);
    char *out = render(&d);
    assert_string_equal(out, "tracks/no-such-track.yaml: error: cannot open: No such file or directory\n");
    free(out);
    ta_diag_free(&d);

    ta_rules r;
    ta_diag_init(&d);
    assert_int_equal(ta_rules_load("rules/no-such-rules.yaml", &r, &d), TA_ERR_IO);
    assert_int_equal(d.count, 1);
    ta_diag_free(&d);

    ta_diag_init(&d);
    assert_int_equal(ta_track_load("tracks", &t, &d), TA_ERR_IO);   /* a directory */
    assert_int_equal(d.count, 1);
    ta_diag_free(&d);
}

static void test_too_large(void **state)
{
    (void)state;
    size_t len = (size_t)TA_MAX_FILE_BYTES + 1;
    char *buf = calloc(len, 1);
    assert_non_null(buf);
    ta_diag_list d;
    ta_diag_init(&d);
    ta_track t;
    assert_int_equal(ta_track_parse("big.yaml", buf, len, &t, &d), TA_ERR_INPUT);
    free(buf);
    assert_int_equal(d.count, 1);
    assert_non_null(strstr(d.items[0].message, "too large"));
    ta_diag_free(&d);

    /* the same through a (sparse) file */
    char name[] = "/tmp/ta-big-XXXXXX";
    int fd = mkstemp(name);
    assert_true(fd >= 0);
    assert_int_equal(ftruncate(fd, (off_t)len), 0);
    close(fd);
    ta_diag_init(&d);
    ta_rules r;
    assert_int_equal(ta_rules_load(name, &r, &d), TA_ERR_INPUT);
    unlink(name);
    assert_int_equal(d.count, 1);
    assert_non_null(strstr(d.items[0].message, "too large"));
    ta_diag_free(&d);
}

static void test_too_many_sections(void **state)
{
    (void)state;
    const char *head = "name: huge\nturns:\n  - name: \"1\"\n    sections:\n";
    size_t n = (size_t)TA_MAX_SECTIONS + 1, hl = strlen(head);
    size_t len = hl + n * 8;
    char *buf = malloc(len + 1);
    assert_non_null(buf);
    memcpy(buf, head, hl);
    for (size_t i = 0; i < n; i++)
        memcpy(buf + hl + 8 * i, "    - 0\n", 8);
    buf[len] = '\0';
    ta_diag_list d;
    ta_diag_init(&d);
    ta_track t;
    assert_int_equal(ta_track_parse("huge.yaml", buf, len, &t, &d), TA_ERR_INPUT);
    free(buf);
    char *out = render(&d);
    if (!strstr(out, "too many sections"))
        fail_msg("no 'too many sections' in:\n%s", out);
    free(out);
    ta_diag_free(&d);
}

static void test_error_limit(void **state)
{
    (void)state;
    /* 300 unknown keys: 200 recorded, then one line saying how many were left out */
    size_t cap = 300 * 16 + 64, o = 0;
    char *buf = malloc(cap);
    assert_non_null(buf);
    for (int i = 0; i < 300; i++)
        o += (size_t)snprintf(buf + o, cap - o, "zz%03d: 1\n", i);
    ta_diag_list d;
    ta_diag_init(&d);
    ta_rules r;
    assert_int_equal(ta_rules_parse("many.yaml", buf, o, &r, &d), TA_ERR_INPUT);
    free(buf);
    assert_int_equal(d.count, 201);
    assert_non_null(strstr(d.items[200].message, "more errors not shown"));
    ta_diag_free(&d);
}

/* libfyaml must not print: a syntax error leaves stderr empty. */
static void test_quiet(void **state)
{
    (void)state;
    FILE *tmp = tmpfile();
    assert_non_null(tmp);
    fflush(stderr);
    int saved = dup(fileno(stderr));
    assert_true(saved >= 0);
    dup2(fileno(tmp), fileno(stderr));
    ta_diag_list d;
    ta_diag_init(&d);
    ta_track t;
    const char *bad = "name: x\nturns: [1, 2\n";
    ta_status st = ta_track_parse("q.yaml", bad, strlen(bad), &t, &d);
    fflush(stderr);
    dup2(saved, fileno(stderr));
    close(saved);
    fseek(tmp, 0, SEEK_END);
    long size = ftell(tmp);
    fclose(tmp);
    assert_int_equal(st, TA_ERR_INPUT);
    assert_int_equal(size, 0);
    assert_true(d.count >= 1);
    assert_true(d.items[0].line > 0);
    ta_diag_free(&d);
}

/* ---- the centreline ----------------------------------------------------------------- */

/* Oracle: the values written in the buffer; defaults as tracks/README.md gives them
 * (mass 110 kg, air density 1.2 kg/m^3, transition 0). */
static void test_centreline_values(void **state)
{
    (void)state;
    const char *y = "name: c\n"
                    "centreline:\n"
                    "  start_speed: 4.0\n"
                    "  grade: [[0.0, 2.0], [25.0, 12.0], [111.0, 12.0]]\n"
                    "  curves:\n"
                    "    - {start: 10.0, length: 32.0, radius: 17.0, direction: left, transition: 8.0}\n"
                    "    - {start: 42.0, length: 20.0, radius: 25.0, direction: right}\n"
                    "speed_model: {friction: [0.003, 0.006], drag_area: 0.09}\n"
                    "timing: [{station: 50.0, time: 6.1}, {station: 111.0, time: 10.2}]\n"
                    "turns:\n"
                    "  - name: '1'\n"
                    "    sections:\n"
                    "      - {id: a, turn_radius: 17, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5,\n"
                    "         station: 20.0}\n"
                    "      - {id: b, turn_radius: 17, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}\n";
    ta_track t;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_track_parse("c.yaml", y, strlen(y), &t, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    assert_true(t.has_centreline);
    const ta_centreline *c = &t.centreline;
    expect_near("start speed", "file", c->start_speed_mps, 4.0, EXACT);
    assert_int_equal(c->n_grade, 3);
    expect_near("grade station", "file", c->grade[1].station_m, 25.0, EXACT);
    expect_near("grade", "file", c->grade[1].grade_pct, 12.0, EXACT);
    assert_int_equal(c->n_curves, 2);
    expect_near("transition", "file", c->curves[0].transition_m, 8.0, EXACT);
    expect_near("transition", "default", c->curves[1].transition_m, 0.0, EXACT);
    assert_int_equal(c->curves[1].direction, TA_CURVE_RIGHT);
    expect_near("friction min", "file", t.speed_model.friction_coeff.lo, 0.003, EXACT);
    expect_near("friction max", "file", t.speed_model.friction_coeff.hi, 0.006, EXACT);
    expect_near("drag area", "file, one value", t.speed_model.drag_area_m2.hi, 0.09, EXACT);
    expect_near("mass", "default", t.speed_model.mass_kg.lo, 110.0, EXACT);
    expect_near("air density", "default", t.speed_model.air_density_kgpm3.lo, 1.2, EXACT);
    assert_int_equal(t.n_timing, 2);
    expect_near("split time", "file", t.timing[1].time_s, 10.2, EXACT);
    assert_true(t.sections[0].has_station && !t.sections[1].has_station);
    expect_near("station", "file", t.sections[0].station_m, 20.0, EXACT);
    ta_track_free(&t);
    ta_diag_free(&d);
}

/* ---- parse from a buffer = load from the file -------------------------------------------- */

static void same_track(const ta_track *a, const ta_track *b)
{
    assert_string_equal(a->file, b->file);
    assert_string_equal(a->name, b->name);
    assert_string_equal(a->state, b->state);
    assert_int_equal(a->n_sources, b->n_sources);
    for (size_t i = 0; i < a->n_sources; i++)
        assert_string_equal(a->sources[i], b->sources[i]);
    assert_int_equal(a->has_design_max, b->has_design_max);
    assert_true(a->design_max_mps == b->design_max_mps);
    assert_int_equal(a->has_measured_max, b->has_measured_max);
    assert_true(a->measured_max_mps == b->measured_max_mps);
    assert_int_equal(a->n_sections, b->n_sections);
    for (size_t i = 0; i < a->n_sections; i++) {
        const ta_section *x = &a->sections[i], *y = &b->sections[i];
        assert_string_equal(x->id, y->id);
        assert_string_equal(x->turn, y->turn);
        assert_memory_equal(&x->tol, &y->tol, sizeof x->tol);
        assert_true(x->turn_radius_m == y->turn_radius_m && x->fillet_radius_m == y->fillet_radius_m &&
                    x->slope_rad == y->slope_rad && x->in_bend == y->in_bend &&
                    x->exit_wall_height_m == y->exit_wall_height_m &&
                    x->has_exit_wall_distance == y->has_exit_wall_distance &&
                    x->exit_wall_distance_m == y->exit_wall_distance_m && x->has_speed == y->has_speed &&
                    x->speed_mps == y->speed_mps && x->line == y->line && x->col == y->col &&
                    x->has_station == y->has_station && x->station_m == y->station_m);
    }
}

static void test_parse_equals_load(void **state)
{
    (void)state;
    const char *files[] = { "tracks/whistler-2010.yaml", "tracks/whistler-2010-after.yaml" };
    for (size_t i = 0; i < 2; i++) {
        size_t len;
        char *buf = slurp(files[i], &len);
        assert_non_null(buf);
        ta_track a, b;
        assert_int_equal(ta_track_load(files[i], &a, NULL), TA_OK);
        assert_int_equal(ta_track_parse(files[i], buf, len, &b, NULL), TA_OK);
        same_track(&a, &b);
        ta_track_free(&a);
        ta_track_free(&b);
        free(buf);
    }
    const char *rfiles[] = { "rules/containment.yaml", "rules/fibt-2007.yaml" };
    for (size_t i = 0; i < 2; i++) {
        size_t len;
        char *buf = slurp(rfiles[i], &len);
        assert_non_null(buf);
        ta_rules a, b;
        assert_int_equal(ta_rules_load(rfiles[i], &a, NULL), TA_OK);
        assert_int_equal(ta_rules_parse(rfiles[i], buf, len, &b, NULL), TA_OK);
        assert_string_equal(a.file, b.file);
        assert_string_equal(a.name, b.name);
        assert_string_equal(a.description, b.description);
        assert_true(a.speed_basis == b.speed_basis && a.speed_factor == b.speed_factor &&
                    a.angle_min_deg == b.angle_min_deg && a.angle_max_deg == b.angle_max_deg &&
                    a.criterion == b.criterion && a.margin_m == b.margin_m &&
                    a.com_fraction == b.com_fraction && a.friction_coeff == b.friction_coeff &&
                    a.bend_fillets_allowed == b.bend_fillets_allowed &&
                    a.has_straight_fillet_radius == b.has_straight_fillet_radius &&
                    a.straight_fillet_radius_m == b.straight_fillet_radius_m &&
                    a.straight_fillet_tolerance_m == b.straight_fillet_tolerance_m);
        assert_memory_equal(&a.min_tol, &b.min_tol, sizeof a.min_tol);
        ta_rules_free(&a);
        ta_rules_free(&b);
        free(buf);
    }

    /* and the diagnostics of a bad file are the same too */
    const char *bad = BAD_DIR "/track-many-errors.yaml";
    size_t len;
    char *buf = slurp(bad, &len);
    assert_non_null(buf);
    ta_diag_list d1, d2;
    ta_diag_init(&d1);
    ta_diag_init(&d2);
    ta_track t;
    assert_int_equal(ta_track_load(bad, &t, &d1), TA_ERR_INPUT);
    assert_int_equal(ta_track_parse(bad, buf, len, &t, &d2), TA_ERR_INPUT);
    char *o1 = render(&d1), *o2 = render(&d2);
    assert_string_equal(o1, o2);
    free(o1);
    free(o2);
    free(buf);
    ta_diag_free(&d1);
    ta_diag_free(&d2);
}

/* ---- defaults and small cases ------------------------------------------------------------ */

static void test_tolerance_defaults(void **state)
{
    (void)state;
    const char *y =
        "name: t\n"
        "default_tolerances: {fillet_radius: 0.025, slope: 0.01}\n"
        "turns:\n"
        "  - name: 16\n"
        "    sections:\n"
        "      - {id: a, turn_radius: 38, fillet_radius: 0.125, in_bend: true, exit_wall_height: 1,\n"
        "         tolerances: {slope: 0.02, turn_radius: 1}}\n"
        "      - {id: b, turn_radius: 40, fillet_radius: 0, in_bend: false, exit_wall_height: 1}\n";
    ta_track t;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_track_parse("inline.yaml", y, strlen(y), &t, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    assert_int_equal(t.n_sections, 2);
    assert_string_equal(t.sections[0].turn, "16");   /* an unquoted number is a name too */
    assert_string_equal(t.state, "");
    assert_int_equal(t.n_sources, 0);
    assert_false(t.has_design_max);
    expect_near("tol r a", "default", t.sections[0].tol.fillet_radius_m, 0.025, EXACT);
    expect_near("tol slope a", "own", t.sections[0].tol.slope_rad, 0.02, EXACT);
    expect_near("tol R a", "own", t.sections[0].tol.turn_radius_m, 1.0, EXACT);
    expect_near("tol h a", "none", t.sections[0].tol.exit_wall_height_m, 0.0, EXACT);
    expect_near("tol r b", "default, fillet 0 exempt", t.sections[1].tol.fillet_radius_m, 0.025, EXACT);
    expect_near("slope b", "default 0", t.sections[1].slope_rad, 0.0, EXACT);
    assert_false(t.sections[1].has_speed);
    assert_false(t.sections[1].has_exit_wall_distance);
    assert_int_equal(t.sections[0].line, 6);
    assert_int_equal(t.sections[0].col, 9);
    ta_track_free(&t);
    ta_diag_free(&d);
}

static void test_rules_defaults(void **state)
{
    (void)state;
    const char *y =
        "name: minimal\n"
        "speed: {basis: section}\n"
        "entry_angle_deg: {min: 5, max: 5}\n"
        "containment: {criterion: zenith}\n"
        "fillets: {bend_inside_fillets: allowed}\n"
        "min_tolerances: {fillet_radius: 0.025}\n";
    ta_rules r;
    assert_int_equal(ta_rules_parse("inline.yaml", y, strlen(y), &r, NULL), TA_OK);
    assert_int_equal(r.speed_basis, TA_SPEED_SECTION);
    expect_near("factor", "default", r.speed_factor, 1.0, EXACT);
    expect_near("margin", "default", r.margin_m, 0.0, EXACT);
    expect_near("com_fraction", "default", r.com_fraction, 1.0, EXACT);
    expect_near("friction", "default", r.friction_coeff, 0.0, EXACT);
    expect_near("min tol r", "file", r.min_tol.fillet_radius_m, 0.025, EXACT);
    expect_near("min tol R", "default", r.min_tol.turn_radius_m, 0.0, EXACT);
    assert_string_equal(r.description, "");
    ta_rules_free(&r);
}

/* The steered sled's inputs (doc/physics.md section 11): the rules' ride.model,
 * ride.driver (unset keys: section 11's defaults) and ride.errors (a value or a
 * range); the track's speed_model.grip and grip_slip_speed (defaults 0.3 and 0.1). */
static void test_sled_inputs(void **state)
{
    (void)state;
    const char *y =
        "name: sled\n"
        "speed: {basis: section}\n"
        "entry_angle_deg: {min: 5, max: 5}\n"
        "containment: {criterion: zenith}\n"
        "fillets: {bend_inside_fillets: allowed}\n"
        "entry_angles: computed\n"
        "ride:\n"
        "  model: sled\n"
        "  driver: {lag_s: 0.3, line_min_inclination_deg: 12}\n"
        "  errors: {late_steer_s: [0, 0.4], heading_kick_deg: 2, offset_m: [0, 0.3]}\n";
    ta_rules r;
    assert_int_equal(ta_rules_parse("inline.yaml", y, strlen(y), &r, NULL), TA_OK);
    assert_int_equal(r.ride.model, TA_RIDE_SLED);
    expect_near("lag", "file", r.ride.driver.lag_s, 0.3, EXACT);
    expect_near("phi_0", "file", r.ride.driver.line_min_inclination_deg, 12.0, EXACT);
    expect_near("anticipation", "section 11's default", r.ride.driver.anticipation_s, 0.2, EXACT);
    expect_near("preview", "section 11's default", r.ride.driver.preview_s, 1.0, EXACT);
    expect_near("r_max", "section 11's default", r.ride.driver.yaw_rate_max_rad_s, 1.0, EXACT);
    expect_near("late steer max", "file", r.ride.late_steer_s.hi, 0.4, EXACT);
    expect_near("kick", "file (a value)", r.ride.heading_kick_deg.lo, 2.0, EXACT);
    expect_near("kick", "file (a value)", r.ride.heading_kick_deg.hi, 2.0, EXACT);
    expect_near("offset max", "file", r.ride.offset_m.hi, 0.3, EXACT);
    ta_rules_free(&r);
    const char *m = "name: minimal\n"
                    "speed: {basis: section}\n"
                    "entry_angle_deg: {min: 5, max: 5}\n"
                    "containment: {criterion: zenith}\n"
                    "fillets: {bend_inside_fillets: allowed}\n";
    assert_int_equal(ta_rules_parse("inline.yaml", m, strlen(m), &r, NULL), TA_OK);
    assert_int_equal(r.ride.model, TA_RIDE_POINT_MASS);
    expect_near("lag", "section 11's default", r.ride.driver.lag_s, 0.2, EXACT);
    expect_near("late steer", "none", r.ride.late_steer_s.hi, 0.0, EXACT);
    ta_rules_free(&r);

    const char *t = "name: grip\n"
                    "centreline:\n"
                    "  start_speed: 4.0\n"
                    "  grade: [[0.0, 2.0], [100.0, 12.0]]\n"
                    "speed_model: {friction: 0.004, drag_area: 0.1, grip: [0.3, 0.5], grip_slip_speed: 0.2}\n"
                    "turns: [{name: '1', sections: [{id: a, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, "
                    "exit_wall_height: 1.5}]}]\n";
    ta_track tr;
    assert_int_equal(ta_track_parse("inline.yaml", t, strlen(t), &tr, NULL), TA_OK);
    expect_near("grip min", "file", tr.grip.lo, 0.3, EXACT);
    expect_near("grip max", "file", tr.grip.hi, 0.5, EXACT);
    expect_near("v_c", "file", tr.grip_slip_speed_mps, 0.2, EXACT);
    ta_track_free(&tr);
    const char *t2 = "name: grip\n"
                     "centreline:\n"
                     "  start_speed: 4.0\n"
                     "  grade: [[0.0, 2.0], [100.0, 12.0]]\n"
                     "speed_model: {friction: 0.004, drag_area: 0.1}\n"
                     "turns: [{name: '1', sections: [{id: a, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, "
                     "exit_wall_height: 1.5}]}]\n";
    assert_int_equal(ta_track_parse("inline.yaml", t2, strlen(t2), &tr, NULL), TA_OK);
    expect_near("grip", "section 11's default", tr.grip.lo, 0.3, EXACT);
    expect_near("grip", "section 11's default", tr.grip.hi, 0.3, EXACT);
    expect_near("v_c", "section 11's default", tr.grip_slip_speed_mps, 0.1, EXACT);
    ta_track_free(&tr);
}

/* True when all n bytes at p are zero. */
static bool all_zero(const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++)
        if (b[i])
            return false;
    return true;
}

/* Freeing a loaded track, rule set or diagnostic list leaves it all zero, so a
 * second free (or a free of a never-loaded zeroed struct, or NULL) is safe;
 * valgrind and ASan see the memory itself. */
static void test_free_zeroed(void **state)
{
    (void)state;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_track t;
    ta_rules r;
    assert_int_equal(ta_track_load("tracks/whistler-2010.yaml", &t, &d), TA_OK);
    assert_int_equal(ta_rules_load("rules/containment.yaml", &r, &d), TA_OK);
    assert_true(t.n_sections > 0 && t.name && r.name);
    ta_track_free(&t);
    ta_rules_free(&r);
    assert_true(all_zero(&t, sizeof t));
    assert_true(all_zero(&r, sizeof r));
    ta_track_free(&t); /* twice */
    ta_rules_free(&r);
    ta_track_free(NULL);
    ta_rules_free(NULL);

    ta_diag_add(&d, "x.yaml", 1, 1, "/a", "one %d", 1);
    ta_diag_add(&d, "x.yaml", 2, 1, "/b", "two");
    assert_int_equal(d.count, 2);
    ta_diag_free(&d);
    assert_true(all_zero(&d, sizeof d));
    ta_diag_free(&d);
    ta_diag_free(NULL);
}

static void test_diag_print(void **state)
{
    (void)state;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_diag_add(&d, "tracks/x.yaml", 12, 7, "/turns/0/sections/2/fillet_radius",
                "must be >= 0 and smaller than turn_radius (got %g)", 40.0);
    ta_diag_add(&d, "tracks/x.yaml", 0, 0, "", "cannot open: %s", "No such file or directory");
    ta_diag_add(&d, "", 3, 0, "/name", "x");
    ta_diag_add(&d, NULL, 0, 5, NULL, "bare");
    ta_diag_add(&d, "f.yaml", 4, 0, "", "no column");
    for (int i = 0; i < 100; i++)   /* growth */
        ta_diag_add(&d, "f.yaml", i + 1, 1, "/p", "n %d", i);
    assert_int_equal(d.count, 105);
    char *out = render(&d);
    const char *want =
        "tracks/x.yaml:12:7: error: /turns/0/sections/2/fillet_radius: must be >= 0 and smaller than turn_radius (got 40)\n"
        "tracks/x.yaml: error: cannot open: No such file or directory\n"
        "3: error: /name: x\n"
        "error: bare\n"
        "f.yaml:4: error: no column\n"
        "f.yaml:1:1: error: /p: n 0\n";
    assert_memory_equal(out, want, strlen(want));
    free(out);
    ta_diag_free(&d);
    assert_int_equal(d.count, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_whistler_2010),
        cmocka_unit_test(test_whistler_2010_after),
        cmocka_unit_test(test_rules_containment),
        cmocka_unit_test(test_rules_fibt),
        cmocka_unit_test(test_bad_corpus),
        cmocka_unit_test(test_missing_file),
        cmocka_unit_test(test_too_large),
        cmocka_unit_test(test_too_many_sections),
        cmocka_unit_test(test_error_limit),
        cmocka_unit_test(test_quiet),
        cmocka_unit_test(test_parse_equals_load),
        cmocka_unit_test(test_centreline_values),
        cmocka_unit_test(test_tolerance_defaults),
        cmocka_unit_test(test_rules_defaults),
        cmocka_unit_test(test_sled_inputs),
        cmocka_unit_test(test_free_zeroed),
        cmocka_unit_test(test_diag_print),
    };
    return cmocka_run_group_tests_name("loaders", tests, NULL, NULL);
}
