/* SPDX-License-Identifier: Apache-2.0 */
/* FASTSIM2 (src/theory/fastsim2.c) against the simplified theory's closed forms, its own
 * converged values, and the reference FASTSIM extrapolated. */
#include <stdlib.h>

#include "fastsim2.h"
#include "fastsim2_cell.h"
#include "test_util.h"

typedef struct grid {
    wrc_config cfg;
    wrc_fastsim2_tables t;
    double *mem;
} grid;

static grid make(int n, wrc_bound bound)
{
    grid g;
    memset(&g.cfg, 0, sizeof g.cfg);
    g.cfg.grid_x = g.cfg.grid_y = n;
    g.cfg.bound = bound;
    g.cfg.hertz_mode = WRC_HERTZ_TABLE;
    g.cfg.precision = WRC_PRECISION_DOUBLE;
    g.cfg.form = WRC_FASTSIM_RESTRUCTURED;
    g.cfg.pressure_sum = wrc__pressure_sum(n, n, bound);
    g.mem = malloc(sizeof(double) * wrc__fastsim2_tables_doubles(n, n));
    assert_non_null(g.mem);
    wrc__fastsim2_tables_init(&g.t, g.mem, n, n, bound);
    return g;
}

static wrc_result solve2(const grid *g, const wrc_contact *c)
{
    wrc_prepared p;
    wrc__prepare(&g->cfg, c, &p, NULL);
    wrc_result r;
    wrc__fastsim2(&g->cfg, &g->t, &p, &r, NULL, NULL, NULL);
    return r;
}

static wrc_result solve_ref(const grid *g, const wrc_contact *c)
{
    wrc_prepared p;
    wrc__prepare(&g->cfg, c, &p, NULL);
    wrc_result r;
    wrc__fastsim_ref(&g->cfg, &p, &r, NULL, NULL, NULL);
    return r;
}

static double shear(const wrc_contact *c)
{
    return c->young / (2.0 * (1.0 + c->poisson));
}

/* The linear range at 10x10: the force within 1 % (the bound) of FASTSIM2's
 * converged value (320x320) for xi, eta and spin (the moment is printed, not bounded: at
 * 10x10 it is 2.3 % off under spin, 0.1 % under eta; docs/exact.md); and, for xi and eta,
 * the exact linear theory that the simplified theory reproduces in full adhesion,
 * Fx = -G a b C11 xi (contact-facts.md), to 1e-4: the slip zone at |F| = 1e-4 f N is 1e-8
 * of the force (Polach's series, u 2 eps^2/3). */
static void linear_range_at_10x10(void **state)
{
    (void)state;
    grid g10 = make(10, WRC_BOUND_ELLIPTIC), g320 = make(320, WRC_BOUND_ELLIPTIC);
    const double creep[3][3] = {{1e-6, 0, 0}, {0, 1e-6, 0}, {0, 0, 1e-4}};
    for (int k = 0; k < 3; k++) {
        wrc_contact c = test_contact(creep[k][0], creep[k][1], creep[k][2]);
        const wrc_result r = solve2(&g10, &c), conv = solve2(&g320, &c);
        const wrc_result ref = solve_ref(&g10, &c);
        assert_close(r.fx, conv.fx, 0.01, 1e-12);
        assert_close(r.fy, conv.fy, 0.01, 1e-12);
        print_message("creepage %d: 10x10 FASTSIM2 |F| %.6g Mz %.6g, converged %.6g %.6g, "
                      "FASTSIM %.6g %.6g\n",
                      k, hypot(r.fx, r.fy), r.mz, hypot(conv.fx, conv.fy), conv.mz,
                      hypot(ref.fx, ref.fy), ref.mz);
        if (k == 0)
            assert_close(r.fx, -shear(&c) * r.a * r.b * r.c11 * c.xi, 1e-4, 0);
        if (k == 1)
            assert_close(r.fy, -shear(&c) * r.a * r.b * r.c22 * c.eta, 1e-4, 0);
    }
    free(g10.mem);
    free(g320.mem);
}

static double closed_elliptic(double u) /* contact-facts.md, Polach's formula */
{
    const double e = M_PI * u / 4.0;
    return 2.0 / M_PI * (e / (1.0 + e * e) + atan(e));
}

