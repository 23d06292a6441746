/*
 * profile.c - a measured profile: checks, noise, smoothing spline, entry
 * point, and the swept surface built from it (see ta_profile.h).
 *
 * The curve.  The points are parametrised by chord length t (cumulative
 * distance between consecutive points) and y(t), z(t) are each a natural
 * smoothing cubic spline with the same smoothing parameter lambda:
 *
 *   minimise  sum_i |P(t_i) - p_i|^2 + lambda  integral |P''(t)|^2 dt,
 *
 * a C2 curve (what section 8 needs: the engine uses r_vv) that does not
 * follow the survey's jitter.  Solved by Reinsch's method in the Green and
 * Silverman form: with Q (n x n-2) and R (n-2 x n-2) the band matrices of the
 * natural spline, (R + lambda Q^T Q) gamma = Q^T y gives the second
 * derivatives gamma and the fitted values g = y - lambda Q gamma.
 *
 * The smoothing from the data.  lambda is chosen by Reinsch's criterion: the
 * residual sum of squares equals (n - sqrt(2 n)) sigma^2, the low end of the
 * range Reinsch recommends (the curve stays as close to the points as their
 * noise allows).  One sigma^2 per point, not two: the chord-length parameter
 * follows each point's noise along the curve (t_i - t_0 is the arc length plus
 * the tangential part of e_i - e_0), so only the normal part of the noise is
 * left for the curve to absorb.  sigma is the survey noise estimated from the
 * points themselves:
 *
 *   sagitta s_i = signed distance of p_i from the chord p_{i-1} p_{i+1};
 *   along a smooth curve s_i varies slowly (it is ~h^2 kappa / 2), so the
 *   difference d_i = s_i - s_{i+1} is noise, with variance 5 sigma^2 for
 *   independent noise of standard deviation sigma in each coordinate
 *   (weights 1/2, 3/2, 3/2, 1/2 on four points); sigma = MAD(d) / 0.6745 / sqrt(5).
 *
 * The median makes this robust to the few differences where the curvature
 * jumps (toe and top of the fillet) and to outliers.  On a scan dense next to
 * its noise the chord is itself noise and the estimate falls; it is then
 * taken on every 2nd, 4th, ... point (estimate_noise_spacing).  The rounding
 * of the written coordinates is noise too: rounding to d adds d^2 / 12 to
 * sigma^2 in each coordinate (rounding_step finds d), so exact floor and wall
 * points written to 0.1 mm no longer give sigma = 0 (issue 17: the
 * interpolating spline of such a survey of the Whistler fillet had curvature
 * wiggles at its knots that made N cross 0 at 6 deg and the section PASS).
 *
 * The smoothing floor.  Reinsch's criterion is about the curve, not its
 * curvature, and the engine feels the curvature: the normal force is ~
 * kappa w^2.  So lambda is at least the least value at which the noise sigma
 * makes curvature noise (RMS second derivative of the smoother applied to
 * seeded unit noise, times sigma) of TA_PROFILE_CURVATURE_NOISE / r: the
 * knot-scale curvature spikes that could release the runner stay a tenth of
 * the fillet's own curvature.  After a first smoothing, the parameter becomes
 * the chord length of the smoothed points (parameter correction: on a noisy
 * scan the raw chord length counts the noise many times over) and the spline
 * is fitted again.  Exact points (no noise, no rounding) give lambda = 0: the
 * interpolating spline.  Where the smoothing the noise needs reaches over more
 * than TA_PROFILE_MAX_SMOOTHING r ((lambda h)^(1/4), the spline's kernel
 * bandwidth), the survey cannot resolve the fillet and is refused.
 *
 * The entry point O, where the profile leaves the floor, and the floor line
 * the heights are measured from.  O matters: the entry angle is the heading
 * there, and h_z moves about 4 m per metre of O at Whistler speeds (issue
 * 20).  O is measured on the points (toe_on_points): near its toe a fillet
 * rises like kappa (x - x0)^2 / 2 above the floor line, so the square root of
 * the height is linear in the station and its line meets 0 at the toe x0,
 * with a standard error; the floor line is fitted to the points before the
 * departure.  On a flat toe that line does not pin (its rise stays below
 * the noise for centimetres, and the line leans on it), the toe of the conic
 * fitted at the toe with the floor's height (toe_fit_range) is O when
 * TOE_CONIC_SIGMAS of its standard errors are the tighter band.  When those
 * points do not pin the toe to TOE_PINNED_M and the
 * fitted circle follows the curve to within TA_PROFILE_CIRCULAR_SIGMAS times
 * the noise (or 2 mm), O is the circle's toe, which rests on every point of
 * the fillet.  Failing both, the curve's own turn: the tangent's angle from
 * the floor line grows like kappa s from the toe, so with t1, t2 the first
 * parameters where it reaches TOE_ANGLE and 2 TOE_ANGLE, the toe is
 * t1 - (t2 - t1).  The band of O (the candidates with their uncertainties)
 * is the tolerance of the swept shape's entry_point parameter.
 */
#include <math.h>
#include <stdbool.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/ta_assert.h"
#include "../base/ta_random.h"
#include "ta_profile.h"

struct ta_profile {
    size_t n;
    double *y, *z;     /* the points */
    double *t;         /* chord-length parameter at each point */
    double *gy, *gz;   /* spline values at the knots */
    double *my, *mz;   /* spline second derivatives at the knots (0 at both ends) */
    double *qy, *qz;   /* the C4 quintic through (gy, gz) the engine runs on: 6 coefficients per interval */
    size_t *bin;       /* n - 1 equal bins of [t_0, t_{n-1}]: the knot interval at each bin's start */
    double bin_scale;  /* bins per metre of t */
    double noise_m;    /* survey noise per coordinate: scatter and rounding together */
    double scatter_m;  /* the part the points show (sagitta differences) */
    double rounding_m; /* rounding step of the written coordinates (0: none found) */
    double lambda;     /* the smoothing used: the larger of the two below */
    double lambda_reinsch, lambda_curvature;
    double smoothing_length_m; /* (lambda_curvature h)^(1/4): how far the smoothing the noise demands spreads the curve */
    double entry_band_m; /* half-width of the band of O, in the curve parameter (chord length, m) */
    double entry_stderr_m; /* one standard error of O along the curve: of the fit that placed it (m) */
    double toe_curvature; /* 1/m: of the fillet at its toe, fitted on the points (or the fitted circle's 1 / r) */
    double toe_curvature_stderr; /* 1/m: its standard error (the radius's, as a curvature, for 1 / r) */
    size_t *rejected;     /* indices (in the caller's points) of the outliers left out, ascending */
    size_t n_rejected;
    double outlier_scale_m; /* the robust scale of the leave-one-out residuals they were judged on */
    double toe_turn_m;      /* > 0: the toe was found from the curve's own turn, which took this long (0.1 to 0.2 rad) */
    double frame_tilt_rad;  /* the frame's tilt the points were levelled by (0: none) */
    double frame_tilt_found_rad; /* the frame's tilt the floor and wall lines show, levelled by or not (0: none) */
    int passes_registered;  /* 1: two interleaved passes were found offset and registered (issue 25) */
    double passes_offset_m[2]; /* the odd points' offset from the even ones (y, z), m, as found */
    ta_profile_fit fit;
    ta_section_curve curve;
};

/* sqrt(a^2 + b^2): metres, far from overflow; libm's hypot costs several
 * times more in the loops over every point. */
static inline double len2(double a, double b)
{
    return sqrt(a * a + b * b);
}

/* The least-squares line z = icpt + slope y through the first n points, then
 * again without the points more than delta off it (twice, from the line
 * before): a single shot at a toe, which the outlier test cannot tell from
 * the toe's own turn, does not tilt it.  False (and *slope, *icpt as given)
 * when fewer than 3 points, or all at one y, are left. */
static bool trimmed_line(const double *y, const double *z, size_t n, double delta, double *slope, double *icpt)
{
    bool have = false;
    double a = *slope, b = *icpt;
    for (int trim = 0; trim < 3; trim++) {
        double sy = 0, sz = 0, syy = 0, syz = 0, m = 0;
        for (size_t i = 0; i < n; i++) {
            if (have && fabs(z[i] - b - a * y[i]) > delta)
                continue;
            sy += y[i];
            sz += z[i];
            syy += y[i] * y[i];
            syz += y[i] * z[i];
            m += 1.0;
        }
        double den = m * syy - sy * sy;
        if (!(m >= 3.0 && den > 0.0))
            break;
        a = (m * syz - sy * sz) / den;
        b = (sz - a * sy) / m;
        have = true;
    }
    if (have) {
        *slope = a;
        *icpt = b;
    }
    return have;
}

/* ---------------------------------------------------------------- checks */

