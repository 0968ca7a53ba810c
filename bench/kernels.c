/* SPDX-License-Identifier: Apache-2.0 */
/* bench kernels: each FASTSIM kernel against the machine's own limit for this work.
 *
 * The floor: the divisions, square roots and multiply-adds a contact needs, at the
 * throughput this machine sustains for each (measured here, in this run, with independent
 * operations in flight: the vector width of the widest instruction set the CPU has; again
 * just before each row of the table, since they move within a run).
 * FASTSIM needs per cell about 9 add/multiply-class operations and, where the cell slips,
 * one square root and one division (not at the trailing edge, whose bound is exactly 0);
 * the Hertz part needs one cube root (the cheaper of libm's cbrt and the library's own
 * wrc__cbrt, measured) and about 12 scalar divisions (its validation included).
 * Divisions and square roots share the divider; multiply-adds run on the other pipes, so
 * the floor is the larger of the two sums, not their total. Slipping cells are counted on
 * the same contacts, by the reference kernel's per-cell output. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "cube_root.h"
#include "fastsim2.h"
#include "internal.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define HAVE_X86 1
#endif

static volatile double sink;

/* Seconds per element of each operation, as vectors of the widest ISA here. */
typedef struct unit_costs {
    double div, sqrt, fma, scalar_div, cbrt; /* cbrt: the cheaper of libm's and the library's */
    double libm_cbrt, own_cbrt;
} unit_costs;

/* Each cost is the minimum over SAMPLES short samples of OPS / SAMPLES elements: a sample
 * that another process interrupted only ever reads slower, so the minimum is the
 * machine's rate and one preemption cannot move it. Every chain's result reaches `sink`,
 * so none is dead code. */
enum { OPS = 1 << 20, SAMPLES = 16, SAMPLE_OPS = OPS / SAMPLES };

/* The minimum seconds per element of BODY, run `iters` times per sample, `per` elements
 * an iteration. */
#define MIN_COST(out, iters, per, BODY)                                        \
    do {                                                                       \
        double best_ = INFINITY;                                               \
        for (int s_ = 0; s_ < SAMPLES; s_++) {                                 \
            double t0_ = bench_now();                                          \
            for (int k = 0; k < (iters); k++)                                  \
                BODY;                                                          \
            double dt_ = bench_now() - t0_;                                    \
            best_ = dt_ < best_ ? dt_ : best_;                                 \
        }                                                                      \
        (out) = best_ / ((double)(iters) * (per));                             \
    } while (0)

#ifdef HAVE_X86
__attribute__((target("avx2,fma"))) static void avx2_costs_double(unit_costs *c)
{
    __m256d a[8], f[10], d = _mm256_set1_pd(1.0000001), z = _mm256_set1_pd(1e-9);
    for (int i = 0; i < 8; i++)
        a[i] = _mm256_set1_pd(1.0 + i);
    for (int i = 0; i < 10; i++)
        f[i] = _mm256_set1_pd(0.5 + i);
    MIN_COST(c->div, SAMPLE_OPS / 32, 32, for (int i = 0; i < 8; i++) a[i] = _mm256_div_pd(a[i], d));
    /* the add hides under the sqrt */
    MIN_COST(c->sqrt, SAMPLE_OPS / 32, 32,
             for (int i = 0; i < 8; i++) a[i] = _mm256_sqrt_pd(_mm256_add_pd(a[i], z)));
    MIN_COST(c->fma, SAMPLE_OPS / 40, 40,
             for (int i = 0; i < 10; i++) f[i] = _mm256_fmadd_pd(f[i], d, z));
    double s = 0;
    for (int i = 0; i < 8; i++)
        s += a[i][0];
    for (int i = 0; i < 10; i++)
        s += f[i][0];
    sink = s;
}

__attribute__((target("avx2,fma"))) static void avx2_costs_float(unit_costs *c)
{
    __m256 a[8], f[10], d = _mm256_set1_ps(1.0000001f), z = _mm256_set1_ps(1e-9f);
    for (int i = 0; i < 8; i++)
        a[i] = _mm256_set1_ps(1.0f + (float)i);
    for (int i = 0; i < 10; i++)
        f[i] = _mm256_set1_ps(0.5f + (float)i);
    MIN_COST(c->div, SAMPLE_OPS / 64, 64, for (int i = 0; i < 8; i++) a[i] = _mm256_div_ps(a[i], d));
    MIN_COST(c->sqrt, SAMPLE_OPS / 64, 64,
             for (int i = 0; i < 8; i++) a[i] = _mm256_sqrt_ps(_mm256_add_ps(a[i], z)));
    MIN_COST(c->fma, SAMPLE_OPS / 80, 80,
             for (int i = 0; i < 10; i++) f[i] = _mm256_fmadd_ps(f[i], d, z));
    double s = 0;
    for (int i = 0; i < 8; i++)
        s += (double)a[i][0];
    for (int i = 0; i < 10; i++)
        s += (double)f[i][0];
    sink = s;
}
#endif

