/*
 * test_ride_surface.c - the ride's track surface (doc/physics.md section 10)
 * against finite differences.
 *
 * Oracles and tolerances:
 *   - every derivative of X(s, q) against central differences (h = 1e-5 in s
 *     and q) of the lower one, on every part (floor, arc, wall) of both sides,
 *     in a blend of the corner radius (r' and r'' non-zero), on a line with
 *     grade and curvature both changing (theta' and k' non-zero).  X itself
 *     has no closed form (C(s) is an integral), so the s-derivatives are taken
 *     in the moving frame: for a vector V = V_H H + V_N N + V_Z Z,
 *     dV/ds = (V_H' - k V_N) H + (V_N' + k V_H) N + V_Z' Z (H' = k N, N' = -k H),
 *     and X_s = T + d(y N + z Z)/ds with T = (cos theta, 0, -sin theta).
 *     Tolerance 1e-7 absolute (the differences' error is O(h^2 X''') ~ 1e-9
 *     with r >= 0.1 m here; rounding ~1e-11);
 *   - |X_q| = 1 (q is arc length along the cross-section) to 1e-12;
 *   - the unit normal: |n| = 1, n . X_s = n . X_q = 0 to 1e-12, n has no N
 *     component on the floor (level across), pointing into the track on the walls (-N on the left,
 *     +N on the right);
 *   - C1 across the toe and the arc's top: X_s and X_q from the two parts'
 *     formulas agree there to 1e-12;
 *   - the blend: the smootherstep's values at 0, 1/2, 1 (0, 1/2, 1) and its
 *     derivatives against central differences (1e-7); constant before the first
 *     and after the last station; radii below 2 cm ridden as 2 cm.
 */
#include <stdlib.h>
#include <string.h>

#include "ride_surface.h"
#include "test_util.h"

static ta_ride_cross_section XS[3] = {
    { .station_m = 0.0, .side = { { 0.10, 1.2 }, { 0.10, 1.2 } } },
    { .station_m = 40.0, .side = { { 3.00, 2.5 }, { 0.15, 1.0 } } },
    { .station_m = 100.0, .side = { { 0.005, 1.2 }, { 2.0, 3.0 } } },
};
static ta_ride_surface SURF = { .floor_width_m = 1.4, .sections = XS, .n_sections = 3 };

/* the line at s: G = G0 + dG s, k = k0 + dk s */
static const double G0 = 0.10, DG = 0.002, K0 = 0.01, DK = 0.0007;

static void line_at(double s, rs_line *L) { ta_rs_line_make(G0 + DG * s, DG, K0 + DK * s, DK, L); }

static void geom_at(double s, double q, rs_region reg, rs_geom *g)
{
    rs_line L;
    rs_section x;
    line_at(s, &L);
    ta_rs_section_at(&SURF, s, &x);
    ta_rs_eval(&L, &x, q, reg, g);
}

/* d/ds of a moving-frame vector from central differences of its components */
static void frame_ds(const double vm[3], const double vp[3], const double v[3], double k, double h, double out[3])
{
    double d[3];
    for (int i = 0; i < 3; i++)
        d[i] = (vp[i] - vm[i]) / (2.0 * h);
    out[0] = d[0] - k * v[1];
    out[1] = d[1] + k * v[0];
    out[2] = d[2];
}

static void expect_vec(const char *what, const double got[3], const double want[3], double tol)
{
    static const char *comp[3] = { "H", "N", "Z" };
    for (int i = 0; i < 3; i++) {
        char q[96];
        snprintf(q, sizeof q, "%s_%s", what, comp[i]);
        expect_near(q, "finite differences", got[i], want[i], tol);
    }
}

