/*
 * test_worst_case.c - issue 4: the worst case over tolerances, the verdict it
 * decides, sensitivities, determinism.
 *
 * Oracles: a brute-force grid (7 points per varying dimension) for the worst
 * case (must not beat it by more than 1e-3 m), and a fresh simulation at the
 * point it reports (must give its h_z to twice the accuracy target); the
 * paper's "13% more speed, 27% more height" for the speed elasticity
 * (ln 1.27 / ln 1.13 = 1.96, issue 4 asks 2.0 +- 0.15); physics for the signs.
 */
#include <stdlib.h>
#include <string.h>

#include "ta_audit.h"
#include "ta_report.h"
#include "ta_search.h"
#include "test_sim.h"
#include "test_util.h"

static double zenith(double angle, double R, double r, double beta, double speed)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_for_slope(&in.surface, R, r, beta);
    in.speed_mps = speed;
    ta_sim_result res;
    assert_int_equal(ta_zenith_at(sim, &in, angle, &res), TA_OK);
    return res.zenith_height_m;
}

/* nominal: angle deg, R m, r m, beta rad, speed m/s, exit wall m */
typedef struct {
    double angle_deg, turn_radius_m, fillet_radius_m, slope_rad, speed_mps, exit_wall_height_m;
} nominal_case;

typedef struct {
    nominal_case nominal;
    ta_tolerances tol;
    double amin, amax;
} box_case;

static void test_worst_case_beats_grid(void **state)
{
    (void)state;
    const box_case cases[] = {
        {{8.0, 38.0, 0.125, 0.0, 39.81, 1.0}, {2.0, 0.025, 0.02, 0.05, 1.0, 0.0}, 6.0, 10.0},
        {{5.0, 20.0, 0.10, 0.08, 30.0, 1.5}, {1.0, 0.02, 0.01, 0.0, 2.0, 0.0}, 3.0, 9.0},
        {{4.0, 60.0, 0.15, -0.1, 42.0, 1.2}, {3.0, 0.03, 0.02, 0.1, 1.5, 0.0}, 2.0, 7.0},
        {{10.0, 15.0, 0.05, 0.05, 25.0, 2.0}, {0.5, 0.01, 0.0, 0.0, 0.5, 0.0}, 8.0, 12.0},
        {{6.0, 80.0, 0.2, 0.12, 35.0, 1.0}, {0.0, 0.05, 0.03, 0.0, 0.0, 0.0}, 4.0, 8.0},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        const box_case *c = &cases[k];
        ta_sim_input base;
        ta_sim_input_defaults(&base);
        ta_surface_for_slope(&base.surface, c->nominal.turn_radius_m, c->nominal.fillet_radius_m,
                             c->nominal.slope_rad);
        base.speed_mps = c->nominal.speed_mps;
        ta_params nominal = {c->nominal.angle_deg, c->nominal.speed_mps, c->nominal.exit_wall_height_m, {0}};
        ta_worst_case w;
        char msg[256];
        assert_int_equal(ta_worst_case_search(sim, &base, &nominal, &c->tol, c->amin, c->amax, 0.0, &w, msg,
                                              sizeof msg),
                         TA_OK);
        assert_true(w.computed);
        /* brute-force grid, 7 points per dimension (a dimension without tolerance has one) */
        double lo[5] = {c->amin, c->nominal.turn_radius_m - c->tol.turn_radius_m,
                        c->nominal.fillet_radius_m - c->tol.fillet_radius_m, c->nominal.slope_rad - c->tol.slope_rad,
                        c->nominal.speed_mps - c->tol.speed_mps};
        double hi[5] = {c->amax, c->nominal.turn_radius_m + c->tol.turn_radius_m,
                        c->nominal.fillet_radius_m + c->tol.fillet_radius_m, c->nominal.slope_rad + c->tol.slope_rad,
                        c->nominal.speed_mps + c->tol.speed_mps};
        int npts[5];
        long total = 1;
        for (int d = 0; d < 5; d++) {
            npts[d] = hi[d] > lo[d] ? 7 : 1;
            total *= npts[d];
        }
        double grid_best = 0.0;
        for (long m = 0; m < total; m++) {
            double x[5];
            long rem = m;
            for (int d = 0; d < 5; d++) {
                int i = (int)(rem % npts[d]);
                rem /= npts[d];
                x[d] = npts[d] == 1 ? lo[d] : lo[d] + (hi[d] - lo[d]) * i / (npts[d] - 1);
            }
            double h = zenith(x[0], x[1], x[2], x[3], x[4]);
            if (h > grid_best)
                grid_best = h;
        }
        print_message("case %zu: worst case h_z %.6f m (%ld sims, %d dims), grid best %.6f m over %ld points\n", k,
                      w.zenith_height_m, w.simulations, w.dimensions, grid_best, total);
        expect_near("worst h_z - grid best (m), one-sided", "brute-force grid: no point beats it by > 1e-3 m",
                    fmin(w.zenith_height_m - grid_best, 0.0), 0.0, 1e-3);
        /* The reported worst point is a point of the box, and a fresh simulation
         * there gives the reported h_z (oracle: ta_zenith_at, independent of the
         * search's bookkeeping; fails if the search reports one point's value at
         * another point, or leaves the box). */
        const double at[5] = {w.at.angle_deg, w.at.geom[TA_PARAM_TURN_RADIUS], w.at.geom[TA_PARAM_FILLET_RADIUS],
                              w.at.geom[TA_PARAM_SLOPE], w.at.speed_mps};
        for (int d = 0; d < 5; d++) {
            assert_true(at[d] >= lo[d] - 1e-12 * fabs(lo[d]));
            assert_true(at[d] <= hi[d] + 1e-12 * fabs(hi[d]));
        }
        expect_rel("h_z re-simulated at the reported worst point (m)",
                   "ta_zenith_at at w.at, to the simulator's accuracy target (the search runs batches)",
                   zenith(at[0], at[1], at[2], at[3], at[4]), w.zenith_height_m, 2.0 * TA_SIM_ACCURACY_REL);
    }
}

