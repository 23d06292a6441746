/*
 * envelope.c - the entry envelope of one fillet (issue 16): the worst entry
 * angle of a contact on the section's wall over the ways a run can arrive.
 *
 * The nominal ride (the speed model's fastest end, from the start on the
 * centreline) gives the state window_m before the section.  From there the
 * box of perturbations
 *
 *     x = (dq, dw, mu, C_d A) in [-lateral_offset, +] x [-steering_speed, +]
 *                                x friction range x drag area range
 *
 * starts one ride each (lateral position q_nom + dq, lateral speed w_nom + dw,
 * the nominal speed), ridden to contact_window_m past the section.  Its value
 * f(x) is the largest entry angle of a contact on `side` within
 * contact_window_m of the station, 0 when there is none.  f is piecewise
 * smooth: it jumps where a contact enters or leaves the window, or where a
 * ride meets the other wall first.  So the search is
 *
 *   1. a grid over (dq, dw) at both ends of the speed model (4 x 4 x 2):
 *      it sees every basin of the box at a known resolution;
 *   2. NLopt GN_DIRECT_L over the whole box (a bounded number of rides), a
 *      deterministic global search that refines where f is large;
 *   3. NLopt LN_BOBYQA from the best points of 1 and 2 (on the side's value,
 *      which is smooth inside a basin), bounded by the box.
 *
 * The worst value any ride gave is the result (every ride counts, not only the
 * optimiser's final point).  The rides of all stages are counted.
 *
 * When the nominal ride ends before the window starts (it left the track, or
 * stopped), the windowed rides start on the centreline at the speed the
 * section 9 model predicts there (from_nominal = false); the nominal ride's
 * own event is reported in the flags.
 *
 * The nominal ride is the same for every section of a track: it is ridden
 * once (ta_ride_nominal_create, traced: ride_engine.h), and each envelope
 * resumes it at its last re-initialisation before the window's start, which
 * gives the state there bit for bit as a ride from the start would (an
 * envelope costs its own rides, not also a ride over the track before it:
 * the audit was quadratic in the sections).  Its engine's pieces are shared
 * by every envelope's engine (their own CVODE instances), so an envelope does
 * not rebuild the track's pieces either.
 */
#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>

#include "ride_engine.h"
#include "ride_surface.h"
#include "ta_ride.h"

#define GRID 4                  /* grid stage: GRID x GRID lateral offsets and speeds, at 2 ends */
#define DIRECT_EVALS 80         /* global stage's budget (rides) */
#define LOCAL_EVALS 30          /* local stage's budget per start (rides) */
#define LOCAL_STARTS 2
#define XTOL_ABS 1e-4           /* local stage: box units (m, m/s, -, m^2) scaled to [0, 1] */

void ta_ride_rules_defaults(ta_ride_rules *r)
{
    /* every value a judgement (no source gives one): tracks/README.md */
    r->window_m = 60.0;
    r->lateral_offset_m = 0.3;
    r->steering_speed_mps = 0.5;
    r->contact_window_m = 10.0;
}

/* The nominal ride of a track, shared by its envelopes (read-only once made). */
struct ta_ride_nominal {
    const ta_centreline *c;
    const ta_ride_surface *surf;
    ta_speed_model model;
    double gravity_mps2;
    ta_speed_params fast;       /* the speed model's fastest end */
    ride_engine *proto;         /* its pieces serve every envelope's engine */
    ride_trace *trace;          /* the nominal ride's checkpoints (NULL: none could be kept) */
};

typedef struct {
    ride_engine *eng;
    const ta_ride_nominal *nominal;
    const ta_ride_rules *rules;
    double station, window_start, stop;
    ta_side side;
    ta_ride_start base;             /* the windowed rides' start, before the perturbation */
    double lo[4], hi[4];            /* the box */
    ta_ride_envelope *out;
    ta_status status;
    char *msg;
    size_t msg_len;
    /* the best ride so far */
    double best;
    double best_x[4];
} search;

static void to_box(const search *S, const double *u, double *x)
{
    for (int i = 0; i < 4; i++)
        x[i] = S->lo[i] + u[i] * (S->hi[i] - S->lo[i]);
}

