/* SPDX-License-Identifier: Apache-2.0 */
/* After a handle is created, wrc_solve allocates nothing on serial, openmp and fpgaemu;
 * on opencl the OpenCL runtime allocates inside every solve, and this test measures and
 * prints how much (README, solver.h).
 *
 * Counting sees every allocation of the process, not only libwrc's (tests/alloc_count.h):
 * this program is linked against the shared libwrc, so the calls of libwrc, libgomp, the
 * OpenCL loader and PoCL all pass the counters. */
#include "test_util.h"
#include "alloc_count.h"

enum { N = 700, G = 12 };
static wrc_contact contacts[N];
static wrc_result results[N];
static double px[4 * G * G];

/* One round of the calls a simulation makes: a large batch, one contact, per-cell output,
 * and a refused contact (the failing path must not allocate either). */
static void solve_round(wrc_solver *s, const char *backend)
{
    assert_int_equal(wrc_solve(s, contacts, N, results, NULL), WRC_OK);
    assert_int_equal(wrc_solve(s, contacts, 1, results, NULL), WRC_OK);
    wrc_cells cells = {px, NULL, NULL};
    /* only serial and openmp give per-cell output, and the others say so */
    int has_cells = strcmp(backend, "serial") == 0 || strcmp(backend, "openmp") == 0;
    assert_int_equal(wrc_solve(s, contacts, 4, results, &cells),
                     has_cells ? WRC_OK : WRC_UNSUPPORTED);
    wrc_contact bad = contacts[0];
    bad.load = -1;
    assert_int_equal(wrc_solve(s, &bad, 1, results, NULL), WRC_INVALID_ARGUMENT);
    /* a batch refused at its last contact (openmp: by the team's checks) */
    const wrc_contact good = contacts[N - 1];
    contacts[N - 1] = bad;
    assert_int_equal(wrc_solve(s, contacts, N, results, NULL), WRC_INVALID_ARGUMENT);
    contacts[N - 1] = good;
}

static wrc_solver *create_counted(const char *backend, int kernel, int strategy)
{
    static const wrc_kernel kernels[] = {WRC_KERNEL_AUTO, WRC_KERNEL_REFERENCE};
    wrc_options o;
    wrc_options_init(&o);
    o.backend = backend;
    o.kernel = kernels[kernel];
    o.strategy = (wrc_strategy)strategy;
    o.grid_x = o.grid_y = G;
    wrc_solver *s = NULL;
    /* creating does allocate: the proof that the counters see libwrc's calls */
    start_counting();
    assert_int_equal(wrc_solver_create(&o, &s, NULL), WRC_OK);
    assert_true(stop_counting() > 0);
    return s;
}

/* serial, openmp, fpgaemu: no allocation at all in the process while wrc_solve runs. */
static void solve_allocates_nothing(void **state)
{
    (void)state;
    assert_true(install_counters());
    for (int k = 0; k < N; k++)
        contacts[k] = test_contact(1e-5 * (k % 50), -2e-4, 0.1);
    int checked = 0, failed = 0;
    /* The host backends by name, not through wrc_backend_query(): that probes opencl by
     * creating a handle, and PoCL's threads then allocate in the background, which these
     * counters (every thread of the process) would see. opencl: measured, not asserted
     * (opencl_allocations_measured). */
    static const char *const names[] = {"serial", "openmp", "fpgaemu"};
    for (size_t b = 0; b < sizeof names / sizeof names[0]; b++) {
        wrc_options probe;
        wrc_options_init(&probe);
        probe.backend = names[b];
        wrc_solver *p = NULL;
        if (wrc_solver_create(&probe, &p, NULL) == WRC_BACKEND_UNAVAILABLE)
            continue; /* not built here (openmp) */
        wrc_solver_destroy(p);
        for (int kernel = 0; kernel < 2; kernel++)
            for (int strategy = 0; strategy < 3; strategy++) {
                wrc_solver *s = create_counted(names[b], kernel, strategy);
                start_counting();
                for (int rep = 0; rep < 3; rep++)
                    solve_round(s, names[b]);
                long n = stop_counting();
                if (n)
                    print_error("%s, kernel %d, strategy %d: %ld allocations and frees in 3 "
                                "rounds\n", names[b], kernel, strategy, n);
                failed += n != 0;
                wrc_solver_destroy(s);
                checked++;
            }
    }
    assert_int_equal(failed, 0); /* every case listed above */
    assert_true(checked >= 6 * 2); /* serial and fpgaemu are always built */
}