static ta_section make_section(const char *id, double R, double r, double wall)
{
    ta_section s;
    memset(&s, 0, sizeof s);
    s.id = (char *)id;
    s.turn = (char *)"T";
    s.turn_radius_m = R;
    s.fillet_radius_m = r;
    s.in_bend = false;
    s.exit_wall_height_m = wall;
    return s;
}

static ta_rules make_rules(void)
{
    ta_rules r;
    memset(&r, 0, sizeof r);
    r.name = (char *)"test";
    r.file = (char *)"test.yaml";
    r.speed_basis = TA_SPEED_MEASURED_MAX;
    r.speed_factor = 1.0;
    r.angle_min_deg = 0.5;
    r.angle_max_deg = 6.0;
    r.criterion = TA_CRITERION_ZENITH;
    r.com_fraction = 1.0;
    r.bend_fillets_allowed = true;
    return r;
}

/* A section contained at nominal values but not over its tolerance box. */
static void test_fails_within_tolerance(void **state)
{
    (void)state;
    ta_rules rules = make_rules();
    /* paper geometry at 39.81 m/s: h_z(6 deg) is 0.355 m; a 0.38 m wall
     * contains it, but not a 2 m/s faster run over a 0.05 m lower wall */
    ta_section sec[2] = {make_section("nominal-only", 38.0, 0.125, 0.38), make_section("exact", 38.0, 0.125, 0.38)};
    sec[0].tol.speed_mps = 2.0;
    sec[0].tol.exit_wall_height_m = 0.05;
    ta_track track;
    memset(&track, 0, sizeof track);
    track.file = (char *)"t.yaml";
    track.name = (char *)"t";
    track.state = (char *)"";
    track.has_measured_max = true;
    track.measured_max_mps = 39.81;
    track.sections = sec;
    track.n_sections = 2;
    ta_track_audit a;
    ta_diag_list diags;
    ta_diag_init(&diags);
    assert_int_equal(ta_audit_track(sim, &track, &rules, NULL, &a, &diags), TA_OK);
    const ta_finding *f0 = &a.findings[0], *f1 = &a.findings[1];
    print_message("nominal h_z %.4f m vs wall 0.38; worst case %.4f m vs %.2f at %.2f m/s\n",
                  f0->worst_zenith_height_m, f0->worst_case.zenith_height_m, f0->worst_case.at.exit_wall_height_m,
                  f0->worst_case.at.speed_mps);
    assert_true(f0->exit_wall_height_m - f0->nominal_required_wall_height_m > 0.0); /* nominal passes */
    /* the requirement is the box's (issue 9): the wall it asks for fails here */
    assert_true(f0->containment_margin_m < 0.0);
    assert_true(f0->required_wall_height_m > f0->exit_wall_height_m);
    expect_near("required wall", "box h_z + margin + wall tolerance", f0->required_wall_height_m,
                f0->worst_case.zenith_height_m + rules.margin_m + f0->tol.exit_wall_height_m, 1e-12);
    assert_false(f0->pass);
    assert_true(f0->flags & TA_FLAG_FAILS_WITHIN_TOLERANCE);
    assert_true(f0->worst_case.margin_m < 0.0);
    expect_near("worst-case speed m/s", "box edge: nominal + tolerance", f0->worst_case.at.speed_mps, 41.81, 1e-9);
    expect_near("worst-case wall m", "box edge: nominal - tolerance", f0->worst_case.at.exit_wall_height_m, 0.33, 1e-12);
    assert_true(f1->pass);
    assert_false(f1->worst_case.computed);
    ta_track_audit_free(&a);

    /* Flight height at the exit wall (doc/physics.md section 7): with the wall at
     * the distance to the zenith the path is at its zenith there (oracle: the
     * parabola's apex, computed independently from t_f and h_z). */
    sec[1].has_exit_wall_distance = true;
    sec[1].exit_wall_distance_m = 1.0;
    assert_int_equal(ta_audit_track(sim, &track, &rules, NULL, &a, &diags), TA_OK);
    double dz = a.findings[1].worst.distance_to_zenith_m;
    ta_track_audit_free(&a);
    sec[1].exit_wall_distance_m = dz;
    assert_int_equal(ta_audit_track(sim, &track, &rules, NULL, &a, &diags), TA_OK);
    f1 = &a.findings[1];
    assert_true(f1->has_height_at_exit_wall);
    expect_rel("height at the wall m", "apex of the flight parabola = h_z", f1->height_at_exit_wall_m,
               f1->worst_zenith_height_m, 1e-9);
    sec[1].has_exit_wall_distance = false;

    /* determinism: two runs give byte-identical JSON */
    char *buf[2] = {NULL, NULL};
    size_t len[2];
    for (int k = 0; k < 2; k++) {
        ta_track_audit b;
        assert_int_equal(ta_audit_track(sim, &track, &rules, NULL, &b, &diags), TA_OK);
        FILE *mf = open_memstream(&buf[k], &len[k]);
        ta_audit_run run = {"test", &rules, &b, 1, 1.0};
        ta_write_audit_json(mf, &run);
        fclose(mf);
        ta_track_audit_free(&b);
    }
    assert_int_equal(len[0], len[1]);
    assert_memory_equal(buf[0], buf[1], len[0]);
    free(buf[0]);
    free(buf[1]);
    ta_track_audit_free(&a);
    ta_diag_free(&diags);
}

