/*
 * event.c - how a contact ends (ta_event): its name in JSON, CSV and the
 * terminal, and its words in the HTML and Markdown reports, in one table.
 */
#include "ta_sim.h"

static const struct {
    const char *name; /* machine-readable: "top_of_fillet" */
    const char *text; /* for a reader: "top of fillet" */
} EVENTS[] = {
    [TA_EVENT_TOP_OF_FILLET] = {"top_of_fillet", "top of fillet"},
    [TA_EVENT_CONTACT_LOST] = {"contact_lost", "contact lost"},
    [TA_EVENT_RETURNED_TO_FLOOR] = {"returned_to_floor", "back on the floor"},
    [TA_EVENT_END_OF_SURFACE] = {"end_of_profile", "end of the measured profile"},
};

static int known(ta_event e)
{
    return (unsigned)e < sizeof EVENTS / sizeof EVENTS[0] && EVENTS[e].name;
}

const char *ta_event_name(ta_event e) { return known(e) ? EVENTS[e].name : "unknown"; }
const char *ta_event_text(ta_event e) { return known(e) ? EVENTS[e].text : "unknown"; }
