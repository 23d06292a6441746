/*
 * tube_frame.h - the frame shared by the fillet surfaces built from a circular
 * tube of radius r round a circle of radius R about the turn axis (torus,
 * helical tube), and the frame helpers every surface of src/geometry/ uses.
 * Internal to src/geometry/.
 */
#ifndef TA_TUBE_FRAME_H
#define TA_TUBE_FRAME_H

#include <math.h>

#include "ta_surface.h"

/* The torus frame (doc/physics.md section 2):
 *   rho(v) = R - r sin v
 *   r(u,v) = ( rho sin u,  rho cos u - R,  r (1 - cos v) )
 * with the corrected r_vv = d(r_v)/dv and the closed-form unit normal. */
static inline void ta_tube_frame(double R, double r, double u, double v, ta_surface_frame *f)
{
    const double su = sin(u), cu = cos(u), sv = sin(v), cv = cos(v);
    const double rho = R - r * sv;

    f->r[0] = rho * su;
    f->r[1] = rho * cu - R;
    f->r[2] = r * (1.0 - cv);

    f->r_u[0] = rho * cu;
    f->r_u[1] = -rho * su;
    f->r_u[2] = 0.0;

    f->r_v[0] = -r * cv * su;
    f->r_v[1] = -r * cv * cu;
    f->r_v[2] = r * sv;

    f->r_uu[0] = -rho * su;
    f->r_uu[1] = -rho * cu;
    f->r_uu[2] = 0.0;

    f->r_uv[0] = -r * cv * cu;
    f->r_uv[1] = r * cv * su;
    f->r_uv[2] = 0.0;

    f->r_vv[0] = r * sv * su;
    f->r_vv[1] = r * sv * cu;
    f->r_vv[2] = r * cv;

    f->n[0] = sv * su;
    f->n[1] = sv * cu;
    f->n[2] = cv;
}

/* n = -(r_u x r_v) / |r_u x r_v|: the unit normal that points into the track (the
 * paper's eq. for n), for a surface whose normal has no closed form.  On the torus
 * it is exactly the closed-form normal of surface_tube_frame. */
static inline void surface_normal_from_tangents(ta_surface_frame *f)
{
    const double c0 = f->r_u[1] * f->r_v[2] - f->r_u[2] * f->r_v[1];
    const double c1 = f->r_u[2] * f->r_v[0] - f->r_u[0] * f->r_v[2];
    const double c2 = f->r_u[0] * f->r_v[1] - f->r_u[1] * f->r_v[0];
    const double len = sqrt(c0 * c0 + c1 * c1 + c2 * c2);
    f->n[0] = -c0 / len;
    f->n[1] = -c1 / len;
    f->n[2] = -c2 / len;
}

/* Fill a quarter-circle surface (torus or helical tube) with its parameter vector:
 * a surface filled directly is still a quarter circle (ta_shape_quarter_circle). */
static inline void quarter_circle_fill(ta_surface *s, const char *name, double turn_radius_m,
                                       double fillet_radius_m, double slope_rad,
                                       void (*eval)(const ta_surface *, double, double,
                                                    ta_surface_frame *))
{
    s->name = name;
    s->turn_radius_m = turn_radius_m;
    s->fillet_radius_m = fillet_radius_m;
    s->slope_rad = slope_rad;
    s->v_top_rad = M_PI / 2.0;
    s->length_scale_m = fillet_radius_m;
    s->has_v_end = 0;
    s->v_end = 0.0;
    s->eval = eval;
    s->floor_eval = NULL;
    s->latitude = NULL;
    s->shape = &ta_shape_quarter_circle;
    s->shape_data = NULL;
    s->params[TA_QC_TURN_RADIUS] = turn_radius_m;
    s->params[TA_QC_FILLET_RADIUS] = fillet_radius_m;
    s->params[TA_QC_SLOPE] = slope_rad;
    s->params[3] = 0.0;
}

#endif
