/* SPDX-License-Identifier: Apache-2.0 */
/* Input validation of a contact (the Hertz part itself is in prepare.c).
 * Field names ("contacts[3].geometry.rail_radius") are formatted only on failure: the
 * checks run for every contact of every solve. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "geometry.h"
#include "internal.h"
#include "prepare_scalar.h"

/* Where a field lives: contacts[index] of a batch, or a free-standing struct. */
typedef struct where {
    size_t index; /* SIZE_MAX: no batch */
} where;

static const char *field(char *buf, size_t size, where w, const char *member)
{
    if (w.index == SIZE_MAX)
        snprintf(buf, size, "%s", member);
    else
        snprintf(buf, size, "contacts[%zu].%s", w.index, member);
    return buf;
}

#define FIELD(member) field(f, sizeof f, w, member)

/* A range of the input domain: lo <= |v| <= hi, or v == 0 where zero_ok. */
typedef struct wrc_range {
    double lo, hi;
    int zero_ok;
    const char *unit;
} wrc_range;

/* The shortest "%.*g" that reads back as v, so that 10.0000001 is not shown as 10. */
const char *wrc__shortest(double v, char buf[32])
{
    for (int digits = 6; digits <= 17; digits++) {
        snprintf(buf, 32, "%.*g", digits, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    return buf;
}

/* The failure paths are kept out of line (and cold), so that the checks, which run for
 * every contact of every solve, are a few comparisons each. */
#if defined(__GNUC__)
#define WRC_COLD __attribute__((noinline, cold))
#else
#define WRC_COLD
#endif

static WRC_COLD wrc_status finite_fail(double v, where w, const char *member, wrc_error *err)
{
    char f[64];
    return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(member), v,
                     "%s = %g: must be a finite number", f, v);
}

static inline wrc_status need_finite(double v, where w, const char *member, wrc_error *err)
{
    return isfinite(v) ? WRC_OK : finite_fail(v, w, member, err);
}

/* The input domain (docs/input-domain.md): lo <= |v| <= hi, or v == 0 where zero_ok. A
 * finite value outside it is WRC_OUT_OF_RANGE; the caller has checked finiteness and sign. */
static WRC_COLD wrc_status range_fail(double v, const wrc_range *r, where w, const char *member,
                                      wrc_error *err);

static inline wrc_status need_range(double v, const wrc_range *r, where w, const char *member,
                                    wrc_error *err)
{
    double m = fabs(v);
    if ((m >= r->lo && m <= r->hi) || (r->zero_ok && v == 0.0))
        return WRC_OK;
    return range_fail(v, r, w, member, err);
}

static wrc_status range_fail(double v, const wrc_range *r, where w, const char *member,
                             wrc_error *err)
{
    char f[64], shown[32];
    return wrc__fail(err, WRC_OUT_OF_RANGE, FIELD(member), v,
                     "%s = %s %s lies outside the supported range %s[%g, %g] %s "
                     "(docs/input-domain.md)",
                     f, wrc__shortest(v, shown), r->unit, r->zero_ok ? "0 or " : "", r->lo,
                     r->hi, r->unit);
}

static const wrc_range load_range = {WRC_LOAD_MIN, WRC_LOAD_MAX, 0, "N"};
static const wrc_range young_range = {WRC_YOUNG_MIN, WRC_YOUNG_MAX, 0, "Pa"};
static const wrc_range shear_range = {WRC_SHEAR_MIN, WRC_SHEAR_MAX, 1, "Pa"};
static const wrc_range friction_range = {WRC_FRICTION_MIN, WRC_FRICTION_MAX, 1, ""};
static const wrc_range creepage_range = {0.0, WRC_CREEPAGE_MAX, 1, ""};
static const wrc_range spin_range = {0.0, WRC_SPIN_MAX, 1, "rad/m"};
static const wrc_range curvature_range = {WRC_CURVATURE_MIN, WRC_CURVATURE_MAX, 0, "1/m"};
static const wrc_range radius_range = {WRC_RADIUS_MIN, WRC_RADIUS_MAX, 0, "m"};
static const wrc_range semi_axis_range = {WRC_SEMI_AXIS_MIN, WRC_SEMI_AXIS_MAX, 0, "m"};

static wrc_status check_material(double load, double young, double poisson, where w,
                                 wrc_error *err)
{
    char f[64];
    wrc_status s;
    if ((s = need_finite(load, w, "load", err)) || (s = need_finite(young, w, "young", err)) ||
        (s = need_finite(poisson, w, "poisson", err)))
        return s;
    if (!(load > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD("load"), load,
                         "%s = %g N: the normal load must be positive", f, load);
    if (!(young > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD("young"), young,
                         "%s = %g Pa: Young's modulus must be positive", f, young);
    if (!(poisson > -1.0 && poisson < 0.5))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD("poisson"), poisson,
                         "%s = %g: Poisson's ratio must lie in (-1, 0.5)", f, poisson);
    if ((s = need_range(load, &load_range, w, "load", err)) ||
        (s = need_range(young, &young_range, w, "young", err)))
        return s;
    return WRC_OK;
}

wrc_status wrc__check_material(double load, double young, double poisson, wrc_error *err)
{
    return check_material(load, young, poisson, (where){SIZE_MAX}, err);
}

/* A radius given to the paper's eq. (5)-(7); infinite means a straight profile. */
static wrc_status radius(double r, int positive_finite, where w, const char *member,
                         double *curvature, wrc_error *err)
{
    char f[64];
    if (isnan(r) || r == 0.0 || (positive_finite && !(r > 0.0 && r < INFINITY)))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD(member), r,
                         "%s = %g m: the radius must be %s", f, r,
                         positive_finite ? "positive and finite"
                                         : "non-zero (INFINITY for a straight profile)");
    if (isinf(r)) {
        *curvature = 0.0;
        return WRC_OK;
    }
    wrc_status s = need_range(r, &radius_range, w, member, err);
    *curvature = 1.0 / r;
    return s;
}

/* A and B from the radii, eq. (5)-(7). B = (1/R_r - 1/R_w) / 2 is a difference: where it
 * cancels to less than WRC_RADII_CANCELLATION of the larger term, single precision (the
 * FPGA's Hertz) would not keep even its sign, so such a near-conformal pair is refused. */
static wrc_status curvatures_of_radii(const wrc_geometry *g, where w, double *A, double *B,
                                      wrc_error *err)
{
    char f[64];
    wrc_status s;
    double kr = 0.0, kw = 0.0, krail = 0.0;
    if ((s = radius(g->rolling_radius, 1, w, "geometry.rolling_radius", &kr, err)) ||
        (s = radius(g->wheel_radius, 0, w, "geometry.wheel_radius", &kw, err)))
        return s;
    if (isnan(g->rail_radius) || !(g->rail_radius > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD("geometry.rail_radius"), g->rail_radius,
                         "%s = %g m: the rail crown radius must be positive (INFINITY for a "
                         "flat rail)",
                         f, g->rail_radius);
    if ((s = radius(g->rail_radius, 0, w, "geometry.rail_radius", &krail, err)))
        return s;
    *A = 0.5 * kr;
    *B = 0.5 * (krail - kw);
    double larger = fabs(krail) > fabs(kw) ? fabs(krail) : fabs(kw);
    if (*B > 0.0 && 2.0 * *B < WRC_RADII_CANCELLATION * larger)
        return wrc__fail(err, WRC_OUT_OF_RANGE, FIELD("geometry.wheel_radius"), g->wheel_radius,
                         "%s = %g m against rail_radius = %g m: B = (1/R_r - 1/R_w)/2 = %g 1/m "
                         "cancels to less than %g of 1/R; the contact is too conformal for "
                         "Hertz in single precision",
                         f, g->wheel_radius, g->rail_radius, *B, WRC_RADII_CANCELLATION);
    return WRC_OK;
}

static wrc_status curvatures(const wrc_geometry *g, where w, double *A, double *B, wrc_error *err)
{
    char f[64];
    wrc_status s;
    double a = 0.0, b = 0.0;
    if (g->kind == WRC_GEOMETRY_CURVATURES) {
        if ((s = need_finite(g->curvature_a, w, "geometry.curvature_a", err)) ||
            (s = need_finite(g->curvature_b, w, "geometry.curvature_b", err)))
            return s;
        a = g->curvature_a;
        b = g->curvature_b;
    } else if (g->kind == WRC_GEOMETRY_RADII) {
        if ((s = curvatures_of_radii(g, w, &a, &b, err)))
            return s;
    } else {
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD("geometry.kind"), (double)g->kind,
                         "%s = %d is not a geometry this function accepts", f, (int)g->kind);
    }
    if (!(a + b > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD("geometry"), a + b,
                         "%s: the curvature sum A + B = %g 1/m must be positive", f, a + b);
    if (!(a > 0.0) || !(b > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD("geometry"), a > 0.0 ? b : a,
                         "%s: A = %g, B = %g 1/m: both relative curvatures must be positive "
                         "for an elliptic contact",
                         f, a, b);
    const int given = g->kind == WRC_GEOMETRY_CURVATURES;
    if ((s = need_range(a, &curvature_range, w, given ? "geometry.curvature_a" : "geometry", err)) ||
        (s = need_range(b, &curvature_range, w, given ? "geometry.curvature_b" : "geometry", err)))
        return s;
    *A = a;
    *B = b;
    return WRC_OK;
}

wrc_status wrc__curvatures(const wrc_geometry *g, double *A, double *B, wrc_error *err)
{
    return curvatures(g, (where){SIZE_MAX}, A, B, err);
}

/* Given semi-axes: positive, in range, a/b in Kalker's table and a peak pressure
 * 3 N / (2 pi a b) in range (the traction bound scales with it). */
static wrc_status check_semi_axes(const wrc_contact *c, where w, wrc_error *err)
{
    char f[64];
    wrc_status s;
    double a = c->geometry.semi_axis_a, b = c->geometry.semi_axis_b;
    if ((s = need_finite(a, w, "geometry.semi_axis_a", err)) ||
        (s = need_finite(b, w, "geometry.semi_axis_b", err)))
        return s;
    if (!(a > 0.0) || !(b > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT,
                         FIELD(a > 0.0 ? "geometry.semi_axis_b" : "geometry.semi_axis_a"),
                         a > 0.0 ? b : a, "%s = %g m: semi-axes must be positive", f,
                         a > 0.0 ? b : a);
    if ((s = need_range(a, &semi_axis_range, w, "geometry.semi_axis_a", err)) ||
        (s = need_range(b, &semi_axis_range, w, "geometry.semi_axis_b", err)))
        return s;
    double ratio = a / b;
    if (ratio < WRC_KALKER_MIN_RATIO || ratio > WRC_KALKER_MAX_RATIO)
        return wrc__fail(err, WRC_OUT_OF_RANGE, FIELD("geometry"), ratio,
                         "%s: a/b = %.17g lies outside Kalker's table [%g, %g]", f, ratio,
                         WRC_KALKER_MIN_RATIO, WRC_KALKER_MAX_RATIO);
    double p0 = 3.0 * c->load / (2.0 * M_PI * a * b);
    if (!(p0 >= WRC_PRESSURE_MIN && p0 <= WRC_PRESSURE_MAX))
        return wrc__fail(err, WRC_OUT_OF_RANGE, FIELD("load"), c->load,
                         "%s = %g N on semi-axes %g x %g m: the peak pressure 3N/(2 pi a b) = "
                         "%g Pa lies outside [%g, %g] Pa (docs/input-domain.md)",
                         f, c->load, a, b, p0, WRC_PRESSURE_MIN, WRC_PRESSURE_MAX);
    return WRC_OK;
}

/* Hertz's scale c0 = [3 N (1 - nu^2) / (2 E (A + B))]^(1/3): the semi-axes it gives, at
 * most WRC_HERTZ_M_MAX c0 and at least WRC_HERTZ_N_MIN c0 inside Kalker's table, must lie
 * in the semi-axes' range. Checked on c0^3, so no cube root is taken. */
static wrc_status check_hertz_scale(const wrc_contact *c, double A, double B, where w,
                                    wrc_error *err)
{
    char f[64];
    /* c0^3 = num / den, compared without the division (both are positive) */
    const double num = 3.0 * c->load * (1.0 - c->poisson * c->poisson);
    const double den = 2.0 * c->young * (A + B);
    if (wrc__hertz_scale_in_domain(num, den))
        return WRC_OK;
    double c03 = num / den;
    return wrc__fail(err, WRC_OUT_OF_RANGE, FIELD("load"), c->load,
                     "%s = %g N with E = %g Pa and A + B = %g 1/m gives a Hertz ellipse of "
                     "scale c0 = %g m, whose semi-axes would leave [%g, %g] m",
                     f, c->load, c->young, A + B, cbrt(c03), WRC_SEMI_AXIS_MIN,
                     WRC_SEMI_AXIS_MAX);
}

/* Shear modulus, friction and creepages: finite, signed as physics wants, in range. */
static wrc_status check_tangential(const wrc_contact *c, where w, wrc_error *err)
{
    char f[64];
    wrc_status s;
    if ((s = need_finite(c->shear, w, "shear", err)) ||
        (s = need_finite(c->friction, w, "friction", err)) ||
        (s = need_finite(c->xi, w, "xi", err)) || (s = need_finite(c->eta, w, "eta", err)) ||
        (s = need_finite(c->phi, w, "phi", err)))
        return s;
    if (c->shear < 0.0)
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD("shear"), c->shear,
                         "%s = %g Pa: the shear modulus must be positive (0: from E and nu)", f,
                         c->shear);
    if (c->friction < 0.0)
        return wrc__fail(err, WRC_INVALID_ARGUMENT, FIELD("friction"), c->friction,
                         "%s = %g: the friction coefficient must not be negative", f, c->friction);
    if ((s = need_range(c->shear, &shear_range, w, "shear", err)) ||
        (s = need_range(c->friction, &friction_range, w, "friction", err)) ||
        (s = need_range(c->xi, &creepage_range, w, "xi", err)) ||
        (s = need_range(c->eta, &creepage_range, w, "eta", err)) ||
        (s = need_range(c->phi, &spin_range, w, "phi", err)))
        return s;
    return WRC_OK;
}

/* ---- the fast path: prepare_scalar.h's test --------------------------------------------- */
int wrc__contact_checked(const wrc_contact *c, wrc_checked *g)
{
    int ok = wrc__contact_verdict(c, g);
    wrc__hertz_inputs(c, g);
    return ok;
}

size_t wrc__first_refused(const wrc_contact *c, size_t first, size_t n, wrc_checked *g,
                          size_t kept)
{
    for (size_t k = first; k < n; k++) {
        wrc_checked spare, *dst = k < kept ? &g[k] : &spare;
        int ok = wrc__contact_verdict(&c[k], dst);
        if (k < kept) /* past them, the verdict alone: those records are not kept */
            wrc__hertz_inputs(&c[k], dst);
        if (!ok)
            return k;
    }
    return n;
}

int wrc__contact_in_domain(const wrc_contact *c)
{
    wrc_checked g;
    return wrc__contact_checked(c, &g);
}

wrc_status wrc__validate_contact(const wrc_config *cfg, const wrc_contact *c, size_t index,
                                 wrc_error *err)
{
    return wrc__contact_in_domain(c) ? WRC_OK : wrc__validate_contact_detailed(cfg, c, index, err);
}

wrc_status wrc__validate_contact_detailed(const wrc_config *cfg, const wrc_contact *c,
                                          size_t index, wrc_error *err)
{
    (void)cfg;
    char f[64];
    where w = {index};
    wrc_status s = check_material(c->load, c->young, c->poisson, w, err);
    if (s)
        return s;
    if (c->poisson < 0.0)
        return wrc__fail(err, WRC_OUT_OF_RANGE, FIELD("poisson"), c->poisson,
                         "%s = %g: Kalker's coefficients are tabulated for 0 <= nu <= 0.5", f,
                         c->poisson);
    if ((s = check_tangential(c, w, err)))
        return s;
    if (c->geometry.kind == WRC_GEOMETRY_SEMI_AXES)
        return check_semi_axes(c, w, err);
    double A = 0.0, B = 0.0; /* set by curvatures(); initialised for gcc's flow analysis */
    if ((s = curvatures(&c->geometry, w, &A, &B, err)))
        return s;
    /* Kalker's table ends at a/b = 10 (theta = 18.8 deg): stricter than both Hertz modes. */
    double cos_theta = fabs(B - A) / (A + B);
    if (cos_theta > wrc__cos_theta_kalker_limit) {
        double m, n, r;
        wrc__hertz_exact_cos(cos_theta, &m, &n, &r, NULL);
        double ratio = A <= B ? m / n : n / m;
        return wrc__fail(err, WRC_OUT_OF_RANGE, FIELD("geometry"), ratio,
                         "%s: A = %g, B = %g 1/m give a/b = %.4g, outside Kalker's table "
                         "[%g, %g]",
                         f, A, B, ratio, WRC_KALKER_MIN_RATIO, WRC_KALKER_MAX_RATIO);
    }
    return check_hertz_scale(c, A, B, w, err);
}
