/*
 * ride.c - one point mass over the whole track surface (doc/physics.md
 * section 10), integrated by CVODE in the station s.
 *
 * The equations of section 3 on X(s, q) (ride_surface.h), with A = [X_s X_q],
 * G = A^T A, h = X_ss s'^2 + 2 X_sq s' q' + X_qq q'^2 (' = d/dt here):
 *
 *     G (s'', q'') = -A^T (g Z + h) - c G (s', q'),   c = (mu N/m + rho C_d A |v|^2 / (2 m)) / |v|
 *     N/m          = n . (h + g Z)
 *
 * (friction and drag lie along the velocity A (s', q'), so their tangent
 * projection is c G (s', q')).  The station always increases on a ride (the
 * sled stops first), so the independent variable is s and the state
 * (t, q, u = ds/dt, w = dq/dt) with dt/ds = 1/u, dq/ds = w/u, du/ds = s''/u,
 * dw/ds = q''/u; three more states integrate the plan heading psi' = k and
 * the centreline's plan position (x', y') = cos(theta) (cos psi, sin psi).
 *
 * Piece by piece: CVODE is re-initialised wherever the right-hand side is not
 * smooth, and never steps across such a place.  In s these are the grade
 * stations, the curves' ends and transition ends and the stations where a
 * blended radius crosses the 2 cm minimum (build_pieces); in q they are the
 * toes and the arcs' tops (the profile's curvature jumps), found by
 * root-finding, after which the next part's formulas take over (CVODE has by
 * then stepped past the root on the old part's formulas, so only a
 * re-initialisation at the root gives the state there).  The cross-section
 * stations, where the blend is C2, and a bank's ends are marks: the ride stops
 * there (to read the height) without a re-initialisation.  Without samples
 * the plan position (psi, x, y) is not integrated.
 *
 * Root functions (g in s):
 *   0, 1  q - toe_left, q - toe_right       a toe crossed (contact or a bank's foot)
 *   2, 3  q - top_left(s), q - top_right(s) an arc's top crossed (arc <-> wall)
 *   4     N/(m g) + AIRBORNE_G   falling: airborne
 *   5     z - wall height    rising, on a side: overtopped
 *   6     u - u_stop         falling: stopped
 *   7     dz/ds              falling, on a side: a highest point (bank maxima)
 *   8, 9  q -+ (b - REARM)   inwards: a side's contact re-armed
 *
 * A contact is the crossing of a fillet's toe (blended corner radius below
 * TA_RIDE_BANK_MIN_RADIUS_M) going outwards.  Its lateral speed w (along X_q,
 * which is orthogonal to X_s on the floor) is recorded and removed; the side
 * is then disarmed until the sled has moved REARM_M back onto the floor, so a
 * sled pressed against a wall (a fillet on the outside of a curve) rides up
 * the fillet instead of touching it again and again at vanishing angles.
 *
 * Solver: Adams-Moulton, fixed point (the project's set-up, ta_cvode.h); the
 * problem is not stiff (the slowest lateral period on a 2 cm fillet at 30 m/s
 * is ~1.5 m of station).
 *
 * The steered sled (model TA_RIDE_SLED, doc/physics.md section 11 as this
 * project reads it there) adds the runners' heading psi (from e_s towards e_q
 * in the tangent frame e_q = X_q, e_s = the unit part of X_s orthogonal to it,
 * n = e_s x e_q), their yaw rate omega and the work W done by friction, drag
 * and grip, all in s like the rest:
 *
 *     G (s'', q'') += A^T (-mu_lat (N+/m) tanh(v_perp / v_c) l),   l = n x d,  d = cos psi e_s + sin psi e_q
 *     psi'   = omega - omega_f,   omega_f = -(X_sq s' + X_qq q') . e_s
 *     omega' = (sat(omega_cmd, r_max) - omega) / tau
 *     omega_cmd = omega_f(s + v (tau_a - dt_ff); q, s', q') + (2 / T_p) sin(psi_des - psi)
 *     psi_des   = atan2(q_aim - q + (X_s . e_q) L_d, a_s L_d) + beta,   L_d = max(v T_p, L_min)
 *     W'     = mu (N+/m) v + k_d v^3 + mu_lat (N+/m) v_perp tanh(v_perp / v_c)
 *
 * q_aim the quasi-static line L_d ahead (plus an offset up the outer bank),
 * clamped to the corridor.  It has its own CVODE instance: Adams-Moulton up
 * to order 4 with Newton iteration, its own Jacobian (sled_jac) and a
 * structured LU (sled_ls), since the grip relaxes the slip at mu_lat N /
 * (m v_c), 90-430 1/s (see SLED_MAX_ORDER).  What makes omega_cmd jump is
 * locked between re-initialisations (drv_lock: each look point's bank or
 * fillet, the feed-forward's part of the cross-section) and two more root
 * functions find where it changes, as the sled's own part of the surface is
 * found; the integration re-starts there if the command jumps.  The
 * saturation and the kinks of the line (omega' continuous, its slope not) are
 * left to the error control.  A contact also sets psi = 0; a heading kick is
 * a station where psi jumps by sign(k) delta_psi.  With mu_lat = 0 the motion
 * is the point mass's, and the point mass's own instance and states are
 * untouched, so model TA_RIDE_POINT_MASS is the ride of before bit for bit.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "../dynamics/ta_cvode.h"
#include "ride_engine.h"
#include "ride_surface.h"

/* the point mass's states; the sled's add the runners' heading psi, their
 * yaw rate omega and the work done by friction, drag and grip */
enum { IT, IQ, IU, IW, IPSI, IPX, IPY, NSTATE, IHD = NSTATE, IOM, IWK, NSTATE_SLED };
/* The driver looks at NLOOK points ahead, f L_d for f = i / NLOOK (the corridor's; the last is the line's).
 * The sled's roots add ROOT_LOOK: a look point leaving the stretch between bank ends it was locked in (the
 * least distance of any to its stretch's ends: one function, not NLOOK, since CVODE checks every function
 * at every step and the driver re-locks all its points at any of them); ROOT_FF: q crossing the left or
 * right arc's top at the feed-forward station (the product of the two distances; its toes are the sled's
 * own, roots 0 and 1: the floor width is constant). */
enum { NLOOK = 8 };
/* The driver's look-up hints (ta_rs_section_near, piece_near): the look points' cross-sections, the
 * feed-forward's (its geometry, and its root functions), the line's and the feed-forward's pieces. */
enum { HS_LOOK = 0, HS_FF = NLOOK, HS_FF_ROOT, HP_LINE, HP_FF, NHINT };
enum { NROOT = 10, ROOT_LOOK = NROOT, ROOT_FF, NROOT_SLED };
#define MERGE_M 1e-9
/* rtol = atol = 1e-9: the energy with mu = 0 holds to 4e-8 relative on the
 * test track of tests/test_ride.c (its check asks 1e-6; 1e-8 gave 2.4e-7 and
 * 1e-10 6.8e-9, for about 15% fewer or 20% more steps: restarts dominate) */
#define REL_TOL 1e-9
#define ABS_TOL 1e-9
/* The sled's: Adams-Moulton (Newton) at the point mass's 1e-9, its order at most 4.  Its first contact
 * with mu_lat = 0 is the point mass's to 1.3e-6 m (tests/test_ride_sled.c; the check asks 1e-5): the
 * Adams methods' high orders are what make 1e-9 accurate enough, where BDF (order <= 5) met it 3.7e-5 m
 * away at 1e-9 and needed 1e-10, 30,300 steps on the example to 1,178 m against 17,200 here.  Above
 * order 4 Adams-Moulton's real stability interval (-3 at order 4, -1.8 at 5, -1.2 at 6) no longer holds
 * the grip's relaxation at the steps taken: orders 5-12 let v_perp drift 7e-9 m/s off the constant-bank
 * equilibrium that the check holds to 1e-9 (0 to roundoff at 4). */
/* (its tolerance is the point mass's, e->rel_tol: REL_TOL, or the envelope search's looser one set by
 * ta_ride_engine_set_tolerance; tests/test_ride_tolerance.c holds the sled's contacts at it too) */
#define SLED_MAX_ORDER 4
#define MAX_STEPS 200000L
#define STOP_SPEED_MPS 0.05    /* below this station rate the sled has stopped */
#define REARM_M 0.05           /* a judgement: 5 cm back onto the floor re-arms a side's contact */
#define MAX_CLOSE_ROOTS 8      /* tangential event crossings a ride steps over (CV_ILL_INPUT, below) */
#define NUDGE_M 1e-9           /* after a contact the sled is put this far inside the toe */
/* Airborne when N/(m g) falls below -AIRBORNE_G, a judgement: a vertical wall
 * in a straight carries a sled with N = 0 exactly (its fall down the wall is
 * then the constrained motion too), so "N falls to 0" would end every ride that
 * leaves a curve high on the wall, where the sled only slides down the wall
 * onto the bank; a pull of more than 2% of the weight means the surface falls
 * away faster than the free path (a crest, a wall curving away), and the sled
 * leaves it. */
#define AIRBORNE_G TA_RIDE_AIRBORNE_G
#define MAX_SAMPLES 1000000u
#define MAX_EVENTS 100000L     /* root returns in one ride: far more than any track has toes and tops */

typedef struct {
    double a, b;
    double G0, dG, k0, dk;
} piece;

typedef struct {
    double from, to;
    ta_side side;
} stretch;

struct ride_engine {
    const ta_centreline *c;
    const ta_ride_surface *surf;
    SUNContext sunctx;
    void *cvode;
    N_Vector y;
    SUNNonlinearSolver nls;
    piece *pieces;
    size_t n_pieces;
    stretch *banks;
    size_t n_banks;
    double *marks;             /* stations where a ride stops without re-initialising (build_pieces) */
    double *bank_ends;         /* the stations inside the centreline where a side's bank begins or ends, sorted */
    size_t n_bank_ends;
    double rel_tol;            /* the point mass's CVODE tolerance (rel = abs): REL_TOL unless set */
    size_t *section_hint;      /* where the last look-up found its cross-sections (ta_rs_section_near); it
                                  points into the engine, so that a const engine may update it */
    size_t section_hint_store;
    size_t *drv_hint;          /* the driver's hints (NHINT of them), like section_hint */
    size_t drv_hint_store[NHINT];
    size_t n_marks;
    bool owns_geometry;        /* false: pieces, banks, marks and bank ends are another engine's (ta_ride_engine_clone) */
    /* the sled's CVODE instance (made at its first ride: Adams to order 4, Newton, dense) */
    void *cvode_sl;
    N_Vector y_sl;
    SUNMatrix jac_sl;
    SUNLinearSolver ls_sl;
    /* the ride in progress */
    const piece *pc;
    rs_region reg;
    double g, mu, drag_k;      /* drag_k = rho C_d A / (2 m) */
    bool sled;                 /* the ride is the steered sled's (section 11) */
    bool plan_ridden;          /* the plan position is integrated: only the samples report it, so a ride
                                  without samples (every envelope ride) keeps it constant (a sincos per
                                  right-hand side, 5% of a ride) */
    ta_ride_sled sp;           /* its parameters (angles in degrees, as given) */
    ta_ride_driver line_drv;   /* the driver whose quasi-static line the samples report: the sled's, or for
                                  the point mass the start's sled driver when valid, else section 11's
                                  defaults (the point mass steers nothing: the line is what it is drawn
                                  against) */
    bool armed[2];
    /* The sled's driver between two re-initialisations (drv_lock): what makes its command jump is held
     * fixed, and a root function finds where it changes.  Each look point's side classes (a bank, or a
     * fillet whose limit is the toe's) hold over the stretch [look_lo, look_hi) between bank ends that it
     * was in, and the feed-forward uses the part of the cross-section q was on there. */
    bool look_bank[NLOOK][2];
    double look_lo[NLOOK], look_hi[NLOOK];
    double look_lim_low[NLOOK][2]; /* a lower bound of each side's limit (side_limit) over the stretch */
    double look_lim_min[2];        /* the least of them over the look points, per side */
    rs_region ff_reg;
    /* The steering command held at cmd_value (sled_jac): Newton's iteration matrix leaves out the driver's
     * own dependence on the state, which is slow beside the grip's (and costs most of a right-hand side) */
    bool cmd_frozen;
    double cmd_value;
    size_t n_left_banks;       /* of the ride's result: the left side's banks come first */
    /* the last start's plan heading and position, which depend on its station only */
    bool plan_valid;
    double plan_station_m, plan[3]; /* psi (rad), x, y (m) */
};

/* ------------------------------------------------------------------ mechanics */

typedef struct {
    rs_section x;
    rs_geom geo;
    double sdd, qdd;            /* s'', q'' */
    double n_per_m;
    double speed;
    double cos_t;
    double k;
} mech;

