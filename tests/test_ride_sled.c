/*
 * test_ride_sled.c - the steered sled (doc/physics.md section 11) against the
 * section's own checks.
 *
 * Oracles and tolerances:
 *   - the point mass as the special case: with mu_lat = 0 and every driver
 *     error switched on (late steer, heading bias and kick, offset, no
 *     anticipation), the sled's first contact is the point mass's (section 10)
 *     within 1e-5 m of station and 1e-5 deg of entry angle, and a different
 *     start heading psi_0 changes nothing (the same tolerances), on a curve the
 *     passive point mass leaves into the inside exit fillet;
 *   - energy: mu = mu_lat = 0, no drag: v^2/2 + g (C_z + z) constant at every
 *     1 m sample to 1e-5 relative; with mu_lat = 0.3 (and mu = 0, no drag) it
 *     never rises (1e-9 relative slack per sample) and energy plus the grip
 *     work (the sled's work_jpkg, which integrates section 11's power) is
 *     constant to 1e-5 relative; with friction and drag too, energy plus all
 *     the works constant to 1e-5 relative;
 *   - the heading kick: the heading at the kick station is the unkicked ride's
 *     plus 2 deg (1e-6 deg), in a left curve and on the straight after it;
 *   - the constant-bank equilibrium: level, curvature 1/R, a 3 m bank on the
 *     outside, no friction or drag: started on the quasi-static line (tan phi
 *     = v^2 / (g R_l)) the height stays at equilibrium and v_perp at 0 within
 *     1e-9 over 400 m; started 0.1 rad below, the steered sled is within 1 mm
 *     of the line at its speed (the equilibrium height for the sample's speed)
 *     200 m on, where the passive point mass still oscillates by more than
 *     0.1 m; with the aim 0.3 m up the bank the settled heading is pure
 *     pursuit's aim angle (1e-4 m of q) and the sled at least 0.2 m above the
 *     line;
 *   - omega_f on a bank's horizontal circle is v cos(phi) / R_l (1e-12
 *     relative) and a central difference of the frame (with the turning of
 *     the (H, N, Z) axes, k s' Z x e_s) agrees to 1e-7 relative;
 *   - banks of 0.5-3 m entered at 22 m/s (R 30 m) through 40-80 m transitions:
 *     the highest point on the bank is within 1.05x the equilibrium height
 *     at the sled's speed there; through 10-20 m within 1.8x; no contact on
 *     the inside exit fillet, and through 20-80 m the ride reaches the finish
 *     (no overtop, no airborne; through 10 m the 1.5 m bank's 10 m blend-out
 *     leaves the sled airborne at the exit, which is reported, not checked);
 *   - a ride resumed from its trace is the ride from the start to the same
 *     station, bit for bit (ride_engine.h's contract), every 3.7 m of a bank
 *     entry whose look points cross the bank's ends.
 */
#include <stdlib.h>
#include <string.h>

#include "ride_engine.h"
#include "ride_surface.h"
#include "ta_ride.h"
#include "test_util.h"

#include "ride_oracles.h"

