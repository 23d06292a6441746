/*
 * test_profile_survey.c - the verdict must not depend on how a fillet was
 * surveyed (issue 17, section 1).
 *
 * The Whistler Turn 16 fillet (quarter circle r = 0.125 m, plan radius of the
 * toe R_O = 38 m, level floor), entered at 8 deg and 39.81 m/s, surveyed the
 * ways surveys come:
 *   - points 2, 5 and 10 mm apart along the curve;
 *   - coordinates written rounded to 0.01, 0.1 and 1 mm;
 *   - Gaussian noise of 0, 0.5, 1 and 2 mm in each coordinate (5 seeds each
 *     when there is noise under make check-full, the first under make check);
 *   - 10,000-point scans (0.155 mm apart) with the same noise, written to
 *     7 decimals, 0.01, 0.1 and 1 mm (rounded to 1 mm, a scan that dense
 *     repeats points, which the profile leaves out).
 *
 * Each first-seed survey is also audited as a section under make check-full
 * (1 in 6 of them, a fixed sample, under make check), and the scans at the
 * extremes of noise and rounding (make check-full only: 6 s each).
 *
 * Oracle: the parametric twin, the torus R = 38 m, r = 0.125 m, simulated by
 * the same engine (doc/physics.md section 2; the paper's 1.04 m): every survey
 * gives a zenith height within 3 % of it.  And the verdict: each survey as a
 * section of a track (exit wall 1 m, rules/containment.yaml) FAILS with
 * NOT_CONTAINED, as the parametric section does.
 */
#include <stdlib.h>
#include <string.h>

#include "ta_audit.h"
#include "ta_model.h"
#include "ta_profile.h"
#include "ta_sim.h"
#include "test_util.h"

static ta_sim *sim;
static double h_parametric; /* the torus twin's zenith height */

#define R_FILLET 0.125
#define R_TOE 38.0
#define SPEED 39.81
#define ANGLE_DEG 8.0
#define FLOOR_LEN 0.475 /* floor from y = -0.6 to the toe at -0.125 */
#define WALL_LEN 0.88

static int setup(void **state)
{
    (void)state;
    char msg[256];
    if (ta_sim_create(NULL, &sim, msg, sizeof msg) != TA_OK)
        return -1;
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_torus(&in.surface, R_TOE, R_FILLET);
    in.speed_mps = SPEED;
    in.entry_angle_rad = ANGLE_DEG * DEG;
    ta_sim_result r;
    if (ta_sim_run(sim, &in, &r, 0.0, NULL, NULL) != TA_OK)
        return -1;
    h_parametric = r.zenith_height_m;
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    ta_sim_free(sim);
    return 0;
}

/* splitmix64 + Box-Muller (independent deviates for neighbouring points) */
static unsigned long long rng;
static double uniform01(void)
{
    unsigned long long z = (rng += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return ((double)(z >> 11) + 0.5) / 9007199254740992.0;
}
static double gauss(void)
{
    return sqrt(-2.0 * log(uniform01())) * cos(2.0 * M_PI * uniform01());
}

/* The point at arc length s along floor, quarter circle and wall; y = 0 is
 * the wall face, z = 0 the floor. */
static void curve_at(double s, double *y, double *z)
{
    const double arc = R_FILLET * M_PI / 2;
    if (s <= FLOOR_LEN) {
        *y = -0.6 + s;
        *z = 0.0;
    } else if (s <= FLOOR_LEN + arc) {
        double v = (s - FLOOR_LEN) / R_FILLET;
        *y = -R_FILLET + R_FILLET * sin(v);
        *z = R_FILLET * (1.0 - cos(v));
    } else {
        *y = 0.0;
        *z = R_FILLET + (s - FLOOR_LEN - arc);
    }
}

static double round_to(double x, double d)
{
    return d > 0.0 ? nearbyint(x / d) * d : x;
}

/* n points spacing h apart (arc length), noise sd, rounded to d (0: not). */
static size_t survey(double h, size_t n_scan, double sd, double d, unsigned long long seed, double **yo, double **zo)
{
    const double len = FLOOR_LEN + R_FILLET * M_PI / 2 + WALL_LEN;
    size_t n = n_scan ? n_scan : (size_t)floor(len / h) + 1;
    if (n_scan)
        h = len / (double)(n - 1);
    double *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z);
    assert_non_null(y);
    assert_non_null(z);
    rng = seed;
    for (size_t i = 0; i < n; i++) {
        double yy, zz;
        curve_at(h * (double)i, &yy, &zz);
        if (sd > 0.0) {
            yy += sd * gauss();
            zz += sd * gauss();
        }
        y[i] = round_to(yy, d);
        z[i] = round_to(zz, d);
    }
    *yo = y;
    *zo = z;
    return n;
}