static void eval_mech(const ride_engine *e, double s, double q, double u, double w, mech *m)
{
    const piece *p = e->pc;
    double d = s - p->a;
    rs_line L;
    ta_rs_line_make(p->G0 + p->dG * d, p->dG, p->k0 + p->dk * d, p->dk, &L);
    ta_rs_section_near(e->surf, s, e->section_hint, &m->x);
    rs_geom *g = &m->geo;
    ta_rs_eval(&L, &m->x, q, e->reg, g);
    double G11 = 0, G12 = 0, G22 = 0, r1 = 0, r2 = 0, nh = 0;
    for (int i = 0; i < 3; i++) {
        double h = g->Xss[i] * u * u + 2.0 * g->Xsq[i] * u * w + g->Xqq[i] * w * w;
        double f = -h - (i == 2 ? e->g : 0.0);
        G11 += g->Xs[i] * g->Xs[i];
        G12 += g->Xs[i] * g->Xq[i];
        G22 += g->Xq[i] * g->Xq[i];
        r1 += g->Xs[i] * f;
        r2 += g->Xq[i] * f;
        nh += g->n[i] * h;
    }
    double det = G11 * G22 - G12 * G12;
    m->sdd = (G22 * r1 - G12 * r2) / det;
    m->qdd = (G11 * r2 - G12 * r1) / det;
    m->n_per_m = nh + e->g * g->n[2];
    double v2 = G11 * u * u + 2.0 * G12 * u * w + G22 * w * w;
    m->speed = sqrt(fmax(v2, 0.0));
    if (m->speed > 0.0) {
        double c = (e->mu * fmax(m->n_per_m, 0.0) + e->drag_k * v2) / m->speed;
        m->sdd -= c * u;
        m->qdd -= c * w;
    }
    m->cos_t = L.cos_t;
    m->k = L.k;
}

/* ------------------------------------------------------------------ the sled (section 11) */

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* The tangent frame: e_q = X_q, e_s the unit part of X_s orthogonal to it
 * (|X_s - (X_s . e_q) e_q| = a_s), n = e_s x e_q. */
typedef struct {
    double es[3], eq[3], n[3];
    double a_s;
    double xs_q;                /* X_s . e_q: the track's own direction climbs at atan2(xs_q, a_s) in the frame */
} sframe;

static void tangent_frame(const rs_geom *g, sframe *f)
{
    double c = dot3(g->Xs, g->Xq);
    double t[3];
    for (int i = 0; i < 3; i++)
        t[i] = g->Xs[i] - c * g->Xq[i];
    f->a_s = sqrt(dot3(t, t));
    f->xs_q = c;
    for (int i = 0; i < 3; i++) {
        f->es[i] = t[i] / f->a_s;
        f->eq[i] = g->Xq[i];
    }
    f->n[0] = f->es[1] * f->eq[2] - f->es[2] * f->eq[1];
    f->n[1] = f->es[2] * f->eq[0] - f->es[0] * f->eq[2];
    f->n[2] = f->es[0] * f->eq[1] - f->es[1] * f->eq[0];
}

/* omega_f = -(X_sq s' + X_qq q') . e_s: the rate at which (e_s, e_q) turns
 * about n along the path. */
static double frame_rate(const rs_geom *g, const sframe *f, double u, double w)
{
    double r = 0.0;
    for (int i = 0; i < 3; i++)
        r += (g->Xsq[i] * u + g->Xqq[i] * w) * f->es[i];
    return -r;
}

/* The piece that holds s (pieces[i].a <= s, the first one before the first
 * station), trying *hint and the one after it first: the driver looks at
 * stations that move on with the sled. */
static const piece *piece_near(const ride_engine *e, double s, size_t *hint)
{
    const size_t n = e->n_pieces, h = *hint < n ? *hint : 0;
    for (size_t i = h; i < n && i <= h + 1; i++)
        if (e->pieces[i].a <= s && (i + 1 == n || s < e->pieces[i + 1].a))
            return &e->pieces[*hint = i];
    size_t lo = 0, hi = n;   /* pieces[lo].a <= s */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (e->pieces[mid].a <= s)
            lo = mid;
        else
            hi = mid;
    }
    return &e->pieces[*hint = lo];
}

/* The centreline at any station s >= the first: the piece's line inside it, a
 * straight at the last grade past it ("looking past the finish sees a
 * straight"). */
static void line_at(const ride_engine *e, double s, size_t *hint, rs_line *L)
{
    const ta_centreline *c = e->c;
    const double last = c->grade[c->n_grade - 1].station_m;
    if (s >= last) {
        ta_rs_line_make(ta_centreline_grade(c, last) / 100.0, 0.0, 0.0, 0.0, L);
        return;
    }
    const piece *p = piece_near(e, s, hint);
    double d = s - p->a;
    ta_rs_line_make(p->G0 + p->dG * d, p->dG, p->k0 + p->dk * d, p->dk, L);
}

/* The surface at any station (the look-ahead's; before the first station,
 * the first's), the line as line_at; q's part as ta_rs_region_of gives it for
 * moving dir, or *reg's when reg is given.  hint: the hints (section, piece)
 * to use, or NULL. */
static void geom_at(const ride_engine *e, double s, double q, double dir, const rs_region *reg, size_t *hint_x,
                    size_t *hint_p, rs_geom *g, rs_section *x)
{
    size_t hx = 0, hp = 0;
    s = fmax(s, e->c->grade[0].station_m);
    rs_line L;
    line_at(e, s, hint_p ? hint_p : &hp, &L);
    ta_rs_section_near(e->surf, s, hint_x ? hint_x : &hx, x);
    ta_rs_eval(&L, x, q, reg ? *reg : ta_rs_region_of(x, q, dir), g);
}

/* The highest q (unsigned) the driver's line may use on a side: a fillet's
 * toe less m_floor; a bank's top less m_top, the top being the arc's top or,
 * on a wall lower than the arc, the arc at the wall's height.  bank: the
 * side's class (the look point's lock, which holds a little past a bank's
 * end until the root finder stops there: the bank's formula is continued). */
static double side_limit(const ta_ride_driver *d, const rs_section *x, int side, bool bank)
{
    double b = x->half_w;
    if (!bank)
        return b - d->line_floor_margin_m;
    double r = x->r[side], h = x->height[side];
    double top = h < r ? b + r * acos(1.0 - h / r) : b + 0.5 * M_PI * r;
    return top - d->line_top_margin_m;
}

/* The quasi-static line q_ref(s, v) and the outer side's sign sigma (0 on a
 * straight); bank[side]: the sides' classes there (as side_limit); d: the
 * driver whose line it is (its phi_0 and margins); hint_line, hint_sec: the
 * look-ups' hints (the driver's own, or a sample's, so that a sample does not
 * move the driver's). */
static double line_ref(const ride_engine *e, const ta_ride_driver *d, double s, double v, const bool bank2[2],
                       size_t *hint_line, size_t *hint_sec, double *sigma)
{
    const ta_centreline *c = e->c;
    const double last = c->grade[c->n_grade - 1].station_m;
    *sigma = 0.0;
    if (s >= last)
        return 0.0;
    rs_line L;   /* the piece's line: its curvature is the centreline's (linear on a piece), and its grade */
    line_at(e, s, hint_line, &L);
    const double k = L.k;
    if (k == 0.0)
        return 0.0;
    const double sg = k > 0.0 ? -1.0 : 1.0;
    const int outer = sg > 0.0 ? TA_SIDE_LEFT : TA_SIDE_RIGHT;
    *sigma = sg;
    rs_section x;
    ta_rs_section_near(e->surf, s, hint_sec, &x);
    const double b = x.half_w;
    const bool bank = bank2[outer];
    const double r = bank ? x.r[outer] : 0.0;
    const double num = v * v / (e->g * L.cos_t), R = 1.0 / fabs(k);
    /* tan(phi) = num / (R + b + r sin phi): the right side falls with phi, so
     * the root is unique; Newton from the root of r = 0 */
    double phi = atan(num / (R + b));
    for (int i = 0; i < 50 && r > 0.0; i++) {
        const double sn = sin(phi), cs = cos(phi), tn = sn / cs;   /* one sincos: this runs every right-hand side */
        double D = R + b + r * sn;
        double f = tn * D - num, df = D / (cs * cs) + tn * r * cs;
        double step = f / df;
        phi -= step;
        if (fabs(step) < 1e-15)
            break;
    }
    const double phi0 = d->line_min_inclination_deg * M_PI / 180.0;
    double uq;
    if (bank) {
        uq = phi >= phi0 ? b + r * phi : (b + r * phi0) * phi / phi0;
        uq = fmin(uq, side_limit(d, &x, outer, true));
    } else {
        uq = (b - d->line_floor_margin_m) * fmin(1.0, phi / phi0);
    }
    return sg * uq;
}

/* The steering command omega_cmd (before the saturation). */
static double driver_command(const ride_engine *e, double s, const double *y, double v, const sframe *fr)
{
    const ta_ride_driver *d = &e->sp.driver;
    const ta_ride_driver_errors *er = &e->sp.errors;
    const double q = y[IQ], u = y[IU], w = y[IW];
    /* feed-forward: the frame's rate where the sled will be, at today's q, s', q' */
    rs_geom gf;
    rs_section xf;
    geom_at(e, s + v * (d->anticipation_s - er->late_steer_s), q, w, &e->ff_reg, &e->drv_hint[HS_FF],
            &e->drv_hint[HP_FF], &gf, &xf);
    sframe ff;
    tangent_frame(&gf, &ff);
    const double om_ff = frame_rate(&gf, &ff, u, w);
    /* pure pursuit of the line L_d ahead, kept inside the corridor */
    const double Ld = fmax(v * d->preview_s, d->look_ahead_min_m);
    double sigma;
    double qa = line_ref(e, d, s + Ld, v, e->look_bank[NLOOK - 1], &e->drv_hint[HP_LINE],
                         &e->drv_hint[HS_LOOK + NLOOK - 1], &sigma) + sigma * er->offset_m;
    /* every side's limit is at least b - max(m_floor, m_top) (a bank's top is above the toe): a side the
     * whole aim line stays inside of needs no cross-section */
    const double lim_low = 0.5 * e->surf->floor_width_m - fmax(d->line_floor_margin_m, d->line_top_margin_m);
    /* the aim line q + f (q_aim - q) reaches max(sg q, sg q_aim) on side sg: below every look point's bound,
     * with each point inside its stretch, it passes no limit (the loop below would change nothing) */
    bool clear = fmax(q, qa) <= e->look_lim_min[TA_SIDE_LEFT] && fmax(-q, -qa) <= e->look_lim_min[TA_SIDE_RIGHT];
    for (int i = 1; i <= NLOOK && clear; i++) {
        const double at = s + (double)i / NLOOK * Ld;
        clear = at >= e->look_lo[i - 1] && at < e->look_hi[i - 1];
    }
    for (int i = 1; i <= NLOOK && !clear; i++) {
        const double f = (double)i / NLOOK;
        if (fabs(q) <= lim_low && fabs(qa) <= lim_low)
            break;
        /* a side whose limit's lower bound over the look point's stretch the aim line does not pass needs
         * no cross-section (past the stretch's end, until the root finder stops there, there is no bound) */
        const double at = s + f * Ld;
        const bool inside = at >= e->look_lo[i - 1] && at < e->look_hi[i - 1];
        bool have = false;
        rs_section xc;
        for (int side = 0; side < 2; side++) {
            const double sg = side == TA_SIDE_LEFT ? 1.0 : -1.0;
            if (inside && sg * (q + f * (qa - q)) <= e->look_lim_low[i - 1][side])
                continue;
            if (!have)
                ta_rs_section_near(e->surf, at, &e->drv_hint[HS_LOOK + i - 1], &xc);
            have = true;
            const double lim = side_limit(d, &xc, side, e->look_bank[i - 1][side]);
            if (sg * (q + f * (qa - q)) > lim && sg * q < lim)
                qa = q + (sg * lim - q) / f;
        }
    }
    /* the aim point X(s + L_d, q_aim) - X(s, q) = a_s L_d e_s + ((X_s . e_q) L_d + q_aim - q) e_q to first
     * order: section 11's atan2(q_aim - q, a_s L_d) leaves out X_s . e_q, which is 0 on the floor but
     * -sin(theta) z_q on a bank (doc/physics.md, this project's reading) */
    const double psi_des = atan2(qa - q + fr->xs_q * Ld, fr->a_s * Ld) + er->heading_bias_deg * M_PI / 180.0;
    return om_ff + (2.0 / d->preview_s) * sin(psi_des - y[IHD]);
}

void ta_ride_sled_frame(const ride_engine *e, double s, double q, double u, double w, double es[3], double eq[3],
                     double n[3], double *omega_f)
{
    rs_geom g;
    rs_section x;
    geom_at(e, s, q, w, NULL, NULL, NULL, &g, &x);
    sframe f;
    tangent_frame(&g, &f);
    memcpy(es, f.es, sizeof f.es);
    memcpy(eq, f.eq, sizeof f.eq);
    memcpy(n, f.n, sizeof f.n);
    *omega_f = frame_rate(&g, &f, u, w);
}

