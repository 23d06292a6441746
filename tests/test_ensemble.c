/*
 * test_ensemble.c - the ensemble's failure paths: when CVODE fails on an
 * ensemble its running trajectories are re-run one by one, so that only the
 * one that cannot be integrated fails; the per-trajectory work bounds.
 *
 * Oracles: a single run (ta_sim_run) of the same input, which the re-run is,
 * bit for bit; the batch without the failing input, to the accuracy target
 * (an ensemble's results are as accurate as a single run's, not the same bits).
 */
#include <stdlib.h>
#include <string.h>

#include "ta_sim.h"
#include "test_sim.h"
#include "test_util.h"

/* A torus that cannot be evaluated above a latitude: its frame is NaN there,
 * so the right-hand side reports a recoverable error at every step size and
 * CVODE fails on the whole ensemble, early in the contact. */
static void (*torus_eval)(const ta_surface *, double, double, ta_surface_frame *);
#define POISON_V_RAD 0.0 /* any step away from O */

static void poisoned_eval(const ta_surface *s, double u, double v, ta_surface_frame *f)
{
    torus_eval(s, u, v, f);
    if (v > POISON_V_RAD) {
        double *d = (double *)f;
        for (size_t i = 0; i < sizeof *f / sizeof *d; i++)
            d[i] = NAN;
    }
}

static void whistler(ta_sim_input *in, double angle_deg, double friction)
{
    ta_sim_input_defaults(in);
    ta_surface_torus(&in->surface, 37.875, 0.125);
    in->speed_mps = 39.81;
    in->entry_angle_rad = angle_deg * DEG;
    in->friction_coeff = friction;
}

static void poison(ta_sim_input *in)
{
    torus_eval = in->surface.eval;
    in->surface.eval = poisoned_eval;
}

static int same_bits(const ta_sim_result *a, const ta_sim_result *b)
{
    return a->event == b->event && a->steps == b->steps && a->zenith_height_m == b->zenith_height_m &&
           a->contact_time_s == b->contact_time_s && a->release_latitude_rad == b->release_latitude_rad &&
           a->launch_vertical_speed_mps == b->launch_vertical_speed_mps &&
           a->energy_drift_rel == b->energy_drift_rel;
}

static int all_zero(const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; i++)
        if (c[i])
            return 0;
    return 1;
}

/* The retry: K trajectories, one poisoned.  CVODE fails on the ensemble, the
 * others are re-run alone and give exactly their single runs' results; the
 * poisoned one fails alone, with CVODE's reason; the batch returns its status
 * and message. */
static void retry_case(int k, int bad, double friction, int with_status)
{
    ta_sim_input in[TA_SIM_BATCH_MAX + 8];
    ta_sim_result out[TA_SIM_BATCH_MAX + 8], single[TA_SIM_BATCH_MAX + 8], clean[TA_SIM_BATCH_MAX + 8];
    ta_status status[TA_SIM_BATCH_MAX + 8];
    assert_true(k <= TA_SIM_BATCH_MAX + 8);
    for (int i = 0; i < k; i++)
        whistler(&in[i], 3.0 + 9.0 * i / k, friction);
    /* the oracles, before the poison */
    assert_int_equal(ta_sim_run_batch(sim, in, (size_t)k, clean, NULL), TA_OK);
    for (int i = 0; i < k; i++)
        assert_int_equal(ta_sim_run(sim, &in[i], &single[i], 0.0, NULL, NULL), TA_OK);
    poison(&in[bad]);
    memset(out, 0x5a, sizeof out);
    ta_status st = ta_sim_run_batch(sim, in, (size_t)k, out, with_status ? status : NULL);
    assert_int_equal(st, TA_ERR_NUMERIC);
    assert_non_null(strstr(ta_sim_error(sim), "CVODE integration failed"));
    assert_true(all_zero(&out[bad], sizeof out[bad]));
    if (with_status)
        assert_int_equal(status[bad], TA_ERR_NUMERIC);
    int differs = 0; /* does the oracle tell a re-run from an ensemble run? */
    const int ens0 = bad / TA_SIM_BATCH_MAX * TA_SIM_BATCH_MAX; /* the poisoned one's ensemble */
    const int ens1 = ens0 + TA_SIM_BATCH_MAX < k ? ens0 + TA_SIM_BATCH_MAX : k;
    for (int i = 0; i < k; i++) {
        if (i == bad)
            continue;
        if (with_status)
            assert_int_equal(status[i], TA_OK);
        expect_rel("h_z of a trajectory of the failed batch (m)", "the batch without the poisoned input, 2x target",
                   out[i].zenith_height_m, clean[i].zenith_height_m, 2.0 * TA_SIM_ACCURACY_REL);
        if (i >= ens0 && i < ens1) {
            /* in the failed ensemble: re-run alone, so its single run exactly */
            if (!same_bits(&out[i], &single[i])) {
                print_error("trajectory %d of %d (poisoned %d): not its single run's result\n", i, k, bad);
                fail();
            }
            differs |= !same_bits(&clean[i], &single[i]);
        } else if (!same_bits(&out[i], &clean[i])) {
            /* another ensemble of the batch: untouched by the failure */
            print_error("trajectory %d of %d (poisoned %d, another ensemble): changed\n", i, k, bad);
            fail();
        }
    }
    /* the ensemble's results differ from single runs in the last bits for some
     * trajectory: else the oracle could not tell that the retry ran */
    assert_true(differs || ens1 - ens0 <= 2);
    /* the simulator is whole afterwards */
    ta_sim_result again;
    int probe = bad == 0 ? 1 : 0;
    assert_int_equal(ta_sim_run(sim, &in[probe], &again, 0.0, NULL, NULL), TA_OK);
    assert_true(same_bits(&again, &single[probe]));
}

