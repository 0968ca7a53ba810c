/* SPDX-License-Identifier: Apache-2.0 */
/* The "Hertz part" of a contact, every backend's first step: the ellipse, Kalker's
 * coefficients and the flexibilities folded into the slips; and the grid sum of the
 * pressure that normalises it. Inputs are validated (validate.c) before they get here. */
#include <math.h>

#include "cube_root.h"
#include "geometry.h"
#include "hertz_table.h"
#include "internal.h"
#include "kalker_lookup.h"
#include "prepare_lanes.h"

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

/* 1 for a given shear modulus, else 2 (1 + nu): G = (shear or E) / h. */
static inline double shear_divisor(const wrc_contact *c)
{
    return c->shear > 0.0 ? 1.0 : 2.0 * (1.0 + c->poisson);
}

/* The ellipse of each contact (as given, or Hertz's) and what the flexibilities divide
 * by: Kalker's g, 1 / (a b h) and sqrt(a b). For Hertz's ellipse they are taken from m
 * and n, which the table gives before the cube root is done (a/b = m/n: g = n/m), so
 * that one contact's divisions do not wait on its cube root. */
static void ellipses(const wrc_config *cfg, const wrc_contact *c, wrc_checked *g, size_t n,
                     wrc_prepared *p)
{
    for (size_t k = 0; k < n; k++) {
        const double h = shear_divisor(&c[k]);
        if (c[k].geometry.kind == WRC_GEOMETRY_SEMI_AXES) {
            const double a = c[k].geometry.semi_axis_a, b = c[k].geometry.semi_axis_b;
            p[k].a = a;
            p[k].b = b;
            g[k].kalker_g = wrc__kalker_g(a, b);
            g[k].kalker_branch = a > b;
            g[k].inverse = 1.0 / (a * b * h);
            g[k].root_ab = sqrt(a * b);
            continue;
        }
        double m, nn, r;
        if (cfg->hertz_mode == WRC_HERTZ_EXACT)
            wrc__hertz_exact_cos(g[k].cos_theta, &m, &nn, &r, NULL);
        else
            wrc__hertz_table_at_abscissa(g[k].abscissa, &m, &nn, &r);
        const double inverse_mnh = 1.0 / (m * nn * h), root_mn = sqrt(m * nn);
        g[k].kalker_g = nn / m; /* n <= m */
        const double c0 = wrc__cbrt_given_inverse(g[k].c0_cubed, g[k].inverse_c0_cubed);
        const double inverse_c0 = c0 * c0 * g[k].inverse_c0_cubed;
        /* the major axis lies along the direction of the smaller relative curvature */
        int major_along_x = g[k].A <= g[k].B;
        /* a > b, from m and n (c0 > 0), so that Kalker's lookup need not wait on the cube
         * root (it differs from the rounded a > b only where m c0 and n c0 round equal) */
        g[k].kalker_branch = major_along_x ? m > nn : nn > m;
        p[k].a = (major_along_x ? m : nn) * c0;
        p[k].b = (major_along_x ? nn : m) * c0;
        g[k].inverse = inverse_mnh * inverse_c0 * inverse_c0;
        g[k].root_ab = root_mn * c0;
    }
}

/* Kalker's coefficients at each ellipse and the flexibilities folded into the slips. */
static void flexibilities(const wrc_config *cfg, const wrc_contact *c, const wrc_checked *g,
                          size_t n, wrc_prepared *p, wrc_kalker_cache *cache)
{
    const double inverse_sum = 1.0 / cfg->pressure_sum;
    for (size_t k = 0; k < n; k++) {
        const double b = p[k].b;
        wrc_creep_coefficients kc;
        if (cache) {
            if (!cache->valid || cache->poisson != c[k].poisson)
                wrc__kalker_cache_use(cache, c[k].poisson);
            wrc__kalker_from_rows(&cache->rows[cache->current][0][0][0], g[k].kalker_branch, g[k].kalker_g,
                                  &kc);
        } else {
            wrc__kalker_lookup_g(g[k].kalker_branch, g[k].kalker_g, c[k].poisson, &kc);
        }
        /* one division (ellipses) for 1/(a b) and G/a */
        const double inv_ab = g[k].inverse * shear_divisor(&c[k]), inv_a = b * inv_ab;
        const double G_over_a = (c[k].shear > 0.0 ? c[k].shear : c[k].young) * b * g[k].inverse;
        p[k].traction_scale = c[k].friction * c[k].load * inv_ab * inverse_sum; /* f N/(a b S) */
        /* Flexibilities, eq. (16)-(18), folded into the slips: c / L. */
        p[k].cx = c[k].xi * (3.0 / 8.0) * kc.c11 * G_over_a;                  /* xi / L1 */
        p[k].cy = c[k].eta * (3.0 / 8.0) * kc.c22 * G_over_a;                 /* eta / L2 */
        p[k].cs = c[k].phi * (4.0 / M_PI) * kc.c23 * G_over_a * g[k].root_ab * inv_a; /* phi / L3 */
        p[k].c11 = kc.c11;
        p[k].c22 = kc.c22;
        p[k].c23 = kc.c23;
    }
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

size_t wrc__first_refused_by(const wrc_config *cfg, const wrc_contact *c, size_t first,
                             size_t n)
{
    if (first >= n) /* (a backend that validates: wrc_solve has nothing to test) */
        return n;
    return wrc__prepare_in_lanes(cfg) ? wrc__check_prepare(cfg, c, first, n, 0, NULL, NULL)
                                      : wrc__first_refused(c, first, n, NULL, 0);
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
