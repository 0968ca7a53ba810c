/* SPDX-License-Identifier: Apache-2.0 */
/* bench steps --hog: the latency of a real-time loop when the other cores are busy.
 *
 * Steps of 4 and of 64 contacts at 10x10, 0.2 ms apart (a simulator's step: the worker
 * threads may sleep between calls), on serial, openmp auto and openmp forced to share
 * the contacts (every 8th step), interleaved so that all three see the same host. Twice:
 * with the other cores as they are, then with one CPU-bound process per other core,
 * started here and killed before the function returns (each also exits by itself after
 * HOG_LIMIT_S, and with the bench if it dies: PR_SET_PDEATHSIG). */
#define _GNU_SOURCE
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"

#ifndef WRC_HAVE_OPENMP
int bench_hog(const bench_args *a)
{
    (void)a;
    return bench_fail("steps", "--hog needs the openmp backend, which this build lacks");
}
#else
enum { HOG_MAX = 256, VARIANTS = 3 };
#define HOG_LIMIT_S 600.0 /* a hog left behind stops by itself after this */
#define STEP_GAP_S 200e-6

static const char *const variant_names[VARIANTS] = {"serial", "openmp auto", "openmp contacts"};

static void hog_loop(void)
{
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    double start = bench_now();
    volatile double x = 1;
    while (bench_now() - start < HOG_LIMIT_S)
        for (int i = 0; i < 1000000; i++)
            x = x * 1.0000001 + 1e-9;
    _exit(0);
}

/* Starts k hogs; returns how many run (the rest could not be forked). */
static int hogs_start(pid_t *pids, int k)
{
    int started = 0;
    for (int i = 0; i < k; i++) {
        pid_t p = fork();
        if (p == 0)
            hog_loop();
        if (p > 0)
            pids[started++] = p;
    }
    return started;
}

static void hogs_stop(const pid_t *pids, int k)
{
    for (int i = 0; i < k; i++)
        kill(pids[i], SIGKILL);
    for (int i = 0; i < k; i++)
        waitpid(pids[i], NULL, 0);
}

static void sleep_gap(void)
{
    struct timespec ts = {0, (long)(STEP_GAP_S * 1e9)};
    nanosleep(&ts, NULL);
}

static int make_solvers(const bench_args *a, wrc_solver **s)
{
    for (int v = 0; v < VARIANTS; v++) {
        wrc_options o;
        wrc_options_init(&o);
        o.backend = v ? "openmp" : "serial";
        o.threads = a->threads;
        o.strategy = v == 2 ? WRC_STRATEGY_CONTACTS : WRC_STRATEGY_AUTO;
        wrc_error e;
        if (wrc_solver_create(&o, &s[v], &e) != WRC_OK)
            return bench_fail("steps", "--hog: %s: %s", variant_names[v], e.message);
    }
    return 0;
}

static void print_row(const char *load, size_t n, int v, double *t, size_t steps, double *p999)
{
    double med = bench_quantile(t, steps, 0.5), p99 = bench_quantile(t, steps, 0.99);
    *p999 = bench_quantile(t, steps, 0.999);
    double mx = bench_quantile(t, steps, 1.0);
    printf("%-5s %4zu %-16s %10.2f %10.2f %10.2f %11.1f\n", load, n, variant_names[v], med * 1e6,
           p99 * 1e6, *p999 * 1e6, mx * 1e6);
}

/* The forced team costs a scheduler slice a call on a busy host (milliseconds): it runs
 * on every FORCED_EVERY-th step only, so that the run stays bounded in time. */
enum { FORCED_EVERY = 8 };

/* `steps` interleaved steps of n contacts on every variant; prints their quantiles and
 * auto's p99.9 against serial's. */
static int interleaved(wrc_solver **s, const char *load, const wrc_contact *c, size_t n,
                       wrc_result *r, size_t steps, double *t)
{
    for (size_t i = 0; i < steps; i++)
        for (int v = 0; v < VARIANTS; v++) {
            if (v == 2 && i % FORCED_EVERY)
                continue;
            size_t slot = v == 2 ? i / FORCED_EVERY : i;
            sleep_gap();
            double t0 = bench_now();
            wrc_status st = wrc_solve(s[v], c + (i % 16) * 4, n, r, NULL);
            t[v * steps + slot] = bench_now() - t0;
            if (st != WRC_OK)
                return bench_fail("steps", "--hog: %s: %s", variant_names[v],
                                  wrc_solver_last_error(s[v])->message);
        }
    double p999[VARIANTS];
    for (int v = 0; v < VARIANTS; v++)
        print_row(load, n, v, t + v * steps, v == 2 ? (steps + FORCED_EVERY - 1) / FORCED_EVERY
                                                    : steps, &p999[v]);
    printf("%-5s %4zu p99.9 auto / serial = %.2f (goal <= 1.5), forced contacts / serial = "
           "%.2f\n",
           load, n, p999[1] / p999[0], p999[2] / p999[0]);
    return 0;
}

int bench_hog(const bench_args *a)
{
    long procs = sysconf(_SC_NPROCESSORS_ONLN);
    int k = procs > 1 ? (int)(procs - 1 < HOG_MAX ? procs - 1 : HOG_MAX) : 1;
    /* p99.9 wants many samples: of 3333 it is the 4th largest, a few scheduler events,
     * and auto's ratio to serial's read 0.55 to 3.09 from run to run of the same binaries;
     * of 10000 or more, serial's and auto's are the 10th largest or later (0.79 to 1.29
     * in five runs of 10333 and 19666 at stop 22; the forced variant, every 8th step,
     * still has only its 2nd largest). 0.2 ms apart: about 5.5 s a pass of 10000 (a load
     * and a size), 24 s in all. */
    size_t steps = a->quick ? 1000 : (size_t)(a->seconds / (3 * STEP_GAP_S)) + 10000;
    wrc_contact *c = malloc((64 + 60) * sizeof *c);
    wrc_result *r = malloc(64 * sizeof *r);
    double *t = malloc(VARIANTS * steps * sizeof *t);
    wrc_solver *s[VARIANTS] = {0};
    pid_t pids[HOG_MAX];
    int rc = c && r && t ? 0 : bench_fail("steps", "out of memory");
    if (!rc && !bench_fill_contacts(a, c, 64 + 60, 1))
        rc = 1;
    if (!rc)
        rc = make_solvers(a, s);
    printf("Steps 0.2 ms apart at 10x10, %zu of serial and auto (forced contacts: every %dth), "
           "interleaved;\n%ld processors, %d hog(s) in the second half\n"
           "%-5s %4s %-16s %10s %10s %10s %11s\n",
           steps, FORCED_EVERY, procs, k, "load", "n", "variant", "median us", "p99 us", "p99.9 us", "max us");
    for (int busy = 0; busy < 2 && !rc; busy++) {
        int running = busy ? hogs_start(pids, k) : 0;
        if (busy && running < k)
            rc = bench_fail("steps", "--hog: could only start %d of %d hogs", running, k);
        static const size_t sizes[] = {4, 64};
        for (size_t q = 0; q < 2 && !rc; q++)
            rc = interleaved(s, busy ? "hog" : "free", c, sizes[q], r, steps, t);
        hogs_stop(pids, running);
    }
    for (int v = 0; v < VARIANTS; v++)
        wrc_solver_destroy(s[v]);
    free(c);
    free(r);
    free(t);
    return rc;
}
#endif
