/*
 * test_profile.c - measured cross-sections (issue 12, doc/physics.md section 8).
 *
 * Oracles, each named in its assertions:
 *   - the torus / helical tube (the existing engine): the quarter circle given
 *     to the sweep as an exact curve must be the torus frame for frame, and
 *     given as points (spline) must reproduce its simulations across regimes
 *     and on a slope, to the accuracy stated at each spacing;
 *   - the closed form of doc/physics.md section 7 for profiles whose tangent turns
 *     vertical: h_z = s0^2 (1 - R_O^2 cos^2 gamma / R_w^2) / (2 g);
 *   - energy (always) and angular momentum about the turn axis (level floor);
 *   - the closed-form torus reduction (doc/physics.md section 4) at the end of a
 *     truncated circle (end_of_profile);
 *   - the fit against the known circle of seeded synthetic surveys (coverage
 *     of the 2-standard-error interval, standard error vs observed scatter);
 *   - a quarter ellipse as an exact parametric curve against the spline of its
 *     points.
 */
#include <stdlib.h>
#include <string.h>

#include "ta_audit.h"
#include "ta_model.h"
#include "ta_profile.h"
#include "ta_sim.h"
#include "test_util.h"

/* sim: the engine's defaults (what the audit uses); tight: accuracy 1e-9 for
 * the identities (closed form, reduction), so that they test the surface and
 * not the solver's tolerance.  At the defaults (accuracy 1e-6 on the torus)
 * the spline's knots cost accuracy: h_z within 1.3e-4 of the tight value at
 * 12 deg, 42.78 m/s (measured; the audit's margins are centimetres). */
static ta_sim *sim, *tight;
/* The defaults' tolerances set by hand (accuracy_rel 0), so that every shape
 * runs at them: the engine otherwise runs a swept profile at a tighter rtol
 * (ta_shape.tol_scale), and the exact circle swept would no longer be the
 * torus run for run. */
static ta_sim *same;

static int setup(void **state)
{
    (void)state;
    char msg[256];
    ta_sim_settings st;
    ta_sim_settings_defaults(&st);
    ta_sim_settings_for_accuracy(&st, 1e-9);
    ta_sim_create(NULL, &sim, msg, sizeof msg);
    ta_sim_create(&st, &tight, msg, sizeof msg);
    ta_sim_settings_defaults(&st);
    st.accuracy_rel = 0.0;
    ta_sim_create(&st, &same, msg, sizeof msg);
    return sim && tight && same ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    ta_sim_free(sim);
    ta_sim_free(tight);
    ta_sim_free(same);
    return 0;
}

/* ------------------------------------------------------------ curves */

/* Quarter ellipse of depth a (across) and height b, parametrised by the angle
 * t in [0, pi/2], continued by a vertical wall (speed b) up to t_end and,
 * for t < 0, by the floor.  a = b is the quarter circle in the torus's own
 * parametrisation. */
typedef struct {
    double a, b;
} ellipse;

static void ellipse_eval(const void *ctx, double t, double yz[6])
{
    const ellipse *e = ctx;
    if (t < 0.0) { /* the floor before the toe */
        yz[0] = e->a * t;
        yz[1] = e->a;
        yz[2] = yz[3] = yz[4] = yz[5] = 0.0;
    } else if (t <= M_PI / 2) {
        yz[0] = e->a * sin(t);
        yz[1] = e->a * cos(t);
        yz[2] = -e->a * sin(t);
        yz[3] = e->b * (1.0 - cos(t));
        yz[4] = e->b * sin(t);
        yz[5] = e->b * cos(t);
    } else {
        yz[0] = e->a;
        yz[1] = 0.0;
        yz[2] = 0.0;
        yz[3] = e->b + e->b * (t - M_PI / 2);
        yz[4] = e->b;
        yz[5] = 0.0;
    }
}

