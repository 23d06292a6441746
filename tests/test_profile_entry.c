/*
 * test_profile_entry.c - what a profile must be, and where contact starts and
 * ends (issue 17, section 1, "Also in profiles"; issue 20).
 *
 * Oracles, each named in its assertions:
 *   - the shape checks: a straight sloped line, a pure wall and a surveyed
 *     square corner are not fillets (issue 17's reproducers, which gave
 *     h_z 1.56-1.58 m with 3.3 MN or -5.8 kN at entry): TA_ERR_INPUT with
 *     the reason;
 *   - N <= 0 ends contact, at entry too (doc/physics.md section 1: contact
 *     lost when N falls to 0): a surface that curves away from the runner at
 *     O faster than gravity holds it releases the runner at O, at t = 0;
 *   - the reader: a UTF-8 byte order mark changes nothing.
 */
#include <stdlib.h>
#include <string.h>

#include "ta_profile.h"
#include "ta_sim.h"
#include "test_util.h"

static ta_sim *sim;

static int setup(void **state)
{
    (void)state;
    char msg[256];
    sim = ta_sim_create(NULL, msg, sizeof msg);
    return sim ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    ta_sim_free(sim);
    return 0;
}

/* The reproducers of issue 17, 1 cm apart, written to 0.1 mm. */
static size_t sloped_line(double *y, double *z)
{
    size_t n = 0;
    for (int i = 0; i < 60; i++, n++) {
        y[n] = -0.3 + i * 0.01;
        z[n] = 0.5 * i * 0.01;
    }
    return n;
}

static size_t pure_wall(double *y, double *z)
{
    size_t n = 0;
    for (int i = 0; i < 60; i++, n++) {
        y[n] = 0.0;
        z[n] = i * 0.01;
    }
    return n;
}

static size_t square_corner(double *y, double *z)
{
    size_t n = 0;
    for (int i = 0; i < 30; i++, n++) {
        y[n] = -0.3 + i * 0.01;
        z[n] = 0.0;
    }
    for (int i = 0; i < 30; i++, n++) {
        y[n] = 0.0;
        z[n] = i * 0.01;
    }
    return n;
}

static void expect_refused(size_t (*make)(double *, double *), const char *what, const char *reason)
{
    double y[100], z[100];
    size_t n = make(y, z);
    ta_profile *p = NULL;
    char msg[512] = "";
    ta_status st = ta_profile_create(y, z, n, &p, msg, sizeof msg);
    if (st != TA_ERR_INPUT || !strstr(msg, reason)) {
        print_error("%s: status %d, message '%s' (wanted an input error with '%s')\n", what, (int)st, msg, reason);
        fail();
    }
    assert_null(p);
}

static void test_degenerate_refused(void **state)
{
    (void)state;
    expect_refused(sloped_line, "straight sloped line", "turns up from its floor by only");
    expect_refused(pure_wall, "pure wall", "no floor before the fillet");
    expect_refused(square_corner, "surveyed square corner", "below the 0.001 m a fillet needs");
}

/* A convex bump: from O the curve falls away, y = r sin t, z = -r (1 - cos t),
 * r = 0.125 m, then a floor again.  At O the runner's lateral speed w =
 * 39.81 sin 8 deg = 5.54 m/s gives N/m = -w^2 / r + g = -236 m/s^2 < 0: no
 * contact at all.  Before the fix the engine integrated on through negative N
 * (issue 17: "normal_force_entry_N -5753 and flies 1.58 m"). */
typedef struct {
    double r;
} bump;

static void bump_eval(const void *ctx, double t, double yz[6])
{
    const bump *b = ctx;
    if (t < 0.0) {
        yz[0] = b->r * t;
        yz[1] = b->r;
        yz[2] = yz[3] = yz[4] = yz[5] = 0.0;
        return;
    }
    yz[0] = b->r * sin(t);
    yz[1] = b->r * cos(t);
    yz[2] = -b->r * sin(t);
    yz[3] = -b->r * (1.0 - cos(t));
    yz[4] = -b->r * sin(t);
    yz[5] = -b->r * cos(t);
}

static void test_negative_normal_at_entry(void **state)
{
    (void)state;
    bump b = {0.125};
    ta_section_curve c;
    memset(&c, 0, sizeof c);
    c.eval = bump_eval;
    c.ctx = &b;
    c.t_origin = 0.0;
    c.t_end = 1.0;
    c.ref_radius_m = b.r;
    c.floor_dir[0] = 1.0;
    c.t_top = ta_section_curve_find_top(&c);
    double par[TA_SHAPE_MAX_PARAMS] = {38.0, b.r, 0.0, 0.0};
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    char msg[256];
    assert_int_equal(ta_surface_build(&ta_shape_swept, &c, par, &in.surface, msg, sizeof msg), 0);
    in.speed_mps = 39.81;
    in.entry_angle_rad = 8.0 * DEG;
    ta_sim_result r;
    assert_int_equal(ta_sim_run(sim, &in, &r, 0.0, NULL, NULL), TA_OK);
    double w = 39.81 * sin(8.0 * DEG);
    expect_rel("N at entry", "N/m = -w^2/r + g (convex at O)", r.normal_force_entry_N,
               110.0 * (-w * w / b.r + 9.81), 0.02);
    assert_int_equal(r.event, TA_EVENT_CONTACT_LOST);
    expect_near("contact time", "released at O: N <= 0 there", r.contact_time_s, 0.0, 0.0);
    expect_near("zenith height", "released at O moving along the floor: no rise", r.zenith_height_m, 0.0, 1e-12);
}

static void test_bom(void **state)
{
    (void)state;
    static const char body[] = "y_m,z_m\n-0.12,0\n-0.08,0\n-0.04,0\n0,0.01\n0.01,0.04\n0.01,0.08\n0.01,0.12\n0.01,0.16\n";
    char with[sizeof body + 3];
    memcpy(with, "\xEF\xBB\xBF", 3);
    memcpy(with + 3, body, sizeof body);
    ta_diag_list d;
    ta_diag_init(&d);
    ta_profile_points a, b;
    assert_int_equal(ta_profile_csv_parse("plain.csv", body, strlen(body), &a, &d), TA_OK);
    assert_int_equal(ta_profile_csv_parse("bom.csv", with, strlen(body) + 3, &b, &d), TA_OK);
    assert_int_equal(a.n, b.n);
    for (size_t i = 0; i < a.n; i++) {
        assert_true(a.y_m[i] == b.y_m[i] && a.z_m[i] == b.z_m[i]);
        assert_int_equal(a.line[i], b.line[i]);
    }
    ta_profile_points_free(&a);
    ta_profile_points_free(&b);
    ta_diag_free(&d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_degenerate_refused),
        cmocka_unit_test(test_negative_normal_at_entry),
        cmocka_unit_test(test_bom),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
