/*
 * test_alloc.c - allocation-failure injection, in the manner of SQLite's
 * test_malloc: every allocation an operation makes is counted, then the
 * operation is run again once for every N, failing the Nth allocation (and,
 * in the persistent mode, every one after it).  Each run must
 *   - not crash (ASan and UBSan in `make sanitize`),
 *   - free everything it allocated: a set of the live blocks, vectors, CVODE
 *     and NLopt objects made during the run must be empty at its end (and
 *     LeakSanitizer checks the rest in `make sanitize`),
 *   - print nothing (library code never prints; CVODE's messages are silenced),
 *   - return a non-OK status with a message, or, when the failure was of an
 *     allocation the operation can do without, TA_OK with results equal bit
 *     for bit to the reference run's: never a success with garbage.
 * Oracle: the reference run of the same operation without failures.
 *
 * How: the program is linked with ld's --wrap for the allocators the
 * library's objects call (see the Makefile rule for test_alloc), so that those
 * calls reach the __wrap_ functions below; the vectors CVODE clones inside its
 * own library are counted too (not failed: see hooked_clone), through the
 * clone operation of the vectors the library makes (each clone copies its
 * parent's operations).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cvode/cvode.h>
#include <nlopt.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "ta_audit.h"
#include "ta_centreline.h"
#include "ta_profile.h"
#include "ta_report.h"
#include "ta_search.h"
#include "ta_sim.h"
#include "test_util.h"

/* ------------------------------------------------------------ the injector */

static struct {
    int on;             /* counting (only inside the operation under test) */
    long count;         /* allocations counted since the operation started */
    long fail_at;       /* 0: none fails; else the index of the one that fails */
    int persist;        /* fail every allocation from fail_at on */
    long failed;        /* failures injected */
    long vec_longer;    /* > 0: fail every N_VNew_Serial longer than this instead */
} inj;

static int should_fail(void)
{
    if (!inj.on)
        return 0;
    long n = ++inj.count;
    if (inj.fail_at > 0 && (n == inj.fail_at || (inj.persist && n > inj.fail_at))) {
        inj.failed++;
        return 1;
    }
    return 0;
}

/* The live set: what was made while counting and is not yet freed, by kind. */
enum { K_HEAP = 1, K_VECTOR, K_CVODE, K_CONTEXT, K_NLS, K_NLOPT };
static const char *const KIND_NAME[] = {"", "heap block", "N_Vector", "CVODE memory", "SUNContext",
                                        "nonlinear solver", "NLopt object"};
enum { LIVE_CAP = 1 << 16 };
static struct {
    const void *p;
    int kind; /* 0 empty, -1 removed */
} live[LIVE_CAP];
static long live_n;

static size_t slot_of(const void *p) { return (size_t)(((uintptr_t)p >> 4) * 0x9E3779B97F4A7C15ull) & (LIVE_CAP - 1); }

static void live_add(const void *p, int kind)
{
    if (!inj.on || !p)
        return;
    size_t i = slot_of(p);
    while (live[i].kind > 0)
        i = (i + 1) & (LIVE_CAP - 1);
    live[i].p = p;
    live[i].kind = kind;
    live_n++;
}

static void live_remove(const void *p)
{
    if (!p)
        return;
    for (size_t i = slot_of(p), k = 0; k < LIVE_CAP && live[i].kind != 0; i = (i + 1) & (LIVE_CAP - 1), k++)
        if (live[i].kind > 0 && live[i].p == p) {
            live[i].kind = -1;
            live_n--;
            return;
        }
}

static void live_clear(void)
{
    memset(live, 0, sizeof live);
    live_n = 0;
}

/* the first live object's kind name, for the failure message */
static const char *live_first(void)
{
    for (size_t i = 0; i < LIVE_CAP; i++)
        if (live[i].kind > 0)
            return KIND_NAME[live[i].kind];
    return "none";
}

/* --- the C allocator */
void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);

void *__wrap_malloc(size_t n)
{
    if (should_fail())
        return NULL;
    void *p = __real_malloc(n);
    live_add(p, K_HEAP);
    return p;
}

void *__wrap_calloc(size_t n, size_t size)
{
    if (should_fail())
        return NULL;
    void *p = __real_calloc(n, size);
    live_add(p, K_HEAP);
    return p;
}

void *__wrap_realloc(void *p, size_t n)
{
    if (should_fail())
        return NULL; /* p stays valid, as realloc leaves it */
    void *q = __real_realloc(p, n);
    if (q) {
        live_remove(p);
        live_add(q, K_HEAP);
    }
    return q;
}

void __wrap_free(void *p)
{
    live_remove(p);
    __real_free(p);
}

/* --- SUNDIALS vectors: ours (N_VNew_Serial, N_VClone) and CVODE's clones,
 * through the operations every clone inherits */
N_Vector __real_N_VNew_Serial(sunindextype n, SUNContext ctx);
N_Vector __real_N_VClone(N_Vector w);

static void hooked_destroy(N_Vector v)
{
    live_remove(v);
    N_VDestroy_Serial(v);
}

/* CVODE's clones are counted in the live set but never failed: SUNDIALS 6.4's
 * N_VClone writes through the clone before checking it for NULL (fixed in
 * 7.1), so no caller could survive that failure. */
