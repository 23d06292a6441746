/*
 * level_floor.h - the contact phase on a level floor without integrating
 * (doc/physics.md sections 4 and 8; src/dynamics/level_floor.c).
 *
 * Private to src/dynamics: sim.c routes a contact here when it holds
 * (ta_level_floor_applies) and builds the result from the release state.
 */
#ifndef TA_LEVEL_FLOOR_H
#define TA_LEVEL_FLOOR_H

#include <stddef.h>

#include "ta_sim.h"

/* The release: the event, the contact time and the state the ODE would have
 * there, y = (u, v, u', v', path length), and the surface evaluations used. */
typedef struct {
    ta_event event;
    double t_s;
    double y[5];
    long evals;
} ta_level_floor_release;

/* Non-zero when the reduction is exact for in: a surface of revolution
 * about the turn axis (ta_surface.revolution) and no friction. */
int ta_level_floor_applies(const ta_sim_input *in);

/* Whether the parabola through (x0, f0), (x1, f1), (x2, f2) has its minimum
 * between x0 and x2 and below half of f1 (a sampled distance that may dip to 0
 * between samples): the scans of level_floor.c and landing.c. */
int ta_parabola_dips(double x0, double f0, double x1, double f1, double x2, double f2);

/* The release of the contact described by in (which has passed
 * ta_sim_check_input and ta_level_floor_applies), from its rates at O, u'(0)
 * and v'(0) (the integrator's initial state, sim.c).  TA_OK, or
 * TA_ERR_NUMERIC with a message when the contact lasts beyond max_time_s or
 * a value is not finite. */
ta_status ta_level_floor_contact(const ta_sim_input *in, double up0, double vp0, double max_time_s,
                                 ta_level_floor_release *out, char *msg, size_t msg_len);

/* The contact resumed after a landing (doc/physics.md section 8) from the
 * state y0 = (u, v, u', v', path length) on the surface: up or down the
 * profile as v' says, turning back at a turning point, to the first of N = 0,
 * the floor, the top or end of the profile.  out->t_s is the time from y0;
 * out->y the state there (u and the path length continued from y0). */
ta_status ta_level_floor_resume(const ta_sim_input *in, const double y0[5], double max_time_s,
                                ta_level_floor_release *out, char *msg, size_t msg_len);

#endif
