/*
 * test_calibrate.c - friction and drag area fitted to split times.
 *
 * Oracles and tolerances:
 *   - the bundled illustrative splits of tracks/example-design.yaml were made by
 *     tools/example_splits.py from friction 0.0045 and drag area 0.085 m^2 plus
 *     noise (sd 0.01 s): the fit recovers both within one standard error, its
 *     rms residual is of the noise's size (0.002-0.02 s);
 *   - noise-free splits (the model's own prediction at friction 0.004, drag
 *     area 0.1 m^2): the fit recovers both to 1e-5 relative, rms < 1e-6 s;
 *   - one parameter fixed at its generating value: the other one is recovered
 *     within one standard error of the bundled splits;
 *   - deterministic: two fits give bit-identical numbers;
 *   - splits 20% faster than any friction >= 0 allows end on the bound
 *     friction = 0: TA_ERR_NUMERIC with the reason; 1 split is TA_ERR_INPUT.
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
    expect_near("rms residual [bundled splits]", "noise sd 0.01 s", c.rms_residual_s, 0.011, 0.009);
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
    for (size_t i = 0; i < track.n_timing; i++)
        times[i] = 0.8 * track.timing[i].time_s;
    ta_track t = with_times(times);
    ta_calibration c;
    char msg[512] = "";
    assert_int_equal(ta_calibrate(&t, &o, &c, msg, sizeof msg), TA_ERR_NUMERIC);
    assert_non_null(strstr(msg, "bound"));
    print_message("too fast: %s\n", msg);

    t.n_timing = 1;
    assert_int_equal(ta_calibrate(&t, &o, &c, msg, sizeof msg), TA_ERR_INPUT);
    assert_non_null(strstr(msg, "at least 2"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_splits),
        cmocka_unit_test(test_noise_free),
        cmocka_unit_test(test_failures),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
