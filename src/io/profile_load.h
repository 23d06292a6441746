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
 * profile must lie outside the turn axis).  A profile_file is resolved
 * against the folder of c->file and must stay inside it unless
 * c->profiles_anywhere (ta_track_load_options); it must be a regular file,
 * read with ta_input_read_regular, and its identity is kept in s so that no
 * output of the run replaces it. */
bool ta_yf_section_profile(yf_ctx *c, const yf_node *sec, const char *path, bool turn_ok, ta_section *s);

#endif