static ta_section_curve ellipse_curve(const ellipse *e, double t_end)
{
    ta_section_curve c;
    memset(&c, 0, sizeof c);
    c.eval = ellipse_eval;
    c.ctx = e;
    c.t_origin = 0.0;
    c.t_end = t_end;
    c.corner_y_m = e->a;
    c.corner_z_m = 0.0;
    c.ref_radius_m = sqrt(e->a * e->b);
    c.floor_dir[0] = 1.0;
    c.t_top = ta_section_curve_find_top(&c);
    return c;
}

static void surface_of(const ta_section_curve *c, double R0, double slope, ta_surface *s)
{
    double p[TA_SHAPE_MAX_PARAMS] = {R0, c->ref_radius_m, slope, 0.0};
    char msg[256];
    if (ta_surface_build(&ta_shape_swept, c, p, s, msg, sizeof msg) != TA_OK) {
        print_error("swept surface: %s\n", msg);
        fail();
    }
}

/* Points of floor (0.3 m), quarter ellipse and 1 m of wall, about h apart,
 * with Gaussian noise of standard deviation sd: Box-Muller on splitmix64 (a
 * plain LCG's consecutive outputs are correlated enough to make neighbouring
 * points' noise dependent, which the fit's standard error rightly does not
 * allow for). */
static unsigned long long rng_state;
static double uniform01(void)
{
    unsigned long long z = (rng_state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return ((z >> 11) + 0.5) / 9007199254740992.0;
}
static double gauss(void)
{
    return sqrt(-2.0 * log(uniform01())) * cos(2.0 * M_PI * uniform01());
}

static size_t sample_points(double a, double b, double h, double sd, double *y, double *z, size_t cap)
{
    size_t n = 0;
    int nf = (int)lround(0.3 / h);
    for (int i = nf; i > 0 && n < cap; i--, n++) {
        y[n] = -h * i + sd * gauss();
        z[n] = sd * gauss();
    }
    /* ellipse: angle steps giving chords of about h */
    double len = 0.0;
    for (int i = 0; i < 1000; i++) {
        double t0 = M_PI / 2 * i / 1000, t1 = M_PI / 2 * (i + 1) / 1000;
        len += hypot(a * (sin(t1) - sin(t0)), b * (cos(t0) - cos(t1)));
    }
    int m = (int)ceil(len / h);
    double acc = 0.0, t = 0.0;
    for (int k = 0; k <= m && n < cap; k++) {
        double target = len * k / m;
        while (acc < target - 1e-15 && t < M_PI / 2) {
            double dt = M_PI / 2 / 20000, t1 = fmin(t + dt, M_PI / 2);
            acc += hypot(a * (sin(t1) - sin(t)), b * (cos(t) - cos(t1)));
            t = t1;
        }
        if (k == m)
            t = M_PI / 2;
        y[n] = a * sin(t) + sd * gauss();
        z[n] = b * (1.0 - cos(t)) + sd * gauss();
        n++;
    }
    int nw = (int)ceil(1.0 / h);
    for (int i = 1; i <= nw && n < cap; i++, n++) {
        y[n] = a + sd * gauss();
        z[n] = b + 1.0 * i / nw + sd * gauss();
    }
    return n;
}

#define CAP 4000

static ta_profile *profile_of(double a, double b, double h, double sd, unsigned long long seed)
{
    static double y[CAP], z[CAP];
    rng_state = seed;
    size_t n = sample_points(a, b, h, sd, y, z, CAP);
    ta_profile *p = NULL;
    char msg[256];
    if (ta_profile_create(y, z, n, &p, msg, sizeof msg) != TA_OK) {
        print_error("profile: %s\n", msg);
        fail();
    }
    return p;
}

static ta_sim_result run_with(ta_sim *engine, const ta_surface *s, double speed, double angle_deg)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    in.surface = *s;
    in.speed_mps = speed;
    in.entry_angle_rad = angle_deg * DEG;
    ta_sim_result r;
    if (ta_sim_run(engine, &in, &r, 0.0, NULL, NULL) != TA_OK) {
        print_error("simulation at %g deg: %s\n", angle_deg, ta_sim_error(engine));
        fail();
    }
    return r;
}

