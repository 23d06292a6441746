/*
 * test_ensemble.c - the ensemble's failure paths: when CVODE fails on an
 * ensemble its running trajectories are re-run one by one, so that only the
 * one that cannot be integrated fails; the per-trajectory work bounds.
 *
 * Oracles: a single run (ta_sim_run) of the same input, which the re-run is,
 * bit for bit; the batch without the failing input, to the accuracy target
 * (an ensemble's results are as accurate as a single run's, not the same bits).
 *
 * And the engine itself (ta_ensemble.h) on a second model, a projectile
 * x'' = -g, whose events have closed forms: landing x = 0 (from zero), a
 * ceiling x = c, and the apex dip v^2 - (v0/100)^2, which is positive at both
 * ends of any step longer than the dip (grazing; the ceiling too, which x
 * can rise through and fall back from within one step).
 */
#include <stdlib.h>
#include <string.h>

#include "../src/dynamics/ta_ensemble.h"
#include "ta_sim.h"
#define TEST_SIM_INTEGRATOR /* tests of the integrator: level floors integrated too */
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
    s.level_floor_reduction = 0; /* the integrator */
    s.max_steps = 20;
    char msg[256];
    ta_sim *tight = NULL;
    assert_int_equal(ta_sim_create(&s, &tight, msg, sizeof msg), TA_OK);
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


/* ------------------------------------------------ the engine on a projectile */

enum { P_LAND, P_CEILING, P_APEX, P_NEVENT };
#define G 9.81
#define CEILING_M 10.0
#define NP 24

typedef struct {
    double v0[NP];           /* initial upward speed, m/s, by item */
    unsigned enabled[NP];    /* events on, by item */
    int item_of[TA_ENSEMBLE_MAX];
    unsigned found[NP];
    double t_found[NP], x_found[NP];
    int events_seen[NP];
    ta_ensemble *engine;
    int fail_item;           /* on_event fails this item (-1: none) */
    double t_samples[64], x_samples[64];
    int n_samples;
} projectile;

static double proj_init(void *ctx, int slot, int item, int ns, double *y, double *atol)
{
    projectile *p = ctx;
    p->item_of[slot] = item;
    y[0] = 0.0;
    y[1] = p->v0[item];
    for (int j = 0; j < ns; j++)
        atol[j] = 1e-10;
    return 1e-4;
}

static int proj_rhs(void *ctx, int slot, int ns, const double *y, double *d)
{
    (void)ctx;
    (void)slot;
    (void)ns;
    d[0] = y[1];
    d[1] = -G;
    return 0;
}

static void proj_events(void *ctx, int slot, const double *y, int exact, double *h)
{
    (void)exact;
    const projectile *p = ctx;
    unsigned on = p->enabled[p->item_of[slot]];
    double v0 = p->v0[p->item_of[slot]];
    h[P_LAND] = on & 1u << P_LAND ? y[0] : 1.0;
    h[P_CEILING] = on & 1u << P_CEILING ? CEILING_M - y[0] : 1.0;
    h[P_APEX] = on & 1u << P_APEX ? y[1] * y[1] - 1e-4 * v0 * v0 : 1.0;
}

static void proj_event(void *ctx, int slot, unsigned found, double t, const double *y, long steps, long rhs_evals)
{
    (void)steps;
    (void)rhs_evals;
    projectile *p = ctx;
    int item = p->item_of[slot];
    p->found[item] = found;
    p->t_found[item] = t;
    p->x_found[item] = y[0];
    p->events_seen[item]++;
    if (item == p->fail_item)
        ta_ensemble_fail(p->engine, slot, TA_ERR_NUMERIC, "item %d refused its event", item);
}

static int proj_sample(void *ctx, double t, const double *y)
{
    projectile *p = ctx;
    if (p->n_samples < 64) {
        p->t_samples[p->n_samples] = t;
        p->x_samples[p->n_samples] = y[0];
        p->n_samples++;
    }
    return 0;
}

static const ta_ensemble_model PROJECTILE = {
    .n_events = P_NEVENT,
    .grazing = 1u << P_APEX,
    .from_zero = 1u << P_LAND,
    .no_event = "no event",
    .no_event_why = "still flying",
    .init = proj_init,
    .rhs = proj_rhs,
    .events = proj_events,
    .on_event = proj_event,
    .sample = proj_sample,
};

static ta_ensemble *proj_engine(projectile *p, unsigned grazing)
{
    static ta_ensemble_model m;
    m = PROJECTILE;
    m.grazing = grazing;
    ta_ensemble_settings s = {1e-8, 1e-10, 10000, 100.0};
    char msg[256];
    if (ta_ensemble_create(&m, p, &s, 2, &p->engine, msg, sizeof msg) != TA_OK)
        print_error("ta_ensemble_create: %s\n", msg);
    assert_non_null(p->engine);
    p->fail_item = -1;
    return p->engine;
}

