/*
 * torus.c - the toroidal fillet of a turn with a level floor (doc/physics.md section 2).
 *
 *   rho(v) = R - r sin v
 *   r(u,v) = ( rho sin u,  rho cos u - R,  r (1 - cos v) )
 *
 * The tube's cross-section circle is centred at distance R from the turn axis and
 * height r: the floor z = 0 is tangent at v = 0 and the inside wall (the cylinder
 * of radius R - r) at v = pi/2.  Note r_vv: the paper prints its x and y signs
 * wrong; tube_frame.h uses d(r_v)/dv, checked against finite differences in
 * tests/test_geometry.c.
 */
#include <math.h>

#include "ta_surface.h"
#include "tube_frame.h"

static void torus_eval(const ta_surface *s, double u, double v, ta_surface_frame *f)
{
    ta_tube_frame(s->turn_radius_m, s->fillet_radius_m, u, v, f);
}

void ta_surface_torus(ta_surface *s, double turn_radius_m, double fillet_radius_m)
{
    s->name = "torus";
    s->turn_radius_m = turn_radius_m;
    s->fillet_radius_m = fillet_radius_m;
    s->slope_rad = 0.0;
    s->v_top_rad = M_PI / 2.0;
    s->length_scale_m = fillet_radius_m;
    s->has_v_end = 0;
    s->v_end = 0.0;
    s->eval = torus_eval;
    s->floor_eval = NULL;
    s->latitude = NULL;
    /* a surface filled directly is still a quarter circle with its vector */
    s->shape = &ta_shape_quarter_circle;
    s->shape_data = NULL;
    s->params[TA_QC_TURN_RADIUS] = turn_radius_m;
    s->params[TA_QC_FILLET_RADIUS] = fillet_radius_m;
    s->params[TA_QC_SLOPE] = 0.0;
    s->params[3] = 0.0;
}