static ta_sim_result run(const ta_surface *s, double speed, double angle_deg)
{
    return run_with(sim, s, speed, angle_deg);
}

/* ----------------------------------------------------------- the tests */

/* Section 8's self-check: y = r sin v, z = r (1 - cos v), y_O = 0 swept is
 * exactly the torus (level floor) and the helical tube (slope). */
static void test_exact_circle_is_torus(void **state)
{
    (void)state;
    const double slopes[] = {0.0, 0.1};
    for (size_t k = 0; k < 2; k++) {
        ellipse e = {0.125, 0.125};
        ta_section_curve c = ellipse_curve(&e, M_PI / 2 + 4.0);
        expect_near("top of the exact circle", "v = pi/2 (tangent vertical)", c.t_top, M_PI / 2, 1e-12);
        ta_surface sw, tor;
        surface_of(&c, 38.0, slopes[k], &sw);
        ta_surface_for_slope(&tor, 38.0, 0.125, slopes[k]);
        const double us[] = {0.0, 0.05, -0.2}, vs[] = {0.0, 0.4, 1.2, 1.5};
        for (size_t i = 0; i < 3; i++)
            for (size_t j = 0; j < 4; j++) {
                ta_surface_frame a, b;
                sw.eval(&sw, us[i], vs[j], &a);
                tor.eval(&tor, us[i], vs[j], &b);
                const double *pa[7] = {a.r, a.r_u, a.r_v, a.r_uu, a.r_uv, a.r_vv, a.n};
                const double *pb[7] = {b.r, b.r_u, b.r_v, b.r_uu, b.r_uv, b.r_vv, b.n};
                for (int m = 0; m < 7; m++)
                    for (int d = 0; d < 3; d++)
                        expect_near("frame component", "torus / helical tube frame, rounding only (1e-12 R)",
                                    pa[m][d], pb[m][d], 1e-12 * 38.0);
            }
        const double angles[] = {2.0, 4.0, 8.0, 10.0};
        for (size_t i = 0; i < 4; i++) {
            ta_sim_result a = run_with(same, &sw, 39.81, angles[i]), b = run_with(same, &tor, 39.81, angles[i]);
            assert_int_equal(a.event, b.event);
            expect_near("h_z m", "torus engine, same surface: solver and event tolerance 1e-6 m", a.zenith_height_m,
                        b.zenith_height_m, 1e-6);
            expect_near("contact time s", "torus engine: 1e-8 s", a.contact_time_s, b.contact_time_s, 1e-8);
        }
    }
}

/* The quarter circle as points: the spline's simulations against the torus.
 * Stated accuracy at 5 mm spacing (measured, see the note in tracks/README.md):
 * releases at the top (and just before it, where the C2 curve rounds the join
 * of fillet and wall): h_z within 0.2 %; contact lost on the fillet: within
 * 2.5 %; back on the floor: the same event, contact time within 0.1 %. */