/* Plain C with independent chains: what the compiler makes of it at the baseline ISA. */
static void generic_costs(int single, unit_costs *c)
{
    enum { C = 8 };
    double a[C], f[C], d = 1.0000001, z = 1e-9;
    for (int i = 0; i < C; i++)
        a[i] = f[i] = 1.0 + i;
    MIN_COST(c->div, SAMPLE_OPS / C, C,
             for (int i = 0; i < C; i++) a[i] = single ? (double)((float)a[i] / (float)d)
                                                       : a[i] / d);
    MIN_COST(c->sqrt, SAMPLE_OPS / C, C, for (int i = 0; i < C; i++) a[i] = sqrt(a[i] + z));
    MIN_COST(c->fma, SAMPLE_OPS / C, C, for (int i = 0; i < C; i++) f[i] = f[i] * d + z);
    double s = 0;
    for (int i = 0; i < C; i++)
        s += a[i] + f[i];
    sink = s;
}

static void scalar_costs(unit_costs *c)
{
    double s = 0;
    MIN_COST(c->scalar_div, SAMPLE_OPS / 8, 1, s += 1.0 / (1.5 + k * 1e-9));
    MIN_COST(c->libm_cbrt, SAMPLE_OPS / 8, 1, s += cbrt(1.5 + k * 1e-9));
    MIN_COST(c->own_cbrt, SAMPLE_OPS / 8, 1, s += wrc__cbrt(1.5 + k * 1e-9));
    /* the floor's cube root is the cheapest one at hand: the library's own replaced libm's */
    c->cbrt = fmin(c->libm_cbrt, c->own_cbrt);
    sink = s;
}

static void measure_costs(int single, unit_costs *c)
{
#ifdef HAVE_X86
    if (wrc__cpu_has_avx2()) {
        if (single)
            avx2_costs_float(c);
        else
            avx2_costs_double(c);
        scalar_costs(c);
        return;
    }
#endif
    generic_costs(single, c);
    scalar_costs(c);
}

/* The stream's slip map by the reference kernel: slip[k m0 n0 + r m0 + j]. */
typedef struct slip_map {
    unsigned char *slip;
    size_t n;
    int grid;
    double per_contact; /* slipping cells per contact; -1 on a failure */
    double slip_first;  /* of contact 0, the one a 1-contact call times */
    /* the same without the trailing edge column: its traction bound is exactly 0, so the
     * reference marks its cells slipping, but no kernel needs a square root or a
     * division there (the fast kernel peels that column) */
    double divided, divided_first;
} slip_map;

static slip_map slipping_cells(int grid, const wrc_contact *c, size_t n)
{
    wrc_options o;
    wrc_options_init(&o);
    o.backend = "serial";
    o.grid_x = o.grid_y = grid;
    wrc_solver *s = NULL;
    slip_map m = {malloc(n * (size_t)grid * (size_t)grid), n, grid, -1, -1, -1, -1};
    wrc_result *r = malloc(n * sizeof *r);
    wrc_error e;
    if (!m.slip || !r)
        bench_fail("kernels", "out of memory");
    else if (wrc_solver_create(&o, &s, &e) != WRC_OK)
        bench_fail("kernels", "serial: %s", e.message);
    else if (wrc_solve(s, c, n, r, &(wrc_cells){NULL, NULL, m.slip}) != WRC_OK)
        bench_fail("kernels", "serial: %s", wrc_solver_last_error(s)->message);
    else {
        const size_t cells = (size_t)grid * (size_t)grid;
        size_t count = 0, edge = 0, count0 = 0, edge0 = 0;
        for (size_t i = 0; i < n * cells; i++) {
            count += m.slip[i];
            edge += i % (size_t)grid == (size_t)grid - 1 ? m.slip[i] : 0;
            if (i + 1 == cells)
                count0 = count, edge0 = edge;
        }
        m.per_contact = (double)count / (double)n;
        m.divided = (double)(count - edge) / (double)n;
        m.slip_first = (double)count0;
        m.divided_first = (double)(count0 - edge0);
    }
    wrc_solver_destroy(s);
    free(r);
    return m;
}

/* The fast kernel's divider width (src/core/fast_*.c, simd.h, batch.c): the rows of a
 * vector (AVX2: of a 128-bit half, VRATIO_SQRT), contacts in chunks of at most 256 and
 * 4096 rows. */
