/* SPDX-License-Identifier: Apache-2.0 */
/* The openmp backend: the serial backend's bits whatever the thread count and strategy,
 * and handles used from several threads at once. Skips (77) where openmp is not built. */
#include <pthread.h>
#include <stdlib.h>

#include "test_util.h"

static wrc_kernel kernel = WRC_KERNEL_AUTO; /* the kernel of the handles made */

static wrc_solver *make(const char *backend, int threads, wrc_strategy strategy, int grid,
                        wrc_precision prec)
{
    wrc_options o;
    wrc_options_init(&o);
    o.kernel = kernel;
    o.backend = backend;
    o.threads = threads;
    o.strategy = strategy;
    o.grid_x = o.grid_y = grid;
    o.precision = prec;
    wrc_solver *s;
    wrc_error e;
    wrc_status st = wrc_solver_create(&o, &s, &e);
    if (st)
        print_error("%s\n", e.message);
    assert_int_equal(st, WRC_OK);
    return s;
}

static void batch(wrc_contact *c, size_t n, uint64_t seed)
{
    test_rng rng = {seed};
    for (size_t k = 0; k < n; k++) {
        double m = pow(10.0, rng_uniform(&rng, -5, -1));
        c[k] = test_contact(m * rng_uniform(&rng, -1, 1), m * rng_uniform(&rng, -1, 1),
                            20 * m * rng_uniform(&rng, -1, 1));
        c[k].load = rng_uniform(&rng, 1e4, 1e5);
    }
}

static void same_bits_as_serial_for_every_thread_count(void **state)
{
    (void)state;
    enum { N = 37 };
    wrc_contact c[N];
    wrc_result want[N], got[N];
    batch(c, N, test_seed(__func__, 11));
    static const int grids[] = {10, 24};
    static const int threads[] = {1, 2, 3, 4, 7};
    static const wrc_strategy strategies[] = {WRC_STRATEGY_ROWS, WRC_STRATEGY_CONTACTS,
                                              WRC_STRATEGY_AUTO};
    for (int p = 0; p < 2; p++)
        for (int g = 0; g < 2; g++) {
            wrc_solver *ref = make("serial", 0, WRC_STRATEGY_AUTO, grids[g], (wrc_precision)p);
            assert_int_equal(wrc_solve(ref, c, N, want, NULL), WRC_OK);
            for (int t = 0; t < 5; t++)
                for (int st = 0; st < 3; st++) {
                    wrc_solver *s = make("openmp", threads[t], strategies[st], grids[g],
                                         (wrc_precision)p);
                    /* one contact and the whole batch */
                    assert_int_equal(wrc_solve(s, c, 1, got, NULL), WRC_OK);
                    assert_memory_equal(&got[0], &want[0], sizeof got[0]);
                    assert_int_equal(wrc_solve(s, c, N, got, NULL), WRC_OK);
                    assert_memory_equal(got, want, sizeof got);
                    wrc_solver_destroy(s);
                }
            wrc_solver_destroy(ref);
        }
}

/* Auto switches between the team and the calling thread from its own timings (a busy
 * host makes the team slow): whichever it picks, call after call, the bits are serial's,
 * for calls of fewer contacts than threads too (a team of n, or the caller alone). */
static void auto_keeps_serial_bits_call_after_call(void **state)
{
    (void)state;
    enum { N = 64, CALLS = 300 };
    wrc_contact c[N];
    wrc_result want[N], got[N];
    batch(c, N, test_seed(__func__, 12));
    wrc_solver *ref = make("serial", 0, WRC_STRATEGY_AUTO, 50, WRC_PRECISION_DOUBLE);
    wrc_solver *s = make("openmp", 3, WRC_STRATEGY_AUTO, 50, WRC_PRECISION_DOUBLE);
    static const size_t sizes[] = {N, 2, 1, 5};
    for (int i = 0; i < CALLS; i++) {
        size_t n = sizes[i % 4], k0 = (size_t)i % (N - n + 1);
        assert_int_equal(wrc_solve(ref, c + k0, n, want, NULL), WRC_OK);
        assert_int_equal(wrc_solve(s, c + k0, n, got, NULL), WRC_OK);
        assert_memory_equal(got, want, n * sizeof got[0]);
    }
    wrc_solver_destroy(s);
    wrc_solver_destroy(ref);
}

