/*
 * test_extremes.c - numerical extremes: every answer is finite or a
 * documented error, never a hang or a NaN.
 *
 * Grid (the ranges the loaders accept, and their edges):
 *   entry angle   0.01, 0.1, 1, 45, 89, 89.9, 89.99 deg
 *   turn radius   5 m, 500 m
 *   fillet radius 1 mm, 0.3 m, 0.999 R (close to the turn radius)
 *   speed         1 m/s, 60 m/s
 *   slope         -0.35, 0, +0.35 rad
 *   friction      0, 0.2
 * through ta_sim_run (every point), and ta_critical_angle / ta_worst_in_envelope
 * (the corners).  Oracle: each status is TA_OK with every output finite, or
 * TA_ERR_INPUT / TA_ERR_NUMERIC with a non-empty message (ta_sim.h, ta_search.h).
 * CVODE's step count is bounded by ta_sim_settings; a tight bound must give
 * TA_ERR_NUMERIC naming CVODE's reason, not a hang.  TA_VERBOSE=1 prints every
 * refused point with its message (today: runners stopped by friction at 1 m/s,
 * and no contact event within max_time_s, 120 s, on a fillet almost as large as
 * the turn).
 *
 * Which points are refused is checked against the physics, not a past run's
 * tally: without friction (energy conserved, the runner starting at its lowest
 * point) no runner can stop, so every frictionless point is answered; every
 * refused point is a runner stopped by friction (its message).  Each answered
 * point agrees with an rtol 1e-12 reference run, which must answer it too.
 */
#include <stdlib.h>
#include <string.h>

#include "ta_search.h"
#define TEST_SIM_INTEGRATOR /* tests of the integrator: level floors integrated too */
#include "test_sim.h"
#include "test_util.h"

static const double ANGLES_DEG[] = {0.01, 0.1, 1.0, 45.0, 89.0, 89.9, 89.99};
static const double TURN_M[] = {5.0, 500.0};
static const double SPEEDS[] = {1.0, 60.0};
static const double SLOPES[] = {-0.35, 0.0, 0.35};
static const double FRICTION[] = {0.0, 0.2};
#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

static double fillet_for(double R, int k)
{
    return k == 0 ? 0.001 : k == 1 ? 0.3 : 0.999 * R;
}

static ta_sim_input make_input(double R, double r, double slope, double speed, double mu)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_for_slope(&in.surface, R, r, slope);
    in.speed_mps = speed;
    in.friction_coeff = mu;
    in.entry_angle_rad = 10.0 * DEG;
    return in;
}

static void describe(char *buf, size_t len, const ta_sim_input *in)
{
    snprintf(buf, len, "R %g m, r %g m, slope %g rad, s %g m/s, mu %g, gamma %g deg", in->surface.turn_radius_m,
             in->surface.fillet_radius_m, in->surface.slope_rad, in->speed_mps, in->friction_coeff,
             in->entry_angle_rad / DEG);
}

static void check_result(const char *where, const ta_sim_result *r)
{
    const double v[] = {r->contact_time_s, r->release_u_rad, r->release_latitude_rad, r->release_height_m,
                        r->launch_vertical_speed_mps, r->com_vertical_speed_mps, r->release_speed_mps,
                        r->zenith_height_m, r->time_to_zenith_s, r->distance_to_zenith_m,
                        r->normal_force_entry_N, r->normal_force_release_N, r->contact_path_length_m,
                        r->energy_drift_rel, r->angular_momentum_drift_rel};
    for (size_t i = 0; i < N_OF(v); i++)
        if (!isfinite(v[i])) {
            print_error("%s: output %zu of ta_sim_result is %g\n", where, i, v[i]);
            fail();
        }
    if (r->event != TA_EVENT_TOP_OF_FILLET && r->event != TA_EVENT_CONTACT_LOST &&
        r->event != TA_EVENT_RETURNED_TO_FLOOR) {
        print_error("%s: event %d\n", where, (int)r->event);
        fail();
    }
    if (r->zenith_height_m < 0.0) {
        print_error("%s: zenith height %g < 0\n", where, r->zenith_height_m);
        fail();
    }
}