static void check_point(double s, double q, rs_region reg)
{
    const double h = 1e-5, tol = 1e-7;
    rs_geom g, sm, sp, qm, qp;
    geom_at(s, q, reg, &g);
    geom_at(s - h, q, reg, &sm);
    geom_at(s + h, q, reg, &sp);
    geom_at(s, q - h, reg, &qm);
    geom_at(s, q + h, reg, &qp);
    rs_line L;
    line_at(s, &L);

    /* X_q: position relative to C is (0, y, z) in the frame, which does not turn with q */
    double Xq[3] = { 0.0, (qp.y - qm.y) / (2 * h), (qp.z - qm.z) / (2 * h) };
    expect_vec("X_q", g.Xq, Xq, tol);
    /* X_s = T + d(y N + z Z)/ds */
    double pm[3] = { 0, sm.y, sm.z }, pp[3] = { 0, sp.y, sp.z }, p0[3] = { 0, g.y, g.z }, dp[3];
    frame_ds(pm, pp, p0, L.k, h, dp);
    double Xs[3] = { L.cos_t + dp[0], dp[1], -L.sin_t + dp[2] };
    expect_vec("X_s", g.Xs, Xs, tol);
    /* second derivatives */
    double Xqq[3], Xsq_q[3], Xsq_s[3], Xss[3];
    for (int i = 0; i < 3; i++) {
        Xqq[i] = (qp.Xq[i] - qm.Xq[i]) / (2 * h);
        Xsq_q[i] = (qp.Xs[i] - qm.Xs[i]) / (2 * h);
    }
    frame_ds(sm.Xq, sp.Xq, g.Xq, L.k, h, Xsq_s);
    frame_ds(sm.Xs, sp.Xs, g.Xs, L.k, h, Xss);
    expect_vec("X_qq", g.Xqq, Xqq, tol);
    expect_vec("X_sq (d/dq X_s)", g.Xsq, Xsq_q, tol);
    expect_vec("X_sq (d/ds X_q)", g.Xsq, Xsq_s, tol);
    expect_vec("X_ss", g.Xss, Xss, tol);
    /* arc length and the normal */
    double nq = sqrt(g.Xq[0] * g.Xq[0] + g.Xq[1] * g.Xq[1] + g.Xq[2] * g.Xq[2]);
    expect_near("|X_q|", "q is arc length", nq, 1.0, 1e-12);
    double nn = 0, ns = 0, nqd = 0;
    for (int i = 0; i < 3; i++) {
        nn += g.n[i] * g.n[i];
        ns += g.n[i] * g.Xs[i];
        nqd += g.n[i] * g.Xq[i];
    }
    expect_near("|n|", "unit", sqrt(nn), 1.0, 1e-12);
    expect_near("n . X_s", "normal", ns, 0.0, 1e-12);
    expect_near("n . X_q", "normal", nqd, 0.0, 1e-12);
    if (reg.part == RS_FLOOR) {   /* the floor tilts along the track only */
        expect_near("n_N on the floor", "level across", g.n[1], 0.0, 1e-12);
        assert_true(g.n[2] > 0.9);
    }
    if (reg.part == RS_WALL)
        expect_near("n_N on a wall", "into the track", g.n[1], reg.side == TA_SIDE_LEFT ? -1.0 : 1.0, 0.05);
}

static void test_derivatives(void **state)
{
    (void)state;
    const double stations[] = { 12.0, 23.0, 31.0, 55.0, 83.0 }; /* inside the blends */
    for (size_t i = 0; i < sizeof stations / sizeof *stations; i++) {
        double s = stations[i];
        rs_section x;
        ta_rs_section_at(&SURF, s, &x);
        assert_true(fabs(x.dr[0]) > 1e-4 && fabs(x.ddr[0]) > 1e-6);   /* a real blend */
        check_point(s, 0.3, (rs_region){ RS_FLOOR, TA_SIDE_LEFT });
        check_point(s, -0.5, (rs_region){ RS_FLOOR, TA_SIDE_RIGHT });
        for (int side = 0; side < 2; side++) {
            double sg = side == TA_SIDE_LEFT ? 1.0 : -1.0, r = x.r[side];
            check_point(s, sg * (x.half_w + 0.37 * M_PI / 2 * r), (rs_region){ RS_ARC, (ta_side)side });
            check_point(s, sg * (x.half_w + 0.93 * M_PI / 2 * r), (rs_region){ RS_ARC, (ta_side)side });
            check_point(s, sg * (x.half_w + M_PI / 2 * r + 0.4), (rs_region){ RS_WALL, (ta_side)side });
        }
    }
}

