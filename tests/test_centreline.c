/*
 * test_centreline.c - the centreline speed model (doc/physics.md section 9) against
 * exact oracles.  Solver settings: rtol = atol = 1e-12 unless a test says.
 *
 * Oracles and tolerances:
 *   - energy: mu = 0, no drag: v^2 = v0^2 + 2 g (z0 - z) at every 1 m sample,
 *     to 1e-8 relative on v^2, on a track with grade changes (down and up),
 *     curves with and without transitions; z from this file's own closed form
 *     of the height of a grade linear in station (a formula written differently
 *     from the library's), which also checks the samples' height to 1e-9 m;
 *   - closed form, constant-grade straight: v^2(s) = v_t^2 + (v0^2 - v_t^2)
 *     exp(-k s), k = rho C_d A / m, v_t^2 = 2 g (sin theta - mu cos theta) / k,
 *     to 1e-8 relative, accelerating and decelerating; without friction and
 *     drag the time t = (v - v0) / (g sin theta) to 1e-8 relative; uphill, the
 *     stopping station s* = ln((v0^2 - v_t^2) / -v_t^2) / k to 1e-4 m;
 *   - load in a curve of radius R on constant grade theta: N/(mg) =
 *     sqrt(cos^2 theta + (v^2 / (g R))^2) at every sample, with v the computed
 *     speed, to 1e-10 absolute; with drag tuned so that friction and drag
 *     balance gravity at v0, v stays v0 to 1e-8 relative;
 *   - maxima between samples: on a sag (grade +10% to -10%), without friction
 *     and drag, the top speed is at the station where the grade is 0 (to 1e-6
 *     m) with v^2 from energy (1e-8 relative), and the top load there is
 *     cos 0 + v^2 |theta'| / g (1e-8 relative), found with 50 m samples;
 *   - the fastest end: every sample of 20 fixed-seed parameter sets inside
 *     the ranges is no faster than the fastest end's (to 1e-9 relative);
 *   - the worst load over the ranges: at every sample of the 20 parameter sets,
 *     N/(mg) <= the larger of the fastest and the slowest end's (1e-9; N^2 is a
 *     convex quadratic in v^2 at fixed s, and v^2 lies between the two ends'),
 *     and on a crest without a curve (the grade rising from -4% to 12% over
 *     100 m: theta' > 0) the slowest end's load is the larger at every sample;
 *   - each curve's extrema (ta_speed_curve_extrema_of): on the sag inside a
 *     curve of radius 1e9 m, the sag's maxima (as above, 50 m samples); on 120
 *     random tracks (sags, crests, 1-6 curves, some stopping), >= every 0.05 m
 *     sample in the curve (1e-9 relative), at a station inside it, the load
 *     there equal to a query's (1e-6), the run's maximum its curve's
 *     (exact); a curve after the stop is not reached; none without curves;
 *   - a query station gives the same values as a sample there (1e-9);
 *   - lift-off (issue 17): grade 30% to 0 over [200, 210] m and 0 to 30% over
 *     [220, 223] m: the normal component jumps at 220 m to the closed form
 *     1 - v^2 theta' / g with theta' = 0.1 /m (1e-9), negative: LIFT_OFF at
 *     220 m (1e-9 m); the maximum load is the sag's, equal to the largest of
 *     0.02 m samples in contact (1e-6 relative), not the 9.6 g of the crest;
 *     on 40 random crests, no parameter set of the ranges lifts off where the
 *     fastest end does not (the fastest end decides lift-off);
 *   - the load before a stop (issue 17): on 550 random stopping tracks the
 *     maximum load is >= every sample's (1e-9 relative; before the fix 74
 *     failed) and equals the load queried at its station (1e-6, the larger
 *     side at a breakpoint); the issue's
 *     reproducer (start 15 m/s, grade -30% to -10%) has its maximum at the
 *     stop, cos theta there (1e-9), not 0.92 g at 0 m;
 *   - start speed: from 0.0100001 m/s, just above the stopping speed, a
 *     frictionless 10% grade gives v = sqrt(v0^2 + 2 g sin theta s) (1e-10)
 *     and t = (v - v0) / (g sin theta) (1e-8); at 0.01 m/s TA_ERR_INPUT;
 *   - the curvature by bisection equals the scan over every curve (exact) at
 *     20,000 random stations and every curve end of 2,000 random curves;
 *   - solver settings out of range (a negative tolerance) are TA_ERR_INPUT.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "ta_centreline.h"
#include "test_util.h"

#define G_MPS2 9.81

static ta_speed_solver *solver;

static int setup(void **state)
{
    (void)state;
    ta_speed_settings st;
    ta_speed_settings_defaults(&st);
    st.rel_tol = 1e-12;
    st.abs_tol = 1e-12;
    char msg[256];
    solver = ta_speed_solver_create(&st, msg, sizeof msg);
    if (!solver)
        print_error("ta_speed_solver_create: %s\n", msg);
    return solver ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    ta_speed_solver_free(solver);
    return 0;
}

typedef struct {
    ta_speed_sample *v;
    size_t n, cap;
} samples;

static int collect(const ta_speed_sample *s, void *ctx)
{
    samples *ss = ctx;
    if (ss->n == ss->cap) {
        ss->cap = ss->cap ? 2 * ss->cap : 256;
        ss->v = realloc(ss->v, ss->cap * sizeof *ss->v);
        assert_non_null(ss->v);
    }
    ss->v[ss->n++] = *s;
    return 0;
}

static ta_speed_params params(double mu, double cda, double mass, double rho)
{
    ta_speed_params p = { mass, mu, cda, rho, G_MPS2 };
    return p;
}

static ta_speed_result run(const ta_centreline *c, const ta_speed_params *p, double interval, samples *out)
{
    ta_speed_result r;
    ta_status st = ta_speed_predict(solver, c, p, interval, out ? collect : NULL, out, NULL, 0, &r);
    if (st != TA_OK)
        print_error("ta_speed_predict: %s\n", ta_speed_error(solver));
    assert_int_equal(st, TA_OK);
    return r;
}

/* The oracle's height: z(s) - z(s0) = -integral of G / sqrt(1 + G^2), G linear
 * on each interval: -(sqrt(1 + Gb^2) - sqrt(1 + Ga^2)) / G', or -G ds / sqrt(1+G^2). */