static ta_ride_start sled_start(double s, double q, double v, double w, ta_speed_params p)
{
    ta_ride_start st = { .station_m = s, .lateral_m = q, .speed_mps = v, .lateral_speed_mps = w,
                         .params = p, .sample_interval_m = 1.0, .stop_station_m = 0.0,
                         .model = TA_RIDE_SLED };
    ta_ride_sled_defaults(&st.sled);
    return st;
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

static double energy(const ta_centreline *c, const ta_ride_sample *p)
{
    return 0.5 * p->speed_mps * p->speed_mps + G * (centreline_height(c, p->station_m) + p->height_m);
}

/* ---- a curve entered through a transition ------------------------------------------ */

/* Level track: 60 m straight, a left curve of radius R with transitions T,
 * its constant part 120 m, 100 m straight after it.  The right (outer) corner
 * blends from a 0.1 m fillet to the bank rb over the entry transition and back
 * over the exit transition; the left (inner) side is a 0.125 m fillet (the
 * inside exit fillet), walls 1 m over the floor inside and 1 m over the bank's
 * top outside; floor 1.4 m. */
typedef struct {
    ta_grade_point gr[2];
    ta_curve cv[1];
    ta_ride_cross_section xs[4];
    ta_centreline c;
    ta_ride_surface sf;
} bank_track;

static void bank_track_make(bank_track *t, double R, double T, double rb)
{
    const double a = 60.0, len = 120.0 + 2 * T, end = a + len + 100.0;
    t->gr[0] = (ta_grade_point){ 0, 0 };
    t->gr[1] = (ta_grade_point){ end, 0 };
    t->cv[0] = (ta_curve){ a, len, R, T, TA_CURVE_LEFT };
    const double hi = rb + 1.0, in = 1.0;
    t->xs[0] = (ta_ride_cross_section){ a, { { 0.125, in }, { 0.10, hi } }, 0, 0 };
    t->xs[1] = (ta_ride_cross_section){ a + T, { { 0.125, in }, { rb, hi } }, 0, 0 };
    t->xs[2] = (ta_ride_cross_section){ a + len - T, { { 0.125, in }, { rb, hi } }, 0, 0 };
    t->xs[3] = (ta_ride_cross_section){ a + len, { { 0.125, in }, { 0.10, hi } }, 0, 0 };
    t->c = (ta_centreline){ 22.0, t->gr, 2, t->cv, 1 };
    t->sf = (ta_ride_surface){ 1.4, t->xs, 4 };
}

/* The equilibrium inclination on a level bank: tan(phi) = v^2 / (g (R + b + rb sin phi)). */
static double equilibrium_phi(double v, double R, double b, double rb)
{
    double phi = 0.5;
    for (int i = 0; i < 200; i++)
        phi = atan(v * v / (G * (R + b + rb * sin(phi))));
    return phi;
}

/* ---- mu_lat = 0 is the point mass ------------------------------------------------- */

static void test_no_grip_is_point_mass(void **state)
{
    (void)state;
    bank_track t;
    bank_track_make(&t, 30.0, 40.0, 1.5);
    ta_ride_start pm = sled_start(0.0, 0.0, 22.0, 0.0, params(0.0042, 0.1));
    pm.model = TA_RIDE_POINT_MASS;
    pm.stop_at_contact = true;
    ta_ride_result a;
    ride_ok(&t.c, &t.sf, &pm, &a);
    if (a.end != TA_RIDE_END_CONTACT)
        print_error("the passive point mass ends '%s', not at a contact\n", ta_ride_end_name(a.end));
    assert_int_equal(a.end, TA_RIDE_END_CONTACT);
    ta_ride_start sl = pm;
    sl.model = TA_RIDE_SLED;
    sl.sled.grip = 0.0;
    sl.sled.driver.anticipation_s = 0.0;
    sl.sled.errors = (ta_ride_driver_errors){ .late_steer_s = 0.4, .heading_bias_deg = 1.0, .heading_kick_deg = 2.0,
                                              .kick_station_m = 150.0, .offset_m = 0.3 };
    for (int k = 0; k < 2; k++) {
        sl.sled.heading_given = k == 1;
        sl.sled.heading_rad = 0.3;
        ta_ride_result b;
        ride_ok(&t.c, &t.sf, &sl, &b);
        assert_int_equal(b.end, TA_RIDE_END_CONTACT);
        assert_int_equal(b.contacts[0].side, a.contacts[0].side);
        const char *o = k ? "section 11: mu_lat = 0 is section 10, whatever psi_0"
                          : "section 11: mu_lat = 0 is section 10, with any driver error";
        expect_near("first contact station", o, b.contacts[0].station_m, a.contacts[0].station_m, 1e-5);
        expect_near("first contact angle", o, b.contacts[0].entry_angle_deg, a.contacts[0].entry_angle_deg, 1e-5);
        printf("# mu_lat = 0 (%s): first contact %.9f m vs %.9f m, %.9f deg vs %.9f deg\n",
               k ? "psi_0 = 0.3 rad" : "errors on", b.contacts[0].station_m, a.contacts[0].station_m,
               b.contacts[0].entry_angle_deg, a.contacts[0].entry_angle_deg);
        ta_ride_result_free(&b);
    }
    ta_ride_result_free(&a);
}

/* ---- energy ----------------------------------------------------------------------- */

static void energy_check(const ta_centreline *c, const ta_ride_surface *sf, ta_ride_start *st, bool dissipates,
                         const char *what)
{
    ta_ride_result r;
    ride_ok(c, sf, st, &r);
    assert_true(r.n_samples > 100);
    /* each contact removes w^2/2 (its lateral speed into the wall): added back */
    double e0 = energy(c, &r.samples[0]), worst = 0.0, worst_rise = 0.0, prev = e0, lost = 0.0;
    size_t k = 0;
    for (size_t i = 0; i < r.n_samples; i++) {
        const ta_ride_sample *p = &r.samples[i];
        while (k < r.n_contacts && r.contacts[k].station_m <= p->station_m) {
            lost += 0.5 * r.contacts[k].lateral_speed_mps * r.contacts[k].lateral_speed_mps;
            k++;
        }
        double e = energy(c, p) + lost;
        double total = dissipates ? e + p->work_jpkg : e;
        worst = fmax(worst, fabs(total - e0) / e0);
        worst_rise = fmax(worst_rise, (e - prev) / e0);
        prev = e;
    }
    printf("# %s: %zu samples, %zu contacts, worst |E + W - E0| / E0 = %.3g, largest rise %.3g\n", what,
           r.n_samples, r.n_contacts, worst, worst_rise);
    if (worst > 1e-5)
        print_error("%s: energy (plus the works) drifts by %g relative (tolerance 1e-5)\n", what, worst);
    assert_true(worst <= 1e-5);
    if (dissipates) {
        if (worst_rise > 1e-9)
            print_error("%s: the energy rises by %g relative between samples\n", what, worst_rise);
        assert_true(worst_rise <= 1e-9);
    }
    ta_ride_result_free(&r);
}

static void test_energy(void **state)
{
    (void)state;
    /* test_ride.c's energy track: grade changes, three curves, banks blending in and out */
    ta_grade_point gr[] = { { 0, 8 }, { 100, 14 }, { 200, 4 }, { 260, -6 }, { 320, 10 }, { 500, 10 } };
    ta_curve cv[] = { { 40, 80, 50, 15, TA_CURVE_LEFT }, { 200, 60, 60, 12, TA_CURVE_RIGHT },
                      { 330, 100, 60, 20, TA_CURVE_LEFT } };
    ta_centreline c = { 10.0, gr, 6, cv, 3 };
    ta_ride_cross_section xs[] = {
        { 0, { { 0.10, 10 }, { 0.10, 10 } }, 0, 0 },     { 40, { { 0.10, 10 }, { 3.0, 10 } }, 0, 0 },
        { 130, { { 0.10, 10 }, { 0.10, 10 } }, 0, 0 },   { 190, { { 4.0, 10 }, { 0.10, 10 } }, 0, 0 },
        { 270, { { 0.15, 10 }, { 0.10, 10 } }, 0, 0 },   { 330, { { 0.10, 10 }, { 2.5, 10 } }, 0, 0 },
    };
    ta_ride_surface sf = { 1.4, xs, 6 };
    ta_ride_start st = sled_start(0.0, 0.0, 15.0, -0.8, params(0.0, 0.0));
    st.sled.grip = 0.0;
    energy_check(&c, &sf, &st, false, "mu = mu_lat = 0, no drag");
    st.sled.grip = 0.3;
    energy_check(&c, &sf, &st, true, "mu = 0, mu_lat = 0.3, no drag");
    st.sled.errors = (ta_ride_driver_errors){ .late_steer_s = 0.3, .heading_kick_deg = 2.0, .kick_station_m = 120.0 };
    energy_check(&c, &sf, &st, true, "mu = 0, mu_lat = 0.3, late steer and a kick");
    st.params = params(0.0042, 0.1);
    energy_check(&c, &sf, &st, true, "mu = 0.0042, mu_lat = 0.3, drag");
}

/* ---- the heading kick -------------------------------------------------------------- */

/* Section 11: a kick is a station event psi += sign(k) delta_psi, towards the
 * curve's inside (left in a left curve); on a straight after a curve, towards
 * that curve's inside.  Oracle: the same ride without the kick, to the kick
 * station; the heading there differs by delta_psi (1e-6 deg: both rides
 * integrate the same motion to it within their tolerance). */
static void test_heading_kick(void **state)
{
    (void)state;
    bank_track t;
    bank_track_make(&t, 30.0, 40.0, 1.5);   /* left curve 60-300 m, straight after it */
    const double at[] = { 150.0, 320.0 };
    for (int i = 0; i < 2; i++) {
        ta_ride_start st = sled_start(0.0, 0.0, 22.0, 0.0, params(0.0042, 0.1));
        ta_ride_result a, b;
        ride_ok(&t.c, &t.sf, &st, &a);
        st.sled.errors.heading_kick_deg = 2.0;
        st.sled.errors.kick_station_m = at[i];
        ride_ok(&t.c, &t.sf, &st, &b);
        const ta_ride_sample *pa = NULL, *pb = NULL;
        for (size_t k = 0; k < a.n_samples; k++)
            if (a.samples[k].station_m == at[i])
                pa = &a.samples[k];
        for (size_t k = 0; k < b.n_samples; k++)
            if (b.samples[k].station_m == at[i])
                pb = &b.samples[k];
        assert_non_null(pa);
        assert_non_null(pb);
        printf("# kick of 2 deg at %.0f m: heading %.9f deg against %.9f deg without it\n", at[i], pb->heading_deg,
               pa->heading_deg);
        expect_near("heading jump", "section 11: psi += sign(k) delta_psi (left curve, and the straight after it)",
                    pb->heading_deg - pa->heading_deg, 2.0, 1e-6);
        ta_ride_result_free(&a);
        ta_ride_result_free(&b);
    }
}

/* ---- the constant bank ------------------------------------------------------------- */

static void test_bank_equilibrium(void **state)
{
    (void)state;
    const double R = 30.0, rb = 3.0, b = 0.7, phi = 40.0 * DEG;
    ta_grade_point gr[] = { { 0, 0 }, { 800, 0 } };
    ta_curve cv[] = { { 0, 800, R, 0, TA_CURVE_LEFT } };
    ta_centreline c = { 10.0, gr, 2, cv, 1 };
    ta_ride_cross_section xs[] = { { 0, { { 0.10, 1.2 }, { rb, 6.0 } }, 0, 0 } };
    ta_ride_surface sf = { 2 * b, xs, 1 };
    const double Rl = R + b + rb * sin(phi), v = sqrt(G * Rl * tan(phi)), z_eq = rb * (1 - cos(phi));
    ta_ride_start st = sled_start(20.0, -(b + rb * phi), v, 0.0, params(0.0, 0.0));
    st.stop_station_m = 420.0;
    ta_ride_result r;
    ride_ok(&c, &sf, &st, &r);
    assert_int_equal(r.end, TA_RIDE_END_STATION);
    double worst_z = 0.0, worst_slip = 0.0;
    for (size_t i = 0; i < r.n_samples; i++) {
        worst_z = fmax(worst_z, fabs(r.samples[i].height_m - z_eq));
        worst_slip = fmax(worst_slip, fabs(r.samples[i].slip_mps));
    }
    printf("# on the line over 400 m: |z - z_eq| <= %.3g m, |v_perp| <= %.3g m/s\n", worst_z, worst_slip);
    expect_near("height on the line", "section 11: tan(phi) = v^2 / (g R_l) held", worst_z, 0.0, 1e-9);
    expect_near("slip on the line", "section 11: v_perp = 0 held", worst_slip, 0.0, 1e-9);
    ta_ride_result_free(&r);

    /* 0.1 rad below: the sled settles onto the line, the point mass oscillates */
    st.lateral_m = -(b + rb * (phi - 0.1));
    ride_ok(&c, &sf, &st, &r);
    double worst_after = 0.0;
    for (size_t i = 0; i < r.n_samples; i++) {
        const ta_ride_sample *p = &r.samples[i];
        if (p->station_m < 220.0)
            continue;
        double ph = equilibrium_phi(p->speed_mps, R, b, rb);
        worst_after = fmax(worst_after, fabs(p->height_m - rb * (1 - cos(ph))));
    }
    printf("# 0.1 rad below: 200 m on, |z - z_eq(v)| <= %.3g m\n", worst_after);
    expect_near("height 200 m after a start 0.1 rad below", "section 11: regains the line", worst_after, 0.0, 1e-3);
    ta_ride_result_free(&r);
    /* an offset of the aim up the outer bank.  Held off the equilibrium, the
     * sled needs a slip, so a heading psi = v_perp / v off the track, and pure
     * pursuit settles where its aim angle is that heading: tan(psi) a_s L_d =
     * q_aim - q, q_aim = q_line(v) - 0.3 m (the outer side is the right),
     * L_d = v T_p, a_s = (R + |y|) / R (1e-4 m after 200 m); and it sits at
     * least 0.2 m of q above the line */
    st.sled.errors.offset_m = 0.3;
    ride_ok(&c, &sf, &st, &r);
    double worst_off = 0.0, least_up = INFINITY;
    for (size_t i = 0; i < r.n_samples; i++) {
        const ta_ride_sample *p = &r.samples[i];
        if (p->station_m < 220.0)
            continue;
        const double v = p->speed_mps, q = -(b + rb * acos(1.0 - p->height_m / rb));
        const double q_line = -(b + rb * equilibrium_phi(v, R, b, rb)), q_aim = q_line - 0.3;
        const double a_s = (R + fabs(p->lateral_m)) / R, Ld = v * st.sled.driver.preview_s;
        worst_off = fmax(worst_off, fabs(tan(p->heading_deg * DEG) * a_s * Ld - (q_aim - q)));
        least_up = fmin(least_up, q_line - q);
    }
    printf("# offset 0.3 m: 200 m on, the aim angle is the heading to %.3g m; q at least %.3f m above the line\n",
           worst_off, least_up);
    expect_near("aim angle against heading, offset 0.3 m", "section 11: pure pursuit of q_ref + sigma dq settled",
                worst_off, 0.0, 1e-4);
    assert_true(least_up >= 0.2);
    ta_ride_result_free(&r);
    st.sled.errors.offset_m = 0.0;
    st.model = TA_RIDE_POINT_MASS;
    ride_ok(&c, &sf, &st, &r);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < r.n_samples; i++)
        if (r.samples[i].station_m >= 220.0) {
            lo = fmin(lo, r.samples[i].height_m);
            hi = fmax(hi, r.samples[i].height_m);
        }
    printf("# the point mass 200 m on: heights %.3f-%.3f m\n", lo, hi);
    assert_true(hi - lo > 0.1);
    ta_ride_result_free(&r);
}

