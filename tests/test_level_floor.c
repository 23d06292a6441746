/*
 * test_level_floor.c - the level-floor reduction (src/dynamics/level_floor.c)
 * against the integrator, and the integrator against it.
 *
 * Oracle: an rtol = atol = 1e-12 CVODE run on the same surface (the
 * integrator, level_floor_reduction = 0), on the torus R 38 m r 0.125 m, the
 * helical tube at slope 0, the bundled Whistler survey swept at R0 37.875 m
 * and the exact quarter circle 5 mm apart (tests/data/profiles), entry angles
 * 0.25-30 deg by 0.25 deg at 20, 39.81 and 42.78 m/s: every event kind
 * (returned to floor, contact lost, top of fillet).
 *   - event: the same;
 *   - h_z and s_lz: within 1e-2 of the tool's accuracy target (1e-6
 *     relative, 1e-7 m below 0.1 m), i.e. 1e-8 relative: the reduction has no
 *     integration error (measured worst 2.3e-3 of the target, on the 5 mm
 *     quarter circle), and the reference's own error is below 1e-9;
 *   - contact time, release longitude and path length: 1e-6 relative (their
 *     quadrature; measured worst 2.4e-7).
 * Also the closed form of doc/physics.md section 4 on the torus (1e-9
 * relative on h_z), which route a contact takes (a slope, friction or the
 * setting send it to the integrator), and that a sampled run - whose samples
 * the integrator gives - returns the reduction's result.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ta_profile.h"
#include "ta_sim.h"
#include "random_profile.h"
#include "test_util.h"

static ta_sim *fast, *ref;
static ta_profile *whistler, *circle;
static ta_surface surfaces[4];
static const char *names[4] = {"torus", "helical tube at slope 0", "Whistler survey", "quarter circle 5 mm"};

static ta_profile *load(const char *path)
{
    ta_profile_points pts;
    ta_diag_list d;
    ta_diag_init(&d);
    if (ta_profile_csv_load(path, &pts, &d) != TA_OK) {
        ta_diag_print_all(stderr, &d);
        return NULL;
    }
    ta_diag_free(&d);
    ta_profile *p = NULL;
    char msg[256];
    if (ta_profile_create(pts.y_m, pts.z_m, pts.n, &p, msg, sizeof msg) != TA_OK)
        print_error("%s: %s\n", path, msg);
    ta_profile_points_free(&pts);
    return p;
}

static int setup(void **state)
{
    (void)state;
    char msg[256];
    ta_sim_create(NULL, &fast, msg, sizeof msg);
    ta_sim_settings tight;
    ta_sim_settings_defaults(&tight);
    tight.level_floor_reduction = 0;
    tight.accuracy_rel = 0.0;
    tight.rel_tol = tight.abs_tol = 1e-12;
    ta_sim_create(&tight, &ref, msg, sizeof msg);
    whistler = load("tracks/profiles/whistler-t16-exit.csv");
    circle = load("tests/data/profiles/quarter-circle-5mm.csv");
    if (!fast || !ref || !whistler || !circle)
        return -1;
    ta_surface_torus(&surfaces[0], 38.0, 0.125);
    ta_surface_helical_tube(&surfaces[1], 38.0, 0.125, 0.0);
    if (ta_profile_surface(whistler, 37.875, 0.0, &surfaces[2], msg, sizeof msg) != TA_OK ||
        ta_profile_surface(circle, 38.0, 0.0, &surfaces[3], msg, sizeof msg) != TA_OK)
        return -1;
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    ta_sim_free(fast);
    ta_sim_free(ref);
    ta_profile_free(whistler);
    ta_profile_free(circle);
    return 0;
}

static ta_sim_input input(const ta_surface *s, double speed, double angle_deg)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    in.surface = *s;
    in.speed_mps = speed;
    in.entry_angle_rad = angle_deg * M_PI / 180.0;
    return in;
}

static double rel(double got, double want) { return want == 0.0 ? fabs(got) : fabs(got - want) / fabs(want); }

static void test_against_integrator(void **state)
{
    (void)state;
    const double speeds[3] = {20.0, 39.81, 42.78};
    for (int k = 0; k < 4; k++) {
        double worst_h = 0.0, worst_s = 0.0, worst_t = 0.0, worst_u = 0.0, worst_p = 0.0;
        int count[4] = {0};
        long evals = 0, n = 0;
        for (int si = 0; si < 3; si++)
            for (int a = 1; a <= 120; a++) {
                ta_sim_input in = input(&surfaces[k], speeds[si], 0.25 * a);
                ta_sim_result r, rr;
                assert_int_equal(ta_sim_run(fast, &in, &r, 0.0, NULL, NULL), TA_OK);
                assert_int_equal(ta_sim_run(ref, &in, &rr, 0.0, NULL, NULL), TA_OK);
                assert_true(r.reduced);
                assert_false(rr.reduced);
                if (r.event != rr.event)
                    print_error("%s, %g m/s, %g deg: event %s, the integrator's %s\n", names[k], speeds[si],
                                0.25 * a, ta_event_name(r.event), ta_event_name(rr.event));
                assert_int_equal(r.event, rr.event);
                count[r.event]++;
                worst_h = fmax(worst_h, accuracy_fraction(r.zenith_height_m, rr.zenith_height_m));
                worst_s = fmax(worst_s, fabs(r.launch_vertical_speed_mps - rr.launch_vertical_speed_mps) /
                                            (TA_SIM_ACCURACY_REL * fmax(fabs(rr.launch_vertical_speed_mps), 1.0)));
                worst_t = fmax(worst_t, rel(r.contact_time_s, rr.contact_time_s));
                worst_u = fmax(worst_u, rel(r.release_u_rad, rr.release_u_rad));
                worst_p = fmax(worst_p, rel(r.contact_path_length_m, rr.contact_path_length_m));
                evals += r.rhs_evals;
                n++;
            }
        print_message("%s: 360 contacts (%d top of fillet, %d contact lost, %d returned): h_z %.2g, s_lz %.2g of "
                      "the target; contact time %.2g, longitude %.2g, path %.2g relative; %.0f surface "
                      "evaluations per contact\n",
                      names[k], count[TA_EVENT_TOP_OF_FILLET], count[TA_EVENT_CONTACT_LOST],
                      count[TA_EVENT_RETURNED_TO_FLOOR], worst_h, worst_s, worst_t, worst_u, worst_p,
                      (double)evals / n);
        assert_true(count[TA_EVENT_TOP_OF_FILLET] > 0 && count[TA_EVENT_RETURNED_TO_FLOOR] > 0);
        expect_near("h_z / accuracy target", "rtol 1e-12 integration, 1e-2 of the target", worst_h, 0.0, 1e-2);
        expect_near("s_lz / accuracy target", "rtol 1e-12 integration, 1e-2 of the target", worst_s, 0.0, 1e-2);
        expect_near("contact time", "rtol 1e-12 integration, 1e-6 relative", worst_t, 0.0, 1e-6);
        expect_near("release longitude", "rtol 1e-12 integration, 1e-6 relative", worst_u, 0.0, 1e-6);
        expect_near("path length", "rtol 1e-12 integration, 1e-6 relative", worst_p, 0.0, 1e-6);
    }
}

/* Random profiles, the hostile part: superellipse fillets (exponent 1.5-3.5)
 * of radius 0.03-0.3 m with ripples (up to 3 mm, wavelength 1-6 cm) and
 * noise (up to 1 mm), points 2-20 mm apart, turn radii 15-80 m, speeds 5-50
 * m/s, angles 0.001-35.5 deg; profiles the tool refuses are skipped.  A
 * ripple turns N up and down at the knot scale and the first dip to 0 ends
 * the contact: the scan must not miss it (with 4 grid points per median knot
 * interval it did, on 1 contact in 25,000).  Oracle: an rtol 1e-11
 * integration (tests/random_profile.h); events equal, h_z within 0.1 of
 * the accuracy target (measured worst 0.037 over 84,000 such contacts,
 * micrometre-height grazes aside). */