static N_Vector hooked_clone(N_Vector w)
{
    N_Vector v = N_VClone_Serial(w); /* copies w's operations, these hooks included */
    live_add(v, K_VECTOR);
    return v;
}

N_Vector __wrap_N_VNew_Serial(sunindextype n, SUNContext ctx)
{
    if (inj.on && inj.vec_longer > 0 && n > inj.vec_longer) {
        inj.failed++;
        return NULL;
    }
    if (should_fail())
        return NULL;
    N_Vector v = __real_N_VNew_Serial(n, ctx);
    if (v) {
        v->ops->nvclone = hooked_clone;
        v->ops->nvdestroy = hooked_destroy;
        live_add(v, K_VECTOR);
    }
    return v;
}

/* The library must not call N_VClone (ta_cvode_clone instead, see above):
 * counted, and the driver fails the test if it happens. */
static long vclone_calls;
N_Vector __wrap_N_VClone(N_Vector w)
{
    vclone_calls += inj.on;
    return w->ops->nvclone(w);
}

/* --- SUNDIALS objects */
int __real_SUNContext_Create(void *comm, SUNContext *ctx);
int __real_SUNContext_Free(SUNContext *ctx);
void *__real_CVodeCreate(int lmm, SUNContext ctx);
void __real_CVodeFree(void **mem);
int __real_CVodeRootInit(void *mem, int nrtfn, CVRootFn g);
char *__real_CVodeGetReturnFlagName(long flag);
SUNNonlinearSolver __real_SUNNonlinSol_FixedPoint(N_Vector y, int m, SUNContext ctx);
int __real_SUNNonlinSolFree(SUNNonlinearSolver nls);

int __wrap_SUNContext_Create(void *comm, SUNContext *ctx)
{
    if (should_fail()) {
        *ctx = NULL;
        return -1;
    }
    int flag = __real_SUNContext_Create(comm, ctx);
    if (flag == 0)
        live_add(*ctx, K_CONTEXT);
    return flag;
}

int __wrap_SUNContext_Free(SUNContext *ctx)
{
    if (ctx)
        live_remove(*ctx);
    return __real_SUNContext_Free(ctx);
}

void *__wrap_CVodeCreate(int lmm, SUNContext ctx)
{
    if (should_fail())
        return NULL;
    void *mem = __real_CVodeCreate(lmm, ctx);
    live_add(mem, K_CVODE);
    return mem;
}

void __wrap_CVodeFree(void **mem)
{
    if (mem)
        live_remove(*mem);
    __real_CVodeFree(mem);
}

/* CVodeInit allocates CVODE's vectors, which cannot be failed (hooked_clone):
 * a failure is injected by calling it with no vector, so that CVODE reports
 * it through its error handler as it would an allocation failure.  The
 * handler prints unless ta_cvode_create silenced it first. */
int __real_CVodeInit(void *mem, CVRhsFn f, sunrealtype t0, N_Vector y0);
int __wrap_CVodeInit(void *mem, CVRhsFn f, sunrealtype t0, N_Vector y0)
{
    return __real_CVodeInit(mem, f, t0, should_fail() ? NULL : y0);
}

int __wrap_CVodeRootInit(void *mem, int nrtfn, CVRootFn g)
{
    return should_fail() ? CV_MEM_FAIL : __real_CVodeRootInit(mem, nrtfn, g);
}

char *__wrap_CVodeGetReturnFlagName(long flag)
{
    return should_fail() ? NULL : __real_CVodeGetReturnFlagName(flag); /* CVODE's malloc, our free */
}

SUNNonlinearSolver __wrap_SUNNonlinSol_FixedPoint(N_Vector y, int m, SUNContext ctx)
{
    if (should_fail())
        return NULL;
    SUNNonlinearSolver nls = __real_SUNNonlinSol_FixedPoint(y, m, ctx);
    live_add(nls, K_NLS);
    return nls;
}

int __wrap_SUNNonlinSolFree(SUNNonlinearSolver nls)
{
    live_remove(nls);
    return __real_SUNNonlinSolFree(nls);
}

/* --- NLopt: the object, and the calls that allocate inside it */
nlopt_opt __real_nlopt_create(nlopt_algorithm a, unsigned n);
void __real_nlopt_destroy(nlopt_opt o);
nlopt_result __real_nlopt_optimize(nlopt_opt o, double *x, double *f);
nlopt_result __real_nlopt_add_inequality_constraint(nlopt_opt o, nlopt_func fc, void *data, double tol);
nlopt_result __real_nlopt_set_initial_step(nlopt_opt o, const double *dx);
nlopt_result __real_nlopt_set_xtol_abs1(nlopt_opt o, double tol);

nlopt_opt __wrap_nlopt_create(nlopt_algorithm a, unsigned n)
{
    if (should_fail())
        return NULL;
    nlopt_opt o = __real_nlopt_create(a, n);
    live_add(o, K_NLOPT);
    return o;
}

void __wrap_nlopt_destroy(nlopt_opt o)
{
    live_remove(o);
    __real_nlopt_destroy(o);
}

nlopt_result __wrap_nlopt_optimize(nlopt_opt o, double *x, double *f)
{
    return should_fail() ? NLOPT_OUT_OF_MEMORY : __real_nlopt_optimize(o, x, f);
}

