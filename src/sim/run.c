/* SPDX-License-Identifier: Apache-2.0 */
/* A `wrc sim` run: set-up, the timed loop (trace rows buffered and written outside the
 * timing), latency statistics, safety indicators and the derailment decision. */
#define _POSIX_C_SOURCE 200809L
#include "run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define TRACE_CHUNK 1024      /* rows buffered between writes */
#define LEFT_TRACK_SHIFT 0.1  /* m: past any flange; the run stops */

void sim_config_default(sim_config *c)
{
    memset(c, 0, sizeof *c);
    c->curve = 1;
    c->radius = 1200.0;
    c->cant = 0.15;
    c->straight = 30.0;
    c->transition = 100.0;
    c->speed = 34.3; /* h_eq = 1.5 V^2 / (g R) = 0.15 m */
    c->duration = 10.0;
    c->step = 1e-3;
    c->seed = 1;
    wrc_options_init(&c->options);
}

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void sim_summary_free(sim_summary *s)
{
    free(s->series.t);
    for (int k = 0; k < 2; k++) {
        free(s->series.fx[k]);
        free(s->series.fy[k]);
    }
    memset(&s->series, 0, sizeof s->series);
}

/* The model and its track from the configuration. */
static sim_run_result setup(const sim_config *c, sim_model *m, size_t *steps, int *substeps,
                            char *why, size_t why_size)
{
    double n = c->step > 0 ? floor(c->duration / c->step + 0.5) : 0;
    if (!(n >= 1)) {
        snprintf(why, why_size, "duration %g s is shorter than one step of %g s: nothing to run",
                 c->duration, c->step);
        return SIM_RUN_BAD_CONFIG;
    }
    if (n > SIM_MAX_STEPS) {
        snprintf(why, why_size, "duration %g s in steps of %g s is %.4g steps: at most %d", c->duration,
                 c->step, n, SIM_MAX_STEPS);
        return SIM_RUN_BAD_CONFIG;
    }
    *steps = (size_t)n;
    sim_params_default(&m->p);
    if (c->conicity > 0)
        m->p.conicity = c->conicity;
    if (c->friction > 0)
        m->p.friction = c->friction;
    m->speed = c->speed;
    m->geometry = c->geometry;
    m->geometry_fn = c->geometry_fn;
    m->geometry_ctx = c->geometry_ctx;
    if (c->curve) {
        m->track.straight_length = c->straight;
        m->track.transition_length = c->transition;
        m->track.curvature = 1.0 / c->radius;
        m->track.cant = c->cant;
    }
    if (sim_model_prepare(m, why, why_size))
        return SIM_RUN_BAD_CONFIG;
    *substeps = c->substeps > 0 ? c->substeps : sim_substeps(m, c->step);
    if (*substeps > SIM_MAX_SUBSTEPS) {
        snprintf(why, why_size,
                 "speed %g m/s with steps of %g s needs more than %d substeps (the creep time "
                 "constant is too short): use a faster speed or a shorter step",
                 c->speed, c->step, SIM_MAX_SUBSTEPS);
        return SIM_RUN_BAD_CONFIG;
    }
    double length = c->speed * c->duration + 100.0;
    double A = sim_irregularity_coefficient(c->irregularity);
    if (A > 0 && !sim_track_irregularity(&m->track, A, SIM_BAND_MIN_M, SIM_BAND_MAX_M,
                                         fmax(1000.0, 2 * length), c->seed)) {
        snprintf(why, why_size, "out of memory");
        return SIM_RUN_NO_MEMORY;
    }
    /* the wheelsets run from -a to length + a; without a table the sum is used */
    if (A > 0)
        (void)sim_track_tabulate(&m->track, -m->p.semi_wheelbase - 10.0, length + m->p.semi_wheelbase);
    return SIM_RUN_OK;
}

/* The initial state: on the irregular track's line, so that the run opens without a jolt. */
static void initial_state(const sim_model *m, double y0, sim_state *x)
{
    memset(x, 0, sizeof *x);
    double k_, c_, y1, y2, yf, d_;
    sim_track_at(&m->track, m->p.semi_wheelbase, &k_, &c_, &y1, &d_);
    sim_track_at(&m->track, -m->p.semi_wheelbase, &k_, &c_, &y2, &d_);
    sim_track_at(&m->track, 0.0, &k_, &c_, &yf, &d_);
    x->q[0] = y1 + y0;
    x->q[2] = y2 + y0;
    x->q[4] = yf;
}

static void trace_row(const sim_state *x, const sim_contacts *cs, sim_trace_row *r)
{
    r->x = *x;
    for (int k = 0; k < 4; k++) {
        r->load[k] = cs->c[k].load;
        r->a[k] = cs->r[k].a;
        r->b[k] = cs->r[k].b;
        r->xi[k] = cs->c[k].xi;
        r->eta[k] = cs->c[k].eta;
        r->phi[k] = cs->c[k].phi;
        r->friction[k] = cs->c[k].friction;
        r->fx[k] = cs->r[k].fx;
        r->fy[k] = cs->r[k].fy;
        r->mz[k] = cs->r[k].mz;
    }
}

