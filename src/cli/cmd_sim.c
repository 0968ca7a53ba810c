/* SPDX-License-Identifier: Apache-2.0 */
/* wrc sim: the two-axle vehicle in the loop, libwrc called every step for its 4 contacts. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../sim/run.h"
#include "cli.h"
#include "../plot/plot.h"

static void help(void)
{
    printf(
        "usage: wrc sim [--track curve|straight] [--irregularity none|low|high] [options]\n\n"
        "A two-axle vehicle unit (two wheelsets on primary springs to a frame, Manchester\n"
        "benchmark bogie, the car body quasi-static) runs on the track; every RK4 stage looks\n"
        "up each wheel's contact points on the real profiles (one or two: tread and flange,\n"
        "the load shared by the elastic approach) and calls libwrc once for the 4 to 8\n"
        "contacts (Hertz from the loads and curvatures, creepages from the wheelset states\n"
        "with the curving term, FASTSIM forces fed back). Prints the geometry's and the\n"
        "contact laws' latency, the real-time factor, Y/Q against Nadal's limit, dQ/Q, the\n"
        "flange-contact time and whether the vehicle derailed (then exit 1); docs/vehicle.md.\n\n"
        "track:\n"
        "  --track curve           straight, clothoid transition, then the curve (default)\n"
        "  --radius R              curve radius [m] (1200)\n"
        "  --cant H                cant [m] over 1.5 m (0.15)\n"
        "  --straight L --transition L   lengths [m] (30, 100)\n"
        "  --track straight --irregularity low|high   ERRI alignment, seeded (--seed N)\n"
        "vehicle and run:\n"
        "  --speed V               [m/s] (34.3: the curve's equilibrium speed)\n"
        "  --duration T --step DT  [s] (10, 0.001); T must hold at least one step\n"
        "  --budget B              per-step latency budget of the contact laws [s] (the step)\n"
        "geometry (default: S1002 wheels on UIC60 rails, Manchester benchmark set-up):\n"
        "  --wheel FILE --rail FILE   profiles as in wrc geometry (CSV in mm, or SIMPACK)\n"
        "  --gauge G               track gauge at 14 mm below the top of rail [m] (1.435)\n"
        "  --back-to-back B        flange-back spacing [m] (1.360)\n"
        "  --flange-back-y Y       the flange back in the wheel profile's y [m] (-0.070)\n"
        "  --radius0 R0            nominal rolling radius, at the wheel profile's z = 0 (0.46)\n"
        "  --conicity L            instead: the circular-arc cone model of this conicity\n"
        "                          (and the flange spring), e.g. 0.2\n"
        "  --geometry FILE         instead: CSV y,delta_r,delta_angle (r_L - r_R, delta_L -\n"
        "                          delta_R against the lateral shift) on the cone model\n"
        "  --friction F            (0.3)\n"
        "  --y0 Y                  initial lateral shift of both wheelsets [m] (0)\n"
        "contact laws: --backend --theory --grid --bound --precision --hertz --form --threads\n"
        "                          --device as in wrc solve\n"
        "output:\n"
        "  --out DIR               trace.csv, forces.svg, summary.json (the trace is buffered\n"
        "                          and its write time reported apart from the real-time factor)\n"
        "  --quiet                 no progress lines\n");
}

typedef struct sim_args {
    int curve, irregularity, quiet;
    double radius, cant, straight, transition, speed, duration, step, conicity, y0, budget;
    unsigned long seed;
    const char *out, *geometry;
    sim_profile_setup profiles;
} sim_args;

/* sim's own flags, then the contact-law ones; values are checked against their ranges.
 * --help prints the help and exits. */
