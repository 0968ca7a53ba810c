/* SPDX-License-Identifier: Apache-2.0 */
/* Hertz: exact coefficients against independent values, limits and equilibrium; the
 * table against the exact solution over its whole range. */
#include <float.h>

#include "test_util.h"
#include "cube_root.h"

static const double deg = M_PI / 180.0;

/* Exact m, n computed to 30 digits (contact-facts.md of the project's references). */
static const double exact_values[][3] = {
    {10, 6.6115, 0.3110}, {20, 3.8160, 0.4121}, {30, 2.7306, 0.4931}, {45, 1.9265, 0.6038},
    {60, 1.4858, 0.7171}, {80, 1.1278, 0.8927}, {90, 1.0, 1.0},
};

static void elliptic_integrals_known_values(void **state)
{
    (void)state;
    double K, E;
    assert_int_equal(wrc_elliptic_ke(0.0, &K, &E), WRC_OK);
    assert_close(K, M_PI / 2, 1e-15, 0);
    assert_close(E, M_PI / 2, 1e-15, 0);
    /* k = 1/sqrt(2): K = Gamma(1/4)^2 / (4 sqrt(pi)), E from Legendre's relation. */
    assert_int_equal(wrc_elliptic_ke(sqrt(0.5), &K, &E), WRC_OK);
    assert_close(K, 1.8540746773013719, 1e-14, 0);
    assert_close(E, 1.3506438810476755, 1e-14, 0);
    assert_int_equal(wrc_elliptic_ke(1.0, &K, &E), WRC_INVALID_ARGUMENT);
}

static void exact_coefficients_match_reference(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof exact_values / sizeof exact_values[0]; i++) {
        double m, n, r;
        assert_int_equal(wrc_hertz_coefficients(exact_values[i][0] * deg, WRC_HERTZ_EXACT, &m,
                                                &n, &r, NULL),
                         WRC_OK);
        assert_close(m, exact_values[i][1], 0, 1e-4);
        assert_close(n, exact_values[i][2], 0, 1e-4);
    }
}

static wrc_hertz_input input_ab(double A, double B)
{
    wrc_hertz_input in = {82000.0, 2.0 * 8.2e10 * 1.28, 0.28, {0}};
    in.geometry.kind = WRC_GEOMETRY_CURVATURES;
    in.geometry.curvature_a = A;
    in.geometry.curvature_b = B;
    return in;
}

static void circle_is_round(void **state)
{
    (void)state;
    for (int mode = 0; mode < 2; mode++) {
        wrc_hertz_input in = input_ab(1.5, 1.5);
        wrc_hertz_result h;
        assert_int_equal(wrc_hertz(&in, (wrc_hertz_mode)mode, &h, NULL), WRC_OK);
        assert_close(h.m, 1.0, 1e-12, 0);
        assert_close(h.n, 1.0, 1e-12, 0);
        assert_close(h.a, h.b, 1e-12, 0);
        /* Circular Hertz: a^3 = 3 N R / (4 E*), R = 1/(2A), E* = E / (2 (1 - nu^2)); the
         * approach is a^2 / R. */
        double R = 1.0 / (2.0 * 1.5), Es = in.young / (2.0 * (1.0 - in.poisson * in.poisson));
        double a = cbrt(3.0 * in.load * R / (4.0 * Es));
        /* 1e-12: the bound on m = 1 above; the two cube roots (wrc__cbrt within 1.25 ulp;
         * libm's 3.4 ulp at most as measured here, not a documented bound, but even 100
         * ulp would be 1.1e-14) and c0^3's roundings add under 1.5e-15 to it */
        assert_close(h.a, a, 1e-12, 0);
        assert_close(h.approach, a * a / R, 1e-10, 0);
    }
}

static void swapping_curvatures_swaps_axes(void **state)
{
    (void)state;
    for (int mode = 0; mode < 2; mode++) {
        wrc_hertz_input in1 = input_ab(0.8, 3.1), in2 = input_ab(3.1, 0.8);
        wrc_hertz_result h1, h2;
        assert_int_equal(wrc_hertz(&in1, (wrc_hertz_mode)mode, &h1, NULL), WRC_OK);
        assert_int_equal(wrc_hertz(&in2, (wrc_hertz_mode)mode, &h2, NULL), WRC_OK);
        assert_close(h1.a, h2.b, 1e-14, 0);
        assert_close(h1.b, h2.a, 1e-14, 0);
        assert_true(h1.a > h1.b); /* the major axis along the smaller curvature */
    }
}