static int kernel_lanes(const char *kernel, int single)
{
#if defined(__x86_64__)
    if (strcmp(kernel, "avx2") == 0)
        return single ? 4 : 2;
    if (strcmp(kernel, "generic") == 0)
        return single ? 4 : 2;
#else
    (void)kernel;
    (void)single;
#endif
    return 1;
}

/* Divider lanes (one sqrt and one division each) of the vector (or half) of rows [l0, l0 +
 * live): the kernel runs them for all vw lanes at a cell where any of its rows slips, but for
 * the trailing edge column (fast_kernel.h; the bench's contacts have f > 0). */
static double vector_lanes(const slip_map *m, size_t row0, size_t l0, size_t live, int vw)
{
    const size_t m0 = (size_t)m->grid;
    double lanes = 0;
    for (size_t j = 0; j + 1 < m0; j++) {
        int any = 0;
        for (size_t l = l0; l < l0 + live && !any; l++)
            any = m->slip[(row0 + l) * m0 + j]; /* rows of the chunk, row-major cells */
        lanes += any ? (double)vw : 0;
    }
    return lanes;
}

/* Divider lanes per contact that kernel `name` executes on the first n contacts of the
 * slip map: its vectors replayed on the reference's slip pattern. */
static double executed_lanes(const slip_map *m, size_t n, const char *name, int single)
{
    const size_t vw = (size_t)kernel_lanes(name, single), n0 = (size_t)m->grid;
    size_t chunk = 4096 / n0;
    chunk = chunk < 1 ? 1 : chunk > 256 ? 256 : chunk;
    double lanes = 0;
    for (size_t base = 0; base < n; base += chunk) {
        const size_t count = n - base < chunk ? n - base : chunk, len = count * n0;
        for (size_t l = 0; l < len; l += vw)
            lanes += vector_lanes(m, base * n0, l, len - l < vw ? len - l : vw, (int)vw);
    }
    return lanes / (double)n;
}

/* The serial backend's options for one kernel, precision and n x n grid. */
static wrc_options serial_kernel_options(wrc_kernel kernel, wrc_precision prec, int grid)
{
    wrc_options o;
    wrc_options_init(&o);
    o.backend = "serial";
    o.kernel = kernel;
    o.precision = prec;
    o.grid_x = o.grid_y = grid;
    return o;
}

#ifdef WRC_COUNT_DIVIDER
/* The diagnostic build: divider lanes per contact as the kernel counted them itself, in
 * one call of n contacts on this thread (serial); -1 on a failure. */
static double counted_lanes(wrc_kernel kernel, wrc_precision prec, int grid,
                            const wrc_contact *c, size_t n, wrc_result *r)
{
    wrc_options o = serial_kernel_options(kernel, prec, grid);
    wrc_solver *s;
    if (wrc_solver_create(&o, &s, NULL) != WRC_OK)
        return -1;
    wrc__divider_lanes = 0;
    wrc_status st = wrc_solve(s, c, n, r, NULL);
    double lanes = (double)wrc__divider_lanes / (double)n;
    wrc_solver_destroy(s);
    return st == WRC_OK ? lanes : -1;
}
#endif

/* The floor of one contact: `divided` cells a square root and a division each, the Hertz
 * part's 12 scalar divisions, against 9 multiply-class operations a cell; the larger of
 * the two, plus cbrt. (The rows' a(y) / a = sqrt(1 - (y/b)^2) are the same for every
 * contact, a table of the handle: no square root a row is counted.) */
static double floor_seconds(const unit_costs *u, int grid, double divided)
{
    double cells = (double)grid * grid;
    double divider = divided * (u->div + u->sqrt) + 12 * u->scalar_div;
    double pipes = 9.0 * cells * u->fma;
    return fmax(divider, pipes) + u->cbrt;
}

/* Median seconds of one call of n contacts on one kernel; -1 with a message on a failure. */
static double time_kernel(wrc_kernel kernel, wrc_precision prec, int grid, const wrc_contact *c,
                          size_t n, wrc_result *r, double seconds, const char **name)
{
    wrc_options o = serial_kernel_options(kernel, prec, grid);
    wrc_solver *s;
    wrc_error e;
    if (wrc_solver_create(&o, &s, &e) != WRC_OK) {
        bench_fail("kernels", "kernel %d: %s", (int)kernel, e.message);
        return -1;
    }
    *name = wrc_solver_kernel(s);
    double median = -1;
    if (!bench_time_solve_blocks(s, c, n, r, seconds, &median))
        bench_fail("kernels", "%s: %s", *name, wrc_solver_last_error(s)->message);
    wrc_solver_destroy(s);
    return median;
}

