/*
 * test_invariants.c - the CVODE contact simulation against the invariants and
 * the closed-form reduction of doc/physics.md sections 4, 5 and 7.
 *
 * Oracles and tolerances (default ta_sim_settings: tolerances from the accuracy
 * target TA_SIM_ACCURACY_REL 1e-6, i.e. rtol = atol = 5e-8):
 *   - level floor, no friction: energy |vel|^2 + 2 g z and angular momentum
 *     L = rho^2 u' about the turn axis are constant, to the accuracy target
 *     1e-6 relative, at release and at every sample of the contact phase
 *     (dt 1e-4 s, CVODE dense output);
 *   - the closed form ta_closed_form_torus (energy + L reduce the motion to v
 *     alone; an integrator-free oracle): same event, same release latitude to
 *     1e-6 rad, and the accuracy target of ta_sim.h: for h_z >= 0.1 m, launch
 *     vertical speed s_lz and zenith height h_z within 1e-6 relative; below 0.1 m
 *     (grazing releases, where the relative error of s_lz is ill-conditioned),
 *     h_z within 1e-7 m and s_lz within the speed that moves h_z by 1e-7 m,
 *     1e-7 g / s_lz; over 64 fixed-seed random cases in angle 3-15 deg, speed
 *     25-45 m/s, R 15-80 m, r 0.05-0.3 m;
 *   - the same 64 cases as one batch (ta_sim_run_batch): the same accuracy;
 *   - sloped floor: energy still conserved to 1e-6 (L is not); h_z to the
 *     accuracy target against the same model at rtol 1e-12 (no closed form);
 *   - continuity in the slope: beta = +-1e-7 moves h_z, s_lz and t_c by
 *     < 1e-5 relative; beta = 0.1 moves h_z by "a few percent" (doc/physics.md 5),
 *     asserted as between 0.1% and 20%;
 *   - friction: h_z falls strictly as mu goes 0, 0.01, 0.05; energy plus
 *     friction work stays constant to 1e-6;
 *   - com_fraction 0.5: h_z = z_release + (0.5 s_lz)^2 / (2 g), with z_release
 *     and s_lz from the closed form, to 1e-6 relative.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "ta_sim.h"
#define TEST_SIM_INTEGRATOR /* tests of the integrator: level floors integrated too */
#include "test_sim.h"
#include "test_util.h"

/* Conserved quantities hold to the accuracy target TA_SIM_ACCURACY_REL
 * (relative), at release and at every sample (measured at the default
 * tolerances: up to 2.1e-7 at release, 1.1e-7 at samples on slopes). */
#define INVARIANT_TOL TA_SIM_ACCURACY_REL
#define SAMPLE_TOL TA_SIM_ACCURACY_REL

/* A contact case: geometry, slope, speed, angle. */
typedef struct {
    double R, r, slope, speed, angle_deg;
} contact;

static ta_sim_input make_input(contact c)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_for_slope(&in.surface, c.R, c.r, c.slope);
    in.speed_mps = c.speed;
    in.entry_angle_rad = c.angle_deg * DEG;
    return in;
}

static ta_sim_result run_input(const ta_sim_input *in)
{
    ta_sim_result res;
    ta_status st = ta_sim_run(sim, in, &res, 0.0, NULL, NULL);
    if (st != TA_OK)
        print_error("ta_sim_run: %s\n", ta_sim_error(sim));
    assert_int_equal(st, TA_OK);
    return res;
}

static ta_sim_result run(contact c)
{
    ta_sim_input in = make_input(c);
    return run_input(&in);
}

static ta_sim_result closed_form(contact c, double com_fraction)
{
    ta_sim_result cf;
    assert_int_equal(
        ta_closed_form_torus(c.R, c.r, c.speed, c.angle_deg * DEG, TA_GRAVITY_MPS2, com_fraction, &cf, NULL, 0), TA_OK);
    return cf;
}

