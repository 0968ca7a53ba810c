/* SPDX-License-Identifier: Apache-2.0 */
/* bench: how long libwrc takes per simulation step, on every backend available here.
 * Usage: bench [steps] [--quick] [--seconds S] [--backend NAME] [--threads N] [--json FILE] */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <time.h>

#include "../src/cli/csv.h"
#include "../src/cli/flags.h"
#include "bench.h"

const char cli_tool[] = "bench";

int bench_fail(const char *mode, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "bench %s: ", mode);
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    return 1;
}

double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double bench_quantile(double *s, size_t n, double q)
{
    qsort(s, n, sizeof *s, cmp_double);
    size_t i = (size_t)floor(q * (double)(n - 1) + 0.5);
    return s[i < n ? i : n - 1];
}

void bench_contacts(wrc_contact *c, size_t n, unsigned seed)
{
    unsigned long long z = 0x9E3779B97F4A7C15ull * (seed + 1);
    for (size_t k = 0; k < n; k++) {
        double u[5];
        for (int i = 0; i < 5; i++) {
            z = z * 6364136223846793005ull + 1442695040888963407ull;
            u[i] = (double)(z >> 11) / 9007199254740992.0;
        }
        wrc_contact_init(&c[k]);
        c[k].load = 40e3 + 40e3 * u[0];
        c[k].geometry.kind = WRC_GEOMETRY_RADII;
        c[k].geometry.rolling_radius = 0.44 + 0.04 * u[1];
        c[k].geometry.wheel_radius = INFINITY;
        c[k].geometry.rail_radius = 0.25 + 0.1 * u[2];
        c[k].xi = 2e-3 * (u[3] - 0.5);
        c[k].eta = 2e-3 * (u[4] - 0.3);
        c[k].phi = 0.2 * (u[0] - 0.5);
    }
}

int bench_trace_contacts(const char *path, wrc_contact *c, size_t n)
{
    csv_table t;
    if (!csv_table_load("--contacts-from", path, &t))
        return 0;
    wrc_contact base, *in[4] = {NULL, NULL, NULL, NULL};
    wrc_contact_init(&base);
    base.geometry.kind = WRC_GEOMETRY_SEMI_AXES;
    int ok = t.rows > 0;
    if (!ok)
        fprintf(stderr, "bench: --contacts-from: '%s' has no rows\n", path);
    /* a wrc sim trace's four wheels, with E and nu as wrc sim and wrc replay take them */
    for (int k = 0; ok && k < 4; k++) {
        char prefix[16];
        snprintf(prefix, sizeof prefix, "c%d_", k);
        ok = csv_contacts("--contacts-from", &t, prefix, 0, CSV_E | CSV_NU | CSV_G, &base, &in[k]);
    }
    /* the 4 wheels of rows spread evenly over the trace (so that a short batch samples the
     * whole run, not only its first steps), cycled when n / 4 exceeds the rows */
    const size_t steps = (n + 3) / 4;
    for (size_t i = 0; ok && i < n; i++) {
        size_t step = i / 4;
        size_t row = steps <= t.rows ? step * (t.rows / steps) : step % t.rows;
        c[i] = in[i % 4][row];
    }
    for (int k = 0; k < 4; k++)
        free(in[k]);
    csv_table_free(&t);
    return ok;
}

int bench_fill_contacts(const bench_args *a, wrc_contact *c, size_t n, unsigned seed)
{
    if (!a->contacts_from) {
        bench_contacts(c, n, seed);
        return 1;
    }
    return bench_trace_contacts(a->contacts_from, c, n);
}

/* The progress line: measured cases done of those announced, on a terminal only. */
static struct {
    size_t done, total;
    double start;
    int shown;
} progress;

void bench_progress_expect(size_t cases)
{
    if (progress.total == 0)
        progress.start = bench_now();
    progress.total += cases;
}

static void progress_step(void)
{
    progress.done++;
    if (!isatty(STDERR_FILENO))
        return; /* piped or redirected: no progress line in the output */
    double elapsed = bench_now() - progress.start;
    if (progress.total >= progress.done && progress.done > 0) {
        double left = elapsed / (double)progress.done * (double)(progress.total - progress.done);
        fprintf(stderr, "\r  %zu / %zu cases, %.0f s elapsed, about %.0f s left   ",
                progress.done, progress.total, elapsed, left);
    } else
        fprintf(stderr, "\r  %zu cases, %.0f s elapsed   ", progress.done, elapsed);
    progress.shown = 1;
}

void bench_progress_clear(void)
{
    if (progress.shown && isatty(STDERR_FILENO))
        fprintf(stderr, "\r%60s\r", "");
    progress.shown = 0;
}