static void test_points_reproduce_torus(void **state)
{
    (void)state;
    ta_profile *p = profile_of(0.125, 0.125, 0.005, 0.0, 1);
    const ta_profile_fit *f = ta_profile_get_fit(p);
    expect_near("fitted r of exact points", "the circle they were drawn from, 1e-6 m", f->fillet_radius_m, 0.125, 1e-6);
    expect_near("noise of exact points", "0: they are exact (1e-9 m)", ta_profile_noise_m(p), 0.0, 1e-9);
    const double slopes[] = {0.0, 0.1};
    const double angles[] = {1.5, 2.0, 4.0, 5.0, 8.0, 10.0};
    for (size_t k = 0; k < 2; k++) {
        ta_surface sp, tor;
        char msg[256];
        assert_int_equal(ta_profile_surface(p, 38.0, slopes[k], &sp, msg, sizeof msg), TA_OK);
        ta_surface_for_slope(&tor, 38.0, 0.125, slopes[k]);
        for (size_t i = 0; i < 6; i++) {
            ta_sim_result a = run(&sp, 39.81, angles[i]), b = run(&tor, 39.81, angles[i]);
            print_message("slope %.1f, %4.1f deg: spline %-17s h_z %.5f m, torus %-17s %.5f m\n", slopes[k],
                          angles[i], ta_event_name(a.event), a.zenith_height_m, ta_event_name(b.event),
                          b.zenith_height_m);
            if (b.event == TA_EVENT_RETURNED_TO_FLOOR) {
                assert_int_equal(a.event, TA_EVENT_RETURNED_TO_FLOOR);
                expect_rel("contact time", "torus, 0.1 %", a.contact_time_s, b.contact_time_s, 1e-3);
            } else if (b.event == TA_EVENT_TOP_OF_FILLET) {
                assert_true(a.event == TA_EVENT_TOP_OF_FILLET || a.event == TA_EVENT_CONTACT_LOST);
                expect_rel("h_z", "torus, top of fillet: 0.2 %", a.zenith_height_m, b.zenith_height_m, 2e-3);
            } else {
                assert_int_equal(a.event, TA_EVENT_CONTACT_LOST);
                expect_rel("h_z", "torus, contact lost: 2.5 %", a.zenith_height_m, b.zenith_height_m, 2.5e-2);
            }
            expect_near("energy drift", "conservation, 1e-6 (as tests/test_invariants.c)", a.energy_drift_rel, 0.0, 1e-6);
            if (slopes[k] == 0.0)
                expect_near("angular momentum drift", "conservation on a level floor, 1e-6",
                            a.angular_momentum_drift_rel, 0.0, 1e-6);
        }
    }
    ta_profile_free(p);
}

/* Section 7's closed form for profiles whose tangent turns vertical, on a level
 * floor, with the runner reaching the top: h_z = s0^2 (1 - R_O^2 cos^2 g / R_w^2)/(2 g). */
static void test_closed_form_top(void **state)
{
    (void)state;
    const ellipse shapes[] = {{0.125, 0.125}, {0.30, 0.15}, {0.10, 0.30}, {0.5, 0.1}};
    int exact_tops = 0, spline_tops = 0;
    for (size_t k = 0; k < 4; k++) {
        ta_section_curve c = ellipse_curve(&shapes[k], M_PI / 2 + 3.0);
        ta_surface s;
        surface_of(&c, 38.0, 0.0, &s);
        const double R_O = 38.0, R_w = 38.0 - shapes[k].a, s0 = 42.78;
        for (double g = 10.0; g <= 14.0; g += 2.0) {
            ta_sim_result r = run_with(tight, &s, s0, g);
            if (r.event != TA_EVENT_TOP_OF_FILLET)
                continue;
            exact_tops++;
            double cg = cos(g * DEG);
            double hz = s0 * s0 * (1.0 - R_O * R_O * cg * cg / (R_w * R_w)) / (2.0 * TA_GRAVITY_MPS2);
            expect_rel("h_z, exact ellipse", "doc/physics.md 7 closed form, 1e-7", r.zenith_height_m, hz, 1e-7);
            expect_near("energy drift", "conservation, 1e-6", r.energy_drift_rel, 0.0, 1e-6);
            expect_near("angular momentum drift", "conservation, level floor, 1e-6", r.angular_momentum_drift_rel,
                        0.0, 1e-6);
        }
        /* the same from points: R_O and R_w from the spline's own entry point and
         * top.  Not for the 5:1 ramp: its tangent turns so slowly (curvature
         * 0.4 /m at the toe) that where it leaves the floor is a matter of
         * centimetres, and the floor line fitted before it tilts */
        if (shapes[k].a / shapes[k].b > 4.0)
            continue;
        ta_profile *p = profile_of(shapes[k].a, shapes[k].b, 0.005, 0.0, 2);
        ta_surface sp;
        char msg[256];
        assert_int_equal(ta_profile_surface(p, 38.0, 0.0, &sp, msg, sizeof msg), TA_OK);
        const ta_section_curve *pc = ta_profile_curve(p);
        double yO[6], yT[6];
        pc->eval(pc->ctx, pc->t_origin, yO);
        pc->eval(pc->ctx, pc->t_top, yT);
        int tops = 0;
        for (double g = 10.0; g <= 14.0; g += 2.0) {
            ta_sim_result r = run_with(tight, &sp, s0, g);
            if (r.event != TA_EVENT_TOP_OF_FILLET)
                continue;
            tops++;
            double ro = 38.0 - yO[0], rw = 38.0 - yT[0], cg = cos(g * DEG);
            double hz = s0 * s0 * (1.0 - ro * ro * cg * cg / (rw * rw)) / (2.0 * TA_GRAVITY_MPS2);
            expect_rel("h_z, spline", "doc/physics.md 7 closed form with the spline's R_O, R_w, 1e-6 (floor line fitted "
                       "to the points)", r.zenith_height_m, hz, 1e-6);
            expect_near("energy drift", "conservation, 1e-6", r.energy_drift_rel, 0.0, 1e-6);
        }
        print_message("ellipse a %.3f b %.3f: spline reached the top at %d of 3 angles\n", shapes[k].a, shapes[k].b,
                      tops);
        spline_tops += tops;
        ta_profile_free(p);
    }
    assert_true(exact_tops >= 6 && spline_tops >= 6); /* the closed form was really exercised */
}

