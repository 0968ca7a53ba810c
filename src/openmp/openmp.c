/* SPDX-License-Identifier: Apache-2.0 */
/* The OpenMP backend: the paper's row-parallel FASTSIM on threads (section 2.2), or the
 * contacts of a batch shared among threads.
 *
 * rows:     the paper's row processes. A chunk of contacts at a time (up to 256, and at
 *           most 16384 rows): their Hertz parts shared among the threads, then all their
 *           rows in one contiguous block per thread (the paper asks mod(n0, n_p) = 0;
 *           other counts work, blocks then differ by a row and the largest sets the
 *           pace), then each contact's row forces summed in row order. Three barriers per
 *           chunk, so a batch of small contacts does not pay a barrier per contact.
 * contacts: the handle's own team (pool.c: persistent workers, bounded spinning, then a
 *           condition variable) in two phases of chunks claimed one at a time: every
 *           contact checked, and for FASTSIM's fast kernel without per-cell output the
 *           first min(held, 1024) prepared with their checks (as the serial backend
 *           does), then, once all passed, solved, each thread first the contacts it
 *           prepared (solve_contacts). The caller claims chunks too and never waits for
 *           a chunk that no thread has claimed (a claimed one may still wait for its
 *           thread's next slice): on a busy host auto then runs on the calling thread.
 * auto:     batches of at least n_p contacts go by contacts; fewer contacts go by rows if
 *           the grid has at least WRC_OMP_ROWS_MIN_CELLS cells and 2 n_p rows; a call of
 *           fewer than WRC_OMP_INLINE_CELLS cells in all runs on the calling thread, since
 *           waking the team costs more than the work (bench amdahl shows where). A team
 *           is never larger than the call has contacts (no thread left idle in a region),
 *           and a team of one is the calling thread.
 *           On a busy host a region waits for the scheduler to give a worker a core
 *           again (milliseconds). So auto times its parallel calls and its inline
 *           calls per cell; when a parallel call was no faster per cell than inline,
 *           the team is "slow" and auto runs inline, trying the team again after a
 *           backoff of 64, 512, 4096, then 8192 calls (see latency_*).
 * Every strategy checks the contacts itself (caps.validates) before it writes anything;
 * a call on the calling thread is the serial backend's call.
 * Either way the results are the serial backend's bits: the same kernels, whose rows do
 * not depend on their neighbours, and the row forces summed in the same order.
 *
 * Theories: FASTSIM2 goes by rows or by contacts as FASTSIM (its rows are independent
 * too; its lanes kernel, or its scalar rows for the reference kernel or cells). The exact
 * theory goes by contacts only: its Gauss-Seidel sweeps are sequential within a contact, and each thread has its own
 * workspace (made with the thread's wrc_workspace at creation); strategy = rows is refused.
 *
 * The team: OpenMP keeps the threads of a parallel region alive between regions started
 * by the same thread. The handle starts its team of n_p threads when it is created, and
 * a handle used from the thread that created it reuses that team; a handle used from
 * another thread gets a team of its own on that thread's first solve. */
#include <math.h>
#include <omp.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "../core/internal.h"
#include "pool.h"

#define WRC_OMP_ROWS_MIN_CELLS 10000 /* 100 x 100: smaller single contacts lose (bench amdahl) */
#define WRC_OMP_INLINE_CELLS 2000   /* 20 contacts at 10 x 10: waking the team costs ~1.5 us */
#define WRC_OMP_CHUNK_CELLS 800     /* a claim costs one atomic; 8 contacts at 10 x 10 */
#define WRC_OMP_CHECK_CONTACTS 32   /* checks and preparation: at least 0.8 us a chunk */
/* The first phase's chunks over the held contacts (at most WRC_OMP_HELD, in chunks of at
 * least WRC_OMP_CHECK_CONTACTS), and the second phase's tasks: those over the held ones (in
 * at least WRC_OMP_CHECK_CONTACTS / 4 contacts each, or a quarter of them where fewer are
 * held: 4 tasks) and at most WRC_OMP_FAR_TASKS past them. */
