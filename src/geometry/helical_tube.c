/*
 * helical_tube.c - the fillet on a floor that falls along the track (doc/physics.md
 * section 5).  The torus cross-section is swept helically down the turn axis:
 *
 *   z(u,v) = r (1 - cos v) - p u,   p = R tan(beta)
 *
 * so r_u gains a z-component -p; all second derivatives are those of the torus.
 * The first fundamental matrix is no longer diagonal (r_u . r_v = -p r sin v), and
 * the normal is computed from the cross product rather than in closed form.
 * The evaluator only: ta_surface_helical_tube, which fills a surface with it,
 * is the quarter-circle shape's (shape.c).
 */
#include <math.h>

#include "ta_surface.h"
#include "tube_frame.h"

void ta_helical_tube_eval(const ta_surface *s, double u, double v, ta_surface_frame *f)
{
    const double p = s->derived[0]; /* R tan(beta), from its fill (shape.c): tan was 4% of a sloped audit */
    ta_tube_frame(s->turn_radius_m, s->fillet_radius_m, u, v, f);
    f->r[2] -= p * u;
    f->r_u[2] = -p;

    surface_normal_from_tangents(f); /* at p = 0 exactly the torus normal */
}