static void test_random_profiles(void **state)
{
    (void)state;
    random_comparison c = random_compare(fast, 60, 6, 0.0);
    print_message("random profiles: %d of 60 used, %d contacts: worst h_z error %.3g of the target\n", c.used,
                  c.contacts, c.worst);
    assert_true(c.used >= 30);
    expect_near("h_z / accuracy target", "rtol 1e-11 integration, 0.1 of the target", c.worst, 0.0, 0.1);
}

/* The meridian (ta_surface.meridian, what the reduction evaluates) is the
 * frame of eval at u = 0: r, its four derivatives and the normal, within
 * 1e-12 (m, or unit vectors), on every surface above; and the reduction
 * through eval instead (meridian removed) gives the same contacts. */
static void test_meridian(void **state)
{
    (void)state;
    for (int k = 0; k < 4; k++) {
        const ta_surface *s = &surfaces[k];
        assert_non_null(s->meridian);
        double v_stop = fmin(s->v_top_rad, s->has_v_end ? s->v_end : INFINITY), worst = 0.0;
        for (int i = 0; i <= 200; i++) {
            double v = v_stop * i / 200.0, m[6];
            ta_surface_frame f;
            s->eval(s, 0.0, v, &f);
            s->meridian(s, v, m);
            double len = sqrt(m[1] * m[1] + m[4] * m[4]);
            const double want[7][3] = {
                {0.0, m[0] - s->turn_radius_m, m[3]}, {m[0], 0.0, 0.0}, {0.0, m[1], m[4]}, {0.0, -m[0], 0.0},
                {m[1], 0.0, 0.0}, {0.0, m[2], m[5]}, {0.0, m[4] / len, -m[1] / len}};
            const double *got[7] = {f.r, f.r_u, f.r_v, f.r_uu, f.r_uv, f.r_vv, f.n};
            for (int q = 0; q < 7; q++)
                for (int j = 0; j < 3; j++)
                    worst = fmax(worst, fabs(got[q][j] - want[q][j]) / fmax(1.0, fabs(want[q][j])));
        }
        print_message("%s: meridian against eval at u = 0, 201 latitudes: worst %.2g\n", names[k], worst);
        expect_near("meridian - eval", "eval at u = 0, 1e-12", worst, 0.0, 1e-12);
        ta_surface plain = *s;
        plain.meridian = NULL;
        for (int a = 1; a <= 30; a++) {
            ta_sim_input in = input(s, 39.81, a), in_plain = input(&plain, 39.81, a);
            ta_sim_result r, rp;
            assert_int_equal(ta_sim_run(fast, &in, &r, 0.0, NULL, NULL), TA_OK);
            assert_int_equal(ta_sim_run(fast, &in_plain, &rp, 0.0, NULL, NULL), TA_OK);
            assert_int_equal(r.event, rp.event);
            expect_rel("h_z through eval", "the meridian's, 1e-12", rp.zenith_height_m, r.zenith_height_m, 1e-12);
            expect_rel("contact time through eval", "the meridian's, 1e-12", rp.contact_time_s, r.contact_time_s, 1e-12);
        }
    }
}

