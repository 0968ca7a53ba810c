/* SPDX-License-Identifier: Apache-2.0 */
/* One contact's fast test (validate.c) and preparation (prepare.c), inline: the scalar
 * path's arithmetic in one place, compiled into validate.c and prepare.c for every build
 * and into prepare_avx2.c (-mavx2, no multiply-add fused: the same bits), where a call of
 * one contact runs it whole in registers (wrc__check_prepare_one). */
#ifndef WRC_PREPARE_SCALAR_H
#define WRC_PREPARE_SCALAR_H

#include <math.h>

#include "cube_root.h"
#include "hertz_table.h"
#include "internal.h"
#include "kalker_lookup.h"

/* The one contact's program is inlined whole (wrc__check_prepare_one), its record in
 * registers: gcc's size heuristics otherwise leave a call in it, and the record in memory
 * between the test and the preparation (+7 ns a contact). */
#if defined(__GNUC__)
#define WRC_ALWAYS_INLINE static inline __attribute__((always_inline))
#else
#define WRC_ALWAYS_INLINE static inline
#endif

/* ---- the fast test ----------------------------------------------------------------------
 * The same conditions as validate.c's detailed checks, as bare comparisons (NaN fails
 * each), so that a contact inside the domain costs a few dozen instructions; only a
 * contact outside it goes through the checks that find and name its field. It may only be
 * stricter than they are: the fuzz target and tests/test_domain.c check that it accepts
 * nothing they refuse. */
static inline int wrc__in(double v, double lo, double hi)
{
    return v >= lo && v <= hi;
}

static inline int wrc__zero_or_in(double v, double lo, double hi)
{
    return v == 0.0 || wrc__in(v, lo, hi);
}

/* The test of validate.c's check_hertz_scale() on c0^3 = num / den (both positive),
 * without a division. */
static inline int wrc__hertz_scale_in_domain(double num, double den)
{
    return num <= WRC_HERTZ_SCALE_HI3 * den && num >= WRC_HERTZ_SCALE_LO3 * den;
}

/* A radius the domain allows: |R| in range, or infinite (a straight profile). */
static inline int wrc__radius_ok(double r)
{
    return r == INFINITY || r == -INFINITY || wrc__in(fabs(r), WRC_RADIUS_MIN, WRC_RADIUS_MAX);
}

/* A and B of a geometry of curvatures or radii, by the formulas of validate.c's
 * curvatures() (so the same bits), and whether they lie in the domain. The divisions come
 * before the tests (1/INFINITY is 0, a straight profile), so that they start while the
 * processor is still taking in the comparisons. A and B are set whatever the verdict: the
 * preparation reads them for every validated contact, the few this fast test refuses and
 * the detailed checks accept included (whose radii are in range, so the values are those
 * of curvatures()). */
static inline int wrc__curvatures_in_domain(const wrc_geometry *g, double *A, double *B)
{
    if (g->kind == WRC_GEOMETRY_CURVATURES) {
        *A = g->curvature_a;
        *B = g->curvature_b;
    } else {
        /* half curvatures, 0.5 / R: the bits of 0.5 (1 / R) (a power of 2 scales exactly;
         * R in range keeps every value normal), one multiplication fewer on the chain */
        const double kw = 0.5 / g->wheel_radius, krail = 0.5 / g->rail_radius;
        *A = 0.5 / g->rolling_radius;
        *B = krail - kw; /* = 0.5 (1/R_r - 1/R_w) exactly */
        double larger = fabs(krail) > fabs(kw) ? fabs(krail) : fabs(kw);
        /* validate.c's 2 B < C max(|1/R|) with both sides halved: the same verdict */
        if (g->kind != WRC_GEOMETRY_RADII ||
            !wrc__in(g->rolling_radius, WRC_RADIUS_MIN, WRC_RADIUS_MAX) ||
            !wrc__radius_ok(g->wheel_radius) || !wrc__radius_ok(g->rail_radius) ||
            !(g->rail_radius > 0.0) || isnan(*B) || *B < WRC_RADII_CANCELLATION * larger)
            return 0;
    }
    return wrc__in(*A, WRC_CURVATURE_MIN, WRC_CURVATURE_MAX) &&
           wrc__in(*B, WRC_CURVATURE_MIN, WRC_CURVATURE_MAX);
}

