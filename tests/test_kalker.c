/* SPDX-License-Identifier: Apache-2.0 */
/* Kalker's coefficients: the published rows, the interpolated values at nu = 0.28, and
 * C11 = C22 at nu = 0. */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "hertz_table.h"
#include "internal.h"
#include "kalker_lookup.h"

static void table_rows_reproduced(void **state)
{
    (void)state;
    /* The CSV in data/ is the provenance copy; the library's table must equal it. */
    FILE *f = fopen(WRC_DATA_DIR "/kalker-creep-coefficients.csv", "r");
    assert_non_null(f);
    char line[512];
    int rows = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || strncmp(line, "case", 4) == 0)
            continue;
        char kind[16];
        double g, v[9];
        int n = sscanf(line, "%15[^,],%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", kind, &g, &v[0],
                       &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8]);
        assert_int_equal(n, 11);
        double ratio = strcmp(kind, "a_le_b") == 0 ? g : 1.0 / g;
        static const double nus[3] = {0.0, 0.25, 0.5};
        for (int k = 0; k < 3; k++) {
            wrc_creep_coefficients c;
            assert_int_equal(wrc_kalker_coefficients(ratio, nus[k], &c, NULL), WRC_OK);
            assert_close(c.c11, v[0 + k], 1e-13, 0);
            assert_close(c.c22, v[3 + k], 1e-13, 0);
            assert_close(c.c23, v[6 + k], 1e-13, 0);
        }
        rows++;
    }
    fclose(f);
    assert_int_equal(rows, 19);
}

static void interpolated_values_at_nu_028(void **state)
{
    (void)state;
    static const double want[5][4] = {
        {0.2, 3.4959, 2.6341, 0.6218}, {0.5, 3.7335, 3.0256, 0.9435}, {1.0, 4.2262, 3.7049, 1.4881},
        {2.0, 5.2037, 4.9715, 2.6566}, {5.0, 7.8916, 8.3085, 6.7593},
    };
    for (int i = 0; i < 5; i++) {
        wrc_creep_coefficients c;
        assert_int_equal(wrc_kalker_coefficients(want[i][0], 0.28, &c, NULL), WRC_OK);
        assert_close(c.c11, want[i][1], 0, 1e-4);
        assert_close(c.c22, want[i][2], 0, 1e-4);
        assert_close(c.c23, want[i][3], 0, 1e-4);
    }
}

static void c11_equals_c22_at_nu_0(void **state)
{
    (void)state;
    for (double r = 0.1; r <= 10.0; r *= 1.07) {
        wrc_creep_coefficients c;
        assert_int_equal(wrc_kalker_coefficients(r, 0.0, &c, NULL), WRC_OK);
        assert_close(c.c11, c.c22, 1e-15, 0);
    }
}

static void continuous_across_rows_and_at_circle(void **state)
{
    (void)state;
    /* Linear interpolation is continuous: no jump at a/b = 1 from either branch. */
    wrc_creep_coefficients lo, hi;
    assert_int_equal(wrc_kalker_coefficients(1.0 - 1e-9, 0.28, &lo, NULL), WRC_OK);
    assert_int_equal(wrc_kalker_coefficients(1.0 + 1e-9, 0.28, &hi, NULL), WRC_OK);
    assert_close(lo.c11, hi.c11, 1e-7, 0);
    assert_close(lo.c23, hi.c23, 1e-7, 0);
}

static void outside_the_table_is_refused(void **state)
{
    (void)state;
    wrc_creep_coefficients c = {-1, -1, -1};
    wrc_error e;
    assert_int_equal(wrc_kalker_coefficients(0.09, 0.28, &c, &e), WRC_OUT_OF_RANGE);
    assert_string_equal(e.field, "a_over_b");
    assert_int_equal(wrc_kalker_coefficients(10.5, 0.28, &c, &e), WRC_OUT_OF_RANGE);
    assert_int_equal(wrc_kalker_coefficients(1.0, -0.1, &c, &e), WRC_OUT_OF_RANGE);
    assert_string_equal(e.field, "poisson");
    assert_int_equal(wrc_kalker_coefficients(NAN, 0.28, &c, &e), WRC_INVALID_ARGUMENT);
    assert_int_equal(wrc_kalker_coefficients(1.0, 0.28, NULL, &e), WRC_NULL_POINTER);
    assert_true(c.c11 == -1 && c.c22 == -1 && c.c23 == -1);
}

/* The cache of rows per nu (the current one and WRC_KALKER_SPARES more) gives the uncached
 * lookup's bits whatever the order of the materials: alternating two, cycling through
 * more than it holds (so rows are evicted and rebuilt), and after being emptied. */