static ta_rules rules;

/* The audit of one section built on the profile: its finding. */
static void audit_section(ta_profile *p, ta_finding *out, char *why, size_t why_len)
{
    ta_section sec;
    memset(&sec, 0, sizeof sec);
    sec.id = "survey";
    sec.turn = "16";
    sec.turn_radius_m = R_TOE - R_FILLET; /* the profile's y = 0 is the wall face */
    sec.fillet_radius_m = ta_profile_get_fit(p)->fillet_radius_m;
    sec.in_bend = false;
    sec.exit_wall_height_m = 1.0;
    sec.has_speed = true;
    sec.speed_mps = SPEED;
    sec.profile = p;
    ta_track t;
    memset(&t, 0, sizeof t);
    t.file = "survey.yaml";
    t.name = "survey";
    t.state = "";
    t.has_measured_max = true; /* the rules' speed basis */
    t.measured_max_mps = SPEED;
    t.sections = &sec;
    t.n_sections = 1;
    ta_audit_options o;
    ta_audit_options_defaults(&o);
    o.sensitivity = false;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_track_audit a;
    ta_status st = ta_audit_track(sim, &t, &rules, &o, &a, &d);
    if (st != TA_OK) {
        snprintf(why, why_len, ", audit failed (%d)", (int)st);
        ta_diag_print_all(stderr, &d);
        memset(out, 0, sizeof *out);
        out->pass = true;
    } else {
        *out = a.findings[0];
        out->section = NULL;
        ta_track_audit_free(&a);
    }
    ta_diag_free(&d);
}

typedef struct {
    int cases, refused, failed;
    double worst_rel;
} tally;

/* One survey: its zenith height within 3 % of the parametric twin's, its
 * section NOT_CONTAINED; or refused as an input error (counted, reason shown). */
static void one_case(tally *tl, double h, size_t n_scan, double sd, double d, unsigned long long seed,
                     int expect_refusal, int audit)
{
    double *y, *z;
    size_t n = survey(h, n_scan, sd, d, seed, &y, &z);
    ta_profile *p = NULL;
    char msg[512];
    ta_status st = ta_profile_create(y, z, n, &p, msg, sizeof msg);
    free(y);
    free(z);
    tl->cases++;
    if (st != TA_OK) {
        tl->refused++;
        if (!expect_refusal || st != TA_ERR_INPUT) {
            print_error("spacing %.4g mm, %zu points, noise %.3g mm, rounding %.3g mm, seed %llu: refused (%d): %s\n",
                        h * 1e3, n, sd * 1e3, d * 1e3, seed, (int)st, msg);
            tl->failed++;
        }
        return;
    }
    if (expect_refusal) {
        print_error("spacing %.4g mm, %zu points, rounding %.3g mm: accepted, expected an input error\n", h * 1e3,
                    n, d * 1e3);
        tl->failed++;
    }
    ta_surface s;
    assert_int_equal(ta_profile_surface(p, R_TOE - R_FILLET, 0.0, &s, msg, sizeof msg), TA_OK);
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    in.surface = s;
    in.speed_mps = SPEED;
    in.entry_angle_rad = ANGLE_DEG * DEG;
    ta_sim_result r;
    assert_int_equal(ta_sim_run(sim, &in, &r, 0.0, NULL, NULL), TA_OK);
    double rel = r.zenith_height_m / h_parametric - 1.0;
    tl->worst_rel = fmax(tl->worst_rel, fabs(rel));
    int bad = !(fabs(rel) <= 0.03);
    /* the surveys are level: a frame tilt found would be a false one (issue 25) */
    bad |= ta_profile_frame_tilt_rad(p) != 0.0 || ta_profile_passes_offset(p, &(double){0.0}, &(double){0.0});
    ta_finding f;
    char why[128] = "";
    if (audit) {
        audit_section(p, &f, why, sizeof why);
        bad |= f.pass || !(f.flags & TA_FLAG_NOT_CONTAINED);
        /* the toe's band is in the box, and the worst case stays inside it */
        bad |= !(f.tol.entry_point_m == ta_profile_entry_band_m(p) && f.tol.entry_point_m > 0.0 &&
                 f.worst_case.computed && fabs(f.worst_case.at.geom[TA_SW_ENTRY_POINT]) <= f.tol.entry_point_m);
    }
    if (bad || getenv("TA_SURVEY_VERBOSE"))
        print_message("%sspacing %.4g mm, %zu points, noise %.3g mm, rounding %.3g mm, seed %llu: h_z %.4f m "
                      "(%+.2f %% of %.4f), %s at %.2f deg, noise est %.3g mm, lambda %.3g, tilt %.3g deg%s%s\n",
                      bad ? "FAILED: " : "", h * 1e3, n, sd * 1e3, d * 1e3, seed, r.zenith_height_m, 100 * rel,
                      h_parametric, ta_event_name(r.event), r.release_latitude_rad / DEG,
                      ta_profile_noise_m(p) * 1e3, ta_profile_smoothing(p), ta_profile_frame_tilt_rad(p) / DEG,
                      audit ? (f.pass ? ", section PASSES" : ", section fails") : "", why);
    tl->failed += bad;
    ta_profile_free(p);
}