/* A circle cut off at 60 deg: the runner reaches the last point still in
 * contact (end_of_profile); the torus reduction (doc/physics.md 4) gives the state
 * there: h_z = r (1 - cos v_end) + sin^2 v_end F(v_end) / (2 g). */
static void test_end_of_profile(void **state)
{
    (void)state;
    ellipse e = {0.125, 0.125};
    const double v_end = 60.0 * DEG, R = 38.0, r = 0.125, s0 = 39.81, g = TA_GRAVITY_MPS2;
    ta_section_curve c = ellipse_curve(&e, v_end);
    assert_true(c.t_top > c.t_end); /* no vertical tangent before the end */
    ta_surface s;
    surface_of(&c, R, 0.0, &s);
    ta_sim_result res = run_with(tight, &s, s0, 10.0);
    assert_int_equal(res.event, TA_EVENT_END_OF_SURFACE);
    assert_string_equal(ta_event_name(res.event), "end_of_profile");
    double L = R * s0 * cos(10.0 * DEG), rho = R - r * sin(v_end);
    double F = s0 * s0 - 2.0 * g * r * (1.0 - cos(v_end)) - L * L / (rho * rho);
    double hz = r * (1.0 - cos(v_end)) + sin(v_end) * sin(v_end) * F / (2.0 * g);
    expect_rel("h_z at the end of the profile", "torus reduction, doc/physics.md 4: 1e-7", res.zenith_height_m, hz, 1e-7);
    expect_near("release latitude", "the tangent's angle at the end: 60 deg, 1e-9", res.release_latitude_rad, v_end,
                1e-9);
}

/* Fit: 200 seeded surveys of a 0.125 m circle with floor and wall, 1 cm
 * spacing, 1 mm Gaussian noise.  Oracle: the known radius. */
static void test_fit_coverage(void **state)
{
    (void)state;
    static double y[CAP], z[CAP];
    enum { TRIALS = 200 };
    int inside = 0;
    double sum = 0.0, sum2 = 0.0, se_sum = 0.0;
    for (int k = 0; k < TRIALS; k++) {
        rng_state = 1000 + (unsigned long long)k;
        size_t n = sample_points(0.125, 0.125, 0.01, 0.001, y, z, CAP);
        ta_profile_fit f;
        char msg[256];
        assert_int_equal(ta_profile_fit_points(y, z, n, &f, msg, sizeof msg), TA_OK);
        double d = f.fillet_radius_m - 0.125;
        if (fabs(d) <= 2.0 * f.fillet_radius_stderr_m)
            inside++;
        sum += f.fillet_radius_m;
        sum2 += f.fillet_radius_m * f.fillet_radius_m;
        se_sum += f.fillet_radius_stderr_m;
    }
    double mean = sum / TRIALS, sd = sqrt((sum2 - TRIALS * mean * mean) / (TRIALS - 1)), se = se_sum / TRIALS;
    print_message("fit: %d of %d within 2 stderr; observed sd %.6f m, mean stderr %.6f m, mean r %.6f m\n", inside,
                  TRIALS, sd, se, mean);
    assert_true(inside >= 190); /* at least 95 % */
    expect_rel("mean standard error", "observed scatter of 200 fits, 20 %", se, sd, 0.20);
    expect_near("mean fitted radius", "the true 0.125 m, within 4 sd of the mean", mean, 0.125, 4.0 * sd / sqrt(TRIALS));
}

