/*
 * envelope.c - the entry envelope of one fillet location (issues 16, 24): every
 * contact on the location's wall, over the ways a run can arrive.
 *
 * A location is a side's wall between two stations [from, to] (a fillet
 * stretch of the surface, or a declared section's).  The nominal ride (the
 * speed model's fastest end, from the start on the centreline) gives the
 * state window_m before the location; for a location longer than window_m
 * the rides also start from stations along it, window_m apart, so that no
 * stretch of it is more than window_m of riding from a start.  From each
 * start the box of perturbations
 *
 *     x = (dq, dw, mu, C_d A) in [-lateral_offset, +] x [-steering_speed, +]
 *                                x friction range x drag area range
 *
 * starts one ride each (lateral position q_nom + dq, lateral speed w_nom + dw,
 * the nominal speed), ridden to the location's last station.  Every contact a
 * ride makes on the location's wall between its first and last station is
 * kept (out->contacts): the audit judges each at the geometry of its station.
 * The search is steered by f(x), the largest value of those contacts: the
 * entry angle (ta_ride_envelope_from), or what a judge says a contact is
 * worth (ta_ride_envelope_judged; the audit's: h_z + margin - h_w, the
 * figure its verdict is made of); at equal values the larger angle.  A ride
 * without a contact there has none (hit false).
 *
 * The steered sled (nominal ride of model TA_RIDE_SLED, rules ride.model:
 * sled; doc/physics.md section 11) has another box: x = (late steer, where
 * the heading kick happens along this start's kick stretches, grip, aim
 * offset), friction and drag at the fastest end (box_start).
 *
 * The search rides a fixed lattice of the box (2^LATTICE_BITS steps per
 * dimension, so that no point is ridden twice), coarse levels whole, then
 * refines; every point ridden counts, so a refinement can only raise the
 * worst:
 *
 *   level 0   every corner of the box, and the nominal ride (dq = dw = 0 at
 *             the fastest end of the speed model);
 *   level 1   3 points per dimension (3^4);
 *   level 2   5 x 5 in (dq, dw) times 3 x 3 in (mu, C_d A);
 *   level 3   9 x 9 in (dq, dw) times 3 x 3 in (mu, C_d A);
 *   edges     the edges of the coarse contact set, bisected (edge_stage);
 *   refine    from each of the REFINE_POINTS best points of distinct
 *             neighbourhoods, a pattern search on the lattice (compass():
 *             steps of 2^-4 of the box halving to 2^-10, moves along each
 *             dimension and the (dq, dw) diagonals, pattern jumps, and the
 *             bisection of a cliff's edge near the location's ends, where
 *             the worst lies on a ridge: explore()).
 *
 * out->converged_deg is the rise of the worst at the finest step.  A
 * dimension of zero width (a friction or drag area given as one value) has
 * one point.  Checked against an independent brute-force search
 * (reference_start, tests/test_envelope_search.c).
 *
 * A ride that goes over a wall or leaves the ice before the location's last
 * station makes no contact there: it is counted (rides_left_track) and its
 * event kept for the track's flags, never silently dropped.
 *
 * When the nominal ride ends before a start (it left the track, or stopped),
 * the rides from there start on the centreline at the speed the section 9
 * model predicts there (from_nominal = false).
 *
 * The nominal ride is the same for every location of a track: it is ridden
 * once (ta_ride_nominal_create, traced: ride_engine.h), and each start resumes
 * it at its last re-initialisation before the start, which gives the state
 * there bit for bit as a ride from the start would.
 */
#include <math.h>
#include <nlopt.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "ride_engine.h"
#include "ride_surface.h"
#include "ta_ride.h"

#define LATTICE_BITS 12         /* the finest lattice: 2^12 steps per box dimension */
#define LATTICE_N (1 << LATTICE_BITS)
#define REFINE_POINTS 6         /* the best points of distinct neighbourhoods refined (3 missed 0.07-0.14 deg
                                   on two fillets of the test tracks) */
#define SEPARATION_LEVEL 3      /* ... none within 2^-3 of the box of another in (dq, dw) */
#define COMPASS_FIRST_LEVEL 4   /* the pattern search's first step: 2^-4 of the box */
#define COMPASS_RIDES 150       /* its budget per point (rides) */
#define COMPASS_CONTINUATIONS 3 /* the best run continued while unconverged */
#define COMPASS_LEVEL 10        /* the pattern search stops at a step of 2^-10 of the box (0.6 mm of offset,
                                   1 mm/s) or finer once a step raises f by less than CONVERGED_DEG ... */
#define CONVERGED_DEG 0.01      /* ... down to one lattice step */
#define STATION_EPS_M 1e-9
#define REACH_MIN_MPS 0.1        /* the reach margin's first step when the box has no lateral speed */
#define EDGE_LEVEL 8            /* the coarse contact set's edges are found to 2^-8 of the box */
/* The search's rides at CVODE's 1e-7 (the ride's own is 1e-9): 31% less CPU on
 * the homologation audit; each contact's entry angle moves by at most
 * 1.24e-3 deg, 2.5% of the search's 0.05 deg accuracy (tests/test_ride_tolerance.c).
 * The nominal ride to each start stays at 1e-9 (window_start). */
#define SEARCH_TOL 1e-7
#define CLIFF_M 10.0            /* a contact this close to a location's end may sit below a cliff (explore) */
/* The sled's heading kick happens anywhere from a curve's exit transition to
 * this far past the curve's end (doc/physics.md section 11's envelope) */
#define KICK_PAST_EXIT_M 60.0
/* A ride without a contact on the location has f = -(REACH_BASE + how far past its end the ride would
 * reach the wall's toe): below every contact's f (an angle >= 0 deg, or a judged value above -REACH_BASE
 * m), rising as the ride comes nearer the wall there (reach_stage) */
#define REACH_BASE 1e6
#define REACH_POINTS 3          /* the reach stage's pattern searches, from the nearest distinct points */
#define KICK_MAX_INTERVALS 16   /* a start's kick stretches (one per curve exit within the ride) */

void ta_ride_rules_defaults(ta_ride_rules *r)
{
    /* every value a judgement (no source gives one): tracks/README.md */
    r->window_m = 60.0;
    r->lateral_offset_m = 0.3;
    r->steering_speed_mps = 0.5;
    r->contact_window_m = 10.0;
    r->reference_grid = 0;
}

/* The nominal ride of a track, shared by its envelopes (read-only once made). */
struct ta_ride_nominal {
    const ta_centreline *c;
    const ta_ride_surface *surf;
    ta_speed_model model;
    double gravity_mps2;
    ta_speed_params fast;       /* the speed model's fastest end */
    ta_ride_model_setup setup;  /* the model ridden (the point mass unless a sled's was given) */
    ta_ride_sled sled;          /* the sled's nominal: no driver error, the grip's lowest end */
    ride_engine *proto;         /* its pieces serve every envelope's engine */
    ride_trace *trace;          /* the nominal ride's checkpoints (NULL: none could be kept) */
};

typedef struct {
    int k[4];                   /* lattice coordinates, 0..LATTICE_N */
    bool hit;                   /* the ride has a contact on the location */
    double value;               /* f: the largest entry angle on the location, deg, or the largest judged
                                   value (judged search); without a contact -(REACH_BASE + how far past
                                   the location's end the ride would reach the wall's toe), -INFINITY
                                   when it moves away from the wall there */
    double angle;               /* that contact's entry angle (deg; 0: none) */
    double station;             /* that contact's station (NAN: none) */
} lattice_point;

/* The sled's ride of one (late steer, grip, aim offset) with the latest kick
 * ridden so far from this start: its checkpoints and its contacts. */
typedef struct {
    double key[3];
    double kick_s;
    ride_trace *trace;
    ta_ride_contact *contacts;
    size_t n_contacts;
} kick_prefix;

