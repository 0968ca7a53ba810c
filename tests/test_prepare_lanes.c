/* SPDX-License-Identifier: Apache-2.0 */
/* The preparation in AVX2 lanes (src/core/prepare_avx2.c) against the scalar path it
 * stands for: the same bits of every prepared member, the same first refused contact,
 * and its cube root bit for bit against cube_root.h's over the doubles' whole range. The
 * independent truth is the scalar path itself (whose values tests/test_hertz.c and
 * test_kalker.c check against the formulas); equality is exact, so there is no bound. */
#include "test_util.h"

#include <float.h>

#include "cube_root.h"
#include "internal.h"

/* A configuration with the AVX2 kernel (so the preparation in lanes), or 0 where the CPU
 * or the build has none. */
static int lanes_config(wrc_hertz_mode mode, wrc_config *cfg)
{
    wrc_options o;
    wrc_options_init(&o);
    o.kernel = WRC_KERNEL_AVX2;
    o.hertz_mode = mode;
    wrc_error e;
    if (wrc__config_from_options(&o, NULL, cfg, &e) != WRC_OK) {
        print_message("no AVX2 preparation here (%s)\n", e.message);
        return 0;
    }
    assert_true(wrc__prepare_in_lanes(cfg)); /* an AVX2 kernel prepares in lanes */
    return 1;
}

static const double poissons[] = {0.0, 0.25, 0.28, 0.3, 0.45, 0.499, 0.1, 0.2, 0.22, 0.26, 0.33};

/* A random contact of the given kind, mostly inside the domain. */
static wrc_contact random_contact(test_rng *r, wrc_geometry_kind kind, int distinct_nu)
{
    wrc_contact c;
    wrc_contact_init(&c);
    c.load = rng_uniform(r, 1e3, 2e5);
    c.young = rng_uniform(r, 0.5e11, 3e11);
    c.poisson = poissons[(int)rng_uniform(r, 0, distinct_nu)];
    c.shear = rng_uniform(r, 0, 1) < 0.3 ? rng_uniform(r, 2e10, 9e10) : 0.0;
    c.friction = rng_uniform(r, 0, 1) < 0.1 ? 0.0 : rng_uniform(r, 0.05, 0.6);
    c.xi = rng_uniform(r, -3e-3, 3e-3);
    c.eta = rng_uniform(r, -3e-3, 3e-3);
    c.phi = rng_uniform(r, -0.5, 0.5);
    c.geometry.kind = kind;
    if (kind == WRC_GEOMETRY_CURVATURES) {
        c.geometry.curvature_a = rng_uniform(r, 0.3, 3);
        c.geometry.curvature_b = c.geometry.curvature_a * rng_uniform(r, 0.05, 20);
    } else if (kind == WRC_GEOMETRY_RADII) {
        c.geometry.rolling_radius = rng_uniform(r, 0.3, 0.6);
        double u = rng_uniform(r, 0, 1);
        c.geometry.wheel_radius = u < 0.4 ? INFINITY : u < 0.7 ? rng_uniform(r, -2, -0.3)
                                                                : rng_uniform(r, 0.5, 5);
        c.geometry.rail_radius = rng_uniform(r, 0, 1) < 0.1 ? INFINITY : rng_uniform(r, 0.15, 0.5);
    } else {
        c.geometry.semi_axis_a = rng_uniform(r, 1e-3, 1e-2);
        c.geometry.semi_axis_b = c.geometry.semi_axis_a * rng_uniform(r, 0.12, 8);
    }
    return c;
}

/* n contacts the fast test accepts: of one kind, or kinds mixed (kind < 0). */
static void valid_batch(test_rng *r, int kind, int distinct_nu, size_t n, wrc_contact *c)
{
    for (size_t k = 0; k < n;) {
        wrc_geometry_kind kk = kind >= 0 ? (wrc_geometry_kind)kind
                                         : (wrc_geometry_kind)(int)rng_uniform(r, 0, 3);
        c[k] = random_contact(r, kk, distinct_nu);
        if (wrc__contact_in_domain(&c[k]))
            k++;
    }
}

