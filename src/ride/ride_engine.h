/*
 * ride_engine.h - internal to src/ride: one CVODE instance and the track's
 * smooth pieces, reused by every ride on one surface (the envelope runs
 * hundreds).  ta_ride_run is a create-run-free of it.  Not thread-safe: one
 * engine per thread.
 */
#ifndef TA_RIDE_ENGINE_H
#define TA_RIDE_ENGINE_H

#include "ta_ride.h"

typedef struct ride_engine ride_engine;

/* *out NULL and the reason in msg on failure (a centreline or surface that
 * cannot be ridden: TA_ERR_INPUT; no memory; CVODE's set-up failed). */
ta_status ride_engine_create(const ta_centreline *c, const ta_ride_surface *surf, ride_engine **out, char *msg,
                             size_t msg_len);
ta_status ride_engine_run(ride_engine *e, const ta_ride_start *start, ta_ride_result *out, char *msg,
                          size_t msg_len);
void ride_engine_free(ride_engine *e);

#endif