static double closed_parabolic(double u) /* contact-facts.md, Kalker's FASTSIM bound */
{
    const double d = 3.0 * M_PI * u / 32.0;
    if (d >= 1.0)
        return 1.0;
    return 16.0 / (3.0 * M_PI) *
           (d * sqrt(1.0 - d * d) * (13.0 / 8.0 + d * d / 4.0) -
            3.0 / 8.0 * (1.0 + 4.0 * d * d) * acos(d) + 3.0 * M_PI / 16.0);
}

/* Pure longitudinal creepage against the closed forms, u = G a b C11 xi / (f N) from the
 * linear range to full slip, both bounds: within 1e-3 at 10x10 (a tenth of the 1 %:
 * the scheme is exact in adhesion and in full slip, second order between) and within a
 * quarter of that at 40x40 (at least first order over the two halvings; the second order
 * is shown under spin below, where the errors are larger; FASTSIM is 9 % off at 10x10,
 * 2 % at 40x40). Full slip gives f N (the bound normalised on the grid). */
static void closed_forms(void **state)
{
    (void)state;
    const double us[] = {0.1, 0.5, 1.0, 2.0, 3.0, 4.0};
    for (int b = 0; b < 2; b++) {
        grid g10 = make(10, (wrc_bound)b), g40 = make(40, (wrc_bound)b);
        for (int k = 0; k < 6; k++) {
            wrc_contact c = test_contact(1e-4, 0, 0);
            const wrc_result lin = solve2(&g10, &c);
            const double fN = c.friction * c.load;
            c.xi = us[k] * fN / (shear(&c) * lin.a * lin.b * lin.c11);
            const double want = -fN * (b ? closed_parabolic(us[k]) : closed_elliptic(us[k]));
            const double e10 = solve2(&g10, &c).fx / want - 1.0;
            const double e40 = solve2(&g40, &c).fx / want - 1.0;
            print_message("bound %d u = %.1f: error %.2e at 10x10, %.2e at 40x40\n", b, us[k],
                          e10, e40);
            assert_true(fabs(e10) <= 1e-3);
            assert_true(fabs(e40) <= 1e-3 / 4.0);
        }
        /* far beyond saturation: exact but for the adhering sliver at each row's leading
         * edge, where the elliptic bound rises like sqrt(distance) above the traction:
         * a (g/|dp|)^2 share of the cell (1e-4 at xi = 0.5), its force 1e-7 of the total */
        wrc_contact c = test_contact(0.5, 0, 0);
        assert_close(solve2(&g10, &c).fx, -c.friction * c.load, 1e-6, 0);
        free(g10.mem);
        free(g40.mem);
    }
}

/* Spin, alone and with lateral creepage: second order, the error against 320x320 at
 * 40x40 at most an eighth of that at 10x10 (order >= 1.5); FASTSIM (first order) for
 * contrast. The converged value agrees with the reference FASTSIM extrapolated from
 * 160x160 and 320x320 at its first order (2 F320 - F160), a different algorithm for the
 * same simplified theory, within 1e-3 (FASTSIM's remaining O(h^2) at 160, measured 2e-4). */
static void spin_second_order(void **state)
{
    (void)state;
    grid g[4] = {make(10, WRC_BOUND_ELLIPTIC), make(40, WRC_BOUND_ELLIPTIC),
                 make(160, WRC_BOUND_ELLIPTIC), make(320, WRC_BOUND_ELLIPTIC)};
    const double creep[2][3] = {{0, 0, 2.0}, {0, 1e-3, 1.0}};
    for (int k = 0; k < 2; k++) {
        wrc_contact c = test_contact(creep[k][0], creep[k][1], creep[k][2]);
        const double conv = solve2(&g[3], &c).fy;
        const double e10 = solve2(&g[0], &c).fy / conv - 1.0;
        const double e40 = solve2(&g[1], &c).fy / conv - 1.0;
        const double r10 = solve_ref(&g[0], &c).fy / conv - 1.0;
        print_message("spin case %d: FASTSIM2 error %.2e at 10x10, %.2e at 40x40; FASTSIM "
                      "%.2e at 10x10\n",
                      k, e10, e40, r10);
        assert_true(fabs(e40) <= fabs(e10) / 8.0);
        const double extrapolated = 2.0 * solve_ref(&g[3], &c).fy - solve_ref(&g[2], &c).fy;
        assert_close(conv, extrapolated, 1e-3, 0);
        const double mz = solve2(&g[3], &c).mz;
        const double mz_ref = 2.0 * solve_ref(&g[3], &c).mz - solve_ref(&g[2], &c).mz;
        assert_close(mz, mz_ref, 1e-3, 0);
    }
    for (int j = 0; j < 4; j++)
        free(g[j].mem);
}