/* Returns the status after checking it is OK or a documented error with a message. */
static ta_status check_status(const char *where, ta_status st, const char *msg)
{
    if (st == TA_OK)
        return st;
    if ((st != TA_ERR_INPUT && st != TA_ERR_NUMERIC) || !msg || !*msg) {
        print_error("%s: status %d, message '%s'\n", where, (int)st, msg ? msg : "(null)");
        fail();
    }
    return st;
}

typedef struct {
    int ok, input, numeric;
} tally;

static void count(tally *t, ta_status st)
{
    if (st == TA_OK)
        t->ok++;
    else if (st == TA_ERR_INPUT)
        t->input++;
    else
        t->numeric++;
}

static void test_sim_grid(void **state)
{
    (void)state;
    tally t = {0, 0, 0};
    char where[256];
    enum { NGRID = 504 };
    static ta_sim_input grid[NGRID];
    static ta_sim_result single[NGRID], batch[NGRID];
    static ta_status single_st[NGRID], batch_st[NGRID];
    int n = 0;
    for (size_t a = 0; a < N_OF(TURN_M); a++)
        for (int k = 0; k < 3; k++)
            for (size_t b = 0; b < N_OF(SPEEDS); b++)
                for (size_t c = 0; c < N_OF(SLOPES); c++)
                    for (size_t d = 0; d < N_OF(FRICTION); d++)
                        for (size_t e = 0; e < N_OF(ANGLES_DEG); e++) {
                            double R = TURN_M[a];
                            ta_sim_input in = make_input(R, fillet_for(R, k), SLOPES[c], SPEEDS[b], FRICTION[d]);
                            in.entry_angle_rad = ANGLES_DEG[e] * DEG;
                            describe(where, sizeof where, &in);
                            ta_sim_result r;
                            ta_status st = ta_sim_run(sim, &in, &r, 0.0, NULL, NULL);
                            count(&t, check_status(where, st, ta_sim_error(sim)));
                            if (getenv("TA_VERBOSE") && st != TA_OK) print_message("%s: %s\n", where, ta_sim_error(sim));
                            if (st == TA_OK)
                                check_result(where, &r);
                            if (n < NGRID) {
                                grid[n] = in;
                                single[n] = r;
                                single_st[n] = st;
                                n++;
                            }
                        }
    /* The same points as batches (ensembles of 64 mixed geometries, speeds,
     * frictions, angles): each point fails or succeeds as it does alone, a
     * failure leaves the others of its ensemble intact, and the successes are
     * about as accurate as the single runs (oracle: the same model at rtol
     * 1e-12; same event, h_z within twice the accuracy target, 1e-6 rel + 1e-7
     * m: at these extremes, gamma 89 deg, r 1 mm at 60 m/s, single runs and
     * batches alike reach about the target, on either side of it). */
    assert_int_equal(n, NGRID);
    ta_sim_run_batch(sim, grid, NGRID, batch, batch_st);
    ta_sim_settings tight;
    ta_sim_settings_defaults(&tight);
    tight.level_floor_reduction = 0; /* the integrator */
    tight.rel_tol = 1e-12;
    tight.abs_tol = 1e-13;
    ta_sim *ref_sim = NULL;
    assert_int_equal(ta_sim_create(&tight, &ref_sim, NULL, 0), TA_OK);
    int same = 0;
    double worst_single = 0.0, worst_batch = 0.0;
    for (int i = 0; i < NGRID; i++) {
        describe(where, sizeof where, &grid[i]);
        if (batch_st[i] != single_st[i]) {
            print_error("%s: batch status %d, single %d\n", where, (int)batch_st[i], (int)single_st[i]);
            fail();
        }
        if (single_st[i] != TA_OK)
            continue;
        if (batch[i].event != single[i].event) {
            print_error("%s: batch event %s, single %s\n", where, ta_event_name(batch[i].event),
                        ta_event_name(single[i].event));
            fail();
        }
        ta_sim_result ref;
        /* the reference answers every point the default settings answer, with the
         * same event: the edges are exactly where a comparison is wanted */
        ta_status rst = ta_sim_run(ref_sim, &grid[i], &ref, 0.0, NULL, NULL);
        if (rst != TA_OK || ref.event != batch[i].event) {
            print_error("%s: the rtol 1e-12 reference gives status %d, event %s (the run: %s)\n", where, (int)rst,
                        rst == TA_OK ? ta_event_name(ref.event) : ta_sim_error(ref_sim),
                        ta_event_name(batch[i].event));
            fail();
        }
        double h = ref.zenith_height_m, target = TA_SIM_ACCURACY_REL * h + TA_SIM_ACCURACY_ABS_M;
        double e_single = fabs(single[i].zenith_height_m - h), e_batch = fabs(batch[i].zenith_height_m - h);
        worst_single = fmax(worst_single, e_single / target);
        worst_batch = fmax(worst_batch, e_batch / target);
        expect_near(where, "rtol 1e-12 run: twice the accuracy target", batch[i].zenith_height_m, h, 2.0 * target);
        same++;
    }
    ta_sim_free(ref_sim);
    print_message("extremes as batches: %d successes agree with the single runs, %d failures are the same; worst h_z "
                  "error / target: single %.2f, batch %.2f\n", same, NGRID - same, worst_single, worst_batch);
    print_message("extremes: ta_sim_run %d ok, %d input errors, %d numerical errors\n", t.ok, t.input,
                  t.numeric);
    /* 504 points: 2 R x 3 r x 2 speeds x 3 slopes x 2 frictions x 7 angles; every
     * one is inside the loaders' ranges, so none is an input error */
    assert_int_equal(t.ok + t.input + t.numeric, 504);
    assert_int_equal(t.input, 0);
    /* Which points may be refused, from the physics, not from a past run's
     * tally: the only refusal is a runner that friction stops on the fillet
     * (the model covers sliding only).  Without friction the energy
     * v^2/2 + g z is conserved; on a level or falling floor (slope >= 0) the
     * runner enters at the lowest height it can reach (z only grows up the
     * fillet, and the floor only falls along the track), so its speed never
     * falls below the entry speed: it cannot stop, and every frictionless point
     * there (168 of the 504) is answered.  A refused point, run again, must give
     * the stop's message. */
    int frictionless_refused = 0, refused_unstopped = 0, refused = 0;
    for (int i = 0; i < NGRID; i++) {
        if (single_st[i] == TA_OK)
            continue;
        refused++;
        describe(where, sizeof where, &grid[i]);
        if (grid[i].friction_coeff == 0.0 && grid[i].surface.slope_rad >= 0.0) {
            print_error("%s: refused without friction (energy is conserved: it cannot stop)\n", where);
            frictionless_refused++;
        }
        ta_sim_result again;
        ta_status st = ta_sim_run(sim, &grid[i], &again, 0.0, NULL, NULL);
        if (st != TA_ERR_NUMERIC || !strstr(ta_sim_error(sim), "the runner stopped on the fillet")) {
            print_error("%s: refused (status %d: %s), but not as a runner stopped by friction\n", where, (int)st,
                        ta_sim_error(sim));
            refused_unstopped++;
        }
    }
    print_message("extremes: %d refused, each a runner stopped by friction\n", refused);
    assert_int_equal(frictionless_refused, 0);
    assert_int_equal(refused_unstopped, 0);
    assert_int_equal(t.ok + t.numeric, 504);
}

