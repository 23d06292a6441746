/*
 * test_figures.c - the data behind the report figures, and the pieces of the
 * report writers that a shell test cannot see.
 *
 * Oracles: the paper, Results (gamma = 8 deg at 39.81 m/s: h_z = 1.04 m,
 * top-of-fillet release, vertical launch speed 4.24 m/s); the audit's own
 * finding (the figures must show the audited case to 1e-6 m); geometry (a
 * top-of-fillet release sits at the fillet's height r); ta_audit_track (the
 * per-section audit gives byte-identical JSON); the 1-2-5 rule for ticks;
 * doc/physics.md section 11's tan(phi) = v^2 / (g (R + b + r sin phi)) on a
 * constant bank, solved by bisection, for the wall figure's quasi-static line,
 * and the closed-form plan heading of a clothoid curve for the plan's heading
 * ticks (src/report/ride_report.c's internal header: -Isrc/report).
 */
#include <stdlib.h>
#include <string.h>

#include "ride_report.h"
#include "ta_report.h"
#include "test_sim.h"
#include "test_util.h"

static void paper_rules(ta_rules *r)
{
    memset(r, 0, sizeof *r);
    r->file = (char *)"test";
    r->name = (char *)"test";
    r->description = (char *)"";
    r->speed_basis = TA_SPEED_SECTION;
    r->speed_factor = 1.0;
    r->angle_min_deg = 0.5;
    r->angle_max_deg = 12.0;
    r->criterion = TA_CRITERION_ZENITH;
    r->com_fraction = 1.0;
}

static ta_section paper_section(const char *id, double fillet_radius_m)
{
    ta_section s;
    memset(&s, 0, sizeof s);
    s.id = (char *)id;
    s.turn = (char *)"16";
    s.turn_radius_m = 38.0;
    s.fillet_radius_m = fillet_radius_m;
    s.in_bend = true;
    s.exit_wall_height_m = 1.0;
    s.has_speed = true;
    s.speed_mps = 39.81;
    return s;
}

static ta_track one_track(ta_section *sec, size_t n)
{
    ta_track t;
    memset(&t, 0, sizeof t);
    t.file = (char *)"t.yaml";
    t.name = (char *)"t";
    t.state = (char *)"";
    t.sections = sec;
    t.n_sections = n;
    return t;
}