static void cache_gives_the_lookups_bits_for_any_order_of_nu(void **state)
{
    (void)state;
    static const double nus[] = {0.28, 0.3, 0.28, 0.3, 0.0, 0.5, 0.25, 0.1, 0.28, 0.3,
                                 0.45, 0.28, 0.1, 0.5, 0.0, 0.28};
    wrc_kalker_cache cache;
    memset(&cache, 0xA5, sizeof cache); /* garbage but for valid, as a workspace sets it */
    cache.valid = 0;
    test_rng rng = {test_seed(__func__, 3)};
    for (int pass = 0; pass < 2; pass++) {
        for (size_t k = 0; k < 4 * (sizeof nus / sizeof nus[0]); k++) {
            double nu = nus[k % (sizeof nus / sizeof nus[0])];
            double a = rng_uniform(&rng, 1e-3, 1e-2), b = rng_uniform(&rng, 1e-3, 1e-2);
            wrc_creep_coefficients want, got;
            wrc__kalker_lookup(a, b, nu, &want);
            wrc__kalker_cached(&cache, a, b, nu, &got);
            assert_memory_equal(&got, &want, sizeof got);
            assert_true(cache.poisson == nu); /* fpgaemu reads the current rows */
        }
        cache.valid = 0;
    }
}

/* The preparation (prepare.c) against the paper's formulas evaluated directly on its own
 * semi-axes, and its three ways giving the same bits: a batch (the fast test's records,
 * wrc__prepare_many), one contact at a time with the Kalker cache, and without it. The
 * rewritten chains (1/(a b) and G/a from one division, sqrt(a b) and Kalker's g from the
 * table's m and n and the cube root's inverse) differ from the direct formulas by at most
 * about 20 roundings of eps/2 each way, 2.2e-15, plus the cube root's inverse
 * 1/c0 = c0^2 (1/c0^3), off 1/c0 by 3 times c0's error (1.25 ulp, 2.8e-16: cube_root.h)
 * and 3 roundings, 1.2e-15, twice in 1/(a b): 4.6e-15 in all; and g by a few ulps, which
 * moves C by at most d ln C / d ln g < 2 times that (the table's C changes by less than
 * 2x over g in [0.1, 1]): 1e-14 bounds it. */
static double relative(double got, double want)
{
    return want == 0.0 ? fabs(got) : fabs(got / want - 1.0);
}

static void preparation_follows_the_formulas_and_keeps_its_bits(void **state)
{
    (void)state;
    enum { N = 300 };
    static wrc_contact c[N];
    static wrc_checked g[N];
    static wrc_prepared many[N];
    test_rng rng = {test_seed(__func__, 15)};
    static const double nus[] = {0.28, 0.3, 0.25, 0.1, 0.45};
    for (int k = 0; k < N; k++) {
        c[k] = test_contact(rng_uniform(&rng, -3e-3, 3e-3), rng_uniform(&rng, -3e-3, 3e-3),
                            rng_uniform(&rng, -0.3, 0.3));
        c[k].load = rng_uniform(&rng, 1e3, 2e5);
        c[k].poisson = nus[k % 5];
        c[k].shear = k % 4 == 3 ? 8e10 : 0.0;
        c[k].geometry.rail_radius = rng_uniform(&rng, 0.1, 2.0);
        c[k].geometry.rolling_radius = rng_uniform(&rng, 0.3, 0.6);
        if (k % 3 == 1) {
            c[k].geometry.kind = WRC_GEOMETRY_CURVATURES;
            c[k].geometry.curvature_a = rng_uniform(&rng, 0.5, 3.0);
            c[k].geometry.curvature_b = rng_uniform(&rng, 0.5, 3.0);
        } else if (k % 3 == 2) {
            c[k].geometry.kind = WRC_GEOMETRY_SEMI_AXES;
            c[k].geometry.semi_axis_a = rng_uniform(&rng, 2e-3, 9e-3);
            c[k].geometry.semi_axis_b = rng_uniform(&rng, 2e-3, 9e-3);
        }
    }
    for (int mode = 0; mode < 2; mode++) {
        wrc_options o, full;
        wrc_options_init(&o);
        o.backend = "serial";
        o.hertz_mode = mode ? WRC_HERTZ_EXACT : WRC_HERTZ_TABLE;
        wrc_config cfg;
        assert_int_equal(wrc__options_read(&o, &full, NULL), WRC_OK);
        assert_int_equal(wrc__config_from_options(&full, &wrc__serial_backend.caps, &cfg, NULL),
                         WRC_OK);
        wrc_kalker_cache cache, many_cache;
        cache.valid = many_cache.valid = 0;
        assert_int_equal(wrc__first_refused(c, 0, N, g, N), N);
        wrc__prepare_many(&cfg, c, g, N, many, &many_cache);
        double worst = 0.0;
        for (int k = 0; k < N; k++) {
            wrc_prepared cached, uncached;
            wrc__prepare(&cfg, &c[k], &cached, &cache);
            wrc__prepare(&cfg, &c[k], &uncached, NULL);
            assert_memory_equal(&cached, &many[k], sizeof cached);
            assert_memory_equal(&uncached, &many[k], sizeof uncached);
            /* eq. (16)-(18) and the traction bound, directly */
            const wrc_prepared *p = &many[k];
            double a = p->a, b = p->b;
            double G = c[k].shear > 0.0 ? c[k].shear : c[k].young / (2.0 * (1.0 + c[k].poisson));
            wrc_creep_coefficients kc;
            wrc__kalker_lookup(a, b, c[k].poisson, &kc);
            double e[] = {
                relative(p->c11, kc.c11), relative(p->c22, kc.c22), relative(p->c23, kc.c23),
                relative(p->traction_scale, c[k].friction * c[k].load / (a * b * cfg.pressure_sum)),
                relative(p->cx, c[k].xi * 0.375 * G * kc.c11 / a),
                relative(p->cy, c[k].eta * 0.375 * G * kc.c22 / a),
                relative(p->cs, c[k].phi * (4.0 / M_PI) * G * sqrt(a * b) * kc.c23 / (a * a)),
            };
            for (size_t i = 0; i < sizeof e / sizeof e[0]; i++)
                worst = fmax(worst, e[i]);
        }
        print_message("%s mode: worst relative difference from the formulas %.3g\n",
                      mode ? "exact" : "table", worst);
        assert_true(worst <= 1e-14);
    }
}

