/*
 * figures.c - the data of a section's figures (see ta_report.h).
 *
 * Everything here is simulation and geometry; the writers only draw it.  The
 * input is rebuilt from the finding the way audit.c builds it (surface for the
 * slope, audit speed, the rules' friction and centre-of-mass fraction), and the
 * history run at the worst angle must give back the audit's worst zenith
 * height to FIG_AGREE_M: if the two ever diverge the figures would show a
 * different case from the verdict, so that is an error, not a silent mismatch.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ta_report.h"
#include "ta_search.h"

#define FIG_AGREE_M 1e-6 /* history run vs the audit's worst zenith height */

/* ------------------------------------------------------------ helpers */

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void input_of(const ta_rules *rules, const ta_finding *f, ta_sim_input *in)
{
    ta_audit_section_input(f->section, rules, f->speed_mps, in);
}

/* Height above the floor and distance across from the toe, both measured in
 * the floor's frame at the point's own longitude: works for any ta_surface. */
static void floor_coordinates(const ta_surface *s, double u, double v, double *height, double *across)
{
    ta_surface_frame at, toe;
    s->eval(s, u, v, &at);
    ta_surface_floor(s, u, &toe);
    double d[3] = {at.r[0] - toe.r[0], at.r[1] - toe.r[1], at.r[2] - toe.r[2]};
    double t_len = sqrt(dot3(toe.r_u, toe.r_u));
    double t[3] = {toe.r_u[0] / t_len, toe.r_u[1] / t_len, toe.r_u[2] / t_len};
    double h = dot3(d, toe.n), a = dot3(d, t);
    double rest[3];
    for (int i = 0; i < 3; i++)
        rest[i] = d[i] - h * toe.n[i] - a * t[i];
    *height = h;
    *across = sqrt(dot3(rest, rest));
}

/* Speed along the floor normal at each sample: the world velocity
 * r_u u' + r_v v' on the floor normal at the sample's longitude, with u', v'
 * from second-order differences of the evenly spaced samples.  The dense
 * output is accurate to the solver tolerance, so the error is that of the
 * differences, O(dt^2) relative.  The last sample (the release instant, at an
 * arbitrary distance from the one before) is left out of the stencils: its
 * value is the engine's exact launch speed, set by the caller. */
static double deriv(const double *t, const double *q, size_t n, size_t i)
{
    if (n < 2)
        return 0.0;
    size_t a = i == 0 ? 0 : i == n - 1 ? n - 3 : i - 1;
    if (n == 2)
        return (q[1] - q[0]) / (t[1] - t[0]);
    /* derivative at t[i] of the parabola through a, a+1, a+2 */
    double t0 = t[a], t1 = t[a + 1], t2 = t[a + 2], x = t[i];
    double l0 = (2 * x - t1 - t2) / ((t0 - t1) * (t0 - t2));
    double l1 = (2 * x - t0 - t2) / ((t1 - t0) * (t1 - t2));
    double l2 = (2 * x - t0 - t1) / ((t2 - t0) * (t2 - t1));
    return l0 * q[a] + l1 * q[a + 1] + l2 * q[a + 2];
}

static void normal_speeds(const ta_surface *s, const ta_sim_sample *smp, size_t n, double *out)
{
    double *t = malloc((n ? n : 1) * 3 * sizeof *t);
    if (!t) {
        for (size_t i = 0; i < n; i++)
            out[i] = smp[i].vertical_speed_mps; /* out of memory: the level-floor value */
        return;
    }
    double *u = t + n, *v = u + n;
    for (size_t i = 0; i < n; i++) {
        t[i] = smp[i].t_s;
        u[i] = smp[i].u_rad;
        v[i] = smp[i].v_rad;
    }
    size_t even = n > 3 ? n - 1 : n;
    for (size_t i = 0; i < n; i++) {
        size_t j = i < even ? i : even - 1;
        double up = deriv(t, u, even, j), vp = deriv(t, v, even, j);
        ta_surface_frame at, toe;
        s->eval(s, u[i], v[i], &at);
        ta_surface_floor(s, u[i], &toe);
        double vel[3];
        for (int k = 0; k < 3; k++)
            vel[k] = at.r_u[k] * up + at.r_v[k] * vp;
        out[i] = dot3(vel, toe.n);
    }
    free(t);
}