static void test_paper_figures(void **state)
{
    (void)state;
    ta_rules rules;
    paper_rules(&rules);
    ta_section sec[2] = {paper_section("exit-inside", 0.125), paper_section("square", 0.0)};
    ta_track track = one_track(sec, 2);
    ta_track_audit a;
    ta_diag_list diags;
    ta_diag_init(&diags);
    assert_int_equal(ta_audit_track(sim, &track, &rules, NULL, &a, &diags), TA_OK);

    ta_section_figures fig;
    char msg[256];
    assert_int_equal(ta_section_figures_compute(sim, &rules, &a.findings[0], &fig, msg, sizeof msg), TA_OK);
    assert_true(fig.available);
    /* Fig. 6c */
    assert_true(fig.has_reference);
    expect_near("h_z at 8 deg, m", "paper, Results, gamma 8 deg: 1.04 m", fig.reference.zenith_height_m, 1.04, 0.01);
    assert_int_equal(fig.reference.event, TA_EVENT_TOP_OF_FILLET);
    assert_int_equal(fig.n_sweep, TA_FIG_SWEEP_POINTS);
    expect_near("sweep start, deg", "definition", fig.sweep[0].angle_deg, 0.0, 0.0);
    expect_near("sweep end, deg", "max(envelope max 12, critical + 2)", fig.sweep_max_deg,
                fmax(12.0, a.findings[0].critical_angle_deg + TA_FIG_PAST_CRITICAL_DEG), 1e-12);
    expect_near("last sweep angle, deg", "sweep end", fig.sweep[fig.n_sweep - 1].angle_deg, fig.sweep_max_deg, 1e-12);
    for (size_t i = 1; i < fig.n_sweep; i++)
        assert_true(fig.sweep[i].angle_deg > fig.sweep[i - 1].angle_deg);
    assert_true(fig.has_critical);
    expect_near("critical angle, deg", "paper, Fig. 6c: near 7.9 deg for a 1 m wall", fig.critical_angle_deg, 7.9, 0.1);
    expect_near("worst h_z, m", "the finding", fig.worst.zenith_height_m, a.findings[0].worst_zenith_height_m, 0.0);
    /* Fig. 4 / 5: the contact at the worst angle */
    expect_near("history angle, deg", "the finding's worst angle", fig.history_angle_deg, a.findings[0].worst_angle_deg, 0.0);
    expect_near("history h_z, m", "the audit's worst h_z", fig.history.zenith_height_m,
                a.findings[0].worst_zenith_height_m, 1e-6);
    assert_true(fig.n_samples >= TA_FIG_HISTORY_SAMPLES && fig.n_samples <= TA_FIG_HISTORY_SAMPLES + 3);
    size_t e = fig.n_samples - 1;
    /* the samples are the integrator's, the result the level-floor reduction's:
     * they agree within the integrator's accuracy target (1e-6 relative) */
    expect_rel("last sample time, ms", "the contact time, 1e-6 relative", fig.time_ms[e],
               1e3 * fig.history.contact_time_s, TA_SIM_ACCURACY_REL);
    assert_int_equal(fig.history.event, TA_EVENT_TOP_OF_FILLET);
    expect_near("fillet height, m", "quarter round: r", fig.fillet_height_m, 0.125, 1e-12);
    expect_near("release height, m", "top of fillet: r", fig.height_m[e], 0.125, 1e-6);
    expect_near("release across, m", "top of fillet: r", fig.across_m[e], 0.125, 1e-6);
    expect_near("start height, m", "entry point O on the floor", fig.height_m[0], 0.0, 1e-12);
    expect_near("normal force at O, kN", "the engine's entry value", fig.normal_force_kN[0],
                1e-3 * fig.history.normal_force_entry_N, 1e-9);
    expect_near("weight, kN", "110 kg x 9.81", fig.weight_kN, 1.0791, 1e-9);
    /* level floor: speed off the floor = world vertical speed, differences agree with the exact values */
    for (size_t i = 0; i + 1 < fig.n_samples; i++)
        expect_near("speed off the floor, m/s", "level floor: dz/dt (2nd-order differences)", fig.normal_speed_mps[i],
                    fig.vertical_speed_mps[i], 2e-3);
    expect_near("launch speed, m/s", "the engine", fig.normal_speed_mps[e], fig.history.launch_vertical_speed_mps, 0.0);
    expect_near("dz/dt at release, m/s", "the engine's launch speed (level floor)", fig.vertical_speed_mps[e],
                fig.history.launch_vertical_speed_mps, 1e-6);
    expect_near("required wall, m", "no tolerances: the finding's", fig.required_wall_over_tolerances_m,
                a.findings[0].required_wall_height_m, 0.0);
    ta_section_figures_free(&fig);

    /* square corner: no figures */
    assert_int_equal(ta_section_figures_compute(sim, &rules, &a.findings[1], &fig, msg, sizeof msg), TA_OK);
    assert_false(fig.available);
    ta_section_figures_free(&fig);

    ta_track_audit_free(&a);

    /* the paper's Fig. 4 itself: an envelope of just 8 deg puts the history there */
    rules.angle_min_deg = rules.angle_max_deg = 8.0;
    track.n_sections = 1;
    assert_int_equal(ta_audit_track(sim, &track, &rules, NULL, &a, &diags), TA_OK);
    assert_int_equal(ta_section_figures_compute(sim, &rules, &a.findings[0], &fig, msg, sizeof msg), TA_OK);
    e = fig.n_samples - 1;
    expect_near("history angle, deg", "envelope [8, 8]", fig.history_angle_deg, 8.0, 0.0);
    expect_near("vertical launch speed, m/s", "paper, Results: 4.24", fig.vertical_speed_mps[e], 4.24, 0.02);
    expect_near("contact time, ms", "paper, Results: 41 ms", fig.time_ms[e], 41.0, 1.0);
    expect_near("N at O, kN", "paper, Fig. 4: ~28 kN", fig.normal_force_kN[0], 28.0, 1.0);
    expect_near("N before release, kN", "paper, Fig. 4: ~11.5 kN", fig.normal_force_kN[e], 11.5, 0.5);
    expect_near("path length along x, m", "paper, Fig. 5: ~1.6 m of path", fig.along_m[e], 1.6, 0.1);
    ta_section_figures_free(&fig);
    ta_track_audit_free(&a);
    ta_diag_free(&diags);
}

