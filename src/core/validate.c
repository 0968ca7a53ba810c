/* Input validation and the "Hertz part" of a contact: everything FASTSIM needs. */
#include <math.h>
#include <stdio.h>

#include "geometry.h"
#include "internal.h"

/* "contacts[3].load" from the prefix "contacts[3]" and the member "load". */
#define FIELD(buf, prefix, member) \
    (snprintf(buf, sizeof buf, "%s%s%s", prefix, *(prefix) ? "." : "", member), buf)

static wrc_status need_finite(double v, const char *prefix, const char *member, wrc_error *err)
{
    char f[64];
    if (isfinite(v))
        return WRC_OK;
    return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(f, prefix, member), v,
                     "%s = %g: must be a finite number", f, v);
}

wrc_status wrc__check_material(double load, double young, double poisson, const char *prefix,
                               wrc_error *err)
{
    char f[64];
    wrc_status s;
    if ((s = need_finite(load, prefix, "load", err)) || (s = need_finite(young, prefix, "young", err)) ||
        (s = need_finite(poisson, prefix, "poisson", err)))
        return s;
    if (!(load > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(f, prefix, "load"), load,
                         "%s = %g N: the normal load must be positive", f, load);
    if (!(young > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(f, prefix, "young"), young,
                         "%s = %g Pa: Young's modulus must be positive", f, young);
    if (!(poisson > -1.0 && poisson < 0.5))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(f, prefix, "poisson"), poisson,
                         "%s = %g: Poisson's ratio must lie in (-1, 0.5)", f, poisson);
    return WRC_OK;
}

/* A radius given to the paper's eq. (5)-(7); infinite means a straight profile. */
static wrc_status radius(double r, int must_be_positive, const char *prefix, const char *member,
                         double *curvature, wrc_error *err)
{
    char f[64];
    if (isnan(r) || r == 0.0 || (must_be_positive && !(r > 0.0)))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(f, prefix, member), r,
                         "%s = %g m: the radius must be %s (INFINITY for a straight profile)", f,
                         r, must_be_positive ? "positive" : "non-zero");
    *curvature = isinf(r) ? 0.0 : 1.0 / r;
    return WRC_OK;
}