typedef struct {
    ride_engine *eng;
    const ta_ride_nominal *nominal;
    const ta_ride_rules *rules;
    const ta_contact_judge *judge;  /* what f maximises (NULL: the entry angle) */
    double converged_eps;       /* the pattern search's stop: a finest step's rise below this (f's unit) */
    double from, to;            /* the location */
    double window_start, stop;  /* this start's station, and where its rides end */
    ta_side side;
    ta_ride_start base;         /* this start's rides, before the perturbation */
    double lo[4], hi[4];        /* the box */
    ta_ride_envelope *out;
    size_t contacts_cap;
    ta_status status;
    char *msg;
    size_t msg_len;
    double reach_angle_deg;     /* the reach margin's target angle (ta_ride_reach_margin) */
    /* the sled's box (nominal->setup.model TA_RIDE_SLED): x = (late steer, where the kick happens in
     * [0, 1] of this start's kick stretches, grip, aim offset), friction and drag at the fastest end */
    bool sled;
    double kick_deg;            /* the kick's size: the rules' largest */
    double kick_a[KICK_MAX_INTERVALS], kick_b[KICK_MAX_INTERVALS];
    int n_kick;
    double kick_len;            /* their total length (0: no kick from this start) */
    int frozen;                 /* the dimension a face's refinement keeps (-1: none) */
    kick_prefix *kp;            /* this start's sled rides by (late steer, grip, aim offset): prefix_ride */
    size_t n_kp, kp_cap;
    lattice_point *pts;         /* this start's ridden points */
    size_t n_pts, pts_cap;
    size_t *index;              /* open addressing: the points by lattice coordinates (SIZE_MAX: empty) */
    size_t index_cap;           /* a power of 2, at least twice pts_cap */
} search;

static void to_box(const search *S, const int *k, double *x)
{
    for (int i = 0; i < 4; i++)
        x[i] = S->hi[i] > S->lo[i] ? S->lo[i] + (S->hi[i] - S->lo[i]) * ((double)k[i] / LATTICE_N) : S->lo[i];
}

/* Where the kick happens for u in [0, 1]: that fraction of the way along this
 * start's kick stretches. */
static double kick_station(const search *S, double u)
{
    double d = u * S->kick_len;
    for (int i = 0; i < S->n_kick; i++) {
        double L = S->kick_b[i] - S->kick_a[i];
        if (d <= L || i + 1 == S->n_kick)
            return S->kick_a[i] + fmin(d, L);
        d -= L;
    }
    return S->kick_a[0];
}

/* The ride of box point x from this start. */
static ta_ride_start box_start(const search *S, const double *x)
{
    ta_ride_start st = S->base;
    if (S->sled && !(S->reach_angle_deg > 0.0)) {
        st.sled.errors.late_steer_s = x[0];
        if (S->kick_len > 0.0 && S->kick_deg != 0.0) {
            st.sled.errors.heading_kick_deg = S->kick_deg;
            st.sled.errors.kick_station_m = kick_station(S, x[1]);
        }
        st.sled.grip = x[2];
        st.sled.errors.offset_m = x[3];
        return st;
    }
    /* the point mass's box (the sled's reach margin too: a sideways push at the start) */
    st.lateral_m += x[0];
    st.lateral_speed_mps += x[1];
    if (!S->sled) {
        st.params.friction_coeff = x[2];
        st.params.drag_area_m2 = x[3];
    }
    return st;
}

/* A contact of the ride of box point x, with that point's coordinates. */
static ta_envelope_contact box_contact(const search *S, const ta_ride_contact *c, const double *x, double value)
{
    ta_envelope_contact e = { .station_m = c->station_m, .speed_mps = c->speed_mps,
                              .entry_angle_deg = c->entry_angle_deg, .start_station_m = S->window_start,
                              .value = value };
    if (S->sled) {
        const ta_ride_start st = box_start(S, x);
        e.friction_coeff = st.params.friction_coeff;
        e.drag_area_m2 = st.params.drag_area_m2;
        e.late_steer_s = st.sled.errors.late_steer_s;
        e.kick_deg = st.sled.errors.heading_kick_deg;
        e.kick_station_m = st.sled.errors.heading_kick_deg != 0.0 ? st.sled.errors.kick_station_m : 0.0;
        e.aim_offset_m = st.sled.errors.offset_m;
        e.grip = st.sled.grip;
        e.lateral_offset_m = st.lateral_m - S->base.lateral_m;
        e.lateral_speed_mps = st.lateral_speed_mps - S->base.lateral_speed_mps;
    } else {
        e.lateral_offset_m = x[0];
        e.lateral_speed_mps = x[1];
        e.friction_coeff = x[2];
        e.drag_area_m2 = x[3];
    }
    return e;
}

void ta_ride_envelope_take(ta_ride_envelope *o, const ta_envelope_contact *e)
{
    o->reached = true;
    o->worst_angle_deg = e->entry_angle_deg;
    o->speed_mps = e->speed_mps;
    o->station_m = e->station_m;
    o->lateral_offset_m = e->lateral_offset_m;
    o->lateral_speed_mps = e->lateral_speed_mps;
    o->friction_coeff = e->friction_coeff;
    o->drag_area_m2 = e->drag_area_m2;
    o->late_steer_s = e->late_steer_s;
    o->kick_deg = e->kick_deg;
    o->kick_station_m = e->kick_station_m;
    o->aim_offset_m = e->aim_offset_m;
    o->grip = e->grip;
}

static ta_status keep_contact(search *S, const ta_ride_contact *c, const double *x, double value)
{
    ta_ride_envelope *o = S->out;
    if (o->n_contacts == S->contacts_cap) {
        size_t n = S->contacts_cap ? 2 * S->contacts_cap : 64;
        ta_envelope_contact *p = realloc(o->contacts, n * sizeof *p);
        if (!p)
            return ta_fail(S->msg, S->msg_len, TA_ERR_NOMEM, "out of memory for the envelope's contacts");
        o->contacts = p;
        S->contacts_cap = n;
    }
    o->contacts[o->n_contacts++] = box_contact(S, c, x, value);
    return TA_OK;
}

/* Whether st is a ride of the sled's box with a heading kick (box_start). */
static bool kicked_box(const search *S, const ta_ride_start *st)
{
    return S->sled && !(S->reach_angle_deg > 0.0) && st->sled.errors.heading_kick_deg != 0.0;
}

static void kick_prefix_clear(search *S)
{
    for (size_t i = 0; i < S->n_kp; i++) {
        ta_ride_trace_free(S->kp[i].trace);
        free(S->kp[i].contacts);
    }
    S->n_kp = 0;
}

/* rec and a copy of r's contacts as kp's ride (kp NULL: a new one for key);
 * false out of memory (rec not taken). */
static bool keep_prefix(search *S, kick_prefix *kp, const double *key, double kick, ride_trace *rec,
                        const ta_ride_result *r)
{
    ta_ride_contact *c = NULL;
    if (r->n_contacts && !(c = malloc(r->n_contacts * sizeof *c)))
        return false;
    if (!kp) {
        if (S->n_kp == S->kp_cap) {
            size_t cap = S->kp_cap ? 2 * S->kp_cap : 64;
            kick_prefix *p = realloc(S->kp, cap * sizeof *p);
            if (!p) {
                free(c);
                return false;
            }
            S->kp = p;
            S->kp_cap = cap;
        }
        kp = &S->kp[S->n_kp++];
        memcpy(kp->key, key, sizeof kp->key);
    } else {
        ta_ride_trace_free(kp->trace);
        free(kp->contacts);
    }
    if (c)
        memcpy(c, r->contacts, r->n_contacts * sizeof *c);
    kp->kick_s = kick;
    kp->trace = rec;
    kp->contacts = c;
    kp->n_contacts = r->n_contacts;
    return true;
}