static void assert_same_bits(const wrc_prepared *got, const wrc_prepared *want, size_t k)
{
    if (memcmp(got, want, sizeof *got) != 0) {
        print_error("contact %zu: a %.17g/%.17g b %.17g/%.17g ts %.17g/%.17g cx %.17g/%.17g "
                    "cs %.17g/%.17g c11 %.17g/%.17g\n", k, got->a, want->a, got->b, want->b,
                    got->traction_scale, want->traction_scale, got->cx, want->cx, got->cs,
                    want->cs, got->c11, want->c11);
        fail();
    }
}

enum { MAX_N = 150 };

/* Batches of every size up to 70 and a few longer (blocks of 64 and their tails), of each
 * kind and mixed, 1 to 11 values of nu (past the cache's 8 slots), both Hertz modes: the
 * lanes' preparation against wrc__prepare() on each contact, bit for bit. */
static void lanes_keep_the_scalar_bits(void **state)
{
    (void)state;
    test_rng r = {test_seed("lanes_keep_the_scalar_bits", 15)};
    static wrc_contact c[MAX_N];
    static wrc_prepared got[MAX_N], want[MAX_N];
    static wrc_checked g[MAX_N];
    for (int mode = 0; mode < 2; mode++) {
        wrc_config cfg;
        if (!lanes_config(mode ? WRC_HERTZ_EXACT : WRC_HERTZ_TABLE, &cfg))
            skip();
        size_t checked = 0;
        for (int kind = -1; kind < 3; kind++)
            for (size_t n = 1; n <= MAX_N; n += n < 70 ? 1 : 37) {
                int distinct = 1 + (int)(n % 11);
                valid_batch(&r, kind, distinct, n, c);
                wrc_kalker_cache lanes_cache = {0}, scalar_cache = {0};
                wrc__prepare_validated(&cfg, c, n, g, got, &lanes_cache);
                for (size_t k = 0; k < n; k++)
                    wrc__prepare(&cfg, &c[k], &want[k], &scalar_cache);
                for (size_t k = 0; k < n; k++)
                    assert_same_bits(&got[k], &want[k], k);
                checked += n;
            }
        print_message("%s mode: %zu contacts, the same bits\n", mode ? "exact" : "table", checked);
    }
}

/* A batch with refused contacts placed anywhere (each field the fast test reads, spoilt):
 * the same first refused contact as wrc__first_refused(), the contacts before it prepared
 * with the scalar bits, and a check-only pass (nothing kept) finding the same. */
static void lanes_refuse_the_same_first_contact(void **state)
{
    (void)state;
    test_rng r = {test_seed("lanes_refuse_the_same_first_contact", 16)};
    wrc_config cfg;
    if (!lanes_config(WRC_HERTZ_TABLE, &cfg))
        skip();
    static wrc_contact c[MAX_N];
    static wrc_prepared got[MAX_N], want[MAX_N];
    static wrc_checked g[MAX_N];
    for (int trial = 0; trial < 600; trial++) {
        size_t n = 1 + (size_t)rng_uniform(&r, 0, 90);
        valid_batch(&r, trial % 4 - 1, 3, n, c);
        size_t bad = (size_t)rng_uniform(&r, 0, (double)n);
        switch (trial % 12) {
        case 0: c[bad].load = -1.0; break;
        case 1: c[bad].poisson = NAN; break;
        case 2: c[bad].xi = 11.0; break;
        case 3: c[bad].friction = -0.1; break;
        case 4: c[bad].geometry.kind = (wrc_geometry_kind)7; break;
        case 5: c[bad].young = INFINITY; break;
        case 6: /* an ellipse outside Kalker's table */
            c[bad].geometry.kind = WRC_GEOMETRY_CURVATURES;
            c[bad].geometry.curvature_a = 1.0;
            c[bad].geometry.curvature_b = 200.0;
            break;
        case 8: /* radii: a NaN wheel radius, a zero rolling radius, a conformal pair */
        case 9:
        case 10:
            c[bad].geometry.kind = WRC_GEOMETRY_RADII;
            c[bad].geometry.rolling_radius = trial % 12 == 9 ? 0.0 : 0.46;
            c[bad].geometry.wheel_radius = trial % 12 == 8 ? NAN : 0.3001;
            c[bad].geometry.rail_radius = 0.3;
            break;
        default: /* semi-axes of ratio 20 */
            c[bad].geometry.kind = WRC_GEOMETRY_SEMI_AXES;
            c[bad].geometry.semi_axis_a = 1e-2;
            c[bad].geometry.semi_axis_b = 5e-4;
            break;
        }
        size_t scalar = wrc__first_refused(c, 0, n, g, n);
        assert_int_equal(scalar, bad);
        wrc_kalker_cache lanes_cache = {0}, scalar_cache = {0};
        assert_int_equal(wrc__check_prepare(&cfg, c, 0, n, n, got, &lanes_cache), scalar);
        assert_int_equal(wrc__check_prepare(&cfg, c, 0, n, 0, got, &lanes_cache), scalar);
        for (size_t k = 0; k < bad; k++) {
            wrc__prepare(&cfg, &c[k], &want[k], &scalar_cache);
            assert_same_bits(&got[k], &want[k], k);
        }
        if (bad + 1 < n) /* resumed after it, as the serial batch does */
            assert_int_equal(wrc__check_prepare(&cfg, c, bad + 1, n, n, got, &lanes_cache), n);
    }
}