/* Helper for test_progress_audit: the JSON of one audit. */
static char *json_of(const ta_rules *rules, const ta_track_audit *a, size_t *len)
{
    char *buf = NULL;
    FILE *mf = open_memstream(&buf, len);
    ta_audit_run run = {"test", rules, a, 1, 1.0};
    ta_write_audit_json(mf, &run);
    fclose(mf);
    return buf;
}

static void count(size_t k, size_t n, void *ctx)
{
    size_t *calls = ctx;
    (*calls)++;
    assert_int_equal(k, *calls); /* k sections done so far, one at a time */
    assert_int_equal(n, 3);
}

static void test_progress_audit(void **state)
{
    (void)state;
    ta_rules rules;
    paper_rules(&rules);
    rules.speed_basis = TA_SPEED_SECTION;
    ta_section sec[3] = {paper_section("a", 0.125), paper_section("b", 0.0), paper_section("c", 0.08)};
    sec[2].tol.speed_mps = 1.0;
    sec[2].speed_mps = 35.0;
    ta_track track = one_track(sec, 3);
    ta_diag_list diags;
    ta_diag_init(&diags);
    ta_track_audit a, b;
    size_t calls = 0, la, lb;
    assert_int_equal(ta_audit_track(sim, &track, &rules, NULL, &a, &diags), TA_OK);
    ta_audit_options opts;
    ta_audit_options_defaults(&opts);
    opts.progress = count;
    opts.progress_ctx = &calls;
    assert_int_equal(ta_audit_track(sim, &track, &rules, &opts, &b, &diags), TA_OK);
    assert_int_equal(calls, 3);
    assert_int_equal(a.n_pass, b.n_pass);
    assert_int_equal(a.n_fail, b.n_fail);
    assert_string_equal(b.findings[2].section->id, sec[2].id);   /* the judged items are copies, in order */
    char *ja = json_of(&rules, &a, &la), *jb = json_of(&rules, &b, &lb);
    assert_int_equal(la, lb);
    assert_memory_equal(ja, jb, la);
    free(ja);
    free(jb);
    ta_track_audit_free(&a);
    ta_track_audit_free(&b);

    /* missing speeds: every one is reported, before any simulation */
    sec[0].has_speed = sec[2].has_speed = false;
    long before = ta_sim_count(sim);
    assert_int_equal(ta_audit_track(sim, &track, &rules, NULL, &b, &diags), TA_ERR_INPUT);
    assert_int_equal(ta_sim_count(sim), before);
    assert_int_equal(diags.count, 2);
    assert_non_null(strstr(diags.items[0].message, "'a'"));
    assert_non_null(strstr(diags.items[1].message, "'c'"));
    assert_null(b.findings);
    ta_diag_free(&diags);
}

static void test_file_names(void **state)
{
    (void)state;
    char buf[256];
    assert_int_equal(ta_figure_file_name(buf, sizeof buf, "whistler-2010", 1, "exit-inside", TA_FIG_ZENITH), 0);
    assert_string_equal(buf, "whistler-2010-1-exit_inside-zenith.svg");
    assert_int_equal(ta_figure_file_name(buf, sizeof buf, ".hidden", 12, "<a>/../b c\xC3\xA9", TA_FIG_PATH), 0);
    assert_string_equal(buf, "_hidden-12-_a__.._b_c__-path.svg");
    assert_int_equal(ta_figure_file_name(buf, sizeof buf, "x", 3, "", TA_FIG_FORCE), 0);
    assert_string_equal(buf, "x-3-_-force.svg");
    char longid[200];
    memset(longid, 'i', sizeof longid - 1);
    longid[sizeof longid - 1] = '\0';
    assert_int_equal(ta_figure_file_name(buf, sizeof buf, "x", 3, longid, TA_FIG_VSPEED), 0);
    assert_int_equal(strlen(buf), strlen("x-3--vspeed.svg") + 40);
    assert_int_equal(ta_figure_file_name(buf, 10, "x", 3, "id", TA_FIG_VSPEED), -1);
    /* unique across tracks: track a, section b-1-c vs track a-1-b, section c */
    char other[256];
    assert_int_equal(ta_figure_file_name(buf, sizeof buf, "a", 1, "b-1-c", TA_FIG_ZENITH), 0);
    assert_int_equal(ta_figure_file_name(other, sizeof other, "a-1-b", 1, "c", TA_FIG_ZENITH), 0);
    assert_string_not_equal(buf, other);
    /* and each belongs to its own base only (stale-figure removal) */
    char prefix[64];
    assert_int_equal(ta_figure_name_prefix(prefix, sizeof prefix, "a"), 0);
    size_t pl = strlen(prefix), ol = strlen(other) - strlen(".svg");
    assert_true(strncmp(other, prefix, pl) == 0);            /* "a-1-b-1-c-zenith" starts with "a-" ... */
    assert_false(ta_figure_name_rest(other + pl, ol - pl));  /* ... but is not a's figure */
    assert_true(ta_figure_name_rest(buf + pl, strlen(buf) - strlen(".svg") - pl));

}