#define WRC_OMP_HELD 1024 /* at most (batch.c's workspace holds up to 1024 too) */
#define WRC_OMP_HELD_CHUNKS (WRC_OMP_HELD / WRC_OMP_CHECK_CONTACTS + 1)
#define WRC_OMP_FAR_TASKS 4096
#define WRC_OMP_TASKS_MAX (WRC_OMP_HELD / (WRC_OMP_CHECK_CONTACTS / 4) + 1 + WRC_OMP_FAR_TASKS)
/* solve_contacts' sizing keeps job->tasks within these (its comments say how) */
_Static_assert(WRC_OMP_CHECK_CONTACTS >= 16 && WRC_OMP_TASKS_MAX >= 4 + WRC_OMP_FAR_TASKS,
               "the held contacts' tasks: at least 4 contacts each, or 4 tasks");
#define WRC_OMP_TASK_CELLS 25600 /* 256 contacts at 10 x 10: about 47 us */
/* Backoff before auto tries a slow team again: 64 calls, times 8 after each slow try, up
 * to 8192, so that on a host whose other cores stay busy 3 of the first 3000 calls and
 * then 1 in 8192 pay a scheduler slice (at or below p99.9); reset once the team is
 * faster again. */
#define WRC_OMP_PROBE_FIRST 64
#define WRC_OMP_PROBE_GROWTH 8
#define WRC_OMP_PROBE_MAX 8192

/* Size classes of auto's measurements: floor(log2(cells of the call)). */
#define WRC_OMP_SIZE_CLASSES 64

/* What auto has measured of both ways of running a call, seconds per cell. */
typedef struct omp_latency {
    double inline_per_cell; /* the last inline call's (0: none yet) */
    double team_per_cell;   /* the last parallel call's (0: none yet) */
    unsigned backoff;       /* calls to run inline before trying the team again */
    unsigned skip;          /* of which still to go */
} omp_latency;

typedef struct omp_state {
    int threads;
    wrc_workspace shared;      /* the rows strategy's chunk */
    wrc_workspace *per_thread; /* the contacts strategy's, one per thread */
    /* auto's measurements by the call's size, cells rounded down to a power of 2 (a handle
     * is used by one thread at a time): a team that loses on 64 contacts says nothing of
     * 1024, and a backoff earned on one size must not keep another inline */
    omp_latency latency[WRC_OMP_SIZE_CLASSES];
    wrc_pool *pool;            /* the contacts strategy's team */
    char device[64];
} omp_state;

static int omp_probe(char *reason, size_t size)
{
    (void)reason;
    (void)size;
    return 1;
}

static void omp_destroy(void *state)
{
    omp_state *s = state;
    if (!s)
        return;
    wrc__pool_destroy(s->pool);
    wrc__workspace_free(&s->shared);
    if (s->per_thread)
        for (int t = 0; t < s->threads; t++)
            wrc__workspace_free(&s->per_thread[t]);
    free(s->per_thread);
    free(s);
}

static wrc_status omp_create(const wrc_config *cfg, void **state, wrc_error *err)
{
    if (cfg->strategy == WRC_STRATEGY_ROWS && cfg->form == WRC_FASTSIM_ORIGINAL)
        return wrc__fail(err, WRC_UNSUPPORTED, "options.strategy", (double)cfg->strategy,
                         "options.strategy = rows needs the restructured form: the original "
                         "form's single y-loop cannot be shared among threads");
    if (cfg->strategy == WRC_STRATEGY_ROWS && cfg->theory == WRC_THEORY_EXACT)
        return wrc__fail(err, WRC_UNSUPPORTED, "options.strategy", (double)cfg->strategy,
                         "options.strategy = rows: the exact theory's sweeps are sequential "
                         "within a contact; it shares the contacts of a batch");
    omp_state *s = calloc(1, sizeof *s);
    if (!s)
        return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not allocate the openmp state");
    s->threads = cfg->threads > 0 ? cfg->threads : omp_get_num_procs();
    if (s->threads > WRC_THREADS_MAX) /* the per-thread arrays' size (a machine's cores) */
        s->threads = WRC_THREADS_MAX;
    s->per_thread = calloc((size_t)s->threads, sizeof *s->per_thread);
    /* the rows strategy's chunk never runs the exact theory: no workspace of its own */
    wrc_config shared_cfg = *cfg;
    if (cfg->theory == WRC_THEORY_EXACT)
        shared_cfg.theory = WRC_THEORY_FASTSIM;
    wrc_status st = s->per_thread ? wrc__workspace_init(&shared_cfg, &s->shared, err)
                                  : wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "out of memory");
    for (int t = 0; t < s->threads && st == WRC_OK; t++)
        st = wrc__workspace_init(cfg, &s->per_thread[t], err);
    if (st == WRC_OK && cfg->strategy != WRC_STRATEGY_ROWS && !(s->pool = wrc__pool_create(s->threads)))
        st = wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not start the openmp team's threads");
    if (st) {
        omp_destroy(s);
        return st;
    }
    snprintf(s->device, sizeof s->device, "cpu, %d threads", s->threads);
    /* Start OpenMP's team (the rows strategy's) now, so that the first solve neither waits
     * nor allocates for it. */
    /* (no reduction clause: clang makes it a global lock symbol without libwrc's prefix) */
    volatile int started = 0;
