/*
 * fuzz_rules.c - libFuzzer harness for the rules loader (ta_rules_parse).
 *
 * Any input must give TA_OK with rules that honour ta_model.h's invariants, or
 * an error with at least one diagnostic; never a crash, a hang, a leak or a
 * sanitizer report.
 */
#include <assert.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "fuzz_loader.h"
#include "ta_model.h"

static void check_rules(const ta_rules *r)
{
    assert(r->name && r->description);
    assert(isfinite(r->speed_factor) && r->speed_factor > 0.0);
    assert(r->angle_min_deg > 0.0 && r->angle_min_deg <= r->angle_max_deg && r->angle_max_deg < 90.0);
    assert(isfinite(r->margin_m) && r->margin_m >= 0.0);
    assert(r->com_fraction > 0.0 && r->com_fraction <= 1.0);
    assert(r->friction_coeff >= 0.0 && r->friction_coeff <= 0.2);
}

FUZZ_LOADER(ta_rules, ta_rules_parse, check_rules, ta_rules_free)