int bench_time_solve(wrc_solver *s, const wrc_contact *c, size_t n, wrc_result *r,
                     double seconds, size_t min_calls, bench_timing *t)
{
    progress_step();
    size_t cap = 1 << 20, calls = 0;
    double *samples = malloc(cap * sizeof *samples);
    if (!samples)
        return 0;
    for (int w = 0; w < 3; w++) /* warm caches, threads and devices */
        if (wrc_solve(s, c, n, r, NULL) != WRC_OK) {
            free(samples);
            return 0;
        }
    double start = bench_now();
    while (calls < cap && (calls < min_calls || bench_now() - start < seconds)) {
        double t0 = bench_now();
        wrc_status st = wrc_solve(s, c, n, r, NULL);
        samples[calls++] = bench_now() - t0;
        if (st != WRC_OK) {
            free(samples);
            return 0;
        }
    }
    t->calls = calls;
    t->min = bench_quantile(samples, calls, 0.0);
    t->median = bench_quantile(samples, calls, 0.5);
    t->p99 = bench_quantile(samples, calls, 0.99);
    t->p999 = bench_quantile(samples, calls, 0.999);
    t->max = bench_quantile(samples, calls, 1.0);
    free(samples);
    return 1;
}

size_t bench_block_size(double seconds_per_call)
{
    if (!(seconds_per_call < BENCH_BLOCK_S))
        return 1;
    return (size_t)ceil(BENCH_BLOCK_S / fmax(seconds_per_call, 1e-9));
}

double bench_clock_cost(void)
{
    enum { READS = 4096 };
    double samples[READS];
    for (int i = 0; i < READS; i++) {
        double t0 = bench_now();
        samples[i] = bench_now() - t0;
    }
    return bench_quantile(samples, READS, 0.5);
}

int bench_time_solve_blocks(wrc_solver *s, const wrc_contact *c, size_t n, wrc_result *r,
                            double seconds, double *median)
{
    progress_step();
    enum { CAP = 1 << 16, MIN_SAMPLES = 5 };
    double *samples = malloc(CAP * sizeof *samples);
    if (!samples)
        return 0;
    /* warm caches, threads and devices; then 16 calls timed together size the block */
    enum { WARM = 3, SIZING = 16 };
    double t0 = 0;
    for (int w = 0; w < WARM + SIZING; w++) {
        if (w == WARM)
            t0 = bench_now();
        if (wrc_solve(s, c, n, r, NULL) != WRC_OK) {
            free(samples);
            return 0;
        }
    }
    size_t k = bench_block_size((bench_now() - t0) / SIZING);
    size_t calls = 0;
    double start = bench_now();
    while (calls < CAP && (calls < MIN_SAMPLES || bench_now() - start < seconds)) {
        t0 = bench_now();
        for (size_t i = 0; i < k; i++)
            if (wrc_solve(s, c, n, r, NULL) != WRC_OK) {
                free(samples);
                return 0;
            }
        samples[calls++] = (bench_now() - t0) / (double)k;
    }
    *median = bench_quantile(samples, calls, 0.5);
    free(samples);
    return 1;
}

const char *bench_compiler(void)
{
#if defined(__clang__)
    return "clang " __clang_version__;
#elif defined(__GNUC__)
    return "gcc " __VERSION__;
#else
    return "unknown";
#endif
}

int bench_json_open(const bench_args *a, const char *mode, FILE **f)
{
    *f = NULL;
    if (!a->json)
        return 1;
    if (!(*f = fopen(a->json, "w")))
        return !bench_fail(mode, "--json: cannot write '%s': %s", a->json, strerror(errno));
    fprintf(*f, "{\"tool\": \"bench\", \"mode\": \"%s\", \"version\": \"%s\", \"compiler\": \"%s\", "
                "\"flags\": \"%s\", \"records\": [\n",
            mode, wrc_version(), bench_compiler(), WRC_BENCH_FLAGS);
    return 1;
}

int bench_json_close(const bench_args *a, FILE *f)
{
    if (!f)
        return 1;
    fprintf(f, "\n]}\n");
    int failed = ferror(f);
    errno = 0;
    if (fclose(f) != 0 || failed)
        return !bench_fail("json", "--json: cannot write '%s': %s", a->json,
                           strerror(errno ? errno : EIO));
    return 1;
}

static void usage(FILE *f)
{
    fprintf(f, "usage: bench [steps|amdahl|kernels|accuracy|scalar] [--quick] [--seconds S] [--threads N]\n"
               "             [--json FILE] [--backend NAME] [--svg FILE] [--hog]\n"
               "             [--contacts-from TRACE.csv]\n\n"
               "steps: time per simulation step (one wrc_solve call) for every available\n"
               "       backend (or --backend NAME), small steps and large batches, grids 10x10\n"
               "       to 50x50; --svg plots it against the 1 ms and 2 ms budgets. --hog: steps\n"
               "       of 4 and 64 contacts 0.2 ms apart, serial and openmp interleaved, with\n"
               "       the other cores free, then busy with CPU-bound processes bench starts\n"
               "       and stops; median, p99, p99.9 and max, auto's p99.9 against serial's.\n"
               "amdahl: speed-up of openmp over serial per strategy and thread count, beside\n"
               "       equation (21) from the measured Hertz and FASTSIM shares.\n"
               "kernels: each FASTSIM kernel in ns per contact and per cell, against the\n"
               "       floor of this machine's division, sqrt and multiply-add throughput.\n"
               "scalar: serial per contact against an independent scalar FASTSIM (bench/\n"
               "       scalar.c, checked against libwrc first), in one run; exits 1 when\n"
               "       serial is below 0.5x the scalar's speed (the CI guard).\n"
               "accuracy: FASTSIM and FASTSIM2 against the exact theory; writes accuracy.md\n"
               "       and SVG plots into docs/ (or here).\n"
               "--contacts-from TRACE.csv: the contacts of a wrc sim trace (--out DIR gives\n"
               "DIR/trace.csv: columns c0_..c3_), rows spread over the trace, instead of the\n"
               "synthetic stream.\n"
               "Timings are wall-clock, per call; --quick is a short smoke run; --seconds S\n"
               "(0 < S <= 3600, default 0.2) is the time per measured configuration. Any\n"
               "error exits non-zero with a message: 2 for a bad command line, 1 otherwise.\n");
}

