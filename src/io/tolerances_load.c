/*
 * tolerances_load.c - the `tolerances:` block of a track section (and of a
 * track's defaults) and the rules' `min_tolerances:`: the same five
 * plus-or-minus values, each >= 0 in its unit.
 */
#include <math.h>
#include <string.h>

#include "yaml_fields.h"

const char *const ta_yf_tol_keys[TA_YF_N_TOL] = {
    "turn_radius", "fillet_radius", "slope", "exit_wall_height", "speed"
};
const char *const ta_yf_tol_units[TA_YF_N_TOL] = { "m", "m", "rad", "m", "m/s" };

void ta_yf_tolerances(ta_yf_ctx *c, const ta_yf_node *node, const char *path, ta_yf_tols *out)
{
    memset(out, 0, sizeof *out);
    ta_yf_key keys[TA_YF_N_TOL];
    for (size_t i = 0; i < TA_YF_N_TOL; i++)
        keys[i] = (ta_yf_key){ ta_yf_tol_keys[i], false };
    if (!node || !ta_yf_check_map(c, node, path, keys, TA_YF_N_TOL))
        return;
    for (size_t i = 0; i < TA_YF_N_TOL; i++) {
        ta_yf_range r = { 0.0, INFINITY, false, false, ta_yf_tol_units[i] };
        double v;
        if (ta_yf_field_number(c, node, path, ta_yf_tol_keys[i], &r, &v) == TA_YF_OK) {
            out->value[i] = v;
            out->node[i] = ta_yf_get(node, ta_yf_tol_keys[i]);
        }
    }
}

void ta_yf_tols_store(const ta_yf_tols *t, ta_tolerances *out)
{
    out->turn_radius_m = t->value[TA_YF_TOL_TURN_RADIUS];
    out->fillet_radius_m = t->value[TA_YF_TOL_FILLET_RADIUS];
    out->slope_rad = t->value[TA_YF_TOL_SLOPE];
    out->exit_wall_height_m = t->value[TA_YF_TOL_EXIT_WALL_HEIGHT];
    out->speed_mps = t->value[TA_YF_TOL_SPEED];
}

