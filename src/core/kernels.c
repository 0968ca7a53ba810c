/* SPDX-License-Identifier: Apache-2.0 */
/* Choosing the FASTSIM kernel from the table of those built, and its column tables. */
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

#ifdef WRC_COUNT_DIVIDER
_Thread_local unsigned long long wrc__divider_lanes;
#endif

static int always(void)
{
    return 1;
}

/* The FASTSIM kernels per instruction set, slowest first. An entry exists only where its
 * code is built, so no build refers to a kernel it lacks. */
typedef struct kernel_entry {
    wrc_kernel id;
    const char *name;
    int (*runs_here)(void); /* the CPU has the instructions */
    wrc_rows_fn rows_double, rows_float; /* NULL: the reference kernel */
    wrc_contacts_fn contacts_double, contacts_float; /* the same, whole contacts finished */
    wrc_fastsim2_rows_fn fastsim2_rows;  /* FASTSIM2's lanes kernel (NULL: reference) */
} kernel_entry;

static const kernel_entry kernel_table[] = {
    {WRC_KERNEL_REFERENCE, "reference", always, NULL, NULL, NULL, NULL, NULL},
    {WRC_KERNEL_GENERIC, "generic", always, wrc__rows_generic, wrc__rows_generic_float,
     wrc__rows_generic_contacts, wrc__rows_generic_float_contacts, wrc__fastsim2_rows_generic},
#ifdef WRC_HAVE_AVX2_KERNEL
    {WRC_KERNEL_AVX2, "avx2", wrc__cpu_has_avx2, wrc__rows_avx2, wrc__rows_avx2_float,
     wrc__rows_avx2_contacts, wrc__rows_avx2_float_contacts, wrc__fastsim2_rows_avx2},
#endif
};
enum { KERNEL_ENTRIES = sizeof kernel_table / sizeof kernel_table[0] };

static const kernel_entry *kernel_entry_of(wrc_kernel k)
{
    for (int i = 0; i < KERNEL_ENTRIES; i++)
        if (kernel_table[i].id == k)
            return &kernel_table[i];
    return NULL;
}

wrc_status wrc__choose_kernel(wrc_kernel asked, wrc_config *cfg, wrc_error *err)
{
    const kernel_entry *e = NULL;
    if (asked == WRC_KERNEL_AUTO) {
        /* the fastest that runs here: the last such entry */
        for (int i = 0; i < KERNEL_ENTRIES; i++)
            if (kernel_table[i].id != WRC_KERNEL_REFERENCE && kernel_table[i].runs_here())
                e = &kernel_table[i];
    } else {
        e = kernel_entry_of(asked);
        if (!e)
            return wrc__fail(err, WRC_UNSUPPORTED, "options.kernel", (double)asked,
                             "options.kernel = %d: this build has no such kernel", (int)asked);
        if (!e->runs_here())
            return wrc__fail(err, WRC_UNSUPPORTED, "options.kernel", (double)asked,
                             "options.kernel = %s: this CPU lacks its instructions", e->name);
    }
    if (!e)
        e = kernel_entry_of(WRC_KERNEL_REFERENCE);
    cfg->kernel = e->id;
    cfg->rows_double = e->rows_double;
    cfg->rows_float = e->rows_float;
    cfg->contacts_double = e->contacts_double;
    cfg->contacts_float = e->contacts_float;
    cfg->fastsim2_rows = e->fastsim2_rows;
    return WRC_OK;
}

const char *wrc__kernel_name(wrc_kernel k)
{
    const kernel_entry *e = kernel_entry_of(k);
    return e ? e->name : "reference";
}

/* The kernels' tables in precision T (double or float) from the double ones of t:
 * columns m0 entries, rows n0 plus WRC_LANE_PAD (0: finite, never used). */
#define LANE_TABLES_FILL(lt, T, mem, m0, n0)                                       \
    do {                                                                        \
        T *p_ = (T *)(mem);                                                     \
        const size_t rows_ = (size_t)(n0) + WRC_LANE_PAD;                       \
        (lt).xr = p_, (lt).xc = p_ + (m0), (lt).cb[0] = p_ + 2 * (m0);          \
        (lt).cb[1] = p_ + 3 * (m0), (lt).cb2[0] = p_ + 4 * (m0);                \
        (lt).cb2[1] = p_ + 5 * (m0);                                            \
        (lt).two_inv_m0 = (T)2 / (T)(m0), (lt).two_inv_n0 = (T)2 / (T)(n0);     \
        (lt).yb = p_ + 6 * (m0), (lt).sq = (lt).yb + rows_;                     \
        (lt).rowb[WRC_BOUND_ELLIPTIC] = (lt).sq;                                \
        (lt).rowb[WRC_BOUND_PARABOLIC] = (lt).sq + rows_;                       \
        for (int j_ = 0; j_ < (m0); j_++) {                                     \
            (lt).xr[j_] = (T)t->xr[j_];                                         \
            (lt).xc[j_] = (T)t->xc[j_];                                         \
            for (int b_ = 0; b_ < 2; b_++) {                                    \
                (lt).cb[b_][j_] = (T)t->cb[b_][j_];                             \
                (lt).cb2[b_][j_] = (lt).cb[b_][j_] * (lt).cb[b_][j_];           \
            }                                                                   \
        }                                                                       \
        for (size_t r_ = 0; r_ < rows_; r_++) {                                 \
            int in_ = r_ < (size_t)(n0);                                        \
            (lt).yb[r_] = in_ ? (T)t->yb[r_] : 0;                               \
            (lt).sq[r_] = in_ ? (T)t->sq[r_] : 0;                               \
            (lt).rowb[WRC_BOUND_PARABOLIC][r_] = in_ ? (T)t->rs[r_] : 0;        \
        }                                                                       \
    } while (0)

static size_t lane_table_entries(int m0, int n0)
{
    return 6 * (size_t)m0 + 3 * ((size_t)n0 + WRC_LANE_PAD);
}

wrc_tables *wrc__tables_create(int m0, int n0)
{
    wrc_tables *t = calloc(1, sizeof *t);
    double *mem = malloc((4 * (size_t)m0 + 3 * (size_t)n0) * sizeof *mem);
    const size_t lanes = lane_table_entries(m0, n0);
    void *lanes_mem = malloc(lanes * (sizeof(double) + sizeof(float)));
    if (!t || !mem || !lanes_mem) {
        free(t);
        free(mem);
        free(lanes_mem);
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
    t->lanes_mem = lanes_mem;
    LANE_TABLES_FILL(t->lanes_double, double, lanes_mem, m0, n0);
    LANE_TABLES_FILL(t->lanes_float, float, (double *)lanes_mem + lanes, m0, n0);
    return t;
}

void wrc__tables_free(wrc_tables *t)
{
    if (!t)
        return;
    free(t->xr);
    free(t->lanes_mem);
    free(t);
}
