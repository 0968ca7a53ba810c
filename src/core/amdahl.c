/* Equation (21), and the measurement of its shares on the serial reference. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "internal.h"

wrc_status wrc_amdahl(double H, double F, int processors, wrc_amdahl_prediction *out,
                      wrc_error *err)
{
    if (!out)
        return wrc__fail(err, WRC_NULL_POINTER, "out", NAN, "wrc_amdahl: out is NULL");
    if (!(H >= 0.0 && H <= 1.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, "hertz_share", H,
                         "hertz_share = %g must be a fraction in [0, 1]", H);
    if (!(F >= 0.0 && F <= 1.0) || fabs(H + F - 1.0) > 1e-9)
        return wrc__fail(err, WRC_INVALID_ARGUMENT, "fastsim_share", F,
                         "fastsim_share = %g: must be a fraction with hertz_share + "
                         "fastsim_share = 1",
                         F);
    if (processors < 1)
        return wrc__fail(err, WRC_INVALID_ARGUMENT, "processors", (double)processors,
                         "processors = %d must be at least 1", processors);
    out->speedup = 1.0 / (F / processors + H);
    out->enhancement = out->speedup - 1.0;
    return WRC_OK;
}

static double now(void)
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

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

wrc_status wrc_measure_shares(const wrc_options *o, const wrc_contact *contacts, size_t n,
                              int repeats, wrc_shares *out, wrc_error *err)
{
    if (!o || !contacts || !out)
        return wrc__fail(err, WRC_NULL_POINTER, !o ? "options" : !contacts ? "contacts" : "out",
                         NAN, "wrc_measure_shares: a pointer argument is NULL");
    if (n == 0)
        return wrc__fail(err, WRC_EMPTY_BATCH, "n", 0.0, "wrc_measure_shares: n = 0");
    if (repeats < 1 || repeats > 100000)
        return wrc__fail(err, WRC_INVALID_ARGUMENT, "repeats", (double)repeats,
                         "repeats = %d: use 1 to 100000", repeats);
    /* A serial handle validates the options and the contacts as wrc_solve would. */
    wrc_options so = *o;
    so.backend = "serial";
    wrc_solver *h;
    wrc_status s = wrc_solver_create(&so, &h, err);
    if (s)
        return s;
    wrc_config cfg;
    cfg.grid_x = so.grid_x;
    cfg.grid_y = so.grid_y;
    cfg.bound = so.bound;
    cfg.hertz_mode = so.hertz_mode;
    cfg.precision = so.precision;
    cfg.form = WRC_FASTSIM_RESTRUCTURED;
    cfg.threads = 1;
    cfg.device = NULL;
    cfg.strategy = WRC_STRATEGY_AUTO;
    cfg.pressure_sum = wrc__pressure_sum(so.grid_x, so.grid_y, so.bound);
    for (size_t k = 0; k < n && s == WRC_OK; k++)
        s = wrc__validate_contact(&cfg, &contacts[k], k, err);
    wrc_solver_destroy(h);
    if (s)
        return s;
    wrc_prepared *p = malloc(n * sizeof *p);
    wrc_row_sum *rows = malloc(n * (size_t)cfg.grid_y * sizeof *rows);
    wrc_result *res = malloc(n * sizeof *res);
    double *t = malloc(3 * (size_t)repeats * sizeof *t);
    if (!p || !rows || !res || !t) {
        free(p);
        free(rows);
        free(res);
        free(t);
        return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "wrc_measure_shares: out of memory");
    }
    double *th = t, *tf = t + repeats, *ts = t + 2 * repeats;
    /* the phases as the serial backend runs them: its Kalker cache, its FASTSIM kernel */
    wrc_kalker_cache cache = {0};
    wrc_tables *tables = wrc__tables_create(cfg.grid_x, cfg.grid_y);
    wrc__choose_kernel(so.kernel, &cfg, NULL);
    cfg.tables = tables;
    wrc_rows_fn fast = cfg.precision == WRC_PRECISION_FLOAT ? cfg.rows_float : cfg.rows_double;
    double *scratch = malloc(wrc__scratch_doubles(n * (size_t)cfg.grid_y) * sizeof *scratch);
    for (int rep = 0; rep < repeats; rep++) {
        double t0 = now();
        for (size_t k = 0; k < n; k++)
            wrc__prepare(&cfg, &contacts[k], &p[k], &cache);
        double t1 = now();
        if (fast && tables && scratch) {
            fast(&cfg, p, 0, n * (size_t)cfg.grid_y, rows, scratch);
        } else {
            for (size_t k = 0; k < n; k++)
                for (int r = 0; r < cfg.grid_y; r++) {
                    wrc_row_sum *row = &rows[k * (size_t)cfg.grid_y + (size_t)r];
                    if (cfg.precision == WRC_PRECISION_FLOAT)
                        wrc__fastsim_row_float(&cfg, &p[k], r, row, NULL, NULL, NULL);
                    else
                        wrc__fastsim_row(&cfg, &p[k], r, row, NULL, NULL, NULL);
                }
        }
        double t2 = now();
        for (size_t k = 0; k < n; k++)
            wrc__finish_rows(&cfg, &p[k], &rows[k * (size_t)cfg.grid_y], cfg.grid_y, &res[k]);
        double t3 = now();
        th[rep] = (t1 - t0) / (double)n;
        tf[rep] = (t2 - t1) / (double)n;
        ts[rep] = (t3 - t2) / (double)n;
    }
    wrc_shares r;
    r.hertz_seconds = median(th, repeats);
    r.fastsim_seconds = median(tf, repeats);
    r.sum_seconds = median(ts, repeats);
    double total = r.hertz_seconds + r.fastsim_seconds + r.sum_seconds;
    r.hertz_share = total > 0 ? (r.hertz_seconds + r.sum_seconds) / total : 0.0;
    r.fastsim_share = 1.0 - r.hertz_share;
    *out = r;
    free(p);
    free(rows);
    free(res);
    free(t);
    wrc__tables_free(tables);
    free(scratch);
    return WRC_OK;
}