static void test_closed_form(void **state)
{
    (void)state;
    double worst = 0.0;
    for (int a = 1; a <= 60; a++) {
        ta_sim_input in = input(&surfaces[0], 39.81, 0.5 * a);
        ta_sim_result r, cf;
        assert_int_equal(ta_sim_run(fast, &in, &r, 0.0, NULL, NULL), TA_OK);
        assert_int_equal(ta_closed_form_torus(38.0, 0.125, 39.81, in.entry_angle_rad, in.gravity_mps2, 1.0, &cf,
                                             NULL, 0),
                         TA_OK);
        assert_int_equal(r.event, cf.event);
        worst = fmax(worst, fabs(r.zenith_height_m - cf.zenith_height_m) / fmax(cf.zenith_height_m, 0.1));
    }
    print_message("torus, 39.81 m/s, 0.5-30 deg: worst |h_z - closed form| %.2g relative\n", worst);
    expect_near("h_z", "closed form, doc/physics.md 4, 1e-9 relative", worst, 0.0, 1e-9);
}

/* The accident case (the paper: h_z 1.04 m at 8 deg, 39.8 m/s). */
static void test_paper_case(void **state)
{
    (void)state;
    ta_sim_input in = input(&surfaces[0], 39.81, 8.0);
    ta_sim_result r;
    assert_int_equal(ta_sim_run(fast, &in, &r, 0.0, NULL, NULL), TA_OK);
    assert_true(r.reduced);
    assert_int_equal(r.event, TA_EVENT_TOP_OF_FILLET);
    expect_near("h_z", "paper, Results: 1.04 m", r.zenith_height_m, 1.04, 0.01);
    expect_near("s_lz", "paper, Results: 4.24 m/s", r.launch_vertical_speed_mps, 4.24, 0.01);
    expect_near("energy drift", "exact by construction, 1e-12", r.energy_drift_rel, 0.0, 1e-12);
    expect_near("angular momentum drift", "exact by construction, 1e-12", r.angular_momentum_drift_rel, 0.0, 1e-12);
}

