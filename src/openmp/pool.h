/* SPDX-License-Identifier: Apache-2.0 */
/* A handle's own team for sharing out contacts: persistent worker threads that claim
 * chunks of a call's work, so that the caller never waits for a chunk that no thread has
 * claimed. A worker the scheduler has not run yet (a busy host) simply finds nothing
 * left; the caller does every chunk no one else claimed (a thread descheduled between
 * its claim and the chunk's end is still waited for). Idle workers spin for a bounded
 * time, then sleep on a condition variable. */
#ifndef WRC_OPENMP_POOL_H
#define WRC_OPENMP_POOL_H

#include <stddef.h>

typedef struct wrc_pool wrc_pool;

/* The work of chunk [first, end) on worker `worker` (0: the caller; 1.. the threads). */
typedef void (*wrc_pool_fn)(void *ctx, int worker, size_t first, size_t end);

/* A team of `threads` - 1 workers beside the caller. NULL when out of memory or threads. */
wrc_pool *wrc__pool_create(int threads);
void wrc__pool_destroy(wrc_pool *p);
/* One phase of a run: fn over [0, n) in chunks of `chunk`. */
typedef struct wrc_pool_phase {
    size_t n, chunk;
    wrc_pool_fn fn;
} wrc_pool_phase;
/* Runs phase `first` then phase `then` in one publication, the caller taking part, and
 * returns once every chunk is done (one call at a time per pool): a chunk of the second
 * starts once every chunk of the first is done. The chunks are claimed in order, so when a
 * thread claims one of the second, every one of the first has been claimed: it waits for
 * claimed work, never for a chunk that no thread has claimed. */
void wrc__pool_run2(wrc_pool *p, wrc_pool_phase first, wrc_pool_phase then, void *ctx);

#endif
