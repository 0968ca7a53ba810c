/* SPDX-License-Identifier: Apache-2.0 */
/* The fast FASTSIM kernels against the reference kernel (the ground truth): double within
 * 1e-12 of f N, float within 1e-5; for every kernel this CPU can run, both bounds, grids
 * of odd shapes and batches whose rows straddle the SIMD groups. */
#include <stdlib.h>

#include "internal.h"
#include "test_util.h"

static wrc_solver *make(wrc_kernel kernel, int gx, int gy, wrc_bound bound, wrc_precision p)
{
    wrc_options o;
    wrc_options_init(&o);
    o.backend = "serial";
    o.kernel = kernel;
    o.grid_x = gx;
    o.grid_y = gy;
    o.bound = bound;
    o.precision = p;
    wrc_solver *s = NULL;
    wrc_status st = wrc_solver_create(&o, &s, NULL);
    return st == WRC_OK ? s : NULL;
}

static void fast_kernels_match_the_reference(void **state)
{
    (void)state;
    enum { N = 97 };
    static wrc_contact c[N];
    static wrc_result want[N], got[N];
    test_rng rng = {test_seed(__func__, 31337)};
    for (int k = 0; k < N; k++) {
        double m = pow(10.0, rng_uniform(&rng, -6, -0.5));
        c[k] = test_contact(m * rng_uniform(&rng, -1, 1), m * rng_uniform(&rng, -1, 1),
                            30 * m * rng_uniform(&rng, -1, 1));
        c[k].load = rng_uniform(&rng, 5e3, 1.2e5);
        c[k].friction = rng_uniform(&rng, 0.1, 0.5);
        c[k].geometry.rail_radius = rng_uniform(&rng, 0.15, 0.8);
    }
    static const int shapes[][2] = {{10, 10}, {2, 1}, {7, 3}, {13, 17}, {50, 50}, {33, 9}};
    static const wrc_kernel kernels[] = {WRC_KERNEL_GENERIC, WRC_KERNEL_AVX2};
    int ran = 0;
    for (int p = 0; p < 2; p++)
        for (int b = 0; b < 2; b++)
            for (size_t g = 0; g < sizeof shapes / sizeof shapes[0]; g++) {
                wrc_solver *ref = make(WRC_KERNEL_REFERENCE, shapes[g][0], shapes[g][1],
                                       (wrc_bound)b, (wrc_precision)p);
                assert_non_null(ref);
                assert_string_equal(wrc_solver_kernel(ref), "reference");
                assert_int_equal(wrc_solve(ref, c, N, want, NULL), WRC_OK);
                for (size_t k = 0; k < 2; k++) {
                    wrc_solver *s = make(kernels[k], shapes[g][0], shapes[g][1], (wrc_bound)b,
                                         (wrc_precision)p);
                    if (!s)
                        continue; /* AVX2 absent here */
                    ran++;
                    double tol = p ? 1e-5 : 1e-12, worst = 0;
                    /* the whole batch, and one contact alone (the tail groups) */
                    assert_int_equal(wrc_solve(s, c, N, got, NULL), WRC_OK);
                    for (int i = 0; i < N; i++) {
                        double fn = c[i].friction * c[i].load;
                        worst = fmax(worst, fmax(fabs(got[i].fx - want[i].fx), fabs(got[i].fy - want[i].fy)) / fn);
                        assert_close(got[i].fx, want[i].fx, 0, tol * fn);
                        assert_close(got[i].fy, want[i].fy, 0, tol * fn);
                        assert_close(got[i].mz, want[i].mz, 0, tol * fn * want[i].a);
                        assert_close(got[i].adhesion, want[i].adhesion, 0, p ? 1e-5 : 1e-12);
                    }
                    assert_int_equal(wrc_solve(s, c + 5, 1, got, NULL), WRC_OK);
                    assert_close(got[0].fx, want[5].fx, 0, tol * c[5].friction * c[5].load);
                    if (g == 0)
                        print_message("%-7s %-6s %s: worst |dF|/(f N) = %.2g\n",
                                      wrc_solver_kernel(s), p ? "float" : "double",
                                      b ? "parabolic" : "elliptic", worst);
                    wrc_solver_destroy(s);
                }
                wrc_solver_destroy(ref);
            }
    assert_true(ran > 0);
}

/* The kernel's whole contacts (batch.c) against its rows followed by wrc__finish_rows()
 * (the openmp backend's rows strategy): the same bits, as the openmp backend promises,
 * for a batch and for each contact alone; and rows split at any row (a thread's share
 * starts mid-contact) give each row's bits. */
