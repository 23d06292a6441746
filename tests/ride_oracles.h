/*
 * ride_oracles.h - what the ride tests (test_ride.c, test_ride_limits.c) share:
 * the closed-form height oracle and the sled's parameters.
 */
#ifndef RIDE_ORACLES_H
#define RIDE_ORACLES_H

#include <math.h>

#include "ta_centreline.h"

#define G 9.81

/* Oracle: the centreline's height z(s) - z(first station), in closed form for
 * a grade G linear in station: dz/ds = -sin(atan G) = -G / sqrt(1 + G^2), whose
 * integral between a and b is -(b - a)(G_a + G_b) / (sqrt(1 + G_a^2) + sqrt(1 + G_b^2)). */
static inline double centreline_height(const ta_centreline *c, double s)
{
    double z = 0.0;
    for (size_t i = 0; i + 1 < c->n_grade; i++) {
        double a = c->grade[i].station_m, b = c->grade[i + 1].station_m;
        if (s <= a)
            break;
        double e = fmin(s, b);
        double Ga = c->grade[i].grade_pct / 100.0, Ge = ta_centreline_grade(c, e) / 100.0;
        z += -(e - a) * (Ga + Ge) / (sqrt(1.0 + Ga * Ga) + sqrt(1.0 + Ge * Ge));
    }
    return z;
}

/* A 110 kg luge single at sea-level air, with friction mu and drag area cda. */
static inline ta_speed_params params(double mu, double cda)
{
    return (ta_speed_params){ .mass_kg = 110.0, .friction_coeff = mu, .drag_area_m2 = cda,
                              .air_density_kgpm3 = 1.2, .gravity_mps2 = G };
}

#endif