/* Where the driver looks from s at speed v: the feed-forward's station, and
 * the look points s + (i / NLOOK) L_d, i = 1..NLOOK, into look[]. */
static double look_points(const ride_engine *e, double s, double v, double look[NLOOK])
{
    const ta_ride_driver *d = &e->sp.driver;
    const double Ld = fmax(v * d->preview_s, d->look_ahead_min_m);
    for (int i = 0; i < NLOOK; i++)
        look[i] = s + (double)(i + 1) / NLOOK * Ld;
    return s + v * (d->anticipation_s - e->sp.errors.late_steer_s);
}

/* A lower bound of side_limit over the stretch (lo, hi) between bank ends,
 * on a side of class bank there: a fillet's is its own (b - m_floor); a
 * bank's top b + r acos(1 - h/r) (b + r pi/2 where h >= r) rises with both r
 * and h, and inside the stretch r >= TA_RIDE_BANK_MIN_RADIUS_M and h is at
 * least the least height of the cross-sections whose blends reach into it.
 * -HUGE_VAL (no bound) for a stretch over more than 64 cross-sections, which
 * would cost more to bound than it saves. */
static double limit_low(const ride_engine *e, double lo, double hi, int side, bool bank)
{
    const ta_ride_driver *d = &e->sp.driver;
    const ta_ride_surface *sf = e->surf;
    const double b = 0.5 * sf->floor_width_m;
    if (!bank)
        return b - d->line_floor_margin_m;
    size_t a = 0, z = sf->n_sections;   /* the sections from the last at or before lo to the first after hi */
    while (a < z) {
        size_t mid = a + (z - a) / 2;
        if (sf->sections[mid].station_m <= lo)
            a = mid + 1;
        else
            z = mid;
    }
    a = a > 0 ? a - 1 : 0;
    double h = INFINITY;
    size_t k = a;
    for (; k < sf->n_sections && k < a + 64; k++) {
        h = fmin(h, sf->sections[k].side[side].height_m);
        if (sf->sections[k].station_m > hi)
            break;
    }
    if (k == a + 64)
        return -HUGE_VAL;
    const double r = TA_RIDE_BANK_MIN_RADIUS_M;
    const double top = h < r ? b + r * acos(1.0 - h / r) : b + 0.5 * M_PI * r;
    return top - d->line_top_margin_m - 1e-9;   /* the blend's roundoff at the stretch's ends */
}

/* Lock the driver at (s, y) (see ride_engine's look_bank): each look point's
 * stretch between bank ends, its sides' classes there (read at the stretch's
 * middle, not at its ends, where the blend is at the threshold), and the part
 * q is on at the feed-forward station.  Made at every re-initialisation, and
 * for the look point or feed-forward whose root was found. */
static void drv_lock(ride_engine *e, double s, const double *y, double speed)
{
    double look[NLOOK];
    const double sff = look_points(e, s, speed, look);
    const double *be = e->bank_ends;
    for (int i = 0; i < NLOOK; i++) {
        size_t lo = 0, hi = e->n_bank_ends;   /* the first bank end after look[i] */
        while (lo < hi) {
            size_t mid = lo + (hi - lo) / 2;
            if (be[mid] <= look[i])
                lo = mid + 1;
            else
                hi = mid;
        }
        e->look_lo[i] = lo > 0 ? be[lo - 1] : -HUGE_VAL;
        e->look_hi[i] = lo < e->n_bank_ends ? be[lo] : HUGE_VAL;
        const double at = lo > 0 && lo < e->n_bank_ends ? 0.5 * (be[lo - 1] + be[lo])
                          : lo > 0                      ? be[lo - 1] + 1.0
                          : lo < e->n_bank_ends         ? be[lo] - 1.0
                                                        : look[i];
        rs_section x;
        ta_rs_section_at(e->surf, at, &x);
        for (int side = 0; side < 2; side++) {
            e->look_bank[i][side] = x.r_raw[side] >= TA_RIDE_BANK_MIN_RADIUS_M;
            e->look_lim_low[i][side] = limit_low(e, e->look_lo[i], e->look_hi[i], side, e->look_bank[i][side]);
        }
    }
    for (int side = 0; side < 2; side++) {
        e->look_lim_min[side] = HUGE_VAL;
        for (int i = 0; i < NLOOK; i++)
            e->look_lim_min[side] = fmin(e->look_lim_min[side], e->look_lim_low[i][side]);
    }
    rs_section x;
    ta_rs_section_at(e->surf, fmax(sff, e->c->grade[0].station_m), &x);   /* as geom_at */
    /* at the feed-forward's root q can sit exactly on the top there, which moves with that station (at
     * about s'): a tie broken by q's own rate alone kept the wall's formula where the sled entered the
     * arc, a command 1.5 rad/s off until the next lock (doc/physics.md section 11, the isolated rides) */
    e->ff_reg = ta_rs_region_moving(&x, y[IQ], y[IW], y[IU]);
}

/* The sled's terms at one state, m from eval_mech there: the grip added to
 * (s'', q''), the heading's and the steering's rates (d/dt) and the power of
 * friction, drag and grip (per unit mass). */
typedef struct {
    double omega_f, cmd, v_perp, power;
    double dpsi, domega;
} sled_terms;

static void eval_sled(const ride_engine *e, double s, const double *y, mech *m, sled_terms *t)
{
    const rs_geom *g = &m->geo;
    const double u = y[IU], w = y[IW], psi = y[IHD];
    sframe fr;
    tangent_frame(g, &fr);
    double l[3], V[3];
    for (int i = 0; i < 3; i++) {
        l[i] = -sin(psi) * fr.es[i] + cos(psi) * fr.eq[i];
        V[i] = g->Xs[i] * u + g->Xq[i] * w;
    }
    const double v = m->speed, np = fmax(m->n_per_m, 0.0);
    t->v_perp = dot3(V, l);
    const double th = tanh(t->v_perp / e->sp.slip_speed_mps), F = e->sp.grip * np * th;
    /* G (s'', q'') += A^T (-F l) */
    const double G11 = dot3(g->Xs, g->Xs), G12 = dot3(g->Xs, g->Xq), G22 = dot3(g->Xq, g->Xq);
    const double det = G11 * G22 - G12 * G12;
    const double r1 = -F * dot3(g->Xs, l), r2 = -F * dot3(g->Xq, l);
    m->sdd += (G22 * r1 - G12 * r2) / det;
    m->qdd += (G11 * r2 - G12 * r1) / det;
    t->omega_f = frame_rate(g, &fr, u, w);
    t->cmd = e->cmd_frozen ? e->cmd_value : driver_command(e, s, y, v, &fr);
    const double rmax = e->sp.driver.yaw_rate_max_rad_s;
    const double sat = fmax(-rmax, fmin(rmax, t->cmd));
    t->dpsi = y[IOM] - t->omega_f;
    t->domega = (sat - y[IOM]) / e->sp.driver.lag_s;
    t->power = e->mu * np * v + e->drag_k * v * v * v + e->sp.grip * np * t->v_perp * th;
}

static int rhs(sunrealtype s, N_Vector yv, N_Vector ydot, void *user)
{
    const ride_engine *e = user;
    const double *y = N_VGetArrayPointer(yv);
    double *d = N_VGetArrayPointer(ydot);
    double u = y[IU];
    if (!(u > 0.0))
        return 1;   /* recoverable: a trial step overshot the stop; CVODE retries smaller */
    mech m;
    eval_mech(e, s, y[IQ], u, y[IW], &m);
    d[IT] = 1.0 / u;
    d[IQ] = y[IW] / u;
    d[IU] = m.sdd / u;
    d[IW] = m.qdd / u;
    if (e->plan_ridden) {
        d[IPSI] = m.k;
        d[IPX] = m.cos_t * cos(y[IPSI]);
        d[IPY] = m.cos_t * sin(y[IPSI]);
    } else {
        d[IPSI] = d[IPX] = d[IPY] = 0.0;
    }
    if (e->sled) {
        sled_terms t;
        eval_sled(e, s, y, &m, &t);
        d[IU] = m.sdd / u;
        d[IW] = m.qdd / u;
        d[IHD] = t.dpsi / u;
        d[IOM] = t.domega / u;
        d[IWK] = t.power / u;
        if (!isfinite(d[IHD]) || !isfinite(d[IOM]))
            return 1;
    }
    return isfinite(d[IU]) && isfinite(d[IW]) ? 0 : 1;
}

/* The steering command omega_cmd at (s, y) (before the saturation). */
static double sled_command(const ride_engine *e, double s, const double *y)
{
    mech m;
    sled_terms t;
    eval_mech(e, s, y[IQ], y[IU], y[IW], &m);
    eval_sled(e, s, y, &m, &t);
    return t.cmd;
}

/* The sled's Jacobian for CVODE's Newton iteration: forward differences
 * like CVODE's own (cvLsDenseDQJac: the same increments), with the steering
 * command held at its value at y (cmd_frozen), and only over the states the
 * right-hand side depends on (the time, the plan position and the work enter
 * none).  Only the iteration matrix is approximate: the residuals are the
 * right-hand side's own, so the solution is not changed, only how fast
 * Newton converges; the driver's dependence (its gain 2 / T_p through a lag
 * tau, 10 1/s by default) is small beside the grip's mu_lat N / (m v_c). */
static int sled_jac(sunrealtype s, N_Vector yv, N_Vector fy, SUNMatrix J, void *user, N_Vector t1, N_Vector t2,
                    N_Vector t3)
{
    ride_engine *e = user;
    const double *y = N_VGetArrayPointer(yv), *f0 = N_VGetArrayPointer(fy);
    double *yp = N_VGetArrayPointer(t1), *fp = N_VGetArrayPointer(t2), *ewt = N_VGetArrayPointer(t3);
    if (!(y[IU] > 0.0))
        return 1;
    mech m;
    sled_terms t;
    eval_mech(e, s, y[IQ], y[IU], y[IW], &m);
    eval_sled(e, s, y, &m, &t);
    double h = 0.0;
    if (CVodeGetErrWeights(e->cvode_sl, t3) != CV_SUCCESS || CVodeGetCurrentStep(e->cvode_sl, &h) != CV_SUCCESS)
        return -1;
    const double fnorm = N_VWrmsNorm(fy, t3), srur = sqrt(SUN_UNIT_ROUNDOFF);
    const double min_inc = fnorm != 0.0 ? 1000.0 * fabs(h) * SUN_UNIT_ROUNDOFF * NSTATE_SLED * fnorm : 1.0;
    static const int cols[] = { IQ, IU, IW, IPSI, IHD, IOM };
    SUNMatZero(J);
    memcpy(yp, y, NSTATE_SLED * sizeof *y);
    e->cmd_value = t.cmd;
    e->cmd_frozen = true;
    int status = 0;
    for (size_t c = 0; c < sizeof cols / sizeof *cols && status == 0; c++) {
        const int j = cols[c];
        if (j == IPSI && !e->plan_ridden)
            continue;   /* the plan is not ridden: its rates are 0 */
        const double inc = fmax(srur * fabs(y[j]), min_inc / ewt[j]);
        yp[j] = y[j] + inc;
        status = rhs(s, t1, t2, e);
        for (int i = 0; i < NSTATE_SLED && status == 0; i++)
            SM_ELEMENT_D(J, i, j) = (fp[i] - f0[i]) / inc;
        yp[j] = y[j];
    }
    e->cmd_frozen = false;
    return status;
}

static int roots(sunrealtype s, N_Vector yv, sunrealtype *gout, void *user)
{
    const ride_engine *e = user;
    const double *y = N_VGetArrayPointer(yv);
    mech m;
    double u = y[IU] > 0.0 ? y[IU] : 1e-300;
    eval_mech(e, s, y[IQ], u, y[IW], &m);
    double q = y[IQ];
    gout[0] = q - ta_rs_toe_q(&m.x, TA_SIDE_LEFT);
    gout[1] = q - ta_rs_toe_q(&m.x, TA_SIDE_RIGHT);
    gout[2] = q - ta_rs_top_q(&m.x, TA_SIDE_LEFT);
    gout[3] = q - ta_rs_top_q(&m.x, TA_SIDE_RIGHT);
    gout[4] = m.n_per_m / e->g + AIRBORNE_G;
    bool on_side = e->reg.part != RS_FLOOR;
    gout[5] = on_side ? m.geo.z - m.x.height[e->reg.side] : -1.0;
    gout[6] = y[IU] - STOP_SPEED_MPS;
    gout[7] = on_side ? m.geo.z_s + m.geo.z_q * y[IW] / u : 1.0;
    gout[8] = q - (m.x.half_w - REARM_M);
    gout[9] = q + (m.x.half_w - REARM_M);
    if (e->sled) {
        double look[NLOOK];
        const double sff = look_points(e, s, m.speed, look);
        double g = 1e30;   /* > 0 while every look point is inside its locked stretch; finite for CVODE */
        for (int i = 0; i < NLOOK; i++) {
            const double a = look[i] - e->look_lo[i], b = e->look_hi[i] - look[i];
            g = a < g ? a : g;
            g = b < g ? b : g;
        }
        gout[ROOT_LOOK] = g;
        rs_section xf;
        ta_rs_section_near(e->surf, fmax(sff, e->c->grade[0].station_m), &e->drv_hint[HS_FF_ROOT], &xf);
        gout[ROOT_FF] = (q - ta_rs_top_q(&xf, TA_SIDE_LEFT)) * (q - ta_rs_top_q(&xf, TA_SIDE_RIGHT));
    }
    return 0;
}

