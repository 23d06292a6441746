/*
 * cvode_setup.c - the project's CVODE set-up, shared by every integrator.
 * See ta_cvode.h.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ta_cvode.h"

void ta_cvode_message_at(char *msg, size_t msg_len, const char *what, int flag, const char *var, double x,
                         const char *unit)
{
    if (!msg || msg_len == 0)
        return;
    char *name = CVodeGetReturnFlagName(flag); /* malloc'd by CVODE */
    snprintf(msg, msg_len, "CVODE %s at %s %.6g %s: %s", what, var, x, unit, name ? name : "unknown flag");
    free(name);
}

void ta_cvode_message(char *msg, size_t msg_len, const char *what, int flag, double t)
{
    ta_cvode_message_at(msg, msg_len, what, flag, "t =", t, "s");
}

N_Vector ta_cvode_clone(N_Vector w)
{
    N_Vector v = N_VNew_Serial(N_VGetLength(w), w->sunctx);
    if (v && N_VCopyOps(w, v) != 0) {
        N_VDestroy(v);
        v = NULL;
    }
    return v;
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

void *ta_cvode_create(SUNContext ctx, CVRhsFn f, N_Vector y0, void *user_data, double rel_tol, double abs_tol,
                      long max_steps, CVEwtFn ewt, SUNNonlinearSolver *nls, char *msg, size_t msg_len)
{
    *nls = NULL;
    ta_cvode_fast_serial_ops(y0);
    int flag = 0;
    const char *step = "CVodeCreate";
    void *mem = CVodeCreate(CV_ADAMS, ctx);
    if (!mem)
        goto fail;
    /* CVODE prints its error messages to stderr until told otherwise, and the
     * library must not print: silence it before any call that can fail
     * (CVodeInit's allocations, say), so that errors come back through return
     * codes only.  Only CVodeCreate itself, failing, still prints: it has no
     * memory to hold the setting (SUNDIALS 6.4, cvProcessError with NULL). */
    step = "CVodeSetErrFile";
    if ((flag = CVodeSetErrFile(mem, NULL)) != CV_SUCCESS)
        goto fail;
    step = "CVodeInit";
    if ((flag = CVodeInit(mem, f, 0.0, y0)) != CV_SUCCESS)
        goto fail;
    if (ewt) {
        step = "CVodeWFtolerances";
        flag = CVodeWFtolerances(mem, ewt);
    } else {
        step = "CVodeSStolerances";
        flag = CVodeSStolerances(mem, rel_tol, abs_tol);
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
    if ((flag = CVodeSetMaxNumSteps(mem, max_steps)) != CV_SUCCESS)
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

/* ------------------------------------------- compiled vector operations */

#define DATA(v) NV_DATA_S(v)
#define LEN(v) NV_LENGTH_S(v)

static void op_linearsum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z)
{
    const sunindextype n = LEN(x);
    const sunrealtype *xd = DATA(x), *yd = DATA(y);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0; i < n; i++)
        zd[i] = a * xd[i] + b * yd[i];
}

static void op_const(sunrealtype c, N_Vector z)
{
    const sunindextype n = LEN(z);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0; i < n; i++)
        zd[i] = c;
}

static void op_prod(N_Vector x, N_Vector y, N_Vector z)
{
    const sunindextype n = LEN(x);
    const sunrealtype *xd = DATA(x), *yd = DATA(y);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0; i < n; i++)
        zd[i] = xd[i] * yd[i];
}

static void op_div(N_Vector x, N_Vector y, N_Vector z)
{
    const sunindextype n = LEN(x);
    const sunrealtype *xd = DATA(x), *yd = DATA(y);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0; i < n; i++)
        zd[i] = xd[i] / yd[i];
}

static void op_scale(sunrealtype c, N_Vector x, N_Vector z)
{
    const sunindextype n = LEN(x);
    const sunrealtype *xd = DATA(x);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0; i < n; i++)
        zd[i] = c * xd[i];
}

static void op_abs(N_Vector x, N_Vector z)
{
    const sunindextype n = LEN(x);
    const sunrealtype *xd = DATA(x);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0; i < n; i++)
        zd[i] = fabs(xd[i]);
}

static void op_inv(N_Vector x, N_Vector z)
{
    const sunindextype n = LEN(x);
    const sunrealtype *xd = DATA(x);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0; i < n; i++)
        zd[i] = 1.0 / xd[i];
}

static void op_addconst(N_Vector x, sunrealtype b, N_Vector z)
{
    const sunindextype n = LEN(x);
    const sunrealtype *xd = DATA(x);
    sunrealtype *zd = DATA(z);
    for (sunindextype i = 0; i < n; i++)
        zd[i] = xd[i] + b;
}

static sunrealtype op_dotprod(N_Vector x, N_Vector y)
{
    const sunindextype n = LEN(x);
    const sunrealtype *xd = DATA(x), *yd = DATA(y);
    sunrealtype s = 0.0;
    for (sunindextype i = 0; i < n; i++)
        s += xd[i] * yd[i];
    return s;
}

static sunrealtype op_maxnorm(N_Vector x)
{
    const sunindextype n = LEN(x);
    const sunrealtype *xd = DATA(x);
    sunrealtype m = 0.0;
    for (sunindextype i = 0; i < n; i++)
        if (fabs(xd[i]) > m)
            m = fabs(xd[i]);
    return m;
}

static sunrealtype op_wrmsnorm(N_Vector x, N_Vector w)
{
    const sunindextype n = LEN(x);
    const sunrealtype *xd = DATA(x), *wd = DATA(w);
    sunrealtype s = 0.0;
    for (sunindextype i = 0; i < n; i++)
        s += (xd[i] * wd[i]) * (xd[i] * wd[i]);
    return sqrt(s / (sunrealtype)n);
}

/* z = sum_j c_j X_j, element by element, so z may be any of the X_j */
static int op_linearcombination(int nvec, sunrealtype *c, N_Vector *X, N_Vector z)
{
    const sunindextype n = LEN(z);
    sunrealtype *zd = DATA(z);
    if (nvec == 1) {
        op_scale(c[0], X[0], z);
        return 0;
    }
    if (nvec == 2) {
        op_linearsum(c[0], X[0], c[1], X[1], z);
        return 0;
    }
    for (sunindextype i = 0; i < n; i++) {
        sunrealtype s = c[0] * DATA(X[0])[i];
        for (int j = 1; j < nvec; j++)
            s += c[j] * DATA(X[j])[i];
        zd[i] = s;
    }
    return 0;
}

/* Z_j = a_j x + Y_j */
static int op_scaleaddmulti(int nvec, sunrealtype *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
    for (int j = 0; j < nvec; j++)
        op_linearsum(a[j], x, 1.0, Y[j], Z[j]);
    return 0;
}

void ta_cvode_fast_serial_ops(N_Vector v)
{
    N_Vector_Ops o = v->ops;
    o->nvlinearsum = op_linearsum;
    o->nvconst = op_const;
    o->nvprod = op_prod;
    o->nvdiv = op_div;
    o->nvscale = op_scale;
    o->nvabs = op_abs;
    o->nvinv = op_inv;
    o->nvaddconst = op_addconst;
    o->nvdotprod = op_dotprod;
    o->nvmaxnorm = op_maxnorm;
    if (o->nvwrmsnorm == N_VWrmsNorm_Serial) /* not a norm of the caller's own */
        o->nvwrmsnorm = op_wrmsnorm;
    o->nvlinearcombination = op_linearcombination;
    o->nvscaleaddmulti = op_scaleaddmulti;
}
