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
#include "test_util.h"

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
    st.no_recontact = 1; /* the contact phase (see random_compare) */
    char msg[256];
    ta_sim *sim;
    ta_sim_create(&st, &sim, msg, sizeof msg); /* NULL on failure */
    return sim;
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
        ta_profile_surface(*p, R0, slope, s, msg, sizeof msg) == TA_OK)
        return 1;
    ta_profile_free(*p);
    *p = NULL;
    return 0;
}

/* |got - want| as a fraction of the tool's accuracy target at want (1e-6
 * relative, 1e-7 m below h_z 0.1 m). */
static double accuracy_fraction(double got, double want)
{
    return fabs(got - want) / (fabs(want) < 0.1 ? TA_SIM_ACCURACY_ABS_M : TA_SIM_ACCURACY_REL * fabs(want));
}

typedef struct {
    int used, contacts; /* profiles the tool accepted, contacts compared */
    double worst;       /* largest h_z error, as a fraction of the accuracy target */
} random_comparison;

/* sim against an rtol = atol = 1e-11 integration on `profiles` random
 * sections (slopes up to slope_max), `contacts` contacts each (5-50 m/s,
 * 0.001-35.5 deg): the events must be equal (a cmocka assertion, with the
 * case printed). */
static random_comparison random_compare(ta_sim *sim_in, int profiles, int contacts, double slope_max)
{
    enum { MAXP = 4000 };
    static double y[MAXP], z[MAXP];
    random_comparison out = {0, 0, 0.0};
    ta_sim *oracle = random_oracle(1e-11);
    assert_non_null(oracle);
    /* The contact phase up to the first release, without re-contact: on these
     * rippled, noisy profiles a landing sequence turns on the last bits of
     * the release state, so two correct paths can end in different events;
     * the re-contact of the two paths is compared in tests/test_recontact.c. */
    ta_sim_settings st = *ta_sim_get_settings(sim_in);
    st.no_recontact = 1;
    char emsg[256];
    ta_sim *sim = NULL;
    assert_int_equal(ta_sim_create(&st, &sim, emsg, sizeof emsg), TA_OK);
    for (int k = 0; k < profiles; k++) {
        random_profile rp;
        ta_profile *p;
        ta_surface s;
        if (!random_section(&rp, y, z, MAXP, slope_max, &p, &s))
            continue;
        out.used++;
        for (int j = 0; j < contacts; j++) {
            ta_sim_input in;
            ta_sim_input_defaults(&in);
            in.surface = s;
            in.speed_mps = 5.0 + 45.0 * random_uniform();
            double angle = random_uniform() < 0.2 ? 1e-3 + 0.5 * random_uniform() : 0.5 + 35.0 * random_uniform();
            in.entry_angle_rad = angle * M_PI / 180.0;
            ta_sim_result r, rr;
            assert_int_equal(ta_sim_run(sim, &in, &r, 0.0, NULL, NULL), TA_OK);
            assert_int_equal(ta_sim_run(oracle, &in, &rr, 0.0, NULL, NULL), TA_OK);
            if (r.event != rr.event)
                print_error("profile %d (r %.3f, exponent %.2f, ripple %.4f m, noise %.4f m, spacing %.4f m, slope "
                            "%.4f), %.2f m/s, %.4f deg: event %s, the oracle's %s\n", k, rp.r, rp.exponent, rp.ripple,
                            rp.noise, rp.spacing, s.slope_rad, in.speed_mps, angle, ta_event_name(r.event),
                            ta_event_name(rr.event));
            assert_int_equal(r.event, rr.event);
            out.worst = fmax(out.worst, accuracy_fraction(r.zenith_height_m, rr.zenith_height_m));
            out.contacts++;
        }
        ta_profile_free(p);
    }
    ta_sim_free(oracle);
    ta_sim_free(sim);
    return out;
}

#endif
