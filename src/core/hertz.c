/* SPDX-License-Identifier: Apache-2.0 */
/* Hertz normal contact: geometry, coefficients (tabulated or exact), semi-axes. */
#include <math.h>

#include "cube_root.h"
#include "internal.h"
#include "geometry.h"
#include "hertz_table.h"

void wrc__hertz_table_cos(double cos_theta, double *m, double *n, double *r_approach)
{
    wrc__hertz_table_at(cos_theta, m, n, r_approach);
}

/* The table covers theta >= theta_min, i.e. cos(theta) <= 1 - 2 sin^2(theta_min / 2). */
static double table_cos_limit(void)
{
    return 1.0 - 2.0 * wrc__hertz_table_start * wrc__hertz_table_start;
}

wrc_status wrc__hertz_coefficients_cos(double cos_theta, wrc_hertz_mode mode, double *m,
                                       double *n, double *r, wrc_error *err)
{
    if (mode == WRC_HERTZ_TABLE) {
        if (cos_theta > table_cos_limit() * (1.0 + 1e-15))
            return wrc__fail(err, WRC_OUT_OF_RANGE, "theta", acos(cos_theta),
                             "theta = %.6g deg lies below the Hertz table's range "
                             "[%.6g, 90] deg; use the exact mode for such elongated ellipses",
                             acos(cos_theta) * 180.0 / M_PI, WRC_HERTZ_TABLE_THETA_MIN_DEG);
        wrc__hertz_table_cos(cos_theta, m, n, r);
        return WRC_OK;
    }
    if (mode == WRC_HERTZ_EXACT) {
        if (cos_theta > wrc__hertz_cos_theta_of_ratio(WRC_HERTZ_EXACT_MIN_AXIS_RATIO))
            return wrc__fail(err, WRC_OUT_OF_RANGE, "theta", acos(cos_theta),
                             "theta = %.6g rad gives an ellipse more elongated than the exact "
                             "mode's limit minor/major = %g",
                             acos(cos_theta), WRC_HERTZ_EXACT_MIN_AXIS_RATIO);
        wrc__hertz_exact_cos(cos_theta, m, n, r, NULL);
        return WRC_OK;
    }
    return wrc__fail(err, WRC_INVALID_ARGUMENT, "mode", (double)mode,
                     "Hertz mode %d is neither WRC_HERTZ_TABLE nor WRC_HERTZ_EXACT", (int)mode);
}

wrc_status wrc_hertz_coefficients(double theta, wrc_hertz_mode mode, double *m, double *n,
                                  double *r_approach, wrc_error *err)
{
    if (!m || !n || !r_approach) {
        const char *which = !m ? "m" : !n ? "n" : "r_approach";
        return wrc__fail(err, WRC_NULL_POINTER, which, NAN,
                         "wrc_hertz_coefficients: the output pointer %s is NULL", which);
    }
    if (!(theta > 0.0 && theta <= 0.5 * M_PI))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, "theta", theta,
                         "theta = %g rad must lie in (0, pi/2]", theta);
    double mm, nn, rr;
    wrc_status s = wrc__hertz_coefficients_cos(cos(theta), mode, &mm, &nn, &rr, err);
    if (s != WRC_OK)
        return s;
    *m = mm;
    *n = nn;
    *r_approach = rr;
    return WRC_OK;
}

wrc_status wrc_hertz(const wrc_hertz_input *in, wrc_hertz_mode mode, wrc_hertz_result *out,
                     wrc_error *err)
{
    if (!in || !out)
        return wrc__fail(err, WRC_NULL_POINTER, in ? "result" : "input", NAN,
                         "wrc_hertz: the %s pointer is NULL", in ? "result" : "input");
    wrc_status s = wrc__check_material(in->load, in->young, in->poisson, err);
    if (s != WRC_OK)
        return s;
    if (in->geometry.kind == WRC_GEOMETRY_SEMI_AXES)
        return wrc__fail(err, WRC_INVALID_ARGUMENT, "geometry.kind", (double)in->geometry.kind,
                         "geometry.kind: wrc_hertz needs curvatures or radii, not semi-axes");
    double A, B;
    s = wrc__curvatures(&in->geometry, &A, &B, err);
    if (s != WRC_OK)
        return s;
    double cos_theta = fabs(B - A) / (A + B), m, n, r;
    s = wrc__hertz_coefficients_cos(cos_theta, mode, &m, &n, &r, err);
    if (s != WRC_OK)
        return s;
    wrc_hertz_result h;
    h.curvature_a = A;
    h.curvature_b = B;
    h.m = m;
    h.n = n;
    h.theta = acos(cos_theta);
    h.c0 = wrc__cbrt(3.0 * in->load * (1.0 - in->poisson * in->poisson) /
                (2.0 * in->young * (A + B)));
    /* The major axis lies along the direction of the smaller relative curvature. */
    h.a = (A <= B ? m : n) * h.c0;
    h.b = (A <= B ? n : m) * h.c0;
    h.peak_pressure = 3.0 * in->load / (2.0 * M_PI * h.a * h.b);
    h.approach = r * (A + B) * h.c0 * h.c0;
    *out = h;
    return WRC_OK;
}
