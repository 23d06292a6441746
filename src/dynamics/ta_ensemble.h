/*
 * ta_ensemble.h - many independent ODE trajectories integrated as one CVODE
 * system, each ended by its own events.  The contact simulator (ta_sim.h,
 * src/dynamics/sim.c) is its first model; any other model of a point that
 * slides until something happens (the ride, say) can be a second.
 *
 * The method (src/dynamics/ensemble.c):
 *   - n trajectories of ns states each (1 <= ns <= TA_ENSEMBLE_NS_MAX) are one
 *     ODE system of n blocks, integrated by one CVODE instance (Adams-Moulton,
 *     fixed point, ta_cvode.h); an instance is kept per (capacity 1, 2, 4, ...,
 *     TA_ENSEMBLE_MAX; ns) and re-initialised for every run;
 *   - the error norm is the largest of the blocks' weighted RMS norms, so each
 *     trajectory is as accurate as if it ran alone; the weights are
 *     1 / (rel_tol |y_j| + atol_j) with the model's atol per state;
 *   - a finished trajectory is frozen (zero weights and derivatives) and no
 *     longer limits the step; the padding beyond n is frozen from the start;
 *   - CVODE takes one step at a time; after each step the model's event
 *     functions of each running trajectory are evaluated at the step's end,
 *     and a sign change from > 0 to <= 0 is located on CVODE's interpolating
 *     polynomial (Taylor coefficients from CVodeGetDky, for that block only)
 *     by the Illinois method to 100 u (|t| + |h|); the earliest event of the
 *     step decides, and every event within that tolerance of it is reported;
 *   - an event flagged grazing can dip below 0 and rise again within one
 *     step: when the parabola through its last three step-end values has its
 *     minimum inside the step below half the smaller end value, its minimum on
 *     the polynomial (golden section) is found and, if <= 0, ends a bracket.
 *     An event not so flagged is seen only where it changes sign between two
 *     step ends: flag every function that can go below 0 and come back;
 *   - an event flagged from_zero starts at 0 (a height above the start, say):
 *     it is armed once it is > 0 at a step end; if it is <= 0 at a step end
 *     before that, it happens there, unlocated;
 *   - work bounds per trajectory: max_steps steps or max_time_s fail that
 *     trajectory only; when CVODE fails on the ensemble, its running
 *     trajectories are re-run one by one, so that only the one that cannot be
 *     integrated fails (the re-runs are single runs, bit for bit).
 *
 * A model is a table of callbacks (ta_ensemble_model) and a context.  The
 * engine calls them with a slot (0 <= slot < n, the trajectory's place in the
 * run) and, at init, the item (the caller's index of that trajectory, which
 * orders error messages: the first failure by item is the one reported).  A
 * re-run after a CVODE failure calls init again with slot 0 and the item.
 *
 * Events end a trajectory.  An event after which the trajectory goes on with
 * changed states (a ride's wall contact) is not supported: it needs the
 * ensemble interpolated to the event and CVODE re-initialised there; run such
 * a model one trajectory per ensemble and restart it from the event.
 *
 * Not thread-safe: one engine per thread.  Library code: nothing printed.
 *
 * Internal to the library (src/): not installed, not part of the API of
 * include/trackaudit.h.
 */
#ifndef TA_ENSEMBLE_H
#define TA_ENSEMBLE_H

#include <stddef.h>

#include "ta_status.h"

#define TA_ENSEMBLE_MAX 64       /* trajectories of one ensemble */
#define TA_ENSEMBLE_NS_MAX 8     /* states of one trajectory */
#define TA_ENSEMBLE_EVENTS_MAX 8 /* event functions of one trajectory */

typedef struct ta_ensemble ta_ensemble;