static int alloc_series(sim_series *s, size_t n)
{
    s->t = malloc(n * sizeof *s->t);
    for (int k = 0; k < 2; k++) {
        s->fx[k] = malloc(n * sizeof(double));
        s->fy[k] = malloc(n * sizeof(double));
    }
    return s->t && s->fx[0] && s->fx[1] && s->fy[0] && s->fy[1];
}

/* Nearest-rank percentile of the sorted v[0..n). */
static double percentile(const double *v, size_t n, double p)
{
    double rank = ceil(p * (double)n);
    size_t k = rank < 1 ? 0 : (size_t)rank - 1;
    return v[k < n ? k : n - 1];
}

static int off_the_track(const sim_state *x, const sim_contacts *cs)
{
    if (cs->beyond_table) /* past the profiles' table: the wheel is over the flange */
        return 1;
    for (int d = 0; d < SIM_DOF; d++)
        if (!isfinite(x->q[d]) || !isfinite(x->v[d]))
            return 1;
    return fabs(x->q[0]) > LEFT_TRACK_SHIFT || fabs(x->q[2]) > LEFT_TRACK_SHIFT;
}

typedef struct run_buffers {
    double *latency, *geometry;
    unsigned char *batch;
    sim_trace_row *rows;
    size_t n_rows;
} run_buffers;

static int flush(sim_trace_fn trace, void *ctx, run_buffers *b, sim_summary *out)
{
    if (!trace || b->n_rows == 0)
        return 1;
    double t0 = wall();
    int ok = trace(ctx, b->rows, b->n_rows);
    out->trace_seconds += wall() - t0;
    b->n_rows = 0;
    return ok;
}

/* The time loop; out->steps counts the steps made. */
static sim_run_result loop(const sim_config *c, sim_model *m, sim_trace_fn trace, void *ctx,
                           run_buffers *b, sim_summary *out, wrc_status *ls, char *why,
                           size_t why_size)
{
    sim_state x;
    initial_state(m, c->y0, &x);
    sim_contacts cs;
    size_t total = out->steps;
    out->steps = 0;
    double start = wall();
    for (size_t i = 0; i < total; i++) {
        sim_state before = x;
        wrc_status st = sim_step(m, &x, c->step, out->substeps, &cs);
        if (st) {
            *ls = st;
            snprintf(why, why_size, "t = %.4f s: %s", x.t, m->error.message);
            return SIM_RUN_LIBRARY;
        }
        b->latency[i] = m->solve_seconds;
        b->geometry[i] = m->geometry_seconds;
        b->batch[i] = (unsigned char)m->max_batch;
        if (out->series.t) {
            out->series.t[i] = before.t;
            for (int side = 0; side < 2; side++) {
                out->series.fx[side][i] = cs.r[side].fx;
                out->series.fy[side][i] = cs.r[side].fy;
            }
        }
        out->steps = i + 1;
        if (trace) {
            trace_row(&before, &cs, &b->rows[b->n_rows++]);
            if (b->n_rows == TRACE_CHUNK && !flush(trace, ctx, b, out)) {
                snprintf(why, why_size, "writing the trace failed");
                return SIM_RUN_TRACE;
            }
        }
        if (off_the_track(&x, &cs)) {
            out->left_track = 1;
            out->left_track_time = x.t;
            break;
        }
    }
    out->loop_seconds = wall() - start - out->trace_seconds;
    out->final_state = x;
    out->final_contacts = cs;
    if (!flush(trace, ctx, b, out)) {
        snprintf(why, why_size, "writing the trace failed");
        return SIM_RUN_TRACE;
    }
    return SIM_RUN_OK;
}

/* The per-step contact-law latencies split by batch size, and the geometry's times
 * (both sorted in place; the split goes to the front of `geometry` once it is used). */
static void split_latencies(const sim_model *m, run_buffers *b, size_t n, sim_summary *out)
{
    qsort(b->geometry, n, sizeof *b->geometry, cmp);
    out->geometry_median = percentile(b->geometry, n, 0.5);
    out->geometry_p999 = percentile(b->geometry, n, 0.999);
    const int main_batch = m->free_wheelset ? 2 : 4;
    double *split = b->geometry; /* reused: [main steps | more steps] */
    for (size_t i = 0; i < n; i++) {
        out->max_batch = b->batch[i] > out->max_batch ? b->batch[i] : out->max_batch;
        if (b->batch[i] <= main_batch)
            split[out->steps_main++] = b->latency[i];
    }
    for (size_t i = 0; i < n; i++)
        if (b->batch[i] > main_batch)
            split[out->steps_main + out->steps_more++] = b->latency[i];
    double *more = split + out->steps_main;
    qsort(split, out->steps_main, sizeof *split, cmp);
    qsort(more, out->steps_more, sizeof *more, cmp);
    out->latency_main_median = out->steps_main ? percentile(split, out->steps_main, 0.5) : NAN;
    out->latency_main_p999 = out->steps_main ? percentile(split, out->steps_main, 0.999) : NAN;
    out->latency_more_median = out->steps_more ? percentile(more, out->steps_more, 0.5) : NAN;
    out->latency_more_p999 = out->steps_more ? percentile(more, out->steps_more, 0.999) : NAN;
}

