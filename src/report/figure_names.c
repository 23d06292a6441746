/*
 * figure_names.c - which figures a report has and what their files are
 * called (ta_report.h): the section figures' kinds, the track figures'
 * kinds, and the file names the Markdown report links and the reports
 * directory owns.  Names only: the figures are doc_figures.c's,
 * speed_report.c's and ride_report.c's.
 */
#include <ctype.h>
#include <string.h>

#include "ta_report.h"

/* ------------------------------------------------------- kinds */

static const char *const KIND_NAME[TA_FIG_KIND_COUNT] = {"zenith", "force", "vspeed", "path", "profile"};
static const char *const TRACK_KIND_NAME[TA_TRACK_FIG_KIND_COUNT] = {"speed", "load", "plan", "walls", "entry"};

bool ta_fig_applies(const ta_section_figures *fig, ta_fig_kind kind)
{
    return fig && fig->available && (kind != TA_FIG_PROFILE || fig->has_profile);
}

const char *ta_fig_kind_name(ta_fig_kind k)
{
    return k < TA_FIG_KIND_COUNT ? KIND_NAME[k] : "unknown";
}

const char *ta_track_fig_kind_name(ta_track_fig_kind k)
{
    return (unsigned)k < TA_TRACK_FIG_KIND_COUNT ? TRACK_KIND_NAME[k] : "unknown";
}

bool ta_track_fig_applies(const ta_track_audit *a, ta_track_fig_kind k)
{
    if (k == TA_TRACK_FIG_SPEED || k == TA_TRACK_FIG_LOAD)
        return a->has_speed_prediction;
    return a->has_ride && (unsigned)k < TA_TRACK_FIG_KIND_COUNT;
}

/* ------------------------------------------------------- file names */

static size_t safe_copy(char *dst, size_t cap, const char *src, size_t max)
{
    size_t n = 0;
    for (; src && *src && n < max && n + 1 < cap; src++, n++) {
        unsigned char c = (unsigned char)*src;
        dst[n] = (isalnum(c) && c < 128) || c == '.' || c == '_' || c == '-' ? (char)c : '_';
    }
    if (n == 0 && cap > 1)
        dst[n++] = '_';
    dst[n] = '\0';
    return n;
}

int ta_figure_name_prefix(char *buf, size_t len, const char *base)
{
    char b[128];
    safe_copy(b, sizeof b, base, 100);
    /* a leading '.' would hide the file */
    if (b[0] == '.')
        b[0] = '_';
    int n = snprintf(buf, len, "%s-", b);
    return n < 0 || (size_t)n >= len ? -1 : 0;
}

int ta_figure_file_name(char *buf, size_t len, const char *base, size_t number, const char *section_id,
                        ta_fig_kind kind)
{
    char b[136], id[48];
    if (ta_figure_name_prefix(b, sizeof b, base) != 0)
        return -1;
    safe_copy(id, sizeof id, section_id, 40);
    /* no '-' in the id: the name then reads unambiguously from the right */
    for (char *p = id; *p; p++)
        if (*p == '-')
            *p = '_';
    int n = snprintf(buf, len, "%s%zu-%s-%s.svg", b, number, id, ta_fig_kind_name(kind));
    return n < 0 || (size_t)n >= len ? -1 : 0;
}

int ta_figure_name_rest(const char *rest, size_t len)
{
    size_t i = 0;
    while (i < len && rest[i] >= '0' && rest[i] <= '9')
        i++;
    if (i == 0 || i == len || rest[i] != '-')
        return 0;
    const char *last = NULL;
    for (size_t k = i + 1; k < len; k++)
        if (rest[k] == '-') {
            if (last)
                return 0; /* more than one '-' after N: another base's figure */
            last = rest + k;
        }
    if (!last)
        return 0;
    size_t kl = len - (size_t)(last + 1 - rest);
    for (int k = 0; k < TA_FIG_KIND_COUNT; k++)
        if (strlen(KIND_NAME[k]) == kl && strncmp(last + 1, KIND_NAME[k], kl) == 0)
            return 1;
    for (int k = 0; k < TA_TRACK_FIG_KIND_COUNT; k++)
        if (strlen(TRACK_KIND_NAME[k]) == kl && strncmp(last + 1, TRACK_KIND_NAME[k], kl) == 0)
            return 1;
    return 0;
}

int ta_track_figure_file_name(char *buf, size_t len, const char *base, size_t track_number, ta_track_fig_kind kind)
{
    char b[160];
    if (ta_figure_name_prefix(b, sizeof b, base) != 0)
        return -1;
    int n = snprintf(buf, len, "%s%zu-centreline-%s.svg", b, track_number, ta_track_fig_kind_name(kind));
    return n < 0 || (size_t)n >= len ? -1 : 0;
}