/* ---- the ride's figures: the quasi-static line on the walls, the heading on the plan ---- */

/* Level track: 20 m straight, a left curve of R 30 m entered and left through
 * 40 m transitions (its constant part 60-240 m), 20 m straight; floor 1.4 m,
 * the right (outer) corner an arc of 3 m under a 6 m wall all along, the left
 * a 0.1 m fillet under 1.2 m (tests/cli_ride.sh rides the same track). */
#define FB_R 30.0
#define FB_B 0.7
#define FB_RB 3.0
#define FB_WALL 6.0
typedef struct {
    ta_grade_point gr[2];
    ta_curve cv[1];
    ta_ride_cross_section xs[2];
    ta_track t;
    ta_track_audit a;
} fig_bank;

static void fig_bank_make(fig_bank *f, ta_ride_model model)
{
    memset(f, 0, sizeof *f);
    f->gr[0] = (ta_grade_point){0, 0};
    f->gr[1] = (ta_grade_point){300, 0};
    f->cv[0] = (ta_curve){20, 260, FB_R, 40, TA_CURVE_LEFT};
    f->xs[0] = (ta_ride_cross_section){0, {{0.1, 1.2}, {FB_RB, FB_WALL}}, 0, 0};
    f->xs[1] = (ta_ride_cross_section){300, {{0.1, 1.2}, {FB_RB, FB_WALL}}, 0, 0};
    f->t = one_track(NULL, 0);
    f->t.has_centreline = f->t.has_surface = true;
    f->t.centreline = (ta_centreline){20.0, f->gr, 2, f->cv, 1};
    f->t.surface = (ta_ride_surface){2 * FB_B, f->xs, 2};
    f->t.grip = (ta_param_range){0.3, 0.3};
    f->t.grip_slip_speed_mps = 0.1;
    ta_ride_start st;
    memset(&st, 0, sizeof st);
    st.speed_mps = 20.0;
    st.params = (ta_speed_params){110.0, 0.004, 0.06, 1.2, 9.81};
    st.sample_interval_m = 5.0; /* the audit's TA_RIDE_AUDIT_SAMPLE_M */
    st.model = model;
    ta_ride_sled_defaults(&st.sled);
    char msg[256] = "";
    ta_status s = ta_ride_run(&f->t.centreline, &f->t.surface, &st, &f->a.ride, msg, sizeof msg);
    if (s != TA_OK)
        print_error("ta_ride_run: %s\n", msg);
    assert_int_equal(s, TA_OK);
    assert_int_equal(f->a.ride.end, TA_RIDE_END_FINISH);
    f->a.track = &f->t;
    f->a.has_ride = true;
}

/* A track figure as text (the figure writer's own bytes). */
static char *track_figure(const ta_track_audit *a, const ta_rules *r, ta_track_fig_kind kind)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *mf = open_memstream(&buf, &len);
    assert_non_null(mf);
    assert_int_equal(ta_track_figure_svg(mf, a, r, kind, "f", 1), TA_OK);
    fclose(mf);
    return buf;
}

/* The points of the nth (0-based) <polyline> of svg into x, y (at most cap);
 * their number. */
static size_t polyline_points(const char *svg, int nth, double *x, double *y, size_t cap)
{
    const char *p = svg;
    for (int i = 0; i <= nth; i++) {
        p = strstr(p, "<polyline points=\"");
        assert_non_null(p);
        p += strlen("<polyline points=\"");
    }
    size_t n = 0;
    while (*p != '"' && n < cap) {
        char *end;
        x[n] = strtod(p, &end);
        assert_true(*end == ',');
        y[n++] = strtod(end + 1, &end);
        p = end;
        while (*p == ' ')
            p++;
    }
    return n;
}