/* opencl: the runtime's allocations per wrc_solve call, printed for the documentation. */
static void opencl_allocations_measured(void **state)
{
    (void)state;
    wrc_backend_info info = {.struct_size = sizeof info};
    int found = 0;
    for (size_t b = 0; b < wrc_backend_count() && !found; b++) {
        wrc_backend_query(b, &info);
        found = strcmp(info.name, "opencl") == 0 && info.available;
    }
    if (!found)
        skip();
    assert_true(install_counters());
    wrc_solver *s = create_counted("opencl", 0, 0);
    solve_round(s, "opencl"); /* the first call may set up lazily: not counted */
    const size_t sizes[] = {1, 4, N};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        long lo = -1, hi = 0;
        for (int rep = 0; rep < 3; rep++) {
            start_counting();
            assert_int_equal(wrc_solve(s, contacts, sizes[i], results, NULL), WRC_OK);
            stop_counting();
            long n = atomic_load(&allocations);
            lo = lo < 0 || n < lo ? n : lo;
            hi = n > hi ? n : hi;
        }
        print_message("opencl on %s, %zu contacts: %ld to %ld allocations per wrc_solve call "
                      "(the OpenCL runtime's; measured, not asserted)\n",
                      wrc_solver_device(s), sizes[i], lo, hi);
    }
    wrc_solver_destroy(s);
}

/* FASTSIM2 and the exact theory (issue 13): their tables and workspaces are made at
 * creation, per thread on openmp. */
static void theories_allocate_nothing(void **state)
{
    (void)state;
    enum { NT = 9, GT = 8 };
    static wrc_contact c[NT];
    static wrc_result r[NT];
    static double tx[NT * GT * GT];
    static unsigned char slip[NT * GT * GT];
    assert_true(install_counters());
    for (int k = 0; k < NT; k++)
        c[k] = test_contact(4e-4 * k, -2e-4, 0.5);
    const char *backends[] = {"serial", "openmp"};
    int failed = 0;
    for (int b = 0; b < 2; b++)
        for (int t = WRC_THEORY_FASTSIM2; t <= WRC_THEORY_EXACT; t++)
            for (int strategy = 0; strategy < 3; strategy++) {
                if (t == WRC_THEORY_EXACT && strategy == WRC_STRATEGY_ROWS)
                    continue; /* refused: the exact theory shares contacts only */
                wrc_options o;
                wrc_options_init(&o);
                o.backend = backends[b];
                o.theory = (wrc_theory)t;
                o.strategy = (wrc_strategy)strategy;
                o.grid_x = o.grid_y = GT;
                wrc_solver *s = NULL;
                start_counting();
                wrc_status st = wrc_solver_create(&o, &s, NULL);
                long made = stop_counting();
                if (st == WRC_BACKEND_UNAVAILABLE)
                    continue; /* openmp not built: solve_allocates_nothing covers the rest */
                assert_int_equal(st, WRC_OK);
                assert_true(made > 0); /* the counters see libwrc's calls */
                start_counting();
                for (int rep = 0; rep < 2; rep++) {
                    assert_int_equal(wrc_solve(s, c, NT, r, NULL), WRC_OK);
                    assert_int_equal(wrc_solve(s, c, 1, r, NULL), WRC_OK);
                    wrc_cells cells = {tx, NULL, slip};
                    assert_int_equal(wrc_solve(s, c, NT, r, &cells), WRC_OK);
                }
                long n = stop_counting();
                if (n)
                    print_error("%s, theory %d, strategy %d: %ld allocations and frees\n",
                                backends[b], t, strategy, n);
                failed += n != 0;
                wrc_solver_destroy(s);
            }
    assert_int_equal(failed, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(solve_allocates_nothing),
        cmocka_unit_test(theories_allocate_nothing),
        /* last: PoCL's worker threads go on allocating after its handle is gone, and the
         * counters see every thread of the process */
        cmocka_unit_test(opencl_allocations_measured),
    };
    return cmocka_run_group_tests_name("noalloc", tests, NULL, NULL);
}