/* Timing statistics, indicators and the derailment decision (docs/vehicle.md). */
static void summarise(const sim_config *c, const sim_model *m, run_buffers *b, sim_summary *out)
{
    size_t n = out->steps;
    double *latency = b->latency;
    split_latencies(m, b, n, out);
    out->budget = c->budget > 0 ? c->budget : c->step;
    for (size_t i = 0; i < n; i++)
        out->steps_over_budget += latency[i] > out->budget;
    qsort(latency, n, sizeof *latency, cmp);
    out->latency_median = percentile(latency, n, 0.5);
    out->latency_p99 = percentile(latency, n, 0.99);
    out->latency_p999 = percentile(latency, n, 0.999);
    out->latency_max = latency[n - 1];
    out->real_time_factor = (double)n * c->step / out->loop_seconds;
    out->ind = m->ind;
    out->slender_contacts = m->slender_contacts;
    double tb = tan(m->p.flange_angle), mu = m->p.friction;
    out->nadal_limit = (tb - mu) / (1.0 + mu * tb);
    out->flange_passed_shift = m->p.flange_clearance + m->p.flange_height / tb;
    for (int k = 0; k < 4; k++) {
        out->nadal_exceeded |= m->ind.max_y_over_q[k] > out->nadal_limit;
        out->nadal_exceeded_2m |= m->ind.y_over_q_2m[k].max > out->nadal_limit;
    }
    out->flange_passed = m->ind.max_shift > out->flange_passed_shift || out->left_track;
    out->derailment = out->nadal_exceeded || out->flange_passed;
    out->series.n = out->series.t ? n : 0;
    if (c->curve) {
        out->series.section_time[0] = c->straight / c->speed;
        out->series.section_time[1] = (c->straight + c->transition) / c->speed;
    }
}

/* Real profiles: the wheelset and its table, made once before the loop (timed apart). */
static sim_run_result setup_profiles(const sim_config *c, sim_profiles *p, sim_summary *out,
                                     wrc_status *library_status, char *why, size_t why_size)
{
    if ((*library_status = sim_profiles_create(&c->profiles, p, why, why_size)))
        return *library_status == WRC_OUT_OF_MEMORY ? SIM_RUN_NO_MEMORY : SIM_RUN_BAD_CONFIG;
    out->profiles = 1;
    out->table_seconds = p->build_seconds;
    out->flange_shift = p->flange_shift;
    if (wrc_equivalent_conicity(p->table, 3e-3, &out->equivalent_conicity, NULL))
        out->equivalent_conicity = NAN;
    return SIM_RUN_OK;
}

sim_run_result sim_run(const sim_config *c, sim_trace_fn trace, void *trace_ctx, sim_summary *out,
                       wrc_status *library_status, char *why, size_t why_size)
{
    memset(out, 0, sizeof *out);
    *library_status = WRC_OK;
    sim_model m;
    memset(&m, 0, sizeof m);
    run_buffers b = {NULL, NULL, NULL, NULL, 0};
    sim_profiles profiles;
    memset(&profiles, 0, sizeof profiles);
    sim_run_result r = SIM_RUN_OK;
    out->equivalent_conicity = NAN;
    out->flange_shift = NAN;
    if (!c->geometry && !c->geometry_fn && !(c->conicity > 0)) {
        r = setup_profiles(c, &profiles, out, library_status, why, why_size);
        m.profiles = &profiles;
    }
    if (!r)
        r = setup(c, &m, &out->steps, &out->substeps, why, why_size);
    if (!r) {
        wrc_error e;
        if ((*library_status = wrc_solver_create(&c->options, &m.solver, &e))) {
            snprintf(why, why_size, "%s", e.message);
            r = SIM_RUN_LIBRARY;
        }
    }
    if (!r) {
        out->backend = wrc_solver_backend(m.solver);
        snprintf(out->device, sizeof out->device, "%s", wrc_solver_device(m.solver));
        b.latency = malloc(out->steps * sizeof *b.latency);
        b.geometry = malloc(out->steps * sizeof *b.geometry);
        b.batch = malloc(out->steps);
        b.rows = trace ? malloc(TRACE_CHUNK * sizeof *b.rows) : NULL;
        if (!b.latency || !b.geometry || !b.batch || (trace && !b.rows) ||
            (c->keep_series && !alloc_series(&out->series, out->steps))) {
            snprintf(why, why_size, "out of memory for %zu steps", out->steps);
            r = SIM_RUN_NO_MEMORY;
        }
    }
    if (!r)
        r = loop(c, &m, trace, trace_ctx, &b, out, library_status, why, why_size);
    if (!r)
        summarise(c, &m, &b, out);
    else
        sim_summary_free(out);
    free(b.latency);
    free(b.geometry);
    free(b.batch);
    sim_profiles_free(&profiles);
    free(b.rows);
    sim_track_free(&m.track);
    wrc_solver_destroy(m.solver);
    return r;
}