static double oracle_height(const ta_grade_point *g, size_t n, double s)
{
    double z = 0.0;
    for (size_t i = 0; i + 1 < n && s > g[i].station_m; i++) {
        double a = g[i].station_m, b = g[i + 1].station_m, e = s < b ? s : b;
        double ga = g[i].grade_pct / 100.0, slope = (g[i + 1].grade_pct - g[i].grade_pct) / 100.0 / (b - a);
        double ge = ga + slope * (e - a);
        if (fabs(slope) > 1e-9)
            z -= (sqrt(1.0 + ge * ge) - sqrt(1.0 + ga * ga)) / slope;
        else
            z -= ga / sqrt(1.0 + ga * ga) * (e - a);
    }
    return z;
}

/* ------------------------------------------------------------------ energy */

static ta_grade_point energy_grade[] = {
    { 0.0, 2.0 }, { 25.0, 12.0 }, { 111.0, 12.0 }, { 180.0, -4.0 }, { 240.0, 8.0 },
    { 300.0, 8.0 }, { 360.0, -6.0 }, { 400.0, 1.0 },
};
static ta_curve energy_curves[] = {
    { 20.0, 40.0, 17.0, 8.0, TA_CURVE_LEFT },
    { 102.5, 32.0, 25.0, 16.0, TA_CURVE_RIGHT },    /* transitions only: 2 T = L */
    { 150.0, 60.0, 30.0, 0.0, TA_CURVE_LEFT },      /* no transition: kappa jumps */
    { 210.0, 80.0, 12.0, 10.0, TA_CURVE_RIGHT },
    { 290.0, 50.0, 40.0, 5.0, TA_CURVE_LEFT },      /* touches the previous one */
};

static ta_centreline energy_track(double v0)
{
    ta_centreline c = { v0, energy_grade, sizeof energy_grade / sizeof *energy_grade, energy_curves,
                        sizeof energy_curves / sizeof *energy_curves };
    return c;
}

static void test_energy(void **state)
{
    (void)state;
    ta_centreline c = energy_track(4.0);
    ta_speed_params p = params(0.0, 0.0, 110.0, 1.2);
    samples ss = { 0 };
    ta_speed_result r = run(&c, &p, 1.0, &ss);
    assert_false(r.stopped);
    assert_int_equal(ss.n, 401);
    double worst = 0.0, worst_z = 0.0;
    for (size_t i = 0; i < ss.n; i++) {
        const ta_speed_sample *s = &ss.v[i];
        double z = oracle_height(c.grade, c.n_grade, s->station_m);
        double w = 16.0 - 2.0 * G_MPS2 * z;
        expect_rel("v^2 [energy, mu 0, no drag]", "v0^2 + 2 g (z0 - z)", s->speed_mps * s->speed_mps, w, 1e-8);
        expect_near("height [closed form of a linear grade]", "oracle_height", s->height_m, z, 1e-9);
        worst = fmax(worst, fabs(s->speed_mps * s->speed_mps - w) / w);
        worst_z = fmax(worst_z, fabs(s->height_m - z));
    }
    print_message("energy: worst relative error on v^2 %.3g over %zu samples (%zu pieces, %ld steps); "
                  "height %.3g m\n", worst, ss.n, r.n_pieces, r.steps, worst_z);
    free(ss.v);
}

/* ------------------------------------------------------------------ closed form */

static ta_grade_point straight_grade[2];

static ta_centreline straight(double grade_pct, double length, double v0)
{
    straight_grade[0] = (ta_grade_point){ 0.0, grade_pct };
    straight_grade[1] = (ta_grade_point){ length, grade_pct };
    ta_centreline c = { v0, straight_grade, 2, NULL, 0 };
    return c;
}

static void check_closed_form(double grade_pct, double v0, double mu, double cda, const char *what)
{
    ta_centreline c = straight(grade_pct, 1500.0, v0);
    ta_speed_params p = params(mu, cda, 110.0, 1.2);
    samples ss = { 0 };
    ta_speed_result r = run(&c, &p, 5.0, &ss);
    assert_false(r.stopped);
    double th = atan(grade_pct / 100.0), k = 1.2 * cda / 110.0;
    double vt2 = 2.0 * G_MPS2 * (sin(th) - mu * cos(th)) / k;
    double worst = 0.0;
    for (size_t i = 0; i < ss.n; i++) {
        double s = ss.v[i].station_m, w = vt2 + (v0 * v0 - vt2) * exp(-k * s);
        double got = ss.v[i].speed_mps * ss.v[i].speed_mps;
        expect_rel(what, "v_t^2 + (v0^2 - v_t^2) exp(-k s)", got, w, 1e-8);
        worst = fmax(worst, fabs(got - w) / w);
        expect_near("g_load [straight]", "cos theta", ss.v[i].g_load, cos(th), 1e-12);
    }
    print_message("closed form (%s): worst relative error on v^2 %.3g over %zu samples\n", what, worst, ss.n);
    free(ss.v);
}