static const double NOISE[] = {0.0, 0.0005, 0.001, 0.002};
static const double ROUND[] = {0.00001, 0.0001, 0.001};
static const double SPACING[] = {0.002, 0.005, 0.010};

static void test_survey_matrix(void **state)
{
    (void)state;
    tally tl = {0};
    for (int is = 0; is < 3; is++)
        for (int ir = 0; ir < 3; ir++)
            for (int in = 0; in < 4; in++)
                for (int seed = 1; seed <= (NOISE[in] > 0.0 ? 5 : 1); seed++)
                    if (seed == 1 || ta_check_full()) /* make check: the first seed */
                    one_case(&tl, SPACING[is], 0, NOISE[in], ROUND[ir], (unsigned long long)seed * 7919, 0,
                             seed == 1 && ta_check_keep((unsigned)((is * 3 + ir) * 4 + in), 6) &&
                                 !getenv("TA_SURVEY_NO_AUDIT"));
    print_message("survey matrix: %d cases, %d refused, %d failed; worst |h_z / parametric - 1| = %.2f %% "
                  "(parametric %.4f m)\n", tl.cases, tl.refused, tl.failed, 100 * tl.worst_rel, h_parametric);
    assert_int_equal(tl.failed, 0);
    assert_int_equal(tl.refused, 0);
}

static void test_scans(void **state)
{
    (void)state;
    tally tl = {0};
    static const double SCAN_ROUND[] = {1e-7, 0.00001, 0.0001, 0.001};
    for (int ir = 0; ir < 4; ir++)
        for (int in = 0; in < 4; in++)
            for (int seed = 1; seed <= (NOISE[in] > 0.0 ? 5 : 1); seed++)
                if (seed == 1 || ta_check_full()) /* make check: the first seed */
                one_case(&tl, 0.0, 10000, NOISE[in], SCAN_ROUND[ir], (unsigned long long)seed * 104729, 0,
                         seed == 1 && (ir == 0 || ir == 3) && (in == 0 || in == 3) &&
                             ta_check_full() && !getenv("TA_SURVEY_NO_AUDIT"));
    print_message("10,000-point scans: %d cases, %d failed; worst |h_z / parametric - 1| = %.2f %%\n", tl.cases,
                  tl.failed, 100 * tl.worst_rel);
    assert_int_equal(tl.failed, 0);
    assert_int_equal(tl.refused, 0);
}


/* A survey like issue 17's reproducer (5 mm apart, written to 0.1 mm) across the
 * regimes: back to the floor, contact lost, top of the fillet, against the
 * torus (3 %, or 1 mm for the grazing launches).  Before the fix: h_z
 * 0.007-0.041 m from 5 to 12 deg (the torus: 0.14-2.98 m). */