/* The expected first event of item i and its time (closed forms of x = v0 t - g t^2 / 2). */
static unsigned expected(const projectile *p, int i, double *t)
{
    double v0 = p->v0[i];
    if (p->enabled[i] & 1u << P_CEILING && v0 * v0 > 2.0 * G * CEILING_M) {
        *t = (v0 - sqrt(v0 * v0 - 2.0 * G * CEILING_M)) / G;
        return 1u << P_CEILING;
    }
    if (p->enabled[i] & 1u << P_APEX) {
        *t = 0.99 * v0 / G; /* v^2 = (v0 / 100)^2 on the way up */
        return 1u << P_APEX;
    }
    *t = 2.0 * v0 / G;
    return 1u << P_LAND;
}

/* A batch of 24 projectiles, each with some of the events on: the first
 * event of each and its time against the closed form, 1e-9 s; the same
 * from single runs; the apex dip is missed without the grazing test (the
 * steps are longer than the dip: the solution is a quadratic, which Adams
 * integrates exactly). */
static void test_engine_events(void **state)
{
    (void)state;
    projectile p;
    memset(&p, 0, sizeof p);
    for (int i = 0; i < NP; i++) {
        p.v0[i] = 2.0 + 0.75 * i;
        p.enabled[i] = i % 3 == 0 ? 1u << P_LAND : i % 3 == 1 ? (1u << P_LAND | 1u << P_APEX)
                                                              : (1u << P_LAND | 1u << P_CEILING);
    }
    /* the ceiling too: x rises through it and falls back, possibly within one step */
    ta_ensemble *e = proj_engine(&p, 1u << P_APEX | 1u << P_CEILING);
    int item[NP];
    ta_status st[NP];
    for (int i = 0; i < NP; i++)
        item[i] = i;
    assert_int_equal(ta_ensemble_run(e, NP, 2, item, st, 0.0), TA_OK);
    for (int i = 0; i < NP; i++) {
        double t;
        unsigned want = expected(&p, i, &t);
        assert_int_equal(st[i], TA_OK);
        assert_int_equal(p.events_seen[i], 1);
        if (p.found[i] != want)
            print_error("item %d v0 %g: found %u at %.9g, want %u\n", i, p.v0[i], p.found[i], p.t_found[i], want);
        assert_int_equal(p.found[i], want);
        expect_near("event time (s)", "closed form of x = v0 t - g t^2 / 2", p.t_found[i], t, 1e-9);
        expect_near("x at the event (m)", "closed form", p.x_found[i], p.v0[i] * t - 0.5 * G * t * t, 1e-8);
    }
    /* single runs: the same events */
    for (int i = 0; i < NP; i++) {
        double t_batch = p.t_found[i], t;
        assert_int_equal(ta_ensemble_run(e, 1, 2, &item[i], st, 0.0), TA_OK);
        assert_int_equal(p.found[i], expected(&p, i, &t));
        expect_near("event time alone vs in the ensemble (s)", "the ensemble is as accurate as a single run",
                    p.t_found[i], t_batch, 1e-9);
    }
    ta_ensemble_free(e);
    /* without the grazing test the dip is stepped over */
    e = proj_engine(&p, 0);
    assert_int_equal(ta_ensemble_run(e, NP, 2, item, st, 0.0), TA_OK);
    int missed = 0;
    for (int i = 1; i < NP; i += 3)
        missed += p.found[i] == 1u << P_LAND;
    print_message("apex dips missed without the grazing test: %d of %d\n", missed, NP / 3);
    assert_true(missed > 0);
    ta_ensemble_free(e);
}

/* From zero: a projectile thrown downwards is at x < 0 at the first step's
 * end, never having been armed: the landing happens there, unlocated.
 * Sampling a single run: samples at k dt (x to 1e-9 m of the closed form),
 * then the event instant last. */
