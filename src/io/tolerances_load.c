/*
 * tolerances_load.c - the `tolerances:` block of a track section (and of a
 * track's defaults) and the rules' `min_tolerances:`: the same five
 * plus-or-minus values, each >= 0 in its unit.
 */
#include <math.h>
#include <string.h>

#include "yaml_fields.h"

static const char *const yf_tol_keys[YF_N_TOL] = {
    "turn_radius", "fillet_radius", "slope", "exit_wall_height", "speed"
};
static const char *const yf_tol_units[YF_N_TOL] = { "m", "m", "rad", "m", "m/s" };

void ta_yf_tolerances(yf_ctx *c, const yf_node *node, const char *path, yf_tols *out)
{
    memset(out, 0, sizeof *out);
    yf_key keys[YF_N_TOL];
    for (size_t i = 0; i < YF_N_TOL; i++)
        keys[i] = (yf_key){ yf_tol_keys[i], false };
    if (!node || !ta_yf_check_map(c, node, path, keys, YF_N_TOL))
        return;
    for (size_t i = 0; i < YF_N_TOL; i++) {
        yf_range r = { 0.0, INFINITY, false, false, yf_tol_units[i] };
        double v;
        if (ta_yf_field_number(c, node, path, yf_tol_keys[i], &r, &v) == YF_OK) {
            out->value[i] = v;
            out->node[i] = ta_yf_get(node, yf_tol_keys[i]);
        }
    }
}

void ta_yf_tols_store(const yf_tols *t, ta_tolerances *out)
{
    out->turn_radius_m = t->value[YF_TOL_TURN_RADIUS];
    out->fillet_radius_m = t->value[YF_TOL_FILLET_RADIUS];
    out->slope_rad = t->value[YF_TOL_SLOPE];
    out->exit_wall_height_m = t->value[YF_TOL_EXIT_WALL_HEIGHT];
    out->speed_mps = t->value[YF_TOL_SPEED];
}