static int parse(int argc, char **argv, sim_args *s, cli_contact_args *a)
{
    static const char *const tracks[] = {"straight", "curve", NULL};
    static const char *const levels[] = {"none", "low", "high", NULL};
    int seed = (int)s->seed;
    const cli_flag own[] = {
        {.name = "--quiet", .kind = CLI_SWITCH, .dst = &s->quiet},
        {.name = "--track", .kind = CLI_CHOICE, .dst = &s->curve, .choices = tracks},
        {.name = "--irregularity", .kind = CLI_CHOICE, .dst = &s->irregularity, .choices = levels},
        {.name = "--out", .kind = CLI_TEXT, .dst = &s->out},
        {.name = "--geometry", .kind = CLI_TEXT, .dst = &s->geometry},
        {.name = "--seed", .kind = CLI_INT, .dst = &seed, .lo = 0, .hi = 2147483647},
        {.name = "--radius", .kind = CLI_REAL, .dst = &s->radius, .sign = CLI_POSITIVE},
        {.name = "--cant", .kind = CLI_REAL, .dst = &s->cant, .sign = CLI_NONNEGATIVE},
        {.name = "--straight", .kind = CLI_REAL, .dst = &s->straight, .sign = CLI_NONNEGATIVE},
        {.name = "--transition", .kind = CLI_REAL, .dst = &s->transition, .sign = CLI_NONNEGATIVE},
        {.name = "--speed", .kind = CLI_REAL, .dst = &s->speed, .sign = CLI_POSITIVE},
        {.name = "--duration", .kind = CLI_REAL, .dst = &s->duration, .sign = CLI_POSITIVE},
        {.name = "--step", .kind = CLI_REAL, .dst = &s->step, .sign = CLI_POSITIVE, .lo = 0,
         .hi = 0.1},
        {.name = "--conicity", .kind = CLI_REAL, .dst = &s->conicity, .sign = CLI_POSITIVE},
        {.name = "--y0", .kind = CLI_REAL, .dst = &s->y0},
        {.name = "--budget", .kind = CLI_REAL, .dst = &s->budget, .sign = CLI_NONNEGATIVE},
        {.name = "--wheel", .kind = CLI_TEXT, .dst = &s->profiles.wheel_file},
        {.name = "--rail", .kind = CLI_TEXT, .dst = &s->profiles.rail_file},
        {.name = "--gauge", .kind = CLI_REAL, .dst = &s->profiles.gauge, .sign = CLI_POSITIVE},
        {.name = "--back-to-back", .kind = CLI_REAL, .dst = &s->profiles.back_to_back,
         .sign = CLI_POSITIVE},
        {.name = "--flange-back-y", .kind = CLI_REAL, .dst = &s->profiles.flange_back_y},
        {.name = "--radius0", .kind = CLI_REAL, .dst = &s->profiles.nominal_radius,
         .sign = CLI_POSITIVE},
    };
    cli_flag flags[40];
    size_t n = 0;
    cli_flags_append(flags, &n, 40, own, sizeof own / sizeof own[0]);
    cli_contact_flags(a, CLI_FRICTION | CLI_GRID | CLI_THEORY | CLI_HERTZ | CLI_BACKEND, flags,
                      &n, 40);
    int r = cli_parse("sim", argc, argv, flags, n, NULL);
    if (r == CLI_HELP) {
        help();
        exit(CLI_OK);
    }
    if (r)
        return 0;
    if (!cli_contact_finish("sim", a))
        return 0;
    s->seed = (unsigned long)seed;
    const sim_profile_setup *p = &s->profiles;
    int profile_flags = p->wheel_file || p->rail_file || p->gauge > 0 || p->back_to_back > 0 ||
                        p->flange_back_y != 0 || p->nominal_radius > 0;
    if (profile_flags && (s->conicity > 0 || s->geometry)) {
        fprintf(stderr, "wrc sim: the profile flags (--wheel, --rail, --gauge, --back-to-back, "
                        "--flange-back-y, --radius0) and --conicity / --geometry exclude each other\n");
        return 0;
    }
    if (s->duration / s->step > 1e8 || s->duration < s->step) {
        fprintf(stderr, "wrc sim: --duration %g with --step %g: from one to 1e8 steps\n",
                s->duration, s->step);
        return 0;
    }
    return 1;
}

static int write_trace_header(FILE *f)
{
    fprintf(f, "t,s,y1,psi1,y2,psi2,yf,psif");
    for (int k = 0; k < 4; k++)
        fprintf(f, ",c%d_N,c%d_a,c%d_b,c%d_xi,c%d_eta,c%d_phi,c%d_f,c%d_Fx,c%d_Fy,c%d_Mz", k, k,
                k, k, k, k, k, k, k, k);
    return fprintf(f, "\n") > 0;
}