/* The FASTSIM kernel alone: contacts prepared once (the Hertz part, off the clock), then
 * what wrc__solve_batch() does after preparing, chunk by chunk: the kernel's whole
 * contacts (rows and their final sums). Median seconds of one pass over the n contacts;
 * -1 on a failure. This is the part of ns/contact that src/core/fast_*.c own. */
static double time_kernel_only(wrc_kernel kernel, wrc_precision prec, int grid,
                               const wrc_contact *c, size_t n, double seconds)
{
    wrc_options o;
    wrc_options_init(&o);
    o.kernel = kernel;
    o.precision = prec;
    o.grid_x = o.grid_y = grid;
    wrc_config cfg;
    wrc_workspace ws;
    wrc_error e;
    if (wrc__config_from_options(&o, NULL, &cfg, &e) != WRC_OK)
        return bench_fail("kernels", "kernel only: %s", e.message), -1;
    wrc_contacts_fn rows = prec == WRC_PRECISION_FLOAT ? cfg.contacts_float : cfg.contacts_double;
    wrc_tables *tables = wrc__tables_create(grid, grid);
    cfg.tables = tables;
    enum { CAP = 1 << 16 };
    wrc_prepared *prep = malloc(n * sizeof *prep);
    wrc_result *res = malloc(n * sizeof *res);
    double *samples = malloc(CAP * sizeof *samples), median = -1;
    if (!rows || !tables || !prep || !res || !samples ||
        wrc__workspace_init(&cfg, &ws, &e) != WRC_OK) {
        bench_fail("kernels", "kernel only: no fast kernel or out of memory");
        goto done;
    }
    for (size_t k = 0; k < n; k++)
        wrc__prepare(&cfg, &c[k], &prep[k], &ws.kalker);
    /* passes in blocks spanning BENCH_BLOCK_S, as bench_time_solve_blocks() times calls:
     * 16 passes timed together size the block */
    enum { SIZING = 16 };
    double t_sizing = bench_now();
    for (int pass = 0; pass < SIZING; pass++)
        for (size_t base = 0; base < n; base += ws.chunk)
            rows(&cfg, prep + base, n - base < ws.chunk ? n - base : ws.chunk, res + base,
                 ws.scratch);
    size_t calls = 0, block = bench_block_size((bench_now() - t_sizing) / SIZING);
    double start = bench_now();
    while (calls < CAP && (calls < 5 || bench_now() - start < seconds)) {
        double t0 = bench_now();
        for (size_t pass = 0; pass < block; pass++)
            for (size_t base = 0; base < n; base += ws.chunk)
                rows(&cfg, prep + base, n - base < ws.chunk ? n - base : ws.chunk,
                     res + base, ws.scratch);
        samples[calls++] = (bench_now() - t0) / (double)block;
    }
    median = bench_quantile(samples, calls, 0.5);
    wrc__workspace_free(&ws);
done:
    wrc__tables_free(tables);
    free(prep);
    free(res);
    free(samples);
    return median;
}

static void print_limits(const unit_costs *u)
{
    printf("Machine limits measured at the start (%s vectors; each row's floor again just "
           "before it): per element\n",
           wrc__cpu_has_avx2() ? "AVX2" : "baseline");
    for (int p = 0; p < 2; p++)
        printf("  %-6s div %.3f ns, sqrt %.3f ns, fma %.3f ns\n", p ? "float" : "double",
               u[p].div * 1e9, u[p].sqrt * 1e9, u[p].fma * 1e9);
    printf("  scalar: div %.2f ns, cbrt %.2f ns (libm %.2f, the library's %.2f)\n",
           u[0].scalar_div * 1e9, u[0].cbrt * 1e9, u[0].libm_cbrt * 1e9, u[0].own_cbrt * 1e9);
    printf("Each time below is a median over samples of consecutive calls spanning at least "
           "%.0f us each,\nso that the clock's own cost (here %.1f ns between two reads) "
           "is not counted in a call's.\n\n", BENCH_BLOCK_S * 1e6, bench_clock_cost() * 1e9);
}

/* The limits measured again after the table, against those printed before it: on a
 * shared or frequency-scaling machine they move within a run (on the 2-core EPYC by up to
 * 28 % in 3 seconds), which is why each row's floor is measured just before that row. */
static void limits_drift(const unit_costs *before)
{
    unit_costs after[2];
    measure_costs(0, &after[0]);
    measure_costs(1, &after[1]);
    printf("\nLimits re-measured after the table (each row's floor is from just before it): double "
           "div %.3f ns (%+.0f %%), sqrt %.3f ns (%+.0f %%), fma %.3f ns (%+.0f %%)\n",
           after[0].div * 1e9, 100 * (after[0].div / before[0].div - 1), after[0].sqrt * 1e9,
           100 * (after[0].sqrt / before[0].sqrt - 1), after[0].fma * 1e9,
           100 * (after[0].fma / before[0].fma - 1));
}