static void test_reproducer_angles(void **state)
{
    (void)state;
    double *y, *z;
    size_t n = survey(0.005, 0, 0.0, 0.0001, 1, &y, &z);
    ta_profile *p = NULL;
    char msg[512];
    assert_int_equal(ta_profile_create(y, z, n, &p, msg, sizeof msg), TA_OK);
    free(y);
    free(z);
    ta_sim_input pin, tin;
    ta_sim_input_defaults(&pin);
    ta_sim_input_defaults(&tin);
    assert_int_equal(ta_profile_surface(p, R_TOE - R_FILLET, 0.0, &pin.surface, msg, sizeof msg), TA_OK);
    ta_surface_torus(&tin.surface, R_TOE, R_FILLET);
    pin.speed_mps = tin.speed_mps = SPEED;
    for (double a = 2.0; a <= 12.0; a += 1.0) {
        pin.entry_angle_rad = tin.entry_angle_rad = a * DEG;
        ta_sim_result rp, rt;
        assert_int_equal(ta_sim_run(sim, &pin, &rp, 0.0, NULL, NULL), TA_OK);
        assert_int_equal(ta_sim_run(sim, &tin, &rt, 0.0, NULL, NULL), TA_OK);
        expect_near("h_z of the 5 mm / 0.1 mm survey", "the torus twin: 3 % or 1 mm", rp.zenith_height_m,
                    rt.zenith_height_m, fmax(0.03 * rt.zenith_height_m, 1e-3));
    }
    ta_profile_free(p);
}

/* What a survey cannot support is an input error with its reason, never a
 * quiet verdict: 5 mm of noise on points 1 cm apart needs smoothing over
 * more than 0.2 r (measured: such surveys put h_z up to 6 % low), and a
 * 3 cm fillet surveyed 2 cm apart has fewer than 5 points on its arc. */
static void test_refused_surveys(void **state)
{
    (void)state;
    double *y, *z;
    char msg[512];
    ta_profile *p = NULL;
    size_t n = survey(0.010, 0, 0.005, 0.0001, 11, &y, &z);
    ta_status st = ta_profile_create(y, z, n, &p, msg, sizeof msg);
    free(y);
    free(z);
    if (st != TA_ERR_INPUT || !strstr(msg, "too noisy for its spacing")) {
        print_error("5 mm noise, 1 cm apart: status %d '%s'\n", (int)st, msg);
        fail();
    }
    static double ys[200], zs[200];
    size_t m = 0;
    for (int i = 0; i < 20; i++, m++) { /* floor, a 3 cm quarter circle, wall; 2 cm apart */
        ys[m] = -0.43 + 0.02 * i;
        zs[m] = 0.0;
    }
    for (int k = 1; k <= 2; k++, m++) {
        double v = k * 0.02 / 0.03;
        ys[m] = -0.03 + 0.03 * sin(v);
        zs[m] = 0.03 * (1.0 - cos(v));
    }
    for (int i = 0; i < 30; i++, m++) {
        ys[m] = 0.0;
        zs[m] = 0.03 + 0.02 * i;
    }
    st = ta_profile_create(ys, zs, m, &p, msg, sizeof msg);
    if (st != TA_ERR_INPUT || !strstr(msg, "too sparse")) {
        print_error("3 cm fillet 2 cm apart: status %d '%s'\n", (int)st, msg);
        fail();
    }
    assert_null(p);
}

/* Frames (issue 25 item 4).  The Whistler survey 5 mm apart, written to
 * 0.1 mm, exact or with 0.5 mm of noise:
 *   - turned by theta about the wall's foot (the scanner's frame not level):
 *     up to 1 deg it is levelled from its floor and wall points, the tilt is
 *     reported (oracle: theta, within 0.01 deg exact, written to 0.1 mm, and
 *     0.05 deg with 0.5 mm of noise: the floor and wall lines' direction from
 *     0.5 m and 0.9 m of points, whose standard error is about 0.5 mm / 0.5 m
 *     / sqrt(100 / 12) = 0.02 deg for the floor alone; measured 0.001 and
 *     0.009 deg) and
 *     h_z is the torus twin's within 3 %; beyond 1 deg it is refused as a
 *     tilted frame, not as doubling back;
 *   - with a floor waviness of 1-2 mm (wavelengths 5-20 cm) before the
 *     fillet: not refused as "no floor", O within 1 cm of the true toe (not
 *     20 cm out on the floor), h_z within 3 % of the torus. */
