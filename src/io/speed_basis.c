/*
 * speed_basis.c - the speeds a rule set can audit at (ta_speed_basis): the
 * name a rules file and the JSON report use, the words of the reports, and
 * where the speed comes from, in one table.
 */
#include "ta_model.h"

static const struct {
    const char *name;   /* rules file `speed.basis`, JSON "speed_basis" */
    const char *text;   /* reports: "measured maximum" */
    const char *source; /* reports: where the number is read ("speeds.measured_max") */
} BASES[TA_SPEED_BASIS_COUNT] = {
    [TA_SPEED_MEASURED_MAX] = {"measured_max", "measured maximum", "speeds.measured_max"},
    [TA_SPEED_DESIGN_MAX] = {"design_max", "design maximum", "speeds.design_max"},
    [TA_SPEED_SECTION] = {"section", "section speed", "speed"},
    [TA_SPEED_PREDICTED_MAX] = {"predicted_max", "predicted maximum", "centreline: predicted maximum"},
    [TA_SPEED_PREDICTED_LOCAL] = {"predicted_local", "predicted speed at the section",
                                  "centreline: prediction at station"},
};

static int known(ta_speed_basis b)
{
    return (unsigned)b < TA_SPEED_BASIS_COUNT;
}

const char *ta_speed_basis_name(ta_speed_basis b) { return known(b) ? BASES[b].name : "unknown"; }
const char *ta_speed_basis_text(ta_speed_basis b) { return known(b) ? BASES[b].text : "unknown"; }
const char *ta_speed_basis_source(ta_speed_basis b) { return known(b) ? BASES[b].source : "unknown"; }