static void cells_match_serial(void **state)
{
    (void)state;
    enum { N = 5, G = 16 };
    wrc_contact c[N];
    batch(c, N, test_seed(__func__, 5));
    static double px[2][N * G * G], py[2][N * G * G];
    static unsigned char sl[2][N * G * G];
    wrc_result r[2][N];
    wrc_solver *ref = make("serial", 0, WRC_STRATEGY_AUTO, G, WRC_PRECISION_DOUBLE);
    wrc_cells cells0 = {px[0], py[0], sl[0]};
    assert_int_equal(wrc_solve(ref, c, N, r[0], &cells0), WRC_OK);
    for (int st = 1; st <= 2; st++) {
        wrc_solver *s = make("openmp", 3, (wrc_strategy)st, G, WRC_PRECISION_DOUBLE);
        wrc_cells cells1 = {px[1], py[1], sl[1]};
        memset(px[1], 0, sizeof px[1]);
        assert_int_equal(wrc_solve(s, c, N, r[1], &cells1), WRC_OK);
        assert_memory_equal(px[0], px[1], sizeof px[0]);
        assert_memory_equal(py[0], py[1], sizeof py[0]);
        assert_memory_equal(sl[0], sl[1], sizeof sl[0]);
        wrc_solver_destroy(s);
    }
    wrc_solver_destroy(ref);
}

/* Past the contacts a workspace holds (1024 at 10x10: those the first phase prepares with
 * their checks; the rest are prepared as they are solved) and with a count that is no
 * multiple of the lanes' 4 or of the chunks: the serial backend's bits, for each strategy,
 * both precisions, 2 and 3 threads, the default kernel (AVX2's lanes where there are
 * some) and the generic one (the scalar records). */
static void large_batches_have_serial_bits(void **state)
{
    (void)state;
    enum { N = 1503 };
    wrc_contact *c = malloc(N * sizeof *c);
    wrc_result *want = malloc(N * sizeof *want), *got = malloc(N * sizeof *got);
    assert_non_null(c);
    assert_non_null(want);
    assert_non_null(got);
    batch(c, N, test_seed(__func__, 21));
    /* solved before each batch, so that no record of the batch's contacts is left from an
     * earlier call (or handle: freed memory comes back) */
    wrc_contact *other = malloc(N * sizeof *other);
    assert_non_null(other);
    batch(other, N, test_seed(__func__, 21) + 1);
    static const size_t sizes[] = {N, 1024, 1025, 1023, 300};
    for (int p = 0; p < 4; p++) {
        kernel = p < 2 ? WRC_KERNEL_AUTO : WRC_KERNEL_GENERIC;
        wrc_solver *ref = make("serial", 0, WRC_STRATEGY_AUTO, 10, (wrc_precision)(p % 2));
        for (int t = 2; t <= 3; t++)
            for (int st = 0; st < 3; st++) {
                wrc_solver *s = make("openmp", t, (wrc_strategy)st, 10, (wrc_precision)(p % 2));
                for (size_t q = 0; q < sizeof sizes / sizeof sizes[0]; q++) {
                    assert_int_equal(wrc_solve(ref, c, sizes[q], want, NULL), WRC_OK);
                    assert_int_equal(wrc_solve(s, other, N, got, NULL), WRC_OK);
                    assert_int_equal(wrc_solve(s, c, sizes[q], got, NULL), WRC_OK);
                    assert_memory_equal(got, want, sizes[q] * sizeof *got);
                }
                wrc_solver_destroy(s);
            }
        wrc_solver_destroy(ref);
    }
    kernel = WRC_KERNEL_AUTO;
    free(other);
    free(c);
    free(want);
    free(got);
}