/* ------------------------------------------------- invariants per sample */

typedef struct {
    contact c;
    double g, p;           /* gravity; pitch p = R tan(beta) */
    double energy0, P0;    /* |vel|^2 + 2 g z and r_u . vel at O */
    double max_energy_rel, max_P_rel;
    long samples, P_samples;
} invariant_watch;

/* The generalised momentum of u, P = dT/du' = r_u . vel, obeys dP/dt = g p:
 * the surface is invariant under the screw motion (u, z) -> (u + e, z - p e)
 * and only gravity breaks the symmetry, by g p per unit of u.  On the torus
 * (p = 0) this is L = rho^2 u', conserved (doc/physics.md 4); on the helical tube
 * P - g p t is conserved, an independent check of the 2x2 solve with a
 * non-diagonal G (doc/physics.md 5).
 *
 * A sample holds |vel| and z' but not q' = (u', v'); recover them from
 *   z'     = r sin v v' - p u'                           (linear)
 *   |vel|^2 = (rho^2 + p^2) u'^2 - 2 p r sin v u' v' + r^2 v'^2
 * i.e. with v' = b0 + b1 u', b0 = z' / (r sin v), b1 = p / (r sin v):
 *   (rho^2 + p^2 cot^2 v) u'^2 + 2 b0 p r cos^2 v / sin v u' + b0^2 r^2 - |vel|^2 = 0,
 * whose positive root is u' (u' > 0 throughout). */
static double momentum_from_sample(const invariant_watch *w, const ta_sim_sample *s)
{
    const double r = w->c.r, p = w->p, sv = sin(s->v_rad), cv = cos(s->v_rad);
    const double rho = w->c.R - r * sv;
    double b0 = s->vertical_speed_mps / (r * sv), b1 = p / (r * sv);
    double A = rho * rho + p * p * cv * cv / (sv * sv);
    double B = 2.0 * b0 * p * r * cv * cv / sv;
    double C = b0 * b0 * r * r - s->speed_mps * s->speed_mps;
    double up = (-B + sqrt(fmax(B * B - 4.0 * A * C, 0.0))) / (2.0 * A);
    double vp = b0 + b1 * up;
    return up * (rho * rho + p * p) - vp * p * r * sv;
}

static int watch_sample(const ta_sim_sample *s, void *ctx)
{
    invariant_watch *w = ctx;
    double e = s->speed_mps * s->speed_mps + 2.0 * w->g * s->z_m;
    double de = fabs(e - w->energy0) / w->energy0;
    if (de > w->max_energy_rel)
        w->max_energy_rel = de;
    w->samples++;
    /* the recovery of u' is well conditioned for v > 0 on the torus, away
     * from the floor (sin v > 0.1) on the helical tube */
    if (sin(s->v_rad) > (w->p == 0.0 ? 0.0 : 0.1)) {
        double P = momentum_from_sample(w, s) - w->g * w->p * s->t_s;
        double dp = fabs(P - w->P0) / w->P0;
        if (dp > w->max_P_rel)
            w->max_P_rel = dp;
        w->P_samples++;
    }
    return 0;
}

/* Run c with sampling every 1e-4 s; check the invariants at every sample and
 * that sampling does not change the result. */
