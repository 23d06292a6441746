/*
 * ta_sim.h - a particle sliding on a fillet surface, integrated by SUNDIALS CVODE.
 *
 * The model is doc/physics.md section 3: a frictionless (optionally Coulomb-friction)
 * point mass on r(u, v) under gravity.  With q = (u, v), A = [r_u r_v] and
 * h = r_uu u'^2 + 2 r_uv u'v' + r_vv v'^2:
 *
 *     G q'' = -g A^T k - A^T h - mu (N/m) A^T vhat     (2x2 solve)
 *     N/m   = n . h + g (n . k)
 *
 * Contact ends at the first of three events: N falls to 0 (contact lost), v
 * rises to v_top (top of fillet), v falls back to 0 (returned to the floor);
 * on a surface that ends (surface.has_v_end), also when v reaches v_end.
 * Then the particle flies ballistically; its zenith height is measured above the
 * local floor.  A flight after N fell to 0 is followed against the surface:
 * where it meets the surface again before its zenith the runner lands (the
 * normal velocity is lost) and the contact resumes (src/dynamics/landing.c).
 *
 * Many trajectories per CVODE instance: ta_sim_run_batch integrates K inputs as
 * one ODE system of K independent blocks (an ensemble, by the engine of
 * src/dynamics/ensemble.c), which costs far less per trajectory than K single
 * runs; ta_sim_run is the batch of one.  A ta_sim owns its CVODE instances
 * (one per ensemble size class, created on first use and re-initialised for
 * every batch).  A ta_sim is not thread-safe; use one per thread.
 */
#ifndef TA_SIM_H
#define TA_SIM_H

#include <stdbool.h>
#include <stddef.h>

#include "ta_status.h"
#include "ta_surface.h"

#define TA_GRAVITY_MPS2 9.81 /* the paper's Table 1 value */

typedef enum {
    TA_EVENT_TOP_OF_FILLET = 0,  /* v reached v_top: the fillet meets the wall */
    TA_EVENT_CONTACT_LOST = 1,   /* N fell to 0 with 0 < v < v_top */
    TA_EVENT_RETURNED_TO_FLOOR = 2, /* v fell back to 0: no launch */
    TA_EVENT_END_OF_SURFACE = 3  /* v reached v_end (a measured profile's last point) still in contact */
} ta_event;

/* "top_of_fillet", "contact_lost", "returned_to_floor", "end_of_profile" */
const char *ta_event_name(ta_event e); /* "top_of_fillet", ... (JSON, CSV, terminal) */
const char *ta_event_text(ta_event e); /* "top of fillet", ... (the HTML and Markdown reports) */

/* What is simulated.  All SI; the entry angle is in radians here. */
typedef struct {
    ta_surface surface;         /* the fillet */
    double speed_mps;           /* s0: speed at first contact, at O */
    double entry_angle_rad;     /* gamma: heading from the along-track direction, towards the wall */
    double mass_kg;             /* only scales forces; the motion is mass independent */
    double friction_coeff;      /* mu, Coulomb ice friction (0: frictionless, the paper) */
    double com_fraction;        /* fraction of the runner's launch speed normal to the floor
                                   that the centre of mass gets (1: particle, conservative) */
    double gravity_mps2;        /* g */
} ta_sim_input;

/* Sensible defaults: the paper's Table 1 (m 110 kg, g 9.81, mu 0, fraction 1).
 * The caller still sets surface, speed and angle. */
void ta_sim_input_defaults(ta_sim_input *in);

/* Integrator settings. */
typedef struct {
    double accuracy_rel; /* the accuracy target the tolerances were derived from (0: set by hand) */
    double rel_tol;     /* CVODE relative tolerance */
    double abs_tol;     /* CVODE absolute tolerance on every state */
    long max_steps;     /* bound on CVODE steps for one contact phase (per trajectory) */
    double max_time_s;  /* bound on the contact time; a longer contact is an error */
    /* Non-zero: a contact on a surface of revolution (a level floor) without
     * friction is solved from its conserved angular momentum and energy
     * (doc/physics.md sections 4 and 8, src/dynamics/level_floor.c): exact,
     * and several times cheaper than integrating, most of all on measured
     * profiles.  Zero: every contact is integrated (tests of the integrator).
     * Runs that sample the trajectory are always integrated. */
    int level_floor_reduction;
    /* Non-zero: a release is final, its flight not followed against the
     * surface (no landings: the model before re-contact, for tests that
     * compare the two).  Zero, the default: doc/physics.md section 8. */
    int no_recontact;
} ta_sim_settings;