wrc_status wrc__curvatures(const wrc_geometry *g, const char *prefix, double *A, double *B,
                           wrc_error *err)
{
    char f[64];
    wrc_status s;
    double a, b;
    char gp[48];
    snprintf(gp, sizeof gp, "%s%sgeometry", prefix, *prefix ? "." : "");
    if (g->kind == WRC_GEOMETRY_CURVATURES) {
        if ((s = need_finite(g->curvature_a, gp, "curvature_a", err)) ||
            (s = need_finite(g->curvature_b, gp, "curvature_b", err)))
            return s;
        a = g->curvature_a;
        b = g->curvature_b;
    } else if (g->kind == WRC_GEOMETRY_RADII) {
        double kr = 0.0, kw = 0.0, krail = 0.0;
        if ((s = radius(g->rolling_radius, 1, gp, "rolling_radius", &kr, err)) ||
            (s = radius(g->wheel_radius, 0, gp, "wheel_radius", &kw, err)) ||
            (s = radius(g->rail_radius, 1, gp, "rail_radius", &krail, err)))
            return s;
        if (isinf(g->rolling_radius))
            return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(f, gp, "rolling_radius"),
                             g->rolling_radius, "%s must be finite", f);
        a = 0.5 * kr;
        b = 0.5 * (krail - kw);
    } else {
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(f, gp, "kind"), (double)g->kind,
                         "%s = %d is not a geometry this function accepts", f, (int)g->kind);
    }
    if (!(a + b > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, gp, a + b,
                         "%s: the curvature sum A + B = %g 1/m must be positive", gp, a + b);
    if (!(a > 0.0) || !(b > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, gp, a > 0.0 ? b : a,
                         "%s: A = %g, B = %g 1/m: both relative curvatures must be positive "
                         "for an elliptic contact",
                         gp, a, b);
    *A = a;
    *B = b;
    return WRC_OK;
}

wrc_status wrc__validate_contact(const wrc_config *cfg, const wrc_contact *c, size_t index,
                                 wrc_error *err)
{
    char p[32], f[64];
    snprintf(p, sizeof p, "contacts[%zu]", index);
    wrc_status s = wrc__check_material(c->load, c->young, c->poisson, p, err);
    if (s)
        return s;
    if (c->poisson < 0.0)
        return wrc__fail(err, WRC_OUT_OF_RANGE, FIELD(f, p, "poisson"), c->poisson,
                         "%s = %g: Kalker's coefficients are tabulated for 0 <= nu <= 0.5", f,
                         c->poisson);
    if ((s = need_finite(c->shear, p, "shear", err)) || (s = need_finite(c->friction, p, "friction", err)) ||
        (s = need_finite(c->xi, p, "xi", err)) || (s = need_finite(c->eta, p, "eta", err)) ||
        (s = need_finite(c->phi, p, "phi", err)))
        return s;
    if (c->shear < 0.0)
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(f, p, "shear"), c->shear,
                         "%s = %g Pa: the shear modulus must be positive (0: from E and nu)", f,
                         c->shear);
    if (c->friction < 0.0)
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(f, p, "friction"), c->friction,
                         "%s = %g: the friction coefficient must not be negative", f, c->friction);
    double ratio; /* a / b */
    if (c->geometry.kind == WRC_GEOMETRY_SEMI_AXES) {
        char gp[48];
        snprintf(gp, sizeof gp, "%s.geometry", p);
        double a = c->geometry.semi_axis_a, b = c->geometry.semi_axis_b;
        if ((s = need_finite(a, gp, "semi_axis_a", err)) || (s = need_finite(b, gp, "semi_axis_b", err)))
            return s;
        if (!(a > 0.0) || !(b > 0.0))
            return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(f, gp, a > 0.0 ? "semi_axis_b" : "semi_axis_a"),
                             a > 0.0 ? b : a, "%s = %g m: semi-axes must be positive", f,
                             a > 0.0 ? b : a);
        ratio = a / b;
        if (ratio < WRC_KALKER_MIN_RATIO || ratio > WRC_KALKER_MAX_RATIO)
            return wrc__fail(err, WRC_OUT_OF_RANGE, gp, ratio,
                             "%s: a/b = %g lies outside Kalker's table [%g, %g]", gp, ratio,
                             WRC_KALKER_MIN_RATIO, WRC_KALKER_MAX_RATIO);
        return WRC_OK;
    }
    double A, B;
    if ((s = wrc__curvatures(&c->geometry, p, &A, &B, err)))
        return s;
    /* Kalker's table ends at a/b = 10 (theta = 18.8 deg): stricter than both Hertz modes. */
    double cos_theta = fabs(B - A) / (A + B);
    if (cos_theta > wrc__cos_theta_kalker_limit) {
        double m, n, r;
        wrc__hertz_exact_cos(cos_theta, &m, &n, &r, NULL);
        ratio = A <= B ? m / n : n / m;
        return wrc__fail(err, WRC_OUT_OF_RANGE, FIELD(f, p, "geometry"), ratio,
                         "%s: A = %g, B = %g 1/m give a/b = %.4g, outside Kalker's table "
                         "[%g, %g]",
                         f, A, B, ratio, WRC_KALKER_MIN_RATIO, WRC_KALKER_MAX_RATIO);
    }
    (void)cfg;
    return WRC_OK;
}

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

void wrc__prepare(const wrc_config *cfg, const wrc_contact *c, wrc_prepared *p)
{
    double a, b;
    if (c->geometry.kind == WRC_GEOMETRY_SEMI_AXES) {
        a = c->geometry.semi_axis_a;
        b = c->geometry.semi_axis_b;
    } else {
        double A, B, m, n, r;
        wrc__curvatures(&c->geometry, "", &A, &B, NULL);
        double cos_theta = fabs(B - A) / (A + B);
        if (cfg->hertz_mode == WRC_HERTZ_EXACT)
            wrc__hertz_exact_cos(cos_theta, &m, &n, &r, NULL);
        else
            wrc__hertz_table_cos(cos_theta, &m, &n, &r);
        double c0 = cbrt(3.0 * c->load * (1.0 - c->poisson * c->poisson) /
                         (2.0 * c->young * (A + B)));
        a = (A <= B ? m : n) * c0;
        b = (A <= B ? n : m) * c0;
    }
    double G = c->shear > 0.0 ? c->shear : c->young / (2.0 * (1.0 + c->poisson));
    wrc_creep_coefficients k;
    wrc__kalker_lookup(a / b, c->poisson, &k);
    /* Flexibilities, eq. (16)-(18). */
    double L1 = 8.0 * a / (3.0 * G * k.c11);
    double L2 = 8.0 * a / (3.0 * G * k.c22);
    double L3 = M_PI * a * a / (4.0 * G * sqrt(a * b) * k.c23);
    p->a = a;
    p->b = b;
    p->traction_scale = c->friction * c->load / (a * b * cfg->pressure_sum);
    p->cx = c->xi / L1;
    p->cy = c->eta / L2;
    p->cs = c->phi / L3;
    p->c11 = k.c11;
    p->c22 = k.c22;
    p->c23 = k.c23;
}
