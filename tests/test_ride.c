/*
 * test_ride.c - the ride (doc/physics.md section 10) against its own checks.
 *
 * Oracles and tolerances:
 *   - energy: mu = 0, no drag: v^2/2 + g (C_z(s) + z) is constant at every
 *     1 m sample between two contacts to 1e-6 relative, on a track whose
 *     grade changes (down, up), with curves (transitions), a bank blending in
 *     and out on the outside of each curve, and a start with lateral speed so
 *     that the sled climbs them; across a contact the samples' energy falls by
 *     (v sin gamma)^2 / 2 of the contact's speed and entry angle (1e-5 rel);
 *   - a straight line on a level floor without curvature: with friction and
 *     drag (both act along the velocity, so dq/ds = w/u is constant),
 *     q(s) = q0 + (w0/u0)(s - s0) at every sample to 1e-7 m, and the contact
 *     with the fillet at s0 + (toe - q0) u0/w0 (1e-6 m), gamma = atan(w0/u0)
 *     (1e-7 deg), after which the lateral speed is gone (q stays at the toe);
 *   - the equilibrium on a constant bank: level track, constant curvature,
 *     a 3 m bank on the outside, no friction or drag: started at the arc angle
 *     phi with tan(phi) = v^2 / (g R_l) (R_l the plan radius there) moving along
 *     the track, the height stays within 1e-6 m over 300 m, and in plan it runs
 *     on the circle of radius R_l about the curve's centre (1e-6 m: the plan
 *     position the figures draw); started 2 deg higher,
 *     it oscillates about it: the height goes below and above the equilibrium
 *     height at least twice each, within the energy bound;
 *   - the drop bound: on a level straight the along-track speed is conserved
 *     (the surface does not change along it), so a sled released on a bank at
 *     height h meets the far fillet at exactly tan(gamma) = sqrt(2 g h) / v
 *     (1e-6 relative), which is the bound gamma <= atan(sqrt(2 g h) / v) of
 *     section 10 met with equality; at 39.8 m/s, h = 1.59 m gives 8.0 deg
 *     (section 10 rounds the 1.595 m of 8 deg to 1.59 m: to 0.015 deg);
 *   - the 1-D model of section 9: on the centreline of a straight with grade
 *     changes, friction and drag, the ride's speed and time agree with
 *     ta_speed_predict's to 1e-7 relative at every 5 m sample;
 *   - events: an uphill outrun stops the sled (the stopping station agrees
 *     with the 1-D model's to 0.05 m); a crest the sled cannot follow
 *     (v^2 theta' > g cos theta) ends it airborne where N = -0.02 m g
 *     (TA_RIDE_AIRBORNE_G), at the station where u^2 theta' = (g cos theta +
 *     0.02 g) from energy (1e-4 m); a low wall on a bank
 *     is overtopped; a fillet on the outside of a curve gives one contact, after
 *     which the sled stays in the corner, swinging up onto the wall that carries
 *     it (there the load is v^2/(g R_l), 1%), to the finish; bad starts are
 *     refused with TA_ERR_INPUT;
 *   - the envelope (ta_ride_envelope_of) on three fillets of the example design
 *     that its nominal ride meets: its worst angle is >= every point of a
 *     brute-force grid over the box (7 x 7 lateral offsets and speeds x 3 x 3
 *     frictions and drag areas, from the same nominal state), to 2.5e-3 deg (the
 *     search rides at 1e-7, the grid at 1e-9: tests/test_ride_tolerance.c); the
 *     perturbation it reports gives its angle again (2.5e-3 deg); a wall no ride
 *     meets (the inside of the example's curve 2) is "not reached".
 */
#include <stdlib.h>
#include <string.h>

#include "ta_model.h"
#include "ta_ride.h"
#include "ta_speed.h"
#include "test_util.h"

#include "ride_oracles.h"