/* ---- omega_f ----------------------------------------------------------------------- */

static void test_frame_rate(void **state)
{
    (void)state;
    const double R = 30.0, rb = 3.0, b = 0.7;
    ta_grade_point gr[] = { { 0, 0 }, { 400, 0 } };
    ta_curve cv[] = { { 0, 400, R, 0, TA_CURVE_LEFT } };
    ta_centreline c = { 10.0, gr, 2, cv, 1 };
    ta_ride_cross_section xs[] = { { 0, { { 0.10, 1.2 }, { rb, 6.0 } }, 0, 0 } };
    ta_ride_surface sf = { 2 * b, xs, 1 };
    ride_engine *e;
    char msg[256];
    assert_int_equal(ta_ride_engine_create(&c, &sf, &e, msg, sizeof msg), TA_OK);
    double worst_cf = 0.0, worst_fd = 0.0, worst_fd2 = 0.0;
    const double phis[] = { 0.2, 0.7, 1.2 }, ws[] = { 0.0, 0.8, -1.5 };
    for (int i = 0; i < 3; i++) {
        const double phi = phis[i], q = -(b + rb * phi), Rl = R + b + rb * sin(phi);
        const double u = 20.0, v = u * Rl / R;   /* |X_s| = 1 - k y = R_l / R on the bank, level */
        double es[3], eq[3], n[3], om;
        ta_ride_sled_frame(e, 100.0, q, u, 0.0, es, eq, n, &om);
        worst_cf = fmax(worst_cf, fabs(om - v * cos(phi) / Rl) / (v * cos(phi) / Rl));
        for (int j = 0; j < 3; j++) {   /* a finite difference, moving across the bank too */
            const double w = ws[j], h = 1e-4;
            double ep[3], em[3], e0[3], q0[3], d[3];
            ta_ride_sled_frame(e, 100.0, q, u, w, e0, q0, n, &om);
            ta_ride_sled_frame(e, 100.0 + u * h, q + w * h, u, w, ep, d, n, &(double){ 0 });
            ta_ride_sled_frame(e, 100.0 - u * h, q - w * h, u, w, em, d, n, &(double){ 0 });
            const double k = 1.0 / R;
            double de[3];
            for (int m = 0; m < 3; m++)
                de[m] = (ep[m] - em[m]) / (2 * h);
            de[0] += -k * u * e0[1];   /* k s' Z x e_s: the (H, N, Z) axes turn */
            de[1] += k * u * e0[0];
            double fd = de[0] * q0[0] + de[1] * q0[1] + de[2] * q0[2];
            worst_fd = fmax(worst_fd, fabs(fd - om) / fabs(om));
        }
    }
    ta_ride_engine_free(e);

    /* the finite difference where e_s turns with s and q: grade changes, a
     * transition, a bank blending in (test_energy's track) */
    ta_grade_point gr2[] = { { 0, 8 }, { 100, 14 }, { 200, 4 }, { 500, 10 } };
    ta_curve cv2[] = { { 40, 80, 50, 15, TA_CURVE_LEFT } };
    ta_centreline c2 = { 10.0, gr2, 4, cv2, 1 };
    ta_ride_cross_section xs2[] = { { 0, { { 0.10, 10 }, { 0.10, 10 } }, 0, 0 }, { 40, { { 0.10, 10 }, { 3.0, 10 } }, 0, 0 },
                                    { 130, { { 0.10, 10 }, { 0.10, 10 } }, 0, 0 } };
    ta_ride_surface sf2 = { 1.4, xs2, 3 };
    assert_int_equal(ta_ride_engine_create(&c2, &sf2, &e, msg, sizeof msg), TA_OK);
    const double stations[] = { 45.0, 60.0, 90.0, 110.0 }, qs[] = { 0.2, -1.2, -2.5, -4.0 };
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            const double s0 = stations[i], q = qs[j], u = 20.0, w = ws[(i + j) % 3], h = 1e-4;
            double e0[3], q0[3], n[3], ep[3], em[3], d[3], om, x;
            ta_ride_sled_frame(e, s0, q, u, w, e0, q0, n, &om);
            ta_ride_sled_frame(e, s0 + u * h, q + w * h, u, w, ep, d, n, &x);
            ta_ride_sled_frame(e, s0 - u * h, q - w * h, u, w, em, d, n, &x);
            const double k = ta_rs_curvature_signed(&c2, s0);
            double de[3];
            for (int m = 0; m < 3; m++)
                de[m] = (ep[m] - em[m]) / (2 * h);
            de[0] += -k * u * e0[1];
            de[1] += k * u * e0[0];
            double fd = de[0] * q0[0] + de[1] * q0[1] + de[2] * q0[2];
            worst_fd2 = fmax(worst_fd2, fabs(fd - om) / fmax(fabs(om), 1e-3));
        }
    printf("# omega_f: closed form to %.3g relative, finite difference to %.3g (bank circle), %.3g (grade, "
           "transition, blending bank)\n", worst_cf, worst_fd, worst_fd2);
    expect_near("omega_f", "central difference of e_s . e_q, h = 1e-4 s (grade, transition, blend)", worst_fd2, 0.0,
                1e-6);
    expect_near("omega_f", "section 11: v cos(phi) / R_l on a bank's horizontal circle", worst_cf, 0.0, 1e-12);
    expect_near("omega_f", "central difference of e_s . e_q (h = 1e-4 s)", worst_fd, 0.0, 1e-7);
    ta_ride_engine_free(e);
}