static ta_sim_result run_watched(contact c, invariant_watch *w)
{
    ta_sim_input in = make_input(c);
    memset(w, 0, sizeof *w);
    w->c = c;
    w->g = in.gravity_mps2;
    w->p = c.R * tan(c.slope);
    w->energy0 = c.speed * c.speed; /* z = 0 at O */
    /* at O, vel = s0 (cos gamma r_u/|r_u| + sin gamma r_v/|r_v|) and r_u . r_v = 0 */
    w->P0 = sqrt(c.R * c.R + w->p * w->p) * c.speed * cos(c.angle_deg * DEG);
    ta_sim_result res;
    ta_status st = ta_sim_run(sim, &in, &res, 1e-4, watch_sample, w);
    if (st != TA_OK)
        print_error("ta_sim_run: %s\n", ta_sim_error(sim));
    assert_int_equal(st, TA_OK);
    /* a sample at O, one per 1e-4 s, one at release */
    assert_true(w->samples >= (long)(res.contact_time_s / 1e-4) + 1);
    assert_true(w->P_samples > 0);

    /* Sampling must not change the answer.  The steps are the same (the first
     * step is set from the physics, not from the first output time), but it is
     * not bit-identical: CVODE restarts its root search at each output time, so
     * the root is bracketed differently and located to its own tolerance
     * (~1e-13 relative). */
    ta_sim_result plain = run_input(&in);
    assert_int_equal(plain.event, res.event);
    expect_rel("contact time s", "same run without sampling, 1e-10 rel", res.contact_time_s, plain.contact_time_s,
               1e-10);
    expect_near("launch vertical speed m/s", "same run without sampling, 1e-10 m/s", res.launch_vertical_speed_mps,
                plain.launch_vertical_speed_mps, 1e-10);
    return res;
}

static void test_level_floor_invariants(void **state)
{
    (void)state;
    const contact cases[] = {
        {38.0, 0.125, 0.0, 39.81, 8.0},  /* the accident case: top of fillet */
        {38.0, 0.125, 0.0, 39.81, 4.0},  /* contact lost */
        {38.0, 0.125, 0.0, 39.81, 1.5},  /* back to the floor */
        {38.0, 0.125, 0.0, 42.78, 12.0}, /* max measured speed */
        {15.0, 0.3, 0.0, 30.0, 10.0},
        {80.0, 0.05, 0.0, 45.0, 5.0},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        invariant_watch w;
        ta_sim_result r = run_watched(cases[i], &w);
        print_message("R %g r %g s0 %g gamma %g: %s, %ld samples, max |dE|/E %.2e, max |dL|/L %.2e, "
                      "result drifts %.2e / %.2e\n",
                      cases[i].R, cases[i].r, cases[i].speed, cases[i].angle_deg, ta_event_name(r.event), w.samples,
                      w.max_energy_rel, w.max_P_rel, r.energy_drift_rel, r.angular_momentum_drift_rel);
        assert_true(w.P_samples >= w.samples - 2); /* all but the samples at O and back on the floor (v = 0) */
        expect_near("max energy drift over samples", "doc/physics.md 4: conserved, 1e-6 rel", w.max_energy_rel, 0.0, SAMPLE_TOL);
        expect_near("max angular momentum drift over samples", "doc/physics.md 4: rho^2 u' conserved, 1e-6 rel",
                    w.max_P_rel, 0.0, SAMPLE_TOL);
        expect_near("energy_drift_rel", "doc/physics.md 4: conserved, 1e-6", r.energy_drift_rel, 0.0, INVARIANT_TOL);
        expect_near("angular_momentum_drift_rel", "doc/physics.md 4: conserved, 1e-6", r.angular_momentum_drift_rel, 0.0,
                    INVARIANT_TOL);
    }
}

/* ------------------------------------------------ against the closed form */

static uint64_t lcg_state = 20100212; /* fixed seed: the date of the accident */

static double lcg_uniform(double lo, double hi)
{
    lcg_state = lcg_state * 6364136223846793005ULL + 1442695040888963407ULL; /* Knuth MMIX */
    return lo + (hi - lo) * (double)(lcg_state >> 11) / 9007199254740992.0;
}

/* The accuracy target of ta_sim.h against the closed form, for one case:
 * h_z >= 0.1 m: s_lz and h_z within TA_SIM_ACCURACY_REL relative; below: h_z
 * within TA_SIM_ACCURACY_ABS_M and s_lz within the speed error that moves h_z
 * by as much, TA_SIM_ACCURACY_ABS_M g / s_lz (dh_z = s_lz ds_lz / g).
 * Returns the error of h_z and s_lz as fractions of their bounds. */