static void report(ta_profile_report_fn fn, void *ctx, size_t index, const char *fmt, ...)
{
    char buf[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (fn)
        fn(index, buf, ctx);
}

static double estimate_noise(const double *y, const double *z, size_t n, double *work);
static int cmp_double(const void *a, const void *b);
static double estimate_noise_spacing(const double *y, const double *z, size_t n, double *work, double *spacing);

/* The doubling-back tolerance: TA_PROFILE_NOISE_TOL_M, or 8 times the noise
 * the points show when that is larger (a jittery survey of a vertical wall
 * spans about 6 sigma over a few hundred points; 8 sigma is rarely exceeded
 * by noise, while a real zig-zag or loop is centimetres).  On a scan dense
 * next to its noise, W points lie within 8 sigma of each other along the
 * curve, and the largest of W deviates grows like sqrt(2 ln W) sigma: the
 * tolerance is then (4 + 2 sqrt(2 ln W)) sigma (10 sigma for W = 100). */
static double back_tolerance(const double *y, const double *z, size_t n)
{
    double *work = n >= 5 ? malloc(2 * n * sizeof *work) : NULL;
    double tol = TA_PROFILE_NOISE_TOL_M;
    if (work) {
        double h, sigma = estimate_noise_spacing(y, z, n, work, &h);
        double w = h > 0.0 ? TA_PROFILE_NOISE_SIGMAS * sigma / h : 1.0;
        double k = fmax(TA_PROFILE_NOISE_SIGMAS, w > 1.0 ? 4.0 + 2.0 * sqrt(2.0 * log(w)) : 0.0);
        tol = fmax(tol, k * sigma);
        free(work);
    }
    return tol;
}

/* The scanner frame's tilt (issue 25): a survey whose floor is not level in
 * the scanner's frame has its floor line turned by theta from the y axis and
 * its wall line by the same theta from the z axis.  The floor segment grows
 * from the first point, the wall segment from the last, while no 3 points in
 * a row lie more than tol_m from the total-least-squares line through the
 * points so far (the fillet's toe ends the floor, its top the wall); each
 * needs 5 points over 5 cm; each line is fitted again within 4 times its
 * own scatter, and on the 80 % of it away from the fillet.  Their angles
 * theta_f (floor from +y) and theta_w (wall from +z, counter-clockwise) are
 * a frame tilt when each stands above 3 of its standard errors and they
 * agree within 3 standard errors of their difference and TILT_AGREE_RAD (a
 * floor with a cross slope under a plumb wall is the track's shape, not the
 * frame's); the tilt is their mean weighted by the inverse variances.
 * Returns 1 with *tilt and its standard error when found, 0 otherwise. */
typedef struct {
    double n, sy, sz, syy, syz, szz;
} line_sums;

static void line_add(line_sums *l, double y, double z)
{
    l->n += 1.0;
    l->sy += y;
    l->sz += z;
    l->syy += y * y;
    l->syz += y * z;
    l->szz += z * z;
}

/* The total-least-squares line: its direction (unit, cy, cz), centroid,
 * the spread along it (sum of squares) and the residual variance. */
static void line_fit(const line_sums *l, double *cy, double *cz, double *my, double *mz, double *spread, double *var)
{
    *my = l->sy / l->n;
    *mz = l->sz / l->n;
    double a = l->syy / l->n - *my * *my, b = l->syz / l->n - *my * *mz, c = l->szz / l->n - *mz * *mz;
    double phi = 0.5 * atan2(2.0 * b, a - c);
    *cy = cos(phi);
    *cz = sin(phi);
    double along = a * *cy * *cy + 2.0 * b * *cy * *cz + c * *cz * *cz, across = a + c - along;
    *spread = along * l->n;
    *var = l->n > 2.0 ? fmax(across, 0.0) * l->n / (l->n - 2.0) : 0.0;
}

static int grow_line(const double *y, const double *z, size_t n, int from_end, double tol_m, double *ang, double *se,
                     double *rms)
{
    line_sums l = {0};
    size_t k = 0, misses = 0, used = 0;
    double cy = 1.0, cz = 0.0, my = 0.0, mz = 0.0, spread = 0.0, var = 0.0;
    for (; k < n; k++) {
        size_t i = from_end ? n - 1 - k : k;
        if (used >= 3) {
            double d = fabs(-(y[i] - my) * cz + (z[i] - mz) * cy);
            if (d > tol_m) {
                if (++misses >= 3)
                    break;
                continue;
            }
        }
        misses = 0;
        line_add(&l, y[i], z[i]);
        used++;
        if (used >= 2)
            line_fit(&l, &cy, &cz, &my, &mz, &spread, &var);
    }
    /* the line again on the points of the first 80 % of the segment that
     * lie within tol_m of it: where the fillet merges tangentially (the top
     * of a tall fillet, the toe of a flat one) its first points pass the
     * tolerance and turn the line (0.07-0.09 deg on tall quarter ellipses
     * with 0.5 mm of noise) */
    if (used >= 10) {
        const size_t k_end = (size_t)(0.8 * (double)k);
        line_sums l2 = {0};
        for (size_t j = 0; j < k_end; j++) {
            size_t i = from_end ? n - 1 - j : j;
            if (fabs(-(y[i] - my) * cz + (z[i] - mz) * cy) <= tol_m)
                line_add(&l2, y[i], z[i]);
        }
        if (l2.n >= 5.0) {
            used = (size_t)l2.n;
            line_fit(&l2, &cy, &cz, &my, &mz, &spread, &var);
        }
    }
    double len = sqrt(12.0 * spread / fmax((double)used, 1.0));
    if (used < 5 || !(len >= 0.05))
        return 0;
    if (from_end) { /* the wall: its direction up (+z), the angle from +z counter-clockwise */
        if (cz < 0.0) {
            cy = -cy;
            cz = -cz;
        }
        *ang = atan2(-cy, cz);
    } else { /* the floor: towards the wall (+y), the angle from +y */
        if (cy < 0.0) {
            cy = -cy;
            cz = -cz;
        }
        *ang = atan2(cz, cy);
    }
    *se = sqrt(var / fmax(spread, 1e-30));
    *rms = sqrt(var);
    return 1;
}

#define TILT_AGREE_RAD 1.7453292519943295e-4 /* 0.01 deg: the floor and the wall of a turned frame agree to 0.003 deg */
static int frame_tilt(const double *y, const double *z, size_t n, double tol_m, double *tilt, double *se)
{
    double af, sf, aw, sw, rf, rw;
    *tilt = *se = 0.0;
    if (!grow_line(y, z, n, 0, tol_m, &af, &sf, &rf) || !grow_line(y, z, n, 1, tol_m, &aw, &sw, &rw))
        return 0;
    /* again within 4 times each line's own scatter: the first points of the
     * fillet that the first tolerance let in bias the angle (0.007 deg on
     * exact points 5 mm apart) */
    double a2, s2, r2;
    if (grow_line(y, z, n, 0, fmin(tol_m, fmax(4.0 * rf, 1e-4)), &a2, &s2, &r2)) {
        af = a2;
        sf = s2;
    }
    if (grow_line(y, z, n, 1, fmin(tol_m, fmax(4.0 * rw, 1e-4)), &a2, &s2, &r2)) {
        aw = a2;
        sw = s2;
    }
    double sd = sqrt(sf * sf + sw * sw);
    /* each line shows the tilt on its own (3 standard errors), and they agree */
    if (fabs(af - aw) > 3.0 * sd + TILT_AGREE_RAD || !(fabs(af) > 3.0 * sf) || !(fabs(aw) > 3.0 * sw))
        return 0;
    double wf = 1.0 / fmax(sf * sf, 1e-20), ww = 1.0 / fmax(sw * sw, 1e-20);
    *tilt = (wf * af + ww * aw) / (wf + ww);
    *se = 1.0 / sqrt(wf + ww);
    return 1;
}

/* The tilt to level the points by: found, above 3 standard errors and
 * TA_PROFILE_MIN_TILT_RAD; 0 otherwise.  sigma: the points' noise.  *found
 * (when not NULL): the tilt frame_tilt found, levelled by or not (0: none). */
static double tilt_to_level(const double *y, const double *z, size_t n, double sigma, double *found)
{
    double tilt, se;
    int ok = frame_tilt(y, z, n, fmax(0.003, 4.0 * sigma), &tilt, &se);
    if (found)
        *found = ok ? tilt : 0.0;
    if (!ok)
        return 0.0;
    return fabs(tilt) > fmax(3.0 * se, TA_PROFILE_MIN_TILT_RAD) ? tilt : 0.0;
}

static void level_points(double *y, double *z, size_t n, double tilt)
{
    const double c = cos(tilt), s = sin(tilt);
    for (size_t i = 0; i < n; i++) {
        double yy = y[i], zz = z[i];
        y[i] = c * yy + s * zz;
        z[i] = -s * yy + c * zz;
    }
}

size_t ta_profile_check(const double *y, const double *z, size_t n, ta_profile_report_fn fn, void *ctx)
{
    size_t problems = 0;
    if (n < TA_PROFILE_MIN_POINTS) {
        report(fn, ctx, n, "a profile needs at least %d points (got %zu)", TA_PROFILE_MIN_POINTS, n);
        problems++;
    }
    if (n > TA_PROFILE_MAX_POINTS) {
        report(fn, ctx, n, "a profile has at most %d points (got %zu)", TA_PROFILE_MAX_POINTS, n);
        return problems + 1;
    }
    size_t bad = 0;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(y[i]) || !isfinite(z[i])) {
            report(fn, ctx, i, "point %zu: y and z must be finite numbers (got %g, %g)", i, y[i], z[i]);
            bad++;
        }
    if (bad || n == 0)
        return problems + bad;

    /* points in another unit read as metres (issue 25): when the median
     * spacing itself is beyond 3 TA_PROFILE_MAX_SPACING_M (no survey of a
     * fillet is that sparse: inches 5 mm apart read 0.197 m), one error
     * naming the unit that brings it nearest a survey's 5 mm (0.5-50 mm),
     * not one per point */
    if (n >= 2) {
        double *d = malloc((n - 1) * sizeof *d);
        if (d) {
            for (size_t i = 1; i < n; i++)
                d[i - 1] = len2(y[i] - y[i - 1], z[i] - z[i - 1]);
            qsort(d, n - 1, sizeof *d, cmp_double);
            double med = d[(n - 1) / 2];
            free(d);
            if (med > 3.0 * TA_PROFILE_MAX_SPACING_M) {
                static const struct {
                    const char *name;
                    double to_m;
                } UNITS[] = {{"millimetres", 1e-3}, {"centimetres", 1e-2}, {"inches", 0.0254}, {"feet", 0.3048}};
                int best = -1;
                double best_score = HUGE_VAL;
                for (int u = 0; u < 4; u++) {
                    double h = med * UNITS[u].to_m;
                    if (h >= 5e-4 && h <= TA_PROFILE_MAX_SPACING_M && fabs(log(h / 0.005)) < best_score) {
                        best = u;
                        best_score = fabs(log(h / 0.005));
                    }
                }
                if (best >= 0)
                    report(fn, ctx, 0, "the points are %.4g m apart on the median, more than the %g m allowed: they "
                           "look like %s (%.4g m apart); the points must be in metres", med,
                           TA_PROFILE_MAX_SPACING_M, UNITS[best].name, med * UNITS[best].to_m);
                else
                    report(fn, ctx, 0, "the points are %.4g m apart on the median, more than the %g m allowed: check "
                           "their units (metres)", med, TA_PROFILE_MAX_SPACING_M);
                return problems + 1;
            }
        }
    }
    /* a tilted scanner frame: levelled up to TA_PROFILE_MAX_TILT_RAD (the
     * checks below then see the levelled points), refused beyond it, before
     * its floor and wall read as doubling back */
    double *lev = NULL, tilt = 0.0;
    {
        double *work = n >= 5 ? malloc(2 * n * sizeof *work) : NULL;
        if (work) {
            double h, sigma = estimate_noise_spacing(y, z, n, work, &h);
            tilt = tilt_to_level(y, z, n, sigma, NULL);
            free(work);
        }
    }
    if (fabs(tilt) > TA_PROFILE_MAX_TILT_RAD + TA_PROFILE_MIN_TILT_RAD) {
        report(fn, ctx, 0, "tilted frame: the floor and the wall both turn by %.2f deg from level and plumb (the "
               "scanner's frame was not level); up to %.0f deg is levelled, more must be levelled before the "
               "survey is given", tilt * 57.29577951308232, TA_PROFILE_MAX_TILT_RAD * 57.29577951308232);
        return problems + 1;
    }
    if (tilt != 0.0 && (lev = malloc(2 * n * sizeof *lev)) != NULL) {
        memcpy(lev, y, n * sizeof *lev);
        memcpy(lev + n, z, n * sizeof *lev);
        level_points(lev, lev + n, n, tilt);
        y = lev;
        z = lev + n;
    }
    const double tol = back_tolerance(y, z, n);
    /* on the floor (until the points first rise TA_PROFILE_FLOOR_BAND_M above
     * the first), z may also dip by a floor's waviness, either way */
    const double tol_floor = tol + 2.0 * TA_PROFILE_FLOOR_WAVINESS_M;
    double ymax = y[0], zmax = z[0], zmin = z[0];
    bool y_back = false, z_back = false, on_floor = true;
    size_t izmin = 0;
    for (size_t i = 1; i < n; i++) {
        on_floor = on_floor && z[i] <= z[0] + TA_PROFILE_FLOOR_BAND_M;
        double d = len2(y[i] - y[i - 1], z[i] - z[i - 1]);
        if (d > TA_PROFILE_MAX_SPACING_M) {
            report(fn, ctx, i, "point %zu is %.4g m from point %zu: points must be at most %g m apart", i, d, i - 1,
                   TA_PROFILE_MAX_SPACING_M);
            problems++;
        }
        /* one report per excursion, at its first point, not one per point of it */
        bool yb = y[i] < ymax - tol, zb = z[i] < zmax - (on_floor ? tol_floor : tol);
        if (yb && !y_back) {
            report(fn, ctx, i, "point %zu: y goes back by %.4g m (more than the %.3g m allowed for survey noise): the "
                   "profile must run from the floor to the top of the wall without doubling back", i, ymax - y[i], tol);
            problems++;
        }
        if (zb && !z_back) {
            report(fn, ctx, i, "point %zu: z goes down by %.4g m (more than the %.3g m allowed for survey noise): the "
                   "profile must run from the floor to the top of the wall without doubling back", i, zmax - z[i], tol);
            problems++;
        }
        y_back = yb;
        z_back = zb;
        ymax = fmax(ymax, y[i]);
        zmax = fmax(zmax, z[i]);
        if (z[i] < zmin) {
            zmin = z[i];
            izmin = i;
        }
    }
    if (z[0] > zmin + tol_floor) {
        report(fn, ctx, izmin, "point %zu is %.4g m below the first point: the profile must start on the floor",
               izmin, z[0] - zmin);
        problems++;
    }
    if (!(z[n - 1] > z[0] + tol)) {
        report(fn, ctx, n - 1, "the last point is not higher than the first by more than %.3g m: the profile must "
               "end higher than it starts (on the wall)", tol);
        problems++;
    }
    free(lev);
    return problems;
}

/* ---------------------------------------------------------------- spline */

/* Solve the symmetric pentadiagonal positive definite system A x = b (m
 * unknowns; diagonals a0, a1 (j, j+1), a2 (j, j+2)) by LDL^T; b is
 * overwritten with x.  work: 3 m doubles. */
static void penta_solve(size_t m, const double *a0, const double *a1, const double *a2, double *b, double *work)
{
    double *d = work, *l1 = work + m, *l2 = work + 2 * m;
    for (size_t j = 0; j < m; j++) {
        double dj = a0[j];
        if (j >= 1)
            dj -= l1[j - 1] * l1[j - 1] * d[j - 1];
        if (j >= 2)
            dj -= l2[j - 2] * l2[j - 2] * d[j - 2];
        d[j] = dj;
        if (j + 1 < m) {
            double v = a1[j];
            if (j >= 1)
                v -= l1[j - 1] * l2[j - 1] * d[j - 1];
            l1[j] = v / dj;
        }
        if (j + 2 < m)
            l2[j] = a2[j] / dj;
    }
    for (size_t j = 0; j < m; j++) {
        if (j >= 1)
            b[j] -= l1[j - 1] * b[j - 1];
        if (j >= 2)
            b[j] -= l2[j - 2] * b[j - 2];
    }
    for (size_t j = 0; j < m; j++)
        b[j] /= d[j];
    for (size_t jj = m; jj-- > 0;) {
        if (jj + 1 < m)
            b[jj] -= l1[jj] * b[jj + 1];
        if (jj + 2 < m)
            b[jj] -= l2[jj] * b[jj + 2];
    }
}

typedef struct {
    size_t n, m;
    const double *t;
    double *q0, *q1, *q2;   /* Q's column j: rows j, j+1, j+2 */
    double *r0, *r1;        /* R: diagonal, super-diagonal */
    double *a0, *a1, *a2;   /* R + lambda Q^T Q */
    double *rhs, *work;
} spline_sys;

static int sys_init(spline_sys *s, const double *t, size_t n)
{
    memset(s, 0, sizeof *s);
    s->n = n;
    s->m = n - 2;
    s->t = t;
    size_t m = s->m;
    double *mem = calloc(13 * m + 8, sizeof *mem);
    if (!mem)
        return -1;
    s->q0 = mem;
    s->q1 = mem + m;
    s->q2 = mem + 2 * m;
    s->r0 = mem + 3 * m;
    s->r1 = mem + 4 * m;
    s->a0 = mem + 5 * m;
    s->a1 = mem + 6 * m;
    s->a2 = mem + 7 * m;
    s->rhs = mem + 8 * m;
    s->work = mem + 9 * m; /* 3 m, plus m spare */
    for (size_t j = 0; j < m; j++) {
        double h0 = t[j + 1] - t[j], h1 = t[j + 2] - t[j + 1];
        s->q0[j] = 1.0 / h0;
        s->q1[j] = -1.0 / h0 - 1.0 / h1;
        s->q2[j] = 1.0 / h1;
        s->r0[j] = (h0 + h1) / 3.0;
        s->r1[j] = h1 / 6.0;
    }
    return 0;
}

static void sys_free(spline_sys *s)
{
    free(s->q0);
}

/* Second derivatives gamma (interior, m of them) and fitted values g for data
 * v at smoothing lambda; returns the residual sum of squares. */
static double smooth(spline_sys *s, double lambda, const double *v, double *g, double *gamma)
{
    size_t m = s->m;
    for (size_t j = 0; j < m; j++) {
        double qq0 = s->q0[j] * s->q0[j] + s->q1[j] * s->q1[j] + s->q2[j] * s->q2[j];
        double qq1 = j + 1 < m ? s->q1[j] * s->q0[j + 1] + s->q2[j] * s->q1[j + 1] : 0.0;
        double qq2 = j + 2 < m ? s->q2[j] * s->q0[j + 2] : 0.0;
        s->a0[j] = s->r0[j] + lambda * qq0;
        s->a1[j] = (j + 1 < m ? s->r1[j] : 0.0) + lambda * qq1;
        s->a2[j] = lambda * qq2;
        s->rhs[j] = s->q0[j] * v[j] + s->q1[j] * v[j + 1] + s->q2[j] * v[j + 2];
    }
    penta_solve(m, s->a0, s->a1, s->a2, s->rhs, s->work);
    memcpy(gamma, s->rhs, m * sizeof *gamma);
    double sum = 0.0;
    for (size_t i = 0; i < s->n; i++) {
        /* (Q gamma)_i: columns i-2, i-1, i touch row i */
        double qg = 0.0;
        if (i < m)
            qg += s->q0[i] * gamma[i];
        if (i >= 1 && i - 1 < m)
            qg += s->q1[i - 1] * gamma[i - 1];
        if (i >= 2 && i - 2 < m)
            qg += s->q2[i - 2] * gamma[i - 2];
        g[i] = v[i] - lambda * qg;
        sum += (v[i] - g[i]) * (v[i] - g[i]);
    }
    return sum;
}