static void test_closed_form(void **state)
{
    (void)state;
    check_closed_form(12.0, 4.0, 0.004, 0.09, "v^2, accelerating");
    check_closed_form(3.0, 35.0, 0.006, 0.12, "v^2, decelerating");

    /* no friction or drag: uniform acceleration, t = (v - v0) / a */
    ta_centreline c = straight(10.0, 800.0, 3.0);
    ta_speed_params p = params(0.0, 0.0, 110.0, 1.2);
    samples ss = { 0 };
    ta_speed_result r = run(&c, &p, 10.0, &ss);
    double a = G_MPS2 * sin(atan(0.1));
    for (size_t i = 1; i < ss.n; i++)
        expect_rel("t [uniform acceleration]", "(v - v0) / (g sin theta)", ss.v[i].time_s,
                   (ss.v[i].speed_mps - 3.0) / a, 1e-8);
    expect_rel("finish time", "(v - v0) / (g sin theta)", r.finish_time_s, (sqrt(9.0 + 2 * a * 800.0) - 3.0) / a,
               1e-8);
    free(ss.v);

    /* uphill outrun: the sled stops, and that is a result */
    c = straight(-8.0, 500.0, 30.0);
    p = params(0.005, 0.1, 110.0, 1.2);
    ss.n = 0;
    ss.v = NULL;
    ss.cap = 0;
    r = run(&c, &p, 5.0, &ss);
    double th = atan(-0.08), k = 1.2 * 0.1 / 110.0;
    double vt2 = 2.0 * G_MPS2 * (sin(th) - 0.005 * cos(th)) / k;
    double s_stop = log((900.0 - vt2) / -vt2) / k;
    assert_true(r.stopped);
    expect_near("stopping station [uphill]", "ln((v0^2 - v_t^2) / -v_t^2) / k", r.stopped_at_m, s_stop, 1e-4);
    expect_near("last sample speed [stopped]", "0", ss.v[ss.n - 1].speed_mps, 0.0, 0.0);
    expect_near("last sample station [stopped]", "stopping station", ss.v[ss.n - 1].station_m, s_stop, 1e-4);
    print_message("stop: at %.6f m, closed form %.6f m\n", r.stopped_at_m, s_stop);
    free(ss.v);
}

/* ------------------------------------------------------------------ load */

static void test_load_in_curve(void **state)
{
    (void)state;
    const double grade = 9.0, R = 20.0, th = atan(grade / 100.0);
    ta_grade_point gp[] = { { 0.0, grade }, { 300.0, grade } };
    ta_curve cv[] = { { 0.0, 300.0, R, 0.0, TA_CURVE_LEFT } };
    ta_centreline c = { 8.0, gp, 2, cv, 1 };
    ta_speed_params p = params(0.005, 0.1, 100.0, 1.2);
    samples ss = { 0 };
    run(&c, &p, 2.0, &ss);
    for (size_t i = 0; i < ss.n; i++) {
        double v2 = ss.v[i].speed_mps * ss.v[i].speed_mps, q = v2 / (G_MPS2 * R);
        expect_near("g_load [curve, constant grade]", "sqrt(cos^2 theta + (v^2/(g R))^2)", ss.v[i].g_load,
                    sqrt(cos(th) * cos(th) + q * q), 1e-10);
    }

    /* balance: 2 g sin theta = 2 mu N/m + k v0^2 at v0, so v stays v0 */
    const double v0 = 25.0, mu = 0.005, m = 100.0, rho = 1.2;
    double n = G_MPS2 * sqrt(cos(th) * cos(th) + pow(v0 * v0 / (G_MPS2 * R), 2.0));
    double k = (2.0 * G_MPS2 * sin(th) - 2.0 * mu * n) / (v0 * v0);
    assert_true(k > 0.0);
    c.start_speed_mps = v0;
    p = params(mu, k * m / rho, m, rho);
    ss.n = 0;
    ta_speed_result r = run(&c, &p, 2.0, &ss);
    double worst = 0.0;
    for (size_t i = 0; i < ss.n; i++) {
        expect_rel("speed [friction + drag balance gravity]", "v0", ss.v[i].speed_mps, v0, 1e-8);
        worst = fmax(worst, fabs(ss.v[i].speed_mps - v0) / v0);
    }
    expect_rel("load [balanced]", "n / g", r.max_g_load, n / G_MPS2, 1e-8);
    print_message("balanced curve: worst relative speed drift %.3g\n", worst);
    free(ss.v);
}

/* ------------------------------------------------------------------ maxima between samples */

static void test_maxima_between_samples(void **state)
{
    (void)state;
    /* a sag: +10% to -10% over 100 m, lowest point at 60 m */
    ta_grade_point gp[] = { { 0.0, 10.0 }, { 10.0, 10.0 }, { 110.0, -10.0 }, { 137.0, -10.0 } };
    ta_centreline c = { 5.0, gp, 4, NULL, 0 };
    ta_speed_params p = params(0.0, 0.0, 110.0, 1.2);
    samples ss = { 0 };
    ta_speed_result r = run(&c, &p, 50.0, &ss);
    double z = oracle_height(gp, 4, 60.0), w = 25.0 - 2.0 * G_MPS2 * z;
    expect_near("max speed station [sag]", "grade 0 at 60 m", r.max_speed_station_m, 60.0, 1e-6);
    expect_rel("max speed [sag]", "sqrt(v0^2 + 2 g (z0 - z))", r.max_speed_mps, sqrt(w), 1e-8);
    double dtheta = 0.2 / 100.0;   /* d(tan theta)/ds at G = 0 */
    expect_near("max load station [sag]", "grade 0 at 60 m", r.max_g_load_station_m, 60.0, 1e-5);
    expect_rel("max load [sag]", "cos 0 + v^2 |theta'| / g", r.max_g_load, 1.0 + w * dtheta / G_MPS2, 1e-8);
    for (size_t i = 0; i < ss.n; i++)
        assert_true(ss.v[i].speed_mps < r.max_speed_mps);
    free(ss.v);
}

