/*
 * doc_common.c - the words the HTML and Markdown reports share: figure
 * captions, parameter vectors in text, and the flags' advice.  The figures
 * themselves are doc_figures.c's, their names figure_names.c's.
 */
#include <string.h>

#include "doc_common.h"

const char *ta_doc_figure_caption(ta_fig_kind kind)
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

const char *ta_doc_params_text(char *buf, size_t len, const ta_shape *shape, const double *geom, bool all_units)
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

void ta_doc_flag_advice(FILE *out, const ta_finding *f, const ta_section_figures *fig, ta_flag flag,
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
