/*
 * prediction.c - a track's speed prediction: its centreline and speed model through
 * ta_speed_predict, with a query at every section's station, and the extrema of
 * each curve.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ta_sim.h"
#include "ta_speed.h"

void ta_track_speed_params(const ta_track *t, ta_speed_params *out)
{
    ta_speed_params_fastest(&t->speed_model, TA_GRAVITY_MPS2, out);
}

typedef struct {
    ta_speed_sample *v;
    size_t n, cap;
    bool oom;
} sample_buf;

static int keep(const ta_speed_sample *s, void *ctx)
{
    sample_buf *b = ctx;
    if (b->n == b->cap) {
        size_t cap = b->cap ? 2 * b->cap : 256;
        ta_speed_sample *p = realloc(b->v, cap * sizeof *p);
        if (!p) {
            b->oom = true;
            return 1;
        }
        b->v = p;
        b->cap = cap;
    }
    b->v[b->n++] = *s;
    return 0;
}

ta_status ta_speed_prediction_compute(const ta_track *t, const ta_speed_params *params, double interval_m,
                                   const ta_speed_settings *settings, ta_speed_prediction *out, char *msg,
                                   size_t msg_len)
{
    memset(out, 0, sizeof *out);
    if (!t->has_centreline) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                     "track '%s' (%s) has no centreline", t->name ? t->name : "", t->file ? t->file : "");
    }
    double length = ta_centreline_length(&t->centreline);
    if (!(interval_m > 0.0) || length / interval_m > (double)TA_SPEED_MAX_SAMPLES) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                     "sample interval %g m gives more than %u samples over %g m", interval_m,
                 TA_SPEED_MAX_SAMPLES, length);
    }
    if (params)
        out->params = *params;
    else
        ta_track_speed_params(t, &out->params);
    out->interval_m = interval_m;

    char smsg[256];
    ta_status cst;
    ta_speed_solver *sv = ta_speed_solver_create_status(settings, &cst, smsg, sizeof smsg);
    if (!sv) {
        return ta_fail(msg, msg_len, cst, "%s", smsg);
    }
    out->n_sections = t->n_sections;
    out->sections = calloc(t->n_sections ? t->n_sections : 1, sizeof *out->sections);
    size_t nq = 0;
    ta_speed_query *q = calloc(t->n_sections ? t->n_sections : 1, sizeof *q);
    size_t *which = calloc(t->n_sections ? t->n_sections : 1, sizeof *which);
    ta_status st = TA_OK;
    sample_buf buf = { 0 };
    if (!out->sections || !q || !which) {
        st = ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (size_t i = 0; i < t->n_sections; i++) {
        out->sections[i].station_m = t->sections[i].station_m;
        if (t->sections[i].has_station) {
            q[nq].station_m = t->sections[i].station_m;
            which[nq++] = i;
        }
    }
    st = ta_speed_predict(sv, &t->centreline, &out->params, interval_m, keep, &buf, q, nq, &out->result);
    if (st != TA_OK) {
        st = ta_fail(msg, msg_len, st, "%s", ta_speed_error(sv));
        goto done;
    }
    if (buf.oom) {
        st = ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory storing the samples");
        goto done;
    }
    for (size_t k = 0; k < nq; k++)
        out->sections[which[k]] = q[k];
    size_t nc;
    const ta_speed_curve_extrema *ce = ta_speed_curve_extrema_of(sv, &nc);
    if (nc) {
        out->curves = malloc(nc * sizeof *out->curves);
        if (!out->curves) {
            st = ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory storing the curves' extrema");
            goto done;
        }
        memcpy(out->curves, ce, nc * sizeof *out->curves);
        out->n_curves = nc;
    }
    out->samples = buf.v;
    out->n_samples = buf.n;
    buf.v = NULL;

done:
    free(buf.v);
    free(q);
    free(which);
    ta_speed_solver_free(sv);
    if (st != TA_OK)
        ta_speed_prediction_free(out);
    return st;
}

void ta_speed_prediction_free(ta_speed_prediction *p)
{
    if (!p)
        return;
    free(p->samples);
    free(p->sections);
    free(p->curves);
    memset(p, 0, sizeof *p);
}