/* The radii's range tests in lanes against the scalar path's, value by value at the edges
 * of the ranges, for each of the three radii (the lanes test the rail's R itself where the
 * scalar path tests |R| and R > 0: the same verdict): the same first refused contact, or
 * none, and the same bits before it. */
static void lanes_test_the_radii_as_the_scalar_path(void **state)
{
    (void)state;
    test_rng r = {test_seed("lanes_test_the_radii_as_the_scalar_path", 19)};
    wrc_config cfg;
    if (!lanes_config(WRC_HERTZ_TABLE, &cfg))
        skip();
    const double edges[] = {0.3, -0.3, INFINITY, -INFINITY, 0.0, -0.0, NAN, -NAN,
                            WRC_RADIUS_MIN, nextafter(WRC_RADIUS_MIN, 0.0), -WRC_RADIUS_MIN,
                            WRC_RADIUS_MAX, nextafter(WRC_RADIUS_MAX, INFINITY),
                            -WRC_RADIUS_MAX, DBL_MAX, -DBL_MAX, DBL_TRUE_MIN, -DBL_TRUE_MIN};
    enum { N = 13 }; /* three groups in lanes and one contact after them */
    static wrc_contact c[N];
    static wrc_prepared got[N], want[N];
    static wrc_checked g[N];
    size_t refused = 0, accepted = 0;
    for (int member = 0; member < 3; member++) {
        for (size_t v = 0; v < sizeof edges / sizeof edges[0]; v++) {
            valid_batch(&r, WRC_GEOMETRY_RADII, 2, N, c);
            const size_t bad = (size_t)rng_uniform(&r, 0, 12); /* in a group */
            double *radius = member == 0   ? &c[bad].geometry.rolling_radius
                             : member == 1 ? &c[bad].geometry.wheel_radius
                                           : &c[bad].geometry.rail_radius;
            *radius = edges[v];
            const size_t scalar = wrc__first_refused(c, 0, N, g, N);
            wrc_kalker_cache lanes_cache = {0}, scalar_cache = {0};
            assert_int_equal(wrc__check_prepare(&cfg, c, 0, N, N, got, &lanes_cache), scalar);
            assert_int_equal(wrc__check_prepare(&cfg, c, 0, N, 0, got, &lanes_cache), scalar);
            for (size_t k = 0; k < scalar; k++) {
                wrc__prepare(&cfg, &c[k], &want[k], &scalar_cache);
                assert_same_bits(&got[k], &want[k], k);
            }
            scalar < N ? refused++ : accepted++;
        }
    }
    print_message("%zu batches refused at the same contact, %zu accepted whole\n", refused,
                  accepted);
    assert_true(refused > 0 && accepted > 0);
}