/* The ride st of box point x (a kicked sled ride, kicked_box), resumed where
 * it can be: of the rides from this start that differ from it only in where
 * the kick happens, the one with the latest kick is kept (S->kp, by x's late
 * steer, grip and aim offset), and st resumes at that ride's last checkpoint
 * before both kicks (ride_engine.h): the end and every contact are those of
 * st ridden from the start, bit for bit (its contacts before the checkpoint
 * are the kept ride's), for a ride of what is left after the checkpoint.
 * On the example under rules/homologation.yaml every kick lies 10-120 m into
 * a ride of 110-220 m. */
static ta_status prefix_ride(search *S, const double *x, const ta_ride_start *st, ta_ride_result *r, char *msg,
                             size_t msg_len)
{
    const double key[3] = { x[0], x[2], x[3] }, kick = st->sled.errors.kick_station_m;
    kick_prefix *kp = NULL;
    for (size_t i = 0; i < S->n_kp && !kp; i++)
        if (memcmp(S->kp[i].key, key, sizeof key) == 0)
            kp = &S->kp[i];
    const size_t from = kp ? ta_ride_trace_kick_resume(kp->trace, kick) : (size_t)-1;
    ride_trace *rec = NULL;
    ta_status s = ta_ride_engine_run_recorded(S->eng, st, from != (size_t)-1 ? kp->trace : NULL,
                                              from != (size_t)-1 ? from : 0, &rec, r, msg, msg_len);
    if (s == TA_OK && from != (size_t)-1) {
        /* the kept ride's contacts up to the checkpoint, before this ride's own */
        const double at = ta_ride_trace_station(kp->trace, from);
        size_t n = 0;
        while (n < kp->n_contacts && kp->contacts[n].station_m <= at)
            n++;
        if (n > 0) {
            ta_ride_contact *c = malloc((n + r->n_contacts) * sizeof *c);
            if (!c) {
                ta_ride_trace_free(rec);
                ta_ride_result_free(r);
                return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for a ride's contacts");
            }
            memcpy(c, kp->contacts, n * sizeof *c);
            if (r->n_contacts)
                memcpy(c + n, r->contacts, r->n_contacts * sizeof *c);
            free(r->contacts);
            r->contacts = c;
            r->n_contacts += n;
        }
    }
    /* kept when its kick is the latest of its kind (a failed record or ride is not kept; out of memory, the
     * next ride of its kind starts from the start) */
    if (s == TA_OK && rec && (!kp || kick > kp->kick_s) && keep_prefix(S, kp, key, kick, rec, r))
        rec = NULL;
    ta_ride_trace_free(rec);
    return s;
}

/* One ride at box point x into p (all but p->k): its contacts on the
 * location kept, f the largest entry angle of them (deg) or, judged, the
 * largest of their values; no contact there: p->hit false, f as
 * lattice_point says (reach_stage's nearness, or -INFINITY). */
static void ride_point(search *S, const double *x, lattice_point *p)
{
    p->hit = false;
    p->value = -INFINITY;
    p->angle = 0.0;
    p->station = NAN;
    if (S->status != TA_OK)
        return;
    ta_ride_start st = box_start(S, x);
    ta_ride_result r;
    char msg[256];
    ta_status s = ta_ride_engine_set_tolerance(S->eng, SEARCH_TOL, msg, sizeof msg);
    if (s == TA_OK)
        s = kicked_box(S, &st) ? prefix_ride(S, x, &st, &r, msg, sizeof msg)
                               : ta_ride_engine_run(S->eng, &st, &r, msg, sizeof msg);
    S->out->rides++;
    if (s == TA_ERR_INPUT) {
        /* a perturbed start off the surface (above a wall): no run arrives that way */
        S->out->rides_off_surface++;
        return;
    }
    if (s != TA_OK) {
        S->status = ta_fail(S->msg, S->msg_len, s, "ride envelope at stations %g-%g m: %s", S->from, S->to, msg);
        return;
    }
    ta_ride_envelope *o = S->out;
    for (size_t i = 0; i < r.n_contacts && S->status == TA_OK; i++) {
        const ta_ride_contact *c = &r.contacts[i];
        if (c->side != S->side || c->station_m < S->from - STATION_EPS_M || c->station_m > S->to + STATION_EPS_M)
            continue;
        double v = c->entry_angle_deg;
        if (S->judge) {
            ta_envelope_contact ec = box_contact(S, c, x, NAN);
            ta_status js = S->judge->fn(S->judge->ctx, &ec, &v, msg, sizeof msg);
            if (js == TA_OK && !isfinite(v))
                js = ta_fail(msg, sizeof msg, TA_ERR_NUMERIC, "a contact judged %g", v);
            if (js != TA_OK) {
                S->status = ta_fail(S->msg, S->msg_len, js, "ride envelope at stations %g-%g m: %s", S->from,
                                    S->to, msg);
                break;
            }
        }
        S->status = keep_contact(S, c, x, S->judge ? v : NAN);
        /* the larger value; at a tie the larger angle (as the audit judges) */
        if (!p->hit || v > p->value || (v == p->value && c->entry_angle_deg > p->angle)) {
            p->hit = true;
            p->value = v;
            p->angle = c->entry_angle_deg;
            p->station = c->station_m;
        }
        if (!o->reached || c->entry_angle_deg > o->worst_angle_deg) {
            ta_envelope_contact ec = box_contact(S, c, x, NAN);
            ta_ride_envelope_take(o, &ec);
        }
    }
    if (!p->hit && r.end == TA_RIDE_END_STATION) {
        /* no contact: how far past the location's end the ride would reach the wall's toe on the floor at
         * its lateral rate there, in metres of station (a measure of nearness for reach_stage only) */
        const double sg = S->side == TA_SIDE_LEFT ? 1.0 : -1.0, b = 0.5 * S->nominal->surf->floor_width_m;
        const double out_rate = sg * r.end_lateral_speed_mps, to_toe = b - sg * r.end_lateral_m;
        const double along = sqrt(fmax(r.end_speed_mps * r.end_speed_mps - out_rate * out_rate, 0.0));
        if (out_rate > 0.0 && to_toe >= 0.0 && along > 0.0)
            p->value = -(REACH_BASE + to_toe * along / out_rate);
    }
    if (r.end == TA_RIDE_END_OVERTOPPED || r.end == TA_RIDE_END_AIRBORNE)
        o->rides_left_track++;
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
    ta_ride_result_free(&r);
}

/* The slot of lattice coordinates k in S->index: the one holding them, or
 * the empty one where they go (a start rides up to ~6,000 points, and a
 * linear scan of them at every visit cost more than hashing). */
static size_t index_slot(const search *S, const int *k)
{
    uint64_t h = 0;
    for (int i = 0; i < 4; i++)
        h = (h << 13 | (uint64_t)(unsigned)k[i]) * 0x9E3779B97F4A7C15ULL;
    size_t mask = S->index_cap - 1, j = (size_t)(h >> 20) & mask;
    while (S->index[j] != SIZE_MAX && memcmp(S->pts[S->index[j]].k, k, sizeof S->pts[0].k) != 0)
        j = (j + 1) & mask;
    return j;
}

/* Room for one more point (and its index entry); false: out of memory. */
static bool grow_points(search *S)
{
    if (S->n_pts < S->pts_cap)
        return true;
    size_t n = S->pts_cap ? 2 * S->pts_cap : 256;
    lattice_point *p = realloc(S->pts, n * sizeof *p);
    if (!p)
        return false;
    S->pts = p;
    S->pts_cap = n;
    size_t *ix = malloc(4 * n * sizeof *ix);
    if (!ix)
        return false;
    free(S->index);
    S->index = ix;
    S->index_cap = 4 * n;
    for (size_t j = 0; j < S->index_cap; j++)
        ix[j] = SIZE_MAX;
    for (size_t i = 0; i < S->n_pts; i++)
        ix[index_slot(S, S->pts[i].k)] = i;
    return true;
}

