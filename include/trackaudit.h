/*
 * trackaudit.h - the library's installed API in one include:
 *
 *     #include <trackaudit.h>
 *     cc prog.c $(pkg-config --cflags --libs trackaudit)
 *
 * Every installed header, lowest layer first (each includes what it needs, so
 * any one of them may also be included alone):
 *   ta_status.h      status codes, ta_fail, diagnostics located in a file
 *   ta_surface.h     the fillet surface interface, shapes and their parameters
 *   ta_sim.h         a particle on a fillet: the contact simulation (CVODE)
 *   ta_profile.h     measured cross-sections: checks, circle fit, smoothing
 *   ta_centreline.h  speed and load along a track's centreline
 *   ta_ride.h        the ride over the whole track surface, entry envelopes
 *   ta_model.h       validated tracks and rule sets, and their loaders
 *   ta_speed.h       a track's speed prediction, calibration on split times
 *   ta_search.h      critical angle, worst angle over an envelope, sensitivity
 *   ta_audit.h       the audit: one finding per section, track-level flags
 *   ta_report.h      writers, figure data, the HTML and Markdown report
 * Every public symbol is prefixed ta_ (types, functions) or TA_ (macros,
 * constants).  Library code never prints and never exits: a fallible
 * function returns a ta_status and says why in the caller's buffer
 * (char *msg, size_t msg_len), in a ta_diag_list, or, for the simulator and
 * the speed solver, in the object (ta_sim_error, ta_speed_error).
 */
#ifndef TRACKAUDIT_H
#define TRACKAUDIT_H

#include "ta_status.h"
#include "ta_surface.h"
#include "ta_sim.h"
#include "ta_profile.h"
#include "ta_centreline.h"
#include "ta_ride.h"
#include "ta_model.h"
#include "ta_speed.h"
#include "ta_search.h"
#include "ta_audit.h"
#include "ta_report.h"

#endif
