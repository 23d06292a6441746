/*
 * tube_frame.h - the frame shared by the fillet surfaces built from a circular
 * tube of radius r round a circle of radius R about the turn axis (torus,
 * helical tube).  Internal to src/geometry/.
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

#endif