/* ------------------------------------------------------------------ fastest end */

static double unit_random(uint64_t *x)
{
    *x = *x * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*x >> 11) / 9007199254740992.0;
}

static void test_fastest_end(void **state)
{
    (void)state;
    ta_centreline c = energy_track(4.0);
    ta_speed_model m = { { 90.0, 120.0 }, { 0.003, 0.006 }, { 0.06, 0.12 }, { 1.0, 1.3 } };
    ta_speed_params fast;
    ta_speed_params_fastest(&m, G_MPS2, &fast);
    assert_true(fast.mass_kg == 120.0 && fast.friction_coeff == 0.003 && fast.drag_area_m2 == 0.06 &&
                fast.air_density_kgpm3 == 1.0);
    samples ref = { 0 };
    ta_speed_result rf = run(&c, &fast, 5.0, &ref);
    ta_speed_params slowp;
    ta_speed_params_slowest(&m, G_MPS2, &slowp);
    samples slow = { 0 };
    ta_speed_result rs = run(&c, &slowp, 5.0, &slow);
    assert_int_equal(slow.n, ref.n);
    uint64_t seed = 11;
    for (int k = 0; k < 20; k++) {
        ta_speed_params p = params(0.003 + 0.003 * unit_random(&seed), 0.06 + 0.06 * unit_random(&seed),
                                   90.0 + 30.0 * unit_random(&seed), 1.2);
        p.air_density_kgpm3 = 1.0 + 0.3 * unit_random(&seed);
        samples ss = { 0 };
        ta_speed_result r = run(&c, &p, 5.0, &ss);
        assert_int_equal(ss.n, ref.n);
        for (size_t i = 0; i < ss.n; i++)
            assert_true(ss.v[i].speed_mps <= ref.v[i].speed_mps * (1.0 + 1e-9));
        assert_true(r.max_speed_mps <= rf.max_speed_mps * (1.0 + 1e-9));
        assert_true(r.finish_time_s >= rf.finish_time_s * (1.0 - 1e-9));
        for (size_t i = 0; i < ss.n; i++)
            assert_true(ss.v[i].g_load <= fmax(ref.v[i].g_load, slow.v[i].g_load) + 1e-9);
        assert_true(r.max_g_load <= fmax(rf.max_g_load, rs.max_g_load) + 1e-9);
        free(ss.v);
    }
    /* on a crest (theta' > 0: the grade rises from -4% to 12% over 100 m, no
     * curve) more speed lightens the load: the slower sled is pressed harder */
    ta_grade_point cg[] = { { 0.0, -4.0 }, { 100.0, 12.0 } };
    ta_centreline crest = { 20.0, cg, 2, NULL, 0 };
    samples cf = { 0 }, cs = { 0 };
    run(&crest, &fast, 10.0, &cf);
    run(&crest, &slowp, 10.0, &cs);
    assert_int_equal(cf.n, cs.n);
    for (size_t i = 1; i < cf.n; i++)
        assert_true(cs.v[i].g_load > cf.v[i].g_load);
    free(cf.v);
    free(cs.v);
    free(ref.v);
    free(slow.v);
}

/* ------------------------------------------------------------------ lift-off */

