/*
 * test_paper.c - the engine against Hubbard's paper (Results section, Table 1).
 *
 * Oracle: the paper's quoted figures for the Whistler Turn 16 case
 * (R 38 m, r 0.125 m, beta 0, s0 39.81 m/s, m 110 kg, g 9.81), each to the
 * last digit the paper quotes (the tolerance given at each check).
 */
#include <stdlib.h>

#include "ta_sim.h"
#include "test_sim.h"
#include "test_util.h"

static ta_sim_input paper_input(double angle_deg, double speed)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_torus(&in.surface, 38.0, 0.125);
    in.speed_mps = speed;
    in.entry_angle_rad = angle_deg * DEG;
    return in;
}

static ta_sim_result run(double angle_deg, double speed)
{
    ta_sim_input in = paper_input(angle_deg, speed);
    ta_sim_result res;
    assert_int_equal(ta_sim_run(sim, &in, &res, 0.0, NULL, NULL), TA_OK);
    return res;
}

/* Paper, Results, gamma = 8 deg (Figs. 4, 5 and the text). */
static void test_accident_case(void **state)
{
    (void)state;
    ta_sim_result r = run(8.0, 39.81);
    assert_int_equal(r.event, TA_EVENT_TOP_OF_FILLET); /* "contact persists until the top of the fillet" */
    expect_near("release latitude", "paper: top of fillet", r.release_latitude_rad, M_PI / 2, 1e-9);
    expect_near("contact time s", "paper, Results: t_c = 0.041 s", r.contact_time_s, 0.041, 0.001);
    expect_near("launch vertical speed m/s", "paper, Results: s_lz = 4.24", r.launch_vertical_speed_mps, 4.24, 0.01);
    expect_near("zenith height m", "paper, eq. h_z: 1.04 m", r.zenith_height_m, 1.04, 0.01);
    expect_near("normal force at entry N", "paper, Fig. 4a: 28 kN", r.normal_force_entry_N, 28000.0, 500.0);
    expect_near("time to zenith s", "paper: t_f = 0.43 s", r.time_to_zenith_s, 0.43, 0.01);
    expect_near("distance to zenith m", "paper: d_z = 17 m", r.distance_to_zenith_m, 17.0, 0.5);
    expect_near("path length on fillet m", "paper, Fig. 5: ~1.6 m", r.contact_path_length_m, 1.6, 0.1);
    /* Top of the fillet on a level floor: energy and angular momentum give
     * h_z = s0^2 (1 - R^2 cos^2 gamma / (R - r)^2) / (2 g) exactly. */
    double c = cos(8.0 * DEG) * 38.0 / (38.0 - 0.125);
    expect_rel("zenith height m", "closed form at the top of the fillet (energy + L), the accuracy target 1e-6 rel",
               r.zenith_height_m, 39.81 * 39.81 * (1.0 - c * c) / (2.0 * 9.81), TA_SIM_ACCURACY_REL);
    /* Entry force in closed form (doc/physics.md section 3): m (s0^2 sin^2 gamma / r + g). */
    double s = 39.81 * sin(8.0 * DEG);
    expect_rel("normal force at entry N", "closed form m(s0^2 sin^2 g / r + g)", r.normal_force_entry_N,
               110.0 * (s * s / 0.125 + 9.81), 1e-12);
}

static ta_event event_at(double angle_deg)
{
    return run(angle_deg, 39.81).event;
}

/* Bisect the entry angle (deg) between lo (event a) and hi (event b). */
static double boundary(double lo, double hi, ta_event a)
{
    assert_int_equal(event_at(lo), a);
    assert_int_not_equal(event_at(hi), a);
    while (hi - lo > 1e-6) {
        double mid = 0.5 * (lo + hi);
        if (event_at(mid) == a)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* Paper, Results, Fig. 6: three regimes over 0 < gamma < 10 deg in this order. */
static void test_regimes(void **state)
{
    (void)state;
    ta_event last = TA_EVENT_RETURNED_TO_FLOOR;
    int order[3] = {TA_EVENT_RETURNED_TO_FLOOR, TA_EVENT_CONTACT_LOST, TA_EVENT_TOP_OF_FILLET};
    int stage = 0;
    for (int i = 1; i <= 100; i++) {
        ta_event e = event_at(0.1 * i);
        if (e != last) {
            stage++;
            assert_true(stage < 3);
            assert_int_equal(e, order[stage]);
            last = e;
        }
    }
    assert_int_equal(stage, 2);
    double b1 = boundary(1.0, 4.0, TA_EVENT_RETURNED_TO_FLOOR);
    double b2 = boundary(4.0, 8.0, TA_EVENT_CONTACT_LOST);
    print_message("regime boundaries: %.4f deg, %.4f deg\n", b1, b2);
    expect_near("floor/contact-lost boundary deg", "paper, Results: 2.35 deg read off a 100-point plot", b1, 2.35, 0.15);
    expect_near("contact-lost/top boundary deg", "paper, Results: 6.2 deg", b2, 6.2, 0.15);
}

/* Paper, Results: "going from 8 to 10 deg doubles h_z" (plot reading: 1.7-2.1). */
static void test_sensitivity_to_angle(void **state)
{
    (void)state;
    double ratio = run(10.0, 39.81).zenith_height_m / run(8.0, 39.81).zenith_height_m;
    print_message("h_z(10)/h_z(8) = %.4f\n", ratio);
    expect_near("h_z(10 deg)/h_z(8 deg)", "paper: doubles, read off Fig. 6c", ratio, 1.9, 0.2);
}

/* Paper, Discussion: a 13% higher speed raises h_z by about 27% (at 8 deg). */
static void test_sensitivity_to_speed(void **state)
{
    (void)state;
    double rise = run(8.0, 39.81 * 1.13).zenith_height_m / run(8.0, 39.81).zenith_height_m - 1.0;
    print_message("h_z rise for +13%% speed = %.4f\n", rise);
    expect_near("relative rise of h_z", "paper, Discussion: 27%", rise, 0.27, 0.02);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_accident_case),
        cmocka_unit_test(test_regimes),
        cmocka_unit_test(test_sensitivity_to_angle),
        cmocka_unit_test(test_sensitivity_to_speed),
    };
    return cmocka_run_group_tests_name("paper", tests, sim_setup, sim_teardown);
}
