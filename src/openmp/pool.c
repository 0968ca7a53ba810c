/* SPDX-License-Identifier: Apache-2.0 */
/* The handle's team of workers that claim chunks (pool.h).
 *
 * One 64-bit word says what is claimable: generation (20 bits), chunk count and next
 * chunk (22 bits each). A thread claims chunk `next` by a compare-and-swap of the word
 * that increments it, so a claim can only succeed while the call that published the word
 * is running (its chunks are not all claimed, so not all done, so the caller has not
 * moved on): the job's fields, written before the word was published, are then stable.
 * A worker that wakes after the caller has done everything finds next = count and goes
 * back to waiting. A run has two phases in one word (wrc__pool_run2): the chunks of the
 * first, then the second's, each of which starts once the first's are all done. */
#define _POSIX_C_SOURCE 200809L
#include "pool.h"

#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <time.h>

#define FIELD_BITS 22
#define FIELD_MASK ((UINT64_C(1) << FIELD_BITS) - 1)
#define GEN_SHIFT (2 * FIELD_BITS)
/* How long an idle worker spins before it sleeps: longer than the gap between the calls
 * of a batch loop, shorter than a simulator's 1 ms step (no core burnt between steps). */
#define SPIN_SECONDS 50e-6

typedef struct worker_arg {
    wrc_pool *pool;
    int id;
} worker_arg;

struct wrc_pool {
    _Atomic uint64_t word;
    _Atomic size_t done; /* chunks finished in this generation */
    _Atomic int stop;
    _Atomic int sleepers;
    _Atomic int running; /* workers that have entered their loop */
    /* the job, written by the caller before it publishes the word: chunks [0, count0) of
     * phase[0], then phase[1]'s */
    wrc_pool_phase phase[2];
    size_t count0;
    void *ctx;
    pthread_mutex_t lock;
    pthread_cond_t wake;
    int workers, started;
    pthread_t *threads;
    worker_arg *args;
};

static int claimable(uint64_t w)
{
    return (w & FIELD_MASK) < ((w >> FIELD_BITS) & FIELD_MASK);
}

/* Claims a chunk: 1 with its index, or 0 when none is left. */
static int claim(wrc_pool *p, size_t *index)
{
    uint64_t w = atomic_load(&p->word);
    while (claimable(w))
        if (atomic_compare_exchange_weak(&p->word, &w, w + 1)) {
            *index = (size_t)(w & FIELD_MASK);
            return 1;
        }
    return 0;
}

/* Until `count` chunks are done, yielding the core if it takes long (they are running). */
static void wait_done(wrc_pool *p, size_t count)
{
    for (unsigned k = 0; atomic_load(&p->done) < count; k++)
        if (k > 1000)
            sched_yield();
}