nlopt_result __wrap_nlopt_add_inequality_constraint(nlopt_opt o, nlopt_func fc, void *data, double tol)
{
    return should_fail() ? NLOPT_OUT_OF_MEMORY : __real_nlopt_add_inequality_constraint(o, fc, data, tol);
}

nlopt_result __wrap_nlopt_set_initial_step(nlopt_opt o, const double *dx)
{
    return should_fail() ? NLOPT_OUT_OF_MEMORY : __real_nlopt_set_initial_step(o, dx);
}

nlopt_result __wrap_nlopt_set_xtol_abs1(nlopt_opt o, double tol)
{
    return should_fail() ? NLOPT_OUT_OF_MEMORY : __real_nlopt_set_xtol_abs1(o, tol);
}

/* ------------------------------------------------------- the test driver */

/* An operation under test: runs once, writes its results into *res (a struct
 * of the operation's own) and returns its status, with the message in msg.
 * equal() compares two results bit for bit. */
typedef struct {
    const char *name;
    ta_status (*run)(void *res, char *msg, size_t msg_len);
    int (*equal)(const void *a, const void *b);
    size_t res_size;
} operation;

/* Run op once with the injector as set; checks the common rules.  Returns the
 * status.  fail_n names the run in messages. */
static ta_status run_once(const operation *op, void *res, const void *ref, long fail_n, int persist)
{
    char msg[512] = "";
    memset(res, 0, op->res_size);
    fflush(stderr);
    FILE *err = tmpfile();
    assert_non_null(err);
    int saved = dup(2);
    assert_true(saved >= 0);
    assert_true(dup2(fileno(err), 2) >= 0);
    live_clear();
    inj.count = 0;
    inj.failed = 0;
    inj.fail_at = fail_n;
    inj.persist = persist;
    inj.on = 1;
    ta_status st = op->run(res, msg, sizeof msg);
    inj.on = 0;
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    long printed = (fseek(err, 0, SEEK_END) == 0) ? ftell(err) : -1;
    fclose(err);
    const char *mode = persist ? "persistent" : "once";
    if (vclone_calls) {
        print_error("%s: the library called N_VClone, which crashes when memory runs out (SUNDIALS 6.4)\n",
                    op->name);
        fail();
    }
    if (live_n != 0) {
        print_error("%s, allocation %ld failing (%s): %ld objects not freed (first: %s); status %d\n", op->name,
                    fail_n, mode, live_n, live_first(), (int)st);
        fail();
    }
    if (printed != 0) {
        print_error("%s, allocation %ld failing (%s): %ld bytes printed to stderr\n", op->name, fail_n, mode,
                    printed);
        fail();
    }
    if (st != TA_OK) {
        if (msg[0] == '\0') {
            print_error("%s, allocation %ld failing (%s): status %d without a message\n", op->name, fail_n, mode,
                        (int)st);
            fail();
        }
    } else if (ref && !op->equal(res, ref)) {
        print_error("%s, allocation %ld failing (%s): TA_OK with results unlike the reference run's\n", op->name,
                    fail_n, mode);
        fail();
    }
    return st;
}

/* The reference run, then the run failing allocation N for every N, once and
 * persistently.  Prints the count, and how many runs failed and how many
 * succeeded (each of those with the reference's results). */
static void exercise(const operation *op)
{
    void *ref = calloc(1, op->res_size), *res = calloc(1, op->res_size);
    assert_non_null(ref);
    assert_non_null(res);
    assert_int_equal(run_once(op, ref, NULL, 0, 0), TA_OK);
    const long total = inj.count;
    assert_true(total > 0);
    long ok[2] = {0, 0}, bad[2] = {0, 0};
    for (int persist = 0; persist < 2; persist++)
        for (long n = 1; n <= total; n++) {
            ta_status st = run_once(op, res, ref, n, persist);
            if (inj.failed == 0) {
                print_error("%s: allocation %ld of %ld was never reached: the operation is not deterministic\n",
                            op->name, n, total);
                fail();
            }
            (st == TA_OK ? ok : bad)[persist]++;
        }
    print_message("%s: %ld allocations; failing each once: %ld errors, %ld successes equal to the reference; "
                  "persistently: %ld errors, %ld successes\n",
                  op->name, total, bad[0], ok[0], bad[1], ok[1]);
    /* every operation starts by making its solver or its profile: failing the
     * first allocation can never be survived */
    assert_true(bad[0] >= 1 && bad[1] >= 1);
    free(ref);
    free(res);
}

/* --------------------------------------------------------- the operations */

static int results_equal(const ta_sim_result *a, const ta_sim_result *b, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        const ta_sim_result *x = &a[i], *y = &b[i];
        const double xv[] = {x->contact_time_s, x->release_u_rad, x->release_latitude_rad, x->release_height_m,
                             x->launch_vertical_speed_mps, x->com_vertical_speed_mps, x->release_speed_mps,
                             x->zenith_height_m, x->time_to_zenith_s, x->distance_to_zenith_m,
                             x->normal_force_entry_N, x->normal_force_release_N, x->contact_path_length_m,
                             x->energy_drift_rel, x->angular_momentum_drift_rel};
        const double yv[] = {y->contact_time_s, y->release_u_rad, y->release_latitude_rad, y->release_height_m,
                             y->launch_vertical_speed_mps, y->com_vertical_speed_mps, y->release_speed_mps,
                             y->zenith_height_m, y->time_to_zenith_s, y->distance_to_zenith_m,
                             y->normal_force_entry_N, y->normal_force_release_N, y->contact_path_length_m,
                             y->energy_drift_rel, y->angular_momentum_drift_rel};
        if (x->event != y->event || x->steps != y->steps || memcmp(xv, yv, sizeof xv) != 0)
            return 0;
    }
    return 1;
}

