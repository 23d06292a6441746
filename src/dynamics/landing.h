/*
 * landing.h - the flight after a release, followed against the surface
 * (doc/physics.md section 8, "Release and re-contact"; src/dynamics/landing.c).
 *
 * Private to src/dynamics: sim.c calls it after every contact that ends with
 * N falling to 0, on the integrated path and the level-floor reduction alike.
 */
#ifndef TA_LANDING_H
#define TA_LANDING_H

#include "ta_sim.h"

/* Where a flight meets the surface again before its zenith. */
typedef struct {
    double t_s;          /* flight time from the release to the landing */
    double y[4];         /* the state the contact resumes from: (u, v, u', v'), the
                            normal velocity component removed */
    double loss_per_kg;  /* (V . n)^2 / 2 at the landing, J/kg */
    double flight_m;     /* length of the flight (chord of the parabola), m */
    long evals;          /* evaluations of the surface */
} ta_landing;

/* The flight from the release state y = (u, v, u', v') of in's surface, up to
 * its zenith (measured along the local floor's normal at the release; a
 * flight that does not rise or leaves a convex stretch of the profile, until
 * it meets the surface, up to 1 s): 1 if
 * it meets the profile again before then (*out filled), 0 if it clears it
 * (over the floor beyond the toe, or over the top of the profile, where only
 * the wall remains: an impact on a vertical wall takes only horizontal
 * velocity, so the zenith does not change). */
int ta_flight_landing(const ta_sim_input *in, const double y[4], ta_landing *out);

#endif