/* The run's buffered trace rows (sim_trace_fn). */
static int write_trace_rows(void *ctx, const sim_trace_row *rows, size_t n)
{
    FILE *f = ctx;
    for (size_t i = 0; i < n; i++) {
        const sim_trace_row *r = &rows[i];
        fprintf(f, "%.4f,%.4f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e", r->x.t, r->x.s, r->x.q[0], r->x.q[1],
                r->x.q[2], r->x.q[3], r->x.q[4], r->x.q[5]);
        for (int k = 0; k < 4; k++)
            fprintf(f, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.4g,%.9g,%.9g,%.9g", r->load[k], r->a[k],
                    r->b[k], r->xi[k], r->eta[k], r->phi[k], r->friction[k], r->fx[k], r->fy[k],
                    r->mz[k]);
        fprintf(f, "\n");
    }
    return !ferror(f);
}

/* forces.svg: the leading wheelset's creep forces (the paper's Fig. 17), with the track's
 * sections (straight, transition, curve) marked as bands. */
static int plot_forces(const char *path, const sim_summary *out)
{
    const sim_series *s = &out->series;
    static const char *const titles[2] = {"Leading wheelset: longitudinal creep force Fx",
                                          "Leading wheelset: lateral creep force Fy"};
    static const char *const ylabels[2] = {"Fx [N]", "Fy [N]"};
    double *const *forces[2] = {s->fx, s->fy};
    static plot p; /* large; one figure at a time */
    plot_init(&p);
    for (int k = 0; k < 2; k++) {
        plot_panel_add(&p, titles[k], "time [s]", ylabels[k]);
        plot_series(&p, "left wheel", s->t, forces[k][0], s->n);
        plot_series(&p, "right wheel", s->t, forces[k][1], s->n);
        if (s->section_time[1] > 0) {
            plot_band(&p, s->section_time[0], s->section_time[1], "transition");
            plot_marker(&p, s->section_time[1], "curve");
        }
    }
    return plot_write(&p, path);
}

/* The geometry, and the costs of the geometry and of the contact laws by batch size. */
static void print_geometry(const sim_args *s, const sim_summary *o)
{
    if (o->profiles)
        printf("%-34s %s on %s, table built in %.3f s (before the loop); equivalent conicity "
               "%.4f at 3 mm, flange contact from %.3f mm\n",
               "geometry", s->profiles.wheel_file ? s->profiles.wheel_file : "S1002",
               s->profiles.rail_file ? s->profiles.rail_file : "UIC60", o->table_seconds,
               o->equivalent_conicity, 1e3 * o->flange_shift);
    else
        printf("%-34s %s\n", "geometry", s->geometry ? s->geometry : "circular-arc cone model");
    printf("%-34s %.2f us median, %.2f us p99.9\n", "contact geometry per step",
           o->geometry_median * 1e6, o->geometry_p999 * 1e6);
    printf("%-34s %zu steps with 4: %.2f us median, %.2f us p99.9\n", "contact laws by batch size",
           o->steps_main, o->latency_main_median * 1e6, o->latency_main_p999 * 1e6);
    if (o->steps_more)
        printf("%-34s %zu steps with 5 to %d: %.2f us median, %.2f us p99.9\n", "", o->steps_more,
               o->max_batch, o->latency_more_median * 1e6, o->latency_more_p999 * 1e6);
}

