/* Choosing the FASTSIM kernel, its tables, and running a batch through it. */
#include <math.h>
#include <stdlib.h>

#include "internal.h"

int wrc__cpu_has_avx2(void)
{
#if defined(WRC_HAVE_AVX2_KERNEL) && (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__)
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return 0;
#endif
}

wrc_status wrc__choose_kernel(wrc_kernel asked, wrc_config *cfg, wrc_error *err)
{
    wrc_kernel k = asked;
    if (k == WRC_KERNEL_AUTO)
        k = wrc__cpu_has_avx2() ? WRC_KERNEL_AVX2 : WRC_KERNEL_GENERIC;
    if (k == WRC_KERNEL_AVX2 && !wrc__cpu_has_avx2())
        return wrc__fail(err, WRC_UNSUPPORTED, "options.kernel", (double)asked,
                         "options.kernel = AVX2: this CPU (or this build) has no AVX2 and FMA");
    cfg->kernel = k;
    cfg->rows_double = k == WRC_KERNEL_AVX2 ? wrc__rows_avx2 : k == WRC_KERNEL_GENERIC ? wrc__rows_generic : NULL;
    cfg->rows_float = k == WRC_KERNEL_AVX2 ? wrc__rows_avx2_float
                      : k == WRC_KERNEL_GENERIC ? wrc__rows_generic_float : NULL;
#ifndef WRC_HAVE_AVX2_KERNEL
    if (k == WRC_KERNEL_AVX2)
        cfg->rows_double = cfg->rows_float = NULL;
#endif
    return WRC_OK;
}

const char *wrc__kernel_name(wrc_kernel k)
{
    return k == WRC_KERNEL_AVX2 ? "avx2" : k == WRC_KERNEL_GENERIC ? "generic" : "reference";
}

wrc_tables *wrc__tables_create(int m0, int n0)
{
    wrc_tables *t = calloc(1, sizeof *t);
    double *mem = malloc((4 * (size_t)m0 + 3 * (size_t)n0) * sizeof *mem);
    if (!t || !mem) {
        free(t);
        free(mem);
        return NULL;
    }
    t->xr = mem;
    t->xc = mem + m0;
    t->cb[WRC_BOUND_ELLIPTIC] = mem + 2 * m0;
    t->cb[WRC_BOUND_PARABOLIC] = mem + 3 * m0;
    for (int j = 0; j < m0; j++) {
        double xr = (double)(m0 - 2 * (j + 1)) / m0;
        t->xr[j] = xr;
        t->xc[j] = xr + 1.0 / m0;
        t->cb[WRC_BOUND_PARABOLIC][j] = 1.0 - xr * xr;
        t->cb[WRC_BOUND_ELLIPTIC][j] = sqrt(1.0 - xr * xr);
    }
    t->yb = mem + 4 * m0;
    t->rs = t->yb + n0;
    t->sq = t->rs + n0;
    for (int r = 0; r < n0; r++) {
        double yb = (double)(2 * r + 1 - n0) / n0;
        t->yb[r] = yb;
        t->rs[r] = 1.0 - yb * yb;
        t->sq[r] = sqrt(1.0 - yb * yb);
    }
    return t;
}

void wrc__tables_free(wrc_tables *t)
{
    if (!t)
        return;
    free(t->xr);
    free(t);
}

#define WRC_CHUNK_CONTACTS 256
#define WRC_CHUNK_ROWS 4096

wrc_status wrc__workspace_init(const wrc_config *cfg, wrc_workspace *ws, wrc_error *err)
{
    size_t chunk = WRC_CHUNK_ROWS / (size_t)cfg->grid_y;
    ws->chunk = chunk < 1 ? 1 : chunk > WRC_CHUNK_CONTACTS ? WRC_CHUNK_CONTACTS : chunk;
    ws->kalker.valid = 0;
    ws->prep = malloc(ws->chunk * sizeof *ws->prep);
    ws->rows = malloc(ws->chunk * (size_t)cfg->grid_y * sizeof *ws->rows);
    ws->scratch = malloc(wrc__scratch_doubles(ws->chunk * (size_t)cfg->grid_y) * sizeof(double));
    if (!ws->prep || !ws->rows || !ws->scratch) {
        wrc__workspace_free(ws);
        return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not allocate the workspace");
    }
    return WRC_OK;
}

void wrc__workspace_free(wrc_workspace *ws)
{
    free(ws->prep);
    free(ws->rows);
    free(ws->scratch);
    ws->prep = NULL;
    ws->rows = NULL;
    ws->scratch = NULL;
}

void wrc__solve_batch(const wrc_config *cfg, wrc_workspace *ws, const wrc_contact *contacts,
                      size_t n, size_t k0, wrc_result *results, const wrc_cells *cells)
{
    wrc_rows_fn rows = cfg->precision == WRC_PRECISION_FLOAT ? cfg->rows_float : cfg->rows_double;
    int want_cells = cells && (cells->px || cells->py || cells->slip);
    if (!rows || want_cells) {
        for (size_t k = 0; k < n; k++)
            wrc__solve_one(cfg, &contacts[k], k0 + k, &results[k], cells);
        return;
    }
    const size_t n0 = (size_t)cfg->grid_y;
    for (size_t base = 0; base < n; base += ws->chunk) {
        size_t count = n - base < ws->chunk ? n - base : ws->chunk;
        for (size_t k = 0; k < count; k++)
            wrc__prepare(cfg, &contacts[base + k], &ws->prep[k], &ws->kalker);
        rows(cfg, ws->prep, 0, count * n0, ws->rows, ws->scratch);
        for (size_t k = 0; k < count; k++)
            wrc__finish_rows(cfg, &ws->prep[k], &ws->rows[k * n0], (int)n0, &results[base + k]);
    }
}