static int all_zero(const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; i++)
        if (c[i])
            return 0;
    return 1;
}

static void whistler(ta_sim_input *in, double angle_deg, double friction)
{
    ta_sim_input_defaults(in);
    ta_surface_torus(&in->surface, 37.875, 0.125);
    in->speed_mps = 39.81;
    in->entry_angle_rad = angle_deg * DEG;
    in->friction_coeff = friction;
}

/* ta_sim_create, ta_sim_run, ta_sim_free */
typedef struct {
    ta_sim_result r;
} single_res;

static ta_status single_run(void *res, char *msg, size_t len, double friction)
{
    single_res *out = res;
    ta_sim *sim;
    ta_status created = ta_sim_create(NULL, &sim, msg, len);
    if (created != TA_OK)
        return created;
    ta_sim_input in;
    whistler(&in, 8.0, friction);
    ta_status st = ta_sim_run(sim, &in, &out->r, 0.0, NULL, NULL);
    if (st != TA_OK) {
        snprintf(msg, len, "%s", ta_sim_error(sim));
        if (!all_zero(&out->r, sizeof out->r))
            snprintf(msg, len, "a failed run left a result that is not zeroed");
    }
    ta_sim_free(sim);
    return st;
}
static ta_status op_run(void *res, char *msg, size_t len) { return single_run(res, msg, len, 0.0); }
static ta_status op_run_friction(void *res, char *msg, size_t len) { return single_run(res, msg, len, 0.02); }
static int single_equal(const void *a, const void *b)
{
    return results_equal(&((const single_res *)a)->r, &((const single_res *)b)->r, 1);
}

/* ta_sim_run with its time history kept in a ta_sample_list: a sample that
 * cannot be kept stops the sampling (oom), never the run or its result */
typedef struct {
    ta_sim_result r;
    size_t count;
    int oom;
} sampled_res;

static ta_status op_run_sampled(void *res, char *msg, size_t len)
{
    sampled_res *out = res;
    ta_sim *sim;
    ta_status created = ta_sim_create(NULL, &sim, msg, len);
    if (created != TA_OK)
        return created;
    ta_sim_input in;
    whistler(&in, 8.0, 0.0);
    ta_sample_list l = {NULL, 0, 0, 0, false, false};
    ta_status st = ta_sim_run(sim, &in, &out->r, 1e-4, ta_sample_list_keep, &l);
    if (st != TA_OK)
        snprintf(msg, len, "%s", ta_sim_error(sim));
    out->count = l.count;
    out->oom = l.oom;
    ta_sample_list_free(&l);
    ta_sim_free(sim);
    return st;
}
static int sampled_equal(const void *a, const void *b)
{
    const sampled_res *x = a, *y = b;
    /* the run's result is the reference's; the samples stop early only with oom set */
    return results_equal(&x->r, &y->r, 1) && (x->count == y->count ? !x->oom : x->oom && x->count < y->count);
}

/* ta_sim_run_batch of 70 inputs (an ensemble of 64 and one of 6), half with
 * friction in the second ensemble; with and without a status array */
enum { NB = 70 };
typedef struct {
    ta_sim_result r[NB];
    ta_status status[NB];
} batch_res;

static void batch_inputs(ta_sim_input *in)
{
    for (int i = 0; i < NB; i++)
        whistler(&in[i], 2.0 + 0.15 * i, i >= 64 && i % 2 ? 0.02 : 0.0);
}

static ta_status batch_run(void *res, char *msg, size_t len, int with_status)
{
    batch_res *out = res;
    ta_sim *sim;
    ta_status created = ta_sim_create(NULL, &sim, msg, len);
    if (created != TA_OK)
        return created;
    ta_sim_input in[NB];
    batch_inputs(in);
    ta_status st = ta_sim_run_batch(sim, in, NB, out->r, with_status ? out->status : NULL);
    if (st != TA_OK)
        snprintf(msg, len, "%s", ta_sim_error(sim));
    if (with_status) {
        /* the batch's contract: its status is the first trajectory's that
         * failed, and a failed trajectory's result is zeroed */
        ta_status first = TA_OK;
        for (int i = 0; i < NB; i++) {
            if (out->status[i] != TA_OK && first == TA_OK)
                first = out->status[i];
            if (out->status[i] != TA_OK && !all_zero(&out->r[i], sizeof out->r[i]))
                snprintf(msg, len, "trajectory %d failed (%d) but its result is not zeroed", i, (int)out->status[i]);
        }
        if (first != st) {
            snprintf(msg, len, "the batch returned %d, its first failed trajectory %d", (int)st, (int)first);
            st = st == TA_OK ? TA_ERR_NUMERIC : st;
            memset(out, 0xff, sizeof *out); /* cannot equal the reference */
        }
    }
    ta_sim_free(sim);
    return st;
}
static ta_status op_batch(void *res, char *msg, size_t len) { return batch_run(res, msg, len, 1); }
static ta_status op_batch_nostatus(void *res, char *msg, size_t len) { return batch_run(res, msg, len, 0); }
static int batch_equal(const void *a, const void *b)
{
    const batch_res *x = a, *y = b;
    return results_equal(x->r, y->r, NB) && memcmp(x->status, y->status, sizeof x->status) == 0;
}