static void test_sensitivity(void **state)
{
    (void)state;
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_torus(&in.surface, 38.0, 0.125);
    in.speed_mps = 39.81;
    in.entry_angle_rad = 8.0 * DEG;
    ta_sensitivity s;
    char msg[256];
    assert_int_equal(ta_sensitivity_at(sim, &in, 1.0, NULL, &s, msg, sizeof msg), TA_OK);
    print_message("elasticity of h_z: speed %.4f angle %.4f R %.4f r %.4f; dh/dbeta %.4f m/rad\n",
                  s.zenith[TA_SENS_SPEED].value, s.zenith[TA_SENS_ANGLE].value, s.zenith[TA_SENS_TURN_RADIUS].value,
                  s.zenith[TA_SENS_FILLET_RADIUS].value, s.zenith[TA_SENS_SLOPE].value);
    print_message("elasticity of the critical angle: speed %.4f R %.4f r %.4f\n", s.critical[TA_SENS_SPEED].value,
                  s.critical[TA_SENS_TURN_RADIUS].value, s.critical[TA_SENS_FILLET_RADIUS].value);
    assert_true(s.zenith[TA_SENS_SPEED].defined && s.zenith[TA_SENS_SPEED].stable);
    /* At 8 deg the runner reaches the top of the fillet, where energy and
     * angular momentum give h_z = s0^2 (1 - R^2 cos^2 gamma / (R - r)^2) / (2 g)
     * (doc/physics.md 7): exactly s0^2, an elasticity of exactly 2 (the paper's
     * +13% speed, +27% h_z is 1.13^2).  Checked first: the event and h_z
     * against that formula to the accuracy target (1e-6 rel + 1e-7 m); then
     * the elasticity, a central difference at +-TA_SENS_REL_STEP / 2 of the
     * speed, exact for s0^2, so only each h_z's error (<= 1e-6 rel) remains:
     * 2 x 1e-6 / (2 x 5e-4) = 2e-3. */
    ta_sim_result top;
    assert_int_equal(ta_sim_run(sim, &in, &top, 0.0, NULL, NULL), TA_OK);
    assert_int_equal(top.event, TA_EVENT_TOP_OF_FILLET);
    double cg = 38.0 * cos(8.0 * DEG) / (38.0 - 0.125);
    double h_top = 39.81 * 39.81 * (1.0 - cg * cg) / (2.0 * in.gravity_mps2);
    expect_near("h_z at the top of the fillet, 8 deg", "energy and angular momentum (doc/physics.md 7)",
                top.zenith_height_m, h_top, TA_SIM_ACCURACY_REL * h_top + TA_SIM_ACCURACY_ABS_M);
    expect_near("speed elasticity of h_z", "exactly 2 (h_z = s0^2 (...)), central differences of h_z to 1e-6 rel",
                s.zenith[TA_SENS_SPEED].value, 2.0, 2e-3);
    assert_true(s.zenith[TA_SENS_ANGLE].value > 0.0);        /* higher angle, higher flight */
    assert_true(s.critical[TA_SENS_SPEED].value < 0.0);      /* faster: a smaller angle suffices */
    assert_int_equal(s.count, 5); /* speed, angle and the quarter circle's R, r, beta */
    for (int p = 0; p < s.count; p++)
        assert_true(s.zenith[p].defined);
    /* finite-difference oracle for the critical angle's elasticities: re-solve
     * the critical angle at p (1 +- 1e-3) (the library uses the implicit
     * function theorem instead) */
    const ta_sens_param params[3] = {TA_SENS_SPEED, TA_SENS_TURN_RADIUS, TA_SENS_FILLET_RADIUS};
    for (int k = 0; k < 3; k++) {
        double crit[2];
        for (int side = 0; side < 2; side++) {
            double f = side ? 1.0 - 1e-3 : 1.0 + 1e-3;
            ta_sim_input moved = in;
            double R = 38.0, rf = 0.125;
            if (params[k] == TA_SENS_SPEED)
                moved.speed_mps *= f;
            if (params[k] == TA_SENS_TURN_RADIUS)
                R *= f;
            if (params[k] == TA_SENS_FILLET_RADIUS)
                rf *= f;
            ta_surface_torus(&moved.surface, R, rf);
            ta_critical c;
            assert_int_equal(ta_critical_angle(sim, &moved, 1.0, 30.0, &c, msg, sizeof msg), TA_OK);
            crit[side] = c.angle_deg;
        }
        double direct = (crit[0] - crit[1]) / 2e-3 / s.critical_angle_deg;
        expect_near("critical-angle elasticity", "re-solved critical angle, central difference +-1e-3",
                    s.critical[params[k]].value, direct, 2e-3);
        assert_true(s.critical[params[k]].stable);
    }

    /* finite-difference oracle for the speed elasticity: ln ratio over +-1% */
    double up = 0, dn = 0;
    ta_sim_result r;
    in.speed_mps = 39.81 * 1.01;
    assert_int_equal(ta_sim_run(sim, &in, &r, 0, NULL, NULL), TA_OK);
    up = r.zenith_height_m;
    in.speed_mps = 39.81 / 1.01;
    assert_int_equal(ta_sim_run(sim, &in, &r, 0, NULL, NULL), TA_OK);
    dn = r.zenith_height_m;
    expect_near("speed elasticity of h_z", "log-log finite difference over +-1%", s.zenith[TA_SENS_SPEED].value,
                log(up / dn) / (2.0 * log(1.01)), 0.01);
}