enum { BATCH = 64 };

/* Every kernel, precision and batch size at one grid, against the floor. */
static int kernel_rows(const bench_args *a, int grid, const wrc_contact *c, wrc_result *r,
                       FILE *json, int *first)
{
    static const wrc_kernel kernels[] = {WRC_KERNEL_REFERENCE, WRC_KERNEL_GENERIC, WRC_KERNEL_AVX2};
    static const size_t ns[] = {1, BATCH};
    slip_map map = slipping_cells(grid, c, BATCH);
    if (map.per_contact < 0) {
        free(map.slip);
        return 1;
    }
    for (int p = 0; p < 2; p++)
        for (size_t q = 0; q < 2; q++)
            for (size_t k = 0; k < 3; k++) {
                if (kernels[k] == WRC_KERNEL_AVX2 && !wrc__cpu_has_avx2())
                    continue;
                /* the floor measured again for each row, just before it: the machine's
                 * limits move within a run (limits_drift), a row's ratio is to its own */
                unit_costs u;
                measure_costs(p, &u);
                const char *name = "?";
                double sec = time_kernel(kernels[k], (wrc_precision)p, grid, c, ns[q], r,
                                         a->seconds, &name);
                if (sec < 0) {
                    free(map.slip);
                    return 1;
                }
                /* a 1-contact call times contact 0: its own slipping cells */
                double slip_q = ns[q] == 1 ? map.slip_first : map.per_contact;
                double div_q = ns[q] == 1 ? map.divided_first : map.divided;
                double per = sec / (double)ns[q], fl = floor_seconds(&u, grid, div_q);
                /* the reference kernel's divider work is per cell, not per lane group */
                double lanes = kernels[k] == WRC_KERNEL_REFERENCE
                                   ? NAN
                                   : executed_lanes(&map, ns[q], name, p) / div_q;
                double kern = kernels[k] == WRC_KERNEL_REFERENCE
                                  ? NAN
                                  : time_kernel_only(kernels[k], (wrc_precision)p, grid, c,
                                                     ns[q], a->seconds / 2);
                if (kernels[k] != WRC_KERNEL_REFERENCE && kern < 0) {
                    free(map.slip);
                    return 1;
                }
                printf("%-9s %-6s %3dx%-3d %5zu %8.1f %8.2f %11.1f %9.3f %10.1f %8.2f %9.1f",
                       name, p ? "float" : "double", grid, grid, ns[q], slip_q, lanes, per * 1e9,
                       per * 1e9 / (grid * grid), fl * 1e9, per / fl, kern / (double)ns[q] * 1e9);
#ifdef WRC_COUNT_DIVIDER
                if (kernels[k] != WRC_KERNEL_REFERENCE)
                    printf("  counted by the kernel: %.2f",
                           counted_lanes(kernels[k], (wrc_precision)p, grid, c, ns[q], r) / div_q);
#endif
                printf("\n");
                if (json)
                    fprintf(json,
                            "%s{\"kernel\": \"%s\", \"precision\": \"%s\", \"grid\": %d, "
                            "\"contacts\": %zu, \"ns_per_contact\": %.2f, \"ns_per_cell\": "
                            "%.4f, \"floor_ns\": %.2f}",
                            *first ? "" : ",\n", name, p ? "float" : "double", grid, ns[q],
                            per * 1e9, per * 1e9 / (grid * grid), fl * 1e9);
                *first = 0;
            }
    free(map.slip);
    return 0;
}

/* A batch of two materials in turn (nu 0.28 and 0.3) against the same batch of one, on
 * the default kernel, in the same run: what the Kalker cache saves. */
static int alternating_nu(const bench_args *a, const wrc_contact *c, wrc_result *r)
{
    wrc_contact alt[BATCH];
    for (size_t k = 0; k < BATCH; k++) {
        alt[k] = c[k];
        alt[k].poisson = k % 2 ? 0.3 : 0.28;
    }
    const char *name = "?";
    double one = INFINITY, two = INFINITY;
    for (int round = 0; round < 3; round++) { /* interleaved, the minimum of each */
        double t1 = time_kernel(WRC_KERNEL_AUTO, WRC_PRECISION_DOUBLE, 10, c, BATCH, r,
                                a->seconds / 3, &name);
        double t2 = time_kernel(WRC_KERNEL_AUTO, WRC_PRECISION_DOUBLE, 10, alt, BATCH, r,
                                a->seconds / 3, &name);
        if (t1 < 0 || t2 < 0)
            return 1;
        one = fmin(one, t1);
        two = fmin(two, t2);
    }
    printf("\n64 contacts at 10x10 (%s): one nu %.1f ns/contact, nu 0.28 and 0.3 in turn "
           "%.1f ns/contact: %.3fx\n",
           name, one / BATCH * 1e9, two / BATCH * 1e9, two / one);
    return 0;
}