static void test_lift_off(void **state)
{
    (void)state;
    ta_grade_point g[] = { { 0, 30 }, { 200, 30 }, { 210, 0 }, { 220, 0 }, { 223, 30 }, { 260, 30 } };
    ta_centreline c = { 4.0, g, 6, NULL, 0 };
    ta_speed_params p = params(0.004, 0.08, 110.0, 1.2);
    samples ss = { 0 };
    ta_speed_query q = { .station_m = 220.0 };
    ta_speed_result r;
    assert_int_equal(ta_speed_predict(solver, &c, &p, 0.02, collect, &ss, &q, 1, &r), TA_OK);
    assert_true(q.reached);
    double v = q.at.speed_mps;
    assert_true(r.lift_off);
    expect_near("lift-off station", "the grade break at 220 m", r.lift_off_station_m, 220.0, 1e-9);
    expect_rel("min normal component", "1 - v^2 theta'/g, theta' = 0.1 /m", r.min_normal_g,
               1.0 - v * v * 0.1 / G_MPS2, 1e-9);
    assert_true(r.min_normal_g < -9.0);
    double best = -1.0;
    for (size_t i = 0; i < ss.n; i++)
        if (ss.v[i].normal_g >= 0.0)
            best = fmax(best, ss.v[i].g_load);
    expect_rel("max load in contact", "largest 0.02 m sample in contact", r.max_g_load, best, 1e-6);
    assert_true(r.max_g_load >= best * (1.0 - 1e-12));
    assert_true(r.max_g_load_station_m > 200.0 && r.max_g_load_station_m < 210.0);
    print_message("crest: lift-off at %.3f m, min normal %.3f g, max load %.4f g at %.2f m (in contact)\n",
                  r.lift_off_station_m, r.min_normal_g, r.max_g_load, r.max_g_load_station_m);
    free(ss.v);

    /* the fastest end decides lift-off over the ranges (tracks/README.md): on
     * crests of 3-9 m from 0 to 30% taken at 6-14 m/s, some parameter sets
     * lift off and some do not; none lifts off where the fastest end does not */
    ta_speed_model rng = { { 90.0, 120.0 }, { 0.003, 0.006 }, { 0.06, 0.12 }, { 1.0, 1.3 } };
    ta_speed_params fast;
    ta_speed_params_fastest(&rng, G_MPS2, &fast);
    uint64_t seed = 99;
    int n_lift = 0, n_cases = 0;
    for (int k = 0; k < 40; k++) {
        double L = 3.0 + 6.0 * unit_random(&seed);
        ta_grade_point cg[] = { { 0, 0 }, { 20, 0 }, { 20 + L, 30 }, { 60, 30 } };
        ta_centreline crest = { 6.0 + 8.0 * unit_random(&seed), cg, 4, NULL, 0 };
        ta_speed_result rf = run(&crest, &fast, 0.0, NULL);
        for (int j = 0; j < 10; j++) {
            ta_speed_params q = params(0.003 + 0.003 * unit_random(&seed), 0.06 + 0.06 * unit_random(&seed),
                                       90.0 + 30.0 * unit_random(&seed), 1.0 + 0.3 * unit_random(&seed));
            ta_speed_result rq = run(&crest, &q, 0.0, NULL);
            n_cases++;
            n_lift += rq.lift_off;
            if (rq.lift_off && !rf.lift_off)
                fail_msg("crest %d: a parameter set lifts off at %.3f m, the fastest end does not", k,
                         rq.lift_off_station_m);
        }
    }
    print_message("crests: %d of %d parameter sets lift off, never without the fastest end\n", n_lift, n_cases);
    assert_true(n_lift > 0 && n_lift < n_cases);

    /* no crest: no lift-off, and the minimum normal component is positive */
    ta_centreline e = energy_track(4.0);
    r = run(&e, &p, 5.0, NULL);
    assert_false(r.lift_off);
    assert_true(r.min_normal_g > 0.0);
}

/* ------------------------------------------------------------------ stops */

/* The maximum load of a run is >= every sample's and equals the load queried at
 * its station.  Returns false (and prints) when it is not. */
static bool max_load_holds(const ta_centreline *c, const ta_speed_params *p, double interval, const char *what)
{
    samples ss = { 0 };
    ta_speed_result r = run(c, p, interval, &ss);
    bool ok = true;
    for (size_t i = 0; i < ss.n && ok; i++)
        if (ss.v[i].g_load > r.max_g_load * (1.0 + 1e-9)) {
            print_message("%s: sample at %.3f m has %.9f g > the maximum %.9f g at %.3f m\n", what,
                          ss.v[i].station_m, ss.v[i].g_load, r.max_g_load, r.max_g_load_station_m);
            ok = false;
        }
    /* the load at the maximum's station: at a breakpoint the load jumps (theta'
     * does), and the maximum is the larger one-sided value, so query both sides
     * 1e-6 m away (the load moves by < 1e-6 g there) */
    double s0 = r.max_g_load_station_m;
    ta_speed_query q[3] = { { .station_m = fmax(s0 - 1e-6, c->grade[0].station_m) }, { .station_m = s0 },
                            { .station_m = fmin(s0 + 1e-6, c->grade[c->n_grade - 1].station_m) } };
    ta_speed_result r2;
    assert_int_equal(ta_speed_predict(solver, c, p, 0.0, NULL, NULL, q, 3, &r2), TA_OK);
    double at = -1.0;
    for (int i = 0; i < 3; i++)
        if (q[i].reached)
            at = fmax(at, q[i].at.g_load);
    /* at the stop itself the state is extrapolated (v = 0), and queries past
     * the last reached point are unreached */
    if (at >= 0.0 && !(s0 == r.stopped_at_m) && !(fabs(at - r.max_g_load) <= 1e-6 * r.max_g_load)) {
        print_message("%s: the load at the maximum's station %.6f m is %.12f g, not %.12f g\n", what, s0, at,
                      r.max_g_load);
        ok = false;
    }
    free(ss.v);
    return ok;
}

