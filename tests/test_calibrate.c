/*
 * test_calibrate.c - friction and drag area fitted to split times.
 *
 * Oracles and tolerances:
 *   - the bundled illustrative splits of tracks/example-design.yaml were made by
 *     tools/example_splits.py from friction 0.0045 and drag area 0.085 m^2 plus
 *     noise (sd 0.01 s): the fit recovers both within one standard error; its
 *     rms residual is the rms recomputed from rtol 1e-12 predictions (1e-6 s),
 *     at most the rms at the generating values (a least-squares minimum), and
 *     above the chi^2 (6 dof) 0.1% quantile's 0.01 sqrt(0.3811 / 8) s;
 *   - noise-free splits (the model's own prediction at friction 0.004, drag
 *     area 0.1 m^2): the fit recovers both to 1e-5 relative, rms < 1e-6 s;
 *   - one parameter fixed at its generating value: the other one is recovered
 *     within one standard error of the bundled splits;
 *   - deterministic: two fits give bit-identical numbers;
 *   - splits 20% faster than any friction >= 0 allows end on the bound
 *     friction = 0, and 50% slower ones on the bound drag area = 0: both
 *     TA_ERR_NUMERIC saying that no friction and drag area within the ranges
 *     fit these splits, with the rms residual (never "singular" or "zero
 *     Jacobian"); a split beyond where even friction 0 and drag area 0 stop
 *     the sled says so; 1 split is TA_ERR_INPUT;
 *   - the standard errors against an independent Jacobian: central differences
 *     (step 1e-3 of the value) at the fitted optimum from rtol 1e-12
 *     predictions give sigma^2 (J^T J)^-1 within 1%; the example fit takes at
 *     most 25 predictions;
 *   - 2 splits: no standard errors (NaN, 0 degrees of freedom) and the note
 *     says why; 3 splits: 1 degree of freedom, t95 = 12.706205 and the note says
 *     so; splits only before 400 m: the maximum speed (near 1,000 m) is
 *     flagged extrapolated;
 *   - Student's t: ta_student_t95(dof) against the t distribution's CDF by
 *     Simpson's rule on its density: CDF(t95) = 0.975 within 1e-6 for dof 1-30
 *     (the 6-decimal table) and 31-200 (the expansion).
 */
#include <stdlib.h>
#include <string.h>

#include "ta_speed.h"
#include "test_util.h"

#define TRACK "tracks/example-design.yaml"
#define GEN_FRICTION 0.0045      /* tools/example_splits.py */
#define GEN_DRAG_AREA_M2 0.085

static ta_track track;