typedef struct {
    int n_events;           /* 1 .. TA_ENSEMBLE_EVENTS_MAX */
    unsigned grazing;       /* bit e: event e may dip below 0 and back within a step (the dip test) */
    unsigned from_zero;     /* bit e: event e is 0 at the start: armed once > 0 at a step end */
    /* Error message of the step and time bounds: "<no_event> within 1.2 s (500
     * steps): <no_event_why>; step bound reached (CV_TOO_MUCH_WORK)". */
    const char *no_event;     /* "no contact event" */
    const char *no_event_why; /* "the particle neither left the fillet nor returned to the floor" */

    /* Start trajectory `item` in `slot`: its initial states y[ns] at t = 0 and
     * absolute tolerances atol[ns]; returns the first step it asks for (s);
     * the ensemble starts with the smallest. */
    double (*init)(void *ctx, int slot, int item, int ns, double *y, double *atol);
    /* dy/dt of the trajectory in slot at y[ns]; non-zero when it cannot be
     * evaluated there (CVODE then retries with a smaller step). */
    int (*rhs)(void *ctx, int slot, int ns, const double *y, double *dydt);
    /* The event functions h[n_events] at y, each > 0 before its event and <= 0
     * once it has happened.  exact == 0 at a step's end: the model may use
     * values it kept from its last rhs call for that slot (the corrector's last
     * iterate, within the convergence test of y(t_n)); it only decides whether
     * an event may have happened.  exact != 0 inside the location: evaluate at y. */
    void (*events)(void *ctx, int slot, const double *y, int exact, double *h);
    /* The events of mask `found` (bit e: event e) happened at t, in state
     * y[ns]; steps and rhs_evals so far (of the whole ensemble).  The
     * trajectory is finished; the model records its result, or fails it
     * (ta_ensemble_fail). */
    void (*on_event)(void *ctx, int slot, unsigned found, double t, const double *y, long steps, long rhs_evals);
    /* Single runs only (n == 1), may be NULL: a sample of the trajectory at t
     * (0, dt, 2 dt, ... strictly before its event, then the event instant if it
     * did not fail); non-zero stops the sampling, not the run. */
    int (*sample)(void *ctx, double t, const double *y);
} ta_ensemble_model;

typedef struct {
    double rel_tol;     /* CVODE relative tolerance (the weights) */
    double abs_tol;     /* passed to ta_cvode_create (unused with the weights; the model's atol rule) */
    long max_steps;     /* per trajectory */
    double max_time_s;  /* per trajectory: CVODE's stop time */
} ta_ensemble_settings;

/* An engine for model m with context ctx (both must outlive it) into *out.
 * Its single-trajectory instance of ns_first states is made at once, so that
 * a bad setting shows here.  TA_OK, or TA_ERR_INPUT (a bad model or size),
 * TA_ERR_NOMEM or TA_ERR_NUMERIC (CVODE's set-up) with *out NULL and the
 * reason in msg. */
ta_status ta_ensemble_create(const ta_ensemble_model *m, void *ctx, const ta_ensemble_settings *s, int ns_first,
                             ta_ensemble **out, char *msg, size_t msg_len);
void ta_ensemble_free(ta_ensemble *e);

/* Forget the last run's error: a new batch of items starts. */
void ta_ensemble_clear_error(ta_ensemble *e);

/* Integrate n <= TA_ENSEMBLE_MAX trajectories of ns states; item[slot] is the
 * caller's index of each (init gets it).  status[slot] gets each one's
 * status: TA_OK when on_event finished it, else its failure (TA_ERR_NOMEM
 * when the ensemble could not be made, TA_ERR_NUMERIC for CVODE or a work
 * bound).  sample_interval_s > 0 samples a single run (n == 1) through
 * m->sample.  Returns the first non-OK status by slot, or TA_OK. */
ta_status ta_ensemble_run(ta_ensemble *e, int n, int ns, const int *item, ta_status *status,
                          double sample_interval_s);

/* From the model's init only: run the trajectory in slot at factor times
 * rel_tol (0 < factor < 1; anything else leaves rel_tol).  A surface whose
 * error estimate is less reliable than the quarter circle's (a measured
 * profile: ta_shape.tol_scale, which the model applies to its absolute
 * tolerances too) needs tighter tolerances to meet the same accuracy target. */
void ta_ensemble_scale_rel_tol(ta_ensemble *e, int slot, double factor);
/* Fail the trajectory in slot (from a callback): it stops, and its message
 * is kept if it is the first failure by item since the last clear. */
void ta_ensemble_fail(ta_ensemble *e, int slot, ta_status st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Note the failure of an item that was never run (a bad input): the same
 * first-by-item rule. */
void ta_ensemble_note(ta_ensemble *e, int item, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* The message of the first failure by item since the last clear ("" if none). */
const char *ta_ensemble_error(const ta_ensemble *e);

#endif