/* The quarter ellipse as an exact curve against the spline of its points
 * (5 mm spacing, exact points), with the exact curve started at the spline's
 * entry point so both runners meet the same fillet at the same place. */
static void test_ellipse_exact_vs_spline(void **state)
{
    (void)state;
    const ellipse shapes[] = {{0.30, 0.15}, {0.10, 0.30}};
    for (size_t k = 0; k < 2; k++) {
        ta_profile *p = profile_of(shapes[k].a, shapes[k].b, 0.005, 0.0, 3);
        const ta_section_curve *pc = ta_profile_curve(p);
        double yO[6];
        pc->eval(pc->ctx, pc->t_origin, yO);
        ta_section_curve c = ellipse_curve(&shapes[k], M_PI / 2 + 3.0);
        /* start the exact curve where the spline starts (on the floor or on the ellipse) */
        c.t_origin = yO[0] < 0.0 ? yO[0] / shapes[k].a : asin(fmin(yO[0] / shapes[k].a, 1.0));
        c.t_top = ta_section_curve_find_top(&c);
        ta_surface ex, sp;
        surface_of(&c, 38.0, 0.0, &ex);
        char msg[256];
        assert_int_equal(ta_profile_surface(p, 38.0, 0.0, &sp, msg, sizeof msg), TA_OK);
        expect_near("entry plan radius", "same R_O for both, 1e-6 m", sp.turn_radius_m, ex.turn_radius_m, 1e-6);
        const double angles[] = {3.0, 6.0, 9.0, 12.0};
        for (size_t i = 0; i < 4; i++) {
            ta_sim_result a = run(&sp, 39.81, angles[i]), b = run(&ex, 39.81, angles[i]);
            print_message("ellipse a %.2f b %.2f, %4.1f deg: spline %-17s h_z %.5f m, exact %-17s %.5f m\n",
                          shapes[k].a, shapes[k].b, angles[i], ta_event_name(a.event), a.zenith_height_m,
                          ta_event_name(b.event), b.zenith_height_m);
            if (b.event == TA_EVENT_RETURNED_TO_FLOOR)
                assert_int_equal(a.event, TA_EVENT_RETURNED_TO_FLOOR);
            else
                expect_near("h_z m", "exact parametric ellipse: 2 % of h_z + 2 mm", a.zenith_height_m,
                            b.zenith_height_m, 0.02 * b.zenith_height_m + 0.002);
        }
        ta_profile_free(p);
    }
}

/* Checks on points: each problem located at its point. */
typedef struct {
    size_t n, last_index;
} tally;

static void count(size_t index, const char *message, void *ctx)
{
    tally *t = ctx;
    assert_true(message[0] != '\0');
    t->n++;
    t->last_index = index;
}