static ta_ride_start start_at(double s, double q, double v, double w, ta_speed_params p)
{
    return (ta_ride_start){ .station_m = s, .lateral_m = q, .speed_mps = v, .lateral_speed_mps = w,
                            .params = p, .sample_interval_m = 1.0, .stop_station_m = 0.0 };
}

static void ride_ok(const ta_centreline *c, const ta_ride_surface *sf, const ta_ride_start *st,
                    ta_ride_result *r)
{
    char msg[256] = "";
    ta_status s = ta_ride_run(c, sf, st, r, msg, sizeof msg);
    if (s != TA_OK)
        fprintf(stderr, "ta_ride_run: %s\n", msg);
    assert_int_equal(s, TA_OK);
}

/* ---- energy ----------------------------------------------------------------------- */

static void test_energy(void **state)
{
    (void)state;
    ta_grade_point gr[] = { { 0, 8 }, { 100, 14 }, { 200, 4 }, { 260, -6 }, { 320, 10 }, { 500, 10 } };
    ta_curve cv[] = { { 40, 80, 50, 15, TA_CURVE_LEFT }, { 200, 60, 60, 12, TA_CURVE_RIGHT },
                      { 330, 100, 60, 20, TA_CURVE_LEFT } };
    ta_centreline c = { 10.0, gr, 6, cv, 3 };
    /* banks on the outside of each curve (right, left, right), blending from fillets */
    ta_ride_cross_section xs[] = {
        { 0, { { 0.10, 10 }, { 0.10, 10 } }, 0, 0 },     { 40, { { 0.10, 10 }, { 3.0, 10 } }, 0, 0 },
        { 130, { { 0.10, 10 }, { 0.10, 10 } }, 0, 0 },   { 190, { { 4.0, 10 }, { 0.10, 10 } }, 0, 0 },
        { 270, { { 0.15, 10 }, { 0.10, 10 } }, 0, 0 },   { 330, { { 0.10, 10 }, { 2.5, 10 } }, 0, 0 },
    };
    ta_ride_surface sf = { 1.4, xs, 6 };
    ta_ride_start st = start_at(0.0, 0.0, 15.0, -0.8, params(0.0, 0.0));
    ta_ride_result r;
    ride_ok(&c, &sf, &st, &r);
    if (r.end != TA_RIDE_END_FINISH)
        fprintf(stderr, "ended %s at %g m\n", ta_ride_end_name(r.end), r.end_station_m);
    assert_int_equal(r.end, TA_RIDE_END_FINISH);
    assert_true(r.n_samples > 400);
    /* Oracle: energy, mu = 0, no drag (section 10), from the samples alone (not
     * the losses the ride reports): v^2/2 + g (C_z + z) is constant between two
     * contacts, to 1e-6 rel (the ride's rtol 1e-9 holds it to 4e-8, ride.c);
     * across a contact it falls, by the kinetic energy of the lateral speed
     * into the wall, 0.5 (v_c sin(entry angle))^2 of the contact's speed and
     * angle: 1e-5 rel (each E holds to 4e-8 of ~110 J/kg, 5e-6 J/kg, so the
     * difference of two is good to 1e-5 J/kg, 1.3e-6 of a ~7.5 J/kg drop). */
    double E_ref = 0.5 * 15.0 * 15.0, E_prev = E_ref, zmax = 0.0;
    size_t ic = 0;
    for (size_t i = 0; i < r.n_samples; i++) {
        const ta_ride_sample *p = &r.samples[i];
        double E = 0.5 * p->speed_mps * p->speed_mps + G * (centreline_height(&c, p->station_m) + p->height_m);
        double drop = 0.0;
        int crossed = 0;
        for (; ic < r.n_contacts && r.contacts[ic].station_m <= p->station_m; ic++, crossed++) {
            double w = r.contacts[ic].speed_mps * sin(r.contacts[ic].entry_angle_deg * DEG);
            drop += 0.5 * w * w;
        }
        if (crossed) {
            expect_rel("energy lost at the contacts since the last sample", "0.5 (v sin gamma)^2 of each contact",
                       E_prev - E, drop, 1e-5);
            E_ref = E;
        }
        expect_rel("v^2/2 + g (C_z + z) between contacts", "energy, mu = 0, no drag (section 10)", E, E_ref, 1e-6);
        E_prev = E;
        zmax = fmax(zmax, p->height_m);
    }
    assert_true(zmax > 0.3);        /* it did climb the banks */
    assert_true(r.n_banks >= 3);
    assert_true(r.n_contacts >= 2);  /* and met fillets, whose lateral energy is accounted for */
    ta_ride_result_free(&r);
}