#pragma omp parallel num_threads(s->threads)
    if (omp_get_thread_num() == 0)
        started = omp_get_num_threads();
    (void)started;
    *state = s;
    return WRC_OK;
}

static const char *omp_device(void *state)
{
    return ((omp_state *)state)->device;
}

/* The strategy for this call; AUTO here means "inline on the calling thread". */
static wrc_strategy choose(const omp_state *s, const wrc_config *cfg, size_t n)
{
    if (cfg->strategy != WRC_STRATEGY_AUTO)
        return cfg->strategy;
    double cells = (double)cfg->grid_x * (double)cfg->grid_y;
    if (cfg->theory == WRC_THEORY_EXACT) /* milliseconds a contact: any two are worth it */
        return s->threads == 1 || n == 1 ? WRC_STRATEGY_AUTO : WRC_STRATEGY_CONTACTS;
    if (s->threads == 1 || (double)n * cells < WRC_OMP_INLINE_CELLS)
        return WRC_STRATEGY_AUTO;
    if (n >= (size_t)s->threads || cfg->form == WRC_FASTSIM_ORIGINAL)
        return n > 1 ? WRC_STRATEGY_CONTACTS : WRC_STRATEGY_AUTO;
    if (cells >= WRC_OMP_ROWS_MIN_CELLS && cfg->grid_y >= 2 * s->threads)
        return WRC_STRATEGY_ROWS;
    /* by contacts, a team of n < n_p threads: worth it only where rows would not be, and
     * for one contact it is the calling thread */
    return n > 1 ? WRC_STRATEGY_CONTACTS : WRC_STRATEGY_AUTO;
}

/* The size class of a call of `cells` cells (>= 1, as a double: no overflow). */
static omp_latency *latency_of(omp_state *s, double cells)
{
    int c = ilogb(cells);
    return &s->latency[c < 0 ? 0 : c < WRC_OMP_SIZE_CLASSES ? c : WRC_OMP_SIZE_CLASSES - 1];
}

/* Auto's guard against a busy host: 1 if this parallel call should run inline instead. */
static int latency_says_inline(omp_latency *l)
{
    if (l->inline_per_cell == 0)
        return 1; /* measure inline once first, so that the team has something to beat */
    if (l->skip == 0)
        return 0;
    l->skip--;
    return 1;
}

/* After a call of `cells` cells that took `seconds`, parallel or not. */
static void latency_record(omp_latency *l, int parallel, double cells, double seconds)
{
    double per_cell = seconds / cells;
    if (!parallel) {
        l->inline_per_cell = per_cell;
        return;
    }
    l->team_per_cell = per_cell;
    if (per_cell < l->inline_per_cell) {
        l->backoff = 0; /* the team pays: use it */
        return;
    }
    unsigned next = l->backoff ? l->backoff * WRC_OMP_PROBE_GROWTH : WRC_OMP_PROBE_FIRST;
    l->backoff = next < WRC_OMP_PROBE_MAX ? next : WRC_OMP_PROBE_MAX;
    l->skip = l->backoff;
}

/* Rows [first, end) of the chunk by the reference kernel (FASTSIM2's with the tables of
 * ws), with their cells. */