/* Float against double on the default kernel, 1024 contacts at 10x10, interleaved rounds,
 * the minimum of each. */
static int float_vs_double(const bench_args *a)
{
    enum { N = 1024 };
    wrc_contact *c = malloc(N * sizeof *c);
    wrc_result *r = malloc(N * sizeof *r);
    int rc = c && r ? !bench_fill_contacts(a, c, N, 6) : bench_fail("kernels", "out of memory");
    const char *name = "?";
    double best[2] = {INFINITY, INFINITY};
    double kern[2] = {INFINITY, INFINITY};
    for (int round = 0; !rc && round < 3; round++)
        for (int p = 0; p < 2 && !rc; p++) {
            double t = time_kernel(WRC_KERNEL_AUTO, (wrc_precision)p, 10, c, N, r,
                                   a->seconds / 3, &name);
            double tk = t < 0 ? -1 : time_kernel_only(WRC_KERNEL_AUTO, (wrc_precision)p, 10, c,
                                                      N, a->seconds / 3);
            rc = t < 0 || tk < 0;
            best[p] = fmin(best[p], t);
            kern[p] = fmin(kern[p], tk);
        }
    if (!rc)
        printf("1024 contacts at 10x10 (%s): double %.1f ns/contact, float %.1f ns/contact: "
               "float %.2fx faster (kernel only: %.1f and %.1f ns, %.2fx)\n",
               name, best[0] / N * 1e9, best[1] / N * 1e9, best[0] / best[1], kern[0] / N * 1e9,
               kern[1] / N * 1e9, kern[0] / kern[1]);
    free(c);
    free(r);
    return rc;
}

/* A real-time loop: one 4-contact step after another, each timed. */
static int realtime_loop(const bench_args *a, const wrc_contact *c, wrc_result *r)
{
    wrc_options o;
    wrc_options_init(&o);
    o.backend = "serial";
    wrc_solver *s;
    wrc_error e;
    if (wrc_solver_create(&o, &s, &e) != WRC_OK)
        return bench_fail("kernels", "serial: %s", e.message);
    size_t steps = a->quick ? 10000 : 1000000;
    double *t = malloc(steps * sizeof *t);
    int rc = t ? 0 : bench_fail("kernels", "out of memory");
    for (size_t i = 0; !rc && i < steps; i++) {
        double t0 = bench_now();
        wrc_status st = wrc_solve(s, c + 4 * (i % 16), 4, r, NULL);
        t[i] = bench_now() - t0;
        if (st != WRC_OK)
            rc = bench_fail("kernels", "serial: %s", wrc_solver_last_error(s)->message);
    }
    if (!rc) {
        double med = bench_quantile(t, steps, 0.5), p99 = bench_quantile(t, steps, 0.99);
        double p999 = bench_quantile(t, steps, 0.999), mx = bench_quantile(t, steps, 1.0);
        printf("\n4-contact step, 10x10, serial (%s), %zu steps: median %.3f us, p99 %.3f us, "
               "p99.9 %.3f us, max %.1f us\n",
               wrc_solver_kernel(s), steps, med * 1e6, p99 * 1e6, p999 * 1e6, mx * 1e6);
    }
    free(t);
    wrc_solver_destroy(s);
    return rc;
}

#ifdef WRC_HAVE_OPENMP
/* Median seconds of a batch of n on one backend (contacts strategy); -1 on a failure. */
static double time_batch(const bench_args *a, const char *backend, const wrc_contact *c, size_t n,
                         wrc_result *r)
{
    wrc_options o;
    wrc_options_init(&o);
    o.backend = backend;
    o.strategy = WRC_STRATEGY_CONTACTS;
    o.threads = a->threads;
    wrc_solver *s;
    wrc_error e;
    bench_timing tm;
    if (wrc_solver_create(&o, &s, &e) != WRC_OK) {
        bench_fail("kernels", "%s: %s", backend, e.message);
        return -1;
    }
    double median = -1;
    if (bench_time_solve(s, c, n, r, a->seconds, 3, &tm))
        median = tm.median;
    else
        bench_fail("kernels", "%s: %s", backend, wrc_solver_last_error(s)->message);
    wrc_solver_destroy(s);
    return median;
}