/* ---- straight line, contact -------------------------------------------------------- */

static void test_straight_line(void **state)
{
    (void)state;
    ta_grade_point gr[] = { { 0, 0 }, { 300, 0 } };
    ta_centreline c = { 10.0, gr, 2, NULL, 0 };
    ta_ride_cross_section xs[] = { { 0, { { 0.10, 1.2 }, { 0.10, 1.2 } }, 0, 0 } };
    ta_ride_surface sf = { 1.4, xs, 1 };
    const double q0 = -0.3, v0 = 30.0, w0 = 0.4, u0 = sqrt(v0 * v0 - w0 * w0);
    ta_ride_start st = start_at(10.0, q0, v0, w0, params(0.005, 0.1));
    ta_ride_result r;
    ride_ok(&c, &sf, &st, &r);
    double s_hit = 10.0 + (0.7 - q0) * u0 / w0;
    assert_true(r.n_contacts >= 1);
    expect_near("contact station", "straight line: s0 + (toe - q0) u0 / w0", r.contacts[0].station_m, s_hit, 1e-6);
    expect_near("entry angle", "atan(w0 / u0)", r.contacts[0].entry_angle_deg, atan(w0 / u0) / DEG, 1e-7);
    assert_int_equal(r.contacts[0].side, TA_SIDE_LEFT);
    for (size_t i = 0; i < r.n_samples; i++) {
        const ta_ride_sample *p = &r.samples[i];
        double want = p->station_m < s_hit ? q0 + (w0 / u0) * (p->station_m - 10.0) : 0.7;
        expect_near("lateral", "straight line on a level floor", p->lateral_m, want, 1e-7);
    }
    assert_int_equal(r.n_contacts, 1);
    ta_ride_result_free(&r);

    /* on a slope without lateral speed: the line q = q0 */
    gr[1].grade_pct = 12.0;
    gr[0].grade_pct = 12.0;
    st = start_at(0.0, 0.25, 10.0, 0.0, params(0.005, 0.1));
    ride_ok(&c, &sf, &st, &r);
    for (size_t i = 0; i < r.n_samples; i++)
        expect_near("lateral", "no lateral force on a straight", r.samples[i].lateral_m, 0.25, 1e-9);
    ta_ride_result_free(&r);
}

/* ---- equilibrium on a bank ----------------------------------------------------------- */