static void test_checks(void **state)
{
    (void)state;
    static double y[CAP], z[CAP];
    rng_state = 7;
    size_t n = sample_points(0.125, 0.125, 0.01, 0.002, y, z, CAP);
    tally t = {0, 0};
    assert_int_equal(ta_profile_check(y, z, n, count, &t), 0); /* 2 mm jitter on a vertical wall passes */
    assert_true(ta_profile_check(y, z, 7, count, &t) >= 1); /* too few (and all floor) */
    double yb[CAP], zb[CAP];
    memcpy(yb, y, n * sizeof *y);
    memcpy(zb, z, n * sizeof *z);
    yb[40] = NAN;
    t.n = 0;
    assert_true(ta_profile_check(yb, zb, n, count, &t) == 1 && t.last_index == 40);
    memcpy(yb, y, n * sizeof *y);
    yb[60] -= 0.02; /* a zig-zag of 2 cm across */
    t.n = 0;
    assert_true(ta_profile_check(yb, zb, n, count, &t) >= 1);
    memcpy(yb, y, n * sizeof *y);
    zb[n - 1] = zb[n - 2] + 0.2; /* a gap of 20 cm */
    t.n = 0;
    assert_true(ta_profile_check(yb, zb, n, count, &t) >= 1 && t.last_index == n - 1);
}

/* The surveyed Whistler file (synthetic survey of the design) against the
 * parametric one.  Oracle: tracks/whistler-2010.yaml audited by the torus
 * engine; the tolerance: the same verdict and flags, zenith height
 * within 1 %.  Also what was loaded: the CSV relative to the track file, its
 * hash, the fitted radius, and the illustrative built-up base. */
static void test_surveyed_whistler(void **state)
{
    (void)state;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_track par, sur;
    ta_rules rules;
    assert_int_equal(ta_rules_load("rules/containment.yaml", &rules, &d), TA_OK);
    assert_int_equal(ta_track_load("tracks/whistler-2010.yaml", &par, &d), TA_OK);
    assert_int_equal(ta_track_load("tracks/whistler-2010-surveyed.yaml", &sur, &d), TA_OK);
    assert_int_equal(sur.n_sections, 2);
    const ta_section *s0 = &sur.sections[0], *s1 = &sur.sections[1];
    assert_non_null(s0->profile);
    assert_string_equal(s0->profile_file, "tracks/profiles/whistler-t16-exit.csv");
    assert_int_equal((int)strlen(s0->profile_sha256), TA_SHA256_HEX_LEN);
    const ta_profile_fit *f = ta_profile_get_fit(s0->profile);
    expect_near("fitted radius of the synthetic survey", "the design's 0.125 m, within 3 standard errors",
                f->fillet_radius_m, 0.125, 3.0 * f->fillet_radius_stderr_m);
    expect_near("section fillet radius", "the fitted one", s0->fillet_radius_m, f->fillet_radius_m, 0.0);
    /* the illustrative base: deeper than high, and the circle does not describe it */
    const ta_profile_fit *g = ta_profile_get_fit(s1->profile);
    assert_null(s1->profile_file);
    assert_true(g->non_circularity > 0.02);

    ta_audit_options o;
    ta_audit_options_defaults(&o);
    ta_track_audit ap, as;
    assert_int_equal(ta_audit_track(sim, &par, &rules, &o, &ap, &d), TA_OK);
    assert_int_equal(ta_audit_track(sim, &sur, &rules, &o, &as, &d), TA_OK);
    const ta_finding *fp = &ap.findings[0], *fs = &as.findings[0];
    print_message("Whistler T16: parametric %s h_z %.4f m critical %.3f deg; surveyed %s h_z %.4f m critical %.3f deg, "
                  "fillet tolerance used %.4f m\n", fp->pass ? "PASS" : "FAIL", fp->worst_zenith_height_m,
                  fp->critical_angle_deg, fs->pass ? "PASS" : "FAIL", fs->worst_zenith_height_m, fs->critical_angle_deg,
                  fs->tol.fillet_radius_m);
    assert_int_equal(fs->pass, fp->pass);
    unsigned verdict_flags = TA_FLAG_NOT_CONTAINED | TA_FLAG_REMOVE_INSIDE_FILLET | TA_FLAG_SQUARE_CORNER;
    assert_int_equal(fs->flags & verdict_flags, fp->flags & verdict_flags);
    expect_rel("worst zenith height, surveyed", "parametric file (torus): 1 %", fs->worst_zenith_height_m,
               fp->worst_zenith_height_m, 0.01);
    expect_near("measured tolerance on r", "coverage factor 2 x the fit's standard error", fs->tol.fillet_radius_m,
                2.0 * f->fillet_radius_stderr_m, 1e-15);
    assert_true(fs->worst_case.computed); /* the measured tolerance makes a box */
    ta_track_audit_free(&ap);
    ta_track_audit_free(&as);
    ta_track_free(&par);
    ta_track_free(&sur);
    ta_rules_free(&rules);
    ta_diag_free(&d);
}

