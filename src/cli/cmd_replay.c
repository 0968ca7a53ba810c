/* wrc replay: the paper's validation flow (Fig. 16). The contact inputs recorded in a
 * trace are re-run through a backend and through a reference, step by step, and the
 * relative errors of Fx and Fy are reported. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "csv.h"
#include "svg.h"

static void help(void)
{
    printf("usage: wrc replay TRACE.csv --backend NAME [--reference serial] [--contacts 4]\n"
           "                  [--out DIR] [--grid ... --precision ... as in wrc solve]\n\n"
           "Reads the contacts c0_ .. c(K-1)_ of each row of a wrc sim trace (N, a, b, xi,\n"
           "eta, phi, f), solves each step's K contacts in one call on the backend and on the\n"
           "reference (in double precision), and reports the relative error of Fx and Fy: |F - F_ref| divided by\n"
           "max(|F_ref|, 1e-3 f N) (so that forces passing through zero do not divide by\n"
           "zero), its maximum, RMS and histogram, and the backend's time per step.\n"
           "--contacts 2 replays the leading wheelset only, as the paper did. --out DIR writes\n"
           "errors.csv and errors.svg.\n");
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int cmd_replay(int argc, char **argv)
{
    cli_contact_args a;
    cli_contact_defaults(&a);
    const char *trace = NULL, *reference = "serial", *out = NULL;
    int k_contacts = 4;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0) {
            help();
            return CLI_OK;
        } else if (strcmp(argv[i], "--reference") == 0) {
            if (!(reference = cli_value("replay", argc, argv, &i)))
                return CLI_USAGE;
        } else if (strcmp(argv[i], "--out") == 0) {
            if (!(out = cli_value("replay", argc, argv, &i)))
                return CLI_USAGE;
        } else if (strcmp(argv[i], "--contacts") == 0) {
            const char *v = cli_value("replay", argc, argv, &i);
            if (!v || !cli_integer("replay", "--contacts", v, 1, 4, &k_contacts))
                return CLI_USAGE;
        } else if (argv[i][0] != '-' && !trace) {
            trace = argv[i];
        } else {
            int r = cli_contact_flag("replay", argc, argv, &i, &a);
            if (r < 0)
                return CLI_USAGE;
            if (r == 0)
                return cli_unknown("replay", argv[i]);
        }
    }
    if (!trace) {
        fprintf(stderr, "wrc replay: a trace file is required (see wrc replay --help)\n");
        return CLI_USAGE;
    }
    /* the K contacts of each step, read column group by column group */
    wrc_contact *per[4] = {NULL, NULL, NULL, NULL};
    size_t steps = 0;
    int rc = CLI_OK;
    for (int k = 0; k < k_contacts; k++) {
        char prefix[16];
        snprintf(prefix, sizeof prefix, "c%d_", k);
        size_t n;
        wrc_contact def = a.contact;
        def.geometry.kind = WRC_GEOMETRY_SEMI_AXES;
        if (!csv_read_contacts(trace, prefix, &def, &per[k], &n)) {
            rc = CLI_USAGE;
            goto done;
        }
        if (k && n != steps) {
            fprintf(stderr, "wrc replay: '%s': contacts have different row counts\n", trace);
            rc = CLI_USAGE;
            goto done;
        }
        steps = n;
    }
    if (steps == 0) {
        fprintf(stderr, "wrc replay: '%s' has no rows\n", trace);
        rc = CLI_USAGE;
        goto done;
    }
    wrc_options ro = a.options;
    ro.backend = reference;
    ro.precision = WRC_PRECISION_DOUBLE; /* the reference is double, whatever is replayed */
    wrc_solver *sb = NULL, *sr = NULL;
    wrc_error e;
    wrc_status st = wrc_solver_create(&a.options, &sb, &e);
    if (!st)
        st = wrc_solver_create(&ro, &sr, &e);
    if (st) {
        rc = cli_library_error("replay", st, &e);
        wrc_solver_destroy(sb);
        goto done;
    }
    double *err = malloc(2 * steps * (size_t)k_contacts * sizeof *err);
    double *t = malloc(steps * sizeof *t);
    double *ex = malloc(steps * sizeof *ex), *ey = malloc(steps * sizeof *ey), *tt = malloc(steps * sizeof *tt);
    if (!err || !t || !ex || !ey || !tt) {
        fprintf(stderr, "wrc replay: out of memory\n");
        rc = CLI_FAILED;
        goto cleanup;
    }
    double sum2 = 0, worst = 0, worst_fx = 0, worst_fy = 0;
    size_t n_err = 0;
    for (size_t i = 0; i < steps; i++) {
        wrc_contact c[4];
        wrc_result rb[4], rr[4];
        for (int k = 0; k < k_contacts; k++)
            c[k] = per[k][i];
        double t0 = wall();
        st = wrc_solve(sb, c, (size_t)k_contacts, rb, NULL);
        t[i] = wall() - t0;
        if (!st)
            st = wrc_solve(sr, c, (size_t)k_contacts, rr, NULL);
        if (st) {
            fprintf(stderr, "wrc replay: step %zu: ", i);
            rc = cli_library_error("replay", st, wrc_solver_last_error(sb)->status ? wrc_solver_last_error(sb) : wrc_solver_last_error(sr));
            goto cleanup;
        }
        ex[i] = ey[i] = 0;
        tt[i] = (double)i;
        for (int k = 0; k < k_contacts; k++) {
            double floor_f = 1e-3 * c[k].friction * c[k].load;
            double e1 = fabs(rb[k].fx - rr[k].fx) / fmax(fabs(rr[k].fx), floor_f);
            double e2 = fabs(rb[k].fy - rr[k].fy) / fmax(fabs(rr[k].fy), floor_f);
            err[n_err++] = e1;
            err[n_err++] = e2;
            sum2 += e1 * e1 + e2 * e2;
            worst_fx = fmax(worst_fx, e1);
            worst_fy = fmax(worst_fy, e2);
            if (k == 0) {
                ex[i] = fmax(e1, 1e-18);
                ey[i] = fmax(e2, 1e-18);
            }
        }
    }
    worst = fmax(worst_fx, worst_fy);
    qsort(t, steps, sizeof *t, cmp);
    printf("replay of %s: %zu steps x %d contacts, %s (%s) against %s\n", trace, steps, k_contacts,
           wrc_solver_backend(sb), wrc_solver_device(sb), wrc_solver_backend(sr));
    printf("relative error of Fx: max %.3g; of Fy: max %.3g; RMS of both %.3g\n", worst_fx,
           worst_fy, sqrt(sum2 / (double)n_err));
    printf("histogram of the relative errors (Fx and Fy together):\n");
    int bins[19] = {0};
    for (size_t i = 0; i < n_err; i++) {
        int b = err[i] <= 0 ? 0 : (int)floor(log10(err[i])) + 18;
        bins[b < 0 ? 0 : b > 18 ? 18 : b]++;
    }
    for (int b = 0; b < 19; b++)
        if (bins[b]) {
            if (b == 0)
                printf("  below 1e-17 (or exact) %10d\n", bins[b]);
            else
                printf("  [1e%-3d, 1e%-3d)         %10d\n", b - 18, b - 17, bins[b]);
        }
    printf("time per step on %s: median %.2f us, p99 %.2f us, max %.2f us (2 ms budget: %.3f %%)\n",
           wrc_solver_backend(sb), t[steps / 2] * 1e6, t[(size_t)(0.99 * (double)(steps - 1))] * 1e6,
           t[steps - 1] * 1e6, 100 * t[steps / 2] / 2e-3);
    (void)worst;
    if (out && !cli_make_dir("replay", out)) {
        rc = CLI_FAILED;
    } else if (out) {
        char path[1024];
        snprintf(path, sizeof path, "%s/errors.svg", out);
        const double *ys[2] = {ex, ey};
        static const char *const nm[2] = {"Fx, contact 0", "Fy, contact 0"};
        svg_panel p = {"Relative error against the reference, leading left contact", "step",
                       "relative error", tt, ys, nm, 2, steps, 0, 1};
        if (!svg_write(path, &p, 1)) {
            fprintf(stderr, "wrc replay: cannot write '%s' \n", path);
            rc = CLI_FAILED;
            goto cleanup;
        }
        printf("plot: %s\n", path);
    }
cleanup:
    free(err);
    free(t);
    free(ex);
    free(ey);
    free(tt);
    wrc_solver_destroy(sb);
    wrc_solver_destroy(sr);
done:
    for (int k = 0; k < 4; k++)
        free(per[k]);
    return rc;
}