static void print_summary(const sim_args *s, const sim_summary *o)
{
    if (o->slender_contacts)
        fprintf(stderr, "wrc sim: note: %zu contact evaluations had a/b beyond Kalker's table "
                        "(flange points); passed at a/b = 10 with the same area (docs/vehicle.md)\n",
                o->slender_contacts);
    printf("\n%-34s %s\n", "backend", o->backend);
    print_geometry(s, o);
    printf("%-34s %zu x %d substeps x 4 stages x 4 to %d contacts\n", "contact-law calls",
           o->steps, o->substeps, o->max_batch);
    printf("%-34s %.2f us median, %.2f us p99, %.2f us p99.9, %.2f us max\n",
           "contact laws per step", o->latency_median * 1e6, o->latency_p99 * 1e6,
           o->latency_p999 * 1e6, o->latency_max * 1e6);
    printf("%-34s %zu of %zu steps over the %g ms budget (max %.1f %% of it)\n", "", o->steps_over_budget,
           o->steps, o->budget * 1e3, 100 * o->latency_max / o->budget);
    printf("%-34s %.1f x (%.2f s simulated in %.3f s, trace I/O %.3f s apart)\n", "real-time factor",
           o->real_time_factor, (double)o->steps * s->step, o->loop_seconds, o->trace_seconds);
    const sim_contacts *cs = &o->final_contacts;
    double fx[2] = {0, 0}, fy[2] = {0, 0}; /* per leading wheel, over its points */
    for (int k = 0; k < cs->n; k++)
        if (cs->wheel[k] < 2) {
            fx[cs->wheel[k]] += cs->r[k].fx;
            fy[cs->wheel[k]] += cs->r[k].fy;
        }
    printf("%-34s %+.3f mrad, trailing %+.3f mrad\n", "leading angle of attack (end)",
           1e3 * o->final_state.q[1], 1e3 * o->final_state.q[3]);
    printf("%-34s L %+.0f / %+.0f N, R %+.0f / %+.0f N (%d + %d points)\n",
           "leading creep forces Fx / Fy (end)", fx[0], fy[0], fx[1], fy[1], cs->points[0],
           cs->points[1]);
    printf("%-34s %.3f mm (flange contact %.3f s leading, %.3f s trailing)\n",
           "max lateral shift on the track", 1e3 * o->ind.max_shift, o->ind.flange_time[0],
           o->ind.flange_time[1]);
    printf("%-34s %.3f %.3f %.3f %.3f (Nadal limit %.3f)\n", "max Y/Q 1L 1R 2L 2R",
           o->ind.max_y_over_q[0], o->ind.max_y_over_q[1], o->ind.max_y_over_q[2],
           o->ind.max_y_over_q[3], o->nadal_limit);
    printf("%-34s", "max Y/Q, 2 m sliding mean");
    for (int k = 0; k < 4; k++)
        printf(" %.3f", o->ind.y_over_q_2m[k].max); /* nan: the run was shorter than 2 m */
    printf(o->nadal_exceeded_2m ? " (above Nadal's limit)\n" : "\n");
    printf("%-34s %.3f\n", "max wheel unloading dQ/Q", o->ind.max_unloading);
    printf("%-34s %.4f\n", "max |F| / (f N)", o->ind.max_force_ratio);
    printf("%-34s %s\n", "derailment", o->derailment ? "YES" : "no");
    if (o->derailment)
        fprintf(stderr, "wrc sim: WARNING: derailment: %s%s%s\n",
                o->nadal_exceeded ? "Y/Q above the Nadal limit" : "",
                o->nadal_exceeded && o->flange_passed ? "; " : "",
                o->flange_passed ? "the lateral shift passed the flange" : "");
}