static void contact_check_case(void **state)
{
    (void)state;
    /* CONTACT's example: A = 0.8464e-3 /mm, B = 0.2406e-2 /mm, N = 82000 N,
     * G = 82000 N/mm^2, nu = 0.28 -> a = 8.000 mm, b = 4.000 mm. */
    for (int mode = 0; mode < 2; mode++) {
        wrc_hertz_input in = input_ab(0.8464, 2.406);
        wrc_hertz_result h;
        assert_int_equal(wrc_hertz(&in, (wrc_hertz_mode)mode, &h, NULL), WRC_OK);
        assert_close(h.a, 8.000e-3, 0, 0.0005e-3);
        assert_close(h.b, 4.000e-3, 0, 0.0005e-3);
    }
}

static void pressure_integrates_to_load(void **state)
{
    (void)state;
    wrc_hertz_input in = input_ab(0.8464, 2.406);
    wrc_hertz_result h;
    assert_int_equal(wrc_hertz(&in, WRC_HERTZ_EXACT, &h, NULL), WRC_OK);
    /* Midpoint rule over the bounding box, 3000 x 3000 cells. */
    const int n = 3000;
    double sum = 0.0, dx = 2 * h.a / n, dy = 2 * h.b / n;
    for (int i = 0; i < n; i++) {
        double y = -h.b + (i + 0.5) * dy;
        for (int j = 0; j < n; j++) {
            double x = -h.a + (j + 0.5) * dx;
            double q = 1.0 - (x / h.a) * (x / h.a) - (y / h.b) * (y / h.b);
            if (q > 0)
                sum += h.peak_pressure * sqrt(q);
        }
    }
    assert_close(sum * dx * dy, in.load, 1e-4, 0);
}

static void radii_follow_the_paper(void **state)
{
    (void)state;
    /* Eq. (5)-(7): A + B = (1/R - 1/Rw + 1/Rr) / 2, r_mn = (A - B) / (A + B). */
    wrc_hertz_input in = input_ab(0, 0);
    in.geometry.kind = WRC_GEOMETRY_RADII;
    in.geometry.rolling_radius = 0.46;
    in.geometry.wheel_radius = 0.8; /* concave tread */
    in.geometry.rail_radius = 0.3;
    wrc_hertz_result h;
    assert_int_equal(wrc_hertz(&in, WRC_HERTZ_EXACT, &h, NULL), WRC_OK);
    double sum = 0.5 * (1 / 0.46 - 1 / 0.8 + 1 / 0.3), diff = 0.5 * (1 / 0.46 + 1 / 0.8 - 1 / 0.3);
    assert_close(h.curvature_a + h.curvature_b, sum, 1e-14, 0);
    assert_close(h.curvature_a - h.curvature_b, diff, 1e-14, 0);
    assert_close(cos(h.theta), fabs(diff / sum), 1e-12, 0);
}