static void test_search_grid(void **state)
{
    (void)state;
    tally tc = {0, 0, 0}, tw = {0, 0, 0};
    char where[256], msg[512];
    for (size_t a = 0; a < N_OF(TURN_M); a++)
        for (int k = 0; k < 3; k += 2)
            for (size_t b = 0; b < N_OF(SPEEDS); b++)
                for (size_t c = 0; c < N_OF(SLOPES); c += 2)
                    for (size_t d = 0; d < N_OF(FRICTION); d++) {
                        double R = TURN_M[a];
                        ta_sim_input in = make_input(R, fillet_for(R, k), SLOPES[c], SPEEDS[b], FRICTION[d]);
                        describe(where, sizeof where, &in);

                        ta_critical crit;
                        msg[0] = '\0';
                        ta_status st = ta_critical_angle(sim, &in, 1.0, TA_CRITICAL_MAX_DEG, &crit, msg, sizeof msg);
                        count(&tc, check_status(where, st, msg));
                        if (getenv("TA_VERBOSE") && st != TA_OK) print_message("%s: %s\n", where, msg);
                        if (st == TA_OK && crit.found) {
                            assert_true(isfinite(crit.angle_deg) && isfinite(crit.zenith_height_m));
                            assert_true(crit.angle_deg > 0.0 && crit.angle_deg <= TA_CRITICAL_MAX_DEG);
                        }

                        ta_worst w;
                        msg[0] = '\0';
                        st = ta_worst_in_envelope(sim, &in, 0.5, 12.0, &w, msg, sizeof msg);
                        count(&tw, check_status(where, st, msg));
                        if (st == TA_OK) {
                            assert_true(isfinite(w.angle_deg) && w.angle_deg >= 0.5 && w.angle_deg <= 12.0);
                            check_result(where, &w.at_worst);
                        }
                    }
    print_message("extremes: ta_critical_angle %d ok, %d input, %d numerical; ta_worst_in_envelope %d ok, "
                  "%d input, %d numerical\n", tc.ok, tc.input, tc.numeric, tw.ok, tw.input, tw.numeric);
    /* 32 corners: 2 R x 2 r x 2 speeds x 2 slopes x 2 frictions */
    assert_int_equal(tc.ok, 30);
    assert_int_equal(tc.input, 0);
    assert_int_equal(tc.numeric, 2);
    assert_int_equal(tw.ok, 31);
    assert_int_equal(tw.input, 0);
    assert_int_equal(tw.numeric, 1);
}