/* The row sums before a row's first slip in closed form (adhesion_sums) against two other
 * algorithms on the adhesion tractions p_x = -cx d, p_y = -cy0 d - cs (ay^2 - x^2)/2
 * (d = ay - x) of every row of random contacts, at every traction point of a 10-cell row:
 * (1) 3-point Gauss-Legendre quadrature over [x, ay], exact for these integrands (degree
 * <= 3 < 6); (2) the cell-by-cell trapezoid with its spin correction, as the cells summed
 * before adhesion_sums (the traction walked point by point). The bound: each side is a
 * sum of at most about 20 rounded terms per cell, each at most the scale S of its
 * quantity (the integral of |p_x|, of |cy0 d| + |spin part|, of |x| that + |y p_x|), so the
 * error is below 20 * 11 cells * 2^-53 * S < 3e-14 S; 1e-13 S is used. */
static void adhesion_sums_closed_form(void **state)
{
    (void)state;
    grid g = make(10, WRC_BOUND_ELLIPTIC);
    test_rng rng = {20261213};
    static const double gx[3] = {-0.774596669241483377, 0.0, 0.774596669241483377};
    static const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    int checked = 0;
    for (int k = 0; k < 20; k++) {
        wrc_contact c = test_contact(rng_uniform(&rng, -3e-3, 3e-3), rng_uniform(&rng, -3e-3, 3e-3),
                                     rng_uniform(&rng, -3.0, 3.0));
        wrc_prepared p;
        wrc__prepare(&g.cfg, &c, &p, NULL);
        for (int r = 0; r < g.t.grid_y; r++) {
            row_state s;
            row_setup(&g.cfg, &g.t, &p, r, &s);
            cell_sum walk = {0.0, 0.0, 0.0, 0.0};
            double px = 0.0, py = 0.0, x0 = s.ay;
            for (int j = 0; j <= g.t.grid_x; j++) {
                const double x = s.ay * g.t.xr[j];
                if (j > 0) { /* the trapezoid with its correction, walked */
                    const double nx = px - s.dx * s.cx;
                    const double ny = py + s.dpy0 + s.dpy1 * (x0 + x);
                    walk.fx += s.hdx * (px + nx);
                    walk.fy += s.hdx * (py + ny) - s.k3cs;
                    walk.mz += s.hdx * ((x0 * py + x * ny) - s.y * (px + nx)) -
                               (s.ca + s.cb * (x0 + x));
                    walk.adhered += s.dx;
                    px = nx, py = ny, x0 = x;
                }
                double qfx = 0.0, qfy = 0.0, qmz = 0.0, sfx = 0.0, sfy = 0.0, smz = 0.0;
                const double half = 0.5 * (s.ay - x), mid = 0.5 * (s.ay + x);
                for (int q = 0; q < 3; q++) { /* Gauss-Legendre on [x, ay] */
                    const double xq = mid + half * gx[q], d = s.ay - xq, w = gw[q] * half;
                    const double spin = 0.5 * s.cs * (s.ay * s.ay - xq * xq);
                    const double tx = -s.cx * d, ty = -s.cy0 * d - spin;
                    qfx += w * tx;
                    qfy += w * ty;
                    qmz += w * (xq * ty - s.y * tx);
                    sfx += w * fabs(tx); /* the scales S (the integrands keep their signs) */
                    sfy += w * (fabs(s.cy0 * d) + fabs(spin));
                    smz += w * (fabs(xq) * (fabs(s.cy0 * d) + fabs(spin)) + fabs(s.y * tx));
                }
                cell_sum cf;
                adhesion_sums(&s, x, &cf);
                assert_close(cf.fx, qfx, 0, 1e-13 * sfx);
                assert_close(cf.fy, qfy, 0, 1e-13 * sfy);
                assert_close(cf.mz, qmz, 0, 1e-13 * smz);
                assert_close(cf.fx, walk.fx, 0, 1e-13 * sfx);
                assert_close(cf.fy, walk.fy, 0, 1e-13 * sfy);
                assert_close(cf.mz, walk.mz, 0, 1e-13 * smz);
                assert_close(cf.adhered, walk.adhered, 0, 1e-13 * s.ay);
                checked++;
            }
        }
    }
    assert_int_equal(checked, 20 * 10 * 11);
    free(g.mem);
}