/* The preparation's guess of Kalker's row from the Hertz table's interval
 * (wrc__hertz_table_kalker_row, wrc__kalker_from_rows_guessed) against the lookup that
 * locates g itself (wrc__kalker_from_rows): the same bits at every g the table gives (10
 * weights in each of its intervals, both branches, two nu), the independent truth being
 * the lookup's own location. And the guess is used, not only its fallback: g = n/m rises
 * monotonically over the table (to 1 at 90 deg), so in [0.1, 1] it crosses the 8
 * boundaries between Kalker's 9 rows and reaches g = 1 (u = 9, past the last row's
 * [8, 9)): at most 9 intervals may hold a g >= 0.1 whose row is not their first point's. */
static void kalker_row_guessed_from_the_hertz_table(void **state)
{
    (void)state;
    wrc_kalker_cache cache;
    cache.valid = 0;
    int intervals_missed = 0;
    for (int nu_at = 0; nu_at < 2; nu_at++) {
        wrc__kalker_cache_use(&cache, nu_at ? 0.3 : 0.28);
        const double *rows = &cache.rows[cache.current][0][0][0];
        for (int i = 0; i + 1 < wrc__hertz_table_count; i++) {
            int missed = 0;
            for (int k = 0; k <= 9; k++) {
                const double w = k < 9 ? k / 9.0 : nextafter(1.0, 0.0);
                double m, n, r;
                wrc__hertz_table_lerp(i, w, &m, &n, &r);
                const double g = n / m, u = g * 10.0 - 1.0;
                const int row = wrc__hertz_table_kalker_row[i];
                /* (below g = 0.1, outside Kalker's table, no contact the fast test
                 * accepts: the table's first intervals, 5 to 18.8 deg) */
                missed |= g >= 0.1 && !(u >= row && u < row + 1);
                for (int branch = 0; branch < 2; branch++) {
                    wrc_creep_coefficients guessed, located;
                    wrc__kalker_from_rows_guessed(rows, branch, g, row, &guessed);
                    wrc__kalker_from_rows(rows, branch, g, &located);
                    assert_memory_equal(&guessed, &located, sizeof guessed);
                }
            }
            intervals_missed += missed && nu_at == 0;
        }
    }
    print_message("%d of %d intervals hold a g >= 0.1 outside their guessed row\n",
                  intervals_missed, wrc__hertz_table_count - 1);
    assert_true(intervals_missed <= 9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(table_rows_reproduced),
        cmocka_unit_test(interpolated_values_at_nu_028),
        cmocka_unit_test(c11_equals_c22_at_nu_0),
        cmocka_unit_test(continuous_across_rows_and_at_circle),
        cmocka_unit_test(outside_the_table_is_refused),
        cmocka_unit_test(cache_gives_the_lookups_bits_for_any_order_of_nu),
        cmocka_unit_test(preparation_follows_the_formulas_and_keeps_its_bits),
        cmocka_unit_test(kalker_row_guessed_from_the_hertz_table),
    };
    return cmocka_run_group_tests_name("kalker", tests, NULL, NULL);
}
