/*
 * profile_output.c - a measured profile's fit as JSON and text (fit-profile).
 */
#include "ta_report.h"
#include "ta_text.h"

static void num(FILE *out, const char *indent, const char *key, double x, int last)
{
    fprintf(out, "%s  \"%s\": ", indent, key);
    ta_json_number(out, x);
    fputs(last ? "\n" : ",\n", out);
}

void ta_write_profile_fit_json(FILE *out, const ta_profile *p, const char *indent)
{
    const ta_profile_fit *f = ta_profile_get_fit(p);
    num(out, indent, "fillet_radius_m", f->fillet_radius_m, 0);
    num(out, indent, "fillet_radius_stderr_m", f->fillet_radius_stderr_m, 0);
    num(out, indent, "floor_z_m", f->floor_z_m, 0);
    num(out, indent, "floor_cross_slope_rad", f->floor_cross_slope_rad, 0);
    num(out, indent, "wall_y_m", f->wall_y_m, 0);
    num(out, indent, "wall_lean_rad", f->wall_lean_rad, 0);
    num(out, indent, "rms_residual_m", f->rms_residual_m, 0);
    num(out, indent, "non_circularity", f->non_circularity, 0);
    fprintf(out, "%s  \"n_points\": %zu,\n", indent, f->n_points);
    num(out, indent, "floor_z_stderr_m", f->stderr_floor_z_m, 0);
    num(out, indent, "floor_cross_slope_stderr_rad", f->stderr_floor_cross_slope_rad, 0);
    num(out, indent, "wall_y_stderr_m", f->stderr_wall_y_m, 0);
    num(out, indent, "wall_lean_stderr_rad", f->stderr_wall_lean_rad, 0);
    num(out, indent, "toe_y_m", f->toe_y_m, 0);
    num(out, indent, "toe_z_m", f->toe_z_m, 0);
    num(out, indent, "top_y_m", f->top_y_m, 0);
    num(out, indent, "top_z_m", f->top_z_m, 0);
    num(out, indent, "noise_estimate_m", ta_profile_noise_m(p), 0);
    num(out, indent, "smoothing_lambda", ta_profile_smoothing(p), 1);
}

void ta_write_profile_fit_text(FILE *out, const ta_profile *p, const char *name)
{
    const ta_profile_fit *f = ta_profile_get_fit(p);
    fputs("profile ", out);
    ta_text_write(out, name); /* a file name: escaped for the terminal */
    fprintf(out, ": %zu points\n\n", f->n_points);
    fprintf(out, "  %-34s %10.4f m  +- %.4f m (standard error)\n", "fillet radius", f->fillet_radius_m,
            f->fillet_radius_stderr_m);
    fprintf(out, "  %-34s %10.4f m  +- %.4f m\n", "floor level (at the corner)", f->floor_z_m, f->stderr_floor_z_m);
    fprintf(out, "  %-34s %10.4f rad +- %.4f rad\n", "floor cross slope (up to the wall)", f->floor_cross_slope_rad,
            f->stderr_floor_cross_slope_rad);
    fprintf(out, "  %-34s %10.4f m  +- %.4f m\n", "wall face y (at the corner)", f->wall_y_m, f->stderr_wall_y_m);
    fprintf(out, "  %-34s %10.4f rad +- %.4f rad\n", "wall lean (top away from track)", f->wall_lean_rad,
            f->stderr_wall_lean_rad);
    fprintf(out, "  %-34s %10.4f m\n", "RMS residual", f->rms_residual_m);
    fprintf(out, "  %-34s %10.4f (largest distance of the smooth curve from the circle / r)\n", "non-circularity",
            f->non_circularity);
    fprintf(out, "  %-34s (%.4f, %.4f) m\n", "toe of the fillet (entry point O)", f->toe_y_m, f->toe_z_m);
    fprintf(out, "  %-34s (%.4f, %.4f) m\n", "top of the fillet", f->top_y_m, f->top_z_m);
    fprintf(out, "  %-34s %10.4f m (smoothing of the curve simulated)\n", "survey noise estimated",
            ta_profile_noise_m(p));
}
