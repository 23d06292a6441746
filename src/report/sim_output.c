/*
 * sim_output.c - writers for `simulate` and `sweep`.
 */
#include <math.h>

#include "facts.h"
#include "json.h"
#include "ta_profile.h"
#include "ta_report.h"
#include "ta_search.h"

#define RAD2DEG (180.0 / M_PI)

void ta_write_sim_json(FILE *out, const ta_sim_result *r, const char *indent)
{
    char in[64]; /* the members, one level in */
    snprintf(in, sizeof in, "%s  ", indent);
    const ta_fact f[] = {
        TA_FACT_S("event", ta_event_name(r->event)), TA_FACT_N("contact_time_s", r->contact_time_s),
        TA_FACT_N("release_latitude_rad", r->release_latitude_rad), TA_FACT_N("release_height_m", r->release_height_m),
        TA_FACT_N("launch_vertical_speed_mps", r->launch_vertical_speed_mps),
        TA_FACT_N("com_vertical_speed_mps", r->com_vertical_speed_mps), TA_FACT_N("zenith_height_m", r->zenith_height_m),
        TA_FACT_N("time_to_zenith_s", r->time_to_zenith_s), TA_FACT_N("distance_to_zenith_m", r->distance_to_zenith_m),
        TA_FACT_N("normal_force_entry_N", r->normal_force_entry_N),
        TA_FACT_N("normal_force_release_N", r->normal_force_release_N),
        TA_FACT_N("contact_path_length_m", r->contact_path_length_m), TA_FACT_N("release_speed_mps", r->release_speed_mps),
        TA_FACT_N("energy_drift_rel", r->energy_drift_rel), TA_FACT_I("landings", r->landings),
        TA_FACT_N("landing_energy_loss_j", r->landing_energy_loss_J),
        TA_FACT_S("method", r->reduced ? "level_floor_reduction" : "cvode"), TA_FACT_I("cvode_steps", r->steps),
    };
    ta_facts_json(out, f, TA_FACTS_N(f), in, ",\n", "\n");
}

/* x, or 0 when it would print as -0.0000 at 4 decimals (a root found within
 * roundoff of zero, an N = 0 release) */
static double z4(double x)
{
    return fabs(x) < 5e-5 ? 0.0 : x;
}

static void text_num(FILE *out, const char *label, double x, const char *unit)
{
    x = z4(x);
    if (isfinite(x))
        fprintf(out, "  %-32s %12.4f %s\n", label, x, unit);
    else
        fprintf(out, "  %-32s %12s %s\n", label, "n/a", unit);
}

void ta_write_sim_text(FILE *out, const ta_sim_input *in, const ta_sim_result *r)
{
    const ta_surface *s = &in->surface;
    fprintf(out, "fillet %s: turn radius %.3f m, fillet radius %.3f m, slope %.4f rad\n", s->name,
            s->turn_radius_m, s->fillet_radius_m, s->slope_rad);
    fprintf(out, "entry: %.3f m/s at %.4f deg; mass %.1f kg, friction %.3f, centre-of-mass fraction %.2f\n\n",
            in->speed_mps, in->entry_angle_rad * RAD2DEG, in->mass_kg, in->friction_coeff, in->com_fraction);
    fprintf(out, "  %-32s %12s\n", "contact ends by", ta_event_name(r->event));
    text_num(out, "contact time", r->contact_time_s, "s");
    text_num(out, "release latitude", r->release_latitude_rad * RAD2DEG, "deg");
    text_num(out, "release height above floor", r->release_height_m, "m");
    text_num(out, "vertical launch speed (runner)", r->launch_vertical_speed_mps, "m/s");
    text_num(out, "zenith height above floor", r->zenith_height_m, "m");
    text_num(out, "time to zenith", r->time_to_zenith_s, "s");
    text_num(out, "distance to zenith", r->distance_to_zenith_m, "m");
    /* on a measured profile the smoothing spline rounds the toe's curvature: its
     * value is not the normal force at first contact (the entry point's own
     * figure below is, from the points' toe curvature; issue 25) */
    text_num(out, s->shape == &ta_shape_swept ? "N just past O, smoothed curve" : "normal force at entry",
             r->normal_force_entry_N / 1000.0, "kN");
    text_num(out, "normal force at release", r->normal_force_release_N / 1000.0, "kN");
    text_num(out, "path length on the fillet", r->contact_path_length_m, "m");
    fprintf(out, "  %-32s %12.2e (relative)\n", "energy drift", r->energy_drift_rel);
    fprintf(out, "  %-32s %12d (re-contact after a release, doc/physics.md 8)\n", "landings", r->landings);
    text_num(out, "energy the landings took", r->landing_energy_loss_J, "J");
    if (r->reduced)
        fprintf(out, "  %-32s %s\n", "solved by", "the level-floor reduction (exact: doc/physics.md 4, 8)");
    else
        fprintf(out, "  %-32s CVODE, %ld steps\n", "solved by", r->steps);
}