static void table_error_below_limit_over_its_range(void **state)
{
    (void)state;
    uint64_t seed = test_seed(__func__, 20261212);
    test_rng rng = {seed};
    double worst = 0.0, worst_theta = 0.0;
    for (int i = 0; i < 20000; i++) {
        /* half the samples uniform, half crowded towards the elongated end */
        double u = rng_uniform(&rng, 0, 1);
        double theta = (i % 2 ? 5.0 + 85.0 * u : 5.0 + 10.0 * u * u) * deg;
        double mt, nt, rt, me, ne, re;
        assert_int_equal(wrc_hertz_coefficients(theta, WRC_HERTZ_TABLE, &mt, &nt, &rt, NULL), WRC_OK);
        assert_int_equal(wrc_hertz_coefficients(theta, WRC_HERTZ_EXACT, &me, &ne, &re, NULL), WRC_OK);
        double e = fmax(fabs(mt / me - 1), fmax(fabs(nt / ne - 1), fabs(rt / re - 1)));
        if (e > worst) {
            worst = e;
            worst_theta = theta;
        }
    }
    print_message("table vs exact (seed %llu): max relative error %.3g at %.3f deg\n",
                  (unsigned long long)seed, worst, worst_theta / deg);
    assert_true(worst < WRC_HERTZ_TABLE_MAX_REL_ERROR);
    /* and the ends of the range are accepted, beyond it refused */
    double m, n, r;
    assert_int_equal(wrc_hertz_coefficients(90 * deg, WRC_HERTZ_TABLE, &m, &n, &r, NULL), WRC_OK);
    assert_close(m, 1.0, 1e-12, 0);
    assert_int_equal(wrc_hertz_coefficients(WRC_HERTZ_TABLE_THETA_MIN_DEG * deg, WRC_HERTZ_TABLE,
                                            &m, &n, &r, NULL),
                     WRC_OK);
    wrc_error e;
    m = -1;
    assert_int_equal(wrc_hertz_coefficients(4.9 * deg, WRC_HERTZ_TABLE, &m, &n, &r, &e),
                     WRC_OUT_OF_RANGE);
    assert_non_null(strstr(e.message, "theta"));
    assert_true(m == -1);
    assert_int_equal(wrc_hertz_coefficients(4.9 * deg, WRC_HERTZ_EXACT, &m, &n, &r, NULL), WRC_OK);
}

/* The error of y as cbrt(x), in ulps of the exact root c (the spacing of the doubles at
 * c), from the cube: y - c = (y^3 - x) / (3 y^2) to first order (the next term is 1e-16 of
 * it), the cube in long double (64 bits: the truth resolves 2^-11 ulp). Independent of any
 * cbrt. */
static double cbrt_error_ulps(double y, double x)
{
    long double ly = y, d = (ly * ly * ly - (long double)x) / (3.0L * ly * ly);
    int e;
    frexpl(ly - d, &e); /* c = f 2^e, 0.5 <= f < 1: ulp(c) = 2^(e - 53) */
    return (double)(fabsl(d) / ldexpl(1.0L, e - 53));
}

/* The cube root's first guess on [1, 2) (x = m: no scaling, the polynomial alone, in
 * doubles as the library evaluates it) within cube_root.h's E + 1e-14 (its roundings: at
 * most 6 on a path, each u of at most sum |c_k| 2^k = 6.63, 4.4e-15, and the
 * coefficients' own, 3.7e-16), its
 * relative error e from the cube: with eps = y^3/m - 1 in long double (64 bits: 1e-19 of
 * the 1e-6 measured), e = (1 + eps)^(1/3) - 1 = eps/3 - eps^2/9 + 5 eps^3/81 (the next
 * term is below 1e-22). On 2^20 + 1 points: between them the error can exceed the
 * points' worst only near its extrema, by |e''| h^2 / 8 with h = 2^-20 and |e''| < 1.1
 * (p'' / f, 2 p' f' / f^2 and p (2 f'^2 / f^3 + |f''| / f^2) at most 0.22, 0.23 and 0.56
 * for f = cbrt(m) >= 1, p <= 1.26, |p'| <= 0.34), 1.3e-13. */
static void cube_root_guess_within_its_bound(void **state)
{
    (void)state;
#if LDBL_MANT_DIG < 64
    skip();
#endif
    const int points = 1 << 20;
    double worst = 0.0, worst_m = 1.0;
    for (int i = 0; i <= points; i++) {
        const double m = i == points ? nextafter(2.0, 0.0) : 1.0 + (double)i / points;
        const long double y = wrc__cbrt_guess(m), eps = y * y * y / m - 1.0L;
        const double e = (double)fabsl(eps / 3.0L - eps * eps / 9.0L + 5.0L * eps * eps * eps / 81.0L);
        if (!(e <= worst)) {
            worst = e;
            worst_m = m;
        }
    }
    print_message("cube root's guess: worst relative error %.6e at %a\n", worst, worst_m);
    assert_true(worst <= WRC_CBRT_POLY_ERROR + 1e-14 + 1.3e-13);
    /* and not far below it: the bound is the polynomial's level, not a loose one */
    assert_true(worst >= 0.99 * WRC_CBRT_POLY_ERROR);
}