/* The material's, the friction's and the creepages' part of the fast test. */
static inline int wrc__material_in_domain(const wrc_contact *c)
{
    return wrc__in(c->load, WRC_LOAD_MIN, WRC_LOAD_MAX) &&
           wrc__in(c->young, WRC_YOUNG_MIN, WRC_YOUNG_MAX) && c->poisson >= 0.0 &&
           c->poisson < 0.5 && wrc__zero_or_in(c->shear, WRC_SHEAR_MIN, WRC_SHEAR_MAX) &&
           wrc__zero_or_in(c->friction, WRC_FRICTION_MIN, WRC_FRICTION_MAX) &&
           fabs(c->xi) <= WRC_CREEPAGE_MAX && fabs(c->eta) <= WRC_CREEPAGE_MAX &&
           fabs(c->phi) <= WRC_SPIN_MAX;
}

/* The fast test of given semi-axes (after the material's). */
static inline int wrc__semi_axes_in_domain(const wrc_contact *c)
{
    const double a = c->geometry.semi_axis_a, b = c->geometry.semi_axis_b;
    if (!wrc__in(a, WRC_SEMI_AXIS_MIN, WRC_SEMI_AXIS_MAX) ||
        !wrc__in(b, WRC_SEMI_AXIS_MIN, WRC_SEMI_AXIS_MAX))
        return 0;
    double ratio = a / b, p0 = 3.0 * c->load / (2.0 * M_PI * a * b);
    return wrc__in(ratio, WRC_KALKER_MIN_RATIO, WRC_KALKER_MAX_RATIO) &&
           wrc__in(p0, WRC_PRESSURE_MIN, WRC_PRESSURE_MAX);
}

/* For curvatures or radii: A, B, cos theta and c0^3's numerator and denominator into *g
 * (whatever the verdict), and whether the geometry's part of the test passes. */
static inline int wrc__hertz_values(const wrc_contact *c, wrc_checked *g)
{
    const int ok = wrc__curvatures_in_domain(&c->geometry, &g->A, &g->B);
    /* cos theta / 2 = |B - A| / (2 (A + B)), the bits of 0.5 (|B - A| / (A + B)) (2 (A + B)
     * is exact, and the quotient of a contact in the domain is normal), so that the table's
     * abscissa sqrt(0.5 (1 - cos)) = sqrt(0.5 - cos / 2), the same bits, has one
     * operation fewer on its chain; cos theta = 2 (cos theta / 2) exactly */
    const double sum = g->A + g->B;
    g->half_cos_theta = fabs(g->B - g->A) / (sum + sum);
    g->cos_theta = g->half_cos_theta + g->half_cos_theta;
    /* check_hertz_scale's c0^3 = num / den */
    g->scale_num = 3.0 * c->load * (1.0 - c->poisson * c->poisson);
    g->scale_den = 2.0 * c->young * (g->A + g->B);
    return ok;
}

/* The rest of the test on those values: Kalker's table and Hertz's scale. */
static inline int wrc__hertz_in_domain(const wrc_checked *g)
{
    return g->cos_theta <= wrc__cos_theta_kalker_limit &&
           wrc__hertz_scale_in_domain(g->scale_num, g->scale_den);
}

/* The fast test, with the members of *g that it needs itself. */
static inline int wrc__contact_verdict(const wrc_contact *c, wrc_checked *g)
{
    if (c->geometry.kind == WRC_GEOMETRY_SEMI_AXES)
        return wrc__material_in_domain(c) && wrc__semi_axes_in_domain(c);
    const int geometry_ok = wrc__hertz_values(c, g); /* its divisions first */
    return wrc__material_in_domain(c) && geometry_ok && wrc__hertz_in_domain(g);
}

/* c0^3, its inverse and the Hertz table's abscissa for the preparation, computed with the
 * checks, whose other work is comparisons: the divider has room there. */
static inline void wrc__hertz_inputs(const wrc_contact *c, wrc_checked *g)
{
    if (c->geometry.kind == WRC_GEOMETRY_SEMI_AXES)
        return;
    g->c0_cubed = g->scale_num / g->scale_den;
    g->inverse_c0_cubed = g->scale_den / g->scale_num;
    g->abscissa = sqrt(0.5 - g->half_cos_theta); /* wrc__hertz_table_abscissa's bits */
}

