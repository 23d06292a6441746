/*
 * centreline_load.h - internal to src/io: the centreline, speed_model and timing
 * keys of a track file (tracks/README.md, "The centreline"), and a section's station.  Kept apart from
 * track_load.c so that the centreline's format is one file.
 */
#ifndef TA_IO_CENTRELINE_LOAD_H
#define TA_IO_CENTRELINE_LOAD_H

#include "ta_model.h"
#include "yaml_fields.h"

/* The keys this file adds to a track's top level (for its key table). */
#define TA_CENTRELINE_TRACK_KEYS { "centreline", false }, { "speed_model", false }, { "timing", false }

/* Parse and validate centreline, speed_model and timing of the root mapping into
 * t (has_centreline set when all of it is valid).  Call before the sections. */
void ta_yf_track_centreline(yf_ctx *c, const yf_node *root, ta_track *t);

/* A section's optional `station` (sec its mapping, path its path): a number
 * inside t's centreline; an error when the track has no centreline key
 * (centreline_given false; when it is given but invalid, that was reported). */
void ta_yf_section_station(yf_ctx *c, bool centreline_given, const yf_node *sec, const char *path,
                           const ta_track *t, ta_section *s);

void ta_yf_centreline_free(ta_track *t);

#endif