static void test_c1_at_boundaries(void **state)
{
    (void)state;
    for (double s = 5.0; s < 100.0; s += 17.0) {
        rs_section x;
        ta_rs_section_at(&SURF, s, &x);
        for (int side = 0; side < 2; side++) {
            rs_geom a, b;
            double toe = ta_rs_toe_q(&x, (ta_side)side), top = ta_rs_top_q(&x, (ta_side)side);
            geom_at(s, toe, (rs_region){ RS_FLOOR, (ta_side)side }, &a);
            geom_at(s, toe, (rs_region){ RS_ARC, (ta_side)side }, &b);
            for (int i = 0; i < 3; i++) {
                expect_near("X_s at the toe", "C1: floor = arc", a.Xs[i], b.Xs[i], 1e-12);
                expect_near("X_q at the toe", "C1: floor = arc", a.Xq[i], b.Xq[i], 1e-12);
            }
            geom_at(s, top, (rs_region){ RS_ARC, (ta_side)side }, &a);
            geom_at(s, top, (rs_region){ RS_WALL, (ta_side)side }, &b);
            expect_near("z at the arc's top", "C0", a.z, b.z, 1e-12);
            for (int i = 0; i < 3; i++) {
                expect_near("X_s at the arc's top", "C1: arc = wall", a.Xs[i], b.Xs[i], 1e-12);
                expect_near("X_q at the arc's top", "C1: arc = wall", a.Xq[i], b.Xq[i], 1e-12);
            }
            /* the region of a boundary point follows the direction of motion */
            assert_int_equal(ta_rs_region_of(&x, toe, side == 0 ? 1.0 : -1.0).part, RS_ARC);
            assert_int_equal(ta_rs_region_of(&x, toe, side == 0 ? -1.0 : 1.0).part, RS_FLOOR);
            assert_int_equal(ta_rs_region_of(&x, top, side == 0 ? 1.0 : -1.0).part, RS_WALL);
        }
    }
}

static void test_blend(void **state)
{
    (void)state;
    double d1, d2;
    expect_near("F(0)", "smootherstep", ta_rs_smootherstep(0.0, &d1, &d2), 0.0, 0.0);
    expect_near("F(1/2)", "smootherstep", ta_rs_smootherstep(0.5, &d1, &d2), 0.5, 1e-15);
    expect_near("F(1)", "smootherstep", ta_rs_smootherstep(1.0, &d1, &d2), 1.0, 0.0);
    for (double f = 0.05; f < 1.0; f += 0.1) {
        double a1, a2, b1, b2, h = 1e-5;
        ta_rs_smootherstep(f, &d1, &d2);
        double Fm = ta_rs_smootherstep(f - h, &a1, &a2), Fp = ta_rs_smootherstep(f + h, &b1, &b2);
        expect_near("F'", "finite differences", d1, (Fp - Fm) / (2 * h), 1e-7);
        expect_near("F''", "finite differences", d2, (b1 - a1) / (2 * h), 1e-7);
    }
    ta_ride_wall w[2];
    ta_ride_surface_at(&SURF, -50.0, w);
    expect_near("r before the first station", "constant", w[0].corner_radius_m, 0.10, 0.0);
    ta_ride_surface_at(&SURF, 20.0, w);
    expect_near("r half way", "F(1/2) = 1/2", w[0].corner_radius_m, 0.5 * (0.10 + 3.0), 1e-12);
    expect_near("height half way", "F(1/2) = 1/2", w[1].height_m, 0.5 * (1.2 + 1.0), 1e-12);
    ta_ride_surface_at(&SURF, 500.0, w);
    expect_near("r after the last station", "constant", w[1].corner_radius_m, 2.0, 0.0);
    rs_section x;
    ta_rs_section_at(&SURF, 500.0, &x);
    expect_near("r ridden", "section 10: 2 cm minimum", x.r[0], TA_RIDE_MIN_CORNER_RADIUS_M, 0.0);
    expect_near("r as given", "blend", x.r_raw[0], 0.005, 0.0);
    assert_string_equal(ta_side_name(TA_SIDE_LEFT), "left");
    assert_string_equal(ta_side_name(TA_SIDE_RIGHT), "right");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_derivatives),
        cmocka_unit_test(test_c1_at_boundaries),
        cmocka_unit_test(test_blend),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