/* One ride at box point x; its value (deg), 0 without a contact that counts. */
static double ride_value(search *S, const double *x)
{
    if (S->status != TA_OK)
        return 0.0;
    ta_ride_start st = S->base;
    st.lateral_m += x[0];
    st.lateral_speed_mps += x[1];
    st.params.friction_coeff = x[2];
    st.params.drag_area_m2 = x[3];
    ta_ride_result r;
    char msg[256];
    ta_status s = ride_engine_run(S->eng, &st, &r, msg, sizeof msg);
    S->out->rides++;
    if (s == TA_ERR_INPUT)
        return 0.0;   /* a perturbed start off the surface (above a wall): no run arrives that way */
    if (s != TA_OK) {
        S->status = ta_fail(S->msg, S->msg_len, s, "ride envelope at station %g m: %s", S->station, msg);
        return 0.0;
    }
    double v = 0.0;
    ta_ride_envelope *o = S->out;
    for (size_t i = 0; i < r.n_contacts; i++) {
        const ta_ride_contact *c = &r.contacts[i];
        if (c->side != S->side || fabs(c->station_m - S->station) > S->rules->contact_window_m)
            continue;
        if (c->entry_angle_deg > v)
            v = c->entry_angle_deg;
        if (!o->reached || c->entry_angle_deg > o->worst_angle_deg) {
            o->reached = true;
            o->worst_angle_deg = c->entry_angle_deg;
            o->speed_mps = c->speed_mps;
            o->station_m = c->station_m;
            o->lateral_offset_m = x[0];
            o->lateral_speed_mps = x[1];
            o->friction_coeff = x[2];
            o->drag_area_m2 = x[3];
        }
    }
    if (r.end == TA_RIDE_END_OVERTOPPED && (!o->overtopped || r.overtop_by_m > o->overtop_by_m)) {
        o->overtopped = true;
        o->overtop_station_m = r.end_station_m;
        o->overtop_by_m = r.overtop_by_m;
        o->overtop_side = r.end_side;
    }
    if (r.end == TA_RIDE_END_AIRBORNE && !o->airborne) {
        o->airborne = true;
        o->airborne_station_m = r.end_station_m;
    }
    if (v > S->best) {
        S->best = v;
        memcpy(S->best_x, x, sizeof S->best_x);
    }
    ta_ride_result_free(&r);
    return v;
}

static double objective(unsigned n, const double *u, double *grad, void *data)
{
    (void)n;
    (void)grad;
    search *S = data;
    double x[4];
    to_box(S, u, x);
    return ride_value(S, x);
}

/* The state window_m before the section: the nominal ride's, or the 1-D
 * model's on the centreline when the nominal ride does not get there. */
static ta_status window_start(search *S, const ta_centreline *c, const ta_speed_params *fast, double gravity,
                              char *msg, size_t msg_len)
{
    const double first = c->grade[0].station_m;
    ta_ride_start st = { .station_m = first, .lateral_m = 0.0, .speed_mps = c->start_speed_mps,
                         .lateral_speed_mps = 0.0, .params = *fast, .sample_interval_m = 0.0,
                         .stop_station_m = S->window_start, .stop_at_contact = false };
    S->base = st;
    S->base.stop_station_m = S->stop;
    S->out->from_nominal = true;
    if (S->window_start <= first + 1e-9)
        return TA_OK;
    ta_ride_result r;
    ta_status s = S->nominal->trace ? ride_engine_resume(S->eng, S->nominal->trace, S->window_start, &r, msg, msg_len)
                                    : ride_engine_run(S->eng, &st, &r, msg, msg_len);
    if (s != TA_OK)
        return s;
    S->out->rides++;   /* the nominal ride to the window (resumed, but that ride) */
    ta_ride_envelope *o = S->out;
    if (r.end == TA_RIDE_END_STATION) {
        S->base.station_m = r.end_station_m;
        S->base.lateral_m = r.end_lateral_m;
        S->base.lateral_speed_mps = r.end_lateral_speed_mps;
        S->base.speed_mps = r.end_speed_mps;
        ta_ride_result_free(&r);
        return TA_OK;
    }
    if (r.end == TA_RIDE_END_OVERTOPPED) {
        o->overtopped = true;
        o->overtop_station_m = r.end_station_m;
        o->overtop_by_m = r.overtop_by_m;
        o->overtop_side = r.end_side;
    } else if (r.end == TA_RIDE_END_AIRBORNE) {
        o->airborne = true;
        o->airborne_station_m = r.end_station_m;
    }
    ta_ride_result_free(&r);
    /* the nominal ride did not arrive: start on the centreline at section 9's speed */
    o->from_nominal = false;
    ta_speed_solver *sv = ta_speed_solver_create(NULL, msg, msg_len);
    if (!sv)
        return TA_ERR_NOMEM;
    ta_speed_query q = { .station_m = S->window_start };
    ta_speed_result res;
    ta_speed_params p = *fast;
    p.gravity_mps2 = gravity;
    s = ta_speed_predict(sv, c, &p, 0.0, NULL, NULL, &q, 1, &res);
    if (s != TA_OK)
        s = ta_fail(msg, msg_len, s, "ride envelope: the speed model: %s", ta_speed_error(sv));
    ta_speed_solver_free(sv);
    if (s != TA_OK)
        return s;
    if (!q.reached)
        return TA_OK;   /* the sled stops before the window: no run arrives (reached stays false) */
    S->base.station_m = S->window_start;
    S->base.speed_mps = q.at.speed_mps;
    return TA_OK;
}