/* ---- banks entered through transitions ---------------------------------------------- */

static void test_bank_entries(void **state)
{
    (void)state;
    const double R = 30.0, b = 0.7, banks[] = { 0.5, 1.5, 3.0 }, trans[] = { 10, 20, 40, 80 };
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++) {
            bank_track t;
            bank_track_make(&t, R, trans[j], banks[i]);
            ta_ride_start st = sled_start(0.0, 0.0, 22.0, 0.0, params(0.0042, 0.1));
            ta_ride_result r;
            ride_ok(&t.c, &t.sf, &st, &r);
            double zmax = 0.0, vpk = 22.0;
            for (size_t k = 0; k < r.n_samples; k++)
                if (r.samples[k].height_m > zmax) {
                    zmax = r.samples[k].height_m;
                    vpk = r.samples[k].speed_mps;
                }
            for (size_t k = 0; k < r.n_banks; k++)   /* the banks' maxima are found by root-finding */
                zmax = fmax(zmax, r.banks[k].max_height_m);
            const double ph = equilibrium_phi(vpk, R, b, banks[i]), zeq = banks[i] * (1 - cos(ph));
            int inside = 0;
            for (size_t k = 0; k < r.n_contacts; k++)
                inside += r.contacts[k].side == TA_SIDE_LEFT;
            const double limit = trans[j] >= 40 ? 1.05 : 1.8;
            printf("# bank %.1f m, transition %2.0f m: peak %.3f m / equilibrium %.3f m = %.3f (limit %.2f), "
                   "end %s at %.1f m, %d inside contacts, %ld steps\n",
                   banks[i], trans[j], zmax, zeq, zmax / zeq, limit, ta_ride_end_name(r.end), r.end_station_m, inside,
                   r.steps);
            /* through 10 m the 1.5 m bank, blending out over the exit's 10 m
             * under a sled still high on it, leaves it airborne: a design
             * finding the test reports, not a check */
            if (trans[j] >= 20)
                assert_int_equal(r.end, TA_RIDE_END_FINISH);
            assert_int_equal(inside, 0);
            assert_true(zmax / zeq <= limit);
            ta_ride_result_free(&r);
        }
}