static int write_json(const char *path, const sim_args *s, const cli_contact_args *a,
                      const sim_summary *o)
{
    FILE *j = fopen(path, "w");
    if (!j)
        return 0;
    fprintf(j,
            "{\"track\": \"%s\", \"irregularity\": \"%s\", \"speed\": %g, \"duration\": %g, "
            "\"step\": %g, \"steps\": %zu, \"substeps\": %d, \"integrator\": \"rk4\", "
            "\"backend\": \"%s\", \"device\": ",
            s->curve ? "curve" : "straight", sim_irregularity_name((sim_irregularity)s->irregularity),
            s->speed, s->duration, s->step, o->steps, o->substeps, o->backend);
    cli_json_string(j, o->device);
    fprintf(j,
            ", \"grid\": [%d, %d], \"contact_law_latency_s\": {\"median\": %.4e, \"p99\": %.4e, "
            "\"p99.9\": %.4e, \"max\": %.4e}, \"budget_s\": %g, \"steps_over_budget\": %zu, "
            "\"loop_s\": %.4f, \"trace_write_s\": %.4f, \"real_time_factor\": %.3f, "
            "\"max_lateral_shift_m\": %.4e, \"flange_contact_s\": [%.4f, %.4f], "
            "\"max_y_over_q\": [%.4f, %.4f, %.4f, %.4f], \"nadal_limit\": %.4f, "
            "\"max_unloading\": %.4f, \"max_force_over_friction_limit\": %.6f, "
            "\"flange_passed_shift_m\": %.4e, \"nadal_exceeded\": %s, \"flange_passed\": %s, "
            "\"left_track\": %s, \"derailment\": %s, \"end\": {\"psi1_rad\": %.4e, "
            "\"psi2_rad\": %.4e, \"y1_m\": %.4e, \"y2_m\": %.4e, \"leading_fx_N\": [%.1f, %.1f], "
            "\"leading_fy_N\": [%.1f, %.1f]}, ",
            a->options.grid_x, a->options.grid_y, o->latency_median, o->latency_p99,
            o->latency_p999, o->latency_max, o->budget, o->steps_over_budget, o->loop_seconds,
            o->trace_seconds, o->real_time_factor, o->ind.max_shift, o->ind.flange_time[0],
            o->ind.flange_time[1], o->ind.max_y_over_q[0], o->ind.max_y_over_q[1],
            o->ind.max_y_over_q[2], o->ind.max_y_over_q[3], o->nadal_limit, o->ind.max_unloading,
            o->ind.max_force_ratio, o->flange_passed_shift, o->nadal_exceeded ? "true" : "false",
            o->flange_passed ? "true" : "false", o->left_track ? "true" : "false",
            o->derailment ? "true" : "false", o->final_state.q[1], o->final_state.q[3],
            o->final_state.q[0], o->final_state.q[2], o->final_contacts.r[0].fx,
            o->final_contacts.r[1].fx, o->final_contacts.r[0].fy, o->final_contacts.r[1].fy);
    fprintf(j, "\"max_y_over_q_2m\": ["); /* null: no whole 2 m run, or a lifted wheel */
    for (int k = 0; k < 4; k++) {
        double v = o->ind.y_over_q_2m[k].max;
        fprintf(j, isfinite(v) ? "%s%.4f" : "%snull", k ? ", " : "", v);
    }
    fprintf(j, "], \"nadal_exceeded_2m\": %s, ", o->nadal_exceeded_2m ? "true" : "false");
    fprintf(j,
            "\"geometry\": \"%s\", \"table_build_s\": %.4f, \"equivalent_conicity_3mm\": %.4f, "
            "\"flange_contact_shift_m\": %.4e, \"geometry_latency_s\": {\"median\": %.4e, "
            "\"p99.9\": %.4e}, \"contact_law_latency_by_batch_s\": {\"4\": {\"steps\": %zu, "
            "\"median\": %.4e, \"p99.9\": %.4e}, \"more\": {\"steps\": %zu, \"median\": %.4e, "
            "\"p99.9\": %.4e}}, \"max_batch\": %d, \"slender_contacts\": %zu}\n",
            o->profiles ? "profiles" : "cone", o->table_seconds,
            isnan(o->equivalent_conicity) ? 0.0 : o->equivalent_conicity,
            isnan(o->flange_shift) ? 0.0 : o->flange_shift, o->geometry_median, o->geometry_p999,
            o->steps_main, o->steps_main ? o->latency_main_median : 0.0,
            o->steps_main ? o->latency_main_p999 : 0.0, o->steps_more,
            o->steps_more ? o->latency_more_median : 0.0, o->steps_more ? o->latency_more_p999 : 0.0,
            o->max_batch, o->slender_contacts);
    return fclose(j) == 0;
}