/* Every traction point within its bound, slipping points on it; random contacts (seed
 * printed), both bounds. The bound at point i of row r is f N/(a b S) times the shape. */
static void tractions_within_bound(void **state)
{
    (void)state;
    const uint64_t seed = 20261213u;
    print_message("seed %llu\n", (unsigned long long)seed);
    test_rng rng = {seed};
    double px[144], py[144];
    unsigned char slip[144];
    for (int b = 0; b < 2; b++) {
        grid g = make(12, (wrc_bound)b);
        for (int k = 0; k < 50; k++) {
            wrc_contact c = test_contact(rng_uniform(&rng, -3e-3, 3e-3),
                                         rng_uniform(&rng, -3e-3, 3e-3),
                                         rng_uniform(&rng, -3.0, 3.0));
            wrc_prepared p;
            wrc__prepare(&g.cfg, &c, &p, NULL);
            wrc_result r;
            wrc__fastsim2(&g.cfg, &g.t, &p, &r, px, py, slip);
            const double K = c.friction * c.load / (p.a * p.b * g.t.sum);
            for (int row = 0; row < 12; row++) {
                const double eta = (2.0 * row + 1.0 - 12.0) / 12.0, rs = 1.0 - eta * eta;
                for (int j = 0; j < 12; j++) {
                    const double u = (12.0 - 2.0 * (j + 1)) / 12.0;
                    const double q = rs * (1.0 - u * u);
                    const double bound = K * (b ? q : sqrt(q));
                    const double m = hypot(px[row * 12 + j], py[row * 12 + j]);
                    assert_true(m <= bound * (1.0 + 1e-12) + 1e-9);
                    if (slip[row * 12 + j])
                        assert_close(m, bound, 1e-12, 1e-9);
                }
            }
            assert_true(hypot(r.fx, r.fy) <= c.friction * c.load * (1.0 + 1e-12));
            assert_true(r.adhesion >= 0.0 && r.adhesion <= 1.0);
        }
        free(g.mem);
    }
}

/* slip_point against the condition it solves: (a + p) x (v - p) = 0 with |p| = g, p on the
 * side of w = a + v (p . w > 0), on random slipping steps (|v| > g, a within the bound,
 * turned by up to 0.5 rad); and its limits: a parallel to v gives g v / |v|, and a step
 * that reverses (v . w <= 0) FASTSIM's direction v / |v|. Bounds: the products and sums
 * are a dozen roundings of 2^-53 each; the residual p x w - c does not depend on tau's
 * error (n x w = |w|^2), so it is a few roundings of the terms a x v and g |w|:
 * 1e-14 (about 45 roundings) of |a||v| + g (|a| + |v|); |p| / g - 1 is c^2 + tau^2 over
 * |w|^2 g^2 rounded, the same 1e-14. */
static void slip_point_solves_condition(void **state)
{
    (void)state;
    const uint64_t seed = 20261214u;
    print_message("seed %llu\n", (unsigned long long)seed);
    test_rng rng = {seed};
    for (int k = 0; k < 1000; k++) {
        const double g = rng_uniform(&rng, 0.5, 2.0), th = rng_uniform(&rng, -3.1, 3.1);
        const double A = g * rng_uniform(&rng, 0.5, 1.0), V = g * rng_uniform(&rng, 1.001, 1.5);
        const double ph = th + rng_uniform(&rng, -0.5, 0.5);
        const double ax = A * cos(th), ay = A * sin(th), vx = V * cos(ph), vy = V * sin(ph);
        double ux, uy;
        slip_point(ax, ay, vx, vy, g, 1.0 / g, &ux, &uy);
        const double px = g * ux, py = g * uy, wx = ax + vx, wy = ay + vy;
        const double res = (ax + px) * (vy - py) - (ay + py) * (vx - px);
        assert_true(fabs(res) <= 1e-14 * (A * V + g * (A + V)));
        assert_close(hypot(px, py), g, 1e-14, 0);
        assert_true(px * wx + py * wy > 0.0);
    }
    double ux, uy; /* a parallel to v: along v */
    slip_point(0.6, 0.8, 1.2, 1.6, 1.5, 1.0 / 1.5, &ux, &uy);
    assert_close(ux, 0.6, 1e-15, 0);
    assert_close(uy, 0.8, 1e-15, 0);
    slip_point(-3.0, -4.0, 0.6, 0.8, 0.5, 2.0, &ux, &uy); /* v . (a + v) < 0: v / |v| */
    assert_close(ux, 0.6, 1e-15, 0);
    assert_close(uy, 0.8, 1e-15, 0);
}

