/*
 * doc_common.c - the words and file names the HTML and Markdown reports
 * share: figure kinds and captions, parameter vectors in text, figure file
 * names, and the flags' advice.  The figures themselves are doc_figures.c's.
 */
#include <ctype.h>
#include <string.h>

#include "doc_common.h"

static const char *const KIND_NAME[TA_FIG_KIND_COUNT] = {"zenith", "force", "vspeed", "path", "profile"};

bool ta_fig_applies(const ta_section_figures *fig, ta_fig_kind kind)
{
    return fig && fig->available && (kind != TA_FIG_PROFILE || fig->has_profile);
}

const char *ta_fig_kind_name(ta_fig_kind k)
{
    return k < TA_FIG_KIND_COUNT ? KIND_NAME[k] : "unknown";
}

const char *doc_figure_caption(ta_fig_kind kind)
{
    switch (kind) {
    case TA_FIG_ZENITH:
        return "Zenith height of the flight against the entry angle, with the exit wall, the rules' entry-angle "
               "envelope and the critical angle (cf. the paper's Fig. 6c).";
    case TA_FIG_FORCE:
        return "Normal force of the ice on the runner during the contact at the envelope's worst angle "
               "(cf. the paper's Fig. 4).";
    case TA_FIG_VSPEED:
        return "Speed off the floor during the same contact (the vertical speed on a level floor); its value at "
               "release sets the flight (cf. the paper's Fig. 4).";
    case TA_FIG_PATH:
        return "Path up the fillet in the same contact: height above the floor and distance across from the "
               "fillet's toe, against distance along the track (a projection of the paper's Fig. 5).";
    case TA_FIG_PROFILE:
        return "The measured cross-section: the surveyed points, the smooth curve the runner was simulated on "
               "(a smoothing spline), the fitted floor line, circle and wall line, and where the runner left the "
               "ice at the envelope's worst angle.";
    case TA_FIG_KIND_COUNT: break;
    }
    return "";
}

const char *doc_params_text(char *buf, size_t len, const ta_shape *shape, const double *geom, bool all_units)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; shape && i < shape->n_params && used < len; i++) {
        const ta_shape_param *p = &shape->params[i];
        bool unit = all_units || strcmp(p->unit, "m") == 0;
        int k = snprintf(buf + used, len - used, "%s%s %.*f%s%s", i ? ", " : "", p->symbol, p->decimals, geom[i],
                         unit ? " " : "", unit ? p->unit : "");
        if (k < 0)
            break;
        used += (size_t)k;
    }
    return buf;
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
    for (int k = 0; k < TA_TRACK_FIG_KIND_COUNT; k++) {
        const char *name = ta_track_fig_kind_name((ta_track_fig_kind)k);
        if (strlen(name) == kl && strncmp(last + 1, name, kl) == 0)
            return 1;
    }
    return 0;
}

void doc_flag_advice(FILE *out, const ta_finding *f, const ta_section_figures *fig, ta_flag flag,
                     const char *strong, const char *end_strong)
{
    (void)fig; /* the finding carries the requirement over the tolerances */
    fputs(ta_flag_advice(flag), out);
    if (flag == TA_FLAG_NOT_CONTAINED) {
        fprintf(out, ". Required exit wall: %s%.2f m%s%s (now %.2f m", strong, f->required_wall_height_m, end_strong,
                f->worst_case.computed ? " over the tolerances" : "", f->exit_wall_height_m);
        if (f->worst_case.computed)
            fprintf(out, "; at the nominal values alone %.2f m", f->nominal_required_wall_height_m);
        fputc(')', out);
    }
    if (flag == TA_FLAG_FAILS_WITHIN_TOLERANCE)
        fprintf(out, ". Worst case: h_z %.3f m at %.2f deg and %.2f m/s against a %.2f m wall (margin %+.3f m)",
                f->worst_case.zenith_height_m, f->worst_case.at.angle_deg, f->worst_case.at.speed_mps,
                f->worst_case.at.exit_wall_height_m, f->worst_case.margin_m);
    if (flag == TA_FLAG_PARTICLE_UPPER_BOUND)
        fprintf(out, " (r = %.3f m%s, below %.2f m)", f->section->fillet_radius_m,
                f->section->profile ? ", fitted" : "", TA_PARTICLE_MIN_RADIUS_M);
    if (flag == TA_FLAG_SQUARE_CORNER && !(f->flags & TA_FLAG_NOT_REACHED))
        fprintf(out, " (%.1f m/s, equivalent to a %.2f m fall)", f->lateral_impact_speed_mps, f->impact_fall_height_m);
    if (flag == TA_FLAG_NOT_REACHED)
        fprintf(out, " (basis: %d rides of the envelope box, none touching the %s wall within the contact window of "
                     "station %.1f m)", f->entry.rides, ta_side_name(f->entry_side), f->section->station_m);
    if (flag == TA_FLAG_SQUARE_CORNER && f->section->fillet_radius_m > 0.0)
        fprintf(out, "; its %s rounding of r = %.3f m is within the rules' square-corner radius, so no fillet",
                f->section->profile ? "measured" : "declared", f->section->fillet_radius_m);
    fputc('.', out);
}