static void test_bank_equilibrium(void **state)
{
    (void)state;
    const double R = 30.0, rb = 3.0, b = 0.7, phi = 40.0 * DEG;
    ta_grade_point gr[] = { { 0, 0 }, { 400, 0 } };
    ta_curve cv[] = { { 0, 400, R, 0, TA_CURVE_LEFT } };
    ta_centreline c = { 10.0, gr, 2, cv, 1 };
    ta_ride_cross_section xs[] = { { 0, { { 0.10, 1.2 }, { rb, 6.0 } }, 0, 0 } };
    ta_ride_surface sf = { 2 * b, xs, 1 };
    double Y = b + rb * sin(phi), Rl = R + Y;          /* the right side is the outside of a left curve */
    double v = sqrt(G * Rl * tan(phi));
    double q = -(b + rb * phi), z_eq = rb * (1 - cos(phi));
    ta_ride_start st = start_at(20.0, q, v, 0.0, params(0.0, 0.0));
    st.stop_station_m = 320.0;
    ta_ride_result r;
    ride_ok(&c, &sf, &st, &r);
    assert_int_equal(r.end, TA_RIDE_END_STATION);
    for (size_t i = 0; i < r.n_samples; i++) {
        const ta_ride_sample *p = &r.samples[i];
        expect_near("height on the bank", "tan(phi) = v^2 / (g R_l)", p->height_m, z_eq, 1e-6);
        expect_near("lateral y", "equilibrium", p->lateral_m, -Y, 1e-6);
        /* in plan: a circle of radius R_l about the curve's centre (0, R) */
        double psi = p->station_m / R;
        expect_near("plan x", "circle of radius R_l", p->plan_x_m, Rl * sin(psi), 1e-6);
        expect_near("plan y", "circle of radius R_l", p->plan_y_m, R - Rl * cos(psi), 1e-6);
    }
    ta_ride_result_free(&r);

    /* 2 deg higher: an oscillation about the equilibrium height */
    double phi2 = phi + 2.0 * DEG;
    st.lateral_m = -(b + rb * phi2);
    ride_ok(&c, &sf, &st, &r);
    int below = 0, above = 0, side = 1;
    double z2 = rb * (1 - cos(phi2));
    for (size_t i = 0; i < r.n_samples; i++) {
        double z = r.samples[i].height_m;
        int now = z > z_eq ? 1 : -1;
        if (now != side) {
            if (now > 0)
                above++;
            else
                below++;
            side = now;
        }
        /* the sled starts at rest across the track at z2: energy keeps it at or below z2
         * only if it started at its highest point, which it does (w = 0 at the top) */
        assert_true(z <= z2 + 1e-6);
    }
    if (below < 2 || above < 2)
        print_error("crossings of the equilibrium height: %d down, %d up\n", below, above);
    assert_true(below >= 2 && above >= 2);
    ta_ride_result_free(&r);
}

/* ---- the drop bound ---------------------------------------------------------------- */

static void test_drop_bound(void **state)
{
    (void)state;
    ta_grade_point gr[] = { { 0, 0 }, { 600, 0 } };
    ta_centreline c = { 10.0, gr, 2, NULL, 0 };
    const double rb = 4.0, b = 0.7;
    ta_ride_cross_section xs[] = { { 0, { { 0.10, 1.2 }, { rb, 6.0 } }, 0, 0 } };
    ta_ride_surface sf = { 2 * b, xs, 1 };
    /* released on the right bank at height h, moving along the track at v */
    const double v = 39.8, h_list[] = { 1.59, 0.5, 2.5 };
    for (int k = 0; k < 3; k++) {
        double h = h_list[k], phi = acos(1.0 - h / rb);
        ta_ride_start st = start_at(10.0, -(b + rb * phi), v, 0.0, params(0.0, 0.0));
        st.stop_at_contact = true;
        ta_ride_result r;
        ride_ok(&c, &sf, &st, &r);
        assert_int_equal(r.end, TA_RIDE_END_CONTACT);
        assert_int_equal(r.contacts[0].side, TA_SIDE_LEFT);
        double want = atan(sqrt(2 * G * h) / v) / DEG;
        expect_rel("entry angle", "tan(gamma) = sqrt(2 g h) / v (level straight)", r.contacts[0].entry_angle_deg,
                   want, 1e-6);
        if (k == 0)
            expect_near("entry angle", "section 10: 8 deg is a drop of 1.59 m at 39.8 m/s (1.595 m, rounded)",
                        r.contacts[0].entry_angle_deg, 8.0, 0.015);
        ta_ride_result_free(&r);
    }
}

/* ---- the 1-D model --------------------------------------------------------------------- */

typedef struct {
    ta_speed_sample s[400];
    size_t n;
} samples_1d;