void ta_ride_nominal_free(ta_ride_nominal *n)
{
    if (!n)
        return;
    ride_trace_free(n->trace);
    ride_engine_free(n->proto);
    free(n);
}

/* traced false: no nominal ride now; each envelope rides from the start to
 * its window (ta_ride_envelope_of: one envelope, the ride to its window only) */
static ta_status nominal_make(const ta_centreline *c, const ta_ride_surface *surf, const ta_speed_model *model,
                              double gravity_mps2, bool traced, ta_ride_nominal **out, char *msg, size_t msg_len)
{
    *out = NULL;
    if (!c || !surf || !model || c->n_grade < 2)
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: no centreline or surface");
    ta_ride_nominal *n = calloc(1, sizeof *n);
    if (!n)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for the nominal ride");
    n->c = c;
    n->surf = surf;
    n->model = *model;
    n->gravity_mps2 = gravity_mps2;
    ta_speed_params_fastest(model, gravity_mps2, &n->fast);
    ta_status st = ride_engine_create(c, surf, &n->proto, msg, msg_len);
    if (st != TA_OK) {
        free(n);
        return st;
    }
    /* the nominal ride to the finish, traced.  Its failure is not this
     * call's: an envelope whose window starts before the failure never rides
     * that far (ride_engine_resume fails exactly where the ride from the start
     * would); only what keeps the trace from being made is. */
    if (!traced) {
        *out = n;
        return TA_OK;
    }
    ta_ride_start rs = { .station_m = c->grade[0].station_m, .lateral_m = 0.0, .speed_mps = c->start_speed_mps,
                         .lateral_speed_mps = 0.0, .params = n->fast, .sample_interval_m = 0.0,
                         .stop_station_m = 0.0, .stop_at_contact = false };
    ta_ride_result r;
    char rmsg[256];
    ride_engine_trace(n->proto, &rs, &n->trace, &r, rmsg, sizeof rmsg);
    ta_ride_result_free(&r);
    *out = n;
    return TA_OK;
}

ta_status ta_ride_nominal_create(const ta_centreline *c, const ta_ride_surface *surf, const ta_speed_model *model,
                                 double gravity_mps2, ta_ride_nominal **out, char *msg, size_t msg_len)
{
    return nominal_make(c, surf, model, gravity_mps2, true, out, msg, msg_len);
}

ta_status ta_ride_envelope_of(const ta_centreline *c, const ta_ride_surface *surf, const ta_speed_model *model,
                              double gravity_mps2, const ta_ride_rules *rules, double section_station_m,
                              ta_side side, ta_ride_envelope *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    if (!c || !surf || !model || !rules || c->n_grade < 2)
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: no centreline or surface");
    ta_ride_nominal *n;
    ta_status st = nominal_make(c, surf, model, gravity_mps2, false, &n, msg, msg_len);
    if (st != TA_OK)
        return st;
    st = ta_ride_envelope_from(n, rules, section_station_m, side, out, msg, msg_len);
    ta_ride_nominal_free(n);
    return st;
}

