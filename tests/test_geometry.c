/*
 * test_geometry.c - the fillet surfaces against finite differences and the
 * closed forms of doc/physics.md sections 2 and 5.
 *
 * Oracles:
 *   - central differences: r_u, r_v from r; r_uu, r_uv from r_u; r_uv, r_vv
 *     from r_v (so r_uv is checked both ways).  Step h = 1e-5 rad in u and v.
 *     The error of a central difference of a function of size S whose third
 *     derivative is also at most ~S (all components are trigonometric in u and
 *     v, times R, r or p) is S (h^2 / 6 + 2 eps / h) ~ 6e-11 S; the tolerance
 *     is 1e-9 S, with S = R + r + |p| (1 + |u|) the scale of the components;
 *   - the normal: unit (1e-14), orthogonal to r_u and r_v (1e-14 |r_u|, |r_v|),
 *     equal to doc/physics.md's (sin v sin u, sin v cos u, cos v) on the torus
 *     (1e-15), and pointing into the track (towards the tube's centre line,
 *     i.e. out of the ice): n_z > 0 on the floor, n along the outward radial
 *     direction on the wall (n_y > 0 at u = 0);
 *   - continuity in the slope: a helical tube of slope 1e-9 differs from the
 *     torus only by p u in z and p in r_u.z (p = R tan beta), so it matches the
 *     torus to 1e-9 R (1 + |u|) in every component;
 *   - ta_surface_for_slope(.., 0) is the torus, the same evaluator.
 */
#include <stdlib.h>
#include <string.h>

#include "ta_profile.h"
#include "ta_surface.h"
#include "test_util.h"

static const double FD_STEP = 1e-5;     /* rad, in u and in v */
static const double FD_TOL_REL = 1e-9;  /* of the component scale S */

/* (R, r) pairs: the paper's Whistler Turn 16, a tight turn with a big fillet. */
static const double GEOMS[][2] = {{38.0, 0.125}, {15.0, 0.3}, {80.0, 0.05}};
static const double US[] = {-1.0, -0.1, 0.0, 0.03, 0.4, 2.0};
static const double VS[] = {0.0, 1e-3, 0.1, 0.5, M_PI / 4, 1.2, M_PI / 2};

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double norm3(const double a[3]) { return sqrt(dot3(a, a)); }

static ta_surface_frame eval_at(const ta_surface *s, double u, double v)
{
    ta_surface_frame f;
    memset(&f, 0, sizeof f);
    s->eval(s, u, v, &f);
    return f;
}

/* Which member of the frame a finite difference is taken of. */
typedef enum { OF_R, OF_RU, OF_RV } member;

static const double *pick(const ta_surface_frame *f, member m)
{
    return m == OF_R ? f->r : m == OF_RU ? f->r_u : f->r_v;
}

/* Central difference of member m in direction du = 1 (u) or 0 (v). */
static void central(const ta_surface *s, double u, double v, member m, int along_u, double out[3])
{
    double du = along_u ? FD_STEP : 0.0, dv = along_u ? 0.0 : FD_STEP;
    ta_surface_frame p = eval_at(s, u + du, v + dv), q = eval_at(s, u - du, v - dv);
    for (int i = 0; i < 3; i++)
        out[i] = (pick(&p, m)[i] - pick(&q, m)[i]) / (2.0 * FD_STEP);
}

static void expect_vec(const char *what, const char *oracle, const ta_surface *s, double u, double v,
                       const double got[3], const double want[3], double tol)
{
    for (int i = 0; i < 3; i++) {
        char q[160];
        snprintf(q, sizeof q, "%s %s[%d] at u=%g v=%g (R %g, r %g, slope %g)", s->name, what, i, u, v,
                 s->turn_radius_m, s->fillet_radius_m, s->slope_rad);
        expect_near(q, oracle, got[i], want[i], tol);
    }
}