/* Survey noise from the differences of consecutive sagittas (see the top). */
static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The estimate on the points i, i + k, i + 2k, ... (every offset), whose
 * sagittas are taken on chords 2k points long; *chord: their median length. */
static double noise_at_stride(const double *y, const double *z, size_t n, size_t k, double *work, double *chord)
{
    double *s = work, *d = work + n;
    size_t m = 0;
    for (size_t i = k; i + k < n; i++) {
        double cy = y[i + k] - y[i - k], cz = z[i + k] - z[i - k];
        double py = y[i] - y[i - k], pz = z[i] - z[i - k];
        double c = len2(cy, cz);
        s[i] = c > 0.0 ? (cy * pz - cz * py) / c : 0.0;
        d[m++] = c;
    }
    *chord = 0.0;
    if (m == 0)
        return 0.0;
    qsort(d, m, sizeof *d, cmp_double);
    *chord = d[m / 2];
    m = 0;
    for (size_t i = k; i + 2 * k < n; i++)
        d[m++] = fabs(s[i] - s[i + k]);
    if (m == 0)
        return 0.0;
    qsort(d, m, sizeof *d, cmp_double);
    double med = m % 2 ? d[m / 2] : 0.5 * (d[m / 2 - 1] + d[m / 2]);
    return med / 0.6745 / sqrt(5.0);
}

/* The sagitta of a point is a linear function of the noise only while its
 * chord is long next to the noise; on a dense noisy scan (points 0.16 mm
 * apart, 2 mm of noise) the chord itself is noise and the estimate falls to
 * about half.  So the stride doubles while the median chord is shorter than
 * NOISE_CHORD_SIGMAS times the estimate, up to chords of NOISE_CHORD_MAX_M
 * (beyond which the fillet's own curvature would enter). */
#define NOISE_CHORD_SIGMAS 10.0
#define NOISE_CHORD_MAX_M 0.02

static double estimate_noise_spacing(const double *y, const double *z, size_t n, double *work, double *spacing)
{
    *spacing = 0.0;
    if (n < 5)
        return 0.0;
    size_t k = 1;
    double chord, sigma = noise_at_stride(y, z, n, 1, work, &chord);
    for (size_t k2 = 2; 4 * k2 < n && chord < NOISE_CHORD_SIGMAS * sigma; k2 *= 2) {
        double c2, s2 = noise_at_stride(y, z, n, k2, work, &c2);
        if (c2 > NOISE_CHORD_MAX_M)
            break;
        sigma = s2;
        chord = c2;
        k = k2;
    }
    *spacing = chord / (double)(2 * k);
    return sigma;
}

static double estimate_noise(const double *y, const double *z, size_t n, double *work)
{
    double spacing;
    return estimate_noise_spacing(y, z, n, work, &spacing);
}

/* -------------------------------------------------------- the curve */

/* The knot interval [t_i, t_i+1] holding t (the last one with t_i <= t,
 * i <= n - 2).  Every evaluation of the curve starts here, hundreds of times
 * per simulation: chord-length knots are close to evenly spaced, so the bin
 * of t gives i to within a step or two, where a bisection over the knots
 * cost half the time of a simulation on the bundled survey.  The answer is
 * the bisection's exactly. */
static size_t interval_of(const ta_profile *p, double t)
{
    const size_t last = p->n - 2;
    if (!(t > p->t[0]))
        return 0;
    if (t >= p->t[p->n - 1])
        return last;
    double k = (t - p->t[0]) * p->bin_scale;
    size_t i = p->bin[k < (double)last ? (size_t)k : last];
    while (i > 0 && p->t[i] > t)
        i--;
    while (i < last && p->t[i + 1] <= t)
        i++;
    TA_ASSERT(i <= last && p->t[i] <= t && (i == last || t < p->t[i + 1]));
    return i;
}

/* The bins of interval_of, once the knots are known. */
static void bins_build(ta_profile *p)
{
    const size_t nb = p->n - 1;
    p->bin_scale = (double)nb / (p->t[p->n - 1] - p->t[0]);
    size_t i = 0;
    for (size_t k = 0; k < nb; k++) {
        double tk = p->t[0] + (double)k / p->bin_scale;
        while (i < p->n - 2 && p->t[i + 1] <= tk)
            i++;
        p->bin[k] = i;
    }
}

/* ------------------------------------------------------- quintic C4 curve */

/* The curve the engine runs on is not the cubic smoothing spline itself but
 * the quintic spline through its values at the knots, with the cubic's slope
 * and (zero) second derivative at both ends: C4, where the cubic is C2 with a
 * jump of its third derivative at every knot.  The engine integrates over
 * r_vv(v), and a kink in r_vv at each knot makes the Adams steps collapse
 * there (issue 19: on the Whistler survey 5.3x the torus's steps, and 7x the
 * accuracy target against an rtol 1e-12 run on the same curve); the
 * quintic's first jump is in its fifth derivative.  The two curves share the
 * knot values; between knots they differ by O(h^4) times the fourth
 * derivative, far inside the smoothing (measured in tests/test_profile_speed.c).
 *
 * On [t_i, t_i + h] with x = t - t_i: p = sum c_k x^k, c0 = f_i, c1 = d_i,
 * c2 = s_i / 2 and, with A = f_{i+1} - f_i - d_i h - s_i h^2 / 2,
 * B = d_{i+1} - d_i - s_i h, C = s_{i+1} - s_i (quintic Hermite):
 *   c3 = 10 A / h^3 - 4 B / h^2 + C / (2 h),
 *   c4 = -15 A / h^4 + 7 B / h^3 - C / h^2,
 *   c5 = 6 A / h^5 - 3 B / h^4 + C / (2 h^3).
 * Continuity of p''' (E3) and p'''' (E4) at each interior knot i, with
 * a = h_{i-1}, b = h_i and df the value differences either side:
 *   E4: -168/a^3 d_{i-1} - 24/a^2 s_{i-1} - (192/a^3 + 192/b^3) d_i
 *       + (36/a^2 - 36/b^2) s_i - 168/b^3 d_{i+1} + 24/b^2 s_{i+1}
 *       = -360 df_R / b^4 - 360 df_L / a^4,
 *   E3: -24/a^2 d_{i-1} - 3/a s_{i-1} + (36/b^2 - 36/a^2) d_i + (9/a + 9/b) s_i
 *       + 24/b^2 d_{i+1} - 3/b s_{i+1} = 60 df_R / b^3 - 60 df_L / a^3:
 * block tridiagonal in 2 x 2 blocks, block diagonally dominant (E4 on d, E3
 * on s; 384 against 336 and 18 against 6 on even knots), solved by block
 * elimination without pivoting.  d_0, d_{n-1}: the cubic's end slopes. */
static void quintic_build(const double *t, const double *f, size_t n, double d0, double dn, double *coef,
                          double *work)
{
    double *d = work, *s = work + n, *X = work + 2 * n; /* X: 4 per knot, D^-1 U after elimination */
    d[0] = d0;
    s[0] = 0.0;
    d[n - 1] = dn;
    s[n - 1] = 0.0;
    const double *px = NULL;
    for (size_t i = 1; i + 1 < n; i++) {
        double a = t[i] - t[i - 1], b = t[i + 1] - t[i];
        double dfl = f[i] - f[i - 1], dfr = f[i + 1] - f[i];
        double a2 = a * a, a3 = a2 * a, b2 = b * b, b3 = b2 * b;
        /* rows (E4, E3) on (d, s): blocks of knot i-1 (L), i (D), i+1 (U) */
        const double L[4] = {-168.0 / a3, -24.0 / a2, -24.0 / a2, -3.0 / a};
        double D[4] = {-192.0 / a3 - 192.0 / b3, 36.0 / a2 - 36.0 / b2, 36.0 / b2 - 36.0 / a2, 9.0 / a + 9.0 / b};
        double U[4] = {-168.0 / b3, 24.0 / b2, 24.0 / b2, -3.0 / b};
        double r[2] = {-360.0 * dfr / (b2 * b2) - 360.0 * dfl / (a2 * a2), 60.0 * dfr / b3 - 60.0 * dfl / a3};
        if (!px) { /* knot 0 is known */
            r[0] -= L[0] * d[0] + L[1] * s[0];
            r[1] -= L[2] * d[0] + L[3] * s[0];
        } else { /* eliminate knot i-1: D -= L X_{i-1}, r -= L y_{i-1} */
            D[0] -= L[0] * px[0] + L[1] * px[2];
            D[1] -= L[0] * px[1] + L[1] * px[3];
            D[2] -= L[2] * px[0] + L[3] * px[2];
            D[3] -= L[2] * px[1] + L[3] * px[3];
            r[0] -= L[0] * d[i - 1] + L[1] * s[i - 1];
            r[1] -= L[2] * d[i - 1] + L[3] * s[i - 1];
        }
        if (i + 2 == n) { /* knot n-1 is known */
            r[0] -= U[0] * d[n - 1] + U[1] * s[n - 1];
            r[1] -= U[2] * d[n - 1] + U[3] * s[n - 1];
            U[0] = U[1] = U[2] = U[3] = 0.0;
        }
        double det = D[0] * D[3] - D[1] * D[2];
        double inv[4] = {D[3] / det, -D[1] / det, -D[2] / det, D[0] / det};
        double *x = X + 4 * i;
        x[0] = inv[0] * U[0] + inv[1] * U[2];
        x[1] = inv[0] * U[1] + inv[1] * U[3];
        x[2] = inv[2] * U[0] + inv[3] * U[2];
        x[3] = inv[2] * U[1] + inv[3] * U[3];
        d[i] = inv[0] * r[0] + inv[1] * r[1]; /* y_i until the back substitution */
        s[i] = inv[2] * r[0] + inv[3] * r[1];
        px = x;
    }
    for (size_t i = n - 3; i >= 1 && i + 2 < n; i--) { /* x_i = y_i - X_i x_{i+1}; x_{n-2} = y_{n-2} */
        const double *x = X + 4 * i;
        d[i] -= x[0] * d[i + 1] + x[1] * s[i + 1];
        s[i] -= x[2] * d[i + 1] + x[3] * s[i + 1];
    }
    for (size_t i = 0; i + 1 < n; i++) {
        double h = t[i + 1] - t[i], h2 = h * h, h3 = h2 * h;
        double A = f[i + 1] - f[i] - d[i] * h - 0.5 * s[i] * h2, B = d[i + 1] - d[i] - s[i] * h,
               C = s[i + 1] - s[i];
        double *c = coef + 6 * i;
        c[0] = f[i];
        c[1] = d[i];
        c[2] = 0.5 * s[i];
        c[3] = 10.0 * A / h3 - 4.0 * B / h2 + C / (2.0 * h);
        c[4] = -15.0 * A / (h2 * h2) + 7.0 * B / h3 - C / h2;
        c[5] = 6.0 * A / (h3 * h2) - 3.0 * B / (h2 * h2) + C / (2.0 * h3);
    }
}

/* Value, first and second derivative of one coordinate's quintic at t;
 * beyond the ends the curve continues as its end tangent line (its second
 * derivative is 0 there, like the natural cubic's). */
static void spline_at(const ta_profile *p, const double *coef, size_t i, double t, double out[3])
{
    size_t n = p->n;
    if (t < p->t[0] || t > p->t[n - 1]) {
        double te = p->t[0], ge = coef[0], sl = coef[1];
        if (t > p->t[n - 1]) {
            const double *c = coef + 6 * (n - 2);
            double h = p->t[n - 1] - p->t[n - 2];
            te = p->t[n - 1];
            ge = c[0] + h * (c[1] + h * (c[2] + h * (c[3] + h * (c[4] + h * c[5]))));
            sl = c[1] + h * (2.0 * c[2] + h * (3.0 * c[3] + h * (4.0 * c[4] + h * 5.0 * c[5])));
        }
        out[0] = ge + sl * (t - te);
        out[1] = sl;
        out[2] = 0.0;
        return;
    }
    const double *c = coef + 6 * i;
    double x = t - p->t[i];
    out[0] = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
    out[1] = c[1] + x * (2.0 * c[2] + x * (3.0 * c[3] + x * (4.0 * c[4] + x * 5.0 * c[5])));
    out[2] = 2.0 * c[2] + x * (6.0 * c[3] + x * (12.0 * c[4] + x * 20.0 * c[5]));
}

static void profile_curve_eval(const void *ctx, double t, double yz[6])
{
    const ta_profile *p = ctx;
    size_t i = interval_of(p, t);
    spline_at(p, p->qy, i, t, yz);
    spline_at(p, p->qz, i, t, yz + 3);
}

/* Parameter of the curve point nearest to (y0, z0): the nearest knot, then
 * golden-section search on the two intervals either side of it. */
static double nearest_t(const ta_profile *p, double y0, double z0)
{
    size_t best = 0;
    double bd = HUGE_VAL;
    for (size_t i = 0; i < p->n; i++) {
        double dy = p->gy[i] - y0, dz = p->gz[i] - z0, d = dy * dy + dz * dz;
        if (d < bd) {
            bd = d;
            best = i;
        }
    }
    double a = p->t[best > 0 ? best - 1 : 0], b = p->t[best + 1 < p->n ? best + 1 : p->n - 1];
    const double gr = 0.5 * (sqrt(5.0) - 1.0);
    double yz[6];
    for (int it = 0; it < 100 && b - a > 1e-13; it++) {
        double c = b - gr * (b - a), d = a + gr * (b - a);
        profile_curve_eval(p, c, yz);
        double fc = len2(yz[0] - y0, yz[3] - z0);
        profile_curve_eval(p, d, yz);
        double fd = len2(yz[0] - y0, yz[3] - z0);
        if (fc < fd)
            b = d;
        else
            a = c;
    }
    return 0.5 * (a + b);
}