static void expect_accuracy(const char *q, const ta_sim_result *r, const ta_sim_result *cf, double *h_frac,
                            double *s_frac)
{
    double s = cf->launch_vertical_speed_mps, h = cf->zenith_height_m;
    double h_tol = h >= 0.1 ? TA_SIM_ACCURACY_REL * h : TA_SIM_ACCURACY_ABS_M;
    double s_tol = h >= 0.1 ? TA_SIM_ACCURACY_REL * s : TA_SIM_ACCURACY_ABS_M * TA_GRAVITY_MPS2 / s;
    expect_near(q, h >= 0.1 ? "closed form h_z, 1e-6 rel" : "closed form h_z < 0.1 m, 1e-7 m", r->zenith_height_m, h,
                h_tol);
    expect_near(q, h >= 0.1 ? "closed form s_lz, 1e-6 rel" : "closed form s_lz, 1e-7 m of h_z: 1e-7 g / s_lz",
                r->launch_vertical_speed_mps, s, s_tol);
    *h_frac = fabs(r->zenith_height_m - h) / h_tol;
    *s_frac = fabs(r->launch_vertical_speed_mps - s) / s_tol;
}

enum { NCASES = 64 };

static void closed_form_cases(contact *cases)
{
    uint64_t saved = lcg_state;
    lcg_state = 20100212;
    for (int i = 0; i < NCASES; i++) {
        contact *c = &cases[i];
        c->angle_deg = lcg_uniform(3.0, 15.0);
        c->speed = lcg_uniform(25.0, 45.0);
        c->R = lcg_uniform(15.0, 80.0);
        c->r = lcg_uniform(0.05, 0.3);
        c->slope = 0.0;
    }
    lcg_state = saved;
}

static void check_closed_form(const contact *cases, const ta_sim_result *res, const char *how)
{
    double worst_s = 0.0, worst_h = 0.0, worst_lat = 0.0;
    int counts[3] = {0, 0, 0};
    for (int i = 0; i < NCASES; i++) {
        const contact c = cases[i];
        const ta_sim_result *r = &res[i];
        ta_sim_result cf = closed_form(c, 1.0);
        char q[200];
        snprintf(q, sizeof q, "%s case %d (gamma %.3f deg, s0 %.3f, R %.3f, r %.4f)", how, i, c.angle_deg, c.speed,
                 c.R, c.r);
        if (r->event != cf.event) {
            print_error("%s: event %s, closed form %s\n", q, ta_event_name(r->event), ta_event_name(cf.event));
            fail();
        }
        counts[r->event]++;
        if (r->event == TA_EVENT_RETURNED_TO_FLOOR) {
            /* "release" latitude means different things here: the simulation
             * reports where contact ended (v back to 0), the closed form the
             * turning point F = 0; neither launches anything. */
            expect_near(q, "returned to floor: contact ends at v = 0, 1e-9 rad", r->release_latitude_rad, 0.0, 1e-9);
            expect_near(q, "both returned to floor: s_lz 0", r->launch_vertical_speed_mps, 0.0, 0.0);
            expect_near(q, "both returned to floor: s_lz 0", cf.launch_vertical_speed_mps, 0.0, 0.0);
            continue;
        }
        expect_near(q, "closed form release latitude, 1e-6 rad", r->release_latitude_rad, cf.release_latitude_rad,
                    1e-6);
        worst_lat = fmax(worst_lat, fabs(r->release_latitude_rad - cf.release_latitude_rad));
        double hf, sf;
        expect_accuracy(q, r, &cf, &hf, &sf);
        worst_h = fmax(worst_h, hf);
        worst_s = fmax(worst_s, sf);
    }
    print_message("%s: %d cases (%d top of fillet, %d contact lost, %d returned): worst error of h_z %.2f, of s_lz "
                  "%.2f of the accuracy target; worst release latitude error %.3e rad\n",
                  how, NCASES, counts[0], counts[1], counts[2], worst_h, worst_s, worst_lat);
    assert_true(counts[TA_EVENT_TOP_OF_FILLET] > 0 && counts[TA_EVENT_CONTACT_LOST] > 0);
}