static int keep(const ta_speed_sample *s, void *ctx)
{
    samples_1d *o = ctx;
    if (o->n < 400)
        o->s[o->n++] = *s;
    return 0;
}

static void test_agrees_with_1d(void **state)
{
    (void)state;
    ta_grade_point gr[] = { { 0, 3 }, { 60, 15 }, { 200, 9 }, { 300, 12 }, { 500, 6 } };
    ta_centreline c = { 8.0, gr, 5, NULL, 0 };
    ta_ride_cross_section xs[] = { { 0, { { 0.10, 1.2 }, { 0.10, 1.2 } }, 0, 0 } };
    ta_ride_surface sf = { 1.4, xs, 1 };
    ta_speed_params p = params(0.0045, 0.09);
    ta_speed_settings set;
    ta_speed_settings_defaults(&set);
    set.rel_tol = set.abs_tol = 1e-11;
    char msg[256];
    ta_speed_solver *sv = ta_speed_solver_create(&set, msg, sizeof msg);
    assert_non_null(sv);
    samples_1d *o = calloc(1, sizeof *o);
    ta_speed_result res;
    assert_int_equal(ta_speed_predict(sv, &c, &p, 5.0, keep, o, NULL, 0, &res), TA_OK);
    ta_ride_start st = start_at(0.0, 0.0, 8.0, 0.0, p);
    st.sample_interval_m = 5.0;
    ta_ride_result r;
    ride_ok(&c, &sf, &st, &r);
    assert_int_equal(r.n_samples, o->n);
    for (size_t i = 0; i < r.n_samples; i++) {
        expect_near("station", "same sampling", r.samples[i].station_m, o->s[i].station_m, 1e-9);
        expect_rel("speed", "section 9's model on the centreline of a straight", r.samples[i].speed_mps,
                   o->s[i].speed_mps, 1e-7);
        if (i > 0)
            expect_rel("time", "section 9's model", r.samples[i].time_s, o->s[i].time_s, 1e-7);
        expect_rel("g load", "section 9's model", r.samples[i].g_load, o->s[i].g_load, 1e-7);
    }
    free(o);
    ta_ride_result_free(&r);
    ta_speed_solver_free(sv);
}

/* ---- events ------------------------------------------------------------------------------ */