static void reference_rows(const wrc_config *cfg, const wrc_workspace *ws,
                           const wrc_prepared *prep, size_t base, size_t first, size_t end,
                           wrc_row_sum *rows, const wrc_cells *cells)
{
    const size_t n0 = (size_t)cfg->grid_y, m0 = (size_t)cfg->grid_x;
    for (size_t i = first; i < end; i++) {
        size_t k = i / n0, cell = wrc__cell_offset(cfg, base + k) + (i % n0) * m0;
        double *px = cells && cells->px ? cells->px + cell : NULL;
        double *py = cells && cells->py ? cells->py + cell : NULL;
        unsigned char *slip = cells && cells->slip ? cells->slip + cell : NULL;
        if (cfg->theory == WRC_THEORY_FASTSIM2)
            wrc__fastsim2_row_ws(cfg, ws, &prep[k], (int)(i % n0), &rows[i], px, py, slip);
        else if (cfg->precision == WRC_PRECISION_FLOAT)
            wrc__fastsim_row_float(cfg, &prep[k], (int)(i % n0), &rows[i], px, py, slip);
        else
            wrc__fastsim_row(cfg, &prep[k], (int)(i % n0), &rows[i], px, py, slip);
    }
}

static void solve_rows(omp_state *s, const wrc_config *cfg, const wrc_contact *contacts,
                       size_t n, wrc_result *results, const wrc_cells *cells)
{
    wrc_workspace *ws = &s->shared;
    wrc_rows_fn fast = cfg->precision == WRC_PRECISION_FLOAT ? cfg->rows_float : cfg->rows_double;
    const int want_cells = cells && (cells->px || cells->py || cells->slip);
    if (want_cells)
        fast = NULL;
    const size_t n0 = (size_t)cfg->grid_y;
#pragma omp parallel num_threads(s->threads)
    {
        const size_t t = (size_t)omp_get_thread_num(), nt = (size_t)omp_get_num_threads();
        /* The contacts are shared out by hand, not by "omp for": LLVM's libomp allocates
         * in every worksharing loop (test_noalloc), libgomp does not. */
        for (size_t base = 0; base < n; base += ws->chunk) {
            const size_t count = n - base < ws->chunk ? n - base : ws->chunk;
            const size_t k0 = count * t / nt, k1 = count * (t + 1) / nt;
            for (size_t k = k0; k < k1; k++)
                wrc__prepare(cfg, &contacts[base + k], &ws->prep[k], &s->per_thread[t].kalker);
#pragma omp barrier
            /* every row of the chunk, contact after contact: one block per thread */
            size_t total = count * n0;
            size_t first = total * t / nt, end = total * (t + 1) / nt;
            if (first < end) {
                if (cfg->theory == WRC_THEORY_FASTSIM2 && cfg->fastsim2_rows && !want_cells)
                    wrc__fastsim2_rows_ws(cfg, ws, ws->prep, first, end, ws->rows + first);
                else if (fast)
                    fast(cfg, ws->prep, first, end, ws->rows + first, s->per_thread[t].scratch);
                else
                    reference_rows(cfg, ws, ws->prep, base, first, end, ws->rows, cells);
            }
#pragma omp barrier
            /* the final summations, each in row order */
            for (size_t k = k0; k < k1; k++)
                wrc__finish_rows(cfg, &ws->prep[k], &ws->rows[k * n0], (int)n0,
                                 &results[base + k]);
#pragma omp barrier
        }
    }
}

typedef struct contacts_job {
    omp_state *s;
    const wrc_config *cfg;
    const wrc_contact *contacts;
    wrc_result *results;
    const wrc_cells *cells;
    /* contacts [0, prepared) are prepared with their checks into s->shared.prep (FASTSIM's
     * fast kernel, as the serial backend holds them), the rest as each chunk solves them */
    size_t n, prepared;
    _Atomic int refused; /* a contact failed the checks: nothing is written */
    /* the first phase's chunks of `check` contacts, and the worker that checked each */
    size_t check;
    int checked_by[WRC_OMP_HELD_CHUNKS];
    /* the second phase's tasks: [0, prepared) in tasks of `near` contacts, then the rest
     * in tasks of `far`; each taken once (taken[t]) */
    size_t near, far, near_tasks, tasks;
    _Atomic unsigned char taken[WRC_OMP_TASKS_MAX];
    /* per worker: the first contact of its lowest failing chunk (SIZE_MAX: none) */
    size_t failed_at[WRC_THREADS_MAX];
} contacts_job;

/* A chunk on a worker by the serial path. A failure (the exact theory's: no convergence)
 * stays in that worker's workspace, the one of its lowest failing chunk, which may come
 * after others. */