/* ---- a ride resumed from its trace ------------------------------------------------ */

/* ride_engine.h's contract for the sled: a ride resumed from the trace of the
 * ride to the finish ends where the ride from the start to the same station
 * ends, bit for bit.  The sled's driver keeps locks between re-initialisations
 * and renews them at a look point's root without one where the command does
 * not jump (src/ride/ride.c, drv_lock), so this holds only if a checkpoint's
 * locks are what the ride from the start had there.  On the 20 m transition
 * into a 1.5 m bank with a late feed-forward and the aim 0.2 m up the bank
 * (look points crossing the bank's ends on both sides of the curve), every
 * 3.7 m. */
static void test_resume(void **state)
{
    (void)state;
    bank_track t;
    bank_track_make(&t, 30.0, 20.0, 1.5);
    ta_ride_start st = sled_start(0.0, 0.0, 22.0, 0.0, params(0.0042, 0.1));
    st.sample_interval_m = 0.0;
    st.sled.errors.late_steer_s = 0.2;
    st.sled.errors.offset_m = 0.2;
    char msg[256] = "";
    ride_engine *e;
    assert_int_equal(ta_ride_engine_create(&t.c, &t.sf, &e, msg, sizeof msg), TA_OK);
    ride_trace *tr;
    ta_ride_result full;
    assert_int_equal(ta_ride_engine_trace(e, &st, &tr, &full, msg, sizeof msg), TA_OK);
    int n = 0;
    for (double w = 1.0; w < full.end_station_m; w += 3.7, n++) {
        ta_ride_result a, b;
        ta_ride_start sw = st;
        sw.stop_station_m = w;
        assert_int_equal(ta_ride_engine_run(e, &sw, &a, msg, sizeof msg), TA_OK);
        assert_int_equal(ta_ride_engine_resume(e, tr, w, &b, msg, sizeof msg), TA_OK);
        const bool same = a.end == b.end && a.end_station_m == b.end_station_m && a.end_lateral_m == b.end_lateral_m &&
                          a.end_lateral_speed_mps == b.end_lateral_speed_mps && a.end_time_s == b.end_time_s &&
                          a.end_speed_mps == b.end_speed_mps;
        if (!same)
            print_error("resumed to %g m: ends at %.17g m, q %.17g m; from the start %.17g m, q %.17g m\n", w,
                        b.end_station_m, b.end_lateral_m, a.end_station_m, a.end_lateral_m);
        assert_true(same);
        ta_ride_result_free(&a);
        ta_ride_result_free(&b);
    }
    printf("# resumed at %d stations to %.1f m (%s): each the ride from the start bit for bit\n", n,
           full.end_station_m, ta_ride_end_name(full.end));
    assert_true(n > 50);
    ta_ride_result_free(&full);
    ta_ride_trace_free(tr);
    ta_ride_engine_free(e);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_no_grip_is_point_mass),
        cmocka_unit_test(test_energy),
        cmocka_unit_test(test_heading_kick),
        cmocka_unit_test(test_bank_equilibrium),
        cmocka_unit_test(test_frame_rate),
        cmocka_unit_test(test_bank_entries),
        cmocka_unit_test(test_resume),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