/* Batches over all cores against one core, measured in the same run. */
static int openmp_batches(const bench_args *a)
{
    static const size_t sizes[] = {1024, 65536};
    size_t nmax = a->quick ? 1024 : 65536;
    wrc_contact *bc = malloc(nmax * sizeof *bc);
    wrc_result *br = malloc(nmax * sizeof *br);
    int rc = bc && br ? 0 : bench_fail("kernels", "out of memory");
    if (!rc && !bench_fill_contacts(a, bc, nmax, 4))
        rc = 1;
    for (size_t q = 0; !rc && q < (a->quick ? 1u : 2u); q++) {
        double ser = time_batch(a, "serial", bc, sizes[q], br);
        double par = ser < 0 ? -1 : time_batch(a, "openmp", bc, sizes[q], br);
        if (par < 0) {
            rc = 1;
            break;
        }
        printf("batch %zu at 10x10: serial %.1f ns/contact, openmp (contacts, all cores) "
               "%.1f ns/contact: %.2fx\n",
               sizes[q], ser / sizes[q] * 1e9, par / sizes[q] * 1e9, ser / par);
    }
    free(bc);
    free(br);
    return rc;
}
#endif

#ifdef WRC_COUNT_DIVIDER
/* FASTSIM2's divider work against FASTSIM's, as the diagnostic build counts it on n of
 * these contacts (serial, 10x10, the fastest kernels here): FASTSIM2's square-root and
 * division lanes, FASTSIM's lanes of one of each, priced at this run's costs (the floor
 * of the divider work alone, lanes wasted in a vector included); and what they would be
 * without lane waste, from FASTSIM2's own slip map (a crossing: a root and a division, its
 * slip point another of each unless at the trailing edge; a cell slipping throughout,
 * not the trailing one: one of each; a row's set-up: a division; the leading cell's rare
 * edge series not counted) against FASTSIM's slipping cells but the trailing column. */
static int fastsim2_divider_floor(const unit_costs *u, const wrc_contact *c, size_t n)
{
    const int m = 10;
    unsigned char *slip = malloc(n * (size_t)(m * m));
    wrc_result *r = malloc(n * sizeof *r);
    wrc_solver *s[2] = {NULL, NULL};
    int rc = !slip || !r;
    for (int q = 0; q < 2 && !rc; q++) {
        wrc_options o;
        wrc_options_init(&o);
        o.backend = "serial";
        o.theory = q ? WRC_THEORY_FASTSIM2 : WRC_THEORY_FASTSIM;
        o.grid_x = o.grid_y = m;
        rc = wrc_solver_create(&o, &s[q], NULL) != WRC_OK;
    }
    wrc__divider_lanes = wrc__fastsim2_sqrt_lanes = wrc__fastsim2_div_lanes = 0;
    rc = rc || wrc_solve(s[0], c, n, r, NULL) != WRC_OK || wrc_solve(s[1], c, n, r, NULL) != WRC_OK;
    const double lanes = (double)wrc__divider_lanes / (double)n;
    const double roots = (double)wrc__fastsim2_sqrt_lanes / (double)n;
    const double divs = (double)wrc__fastsim2_div_lanes / (double)n;
    /* the lanes' paths, by FASTSIM2's and FASTSIM's per-cell slip flags */
    double ideal_roots = 0, ideal_divs = (double)(m * n), fast_cells = 0; /* set-ups */
    for (int q = 0; q < 2 && !rc; q++) {
        rc = wrc_solve(s[q], c, n, r, &(wrc_cells){NULL, NULL, slip}) != WRC_OK;
        for (size_t row = 0; !rc && row < n * (size_t)m; row++)
            for (int j = 0; j < m; j++) {
                const int now = slip[row * m + j], before = j ? slip[row * m + j - 1] : 0;
                if (q == 0)
                    fast_cells += now && j < m - 1;
                else if (now && !before) /* a crossing, and its slip point inside */
                    ideal_roots += j < m - 1 ? 2 : 1, ideal_divs += j < m - 1 ? 2 : 1;
                else if (now && j < m - 1)
                    ideal_roots += 1, ideal_divs += 1;
            }
    }
    if (!rc) {
        ideal_roots /= (double)n;
        ideal_divs /= (double)n;
        fast_cells /= (double)n;
        const double f2 = roots * u->sqrt + divs * u->div, f1 = lanes * (u->sqrt + u->div);
        const double i2 = ideal_roots * u->sqrt + ideal_divs * u->div;
        const double i1 = fast_cells * (u->sqrt + u->div);
        printf("  divider work, %zu a call (counted): FASTSIM2 %.1f root and %.1f division lanes "
               "a contact = %.1f ns, FASTSIM %.1f lanes of both = %.1f ns: %.2f x; without lane "
               "waste %.1f and %.1f = %.1f ns against %.1f cells = %.1f ns: %.2f x\n",
               n, roots, divs, f2 * 1e9, lanes, f1 * 1e9, f2 / f1, ideal_roots, ideal_divs,
               i2 * 1e9, fast_cells, i1 * 1e9, i2 / i1);
    }
    wrc_solver_destroy(s[0]);
    wrc_solver_destroy(s[1]);
    free(slip);
    free(r);
    return rc ? bench_fail("kernels", "FASTSIM2's divider count failed") : 0;
}
#endif