static void rotate(double *y, double *z, size_t n, double theta)
{
    double c = cos(theta), sn = sin(theta);
    for (size_t i = 0; i < n; i++) {
        double yy = y[i], zz = z[i];
        y[i] = c * yy - sn * zz;
        z[i] = sn * yy + c * zz;
    }
}

static double h_of(const ta_profile *p)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    char msg[256];
    assert_int_equal(ta_profile_surface(p, R_TOE - R_FILLET, 0.0, &in.surface, msg, sizeof msg), TA_OK);
    in.speed_mps = SPEED;
    in.entry_angle_rad = ANGLE_DEG * DEG;
    ta_sim_result r;
    assert_int_equal(ta_sim_run(sim, &in, &r, 0.0, NULL, NULL), TA_OK);
    return r.zenith_height_m;
}

static void test_frames(void **state)
{
    (void)state;
    static const double TILT_DEG[] = {-1.0, -0.5, 0.25, 0.5, 1.0, -1.5, 1.5, -3.0, 3.0};
    int bad = 0, verbose = getenv("TA_SURVEY_VERBOSE") != NULL;
    for (size_t it = 0; it < sizeof TILT_DEG / sizeof TILT_DEG[0]; it++)
        for (int noisy = 0; noisy < 2; noisy++) {
            double *y, *z, theta = TILT_DEG[it] * DEG;
            size_t n = survey(0.005, 0, 0.0, 0.0, 0, &y, &z);
            if (noisy)
                for (size_t i = 0; i < n; i++) {
                    rng = 40 + i;
                    y[i] += 0.0005 * gauss();
                    z[i] += 0.0005 * gauss();
                }
            rotate(y, z, n, theta);
            for (size_t i = 0; i < n; i++) {
                y[i] = round_to(y[i], 0.0001);
                z[i] = round_to(z[i], 0.0001);
            }
            ta_profile *p = NULL;
            char msg[512];
            ta_status st = ta_profile_create(y, z, n, &p, msg, sizeof msg);
            free(y);
            free(z);
            int ok;
            if (fabs(TILT_DEG[it]) <= 1.0) {
                double tilt = st == TA_OK ? ta_profile_frame_tilt_rad(p) : NAN, h = st == TA_OK ? h_of(p) : NAN;
                char warn[512];
                ok = st == TA_OK && fabs(tilt - theta) <= (noisy ? 0.05 : 0.01) * DEG &&
                     fabs(h / h_parametric - 1.0) <= 0.03 && !ta_profile_unit_warning(p, warn, sizeof warn);
                if (!ok || verbose)
                    print_message("%stilt %+.2f deg, noise %d: %s; tilt found %+.3f deg, h_z %.4f (%+.2f %%)\n",
                                  ok ? "" : "FAILED: ", TILT_DEG[it], noisy, st == TA_OK ? "kept" : msg, tilt / DEG, h,
                                  100 * (h / h_parametric - 1));
            } else {
                ok = st == TA_ERR_INPUT && strstr(msg, "tilted frame") && !strstr(msg, "doubling back");
                if (!ok || verbose)
                    print_message("%stilt %+.2f deg, noise %d: %s\n", ok ? "" : "FAILED: ", TILT_DEG[it], noisy,
                                  st == TA_OK ? "kept" : msg);
            }
            bad += !ok;
            ta_profile_free(p);
        }
    static const double WAVE_AMP[] = {0.001, 0.002}, WAVE_LEN[] = {0.05, 0.10, 0.20};
    for (int ia = 0; ia < 2; ia++)
        for (int il = 0; il < 3; il++)
            for (int noisy = 0; noisy < 2; noisy++) {
                double *y, *z;
                size_t n = survey(0.005, 0, noisy ? 0.0005 : 0.0, 0.0001, 60 + (unsigned long long)(ia * 6 + il * 2 + noisy), &y, &z);
                for (size_t i = 0; i < n; i++)
                    if (y[i] < -R_FILLET && z[i] < 0.01) /* the floor, up to the toe */
                        z[i] = round_to(z[i] + WAVE_AMP[ia] * sin(2.0 * M_PI * (y[i] + 0.6) / WAVE_LEN[il]), 0.0001);
                ta_profile *p = NULL;
                char msg[512];
                ta_status st = ta_profile_create(y, z, n, &p, msg, sizeof msg);
                free(y);
                free(z);
                double yO = st == TA_OK ? ta_profile_entry_y(p) : NAN, h = st == TA_OK ? h_of(p) : NAN;
                int ok = st == TA_OK && fabs(yO + R_FILLET) <= 0.01 && fabs(h / h_parametric - 1.0) <= 0.03;
                if (!ok || verbose)
                    print_message("%sfloor waviness %.0f mm of %.0f cm, noise %d: %s; O at y %+.4f (toe -0.125), band "
                                  "+-%.4f, h_z %.4f (%+.2f %%)\n", ok ? "" : "FAILED: ", 1e3 * WAVE_AMP[ia],
                                  1e2 * WAVE_LEN[il], noisy, st == TA_OK ? "kept" : msg, yO,
                                  st == TA_OK ? ta_profile_entry_band_m(p) : 0.0, h, 100 * (h / h_parametric - 1));
                bad += !ok;
                ta_profile_free(p);
            }
    assert_int_equal(bad, 0);
}

