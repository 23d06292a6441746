/*
 * yaml_fields.h - internal to src/io, what the loaders include: typed,
 * validated access to the fields of a YAML document (yaml_fields.c), and the
 * tolerance blocks of tracks and rules (tolerances_load.c).  The layers below
 * it: the tree, its context and messages (yaml_node.h), and the parser that
 * builds the tree (yaml_tree.h, the only file that knows libfyaml).
 *
 * Every accessor reports what is wrong through the context (never prints) and
 * carries on, so a loader can report every error of a file in one run.
 */
#ifndef TA_IO_YAML_FIELDS_H
#define TA_IO_YAML_FIELDS_H

#include <stdbool.h>
#include <stddef.h>

#include "ta_model.h"
#include "ta_status.h"
#include "yaml_node.h"
#include "yaml_tree.h"

/* ---- reading and parsing --------------------------------------------------------- */

/* A document parser: fills *out from buf, errors into c. */
typedef ta_status (*yf_parse_fn)(yf_ctx *c, const char *name, const char *buf, size_t len, void *out);

/* The public entry points of both loaders: parse a buffer (name for messages)
 * or a file, collecting diagnostics into diags (which may be NULL). */
ta_status ta_yf_parse_buffer(const char *name, const char *buf, size_t len, yf_parse_fn parse, void *out,
                             ta_diag_list *diags);
ta_status ta_yf_parse_path(const char *path, yf_parse_fn parse, void *out, ta_diag_list *diags);


/* ---- paths ------------------------------------------------------------------------- */

/* out = parent + "/" + key, or parent + "/" + index; out has YF_PATH_MAX bytes. */
void ta_yf_path_key(char *out, const char *parent, const char *key);
void ta_yf_path_index(char *out, const char *parent, size_t index);

/* ---- mappings ------------------------------------------------------------------------ */

typedef struct {
    const char *name;
    bool required;
} yf_key;

/* Check that node is a mapping whose keys are scalars, known (else "unknown key,
 * did you mean"), and not repeated, and that every required key is present.
 * Returns false (reported) when node is not a mapping. */
bool ta_yf_check_map(yf_ctx *c, const yf_node *node, const char *path,
                     const yf_key *keys, size_t n_keys);
/* The value of key (first occurrence), or NULL. */
const yf_node *ta_yf_get(const yf_node *map, const char *key);


/* ---- typed values -------------------------------------------------------------------- */

typedef enum { YF_ABSENT = 0, YF_OK = 1, YF_BAD = -1 } yf_result;

/* Allowed range of a number; lo = -INFINITY / hi = INFINITY mean unbounded. */
typedef struct {
    double lo, hi;
    bool lo_open, hi_open;  /* true: the bound itself is not allowed */
    const char *unit;       /* "m", "m/s", "rad", "" */
} yf_range;

/* Range text, e.g. "> 0 and <= 60 m/s" or "within [-0.35, 0.35] rad". */
void ta_yf_range_text(char *out, size_t size, const yf_range *r);
bool ta_yf_in_range(double v, const yf_range *r);

/* A node as a number or a string (ta_yf_field_bool reads a bool).  Reports and
 * returns false when it is not one. */
bool ta_yf_number(yf_ctx *c, const yf_node *n, const char *path, double *out);
bool ta_yf_string(yf_ctx *c, const yf_node *n, const char *path, bool nonempty, char **out);

/* Field `key` of mapping `map` (path of map: parent).  ABSENT leaves *out alone. */
yf_result ta_yf_field_number(yf_ctx *c, const yf_node *map, const char *parent,
                                const char *key, const yf_range *r, double *out);
yf_result ta_yf_field_bool(yf_ctx *c, const yf_node *map, const char *parent,
                              const char *key, bool *out);
yf_result ta_yf_field_string(yf_ctx *c, const yf_node *map, const char *parent,
                                const char *key, bool nonempty, char **out);
/* One of names[]; *out is the index. */
yf_result ta_yf_field_enum(yf_ctx *c, const yf_node *map, const char *parent,
                              const char *key, const char *const *names, size_t n, int *out);

/* ---- model pieces shared by the track and rules loaders ------------------------------ */

enum { YF_TOL_TURN_RADIUS, YF_TOL_FILLET_RADIUS, YF_TOL_SLOPE,
       YF_TOL_EXIT_WALL_HEIGHT, YF_TOL_SPEED, YF_N_TOL };

typedef struct {
    double value[YF_N_TOL];
    const yf_node *node[YF_N_TOL];  /* NULL: not given (or invalid) */
} yf_tols;

/* A tolerances mapping (all keys optional, each >= 0).  node may be NULL (absent). */
void ta_yf_tolerances(yf_ctx *c, const yf_node *node, const char *path, yf_tols *out);
void ta_yf_tols_store(const yf_tols *t, ta_tolerances *out);

#endif
