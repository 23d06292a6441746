/*
 * ta_cvode.h - the CVODE settings every integrator of the project shares.
 *
 * One place decides how CVODE is set up: Adams-Moulton with the fixed-point
 * nonlinear solver (the contact problems are small and not stiff), error
 * messages silenced (library code never prints), the tolerances derived from a
 * stated accuracy target (ta_sim_settings_for_accuracy in ta_sim.h).  The
 * ensemble engine (src/dynamics/ensemble.c) uses it; any other model that
 * integrates an ODE with CVODE (a centreline speed model, say) should too, so
 * that its accuracy statement and its audit-trail line are the same.
 *
 * Internal to the library (src/): not installed, not part of the API of
 * include/trackaudit.h.
 */
#ifndef TA_CVODE_H
#define TA_CVODE_H

#include <stddef.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>


/* A CVODE instance for y' = f(t, y), y0 giving the size, with the project's
 * method.  ewt == NULL: scalar tolerances rel_tol, abs_tol; else the weight
 * function ewt (CVodeWFtolerances: a zero weight takes a component out of the
 * error test; rel_tol, abs_tol unused).  max_steps bounds the steps of one
 * CVode call.  y0's vector operations are replaced by compiled ones
 * (ta_cvode_fast_serial_ops) before CVODE clones it.  On success returns the
 * CVODE memory and its nonlinear solver in *nls (free both: ta_cvode_free);
 * on failure NULL with the reason in msg. */
void *ta_cvode_create(SUNContext ctx, CVRhsFn f, N_Vector y0, void *user_data, double rel_tol, double abs_tol,
                      long max_steps, CVEwtFn ewt, SUNNonlinearSolver *nls, char *msg, size_t msg_len);
void ta_cvode_free(void **cvode_mem, SUNNonlinearSolver *nls);

/* Replace the operations of serial vector v (and of its future clones) by
 * equivalent loops compiled with the project's flags.  Debian's SUNDIALS 6.4
 * library is built without optimisation: N_VLinearSum_Serial takes ~20
 * instructions per element (measured with callgrind), and vector operations
 * were over half of a simulation's cost.  Covers every operation CVODE's Adams
 * method with the fixed-point solver uses, fused ones included. */
void ta_cvode_fast_serial_ops(N_Vector v);

/* A new serial vector like w (its length, context and operations: the fast
 * ones and a norm of the caller's own), or NULL when memory runs out.  Use it
 * instead of N_VClone, which in SUNDIALS 6.4 writes through the clone before
 * checking it (sundials_nvector.c; fixed in 7.1), so that running out of
 * memory there is a crash.  CVODE's own clones (CVodeInit and the nonlinear
 * solver's) go through N_VClone and cannot be made safe from here. */
N_Vector ta_cvode_clone(N_Vector w);

/* "CVODE <what> at t = ...: <flag name>" into msg. */
void ta_cvode_message(char *msg, size_t msg_len, const char *what, int flag, double t);
/* The same with the independent variable named: the ride integrates in the
 * station ("station", s, "m"), not in time. */
void ta_cvode_message_at(char *msg, size_t msg_len, const char *what, int flag, const char *var, double x,
                         const char *unit);

#endif