static int setup(void **state)
{
    (void)state;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_track_load(TRACK, &track, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    ta_diag_free(&d);
    return st == TA_OK && track.has_centreline && track.n_timing >= 8 ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    ta_track_free(&track);
    return 0;
}

static void exact_times(const ta_speed_params *p, double *times);

static ta_calibration fit(const ta_track *t, const ta_calib_options *o, ta_status want)
{
    ta_calibration c;
    char msg[512] = "";
    ta_status st = ta_calibrate(t, o, &c, msg, sizeof msg);
    if (st != want)
        print_error("ta_calibrate: %d (%s)\n", st, msg);
    assert_int_equal(st, want);
    return c;
}

static void test_bundled_splits(void **state)
{
    (void)state;
    ta_calib_options o;
    ta_calib_options_defaults(&track, &o);
    ta_calibration c = fit(&track, &o, TA_OK);
    assert_true(c.has_stderr);
    expect_near("friction [bundled splits]", "generating value, tools/example_splits.py", c.params.friction_coeff,
                GEN_FRICTION, c.friction_stderr);
    expect_near("drag area [bundled splits]", "generating value, tools/example_splits.py", c.params.drag_area_m2,
                GEN_DRAG_AREA_M2, c.drag_area_stderr_m2);
    /* The rms residual against independent values: recomputed from rtol 1e-12
     * predictions at the fitted parameters (to 1e-6 s: the default prediction
     * tolerance over a ~40 s run is ~1e-7 s); at most the rms at the generating
     * parameters, which are inside the box the fit minimises over (the fit's
     * stop tolerance is far below 1e-6 s); and for noise of sd 0.01 s, n
     * splits and 2 fitted parameters, n rms^2 / sd^2 is chi^2 with n - 2
     * degrees of freedom, whose 0.1% quantile (6 dof: 0.3811) bounds it below. */
    size_t n = track.n_timing;
    double t_fit[64], t_gen[64], rss_fit = 0.0, rss_gen = 0.0;
    ta_speed_params gen = c.params;
    gen.friction_coeff = GEN_FRICTION;
    gen.drag_area_m2 = GEN_DRAG_AREA_M2;
    exact_times(&c.params, t_fit);
    exact_times(&gen, t_gen);
    for (size_t i = 0; i < n; i++) {
        rss_fit += (t_fit[i] - track.timing[i].time_s) * (t_fit[i] - track.timing[i].time_s);
        rss_gen += (t_gen[i] - track.timing[i].time_s) * (t_gen[i] - track.timing[i].time_s);
    }
    double rms_fit = sqrt(rss_fit / (double)n), rms_gen = sqrt(rss_gen / (double)n);
    assert_int_equal(n, 8);
    expect_near("rms residual [bundled splits]", "rtol 1e-12 predictions at the fit", c.rms_residual_s, rms_fit,
                1e-6);
    print_message("bundled: rms %.6f s at the fit, %.6f s at the generating values, chi^2 bound %.6f s\n",
                  c.rms_residual_s, rms_gen, 0.01 * sqrt(0.3811 / (double)n));
    assert_true(c.rms_residual_s <= rms_gen + 1e-6);
    assert_true(c.rms_residual_s >= 0.01 * sqrt(0.3811 / (double)n));
    assert_true(c.max_speed_stderr_mps > 0.0 && c.max_speed_stderr_mps < 1.0);
    print_message("bundled: friction %.6f +- %.6f (%.2f sd from %.4f), drag area %.6f +- %.6f (%.2f sd from "
                  "%.3f), rms %.4f s, max speed %.3f +- %.3f m/s, %d predictions\n",
                  c.params.friction_coeff, c.friction_stderr,
                  fabs(c.params.friction_coeff - GEN_FRICTION) / c.friction_stderr, GEN_FRICTION,
                  c.params.drag_area_m2, c.drag_area_stderr_m2,
                  fabs(c.params.drag_area_m2 - GEN_DRAG_AREA_M2) / c.drag_area_stderr_m2, GEN_DRAG_AREA_M2,
                  c.rms_residual_s, c.max_speed_mps, c.max_speed_stderr_mps, c.evaluations);

    /* deterministic */
    ta_calibration c2 = fit(&track, &o, TA_OK);
    assert_true(c2.params.friction_coeff == c.params.friction_coeff);
    assert_true(c2.params.drag_area_m2 == c.params.drag_area_m2);
    assert_true(c2.friction_stderr == c.friction_stderr && c2.drag_area_stderr_m2 == c.drag_area_stderr_m2);
    assert_true(c2.max_speed_mps == c.max_speed_mps && c2.max_speed_stderr_mps == c.max_speed_stderr_mps);
    assert_memory_equal(c2.predicted_s, c.predicted_s, c.n_splits * sizeof *c.predicted_s);
    ta_calibration_free(&c);
    ta_calibration_free(&c2);

    /* friction fixed at its generating value: drag area alone */
    o.fit_friction = false;
    o.base.friction_coeff = GEN_FRICTION;
    c = fit(&track, &o, TA_OK);
    expect_near("drag area [friction fixed]", "generating value", c.params.drag_area_m2, GEN_DRAG_AREA_M2,
                c.drag_area_stderr_m2);
    assert_true(isnan(c.friction_stderr));
    ta_calibration_free(&c);
}

/* The track with its splits replaced by times computed here. */
static ta_track with_times(const double *times)
{
    ta_track t = track;
    static ta_split splits[64];
    for (size_t i = 0; i < track.n_timing; i++)
        splits[i] = (ta_split){ track.timing[i].station_m, times[i] };
    t.timing = splits;
    return t;
}

static void exact_times(const ta_speed_params *p, double *times)
{
    ta_speed_settings st;
    ta_speed_settings_defaults(&st);
    st.rel_tol = st.abs_tol = 1e-12;
    char msg[256];
    ta_speed_solver *sv = ta_speed_solver_create(&st, msg, sizeof msg);
    assert_non_null(sv);
    ta_speed_query q[64];
    for (size_t i = 0; i < track.n_timing; i++)
        q[i].station_m = track.timing[i].station_m;
    ta_speed_result r;
    assert_int_equal(ta_speed_predict(sv, &track.centreline, p, 0.0, NULL, NULL, q, track.n_timing, &r), TA_OK);
    for (size_t i = 0; i < track.n_timing; i++) {
        assert_true(q[i].reached);
        times[i] = q[i].at.time_s;
    }
    ta_speed_solver_free(sv);
}

static void test_noise_free(void **state)
{
    (void)state;
    assert_true(track.n_timing <= 64);
    ta_calib_options o;
    ta_calib_options_defaults(&track, &o);
    ta_speed_params p = o.base;
    p.friction_coeff = 0.004;
    p.drag_area_m2 = 0.1;
    double times[64];
    exact_times(&p, times);
    ta_track t = with_times(times);
    ta_calibration c = fit(&t, &o, TA_OK);
    expect_rel("friction [noise-free]", "generating value", c.params.friction_coeff, 0.004, 1e-5);
    expect_rel("drag area [noise-free]", "generating value", c.params.drag_area_m2, 0.1, 1e-5);
    expect_near("rms [noise-free]", "0", c.rms_residual_s, 0.0, 1e-6);
    ta_calibration_free(&c);
}

static void test_failures(void **state)
{
    (void)state;
    ta_calib_options o;
    ta_calib_options_defaults(&track, &o);
    double times[64];
    ta_calibration c;
    char msg[512] = "";
    const double factor[2] = { 0.8, 1.5 };
    for (int k = 0; k < 2; k++) {
        for (size_t i = 0; i < track.n_timing; i++)
            times[i] = factor[k] * track.timing[i].time_s;
        ta_track t = with_times(times);
        assert_int_equal(ta_calibrate(&t, &o, &c, msg, sizeof msg), TA_ERR_NUMERIC);
        print_message("splits x %.1f: %s\n", factor[k], msg);
        assert_non_null(strstr(msg, "no friction within [0, 0.1] and drag area within [0, 2] m^2 fit these splits"));
        assert_non_null(strstr(msg, "rms residual"));
        assert_non_null(strstr(msg, k == 0 ? "friction on its bound 0" : "drag area on its bound 0"));
        assert_null(strstr(msg, "singular"));
        assert_null(strstr(msg, "zero Jacobian"));
    }
    /* a split beyond where even a sled without friction and drag stops */
    ta_track s = track;
    ta_grade_point g[] = { { 0.0, 10.0 }, { 200.0, 10.0 }, { 210.0, -20.0 }, { 500.0, -20.0 } };
    s.centreline = (ta_centreline){ 4.0, g, 4, NULL, 0 };
    ta_split beyond[2] = { { 100.0, 9.0 }, { 450.0, 40.0 } };
    s.timing = beyond;
    s.n_timing = 2;
    assert_int_equal(ta_calibrate(&s, &o, &c, msg, sizeof msg), TA_ERR_NUMERIC);
    print_message("beyond the stop: %s\n", msg);
    assert_non_null(strstr(msg, "fit these splits: even at friction 0, drag area 0 m^2 the sled stops before the "
                                "split at 450 m"));

    ta_track t = with_times(times);
    t.n_timing = 1;
    assert_int_equal(ta_calibrate(&t, &o, &c, msg, sizeof msg), TA_ERR_INPUT);
    assert_non_null(strstr(msg, "at least 2"));
}

/* The standard errors from an independent Jacobian: central differences at the
 * fitted optimum, rtol 1e-12. */
static void test_stderr_oracle(void **state)
{
    (void)state;
    ta_calib_options o;
    ta_calib_options_defaults(&track, &o);
    ta_calibration c = fit(&track, &o, TA_OK);
    assert_true(c.evaluations <= 25);
    size_t n = track.n_timing;
    double J[2][64], tp[64], tm[64];
    for (int j = 0; j < 2; j++) {
        ta_speed_params pp = c.params, pm = c.params;
        double v = j ? c.params.drag_area_m2 : c.params.friction_coeff, h = 1e-3 * v;
        if (j) {
            pp.drag_area_m2 += h;
            pm.drag_area_m2 -= h;
        } else {
            pp.friction_coeff += h;
            pm.friction_coeff -= h;
        }
        exact_times(&pp, tp);
        exact_times(&pm, tm);
        for (size_t i = 0; i < n; i++)
            J[j][i] = (tp[i] - tm[i]) / (2.0 * h);
    }
    double a[2][2] = { { 0, 0 }, { 0, 0 } }, rss = 0.0;
    for (size_t i = 0; i < n; i++) {
        for (int j = 0; j < 2; j++)
            for (int l = 0; l < 2; l++)
                a[j][l] += J[j][i] * J[l][i];
        double r = c.predicted_s[i] - track.timing[i].time_s;
        rss += r * r;
    }
    double det = a[0][0] * a[1][1] - a[0][1] * a[1][0], s2 = rss / (double)(n - 2);
    expect_rel("friction stderr", "central-difference Jacobian, rtol 1e-12", c.friction_stderr,
               sqrt(s2 * a[1][1] / det), 0.01);
    expect_rel("drag area stderr", "central-difference Jacobian, rtol 1e-12", c.drag_area_stderr_m2,
               sqrt(s2 * a[0][0] / det), 0.01);
    assert_int_equal(c.dof, 6);
    expect_near("t95, 6 dof", "t table", c.t95, 2.446912, 0.0);
    assert_false(c.max_speed_extrapolated);
    print_message("%d predictions, %d iterations; stderr %.6e / %.6e\n", c.evaluations, c.iterations,
                  c.friction_stderr, c.drag_area_stderr_m2);
    ta_calibration_free(&c);
}

/* Few splits: none, 1 degree of freedom, only near the start. */
static void test_few_splits(void **state)
{
    (void)state;
    ta_calib_options o;
    ta_calib_options_defaults(&track, &o);
    char note[256];
    ta_track t = track;
    ta_split two[2] = { track.timing[0], track.timing[track.n_timing - 1] };
    t.timing = two;
    t.n_timing = 2;
    ta_calibration c = fit(&t, &o, TA_OK);
    assert_false(c.has_stderr);
    assert_int_equal(c.dof, 0);
    assert_true(isnan(c.friction_stderr) && isnan(c.drag_area_stderr_m2) && isnan(c.max_speed_stderr_mps));
    assert_true(isnan(c.t95));
    ta_calibration_uncertainty_note(&c, note, sizeof note);
    assert_non_null(strstr(note, "2 splits fit 2 parameters exactly"));
    ta_calibration_free(&c);

    t.timing = track.timing;   /* 100, 250, 400 m */
    t.n_timing = 3;
    c = fit(&t, &o, TA_OK);
    assert_true(c.has_stderr);
    assert_int_equal(c.dof, 1);
    expect_near("t95, 1 dof", "t table", c.t95, 12.706205, 0.0);
    ta_calibration_uncertainty_note(&c, note, sizeof note);
    assert_non_null(strstr(note, "1 degree of freedom"));
    assert_non_null(strstr(note, "12.7 standard errors"));
    assert_true(c.max_speed_extrapolated);
    expect_near("last split", "400 m", c.last_split_m, 400.0, 0.0);
    assert_true(c.max_speed_station_m > 900.0);
    ta_calibration_extrapolation_note(&c, note, sizeof note);
    assert_non_null(strstr(note, "beyond the last split (400.0 m)"));
    ta_calibration_free(&c);
}

/* Student's t density (Gamma via lgamma) and its CDF by Simpson's rule. */
static double t_cdf(double x, int dof)
{
    double n = (double)dof, c = exp(lgamma((n + 1.0) / 2.0) - lgamma(n / 2.0)) / sqrt(n * M_PI);
    int m = 200000;   /* even */
    double h = x / m, s = 0.0;
    for (int i = 0; i <= m; i++) {
        double u = i * h, f = c * pow(1.0 + u * u / n, -(n + 1.0) / 2.0);
        s += (i == 0 || i == m ? 1.0 : i % 2 ? 4.0 : 2.0) * f;
    }
    return 0.5 + s * h / 3.0;
}

static void test_student_t(void **state)
{
    (void)state;
    assert_true(isnan(ta_student_t95(0)));
    for (int dof = 1; dof <= 200; dof += dof < 40 ? 1 : 20) {
        double p = t_cdf(ta_student_t95(dof), dof);
        if (!(fabs(p - 0.975) <= 1e-6))
            fail_msg("t95(%d) = %.6f: CDF %.8f, not 0.975", dof, ta_student_t95(dof), p);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_splits),
        cmocka_unit_test(test_noise_free),
        cmocka_unit_test(test_failures),
        cmocka_unit_test(test_stderr_oracle),
        cmocka_unit_test(test_few_splits),
        cmocka_unit_test(test_student_t),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
