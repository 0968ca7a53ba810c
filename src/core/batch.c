/* SPDX-License-Identifier: Apache-2.0 */
/* The host backends' batch driver: a workspace made at handle creation, one contact by
 * the reference kernel, and a batch chunk by chunk through the fast kernels; FASTSIM2 and
 * the exact theory contact by contact in memory made with the workspace. The serial
 * backend is this; each openmp thread runs it on its share. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "prepare_lanes.h"
#include "../theory/exact/exact.h"
#include "../theory/fastsim2.h"

/* The memory of the other theories, one block each (the doubles after the header). */
typedef struct fastsim2_mem {
    wrc_fastsim2_tables tables;
    double data[];
} fastsim2_mem;
typedef struct exact_mem {
    wrc_exact_options options;
    double data[]; /* the exact theory's workspace (8-byte aligned) */
} exact_mem;

void wrc__theory_default_grid(wrc_theory t, int *grid_x, int *grid_y)
{
    *grid_x = *grid_y = t == WRC_THEORY_EXACT ? WRC_EXACT_GRID_DEFAULT : 10;
}

/* The FASTSIM options that mean nothing to the other theories are refused rather than
 * ignored: they compute in double, in their own loop order; the exact theory without the
 * lanes kernels (FASTSIM2 has its own, chosen by options.kernel as FASTSIM's). */
static wrc_status check_not_fastsim(const wrc_options *o, wrc_error *err)
{
    const char *name = wrc__theory_name(o->theory);
    if (o->precision != WRC_PRECISION_DOUBLE)
        return wrc__fail(err, WRC_UNSUPPORTED, "options.precision", (double)o->precision,
                         "options.precision = float: options.theory = %s computes in double "
                         "only", name);
    if (o->form != WRC_FASTSIM_RESTRUCTURED)
        return wrc__fail(err, WRC_UNSUPPORTED, "options.form", (double)o->form,
                         "options.form = original is FASTSIM's loop order: options.theory = "
                         "%s has its own", name);
    if (o->theory == WRC_THEORY_EXACT &&
        (o->kernel == WRC_KERNEL_GENERIC || o->kernel == WRC_KERNEL_AVX2))
        return wrc__fail(err, WRC_UNSUPPORTED, "options.kernel", (double)o->kernel,
                         "options.kernel = %s picks a FASTSIM kernel: options.theory = %s "
                         "has none, leave it auto (or reference)", wrc__kernel_name(o->kernel), name);
    return WRC_OK;
}

wrc_status wrc__theory_check(const wrc_options *o, wrc_error *err)
{
    if (o->theory == WRC_THEORY_FASTSIM)
        return WRC_OK;
    wrc_status s = check_not_fastsim(o, err);
    if (s || o->theory != WRC_THEORY_EXACT)
        return s;
    if (o->grid_y < 2)
        return wrc__fail(err, WRC_INVALID_ARGUMENT, "options.grid_y", (double)o->grid_y,
                         "options.grid_y = %d: the exact theory takes 2 to %d rows", o->grid_y,
                         WRC_EXACT_GRID_MAX);
    /* the memory limit: WRC_EXACT_CELLS_MAX cells, about 330 bytes a cell per thread */
    if (o->grid_x > WRC_EXACT_GRID_MAX || o->grid_y > WRC_EXACT_GRID_MAX ||
        (long)o->grid_x * o->grid_y > WRC_EXACT_CELLS_MAX)
        return wrc__fail(err, WRC_OUT_OF_RANGE, "options.grid_x", (double)o->grid_x,
                         "options.grid_x = %d, options.grid_y = %d: the exact theory takes at "
                         "most %d cells a side and %d cells in all (its workspace, about 330 "
                         "bytes a cell, is made per thread at creation)",
                         o->grid_x, o->grid_y, WRC_EXACT_GRID_MAX, WRC_EXACT_CELLS_MAX);
    return WRC_OK;
}