static void check_derivatives(const ta_surface *s)
{
    const double p = s->turn_radius_m * tan(s->slope_rad);
    for (size_t i = 0; i < N_OF(US); i++) {
        for (size_t j = 0; j < N_OF(VS); j++) {
            double u = US[i], v = VS[j], fd[3];
            double scale = s->turn_radius_m + s->fillet_radius_m + fabs(p) * (1.0 + fabs(u));
            double tol = FD_TOL_REL * scale;
            ta_surface_frame f = eval_at(s, u, v);
            const char *oracle = "central difference, h 1e-5, tol 1e-9 S";
            central(s, u, v, OF_R, 1, fd);
            expect_vec("r_u", oracle, s, u, v, f.r_u, fd, tol);
            central(s, u, v, OF_R, 0, fd);
            expect_vec("r_v", oracle, s, u, v, f.r_v, fd, tol);
            central(s, u, v, OF_RU, 1, fd);
            expect_vec("r_uu", oracle, s, u, v, f.r_uu, fd, tol);
            central(s, u, v, OF_RU, 0, fd);
            expect_vec("r_uv (d r_u / dv)", oracle, s, u, v, f.r_uv, fd, tol);
            central(s, u, v, OF_RV, 1, fd);
            expect_vec("r_uv (d r_v / du)", oracle, s, u, v, f.r_uv, fd, tol);
            central(s, u, v, OF_RV, 0, fd);
            expect_vec("r_vv", oracle, s, u, v, f.r_vv, fd, tol);
        }
    }
}

/* Position on the tube's centre line at longitude u: the centre of the
 * cross-section circle, at distance R from the turn axis and height r - p u. */
static void centre_line(const ta_surface *s, double u, double c[3])
{
    const double R = s->turn_radius_m, p = R * tan(s->slope_rad);
    c[0] = R * sin(u);
    c[1] = R * cos(u) - R;
    c[2] = s->fillet_radius_m - p * u;
}

static void check_normal(const ta_surface *s)
{
    for (size_t i = 0; i < N_OF(US); i++) {
        for (size_t j = 0; j < N_OF(VS); j++) {
            double u = US[i], v = VS[j];
            ta_surface_frame f = eval_at(s, u, v);
            char q[160];
            snprintf(q, sizeof q, "%s |n| at u=%g v=%g (slope %g)", s->name, u, v, s->slope_rad);
            expect_near(q, "unit normal, 1e-14", norm3(f.n), 1.0, 1e-14);
            snprintf(q, sizeof q, "%s n.r_u at u=%g v=%g (slope %g)", s->name, u, v, s->slope_rad);
            expect_near(q, "normal to the surface, 1e-14 |r_u|", dot3(f.n, f.r_u), 0.0, 1e-14 * norm3(f.r_u));
            snprintf(q, sizeof q, "%s n.r_v at u=%g v=%g (slope %g)", s->name, u, v, s->slope_rad);
            expect_near(q, "normal to the surface, 1e-14 |r_v|", dot3(f.n, f.r_v), 0.0, 1e-14 * norm3(f.r_v));

            /* Into the track: towards the tube centre line (the air side of
             * the concave fillet), never into the ice. */
            double c[3], to_c[3];
            centre_line(s, u, c);
            for (int k = 0; k < 3; k++)
                to_c[k] = c[k] - f.r[k];
            snprintf(q, sizeof q, "%s n.(centre - r)/r at u=%g v=%g (slope %g)", s->name, u, v, s->slope_rad);
            double cosang = dot3(f.n, to_c) / norm3(to_c);
            if (!(cosang > 0.9)) {
                print_error("%s [doc/physics.md 2: n points into the track, towards the tube centre]: "
                            "cos(angle) = %g, expected > 0.9\n", q, cosang);
                fail();
            }
            if (v == 0.0)
                assert_true(f.n[2] > 0.0);      /* on the floor: up */
            if (v == M_PI / 2) {                /* on the wall: away from the turn axis */
                double outward[3] = {sin(u), cos(u), 0.0};
                assert_true(dot3(f.n, outward) > 0.0);
                if (u == 0.0)
                    assert_true(f.n[1] > 0.0);
            }
            if (s->slope_rad == 0.0) {
                double want[3] = {sin(v) * sin(u), sin(v) * cos(u), cos(v)};
                expect_vec("n", "doc/physics.md 2: (sin v sin u, sin v cos u, cos v), 1e-15", s, u, v, f.n, want,
                           1e-15);
            }
        }
    }
}