static void test_load_before_stop(void **state)
{
    (void)state;
    /* the reproducer: the load rises all the way to the stop */
    ta_grade_point g[] = { { 0, -30 }, { 100, -10 } };
    ta_centreline c = { 15.0, g, 2, NULL, 0 };
    ta_speed_params p = params(0.004, 0.08, 110.0, 1.2);
    samples ss = { 0 };
    ta_speed_result r = run(&c, &p, 10.0, &ss);
    assert_true(r.stopped);
    double G = ta_centreline_grade(&c, r.stopped_at_m) / 100.0;
    expect_rel("max load at the stop", "cos theta at the stopping station", r.max_g_load, 1.0 / sqrt(1.0 + G * G),
               1e-9);
    expect_near("its station", "the stopping station", r.max_g_load_station_m, r.stopped_at_m, 1e-9);
    free(ss.v);
    assert_true(max_load_holds(&c, &p, 10.0, "reproducer"));

    /* random stopping tracks: a downhill stretch, gentle grade changes (no
     * lift-off: theta' <= 0.006 /m and v <= 30 m/s keep v^2 theta' < g cos theta),
     * curves, and a steep uphill at the end */
    uint64_t seed = 2027;
    int n_stopped = 0, n_bad = 0;
    for (int k = 0; k < 550; k++) {
        ta_grade_point gp[6];
        ta_curve cv[4];
        size_t ng = 2 + (size_t)(4.0 * unit_random(&seed));
        double s = 0.0;
        for (size_t i = 0; i < ng; i++) {
            double grade = i + 1 == ng ? -(15.0 + 25.0 * unit_random(&seed)) : -20.0 + 35.0 * unit_random(&seed);
            if (i > 0) {
                double need = fabs(grade - gp[i - 1].grade_pct) / 0.6;   /* <= 0.6 %/m */
                s += fmax(need, 5.0) + 60.0 * unit_random(&seed);
            }
            gp[i] = (ta_grade_point){ s, grade };
        }
        size_t nc = 0;
        double at = 0.0;
        while (nc < 4 && unit_random(&seed) < 0.7) {
            double start = at + 10.0 * unit_random(&seed), len = 10.0 + 30.0 * unit_random(&seed);
            if (start + len > s)
                break;
            cv[nc++] = (ta_curve){ start, len, 15.0 + 60.0 * unit_random(&seed), len * 0.5 * unit_random(&seed),
                                   TA_CURVE_LEFT };
            at = start + len;
        }
        ta_centreline rc = { 3.0 + 22.0 * unit_random(&seed), gp, ng, cv, nc };
        ta_speed_params rp = params(0.002 + 0.008 * unit_random(&seed), 0.05 + 0.1 * unit_random(&seed), 110.0, 1.2);
        ta_speed_result rr = run(&rc, &rp, 0.0, NULL);
        if (!rr.stopped)
            continue;
        n_stopped++;
        char what[64];
        snprintf(what, sizeof what, "random stopping track %d", k);
        n_bad += !max_load_holds(&rc, &rp, fmax(rr.stopped_at_m / 400.0, 0.01), what);
    }
    print_message("stopping tracks: %d of 550 stop; the maximum load misses a sample on %d\n", n_stopped, n_bad);
    assert_true(n_stopped > 200);
    assert_int_equal(n_bad, 0);
}

/* ------------------------------------------------------------------ start speed */

static void test_start_speed(void **state)
{
    (void)state;
    ta_grade_point g[] = { { 0, 10 }, { 100, 10 } };
    ta_centreline c = { 0.0100001, g, 2, NULL, 0 };
    ta_speed_params p = params(0.0, 0.0, 110.0, 1.2);
    ta_speed_result r = run(&c, &p, 0.0, NULL);
    double a = G_MPS2 * sin(atan(0.1)), v0 = c.start_speed_mps, v = sqrt(v0 * v0 + 2.0 * a * 100.0);
    expect_rel("finish speed from 0.0100001 m/s", "v0^2 + 2 g sin theta s", r.finish_speed_mps, v, 1e-10);
    expect_rel("finish time from 0.0100001 m/s", "(v - v0) / (g sin theta)", r.finish_time_s, (v - v0) / a, 1e-8);
    c.start_speed_mps = TA_SPEED_STOP_MPS;
    assert_int_equal(ta_speed_predict(solver, &c, &p, 0.0, NULL, NULL, NULL, 0, &r), TA_ERR_INPUT);
    assert_non_null(strstr(ta_speed_error(solver), "stopping speed"));
}

/* ------------------------------------------------------------------ curvature */

static void test_curvature_bisection(void **state)
{
    (void)state;
    enum { NC = 2000 };
    ta_curve *cv = malloc(NC * sizeof *cv);
    assert_non_null(cv);
    uint64_t seed = 5;
    double at = 0.0;
    for (size_t i = 0; i < NC; i++) {
        /* a third of them touch the previous one */
        double start = at + (unit_random(&seed) < 0.33 ? 0.0 : 20.0 * unit_random(&seed));
        double len = 1.0 + 30.0 * unit_random(&seed);
        cv[i] = (ta_curve){ start, len, 10.0 + 90.0 * unit_random(&seed), len * 0.5 * unit_random(&seed),
                            TA_CURVE_RIGHT };
        at = start + len;
    }
    ta_grade_point g[] = { { -10.0, 5.0 }, { at + 10.0, 5.0 } };
    ta_centreline c = { 10.0, g, 2, cv, NC };
    for (int k = 0; k < 20000 + 2 * NC; k++) {
        double s = k < 20000 ? -10.0 + (at + 20.0) * unit_random(&seed)
                             : (k - 20000) % 2 ? cv[(k - 20000) / 2].start_m
                                               : cv[(k - 20000) / 2].start_m + cv[(k - 20000) / 2].length_m;
        ta_centreline one = c;
        double scan = 0.0;
        for (size_t i = 0; i < NC; i++) {
            one.curves = &cv[i];
            one.n_curves = 1;
            scan = fmax(scan, ta_centreline_curvature(&one, s));
        }
        if (ta_centreline_curvature(&c, s) != scan)
            fail_msg("curvature at %.9f m: bisection %.17g, scan %.17g", s, ta_centreline_curvature(&c, s), scan);
    }
    free(cv);
}

static void test_bad_settings(void **state)
{
    (void)state;
    ta_speed_settings st;
    ta_speed_settings_defaults(&st);
    st.rel_tol = -1.0;
    ta_status status = TA_OK;
    char msg[256] = "";
    ta_speed_solver *sv = ta_speed_solver_create_status(&st, &status, msg, sizeof msg);
    assert_null(sv);
    assert_int_equal(status, TA_ERR_INPUT);
    assert_non_null(strstr(msg, "rel_tol -1"));
    ta_speed_settings_defaults(&st);
    sv = ta_speed_solver_create_status(&st, &status, msg, sizeof msg);
    assert_non_null(sv);
    assert_int_equal(status, TA_OK);
    ta_speed_solver_free(sv);
}