/* ---- the preparation ----------------------------------------------------------------- */
/* 1 for a given shear modulus, else 2 (1 + nu): G = (shear or E) / h. */
static inline double wrc__shear_divisor(const wrc_contact *c)
{
    return c->shear > 0.0 ? 1.0 : 2.0 * (1.0 + c->poisson);
}

/* The ellipse of a contact (as given, or Hertz's) and what the flexibilities divide by:
 * Kalker's g, 1 / (a b h) and sqrt(a b). For Hertz's ellipse they are taken from m and n,
 * which the table gives before the cube root is done (a/b = m/n: g = n/m), so that the
 * contact's divisions do not wait on its cube root. The kind is read once by the caller
 * (semi: given semi-axes), so that gcc sees that a contact of semi-axes never reads the
 * Hertz members of *g (for its flow analysis, the stores through p could alias
 * c->geometry.kind). */
WRC_ALWAYS_INLINE void wrc__ellipse_of_kind(const wrc_config *cfg, const wrc_contact *c,
                                            int semi, wrc_checked *g, wrc_prepared *p)
{
    const double h = wrc__shear_divisor(c);
    if (semi) {
        const double a = c->geometry.semi_axis_a, b = c->geometry.semi_axis_b;
        p->a = a;
        p->b = b;
        g->kalker_g = wrc__kalker_g(a, b);
        g->kalker_branch = a > b;
        g->kalker_row = WRC_KALKER_NO_ROW;
        g->inverse = 1.0 / (a * b * h);
        g->root_ab = sqrt(a * b);
        return;
    }
    double m, nn, r;
    g->kalker_row = WRC_KALKER_NO_ROW;
    if (cfg->hertz_mode == WRC_HERTZ_EXACT)
        wrc__hertz_exact_cos(g->cos_theta, &m, &nn, &r, NULL);
    else /* and a guess of Kalker's row from the table's interval (kalker_lookup.h) */
        g->kalker_row =
            wrc__hertz_table_kalker_row[wrc__hertz_table_at_valid_row(g->abscissa, &m, &nn, &r)];
    const double inverse_mnh = 1.0 / (m * nn * h), root_mn = sqrt(m * nn);
    g->kalker_g = nn / m; /* n <= m */
    const double c0 = wrc__cbrt_given_inverse(g->c0_cubed, g->inverse_c0_cubed);
    const double inverse_c0 = c0 * c0 * g->inverse_c0_cubed;
    /* the major axis lies along the direction of the smaller relative curvature */
    int major_along_x = g->A <= g->B;
    /* a > b, from m and n (c0 > 0), so that Kalker's lookup need not wait on the cube
     * root (it differs from the rounded a > b only where m c0 and n c0 round equal) */
    g->kalker_branch = major_along_x ? m > nn : nn > m;
    p->a = (major_along_x ? m : nn) * c0;
    p->b = (major_along_x ? nn : m) * c0;
    g->inverse = inverse_mnh * inverse_c0 * inverse_c0;
    g->root_ab = root_mn * c0;
}

WRC_ALWAYS_INLINE void wrc__ellipse(const wrc_config *cfg, const wrc_contact *c, wrc_checked *g,
                                    wrc_prepared *p)
{
    wrc__ellipse_of_kind(cfg, c, c->geometry.kind == WRC_GEOMETRY_SEMI_AXES, g, p);
}

/* Kalker's coefficients at the ellipse and the flexibilities folded into the slips;
 * inverse_sum = 1 / cfg->pressure_sum. */
