/*
 * cvode_setup.c - the project's CVODE set-up, shared by every integrator.
 * See ta_cvode.h.
 */
#include <stdio.h>
#include <stdlib.h>

#include "ta_cvode.h"

void ta_cvode_message(char *msg, size_t msg_len, const char *what, int flag, double t)
{
    if (!msg || msg_len == 0)
        return;
    char *name = CVodeGetReturnFlagName(flag); /* malloc'd by CVODE */
    snprintf(msg, msg_len, "CVODE %s at t = %.6g s: %s", what, t, name ? name : "unknown flag");
    free(name);
}

void ta_cvode_free(void **cvode_mem, SUNNonlinearSolver *nls)
{
    if (cvode_mem && *cvode_mem)
        CVodeFree(cvode_mem);
    if (nls && *nls) {
        SUNNonlinSolFree(*nls);
        *nls = NULL;
    }
}

void *ta_cvode_create(SUNContext ctx, CVRhsFn f, N_Vector y0, void *user_data, const ta_sim_settings *settings,
                      CVEwtFn ewt, SUNNonlinearSolver *nls, char *msg, size_t msg_len)
{
    *nls = NULL;
    int flag = 0;
    const char *step = "CVodeCreate";
    void *mem = CVodeCreate(CV_ADAMS, ctx);
    if (!mem)
        goto fail;
    step = "CVodeInit";
    if ((flag = CVodeInit(mem, f, 0.0, y0)) != CV_SUCCESS)
        goto fail;
    if (ewt) {
        step = "CVodeWFtolerances";
        flag = CVodeWFtolerances(mem, ewt);
    } else {
        step = "CVodeSStolerances";
        flag = CVodeSStolerances(mem, settings->rel_tol, settings->abs_tol);
    }
    if (flag != CV_SUCCESS)
        goto fail;
    step = "CVodeSetUserData";
    if ((flag = CVodeSetUserData(mem, user_data)) != CV_SUCCESS)
        goto fail;
    step = "SUNNonlinSol_FixedPoint";
    *nls = SUNNonlinSol_FixedPoint(y0, 0, ctx);
    if (!*nls)
        goto fail;
    step = "CVodeSetNonlinearSolver";
    if ((flag = CVodeSetNonlinearSolver(mem, *nls)) != CV_SUCCESS)
        goto fail;
    step = "CVodeSetMaxNumSteps";
    if ((flag = CVodeSetMaxNumSteps(mem, settings->max_steps)) != CV_SUCCESS)
        goto fail;
    /* CVODE prints its own error messages to stderr by default; the library must
     * not print, so errors are reported through return codes only. */
    step = "CVodeSetErrFile";
    if ((flag = CVodeSetErrFile(mem, NULL)) != CV_SUCCESS)
        goto fail;
    return mem;

fail:;
    char *name = flag ? CVodeGetReturnFlagName(flag) : NULL; /* malloc'd by CVODE */
    if (msg && msg_len)
        snprintf(msg, msg_len, "could not set up the CVODE integrator: %s failed (%s)", step,
                 name ? name : "returned NULL");
    free(name);
    ta_cvode_free(&mem, nls);
    return NULL;
}