static void test_events(void **state)
{
    (void)state;
    ta_ride_cross_section xs[] = { { 0, { { 0.10, 1.2 }, { 0.10, 1.2 } }, 0, 0 } };
    ta_ride_surface sf = { 1.4, xs, 1 };
    ta_ride_result r;

    /* stopped on an uphill outrun: the 1-D model's stopping station */
    {
        ta_grade_point gr[] = { { 0, -12 }, { 400, -12 } };
        ta_centreline c = { 20.0, gr, 2, NULL, 0 };
        ta_speed_params p = params(0.005, 0.1);
        ta_ride_start st = start_at(0.0, 0.0, 20.0, 0.0, p);
        ride_ok(&c, &sf, &st, &r);
        assert_int_equal(r.end, TA_RIDE_END_STOPPED);
        char msg[256];
        ta_speed_solver *sv = ta_speed_solver_create(NULL, msg, sizeof msg);
        ta_speed_result res;
        assert_int_equal(ta_speed_predict(sv, &c, &p, 0.0, NULL, NULL, NULL, 0, &res), TA_OK);
        assert_true(res.stopped);
        expect_near("stopping station", "section 9's model", r.end_station_m, res.stopped_at_m, 0.05);
        ta_speed_solver_free(sv);
        ta_ride_result_free(&r);
    }
    /* airborne over a crest: the grade rises from -20% to +40% over 20 m (theta' > 0) */
    {
        ta_grade_point gr[] = { { 0, -20 }, { 20, 40 }, { 100, 40 } };
        ta_centreline c = { 30.0, gr, 3, NULL, 0 };
        ta_ride_start st = start_at(0.0, 0.0, 30.0, 0.0, params(0.0, 0.0));
        ride_ok(&c, &sf, &st, &r);
        assert_int_equal(r.end, TA_RIDE_END_AIRBORNE);
        /* N/m = g cos(theta) - u^2 theta' = -0.02 g (TA_RIDE_AIRBORNE_G), u^2 = v0^2 - 2 g C_z(s) */
        double lo = 0.0, hi = 20.0;
        for (int i = 0; i < 200; i++) {
            double s = 0.5 * (lo + hi), Gs = ta_centreline_grade(&c, s) / 100.0, dG = 0.6 / 20.0;
            double u2 = 900.0 - 2 * G * centreline_height(&c, s);
            double nm = G / sqrt(1 + Gs * Gs) - u2 * dG / (1 + Gs * Gs) + TA_RIDE_AIRBORNE_G * G;
            if (nm > 0)
                lo = s;
            else
                hi = s;
        }
        expect_near("airborne station", "N = -0.02 m g from energy", r.end_station_m, lo, 1e-4);
        ta_ride_result_free(&r);
    }
    /* a low wall on a bank: overtopped */
    {
        ta_grade_point gr[] = { { 0, 0 }, { 200, 0 } };
        ta_centreline c = { 30.0, gr, 2, NULL, 0 };
        ta_ride_cross_section low[] = { { 0, { { 2.0, 0.8 }, { 0.10, 1.2 } }, 0, 0 } };
        ta_ride_surface sl = { 1.4, low, 1 };
        ta_ride_start st = start_at(0.0, 0.0, 30.0, 5.0, params(0.0, 0.0));
        ride_ok(&c, &sl, &st, &r);
        assert_int_equal(r.end, TA_RIDE_END_OVERTOPPED);
        assert_int_equal(r.end_side, TA_SIDE_LEFT);
        /* 5 m/s across rises 5^2 / (2 g) = 1.27 m: 0.47 m over the 0.8 m wall at zero friction,
         * the rest of the lateral speed carried vertically at the lip */
        assert_true(r.overtop_by_m > 0.0 && r.overtop_by_m < 25.0 / (2 * G) - 0.8 + 1e-9);
        assert_int_equal(r.n_banks, 1);
        expect_near("highest point", "the wall", r.banks[0].max_height_m, 0.8, 1e-6);
        ta_ride_result_free(&r);
    }
    /* a fillet on the outside of a curve: one contact, then the sled rides up the
     * fillet and along the wall that carries it (no stream of vanishing contacts) */
    {
        ta_grade_point gr[] = { { 0, 0 }, { 300, 0 } };
        ta_curve cv[] = { { 0, 300, 30, 0, TA_CURVE_LEFT } };
        ta_centreline c = { 20.0, gr, 2, cv, 1 };
        ta_ride_cross_section out[] = { { 0, { { 0.10, 1.2 }, { 0.10, 3.0 } }, 0, 0 } };
        ta_ride_surface so = { 1.4, out, 1 };
        ta_ride_start st = start_at(0.0, 0.0, 20.0, 0.0, params(0.0, 0.0));
        ride_ok(&c, &so, &st, &r);
        assert_int_equal(r.n_contacts, 1);
        assert_int_equal(r.contacts[0].side, TA_SIDE_RIGHT);
        assert_int_equal(r.end, TA_RIDE_END_FINISH);
        /* it stays in the outer corner (tan phi = v^2/(g R) puts its balance at 54 deg up the
         * fillet, about which it swings onto the wall and back); on the vertical wall the load
         * is the centripetal one, v^2 / (g R_l) */
        int on_wall = 0;
        for (size_t i = 0; i < r.n_samples; i++) {
            const ta_ride_sample *p = &r.samples[i];
            if (p->station_m <= r.contacts[0].station_m)
                continue;
            assert_true(p->lateral_m <= -0.69 && p->lateral_m >= -0.8 - 1e-9);
            if (p->height_m > 0.1 + 1e-3) {
                double Rl = 30.0 - p->lateral_m, want = p->speed_mps * p->speed_mps / (G * Rl);
                expect_rel("load on the outer wall", "centripetal, v^2 / (g R_l)", p->g_load, want, 0.01);
                on_wall++;
            }
        }
        assert_true(on_wall > 3);
        ta_ride_result_free(&r);
    }
    /* bad starts */
    {
        ta_grade_point gr[] = { { 0, 0 }, { 200, 0 } };
        ta_centreline c = { 30.0, gr, 2, NULL, 0 };
        char msg[256];
        ta_ride_start st = start_at(0.0, 0.0, 30.0, 31.0, params(0.0, 0.0));
        assert_int_equal(ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg), TA_ERR_INPUT);
        st = start_at(250.0, 0.0, 30.0, 0.0, params(0.0, 0.0));
        assert_int_equal(ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg), TA_ERR_INPUT);
        st = start_at(0.0, 3.0, 30.0, 0.0, params(0.0, 0.0));   /* above the 1.2 m wall */
        assert_int_equal(ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg), TA_ERR_INPUT);
        st = start_at(0.0, 0.0, NAN, 0.0, params(0.0, 0.0));
        assert_int_equal(ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg), TA_ERR_INPUT);
        ta_ride_result_free(&r);
    }
}