/* --backend must name a backend that runs here. */
static int check_backend(const char *name)
{
    for (size_t b = 0; b < wrc_backend_count(); b++) {
        wrc_backend_info info = {.struct_size = sizeof info};
        wrc_backend_query(b, &info);
        if (strcmp(info.name, name) == 0)
            return info.available ? 0 : bench_fail("steps", "--backend %s: unavailable here: %s",
                                                  name, info.reason);
    }
    fprintf(stderr, "bench steps: --backend: '%s' is not one of", name);
    for (size_t b = 0; b < wrc_backend_count(); b++) {
        wrc_backend_info info = {.struct_size = sizeof info};
        wrc_backend_query(b, &info);
        fprintf(stderr, " %s", info.name);
    }
    fprintf(stderr, "\n");
    return 2;
}

/* The plot's file must be writable before minutes are spent measuring. */
static int check_svg(const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return bench_fail("steps", "--svg: cannot write '%s': %s", path, strerror(errno));
    fclose(f);
    return 0;
}

static int parse(int argc, char **argv, bench_args *a, const char **mode)
{
    int have_seconds = 0;
    const cli_flag flags[] = {
        {.name = "--quick", .kind = CLI_SWITCH, .dst = &a->quick},
        {.name = "--seconds", .kind = CLI_REAL, .dst = &a->seconds, .sign = CLI_POSITIVE,
         .lo = 0, .hi = 3600, .given = &have_seconds},
        {.name = "--json", .kind = CLI_TEXT, .dst = &a->json},
        {.name = "--svg", .kind = CLI_TEXT, .dst = &a->svg},
        {.name = "--backend", .kind = CLI_TEXT, .dst = &a->backend},
        {.name = "--threads", .kind = CLI_INT, .dst = &a->threads, .lo = 0, .hi = WRC_THREADS_MAX},
        {.name = "--hog", .kind = CLI_SWITCH, .dst = &a->hog},
        {.name = "--contacts-from", .kind = CLI_TEXT, .dst = &a->contacts_from},
    };
    int r = cli_parse("", argc, argv, flags, sizeof flags / sizeof flags[0], mode);
    if (r == CLI_HELP)
        usage(stdout);
    if (r)
        return r;
    if (!*mode)
        *mode = "steps";
    if (strcmp(*mode, "steps") && strcmp(*mode, "kernels") && strcmp(*mode, "amdahl") &&
        strcmp(*mode, "accuracy") && strcmp(*mode, "scalar")) {
        fprintf(stderr, "bench: unknown mode '%s' (steps, amdahl, kernels, accuracy or scalar)\n",
                *mode);
        return 2;
    }
    if (a->quick && !have_seconds)
        a->seconds = 0.01;
    if (strcmp(*mode, "steps") != 0 && (a->svg || a->backend || a->hog)) {
        fprintf(stderr, "bench %s: --svg, --backend and --hog are options of bench steps\n",
                *mode);
        return 2;
    }
    if (a->backend && (r = check_backend(a->backend)))
        return r;
    return a->svg ? check_svg(a->svg) : 0;
}

int main(int argc, char **argv)
{
    bench_args a = {0, 0.2, NULL, NULL, NULL, 0, 0, NULL};
    const char *mode = NULL;
    int r = parse(argc, argv, &a, &mode);
    if (r)
        return r == CLI_HELP ? 0 : r;
    if (strcmp(mode, "steps") == 0)
        return a.hog ? bench_hog(&a) : bench_steps(&a);
    if (strcmp(mode, "accuracy") == 0)
        return bench_accuracy(&a);
    if (strcmp(mode, "scalar") == 0)
        return bench_scalar(&a);
#ifdef WRC_HAVE_OPENMP
    if (strcmp(mode, "amdahl") == 0)
        return bench_amdahl(&a);
#else
    if (strcmp(mode, "amdahl") == 0)
        return bench_fail("amdahl", "needs the openmp backend, which this build lacks");
#endif
    return bench_kernels(&a);
}