/* What the progress callback saw.  It runs in the audit's worker threads (under
 * the audit's lock), where a cmocka assertion would longjmp across threads: it
 * only records, and the main thread asserts. */
typedef struct {
    size_t calls;
    size_t out_of_range; /* calls with done outside [1, total] */
    size_t last_done;    /* done of the last call: the counter only grows */
    size_t not_growing;  /* calls whose done was not above the previous one */
} progress_seen;

static void count_progress(size_t done, size_t total, void *ctx)
{
    progress_seen *p = ctx;
    p->out_of_range += !(done >= 1 && done <= total);
    p->not_growing += p->calls > 0 && !(done > p->last_done);
    p->last_done = done;
    p->calls++;
}

/* Sections audited in parallel give the same report, byte for byte, as in
 * one thread (oracle: the serial audit). */
static void test_threads_same_result(void **state)
{
    (void)state;
    ta_diag_list diags;
    ta_diag_init(&diags);
    ta_track t;
    ta_rules r;
    assert_int_equal(ta_track_load("tracks/example-design.yaml", &t, &diags), TA_OK);
    assert_int_equal(ta_rules_load("rules/containment.yaml", &r, &diags), TA_OK);
    char *buf[2] = {NULL, NULL};
    size_t len[2];
    progress_seen progress[2];
    memset(progress, 0, sizeof progress);
    for (int k = 0; k < 2; k++) {
        ta_audit_options o;
        ta_audit_options_defaults(&o);
        o.threads = k ? 3 : 1;
        o.progress = count_progress;
        o.progress_ctx = &progress[k];
        ta_track_audit a;
        assert_int_equal(ta_audit_track(sim, &t, &r, &o, &a, &diags), TA_OK);
        FILE *mf = open_memstream(&buf[k], &len[k]);
        ta_audit_run run = {"test", &r, &a, 1, 1.0};
        ta_write_audit_json(mf, &run);
        fclose(mf);
        ta_track_audit_free(&a);
    }
    for (int k = 0; k < 2; k++) {
        assert_int_equal(progress[k].calls, t.n_sections);
        assert_int_equal(progress[k].out_of_range, 0);
        assert_int_equal(progress[k].not_growing, 0);
        assert_int_equal(progress[k].last_done, t.n_sections);
    }
    assert_int_equal(len[0], len[1]);
    assert_memory_equal(buf[0], buf[1], len[0]);
    free(buf[0]);
    free(buf[1]);
    ta_track_free(&t);
    ta_rules_free(&r);
    ta_diag_free(&diags);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_worst_case_beats_grid),
        cmocka_unit_test(test_fails_within_tolerance),
        cmocka_unit_test(test_sensitivity),
        cmocka_unit_test(test_threads_same_result),
    };
    return cmocka_run_group_tests_name("worst_case", tests, sim_setup, sim_teardown);
}