static void test_closed_form_agreement(void **state)
{
    (void)state;
    contact cases[NCASES];
    ta_sim_result res[NCASES];
    closed_form_cases(cases);
    for (int i = 0; i < NCASES; i++)
        res[i] = run(cases[i]);
    check_closed_form(cases, res, "single runs");
}

/* The same cases as one batch: two ensembles of 32 mixed geometries and speeds.
 * Oracle: the closed form to the same accuracy (the ensemble's norm is the
 * largest over its trajectories, so each is at least as accurate as alone). */
static void test_closed_form_batch(void **state)
{
    (void)state;
    contact cases[NCASES];
    ta_sim_input in[NCASES];
    ta_sim_result res[NCASES];
    ta_status status[NCASES];
    closed_form_cases(cases);
    for (int i = 0; i < NCASES; i++)
        in[i] = make_input(cases[i]);
    assert_int_equal(ta_sim_run_batch(sim, in, 32, res, status), TA_OK);
    assert_int_equal(ta_sim_run_batch(sim, in + 32, 32, res + 32, NULL), TA_OK);
    for (int i = 0; i < 32; i++)
        assert_int_equal(status[i], TA_OK);
    check_closed_form(cases, res, "batch");
}

/* One bad input and one trajectory over its work bound do not take the batch
 * down: they are marked, the others match their single runs to the accuracy
 * target (oracle: the single run). */
static void test_batch_failures(void **state)
{
    (void)state;
    ta_sim_input in[5];
    for (int i = 0; i < 5; i++)
        in[i] = make_input((contact){38.0, 0.125, 0.0, 39.81, 2.0 + 2.5 * i});
    in[1].speed_mps = -1.0; /* bad input */
    ta_sim_result res[5];
    ta_status status[5];
    assert_int_equal(ta_sim_run_batch(sim, in, 5, res, status), TA_ERR_INPUT);
    assert_non_null(strstr(ta_sim_error(sim), "speed must be"));
    assert_int_equal(status[1], TA_ERR_INPUT);
    for (int i = 0; i < 5; i++) {
        if (i == 1)
            continue;
        assert_int_equal(status[i], TA_OK);
        ta_sim_result one = run_input(&in[i]);
        assert_int_equal(one.event, res[i].event);
        expect_near("zenith height m", "single run, accuracy target 1e-6 rel + 1e-7 m", res[i].zenith_height_m,
                    one.zenith_height_m, TA_SIM_ACCURACY_REL * one.zenith_height_m + TA_SIM_ACCURACY_ABS_M);
    }
    /* a step bound that the trajectory with the most steps alone exceeds */
    in[1].speed_mps = 39.81;
    long most = 0, fewest = 0;
    ta_sim_result single[5];
    for (int i = 0; i < 5; i++) {
        single[i] = run_input(&in[i]);
        most = single[i].steps > most ? single[i].steps : most;
        fewest = i == 0 || single[i].steps < fewest ? single[i].steps : fewest;
    }
    ta_sim_settings st;
    ta_sim_settings_defaults(&st);
    st.level_floor_reduction = 0; /* the integrator */
    st.max_steps = (most + fewest) / 2;
    ta_sim *tight = NULL;
    assert_int_equal(ta_sim_create(&st, &tight, NULL, 0), TA_OK);
    assert_int_equal(ta_sim_run_batch(tight, in, 5, res, status), TA_ERR_NUMERIC);
    assert_non_null(strstr(ta_sim_error(tight), "CV_TOO_MUCH_WORK"));
    int failed = 0;
    for (int i = 0; i < 5; i++) {
        failed += status[i] != TA_OK;
        if (status[i] == TA_OK) {
            assert_int_equal(single[i].event, res[i].event);
            expect_near("zenith height m", "single run, accuracy target 1e-6 rel + 1e-7 m", res[i].zenith_height_m,
                        single[i].zenith_height_m,
                        TA_SIM_ACCURACY_REL * single[i].zenith_height_m + TA_SIM_ACCURACY_ABS_M);
        } else {
            assert_true(res[i].steps == 0 && res[i].zenith_height_m == 0.0); /* zeroed */
        }
    }
    print_message("step bound %ld: %d of 5 trajectories failed\n", st.max_steps, failed);
    assert_true(failed >= 1 && failed < 5);
    ta_sim_free(tight);
}