/* A batch with bad contacts, checked by the team: the serial backend's status, field and
 * message (those of the first bad contact, wherever the chunks fall), no result written,
 * and the next good call succeeds with the error cleared. The independent truth is the
 * serial backend, which checks the whole batch on one thread before it solves. */
static void refusals_are_serial_ones_with_nothing_written(void **state)
{
    (void)state;
    enum { N = 1503 };
    wrc_contact *c = malloc(N * sizeof *c), *bad = malloc(N * sizeof *bad);
    wrc_result *got = malloc(N * sizeof *got), *untouched = malloc(N * sizeof *untouched);
    assert_true(c && bad && got && untouched);
    batch(c, N, test_seed(__func__, 22));
    memset(untouched, 0xA5, N * sizeof *untouched);
    /* the bad contacts: first, last, in the held part, past it, two at once */
    static const size_t at[][2] = {{0, 0}, {N - 1, N - 1}, {700, 700}, {1200, 1200},
                                   {1300, 400}, {900, 5}};
    wrc_solver *ref = make("serial", 0, WRC_STRATEGY_AUTO, 10, WRC_PRECISION_DOUBLE);
    for (size_t i = 0; i < sizeof at / sizeof at[0]; i++) {
        memcpy(bad, c, N * sizeof *c);
        bad[at[i][0]].load = -1.0;
        bad[at[i][1]].poisson = NAN;
        wrc_status want = wrc_solve(ref, bad, N, got, NULL);
        assert_int_not_equal(want, WRC_OK);
        const wrc_error batch_error = *wrc_solver_last_error(ref), *we = &batch_error;
        /* the bad contact alone: one contact's shorter call */
        const size_t k = at[i][1];
        wrc_result one_want;
        wrc_status want_one = wrc_solve(ref, &bad[k], 1, &one_want, NULL);
        assert_int_not_equal(want_one, WRC_OK);
        const wrc_error one_error = *wrc_solver_last_error(ref);
        /* either kernel (AVX2 lanes or the scalar records), 2 and 3 threads, every
         * strategy; auto's handle first solves a good batch of this size, so that it has
         * timed the team and may give it the call (best effort: auto decides by time) */
        for (int kc = 0; kc < 2; kc++)
            for (int t = 2; t <= 3; t++)
                for (int st = 0; st < 3; st++) {
                    kernel = kc ? WRC_KERNEL_GENERIC : WRC_KERNEL_AUTO;
                    wrc_solver *s =
                        make("openmp", t, (wrc_strategy)st, 10, WRC_PRECISION_DOUBLE);
                    kernel = WRC_KERNEL_AUTO;
                    if (st == WRC_STRATEGY_AUTO)
                        assert_int_equal(wrc_solve(s, c, N, got, NULL), WRC_OK);
                    memset(got, 0xA5, N * sizeof *got);
                    assert_int_equal(wrc_solve(s, bad, N, got, NULL), want);
                    const wrc_error *e = wrc_solver_last_error(s);
                    assert_int_equal(e->status, we->status);
                    assert_string_equal(e->field, we->field);
                    assert_string_equal(e->message, we->message);
                    assert_memory_equal(&e->value, &we->value, sizeof e->value);
                    assert_memory_equal(got, untouched, N * sizeof *got);
                    assert_int_equal(wrc_solve(s, c, N, got, NULL), WRC_OK);
                    assert_int_equal(wrc_solver_last_error(s)->status, WRC_OK);
                    wrc_result one_got;
                    memset(&one_got, 0xA5, sizeof one_got);
                    assert_int_equal(wrc_solve(s, &bad[k], 1, &one_got, NULL), want_one);
                    assert_string_equal(wrc_solver_last_error(s)->field, one_error.field);
                    assert_string_equal(wrc_solver_last_error(s)->message, one_error.message);
                    assert_memory_equal(&one_got, &untouched[0], sizeof one_got);
                    wrc_solver_destroy(s);
                }
    }
    wrc_solver_destroy(ref);
    free(c);
    free(bad);
    free(got);
    free(untouched);
}