#define TOE_ANGLE 0.1 /* rad */

/* First t >= from where the tangent's angle from the direction floor_rad
 * reaches angle (grid of TA_SECTION_CURVE_TOP_GRID steps, then bisection); -1 if never. */
static double first_turn(const ta_profile *p, double from, double floor_rad, double angle)
{
    const double t_end = p->t[p->n - 1];
    const int n = TA_SECTION_CURVE_TOP_GRID;
    double yz[6], prev = from;
    for (int i = 1; i <= n; i++) {
        double t = from + (t_end - from) * i / n;
        profile_curve_eval(p, t, yz);
        if (atan2(yz[4], yz[1]) - floor_rad >= angle) {
            double a = prev, b = t;
            for (int it = 0; it < 60; it++) {
                double m = 0.5 * (a + b);
                profile_curve_eval(p, m, yz);
                if (atan2(yz[4], yz[1]) - floor_rad >= angle)
                    b = m;
                else
                    a = m;
            }
            return 0.5 * (a + b);
        }
        prev = t;
    }
    return -1.0;
}

/* The toe by extrapolating the tangent's turning back to 0 (see the top);
 * the fitted circle's toe when the curve never turns that far. */
static double toe_of(const ta_profile *p, double floor_rad, double *turn_len)
{
    double t1 = first_turn(p, p->t[0], floor_rad, TOE_ANGLE);
    double t2 = t1 >= 0.0 ? first_turn(p, t1, floor_rad, 2.0 * TOE_ANGLE) : -1.0;
    if (t2 < 0.0) {
        *turn_len = 0.0;
        return nearest_t(p, p->fit.toe_y_m, p->fit.toe_z_m);
    }
    *turn_len = t2 - t1;
    return fmax(t1 - (t2 - t1), p->t[0]);
}

/* Floor line through the points up to parameter t_O (least squares, z on y);
 * keeps *floor_rad when fewer than 3 points or less than 1 cm of floor. */
static void floor_before(const ta_profile *p, double t_O, double *floor_rad)
{
    double sy = 0, sz = 0, syy = 0, syz = 0;
    size_t m = 0;
    for (size_t i = 0; i < p->n && p->t[i] <= t_O; i++, m++) {
        sy += p->y[i];
        sz += p->z[i];
        syy += p->y[i] * p->y[i];
        syz += p->y[i] * p->z[i];
    }
    if (m < 3 || p->y[m - 1] - p->y[0] < 0.01)
        return;
    double den = (double)m * syy - sy * sy;
    if (den > 0.0)
        *floor_rad = atan(((double)m * syz - sy * sz) / den);
}

/* The toe measured on the points (issue 20).  Heights h and stations x of
 * the points on the floor line (least squares on the points before t_floor,
 * else the fitted one); the departure is the first point of a run of three
 * higher than delta = max(4 sigma, 2 um) above the floor.  Near its toe a
 * fillet rises like h = kappa (x - x0)^2 / 2 whatever its shape, so sqrt(h)
 * is linear in x and the line through the first points past the departure
 * (h up to max(8 delta, r / 4), at least three points) meets 0 at the toe
 * x0.  *t_toe: the curve parameter there; *half: its uncertainty along the
 * floor, twice the intercept's standard error, at least a quarter of the
 * spacing there and TOE_MIN_BAND_M.  Returns 0 when the points show no
 * departure or too few points past it. */
#define TOE_MIN_BAND_M 0.0005
#define TOE_PINNED_M 0.002
/* sqrt(h (1 - h / 2r)) = s / sqrt(2 r) exactly on a circle of radius r
 * (s along the floor from its toe), and sqrt(h) to first order on any curve. */
static double toe_q(double h, double r)
{
    return sqrt(h * fmax(0.0, 1.0 - h / (2.0 * r)));
}

/* the floor line and the departure toe_on_points found: heights
 * h = -sf y + cf z - off, stations x = cf y + sf z; x0 the line's toe */
typedef struct {
    size_t dep;
    double cf, sf, off, x0, spacing;
    double reach; /* how far from x0 the toe may lie: the line's band and resolution, twice */
    double se;    /* x0's standard error (from the line's residual scatter) */
} toe_line;

static int toe_on_points(const ta_profile *p, double *floor_rad, double t_floor, double *t_toe, double *half,
                         double *kappa, toe_line *tl)
{
    /* the floor line: least squares (z on y) on the points before the
     * departure, found again with each new line (it starts from the points
     * before t_floor, and the fitted floor line when there are too few) */
    size_t end = 0;
    while (end < p->n && p->t[end] <= t_floor)
        end++;
    double fr = *floor_rad, cf = cos(fr), sf = sin(fr);
    double off = -sf * p->fit.wall_y_m + cf * p->fit.floor_z_m;
    const double delta = fmax(4.0 * p->noise_m, 2e-6);
    size_t dep = p->n;
    for (int it = 0; it < 12; it++) {
        if (end >= 3) {
            /* least squares, then again without the points more than delta
             * off it (twice): a single shot 3 mm into the ice or above it at
             * the toe of a sharp fillet, which the outlier test cannot tell
             * from the toe's own turn, tilted the line and threw O 2 cm
             * early or onto the first point (issue 25 item 5) */
            double slope = 0.0, icpt = 0.0;
            if (trimmed_line(p->y, p->z, end, delta, &slope, &icpt)) {
                fr = atan(slope);
                cf = cos(fr);
                sf = sin(fr);
                off = icpt * cf; /* the normal offset of z = icpt + slope y */
            }
        }
        size_t d = p->n;
        for (size_t i = 1; i + 2 < p->n; i++) {
            /* three points above delta, each not below the one before by
             * more than the noise allows (3 sigma of a difference): a fillet
             * rises; a single shot 3 mm above the floor at a sharp toe, with
             * the fillet's first point lower than it, is not its start */
            int run = 1;
            double prev = -HUGE_VAL;
            for (size_t j = i; j < i + 3; j++) {
                double h = -sf * p->y[j] + cf * p->z[j] - off;
                run &= h > delta && h >= prev - 3.0 * M_SQRT2 * p->noise_m;
                prev = h;
            }
            if (run) {
                d = i;
                break;
            }
        }
        if (d >= p->n)
            return 0;
        if (d < 3 && end > 3) {
            /* the line leans on points of the fillet: the floor points
             * themselves rise above it; fit it to the first half of them */
            end = end / 2 > 3 ? end / 2 : 3;
            dep = p->n;
            continue;
        }
        if (d == dep)
            break;
        dep = d;
        end = dep;
    }
    if (dep < 3 || !(fabs(fr) < 0.6))
        return 0;
    *floor_rad = fr;
    /* the line through q = toe_q(h, r_loc) over h up to hmax, three times:
     * r_loc starts as the fitted radius and becomes the local radius of
     * curvature at the toe the line implies (q = sqrt(kappa / 2) (x - x0)),
     * and the points used stay where h <= max(8 delta, r_loc / 8), the
     * near-parabolic part (a flat ellipse's toe curves far less than its
     * fitted circle) */
    double r_loc = p->fit.fillet_radius_m, x0 = 0.0, se = 0.0;
    for (int pass = 0; pass < 3; pass++) {
        const double hmax = fmax(8.0 * delta, fmin(r_loc, p->fit.fillet_radius_m) / 32.0);
        double sx = 0, sq = 0, sxx = 0, sxq = 0, sqq = 0;
        size_t k = 0;
        for (size_t j = dep; j < p->n; j++) {
            double h = -sf * p->y[j] + cf * p->z[j] - off;
            if (h > hmax && k >= 3)
                break;
            if (!(h > 0.0))
                continue;
            double x = cf * p->y[j] + sf * p->z[j], q = toe_q(h, r_loc);
            sx += x;
            sq += q;
            sxx += x * x;
            sxq += x * q;
            sqq += q * q;
            k++;
        }
        if (k < 3)
            return 0;
        double kk = (double)k, den = kk * sxx - sx * sx;
        if (!(den > 0.0))
            return 0;
        double c1 = (kk * sxq - sx * sq) / den, c0 = (sq - c1 * sx) / kk;
        if (!(c1 > 0.0))
            return 0;
        x0 = -c0 / c1;
        /* the intercept's standard error by the delta method, from the line's residual scatter */
        double rss = fmax(sqq - c0 * sq - c1 * sxq, 0.0);
        double s2 = k > 2 ? rss / (kk - 2.0) : 0.0, xm = sx / kk;
        se = sqrt(s2 * (1.0 / kk + (x0 - xm) * (x0 - xm) / (sxx - kk * xm * xm))) / c1;
        r_loc = fmax(1.0 / (2.0 * c1 * c1), 1e-4);
    }
    *kappa = 1.0 / r_loc;
    double spacing = len2(p->y[dep] - p->y[dep - 1], p->z[dep] - p->z[dep - 1]);
    *half = fmax(fmax(2.0 * se, 0.25 * spacing), TOE_MIN_BAND_M);
    /* the curve point over x0 on the floor line */
    double y0 = cf * x0 - sf * off, z0 = sf * x0 + cf * off;
    *t_toe = nearest_t(p, y0, z0);
    /* the toe lies within the band of O (the resolution kappa x^2 / 2 =
     * 2 sigma included, as the caller's) of x0: the conic's toe is sought
     * over twice that */
    double res = sqrt(4.0 * p->noise_m * r_loc);
    *tl = (toe_line){dep, cf, sf, off, x0, spacing, 2.0 * fmax(fmax(*half, res), spacing), se};
    return isfinite(*t_toe) && isfinite(*half);
}

/* Solves the n x n system a x = b in place (n <= SMALL_MAX; partial
 * pivoting); returns 0 when it is singular. */
#define SMALL_MAX 4
static int solve_small(int n, double a[SMALL_MAX][SMALL_MAX], double b[SMALL_MAX])
{
    for (int c = 0; c < n; c++) {
        int piv = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(a[r][c]) > fabs(a[piv][c]))
                piv = r;
        if (!(fabs(a[piv][c]) > 0.0))
            return 0;
        for (int k = 0; k < n; k++) {
            double tmp = a[c][k];
            a[c][k] = a[piv][k];
            a[piv][k] = tmp;
        }
        double tb = b[c];
        b[c] = b[piv];
        b[piv] = tb;
        for (int r = c + 1; r < n; r++) {
            double f = a[r][c] / a[c][c];
            for (int k = c; k < n; k++)
                a[r][k] -= f * a[c][k];
            b[r] -= f * b[c];
        }
    }
    for (int c = n - 1; c >= 0; c--) {
        for (int k = c + 1; k < n; k++)
            b[c] -= a[c][k] * b[k];
        b[c] /= a[c][c];
    }
    return 1;
}

#define TOE_CONIC_SIGMAS 4.0 /* the band of O about the conic's toe, in its standard errors */
#define TOE_FIT_CAP 400 /* points in the toe fit (a dense scan: 0.1 mm apart, 4 cm of toe) */
typedef struct {
    double x[TOE_FIT_CAP], h[TOE_FIT_CAP], w[TOE_FIT_CAP];
    size_t k;
    int npar;   /* the terms: u^2, h^2, the floor's height */
    double len; /* the scale of u and h: fitted in v = u / len, g = h / len */
} toe_pts;

/* the terms of h = c0 v^2 + c1 g^2 + c2 at point j for toe x0: the conic on
 * the floor line, and the floor's own height (fitted with it: see
 * toe_fit_range) */
static void toe_terms(const toe_pts *tp, size_t j, double x0, double *v, double *g, double f[3])
{
    *v = fmax(tp->x[j] - x0, 0.0) / tp->len;
    *g = tp->h[j] / tp->len;
    f[0] = *v * *v;
    f[1] = *g * *g;
    f[2] = 1.0;
}

/* Weighted least squares of h on the conic's terms for a given toe x0: the
 * coefficients and the weighted residual sum. */
static double toe_fit_at(const toe_pts *tp, double x0, double c[3])
{
    double a[SMALL_MAX][SMALL_MAX] = {{0}}, b[SMALL_MAX] = {0};
    const int n = tp->npar;
    for (size_t j = 0; j < tp->k; j++) {
        double v, g, f[3];
        toe_terms(tp, j, x0, &v, &g, f);
        for (int r = 0; r < n; r++) {
            b[r] += tp->w[j] * f[r] * tp->h[j];
            for (int s = 0; s < n; s++)
                a[r][s] += tp->w[j] * f[r] * f[s];
        }
    }
    if (!solve_small(n, a, b))
        return HUGE_VAL;
    for (int r = 0; r < 3; r++)
        c[r] = r < n ? b[r] : 0.0;
    double rss = 0.0;
    for (size_t j = 0; j < tp->k; j++) {
        double v, g, f[3];
        toe_terms(tp, j, x0, &v, &g, f);
        double r = tp->h[j] - c[0] * f[0] - c[1] * f[1] - c[2] * f[2];
        rss += tp->w[j] * r * r;
    }
    return rss;
}

/* the gradient of F = h - (c0 v^2 + c1 g^2 + c2) in (u, h): F / |grad F|
 * is the distance of a point from the conic */
static void toe_grad(const toe_pts *tp, const double c[3], double v, double g, double grad[2])
{
    grad[0] = -2.0 * c[0] * v / tp->len;
    grad[1] = 1.0 - 2.0 * c[1] * g / tp->len;
}