/* ------------------------------------------------------------ sloped floor */

static void test_sloped_floor_energy(void **state)
{
    (void)state;
    const double slopes[] = {0.1, -0.1, 0.3, -0.3};
    const double angles[] = {3.0, 8.0, 12.0};
    for (size_t i = 0; i < sizeof slopes / sizeof slopes[0]; i++) {
        for (size_t j = 0; j < sizeof angles / sizeof angles[0]; j++) {
            contact c = {38.0, 0.125, slopes[i], 39.81, angles[j]};
            invariant_watch w;
            ta_sim_result r = run_watched(c, &w);
            print_message("slope %+.1f gamma %4.1f: %s, h_z %.4f m, max over samples |dE|/E %.2e, "
                          "|d(P - g p t)|/P %.2e; energy_drift_rel %.2e\n",
                          c.slope, c.angle_deg, ta_event_name(r.event), r.zenith_height_m, w.max_energy_rel,
                          w.max_P_rel, r.energy_drift_rel);
            expect_near("energy_drift_rel", "doc/physics.md 5: energy conserved on a slope, 1e-6", r.energy_drift_rel, 0.0,
                        INVARIANT_TOL);
            expect_near("max energy drift over samples", "doc/physics.md 5: energy conserved on a slope, 1e-6 rel",
                        w.max_energy_rel, 0.0, SAMPLE_TOL);
            expect_near("max drift of P - g p t over samples", "screw symmetry: dP/dt = g p, 1e-6 rel", w.max_P_rel,
                        0.0, SAMPLE_TOL);
        }
    }
}

/* No closed form on a slope: the oracle is the same model at rtol 1e-12, atol
 * 1e-13 (its error is 5 orders below the target).  The accuracy target of
 * ta_sim.h must hold at the default tolerances, alone and in a batch, on floors
 * sloped +-0.1 and +-0.3 rad, angles 1-15 deg. */
static void test_sloped_accuracy(void **state)
{
    (void)state;
    ta_sim_settings st;
    ta_sim_settings_defaults(&st);
    st.level_floor_reduction = 0; /* the integrator */
    st.rel_tol = 1e-12;
    st.abs_tol = 1e-13;
    ta_sim *ref = NULL;
    assert_int_equal(ta_sim_create(&st, &ref, NULL, 0), TA_OK);
    const double slopes[] = {-0.3, -0.1, 0.1, 0.3};
    enum { NA = 29 };
    double worst = 0.0;
    for (size_t i = 0; i < sizeof slopes / sizeof slopes[0]; i++) {
        ta_sim_input in[NA];
        ta_sim_result batch[NA];
        for (int j = 0; j < NA; j++)
            in[j] = make_input((contact){38.0, 0.125, slopes[i], 39.81, 1.0 + 0.5 * j});
        assert_int_equal(ta_sim_run_batch(sim, in, NA, batch, NULL), TA_OK);
        for (int j = 0; j < NA; j++) {
            ta_sim_result exact, one = run_input(&in[j]);
            assert_int_equal(ta_sim_run(ref, &in[j], &exact, 0.0, NULL, NULL), TA_OK);
            double h = exact.zenith_height_m;
            double tol = h >= 0.1 ? TA_SIM_ACCURACY_REL * h : TA_SIM_ACCURACY_ABS_M;
            char q[120];
            snprintf(q, sizeof q, "slope %+.1f gamma %.1f: h_z m", slopes[i], 1.0 + 0.5 * j);
            expect_near(q, "rtol 1e-12 run, accuracy target (1e-6 rel, 1e-7 m below 0.1 m)", one.zenith_height_m, h,
                        tol);
            expect_near(q, "rtol 1e-12 run, accuracy target, in a batch", batch[j].zenith_height_m, h, tol);
            worst = fmax(worst, fmax(fabs(one.zenith_height_m - h), fabs(batch[j].zenith_height_m - h)) / tol);
        }
    }
    print_message("sloped floors: worst error of h_z %.2f of the accuracy target\n", worst);
    ta_sim_free(ref);
}