/* doc/physics.md section 2, in closed form, for the torus (including r_vv with
 * the paper's sign typo corrected). */
static void check_torus_closed_form(const ta_surface *s)
{
    const double R = s->turn_radius_m, r = s->fillet_radius_m;
    for (size_t i = 0; i < N_OF(US); i++) {
        for (size_t j = 0; j < N_OF(VS); j++) {
            double u = US[i], v = VS[j];
            double su = sin(u), cu = cos(u), sv = sin(v), cv = cos(v), rho = R - r * sv;
            ta_surface_frame f = eval_at(s, u, v);
            const char *o = "doc/physics.md 2 closed form, 1e-14 R";
            double tol = 1e-14 * R;
            expect_vec("r", o, s, u, v, f.r, (double[3]){rho * su, rho * cu - R, r * (1 - cv)}, tol);
            expect_vec("r_u", o, s, u, v, f.r_u, (double[3]){rho * cu, -rho * su, 0}, tol);
            expect_vec("r_v", o, s, u, v, f.r_v, (double[3]){-r * cv * su, -r * cv * cu, r * sv}, tol);
            expect_vec("r_uu", o, s, u, v, f.r_uu, (double[3]){-rho * su, -rho * cu, 0}, tol);
            expect_vec("r_uv", o, s, u, v, f.r_uv, (double[3]){-r * cv * cu, r * cv * su, 0}, tol);
            expect_vec("r_vv", o, s, u, v, f.r_vv, (double[3]){r * sv * su, r * sv * cu, r * cv}, tol);
            /* G = diag(rho^2, r^2): r_u . r_v = 0 on the torus */
            expect_near("torus r_u.r_v", "doc/physics.md 2: G diagonal, 1e-14 R r", dot3(f.r_u, f.r_v), 0.0,
                        1e-14 * R * r);
        }
    }
}

/* ------------------------------------------------------------------ tests */

static void test_torus_derivatives(void **state)
{
    (void)state;
    for (size_t k = 0; k < N_OF(GEOMS); k++) {
        ta_surface s;
        ta_surface_torus(&s, GEOMS[k][0], GEOMS[k][1]);
        check_derivatives(&s);
        check_torus_closed_form(&s);
    }
}

static void test_helical_derivatives(void **state)
{
    (void)state;
    const double slopes[] = {0.1, -0.2};
    for (size_t k = 0; k < N_OF(GEOMS); k++) {
        for (size_t i = 0; i < N_OF(slopes); i++) {
            ta_surface s;
            ta_surface_helical_tube(&s, GEOMS[k][0], GEOMS[k][1], slopes[i]);
            check_derivatives(&s);
            /* doc/physics.md 5: r_u . r_v = -p r sin v */
            double p = s.turn_radius_m * tan(slopes[i]);
            for (size_t j = 0; j < N_OF(VS); j++) {
                ta_surface_frame f = eval_at(&s, 0.2, VS[j]);
                expect_near("helical r_u.r_v", "doc/physics.md 5: -p r sin v, 1e-13 R r", dot3(f.r_u, f.r_v),
                            -p * s.fillet_radius_m * sin(VS[j]), 1e-13 * s.turn_radius_m * s.fillet_radius_m);
            }
        }
    }
}