/* ------------------------------------------------------------------ pieces */

static int cmp_double(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

/* The station in (a, b) where the blend of one side's radius from ra to rb
 * crosses level (it is monotone: the smootherstep is), by bisection. */
static double blend_crossing(double a, double b, double ra, double rb, double level)
{
    double lo = 0.0, hi = 1.0, d1, d2;
    for (int i = 0; i < 60; i++) {
        double f = 0.5 * (lo + hi);
        double r = ra + (rb - ra) * ta_rs_smootherstep(f, &d1, &d2);
        if ((r - level) * (rb - ra) < 0.0)
            lo = f;
        else
            hi = f;
    }
    return a + 0.5 * (lo + hi) * (b - a);
}

/* Stations where a side's radius crosses level, into out (count returned). */
static size_t level_crossings(const ta_ride_surface *sf, int side, double level, double *out)
{
    size_t k = 0;
    for (size_t i = 0; i + 1 < sf->n_sections; i++) {
        double ra = sf->sections[i].side[side].corner_radius_m, rb = sf->sections[i + 1].side[side].corner_radius_m;
        if ((ra - level) * (rb - level) < 0.0)
            out[k++] = blend_crossing(sf->sections[i].station_m, sf->sections[i + 1].station_m, ra, rb, level);
    }
    return k;
}

/* The stretches where a side's blended radius is >= the bank threshold: walk
 * the cross-sections with the state at the first station; a blend toggles it
 * where it crosses the threshold (at a station itself when a given radius is
 * exactly the threshold). */
static bool build_banks(ride_engine *e)
{
    const ta_ride_surface *sf = e->surf;
    const double first = e->c->grade[0].station_m, last = e->c->grade[e->c->n_grade - 1].station_m;
    const double level = TA_RIDE_BANK_MIN_RADIUS_M;
    e->banks = calloc(sf->n_sections + 2, 2 * sizeof *e->banks);
    if (!e->banks)
        return false;
    for (int side = 0; side < 2; side++) {
        bool open = sf->sections[0].side[side].corner_radius_m >= level;
        double from = sf->sections[0].station_m;
        for (size_t i = 0; i + 1 < sf->n_sections; i++) {
            const ta_ride_cross_section *a = &sf->sections[i], *b = &sf->sections[i + 1];
            double ra = a->side[side].corner_radius_m, rb = b->side[side].corner_radius_m;
            if (open == (rb >= level))
                continue;
            double at = blend_crossing(a->station_m, b->station_m, ra, rb, level);
            if (open && at > from)
                e->banks[e->n_banks++] = (stretch){ from, at, (ta_side)side };
            open = !open;
            from = at;
        }
        if (open)
            e->banks[e->n_banks++] = (stretch){ from, last, (ta_side)side };
    }
    /* clip to the centreline (constant values extend a bank before the first station) */
    size_t k = 0;
    for (size_t i = 0; i < e->n_banks; i++) {
        stretch b = e->banks[i];
        if (e->banks[i].from <= first + MERGE_M && sf->sections[0].side[b.side].corner_radius_m >= level)
            b.from = first;
        b.from = fmax(b.from, first);
        b.to = fmin(b.to, last);
        if (b.to > b.from)
            e->banks[k++] = b;
    }
    e->n_banks = k;
    return true;
}

/* The stations in (first, last) of br[0..k), sorted, those within MERGE_M
 * of the one before dropped; their number. */
static size_t sorted_inside(double *br, size_t k, double first, double last)
{
    size_t m = 0;
    for (size_t i = 0; i < k; i++)
        if (br[i] > first + MERGE_M && br[i] < last - MERGE_M)
            br[m++] = br[i];
    qsort(br, m, sizeof *br, cmp_double);
    size_t n = 0;
    for (size_t i = 0; i < m; i++)
        if (n == 0 || br[i] - br[n - 1] > MERGE_M)
            br[n++] = br[i];
    return n;
}

/* The pieces: the stretches between the stations where the right-hand side
 * is not smooth, where a ride re-initialises CVODE (whose Adams method
 * restarts at order 1: about 9 steps and 20 right-hand sides each).  These
 * are the grade stations (the grade is piecewise linear: the floor's
 * curvature jumps), the curves' ends and transition ends (the curvature's
 * slope jumps) and the stations where a blended corner radius crosses the
 * 2 cm minimum (the radius is clamped there: its slope jumps).
 *
 * The marks: the stations where a ride only stops, to note its height, and
 * goes on without a re-initialisation (from CVODE's interpolated state):
 * the cross-section stations, where the smootherstep blend keeps the radius
 * and its first two derivatives continuous (only the third jumps, which the
 * error control absorbs), and the banks' ends (the height is read there).
 * Each re-initialisation costs about 20 right-hand sides (issue 28); on the
 * example most cross-sections sit on curve and transition ends, which restart
 * anyway, and the nominal ride went from 4,928 to 4,843 steps. */
static bool build_pieces(ride_engine *e)
{
    const ta_centreline *c = e->c;
    const ta_ride_surface *sf = e->surf;
    size_t nb = c->n_grade + 4 * c->n_curves + 2 * sf->n_sections + 4;
    double *br = malloc(nb * sizeof *br);
    e->marks = malloc((sf->n_sections + 2 * e->n_banks + 1) * sizeof *e->marks);
    if (!br || !e->marks) {
        free(br);
        return false;
    }
    const double first = c->grade[0].station_m, last = c->grade[c->n_grade - 1].station_m;
    size_t nm = 0;
    for (size_t i = 0; i < sf->n_sections; i++)
        e->marks[nm++] = sf->sections[i].station_m;
    for (size_t i = 0; i < e->n_banks; i++) {
        e->marks[nm++] = e->banks[i].from;
        e->marks[nm++] = e->banks[i].to;
    }
    e->n_marks = sorted_inside(e->marks, nm, first, last);
    e->bank_ends = malloc((2 * e->n_banks + 1) * sizeof *e->bank_ends);
    if (!e->bank_ends) {
        free(br);
        return false;
    }
    for (size_t i = 0; i < e->n_banks; i++) {
        e->bank_ends[2 * i] = e->banks[i].from;
        e->bank_ends[2 * i + 1] = e->banks[i].to;
    }
    e->n_bank_ends = sorted_inside(e->bank_ends, 2 * e->n_banks, first, last);
    size_t k = 0;
    for (size_t i = 0; i < c->n_grade; i++)
        br[k++] = c->grade[i].station_m;
    for (size_t i = 0; i < c->n_curves; i++) {
        const ta_curve *cv = &c->curves[i];
        br[k++] = cv->start_m;
        br[k++] = cv->start_m + cv->transition_m;
        br[k++] = cv->start_m + cv->length_m - cv->transition_m;
        br[k++] = cv->start_m + cv->length_m;
    }
    for (int side = 0; side < 2; side++)
        k += level_crossings(sf, side, TA_RIDE_MIN_CORNER_RADIUS_M, br + k);
    size_t inner = sorted_inside(br, k, first, last);
    memmove(br + 1, br, inner * sizeof *br);
    br[0] = first;
    br[inner + 1] = last;
    size_t n = inner + 2;
    e->pieces = calloc(n, sizeof *e->pieces);
    if (!e->pieces) {
        free(br);
        return false;
    }
    for (size_t i = 0; i + 1 < n; i++) {
        piece *p = &e->pieces[i];
        p->a = br[i];
        p->b = br[i + 1];
        double L = p->b - p->a;
        double Ga = ta_centreline_grade(c, p->a) / 100.0, Gb = ta_centreline_grade(c, p->b) / 100.0;
        p->G0 = Ga;
        p->dG = (Gb - Ga) / L;
        /* the curvature from interior points: exact for a linear function and
         * blind to a jump at an end (a curve without transition) */
        double k1 = ta_rs_curvature_signed(c, p->a + 0.25 * L), k3 = ta_rs_curvature_signed(c, p->a + 0.75 * L);
        p->dk = (k3 - k1) / (0.5 * L);
        p->k0 = k1 - p->dk * 0.25 * L;
    }
    e->n_pieces = n - 1;
    free(br);
    return true;
}

/* ------------------------------------------------------------------ create and destroy */

void ta_ride_engine_free(ride_engine *e)
{
    if (!e)
        return;
    ta_cvode_free(&e->cvode, &e->nls);
    if (e->y)
        N_VDestroy(e->y);
    if (e->cvode_sl)
        CVodeFree(&e->cvode_sl);
    if (e->ls_sl)
        SUNLinSolFree(e->ls_sl);
    if (e->jac_sl)
        SUNMatDestroy(e->jac_sl);
    if (e->y_sl)
        N_VDestroy(e->y_sl);
    if (e->sunctx)
        SUNContext_Free(&e->sunctx);
    if (e->owns_geometry) {
        free(e->pieces);
        free(e->banks);
        free(e->marks);
        free(e->bank_ends);
    }
    free(e);
}

static ta_status create_solver(ride_engine *e, ride_engine **out, char *msg, size_t msg_len);

ta_status ta_ride_engine_create(const ta_centreline *c, const ta_ride_surface *surf, ride_engine **out, char *msg,
                             size_t msg_len)
{
    *out = NULL;
    if (!c || c->n_grade < 2 || !surf || surf->n_sections < 1 ||
        !(surf->floor_width_m >= TA_RIDE_MIN_FLOOR_WIDTH_M && surf->floor_width_m <= 1e3))
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "the ride needs a centreline (2 grade points) and a surface (floor width within [%g, 1000] m, "
                       "at least one cross-section)",
                       TA_RIDE_MIN_FLOOR_WIDTH_M);
    /* the loader's checks again, for callers that build a surface themselves:
     * a NaN or an unsorted station would give nonsense, not an error */
    for (size_t i = 0; i < surf->n_sections; i++) {
        const ta_ride_cross_section *x = &surf->sections[i];
        bool ok = isfinite(x->station_m) && (i == 0 || x->station_m > surf->sections[i - 1].station_m);
        for (int k = 0; k < 2; k++)
            ok = ok && x->side[k].corner_radius_m >= 0.0 && x->side[k].corner_radius_m <= TA_RIDE_MAX_CORNER_RADIUS_M &&
                 x->side[k].height_m > 0.0 && x->side[k].height_m <= 1e3;
        if (!ok)
            return ta_fail(msg, msg_len, TA_ERR_INPUT,
                           "cross-section %zu: stations finite and increasing, corner radii within [0, %g] m, "
                           "heights > 0 (got station %g m, radii %g and %g m, heights %g and %g m)",
                           i + 1, TA_RIDE_MAX_CORNER_RADIUS_M, x->station_m, x->side[0].corner_radius_m,
                           x->side[1].corner_radius_m, x->side[0].height_m, x->side[1].height_m);
    }
    ta_ride_fold fold;
    if (ta_ride_surface_folds(c, surf, &fold))
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "curve %zu (from %g m, radius %g m): its %s wall stands %g m from the centreline (half the "
                       "floor width and the corner radius), so the surface folds over itself there; it must stay "
                       "within radius x cos(grade) = %g m",
                       fold.curve + 1, c->curves[fold.curve].start_m, c->curves[fold.curve].radius_m,
                       ta_side_name(fold.side), fold.reach_m, fold.limit_m);
    ride_engine *e = calloc(1, sizeof *e);
    if (!e)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory creating the ride");
    e->c = c;
    e->surf = surf;
    e->owns_geometry = true;
    if (!build_banks(e) || !build_pieces(e)) {
        ta_ride_engine_free(e);
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory creating the ride");
    }
    return create_solver(e, out, msg, msg_len);
}

ta_status ta_ride_engine_set_tolerance(ride_engine *e, double tol, char *msg, size_t msg_len)
{
    if (tol == 0.0)
        tol = REL_TOL;
    if (!(tol >= REL_TOL && tol <= 1e-4))
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride: a tolerance within [%g, 1e-4] (got %g)", REL_TOL, tol);
    if (tol == e->rel_tol)
        return TA_OK;
    int flag = CVodeSStolerances(e->cvode, tol, tol);
    if (flag == CV_SUCCESS && e->cvode_sl)
        flag = CVodeSStolerances(e->cvode_sl, tol, tol);
    if (flag != CV_SUCCESS) {
        ta_cvode_message(msg, msg_len, "tolerances", flag, 0.0);
        return TA_ERR_NUMERIC;
    }
    e->rel_tol = tol;
    return TA_OK;
}

