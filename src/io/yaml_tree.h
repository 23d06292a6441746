/*
 * yaml_tree.h - internal to src/io: YAML text to a yf_node tree (yaml_tree.c,
 * the only file that knows libfyaml).
 */
#ifndef TA_IO_YAML_TREE_H
#define TA_IO_YAML_TREE_H

#include "ta_status.h"
#include "yaml_node.h"

/* Parse one YAML document.  *root is NULL on failure (errors reported) and also for
 * an empty file (reported as such).  Non-mapping top levels are reported too. */
ta_status ta_yf_parse(yf_ctx *c, const char *buf, size_t len, yf_node **root);
void ta_yf_free(yf_node *n);

#endif