/* edge_ratio(e) against int_0^e sqrt(s (2 - s)) ds / (e sqrt(e (2 - e))), the integral by
 * s = e t^2 as 2 e^1.5 int_0^1 t^2 sqrt(2 - e t^2) dt (smooth: Simpson's rule, 4000
 * intervals, error below 1e-14), for e in (0, 1]. Bound: the series' tail from e^9 on,
 * c_(k+1) / c_k < 1/2 (k >= 1), so below c_9 e^9 / (1 - e/2) with c_9 = 128/969969, over
 * the ratio's least value 2/3; plus 1e-14 for the quadrature and rounding. */
static void edge_ratio_series(void **state)
{
    (void)state;
    for (int k = 1; k <= 100; k++) {
        const double e = k / 100.0;
        enum { N = 4000 };
        double sum = 0.0;
        for (int j = 0; j <= N; j++) {
            const double t = (double)j / N, f = t * t * sqrt(2.0 - e * t * t);
            sum += f * (j == 0 || j == N ? 1.0 : j % 2 ? 4.0 : 2.0);
        }
        const double integral = 2.0 * e * sqrt(e) * sum / (3.0 * N);
        const double exact = integral / (e * sqrt(e * (2.0 - e)));
        const double tail = 128.0 / 969969.0 * pow(e, 9) / (1.0 - 0.5 * e) / (2.0 / 3.0);
        assert_close(edge_ratio(e), exact, tail + 1e-14, 0);
    }
}

/* crossing() where its quadratic is linear (A = 0: the parabolic bound falling as fast as
 * the step, |d| = |dg|), the case the former special branch took: p0 = (6, 0), d = (3, 4),
 * the bound 10 - 5 t, so |p0 + t d|^2 = (10 - 5 t)^2 is 36 + 36 t = 100 - 100 t, t = 64/136
 * (to the rounding of one division: 2^-52 relative); and a quadratic one against the root
 * of |p0 + t d| = g(t) found by bisection (to 1e-15). */
static void crossing_roots(void **state)
{
    (void)state;
    row_state s;
    memset(&s, 0, sizeof s);
    const double t = crossing(&s, WRC_BOUND_PARABOLIC, 0.0, 0.0, 10.0, 5.0, 6.0, 0.0, 3.0, 4.0);
    assert_close(t, 64.0 / 136.0, 0x1p-52, 0);
    double lo = 0.0, hi = 1.0; /* p0 = (6, 1), d = (2, 3), bound 10 - 2 t: F(0) < 0 < F(1) */
    for (int k = 0; k < 80; k++) {
        const double mid = 0.5 * (lo + hi), px = 6.0 + 2.0 * mid, py = 1.0 + 3.0 * mid;
        if (px * px + py * py > (10.0 - 2.0 * mid) * (10.0 - 2.0 * mid))
            hi = mid;
        else
            lo = mid;
    }
    assert_close(crossing(&s, WRC_BOUND_PARABOLIC, 0.0, 0.0, 10.0, 8.0, 6.0, 1.0, 2.0, 3.0), lo,
                 1e-15, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(linear_range_at_10x10),
        cmocka_unit_test(closed_forms),
        cmocka_unit_test(spin_second_order),
        cmocka_unit_test(tractions_within_bound),
        cmocka_unit_test(adhesion_sums_closed_form),
        cmocka_unit_test(slip_point_solves_condition),
        cmocka_unit_test(edge_ratio_series),
        cmocka_unit_test(crossing_roots),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