/* ------------------------------------------------------------------ curves */

/* Each curve's extrema of a run (ta_speed_curve_extrema_of) against samples
 * every `fine` m inside it: >= each (1e-9 relative), and at the extremum's
 * station inside the curve; the load there equals a query's (1e-6, the larger
 * side at a breakpoint).  The run's maximum, when in a curve, is its curve's
 * (exact).  Returns false (and prints) when not. */
static bool curve_extrema_hold(const ta_centreline *c, const ta_speed_params *p, double fine, const char *what)
{
    samples ss = { 0 };
    ta_speed_result r = run(c, p, fine, &ss);
    size_t n;
    const ta_speed_curve_extrema *ce = ta_speed_curve_extrema_of(solver, &n);
    assert_int_equal(n, c->n_curves);
    ta_speed_curve_extrema *e = malloc((n ? n : 1) * sizeof *e);
    assert_non_null(e);
    if (n)
        memcpy(e, ce, n * sizeof *e);   /* the queries below run the solver again */
    bool ok = true;
    for (size_t k = 0; k < n && ok; k++) {
        const ta_curve *cv = &c->curves[k];
        double a = cv->start_m, b = cv->start_m + cv->length_m;
        bool any = false;
        for (size_t i = 0; i < ss.n; i++) {
            const ta_speed_sample *q = &ss.v[i];
            if (q->station_m < a || q->station_m > b)
                continue;
            any = true;
            if (q->speed_mps > e[k].max_speed_mps * (1.0 + 1e-9) ||
                (q->normal_g >= 0.0 && q->g_load > e[k].max_g_load * (1.0 + 1e-9))) {
                print_message("%s: curve %zu: the sample at %.3f m (%.9f m/s, %.9f g) is above its maxima "
                              "(%.9f m/s, %.9f g)\n", what, k + 1, q->station_m, q->speed_mps, q->g_load,
                              e[k].max_speed_mps, e[k].max_g_load);
                ok = false;
            }
        }
        if (any != e[k].reached) {
            print_message("%s: curve %zu: reached %d, samples inside %d\n", what, k + 1, e[k].reached, any);
            ok = false;
        }
        if (!e[k].reached)
            continue;
        if (!(e[k].max_speed_station_m >= a - 1e-9 && e[k].max_speed_station_m <= b + 1e-9 &&
              e[k].max_g_load_station_m >= a - 1e-9 && e[k].max_g_load_station_m <= b + 1e-9)) {
            print_message("%s: curve %zu [%g, %g]: maxima at %.6f and %.6f m\n", what, k + 1, a, b,
                          e[k].max_speed_station_m, e[k].max_g_load_station_m);
            ok = false;
        }
        if (r.max_g_load_station_m > a && r.max_g_load_station_m < b &&
            !(e[k].max_g_load == r.max_g_load && e[k].max_g_load_station_m == r.max_g_load_station_m)) {
            print_message("%s: curve %zu holds the run's maximum load %.12f g, its own is %.12f g\n", what, k + 1,
                          r.max_g_load, e[k].max_g_load);
            ok = false;
        }
        double s0 = e[k].max_g_load_station_m;
        ta_speed_query q[3] = { { .station_m = fmax(s0 - 1e-6, a) }, { .station_m = s0 },
                                { .station_m = fmin(s0 + 1e-6, b) } };
        ta_speed_result r2;
        assert_int_equal(ta_speed_predict(solver, c, p, 0.0, NULL, NULL, q, 3, &r2), TA_OK);
        double at = -1.0;
        for (int i = 0; i < 3; i++)
            if (q[i].reached && q[i].at.normal_g >= 0.0)
                at = fmax(at, q[i].at.g_load);
        if (at >= 0.0 && !(r.stopped && s0 == r.stopped_at_m) && !(fabs(at - e[k].max_g_load) <= 1e-6 * e[k].max_g_load)) {
            print_message("%s: curve %zu: the load at its maximum's station %.6f m is %.12f g, not %.12f g\n", what,
                          k + 1, s0, at, e[k].max_g_load);
            ok = false;
        }
    }
    free(e);
    free(ss.v);
    return ok;
}