/* Ride lattice point k unless it was ridden already; the point. */
static lattice_point visit_point(search *S, const int *k)
{
    lattice_point none = { { k[0], k[1], k[2], k[3] }, false, -INFINITY, 0.0, NAN };
    if (S->index_cap) {
        size_t j = index_slot(S, k);
        if (S->index[j] != SIZE_MAX)
            return S->pts[S->index[j]];
    }
    if (S->status != TA_OK)
        return none;
    if (!grow_points(S)) {
        S->status = ta_fail(S->msg, S->msg_len, TA_ERR_NOMEM, "out of memory for the envelope's lattice");
        return none;
    }
    double x[4];
    to_box(S, k, x);
    S->index[index_slot(S, k)] = S->n_pts;
    lattice_point *p = &S->pts[S->n_pts++];
    memcpy(p->k, k, sizeof p->k);
    ride_point(S, x, p);
    return *p;
}

static double visit(search *S, const int *k)
{
    return visit_point(S, k).value;
}

static bool visit_hits(search *S, const int *k)
{
    return visit_point(S, k).hit;
}

static bool any_hit(const search *S)
{
    for (size_t i = 0; i < S->n_pts; i++)
        if (S->pts[i].hit)
            return true;
    return false;
}

/* Every point of the lattice with steps_qw intervals per dimension in
 * (dq, dw) and steps_mc in (mu, C_d A). */
static void full_level(search *S, int steps_qw, int steps_mc)
{
    const int sq = LATTICE_N / steps_qw, sm = LATTICE_N / steps_mc;
    for (int a = 0; a <= steps_qw; a++)
        for (int b = 0; b <= steps_qw; b++)
            for (int c = 0; c <= steps_mc; c++)
                for (int d = 0; d <= steps_mc; d++) {
                    int k[4] = { a * sq, b * sq, c * sm, d * sm };
                    for (int i = 0; i < 4; i++)
                        if (!(S->hi[i] > S->lo[i]))
                            k[i] = 0;   /* one point in a dimension of zero width */
                    visit(S, k);
                }
}

/* Whether p is a worse point than q: a smaller f, or at an equal f a smaller
 * angle (a judged f is flat where every contact launches nothing, at a
 * square corner: there the search still looks for the steepest contact, as
 * the audit's tie-break does).  With f the angle, p.value < q.value. */
static bool worse(const lattice_point *p, const lattice_point *q)
{
    return p->value < q->value || (p->value == q->value && p->angle < q->angle);
}

static int by_value_desc(const void *a, const void *b)
{
    const lattice_point *p = a, *q = b;
    return (int)worse(p, q) - (int)worse(q, p);
}

static bool on_lattice(const search *S, const int *k)
{
    for (int i = 0; i < 4; i++)
        if (k[i] < 0 || k[i] > LATTICE_N || (!(S->hi[i] > S->lo[i]) && k[i] != 0))
            return false;
    return true;
}

/* Whether a contact at station lies within CLIFF_M of the location's ends:
 * there f can fall off a cliff (past the end the contact is not on the
 * location), and its supremum is at the cliff's edge. */
static bool near_end(const search *S, double station)
{
    return isfinite(station) && (station >= S->to - CLIFF_M || station <= S->from + CLIFF_M);
}

/* One exploratory sweep around p at step h: a move along each of the 4
 * dimensions and the 4 diagonals of the (dq, dw) plane, either way, taken
 * greedily when it raises f.  Where a move lowers f from a contact near the
 * location's end, the edge of the cliff between is found by bisection (to
 * one lattice step) and taken when it raises f: near the end f climbs
 * steeply as the contact moves towards it (1.2 to 7.1 deg over 1/40 of the
 * box on the example's first right fillet) and then drops to the next
 * contact's angle, so its supremum is a ridge a fixed step only ever
 * approaches. */
static lattice_point cliff_edge(search *S, lattice_point p, const int *dir, int h, int min_step)
{
    /* between p (t = 0) and q = p + h dir: where q has no contact on the
     * location, the edge of the set that has one (the top of a ramp to a
     * cliff); else where f falls below f(p) */
    int lo = 0, hi = h, k[4];
    for (int i = 0; i < 4; i++)
        k[i] = p.k[i] + dir[i] * h;
    const bool to_none = !visit_hits(S, k);
    lattice_point best = p;
    while (hi - lo > min_step && S->status == TA_OK) {
        int mid = lo + (hi - lo) / 2;
        for (int i = 0; i < 4; i++)
            k[i] = p.k[i] + dir[i] * mid;
        lattice_point m = visit_point(S, k);
        if (to_none ? m.hit : !worse(&m, &p)) {
            lo = mid;
            if (worse(&best, &m))
                best = m;
        } else {
            hi = mid;
        }
    }
    return best;
}

/* The edges of the coarse lattice's contact set: between level-3
 * neighbours in (dq, dw) of which one has a contact on the location and
 * the other none, bisected to 2^-8 of the box.  Past such an edge the
 * contact has left the location (or the wall is no longer met), and just
 * before it f can peak on a ramp narrower than the coarse spacing (on the
 * example's first right fillet f climbs from 0.65 to 7.1 deg over the last
 * 1/16 of the lateral speed's range before the contact passes the fillet's
 * end), which no coarse point samples.  Level 3, not 2: on s-bends-6's right
 * wall 250-410 m a sliver 1/10 of the box wide in dq (where the ride misses
 * the left wall at 315 m and reaches the right one at the location's end)
 * holds the most dangerous contact, 8.36 deg at 410.0 m; between level-2
 * points both ends had contacts, so its edge was never seen, and the judged
 * search stopped 1.4 cm of h_z - h_w below the 41 x 41 x 3 x 3 grid (1.3%
 * more rides on the example's homologation audit). */
static void edge_stage(search *S)
{
    static const int dirs[4][4] = { { 1, 0, 0, 0 }, { -1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, -1, 0, 0 } };
    const int h = LATTICE_N >> 3;   /* the level-3 spacing */
    size_t n = S->n_pts;
    lattice_point *coarse = malloc(n * sizeof *coarse);
    if (!coarse) {
        S->status = ta_fail(S->msg, S->msg_len, TA_ERR_NOMEM, "out of memory for the envelope's lattice");
        return;
    }
    memcpy(coarse, S->pts, n * sizeof *coarse);
    for (size_t i = 0; i < n && S->status == TA_OK; i++) {
        if (!coarse[i].hit)
            continue;
        for (int d = 0; d < 4; d++) {
            int k[4];
            for (int j = 0; j < 4; j++)
                k[j] = coarse[i].k[j] + dirs[d][j] * h;
            if (on_lattice(S, k) && !visit_hits(S, k))
                cliff_edge(S, coarse[i], dirs[d], h, LATTICE_N >> EDGE_LEVEL);
        }
    }
    free(coarse);
}

static lattice_point explore(search *S, lattice_point p, int h)
{
    static const int dirs[12][4] = {
        { 1, 0, 0, 0 }, { -1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, -1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, -1, 0 },
        { 0, 0, 0, 1 }, { 0, 0, 0, -1 }, { 1, 1, 0, 0 }, { 1, -1, 0, 0 }, { -1, 1, 0, 0 }, { -1, -1, 0, 0 },
    };
    for (int d = 0; d < 12 && S->status == TA_OK; d++) {
        int k[4];
        for (int i = 0; i < 4; i++)
            k[i] = p.k[i] + dirs[d][i] * h;
        if (!on_lattice(S, k) || (S->frozen >= 0 && dirs[d][S->frozen] != 0))
            continue;
        lattice_point q = visit_point(S, k);
        if (worse(&p, &q)) {
            p = q;
            continue;
        }
        if (p.hit && near_end(S, p.station))
            p = cliff_edge(S, p, dirs[d], h, h >= 16 ? h / 16 : 1);
    }
    return p;
}