/* The fillet's curvature at its toe, fitted on the points (issue 25 item 6),
 * and the toe itself.  Near its toe a fillet is a conic tangent to the floor,
 * h = (kappa / 2) u^2 + c h^2 (u = x - x0 along the floor line from the toe)
 * to the order that fixes its curvature and the first change of it: the
 * heights of the points from twice the toe's reach before the line's toe
 * (floor points either side of it; at least three before the departure) up
 * to h = hmax (at least min_past past the departure; every stride-th point
 * of a dense scan, at most TOE_FIT_CAP) are fitted by weighted least squares
 * with the floor's height h0 (h - h0 is the conic: the floor line, fitted on
 * the points before the departure, leans on a flat toe's first rise below
 * delta), the toe x0 with them (the residual minimised over x0 about the
 * line's toe), each point weighted by 1 / |grad F|^2, its height's share of
 * a distance normal to the curve.  The line through sqrt(h)
 * (toe_on_points) stands for a parabola, corrected for a circle: on the
 * sharp toe of a tall ellipse (a/b 0.2, toe radius 11 mm) the correction
 * took the points 15 mm up, where the ellipse rises far less than its
 * osculating circle, for a parabola bent down, kappa 18-28 % low; on a flat
 * toe with noise the points ran far up the fillet, where its curvature
 * grows, and the sqrt of noisy heights leans on the lowest: 8-31 % high.
 * *se, *x0_se: the curvature's and the toe's standard errors, s^2 (J^T W
 * J)^-1 with s the survey's noise (or the residuals' scatter when larger);
 * *floor_dh: h0.  Returns 0 when the points do not determine them. */
static int toe_fit_range(const ta_profile *p, const toe_line *tl, double hmax, size_t min_past, double *kappa,
                         double *se, double *misfit, double *x0_out, double *x0_se, double *floor_dh)
{
    const size_t MIN_PAST = min_past;
    toe_pts tp;
    tp.k = 0;
    const double reach = fmax(tl->reach, 1e-4);
    /* the floor is in the fit: its points from twice the toe's reach
     * before the line's toe (at least three before the departure) */
    size_t lo = tl->dep >= 3 ? tl->dep - 3 : 0, past = 0;
    while (lo > 0 && tl->cf * p->y[lo - 1] + tl->sf * p->z[lo - 1] >= tl->x0 - 2.0 * reach)
        lo--;
    /* the range's last point, then every stride-th point of it (a dense
     * scan: at most TOE_FIT_CAP) */
    size_t hi = lo, npast = 0;
    for (size_t j = lo; j < p->n; j++, hi = j) {
        double h = -tl->sf * p->y[j] + tl->cf * p->z[j] - tl->off;
        if (j >= tl->dep && h > hmax && npast >= MIN_PAST)
            break;
        npast += j >= tl->dep;
    }
    const size_t stride = hi - lo > TOE_FIT_CAP ? (hi - lo + TOE_FIT_CAP - 1) / TOE_FIT_CAP : 1;
    for (size_t j = lo; j < hi && tp.k < TOE_FIT_CAP; j += stride) {
        double h = -tl->sf * p->y[j] + tl->cf * p->z[j] - tl->off;
        tp.x[tp.k] = tl->cf * p->y[j] + tl->sf * p->z[j];
        tp.h[tp.k] = h;
        tp.w[tp.k] = 1.0;
        tp.k++;
        past += j >= tl->dep;
    }
    if (past < MIN_PAST)
        return 0;
    tp.npar = 3;
    tp.len = fmax(tp.x[tp.k - 1] - tl->x0, 1e-6);
    double x0 = tl->x0, c[3] = {0}, rss = HUGE_VAL;
    for (int pass = 0; pass < 3; pass++) {
        /* the residual over x0: a grid, then golden sections about its least */
        enum { G = 200 };
        double best = HUGE_VAL, bx = x0;
        for (int i = 0; i <= G; i++) {
            double xx = tl->x0 - reach + 2.0 * reach * i / G, cc[3];
            double r = toe_fit_at(&tp, xx, cc);
            if (r < best) {
                best = r;
                bx = xx;
            }
        }
        double a = bx - 2.0 * reach / G, b = bx + 2.0 * reach / G, cc[3];
        const double gr = 0.5 * (sqrt(5.0) - 1.0);
        for (int it = 0; it < 60; it++) {
            double u = b - gr * (b - a), v = a + gr * (b - a);
            if (toe_fit_at(&tp, u, cc) < toe_fit_at(&tp, v, cc))
                b = v;
            else
                a = u;
        }
        x0 = 0.5 * (a + b);
        rss = toe_fit_at(&tp, x0, c);
        for (size_t j = 0; j < tp.k; j++) {
            double v, g, f[3], gr2[2];
            toe_terms(&tp, j, x0, &v, &g, f);
            toe_grad(&tp, c, v, g, gr2);
            tp.w[j] = 1.0 / fmax(gr2[0] * gr2[0] + gr2[1] * gr2[1], 1e-6);
        }
    }
    rss = toe_fit_at(&tp, x0, c);
    if (!(c[0] > 0.0) || !isfinite(rss))
        return 0;
    /* the covariance of (x0, c) from the Jacobian of the weighted residuals */
    const int np = tp.npar + 1;
    double jtj[SMALL_MAX][SMALL_MAX] = {{0}};
    for (size_t j = 0; j < tp.k; j++) {
        double v, gg, f[3], gr2[2];
        toe_terms(&tp, j, x0, &v, &gg, f);
        toe_grad(&tp, c, v, gg, gr2);
        double g[4] = {gr2[0], f[0], f[1], f[2]};
        for (int r = 0; r < np; r++)
            for (int s = 0; s < np; s++)
                jtj[r][s] += tp.w[j] * g[r] * g[s];
    }
    double e1[SMALL_MAX] = {0, 1, 0, 0}, e0[SMALL_MAX] = {1, 0, 0, 0}, jt0[SMALL_MAX][SMALL_MAX];
    memcpy(jt0, jtj, sizeof jt0);
    if (!solve_small(np, jtj, e1) || !(e1[1] > 0.0))
        return 0;
    if (!solve_small(np, jt0, e0) || !(e0[0] > 0.0))
        return 0;
    double dof = (double)tp.k - (double)np;
    double s2r = dof > 0.0 ? rss / dof : 0.0, s2 = fmax(p->noise_m * p->noise_m, s2r);
    /* the residuals' variance over what the noise explains, less its
     * chance excess (3 standard deviations of a chi-square over dof) */
    *misfit = dof > 0.0 ? s2r / fmax(p->noise_m * p->noise_m, 1e-18) - 3.0 * sqrt(2.0 / dof) : HUGE_VAL;
    *kappa = 2.0 * c[0] / (tp.len * tp.len);
    *se = 2.0 * sqrt(s2 * e1[1]) / (tp.len * tp.len);
    *x0_out = x0;
    *x0_se = sqrt(s2 * e0[0]);
    *floor_dh = c[2];
    return isfinite(*kappa) && isfinite(*se);
}

/* The range of the fit: from h = max(0.3 r, 8 delta) (at least eight points
 * past the departure), cut by 0.6 while the conic misses the points by more
 * than their noise (a compound fillet's jump of curvature, 0.08 m to 45 deg
 * then 0.25 m, inside the range put kappa 20 % high), down to four points
 * past the departure. */
static int toe_curvature_fit(const ta_profile *p, const toe_line *tl, double *kappa, double *se, double *x0,
                             double *x0_se, double *floor_dh)
{
    const double delta = fmax(4.0 * p->noise_m, 2e-6);
    double hmax = fmax(0.3 * p->fit.fillet_radius_m, 8.0 * delta);
    int have = 0;
    for (int it = 0; it < 12; it++, hmax *= 0.6) {
        double k, e, misfit, xx, xs, dh;
        if (!toe_fit_range(p, tl, hmax, it == 0 ? 8 : 4, &k, &e, &misfit, &xx, &xs, &dh))
            break;
        *kappa = k;
        *se = e;
        *x0 = xx;
        *x0_se = xs;
        *floor_dh = dh;
        have = 1;
        if (misfit <= 1.0)
            break;
    }
    return have;
}

/* Largest distance of the curve from the fitted circle between the fitted
 * toe and top (their nearest curve points), over the radius. */
static double non_circularity(const ta_profile *p)
{
    const ta_profile_fit *f = &p->fit;
    double t0 = nearest_t(p, f->toe_y_m, f->toe_z_m), t1 = nearest_t(p, f->top_y_m, f->top_z_m);
    double worst = 0.0, yz[6];
    enum { N = 400 };
    for (int i = 0; i <= N; i++) {
        double t = t0 + (t1 - t0) * i / N;
        profile_curve_eval(p, t, yz);
        worst = fmax(worst, fabs(len2(yz[0] - f->centre_y_m, yz[3] - f->centre_z_m) - f->fillet_radius_m));
    }
    return worst / f->fillet_radius_m;
}

/* What a profile must show to be a fillet the runner can meet (issue 17):
 * a fillet of at least TA_PROFILE_MIN_RADIUS_M (a square corner below it:
 * the particle model means nothing there, doc/physics.md section 7), a floor
 * before the entry point O, and a turn up from that floor.  A straight
 * sloped line, a pure wall and a square corner fail, each with its reason. */
static ta_status check_shape(const ta_profile *p, double floor_rad, char *msg, size_t msg_len)
{
    size_t m = 0;
    while (m < p->n && p->t[m] < p->curve.t_origin)
        m++;
    double floor_len = m > 0 ? len2(p->y[m - 1] - p->y[0], p->z[m - 1] - p->z[0]) : 0.0;
    if (m < TA_PROFILE_MIN_FLOOR_POINTS || floor_len < TA_PROFILE_MIN_FLOOR_M)
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "no floor before the fillet: %zu points over %.3g m before the entry point O (%.4f, %.4f) m, "
                       "and a profile must start with at least %d points over %g m of floor", m, floor_len,
                       ta_profile_entry_y(p), ta_profile_entry_z(p), TA_PROFILE_MIN_FLOOR_POINTS,
                       TA_PROFILE_MIN_FLOOR_M);
    const double r = p->fit.fillet_radius_m;
    if (!(r >= TA_PROFILE_MIN_RADIUS_M))
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "the fitted fillet radius is %.2g m, below the %g m a fillet needs: the points show a "
                       "square corner (give the section fillet_radius: 0) or too little of the fillet",
                       r, TA_PROFILE_MIN_RADIUS_M);
    double turn = 0.0, yz[6];
    enum { N = 2000 };
    for (int i = 0; i <= N; i++) {
        double t = p->curve.t_origin + (p->curve.t_end - p->curve.t_origin) * i / N;
        profile_curve_eval(p, t, yz);
        turn = fmax(turn, atan2(yz[4], yz[1]) - floor_rad);
    }
    if (!(turn >= TA_PROFILE_MIN_TURN_RAD))
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "the profile turns up from its floor by only %.1f deg (at least %.0f deg needed): a fillet "
                       "rises from the floor towards the wall, and a straight sloped line is not one",
                       turn * 57.29577951308232, TA_PROFILE_MIN_TURN_RAD * 57.29577951308232);
    if (p->smoothing_length_m > TA_PROFILE_MAX_SMOOTHING * r)
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "the survey is too noisy for its spacing to resolve a fillet of radius %.3f m: noise %.2g m "
                       "(rounding step %.2g m) on points %.3g m apart needs smoothing over %.2g m, more than %.2g r; "
                       "survey more densely or more precisely", r, p->noise_m, p->rounding_m,
                       p->t[p->n - 1] / (double)(p->n - 1), p->smoothing_length_m, TA_PROFILE_MAX_SMOOTHING);
    /* The toe from the curve's own turn (neither the points nor the fitted
     * circle pin it) means nothing when the curve turns within the reach of
     * its smoothing: the turn is then the smoother's, not the fillet's, and
     * O lands about a smoothing length early (issue 25's matrix: a quarter
     * ellipse a/b 0.2, toe radius 11 mm, 1 cm apart with 0.5 mm of noise:
     * O 18 mm early, h_z 5.5 % low) */
    if (p->toe_turn_m > 0.0 && p->toe_turn_m < p->smoothing_length_m)
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "the toe is sharper than the survey resolves: the smooth curve turns from %.0f to %.0f deg "
                       "within %.2g m, inside the %.2g m its smoothing reaches (noise %.2g m, points %.3g m apart), "
                       "and neither the points nor the fitted circle (radius %.3f m) pin the toe; survey the toe "
                       "more densely or more precisely", TOE_ANGLE * 57.29577951308232,
                       2.0 * TOE_ANGLE * 57.29577951308232, p->toe_turn_m, p->smoothing_length_m, p->noise_m,
                       p->t[p->n - 1] / (double)(p->n - 1), r);
    size_t on_arc = 0;
    for (size_t i = 0; i < p->n; i++) {
        double d = len2(p->y[i] - p->fit.centre_y_m, p->z[i] - p->fit.centre_z_m);
        /* inside the fitted arc's angle: between the rays to its toe and its top */
        double ay = p->fit.toe_y_m - p->fit.centre_y_m, az = p->fit.toe_z_m - p->fit.centre_z_m;
        double by = p->fit.top_y_m - p->fit.centre_y_m, bz = p->fit.top_z_m - p->fit.centre_z_m;
        double qy = p->y[i] - p->fit.centre_y_m, qz = p->z[i] - p->fit.centre_z_m;
        int inside = (ay * qz - az * qy) * (ay * bz - az * by) >= 0.0 && (qy * bz - qz * by) * (ay * bz - az * by) >= 0.0;
        on_arc += inside && d < 2.0 * r;
    }
    if (on_arc < TA_PROFILE_MIN_FILLET_POINTS)
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "too sparse: %zu points on the fitted fillet (radius %.3f m, %.3g m of arc), at least %d "
                       "needed; survey the fillet more densely", on_arc, r, r * 1.5707963267948966,
                       TA_PROFILE_MIN_FILLET_POINTS);
    return TA_OK;
}

/* -------------------------------------------------------------- public */

typedef struct {
    char *msg;
    size_t len;
    int first;
} first_problem;

static void keep_first(size_t index, const char *message, void *ctx)
{
    (void)index;
    first_problem *fp = ctx;
    if (fp->first && fp->msg && fp->len)
        snprintf(fp->msg, fp->len, "%s", message);
    fp->first = 0;
}