static void test_slope_continuity(void **state)
{
    (void)state;
    const double angles[] = {4.0, 8.0}; /* contact lost, top of fillet */
    for (size_t j = 0; j < sizeof angles / sizeof angles[0]; j++) {
        contact c = {38.0, 0.125, 0.0, 39.81, angles[j]};
        ta_sim_result level = run(c);
        for (int sign = -1; sign <= 1; sign += 2) {
            c.slope = sign * 1e-7;
            ta_sim_result r = run(c);
            assert_int_equal(r.event, level.event);
            const char *o = "slope 0 result, continuity at beta = +-1e-7: 1e-5 rel";
            expect_rel("zenith height m", o, r.zenith_height_m, level.zenith_height_m, 1e-5);
            expect_rel("launch vertical speed m/s", o, r.launch_vertical_speed_mps, level.launch_vertical_speed_mps,
                       1e-5);
            expect_rel("contact time s", o, r.contact_time_s, level.contact_time_s, 1e-5);
        }
        c.slope = 0.1;
        ta_sim_result r = run(c);
        double change = r.zenith_height_m / level.zenith_height_m - 1.0;
        print_message("gamma %.0f deg: h_z %.4f m level, %.4f m at slope 0.1 (%+.2f%%)\n", angles[j],
                      level.zenith_height_m, r.zenith_height_m, 100.0 * change);
    }
    /* The size of the slope's effect at 8 deg, 39.81 m/s against the
     * independent integration of doc/physics.md 5 (+0.4% at beta 0.1, +1.6% at
     * -0.1, +7.6% and +11% at +-0.3): half a unit of the last digit quoted
     * (0.05%, and 0.5% for the 11%) plus 0.01% for everything else (the
     * accuracy target, 1e-6 rel on each h_z, is 2e-4% of the ratio). */
    const struct {
        double slope, change, tol;
    } doc[] = {{0.1, 0.004, 0.0006}, {-0.1, 0.016, 0.0006}, {0.3, 0.076, 0.0006}, {-0.3, 0.11, 0.0051}};
    contact c = {38.0, 0.125, 0.0, 39.81, 8.0};
    double level = run(c).zenith_height_m;
    for (size_t k = 0; k < sizeof doc / sizeof doc[0]; k++) {
        c.slope = doc[k].slope;
        double change = run(c).zenith_height_m / level - 1.0;
        char q[96];
        snprintf(q, sizeof q, "relative change of h_z at slope %+.1f, 8 deg", doc[k].slope);
        expect_near(q, "doc/physics.md 5, an independent integration, to its quoted digits", change, doc[k].change,
                    doc[k].tol);
    }
}

/* ----------------------------------------------------------------- friction */