static void whole_contacts_match_rows_bit_for_bit(void **state)
{
    (void)state;
    enum { N = 23 };
    static wrc_contact c[N];
    static wrc_prepared prep[N];
    static wrc_result whole[N], by_rows[N];
    test_rng rng = {test_seed(__func__, 4711)};
    for (int k = 0; k < N; k++) {
        double m = pow(10.0, rng_uniform(&rng, -6, -1));
        c[k] = test_contact(m * rng_uniform(&rng, -1, 1), m * rng_uniform(&rng, -1, 1),
                            30 * m * rng_uniform(&rng, -1, 1));
        c[k].load = rng_uniform(&rng, 5e3, 1.2e5);
        c[k].friction = k == 7 ? 0 : rng_uniform(&rng, 0.1, 0.5); /* a zero bound too */
    }
    /* rows: 10, 1, 5, 19, 8, 12 (with AVX2 a call of one contact then runs 2 vectors +
     * a half one, 1, 1 + half, the general path, 2 and 2 + 1 in double; 1 + half, 1, 1,
     * 2 + half, 1 and 1 + half in float) */
    static const int shapes[][2] = {{10, 10}, {3, 1}, {7, 5}, {12, 19}, {6, 8}, {9, 12}};
    static const wrc_kernel kernels[] = {WRC_KERNEL_GENERIC, WRC_KERNEL_AVX2};
    int ran = 0;
    for (int p = 0; p < 2; p++)
        for (size_t g = 0; g < sizeof shapes / sizeof shapes[0]; g++)
            for (size_t kk = 0; kk < 2; kk++) {
                wrc_options o;
                wrc_options_init(&o);
                o.kernel = kernels[kk];
                o.precision = (wrc_precision)p;
                o.grid_x = shapes[g][0];
                o.grid_y = shapes[g][1];
                o.bound = (wrc_bound)(g % 2);
                wrc_config cfg;
                wrc_workspace ws;
                if (wrc__config_from_options(&o, NULL, &cfg, NULL) != WRC_OK)
                    continue; /* AVX2 absent here */
                wrc_tables *t = wrc__tables_create(o.grid_x, o.grid_y);
                assert_non_null(t);
                cfg.tables = t;
                assert_int_equal(wrc__workspace_init(&cfg, &ws, NULL), WRC_OK);
                for (int k = 0; k < N; k++)
                    wrc__prepare(&cfg, &c[k], &prep[k], &ws.kalker);
                wrc_rows_fn rows = p ? cfg.rows_float : cfg.rows_double;
                wrc_contacts_fn fn = p ? cfg.contacts_float : cfg.contacts_double;
                const size_t n0 = (size_t)o.grid_y, total = N * n0;
                fn(&cfg, prep, N, whole, ws.scratch);
                rows(&cfg, prep, 0, total, ws.rows, ws.scratch);
                for (int k = 0; k < N; k++)
                    wrc__finish_rows(&cfg, &prep[k], &ws.rows[(size_t)k * n0], (int)n0, &by_rows[k]);
                assert_memory_equal(whole, by_rows, sizeof whole);
                /* a call of one contact (fast_kernel.h's ONE_FN where its rows fit in 3
                 * vectors: here 1, 2 and 3 of them, as the shapes and kernels give; the
                 * general path for the rest and for f = 0): the same bits */
                for (int k = 0; k < N; k++) {
                    wrc_result one;
                    fn(&cfg, &prep[k], 1, &one, ws.scratch);
                    assert_memory_equal(&one, &by_rows[k], sizeof one);
                }
                /* three shares split mid-contact, as threads take them */
                wrc_row_sum *split = malloc(total * sizeof *split);
                assert_non_null(split);
                const size_t cut[] = {0, total / 3 + 1, 2 * total / 3 + 2, total};
                for (int s = 0; s < 3; s++)
                    rows(&cfg, prep, cut[s], cut[s + 1], split + cut[s], ws.scratch);
                assert_memory_equal(split, ws.rows, total * sizeof *split);
                free(split);
                wrc__workspace_free(&ws);
                wrc__tables_free(t);
                ran++;
            }
    assert_true(ran >= 8); /* the generic kernel at least, both precisions, every shape */
}

#ifdef WRC_COUNT_DIVIDER
/* The diagnostic build: the kernel's own count of divider lanes equals the count replayed
 * from the reference kernel's slip map (a vector of VW rows, with AVX2 each 128-bit half,
 * takes its lanes at a cell, the trailing edge column excepted, where any of its rows
 * slips), for the batch and for each contact alone. */
