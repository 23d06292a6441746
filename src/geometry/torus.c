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
 * tests/test_geometry.c.  The evaluator only: ta_surface_torus, which fills a
 * surface with it, is the quarter-circle shape's (shape.c).
 */
#include <math.h>

#include "ta_surface.h"
#include "tube_frame.h"

void ta_torus_eval(const ta_surface *s, double u, double v, ta_surface_frame *f)
{
    ta_tube_frame(s->turn_radius_m, s->fillet_radius_m, u, v, f);
}

/* rho = R - r sin v, z = r (1 - cos v): ta_tube_frame at u = 0 */
void ta_torus_meridian(const ta_surface *s, double v, double m[6])
{
    const double r = s->fillet_radius_m, sv = sin(v), cv = cos(v);
    m[0] = s->turn_radius_m - r * sv;
    m[1] = -r * cv;
    m[2] = r * sv;
    m[3] = r * (1.0 - cv);
    m[4] = r * sv;
    m[5] = r * cv;
}