/* Envelopes and thresholds at and beyond their edges: an answer or TA_ERR_INPUT. */
static void test_search_arguments(void **state)
{
    (void)state;
    ta_sim_input in = make_input(38.0, 0.125, 0.0, 39.81, 0.0);
    char msg[512];
    ta_critical crit;
    ta_worst w;
    const double bad_max[] = {NAN, INFINITY, -1.0, 0.0, 90.0, 1e9};
    for (size_t i = 0; i < N_OF(bad_max); i++) {
        msg[0] = '\0';
        assert_int_equal(ta_critical_angle(sim, &in, 1.0, bad_max[i], &crit, msg, sizeof msg), TA_ERR_INPUT);
        assert_true(msg[0] != '\0');
    }
    const double bad_thr[] = {NAN, INFINITY, -INFINITY};
    for (size_t i = 0; i < N_OF(bad_thr); i++) {
        msg[0] = '\0';
        assert_int_equal(ta_critical_angle(sim, &in, bad_thr[i], 30.0, &crit, msg, sizeof msg), TA_ERR_INPUT);
        assert_true(msg[0] != '\0');
    }
    const double env[][2] = {{NAN, 10.0}, {1.0, NAN}, {0.0, 10.0}, {10.0, 1.0}, {1.0, 90.0}, {-5.0, 5.0}};
    for (size_t i = 0; i < N_OF(env); i++) {
        msg[0] = '\0';
        assert_int_equal(ta_worst_in_envelope(sim, &in, env[i][0], env[i][1], &w, msg, sizeof msg), TA_ERR_INPUT);
        assert_true(msg[0] != '\0');
    }
    /* the edges themselves are answers */
    assert_int_equal(ta_worst_in_envelope(sim, &in, 0.01, 89.99, &w, msg, sizeof msg), TA_OK);
    check_result("envelope (0.01, 89.99) deg", &w.at_worst);
    assert_int_equal(ta_worst_in_envelope(sim, &in, 7.0, 7.0, &w, msg, sizeof msg), TA_OK);
    assert_int_equal(ta_critical_angle(sim, &in, -1.0, 30.0, &crit, msg, sizeof msg), TA_OK);
    assert_true(crit.found);
    assert_int_equal(ta_critical_angle(sim, &in, 1.0, 89.99, &crit, msg, sizeof msg), TA_OK);
}