/* wrc__cbrt (the Hertz scale's cube root) over the whole range of positive doubles:
 * log-uniform samples, both sides of every power of 2 (the exponent's remainder mod 3 and
 * the polynomial's ends), the solver's range of c0^3, the ends of its fast range, exact
 * cubes; outside its range (and for 0, subnormals, negatives, infinities, NaN) it must be
 * libm's cbrt bit for bit. Bound: cube_root.h's 1.25 ulp of the exact root (derived there:
 * 0.5 the last rounding, 0.6667 the residual's rounding over 3, 0.0785 the series cut
 * after s^2, 1e-4 the rest) + 1e-3 ulp (the truth's own resolution, 2^-11 ulp, twice). */
static void cube_root_within_its_bound(void **state)
{
    (void)state;
#if LDBL_MANT_DIG < 64
    skip(); /* no 64-bit long double here for the truth */
#endif
    uint64_t seed = test_seed(__func__, 20261213);
    test_rng rng = {seed};
    double worst = 0.0, worst_x = 0.0;
    const double bound = WRC_CBRT_BOUND_ULPS + 1e-3;
    /* the solver's c0^3: (WRC_SEMI_AXIS_MIN / 0.401)^3 to (WRC_SEMI_AXIS_MAX / 4.02)^3 */
    const double lo = pow(WRC_SEMI_AXIS_MIN / 0.401, 3), hi = pow(WRC_SEMI_AXIS_MAX / 4.02, 3);
    const double ends[] = {0x1p-1000, 0x1p1000, nextafter(0x1p1000, 0), nextafter(0x1p-1000, 1),
                           lo, hi, nextafter(lo, 0), nextafter(hi, 1e300), 1.0, 2.0, 4.0, 8.0};
    for (int i = 0; i < 3000000 + 4002 + 12; i++) {
        double x;
        if (i < 3000000)
            x = ldexp(rng_uniform(&rng, 1.0, 2.0), (int)rng_uniform(&rng, -1000, 1000));
        else if (i < 3000000 + 4002) /* 2^k and the double below it, k = -1000 .. 1000 */
            x = (i - 3000000) % 2 ? nextafter(ldexp(1.0, (i - 3000000) / 2 - 1000), 0)
                                  : ldexp(1.0, (i - 3000000) / 2 - 1000);
        else
            x = ends[i - 3000000 - 4002];
        double y = wrc__cbrt(x), e = cbrt_error_ulps(y, x);
        if (!(e <= worst)) {
            worst = e;
            worst_x = x;
        }
    }
    /* exact cubes k^3 2^(3j), k < 2^17 (the cube exact): within the bound as well (they are
     * no longer exact by construction) */
    for (int k = 1; k < (1 << 17); k += 7)
        for (int j = -300; j <= 300; j += 60) {
            double root = ldexp((double)k, j), cube = root * root * root;
            double y = wrc__cbrt(cube), e = fabs(y - root) / ldexp(0x1p-52, ilogb(root));
            if (!(e <= worst)) {
                worst = e;
                worst_x = cube;
            }
        }
    print_message("wrc__cbrt (seed %llu): worst %.6f ulp at %a\n", (unsigned long long)seed,
                  worst, worst_x);
    assert_true(worst <= bound);
    /* outside its range: libm's, bit for bit (NaN as NaN) */
    const double outside[] = {0.0, -0.0, DBL_MIN, DBL_TRUE_MIN, 0x1p-1001, 0x1p1001, DBL_MAX,
                              INFINITY, -8.0, -INFINITY};
    for (size_t i = 0; i < sizeof outside / sizeof outside[0]; i++) {
        double got = wrc__cbrt(outside[i]), want = cbrt(outside[i]);
        assert_memory_equal(&got, &want, sizeof got);
    }
    assert_true(isnan(wrc__cbrt(NAN)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(elliptic_integrals_known_values),
        cmocka_unit_test(exact_coefficients_match_reference),
        cmocka_unit_test(circle_is_round),
        cmocka_unit_test(swapping_curvatures_swaps_axes),
        cmocka_unit_test(contact_check_case),
        cmocka_unit_test(pressure_integrates_to_load),
        cmocka_unit_test(radii_follow_the_paper),
        cmocka_unit_test(table_error_below_limit_over_its_range),
        cmocka_unit_test(cube_root_guess_within_its_bound),
        cmocka_unit_test(cube_root_within_its_bound),
    };
    return test_run_group("hertz", tests);
}