void ta_write_samples_csv(FILE *out, const ta_sim_sample *s, size_t n)
{
    fputs("t_s,u_rad,v_rad,x_m,y_m,z_m,speed_mps,vertical_speed_mps,normal_force_N\n", out);
    for (size_t i = 0; i < n; i++)
        fprintf(out, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", s[i].t_s, s[i].u_rad, s[i].v_rad, s[i].x_m,
                s[i].y_m, s[i].z_m, s[i].speed_mps, s[i].vertical_speed_mps, s[i].normal_force_N);
}

void ta_write_sweep_json(FILE *out, const double *angles_deg, const ta_sim_result *rows, size_t n)
{
    fputs("[\n", out);
    for (size_t i = 0; i < n; i++) {
        ta_json_key_number(out, "  {\n    ", "angle_deg", angles_deg[i], ",\n");
        ta_write_sim_json(out, &rows[i], "  ");
        fputs(i + 1 < n ? "  },\n" : "  }\n", out);
    }
    fputs("]\n", out);
}

void ta_write_sweep_csv(FILE *out, const double *angles_deg, const ta_sim_result *rows, size_t n)
{
    fputs("angle_deg,event,contact_time_s,release_latitude_rad,launch_vertical_speed_mps,zenith_height_m,"
          "time_to_zenith_s,distance_to_zenith_m,normal_force_entry_N,normal_force_release_N,"
          "contact_path_length_m\n",
          out);
    for (size_t i = 0; i < n; i++) {
        const ta_sim_result *r = &rows[i];
        fprintf(out, "%.9g,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", angles_deg[i],
                ta_event_name(r->event), r->contact_time_s, r->release_latitude_rad, r->launch_vertical_speed_mps,
                r->zenith_height_m, r->time_to_zenith_s, r->distance_to_zenith_m, r->normal_force_entry_N,
                r->normal_force_release_N, r->contact_path_length_m);
    }
}

void ta_write_sweep_text(FILE *out, const ta_sim_input *in, const double *angles_deg,
                         const ta_sim_result *rows, size_t n)
{
    const ta_surface *s = &in->surface;
    fprintf(out, "sweep: turn radius %.3f m, fillet radius %.3f m, slope %.4f rad, speed %.3f m/s\n\n",
            s->turn_radius_m, s->fillet_radius_m, s->slope_rad, in->speed_mps);
    fprintf(out, "%9s  %-17s  %9s  %11s  %10s  %10s\n", "angle", "event", "contact", "release lat",
            "launch vz", "zenith h");
    fprintf(out, "%9s  %-17s  %9s  %11s  %10s  %10s\n", "deg", "", "s", "deg", "m/s", "m");
    for (size_t i = 0; i < n; i++) {
        const ta_sim_result *r = &rows[i];
        fprintf(out, "%9.4f  %-17s  %9.5f  %11.4f  %10.4f  %10.4f\n", angles_deg[i], ta_event_name(r->event),
                r->contact_time_s, z4(r->release_latitude_rad * RAD2DEG), z4(r->launch_vertical_speed_mps),
                z4(r->zenith_height_m));
    }
}

static void sens_value(FILE *out, const char *indent, const char *key, const ta_sens_value *v, int last)
{
    fprintf(out, "%s    \"%s\": ", indent, key);
    if (v->defined) {
        ta_json_key_number(out, "{", "value", v->value, "");
        fprintf(out, ", \"stable\": %s}", v->stable ? "true" : "false");
    } else {
        fputs("null", out);
    }
    fputs(last ? "\n" : ",\n", out);
}

/* Elasticities (dimensionless) under "zenith_elasticity" and
 * "critical_angle_elasticity"; a parameter given per unit (the slope, often 0)
 * gets a derivative instead, under "zenith_derivative" as NAME_m_per_UNIT and
 * "critical_angle_derivative" as NAME_deg_per_UNIT. */
static void sens_group(FILE *out, const ta_sensitivity *s, const char *indent, const ta_sens_value *v,
                       int per_unit, const char *of_unit)
{
    int last = -1;
    const char *unit;
    for (int p = 0; p < s->count; p++)
        if ((v == s->critical ? p != TA_SENS_ANGLE : 1) && !!ta_sens_per_unit(s, p, &unit) == per_unit)
            last = p;
    for (int p = 0; p <= last; p++) {
        if ((v == s->critical && p == TA_SENS_ANGLE) || !!ta_sens_per_unit(s, p, &unit) != per_unit)
            continue;
        char key[96];
        if (per_unit)
            snprintf(key, sizeof key, "%s_%s_per_%s", ta_sens_name(s, p), of_unit, unit);
        else
            snprintf(key, sizeof key, "%s", ta_sens_name(s, p));
        sens_value(out, indent, key, &v[p], p == last);
    }
}