static void config_from_args(const sim_args *s, const cli_contact_args *a, sim_config *c)
{
    sim_config_default(c);
    c->curve = s->curve;
    c->radius = s->radius;
    c->cant = s->cant;
    c->straight = s->straight;
    c->transition = s->transition;
    c->irregularity = (sim_irregularity)s->irregularity;
    c->seed = s->seed;
    c->speed = s->speed;
    c->duration = s->duration;
    c->step = s->step;
    c->budget = s->budget;
    c->y0 = s->y0;
    c->conicity = s->geometry && !(s->conicity > 0) ? 0.2 : s->conicity; /* a table: the cone's */
    c->profiles = s->profiles;
    c->friction = a->have_friction ? a->contact.friction : 0.0;
    c->options = a->options;
    c->keep_series = s->out != NULL;
}

/* The outputs of --out: forces.svg and summary.json (the trace is written during the run). */
static int write_outputs(const sim_args *s, const cli_contact_args *a, const sim_summary *o)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/forces.svg", s->out);
    if (!plot_forces(path, o)) {
        fprintf(stderr, "wrc sim: cannot write '%s'\n", path);
        return 0;
    }
    printf("%-34s %s\n", "plot", path);
    snprintf(path, sizeof path, "%s/summary.json", s->out);
    if (!write_json(path, s, a, o)) {
        fprintf(stderr, "wrc sim: cannot write '%s'\n", path);
        return 0;
    }
    printf("%-34s %s/trace.csv, %s\n", "trace, summary", s->out, path);
    return 1;
}

/* --out DIR: the directory and DIR/trace.csv with its header. */
static int open_trace(const char *dir, FILE **trace)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/trace.csv", dir);
    if (!cli_make_dir("sim", dir))
        return CLI_USAGE;
    if (!(*trace = fopen(path, "w")) || !write_trace_header(*trace)) {
        fprintf(stderr, "wrc sim: cannot write '%s'\n", path);
        return CLI_FAILED;
    }
    return CLI_OK;
}

int cmd_sim(int argc, char **argv)
{
    sim_args s = {1, 0, 0, 1200, 0.15, 30, 100, 34.3, 10, 0.001, 0, 0, 0, 1, NULL, NULL, {0}};
    cli_contact_args a;
    cli_contact_defaults(&a);
    if (!parse(argc, argv, &s, &a))
        return CLI_USAGE;
    sim_config c;
    config_from_args(&s, &a, &c);
    sim_geometry geo;
    if (s.geometry) {
        char why[256];
        if (!sim_geometry_load(s.geometry, &geo, why, sizeof why)) {
            fprintf(stderr, "wrc sim: --geometry: %s\n", why);
            return CLI_USAGE;
        }
        c.geometry = &geo;
    }
    FILE *trace = NULL;
    int rc = s.out ? open_trace(s.out, &trace) : CLI_OK;
    if (rc)
        goto done;
    if (!s.quiet)
        fprintf(stderr, "wrc sim: %s track, %.1f m/s, %g s in steps of %g s\n",
                s.curve ? "curved" : "straight", s.speed, s.duration, s.step);
    sim_summary o;
    wrc_status ls;
    char why[512];
    sim_run_result r = sim_run(&c, trace ? write_trace_rows : NULL, trace, &o, &ls, why, sizeof why);
    if (r) {
        if (r == SIM_RUN_LIBRARY)
            fprintf(stderr, "wrc sim: %s: %s\n", wrc_status_name(ls), why);
        else
            fprintf(stderr, "wrc sim: %s\n", why);
        rc = r == SIM_RUN_BAD_CONFIG ? CLI_USAGE : CLI_FAILED;
        goto done;
    }
    if (o.left_track)
        fprintf(stderr, "wrc sim: the vehicle left the track at t = %.3f s; the run stopped there\n",
                o.left_track_time);
    print_summary(&s, &o);
    if (trace) {
        int bad = fclose(trace) != 0;
        trace = NULL;
        if (bad || !write_outputs(&s, &a, &o))
            rc = CLI_FAILED;
    }
    if (o.left_track || o.derailment)
        rc = CLI_FAILED; /* the run is done and written, but the vehicle did not stay on */
    sim_summary_free(&o);
done:
    if (trace)
        fclose(trace);
    if (s.geometry)
        sim_geometry_free(&geo);
    return rc;
}