/* FASTSIM2's tables or the exact theory's workspace, as cfg->theory needs. */
static wrc_status theory_memory_init(const wrc_config *cfg, wrc_workspace *ws, wrc_error *err)
{
    if (cfg->theory == WRC_THEORY_FASTSIM2) {
        size_t doubles = wrc__fastsim2_tables_doubles(cfg->grid_x, cfg->grid_y);
        fastsim2_mem *m = malloc(sizeof *m + doubles * sizeof(double));
        if (!m)
            return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not allocate FASTSIM2's tables");
        wrc__fastsim2_tables_init(&m->tables, m->data, cfg->grid_x, cfg->grid_y, cfg->bound);
        ws->fastsim2 = m;
    } else if (cfg->theory == WRC_THEORY_EXACT) {
        wrc_exact_options eo;
        wrc__exact_options_init(&eo);
        eo.grid_x = cfg->grid_x;
        eo.grid_y = cfg->grid_y;
        size_t bytes = wrc__exact_workspace_size(&eo);
        exact_mem *m = bytes ? malloc(sizeof *m + bytes) : NULL;
        if (!m)
            return wrc__fail(err, WRC_OUT_OF_MEMORY, "", (double)bytes,
                             "could not allocate the exact theory's workspace (%zu bytes)", bytes);
        m->options = eo;
        ws->exact = m;
        return wrc__exact_workspace_init(&eo, m->data, bytes, err);
    }
    return WRC_OK;
}

void wrc__solve_one(const wrc_config *cfg, const wrc_contact *c, size_t k, wrc_result *out,
                    const wrc_cells *cells)
{
    wrc_prepared p;
    wrc__prepare(cfg, c, &p, NULL);
    size_t o = wrc__cell_offset(cfg, k);
    double *px = cells && cells->px ? cells->px + o : NULL;
    double *py = cells && cells->py ? cells->py + o : NULL;
    unsigned char *slip = cells && cells->slip ? cells->slip + o : NULL;
    if (cfg->precision == WRC_PRECISION_FLOAT)
        wrc__fastsim_ref_float(cfg, &p, out, px, py, slip);
    else
        wrc__fastsim_ref(cfg, &p, out, px, py, slip);
}

#define WRC_CHUNK_CONTACTS 256
#define WRC_CHUNK_ROWS 4096
/* Prepared contacts a workspace holds (72 + 88 bytes each): up to this many, a batch's
 * checks prepare it too; past it, each span is checked again as it is prepared. */
#define WRC_HELD_CONTACTS 1024

wrc_status wrc__workspace_init(const wrc_config *cfg, wrc_workspace *ws, wrc_error *err)
{
    size_t chunk = WRC_CHUNK_ROWS / (size_t)cfg->grid_y;
    ws->chunk = chunk < 1 ? 1 : chunk > WRC_CHUNK_CONTACTS ? WRC_CHUNK_CONTACTS : chunk;
    ws->kalker.valid = 0;
    ws->fastsim2 = ws->exact = NULL;
    /* whole chunks, so that every chunk lies inside one prepared span */
    ws->held = ws->chunk * (WRC_HELD_CONTACTS / ws->chunk > 1 ? WRC_HELD_CONTACTS / ws->chunk : 1);
    ws->prep = malloc(ws->held * sizeof *ws->prep);
    ws->checked = malloc(ws->held * sizeof *ws->checked);
    ws->rows = malloc(ws->chunk * (size_t)cfg->grid_y * sizeof *ws->rows);
    ws->scratch = malloc(wrc__scratch_doubles(ws->chunk * (size_t)cfg->grid_y) * sizeof(double));
    if (!ws->prep || !ws->checked || !ws->rows || !ws->scratch) {
        wrc__workspace_free(ws);
        return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not allocate the workspace");
    }
    wrc__clear_error(&ws->error);
    wrc_status s = theory_memory_init(cfg, ws, err);
    if (s)
        wrc__workspace_free(ws);
    return s;
}

void wrc__workspace_free(wrc_workspace *ws)
{
    free(ws->prep);
    free(ws->checked);
    free(ws->rows);
    free(ws->scratch);
    free(ws->fastsim2);
    free(ws->exact);
    ws->fastsim2 = ws->exact = NULL;
    ws->prep = NULL;
    ws->checked = NULL;
    ws->rows = NULL;
    ws->scratch = NULL;
}