static void test_normals(void **state)
{
    (void)state;
    const double slopes[] = {0.1, -0.2};
    for (size_t k = 0; k < N_OF(GEOMS); k++) {
        ta_surface s;
        ta_surface_torus(&s, GEOMS[k][0], GEOMS[k][1]);
        check_normal(&s);
        for (size_t i = 0; i < N_OF(slopes); i++) {
            ta_surface_helical_tube(&s, GEOMS[k][0], GEOMS[k][1], slopes[i]);
            check_normal(&s);
            /* doc/physics.md 5: the floor normal is tilted by beta, n_z = cos(beta) */
            ta_surface_frame f = eval_at(&s, 0.3, 0.0);
            expect_near("helical floor n_z", "doc/physics.md 5: cos(beta), 1e-15", f.n[2], cos(slopes[i]), 1e-15);
        }
    }
}

static void expect_frames_close(const ta_surface *a, const ta_surface *b, double u, double v, double tol,
                                double tol_n, const char *oracle)
{
    ta_surface_frame fa = eval_at(a, u, v), fb = eval_at(b, u, v);
    expect_vec("r", oracle, a, u, v, fa.r, fb.r, tol);
    expect_vec("r_u", oracle, a, u, v, fa.r_u, fb.r_u, tol);
    expect_vec("r_v", oracle, a, u, v, fa.r_v, fb.r_v, tol);
    expect_vec("r_uu", oracle, a, u, v, fa.r_uu, fb.r_uu, tol);
    expect_vec("r_uv", oracle, a, u, v, fa.r_uv, fb.r_uv, tol);
    expect_vec("r_vv", oracle, a, u, v, fa.r_vv, fb.r_vv, tol);
    expect_vec("n", oracle, a, u, v, fa.n, fb.n, tol_n);
}

static void test_helical_tends_to_torus(void **state)
{
    (void)state;
    for (size_t k = 0; k < N_OF(GEOMS); k++) {
        ta_surface torus, tube, tube0;
        ta_surface_torus(&torus, GEOMS[k][0], GEOMS[k][1]);
        ta_surface_helical_tube(&tube, GEOMS[k][0], GEOMS[k][1], 1e-9);
        ta_surface_helical_tube(&tube0, GEOMS[k][0], GEOMS[k][1], 0.0);
        for (size_t i = 0; i < N_OF(US); i++) {
            for (size_t j = 0; j < N_OF(VS); j++) {
                double u = US[i], v = VS[j], R = GEOMS[k][0];
                /* differences are p u = R tan(1e-9) u in z and p in r_u.z; n tilts
                 * by at most beta = 1e-9 rad */
                expect_frames_close(&tube, &torus, u, v, 1e-9 * R * (1.0 + fabs(u)), 2e-9,
                                    "torus; slope 1e-9 moves z by R tan(beta) u: 1e-9 R (1+|u|), n 2e-9");
                /* slope exactly 0: the header promises exactly the torus (rounding only) */
                expect_frames_close(&tube0, &torus, u, v, 1e-15 * R, 1e-15,
                                    "torus; helical tube at slope 0, 1e-15 R, n 1e-15");
            }
        }
    }
}

static void test_surface_for_slope(void **state)
{
    (void)state;
    ta_surface torus, s;
    ta_surface_torus(&torus, 38.0, 0.125);
    ta_surface_for_slope(&s, 38.0, 0.125, 0.0);
    assert_string_equal(s.name, "torus");
    assert_ptr_equal(s.eval, torus.eval);
    assert_true(s.slope_rad == 0.0);
    assert_true(s.turn_radius_m == 38.0 && s.fillet_radius_m == 0.125);
    expect_near("v_top", "quarter-round fillet: pi/2", s.v_top_rad, M_PI / 2, 0.0);

    ta_surface_for_slope(&s, 38.0, 0.125, 0.1);
    assert_string_equal(s.name, "helical_tube");
    assert_ptr_not_equal(s.eval, torus.eval);
    assert_true(s.slope_rad == 0.1);
    expect_near("v_top", "quarter-round fillet: pi/2", s.v_top_rad, M_PI / 2, 0.0);
}

