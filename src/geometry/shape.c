/*
 * shape.c - a section's surface from a shape descriptor and a parameter vector
 * (ta_surface.h), and the quarter-circle shape: the paper's fillet, a torus on
 * a level floor and a helical tube on a slope.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "ta_model.h"
#include "ta_surface.h"
#include "tube_frame.h"

ta_status ta_surface_build(const ta_shape *shape, const void *data, const double *params, ta_surface *s,
                           char *msg, size_t msg_len)
{
    memset(s, 0, sizeof *s);
    for (int i = 0; i < shape->n_params; i++)
        if (!isfinite(params[i]))
            return ta_fail(msg, msg_len, TA_ERR_INPUT, "%s must be a finite number (got %g)",
                           shape->params[i].name, params[i]);
    ta_status st = shape->build(data, params, s, msg, msg_len);
    if (st != TA_OK)
        return st;
    s->shape = shape;
    s->shape_data = data;
    memcpy(s->params, params, (size_t)shape->n_params * sizeof *params);
    return TA_OK;
}

void ta_surface_floor(const ta_surface *s, double u, ta_surface_frame *f)
{
    if (s->floor_eval)
        s->floor_eval(s, u, f);
    else
        s->eval(s, u, 0.0, f);
}

ta_status ta_surface_with_param(const ta_surface *base, int i, double value, ta_surface *out, char *msg,
                                size_t msg_len)
{
    if (!base->shape || i < 0 || i >= base->shape->n_params)
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "surface '%s' has no parameter %d", base->name, i);
    double p[TA_SHAPE_MAX_PARAMS];
    memcpy(p, base->params, sizeof p);
    p[i] = value;
    return ta_surface_build(base->shape, base->shape_data, p, out, msg, msg_len);
}

const ta_shape_param ta_shape_params[TA_SHAPE_MAX_PARAMS] = {
    [TA_PARAM_TURN_RADIUS] = {"turn_radius", "R", "m", 2, 0.0, 0},
    [TA_PARAM_FILLET_RADIUS] = {"fillet_radius", "r", "m", 3, 0.0, 0},
    [TA_PARAM_SLOPE] = {"slope", "slope", "rad", 3, 1e-3, 1},
    [TA_PARAM_ENTRY_POINT] = {"entry_point", "O", "m", 4, 5e-4, 1},
};

int ta_shape_param_index(const ta_shape *shape, const char *name)
{
    for (int i = 0; i < shape->n_params; i++)
        if (strcmp(shape->params[i].name, name) == 0)
            return i;
    return -1;
}

/* ----------------------------------------------------- the quarter circle */

/* Fill a quarter-circle surface (torus or helical tube) with its parameter vector:
 * a surface filled directly is still a quarter circle (ta_shape_quarter_circle). */
static void quarter_circle_fill(ta_surface *s, const char *name, double turn_radius_m,
                                double fillet_radius_m, double slope_rad,
                                void (*eval)(const ta_surface *, double, double, ta_surface_frame *))
{
    s->name = name;
    s->turn_radius_m = turn_radius_m;
    s->fillet_radius_m = fillet_radius_m;
    s->slope_rad = slope_rad;
    s->v_top_rad = M_PI / 2.0;
    s->length_scale_m = fillet_radius_m;
    s->detail_m = 0.0;
    s->has_v_end = 0;
    s->v_end = 0.0;
    s->revolution = slope_rad == 0.0;
    s->meridian = s->revolution ? ta_torus_meridian : NULL;
    s->eval = eval;
    s->floor_eval = NULL;
    s->latitude = NULL;
    s->shape = &ta_shape_quarter_circle;
    s->shape_data = NULL;
    s->params[TA_PARAM_TURN_RADIUS] = turn_radius_m;
    s->params[TA_PARAM_FILLET_RADIUS] = fillet_radius_m;
    s->params[TA_PARAM_SLOPE] = slope_rad;
    s->params[3] = 0.0;
    s->derived[0] = turn_radius_m * tan(slope_rad); /* the helix's pitch p, once (ta_helical_tube_eval) */
}

void ta_surface_torus(ta_surface *s, double turn_radius_m, double fillet_radius_m)
{
    quarter_circle_fill(s, "torus", turn_radius_m, fillet_radius_m, 0.0, ta_torus_eval);
}

void ta_surface_helical_tube(ta_surface *s, double turn_radius_m, double fillet_radius_m, double slope_rad)
{
    quarter_circle_fill(s, "helical_tube", turn_radius_m, fillet_radius_m, slope_rad, ta_helical_tube_eval);
}

/* A torus on a level floor, a helical tube on a slope. */
void ta_surface_for_slope(ta_surface *s, double turn_radius_m, double fillet_radius_m, double slope_rad)
{
    if (slope_rad == 0.0)
        ta_surface_torus(s, turn_radius_m, fillet_radius_m);
    else
        ta_surface_helical_tube(s, turn_radius_m, fillet_radius_m, slope_rad);
}

static ta_status qc_build(const void *data, const double *p, ta_surface *s, char *msg, size_t len)
{
    (void)data;
    const double R = p[TA_PARAM_TURN_RADIUS], r = p[TA_PARAM_FILLET_RADIUS], beta = p[TA_PARAM_SLOPE];
    if (!(R > 0.0))
        return ta_fail(msg, len, TA_ERR_INPUT, "turn radius must be a finite number > 0 m (got %g)", R);
    if (!(r > 0.0 && r < R))
        return ta_fail(msg, len, TA_ERR_INPUT,
                       "fillet radius must be > 0 m and smaller than the turn radius %g m (got %g)", R, r);
    if (!(fabs(beta) < 1.0))
        return ta_fail(msg, len, TA_ERR_INPUT, "slope must be a finite number within (-1, 1) rad (got %g)", beta);
    ta_surface_for_slope(s, R, r, beta);
    return TA_OK;
}

/* The tolerance box stays physical: a fillet of at least TA_MIN_FILLET_RADIUS_M
 * (the model's smallest meaningful radius), at most half the smallest turn
 * radius in the box. */
static void qc_clamp_box(const void *data, double *lo, double *hi)
{
    (void)data;
    lo[TA_PARAM_FILLET_RADIUS] = fmax(lo[TA_PARAM_FILLET_RADIUS], TA_MIN_FILLET_RADIUS_M);
    hi[TA_PARAM_FILLET_RADIUS] = fmin(hi[TA_PARAM_FILLET_RADIUS], 0.5 * lo[TA_PARAM_TURN_RADIUS]);
}

/* Moving R or r by a quarter of R - r keeps the fillet inside its turn. */
static double qc_max_step(const void *data, const double *p, int i)
{
    (void)data;
    if (i == TA_PARAM_TURN_RADIUS || i == TA_PARAM_FILLET_RADIUS)
        return 0.25 * (p[TA_PARAM_TURN_RADIUS] - p[TA_PARAM_FILLET_RADIUS]);
    return HUGE_VAL;
}

const ta_shape ta_shape_quarter_circle = {
    "quarter_circle",
    3,
    ta_shape_params,
    qc_build,
    qc_clamp_box,
    qc_max_step,
    0.0, /* the engine's tolerances are measured on this shape (ta_sim_settings_for_accuracy) */
};