/* ---------------------------------------------------- contact history */

static ta_status history(ta_sim *sim, const ta_sim_input *base, const ta_finding *f, ta_section_figures *out,
                         char *msg, size_t len)
{
    ta_sim_input in = *base;
    in.entry_angle_rad = f->worst_angle_deg * M_PI / 180.0;
    out->history_angle_deg = f->worst_angle_deg;
    double dt = f->worst.contact_time_s / TA_FIG_HISTORY_SAMPLES;
    ta_sample_list b = {0};
    ta_status st = ta_sim_run(sim, &in, &out->history, dt, ta_sample_list_keep, &b);
    if (st != TA_OK || b.oom) {
        ta_sample_list_free(&b);
        if (b.oom)
            return ta_fail(msg, len, TA_ERR_NOMEM, "figures: out of memory for the contact history");
        return ta_fail(msg, len, TA_ERR_NUMERIC, "figures: simulation failed at entry angle %.6g deg: %s",
                       f->worst_angle_deg, ta_sim_error(sim));
    }
    if (fabs(out->history.zenith_height_m - f->worst_zenith_height_m) > FIG_AGREE_M) {
        ta_sample_list_free(&b);
        return ta_fail(msg, len, TA_ERR_NUMERIC,
                       "figures: the contact history gives h_z %.9g m at %.6g deg, the audit %.9g m "
                       "(the figure input differs from the audit's)", out->history.zenith_height_m,
                       f->worst_angle_deg, f->worst_zenith_height_m);
    }
    size_t n = b.count;
    double **cols[] = {&out->time_ms, &out->normal_force_kN, &out->vertical_speed_mps, &out->normal_speed_mps,
                       &out->along_m, &out->height_m, &out->across_m};
    for (size_t c = 0; c < sizeof cols / sizeof cols[0]; c++) {
        *cols[c] = malloc((n ? n : 1) * sizeof(double));
        if (!*cols[c]) {
            ta_sample_list_free(&b);
            /* the caller frees what was allocated */
            return ta_fail(msg, len, TA_ERR_NOMEM, "figures: out of memory for the contact history");
        }
    }
    for (size_t i = 0; i < n; i++) {
        const ta_sim_sample *s = &b.items[i];
        out->time_ms[i] = 1e3 * s->t_s;
        out->normal_force_kN[i] = 1e-3 * s->normal_force_N;
        out->vertical_speed_mps[i] = s->vertical_speed_mps;
        out->along_m[i] = s->x_m;
        floor_coordinates(&in.surface, s->u_rad, s->v_rad, &out->height_m[i], &out->across_m[i]);
    }
    normal_speeds(&in.surface, b.items, n, out->normal_speed_mps);
    if (n > 0)
        out->normal_speed_mps[n - 1] = out->history.launch_vertical_speed_mps;
    out->n_samples = n;
    out->release_v = n > 0 ? b.items[n - 1].v_rad : 0.0;
    ta_sample_list_free(&b);
    double unused;
    floor_coordinates(&in.surface, 0.0, in.surface.v_top_rad, &out->fillet_height_m, &unused);
    out->weight_kN = 1e-3 * in.mass_kg * in.gravity_mps2;
    return TA_OK;
}

/* ------------------------------------------------------------- profile */

/* The measured cross-section for the report: points, the spline over its
 * whole range, the fit (floor line from the first point's y to the toe, the
 * arc, the wall line from the top to the last point's z), and the release
 * point on the spline at the history run's last latitude. */