/* Section 11's line on a level arc of radius r beside a floor of half-width b,
 * R the turn radius: tan(phi) (R + b + r sin phi) = v^2 / g, by bisection
 * (the left side rises with phi: one root). */
static double line_phi(double v, double g)
{
    double lo = 0.0, hi = 0.5 * M_PI;
    for (int i = 0; i < 200; i++) {
        double m = 0.5 * (lo + hi);
        if (tan(m) * (FB_R + FB_B + FB_RB * sin(m)) < v * v / g)
            lo = m;
        else
            hi = m;
    }
    return 0.5 * (lo + hi);
}

static void test_walls_quasi_static_line(void **state)
{
    (void)state;
    ta_rules rules;
    paper_rules(&rules);
    rules.ride.model = TA_RIDE_SLED;
    for (int k = 0; k < 2; k++) {
        fig_bank f;
        fig_bank_make(&f, k ? TA_RIDE_POINT_MASS : TA_RIDE_SLED);
        const ta_ride_result *r = &f.a.ride;
        char *svg = track_figure(&f.a, k ? NULL : &rules, TA_TRACK_FIG_WALLS);
        assert_non_null(strstr(svg, "quasi-static line at the ride&#39;s speed, on the curve&#39;s outer wall"));
        /* the polylines in series order: heights on the left and right walls, the walls, the line */
        size_t n = r->n_samples;
        double *x = malloc(5 * n * sizeof *x), *yl = x + n, *yw = yl + n, *yq = yw + n, *xx = yq + n;
        assert_non_null(x);
        assert_int_equal(polyline_points(svg, 0, xx, yl, n), n); /* left: 0 where the ride is on the right */
        assert_int_equal(polyline_points(svg, 3, xx, yw, n), n); /* the right wall: FB_WALL all along */
        assert_int_equal(polyline_points(svg, 4, x, yq, n), n);
        /* the pixel scale from two known heights in the same figure: 0 and the wall's */
        double worst = 0.0, worst_sample = 0.0;
        size_t checked = 0;
        for (size_t i = 0; i < n; i++) {
            const ta_ride_sample *s = &r->samples[i];
            if (s->station_m < 65.0 || s->station_m > 235.0 || s->lateral_m >= 0.0)
                continue; /* the constant part, a sample from each transition's end */
            const double ph = line_phi(s->speed_mps, 9.81), h = FB_RB * (1.0 - cos(ph));
            assert_true(ph > 10.0 * M_PI / 180.0); /* above phi_0: no ramp */
            const double drawn = FB_WALL * (yl[i] - yq[i]) / (yl[i] - yw[i]);
            worst = fmax(worst, fabs(drawn - h));
            worst_sample = fmax(worst_sample, fmax(fabs(s->line_ref_height_m - h),
                                                   fabs(s->line_ref_lateral_m + FB_B + FB_RB * sin(ph))));
            checked++;
        }
        printf("# %s: the line on the constant bank, %zu samples: drawn within %.3g m, the samples' %.3g m "
               "of section 11's tan(phi)\n", k ? "point mass" : "sled", checked, worst, worst_sample);
        assert_true(checked >= 30);
        /* the samples: the same equation to 1e-12 rad; the drawing: 0.01 px of a ~40 px/m axis, read back
         * against two other polylines' 0.01 px */
        expect_near("the samples' line height, m", "section 11: tan(phi) = v^2 / (g (R + b + r sin phi))",
                    worst_sample, 0.0, 1e-9);
        expect_near("the drawn line height, m", "section 11's tan(phi), read off the figure's own 0 and wall",
                    worst, 0.0, 1e-3);
        free(x);
        free(svg);
        ta_ride_result_free(&f.a.ride);
    }
}

#define TICK_EVERY_M 10.0  /* ride_report.c's PLAN_HEADING_EVERY_M, PLAN_HEADING_MIN_DEG, PLAN_LATERAL_SCALE */
#define TICK_MIN_DEG 1.0
#define TICK_SCALE 20.0

/* The plan heading of the centreline of fig_bank at s, closed form: 0 on the
 * first straight, s^2 / (2 T R) into the transition, then 1/R. */
static double fig_bank_psi(double s)
{
    const double a = 20.0, T = 40.0, c = a + 260.0 - T;
    if (s <= a)
        return 0.0;
    if (s <= a + T)
        return (s - a) * (s - a) / (2.0 * T * FB_R);
    if (s <= c)
        return T / (2.0 * FB_R) + (s - a - T) / FB_R;
    double d = fmin(s, c + T) - c;
    return T / (2.0 * FB_R) + (c - a - T) / FB_R + (d - d * d / (2.0 * T)) / FB_R;
}