/* ta_angle_searches: the envelope's worst angle and the critical angle */
typedef struct {
    ta_worst worst;
    ta_critical crit;
} search_res;

static ta_status op_angle_searches(void *res, char *msg, size_t len)
{
    search_res *out = res;
    ta_sim *sim;
    ta_status created = ta_sim_create(NULL, &sim, msg, len);
    if (created != TA_OK)
        return created;
    ta_sim_input in;
    whistler(&in, 8.0, 0.0);
    ta_status st = ta_angle_searches(sim, &in, 4.0, 9.0, 1.0, 30.0, &out->worst, &out->crit, msg, len);
    ta_sim_free(sim);
    return st;
}
static int search_equal(const void *a, const void *b)
{
    const search_res *x = a, *y = b;
    return x->worst.angle_deg == y->worst.angle_deg && results_equal(&x->worst.at_worst, &y->worst.at_worst, 1) &&
           x->crit.found == y->crit.found && x->crit.angle_deg == y->crit.angle_deg &&
           x->crit.zenith_height_m == y->crit.zenith_height_m;
}

/* ta_worst_case_search over a tolerance box (speed and fillet radius) */
typedef struct {
    ta_worst_case w;
} wc_res;

static ta_status op_worst_case(void *res, char *msg, size_t len)
{
    wc_res *out = res;
    ta_sim *sim;
    ta_status created = ta_sim_create(NULL, &sim, msg, len);
    if (created != TA_OK)
        return created;
    ta_sim_input base;
    whistler(&base, 8.0, 0.0);
    ta_params nominal = {8.0, 39.81, 1.0, {0}};
    ta_tolerances tol;
    memset(&tol, 0, sizeof tol);
    tol.fillet_radius_m = 0.01;
    tol.speed_mps = 1.0;
    ta_status st = ta_worst_case_search(sim, &base, &nominal, &tol, 6.0, 9.0, 0.0, &out->w, msg, len);
    ta_sim_free(sim);
    return st;
}
static int wc_equal(const void *a, const void *b)
{
    const ta_worst_case *x = &((const wc_res *)a)->w, *y = &((const wc_res *)b)->w;
    return x->computed == y->computed && x->zenith_height_m == y->zenith_height_m && x->margin_m == y->margin_m &&
           memcmp(&x->at, &y->at, sizeof x->at) == 0 && x->has_critical == y->has_critical &&
           x->critical_angle_deg == y->critical_angle_deg && x->simulations == y->simulations;
}

/* ta_speed_solver_create, ta_speed_predict with samples and queries, free */
typedef struct {
    ta_speed_result r;
    ta_speed_query q[2];
    double last_speed_mps;
    size_t samples;
} speed_res;

static int count_speed_sample(const ta_speed_sample *s, void *ctx)
{
    speed_res *out = ctx;
    out->samples++;
    out->last_speed_mps = s->speed_mps;
    return 0;
}

static ta_status op_speed_predict(void *res, char *msg, size_t len)
{
    speed_res *out = res;
    ta_speed_solver *sv = ta_speed_solver_create(NULL, msg, len);
    if (!sv)
        return TA_ERR_NOMEM;
    ta_grade_point grade[] = {{0.0, 12.0}, {150.0, 10.0}, {300.0, 14.0}, {500.0, 8.0}};
    ta_curve curves[] = {{40.0, 60.0, 25.0, 10.0, TA_CURVE_LEFT}, {200.0, 90.0, 40.0, 20.0, TA_CURVE_RIGHT},
                         {350.0, 50.0, 20.0, 0.0, TA_CURVE_LEFT}};
    ta_centreline c = {5.0, grade, 4, curves, 3};
    ta_speed_params p = {110.0, 0.004, 0.08, 1.2, TA_GRAVITY_MPS2};
    out->q[0].station_m = 420.0;
    out->q[1].station_m = 100.0;
    ta_status st = ta_speed_predict(sv, &c, &p, 10.0, count_speed_sample, out, out->q, 2, &out->r);
    if (st != TA_OK)
        snprintf(msg, len, "%s", ta_speed_error(sv));
    ta_speed_solver_free(sv);
    return st;
}
static int speed_equal(const void *a, const void *b)
{
    const speed_res *x = a, *y = b;
    const ta_speed_result *u = &x->r, *v = &y->r;
    int same = u->max_speed_mps == v->max_speed_mps && u->max_speed_station_m == v->max_speed_station_m &&
               u->max_g_load == v->max_g_load && u->max_g_load_station_m == v->max_g_load_station_m &&
               u->stopped == v->stopped && u->finish_time_s == v->finish_time_s &&
               u->finish_speed_mps == v->finish_speed_mps && u->n_pieces == v->n_pieces && u->steps == v->steps;
    for (int i = 0; i < 2; i++)
        same = same && x->q[i].reached == y->q[i].reached && x->q[i].at.speed_mps == y->q[i].at.speed_mps &&
               x->q[i].at.time_s == y->q[i].at.time_s && x->q[i].at.g_load == y->q[i].at.g_load;
    return same && x->samples == y->samples && x->last_speed_mps == y->last_speed_mps;
}