static void run_chunk(wrc_pool *p, int worker, size_t index)
{
    const wrc_pool_phase *ph = &p->phase[index >= p->count0];
    if (index >= p->count0) {
        index -= p->count0;
        wait_done(p, p->count0); /* the first phase's, claimed: in progress */
    }
    size_t first = index * ph->chunk, end = first + ph->chunk < ph->n ? first + ph->chunk : ph->n;
    ph->fn(p->ctx, worker, first, end);
    atomic_fetch_add(&p->done, 1);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Spins for work up to SPIN_SECONDS; returns 1 if there is some (or a stop). */
static int spin_for_work(wrc_pool *p)
{
    double until = now() + SPIN_SECONDS;
    for (int k = 0;; k++) {
        if (atomic_load(&p->stop) || claimable(atomic_load(&p->word)))
            return 1;
        if ((k & 63) == 63 && now() > until)
            return 0;
    }
}

static void *worker_main(void *arg)
{
    worker_arg *a = arg;
    wrc_pool *p = a->pool;
    atomic_fetch_add(&p->running, 1);
    while (!atomic_load(&p->stop)) {
        size_t index;
        if (claim(p, &index)) {
            run_chunk(p, a->id, index);
            continue;
        }
        if (spin_for_work(p))
            continue;
        pthread_mutex_lock(&p->lock);
        atomic_fetch_add(&p->sleepers, 1); /* before the re-check: see wrc__pool_run2 */
        while (!atomic_load(&p->stop) && !claimable(atomic_load(&p->word)))
            pthread_cond_wait(&p->wake, &p->lock);
        atomic_fetch_sub(&p->sleepers, 1);
        pthread_mutex_unlock(&p->lock);
    }
    return NULL;
}

wrc_pool *wrc__pool_create(int threads)
{
    wrc_pool *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->workers = threads > 1 ? threads - 1 : 0;
    p->threads = calloc((size_t)p->workers + 1, sizeof *p->threads);
    p->args = calloc((size_t)p->workers + 1, sizeof *p->args);
    int ok = p->threads && p->args && pthread_mutex_init(&p->lock, NULL) == 0;
    if (ok && pthread_cond_init(&p->wake, NULL) != 0) {
        pthread_mutex_destroy(&p->lock);
        ok = 0;
    }
    if (!ok) {
        free(p->threads);
        free(p->args);
        free(p);
        return NULL;
    }
    for (; p->started < p->workers; p->started++) {
        p->args[p->started] = (worker_arg){p, p->started + 1};
        if (pthread_create(&p->threads[p->started], NULL, worker_main, &p->args[p->started]))
            break;
    }
    if (p->started < p->workers) {
        wrc__pool_destroy(p);
        return NULL;
    }
    /* the threads scheduled once before the first call, so that it does not wait for them */
    while (atomic_load(&p->running) < p->workers)
        sched_yield();
    return p;
}

void wrc__pool_destroy(wrc_pool *p)
{
    if (!p)
        return;
    atomic_store(&p->stop, 1);
    pthread_mutex_lock(&p->lock);
    pthread_cond_broadcast(&p->wake);
    pthread_mutex_unlock(&p->lock);
    for (int t = 0; t < p->started; t++)
        pthread_join(p->threads[t], NULL);
    pthread_cond_destroy(&p->wake);
    pthread_mutex_destroy(&p->lock);
    free(p->threads);
    free(p->args);
    free(p);
}

/* The chunks of a phase: at least `chunk` each (> 0), at most FIELD_MASK in all (4 million:
 * a chunk grows only past that). */
static size_t chunks_of(wrc_pool_phase *ph)
{
    size_t min_chunk = (ph->n + FIELD_MASK / 2 - 1) / (FIELD_MASK / 2);
    ph->chunk = ph->chunk > min_chunk ? ph->chunk : min_chunk > 0 ? min_chunk : 1;
    return (ph->n + ph->chunk - 1) / ph->chunk;
}

void wrc__pool_run2(wrc_pool *p, wrc_pool_phase first, wrc_pool_phase then, void *ctx)
{
    p->count0 = chunks_of(&first);
    const size_t count = p->count0 + chunks_of(&then);
    if (count == 0)
        return;
    p->phase[0] = first;
    p->phase[1] = then;
    p->ctx = ctx;
    atomic_store(&p->done, 0);
    uint64_t gen = (atomic_load(&p->word) >> GEN_SHIFT) + 1;
    atomic_store(&p->word, (gen << GEN_SHIFT) | ((uint64_t)count << FIELD_BITS));
    /* Sequentially consistent: either a worker about to sleep sees the new word, or this
     * sees its sleepers count and wakes it. */
    if (atomic_load(&p->sleepers) > 0) {
        pthread_mutex_lock(&p->lock);
        pthread_cond_broadcast(&p->wake);
        pthread_mutex_unlock(&p->lock);
    }
    size_t index;
    while (claim(p, &index))
        run_chunk(p, 0, index);
    wait_done(p, count); /* the chunks others claimed are running now */
}