static void contacts_chunk(void *ctx, int worker, size_t first, size_t end)
{
    contacts_job *j = ctx;
    wrc_workspace *ws = &j->s->per_thread[worker];
    wrc_error kept = ws->error;
    wrc_status st = wrc__solve_batch(j->cfg, ws, j->contacts + first, end - first, first,
                                     j->results + first, j->cells);
    if (st == WRC_OK || first > j->failed_at[worker])
        ws->error = kept;
    else
        j->failed_at[worker] = first;
}

/* The first phase: wrc_solve's checks of a chunk (solver.c: the fast test, then the checks
 * that name the field where it refuses), the held contacts prepared with them. The first
 * contact the checks refuse has its detail in the worker's workspace; a worker's chunks
 * come in increasing order, so after a failure its later ones cannot hold the batch's
 * first. */
static void check_chunk(void *ctx, int worker, size_t first, size_t end)
{
    contacts_job *j = ctx;
    if (first < j->prepared)
        j->checked_by[first / j->check] = worker;
    if (j->failed_at[worker] != SIZE_MAX)
        return;
    wrc_workspace *ws = &j->s->per_thread[worker], *shared = &j->s->shared;
    const size_t kept = j->prepared < end ? j->prepared : end;
    const size_t k = wrc__check_prepare_range(j->cfg, j->contacts, first, end, kept,
                                              shared->prep, shared->checked, &ws->kalker,
                                              &ws->error);
    if (k < end) {
        j->failed_at[worker] = k;
        atomic_store(&j->refused, 1);
    }
}

/* The second phase, once every contact passed: the fast kernel on the prepared contacts,
 * the serial path on the others. */
static void solve_chunk(void *ctx, int worker, size_t first, size_t end)
{
    contacts_job *j = ctx;
    if (atomic_load(&j->refused))
        return;
    const wrc_config *cfg = j->cfg;
    wrc_workspace *ws = &j->s->per_thread[worker];
    wrc_contacts_fn whole = wrc__contacts_kernel(cfg);
    const size_t ready = j->prepared < first ? first : j->prepared < end ? j->prepared : end;
    for (size_t base = first; base < ready; base += ws->chunk) {
        size_t count = ready - base < ws->chunk ? ready - base : ws->chunk;
        whole(cfg, j->s->shared.prep + base, count, j->results + base, ws->scratch);
    }
    if (ready < end)
        contacts_chunk(ctx, worker, ready, end);
}

/* Task t's contacts [*first, *end), and the worker that prepared them (-1: none). */
static int task_range(const contacts_job *j, size_t n, size_t t, size_t *first, size_t *end)
{
    if (t < j->near_tasks) {
        *first = t * j->near;
        *end = *first + j->near < j->prepared ? *first + j->near : j->prepared;
        return j->checked_by[*first / j->check];
    }
    *first = j->prepared + (t - j->near_tasks) * j->far;
    *end = *first + j->far < n ? *first + j->far : n;
    return -1;
}

/* The second phase on one thread: first the tasks whose contacts it prepared (their
 * records are in its cache: written by the other core, they cost a third more to write
 * next call and more to read), then any left, from the end. It returns when every task
 * is taken: the caller then waits only for tasks in progress. */
static void solve_tasks(void *ctx, int worker, size_t first, size_t end)
{
    (void)first, (void)end;
    contacts_job *j = ctx;
    const size_t n = j->n;
    for (int pass = 0; pass < 2; pass++)
        for (size_t i = 0; i < j->tasks; i++) {
            size_t t = pass ? j->tasks - 1 - i : i, a, b;
            int by = task_range(j, n, t, &a, &b);
            if ((pass == 0 && by != worker) || atomic_load(&j->taken[t]) ||
                atomic_exchange(&j->taken[t], 1))
                continue;
            solve_chunk(ctx, worker, a, b);
        }
}

/* A job over n contacts, no failure yet. */
static contacts_job *job_of(omp_state *s, const wrc_config *cfg, const wrc_contact *contacts,
                            wrc_result *results, const wrc_cells *cells)
{
    static _Thread_local contacts_job job; /* large; one call at a time per thread */
    job.s = s;
    job.cfg = cfg;
    job.contacts = contacts;
    job.results = results;
    job.cells = cells;
    job.prepared = 0;
    job.n = 0;
    atomic_store(&job.refused, 0);
    for (int t = 0; t < s->threads; t++) {
        job.failed_at[t] = SIZE_MAX;
        s->per_thread[t].error.status = WRC_OK;
    }
    return &job;
}

