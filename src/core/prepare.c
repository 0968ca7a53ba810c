/* SPDX-License-Identifier: Apache-2.0 */
/* The "Hertz part" of a contact, every backend's first step: the ellipse, Kalker's
 * coefficients and the flexibilities folded into the slips; and the grid sum of the
 * pressure that normalises it. Inputs are validated (validate.c) before they get here. */
#include <math.h>

#include "geometry.h"
#include "internal.h"
#include "prepare_lanes.h"
#include "prepare_scalar.h"

/* The shape of the pressure, without its scale, at x = a(y) xr in row y = b yb: the
 * reference kernel's formula, (1 - yb^2) (1 - xr^2) = 1 - x^2/a^2 - y^2/b^2. */
static double pressure_shape(wrc_bound bound, double xr, double yb)
{
    double q = (1.0 - yb * yb) * (1.0 - xr * xr);
    return bound == WRC_BOUND_PARABOLIC ? q : sqrt(q);
}

double wrc__pressure_sum(int grid_x, int grid_y, wrc_bound bound)
{
    /* The reference kernel's points: rows at y/b = (2r + 1 - n0) / n0, traction points at
     * x/a(y) = (m0 - 2 (j + 1)) / m0; cell area dx dy = (2 a(y) / m0) (2 b / n0). */
    double sum = 0.0;
    for (int r = 0; r < grid_y; r++) {
        double yb = (double)(2 * r + 1 - grid_y) / grid_y;
        double ay = sqrt(1.0 - yb * yb); /* a(y) / a */
        double row = 0.0;
        for (int j = 0; j < grid_x; j++)
            row += pressure_shape(bound, (double)(grid_x - 2 * (j + 1)) / grid_x, yb);
        sum += row * (2.0 * ay / grid_x) * (2.0 / grid_y);
    }
    return sum;
}

/* The ellipses (prepare_scalar.h), then Kalker and the flexibilities. */
static void ellipses(const wrc_config *cfg, const wrc_contact *c, wrc_checked *g, size_t n,
                     wrc_prepared *p)
{
    for (size_t k = 0; k < n; k++)
        wrc__ellipse(cfg, &c[k], &g[k], &p[k]);
}

static void flexibilities(const wrc_config *cfg, const wrc_contact *c, const wrc_checked *g,
                          size_t n, wrc_prepared *p, wrc_kalker_cache *cache)
{
    const double inverse_sum = 1.0 / cfg->pressure_sum;
    for (size_t k = 0; k < n; k++)
        wrc__flexibilities(&c[k], &g[k], &p[k], cache, inverse_sum);
}

void wrc__prepare_many(const wrc_config *cfg, const wrc_contact *c, wrc_checked *g,
                       size_t n, wrc_prepared *p, wrc_kalker_cache *cache)
{
    /* in two passes over the contacts, each short enough that the processor overlaps
     * neighbouring contacts' long chains (cube root, Kalker's lookup) */
    ellipses(cfg, c, g, n, p);
    flexibilities(cfg, c, g, n, p, cache);
}

void wrc__prepare(const wrc_config *cfg, const wrc_contact *c, wrc_prepared *p,
                  wrc_kalker_cache *cache)
{
    wrc_checked g;
    (void)wrc__contact_checked(c, &g); /* validated: only its values are wanted */
    wrc__prepare_many(cfg, c, &g, 1, p, cache);
}

int wrc__prepare_in_lanes(const wrc_config *cfg)
{
#ifdef WRC_HAVE_AVX2_KERNEL
    return cfg->kernel == WRC_KERNEL_AVX2; /* chosen only where the CPU has AVX2 */
#else
    (void)cfg;
    return 0;
#endif
}

size_t wrc__check_prepare(const wrc_config *cfg, const wrc_contact *c, size_t first, size_t n,
                          size_t kept, wrc_prepared *p, wrc_kalker_cache *cache)
{
#ifdef WRC_HAVE_AVX2_KERNEL
    return wrc__check_prepare_avx2(cfg, c, first, n, kept, p, cache);
#else
    (void)cfg, (void)c, (void)first, (void)kept, (void)p, (void)cache;
    return n; /* not reached: wrc__prepare_in_lanes() is 0 */
#endif
}