void wrc__fastsim2_rows_ws(const wrc_config *cfg, const wrc_workspace *ws,
                           const wrc_prepared *prep, size_t first, size_t end,
                           wrc_row_sum *rows)
{
    const fastsim2_mem *m = ws->fastsim2;
    cfg->fastsim2_rows(cfg, &m->tables, prep, first, end, rows);
}

void wrc__fastsim2_row_ws(const wrc_config *cfg, const wrc_workspace *ws,
                          const wrc_prepared *p, int r, wrc_row_sum *s, double *px, double *py,
                          unsigned char *slip)
{
    const fastsim2_mem *m = ws->fastsim2;
    wrc__fastsim2_row(cfg, &m->tables, p, r, s, px, py, slip);
}

/* This contact's block of each wanted cell array (NULL where not wanted). */
typedef struct cell_block {
    double *px, *py;
    unsigned char *slip;
} cell_block;
static cell_block block_of(const wrc_config *cfg, const wrc_cells *cells, size_t k)
{
    size_t o = wrc__cell_offset(cfg, k);
    cell_block b = {cells && cells->px ? cells->px + o : NULL,
                    cells && cells->py ? cells->py + o : NULL,
                    cells && cells->slip ? cells->slip + o : NULL};
    return b;
}

/* FASTSIM2's lanes kernel runs this batch (no per-cell output wanted). */
static int fastsim2_lanes(const wrc_config *cfg, const wrc_cells *cells)
{
    return cfg->theory == WRC_THEORY_FASTSIM2 && cfg->fastsim2_rows &&
           !(cells && (cells->px || cells->py || cells->slip));
}

/* Contacts from base (validated before: their checks' values again), as many as ws->prep
 * holds, prepared into it; *span = base. Returns the end of what ws->prep now holds. */
static size_t prepare_span(const wrc_config *cfg, wrc_workspace *ws, const wrc_contact *contacts,
                           size_t n, size_t base, size_t *span)
{
    const size_t count = n - base < ws->held ? n - base : ws->held;
    wrc__prepare_validated(cfg, &contacts[base], count, ws->checked, ws->prep, &ws->kalker);
    *span = base;
    return base + count;
}

/* The first `prepared` contacts (at most ws->held) are in ws->prep already (as fast_batch). */
static void fastsim2_batch(const wrc_config *cfg, wrc_workspace *ws, const wrc_contact *contacts,
                           size_t n, size_t k0, wrc_result *results, const wrc_cells *cells,
                           size_t prepared)
{
    const fastsim2_mem *m = ws->fastsim2;
    if (fastsim2_lanes(cfg, cells)) {
        /* the lanes kernel chunk by chunk; the rows summed as wrc__fastsim2 sums them */
        const size_t n0 = (size_t)cfg->grid_y;
        size_t span = 0; /* the contact ws->prep[0] holds */
        for (size_t base = 0; base < n; base += ws->chunk) {
            size_t count = n - base < ws->chunk ? n - base : ws->chunk;
            if (base >= prepared)
                prepared = prepare_span(cfg, ws, contacts, n, base, &span);
            const wrc_prepared *p = ws->prep + (base - span);
            cfg->fastsim2_rows(cfg, &m->tables, p, 0, count * n0, ws->rows);
            for (size_t k = 0; k < count; k++)
                wrc__finish_rows(cfg, &p[k], &ws->rows[k * n0], (int)n0, &results[base + k]);
        }
        return;
    }
    for (size_t k = 0; k < n; k++) {
        wrc_prepared p;
        wrc__prepare(cfg, &contacts[k], &p, &ws->kalker);
        cell_block b = block_of(cfg, cells, k0 + k);
        wrc__fastsim2(cfg, &m->tables, &p, &results[k], b.px, b.py, b.slip);
    }
}

/* The exact theory contact by contact; the first failure (no convergence) ends the batch
 * with the contact's index in ws->error. */