/* A block whose groups change the Kalker cache under the later ones: the cache full (8
 * values of nu), the first group brings a 9th, which takes the slot of the 1st; the next
 * group's nu is that 1st, whose slot the lanes found before the first group ran, and so on
 * down the block. Each group must read the rows its nu has when it runs, as the scalar
 * path does contact by contact: the same bits. */
static void lanes_follow_the_kalker_cache_through_a_block(void **state)
{
    (void)state;
    test_rng r = {test_seed("lanes_follow_the_kalker_cache_through_a_block", 18)};
    enum { N = 64, FULL = 8 }; /* one block of 16 groups; WRC_KALKER_SLOTS values */
    assert_int_equal(WRC_KALKER_SLOTS, FULL);
    static wrc_contact c[N];
    static wrc_prepared got[N], want[N];
    static wrc_checked g[N];
    for (int mode = 0; mode < 2; mode++) {
        wrc_config cfg;
        if (!lanes_config(mode ? WRC_HERTZ_EXACT : WRC_HERTZ_TABLE, &cfg))
            skip();
        for (int kind = 0; kind < 3; kind++) {
            valid_batch(&r, kind, 1, N, c);
            /* group 0: the 9th nu; group i > 0: the nu of slot i - 1, which group i - 1 evicted */
            for (size_t k = 0; k < N; k++)
                c[k].poisson = poissons[k < 4 ? FULL : (k / 4 - 1) % FULL];
            wrc_kalker_cache lanes_cache = {0}, scalar_cache = {0};
            for (int s = 0; s < FULL; s++) {
                wrc__kalker_cache_use(&lanes_cache, poissons[s]);
                wrc__kalker_cache_use(&scalar_cache, poissons[s]);
            }
            wrc__prepare_validated(&cfg, c, N, g, got, &lanes_cache);
            for (size_t k = 0; k < N; k++)
                wrc__prepare(&cfg, &c[k], &want[k], &scalar_cache);
            for (size_t k = 0; k < N; k++)
                assert_same_bits(&got[k], &want[k], k);
        }
    }
}

/* The lanes' cube root against cube_root.h's on every exponent of the doubles (both signs,
 * zero, subnormals, infinities, NaN: libm's there) with random mantissas, bit for bit. */
static void lanes_cube_root_is_the_scalar_one(void **state)
{
    (void)state;
    test_rng r = {test_seed("lanes_cube_root_is_the_scalar_one", 17)};
    double x[4], inv[4], out[4];
    if (!wrc__cbrt_in_lanes(x, x, out)) {
        print_message("no AVX2 here\n");
        skip();
    }
    size_t checked = 0;
    for (int e = -1074; e <= 1024; e++)
        for (int t = 0; t < 8; t++) {
            for (int j = 0; j < 4; j++) {
                double m = rng_uniform(&r, 1.0, 2.0);
                x[j] = e == 1024 ? (t & 1 ? INFINITY : NAN) : ldexp(m, e);
                if (t == 7 && j == 3)
                    x[j] = -x[j];
                if (t == 6 && j == 2)
                    x[j] = 0.0;
                inv[j] = 1.0 / x[j];
            }
            assert_true(wrc__cbrt_in_lanes(x, inv, out));
            for (int j = 0; j < 4; j++) {
                double want = wrc__cbrt_given_inverse(x[j], inv[j]);
                if (memcmp(&out[j], &want, sizeof want) != 0) {
                    print_error("cbrt(%a): lanes %a, scalar %a\n", x[j], out[j], want);
                    fail();
                }
                checked++;
            }
        }
    print_message("%zu cube roots, the same bits\n", checked);
}

/* A call of one contact (wrc__check_prepare_single, and wrc__check_prepare on one
 * contact, which the serial batch takes for n = 1): the fast test's verdict of
 * wrc__contact_in_domain() and, where it passes, wrc__prepare()'s bits; where it refuses,
 * *p untouched. Valid contacts of each kind and both Hertz modes, and each field the test
 * reads spoilt (the radii's own range tests too: the divisions now come before them), on
 * the AVX2 kernel and the generic one. */
