/* SPDX-License-Identifier: Apache-2.0 */
/* A `wrc sim` run: the track and vehicle set up from a configuration, the time loop, the
 * timing of the contact laws, the safety indicators and the derailment decision.
 * The CLI parses flags into a sim_config and prints a sim_summary. */
#ifndef WRC_SIM_RUN_H
#define WRC_SIM_RUN_H

#include <stddef.h>

#include "vehicle.h"

typedef struct sim_config {
    int curve;                         /* 1: straight, clothoid, curve; 0: all straight */
    double radius, cant, straight, transition; /* m */
    sim_irregularity irregularity;
    unsigned long seed;
    double speed, duration, step;      /* m/s, s, s */
    double budget;                     /* per-step latency budget [s]; 0: the step */
    int substeps;                      /* RK4 substeps per step; 0: sim_substeps' rule */
    double y0;                         /* initial shift of both wheelsets [m] */
    double conicity;                   /* > 0: the circular-arc cone model; 0: real profiles */
    sim_profile_setup profiles;        /* the real profiles and their set-up (zeros: S1002
                                          on UIC60 in the Manchester benchmark's set-up) */
    double friction;                   /* 0: the default */
    sim_geometry_fn geometry_fn;       /* a profile module's geometry (with geometry_ctx), */
    const void *geometry_ctx;
    const sim_geometry *geometry;      /* or a table (both take precedence over profiles) */
    wrc_options options;               /* the contact laws */
    int keep_series;                   /* fill sim_summary.series (for plots) */
} sim_config;

/* At most this many steps: the per-step latencies (and the series) are kept for exact
 * percentiles, 8 bytes (48 with the series) a step. */
#define SIM_MAX_STEPS 10000000

/* The defaults of `wrc sim`: the 1200 m curve at its equilibrium speed, 10 s at 1 ms. */
void sim_config_default(sim_config *c);

/* One trace row: the state at t and its contacts. */
typedef struct sim_trace_row {
    sim_state x;
    double load[4], a[4], b[4], xi[4], eta[4], phi[4], friction[4], fx[4], fy[4], mz[4];
} sim_trace_row;

/* Called with buffered rows outside the timed loop; returns 0 on a write error. */
typedef int (*sim_trace_fn)(void *ctx, const sim_trace_row *rows, size_t n);

/* What a run leaves for plots when keep_series is set (freed by sim_summary_free). */
typedef struct sim_series {
    size_t n;
    double *t, *fx[2], *fy[2];         /* the leading wheelset's left and right wheels */
    double section_time[2];            /* end of the straight, end of the transition [s] */
} sim_series;

typedef struct sim_summary {
    size_t steps;
    int substeps;
    const char *backend;
    char device[256];
    double latency_median, latency_p99, latency_p999, latency_max; /* contact laws per step [s] */
    /* the contact laws per step, split by the step's largest batch: 4 contacts (2 for a
     * free wheelset) and more (a wheel with two points) [s]; counts of such steps */
    size_t steps_main, steps_more;
    double latency_main_median, latency_main_p999, latency_more_median, latency_more_p999;
    double geometry_median, geometry_p999; /* the contact geometry per step [s] */
    int max_batch;                     /* the largest batch of the run */
    size_t slender_contacts;           /* contact evaluations passed at a/b = 10 */
    int profiles;                      /* 1: real profiles; 0: the cone */
    double table_seconds;              /* building the profiles' table, before the loop */
    double equivalent_conicity;        /* profiles: at 3 mm amplitude (NaN for the cone) */
    double flange_shift;               /* where flange contact starts [m] */
    double budget;                     /* s */
    size_t steps_over_budget;
    double loop_seconds;               /* the time loop without trace I/O */
    double trace_seconds;              /* formatting and writing the trace */
    double real_time_factor;           /* duration / loop_seconds */
    sim_indicators ind;
    double nadal_limit;                /* (tan beta - mu) / (1 + mu tan beta) */
    double flange_passed_shift;        /* clearance + flange height / tan beta [m] */
    int nadal_exceeded, flange_passed, left_track, derailment;
    int nadal_exceeded_2m;             /* the 2 m sliding mean of Y/Q above Nadal's limit
                                          (EN 14363's reading; not in `derailment`) */
    double left_track_time;
    sim_state final_state;             /* after the last step */
    sim_contacts final_contacts;       /* at the start of the last step */
    sim_series series;
} sim_summary;

typedef enum {
    SIM_RUN_OK = 0,
    SIM_RUN_BAD_CONFIG,  /* the configuration cannot run (zero steps, too slow, ...) */
    SIM_RUN_LIBRARY,     /* libwrc refused: status in *library_status */
    SIM_RUN_NO_MEMORY,
    SIM_RUN_TRACE        /* the trace writer failed */
} sim_run_result;

/* Runs the configuration; why says what went wrong. A run that leaves the track stops
 * there with left_track and derailment set and returns SIM_RUN_OK: the summary covers the
 * steps made. trace may be NULL. On success free the summary with sim_summary_free. */
sim_run_result sim_run(const sim_config *c, sim_trace_fn trace, void *trace_ctx, sim_summary *out,
                       wrc_status *library_status, char *why, size_t why_size);
void sim_summary_free(sim_summary *s);

#endif