static ta_status profile_data(const ta_profile *p, double release_v, ta_section_figures *out, char *msg, size_t len)
{
    const ta_profile_fit *fit = ta_profile_get_fit(p);
    const ta_section_curve *c = ta_profile_curve(p);
    size_t n = ta_profile_n_points(p), m = TA_FIG_CURVE_POINTS;
    double *mem = malloc((2 * n + 4 * m) * sizeof *mem);
    if (!mem)
        return ta_fail(msg, len, TA_ERR_NOMEM, "figures: out of memory for the profile");
    out->profile_y_m = mem;
    out->profile_z_m = mem + n;
    out->curve_y_m = mem + 2 * n;
    out->curve_z_m = out->curve_y_m + m;
    out->circle_y_m = out->curve_z_m + m;
    out->circle_z_m = out->circle_y_m + m;
    /* the window: the fillet with a little floor and wall either side (a
     * metre of wall would shrink the fillet to a corner of the plot) */
    const double r = fit->fillet_radius_m;
    const double y_lo = fit->toe_y_m - 3.0 * r, z_hi = fit->top_z_m + 1.5 * r;
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        double y, z;
        ta_profile_point(p, i, &y, &z);
        if (y >= y_lo && z <= z_hi) {
            out->profile_y_m[k] = y;
            out->profile_z_m[k++] = z;
        }
    }
    out->n_profile_points = k;
    double yz[6];
    k = 0;
    for (size_t i = 0; i < m; i++) {
        double t = c->t_end * (double)i / (double)(m - 1);
        c->eval(c->ctx, t, yz);
        if (yz[0] >= y_lo && yz[3] <= z_hi) {
            out->curve_y_m[k] = yz[0];
            out->curve_z_m[k++] = yz[3];
        }
    }
    out->n_curve = k;
    /* the fit: a quarter of the samples on each line, half on the arc */
    size_t q = m / 4, arc = m - 2 * q;
    double y0 = y_lo, z1 = z_hi;
    for (size_t i = 0; i < q; i++) {
        double a = (double)i / (double)(q - 1);
        double y = y0 + a * (fit->toe_y_m - y0);
        out->circle_y_m[i] = y;
        out->circle_z_m[i] = fit->toe_z_m + (y - fit->toe_y_m) * tan(fit->floor_cross_slope_rad);
    }
    double a0 = atan2(fit->toe_z_m - fit->centre_z_m, fit->toe_y_m - fit->centre_y_m);
    double a1 = atan2(fit->top_z_m - fit->centre_z_m, fit->top_y_m - fit->centre_y_m);
    if (a1 < a0)
        a1 += 2.0 * M_PI;
    for (size_t i = 0; i < arc; i++) {
        double a = a0 + (a1 - a0) * (double)i / (double)(arc - 1);
        out->circle_y_m[q + i] = fit->centre_y_m + fit->fillet_radius_m * cos(a);
        out->circle_z_m[q + i] = fit->centre_z_m + fit->fillet_radius_m * sin(a);
    }
    for (size_t i = 0; i < q; i++) {
        double a = (double)i / (double)(q - 1);
        double z = fit->top_z_m + a * (fmax(z1, fit->top_z_m) - fit->top_z_m);
        out->circle_y_m[q + arc + i] = fit->top_y_m + (z - fit->top_z_m) * tan(fit->wall_lean_rad);
        out->circle_z_m[q + arc + i] = z;
    }
    c->eval(c->ctx, c->t_origin + release_v, yz);
    out->release_y_m = yz[0];
    out->release_z_m = yz[3];
    out->fit_radius_m = fit->fillet_radius_m;
    out->fit_radius_stderr_m = fit->fillet_radius_stderr_m;
    out->has_profile = true;
    return TA_OK;
}

/* ------------------------------------------------------------- public */