/* r = 0 and r = 1 mm: opposite verdicts, but never unexplained.  Oracle:
 * doc/physics.md section 7 (below a few centimetres the particle result is an
 * upper bound): the 1 mm fillet carries PARTICLE_UPPER_BOUND, the square
 * corner SQUARE_CORNER; and a rules' square_corner_radius of 5 mm makes a
 * 3 mm measured rounding a square corner. */
static void test_small_radii(void **state)
{
    (void)state;
    const char *yaml = "name: small\nspeeds: {measured_max: 40}\nturns:\n  - name: t\n    sections:\n"
                       "      - {id: r0, turn_radius: 38, fillet_radius: 0, in_bend: false, exit_wall_height: 1}\n"
                       "      - {id: r1mm, turn_radius: 38, fillet_radius: 0.001, in_bend: false, exit_wall_height: 1}\n"
                       "      - {id: r3mm, turn_radius: 38, fillet_radius: 0.003, in_bend: false, exit_wall_height: 1}\n"
                       "      - {id: r5cm, turn_radius: 38, fillet_radius: 0.05, in_bend: false, exit_wall_height: 1}\n";
    ta_diag_list d;
    ta_diag_init(&d);
    ta_track t;
    ta_rules rules;
    assert_int_equal(ta_track_parse("small.yaml", yaml, strlen(yaml), &t, &d), TA_OK);
    assert_int_equal(ta_rules_load("rules/containment.yaml", &rules, &d), TA_OK);
    expect_near("square-corner radius of the bundled rules", "rules/containment.yaml: 5 mm",
                rules.square_corner_radius_m, 0.005, 0.0);
    rules.square_corner_radius_m = 0.0; /* first: only r = 0 is a square corner */
    ta_audit_options o;
    ta_audit_options_defaults(&o);
    o.sensitivity = false;
    ta_track_audit a;
    assert_int_equal(ta_audit_track(sim, &t, &rules, &o, &a, &d), TA_OK);
    assert_true(a.findings[0].flags & TA_FLAG_SQUARE_CORNER);
    assert_true(a.findings[0].pass);
    assert_true(!a.findings[1].pass && (a.findings[1].flags & TA_FLAG_PARTICLE_UPPER_BOUND));
    assert_true(a.findings[2].flags & TA_FLAG_PARTICLE_UPPER_BOUND);
    assert_false(a.findings[3].flags & TA_FLAG_PARTICLE_UPPER_BOUND);
    ta_track_audit_free(&a);
    rules.square_corner_radius_m = 0.005;
    assert_int_equal(ta_audit_track(sim, &t, &rules, &o, &a, &d), TA_OK);
    assert_true(a.findings[2].flags & TA_FLAG_SQUARE_CORNER);
    assert_true(a.findings[2].pass);
    assert_true(a.findings[3].flags == (a.findings[3].flags & ~(unsigned)TA_FLAG_SQUARE_CORNER));
    ta_track_audit_free(&a);
    ta_track_free(&t);
    ta_rules_free(&rules);
    ta_diag_free(&d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exact_circle_is_torus),
        cmocka_unit_test(test_points_reproduce_torus),
        cmocka_unit_test(test_closed_form_top),
        cmocka_unit_test(test_end_of_profile),
        cmocka_unit_test(test_fit_coverage),
        cmocka_unit_test(test_ellipse_exact_vs_spline),
        cmocka_unit_test(test_checks),
        cmocka_unit_test(test_surveyed_whistler),
        cmocka_unit_test(test_small_radii),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
