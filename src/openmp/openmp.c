/* The OpenMP backend: the paper's row-parallel FASTSIM on threads (section 2.2), or the
 * contacts of a batch shared among threads.
 *
 * rows:     one contact at a time; its Hertz part on one thread, its n0 row processes
 *           split into contiguous blocks of ceil(n0 / n_p) rows (the paper asks
 *           mod(n0, n_p) = 0; other counts work, the largest block sets the pace), then
 *           the row forces summed in row order on one thread. Two barriers per contact.
 * contacts: each contact whole on one thread, contiguous blocks of contacts per thread
 *           (static schedule: one boundary per thread can share a cache line of results).
 * auto:     batches of at least n_p contacts go by contacts; fewer contacts go by rows if
 *           the grid has at least WRC_OMP_ROWS_MIN_CELLS cells and 2 n_p rows; anything
 *           smaller than WRC_OMP_INLINE_CELLS cells in all runs on the calling thread,
 *           since waking the team would cost more than the work.
 * Either way the results are the serial backend's bits: the same kernels, the row forces
 * summed in the same order, whatever the thread count.
 *
 * The team: OpenMP keeps the threads of a parallel region alive between regions started
 * by the same thread, so a handle used from one thread reuses one team of n_p threads,
 * created on its first solve; handles used from other threads get teams of their own. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

#include "../core/internal.h"

#define WRC_OMP_ROWS_MIN_CELLS 400   /* 20 x 20 */
#define WRC_OMP_INLINE_CELLS 300     /* 3 contacts at 10 x 10: measured by bench amdahl */

typedef struct omp_state {
    int threads;
    wrc_row_sum *rows; /* one contact's row forces, for the rows strategy */
    wrc_prepared prepared;
    char device[64];
} omp_state;

static int omp_probe(char *reason, size_t size)
{
    (void)reason;
    (void)size;
    return 1;
}

static wrc_status omp_create(const wrc_config *cfg, void **state, wrc_error *err)
{
    if (cfg->strategy == WRC_STRATEGY_ROWS && cfg->form == WRC_FASTSIM_ORIGINAL)
        return wrc__fail(err, WRC_UNSUPPORTED, "options.strategy", (double)cfg->strategy,
                         "options.strategy = rows needs the restructured form: the original "
                         "form's single y-loop cannot be shared among threads");
    omp_state *s = calloc(1, sizeof *s);
    if (!s)
        return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not allocate the openmp state");
    s->rows = malloc((size_t)cfg->grid_y * sizeof *s->rows);
    if (!s->rows) {
        free(s);
        return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not allocate the row buffer");
    }
    s->threads = cfg->threads > 0 ? cfg->threads : omp_get_num_procs();
    snprintf(s->device, sizeof s->device, "cpu, %d threads", s->threads);
    *state = s;
    return WRC_OK;
}

static void omp_destroy(void *state)
{
    omp_state *s = state;
    if (!s)
        return;
    free(s->rows);
    free(s);
}

static const char *omp_device(void *state)
{
    return ((omp_state *)state)->device;
}

/* The strategy for this call. */
static wrc_strategy choose(const omp_state *s, const wrc_config *cfg, size_t n)
{
    if (cfg->strategy != WRC_STRATEGY_AUTO)
        return cfg->strategy;
    double cells = (double)cfg->grid_x * (double)cfg->grid_y;
    if (s->threads == 1 || (double)n * cells < WRC_OMP_INLINE_CELLS)
        return WRC_STRATEGY_AUTO; /* inline on the calling thread */
    if (n >= (size_t)s->threads || cfg->form == WRC_FASTSIM_ORIGINAL)
        return WRC_STRATEGY_CONTACTS;
    if (cells >= WRC_OMP_ROWS_MIN_CELLS && cfg->grid_y >= 2 * s->threads)
        return WRC_STRATEGY_ROWS;
    return WRC_STRATEGY_CONTACTS;
}

static double *block(double *base, const wrc_config *cfg, size_t k, int r)
{
    return base ? base + wrc__cell_offset(cfg, k) + (size_t)r * (size_t)cfg->grid_x : NULL;
}

static void solve_rows(omp_state *s, const wrc_config *cfg, const wrc_contact *contacts,
                       size_t n, wrc_result *results, const wrc_cells *cells)
{
    double *px = cells ? cells->px : NULL, *py = cells ? cells->py : NULL;
    unsigned char *slip = cells ? cells->slip : NULL;
    const int n0 = cfg->grid_y;
#pragma omp parallel num_threads(s->threads)
    {
#pragma omp single
        wrc__prepare(cfg, &contacts[0], &s->prepared);
        for (size_t k = 0; k < n; k++) {
#pragma omp for schedule(static)
            for (int r = 0; r < n0; r++) {
                unsigned char *sl = slip ? slip + wrc__cell_offset(cfg, k) + (size_t)r * (size_t)cfg->grid_x : NULL;
                if (cfg->precision == WRC_PRECISION_FLOAT)
                    wrc__fastsim_row_float(cfg, &s->prepared, r, &s->rows[r], block(px, cfg, k, r),
                                           block(py, cfg, k, r), sl);
                else
                    wrc__fastsim_row(cfg, &s->prepared, r, &s->rows[r], block(px, cfg, k, r),
                                     block(py, cfg, k, r), sl);
            }
            /* the final summation, and the next contact's Hertz part */
#pragma omp single
            {
                wrc__finish_rows(cfg, &s->prepared, s->rows, n0, &results[k]);
                if (k + 1 < n)
                    wrc__prepare(cfg, &contacts[k + 1], &s->prepared);
            }
        }
    }
}

static wrc_status omp_solve(void *state, const wrc_config *cfg, const wrc_contact *contacts,
                            size_t n, wrc_result *results, const wrc_cells *cells, wrc_error *err)
{
    (void)err;
    omp_state *s = state;
    wrc_strategy how = choose(s, cfg, n);
    if (how == WRC_STRATEGY_ROWS) {
        solve_rows(s, cfg, contacts, n, results, cells);
    } else if (how == WRC_STRATEGY_CONTACTS) {
        long long count = (long long)n;
#pragma omp parallel for schedule(static) num_threads(s->threads)
        for (long long k = 0; k < count; k++)
            wrc__solve_one(cfg, &contacts[k], (size_t)k, &results[k], cells);
    } else {
        for (size_t k = 0; k < n; k++)
            wrc__solve_one(cfg, &contacts[k], k, &results[k], cells);
    }
    return WRC_OK;
}

const wrc_backend_ops wrc__openmp_backend = {
    .name = "openmp",
    .description = "OpenMP threads: the rows of a contact, or the contacts of a batch",
    .probe = omp_probe,
    .create = omp_create,
    .destroy = omp_destroy,
    .solve = omp_solve,
    .device = omp_device,
};