ta_status ta_section_figures_compute(ta_sim *sim, const ta_rules *rules, const ta_finding *f,
                                     ta_section_figures *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    const ta_section *s = f->section;
    out->exit_wall_height_m = f->exit_wall_height_m;
    out->required_wall_over_tolerances_m =
        f->worst_case.computed ? f->exit_wall_height_m - f->worst_case.margin_m : f->required_wall_height_m;
    if (ta_section_is_square_corner(s, rules) || (f->flags & TA_FLAG_NOT_REACHED))
        return TA_OK; /* square corner, or no ride meets the wall: no launch, no figures */
    out->available = true;

    ta_sim_input in;
    input_of(rules, f, &in);
    /* the angles the audit tested: the rules' envelope, or the computed entry angle */
    out->envelope_min_deg = f->angle_lo_deg;
    out->envelope_max_deg = f->angle_hi_deg;
    out->threshold_m = f->exit_wall_height_m - rules->margin_m;
    out->has_critical = f->has_critical;
    out->critical_angle_deg = f->critical_angle_deg;
    out->worst.angle_deg = f->worst_angle_deg;
    out->worst.zenith_height_m = f->worst_zenith_height_m;
    out->worst.event = f->worst.event;
    double top = f->angle_hi_deg;
    if (f->has_critical && f->critical_angle_deg + TA_FIG_PAST_CRITICAL_DEG > top)
        top = f->critical_angle_deg + TA_FIG_PAST_CRITICAL_DEG;
    out->sweep_max_deg = top;

    out->sweep = calloc(TA_FIG_SWEEP_POINTS, sizeof *out->sweep);
    if (!out->sweep) {
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "figures: out of memory for the sweep");
    }
    ta_status st = TA_OK;
    /* gamma = 0 runs along the floor: no launch, h_z = 0 (the engine takes gamma > 0) */
    out->sweep[0].event = TA_EVENT_RETURNED_TO_FLOOR;
    out->n_sweep = 1;
    /* the sweep and the reference angle: independent, one batch */
    double angles[TA_FIG_SWEEP_POINTS];
    ta_sim_result res[TA_FIG_SWEEP_POINTS];
    size_t n = 0;
    for (size_t i = 1; i < TA_FIG_SWEEP_POINTS; i++)
        angles[n++] = top * (double)i / (TA_FIG_SWEEP_POINTS - 1);
    out->has_reference = TA_FIG_REFERENCE_ANGLE_DEG <= top;
    if (out->has_reference)
        angles[n++] = TA_FIG_REFERENCE_ANGLE_DEG;
    size_t bad = 0;
    st = ta_zenith_batch(sim, &in, angles, n, res, &bad);
    if (st != TA_OK) {
        ta_fail(msg, msg_len, st, "figures: simulation failed at entry angle %.6g deg: %s", angles[bad],
                ta_sim_error(sim));
    } else {
        for (size_t i = 0; i < n; i++) {
            ta_fig_point *p = i + 1 < TA_FIG_SWEEP_POINTS ? &out->sweep[i + 1] : &out->reference;
            p->angle_deg = angles[i];
            p->zenith_height_m = res[i].zenith_height_m;
            p->event = res[i].event;
        }
        out->n_sweep = TA_FIG_SWEEP_POINTS;
    }
    if (st == TA_OK)
        st = history(sim, &in, f, out, msg, msg_len);
    if (st == TA_OK && s->profile)
        st = profile_data(s->profile, out->release_v, out, msg, msg_len);
    if (st != TA_OK)
        ta_section_figures_free(out);
    return st;
}

void ta_section_figures_free(ta_section_figures *fig)
{
    free(fig->sweep);
    free(fig->time_ms);
    free(fig->normal_force_kN);
    free(fig->vertical_speed_mps);
    free(fig->normal_speed_mps);
    free(fig->along_m);
    free(fig->height_m);
    free(fig->across_m);
    free(fig->profile_y_m); /* one block with the other profile arrays */
    memset(fig, 0, sizeof *fig);
}