/* The lowest failure of the job's workers into *err: its status, or WRC_OK. */
static wrc_status job_failure(const omp_state *s, const contacts_job *j, wrc_error *err)
{
    int worst = -1;
    for (int t = 0; t < s->threads; t++)
        if (j->failed_at[t] != SIZE_MAX && (worst < 0 || j->failed_at[t] < j->failed_at[worst]))
            worst = t;
    if (worst < 0)
        return WRC_OK;
    *err = s->per_thread[worst].error;
    return err->status;
}

/* The rows strategy's checks, on the calling thread (wrc_solve's, for a backend that does
 * not check: caps.validates): the first failing contact's detail. */
static wrc_status validate(const wrc_config *cfg, const wrc_contact *contacts, size_t n,
                           wrc_error *err)
{
    if (wrc__check_prepare_range(cfg, contacts, 0, n, 0, NULL, NULL, NULL, err) < n)
        return err->status;
    return WRC_OK;
}

/* By the team: every contact checked before anything is written (the first phase), then
 * solved (the second). On one thread the checks were 6 % of a 1024-contact batch's serial
 * time, in a part that did not speed up; here they are shared, and the held contacts
 * prepared with them as the serial backend does (docs/parallel.md). The batch's failure
 * is the lowest failing contact's; *refused says whether it came from the checks. */
static wrc_status solve_contacts(omp_state *s, const wrc_config *cfg,
                                 const wrc_contact *contacts, size_t n, wrc_result *results,
                                 const wrc_cells *cells, wrc_error *err, int *refused)
{
    contacts_job *job = job_of(s, cfg, contacts, results, cells);
    const int want_cells = cells && (cells->px || cells->py || cells->slip);
    wrc_contacts_fn whole = wrc__contacts_kernel(cfg);
    if (cfg->theory == WRC_THEORY_FASTSIM && whole && !want_cells) {
        size_t held = s->shared.held < WRC_OMP_HELD ? s->shared.held : WRC_OMP_HELD;
        job->prepared = n < held ? n : held;
    }
    job->n = n;
    const size_t cells_each = (size_t)cfg->grid_x * (size_t)cfg->grid_y;
    const size_t threads = (size_t)s->threads;
    /* the checks and preparation: two chunks a thread (half a thread's share), since each
     * chunk cost about 0.4 us more than its contacts (1024 contacts at 10x10: 18.2 us a
     * thread in chunks of 64, 15.9 in chunks of 256); what imbalance that leaves is
     * waited for at the phases' boundary by a thread that has its own second-phase work
     * next */
    size_t check = n / (2 * threads);
    job->check = check > WRC_OMP_CHECK_CONTACTS ? check : WRC_OMP_CHECK_CONTACTS;
    /* the solving: small tasks balance the load at the end, but each costs a claim and a
     * kernel setup: 4 per first-phase chunk; past the held contacts, at most a quarter of
     * a thread's share and about WRC_OMP_TASK_CELLS (in tasks of 8192 contacts, a
     * quarter of a thread's share of 65536, the worker ended 0.44 ms before the caller),
     * in at most WRC_OMP_FAR_TASKS tasks */
    const size_t chunk = WRC_OMP_CHUNK_CELLS / cells_each, share = n / (4 * threads);
    const size_t rest = n - job->prepared;
    const size_t fewest = (rest + WRC_OMP_FAR_TASKS - 1) / WRC_OMP_FAR_TASKS;
    size_t far = WRC_OMP_TASK_CELLS / cells_each;
    far = far < share ? far : share;
    far = far > chunk ? far : chunk;
    job->far = far > fewest ? far : fewest > 0 ? fewest : 1;
    const size_t first_chunk = job->check < job->prepared ? job->check : job->prepared;
    /* a quarter of a first-phase chunk (4 contacts at 200 x 200: 4 tasks): at least
     * WRC_OMP_CHECK_CONTACTS / 4 contacts where more are held, so at most
     * WRC_OMP_HELD / (WRC_OMP_CHECK_CONTACTS / 4) + 1 tasks over them (WRC_OMP_TASKS_MAX) */
    const size_t near = (first_chunk + 3) / 4;
    job->near = near > chunk ? near : chunk > 0 ? chunk : 1;
    job->near_tasks = (job->prepared + job->near - 1) / job->near;
    job->tasks = job->near_tasks + (n - job->prepared + job->far - 1) / job->far;
    for (size_t t = 0; t < job->tasks; t++)
        atomic_store_explicit(&job->taken[t], 0, memory_order_relaxed);
    /* the second phase: one task list per thread (no more lists than tasks: a list
     * claimed with nothing left in it is waited for all the same), each run by whoever
     * claims it */
    const size_t lists = job->tasks < threads ? job->tasks : threads;
    if (lists <= 1 && n <= job->check) { /* one chunk, one task: no one to share with */
        check_chunk(job, 0, 0, n);
        solve_tasks(job, 0, 0, 0);
    } else {
        wrc__pool_run2(s->pool, (wrc_pool_phase){n, job->check, check_chunk},
                       (wrc_pool_phase){lists, 1, solve_tasks}, job);
    }
    *refused = atomic_load(&job->refused);
    return job_failure(s, job, err);
}