/* Units (issue 25 item 4): the Whistler survey written in metres, feet,
 * inches, centimetres and millimetres (oracle: the unit it was written in).
 * Metres: no warning (nor on the frames' surveys above: test_frames); feet
 * 5 mm apart and inches 1 mm apart pass the checks (0.016 and 0.039 "m"
 * apart): kept, the warning names the unit (a 0.41 m fillet under a 3.3 m
 * wall; a 4.9 m fillet); inches, centimetres and millimetres 5 mm apart
 * read as 0.2, 0.5 and 5 m apart: refused with one error naming the unit. */
static void test_units(void **state)
{
    (void)state;
    static const struct {
        const char *unit;
        double per_m, spacing_m;
        int kept;
    } U[] = {{"metres", 1.0, 0.005, 1},        {"feet", 1.0 / 0.3048, 0.005, 1},   {"inches", 1.0 / 0.0254, 0.001, 1},
             {"inches", 1.0 / 0.0254, 0.005, 0}, {"centimetres", 100.0, 0.005, 0}, {"millimetres", 1000.0, 0.005, 0}};
    for (size_t u = 0; u < sizeof U / sizeof U[0]; u++) {
        double *y, *z;
        size_t n = survey(U[u].spacing_m, 0, 0.0, 0.0, 0, &y, &z);
        for (size_t i = 0; i < n; i++) {
            y[i] = round_to(y[i] * U[u].per_m, 0.0001);
            z[i] = round_to(z[i] * U[u].per_m, 0.0001);
        }
        ta_profile *p = NULL;
        char msg[512], warn[512];
        ta_status st = ta_profile_create(y, z, n, &p, msg, sizeof msg);
        free(y);
        free(z);
        if (U[u].kept) {
            if (st != TA_OK) {
                print_error("%s: refused: %s\n", U[u].unit, msg);
                fail();
            }
            int w = ta_profile_unit_warning(p, warn, sizeof warn);
            print_message("%s: %s\n", U[u].unit, w ? warn : "no warning");
            if (u == 0)
                assert_false(w);
            else
                assert_true(w && strstr(warn, U[u].unit));
            ta_profile_free(p);
        } else {
            print_message("%s: %s\n", U[u].unit, msg);
            assert_int_equal(st, TA_ERR_INPUT);
            assert_non_null(strstr(msg, U[u].unit));
        }
    }
}

int main(void)
{
    ta_diag_list d;
    ta_diag_init(&d);
    if (ta_rules_load("rules/containment.yaml", &rules, &d) != TA_OK) {
        fprintf(stderr, "rules/containment.yaml did not load\n");
        return 1;
    }
    ta_diag_free(&d);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_survey_matrix),
        cmocka_unit_test(test_scans),
        cmocka_unit_test(test_refused_surveys),
        cmocka_unit_test(test_reproducer_angles),
        cmocka_unit_test(test_frames),
        cmocka_unit_test(test_units),
    };
    int rc = cmocka_run_group_tests(tests, setup, teardown);
    ta_rules_free(&rules);
    return rc;
}