static void test_routing(void **state)
{
    (void)state;
    ta_sim_result r;
    ta_sim_input in = input(&surfaces[0], 39.81, 8.0);
    ta_surface sloped;
    ta_surface_helical_tube(&sloped, 38.0, 0.125, 0.05);
    ta_sim_input on_slope = input(&sloped, 39.81, 8.0);
    assert_int_equal(ta_sim_run(fast, &on_slope, &r, 0.0, NULL, NULL), TA_OK);
    assert_false(r.reduced); /* L is not conserved on a slope */
    assert_true(r.steps > 0);
    ta_sim_input rough = in;
    rough.friction_coeff = 0.02;
    assert_int_equal(ta_sim_run(fast, &rough, &r, 0.0, NULL, NULL), TA_OK);
    assert_false(r.reduced); /* nor the energy with friction */
    char msg[256];
    ta_surface swept_slope;
    assert_int_equal(ta_profile_surface(whistler, 37.875, 0.05, &swept_slope, msg, sizeof msg), TA_OK);
    ta_sim_input profile_slope = input(&swept_slope, 39.81, 8.0);
    assert_int_equal(ta_sim_run(fast, &profile_slope, &r, 0.0, NULL, NULL), TA_OK);
    assert_false(r.reduced);
    assert_int_equal(ta_sim_run(ref, &in, &r, 0.0, NULL, NULL), TA_OK);
    assert_false(r.reduced); /* the setting off */
    /* a batch mixing both routes gives each one's single-run result */
    ta_sim_input batch[3] = {in, on_slope, profile_slope};
    ta_sim_result out[3], one;
    ta_status st[3];
    assert_int_equal(ta_sim_run_batch(fast, batch, 3, out, st), TA_OK);
    for (int i = 0; i < 3; i++) {
        assert_int_equal(ta_sim_run(fast, &batch[i], &one, 0.0, NULL, NULL), TA_OK);
        assert_int_equal(out[i].reduced, one.reduced);
        expect_near("h_z in a mixed batch", "the single run, 1e-6 of the target", accuracy_fraction(out[i].zenith_height_m,
                    one.zenith_height_m), 0.0, out[i].reduced ? 1e-9 : 1.0);
    }
}

static int count_samples(const ta_sim_sample *s, void *ctx)
{
    (void)s;
    (*(int *)ctx)++;
    return 0;
}

static void test_sampled_run(void **state)
{
    (void)state;
    for (int k = 0; k < 4; k += 2) {
        ta_sim_input in = input(&surfaces[k], 39.81, 12.0);
        ta_sim_result plain, sampled;
        int n = 0;
        assert_int_equal(ta_sim_run(fast, &in, &plain, 0.0, NULL, NULL), TA_OK);
        assert_int_equal(ta_sim_run(fast, &in, &sampled, 1e-3, count_samples, &n), TA_OK);
        assert_true(n > 10); /* the samples are the integrator's */
        assert_true(sampled.reduced);
        assert_memory_equal(&plain, &sampled, sizeof plain);
    }
}

static void test_time_bound(void **state)
{
    (void)state;
    ta_sim_settings s;
    ta_sim_settings_defaults(&s);
    s.max_time_s = 1e-3;
    char msg[256];
    ta_sim *short_sim = NULL;
    assert_int_equal(ta_sim_create(&s, &short_sim, msg, sizeof msg), TA_OK);
    ta_sim_input in = input(&surfaces[2], 39.81, 8.0);
    ta_sim_result r;
    memset(&r, 0x5a, sizeof r);
    assert_int_equal(ta_sim_run(short_sim, &in, &r, 0.0, NULL, NULL), TA_ERR_NUMERIC);
    assert_non_null(strstr(ta_sim_error(short_sim), "time bound"));
    ta_sim_result zero;
    memset(&zero, 0, sizeof zero);
    assert_memory_equal(&r, &zero, sizeof r);
    ta_sim_free(short_sim);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_against_integrator),
        cmocka_unit_test(test_random_profiles),
        cmocka_unit_test(test_meridian),
        cmocka_unit_test(test_closed_form),
        cmocka_unit_test(test_paper_case),
        cmocka_unit_test(test_routing),
        cmocka_unit_test(test_sampled_run),
        cmocka_unit_test(test_time_bound),
    };
    return cmocka_run_group_tests_name("level floor", tests, setup, teardown);
}
