/*
 * profile_output.c - a measured profile's fit as JSON and text (fit-profile).
 */
#include <math.h>

#include "../base/ta_text.h"
#include "facts.h"
#include "ta_report.h"

void ta_write_profile_fit_json(FILE *out, const ta_profile *p, const char *indent)
{
    char in[64], warn[512]; /* the members, one level in */
    snprintf(in, sizeof in, "%s  ", indent);
    const ta_profile_fit *f = ta_profile_get_fit(p);
    const ta_fact fit[] = {
        TA_FACT_N("fillet_radius_m", f->fillet_radius_m), TA_FACT_N("fillet_radius_stderr_m", f->fillet_radius_stderr_m),
        TA_FACT_N("floor_z_m", f->floor_z_m), TA_FACT_N("floor_cross_slope_rad", f->floor_cross_slope_rad),
        TA_FACT_N("wall_y_m", f->wall_y_m), TA_FACT_N("wall_lean_rad", f->wall_lean_rad),
        TA_FACT_N("rms_residual_m", f->rms_residual_m), TA_FACT_N("non_circularity", f->non_circularity),
        TA_FACT_I("n_points", f->n_points), TA_FACT_N("floor_z_stderr_m", f->stderr_floor_z_m),
        TA_FACT_N("floor_cross_slope_stderr_rad", f->stderr_floor_cross_slope_rad),
        TA_FACT_N("wall_y_stderr_m", f->stderr_wall_y_m), TA_FACT_N("wall_lean_stderr_rad", f->stderr_wall_lean_rad),
        TA_FACT_N("toe_y_m", f->toe_y_m), TA_FACT_N("toe_z_m", f->toe_z_m), /* the fitted circle's toe */
        /* O as simulated */
        TA_FACT_N("entry_point_station_m", ta_profile_entry_station_m(p)),
        TA_FACT_N("entry_point_y_m", ta_profile_entry_y(p)), TA_FACT_N("entry_point_z_m", ta_profile_entry_z(p)),
        TA_FACT_N("entry_point_band_m", ta_profile_entry_band_m(p)),
        TA_FACT_N("toe_curvature_per_m", ta_profile_toe_curvature(p)),
        TA_FACT_N("toe_curvature_stderr_per_m", ta_profile_toe_curvature_stderr(p)),
        TA_FACT_N("top_y_m", f->top_y_m), TA_FACT_N("top_z_m", f->top_z_m),
        TA_FACT_N("noise_estimate_m", ta_profile_noise_m(p)), TA_FACT_N("scatter_m", ta_profile_scatter_m(p)),
        TA_FACT_N("rounding_step_m", ta_profile_rounding_m(p)),
    }, frame[] = {
        TA_FACT_N("smoothing_lambda", ta_profile_smoothing(p)),
        /* the scanner frame (issue 25): the tilt its floor and wall lines show, and whether the points were
         * levelled by it; the warning about the points' units (null: none) */
        TA_FACT_N("frame_tilt_deg", ta_profile_frame_tilt_found_rad(p) * (180.0 / M_PI)),
        TA_FACT_B("frame_levelled", ta_profile_frame_tilt_rad(p) != 0.0),
        TA_FACT_S("unit_warning", ta_profile_unit_warning(p, warn, sizeof warn) ? warn : NULL),
    };
    ta_facts_json(out, fit, TA_FACTS_N(fit), in, ",\n", ",\n");
    /* the outliers left out (issue 25): their indices among the points as given, from 0 */
    fprintf(out, "%s  \"outliers_rejected\": [", indent);
    for (size_t k = 0; k < ta_profile_n_rejected(p); k++)
        fprintf(out, "%s%zu", k ? ", " : "", ta_profile_rejected_index(p, k));
    fputs("],\n", out);
    ta_facts_json(out, frame, TA_FACTS_N(frame), in, ",\n", "\n");
}