/* ---- the envelope against a brute-force grid ---------------------------------------------- */

/* The value the envelope maximises, for one box point: the largest entry angle
 * of a contact on `side` between station - HALF_M and station + HALF_M (the
 * location), from the nominal state. */
#define HALF_M 10.0
/* The envelope's rides are at CVODE's 1e-7, the grid's (ta_ride_run) at 1e-9:
 * a contact's angle differs by at most this (tests/test_ride_tolerance.c) */
#define SEARCH_TOL_DEG 2.5e-3
static double grid_value(const ta_track *t, const ta_ride_start *base, double station, ta_side side,
                         const double x[4])
{
    ta_ride_start st = *base;
    st.lateral_m += x[0];
    st.lateral_speed_mps += x[1];
    st.params.friction_coeff = x[2];
    st.params.drag_area_m2 = x[3];
    ta_ride_result r;
    char msg[256];
    if (ta_ride_run(&t->centreline, &t->surface, &st, &r, msg, sizeof msg) != TA_OK)
        return 0.0;
    double v = 0.0;
    for (size_t i = 0; i < r.n_contacts; i++)
        if (r.contacts[i].side == side && fabs(r.contacts[i].station_m - station) <= HALF_M)
            v = fmax(v, r.contacts[i].entry_angle_deg);
    ta_ride_result_free(&r);
    return v;
}

