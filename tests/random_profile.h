/*
 * random_profile.h - random measured cross-sections for the hostile tests
 * (tests/test_level_floor.c, tests/test_profile_speed.c): a level floor, a
 * superellipse fillet (exponent 1.5-3.5: flatter or squarer than the quarter
 * circle) of radius 0.03-0.3 m with a ripple (none half the time, else up to
 * 3 mm at a wavelength of 1-6 cm) and noise (none 30% of the time, else up to
 * 1 mm per coordinate), points 2-20 mm apart, 0.2-1 m of wall.  Fixed seed:
 * the same profiles every run.
 */
#ifndef RANDOM_PROFILE_H
#define RANDOM_PROFILE_H

#include <math.h>
#include <stdint.h>

#include "ta_profile.h"
#include "ta_sim.h"

static uint64_t random_state = 20100212; /* the date of the accident */

static double random_uniform(void)
{
    random_state = random_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(random_state >> 11) / 9007199254740992.0;
}

static double random_gaussian(void)
{
    return sqrt(-2.0 * log(random_uniform() + 1e-300)) * cos(2.0 * M_PI * random_uniform());
}

typedef struct {
    double r, spacing, noise, ripple, wavelength, exponent, wall;
} random_profile;

/* Draw one profile into y, z (at most max - 10 points); returns the count. */
static int random_profile_make(random_profile *rp, double *y, double *z, int max)
{
    rp->r = 0.03 + 0.27 * random_uniform();
    rp->spacing = 0.002 + 0.018 * random_uniform();
    rp->noise = random_uniform() < 0.3 ? 0.0 : 0.001 * random_uniform();
    rp->ripple = random_uniform() < 0.5 ? 0.0 : 0.003 * random_uniform();
    rp->wavelength = 0.01 + 0.05 * random_uniform();
    rp->exponent = 1.5 + 2.0 * random_uniform();
    rp->wall = 0.2 + 0.8 * random_uniform();
    const double r = rp->r, sp = rp->spacing;
    int n = 0;
    for (double yy = -r - 0.3; yy < -r && n < max - 10; yy += sp, n++) {
        y[n] = yy;
        z[n] = rp->noise * random_gaussian();
    }
    int na = (int)(M_PI / 2.0 * r / sp) + 2;
    for (int i = 0; i <= na && n < max - 10; i++, n++) {
        double th = M_PI / 2.0 * i / na, rr = r + rp->ripple * sin(2.0 * M_PI * th * r / rp->wavelength);
        y[n] = -r + rr * pow(sin(th), 2.0 / rp->exponent) + rp->noise * random_gaussian();
        z[n] = r - rr * pow(cos(th), 2.0 / rp->exponent) + rp->noise * random_gaussian();
    }
    for (double zz = r + sp; zz < r + rp->wall && n < max - 10; zz += sp, n++) {
        y[n] = rp->noise * random_gaussian();
        z[n] = zz;
    }
    return n;
}

/* The oracle: the integrator at rtol = atol = tol on every contact. */
static ta_sim *random_oracle(double tol)
{
    ta_sim_settings st;
    ta_sim_settings_defaults(&st);
    st.level_floor_reduction = 0;
    st.accuracy_rel = 0.0;
    st.rel_tol = st.abs_tol = tol;
    char msg[256];
    return ta_sim_create(&st, msg, sizeof msg);
}

/* Draw a profile, a turn radius (15-80 m) and, when slope_max > 0, a slope
 * in [-slope_max, slope_max]; build its section into *p and *s.  Returns 0
 * when the tool refuses the profile (too noisy for its spacing, too sparse:
 * the tool's answer, not the subject of the test; *p is then NULL). */
static int random_section(random_profile *rp, double *y, double *z, int max, double slope_max, ta_profile **p,
                          ta_surface *s)
{
    char msg[256];
    int n = random_profile_make(rp, y, z, max);
    double R0 = 15.0 + 65.0 * random_uniform();
    double slope = slope_max > 0.0 ? slope_max * (2.0 * random_uniform() - 1.0) : 0.0;
    *p = NULL;
    if (ta_profile_create(y, z, (size_t)n, p, msg, sizeof msg) == TA_OK &&
        ta_profile_surface(*p, R0, slope, s, msg, sizeof msg) == 0)
        return 1;
    ta_profile_free(*p);
    *p = NULL;
    return 0;
}

#endif