/* x, or 0 when it would print as -0.0000 at 4 decimals */
static double z4(double x)
{
    return fabs(x) < 5e-5 ? 0.0 : x;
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
    fprintf(out, "  %-34s (%.4f, %.4f) m\n", "toe of the fitted circle", z4(f->toe_y_m), z4(f->toe_z_m));
    fprintf(out, "  %-34s (%.4f, %.4f) m\n", "top of the fitted circle", z4(f->top_y_m), z4(f->top_z_m));
    fprintf(out, "  %-34s (%.4f, %.4f) m, station %.4f m +- %.4f m (the toe's band)\n",
            "entry point O (simulated)", z4(ta_profile_entry_y(p)), z4(ta_profile_entry_z(p)),
            ta_profile_entry_station_m(p),
            ta_profile_entry_band_m(p));
    fprintf(out, "  %-34s %10.4f 1/m +- %.4f 1/m (standard error; a conic fitted to the points' rise past O, or "
            "1 / r where the circle gives O)\n", "curvature at the toe", ta_profile_toe_curvature(p),
            ta_profile_toe_curvature_stderr(p));
    fprintf(out, "  %-34s %10.2g m (scatter %.2g m, rounding step %.2g m: sets the smoothing)\n",
            "survey noise estimated", ta_profile_noise_m(p), ta_profile_scatter_m(p), ta_profile_rounding_m(p));
    if (ta_profile_frame_tilt_rad(p) != 0.0)
        fprintf(out, "  %-34s %+10.3f deg (the floor and the wall turned alike; the points turned back about the "
                "origin)\n", "scanner frame tilt, levelled", ta_profile_frame_tilt_rad(p) * 57.29577951308232);
    double dy, dz;
    if (ta_profile_passes_offset(p, &dy, &dz))
        fprintf(out, "  %-34s (%+.4f, %+.4f) m, odd points from even (each pass moved half way)\n",
                "interleaved passes registered", dy, dz);
    char warn[512];
    if (ta_profile_unit_warning(p, warn, sizeof warn))
        fprintf(out, "  warning: %s\n", warn);
}

/* ------------------------------------------- the entry point in simulate */

void ta_write_profile_entry_text(FILE *out, const ta_profile *p, const ta_profile_entry_result *e)
{
    fprintf(out, "\nentry point O (where the profile leaves the floor; the entry angle is the heading there, from\n"
                 "the along-track direction towards the wall):\n");
    fprintf(out, "  %-32s %12.4f m along the curve from its first point, +- %.4f m (the toe's band)\n", "station of O",
            ta_profile_entry_station_m(p), ta_profile_entry_band_m(p));
    fprintf(out, "  %-32s %12.4f m\n", "y_O", z4(ta_profile_entry_y(p)));
    fprintf(out, "  %-32s %12.4f m\n", "z_O", z4(ta_profile_entry_z(p)));
    fprintf(out, "  %-32s %12.4f .. %.4f m (O at either end of its band)\n", "zenith height over the band",
            e->zenith_band_lo_m, e->zenith_band_hi_m);
    fprintf(out, "  %-32s %12.4f m per m of O along the curve (towards the wall)\n", "dh_z/dO", e->dhz_dO);
    const double kse = ta_profile_toe_curvature_stderr(p), nse = e->normal_force_first_stderr_N;
    fprintf(out, "  %-32s %12.4f kN +- %.4f kN (two standard errors; m (w^2 kappa + g), kappa %.3f +- %.3f 1/m at "
            "the toe; the spline's is rounded)\n", "normal force at first contact", e->normal_force_first_N / 1000.0,
            2.0 * nse / 1000.0, ta_profile_toe_curvature(p), 2.0 * kse);
    /* a figure the survey does not pin is said to be one (issue 25 item 6) */
    if (!(2.0 * nse <= TA_PROFILE_TOE_FORCE_REL * e->normal_force_first_N))
        fprintf(out, "  warning: the survey does not pin the toe's curvature: the normal force at first contact is "
                "uncertain by more than %.0f %% (%s); survey the toe more densely or more precisely\n",
                100.0 * TA_PROFILE_TOE_FORCE_REL, isfinite(nse) ? "two standard errors" : "no standard error");
    char warn[512];
    if (ta_profile_unit_warning(p, warn, sizeof warn))
        fprintf(out, "  warning: %s\n", warn);
}

void ta_write_profile_entry_json(FILE *out, const ta_profile *p, const ta_profile_entry_result *e,
                                 const char *indent)
{
    char in[64]; /* the members, one level in */
    snprintf(in, sizeof in, "%s  ", indent);
    const ta_fact f[] = {
        TA_FACT_N("station_m", ta_profile_entry_station_m(p)), TA_FACT_N("y_m", ta_profile_entry_y(p)),
        TA_FACT_N("z_m", ta_profile_entry_z(p)), TA_FACT_N("band_m", ta_profile_entry_band_m(p)),
        TA_FACT_N("zenith_height_band_lo_m", e->zenith_band_lo_m),
        TA_FACT_N("zenith_height_band_hi_m", e->zenith_band_hi_m), TA_FACT_N("dzenith_height_dO", e->dhz_dO),
        TA_FACT_N("toe_curvature_per_m", ta_profile_toe_curvature(p)),
        TA_FACT_N("toe_curvature_stderr_per_m", ta_profile_toe_curvature_stderr(p)),
        TA_FACT_N("normal_force_first_contact_N", e->normal_force_first_N),
        TA_FACT_N("normal_force_first_contact_stderr_N", e->normal_force_first_stderr_N),
    };
    fprintf(out, "%s\"entry_point\": {\n", indent);
    ta_facts_json(out, f, TA_FACTS_N(f), in, ",\n", "\n");
    fprintf(out, "%s}", indent);
}