static void test_curve_extrema(void **state)
{
    (void)state;
    /* the sag of test_maxima_between_samples inside one curve of a radius so
     * large that its v^2 / R is nothing: the curve's maxima are the sag's,
     * between 50 m samples (as the example design's curve 16, whose 5 m
     * samples miss its load by 0.6 g) */
    ta_grade_point gp[] = { { 0.0, 10.0 }, { 10.0, 10.0 }, { 110.0, -10.0 }, { 137.0, -10.0 } };
    ta_curve big[] = { { 5.0, 120.0, 1e9, 0.0, TA_CURVE_RIGHT } };
    ta_centreline c = { 5.0, gp, 4, big, 1 };
    ta_speed_params p = params(0.0, 0.0, 110.0, 1.2);
    run(&c, &p, 50.0, NULL);
    size_t n;
    const ta_speed_curve_extrema *e = ta_speed_curve_extrema_of(solver, &n);
    assert_int_equal(n, 1);
    assert_true(e[0].reached);
    double z = oracle_height(gp, 4, 60.0), w = 25.0 - 2.0 * G_MPS2 * z;
    expect_near("curve's max speed station [sag]", "grade 0 at 60 m", e[0].max_speed_station_m, 60.0, 1e-6);
    expect_rel("curve's max speed [sag]", "sqrt(v0^2 + 2 g (z0 - z))", e[0].max_speed_mps, sqrt(w), 1e-8);
    expect_near("curve's max load station [sag]", "grade 0 at 60 m", e[0].max_g_load_station_m, 60.0, 1e-5);
    expect_rel("curve's max load [sag]", "cos 0 + v^2 |theta'| / g", e[0].max_g_load, 1.0 + w * 0.2 / 100.0 / G_MPS2,
               1e-8);

    /* a curve after the stop is not reached; one the sled stops in is */
    ta_grade_point up[] = { { 0.0, -10.0 }, { 300.0, -10.0 } };
    ta_curve two[] = { { 20.0, 30.0, 30.0, 5.0, TA_CURVE_LEFT }, { 200.0, 40.0, 30.0, 5.0, TA_CURVE_LEFT } };
    ta_centreline cu = { 12.0, up, 2, two, 2 };
    ta_speed_result r = run(&cu, &p, 5.0, NULL);
    assert_true(r.stopped && r.stopped_at_m > 50.0 && r.stopped_at_m < 200.0);
    e = ta_speed_curve_extrema_of(solver, &n);
    assert_int_equal(n, 2);
    assert_true(e[0].reached && !e[1].reached);
    assert_true(e[1].max_speed_mps == 0.0 && e[1].max_g_load == 0.0);
    expect_near("curve 1 on the way up: the speed at its start", "the speed falls uphill", e[0].max_speed_station_m,
                20.0, 1e-9);
    /* no curves: none */
    ta_centreline straight = { 5.0, gp, 4, NULL, 0 };
    run(&straight, &p, 5.0, NULL);
    assert_null(ta_speed_curve_extrema_of(solver, &n));
    assert_int_equal(n, 0);

    /* random tracks: grades down and up (sags and crests without lift-off),
     * 1-6 curves of both directions, with and without transitions, some
     * stopping */
    uint64_t seed = 4242;
    int n_bad = 0, n_stop = 0;
    for (int k = 0; k < 120; k++) {
        ta_grade_point g[7];
        ta_curve cv[6];
        size_t ng = 2 + (size_t)(5.0 * unit_random(&seed));
        double s = 0.0;
        for (size_t i = 0; i < ng; i++) {
            double grade = -8.0 + 24.0 * unit_random(&seed);
            if (i > 0)
                s += fmax(fabs(grade - g[i - 1].grade_pct) / 0.6, 5.0) + 80.0 * unit_random(&seed);
            g[i] = (ta_grade_point){ s, grade };
        }
        size_t nc = 0;
        double at = 0.0;
        while (nc < 6) {
            double start = at + 15.0 * unit_random(&seed), len = 10.0 + 50.0 * unit_random(&seed);
            if (start + len > s)
                break;
            double tr = unit_random(&seed) < 0.2 ? 0.0 : len * 0.5 * unit_random(&seed);
            cv[nc++] = (ta_curve){ start, len, 15.0 + 60.0 * unit_random(&seed), tr,
                                   unit_random(&seed) < 0.5 ? TA_CURVE_LEFT : TA_CURVE_RIGHT };
            at = start + len;
        }
        ta_centreline rc = { 2.0 + 18.0 * unit_random(&seed), g, ng, cv, nc };
        ta_speed_params rp = params(0.002 + 0.008 * unit_random(&seed), 0.05 + 0.1 * unit_random(&seed), 110.0, 1.2);
        char what[64];
        snprintf(what, sizeof what, "random track %d", k);
        n_bad += !curve_extrema_hold(&rc, &rp, 0.05, what);
        n_stop += run(&rc, &rp, 0.0, NULL).stopped;
    }
    print_message("curve extrema: 120 random tracks (%d stop), %d with a curve's maximum below a sample\n", n_stop,
                  n_bad);
    assert_int_equal(n_bad, 0);
}

/* ------------------------------------------------------------------ queries */

static void test_queries(void **state)
{
    (void)state;
    ta_centreline c = energy_track(4.0);
    ta_speed_params p = params(0.004, 0.09, 110.0, 1.2);
    samples ss = { 0 };
    ta_speed_query q[] = { { .station_m = 250.0 }, { .station_m = 0.0 }, { .station_m = 400.0 },
                           { .station_m = 102.5 } };
    ta_speed_result r;
    assert_int_equal(ta_speed_predict(solver, &c, &p, 0.5, collect, &ss, q, 4, &r), TA_OK);
    for (size_t i = 0; i < 4; i++) {
        assert_true(q[i].reached);
        size_t k = (size_t)(q[i].station_m / 0.5 + 0.5);
        expect_near("query speed", "sample at the same station", q[i].at.speed_mps, ss.v[k].speed_mps, 1e-9);
        expect_near("query time", "sample at the same station", q[i].at.time_s, ss.v[k].time_s, 1e-9);
    }
    expect_near("query time at the end", "finish time", q[2].at.time_s, r.finish_time_s, 1e-12);
    ta_speed_query bad = { .station_m = 400.5 };
    assert_int_equal(ta_speed_predict(solver, &c, &p, 0.0, NULL, NULL, &bad, 1, &r), TA_ERR_INPUT);
    free(ss.v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_energy),
        cmocka_unit_test(test_closed_form),
        cmocka_unit_test(test_load_in_curve),
        cmocka_unit_test(test_maxima_between_samples),
        cmocka_unit_test(test_fastest_end),
        cmocka_unit_test(test_queries),
        cmocka_unit_test(test_lift_off),
        cmocka_unit_test(test_load_before_stop),
        cmocka_unit_test(test_curve_extrema),
        cmocka_unit_test(test_start_speed),
        cmocka_unit_test(test_curvature_bisection),
        cmocka_unit_test(test_bad_settings),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