static wrc_status exact_batch(const wrc_config *cfg, wrc_workspace *ws, const wrc_contact *contacts,
                              size_t n, size_t k0, wrc_result *results, const wrc_cells *cells)
{
    exact_mem *m = ws->exact;
    for (size_t k = 0; k < n; k++) {
        wrc_prepared p;
        wrc__prepare(cfg, &contacts[k], &p, &ws->kalker);
        wrc_exact_input in;
        wrc__exact_input_of(&contacts[k], &p, &in);
        cell_block b = block_of(cfg, cells, k0 + k);
        wrc_exact_cells ec = {b.px, b.py, NULL, NULL, NULL, b.slip};
        wrc_exact_result er;
        wrc_error e;
        wrc_status s = wrc__exact_solve(&m->options, &in, m->data, &er, &ec, &e);
        if (s) {
            char field[64];
            snprintf(field, sizeof field, "contacts[%zu]", k0 + k);
            return wrc__fail(&ws->error, s, field, e.value, "%s: %s", field, e.message);
        }
        wrc__exact_to_result(&er, &p, &results[k]);
    }
    return WRC_OK;
}

void wrc__spoil_batch(const wrc_config *cfg, size_t n, wrc_result *results,
                      const wrc_cells *cells)
{
    for (size_t k = 0; k < n; k++) {
        wrc_result *r = &results[k];
        r->fx = r->fy = r->mz = r->adhesion = r->a = r->b = NAN;
        r->c11 = r->c22 = r->c23 = NAN;
    }
    size_t total = wrc__cell_offset(cfg, n);
    for (size_t i = 0; cells && i < total; i++) {
        if (cells->px)
            cells->px[i] = NAN;
        if (cells->py)
            cells->py[i] = NAN;
        if (cells->slip)
            cells->slip[i] = 0;
    }
}

/* FASTSIM's fast kernel chunk by chunk. The first `prepared` contacts (at most ws->held)
 * have their Hertz parts in ws->prep already; the rest are prepared a span at a time. */
static void fast_batch(const wrc_config *cfg, wrc_workspace *ws, const wrc_contact *contacts,
                       size_t n, wrc_result *results, size_t prepared)
{
    /* the kernel finishes whole contacts itself (the bits of rows + wrc__finish_rows) */
    wrc_contacts_fn whole = wrc__contacts_kernel(cfg);
    size_t span = 0; /* the contact ws->prep[0] holds */
    for (size_t base = 0; base < n; base += ws->chunk) {
        size_t count = n - base < ws->chunk ? n - base : ws->chunk;
        if (base >= prepared)
            prepared = prepare_span(cfg, ws, contacts, n, base, &span);
        whole(cfg, ws->prep + (base - span), count, &results[base], ws->scratch);
    }
}

/* The fast kernel of the handle's precision where it runs this batch, else NULL. */
static wrc_rows_fn fast_rows(const wrc_config *cfg, const wrc_cells *cells)
{
    if (cfg->theory != WRC_THEORY_FASTSIM || (cells && (cells->px || cells->py || cells->slip)))
        return NULL;
    return cfg->precision == WRC_PRECISION_FLOAT ? cfg->rows_float : cfg->rows_double;
}

wrc_status wrc__solve_batch(const wrc_config *cfg, wrc_workspace *ws,
                            const wrc_contact *contacts, size_t n, size_t k0,
                            wrc_result *results, const wrc_cells *cells)
{
    if (cfg->theory == WRC_THEORY_EXACT)
        return exact_batch(cfg, ws, contacts, n, k0, results, cells);
    if (cfg->theory == WRC_THEORY_FASTSIM2) {
        fastsim2_batch(cfg, ws, contacts, n, k0, results, cells, 0);
        return WRC_OK;
    }
    wrc_rows_fn rows = fast_rows(cfg, cells);
    if (!rows) {
        for (size_t k = 0; k < n; k++)
            wrc__solve_one(cfg, &contacts[k], k0 + k, &results[k], cells);
        return WRC_OK;
    }
    fast_batch(cfg, ws, contacts, n, results, 0);
    return WRC_OK;
}

/* Every contact checked before anything is written, so a failure leaves no half batch;
 * the first `held` prepared into ws->prep from what their checks computed. */