ta_status ta_ride_engine_clone(const ride_engine *proto, ride_engine **out, char *msg, size_t msg_len)
{
    *out = NULL;
    ride_engine *e = calloc(1, sizeof *e);
    if (!e)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory creating the ride");
    e->c = proto->c;
    e->surf = proto->surf;
    e->pieces = proto->pieces;
    e->n_pieces = proto->n_pieces;
    e->banks = proto->banks;
    e->n_banks = proto->n_banks;
    e->marks = proto->marks;
    e->n_marks = proto->n_marks;
    e->bank_ends = proto->bank_ends;
    e->n_bank_ends = proto->n_bank_ends;
    e->owns_geometry = false;
    return create_solver(e, out, msg, msg_len);
}

/* The engine's own CVODE instance (e freed on failure). */
static ta_status create_solver(ride_engine *e, ride_engine **out, char *msg, size_t msg_len)
{
    e->section_hint = &e->section_hint_store;
    e->drv_hint = e->drv_hint_store;
    if (SUNContext_Create(NULL, &e->sunctx) != 0 || !(e->y = N_VNew_Serial(NSTATE, e->sunctx))) {
        ta_ride_engine_free(e);
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "could not create the ride's CVODE context");
    }
    N_VConst(1.0, e->y);
    e->pc = &e->pieces[0];
    e->rel_tol = REL_TOL;
    e->cvode = ta_cvode_create(e->sunctx, rhs, e->y, e, REL_TOL, ABS_TOL, MAX_STEPS, NULL, &e->nls, msg, msg_len);
    if (!e->cvode) {
        ta_ride_engine_free(e);
        return TA_ERR_NUMERIC;
    }
    int flag = CVodeRootInit(e->cvode, NROOT, roots);
    int dirs[NROOT] = { 0, 0, 0, 0, -1, 1, -1, -1, 0, 0 };
    if (flag == CV_SUCCESS)
        flag = CVodeSetRootDirection(e->cvode, dirs);
    if (flag == CV_SUCCESS)
        flag = CVodeSetNoInactiveRootWarn(e->cvode);
    if (flag != CV_SUCCESS) {
        ta_cvode_message(msg, msg_len, "root set-up", flag, 0.0);
        ta_ride_engine_free(e);
        return TA_ERR_NUMERIC;
    }
    *out = e;
    return TA_OK;
}

/* ---- the sled's linear solver
 *
 * Newton's matrix M = I - gamma J (CVODE's, dense) has the sled's structure:
 * only five states are coupled, q, s', q', psi and omega (the core); the
 * time, the plan position and the work enter no right-hand side (their
 * columns are those of I) and the plan heading only the plan position.  So
 * M x = b is the core's 5 x 5 system, then x_psi_plan, then each of the rest
 * by substitution: a tenth of a 10 x 10 LU's work (which was a tenth of a
 * ride's instructions).  Any other pattern (none is expected: sled_jac makes
 * this one) falls back to the full LU. */
enum { NCORE = 5 };
static const int sled_core[NCORE] = { IQ, IU, IW, IHD, IOM };
static const int sled_rest[4] = { IT, IPX, IPY, IWK };

typedef struct {
    double lu[NSTATE_SLED * NSTATE_SLED]; /* row-major: the core's NCORE x NCORE, or the full matrix */
    int piv[NSTATE_SLED];
    bool full;
    double rest[4][NCORE + 2];            /* each of sled_rest's rows: its core columns, plan heading, diagonal */
    double psi_diag;
} sled_ls;

/* LU with partial pivoting of the n x n row-major a, in place; false if singular. */
static bool lu_factor(double *a, int n, int *piv)
{
    for (int k = 0; k < n; k++) {
        int p = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(a[i * n + k]) > fabs(a[p * n + k]))
                p = i;
        piv[k] = p;
        if (a[p * n + k] == 0.0)
            return false;
        if (p != k)
            for (int j = 0; j < n; j++) {
                double t = a[k * n + j];
                a[k * n + j] = a[p * n + j];
                a[p * n + j] = t;
            }
        for (int i = k + 1; i < n; i++) {
            const double l = a[i * n + k] /= a[k * n + k];
            for (int j = k + 1; j < n; j++)
                a[i * n + j] -= l * a[k * n + j];
        }
    }
    return true;
}

static void lu_solve(const double *a, int n, const int *piv, double *x)
{
    for (int k = 0; k < n; k++) {
        double t = x[piv[k]];
        x[piv[k]] = x[k];
        x[k] = t;
        for (int i = k + 1; i < n; i++)
            x[i] -= a[i * n + k] * x[k];
    }
    for (int k = n - 1; k >= 0; k--) {
        for (int j = k + 1; j < n; j++)
            x[k] -= a[k * n + j] * x[j];
        x[k] /= a[k * n + k];
    }
}

static bool is_core(int i) { return i == IQ || i == IU || i == IW || i == IHD || i == IOM; }

/* The entries of M that may be non-zero for the structured solve (the head comment): the diagonal; core
 * rows in core columns; the rest's rows anywhere but in the rest's columns (each of which is I's); the
 * plan heading's row nowhere else. */
static bool sled_allowed(int i, int j)
{
    return i == j || (is_core(i) ? is_core(j) : i != IPSI && (is_core(j) || j == IPSI));
}

static int sled_ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    sled_ls *c = S->content;
    c->full = false;
    for (int j = 0; j < NSTATE_SLED && !c->full; j++) {
        const double *col = SM_COLUMN_D(A, j);
        for (int i = 0; i < NSTATE_SLED; i++)
            c->full = c->full || (col[i] != 0.0 && !sled_allowed(i, j));
    }
    if (c->full) {
        for (int i = 0; i < NSTATE_SLED; i++)
            for (int j = 0; j < NSTATE_SLED; j++)
                c->lu[i * NSTATE_SLED + j] = SM_ELEMENT_D(A, i, j);
        return lu_factor(c->lu, NSTATE_SLED, c->piv) ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
    }
    for (int i = 0; i < NCORE; i++)
        for (int j = 0; j < NCORE; j++)
            c->lu[i * NCORE + j] = SM_ELEMENT_D(A, sled_core[i], sled_core[j]);
    for (int r = 0; r < 4; r++) {
        const int p = sled_rest[r];
        for (int k = 0; k < NCORE; k++)
            c->rest[r][k] = SM_ELEMENT_D(A, p, sled_core[k]);
        c->rest[r][NCORE] = SM_ELEMENT_D(A, p, IPSI);
        c->rest[r][NCORE + 1] = SM_ELEMENT_D(A, p, p);
    }
    c->psi_diag = SM_ELEMENT_D(A, IPSI, IPSI);
    return lu_factor(c->lu, NCORE, c->piv) && c->psi_diag != 0.0 ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}

static int sled_ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector xv, N_Vector bv, sunrealtype tol)
{
    (void)A;
    (void)tol;
    const sled_ls *c = S->content;
    const double *b = N_VGetArrayPointer(bv);
    double x[NSTATE_SLED];
    if (c->full) {
        memcpy(x, b, sizeof x);
        lu_solve(c->lu, NSTATE_SLED, c->piv, x);
    } else {
        double xc[NCORE];
        for (int k = 0; k < NCORE; k++)
            xc[k] = b[sled_core[k]];
        lu_solve(c->lu, NCORE, c->piv, xc);
        for (int k = 0; k < NCORE; k++)
            x[sled_core[k]] = xc[k];
        x[IPSI] = b[IPSI] / c->psi_diag;
        for (int r = 0; r < 4; r++) {   /* as set up: M is the matrix factored */
            const int p = sled_rest[r];
            double t = b[p] - c->rest[r][NCORE] * x[IPSI];
            for (int k = 0; k < NCORE; k++)
                t -= c->rest[r][k] * xc[k];
            x[p] = t / c->rest[r][NCORE + 1];
        }
    }
    memcpy(N_VGetArrayPointer(xv), x, sizeof x);
    return SUNLS_SUCCESS;
}