/* The rounding step of the written coordinates: the largest d of
 * 5, 2, 1 x 10^-k m (1 cm down to 1 nm) of which every coordinate is a
 * whole multiple; 0 when none is (points computed, not written). */
static double rounding_step(const double *y, const double *z, size_t n)
{
    static const double mant[] = {5.0, 2.0, 1.0};
    for (int e = 2; e <= 9; e++)
        for (int k = 0; k < 3; k++) {
            double d = mant[k] * pow(10.0, -e);
            size_t i = 0;
            for (; i < n; i++) {
                double a = y[i] / d, b = z[i] / d;
                if (fabs(a - nearbyint(a)) > 1e-6 * fmax(1.0, fabs(a)) ||
                    fabs(b - nearbyint(b)) > 1e-6 * fmax(1.0, fabs(b)))
                    break;
            }
            if (i == n)
                return d;
        }
    return 0.0;
}

/* RMS second derivative the smoother at lambda makes of unit white noise
 * (e: n deviates; g, gamma: scratch). */
static double curvature_gain(spline_sys *sys, double lambda, const double *e, double *g, double *gamma)
{
    smooth(sys, lambda, e, g, gamma);
    double s = 0.0;
    for (size_t j = 0; j < sys->m; j++)
        s += gamma[j] * gamma[j];
    return sqrt(s / (double)sys->m);
}

/* lambda by Reinsch's criterion (see the top) for noise sigma. */
static double reinsch_lambda(spline_sys *sys, const ta_profile *p, double sigma, double *g, double *gamma)
{
    const size_t n = p->n;
    double target = ((double)n - sqrt(2.0 * (double)n)) * sigma * sigma;
    if (!(target > 0.0))
        return 0.0;
    /* RSS grows with lambda: bracket the target on a log scale, then bisect */
    double h = sys->t[n - 1] / (double)(n - 1);
    double lo = 0.0, hi = h * h * h;
    int it = 0;
    while (smooth(sys, hi, p->y, g, gamma) + smooth(sys, hi, p->z, g, gamma) < target && it++ < 60)
        hi *= 10.0;
    /* to 0.1 %: the smoothing's effect is a power 1/4 of lambda */
    for (int k = 0; k < 100; k++) {
        double mid = lo > 0.0 ? sqrt(lo * hi) : 0.5 * hi;
        if (lo > 0.0 && hi / lo < 1.0 + 1e-3)
            break;
        double r = smooth(sys, mid, p->y, g, gamma) + smooth(sys, mid, p->z, g, gamma);
        if (r < target)
            lo = mid;
        else
            hi = mid;
    }
    return lo > 0.0 ? sqrt(lo * hi) : 0.5 * hi;
}

/* The least lambda at which noise sigma makes curvature noise (RMS) of at
 * most kappa_max: the smoothing floor (see the top). */
static double curvature_lambda(spline_sys *sys, double sigma, double kappa_max, const double *e, double *g,
                               double *gamma)
{
    if (!(sigma > 0.0))
        return 0.0;
    const size_t n = sys->n;
    double h = sys->t[n - 1] / (double)(n - 1);
    double lo = 0.0, hi = h * h * h;
    int it = 0;
    while (sigma * curvature_gain(sys, hi, e, g, gamma) > kappa_max && it++ < 80)
        hi *= 10.0;
    if (hi == h * h * h && sigma * curvature_gain(sys, 0.0, e, g, gamma) <= kappa_max)
        return 0.0;
    for (int k = 0; k < 80; k++) {
        double mid = lo > 0.0 ? sqrt(lo * hi) : 0.5 * hi;
        if (lo > 0.0 && hi / lo < 1.0 + 1e-3)
            break;
        if (sigma * curvature_gain(sys, mid, e, g, gamma) > kappa_max)
            lo = mid;
        else
            hi = mid;
    }
    return hi;
}

/* ------------------------------------------------------------ outliers */

/* The leave-one-out residual of point i (2 <= i <= n - 3): its distance,
 * along the normal of the chord p_{i-1} p_{i+1}, from the cubic through its
 * two neighbours either side (Lagrange in their chord length, at the middle
 * of the gap i leaves), divided by sqrt(1 + sum w^2) so that independent
 * noise of sigma per coordinate gives residuals of standard deviation sigma
 * whatever the spacing.  An isolated outlier of size delta shows delta here
 * and -2/3 delta at its neighbours; a smooth curve shows about h^4 |P^(4)| / 6. */
static double loo_residual(const double *y, const double *z, size_t i)
{
    const double *py = y + i, *pz = z + i;
    double c1 = len2(py[-1] - py[-2], pz[-1] - pz[-2]), gap = len2(py[1] - py[-1], pz[1] - pz[-1]);
    double c3 = len2(py[2] - py[1], pz[2] - pz[1]);
    double tau[4] = {0.0, c1, c1 + gap, c1 + gap + c3}, t = c1 + 0.5 * gap;
    if (!(gap > 0.0) || !(c1 > 0.0) || !(c3 > 0.0))
        return 0.0;
    const int off[4] = {-2, -1, 1, 2};
    double qy = 0.0, qz = 0.0, w2 = 0.0;
    for (int a = 0; a < 4; a++) {
        double w = 1.0;
        for (int b = 0; b < 4; b++)
            if (b != a)
                w *= (t - tau[b]) / (tau[a] - tau[b]);
        qy += w * py[off[a]];
        qz += w * pz[off[a]];
        w2 += w * w;
    }
    double ny = -(pz[1] - pz[-1]) / gap, nz = (py[1] - py[-1]) / gap;
    return ((py[0] - qy) * ny + (pz[0] - qz) * nz) / sqrt(1.0 + w2);
}

/* Points far outside the noise are left out (issue 25): the point with the
 * largest leave-one-out residual beyond OUTLIER_SIGMAS robust scales (the
 * median absolute residual / 0.6745, at least the rounding's d / sqrt 12),
 * when its neighbours' residuals, once it is gone, are within that bound:
 * a shot that missed the ice, or hit it twice, leaves its neighbours on a
 * smooth curve; a real corner or a tight turn of the fillet does not, and
 * stays.  One at a time, at most one point in OUTLIER_MAX_FRACTION.  The
 * points are compacted in place; orig[] follows them (the caller's index of
 * each), and the left-out indices go to rejected[], ascending.  work: 2 n
 * doubles.  Returns the new count. */
#define OUTLIER_SIGMAS 8.0
#define OUTLIER_MAX_FRACTION 20

static size_t reject_outliers(double *y, double *z, size_t n, size_t *orig, size_t *rejected, size_t *n_rejected,
                              double rounding_m, double *scale_out, double *work)
{
    *n_rejected = 0;
    *scale_out = 0.0;
    const size_t max_out = n / OUTLIER_MAX_FRACTION;
    while (n >= 9) {
        double *e = work, *a = work + n;
        size_t m = 0;
        for (size_t i = 2; i + 2 < n; i++) {
            e[i] = loo_residual(y, z, i);
            a[m++] = fabs(e[i]);
        }
        qsort(a, m, sizeof *a, cmp_double);
        double scale = fmax(fmax(a[m / 2] / 0.6745, rounding_m / sqrt(12.0)), 1e-7);
        *scale_out = scale;
        if (*n_rejected >= max_out)
            break;
        const double bound = OUTLIER_SIGMAS * scale;
        size_t best = 0;
        for (int tries = 0; tries < 8; tries++) {
            size_t cand = 0;
            double cand_e = bound;
            for (size_t i = 2; i + 2 < n; i++)
                if (fabs(e[i]) > cand_e) {
                    cand_e = fabs(e[i]);
                    cand = i;
                }
            if (cand == 0)
                break;
            /* the neighbours once it is gone: up to 4 points either side of it */
            double sy[8], sz[8];
            size_t k = 0, c = 0;
            for (size_t j = cand >= 4 ? cand - 4 : 0; j <= cand + 4 && j < n; j++) {
                if (j == cand)
                    continue;
                if (j + 1 == cand)
                    c = k; /* where cand - 1 lands */
                sy[k] = y[j];
                sz[k] = z[j];
                k++;
            }
            int ok = 1;
            for (size_t q = c; q <= c + 1 && ok; q++)
                if (q >= 2 && q + 2 < k)
                    ok = fabs(loo_residual(sy, sz, q)) <= bound;
            if (ok) {
                best = cand;
                break;
            }
            e[cand] = 0.0; /* structure, not an outlier: the next candidate */
        }
        if (best == 0)
            break;
        rejected[(*n_rejected)++] = orig[best];
        memmove(y + best, y + best + 1, (n - best - 1) * sizeof *y);
        memmove(z + best, z + best + 1, (n - best - 1) * sizeof *z);
        memmove(orig + best, orig + best + 1, (n - best - 1) * sizeof *orig);
        n--;
    }
    for (size_t i = 1; i < *n_rejected; i++)
        for (size_t j = i; j > 0 && rejected[j - 1] > rejected[j]; j--) {
            size_t tmp = rejected[j];
            rejected[j] = rejected[j - 1];
            rejected[j - 1] = tmp;
        }
    return n;
}

/* ------------------------------------------------- interleaved passes */

/* Two scan passes interleaved point by point (issue 25): the points of one
 * pass sit at a registration offset Delta (a rigid translation: the second
 * set-up of the scanner) from the other's.  Each pass alone is smooth, so
 * every noise estimate on every other point sees nothing and the sagittas
 * of consecutive points alternate in sign: the fitted curve zig-zags with
 * curvature ~ 8 |Delta| / h^2 and the runner is released or the toe rounded.
 * Measured here: the residual of each point from the cubic through the
 * points of the other parity either side (i-3, i-1, i+1, i+3; Lagrange in
 * their chord length, at the middle of the gap), along the normal of the
 * chord p_{i-1} p_{i+1}, signed +1 for odd i and -1 for even i, is
 * Delta . n_i plus the noise (the curve's own h^4 term, smooth in i, flips
 * sign with i and cancels).  Delta (2 unknowns: floor and wall normals pin
 * both components) by least squares, the residuals beyond 4 robust scales
 * left out and refitted (the toe's jump of curvature, an outlier).  Taken
 * as found when it stands above its standard error by PASSES_SIGMAS
 * (residuals of consecutive points share their neighbours: the variance is
 * taken 4 times the independent one) and above the rounding step; then
 * each pass is moved half way to the other (odd points by -Delta / 2, even
 * by +Delta / 2): which pass was right is unknown, and a rigid translation
 * of the whole profile does not change its shape.  parity[i]: the point's
 * index as given (repeats left out do not shift the passes).  Returns 1 when
 * registered. */
#define PASSES_SIGMAS 6.0

static int register_passes(double *y, double *z, size_t n, const size_t *parity, double rounding_m,
                           double delta[2], double *work)
{
    delta[0] = delta[1] = 0.0;
    if (n < 16)
        return 0;
    double *a = work, *ny = work + n, *nz = work + 2 * n, *ab = work + 3 * n;
    unsigned char *use = (unsigned char *)(work + 4 * n);
    size_t m = 0;
    for (size_t i = 3; i + 3 < n; i++) {
        const double *py = y + i, *pz = z + i;
        const int off[4] = {-3, -1, 1, 3};
        double c1 = len2(py[-1] - py[-3], pz[-1] - pz[-3]), gap = len2(py[1] - py[-1], pz[1] - pz[-1]);
        double c3 = len2(py[3] - py[1], pz[3] - pz[1]);
        use[i] = 0;
        if (!(gap > 0.0) || !(c1 > 0.0) || !(c3 > 0.0))
            continue;
        double tau[4] = {0.0, c1, c1 + gap, c1 + gap + c3}, t = c1 + 0.5 * gap, qy = 0.0, qz = 0.0;
        for (int k = 0; k < 4; k++) {
            double w = 1.0;
            for (int b = 0; b < 4; b++)
                if (b != k)
                    w *= (t - tau[b]) / (tau[k] - tau[b]);
            qy += w * py[off[k]];
            qz += w * pz[off[k]];
        }
        ny[i] = -(pz[1] - pz[-1]) / gap;
        nz[i] = (py[1] - py[-1]) / gap;
        a[i] = (parity[i] % 2 ? 1.0 : -1.0) * ((py[0] - qy) * ny[i] + (pz[0] - qz) * nz[i]);
        use[i] = 1;
        m++;
    }
    if (m < 12)
        return 0;
    double d[2] = {0.0, 0.0}, scale = 0.0, det = 0.0, myy = 0.0, myz = 0.0, mzz = 0.0;
    for (int it = 0; it < 4; it++) {
        double by = 0.0, bz = 0.0;
        myy = myz = mzz = 0.0;
        for (size_t i = 3; i + 3 < n; i++)
            if (use[i] == 1) {
                myy += ny[i] * ny[i];
                myz += ny[i] * nz[i];
                mzz += nz[i] * nz[i];
                by += a[i] * ny[i];
                bz += a[i] * nz[i];
            }
        det = myy * mzz - myz * myz;
        if (!(det > 1e-6 * (myy + mzz) * (myy + mzz)))
            return 0; /* one direction only (no floor or no wall): not pinned */
        d[0] = (mzz * by - myz * bz) / det;
        d[1] = (myy * bz - myz * by) / det;
        size_t k = 0;
        for (size_t i = 3; i + 3 < n; i++)
            if (use[i])
                ab[k++] = fabs(a[i] - d[0] * ny[i] - d[1] * nz[i]);
        qsort(ab, k, sizeof *ab, cmp_double);
        scale = fmax(ab[k / 2] / 0.6745, fmax(rounding_m / sqrt(12.0), 1e-7));
        for (size_t i = 3; i + 3 < n; i++)
            if (use[i])
                use[i] = fabs(a[i] - d[0] * ny[i] - d[1] * nz[i]) <= 4.0 * scale ? 1 : 2;
    }
    /* chi^2 of Delta against its covariance scale^2 (M)^-1, times 4 (see the top) */
    double chi2 = (d[0] * d[0] * myy + 2.0 * d[0] * d[1] * myz + d[1] * d[1] * mzz) / (4.0 * scale * scale);
    if (!(chi2 > PASSES_SIGMAS * PASSES_SIGMAS) || !(len2(d[0], d[1]) > rounding_m))
        return 0;
    for (size_t i = 0; i < n; i++) {
        double sg = parity[i] % 2 ? -0.5 : 0.5;
        y[i] += sg * d[0];
        z[i] += sg * d[1];
    }
    delta[0] = d[0];
    delta[1] = d[1];
    return 1;
}

