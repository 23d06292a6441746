/*
 * profile_load.h - internal to src/io: a section's measured profile in a
 * track file (`profile:` inline points or `profile_file:` CSV).
 */
#ifndef TA_IO_PROFILE_LOAD_H
#define TA_IO_PROFILE_LOAD_H

#include "ta_model.h"
#include "yaml_fields.h"

/* The section keys this adds to a section's map. */
#define TA_PROFILE_SECTION_KEYS { "profile", false }, { "profile_file", false }

/* Read the section's profile, if it gives one: points checked (every problem
 * located at its point), fitted and smoothed into s->profile, s->fillet_radius_m
 * set to the fitted radius.  Returns true when the section has a usable
 * profile; errors go to c.  turn_ok: s->turn_radius_m is valid (then the
 * profile must lie outside the turn axis). */
bool yf_section_profile(yf_ctx *c, const yf_node *sec, const char *path, bool turn_ok, ta_section *s);

#endif