int wrc__check_prepare_single(const wrc_config *cfg, const wrc_contact *c, wrc_prepared *p,
                              wrc_kalker_cache *cache)
{
#ifdef WRC_HAVE_AVX2_KERNEL
    if (cfg->kernel == WRC_KERNEL_AVX2)
        return wrc__check_prepare_one_avx2(cfg, c, p, cache);
#endif
    return wrc__check_prepare_one(cfg, c, p, cache);
}

wrc_status wrc__solve_one_scalar(const wrc_config *cfg, wrc_workspace *ws,
                                 const wrc_contact *c, wrc_result *result, wrc_error *err)
{
    return wrc__solve_one_contact(cfg, ws, c, result, err);
}

size_t wrc__first_refused_by(const wrc_config *cfg, const wrc_contact *c, size_t first,
                             size_t n)
{
    if (first >= n) /* (a backend that validates: wrc_solve has nothing to test) */
        return n;
    return wrc__prepare_in_lanes(cfg) ? wrc__check_prepare(cfg, c, first, n, 0, NULL, NULL)
                                      : wrc__first_refused(c, first, n, NULL, 0);
}

/* The fast test on [first, end), those below `kept` prepared into p with it (by the lanes,
 * or from the records g): the first it refuses, or end. */
static size_t fast_test_prepare(const wrc_config *cfg, const wrc_contact *c, size_t first,
                                size_t end, size_t kept, wrc_prepared *p, wrc_checked *g,
                                wrc_kalker_cache *cache)
{
    if (kept <= first)
        return wrc__first_refused_by(cfg, c, first, end);
    if (wrc__prepare_in_lanes(cfg))
        return wrc__check_prepare(cfg, c, first, end, kept, p, cache);
    const size_t k = wrc__first_refused(c, first, end, g, kept);
    const size_t ready = k < kept ? k : kept; /* [first, ready) passed: from their records */
    wrc__prepare_many(cfg, c + first, g + first, ready - first, p + first, cache);
    return k;
}

size_t wrc__check_prepare_range(const wrc_config *cfg, const wrc_contact *c, size_t first,
                                size_t end, size_t kept, wrc_prepared *p, wrc_checked *g,
                                wrc_kalker_cache *cache, wrc_error *err)
{
    for (size_t k = first; k < end; k++) {
        k = fast_test_prepare(cfg, c, k, end, kept, p, g, cache);
        if (k == end)
            break;
        if (wrc__validate_contact_detailed(cfg, &c[k], k, err))
            return k;
        if (k < kept) /* refused by the fast test alone: the scalar path */
            wrc__prepare(cfg, &c[k], &p[k], cache);
    }
    return end;
}

void wrc__prepare_validated(const wrc_config *cfg, const wrc_contact *c, size_t n,
                            wrc_checked *g, wrc_prepared *p, wrc_kalker_cache *cache)
{
    if (wrc__prepare_in_lanes(cfg) && cache) {
        /* a contact the fast test refuses passed the detailed checks: the scalar path */
        for (size_t k = 0; (k = wrc__check_prepare(cfg, c, k, n, n, p, cache)) < n; k++)
            wrc__prepare(cfg, &c[k], &p[k], cache);
        return;
    }
    for (size_t k = 0; k < n; k++)
        (void)wrc__contact_checked(&c[k], &g[k]);
    wrc__prepare_many(cfg, c, g, n, p, cache);
}

int wrc__cbrt_in_lanes(const double x[4], const double inv_x[4], double out[4])
{
#ifdef WRC_HAVE_AVX2_KERNEL
    if (wrc__cpu_has_avx2()) {
        wrc__cbrt_lanes_avx2(x, inv_x, out);
        return 1;
    }
#endif
    (void)x, (void)inv_x, (void)out;
    return 0;
}