/* Shots at the toe (issue 25 item 5): a point of the floor, before the
 * fillet rises, more than FLOOR_OUTLIER_M (or 6 sigma) above or below the
 * floor line is left out: a shot into a hole or onto a chip of ice.  At the
 * toe of a sharp fillet (a quarter ellipse a/b 0.2, toe radius 11 mm,
 * points 5 mm apart) the leave-one-out test cannot tell such a point from
 * the toe's own turn, and a 3 mm dip there threw O 2 cm early (h_z 34 %
 * low) or onto the first point ("no floor"), a 3 mm spike 8 cm early (h_z
 * 32 % low).  The floor: least squares (z on y) on the points before the
 * departure, refitted without those more than delta off it; the departure:
 * the first of three points above delta, each not below the one before by
 * more than 3 sigma of a difference (a fillet rises; a spike is followed by
 * a lower point); only an isolated point is left out (below).  The points
 * are compacted in place as in
 * reject_outliers; at most OUTLIER_MAX_FRACTION in all.  Returns the new
 * count. */
#define FLOOR_OUTLIER_M 0.001

static size_t reject_floor_outliers(double *y, double *z, size_t n, size_t *orig, size_t *rejected,
                                    size_t *n_rejected, double sigma)
{
    const size_t max_out = n / OUTLIER_MAX_FRACTION;
    const double delta = fmax(4.0 * sigma, FLOOR_OUTLIER_M), out = fmax(6.0 * sigma, FLOOR_OUTLIER_M);
    if (n < 12)
        return n;
    size_t end = n / 4, dep = n;
    double slope = 0.0, icpt = z[0];
    for (int it = 0; it < 8; it++) {
        const bool have = trimmed_line(y, z, end, delta, &slope, &icpt);
        if (!have || !(fabs(slope) < 0.1))
            return n;
        size_t d = n;
        for (size_t i = 1; i + 2 < n && d == n; i++) {
            int run = 1;
            double prev = -HUGE_VAL;
            for (size_t j = i; j < i + 3; j++) {
                double h = z[j] - icpt - slope * y[j];
                run &= h > delta && h >= prev - 3.0 * M_SQRT2 * sigma;
                prev = h;
            }
            if (run)
                d = i;
        }
        if (d >= n || d < 4)
            return n;
        if (d == dep)
            break;
        dep = end = d;
    }
    /* a spike at the departure itself (points a toe radius apart, the next
     * point higher than it): near its toe a fillet's sqrt(h) is linear in the
     * station (toe_on_points), so the departure's sqrt(h) lies on the line
     * through the next two; one far above it (by 6 of its standard errors,
     * sigma / (2 sqrt h), and a quarter of itself: the curve of sqrt(h) on a
     * shape that is not a circle), and higher than a floor shot must be, is a
 * shot, not the toe */
    size_t spike = n;
    if (dep + 2 < n && fabs(z[dep - 1] - icpt - slope * y[dep - 1]) <= delta) {
        double q0 = sqrt(fmax(z[dep] - icpt - slope * y[dep], 0.0));
        double q1 = sqrt(fmax(z[dep + 1] - icpt - slope * y[dep + 1], 0.0));
        double q2 = sqrt(fmax(z[dep + 2] - icpt - slope * y[dep + 2], 0.0));
        double x0 = y[dep] + slope * z[dep], x1 = y[dep + 1] + slope * z[dep + 1], x2 = y[dep + 2] + slope * z[dep + 2];
        if (q2 > q1 && x2 > x1 && x1 > x0 && q0 * q0 > out) {
            double q_pred = q1 + (q2 - q1) / (x2 - x1) * (x0 - x1);
            if (q0 - q_pred > 6.0 * sigma / (2.0 * q0) + 0.25 * q0)
                spike = dep;
        }
    }
    /* isolated: the point before it on the floor line (within delta), the
     * points either side less than half as far off it (a ripple or the
     * fillet's own rise is no shot) */
    size_t w = 0;
    double h_prev = 0.0;
    for (size_t i = 0; i < n; i++) {
        double h = z[i] - icpt - slope * y[i];
        double hn = i + 1 < n ? z[i + 1] - icpt - slope * y[i + 1] : 0.0;
        int drop = *n_rejected < max_out &&
                   (i == spike || (i > 0 && i < dep && fabs(h) > out && fabs(h_prev) <= delta &&
                                   fabs(h_prev) < 0.5 * fabs(h) && fabs(hn) < 0.5 * fabs(h)));
        h_prev = h;
        if (drop) {
            rejected[(*n_rejected)++] = orig[i];
            continue;
        }
        y[w] = y[i];
        z[w] = z[i];
        orig[w] = orig[i];
        w++;
    }
    for (size_t i = 1; i < *n_rejected; i++)
        for (size_t j = i; j > 0 && rejected[j - 1] > rejected[j]; j--) {
            size_t tmp = rejected[j];
            rejected[j] = rejected[j - 1];
            rejected[j - 1] = tmp;
        }
    return w;
}

ta_status ta_profile_create(const double *y_m, const double *z_m, size_t n, ta_profile **out, char *msg,
                            size_t msg_len)
{
    *out = NULL;
    first_problem fp = {msg, msg_len, 1};
    if (ta_profile_check(y_m, z_m, n, keep_first, &fp) != 0)
        return TA_ERR_INPUT;
    ta_profile *p = calloc(1, sizeof *p);
    double *mem = p ? calloc(27 * n, sizeof *mem) : NULL;
    if (!mem) {
        free(p);
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for a profile of %zu points", n);
    }
    p->y = mem;
    p->z = mem + n;
    p->t = mem + 2 * n;
    p->gy = mem + 3 * n;
    p->gz = mem + 4 * n;
    p->my = mem + 5 * n;
    p->mz = mem + 6 * n;
    double *work = mem + 7 * n; /* 8 n */
    p->qy = mem + 15 * n;
    p->qz = mem + 21 * n;
    p->bin = malloc(n * sizeof *p->bin);
    p->rejected = malloc(n * sizeof *p->rejected);
    size_t *orig = malloc(n * sizeof *orig);
    if (!p->bin || !p->rejected || !orig) {
        free(orig);
        ta_profile_free(p);
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for a profile of %zu points", n);
    }
    /* A point on top of the one before it (closer than TA_PROFILE_MIN_SPACING_M)
     * adds nothing to the curve and would make a zero knot interval: a dense
     * scan written rounded repeats points where the noise does not move them
     * by a rounding step.  The repeat is left out. */
    size_t kept = 0;
    for (size_t i = 0; i < n; i++) {
        if (kept > 0 && len2(y_m[i] - p->y[kept - 1], z_m[i] - p->z[kept - 1]) < TA_PROFILE_MIN_SPACING_M)
            continue;
        p->y[kept] = y_m[i];
        p->z[kept] = z_m[i];
        orig[kept] = i;
        kept++;
    }
    /* the rounding step of the coordinates as written (levelling and
     * registration move them off its grid) */
    p->rounding_m = rounding_step(p->y, p->z, kept);
    /* a tilted scanner frame (ta_profile_check refused more than
     * TA_PROFILE_MAX_TILT_RAD): levelled about the origin, the survey's
     * reference point, which stays where it is */
    p->frame_tilt_rad = tilt_to_level(p->y, p->z, kept, estimate_noise(p->y, p->z, kept, work), &p->frame_tilt_found_rad);
    if (p->frame_tilt_rad != 0.0)
        level_points(p->y, p->z, kept, p->frame_tilt_rad);
    p->passes_registered = register_passes(p->y, p->z, kept, orig, p->rounding_m, p->passes_offset_m, work);
    kept = reject_outliers(p->y, p->z, kept, orig, p->rejected, &p->n_rejected, p->rounding_m,
                           &p->outlier_scale_m, work);
    {
        double sc = estimate_noise(p->y, p->z, kept, work);
        kept = reject_floor_outliers(p->y, p->z, kept, orig, p->rejected, &p->n_rejected,
                                     sqrt(sc * sc + p->rounding_m * p->rounding_m / 12.0));
    }
    free(orig);
    if (kept < TA_PROFILE_MIN_POINTS) {
        ta_profile_free(p);
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "a profile needs at least %d distinct points (got %zu)",
                       TA_PROFILE_MIN_POINTS, kept);
    }
    p->n = n = kept;
    y_m = p->y;
    z_m = p->z;
    p->t[0] = 0.0;
    for (size_t i = 1; i < n; i++)
        p->t[i] = p->t[i - 1] + len2(y_m[i] - y_m[i - 1], z_m[i] - z_m[i - 1]);
    bins_build(p);

    ta_status st = ta_profile_fit_points(y_m, z_m, n, &p->fit, msg, msg_len);
    if (st != TA_OK) {
        ta_profile_free(p);
        return st;
    }

    /* the noise: what the points show, and the rounding of their coordinates */
    p->scatter_m = estimate_noise(y_m, z_m, n, work);
    p->noise_m = sqrt(p->scatter_m * p->scatter_m + p->rounding_m * p->rounding_m / 12.0);
    double *e = work, *g = work + n, *gamma = work + 2 * n;
    unsigned long long seed = 0x5eedULL;
    for (size_t i = 0; i < n; i++)
        e[i] = ta_unit_normal(&seed);
    const double kappa_max = TA_PROFILE_CURVATURE_NOISE / p->fit.fillet_radius_m;
    double lambda = 0.0;
    for (int pass = 0; pass < 2; pass++) {
        spline_sys sys;
        if (sys_init(&sys, p->t, n) != 0) {
            ta_profile_free(p);
            return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for a profile of %zu points", n);
        }
        p->lambda_reinsch = reinsch_lambda(&sys, p, p->noise_m, g, gamma);
        p->lambda_curvature = curvature_lambda(&sys, p->noise_m, kappa_max, e, g, gamma);
        lambda = fmax(p->lambda_reinsch, p->lambda_curvature);
        smooth(&sys, lambda, y_m, p->gy, p->my + 1);
        smooth(&sys, lambda, z_m, p->gz, p->mz + 1);
        sys_free(&sys);
        if (pass == 1 || lambda == 0.0)
            break;
        /* Parameter correction: the chord length of noisy points counts the
         * noise along the curve too (on a dense scan many times the arc
         * length); once smoothed, the chord length of the smoothed points
         * is the arc length, and the spline is fitted again on it. */
        double mean = 0.0;
        for (size_t i = 1; i < n; i++)
            mean += len2(p->gy[i] - p->gy[i - 1], p->gz[i] - p->gz[i - 1]);
        mean /= (double)(n - 1);
        for (size_t i = 1; i < n; i++)
            p->t[i] = p->t[i - 1] + fmax(len2(p->gy[i] - p->gy[i - 1], p->gz[i] - p->gz[i - 1]), 1e-3 * mean);
    }
    p->lambda = lambda;
    p->my[0] = p->my[n - 1] = p->mz[0] = p->mz[n - 1] = 0.0;
    {
        double h0 = p->t[1] - p->t[0], h1 = p->t[n - 1] - p->t[n - 2];
        /* the cubic's end slopes (natural: second derivative 0 at the ends) */
        double sy0 = (p->gy[1] - p->gy[0]) / h0 - h0 * p->my[1] / 6.0;
        double sz0 = (p->gz[1] - p->gz[0]) / h0 - h0 * p->mz[1] / 6.0;
        double sy1 = (p->gy[n - 1] - p->gy[n - 2]) / h1 + h1 * p->my[n - 2] / 6.0;
        double sz1 = (p->gz[n - 1] - p->gz[n - 2]) / h1 + h1 * p->mz[n - 2] / 6.0;
        quintic_build(p->t, p->gy, n, sy0, sy1, p->qy, work);
        quintic_build(p->t, p->gz, n, sz0, sz1, p->qz, work);
        for (size_t i = 0; i < 6 * (n - 1); i++)
            if (!isfinite(p->qy[i]) || !isfinite(p->qz[i])) {
                ta_profile_free(p);
                return ta_fail(msg, msg_len, TA_ERR_NUMERIC, "the profile's C4 curve could not be built "
                               "(knot spacing too uneven near point %zu)", i / 6);
            }
    }
    /* the reach of the smoothing the noise demands (the curvature floor):
     * a smoothing spline is a kernel smoother of bandwidth (lambda h)^(1/4)
     * for points h apart (Silverman 1984) */
    p->smoothing_length_m = pow(p->lambda_curvature * p->t[n - 1] / (double)(n - 1), 0.25);

    p->curve.eval = profile_curve_eval;
    p->curve.ctx = p;
    double floor_rad = p->fit.floor_cross_slope_rad;
    double turn_len;
    double t_O = toe_of(p, floor_rad, &turn_len);
    /* floor points: a quarter of the turning length clear of the toe, which
     * the extrapolation may overshoot by a few millimetres; the fitted
     * circle's floor line that starts this may be tilted by a misfit, so
     * floor and toe are found again until they settle */
    for (int it = 0; it < 4; it++) {
        floor_before(p, t_O - 0.25 * turn_len, &floor_rad);
        t_O = toe_of(p, floor_rad, &turn_len);
    }
    /* When the fitted circle follows the smooth curve to within the survey's
     * noise, its toe is the better estimate: it rests on every point of the
     * fillet, while smoothing rounds the curve's own turn (on the synthetic
     * Whistler survey, 1 mm noise, the turn puts O 1.5 cm early). */
    p->fit.non_circularity = non_circularity(p);
    double deviation = p->fit.non_circularity * p->fit.fillet_radius_m;
    /* The entry point O and its band (issue 20).  Candidates: the toe
     * measured on the points (toe_on_points), the fitted circle's toe when
     * the circle follows the curve to within 3 sigma, and the curve's own
     * turn when neither is available.  The band is every candidate with its
     * uncertainty; O is its middle, and the tolerance box moves O over it
     * (entry_point), so the verdict covers wherever the toe could be. */
    double lo, hi, t_pts = t_O, half_pts = 0.0, t_nominal, kappa_pts = 0.0;
    toe_line tl;
    int have = toe_on_points(p, &floor_rad, t_O - 0.25 * turn_len, &t_pts, &half_pts, &kappa_pts, &tl);
    int circular = deviation <= fmax(TA_PROFILE_CIRCULAR_SIGMAS * p->noise_m, TA_PROFILE_CIRCULAR_MIN_M);
    /* the circle's toe rests on every point of the fillet: its uncertainty
     * is the radius's standard error (the toe moves with r) */
    double half_c = fmax(2.0 * p->fit.fillet_radius_stderr_m, TOE_MIN_BAND_M);
    if (have && (half_pts <= TOE_PINNED_M || !circular)) {
        /* the points pin the toe (the circle's toe, 13 mm up a 0.1 x 0.08 m
         * quarter ellipse, adds nothing but its error), or the circle does
         * not stand for the fillet */
        /* the points resolve the toe only to where the fillet has risen by
         * twice the noise, h = kappa x^2 / 2 = 2 sigma: the band is at least
         * that x either way (issue 25 item 5: with only the line's standard
         * error, O was 2-6 mm early on tall quarter ellipses, outside its
         * band, and h_z up to 1 % below the tangent point's; 10-40 mm late
         * on flat ones) */
        double res = kappa_pts > 0.0 ? sqrt(4.0 * p->noise_m / kappa_pts) : 0.0;
        lo = t_pts - fmax(half_pts, res);
        hi = t_pts + fmax(half_pts, res);
        t_nominal = t_pts;
        p->entry_stderr_m = tl.se; /* the line's toe's (its band: two of them, or the points' resolution) */
        /* the band's resolution keeps the sqrt(h) line's curvature; the
         * normal force at first contact takes the toe's curvature fitted on
         * the points, with its standard error, and a flat toe O and its band
         * from the same fit (below) */
        double kf, kse, cx0, cx0se, cdh;
        if (toe_curvature_fit(p, &tl, &kf, &kse, &cx0, &cx0se, &cdh)) {
            p->toe_curvature = kf;
            p->toe_curvature_stderr = kse;
            /* Where the line does not pin the toe (a flat toe: its rise stays
             * below the noise for centimetres), the conic's toe is O when it
             * is the tighter estimate, with TOE_CONIC_SIGMAS standard errors
             * for its band (issue 25 items 1 and 5): the line leans on the
             * points of the first rise, which sit below delta and so count
             * as floor, and on a flat toe put O 1-4 cm late (h_z 8-216 %
             * high on the defect matrix's a/b 4 and 8; the band's worst 1-5 %
             * below the reference's over a band widened to cover the toe);
             * the conic, fitted with the floor's offset on the points either
             * side, puts it within its standard errors. */
            const double hc = fmax(fmax(TOE_CONIC_SIGMAS * cx0se, 0.25 * tl.spacing), TOE_MIN_BAND_M);
            if (half_pts > TOE_PINNED_M && hc < fmax(half_pts, res)) {
                const double dh = tl.off + cdh;
                const double tc = nearest_t(p, tl.cf * cx0 - tl.sf * dh, tl.sf * cx0 + tl.cf * dh);
                lo = tc - hc;
                hi = tc + hc;
                t_nominal = tc;
                p->entry_stderr_m = cx0se;
            }
        } else {
            p->toe_curvature = kappa_pts;
            p->toe_curvature_stderr = NAN;
        }
    } else if (circular) {
        t_nominal = nearest_t(p, p->fit.toe_y_m, p->fit.toe_z_m);
        lo = t_nominal - half_c;
        hi = t_nominal + half_c;
        /* a noisy survey's own toe widens the band while it says something
         * (its band within a tenth of the radius) */
        if (have && half_pts <= 0.1 * p->fit.fillet_radius_m) {
            lo = fmin(lo, t_pts - half_pts);
            hi = fmax(hi, t_pts + half_pts);
        }
        /* the circle's toe moves with r (and the points' toe, when it
         * widens the band, by its own standard error) */
        p->entry_stderr_m = p->fit.fillet_radius_stderr_m;
        if (have && half_pts <= 0.1 * p->fit.fillet_radius_m)
            p->entry_stderr_m = fmax(p->entry_stderr_m, tl.se);
        p->toe_curvature = 1.0 / p->fit.fillet_radius_m;
        p->toe_curvature_stderr = p->fit.fillet_radius_stderr_m * p->toe_curvature * p->toe_curvature;
    } else {
        /* neither: the curve's own turn, a quarter of its turning length either way */
        t_nominal = t_O;
        p->toe_turn_m = turn_len;
        lo = t_O - fmax(half_c, 0.25 * turn_len);
        hi = t_O + fmax(half_c, 0.25 * turn_len);
        p->entry_stderr_m = 0.5 * fmax(half_c, 0.25 * turn_len); /* no fit: the band as two of them */
        p->toe_curvature = 1.0 / p->fit.fillet_radius_m;
        p->toe_curvature_stderr = p->fit.fillet_radius_stderr_m * p->toe_curvature * p->toe_curvature;
    }
    /* O: the circle's toe when it stands for the fillet (it rests on every
     * point of it; the toe on the points is the noisier estimate), else the
     * toe on the points; the band, symmetric about O, covers every candidate */
    t_O = fmax(t_nominal, p->t[0]);
    p->entry_band_m = fmax(fmax(t_O - lo, hi - t_O), 0.0);
    p->entry_band_m = fmin(p->entry_band_m, t_O - p->t[0]);
    p->curve.t_origin = t_O;
    p->curve.entry_band_m = p->entry_band_m;
    p->curve.t_end = p->t[n - 1];
    p->curve.corner_y_m = p->fit.wall_y_m;
    p->curve.corner_z_m = p->fit.floor_z_m;
    p->curve.ref_radius_m = p->fit.fillet_radius_m;
    p->curve.floor_dir[0] = cos(floor_rad);
    p->curve.floor_dir[1] = sin(floor_rad);
    p->curve.t_top = ta_section_curve_find_top(&p->curve);
    /* the knot interval a contact crosses, from the toe's band to the top (or
     * the end): their median (the scale of a noisy survey's wiggles; one
     * short interval between two points that nearly repeat is not) */
    double t_lo = t_O - p->entry_band_m, t_hi = fmin(p->curve.t_top, p->curve.t_end);
    size_t m = 0;
    for (size_t i = 0; i + 1 < n; i++)
        if (p->t[i + 1] > t_lo && p->t[i] < t_hi)
            work[m++] = p->t[i + 1] - p->t[i];
    qsort(work, m, sizeof *work, cmp_double);
    p->curve.detail_m = m ? work[m / 2] : 0.0;
    st = check_shape(p, floor_rad, msg, msg_len);
    if (st != TA_OK) {
        ta_profile_free(p);
        return st;
    }
    *out = p;
    return TA_OK;
}