/* ta_profile_create on a surveyed quarter circle (Whistler's r = 0.125 m, 5 mm
 * apart), its surface, and a simulation on it */
typedef struct {
    ta_profile_fit fit;
    double noise_m, smoothing;
    ta_sim_result r;
} profile_res;

static ta_status op_profile(void *res, char *msg, size_t len)
{
    profile_res *out = res;
    double y[400], z[400];
    size_t n = 0;
    for (int i = 0; i < 96; i++, n++) {
        y[n] = -0.6 + i * 0.005;
        z[n] = 0.0;
    }
    for (int i = 1; i < 40; i++, n++) {
        y[n] = -0.125 + 0.125 * sin(i * M_PI / 80);
        z[n] = 0.125 - 0.125 * cos(i * M_PI / 80);
    }
    for (int i = 0; i < 176; i++, n++) {
        y[n] = 0.0;
        z[n] = 0.125 + i * 0.005;
    }
    ta_profile *p = NULL;
    ta_status st = ta_profile_create(y, z, n, &p, msg, len);
    if (st != TA_OK)
        return st;
    out->fit = *ta_profile_get_fit(p);
    out->noise_m = ta_profile_noise_m(p);
    out->smoothing = ta_profile_smoothing(p);
    ta_sim_input in;
    whistler(&in, 8.0, 0.0);
    st = ta_profile_surface(p, 37.875, 0.0, &in.surface, msg, len);
    if (st == TA_OK) {
        ta_sim *sim;
        st = ta_sim_create(NULL, &sim, msg, len);
        if (st == TA_OK) {
            st = ta_sim_run(sim, &in, &out->r, 0.0, NULL, NULL);
            if (st != TA_OK)
                snprintf(msg, len, "%s", ta_sim_error(sim));
            ta_sim_free(sim);
        }
    }
    ta_profile_free(p);
    return st;
}
static int profile_equal(const void *a, const void *b)
{
    const profile_res *x = a, *y = b;
    const ta_profile_fit *f = &x->fit, *g = &y->fit;
    const double fv[] = {f->fillet_radius_m, f->floor_z_m, f->wall_y_m, f->rms_residual_m, f->non_circularity,
                         f->toe_y_m, f->toe_z_m, f->top_y_m, f->top_z_m};
    const double gv[] = {g->fillet_radius_m, g->floor_z_m, g->wall_y_m, g->rms_residual_m, g->non_circularity,
                         g->toe_y_m, g->toe_z_m, g->top_y_m, g->top_z_m};
    return memcmp(fv, gv, sizeof fv) == 0 && f->n_points == g->n_points && x->noise_m == y->noise_m &&
           x->smoothing == y->smoothing && results_equal(&x->r, &y->r, 1);
}

#define OPERATION(name, run, equal, type) {name, run, equal, sizeof(type)}

/* ta_audit_track on a loaded track (one thread), its JSON report the result:
 * the searches, the worst case, the sensitivities and the verdicts together */
static ta_track audit_track;
static ta_rules audit_rules;
static const char *audit_file;
typedef struct {
    char json[1 << 16];
    size_t len;
} audit_res;

static ta_status op_audit(void *res, char *msg, size_t len)
{
    audit_res *out = res;
    ta_sim *sim;
    ta_status created = ta_sim_create(NULL, &sim, msg, len);
    if (created != TA_OK)
        return created;
    ta_diag_list diags;
    ta_diag_init(&diags);
    ta_audit_options o;
    ta_audit_options_defaults(&o);
    o.threads = 1;
    ta_track_audit a;
    ta_status st = ta_audit_track(sim, &audit_track, &audit_rules, &o, &a, &diags);
    if (st == TA_OK) {
        FILE *mf = fmemopen(out->json, sizeof out->json, "w");
        ta_audit_run run = {"test", &audit_rules, &a, 1, 1.0};
        ta_write_audit_json(mf, &run);
        out->len = (size_t)ftell(mf);
        fclose(mf);
        ta_track_audit_free(&a);
    } else {
        snprintf(msg, len, "%s", diags.count ? diags.items[0].message : "(no diagnostic)");
    }
    ta_diag_free(&diags);
    ta_sim_free(sim);
    return st;
}
static int audit_equal(const void *a, const void *b)
{
    const audit_res *x = a, *y = b;
    return x->len == y->len && memcmp(x->json, y->json, x->len) == 0;
}

static void test_audit(void **state)
{
    (void)state;
    ta_diag_list diags;
    ta_diag_init(&diags);
    audit_file = "tracks/whistler-2010.yaml";
    assert_int_equal(ta_track_load(audit_file, &audit_track, &diags), TA_OK);
    assert_int_equal(ta_rules_load("rules/containment.yaml", &audit_rules, &diags), TA_OK);
    const operation op = OPERATION("ta_audit_track", op_audit, audit_equal, audit_res);
    exercise(&op);
    ta_track_free(&audit_track);
    ta_rules_free(&audit_rules);
    ta_diag_free(&diags);
}


static void test_sim_run(void **state)
{
    (void)state;
    const operation ops[] = {
        OPERATION("ta_sim_run", op_run, single_equal, single_res),
        OPERATION("ta_sim_run with friction", op_run_friction, single_equal, single_res),
        OPERATION("ta_sim_run with samples", op_run_sampled, sampled_equal, sampled_res),
    };
    for (size_t i = 0; i < sizeof ops / sizeof ops[0]; i++)
        exercise(&ops[i]);
}