static void one_contact_is_checked_and_prepared_as_the_batch(void **state)
{
    (void)state;
    test_rng r = {test_seed("one_contact_is_checked_and_prepared_as_the_batch", 17)};
    size_t accepted = 0, refused = 0;
    for (int setup = 0; setup < 4; setup++) {
        wrc_options o;
        wrc_options_init(&o);
        o.kernel = setup < 2 ? WRC_KERNEL_AVX2 : WRC_KERNEL_GENERIC;
        o.hertz_mode = setup % 2 ? WRC_HERTZ_EXACT : WRC_HERTZ_TABLE;
        wrc_config cfg;
        wrc_error e;
        if (wrc__config_from_options(&o, NULL, &cfg, &e) != WRC_OK)
            continue; /* no AVX2 here: the generic setups still run */
        wrc_kalker_cache one_cache = {0}, scalar_cache = {0};
        for (int trial = 0; trial < 3000; trial++) {
            wrc_contact c;
            valid_batch(&r, trial % 3, 1 + trial % 11, 1, &c);
            const double bad = trial % 2 ? 1e-6 : 1e31; /* a radius outside its range */
            switch (trial % 40) {
            case 0: c.load = -1.0; break;
            case 1: c.poisson = NAN; break;
            case 2: c.xi = 11.0; break;
            case 3: c.friction = -0.1; break;
            case 4: c.geometry.kind = (wrc_geometry_kind)7; break;
            case 5: c.young = INFINITY; break;
            case 6: c.geometry.curvature_b = 200.0 * c.geometry.curvature_a; break;
            case 7: c.geometry.rolling_radius = trial % 2 ? 0.0 : INFINITY; break;
            case 8: c.geometry.wheel_radius = trial % 3 ? NAN : bad; break;
            case 9: c.geometry.rail_radius = trial % 3 ? -0.3 : bad; break;
            case 10: c.geometry.rail_radius = c.geometry.wheel_radius = 0.3001; break;
            case 11: c.geometry.semi_axis_b = 20.0 * c.geometry.semi_axis_a; break;
            case 12: c.geometry.wheel_radius = -INFINITY; break;
            default: break; /* valid */
            }
            const int want_ok = wrc__contact_in_domain(&c);
            wrc_prepared got, want, untouched;
            memset(&got, 0xA5, sizeof got);
            untouched = got;
            const int ok = wrc__check_prepare_single(&cfg, &c, &got, &one_cache);
            assert_int_equal(ok, want_ok);
            /* the independent truth for what it accepts: the detailed checks (validate.c,
             * which name the field) accept it too */
            if (ok)
                assert_int_equal(wrc__validate_contact_detailed(&cfg, &c, 0, &e), WRC_OK);
            if (!ok) {
                assert_memory_equal(&got, &untouched, sizeof got);
                refused++;
                continue;
            }
            wrc__prepare(&cfg, &c, &want, &scalar_cache);
            assert_same_bits(&got, &want, (size_t)trial);
            /* and as the batch path of this handle prepares it: the lanes where it has
             * them, else the scalar batch (a build or a kernel without AVX2) */
            memset(&got, 0xA5, sizeof got);
            if (wrc__prepare_in_lanes(&cfg)) {
                assert_int_equal(wrc__check_prepare(&cfg, &c, 0, 1, 1, &got, &one_cache), 1);
            } else {
                wrc_checked g;
                wrc__prepare_validated(&cfg, &c, 1, &g, &got, &one_cache);
            }
            assert_same_bits(&got, &want, (size_t)trial);
            accepted++;
        }
    }
    print_message("%zu contacts accepted with the same bits, %zu refused untouched\n",
                  accepted, refused);
    assert_true(accepted > 0 && refused > 0);
}