static void kernel_counts_its_divider_lanes(void **state)
{
    (void)state;
    enum { N = 40, G = 10 };
    static wrc_contact c[N];
    static wrc_result r[N];
    static unsigned char slip[N * G * G];
    test_rng rng = {test_seed(__func__, 99)};
    for (int k = 0; k < N; k++) {
        double m = pow(10.0, rng_uniform(&rng, -5, -2));
        c[k] = test_contact(m * rng_uniform(&rng, -1, 1), m * rng_uniform(&rng, -1, 1), 0);
        c[k].load = rng_uniform(&rng, 2e4, 1e5);
    }
    wrc_solver *ref = make(WRC_KERNEL_REFERENCE, G, G, WRC_BOUND_ELLIPTIC, WRC_PRECISION_DOUBLE);
    assert_int_equal(wrc_solve(ref, c, N, r, &(wrc_cells){NULL, NULL, slip}), WRC_OK);
    wrc_solver_destroy(ref);
    static const struct { wrc_kernel k; int vw[2]; } kernels[] = {
#if defined(__x86_64__)
        {WRC_KERNEL_GENERIC, {2, 4}}, {WRC_KERNEL_AVX2, {2, 4}}, /* AVX2: by halves */
#else
        {WRC_KERNEL_GENERIC, {1, 1}},
#endif
    };
    for (size_t kk = 0; kk < sizeof kernels / sizeof kernels[0]; kk++) {
        wrc_solver *s = make(kernels[kk].k, G, G, WRC_BOUND_ELLIPTIC, WRC_PRECISION_DOUBLE);
        if (!s)
            continue;
        const size_t vw = (size_t)kernels[kk].vw[0];
        unsigned long long want = 0; /* N G rows: one chunk */
        for (size_t l = 0; l < N * G; l += vw)
            for (size_t j = 0; j + 1 < G; j++) {
                int any = 0;
                for (size_t row = l; row < l + vw && row < N * G; row++)
                    any |= slip[row * G + j];
                want += any ? vw : 0;
            }
        wrc__divider_lanes = 0;
        assert_int_equal(wrc_solve(s, c, N, r, NULL), WRC_OK);
        print_message("%s: %llu divider lanes counted, %llu replayed\n", wrc_solver_kernel(s),
                      wrc__divider_lanes, want);
        assert_true(want > 0);
        assert_true(wrc__divider_lanes == want);
        /* each contact alone (a call of one contact: its own vectors from its row 0) */
        for (size_t k = 0; k < N; k++) {
            unsigned long long want1 = 0;
            for (size_t l = 0; l < G; l += vw)
                for (size_t j = 0; j + 1 < G; j++) {
                    int any = 0;
                    for (size_t row = l; row < l + vw && row < G; row++)
                        any |= slip[(k * G + row) * G + j];
                    want1 += any ? vw : 0;
                }
            wrc__divider_lanes = 0;
            assert_int_equal(wrc_solve(s, &c[k], 1, r, NULL), WRC_OK);
            assert_true(wrc__divider_lanes == want1);
        }
        wrc_solver_destroy(s);
    }
}
#endif

static void kernel_choice(void **state)
{
    (void)state;
    wrc_solver *s = make(WRC_KERNEL_AUTO, 10, 10, WRC_BOUND_ELLIPTIC, WRC_PRECISION_DOUBLE);
    assert_non_null(s);
    const char *k = wrc_solver_kernel(s);
    assert_true(strcmp(k, "avx2") == 0 || strcmp(k, "generic") == 0);
    wrc_options o;
    wrc_options_init(&o);
    assert_int_equal(wrc_solver_options(s, &o), WRC_OK);
    assert_true(o.kernel == WRC_KERNEL_AVX2 || o.kernel == WRC_KERNEL_GENERIC);
    wrc_solver_destroy(s);
    wrc_options_init(&o);
    o.kernel = (wrc_kernel)99;
    wrc_error e;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_INVALID_ARGUMENT);
    assert_string_equal(e.field, "options.kernel");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(fast_kernels_match_the_reference),
        cmocka_unit_test(whole_contacts_match_rows_bit_for_bit),
#ifdef WRC_COUNT_DIVIDER
        cmocka_unit_test(kernel_counts_its_divider_lanes),
#endif
        cmocka_unit_test(kernel_choice),
    };
    return test_run_group("kernels", tests);
}