static wrc_status validate_prepare_first(const wrc_config *cfg, wrc_workspace *ws,
                                         const wrc_contact *contacts, size_t n, size_t held,
                                         wrc_error *err)
{
    if (wrc__check_prepare_range(cfg, contacts, 0, n, held, ws->prep, ws->checked,
                                 &ws->kalker, err) < n)
        return err->status;
    return WRC_OK;
}

#if defined(__GNUC__)
#define WRC_BATCH_NOINLINE __attribute__((noinline))
#else
#define WRC_BATCH_NOINLINE
#endif

/* A call of one contact through FASTSIM's fast kernel: checked and prepared in one step
 * (the record kept in registers), then solved, without the batch's loops, in one function
 * with one frame (prepare.c, or prepare_avx2.c's build of it on the AVX2 kernel). */
static wrc_status solve_one_fast(const wrc_config *cfg, wrc_workspace *ws, const wrc_contact *c,
                                 wrc_result *result, wrc_error *err)
{
#ifdef WRC_HAVE_AVX2_KERNEL
    if (cfg->kernel == WRC_KERNEL_AVX2) /* wrc__prepare_in_lanes(), without its call */
        return wrc__solve_one_avx2(cfg, ws, c, result, err);
#endif
    return wrc__solve_one_scalar(cfg, ws, c, result, err);
}

/* A batch (or one contact that the fast kernel does not run): every contact checked
 * first, then solved. */
static WRC_BATCH_NOINLINE wrc_status validate_and_solve_batch(const wrc_config *cfg,
                                                              wrc_workspace *ws,
                                                              const wrc_contact *contacts,
                                                              size_t n, wrc_result *results,
                                                              const wrc_cells *cells,
                                                              wrc_error *err)
{
    wrc_rows_fn rows = fast_rows(cfg, cells);
    const int lanes2 = fastsim2_lanes(cfg, cells);
    const size_t held = rows || lanes2 ? (n < ws->held ? n : ws->held) : 0;
    wrc_status s = validate_prepare_first(cfg, ws, contacts, n, held, err);
    if (s)
        return s;
    if (rows) {
        fast_batch(cfg, ws, contacts, n, results, held);
        return WRC_OK;
    }
    if (lanes2) { /* FASTSIM2's lanes kernel, its first chunk prepared with the checks too */
        fastsim2_batch(cfg, ws, contacts, n, 0, results, cells, held);
        return WRC_OK;
    }
    s = wrc__solve_batch(cfg, ws, contacts, n, 0, results, cells);
    if (s) { /* the exact theory did not converge on a contact: the batch is spoilt whole */
        wrc__spoil_batch(cfg, n, results, cells);
        *err = ws->error;
    }
    return s;
}

wrc_status wrc__validate_and_solve(const wrc_config *cfg, wrc_workspace *ws,
                                   const wrc_contact *contacts, size_t n, wrc_result *results,
                                   const wrc_cells *cells, wrc_error *err)
{
    /* two tail calls, so that one contact a call sets up no frame here */
    if (n == 1 && fast_rows(cfg, cells))
        return solve_one_fast(cfg, ws, contacts, results, err);
    return validate_and_solve_batch(cfg, ws, contacts, n, results, cells, err);
}

/* One contact that the fast kernel does not run. Apart, so that the fast one's call can be a
 * jump (this call's seventh argument goes on the stack: a frame). */
static WRC_BATCH_NOINLINE wrc_status solve_one_as_batch(const wrc_config *cfg,
                                                       wrc_workspace *ws,
                                                       const wrc_contact *contact,
                                                       wrc_result *result, wrc_error *err)
{
    return validate_and_solve_batch(cfg, ws, contact, 1, result, NULL, err);
}

wrc_status wrc__validate_and_solve_one(void *state, const wrc_config *cfg,
                                       const wrc_contact *contact, wrc_result *result,
                                       wrc_error *err)
{
    if (fast_rows(cfg, NULL))
        return solve_one_fast(cfg, state, contact, result, err);
    return solve_one_as_batch(cfg, state, contact, result, err);
}