static wrc_status omp_solve(void *state, const wrc_config *cfg, const wrc_contact *contacts,
                            size_t n, wrc_result *results, const wrc_cells *cells, wrc_error *err)
{
    omp_state *s = state;
    wrc_strategy how = choose(s, cfg, n);
    /* auto times the calls it could give the team (those its size alone keeps on the
     * calling thread need no record: two clock reads less on a step of 4 contacts) */
    const int adaptive = cfg->strategy == WRC_STRATEGY_AUTO && how != WRC_STRATEGY_AUTO;
    const double cells_in_call = (double)n * cfg->grid_x * cfg->grid_y;
    omp_latency *latency = adaptive ? latency_of(s, cells_in_call) : NULL;
    if (adaptive && latency_says_inline(latency))
        how = WRC_STRATEGY_AUTO;
    const double t0 = adaptive ? omp_get_wtime() : 0;
    const int by_team = how == WRC_STRATEGY_CONTACTS && n > 1;
    int refused = 0;
    wrc_status st;
    if (by_team)
        st = solve_contacts(s, cfg, contacts, n, results, cells, err, &refused);
    else if (how != WRC_STRATEGY_ROWS) /* the serial backend's call */
        st = wrc__validate_and_solve(cfg, &s->per_thread[0], contacts, n, results, cells, err);
    else if ((st = validate(cfg, contacts, n, err)) == WRC_OK)
        solve_rows(s, cfg, contacts, n, results, cells);
    if (st == WRC_OK && adaptive) /* (a refused call says nothing of the times) */
        latency_record(latency, how != WRC_STRATEGY_AUTO, cells_in_call, omp_get_wtime() - t0);
    /* the exact theory did not converge on a contact: the batch is spoilt whole (the
     * serial backend's call spoils its own); refused, nothing was written */
    if (st && by_team && !refused)
        wrc__spoil_batch(cfg, n, results, cells);
    return st;
}

/* One contact, no cells (wrc_solve's shorter call): where omp_solve would run it on the
 * calling thread (a contact is not shared by contacts), the serial backend's one-contact
 * path; where by rows (asked, or auto's choice for a large grid), omp_solve. */
static wrc_status omp_solve_one(void *state, const wrc_config *cfg, const wrc_contact *contact,
                                wrc_result *result, wrc_error *err)
{
    omp_state *s = state;
    if (choose(s, cfg, 1) == WRC_STRATEGY_ROWS)
        return omp_solve(state, cfg, contact, 1, result, NULL, err);
    return wrc__validate_and_solve_one(&s->per_thread[0], cfg, contact, result, err);
}

const wrc_backend_ops wrc__openmp_backend = {
    .name = "openmp",
    .description = "OpenMP threads: the rows of a contact, or the contacts of a batch",
    .caps = {.precision_forced = 0, .precision = WRC_PRECISION_DOUBLE, .cells = 1,
             .theories = WRC__THEORY_FASTSIM | WRC__THEORY_FASTSIM2 | WRC__THEORY_EXACT,
             .auto_rank = 2 /* the fastest for general use */,
             .validates = 1 /* by the team (validate) */},
    .probe = omp_probe,
    .create = omp_create,
    .destroy = omp_destroy,
    .solve = omp_solve,
    .solve_one = omp_solve_one,
    .device = omp_device,
};