/* The local refinement of one point on the lattice, a pattern search
 * (Hooke and Jeeves): exploratory sweeps at a step h (from the level-3
 * spacing's half down to LATTICE_N >> COMPASS_LEVEL, or finer, to one
 * lattice step, while a step still raises f by CONVERGED_DEG), and after a sweep that
 * moved, a jump by the same move again (the worst often lies on a ridge, a
 * contact just at the location's end, which coordinate moves follow only
 * slowly); the step halves when a sweep does not move.  At most
 * COMPASS_RIDES new rides.  Returns its convergence figure: the rise of f
 * over the sweeps at the finest step (0 when they raised nothing), and in
 * *angle_change the change of the best point's entry angle over them (the
 * same figure when f is the angle). */
static double compass(search *S, lattice_point p, lattice_point *final, double *angle_change)
{
    const size_t budget_end = S->n_pts + COMPASS_RIDES;
    double last_rise = 0.0;
    *angle_change = 0.0;
    for (int h = LATTICE_N >> COMPASS_FIRST_LEVEL; h >= 1 && S->status == TA_OK; h /= 2) {
        double at_start = p.value, angle_at_start = p.angle;
        for (;;) {
            lattice_point q = explore(S, p, h);
            if (!worse(&p, &q) || S->n_pts >= budget_end)
                break;
            /* pattern moves along q - p while they pay */
            while (S->status == TA_OK && S->n_pts < budget_end) {
                int rk[4];
                for (int i = 0; i < 4; i++)
                    rk[i] = 2 * q.k[i] - p.k[i];
                const bool ok = on_lattice(S, rk);
                p = q;
                if (!ok)
                    break;
                /* the jump's point as ridden (its own contact's station and angle) */
                lattice_point t = explore(S, visit_point(S, rk), h);
                if (!worse(&p, &t))
                    break;
                q = t;
            }
        }
        last_rise = p.value - at_start;
        *angle_change = fabs(p.angle - angle_at_start);
        if (S->n_pts >= budget_end)
            break;
        /* converged: a step of at most 2^-COMPASS_LEVEL raised f by less than CONVERGED_DEG (judged:
         * the judge's figure) */
        if (h <= LATTICE_N >> COMPASS_LEVEL && last_rise < S->converged_eps)
            break;
    }
    *final = p;
    return last_rise;
}

/* The best points ridden so far of distinct neighbourhoods (none within a
 * level-3 spacing of one already chosen, in (x0, x1)), at most max of them
 * into chosen, only contacts (hits) or only rides with a finite f; their
 * number, or (size_t)-1 out of memory. */
static size_t distinct_best(search *S, size_t max, bool hits, lattice_point *chosen)
{
    lattice_point *sorted = malloc(S->n_pts * sizeof *sorted);
    if (!sorted) {
        S->status = ta_fail(S->msg, S->msg_len, TA_ERR_NOMEM, "out of memory for the envelope's lattice");
        return (size_t)-1;
    }
    memcpy(sorted, S->pts, S->n_pts * sizeof *sorted);
    qsort(sorted, S->n_pts, sizeof *sorted, by_value_desc);
    const int sep = LATTICE_N >> SEPARATION_LEVEL;
    size_t n = 0;
    for (size_t i = 0; i < S->n_pts && n < max && (hits ? sorted[i].hit : isfinite(sorted[i].value)); i++) {
        bool near = false;
        for (size_t j = 0; j < n && !near; j++)
            near = abs(sorted[i].k[0] - chosen[j].k[0]) <= sep && abs(sorted[i].k[1] - chosen[j].k[1]) <= sep;
        if (!near)
            chosen[n++] = sorted[i];
    }
    free(sorted);
    return n;
}

/* No point of the coarse lattice has a contact on the location: before that
 * is the start's answer, the pattern search (compass, f) from the
 * REACH_POINTS points whose rides end nearest the wall (the largest finite
 * f), distinct in (x0, x1) as the refinement's.  Where the contact set
 * is a sliver thinner than the coarse spacing it finds it: on the example
 * redrawn for the sled, under the driver-error box, two locations' inside
 * walls are met only where the ride reaches the toe in the last metre
 * before the corner widens into the next curve's bank (t2-exit-inside at
 * 754.0 m, 14.0 deg; curve10-right-834m at 903.3 m, 14.1 deg and 0.19 m over
 * its wall), which 9 and 17 points a side miss and the brute-force grid of
 * 21 finds; the rides nearby end at the location's end a few centimetres
 * from the toe, moving towards it.  f of a ride without a contact is then
 * how far past the end it would reach the toe at its lateral rate there (a
 * measure of nearness that steers this search only: a contact is still the
 * ride's own).  Where every ride ends moving away from the wall (every f
 * -INFINITY) nothing is searched. */
static void reach_stage(search *S)
{
    lattice_point chosen[REACH_POINTS];
    const size_t n = distinct_best(S, REACH_POINTS, false, chosen);
    for (size_t i = 0; n != (size_t)-1 && i < n && S->status == TA_OK && !any_hit(S); i++) {
        lattice_point final;
        double da;
        compass(S, chosen[i], &final, &da);
    }
}

/* The lattice search from one start (S->base); out->converged_deg raised to
 * this start's figure. */
static void lattice_start(search *S)
{
    S->n_pts = 0;
    for (size_t j = 0; j < S->index_cap; j++)
        S->index[j] = SIZE_MAX;
    /* level 0: every corner, and the nominal ride */
    full_level(S, 1, 1);
    int nominal[4] = { LATTICE_N / 2, LATTICE_N / 2, 0, 0 };
    visit(S, nominal);
    full_level(S, 2, 2);                    /* level 1: 3^4 */
    full_level(S, 4, 2);                    /* level 2: 5 x 5 x 3 x 3 */
    /* level 3: 9 x 9 x 3 x 3 (without it the example's right fillet after
     * curve 6 missed a basin at dw = +0.35 m/s by 0.31 deg that the box
     * +-0.35 m/s inside found; at the corners and centre of (mu, C_d A) alone
     * a fillet of the eight-curve test track missed 0.05-0.14 deg) */
    full_level(S, 8, 2);
    if (!any_hit(S) && S->status == TA_OK)
        reach_stage(S);
    if (!any_hit(S) || S->status != TA_OK)
        return;
    edge_stage(S);
    /* the compass refinement from the REFINE_POINTS best points of distinct neighbourhoods */
    lattice_point chosen[REFINE_POINTS];
    const size_t n = distinct_best(S, REFINE_POINTS, true, chosen);
    if (n == (size_t)-1)
        return;
    /* the convergence figure: the finest step's rise of the refinement that
     * gave the start's worst */
    double conv = 0.0, conv_angle = 0.0;
    lattice_point best = { { 0, 0, 0, 0 }, false, -INFINITY, 0.0, NAN };
    for (size_t i = 0; i < n && S->status == TA_OK; i++) {
        lattice_point final;
        double da;
        double rise = compass(S, chosen[i], &final, &da);
        if (!best.hit || worse(&best, &final)) {
            best = final;
            conv = rise;
            conv_angle = da;
        }
    }
    /* the best run out of budget while still rising: continued from where it
     * stopped, at most COMPASS_CONTINUATIONS times */
    for (int k = 0; k < COMPASS_CONTINUATIONS && conv >= S->converged_eps && S->status == TA_OK; k++)
        conv = compass(S, best, &best, &conv_angle);
    /* the faces of (dq, dw): from the best point ridden on each, the same
     * pattern search within the face.  A ridge of f that runs into the box's
     * side has its supremum there, and a search in the box approaches a
     * ridge askew to its moves only in ever smaller steps (s-bends-6, right
     * wall 250-410 m: a crest rising 1.3 deg per box width towards
     * dq = +0.3 m, falling 23 deg per box width on one side; the box's
     * pattern search stopped 0.055 deg below the brute-force grid), while
     * within the face the crest is a peak of one variable. */
    for (int dim = 0; dim < 2 && S->status == TA_OK; dim++)
        for (int end = 0; end <= LATTICE_N && S->hi[dim] > S->lo[dim]; end += LATTICE_N) {
            lattice_point face = { { 0, 0, 0, 0 }, false, -INFINITY, 0.0, NAN };
            for (size_t i = 0; i < S->n_pts; i++)
                if (S->pts[i].k[dim] == end && S->pts[i].hit && (!face.hit || worse(&face, &S->pts[i])))
                    face = S->pts[i];
            if (!face.hit)
                continue;
            lattice_point final;
            double da;
            S->frozen = dim;
            double rise = compass(S, face, &final, &da);
            S->frozen = -1;
            if (worse(&best, &final)) {
                best = final;
                conv = rise;
                conv_angle = da;
            }
        }
    if (conv_angle > S->out->converged_deg)
        S->out->converged_deg = conv_angle;
    if (S->judge && conv > S->out->converged_value)
        S->out->converged_value = conv;
}