static void test_envelope_vs_grid(void **state)
{
    (void)state;
    ta_track t;
    ta_diag_list d;
    ta_diag_init(&d);
    assert_int_equal(ta_track_load("tests/data/tracks/example-point-mass.yaml", &t, &d), TA_OK);
    ta_diag_free(&d);
    ta_ride_rules rr;
    ta_ride_rules_defaults(&rr);
    /* three fillets the example's nominal ride meets (trackaudit ride tracks/example-design.yaml) */
    const struct { double station; ta_side side; } sec[] = { { 540.0, TA_SIDE_RIGHT }, { 920.0, TA_SIDE_RIGHT },
                                                             { 1158.0, TA_SIDE_LEFT } };
    for (int k = 0; k < 3; k++) {
        ta_ride_envelope e;
        char msg[256];
        assert_int_equal(ta_ride_envelope_of(&t.centreline, &t.surface, &t.speed_model, G, &rr, sec[k].station - HALF_M,
                                             sec[k].station + HALF_M, sec[k].side, &e, msg, sizeof msg),
                         TA_OK);
        ta_ride_envelope_free(&e);
        assert_true(e.reached && e.from_nominal);
        assert_true(fabs(e.station_m - sec[k].station) <= HALF_M);
        assert_true(fabs(e.lateral_offset_m) <= rr.lateral_offset_m && fabs(e.lateral_speed_mps) <= rr.steering_speed_mps);
        /* the nominal state at the window's start */
        ta_ride_start nom = { .station_m = 0.0, .speed_mps = t.centreline.start_speed_mps,
                              .stop_station_m = sec[k].station - HALF_M - rr.window_m };
        ta_track_speed_params(&t, &nom.params);
        ta_ride_result r;
        assert_int_equal(ta_ride_run(&t.centreline, &t.surface, &nom, &r, msg, sizeof msg), TA_OK);
        assert_int_equal(r.end, TA_RIDE_END_STATION);
        ta_ride_start base = { .station_m = r.end_station_m, .lateral_m = r.end_lateral_m,
                               .speed_mps = r.end_speed_mps, .lateral_speed_mps = r.end_lateral_speed_mps,
                               .params = nom.params, .stop_station_m = sec[k].station + HALF_M };
        ta_ride_result_free(&r);
        /* the grid: 7 x 7 over lateral offset and speed, at 3 x 3 over friction and drag area */
        const ta_speed_model *m = &t.speed_model;
        double worst = 0.0;
        for (int i = 0; i < 7; i++)
            for (int j = 0; j < 7; j++)
                for (int a = 0; a < 3; a++)
                    for (int b = 0; b < 3; b++) {
                        double x[4] = { rr.lateral_offset_m * (i / 3.0 - 1.0), rr.steering_speed_mps * (j / 3.0 - 1.0),
                                        m->friction_coeff.lo + 0.5 * a * (m->friction_coeff.hi - m->friction_coeff.lo),
                                        m->drag_area_m2.lo + 0.5 * b * (m->drag_area_m2.hi - m->drag_area_m2.lo) };
                        worst = fmax(worst, grid_value(&t, &base, sec[k].station, sec[k].side, x));
                    }
        if (!(e.worst_angle_deg >= worst - SEARCH_TOL_DEG))
            print_error("station %g: envelope %.6f deg < grid %.6f deg (%d rides)\n", sec[k].station,
                        e.worst_angle_deg, worst, e.rides);
        assert_true(e.worst_angle_deg >= worst - SEARCH_TOL_DEG);
        assert_true(worst > 0.0);
        if (getenv("TEST_RIDE_VERBOSE"))
            fprintf(stderr, "station %g %s: envelope %.4f deg (%d rides), grid %.4f deg\n", sec[k].station,
                    ta_side_name(sec[k].side), e.worst_angle_deg, e.rides, worst);
        /* the perturbation it reports gives that angle again */
        double x[4] = { e.lateral_offset_m, e.lateral_speed_mps, e.friction_coeff, e.drag_area_m2 };
        expect_near("worst angle", "a ride from the reported perturbation", grid_value(&t, &base, sec[k].station,
                                                                                       sec[k].side, x),
                    e.worst_angle_deg, SEARCH_TOL_DEG);
    }
    /* a wall no ride of the box meets: not reached */
    ta_ride_envelope e;
    char msg[256];
    assert_int_equal(ta_ride_envelope_of(&t.centreline, &t.surface, &t.speed_model, G, &rr, 150.0, 170.0, TA_SIDE_RIGHT,
                                         &e, msg, sizeof msg),
                     TA_OK);
    assert_false(e.reached);
    assert_int_equal(e.n_contacts, 0);
    assert_true(e.rides > 100);
    ta_track_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_energy),          cmocka_unit_test(test_straight_line),
        cmocka_unit_test(test_bank_equilibrium), cmocka_unit_test(test_drop_bound),
        cmocka_unit_test(test_agrees_with_1d),  cmocka_unit_test(test_events),
        cmocka_unit_test(test_envelope_vs_grid),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