WRC_ALWAYS_INLINE void wrc__flexibilities(const wrc_contact *c, const wrc_checked *g,
                                          wrc_prepared *p, wrc_kalker_cache *cache,
                                          double inverse_sum)
{
    wrc_creep_coefficients kc;
    if (cache) {
        if (!cache->valid || cache->poisson != c->poisson)
            wrc__kalker_cache_use(cache, c->poisson);
        wrc__kalker_from_rows_guessed(&cache->rows[cache->current][0][0][0], g->kalker_branch,
                                      g->kalker_g, g->kalker_row, &kc);
    } else {
        wrc__kalker_lookup_g(g->kalker_branch, g->kalker_g, c->poisson, &kc);
    }
    /* one division (wrc__ellipse) for 1/(a b) and G/a */
    const double b = p->b;
    const double inv_ab = g->inverse * wrc__shear_divisor(c), inv_a = b * inv_ab;
    const double G_over_a = (c->shear > 0.0 ? c->shear : c->young) * b * g->inverse;
    p->traction_scale = c->friction * c->load * inv_ab * inverse_sum; /* f N/(a b S) */
    /* Flexibilities, eq. (16)-(18), folded into the slips: c / L. */
    p->cx = c->xi * (3.0 / 8.0) * kc.c11 * G_over_a;                           /* xi / L1 */
    p->cy = c->eta * (3.0 / 8.0) * kc.c22 * G_over_a;                          /* eta / L2 */
    p->cs = c->phi * (4.0 / M_PI) * kc.c23 * G_over_a * g->root_ab * inv_a;    /* phi / L3 */
    p->c11 = kc.c11;
    p->c22 = kc.c22;
    p->c23 = kc.c23;
}

/* v computed at this point of the program, not sunk by the compiler past the branches that
 * follow (gcc moves a value's computation to where it is first used): an empty asm that
 * takes and gives it in a vector register. */
#if defined(__GNUC__) && defined(__SSE2__) && (defined(__x86_64__) || defined(__i386__))
#define WRC_COMPUTED_HERE(v) __asm__ volatile("" : "+x"(v))
#else
#define WRC_COMPUTED_HERE(v) ((void)0)
#endif

/* The preparation of one contact that passed the fast test, from its record *g. */
WRC_ALWAYS_INLINE void wrc__prepare_checked(const wrc_config *cfg, const wrc_contact *c,
                                            int semi, wrc_checked *g, wrc_prepared *p,
                                            wrc_kalker_cache *cache)
{
    wrc__ellipse_of_kind(cfg, c, semi, g, p);
    wrc__flexibilities(c, g, p, cache, 1.0 / cfg->pressure_sum);
}

/* The fast test of one contact and, where it passes, its preparation into *p (the bits of
 * wrc__contact_checked() then wrc__prepare_many()), the record kept in registers. Returns
 * the verdict; *p is not written where it fails. */
WRC_ALWAYS_INLINE int wrc__check_prepare_one(const wrc_config *cfg, const wrc_contact *c,
                                             wrc_prepared *p, wrc_kalker_cache *cache)
{
    wrc_checked g;
    const int semi = c->geometry.kind == WRC_GEOMETRY_SEMI_AXES;
    if (semi) {
        if (!wrc__material_in_domain(c) || !wrc__semi_axes_in_domain(c))
            return 0;
    } else {
        /* every division and square root of the test and of Hertz's inputs first, the
         * comparisons after them (the values are those of wrc__contact_checked) */
        const int geometry_ok = wrc__hertz_values(c, &g);
        wrc__hertz_inputs(c, &g);
        WRC_COMPUTED_HERE(g.half_cos_theta);
        WRC_COMPUTED_HERE(g.c0_cubed);
        WRC_COMPUTED_HERE(g.inverse_c0_cubed);
        WRC_COMPUTED_HERE(g.abscissa);
        if (!wrc__material_in_domain(c) || !geometry_ok || !wrc__hertz_in_domain(&g))
            return 0;
    }
    wrc__prepare_checked(cfg, c, semi, &g, p, cache);
    return 1;
}

/* A call of one contact through FASTSIM's fast kernel (batch.c's solve_one_fast): the fast
 * test and the preparation into ws->prep (for a contact the test refuses, the detailed
 * checks and, where they accept it, wrc__prepare), then the kernel's one contact; compiled
 * into prepare.c and prepare_avx2.c, so that the call sets up one frame for both. */
WRC_ALWAYS_INLINE wrc_status wrc__solve_one_contact(const wrc_config *cfg, wrc_workspace *ws,
                                                    const wrc_contact *c, wrc_result *result,
                                                    wrc_error *err)
{
    if (!wrc__check_prepare_one(cfg, c, ws->prep, &ws->kalker)) {
        wrc_status s = wrc__validate_contact_detailed(cfg, c, 0, err);
        if (s)
            return s;
        wrc__prepare(cfg, c, ws->prep, &ws->kalker); /* refused by the fast test alone */
    }
    wrc__contacts_kernel(cfg)(cfg, ws->prep, 1, result, ws->scratch);
    return WRC_OK;
}

#endif
