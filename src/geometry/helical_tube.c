/*
 * helical_tube.c - the fillet on a floor that falls along the track (doc/physics.md
 * section 5).  The torus cross-section is swept helically down the turn axis:
 *
 *   z(u,v) = r (1 - cos v) - p u,   p = R tan(beta)
 *
 * so r_u gains a z-component -p; all second derivatives are those of the torus.
 * The first fundamental matrix is no longer diagonal (r_u . r_v = -p r sin v), and
 * the normal is computed from the cross product rather than in closed form.
 */
#include <math.h>

#include "ta_surface.h"
#include "tube_frame.h"

static void helical_eval(const ta_surface *s, double u, double v, ta_surface_frame *f)
{
    const double p = s->turn_radius_m * tan(s->slope_rad);
    ta_tube_frame(s->turn_radius_m, s->fillet_radius_m, u, v, f);
    f->r[2] -= p * u;
    f->r_u[2] = -p;

    /* n = -(r_u x r_v) / |r_u x r_v|: the sign that points into the track, as in
     * the paper's eq. for n; at p = 0 this is exactly the torus normal. */
    double c0 = f->r_u[1] * f->r_v[2] - f->r_u[2] * f->r_v[1];
    double c1 = f->r_u[2] * f->r_v[0] - f->r_u[0] * f->r_v[2];
    double c2 = f->r_u[0] * f->r_v[1] - f->r_u[1] * f->r_v[0];
    double len = sqrt(c0 * c0 + c1 * c1 + c2 * c2);
    f->n[0] = -c0 / len;
    f->n[1] = -c1 / len;
    f->n[2] = -c2 / len;
}

void ta_surface_helical_tube(ta_surface *s, double turn_radius_m, double fillet_radius_m,
                             double slope_rad)
{
    s->name = "helical_tube";
    s->turn_radius_m = turn_radius_m;
    s->fillet_radius_m = fillet_radius_m;
    s->slope_rad = slope_rad;
    s->v_top_rad = M_PI / 2.0;
    s->length_scale_m = fillet_radius_m;
    s->has_v_end = 0;
    s->v_end = 0.0;
    s->eval = helical_eval;
    s->floor_eval = NULL;
    s->latitude = NULL;
    /* a surface filled directly is still a quarter circle with its vector */
    s->shape = &ta_shape_quarter_circle;
    s->shape_data = NULL;
    s->params[TA_QC_TURN_RADIUS] = turn_radius_m;
    s->params[TA_QC_FILLET_RADIUS] = fillet_radius_m;
    s->params[TA_QC_SLOPE] = slope_rad;
    s->params[3] = 0.0;
}
