/* The OpenMP backend: the paper's row-parallel FASTSIM on threads (section 2.2), or the
 * contacts of a batch shared among threads.
 *
 * rows:     the paper's row processes. A chunk of contacts at a time (up to 256, and
 *           at most 16384 rows): their Hertz parts shared among the threads, then all
 *           their rows, in contiguous blocks (the paper asks mod(n0, n_p) = 0; other
 *           counts work, the largest block sets the pace), then each contact's row forces
 *           summed in row order. Three barriers per chunk, so a batch of small contacts
 *           does not pay a barrier per contact.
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

#define WRC_OMP_CHUNK_CONTACTS 256
#define WRC_OMP_CHUNK_ROWS 16384

typedef struct omp_state {
    int threads;
    size_t chunk;           /* contacts per chunk of the rows strategy */
    wrc_row_sum *rows;      /* the chunk's row forces, contact after contact */
    wrc_prepared *prepared; /* the chunk's Hertz parts */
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
    s->chunk = WRC_OMP_CHUNK_ROWS / (size_t)cfg->grid_y;
    if (s->chunk < 1)
        s->chunk = 1;
    if (s->chunk > WRC_OMP_CHUNK_CONTACTS)
        s->chunk = WRC_OMP_CHUNK_CONTACTS;
    s->rows = malloc(s->chunk * (size_t)cfg->grid_y * sizeof *s->rows);
    s->prepared = malloc(s->chunk * sizeof *s->prepared);
    if (!s->rows || !s->prepared) {
        free(s->rows);
        free(s->prepared);
        free(s);
        return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not allocate the row buffers");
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
    free(s->prepared);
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

static void solve_rows(omp_state *s, const wrc_config *cfg, const wrc_contact *contacts,
                       size_t n, wrc_result *results, const wrc_cells *cells)
{
    double *px = cells ? cells->px : NULL, *py = cells ? cells->py : NULL;
    unsigned char *slip = cells ? cells->slip : NULL;
    const long long n0 = cfg->grid_y, m0 = cfg->grid_x;
#pragma omp parallel num_threads(s->threads)
    for (size_t base = 0; base < n; base += s->chunk) {
        const long long count = (long long)(n - base < s->chunk ? n - base : s->chunk);
#pragma omp for schedule(static)
        for (long long k = 0; k < count; k++)
            wrc__prepare(cfg, &contacts[base + (size_t)k], &s->prepared[k]);
        /* every row of the chunk, contact after contact: contiguous blocks per thread */
#pragma omp for schedule(static)
        for (long long i = 0; i < count * n0; i++) {
            long long k = i / n0;
            int r = (int)(i % n0);
            size_t cell = wrc__cell_offset(cfg, base + (size_t)k) + (size_t)(r * m0);
            if (cfg->precision == WRC_PRECISION_FLOAT)
                wrc__fastsim_row_float(cfg, &s->prepared[k], r, &s->rows[i],
                                       px ? px + cell : NULL, py ? py + cell : NULL,
                                       slip ? slip + cell : NULL);
            else
                wrc__fastsim_row(cfg, &s->prepared[k], r, &s->rows[i], px ? px + cell : NULL,
                                 py ? py + cell : NULL, slip ? slip + cell : NULL);
        }
        /* the final summations, each in row order */
#pragma omp for schedule(static)
        for (long long k = 0; k < count; k++)
            wrc__finish_rows(cfg, &s->prepared[k], &s->rows[k * n0], (int)n0,
                             &results[base + (size_t)k]);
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