/* ---- the reference search (tests only: ta_ride_rules.reference_grid > 0) ----
 * An independent check of the lattice: an n x n grid over (dq, dw) times 3 x 3
 * over (mu, C_d A), every point ridden, then a compass search from each of the
 * 3 best grid points (steps halving from one grid spacing to 1e-4 of the box,
 * in all four dimensions), off any lattice. */
typedef struct {
    double u[4];
    lattice_point r;            /* the ride's figures (k unused) */
} unit_point;

static void unit_ride(search *S, unit_point *p)
{
    double x[4];
    for (int i = 0; i < 4; i++)
        x[i] = S->hi[i] > S->lo[i] ? S->lo[i] + (S->hi[i] - S->lo[i]) * p->u[i] : S->lo[i];
    ride_point(S, x, &p->r);
}

static void reference_start(search *S, int n)
{
    const int n3 = 3;
    unit_point top[3];
    memset(top, 0, sizeof top);   /* hit false */
    for (int a = 0; a < n && S->status == TA_OK; a++)
        for (int b = 0; b < n; b++)
            for (int c = 0; c < n3; c++)
                for (int d = 0; d < n3; d++) {
                    unit_point p = { .u = { (double)a / (n - 1), (double)b / (n - 1), 0.5 * c, 0.5 * d } };
                    unit_ride(S, &p);
                    for (int k = 0; k < 3; k++)
                        if (p.r.hit && (!top[k].r.hit || worse(&top[k].r, &p.r))) {
                            for (int m = 2; m > k; m--)
                                top[m] = top[m - 1];
                            top[k] = p;
                            break;
                        }
                }
    for (int k = 0; k < 3 && S->status == TA_OK; k++) {
        unit_point p = top[k];
        if (!p.r.hit)
            break;
        for (double h = 1.0 / (n - 1); h >= 1e-4 && S->status == TA_OK;) {
            bool better = false;
            for (int i = 0; i < 4 && !better; i++)
                for (int sgn = -1; sgn <= 1 && !better; sgn += 2) {
                    unit_point q = p;
                    q.u[i] = fmin(1.0, fmax(0.0, q.u[i] + sgn * h));
                    if (q.u[i] == p.u[i])
                        continue;
                    unit_ride(S, &q);
                    if (q.r.hit && worse(&p.r, &q.r)) {
                        p = q;
                        better = true;
                    }
                }
            if (!better)
                h *= 0.5;
        }
    }
}

static void search_start(search *S)
{
    if (S->rules->reference_grid > 1)
        reference_start(S, S->rules->reference_grid);
    else
        lattice_start(S);
}

static ta_status window_start(search *S, const ta_centreline *c, const ta_speed_params *fast, double gravity,
                              char *msg, size_t msg_len)
{
    const double first = c->grade[0].station_m;
    ta_ride_start st = { .station_m = first, .lateral_m = 0.0, .speed_mps = c->start_speed_mps,
                         .lateral_speed_mps = 0.0, .params = *fast, .sample_interval_m = 0.0,
                         .stop_station_m = S->window_start, .stop_at_contact = false,
                         .model = S->nominal->setup.model, .sled = S->nominal->sled };
    S->base = st;
    S->base.stop_station_m = S->stop;
    if (S->window_start <= first + 1e-9)
        return TA_OK;
    ta_ride_result r;
    /* the nominal ride's own tolerance: its state at the window, bit for bit */
    ta_status s = ta_ride_engine_set_tolerance(S->eng, 0.0, msg, msg_len);
    if (s != TA_OK)
        return s;
    s = S->nominal->trace ? ta_ride_engine_resume(S->eng, S->nominal->trace, S->window_start, &r, msg, msg_len)
                                    : ta_ride_engine_run(S->eng, &st, &r, msg, msg_len);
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
    ta_ride_trace_free(n->trace);
    ta_ride_engine_free(n->proto);
    free(n);
}

/* traced false: no nominal ride now; each envelope rides from the start to
 * its window (ta_ride_envelope_of: one envelope, the ride to its window only) */
static ta_status nominal_make(const ta_centreline *c, const ta_ride_surface *surf, const ta_speed_model *model,
                              double gravity_mps2, const ta_ride_model_setup *setup, bool traced,
                              ta_ride_nominal **out, char *msg, size_t msg_len)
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
    ta_ride_sled_defaults(&n->sled);
    n->setup.model = TA_RIDE_POINT_MASS;
    n->setup.driver = n->sled.driver;
    n->setup.grip = (ta_param_range){ n->sled.grip, n->sled.grip };
    n->setup.slip_speed_mps = n->sled.slip_speed_mps;
    if (setup && setup->model == TA_RIDE_SLED) {
        n->setup = *setup;
        n->sled.driver = setup->driver;
        n->sled.grip = setup->grip.lo;   /* the nominal: the grip's lowest end, no driver error */
        n->sled.slip_speed_mps = setup->slip_speed_mps;
        double got = 0.0;
        const char *bad = ta_ride_sled_problem(&n->sled, &got);
        if (!bad && !(setup->grip.hi >= setup->grip.lo && setup->grip.hi <= TA_RIDE_GRIP_MAX)) {
            bad = "the grip's upper end";
            got = setup->grip.hi;
        }
        if (bad) {
            free(n);
            return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: the sled: %s is out of its range (%g)", bad,
                           got);
        }
    }
    ta_status st = ta_ride_engine_create(c, surf, &n->proto, msg, msg_len);
    if (st != TA_OK) {
        free(n);
        return st;
    }
    /* the nominal ride to the finish, traced.  Its failure is not this
     * call's: an envelope whose window starts before the failure never rides
     * that far (ta_ride_engine_resume fails exactly where the ride from the start
     * would); only what keeps the trace from being made is. */
    if (!traced) {
        *out = n;
        return TA_OK;
    }
    ta_ride_start rs = { .station_m = c->grade[0].station_m, .lateral_m = 0.0, .speed_mps = c->start_speed_mps,
                         .lateral_speed_mps = 0.0, .params = n->fast, .sample_interval_m = 0.0,
                         .stop_station_m = 0.0, .stop_at_contact = false, .model = n->setup.model,
                         .sled = n->sled };
    ta_ride_result r;
    char rmsg[256];
    ta_ride_engine_trace(n->proto, &rs, &n->trace, &r, rmsg, sizeof rmsg);
    ta_ride_result_free(&r);
    *out = n;
    return TA_OK;
}

