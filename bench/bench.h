/* SPDX-License-Identifier: Apache-2.0 */
/* bench: timings of libwrc per simulation step. Shared pieces of its modes. */
#ifndef WRC_BENCH_H
#define WRC_BENCH_H

#include <stddef.h>
#include <stdio.h>
#include <wrc/wrc.h>

typedef struct bench_args {
    int quick;          /* a smoke run: few repetitions, small sizes */
    double seconds;     /* time budget per measured configuration */
    const char *json;   /* write the records here (NULL: none) */
    const char *svg;    /* steps: the plot of time per step (NULL: none) */
    const char *backend;/* only this backend (NULL: every available) */
    int threads;
    int hog;            /* steps: the interference run, a CPU-bound process on the other cores */
    const char *contacts_from; /* contacts from a wrc sim trace (NULL: the synthetic stream) */
} bench_args;

/* Wall-clock seconds, monotonic. */
double bench_now(void);
/* Sorts samples in place and returns the q-quantile (0..1). */
double bench_quantile(double *samples, size_t n, double q);
/* A realistic, deterministic stream of contacts: loads, geometry and creepages varying
 * around a running wheel's, with partial slip. */
void bench_contacts(wrc_contact *c, size_t n, unsigned seed);

typedef struct bench_timing {
    double median, p99, p999, min, max; /* seconds per call */
    size_t calls;
} bench_timing;
/* Times wrc_solve(solver, c, n) call by call for about `seconds`; returns 0 when a call
 * fails (the solver's last error says why) or memory runs out. */
int bench_time_solve(wrc_solver *s, const wrc_contact *c, size_t n, wrc_result *r,
                     double seconds, size_t min_calls, bench_timing *t);

/* The clock's own cost: the median of an empty interval between two bench_now() reads
 * (30 to 40 ns on this project's KVM machine, the reads' own cost). */
double bench_clock_cost(void);
/* The median seconds of one wrc_solve(solver, c, n) from samples that each time a block of
 * consecutive calls (block chosen from 16 calls timed together, so that a sample spans
 * at least BENCH_BLOCK_S), for about `seconds`: per-call samples of a short call carry
 * the clock's cost, which is not the library's. Sets *median and returns 1; returns 0 on
 * a failed call (the solver's last error says why) or no memory. For latency
 * distributions (p99.9 of a step) use bench_time_solve(), call by call. */
#define BENCH_BLOCK_S 5e-6
/* Consecutive calls a sample needs to span BENCH_BLOCK_S, from one call's seconds. */
size_t bench_block_size(double seconds_per_call);
int bench_time_solve_blocks(wrc_solver *s, const wrc_contact *c, size_t n, wrc_result *r,
                            double seconds, double *median);

/* A progress line on standard error while a long run measures (cases done of those
 * announced, time elapsed and left), only when standard error is a terminal: a mode
 * announces its cases as it learns them; each bench_time_solve() is one. Clear it before
 * printing a table line. */
void bench_progress_expect(size_t cases);
void bench_progress_clear(void);

/* The JSON record stream. bench_json_open() opens a->json (if set) and writes the header
 * with the environment; *f is NULL when no --json was given. Both return 1, or 0 with a
 * message on stderr naming the file (the close flushes and checks every write). */
int bench_json_open(const bench_args *a, const char *mode, FILE **f);
int bench_json_close(const bench_args *a, FILE *f);
/* A message "bench MODE: ..." on stderr; returns 1, the exit status of a failed run. */
int bench_fail(const char *mode, const char *fmt, ...);
const char *bench_compiler(void);

int bench_steps(const bench_args *a);
/* hog.c: steps of 4 and 64 contacts 0.2 ms apart, serial and openmp interleaved, with the
 * other cores free and then busy with CPU-bound processes that bench starts and stops. */
int bench_hog(const bench_args *a);
/* The contacts of a wrc sim trace (its columns c0_..c3_): the 4 wheels of rows spread
 * evenly over the trace, cycled when n / 4 exceeds its rows; 1, or 0 with a message. */
int bench_trace_contacts(const char *path, wrc_contact *c, size_t n);
/* Fills c with n contacts: from --contacts-from when given, else bench_contacts(seed). */
int bench_fill_contacts(const bench_args *a, wrc_contact *c, size_t n, unsigned seed);
int bench_amdahl(const bench_args *a);
int bench_kernels(const bench_args *a);
int bench_accuracy(const bench_args *a);
/* scalar.c: serial against an independent scalar FASTSIM, checked, then timed */
int bench_scalar(const bench_args *a); /* accuracy.c: error maps against the exact theory */

#endif
