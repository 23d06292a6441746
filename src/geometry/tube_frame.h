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

/* The two evaluators of the quarter-circle shape (its constructors and its
 * descriptor are shape.c's): the torus on a level floor (torus.c) and the
 * helical tube on a slope (helical_tube.c). */
void ta_torus_eval(const ta_surface *s, double u, double v, ta_surface_frame *f);
void ta_helical_tube_eval(const ta_surface *s, double u, double v, ta_surface_frame *f);
void ta_torus_meridian(const ta_surface *s, double v, double m[6]); /* the torus's (ta_surface.meridian) */

#endif
