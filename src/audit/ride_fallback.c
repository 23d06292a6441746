/*
 * ride_fallback.c - TEMPORARY: the two functions of ta_ride.h that src/ride/
 * does not define yet (ta_ride_rules_defaults, ta_ride_envelope_of), as weak
 * symbols so that this checkout builds and links.  Delete this file when
 * src/ride/ defines them: a weak definition here could otherwise stand in for
 * a strong one in an archive member that nothing else pulls in.
 */
#include <string.h>

#include "ta_ride.h"

__attribute__((weak)) void ta_ride_rules_defaults(ta_ride_rules *r)
{
    /* the numbers (tracks/README.md: judgements) */
    r->window_m = 60.0;
    r->lateral_offset_m = 0.3;
    r->steering_speed_mps = 0.5;
    r->contact_window_m = 10.0;
}

__attribute__((weak)) ta_status ta_ride_envelope_of(const ta_centreline *c, const ta_ride_surface *surf,
                                                    const ta_speed_model *model, double gravity_mps2,
                                                    const ta_ride_rules *rules, double section_station_m,
                                                    ta_side side, ta_ride_envelope *out, char *msg, size_t msg_len)
{
    (void)c;
    (void)surf;
    (void)model;
    (void)gravity_mps2;
    (void)rules;
    (void)section_station_m;
    (void)side;
    memset(out, 0, sizeof *out);
    return ta_fail(msg, msg_len, TA_ERR_NUMERIC, "the entry envelope (src/ride/) is not built in this checkout");
}