static SUNLinearSolver_Type sled_ls_type(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID sled_ls_id(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_CUSTOM;
}

static int sled_ls_free(SUNLinearSolver S)
{
    if (S) {
        free(S->content);
        S->content = NULL;
        SUNLinSolFreeEmpty(S);
    }
    return SUNLS_SUCCESS;
}

static SUNLinearSolver sled_ls_new(SUNContext ctx)
{
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    if (!S)
        return NULL;
    if (!(S->content = calloc(1, sizeof(sled_ls)))) {
        SUNLinSolFreeEmpty(S);
        return NULL;
    }
    S->ops->gettype = sled_ls_type;
    S->ops->getid = sled_ls_id;
    S->ops->setup = sled_ls_setup;
    S->ops->solve = sled_ls_solve;
    S->ops->free = sled_ls_free;
    return S;
}

/* The sled's CVODE instance: Adams-Moulton to order SLED_MAX_ORDER with
 * Newton iteration, sled_ls and sled_jac (the grip relaxes the
 * slip at mu_lat N / (m v_c), 90-430 1/s: stiff, section 11), the point
 * mass's tolerances. */
static ta_status create_sled_solver(ride_engine *e, char *msg, size_t msg_len)
{
    const char *step = "N_VNew_Serial";
    int flag = 0;
    if (!(e->y_sl = N_VNew_Serial(NSTATE_SLED, e->sunctx)))
        goto fail;
    N_VConst(1.0, e->y_sl);
    ta_cvode_fast_serial_ops(e->y_sl);
    step = "CVodeCreate";
    if (!(e->cvode_sl = CVodeCreate(CV_ADAMS, e->sunctx)))
        goto fail;
    step = "CVodeSetErrFile";
    if ((flag = CVodeSetErrFile(e->cvode_sl, NULL)) != CV_SUCCESS)
        goto fail;
    step = "CVodeInit";
    if ((flag = CVodeInit(e->cvode_sl, rhs, 0.0, e->y_sl)) != CV_SUCCESS)
        goto fail;
    step = "CVodeSStolerances";
    if ((flag = CVodeSStolerances(e->cvode_sl, e->rel_tol, e->rel_tol)) != CV_SUCCESS)
        goto fail;
    step = "CVodeSetUserData";
    if ((flag = CVodeSetUserData(e->cvode_sl, e)) != CV_SUCCESS)
        goto fail;
    step = "SUNDenseMatrix";
    if (!(e->jac_sl = SUNDenseMatrix(NSTATE_SLED, NSTATE_SLED, e->sunctx)))
        goto fail;
    step = "the sled's linear solver";
    if (!(e->ls_sl = sled_ls_new(e->sunctx)))
        goto fail;
    step = "CVodeSetLinearSolver";
    if ((flag = CVodeSetLinearSolver(e->cvode_sl, e->ls_sl, e->jac_sl)) != CV_SUCCESS)
        goto fail;
    step = "CVodeSetJacFn";
    if ((flag = CVodeSetJacFn(e->cvode_sl, sled_jac)) != CV_SUCCESS)
        goto fail;
    step = "CVodeSetMaxOrd";
    if ((flag = CVodeSetMaxOrd(e->cvode_sl, SLED_MAX_ORDER)) != CV_SUCCESS)
        goto fail;
    step = "CVodeSetMaxNumSteps";
    if ((flag = CVodeSetMaxNumSteps(e->cvode_sl, MAX_STEPS)) != CV_SUCCESS)
        goto fail;
    step = "CVodeRootInit";
    if ((flag = CVodeRootInit(e->cvode_sl, NROOT_SLED, roots)) != CV_SUCCESS)
        goto fail;
    int dirs[NROOT_SLED] = { 0, 0, 0, 0, -1, 1, -1, -1, 0, 0 };   /* the rest 0: either way */
    step = "CVodeSetRootDirection";
    if ((flag = CVodeSetRootDirection(e->cvode_sl, dirs)) != CV_SUCCESS)
        goto fail;
    step = "CVodeSetNoInactiveRootWarn";
    if ((flag = CVodeSetNoInactiveRootWarn(e->cvode_sl)) != CV_SUCCESS)
        goto fail;
    return TA_OK;
fail:;
    char *name = flag ? CVodeGetReturnFlagName(flag) : NULL;
    ta_status st = ta_fail(msg, msg_len, flag ? TA_ERR_NUMERIC : TA_ERR_NOMEM,
                           "could not set up the sled's CVODE integrator: %s failed (%s)", step,
                           name ? name : "returned NULL");
    free(name);
    if (e->cvode_sl)
        CVodeFree(&e->cvode_sl);
    if (e->ls_sl)
        SUNLinSolFree(e->ls_sl);
    if (e->jac_sl)
        SUNMatDestroy(e->jac_sl);
    if (e->y_sl)
        N_VDestroy(e->y_sl);
    e->cvode_sl = NULL;
    e->ls_sl = NULL;
    e->jac_sl = NULL;
    e->y_sl = NULL;
    return st;
}

/* ------------------------------------------------------------------ the ride */

const char *ta_ride_model_name(ta_ride_model m) { return m == TA_RIDE_SLED ? "sled" : "point_mass"; }

void ta_ride_sled_defaults(ta_ride_sled *s)
{
    memset(s, 0, sizeof *s);
    s->grip = 0.3;
    s->slip_speed_mps = 0.1;
    s->driver = (ta_ride_driver){ .lag_s = 0.2,
                                  .anticipation_s = 0.2,
                                  .preview_s = 1.0,
                                  .look_ahead_min_m = 5.0,
                                  .yaw_rate_max_rad_s = 1.0,
                                  .line_floor_margin_m = 0.15,
                                  .line_top_margin_m = 0.2,
                                  .line_min_inclination_deg = 10.0 };
}

void ta_ride_rules_model_defaults(ta_ride_rules *r)
{
    ta_ride_sled d;
    ta_ride_sled_defaults(&d);
    r->model = TA_RIDE_POINT_MASS;
    r->driver = d.driver;
    r->late_steer_s = r->heading_kick_deg = r->offset_m = (ta_param_range){ 0.0, 0.0 };
}

const char *ta_ride_sled_problem(const ta_ride_sled *s, double *got)
{
    const ta_ride_driver *d = &s->driver;
    const ta_ride_driver_errors *r = &s->errors;
    struct {
        double x, lo, hi;
        const char *what;
    } c[] = {
        { s->grip, 0.0, TA_RIDE_GRIP_MAX, "the grip mu_lat must be within [0, 2]" },
        { s->slip_speed_mps, TA_RIDE_SLIP_SPEED_MIN_MPS, TA_RIDE_SLIP_SPEED_MAX_MPS,
          "the grip's slip speed v_c must be within [0.01, 10] m/s" },
        { d->lag_s, TA_RIDE_LAG_MIN_S, TA_RIDE_TIME_MAX_S, "the driver's lag must be within [0.01, 5] s" },
        { d->anticipation_s, 0.0, TA_RIDE_TIME_MAX_S, "the driver's anticipation must be within [0, 5] s" },
        { d->preview_s, TA_RIDE_PREVIEW_MIN_S, TA_RIDE_TIME_MAX_S, "the driver's preview must be within [0.05, 5] s" },
        { d->look_ahead_min_m, TA_RIDE_LOOK_AHEAD_MIN_M, TA_RIDE_LOOK_AHEAD_MAX_M,
          "the driver's shortest look-ahead must be within [0.5, 200] m" },
        { d->yaw_rate_max_rad_s, 1e-3, TA_RIDE_YAW_RATE_MAX_RAD_S,
          "the driver's yaw-rate bound must be within [0.001, 20] rad/s" },
        { d->line_floor_margin_m, 0.0, TA_RIDE_MARGIN_MAX_M, "the line's floor margin must be within [0, 5] m" },
        { d->line_top_margin_m, 0.0, TA_RIDE_MARGIN_MAX_M, "the line's top margin must be within [0, 5] m" },
        { d->line_min_inclination_deg, TA_RIDE_INCLINATION_MIN_DEG, TA_RIDE_INCLINATION_MAX_DEG,
          "the line's least inclination must be within [0.5, 60] deg" },
        { r->late_steer_s, -TA_RIDE_TIME_MAX_S, TA_RIDE_TIME_MAX_S, "the late steer must be within [-5, 5] s" },
        { r->heading_bias_deg, -TA_RIDE_HEADING_ERROR_MAX_DEG, TA_RIDE_HEADING_ERROR_MAX_DEG,
          "the heading bias must be within [-30, 30] deg" },
        { r->heading_kick_deg, -TA_RIDE_HEADING_ERROR_MAX_DEG, TA_RIDE_HEADING_ERROR_MAX_DEG,
          "the heading kick must be within [-30, 30] deg" },
        { r->offset_m, -TA_RIDE_OFFSET_MAX_M, TA_RIDE_OFFSET_MAX_M, "the line offset must be within [-5, 5] m" },
        { r->kick_station_m, -1e7, 1e7, "the kick station must be a number" },
        { s->heading_given ? s->heading_rad : 0.0, -0.5 * M_PI, 0.5 * M_PI,
          "the start heading must be within [-pi/2, pi/2]" },
    };
    for (size_t i = 0; i < sizeof c / sizeof *c; i++)
        if (!(c[i].x >= c[i].lo && c[i].x <= c[i].hi)) {
            *got = c[i].x;
            return c[i].what;
        }
    return NULL;
}

const char *ta_ride_end_name(ta_ride_end_kind k)
{
    static const char *const names[] = { "finish", "contact", "overtopped", "airborne", "stopped", "station" };
    return (unsigned)k < sizeof names / sizeof *names ? names[k] : "unknown";
}

void ta_ride_result_free(ta_ride_result *r)
{
    if (!r)
        return;
    free(r->contacts);
    free(r->banks);
    free(r->samples);
    r->contacts = NULL;
    r->banks = NULL;
    r->samples = NULL;
    r->n_contacts = r->n_banks = r->n_samples = 0;
}

typedef struct {
    ta_ride_result *out;
    size_t cap_contacts, cap_samples;
    bool nomem;
} collector;

static void add_contact(collector *col, const ta_ride_contact *ct)
{
    ta_ride_result *r = col->out;
    if (r->n_contacts == col->cap_contacts) {
        size_t n = col->cap_contacts ? 2 * col->cap_contacts : 8;
        void *p = realloc(r->contacts, n * sizeof *r->contacts);
        if (!p) {
            col->nomem = true;
            return;
        }
        r->contacts = p;
        col->cap_contacts = n;
    }
    r->contacts[r->n_contacts++] = *ct;
}

static void add_sample(collector *col, const ta_ride_sample *sm)
{
    ta_ride_result *r = col->out;
    if (r->n_samples == col->cap_samples) {
        size_t n = col->cap_samples ? 2 * col->cap_samples : 64;
        void *p = realloc(r->samples, n * sizeof *r->samples);
        if (!p) {
            col->nomem = true;
            return;
        }
        r->samples = p;
        col->cap_samples = n;
    }
    r->samples[r->n_samples++] = *sm;
}

/* The first mark past s (e->n_marks: none). */
static size_t first_mark_after(const ride_engine *e, double s)
{
    size_t lo = 0, hi = e->n_marks;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (e->marks[mid] <= s + MERGE_M)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

static size_t piece_of(const ride_engine *e, double s)
{
    size_t lo = 0, hi = e->n_pieces;   /* pieces[lo].a <= s */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (e->pieces[mid].a <= s + MERGE_M)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* The quasi-static line at a sample: q_ref(s, v) at the sample's speed, the
 * sides' classes those of the cross-section at s, as the point on the surface
 * there (its horizontal offset and its height above the floor line, the
 * sample's own lateral_m and height_m).  Its own hints: a sample must not
 * move the driver's, or the sled's ride would depend on its samples. */
static void sample_line(const ride_engine *e, double s, double v, ta_ride_sample *out)
{
    size_t hint_line = 0, hint_sec = 0, hint_x = 0, hint_p = 0;
    rs_section x;
    ta_rs_section_near(e->surf, s, &hint_sec, &x);
    const bool bank2[2] = { x.r_raw[0] >= TA_RIDE_BANK_MIN_RADIUS_M, x.r_raw[1] >= TA_RIDE_BANK_MIN_RADIUS_M };
    double sigma;
    const double q = line_ref(e, &e->line_drv, s, v, bank2, &hint_line, &hint_sec, &sigma);
    rs_geom g;
    geom_at(e, s, q, sigma, NULL, &hint_x, &hint_p, &g, &x);
    out->line_ref_lateral_m = g.y;
    out->line_ref_height_m = g.z;
}

static void make_sample(const ride_engine *e, double s, const double *y, ta_ride_sample *out)
{
    mech m;
    eval_mech(e, s, y[IQ], y[IU], y[IW], &m);
    out->station_m = s;
    out->time_s = y[IT];
    out->lateral_m = m.geo.y;
    out->height_m = m.geo.z;
    out->speed_mps = m.speed;
    out->g_load = m.n_per_m / e->g;
    out->plan_x_m = y[IPX] - sin(y[IPSI]) * m.geo.y;
    out->plan_y_m = y[IPY] + cos(y[IPSI]) * m.geo.y;
    sample_line(e, s, m.speed, out);
    if (e->sled) {
        sled_terms t;
        eval_sled(e, s, y, &m, &t);
        sframe fr;
        tangent_frame(&m.geo, &fr);
        out->heading_deg = (y[IHD] - atan2(fr.xs_q, fr.a_s)) * 180.0 / M_PI;   /* against X_s */
        out->slip_mps = t.v_perp;
        out->steering_rad_s = y[IOM];
        out->work_jpkg = y[IWK];
    } else {
        sframe fr;
        tangent_frame(&m.geo, &fr);
        out->heading_deg = (atan2(y[IW] + fr.xs_q * y[IU], fr.a_s * y[IU]) - atan2(fr.xs_q, fr.a_s)) * 180.0 / M_PI;
        out->slip_mps = 0.0;
        out->steering_rad_s = 0.0;
        out->work_jpkg = NAN;
    }
}

/* The height on the current side counts for the bank stretch that holds s.
 * The result's banks are the left side's in station order, then the right
 * side's (e->n_left_banks of them are left), without overlap: a binary search
 * finds the first that can hold s, since this runs at every event and piece
 * end, and a track can have ~10^5 banks and ~10^5 pieces. */
static void note_height(const ride_engine *e, ta_ride_result *r, double s, const double *y)
{
    if (e->reg.part == RS_FLOOR)
        return;
    size_t lo = e->reg.side == TA_SIDE_LEFT ? 0 : e->n_left_banks;
    size_t hi = e->reg.side == TA_SIDE_LEFT ? e->n_left_banks : r->n_banks;
    while (lo < hi) {   /* the first bank of the side with to_m + MERGE_M >= s */
        size_t mid = lo + (hi - lo) / 2;
        if (r->banks[mid].to_m + MERGE_M < s)
            lo = mid + 1;
        else
            hi = mid;
    }
    const size_t end = e->reg.side == TA_SIDE_LEFT ? e->n_left_banks : r->n_banks;
    for (size_t i = lo; i < end && r->banks[i].from_m - MERGE_M <= s; i++) {
        ta_ride_bank *b = &r->banks[i];
        mech m;
        eval_mech(e, s, y[IQ], y[IU], y[IW], &m);
        if (m.geo.z > b->max_height_m) {
            b->max_height_m = m.geo.z;
            b->max_height_station_m = s;
            b->wall_height_m = m.x.height[b->side];
        }
    }
}

/* A contact at s, m evaluated there on the floor: record it, remove the
 * lateral speed into the wall, put the sled just inside the toe, and disarm
 * the side. */
static void make_contact(ride_engine *e, collector *col, double s, double *y, const mech *m, ta_side side)
{
    const double sg = side == TA_SIDE_LEFT ? 1.0 : -1.0;
    double along = y[IU] * sqrt(m->geo.Xs[0] * m->geo.Xs[0] + m->geo.Xs[1] * m->geo.Xs[1] +
                                m->geo.Xs[2] * m->geo.Xs[2]);
    ta_ride_contact ct = { .station_m = s,
                           .time_s = y[IT],
                           .side = side,
                           .speed_mps = m->speed,
                           .entry_angle_deg = atan2(fabs(y[IW]), along) * 180.0 / M_PI,
                           .lateral_speed_mps = fabs(y[IW]) };
    add_contact(col, &ct);
    y[IW] = 0.0;
    y[IQ] = ta_rs_toe_q(&m->x, side) - sg * NUDGE_M;
    if (e->sled)   /* section 11: or the leftover slip gives a spurious lateral impulse */
        y[IHD] = 0.0;
    e->armed[side] = false;
}

/* ---- the trace: where a ride re-initialised CVODE, to resume it there
 *
 * Everything the ride's future depends on is the state at a
 * re-initialisation (CVODE keeps no history across one): the station, the
 * states, the piece, the part of the surface, the armed sides and the event
 * count.  A ride that ends at a station W follows the ride to the finish
 * exactly (the same steps: the same stop times and output stations) up to its
 * first re-initialisation in a piece that ends after W, where its stop time
 * becomes W instead of the piece's end; from there on it differs.  So
 * resuming at that checkpoint with the stop W gives, bit for bit, the ride
 * from the start to W (tests/test_ride_nominal.c checks it at every section
 * of the example and at stations on and around every checkpoint). */
typedef struct {
    double s;
    double y[NSTATE_SLED];     /* the point mass's first NSTATE */
    size_t ip;
    rs_region reg;
    bool armed[2];
    long events;
    bool piece_end;            /* made at a piece's end: a ride ending there stops before it */
    bool kicked;               /* the sled's heading kick is behind */
    double last_out;           /* the last output station asked of CVODE before the next re-initialisation,
                                  the kick aside (the output stations, increasing, set CVODE's first step
                                  and the ends of its root searches: ta_ride_trace_kick_resume) */
} checkpoint;

struct ride_trace {
    ta_ride_start start;       /* of the traced ride (to the finish, no samples) */
    checkpoint *cp;
    size_t n, cap;
    bool nomem;
};

void ta_ride_trace_free(ride_trace *t)
{
    if (!t)
        return;
    free(t->cp);
    free(t);
}

static void trace_add(ride_trace *t, const ride_engine *e, double s, const double *y, size_t ip, long events,
                      bool piece_end, bool kicked)
{
    if (t->nomem)
        return;
    if (t->n == t->cap) {
        size_t n = t->cap ? 2 * t->cap : 256;
        void *p = realloc(t->cp, n * sizeof *t->cp);
        if (!p) {
            t->nomem = true;
            return;
        }
        t->cp = p;
        t->cap = n;
    }
    checkpoint *c = &t->cp[t->n++];
    c->s = s;
    memcpy(c->y, y, (e->sled ? NSTATE_SLED : NSTATE) * sizeof *y);
    c->ip = ip;
    c->reg = e->reg;
    c->armed[0] = e->armed[0];
    c->armed[1] = e->armed[1];
    c->events = events;
    c->piece_end = piece_end;
    c->kicked = kicked;
    c->last_out = INFINITY;
}

static ta_status check_start(const ta_centreline *c, const ta_ride_start *st, char *msg, size_t msg_len)
{
    const ta_speed_params *p = &st->params;
    const double first = c->grade[0].station_m, last = c->grade[c->n_grade - 1].station_m;
    const char *bad = NULL;
    double got = 0.0;
    if (!(isfinite(st->station_m) && st->station_m >= first && st->station_m < last))
        bad = "the start station must be inside the centreline, before its last station", got = st->station_m;
    else if (!(isfinite(st->lateral_m)))
        bad = "the lateral offset must be a number", got = st->lateral_m;
    else if (!(isfinite(st->speed_mps) && st->speed_mps > STOP_SPEED_MPS))
        bad = "the start speed must be > 0.05 m/s", got = st->speed_mps;
    else if (!(isfinite(st->lateral_speed_mps) && fabs(st->lateral_speed_mps) < st->speed_mps))
        bad = "the lateral speed must be smaller than the speed", got = st->lateral_speed_mps;
    else if (!(isfinite(st->sample_interval_m) && st->sample_interval_m >= 0.0))
        bad = "the sample interval must be >= 0 m", got = st->sample_interval_m;
    else if (st->sample_interval_m > 0.0 && (last - st->station_m) / st->sample_interval_m > MAX_SAMPLES)
        bad = "the sample interval gives more than 1,000,000 samples", got = st->sample_interval_m;
    else if (!isfinite(st->stop_station_m))
        bad = "the stop station must be a number", got = st->stop_station_m;
    else if (st->model != TA_RIDE_POINT_MASS && st->model != TA_RIDE_SLED)
        bad = "the model must be the point mass or the sled", got = (double)st->model;
    else if (!(bad = ta_speed_params_problem(p, &got)) && st->model == TA_RIDE_SLED)
        bad = ta_ride_sled_problem(&st->sled, &got);
    if (bad)
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride: %s (got %g)", bad, got);
    return TA_OK;
}

/* The ride from st, or (from != NULL) from that checkpoint of a ride from st;
 * rec != NULL: record every re-initialisation into it. */
static ta_status run(ride_engine *e, const ta_ride_start *st, const checkpoint *from, ride_trace *rec,
                     ta_ride_result *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    ta_status status = check_start(e->c, st, msg, msg_len);
    if (status != TA_OK)
        return status;
    const ta_centreline *c = e->c;
    const double last = c->grade[c->n_grade - 1].station_m;
    const double end_s = st->stop_station_m > st->station_m ? fmin(st->stop_station_m, last) : last;
    const ta_ride_end_kind end_kind = st->stop_station_m > st->station_m && st->stop_station_m < last
                                          ? TA_RIDE_END_STATION
                                          : TA_RIDE_END_FINISH;
    e->g = st->params.gravity_mps2;
    e->mu = st->params.friction_coeff;
    e->drag_k = st->params.air_density_kgpm3 * st->params.drag_area_m2 / (2.0 * st->params.mass_kg);
    e->armed[0] = e->armed[1] = true;
    e->sled = st->model == TA_RIDE_SLED;
    e->plan_ridden = st->sample_interval_m > 0.0;
    {
        ta_ride_sled ls;
        ta_ride_sled_defaults(&ls);
        ls.driver = st->sled.driver;
        double got;
        if (ta_ride_sled_problem(&ls, &got))
            ta_ride_sled_defaults(&ls);
        e->line_drv = ls.driver;
    }
    if (e->sled) {
        e->sp = st->sled;
        if (!e->cvode_sl && (status = create_sled_solver(e, msg, msg_len)) != TA_OK)
            return status;
    }
    void *const cv = e->sled ? e->cvode_sl : e->cvode;
    N_Vector const yv = e->sled ? e->y_sl : e->y;
    const int nstate = e->sled ? NSTATE_SLED : NSTATE;
    collector col = { out, 0, 0, false };

    /* the sled's heading kick: a station event psi += sign(k) delta_psi, k the
     * curvature there or, on a straight, the last curve's before it */
    const double kick_rad = e->sled ? st->sled.errors.heading_kick_deg * M_PI / 180.0 : 0.0;
    const double kick_s = st->sled.errors.kick_station_m;
    bool kicked = !(kick_rad != 0.0 && kick_s > st->station_m && kick_s < end_s);
    double kick_sign = 0.0;
    if (!kicked) {
        double k = ta_rs_curvature_signed(c, kick_s);
        for (size_t i = 0; i < c->n_curves && k == 0.0; i++)
            if (c->curves[i].start_m <= kick_s && (i + 1 == c->n_curves || c->curves[i + 1].start_m > kick_s))
                k = c->curves[i].direction == TA_CURVE_LEFT ? 1.0 : -1.0;
        kick_sign = (k > 0.0) - (k < 0.0);
    }

    double s = st->station_m;
    size_t ip = piece_of(e, s);
    double *y = N_VGetArrayPointer(yv);
    if (from) {   /* the state where the traced ride re-initialised */
        s = from->s;
        ip = from->ip;
        memcpy(y, from->y, (size_t)nstate * sizeof *y);
        kicked = kicked || from->kicked;   /* a kick at or past the end never happens, as from the start */
        e->reg = from->reg;
        e->armed[0] = from->armed[0];
        e->armed[1] = from->armed[1];
    }
    e->pc = &e->pieces[ip];
    size_t im = first_mark_after(e, s);
    if (from)
        goto banks;
    /* the start state: u from the total speed, G and the lateral speed */
    memset(y, 0, (size_t)nstate * sizeof *y);
    y[IQ] = st->lateral_m;
    y[IW] = st->lateral_speed_mps;
    {
        rs_section x;
        ta_rs_section_at(e->surf, s, &x);
        e->reg = ta_rs_region_of(&x, y[IQ], y[IW]);
        mech m;
        eval_mech(e, s, y[IQ], 1.0, 0.0, &m);
        const rs_geom *g = &m.geo;
        double G11 = 0, G12 = 0, G22 = 0;
        for (int i = 0; i < 3; i++) {
            G11 += g->Xs[i] * g->Xs[i];
            G12 += g->Xs[i] * g->Xq[i];
            G22 += g->Xq[i] * g->Xq[i];
        }
        double w = st->lateral_speed_mps, v = st->speed_mps;
        double disc = G12 * G12 * w * w - G11 * (G22 * w * w - v * v);
        if (e->reg.part != RS_FLOOR && g->z > x.height[e->reg.side])
            return ta_fail(msg, msg_len, TA_ERR_INPUT,
                           "ride: the start (station %g m, lateral %g m) is above the %s wall", s, st->lateral_m,
                           ta_side_name(e->reg.side));
        if (!(disc > 0.0) || !((-G12 * w + sqrt(disc)) / G11 > STOP_SPEED_MPS))
            return ta_fail(msg, msg_len, TA_ERR_INPUT,
                           "ride: the start's lateral speed %g m/s leaves no speed along the track", w);
        y[IU] = (-G12 * w + sqrt(disc)) / G11;
        if (e->sled) {   /* section 11: the runners along the velocity, omega = omega_f */
            eval_mech(e, s, y[IQ], y[IU], y[IW], &m);
            sframe fr;
            tangent_frame(&m.geo, &fr);
            y[IHD] = st->sled.heading_given ? st->sled.heading_rad
                                            : atan2(y[IW] + fr.xs_q * y[IU], fr.a_s * y[IU]);   /* along V */
            y[IOM] = frame_rate(&m.geo, &fr, y[IU], y[IW]);
            y[IWK] = 0.0;
            drv_lock(e, s, y, m.speed);   /* for a ride that ends before its first step */
        }
    }
    /* plan position: the heading integrated from the first station (psi = 0 there);
     * the rides of an envelope share their station, so the last one is kept */
    if (e->plan_valid && e->plan_station_m == s) {
        y[IPSI] = e->plan[0];
        y[IPX] = e->plan[1];
        y[IPY] = e->plan[2];
    } else {
        double psi = 0.0, px = 0.0, py = 0.0;
        const double first = c->grade[0].station_m;
        const int n = 2000;
        double h = (s - first) / n;
        for (int i = 0; i < n && h > 0.0; i++) {   /* midpoint rule: the start is rarely not the first station */
            double sm = first + (i + 0.5) * h;
            double G = ta_centreline_grade(c, sm) / 100.0, ct = 1.0 / sqrt(1.0 + G * G);
            double pm = psi + 0.5 * h * ta_rs_curvature_signed(c, sm);
            px += h * ct * cos(pm);
            py += h * ct * sin(pm);
            psi += h * ta_rs_curvature_signed(c, sm);
        }
        y[IPSI] = e->plan[0] = psi;
        y[IPX] = e->plan[1] = px;
        y[IPY] = e->plan[2] = py;
        e->plan_station_m = s;
        e->plan_valid = true;
    }

banks:
    /* the banks this ride passes (e->banks: the left side's, then the right side's) */
    e->n_left_banks = 0;
    out->banks = calloc(e->n_banks ? e->n_banks : 1, sizeof *out->banks);
    if (!out->banks)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for the ride");
    for (size_t i = 0; i < e->n_banks; i++) {
        const stretch *b = &e->banks[i];
        if (b->to <= st->station_m || b->from >= end_s)
            continue;
        ta_ride_bank *rb = &out->banks[out->n_banks++];
        if (b->side == TA_SIDE_LEFT)
            e->n_left_banks = out->n_banks;
        rb->from_m = b->from;
        rb->to_m = b->to;
        rb->side = b->side;
        rb->max_height_m = 0.0;
        rb->max_height_station_m = fmax(b->from, st->station_m);
        ta_ride_wall w[2];
        ta_ride_surface_at(e->surf, rb->max_height_station_m, w);
        rb->wall_height_m = w[b->side].height_m;
    }

    const double interval = st->sample_interval_m;
    double next_sample = interval > 0.0 ? s : INFINITY;
    long k_sample = 0;
    ta_ride_end_kind end = end_kind;
    ta_ride_sample smp;
    bool started = false;
    bool reinit = true, at_piece_end = false;
    long events = 0;
    int close_roots = 0;
    if (from) {
        events = from->events;
        at_piece_end = from->piece_end;
        /* the ride from the start would have ended at the end of the piece
         * before (and evaluates its end there, on that piece's line) */
        if (at_piece_end && s >= end_s - MERGE_M && ip > 0) {
            ip--;
            e->pc = &e->pieces[ip];
            s = end_s;
            end = end_kind;
            goto done;
        }
        goto loop;
    }
    /* A start exactly on a toe.  CVODE does not report a root whose function
     * is 0 where it starts (it masks it until it moves away), so the sled
     * would cross the toe unseen, and on the floor's formulas if it starts
     * there.  The toe is the floor's edge: moving outwards onto a fillet the
     * sled meets it there and then (what a start 1e-9 m inside gives), and
     * onto a bank it starts on the arc (ta_rs_region_of); otherwise it starts
     * NUDGE_M inside the toe, where the root finder sees it leave. */
    for (int side = 0; side < 2; side++) {
        rs_section x;
        ta_rs_section_at(e->surf, s, &x);
        const double sg = side == TA_SIDE_LEFT ? 1.0 : -1.0;
        if (y[IQ] != ta_rs_toe_q(&x, (ta_side)side))
            continue;
        if (sg * y[IW] > 0.0 && x.r_raw[side] < TA_RIDE_BANK_MIN_RADIUS_M) {
            mech m;
            e->reg = (rs_region){ RS_FLOOR, (ta_side)side };   /* the toe is C1: floor and arc agree there */
            eval_mech(e, s, y[IQ], y[IU], y[IW], &m);
            make_contact(e, &col, s, y, &m, (ta_side)side);
            e->reg = ta_rs_region_of(&x, y[IQ], y[IW]);   /* the floor, just inside the toe */
            if (st->stop_at_contact) {
                end = TA_RIDE_END_CONTACT;
                goto done;
            }
        } else if (!(sg * y[IW] > 0.0)) {
            y[IQ] -= sg * NUDGE_M;
        }
    }
    {
        mech m;
        eval_mech(e, s, y[IQ], y[IU], y[IW], &m);
        if (!(m.n_per_m / e->g > -AIRBORNE_G)) {
            end = TA_RIDE_END_AIRBORNE;
            goto done;
        }
    }

loop:
    while (true) {
        if (reinit) {
            if (rec)
                trace_add(rec, e, s, y, ip, events, at_piece_end, kicked);
            at_piece_end = false;
            if (started) {   /* CVodeReInit resets the counters */
                long nst = 0, nfe = 0;
                CVodeGetNumSteps(cv, &nst);
                CVodeGetNumRhsEvals(cv, &nfe);
                out->steps += nst;
                out->rhs_evals += nfe;
            }
            started = true;
            if (e->sled) {
                mech m;
                eval_mech(e, s, y[IQ], y[IU], y[IW], &m);
                drv_lock(e, s, y, m.speed);
            }
            int flag = CVodeReInit(cv, s, yv);
            if (flag == CV_SUCCESS)
                flag = CVodeSetStopTime(cv, fmin(e->pc->b, end_s));
            if (flag != CV_SUCCESS) {
                ta_cvode_message_at(msg, msg_len, "re-initialisation", flag, "station", s, "m");
                status = TA_ERR_NUMERIC;
                goto done;
            }
            reinit = false;
            note_height(e, out, s, y);
        }
        while (next_sample <= s + MERGE_M) {
            make_sample(e, next_sample < s ? s : next_sample, y, &smp);
            smp.station_m = next_sample;
            add_sample(&col, &smp);
            next_sample = st->station_m + (double)(++k_sample) * interval;
        }
        double piece_end = fmin(e->pc->b, end_s);
        double tout = fmin(piece_end, next_sample);
        if (im < e->n_marks)
            tout = fmin(tout, e->marks[im]);
        if (rec && rec->n > 0 && !rec->nomem)   /* CVODE's steps and roots depend on the output stations */
            rec->cp[rec->n - 1].last_out = tout;
        if (!kicked)
            tout = fmin(tout, kick_s);
        double sret = s;
        int flag = CVode(cv, tout, yv, &sret, CV_NORMAL);
        if (flag == CV_ILL_INPUT && close_roots < MAX_CLOSE_ROOTS &&
            CVodeGetDky(cv, sret, 0, yv) == CV_SUCCESS) {
            /* CVODE's "root found at and very near t": an event line crossed
             * tangentially (the sled drifting across a re-arm line at 1e-4
             * m/s, its root function changing by 1e-14 over the step).  Go on
             * from there: the re-initialisation masks a root that is zero
             * where it starts, until it moves away. */
            close_roots++;
            s = sret;
            reinit = true;
            continue;
        }
        if (flag < 0) {
            ta_cvode_message_at(msg, msg_len, "integration", flag, "station", sret, "m");
            status = TA_ERR_NUMERIC;
            goto done;
        }
        s = sret;
        if (flag == CV_ROOT_RETURN) {
            if (++events > MAX_EVENTS) {
                status = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                                 "ride: more than %ld events (toes, arc tops, contacts) before station %g m", MAX_EVENTS,
                                 s);
                goto done;
            }
            int found[NROOT_SLED] = { 0 };
            CVodeGetRootInfo(cv, found);
            mech m;
            eval_mech(e, s, y[IQ], y[IU] > 0.0 ? y[IU] : 1e-300, y[IW], &m);
            if (found[6]) {
                end = TA_RIDE_END_STOPPED;
                goto done;
            }
            if (found[4]) {
                end = TA_RIDE_END_AIRBORNE;
                goto done;
            }
            if (found[5]) {
                end = TA_RIDE_END_OVERTOPPED;
                out->end_side = e->reg.side;
                /* how far above the wall the sled would rise: (dz/dt)^2 / (2 g) */
                double vz = m.geo.z_s * y[IU] + m.geo.z_q * y[IW];
                out->overtop_by_m = vz > 0.0 ? vz * vz / (2.0 * e->g) : 0.0;
                note_height(e, out, s, y);
                goto done;
            }
            if (found[7])
                note_height(e, out, s, y);
            for (int side = 0; side < 2; side++)
                if (found[8 + side] && (side == TA_SIDE_LEFT ? y[IW] < 0.0 : y[IW] > 0.0))
                    e->armed[side] = true;
            for (int side = 0; side < 2; side++) {
                if (!found[side] && !found[2 + side])
                    continue;
                double sg = side == TA_SIDE_LEFT ? 1.0 : -1.0;
                bool outwards = sg * y[IW] > 0.0;
                if (found[side] && outwards && e->reg.part == RS_FLOOR && e->armed[side] &&
                    m.x.r_raw[side] < TA_RIDE_BANK_MIN_RADIUS_M) {
                    make_contact(e, &col, s, y, &m, (ta_side)side);
                    if (st->stop_at_contact) {
                        end = TA_RIDE_END_CONTACT;
                        goto done;
                    }
                }
            }
            rs_region nr = ta_rs_region_moving(&m.x, y[IQ], y[IW], y[IU]);   /* a root can land on a top */
            /* a look point or the feed-forward's part changes: locked afresh, and re-initialised where
             * that makes the command jump.  A bank end under a look point whose corridor the aim line does
             * not reach, or under the line's point on a straight, changes nothing (2/3 of them on the
             * example): CVODE goes on with its history, which a re-initialisation (order 1, ~10 steps)
             * would throw away. */
            bool relock = false;
            for (int i = ROOT_LOOK; e->sled && i < NROOT_SLED; i++)
                relock = relock || found[i];
            if (relock) {
                const double before = sled_command(e, s, y);
                drv_lock(e, s, y, m.speed);
                reinit = reinit || sled_command(e, s, y) != before;
            }
            if (nr.part != e->reg.part || nr.side != e->reg.side || found[0] || found[1]) {
                note_height(e, out, s, y);
                e->reg = nr;
                reinit = true;
            }
            continue;
        }
        /* reached tout: a sample, a mark, the kick, a piece's end, or the ride's end */
        if (im < e->n_marks && s >= e->marks[im] - MERGE_M) {
            note_height(e, out, s, y);
            im = first_mark_after(e, s);
        }
        if (!kicked && s >= kick_s - MERGE_M) {
            y[IHD] += kick_sign * kick_rad;
            kicked = true;
            reinit = true;
        }
        if (s >= end_s - MERGE_M) {
            s = end_s;
            end = end_kind;
            goto done;
        }
        if (s >= e->pc->b - MERGE_M) {
            note_height(e, out, s, y);
            ip++;
            e->pc = &e->pieces[ip];
            reinit = true;
            at_piece_end = true;
        }
    }

done:
    if (status == TA_OK && started) {
        long nst = 0, nfe = 0;
        CVodeGetNumSteps(cv, &nst);
        CVodeGetNumRhsEvals(cv, &nfe);
        out->steps += nst;
        out->rhs_evals += nfe;
    }
    if (status == TA_OK) {
        note_height(e, out, s, y);
        /* only the banks the ride reached: one that ends early (overtopped,
         * airborne, stopped) never rode those after its end, and "highest
         * 0.00 m" would say it passed them on the floor */
        size_t kept = 0;
        for (size_t i = 0; i < out->n_banks; i++)
            if (out->banks[i].from_m < s || out->banks[i].from_m <= st->station_m)
                out->banks[kept++] = out->banks[i];
        out->n_banks = kept;
        /* "stopped" is the along-track speed falling below STOP_SPEED_MPS.
         * The sled is at rest then unless it still moves across the track
         * (swinging between banks on an uphill outrun, sliding down a wall):
         * its speed is then the speed it has, not 0 (2.5 m/s across the
         * floor was reported as 0). */
        mech m;
        eval_mech(e, s, y[IQ], y[IU] > 0.0 ? y[IU] : 1e-300, y[IW], &m);
        const bool at_rest = end == TA_RIDE_END_STOPPED && m.speed < 2.0 * STOP_SPEED_MPS;
        if (interval > 0.0) {
            make_sample(e, s, y, &smp);
            if (at_rest)
                smp.speed_mps = 0.0;
            if (out->n_samples == 0 || out->samples[out->n_samples - 1].station_m < s - MERGE_M)
                add_sample(&col, &smp);
        }
        out->end = end;
        out->end_station_m = s;
        out->end_lateral_m = y[IQ];
        out->end_lateral_speed_mps = y[IW];
        out->end_time_s = y[IT];
        out->end_speed_mps = at_rest ? 0.0 : m.speed;
        if (col.nomem)
            status = ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for the ride's results");
    }
    if (status != TA_OK)
        ta_ride_result_free(out);
    return status;
}

ta_status ta_ride_engine_run(ride_engine *e, const ta_ride_start *st, ta_ride_result *out, char *msg, size_t msg_len)
{
    return run(e, st, NULL, NULL, out, msg, msg_len);
}

ta_status ta_ride_engine_trace(ride_engine *e, const ta_ride_start *st, ride_trace **trace, ta_ride_result *out,
                            char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    *trace = NULL;
    if (!(st->sample_interval_m == 0.0 && st->stop_station_m <= st->station_m && !st->stop_at_contact))
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "ride: a traced ride goes to the finish without samples");
    ride_trace *t = calloc(1, sizeof *t);
    if (!t)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for the ride's trace");
    t->start = *st;
    ta_status status = run(e, st, NULL, t, out, msg, msg_len);
    *trace = t;   /* also after a failure: the checkpoints up to it are right */
    return status;
}

ta_status ta_ride_engine_run_recorded(ride_engine *e, const ta_ride_start *st, const ride_trace *from, size_t from_i,
                                    ride_trace **rec, ta_ride_result *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    *rec = NULL;
    const checkpoint *cp = from && from_i < from->n ? &from->cp[from_i] : NULL;
    ride_trace *t = calloc(1, sizeof *t);
    if (!t)   /* no record: the ride all the same */
        return run(e, st, cp, NULL, out, msg, msg_len);
    t->start = *st;
    if (cp && from_i > 0) {   /* the checkpoints before the one resumed at (that one the run records again) */
        t->cp = malloc(from_i * sizeof *t->cp);
        if (t->cp) {
            memcpy(t->cp, from->cp, from_i * sizeof *t->cp);
            t->n = t->cap = from_i;
        } else {
            t->nomem = true;
        }
    }
    ta_status status = run(e, st, cp, t, out, msg, msg_len);
    *rec = t;
    return status;
}

size_t ta_ride_trace_kick_resume(const ride_trace *t, double kick_station_m)
{
    /* CVODE estimates its first step after a re-initialisation from the
     * first output station, and ends each root search at the output station
     * when it lies inside the step: two rides step alike from checkpoint j to
     * the next only if every output station between is the same for both,
     * before either kick (the last, the largest, at most the earlier kick).
     * Checkpoint i is shared while that holds at every j < i. */
    const double own = t->start.sled.errors.heading_kick_deg != 0.0 ? t->start.sled.errors.kick_station_m : INFINITY;
    const double kick = fmin(own, kick_station_m);
    size_t best = (size_t)-1;
    for (size_t i = 0; i < t->n && !t->cp[i].kicked && t->cp[i].s < kick_station_m - MERGE_M; i++) {
        best = i;
        if (!(t->cp[i].last_out <= kick))
            break;
    }
    return best;
}

double ta_ride_trace_station(const ride_trace *t, size_t i) { return t->cp[i].s; }

ta_status ta_ride_engine_resume(ride_engine *e, const ride_trace *t, double stop_station_m, ta_ride_result *out,
                             char *msg, size_t msg_len)
{
    ta_ride_start st = t->start;
    st.stop_station_m = stop_station_m;
    if (t->nomem || t->n == 0)   /* no usable checkpoint: ride from the start */
        return run(e, &st, NULL, NULL, out, msg, msg_len);
    const double last = e->c->grade[e->c->n_grade - 1].station_m;
    const double end_s = stop_station_m > st.station_m ? fmin(stop_station_m, last) : last;
    /* the first checkpoint in a piece that ends after end_s (the pieces of the
     * checkpoints never decrease), else the last one */
    size_t lo = 0, hi = t->n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (e->pieces[t->cp[mid].ip].b > end_s)
            hi = mid;
        else
            lo = mid + 1;
    }
    if (lo == t->n)
        lo = t->n - 1;
    return run(e, &st, &t->cp[lo], NULL, out, msg, msg_len);
}

ta_status ta_ride_run(const ta_centreline *c, const ta_ride_surface *surf, const ta_ride_start *start,
                      ta_ride_result *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    ride_engine *e;
    ta_status st = ta_ride_engine_create(c, surf, &e, msg, msg_len);
    if (st != TA_OK)
        return st;
    st = ta_ride_engine_run(e, start, out, msg, msg_len);
    ta_ride_engine_free(e);
    return st;
}