static void test_sim_run_batch(void **state)
{
    (void)state;
    const operation ops[] = {
        OPERATION("ta_sim_run_batch", op_batch, batch_equal, batch_res),
        OPERATION("ta_sim_run_batch without statuses", op_batch_nostatus, batch_equal, batch_res),
    };
    for (size_t i = 0; i < sizeof ops / sizeof ops[0]; i++)
        exercise(&ops[i]);
}

static void test_angle_searches(void **state)
{
    (void)state;
    const operation op = OPERATION("ta_angle_searches", op_angle_searches, search_equal, search_res);
    exercise(&op);
}

static void test_worst_case(void **state)
{
    (void)state;
    const operation op = OPERATION("ta_worst_case_search", op_worst_case, wc_equal, wc_res);
    exercise(&op);
}

static void test_speed_predict(void **state)
{
    (void)state;
    const operation op = OPERATION("ta_speed_predict", op_speed_predict, speed_equal, speed_res);
    exercise(&op);
}

static void test_profile(void **state)
{
    (void)state;
    const operation op = OPERATION("ta_profile_create and a run on it", op_profile, profile_equal, profile_res);
    exercise(&op);
}

/* The reproducer of the batch that reported success after an allocation
 * failure: every vector longer than 6 (any ensemble of two or more
 * trajectories) fails to allocate.  Before the fix ta_sim_run_batch returned
 * TA_OK, every status TA_OK, and results never written. */
static void test_batch_ensemble_out_of_memory(void **state)
{
    (void)state;
    char msg[256];
    ta_sim_settings ode;
    ta_sim_settings_defaults(&ode);
    ode.level_floor_reduction = 0; /* level floors too go to the ensembles under test */
    ta_sim *sim = NULL; /* its single-run ensemble has 5 states */
    assert_int_equal(ta_sim_create(&ode, &sim, msg, sizeof msg), TA_OK);
    ta_sim_input in[8];
    for (int i = 0; i < 8; i++)
        whistler(&in[i], 4.0 + i, 0.0);
    ta_sim_result r[8];
    ta_status status[8];
    memset(r, 0x5a, sizeof r); /* what was there before: must not survive */
    inj.vec_longer = 6;
    live_clear();
    inj.count = 0;
    inj.failed = 0;
    inj.fail_at = 0;
    inj.on = 1;
    ta_status st = ta_sim_run_batch(sim, in, 8, r, status);
    ta_status st_nostatus = ta_sim_run_batch(sim, in, 8, r, NULL);
    inj.on = 0;
    inj.vec_longer = 0;
    assert_true(inj.failed >= 2);
    assert_int_equal(st, TA_ERR_NOMEM);
    assert_int_equal(st_nostatus, TA_ERR_NOMEM);
    assert_non_null(strstr(ta_sim_error(sim), "out of memory"));
    for (int i = 0; i < 8; i++) {
        assert_int_equal(status[i], TA_ERR_NOMEM);
        assert_true(all_zero(&r[i], sizeof r[i]));
    }
    /* the simulator still works for a single run afterwards (oracle: a fresh one) */
    ta_sim_result one, fresh;
    assert_int_equal(ta_sim_run(sim, &in[3], &one, 0.0, NULL, NULL), TA_OK);
    ta_sim *sim2 = NULL;
    assert_int_equal(ta_sim_create(&ode, &sim2, msg, sizeof msg), TA_OK);
    assert_int_equal(ta_sim_run(sim2, &in[3], &fresh, 0.0, NULL, NULL), TA_OK);
    assert_true(results_equal(&one, &fresh, 1));
    ta_sim_free(sim2);
    ta_sim_free(sim);
}

/* The report writers (issue 27): out of memory, every format and every track
 * figure returns TA_ERR_NOMEM, never TA_OK with rows or figures missing.
 * Oracle: the example design under the homologation rules (a speed prediction,
 * a ride with banks and contacts, every section's figures), audited once
 * without injection; then each writer with its k-th allocation failing, k = 1,
 * 2, ... until one injects nothing (then it must give TA_OK and the output of
 * the run without injection).  The writers that return nothing (a section's
 * figure, the speed and calibration commands', the sensitivities) must
 * allocate nothing: out of memory they could not say that they dropped
 * anything. */