static void test_plan_heading_ticks(void **state)
{
    (void)state;
    ta_rules rules;
    paper_rules(&rules);
    rules.ride.model = TA_RIDE_SLED;
    fig_bank f;
    fig_bank_make(&f, TA_RIDE_SLED);
    const ta_ride_result *r = &f.a.ride;
    char *svg = track_figure(&f.a, &rules, TA_TRACK_FIG_PLAN);
    assert_non_null(strstr(svg, "runners&#39; heading &gt; 1 deg off the track"));
    /* the ticks expected: the samples a tick spacing apart with |heading| over the threshold */
    size_t n_exp = 0, n_below = 0, idx[256];
    double last = -INFINITY;
    for (size_t i = 0; i < r->n_samples; i++) {
        const ta_ride_sample *s = &r->samples[i];
        if (fabs(s->heading_deg) <= TICK_MIN_DEG)
            n_below++;
        if (s->station_m >= last + TICK_EVERY_M && fabs(s->heading_deg) > TICK_MIN_DEG) {
            last = s->station_m;
            assert_true(n_exp < 256);
            idx[n_exp++] = i;
        }
    }
    /* the threshold matters here: the sled steers into and out of the curve (2-4 deg), on the bank it holds
     * the line (under 0.1 deg) */
    assert_true(n_exp >= 2 && n_below >= 20);
    /* the drawn ticks: the path of "M x,yLx,y" strokes (the only one in the tick's colour without a fill) */
    const char *p = strstr(svg, "<path d=\"M");
    size_t n_drawn = 0;
    double worst = 0.0;
    for (; p; p = strstr(p + 1, "<path d=\"M")) {
        const char *close = strchr(p, '>'), *colour = strstr(p, "stroke=\"#CC79A7\""), *fill = strstr(p, "fill");
        if (!colour || colour > close || (fill && fill < close))
            continue;
        const char *q = p + strlen("<path d=\"");
        while (*q == 'M' || *q == ' ') {
            q += *q == ' ' ? 2 : 1;
            char *end;
            double x1 = strtod(q, &end), y1 = strtod(end + 1, &end);
            assert_true(*end == 'L');
            double x2 = strtod(end + 1, &end), y2 = strtod(end + 1, &end);
            q = end;
            assert_true(n_drawn < n_exp);
            const ta_ride_sample *s = &r->samples[idx[n_drawn++]];
            /* equal aspect: angles as drawn, y down */
            double drawn = atan2(-(y2 - y1), x2 - x1);
            double want = fig_bank_psi(s->station_m) + atan(TICK_SCALE * tan(s->heading_deg * M_PI / 180.0));
            worst = fmax(worst, fabs(remainder(drawn - want, 2.0 * M_PI)));
        }
        break;
    }
    printf("# plan: %zu heading ticks drawn of %zu expected (%zu samples within 1 deg), angles within %.3g rad\n",
           n_drawn, n_exp, n_below, worst);
    assert_int_equal(n_drawn, n_exp);
    /* a tick of ~20 px written to 0.01 px: 1e-3 rad; the plan's heading interpolated on 0.5 m steps: 1e-5 */
    expect_near("tick angle against the track's, rad", "closed-form plan heading + atan(20 tan(heading))", worst,
                0.0, 3e-3);
    free(svg);
    /* the point mass has no runners: no ticks, nor their legend */
    ta_ride_result_free(&f.a.ride);
    fig_bank_make(&f, TA_RIDE_POINT_MASS);
    svg = track_figure(&f.a, NULL, TA_TRACK_FIG_PLAN);
    assert_null(strstr(svg, "runners&#39; heading"));
    assert_null(strstr(svg, "stroke=\"#CC79A7\" stroke-width=\"2.0\"/>"));
    free(svg);
    ta_ride_result_free(&f.a.ride);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_paper_figures),
        cmocka_unit_test(test_progress_audit),
        cmocka_unit_test(test_file_names),
        cmocka_unit_test(test_walls_quasi_static_line),
        cmocka_unit_test(test_plan_heading_ticks),
    };
    return cmocka_run_group_tests_name("figures", tests, sim_setup, sim_teardown);
}