static void test_friction(void **state)
{
    (void)state;
    const double mus[] = {0.0, 0.01, 0.05};
    const double slopes[] = {0.0, 0.1};
    for (size_t k = 0; k < sizeof slopes / sizeof slopes[0]; k++) {
        double last = INFINITY;
        for (size_t i = 0; i < sizeof mus / sizeof mus[0]; i++) {
            contact c = {38.0, 0.125, slopes[k], 39.81, 8.0};
            ta_sim_input in = make_input(c);
            in.friction_coeff = mus[i];
            ta_sim_result r = run_input(&in);
            print_message("slope %.1f mu %.2f: h_z %.5f m, energy_drift_rel %.2e\n", slopes[k], mus[i],
                          r.zenith_height_m, r.energy_drift_rel);
            expect_near("energy_drift_rel (with friction work)", "energy + friction work conserved, 1e-6",
                        r.energy_drift_rel, 0.0, INVARIANT_TOL);
            if (!(r.zenith_height_m < last)) {
                print_error("h_z at mu %.2f [friction dissipates: h_z falls with mu]: got %.9g, previous %.9g\n",
                            mus[i], r.zenith_height_m, last);
                fail();
            }
            last = r.zenith_height_m;
        }
    }
}

/* ---------------------------------------------------- centre-of-mass fraction */

static void test_com_fraction(void **state)
{
    (void)state;
    const double angles[] = {4.0, 8.0, 12.0};
    for (size_t j = 0; j < sizeof angles / sizeof angles[0]; j++) {
        contact c = {38.0, 0.125, 0.0, 39.81, angles[j]};
        ta_sim_input in = make_input(c);
        in.com_fraction = 0.5;
        ta_sim_result r = run_input(&in), cf = closed_form(c, 1.0);
        double g = TA_GRAVITY_MPS2, sz = 0.5 * cf.launch_vertical_speed_mps;
        expect_rel("zenith height m", "closed form z_release + (0.5 s_lz)^2 / (2 g), 1e-6 rel", r.zenith_height_m,
                   cf.release_height_m + sz * sz / (2.0 * g), 1e-6);
        expect_rel("com vertical speed m/s", "0.5 x the runner's, 1e-15 rel", r.com_vertical_speed_mps,
                   0.5 * r.launch_vertical_speed_mps, 1e-15);
        expect_rel("time to zenith s", "closed form 0.5 s_lz / g, 1e-6 rel", r.time_to_zenith_s, sz / g, 1e-6);
    }
}

/* A contact that outlasts the time bound is a numerical failure with a message
 * naming the bound, not a hang (oracle: the settings' bound). */
static void test_time_bound(void **state)
{
    (void)state;
    ta_sim_settings st;
    ta_sim_settings_defaults(&st);
    st.level_floor_reduction = 0; /* the integrator */
    st.max_time_s = 0.01; /* the paper's contact lasts 0.041 s */
    ta_sim *short_sim = NULL;
    assert_int_equal(ta_sim_create(&st, &short_sim, NULL, 0), TA_OK);
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_torus(&in.surface, 38.0, 0.125);
    in.speed_mps = 39.81;
    in.entry_angle_rad = 8.0 * M_PI / 180.0;
    ta_sim_result r;
    assert_int_equal(ta_sim_run(short_sim, &in, &r, 0.0, NULL, NULL), TA_ERR_NUMERIC);
    assert_non_null(strstr(ta_sim_error(short_sim), "no contact event within 0.01 s"));
    ta_sim_free(short_sim);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_time_bound),
        cmocka_unit_test(test_level_floor_invariants),
        cmocka_unit_test(test_closed_form_agreement),
        cmocka_unit_test(test_closed_form_batch),
        cmocka_unit_test(test_batch_failures),
        cmocka_unit_test(test_sloped_floor_energy),
        cmocka_unit_test(test_sloped_accuracy),
        cmocka_unit_test(test_slope_continuity),
        cmocka_unit_test(test_friction),
        cmocka_unit_test(test_com_fraction),
    };
    return cmocka_run_group_tests_name("invariants", tests, sim_setup, sim_teardown);
}