static void test_writers(void **state)
{
    (void)state;
    ta_diag_list diags;
    ta_diag_init(&diags);
    ta_track t;
    ta_rules r;
    assert_int_equal(ta_track_load("tests/data/tracks/example-point-mass.yaml", &t, &diags), TA_OK);
    assert_int_equal(ta_rules_load("rules/homologation-point-mass.yaml", &r, &diags), TA_OK);
    /* the envelope's box without its lateral offset (lateral speed, friction and drag stay): the writers
     * meet computed entries reached and not, NOT_CONTAINED, FAILS_WITHIN_TOLERANCE, BANK_OVERTOPPED (not
     * AIRBORNE, a flag and a plan-view mark like an overtop's), the ride and the prediction as with the
     * rules' box, in 2.3 s of auditing instead of 12.5 (what they write, not how the search found it, is
     * tested here) */
    r.ride.lateral_offset_m = 0.0;
    char msg[256];
    ta_sim *sim = NULL;
    assert_int_equal(ta_sim_create(NULL, &sim, msg, sizeof msg), TA_OK);
    ta_audit_options o;
    ta_audit_options_defaults(&o);
    o.threads = 1;
    ta_track_audit a;
    assert_int_equal(ta_audit_track(sim, &t, &r, &o, &a, &diags), TA_OK);
    assert_true(a.has_ride && a.ride.n_banks > 0);
    ta_section_figures *figs = calloc(a.n_findings, sizeof *figs);
    assert_non_null(figs);
    for (size_t k = 0; k < a.n_findings; k++)
        assert_int_equal(ta_section_figures_compute(sim, &r, &a.findings[k], &figs[k], msg, sizeof msg), TA_OK);
    ta_section_figures *const track_figs[1] = {figs};
    ta_audit_run run = {"test", &r, &a, 1, 1.0};
    ta_report_doc doc = {&run, NULL, track_figs, "example-design"};
    static char want[1 << 20], got[1 << 20];
    int writers = 0, failures = 0;
    for (size_t f = 0; f < ta_report_format_count + TA_TRACK_FIG_KIND_COUNT; f++) {
        const int is_fig = f >= ta_report_format_count;
        const ta_track_fig_kind kind = (ta_track_fig_kind)(f - ta_report_format_count);
        if (is_fig && !ta_track_fig_applies(&a, kind))
            continue;
        FILE *mf = fmemopen(want, sizeof want, "w");
        ta_status st0 = is_fig ? ta_write_track_figure_svg(mf, &doc, 0, kind) : ta_report_formats[f].write(mf, &doc);
        long want_len = ftell(mf);
        fclose(mf);
        assert_int_equal(st0, TA_OK);
        assert_true(want_len > 0 && (size_t)want_len < sizeof want); /* whole, not cut at the buffer's end */
        writers++;
        for (long k = 1;; k++) {
            mf = fmemopen(got, sizeof got, "w");
            inj.count = 0;
            inj.failed = 0;
            inj.fail_at = k;
            inj.persist = 0;
            inj.on = 1;
            ta_status st = is_fig ? ta_write_track_figure_svg(mf, &doc, 0, kind) : ta_report_formats[f].write(mf, &doc);
            inj.on = 0;
            long got_len = ftell(mf);
            fclose(mf);
            if (!inj.failed) { /* past the writer's last allocation */
                assert_int_equal(st, TA_OK);
                assert_true(got_len == want_len && memcmp(got, want, (size_t)want_len) == 0);
                break;
            }
            failures++;
            if (st != TA_ERR_NOMEM)
                fail_msg("%s: allocation %ld failed, status %d (not TA_ERR_NOMEM)",
                         is_fig ? ta_track_fig_kind_name(kind) : ta_report_formats[f].name, k, (int)st);
        }
    }
    print_message("writers: %d (formats and track figures), %d injected failures, each TA_ERR_NOMEM\n", writers,
                  failures);
    assert_true(failures > 0);
    /* the writers that return nothing allocate nothing */
    FILE *mf = fmemopen(got, sizeof got, "w");
    int figures = 0;
    inj.count = 0;
    inj.fail_at = 0;
    inj.on = 1;
    for (size_t k = 0; k < a.n_findings; k++)
        for (int kind = 0; kind < TA_FIG_KIND_COUNT; kind++)
            if (ta_fig_applies(&figs[k], (ta_fig_kind)kind)) {
                ta_write_figure_svg(mf, &doc, 0, k, (ta_fig_kind)kind);
                figures++;
            }
    assert_true(a.has_speed_prediction);
    ta_write_speed_json(mf, &t, &a.speed_prediction);
    ta_write_speed_csv(mf, &a.speed_prediction);
    ta_write_speed_text(mf, &t, &a.speed_prediction);
    if (a.has_calibration) {
        ta_write_calibration_json(mf, &t, &a.calibration);
        ta_write_calibration_text(mf, &t, &a.calibration);
    }
    for (size_t k = 0; k < a.n_findings; k++)
        if (a.findings[k].has_sensitivity)
            ta_write_sensitivity_json(mf, &a.findings[k].sensitivity, "");
    inj.on = 0;
    fclose(mf);
    print_message("void writers (%d section figures, speed, calibration, sensitivities): %ld allocations\n", figures,
                  inj.count);
    assert_true(figures > 0);
    assert_int_equal(inj.count, 0);
    for (size_t k = 0; k < a.n_findings; k++)
        ta_section_figures_free(&figs[k]);
    free(figs);
    ta_track_audit_free(&a);
    ta_sim_free(sim);
    ta_rules_free(&r);
    ta_track_free(&t);
    ta_diag_free(&diags);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_batch_ensemble_out_of_memory),
        cmocka_unit_test(test_sim_run),
        cmocka_unit_test(test_sim_run_batch),
        cmocka_unit_test(test_angle_searches),
        cmocka_unit_test(test_worst_case),
        cmocka_unit_test(test_speed_predict),
        cmocka_unit_test(test_profile),
        cmocka_unit_test(test_audit),
        cmocka_unit_test(test_writers),
    };
    if (getenv("TEST_FILTER"))
        cmocka_set_test_filter(getenv("TEST_FILTER"));   /* one test of these: TEST_FILTER=test_audit */
    return cmocka_run_group_tests_name("alloc", tests, NULL, NULL);
}