static void test_engine_from_zero_and_samples(void **state)
{
    (void)state;
    projectile p;
    memset(&p, 0, sizeof p);
    p.v0[0] = -3.0;
    p.enabled[0] = 1u << P_LAND;
    p.v0[1] = 4.905; /* lands at t = 1 s */
    p.enabled[1] = 1u << P_LAND;
    ta_ensemble *e = proj_engine(&p, 0);
    int item = 0;
    ta_status st;
    assert_int_equal(ta_ensemble_run(e, 1, 2, &item, &st, 0.0), TA_OK);
    assert_int_equal(p.found[0], 1u << P_LAND);
    assert_true(p.t_found[0] > 0.0 && p.t_found[0] <= 1e-4); /* the first step (init asked 1e-4 s) */
    assert_true(p.x_found[0] < 0.0);
    item = 1;
    assert_int_equal(ta_ensemble_run(e, 1, 2, &item, &st, 0.1), TA_OK);
    expect_near("landing time (s)", "2 v0 / g", p.t_found[1], 1.0, 1e-9);
    assert_int_equal(p.n_samples, 11); /* 0, 0.1, ..., 0.9 and the landing */
    for (int k = 0; k < 10; k++) {
        expect_near("sample time (s)", "k dt", p.t_samples[k], 0.1 * k, 1e-15);
        double t = 0.1 * k;
        expect_near("x at a sample (m)", "closed form", p.x_samples[k], 4.905 * t - 0.5 * G * t * t, 1e-9);
    }
    expect_near("last sample: the event instant (s)", "the event", p.t_samples[10], p.t_found[1], 0.0);
    ta_ensemble_free(e);
}

/* Failures: one refused by the model fails alone; the message kept is the
 * first by item, whichever slot or order it came in; a note (a bad input
 * that never ran) takes part in the same rule; the step bound names itself. */
static void test_engine_failures(void **state)
{
    (void)state;
    projectile p;
    memset(&p, 0, sizeof p);
    for (int i = 0; i < 8; i++) {
        p.v0[i] = 3.0 + i;
        p.enabled[i] = 1u << P_LAND;
    }
    ta_ensemble *e = proj_engine(&p, 0);
    int item[8] = {7, 6, 5, 4, 3, 2, 1, 0}; /* slots in the reverse order of items */
    ta_status st[8];
    p.fail_item = 5;
    ta_ensemble_clear_error(e);
    assert_int_equal(ta_ensemble_run(e, 8, 2, item, st, 0.0), TA_ERR_NUMERIC);
    for (int s = 0; s < 8; s++)
        assert_int_equal(st[s], item[s] == 5 ? TA_ERR_NUMERIC : TA_OK);
    assert_string_equal(ta_ensemble_error(e), "item 5 refused its event");
    ta_ensemble_note(e, 6, "a later item's note");
    assert_string_equal(ta_ensemble_error(e), "item 5 refused its event");
    ta_ensemble_note(e, 2, "an earlier item's note");
    assert_string_equal(ta_ensemble_error(e), "an earlier item's note");
    ta_ensemble_clear_error(e);
    assert_string_equal(ta_ensemble_error(e), "");
    ta_ensemble_free(e);

    /* nothing ends a projectile without events within 5 steps */
    static ta_ensemble_model m;
    m = PROJECTILE;
    ta_ensemble_settings s = {1e-8, 1e-10, 5, 100.0};
    char msg[256];
    assert_int_equal(ta_ensemble_create(&m, &p, &s, 2, &e, msg, sizeof msg), TA_OK);
    p.engine = e;
    p.fail_item = -1;
    p.enabled[0] = 0;
    int one = 0;
    assert_int_equal(ta_ensemble_run(e, 1, 2, &one, st, 0.0), TA_ERR_NUMERIC);
    assert_non_null(strstr(ta_ensemble_error(e), "(5 steps): still flying; step bound reached (CV_TOO_MUCH_WORK)"));
    assert_true(strncmp(ta_ensemble_error(e), "no event within ", 16) == 0);
    /* a flag naming an event the model does not have is refused */
    m.grazing = 1u << P_NEVENT;
    ta_ensemble *refused = e;
    assert_int_equal(ta_ensemble_create(&m, &p, &s, 2, &refused, msg, sizeof msg), TA_ERR_INPUT);
    assert_null(refused);
    assert_non_null(strstr(msg, "its flags naming only those"));
    /* bad sizes are refused, not run */
    int many[TA_ENSEMBLE_MAX + 1] = {0};
    ta_status many_st[TA_ENSEMBLE_MAX + 1];
    assert_int_equal(ta_ensemble_run(e, TA_ENSEMBLE_MAX + 1, 2, many, many_st, 0.0), TA_ERR_INPUT);
    assert_int_equal(ta_ensemble_run(e, 1, TA_ENSEMBLE_NS_MAX + 1, many, many_st, 0.0), TA_ERR_INPUT);
    ta_ensemble_free(e);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_retry_after_cvode_failure),
        cmocka_unit_test(test_single_cvode_failure),
        cmocka_unit_test(test_step_bound),
        cmocka_unit_test(test_engine_events),
        cmocka_unit_test(test_engine_from_zero_and_samples),
        cmocka_unit_test(test_engine_failures),
    };
    return cmocka_run_group_tests_name("ensemble", tests, sim_setup, sim_teardown);
}
