/*
 * yaml_fields.h - internal to src/io: a YAML document as a small tree with
 * 1-based source positions (built by yaml_tree.c, the only file that knows
 * libfyaml), typed, validated access to its fields (yaml_fields.c), and the
 * tolerance blocks of tracks and rules (tolerances_load.c).
 *
 * Every accessor reports what is wrong through the context (never prints) and
 * carries on, so a loader can report every error of a file in one run.
 */
#ifndef TA_IO_YAML_FIELDS_H
#define TA_IO_YAML_FIELDS_H

#include <stdbool.h>
#include <stddef.h>

#include "ta_diag.h"
#include "ta_model.h"
#include "ta_status.h"

/* ---- the tree ---------------------------------------------------------------- */

typedef enum { YF_SCALAR, YF_SEQ, YF_MAP } yf_kind;

typedef struct yf_node yf_node;
struct yf_node {
    yf_kind kind;
    int line, col;          /* 1-based start mark of the node */
    bool plain;             /* scalar written without quotes (or block style) */
    bool reported;          /* an error was already given for it (alias): stay quiet */
    char *text;             /* scalar content, NUL-terminated ("" for others) */
    size_t len;             /* its length in bytes (may contain NULs) */
    yf_node **kids;      /* sequence: the items; mapping: key, value, key, value... */
    size_t n_kids, cap;
};

/* ---- the context: where errors go ---------------------------------------------- */

#define YF_MAX_ERRORS 200u   /* per file; the rest are counted, not recorded */
#define YF_PATH_MAX 128      /* enough for the longest path the loaders build */

typedef struct {
    const char *file;
    ta_diag_list *diags;
    size_t first;           /* index of this file's first diagnostic in diags */
    size_t n_errors;        /* errors reported, including suppressed ones */
    bool nomem;             /* an allocation failed (the status becomes TA_ERR_NOMEM) */
    bool profiles_anywhere; /* a track's profile_file may lie outside its folder (ta_track_load_options) */
} yf_ctx;

void yf_ctx_init(yf_ctx *c, const char *file, ta_diag_list *diags);
/* Report an error at a node's start (at == NULL: no position). */
void yf_error(yf_ctx *c, const yf_node *at, const char *path, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* Sort this file's diagnostics into file order and note suppressed ones. */
void yf_ctx_finish(yf_ctx *c);

/* ---- reading and parsing --------------------------------------------------------- */

/* Read a whole file (at most TA_MAX_FILE_BYTES).  TA_ERR_IO or TA_ERR_INPUT with a
 * diagnostic on failure. */
ta_status yf_read_file(yf_ctx *c, const char *path, char **buf, size_t *len);

/* A document parser: fills *out from buf, errors into c. */
typedef ta_status (*yf_parse_fn)(yf_ctx *c, const char *name, const char *buf, size_t len, void *out);

/* The public entry points of both loaders: parse a buffer (name for messages)
 * or a file, collecting diagnostics into diags (which may be NULL). */
ta_status yf_parse_buffer(const char *name, const char *buf, size_t len, yf_parse_fn parse, void *out,
                             ta_diag_list *diags);
ta_status yf_parse_path(const char *path, yf_parse_fn parse, void *out, ta_diag_list *diags);

/* Parse one YAML document.  *root is NULL on failure (errors reported) and also for
 * an empty file (reported as such).  Non-mapping top levels are reported too. */
ta_status yf_parse(yf_ctx *c, const char *buf, size_t len, yf_node **root);
void yf_free(yf_node *n);

/* ---- paths ------------------------------------------------------------------------- */

/* out = parent + "/" + key, or parent + "/" + index; out has YF_PATH_MAX bytes. */
void yf_path_key(char *out, const char *parent, const char *key);
void yf_path_index(char *out, const char *parent, size_t index);

/* ---- mappings ------------------------------------------------------------------------ */

typedef struct {
    const char *name;
    bool required;
} yf_key;

/* Check that node is a mapping whose keys are scalars, known (else "unknown key,
 * did you mean"), and not repeated, and that every required key is present.
 * Returns false (reported) when node is not a mapping. */
bool yf_check_map(yf_ctx *c, const yf_node *node, const char *path,
                     const yf_key *keys, size_t n_keys);
/* The value of key (first occurrence), or NULL. */
const yf_node *yf_get(const yf_node *map, const char *key);

/* Short, printable rendering of a scalar for messages (quoted if it was). */
void yf_show(char *out, size_t size, const yf_node *n);
/* Printable copy of at most 40 bytes of s (len bytes), cut on a UTF-8 boundary;
 * size must allow twice that plus 8. */
void yf_show_text(char *out, size_t size, const char *s, size_t len);
/* "a mapping", "a sequence", "a scalar" */
const char *yf_kind_name(const yf_node *n);

/* ---- typed values -------------------------------------------------------------------- */

typedef enum { YF_ABSENT = 0, YF_OK = 1, YF_BAD = -1 } yf_result;

/* Allowed range of a number; lo = -INFINITY / hi = INFINITY mean unbounded. */
typedef struct {
    double lo, hi;
    bool lo_open, hi_open;  /* true: the bound itself is not allowed */
    const char *unit;       /* "m", "m/s", "rad", "" */
} yf_range;

/* Range text, e.g. "> 0 and <= 60 m/s" or "within [-0.35, 0.35] rad". */
void yf_range_text(char *out, size_t size, const yf_range *r);
bool yf_in_range(double v, const yf_range *r);

/* A node as a number/bool/string.  Reports and returns false when it is not one. */
bool yf_number(yf_ctx *c, const yf_node *n, const char *path, double *out);
bool yf_bool(yf_ctx *c, const yf_node *n, const char *path, bool *out);
bool yf_string(yf_ctx *c, const yf_node *n, const char *path, bool nonempty, char **out);

/* Field `key` of mapping `map` (path of map: parent).  ABSENT leaves *out alone. */
yf_result yf_field_number(yf_ctx *c, const yf_node *map, const char *parent,
                                const char *key, const yf_range *r, double *out);
yf_result yf_field_bool(yf_ctx *c, const yf_node *map, const char *parent,
                              const char *key, bool *out);
yf_result yf_field_string(yf_ctx *c, const yf_node *map, const char *parent,
                                const char *key, bool nonempty, char **out);
/* One of names[]; *out is the index. */
yf_result yf_field_enum(yf_ctx *c, const yf_node *map, const char *parent,
                              const char *key, const char *const *names, size_t n, int *out);

/* ---- model pieces shared by the track and rules loaders ------------------------------ */

enum { YF_TOL_TURN_RADIUS, YF_TOL_FILLET_RADIUS, YF_TOL_SLOPE,
       YF_TOL_EXIT_WALL_HEIGHT, YF_TOL_SPEED, YF_N_TOL };

extern const char *const yf_tol_keys[YF_N_TOL];
extern const char *const yf_tol_units[YF_N_TOL];

typedef struct {
    double value[YF_N_TOL];
    const yf_node *node[YF_N_TOL];  /* NULL: not given (or invalid) */
} yf_tols;

/* A tolerances mapping (all keys optional, each >= 0).  node may be NULL (absent). */
void yf_tolerances(yf_ctx *c, const yf_node *node, const char *path, yf_tols *out);
void yf_tols_store(const yf_tols *t, ta_tolerances *out);

#endif