/* The parameter vector: ta_surface_build on the quarter circle gives the same
 * surface as ta_surface_for_slope (oracle: the direct constructor, exactly),
 * ta_surface_with_param moves one named entry, and parameters outside the
 * domain are refused with a message. */
static void test_shape_vector(void **state)
{
    (void)state;
    const ta_shape *qc = &ta_shape_quarter_circle;
    assert_int_equal(qc->n_params, 3);
    assert_int_equal(ta_shape_param_index(qc, "turn_radius"), TA_PARAM_TURN_RADIUS);
    assert_int_equal(ta_shape_param_index(qc, "fillet_radius"), TA_PARAM_FILLET_RADIUS);
    assert_int_equal(ta_shape_param_index(qc, "slope"), TA_PARAM_SLOPE);
    assert_int_equal(ta_shape_param_index(qc, "depth"), -1);
    /* one table: both shapes name their entries from ta_shape_params, the
     * profile with the entry point O after the quarter circle's three */
    const ta_shape *sw = &ta_shape_swept;
    assert_int_equal(sw->n_params, 4);
    assert_ptr_equal(qc->params, ta_shape_params);
    assert_ptr_equal(sw->params, ta_shape_params);
    assert_int_equal(ta_shape_param_index(sw, "entry_point"), TA_PARAM_ENTRY_POINT);
    assert_int_equal(ta_shape_param_index(qc, "entry_point"), -1);
    const double slopes[] = {0.0, 0.1};
    for (size_t i = 0; i < N_OF(slopes); i++) {
        double p[TA_SHAPE_MAX_PARAMS] = {38.0, 0.125, slopes[i], 0.0};
        ta_surface built, direct;
        char msg[128];
        assert_int_equal(ta_surface_build(qc, NULL, p, &built, msg, sizeof msg), TA_OK);
        ta_surface_for_slope(&direct, 38.0, 0.125, slopes[i]);
        assert_ptr_equal(built.eval, direct.eval);
        assert_ptr_equal(built.shape, qc);
        expect_near("length scale", "quarter circle: its radius", built.length_scale_m, 0.125, 0.0);
        expect_frames_close(&built, &direct, 0.3, 0.7, 0.0, 0.0, "ta_surface_for_slope, exactly");

        ta_surface moved;
        assert_int_equal(ta_surface_with_param(&built, TA_PARAM_FILLET_RADIUS, 0.2, &moved, msg, sizeof msg), TA_OK);
        ta_surface_for_slope(&direct, 38.0, 0.2, slopes[i]);
        expect_frames_close(&moved, &direct, 0.3, 0.7, 0.0, 0.0, "r moved to 0.2: ta_surface_for_slope, exactly");
        expect_near("turn radius kept", "unchanged entry", moved.params[TA_PARAM_TURN_RADIUS], 38.0, 0.0);

        msg[0] = '\0';
        assert_int_equal(ta_surface_with_param(&built, TA_PARAM_FILLET_RADIUS, 38.0, &moved, msg, sizeof msg), TA_ERR_INPUT);
        assert_true(msg[0] != '\0');
        assert_int_equal(ta_surface_with_param(&built, TA_PARAM_TURN_RADIUS, NAN, &moved, msg, sizeof msg), TA_ERR_INPUT);
        assert_int_equal(ta_surface_with_param(&built, TA_PARAM_SLOPE, 1.5, &moved, msg, sizeof msg), TA_ERR_INPUT);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_torus_derivatives),
        cmocka_unit_test(test_helical_derivatives),
        cmocka_unit_test(test_normals),
        cmocka_unit_test(test_helical_tends_to_torus),
        cmocka_unit_test(test_surface_for_slope),
        cmocka_unit_test(test_shape_vector),
    };
    return cmocka_run_group_tests_name("geometry", tests, NULL, NULL);
}