/* FASTSIM2 beside FASTSIM (issue 13: at most 1.5 x its cost per contact on serial): both
 * theories at 10x10 on serial with the fastest kernel here, 1 and 64 contacts a call, on
 * these contacts; the two solvers timed in turn, three rounds, each one's least median
 * kept (a round that another process slowed only reads slower). Self-contained. */
static int fastsim2_beside_fastsim(const bench_args *a, const wrc_contact *c, wrc_result *r)
{
    static const size_t ns[] = {1, BATCH};
    static const wrc_theory theories[] = {WRC_THEORY_FASTSIM, WRC_THEORY_FASTSIM2};
    wrc_solver *s[2] = {NULL, NULL};
    int rc = 0;
    for (int q = 0; q < 2 && !rc; q++) {
        wrc_options o;
        wrc_options_init(&o);
        o.backend = "serial";
        o.theory = theories[q];
        o.grid_x = o.grid_y = 10;
        wrc_error e;
        if (wrc_solver_create(&o, &s[q], &e) != WRC_OK)
            rc = bench_fail("kernels", "FASTSIM2 beside FASTSIM: %s", e.message);
    }
    if (!rc)
        printf("\nFASTSIM2 beside FASTSIM, serial, 10x10 (kernels %s and %s), least of 3 "
               "medians:\n", wrc_solver_kernel(s[0]), wrc_solver_kernel(s[1]));
    for (size_t k = 0; k < 2 && !rc; k++) {
        double best[2] = {INFINITY, INFINITY};
        for (int round = 0; round < 3 && !rc; round++)
            for (int q = 0; q < 2 && !rc; q++) {
                double median;
                if (!bench_time_solve_blocks(s[q], c, ns[k], r, a->seconds, &median))
                    rc = bench_fail("kernels", "%s", wrc_solver_last_error(s[q])->message);
                else if (median < best[q])
                    best[q] = median;
            }
        if (!rc)
            printf("  %2zu a call: FASTSIM %7.1f ns/contact, FASTSIM2 %7.1f ns/contact: "
                   "%.2f x\n", ns[k], best[0] / ns[k] * 1e9, best[1] / ns[k] * 1e9,
                   best[1] / best[0]);
    }
    wrc_solver_destroy(s[0]);
    wrc_solver_destroy(s[1]);
#ifdef WRC_COUNT_DIVIDER
    unit_costs u;
    measure_costs(0, &u);
    for (size_t k = 0; k < 2 && !rc; k++)
        rc = fastsim2_divider_floor(&u, c, ns[k]);
#endif
    return rc;
}

int bench_kernels(const bench_args *a)
{
    static const int grids_full[] = {10, 20, 50, 200}, grids_quick[] = {10};
    const int *grids = a->quick ? grids_quick : grids_full;
    size_t n_grids = a->quick ? 1 : 4;
    wrc_contact c[BATCH];
    wrc_result r[BATCH];
    if (!bench_fill_contacts(a, c, BATCH, 3))
        return 1;
    unit_costs u[2];
    measure_costs(0, &u[0]);
    measure_costs(1, &u[1]);
    print_limits(u);
    FILE *json;
    if (!bench_json_open(a, "kernels", &json))
        return 1;
    int first = 1, rc = 0;
    printf("%-9s %-6s %7s %5s %8s %8s %11s %9s %10s %8s %9s\n", "kernel", "prec", "grid", "n",
           "slip/ct", "lanes/sl", "ns/contact", "ns/cell", "floor ns", "x floor", "kernel ns");
    for (size_t g = 0; !rc && g < n_grids; g++)
        rc = kernel_rows(a, grids[g], c, r, json, &first);
    if (!rc)
        limits_drift(u);
    if (!rc)
        rc = alternating_nu(a, c, r);
    if (!rc)
        rc = float_vs_double(a);
    if (!rc)
        rc = realtime_loop(a, c, r);
    if (!rc)
        rc = fastsim2_beside_fastsim(a, c, r);
#ifdef WRC_HAVE_OPENMP
    if (!rc)
        rc = openmp_batches(a);
#endif
    if (!bench_json_close(a, json))
        rc = 1;
    return rc;
}