ta_status ta_ride_nominal_create(const ta_centreline *c, const ta_ride_surface *surf, const ta_speed_model *model,
                                 double gravity_mps2, ta_ride_nominal **out, char *msg, size_t msg_len)
{
    return nominal_make(c, surf, model, gravity_mps2, NULL, true, out, msg, msg_len);
}

ta_status ta_ride_nominal_create_model(const ta_centreline *c, const ta_ride_surface *surf,
                                       const ta_speed_model *model, double gravity_mps2,
                                       const ta_ride_model_setup *setup, ta_ride_nominal **out, char *msg,
                                       size_t msg_len)
{
    return nominal_make(c, surf, model, gravity_mps2, setup, true, out, msg, msg_len);
}

void ta_ride_envelope_free(ta_ride_envelope *e)
{
    if (!e)
        return;
    free(e->contacts);
    e->contacts = NULL;
    e->n_contacts = 0;
}

ta_status ta_ride_envelope_of(const ta_centreline *c, const ta_ride_surface *surf, const ta_speed_model *model,
                              double gravity_mps2, const ta_ride_rules *rules, double from_m, double to_m,
                              ta_side side, ta_ride_envelope *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    if (!c || !surf || !model || !rules || c->n_grade < 2)
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: no centreline or surface");
    ta_ride_nominal *n;
    ta_status st = nominal_make(c, surf, model, gravity_mps2, NULL, false, &n, msg, msg_len);
    if (st != TA_OK)
        return st;
    st = ta_ride_envelope_from(n, rules, from_m, to_m, side, out, msg, msg_len);
    ta_ride_nominal_free(n);
    return st;
}

/* The search's set-up shared by the envelope and the reach margin. */
static ta_status search_setup(search *S, const ta_ride_nominal *nominal, const ta_ride_rules *rules, double from_m,
                              double to_m, ta_side side, ta_ride_envelope *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    memset(S, 0, sizeof *S);
    if (!nominal || !rules)
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: no nominal ride or rules");
    const ta_centreline *c = nominal->c;
    const ta_speed_model *model = &nominal->model;
    const double first = c->grade[0].station_m, last = c->grade[c->n_grade - 1].station_m;
    if (!(isfinite(from_m) && isfinite(to_m) && from_m >= first && to_m <= last && from_m <= to_m))
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: stations %g-%g m are not an interval inside "
                       "the centreline [%g, %g] m", from_m, to_m, first, last);
    if (!(rules->window_m > 0.0 && rules->lateral_offset_m >= 0.0 && rules->steering_speed_mps >= 0.0 &&
          isfinite(rules->window_m + rules->lateral_offset_m + rules->steering_speed_mps)))
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: the ride rules must be finite, window_m > 0, "
                                                   "the perturbations >= 0");
    S->rules = rules;
    S->nominal = nominal;
    S->from = from_m;
    S->to = to_m;
    S->side = side;
    S->out = out;
    S->msg = msg;
    S->msg_len = msg_len;
    S->status = TA_OK;
    S->frozen = -1;
    S->converged_eps = CONVERGED_DEG;
    S->stop = to_m > first ? to_m : fmin(last, first + STATION_EPS_M);
    S->sled = nominal->setup.model == TA_RIDE_SLED;
    if (S->sled != (rules->model == TA_RIDE_SLED))
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: the rules ride the %s but the nominal ride is "
                       "the %s's", ta_ride_model_name(rules->model), ta_ride_model_name(nominal->setup.model));
    out->model = nominal->setup.model;
    if (S->sled) {
        /* doc/physics.md section 11's envelope: the errors' box and the grip; friction and drag at the
         * speed model's fastest end (the base's) */
        const ta_param_range *ls = &rules->late_steer_s, *kd = &rules->heading_kick_deg, *of = &rules->offset_m;
        const ta_param_range *gr = &nominal->setup.grip;
        if (!(isfinite(ls->lo + ls->hi + kd->lo + kd->hi + of->lo + of->hi + gr->lo + gr->hi) && ls->lo <= ls->hi &&
              kd->lo <= kd->hi && of->lo <= of->hi && gr->lo <= gr->hi))
            return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: the sled's errors box must be finite ranges, "
                           "min <= max");
        S->lo[0] = ls->lo;
        S->hi[0] = ls->hi;
        S->lo[1] = 0.0;
        S->hi[1] = 1.0;   /* per start: no width where no kick stretch lies on its rides (each_start) */
        S->lo[2] = gr->lo;
        S->hi[2] = gr->hi;
        S->lo[3] = of->lo;
        S->hi[3] = of->hi;
        /* the largest kick: a kick turns the runners towards the curve's inside, so a larger one at the same
         * station sends the sled there more steeply (not proven: the search is held to a grid of the box) */
        S->kick_deg = fabs(kd->hi) >= fabs(kd->lo) ? kd->hi : kd->lo;
    } else {
        S->lo[0] = -rules->lateral_offset_m;
        S->hi[0] = rules->lateral_offset_m;
        S->lo[1] = -rules->steering_speed_mps;
        S->hi[1] = rules->steering_speed_mps;
        S->lo[2] = model->friction_coeff.lo;
        S->hi[2] = model->friction_coeff.hi;
        S->lo[3] = model->drag_area_m2.lo;
        S->hi[3] = model->drag_area_m2.hi;
    }
    out->from_nominal = true;
    return ta_ride_engine_clone(nominal->proto, &S->eng, msg, msg_len);
}

/* The sled's kick stretches of this start: from each curve's exit transition
 * to KICK_PAST_EXIT_M past its end, inside the rides (a kick is applied
 * strictly between the start and the stop); the box's kick dimension has no
 * width where there is none (or no kick). */
static void kick_stretches(search *S)
{
    const ta_centreline *c = S->nominal->c;
    const double a0 = S->base.station_m + 1e-6, b0 = S->stop - 1e-6;
    S->n_kick = 0;
    S->kick_len = 0.0;
    for (size_t i = 0; i < c->n_curves && S->n_kick < KICK_MAX_INTERVALS; i++) {
        const ta_curve *cv = &c->curves[i];
        double end = cv->start_m + cv->length_m;
        double a = fmax(a0, end - cv->transition_m), b = fmin(b0, end + KICK_PAST_EXIT_M);
        if (!(b > a))
            continue;
        if (S->n_kick > 0 && a <= S->kick_b[S->n_kick - 1]) {   /* overlaps the one before: one stretch */
            S->kick_b[S->n_kick - 1] = fmax(S->kick_b[S->n_kick - 1], b);
            continue;
        }
        S->kick_a[S->n_kick] = a;
        S->kick_b[S->n_kick] = b;
        S->n_kick++;
    }
    for (int i = 0; i < S->n_kick; i++)
        S->kick_len += S->kick_b[i] - S->kick_a[i];
    S->lo[1] = 0.0;
    S->hi[1] = S->kick_len > 0.0 && S->kick_deg != 0.0 ? 1.0 : 0.0;
}

/* Each start of the location (window_m before it, then window_m apart while
 * a stretch of it lies more than window_m past the last start), S->base set
 * there, then per_start(S). */