/* A call of one contact through wrc_solve (its shorter call: wrc__validate_and_solve_one,
 * then wrc__solve_one_avx2 or wrc__solve_one_scalar) on serial handles of either kernel,
 * precision and Hertz mode: each result bit for bit the batch's of the same contacts (the
 * batch takes the lanes or the scalar batch path, the independent truth here); a contact
 * that the checks refuse gets the status and field of the detailed checks (validate.c)
 * with its result untouched, and the next good call succeeds with the error cleared. */
static void one_contact_a_call_solves_as_the_batch(void **state)
{
    (void)state;
    enum { N = 48 };
    test_rng r = {test_seed("one_contact_a_call_solves_as_the_batch", 18)};
    int setups = 0;
    for (int setup = 0; setup < 8; setup++) {
        wrc_options o;
        wrc_options_init(&o);
        o.backend = "serial";
        o.kernel = setup & 1 ? WRC_KERNEL_GENERIC : WRC_KERNEL_AVX2;
        o.precision = setup & 2 ? WRC_PRECISION_FLOAT : WRC_PRECISION_DOUBLE;
        o.hertz_mode = setup & 4 ? WRC_HERTZ_EXACT : WRC_HERTZ_TABLE;
        wrc_solver *s;
        if (wrc_solver_create(&o, &s, NULL) != WRC_OK)
            continue; /* no AVX2 here: the generic setups still run */
        setups++;
        wrc_contact c[N];
        wrc_result batch[N], one[N];
        valid_batch(&r, -1, 1 + setup, N, c);
        assert_int_equal(wrc_solve(s, c, N, batch, NULL), WRC_OK);
        for (int k = 0; k < N; k++)
            assert_int_equal(wrc_solve(s, &c[k], 1, &one[k], NULL), WRC_OK);
        assert_memory_equal(batch, one, sizeof batch);
        for (int k = 0; k < N; k++) {
            wrc_contact bad = c[k];
            switch (k % 6) {
            case 0: bad.load = -1.0; break;
            case 1: bad.poisson = NAN; break;
            case 2: bad.friction = INFINITY; break;
            case 3: bad.geometry.kind = (wrc_geometry_kind)7; break;
            case 4: bad.xi = 11.0; break;
            default: bad.young = 0.0; break;
            }
            wrc_error want;
            wrc_config cfg;
            wrc_error e;
            assert_int_equal(wrc__config_from_options(&o, NULL, &cfg, &e), WRC_OK);
            const wrc_status want_status = wrc__validate_contact_detailed(&cfg, &bad, 0, &want);
            assert_int_not_equal(want_status, WRC_OK);
            wrc_result got, untouched;
            memset(&got, 0x5A, sizeof got);
            untouched = got;
            assert_int_equal(wrc_solve(s, &bad, 1, &got, NULL), want_status);
            const wrc_error *he = wrc_solver_last_error(s);
            assert_int_equal(he->status, want_status);
            assert_string_equal(he->field, want.field);
            assert_string_equal(he->message, want.message);
            assert_memory_equal(&he->value, &want.value, sizeof he->value);
            assert_memory_equal(&got, &untouched, sizeof got);
            assert_int_equal(wrc_solve(s, &c[k], 1, &got, NULL), WRC_OK);
            assert_int_equal(he->status, WRC_OK);
            assert_string_equal(he->field, "");
            assert_string_equal(he->message, "");
            assert_memory_equal(&got, &batch[k], sizeof got);
        }
        wrc_solver_destroy(s);
    }
    assert_true(setups >= 4); /* the generic ones at least */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(lanes_keep_the_scalar_bits),
        cmocka_unit_test(lanes_refuse_the_same_first_contact),
        cmocka_unit_test(lanes_test_the_radii_as_the_scalar_path),
        cmocka_unit_test(lanes_follow_the_kalker_cache_through_a_block),
        cmocka_unit_test(lanes_cube_root_is_the_scalar_one),
        cmocka_unit_test(one_contact_is_checked_and_prepared_as_the_batch),
        cmocka_unit_test(one_contact_a_call_solves_as_the_batch),
    };
    return test_run_group("prepare_lanes", tests);
}