/* The accuracy the audit asks for: launch vertical speed and zenith height
 * within 1e-6 relative of the exact solution of the model, or 1e-7 m absolute
 * for zenith heights below 0.1 m (a grazing release, where the relative error
 * of s_lz is ill-conditioned).  Checked against the closed form in
 * tests/test_invariants.c and measured in make bench. */
#define TA_SIM_ACCURACY_REL 1e-6
#define TA_SIM_ACCURACY_ABS_M 1e-7

/* Tolerances from an accuracy target on h_z and s_lz (relative, with the
 * absolute floor TA_SIM_ACCURACY_ABS_M below 0.1 m): rtol = atol =
 * accuracy / 20.  The factor is measured: on a level floor accuracy / 5 is
 * enough (worst 0.8 of the target over the 64 closed-form cases of
 * tests/test_invariants.c), but on floors sloped +-0.1 to +-0.3 rad, against
 * a run at rtol 1e-12, it gives up to 3x the target; accuracy / 20 gives at
 * most 0.54 of it there and 0.33 on the level floor, and the error is not
 * monotone in the tolerance (accuracy / 10 gives 2.2x on slopes).  At the
 * extremes of tests/test_extremes.c (89 deg entries, 1 mm fillets at 60 m/s)
 * single runs reach 1.2x the target.  Every state is O(1e-2..1e2) in SI
 * units (rad, rad/s, m), so one absolute tolerance equal to rtol serves them
 * all (scaling u's by the turn radius changed nothing); a grazing entry's
 * latitude gets a smaller one (src/dynamics/sim.c). */
void ta_sim_settings_for_accuracy(ta_sim_settings *s, double accuracy_rel);

/* The defaults: ta_sim_settings_for_accuracy(TA_SIM_ACCURACY_REL), at most
 * 200000 steps and 120 s of contact per trajectory, the level-floor
 * reduction on. */
void ta_sim_settings_defaults(ta_sim_settings *s);

typedef struct {
    ta_event event;
    double contact_time_s;            /* time from O to release */
    double release_u_rad;             /* longitude at release */
    double release_latitude_rad;      /* v at release */
    double release_height_m;          /* height of the release point above the local floor */
    double launch_vertical_speed_mps; /* runner's velocity along the floor normal at release (0 if returned) */
    double com_vertical_speed_mps;    /* com_fraction times that */
    double release_speed_mps;         /* |velocity| at release */
    double zenith_height_m;           /* release height + (com speed)^2 / (2 g cos beta); 0 if returned */
    double time_to_zenith_s;          /* com speed / (g cos beta) */
    double distance_to_zenith_m;      /* horizontal speed at release times time to zenith */
    double normal_force_entry_N;      /* N just after first contact at O */
    double normal_force_release_N;    /* N at release */
    double contact_path_length_m;     /* arc length of the path on the fillet */
    double energy_drift_rel;          /* at release: (E + friction work - E_0) / E_0, E = |vel|^2/2 + g z */
    double angular_momentum_drift_rel;/* |L - L0| / |L0| at release, L about the turn axis (conserved on a torus only) */
    long steps;                       /* CVODE steps taken until this trajectory's event
                                         (0: solved by the level-floor reduction) */
    long rhs_evals;                   /* right-hand side evaluations until then (of the whole
                                         ensemble: each evaluates every trajectory); the
                                         reduction: its evaluations of the surface */
    bool reduced;                     /* solved by the level-floor reduction, not integrated */
    /* Re-contact (doc/physics.md section 8): a release whose flight meets the
     * surface again before its zenith lands (the velocity along the normal is
     * lost) and sliding resumes; the result above is the last release's, the
     * one whose flight clears the surface, and contact_time_s includes the
     * flights before it. */
    int landings;                     /* landings before the launch (0 on a smooth fillet) */
    double landing_energy_loss_J;     /* kinetic energy the landings took, m (V . n)^2 / 2 summed */
} ta_sim_result;