ta_status ta_ride_envelope_from(const ta_ride_nominal *nominal, const ta_ride_rules *rules, double section_station_m,
                                ta_side side, ta_ride_envelope *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    if (!nominal || !rules)
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: no nominal ride or rules");
    const ta_centreline *c = nominal->c;
    const ta_speed_model *model = &nominal->model;
    const double gravity_mps2 = nominal->gravity_mps2;
    const double first = c->grade[0].station_m, last = c->grade[c->n_grade - 1].station_m;
    if (!(isfinite(section_station_m) && section_station_m >= first && section_station_m <= last))
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: station %g m is outside the centreline [%g, %g] m",
                       section_station_m, first, last);
    if (!(rules->window_m > 0.0 && rules->lateral_offset_m >= 0.0 && rules->steering_speed_mps >= 0.0 &&
          rules->contact_window_m > 0.0 && isfinite(rules->window_m + rules->lateral_offset_m +
                                                    rules->steering_speed_mps + rules->contact_window_m)))
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: the ride rules must be finite, window_m and "
                                                   "contact_window_m > 0, the perturbations >= 0");
    search S = { 0 };
    S.rules = rules;
    S.nominal = nominal;
    S.station = section_station_m;
    S.side = side;
    S.out = out;
    S.msg = msg;
    S.msg_len = msg_len;
    S.status = TA_OK;
    S.best = -1.0;
    S.window_start = fmax(first, section_station_m - rules->window_m);
    S.stop = fmin(last, section_station_m + rules->contact_window_m);
    ta_status st = ride_engine_clone(nominal->proto, &S.eng, msg, msg_len);
    if (st != TA_OK)
        return st;
    st = window_start(&S, c, &nominal->fast, gravity_mps2, msg, msg_len);
    if (st != TA_OK || !(S.base.speed_mps > 0.0) || S.stop <= S.base.station_m) {
        ride_engine_free(S.eng);
        return st;
    }
    S.lo[0] = -rules->lateral_offset_m;
    S.hi[0] = rules->lateral_offset_m;
    S.lo[1] = -rules->steering_speed_mps;
    S.hi[1] = rules->steering_speed_mps;
    S.lo[2] = model->friction_coeff.lo;
    S.hi[2] = model->friction_coeff.hi;
    S.lo[3] = model->drag_area_m2.lo;
    S.hi[3] = model->drag_area_m2.hi;

    /* 1. the grid, at both ends of the speed model */
    for (int e = 0; e < 2 && S.status == TA_OK; e++)
        for (int i = 0; i < GRID; i++)
            for (int j = 0; j < GRID; j++) {
                double u[4] = { (double)i / (GRID - 1), (double)j / (GRID - 1), (double)e, (double)e }, x[4];
                to_box(&S, u, x);
                ride_value(&S, x);
            }
    /* 2. the global search */
    double u[4], f;
    double lb[4] = { 0, 0, 0, 0 }, ub[4] = { 1, 1, 1, 1 };
    unsigned dim = 4;
    nlopt_opt opt = S.status == TA_OK ? nlopt_create(NLOPT_GN_DIRECT_L, dim) : NULL;
    if (opt) {
        nlopt_set_lower_bounds(opt, lb);
        nlopt_set_upper_bounds(opt, ub);
        nlopt_set_max_objective(opt, objective, &S);
        nlopt_set_maxeval(opt, DIRECT_EVALS);
        for (int i = 0; i < 4; i++)
            u[i] = 0.5;
        nlopt_optimize(opt, u, &f);   /* its result is in S (every ride counts); a budget stop is normal */
        nlopt_destroy(opt);
    }
    /* 3. local refinement from the best point, then from the best grid corner
     * of the other sign of steering (a second basin) */
    for (int k = 0; k < LOCAL_STARTS && S.status == TA_OK && S.best > 0.0; k++) {
        double x0[4];
        memcpy(x0, S.best_x, sizeof x0);
        if (k == 1)
            x0[1] = -x0[1];
        for (int i = 0; i < 4; i++) {
            double w = S.hi[i] - S.lo[i];
            u[i] = w > 0.0 ? (x0[i] - S.lo[i]) / w : 0.5;
        }
        opt = nlopt_create(NLOPT_LN_BOBYQA, dim);
        if (!opt)
            break;
        nlopt_set_lower_bounds(opt, lb);
        nlopt_set_upper_bounds(opt, ub);
        nlopt_set_max_objective(opt, objective, &S);
        nlopt_set_maxeval(opt, LOCAL_EVALS);
        nlopt_set_xtol_abs1(opt, XTOL_ABS);
        double step[4] = { 0.05, 0.05, 0.05, 0.05 };
        nlopt_set_initial_step(opt, step);
        nlopt_optimize(opt, u, &f);
        nlopt_destroy(opt);
    }
    ride_engine_free(S.eng);
    return S.status;
}