typedef struct worker {
    int id;
    int ok;
    uint64_t seed;
} worker;

static void *work(void *arg)
{
    worker *w = arg;
    enum { N = 200 };
    wrc_contact *c = malloc(N * sizeof *c);
    wrc_result *want = malloc(N * sizeof *want), *got = malloc(N * sizeof *got);
    batch(c, N, w->seed);
    wrc_options o;
    wrc_options_init(&o);
    o.backend = "serial";
    wrc_solver *ref = NULL, *s = NULL;
    w->ok = wrc_solver_create(&o, &ref, NULL) == WRC_OK;
    o.backend = "openmp";
    o.threads = 2;
    o.strategy = w->id % 2 ? WRC_STRATEGY_ROWS : WRC_STRATEGY_CONTACTS;
    w->ok = w->ok && wrc_solver_create(&o, &s, NULL) == WRC_OK;
    w->ok = w->ok && wrc_solve(ref, c, N, want, NULL) == WRC_OK;
    for (int rep = 0; rep < 20 && w->ok; rep++) {
        w->ok = wrc_solve(s, c, N, got, NULL) == WRC_OK &&
                memcmp(got, want, N * sizeof *got) == 0;
    }
    wrc_solver_destroy(s);
    wrc_solver_destroy(ref);
    free(c);
    free(want);
    free(got);
    return NULL;
}

static void handles_on_several_threads(void **state)
{
    (void)state;
    enum { T = 4 };
    pthread_t th[T];
    worker w[T];
    uint64_t seed = test_seed(__func__, 1000); /* thread i uses seed + i */
    for (int i = 0; i < T; i++) {
        w[i].id = i;
        w[i].seed = seed + (uint64_t)i;
        w[i].ok = 0;
        assert_int_equal(pthread_create(&th[i], NULL, work, &w[i]), 0);
    }
    for (int i = 0; i < T; i++) {
        pthread_join(th[i], NULL);
        assert_true(w[i].ok);
    }
}

static void rows_need_the_restructured_form(void **state)
{
    (void)state;
    wrc_options o;
    wrc_options_init(&o);
    o.backend = "openmp";
    o.strategy = WRC_STRATEGY_ROWS;
    o.form = WRC_FASTSIM_ORIGINAL;
    wrc_solver *s;
    wrc_error e;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_UNSUPPORTED);
    assert_string_equal(e.field, "options.strategy");
    o.strategy = (wrc_strategy)9;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_INVALID_ARGUMENT);
    /* the device names the thread count */
    o.strategy = WRC_STRATEGY_AUTO;
    o.form = WRC_FASTSIM_RESTRUCTURED;
    o.threads = 3;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_OK);
    assert_non_null(strstr(wrc_solver_device(s), "3 threads"));
    wrc_solver_destroy(s);
}

int main(void)
{
    wrc_backend_info info = {.struct_size = sizeof info};
    for (size_t k = 0; k < wrc_backend_count(); k++) {
        wrc_backend_query(k, &info);
        if (strcmp(info.name, "openmp") == 0 && !info.available) {
            printf("openmp: skipped: %s\n", info.reason);
            return 77;
        }
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_bits_as_serial_for_every_thread_count),
        cmocka_unit_test(auto_keeps_serial_bits_call_after_call),
        cmocka_unit_test(cells_match_serial),
        cmocka_unit_test(large_batches_have_serial_bits),
        cmocka_unit_test(refusals_are_serial_ones_with_nothing_written),
        cmocka_unit_test(handles_on_several_threads),
        cmocka_unit_test(rows_need_the_restructured_form),
    };
    return test_run_group("openmp", tests);
}