void ta_profile_free(ta_profile *p)
{
    if (!p)
        return;
    free(p->y);
    free(p->bin);
    free(p->rejected);
    free(p);
}

const ta_profile_fit *ta_profile_get_fit(const ta_profile *p) { return &p->fit; }

double ta_profile_entry_y(const ta_profile *p)
{
    double yz[6];
    profile_curve_eval(p, p->curve.t_origin, yz);
    return yz[0];
}

double ta_profile_entry_band_m(const ta_profile *p) { return p->entry_band_m; }
double ta_profile_entry_stderr_m(const ta_profile *p) { return p->entry_stderr_m; }

double ta_profile_toe_curvature(const ta_profile *p) { return p->toe_curvature; }
double ta_profile_toe_curvature_stderr(const ta_profile *p) { return p->toe_curvature_stderr; }

double ta_profile_first_contact_N(const ta_profile *p, double speed_mps, double angle_rad, double mass_kg,
                                  double gravity_mps2)
{
    const double w = speed_mps * sin(angle_rad);
    return mass_kg * (w * w * p->toe_curvature + gravity_mps2 * p->curve.floor_dir[0]);
}

double ta_profile_first_contact_stderr_N(const ta_profile *p, double speed_mps, double angle_rad, double mass_kg)
{
    const double w = speed_mps * sin(angle_rad);
    return mass_kg * w * w * p->toe_curvature_stderr;
}

double ta_profile_entry_station_m(const ta_profile *p) { return p->curve.t_origin - p->t[0]; }

double ta_profile_entry_z(const ta_profile *p)
{
    double yz[6];
    profile_curve_eval(p, p->curve.t_origin, yz);
    return yz[3];
}
const ta_section_curve *ta_profile_curve(const ta_profile *p) { return &p->curve; }
double ta_profile_noise_m(const ta_profile *p) { return p->noise_m; }
double ta_profile_scatter_m(const ta_profile *p) { return p->scatter_m; }
double ta_profile_rounding_m(const ta_profile *p) { return p->rounding_m; }
double ta_profile_smoothing(const ta_profile *p) { return p->lambda; }
double ta_profile_smoothing_length_m(const ta_profile *p) { return p->smoothing_length_m; }
size_t ta_profile_n_points(const ta_profile *p) { return p->n; }
size_t ta_profile_n_rejected(const ta_profile *p) { return p->n_rejected; }
size_t ta_profile_rejected_index(const ta_profile *p, size_t k) { return p->rejected[k]; }
double ta_profile_outlier_scale_m(const ta_profile *p) { return p->outlier_scale_m; }
/* Units (issue 25): a fillet over TA_PROFILE_MAX_PLAUSIBLE_RADIUS_M or a
 * wall over TA_PROFILE_MAX_PLAUSIBLE_WALL_M is implausible for metres, and
 * values written in millimetres, centimetres, feet or inches read as metres
 * are 1000, 100, 3.3 or 39 times too large.  Each reading is scored by how
 * far its fillet radius and wall height lie from a typical fillet (0.125 m)
 * and wall (1 m) on a log scale; the warning names the unit whose reading is
 * plausible and scores better than metres by more than ln 4 (a factor 4 on
 * either), or says that metres are implausible when none is. */
#define UNIT_MARGIN 1.3862943611198906 /* ln 4 */
static double unit_score(double r, double wall)
{
    return fabs(log(r / 0.125)) + fabs(log(fmax(wall, 1e-6) / 1.0));
}
static int unit_plausible(double r, double wall)
{
    return r <= TA_PROFILE_MAX_PLAUSIBLE_RADIUS_M && wall <= TA_PROFILE_MAX_PLAUSIBLE_WALL_M && r >= TA_PROFILE_MIN_RADIUS_M;
}

int ta_profile_unit_warning(const ta_profile *p, char *buf, size_t len)
{
    static const struct {
        const char *name;
        double to_m;
    } UNITS[] = {{"millimetres", 1e-3}, {"centimetres", 1e-2}, {"inches", 0.0254}, {"feet", 0.3048}};
    const double r = p->fit.fillet_radius_m, wall = p->z[p->n - 1] - p->fit.floor_z_m;
    const int plausible = unit_plausible(r, wall);
    const double score_m = unit_score(r, wall);
    int best = -1;
    double best_score = HUGE_VAL;
    for (int u = 0; u < 4; u++) {
        double ru = r * UNITS[u].to_m, wu = wall * UNITS[u].to_m, sc = unit_score(ru, wu);
        if (unit_plausible(ru, wu) && sc < best_score) {
            best = u;
            best_score = sc;
        }
    }
    if (best >= 0 && (!plausible || best_score + UNIT_MARGIN < score_m)) {
        snprintf(buf, len, "the fitted fillet (radius %.4g) and wall (%.4g high) read as metres are %s; they look "
                 "like %s (a %.3f m fillet, a %.2f m wall): the points must be in metres", r, wall,
                 plausible ? "unusual" : "implausible", UNITS[best].name, r * UNITS[best].to_m,
                 wall * UNITS[best].to_m);
        return 1;
    }
    if (!plausible) {
        snprintf(buf, len, "the fitted fillet (radius %.4g m) or wall (%.4g m high) is implausible for metres (a "
                 "fillet over %g m, a wall over %g m): check the units of the points", r, wall,
                 TA_PROFILE_MAX_PLAUSIBLE_RADIUS_M, TA_PROFILE_MAX_PLAUSIBLE_WALL_M);
        return 1;
    }
    if (len)
        buf[0] = '\0';
    return 0;
}

double ta_profile_frame_tilt_rad(const ta_profile *p) { return p->frame_tilt_rad; }
double ta_profile_frame_tilt_found_rad(const ta_profile *p) { return p->frame_tilt_found_rad; }
int ta_profile_passes_offset(const ta_profile *p, double *dy_m, double *dz_m)
{
    *dy_m = p->passes_offset_m[0];
    *dz_m = p->passes_offset_m[1];
    return p->passes_registered;
}

void ta_profile_point(const ta_profile *p, size_t i, double *y_m, double *z_m)
{
    *y_m = p->y[i];
    *z_m = p->z[i];
}

void ta_profile_smoothed_point(const ta_profile *p, size_t i, double *y_m, double *z_m)
{
    TA_ASSERT(i < p->n);
    *y_m = p->gy[i];
    *z_m = p->gz[i];
}

double ta_profile_station_near(const ta_profile *p, double y_m, double z_m)
{
    return nearest_t(p, y_m, z_m) - p->curve.t_origin;
}

ta_status ta_profile_surface(const ta_profile *p, double turn_radius_m, double slope_rad, ta_surface *s,
                             char *msg, size_t msg_len)
{
    double params[TA_SHAPE_MAX_PARAMS] = {0};
    params[TA_SW_TURN_RADIUS] = turn_radius_m;
    params[TA_SW_FILLET_RADIUS] = p->fit.fillet_radius_m;
    params[TA_SW_SLOPE] = slope_rad;
    params[TA_SW_ENTRY_POINT] = 0.0;
    return ta_surface_build(&ta_shape_swept, &p->curve, params, s, msg, msg_len);
}
