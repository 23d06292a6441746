/*
 * closed_form.c - the level-floor fast path and test oracle (doc/physics.md section 4).
 *
 * With no friction and beta = 0, energy and the angular momentum L = rho^2 u'
 * about the turn axis are conserved, so the contact phase reduces to v alone:
 *
 *   r^2 v'^2 = F(v) = s0^2 - 2 g r (1 - cos v) - L^2 / rho^2,   L = R s0 cos(gamma)
 *   N/m      = -sin v L^2 / rho^3 + F(v) / r + g cos v
 *
 * The release latitude is the first v in (0, pi/2] where N = 0 (contact lost)
 * or F = 0 (turning point: back to the floor), else pi/2; then the vertical
 * launch speed is z' = sin v sqrt(F(v)).  Roots are bracketed by a fine scan
 * and bisected to machine precision: slow compared with one formula, but it
 * needs no integrator, which is the point of an independent check.
 */
#include <math.h>
#include <string.h>

#include "ta_sim.h"

typedef struct {
    double R, r, s0, L, g;
} reduced;

static double F_of(const reduced *p, double v)
{
    double rho = p->R - p->r * sin(v);
    return p->s0 * p->s0 - 2.0 * p->g * p->r * (1.0 - cos(v)) - p->L * p->L / (rho * rho);
}

static double N_of(const reduced *p, double v)
{
    double rho = p->R - p->r * sin(v);
    return -sin(v) * p->L * p->L / (rho * rho * rho) + F_of(p, v) / p->r + p->g * cos(v);
}

static double bisect(const reduced *p, double (*fn)(const reduced *, double), double a, double b)
{
    double fa = fn(p, a);
    for (int i = 0; i < 200 && b - a > 0.0; i++) {
        double mid = 0.5 * (a + b);
        if (mid <= a || mid >= b)
            break;
        double fm = fn(p, mid);
        if ((fm > 0.0) == (fa > 0.0)) {
            a = mid;
            fa = fm;
        } else {
            b = mid;
        }
    }
    return 0.5 * (a + b);
}

ta_status ta_closed_form_torus(double turn_radius_m, double fillet_radius_m, double speed_mps,
                               double entry_angle_rad, double gravity_mps2, double com_fraction,
                               ta_sim_result *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    if (!(fillet_radius_m > 0.0 && fillet_radius_m < turn_radius_m && speed_mps > 0.0 &&
          entry_angle_rad > 0.0 && entry_angle_rad < M_PI / 2.0 && gravity_mps2 > 0.0))
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "the closed form needs 0 < fillet radius < turn radius, speed > 0, an entry angle in "
                       "(0, pi/2) and g > 0 (got r %g m, R %g m, %g m/s, %g rad, g %g)",
                       fillet_radius_m, turn_radius_m, speed_mps, entry_angle_rad, gravity_mps2);
    reduced p = {turn_radius_m, fillet_radius_m, speed_mps,
                 turn_radius_m * speed_mps * cos(entry_angle_rad), gravity_mps2};

    const int n = 20000;
    const double top = M_PI / 2.0;
    double v_release = top;
    ta_event event = TA_EVENT_TOP_OF_FILLET;
    for (int i = 1; i <= n; i++) {
        double a = top * (i - 1) / n, b = top * i / n;
        if (F_of(&p, b) <= 0.0) {
            double vf = bisect(&p, F_of, a, b);
            /* N may vanish first inside the same interval */
            if (N_of(&p, b) <= 0.0 && N_of(&p, a) > 0.0) {
                double vn = bisect(&p, N_of, a, b);
                if (vn < vf) {
                    v_release = vn;
                    event = TA_EVENT_CONTACT_LOST;
                    break;
                }
            }
            v_release = vf;
            event = TA_EVENT_RETURNED_TO_FLOOR;
            break;
        }
        if (N_of(&p, b) <= 0.0) {
            v_release = bisect(&p, N_of, a, b);
            event = TA_EVENT_CONTACT_LOST;
            break;
        }
    }

    out->event = event;
    out->release_latitude_rad = v_release;
    if (event == TA_EVENT_RETURNED_TO_FLOOR)
        return TA_OK;
    double Fv = fmax(F_of(&p, v_release), 0.0);
    out->release_height_m = fillet_radius_m * (1.0 - cos(v_release));
    out->launch_vertical_speed_mps = sin(v_release) * sqrt(Fv);
    out->com_vertical_speed_mps = com_fraction * out->launch_vertical_speed_mps;
    double rise = fmax(out->com_vertical_speed_mps, 0.0);
    out->zenith_height_m = out->release_height_m + rise * rise / (2.0 * gravity_mps2);
    out->time_to_zenith_s = rise / gravity_mps2;
    return TA_OK;
}