static void test_retry_after_cvode_failure(void **state)
{
    (void)state;
    retry_case(16, 5, 0.0, 1);    /* frictionless, in the middle */
    retry_case(16, 0, 0.0, 0);    /* the first, no status array */
    retry_case(9, 8, 0.02, 1);    /* friction (6 states), the last */
    retry_case(70, 66, 0.0, 1);   /* the second ensemble of a batch of 70 */
    retry_case(70, 10, 0.0, 0);   /* the first ensemble of 70, no status array */
}

/* A single run that CVODE cannot integrate fails with CVODE's reason and a
 * zeroed result (no retry: it is alone). */
static void test_single_cvode_failure(void **state)
{
    (void)state;
    ta_sim_input in;
    whistler(&in, 8.0, 0.0);
    poison(&in);
    ta_sim_result r;
    memset(&r, 0x5a, sizeof r);
    assert_int_equal(ta_sim_run(sim, &in, &r, 0.0, NULL, NULL), TA_ERR_NUMERIC);
    assert_non_null(strstr(ta_sim_error(sim), "CVODE integration failed"));
    print_message("the poisoned single run: %s\n", ta_sim_error(sim));
    assert_true(all_zero(&r, sizeof r));
}

/* The step bound holds per trajectory: with max_steps 20 the Whistler
 * contact (some hundreds of steps) fails in every trajectory of a batch, with
 * the bound named and no retry; the first by index carries the message. */
static void test_step_bound(void **state)
{
    (void)state;
    ta_sim_settings s;
    ta_sim_settings_defaults(&s);
    s.max_steps = 20;
    char msg[256];
    ta_sim *tight = ta_sim_create(&s, msg, sizeof msg);
    assert_non_null(tight);
    ta_sim_input in[12];
    ta_sim_result r[12];
    ta_status status[12];
    for (int i = 0; i < 12; i++)
        whistler(&in[i], 4.0 + 0.5 * i, i % 2 ? 0.02 : 0.0);
    in[0].speed_mps = -1.0; /* an input error first by index: its status and message win */
    assert_int_equal(ta_sim_run_batch(tight, in, 12, r, status), TA_ERR_INPUT);
    assert_non_null(strstr(ta_sim_error(tight), "speed must be"));
    for (int i = 0; i < 12; i++) {
        assert_int_equal(status[i], i == 0 ? TA_ERR_INPUT : TA_ERR_NUMERIC);
        assert_true(all_zero(&r[i], sizeof r[i]));
    }
    in[0].speed_mps = 39.81;
    assert_int_equal(ta_sim_run_batch(tight, in, 12, r, status), TA_ERR_NUMERIC);
    assert_non_null(strstr(ta_sim_error(tight), "step bound reached"));
    assert_non_null(strstr(ta_sim_error(tight), "(20 steps)"));
    ta_sim_result one;
    assert_int_equal(ta_sim_run(sim, &in[0], &one, 0.0, NULL, NULL), TA_OK);
    assert_true(one.steps > 20); /* the bound, not the physics, ended the tight runs */
    ta_sim_free(tight);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_retry_after_cvode_failure),
        cmocka_unit_test(test_single_cvode_failure),
        cmocka_unit_test(test_step_bound),
    };
    return cmocka_run_group_tests_name("ensemble", tests, sim_setup, sim_teardown);
}