static void each_start(search *S, void (*per_start)(search *S))
{
    const ta_centreline *c = S->nominal->c;
    const double first = c->grade[0].station_m;
    const double w = S->rules->window_m;
    for (int j = 0; S->status == TA_OK; j++) {
        double start = S->from - w + j * w;
        if (j > 0 && !(start + w < S->to))
            break;
        if (j > 0 && start <= first)
            continue;   /* the first start is already at the centreline's first station */
        S->window_start = fmax(first, start);
        S->out->starts++;
        ta_status st = window_start(S, c, &S->nominal->fast, S->nominal->gravity_mps2, S->msg, S->msg_len);
        if (st != TA_OK) {   /* from_nominal false once a start is not the nominal's */
            S->status = st;
            break;
        }
        if (!(S->base.speed_mps > 0.0) || S->stop <= S->base.station_m)
            continue;   /* the sled stops before this start: no run arrives from it */
        if (S->sled)
            kick_stretches(S);
        kick_prefix_clear(S);   /* another start: other rides */
        per_start(S);
    }
}

ta_status ta_ride_envelope_from(const ta_ride_nominal *nominal, const ta_ride_rules *rules, double from_m,
                                double to_m, ta_side side, ta_ride_envelope *out, char *msg, size_t msg_len)
{
    return ta_ride_envelope_judged(nominal, rules, from_m, to_m, side, NULL, out, msg, msg_len);
}

ta_status ta_ride_envelope_judged(const ta_ride_nominal *nominal, const ta_ride_rules *rules, double from_m,
                                  double to_m, ta_side side, const ta_contact_judge *judge, ta_ride_envelope *out,
                                  char *msg, size_t msg_len)
{
    search S;
    ta_status st = search_setup(&S, nominal, rules, from_m, to_m, side, out, msg, msg_len);
    if (st != TA_OK)
        return st;
    if (judge) {
        if (!judge->fn || !(judge->converged > 0.0 && isfinite(judge->converged))) {
            ta_ride_engine_free(S.eng);
            return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride envelope: a judge needs a function and a convergence "
                           "figure > 0");
        }
        S.judge = judge;
        S.converged_eps = judge->converged;
        out->judged = true;
    }
    each_start(&S, search_start);
    kick_prefix_clear(&S);
    free(S.kp);
    free(S.pts);
    free(S.index);
    ta_ride_engine_free(S.eng);
    if (S.status != TA_OK)
        ta_ride_envelope_free(out);
    return S.status;
}

/* ---- the reach margin of a location no ride of the box reaches ----------------------------
 *
 * g(w) = the largest entry angle on the location over the lateral offsets of
 * the box, of the rides whose lateral speed perturbation is w (friction and
 * drag area at the speed model's fastest end): a 9-point scan of the offset,
 * then NLopt's BOBYQA from its best point (REACH_LOCAL_EVALS rides).  The
 * margin is the smallest |w| with g(w) >= the critical angle: scanned at
 * REACH_STEPS steps from the box's bound to REACH_FACTOR times it, each sign,
 * and the first bracket bisected REACH_BISECTIONS times (its upper end is the
 * figure: a lateral speed known to reach the wall at that angle). */
#define REACH_FACTOR 5.0
#define REACH_STEPS 16
#define REACH_BISECTIONS 8
#define REACH_OFFSETS 9
#define REACH_LOCAL_EVALS 12

typedef struct {
    search *S;
    double w;
} reach_ctx;

static double reach_objective(unsigned n, const double *u, double *grad, void *data)
{
    (void)n;
    (void)grad;
    reach_ctx *r = data;
    search *S = r->S;
    double x[4] = { S->lo[0] + (S->hi[0] - S->lo[0]) * u[0], r->w, S->lo[2], S->lo[3] };
    lattice_point p;
    ride_point(S, x, &p);   /* the entry angle (the reach margin is not judged) */
    return p.hit ? p.value : 0.0;
}

static double reach_g(search *S, double w)
{
    reach_ctx r = { S, w };
    double best = 0.0, bu = 0.5;
    for (int i = 0; i < REACH_OFFSETS && S->status == TA_OK; i++) {
        double u = (double)i / (REACH_OFFSETS - 1);
        double v = reach_objective(1, &u, NULL, &r);
        if (v > best) {
            best = v;
            bu = u;
        }
    }
    if (!(S->hi[0] > S->lo[0]) || S->status != TA_OK)
        return best;
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, 1);
    if (!opt) {
        S->status = ta_fail(S->msg, S->msg_len, TA_ERR_NOMEM, "reach margin: nlopt_create failed");
        return best;
    }
    double lb = 0.0, ub = 1.0, step = 0.5 / (REACH_OFFSETS - 1), f = 0.0;
    if (nlopt_set_lower_bounds(opt, &lb) < 0 || nlopt_set_upper_bounds(opt, &ub) < 0 ||
        nlopt_set_max_objective(opt, reach_objective, &r) < 0 || nlopt_set_maxeval(opt, REACH_LOCAL_EVALS) < 0 ||
        nlopt_set_initial_step(opt, &step) < 0 || nlopt_set_xtol_abs1(opt, 1e-4) < 0) {
        nlopt_destroy(opt);
        S->status = ta_fail(S->msg, S->msg_len, TA_ERR_NUMERIC, "reach margin: NLopt refused its set-up");
        return best;
    }
    nlopt_result res = nlopt_optimize(opt, &bu, &f);
    nlopt_destroy(opt);
    /* a budget stop (NLOPT_MAXEVAL_REACHED) is normal; a failure is not */
    if (res < 0 && res != NLOPT_ROUNDOFF_LIMITED) {
        S->status = ta_fail(S->msg, S->msg_len, TA_ERR_NUMERIC, "reach margin: NLopt failed (%d)", (int)res);
        return best;
    }
    return fmax(best, f);
}

static void reach_start(search *S)
{
    ta_ride_envelope *o = S->out;
    const double w0 = S->rules->steering_speed_mps > 0.0 ? S->rules->steering_speed_mps : REACH_MIN_MPS;
    const double target = S->reach_angle_deg;
    for (int sg = -1; sg <= 1 && S->status == TA_OK; sg += 2) {
        double prev = 0.0;   /* |w| known not to reach (the box did not) */
        for (int k = 0; k <= REACH_STEPS && S->status == TA_OK; k++) {
            double w = w0 * (1.0 + (REACH_FACTOR - 1.0) * k / REACH_STEPS);
            if (o->reach_found && w >= o->reach_margin_mps)
                break;   /* no smaller than the one found already */
            if (!(reach_g(S, sg * w) >= target)) {
                prev = w;
                continue;
            }
            double lo = prev, hi = w;
            for (int b = 0; b < REACH_BISECTIONS && S->status == TA_OK; b++) {
                double m = 0.5 * (lo + hi);
                if (reach_g(S, sg * m) >= target)
                    hi = m;
                else
                    lo = m;
            }
            if (!o->reach_found || hi < o->reach_margin_mps) {
                o->reach_found = true;
                o->reach_margin_mps = hi;
            }
            break;
        }
    }
    o->reach_limit_mps = REACH_FACTOR * w0;
}

ta_status ta_ride_reach_margin(const ta_ride_nominal *nominal, const ta_ride_rules *rules, double from_m, double to_m,
                               ta_side side, double angle_deg, ta_ride_envelope *out, char *msg, size_t msg_len)
{
    search S;
    ta_status st = search_setup(&S, nominal, rules, from_m, to_m, side, out, msg, msg_len);
    if (st != TA_OK)
        return st;
    S.reach_angle_deg = angle_deg;
    if (S.sled) {   /* a sideways push at the start, as the point mass's (box_start) */
        S.lo[0] = -rules->lateral_offset_m;
        S.hi[0] = rules->lateral_offset_m;
    }
    each_start(&S, reach_start);
    kick_prefix_clear(&S);
    free(S.kp);
    free(S.pts);
    free(S.index);
    ta_ride_engine_free(S.eng);
    ta_ride_envelope_free(out);   /* its contacts: the margin is the result */
    return S.status;
}
