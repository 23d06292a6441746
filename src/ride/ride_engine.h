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
ta_status ta_ride_engine_create(const ta_centreline *c, const ta_ride_surface *surf, ride_engine **out, char *msg,
                             size_t msg_len);
ta_status ta_ride_engine_run(ride_engine *e, const ta_ride_start *start, ta_ride_result *out, char *msg,
                          size_t msg_len);
void ta_ride_engine_free(ride_engine *e);
/* The point mass's CVODE tolerance (relative = absolute) for the engine's
 * next rides: 0 for the default (1e-9, the ride's own), else within
 * [1e-9, 1e-4].  The sled keeps its own. */
ta_status ta_ride_engine_set_tolerance(ride_engine *e, double tol, char *msg, size_t msg_len);

/* A new engine (its own CVODE instance) on proto's surface, sharing its
 * pieces: proto must outlive it, and is only read (engines on one proto may
 * run in different threads). */
ta_status ta_ride_engine_clone(const ride_engine *proto, ride_engine **out, char *msg, size_t msg_len);

/* The ride to the finish without samples (st: sample_interval_m 0,
 * stop_station_m <= station_m, no stop at contact), recording where it
 * re-initialises CVODE.  *trace is set whenever it could be allocated, also
 * when the ride fails (its checkpoints up to the failure are right). */
typedef struct ride_trace ride_trace;
ta_status ta_ride_engine_trace(ride_engine *e, const ta_ride_start *st, ride_trace **trace, ta_ride_result *out,
                            char *msg, size_t msg_len);
/* ta_ride_engine_run of the traced ride's start with stop_station_m, from the
 * last checkpoint that ride shares with the traced one: a ride to a station
 * in O(one piece) instead of O(the track).  The end (kind, station, side,
 * overtop height) and the end state (lateral position and speed, speed,
 * time) are those of the ride from the start bit for bit, and so is a
 * failure; the contacts, banks and work counters are only those after the
 * checkpoint.  e: the tracing engine or a clone of it (the same pieces). */
ta_status ta_ride_engine_resume(ride_engine *e, const ride_trace *t, double stop_station_m, ta_ride_result *out,
                             char *msg, size_t msg_len);
void ta_ride_trace_free(ride_trace *t);

/* The sled's rides that differ only in where the heading kick happens share
 * everything before it: up to its kick a ride re-initialises CVODE where the
 * same ride without it does, and its future from each such checkpoint is
 * that ride's own (the trace's argument above).  ta_ride_engine_run_recorded:
 * ta_ride_engine_run of st, recording its checkpoints into *rec (NULL when
 * none could be allocated; also set after a failure); with from != NULL,
 * from from's checkpoint from_i on (ta_ride_trace_kick_resume's, of a ride
 * that differs from st at most in its kick), *rec then holding from's
 * checkpoints before it too.  The end and end state are the ride from the
 * start's bit for bit; the contacts, banks and work counters only those
 * after the checkpoint (the caller keeps the earlier contacts).
 * ta_ride_trace_kick_resume: the last checkpoint of t before its own kick
 * and before kick_station_m (where a ride kicked there can resume), or
 * (size_t)-1; ta_ride_trace_station its station. */
ta_status ta_ride_engine_run_recorded(ride_engine *e, const ta_ride_start *st, const ride_trace *from, size_t from_i,
                                    ride_trace **rec, ta_ride_result *out, char *msg, size_t msg_len);
size_t ta_ride_trace_kick_resume(const ride_trace *t, double kick_station_m);
double ta_ride_trace_station(const ride_trace *t, size_t i);

/* Section 11's tangent frame (e_s, e_q, n in the (H, N, Z) components at s)
 * and omega_f = -(X_sq s' + X_qq q') . e_s at (s, q) moving at (s', q') =
 * (u, w) on e's surface, q's part as for moving outwards-or-in with w (for
 * the tests, tests/test_ride_sled.c). */
void ta_ride_sled_frame(const ride_engine *e, double s, double q, double u, double w, double es[3], double eq[3],
                     double n[3], double *omega_f);

#endif