/* Bad simulation inputs: TA_ERR_INPUT with a message, before any integration. */
static void test_sim_bad_inputs(void **state)
{
    (void)state;
    ta_sim_result r;
    const double angles[] = {0.0, -1.0, 90.0, NAN, INFINITY};
    for (size_t i = 0; i < N_OF(angles); i++) {
        ta_sim_input in = make_input(38.0, 0.125, 0.0, 39.81, 0.0);
        in.entry_angle_rad = angles[i] * DEG;
        assert_int_equal(ta_sim_run(sim, &in, &r, 0.0, NULL, NULL), TA_ERR_INPUT);
        assert_true(ta_sim_error(sim)[0] != '\0');
    }
    ta_sim_input in = make_input(38.0, 0.125, 0.0, NAN, 0.0);
    assert_int_equal(ta_sim_run(sim, &in, &r, 0.0, NULL, NULL), TA_ERR_INPUT);
    in = make_input(38.0, 38.0, 0.0, 40.0, 0.0);
    assert_int_equal(ta_sim_run(sim, &in, &r, 0.0, NULL, NULL), TA_ERR_INPUT);
    in = make_input(38.0, 0.125, 0.0, 40.0, NAN);
    assert_int_equal(ta_sim_run(sim, &in, &r, 0.0, NULL, NULL), TA_ERR_INPUT);
}

/* A step bound CVODE cannot meet: TA_ERR_NUMERIC naming CVODE's reason, with and
 * without sampling (sampling splits the run into many CVode calls). */
static int keep_nothing(const ta_sim_sample *s, void *ctx)
{
    (void)s;
    (void)ctx;
    return 0;
}

static void test_step_bound(void **state)
{
    (void)state;
    ta_sim_settings set;
    ta_sim_settings_defaults(&set);
    set.level_floor_reduction = 0; /* the integrator */
    set.max_steps = 5;
    ta_sim *tight = NULL;
    assert_int_equal(ta_sim_create(&set, &tight, NULL, 0), TA_OK);
    ta_sim_input in = make_input(38.0, 0.125, 0.0, 39.81, 0.0);
    in.entry_angle_rad = 8.0 * DEG;
    ta_sim_result r;
    assert_int_equal(ta_sim_run(tight, &in, &r, 0.0, NULL, NULL), TA_ERR_NUMERIC);
    assert_non_null(strstr(ta_sim_error(tight), "CV_TOO_MUCH_WORK"));
    assert_int_equal(ta_sim_run(tight, &in, &r, 1e-6, keep_nothing, NULL), TA_ERR_NUMERIC);
    assert_true(ta_sim_error(tight)[0] != '\0');

    char msg[512] = "";
    ta_critical crit;
    assert_int_equal(ta_critical_angle(tight, &in, 1.0, 30.0, &crit, msg, sizeof msg), TA_ERR_NUMERIC);
    assert_non_null(strstr(msg, "CV_TOO_MUCH_WORK"));
    ta_sim_free(tight);

    /* a contact-time bound shorter than the contact */
    ta_sim_settings_defaults(&set);
    set.level_floor_reduction = 0; /* the integrator */
    set.max_time_s = 1e-4;
    assert_int_equal(ta_sim_create(&set, &tight, NULL, 0), TA_OK);
    assert_int_equal(ta_sim_run(tight, &in, &r, 0.0, NULL, NULL), TA_ERR_NUMERIC);
    assert_non_null(strstr(ta_sim_error(tight), "no contact event"));
    ta_sim_free(tight);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sim_bad_inputs),
        cmocka_unit_test(test_step_bound),
        cmocka_unit_test(test_search_arguments),
        cmocka_unit_test(test_sim_grid),
        cmocka_unit_test(test_search_grid),
    };
    return cmocka_run_group_tests_name("extremes", tests, sim_setup, sim_teardown);
}