/* One sample of the contact phase, from CVODE's dense output. */
typedef struct {
    double t_s, u_rad, v_rad;
    double x_m, y_m, z_m;
    double speed_mps;
    double vertical_speed_mps; /* z' (world vertical) */
    double normal_force_N;
} ta_sim_sample;

/* Return non-zero to stop sampling (the simulation still completes). */
typedef int (*ta_sim_sample_fn)(const ta_sim_sample *s, void *ctx);

/* The one growable list of samples: pass ta_sample_list_keep and the list to
 * ta_sim_run.  It stops the sampling (not the run) when max samples are kept
 * (max 0: no limit; `full` is then set) or memory runs out (`oom`). */
typedef struct {
    ta_sim_sample *items;
    size_t count, cap;
    size_t max;
    bool full, oom;
} ta_sample_list;

int ta_sample_list_keep(const ta_sim_sample *s, void *list);
void ta_sample_list_free(ta_sample_list *l);

typedef struct ta_sim ta_sim;

/* A simulator (its CVODE instances) into *out; settings NULL: the defaults
 * (ta_sim_settings_defaults).  TA_OK, or TA_ERR_NOMEM, TA_ERR_NUMERIC (CVODE
 * could not be set up with these settings) with *out NULL and the reason in
 * msg[0..msg_len) (msg may be NULL). */
ta_status ta_sim_create(const ta_sim_settings *settings, ta_sim **out, char *msg, size_t msg_len);
void ta_sim_free(ta_sim *sim);

/* Check that an input is physically meaningful; TA_ERR_INPUT with a message if not. */
ta_status ta_sim_check_input(const ta_sim_input *in, char *msg, size_t msg_len);

/* Simulate one contact.  sample_interval_s > 0 with on_sample != NULL streams
 * the time history (t = 0, dt, 2 dt, ..., and the release instant).
 * Returns TA_OK, TA_ERR_INPUT or TA_ERR_NUMERIC (message in ta_sim_error). */
ta_status ta_sim_run(ta_sim *sim, const ta_sim_input *in, ta_sim_result *out,
                     double sample_interval_s, ta_sim_sample_fn on_sample, void *ctx);

/* The largest batch integrated as one ensemble; ta_sim_run_batch splits larger
 * ones in order, so neighbouring inputs share an ensemble. */
#define TA_SIM_BATCH_MAX 64

/* Simulate k contacts (no sampling): out[i] for in[i].  Trajectories are
 * independent: one that fails (bad input, step or time bound, CVODE failure)
 * gets its own status in status[i] (may be NULL) and a zeroed result, and the
 * others finish.  Each result is at least as accurate as a single run's (the
 * ensemble's error norm is the largest over its trajectories).  Returns TA_OK
 * if every trajectory succeeded, else the status of the first that failed, with
 * its message in ta_sim_error. */
ta_status ta_sim_run_batch(ta_sim *sim, const ta_sim_input *in, size_t k, ta_sim_result *out,
                           ta_status *status);

/* The last error message of this simulator ("" if none). */
const char *ta_sim_error(const ta_sim *sim);

/* The settings a simulator was created with. */
const ta_sim_settings *ta_sim_get_settings(const ta_sim *sim);

/* Number of trajectories simulated so far (for reporting the cost of a search). */
long ta_sim_count(const ta_sim *sim);

/*
 * Closed-form reduction for a level floor (doc/physics.md section 4): energy and
 * angular momentum conservation reduce contact to one variable,
 *   r^2 v'^2 = F(v) = s0^2 - 2 g r (1 - cos v) - L^2 / rho^2,  L = R s0 cos(gamma),
 * and the release latitude is the first v in (0, pi/2] where N = 0 or F = 0.
 * Frictionless only.  Fills event, release_latitude_rad, release_height_m,
 * launch_vertical_speed_mps (runner, before com_fraction) and zenith_height_m.
 * TA_ERR_INPUT with the reason in msg for an argument outside its domain.
 */
ta_status ta_closed_form_torus(double turn_radius_m, double fillet_radius_m, double speed_mps,
                               double entry_angle_rad, double gravity_mps2, double com_fraction,
                               ta_sim_result *out, char *msg, size_t msg_len);

#endif