void ta_write_sensitivity_json(FILE *out, const ta_sensitivity *s, const char *indent)
{
    char in[64]; /* the members, one level in */
    snprintf(in, sizeof in, "%s  ", indent);
    ta_json_key_number(out, in, "zenith_height_m", s->zenith_height_m, ",\n");
    ta_json_key_number(out, in, "critical_angle_deg", s->has_critical ? s->critical_angle_deg : NAN, ",\n");
    fprintf(out, "%s\"zenith_elasticity\": {\n", in);
    sens_group(out, s, indent, s->zenith, 0, "m");
    fprintf(out, "%s  },\n%s  \"zenith_derivative\": {\n", indent, indent);
    sens_group(out, s, indent, s->zenith, 1, "m");
    fprintf(out, "%s  },\n%s  \"critical_angle_elasticity\": {\n", indent, indent);
    sens_group(out, s, indent, s->critical, 0, "deg");
    fprintf(out, "%s  },\n%s  \"critical_angle_derivative\": {\n", indent, indent);
    sens_group(out, s, indent, s->critical, 1, "deg");
    fprintf(out, "%s  },\n%s  \"simulations\": %ld\n", indent, indent, s->simulations);
}

/* ------------------------------------------------- the physics commands */

void ta_write_simulate_json(FILE *out, double angle_deg, const ta_sim_result *r)
{
    ta_write_simulate_profile_json(out, angle_deg, r, NULL, NULL); /* no profile: no entry point block */
}

void ta_write_simulate_profile_json(FILE *out, double angle_deg, const ta_sim_result *r, const ta_profile *p,
                                    const ta_profile_entry_result *e)
{
    ta_json_key_number(out, "{\n  ", "angle_deg", angle_deg, ",\n");
    if (p) {
        ta_write_profile_entry_json(out, p, e, "  ");
        fputs(",\n", out);
    }
    ta_write_sim_json(out, r, "");
    fputs("}\n", out);
}

void ta_write_critical_json(FILE *out, const ta_critical *c, double wall_height_m, double max_deg)
{
    const ta_fact f[] = {
        TA_FACT_N("critical_angle_deg", c->found ? c->angle_deg : NAN),
        TA_FACT_N("zenith_height_at_critical_m", c->found ? c->zenith_height_m : NAN),
        TA_FACT_N("wall_height_m", wall_height_m), TA_FACT_N("searched_up_to_deg", max_deg),
        TA_FACT_I("simulations", c->simulations),
        TA_FACT_S("nlopt_result", c->nlopt_code ? ta_nlopt_result_name(c->nlopt_code) : "none"),
    };
    fputs("{\n", out);
    ta_facts_json(out, f, TA_FACTS_N(f), "  ", ",\n", "\n}\n");
}

void ta_write_critical_text(FILE *out, const ta_critical *c, double wall_height_m, double max_deg)
{
    if (c->found)
        fprintf(out, "critical entry angle: %.6f deg (zenith height %.4f m reaches the %.3f m wall; %ld simulations)\n",
                c->angle_deg, c->zenith_height_m, wall_height_m, c->simulations);
    else
        fprintf(out, "critical entry angle: none up to %g deg (the zenith stays below the %.3f m wall; %ld "
                     "simulations)\n",
                max_deg, wall_height_m, c->simulations);
}

/* "+0.1234", "+0.1234 (unstable)" or "n/a"; never "-0.0000" */
static void sens_text(const ta_sens_value *v, char *buf, size_t len)
{
    if (!v->defined) {
        snprintf(buf, len, "n/a");
        return;
    }
    double x = fabs(v->value) < 5e-5 ? 0.0 : v->value;
    snprintf(buf, len, "%+.4f%s", x, v->stable ? "" : " (unstable)");
}

void ta_write_sensitivity_text(FILE *out, const ta_sensitivity *s, double angle_deg, double wall_height_m)
{
    fprintf(out, "zenith height %.4f m at %.3f deg; critical angle ", s->zenith_height_m, angle_deg);
    if (s->has_critical)
        fprintf(out, "%.4f deg for a %.3f m wall\n\n", s->critical_angle_deg, wall_height_m);
    else
        fprintf(out, "none up to %.0f deg\n\n", TA_CRITICAL_MAX_DEG);
    fprintf(out, "  %-16s %18s %22s\n", "parameter", "elasticity of h_z", "of critical angle");
    char a[48], b[48];
    for (int p = 0; p < s->count; p++) {
        const char *unit;
        if (ta_sens_per_unit(s, p, &unit))
            continue; /* below: a derivative, not an elasticity */
        sens_text(&s->zenith[p], a, sizeof a);
        sens_text(&s->critical[p], b, sizeof b);
        fprintf(out, "  %-16s %18s %22s\n", ta_sens_name(s, p), a, p == TA_SENS_ANGLE ? "-" : b);
    }
    /* parameters often 0 (the slope): derivatives, not elasticities, each in its unit */
    for (int p = 0; p < s->count; p++) {
        const char *unit;
        if (!ta_sens_per_unit(s, p, &unit))
            continue;
        sens_text(&s->zenith[p], a, sizeof a);
        sens_text(&s->critical[p], b, sizeof b);
        fprintf(out, "\n  %s derivatives: dh_z/d%s %s m/%s, dgamma_c/d%s %s deg/%s", ta_sens_name(s, p),
               ta_sens_name(s, p), a, unit, ta_sens_name(s, p), b, unit);
    }
    fprintf(out, "\n\n(central differences, relative step 1e-3 checked against 5e-4; slope: absolute step)\n");
}
