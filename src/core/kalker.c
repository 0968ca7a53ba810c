/* Kalker's creep coefficients: linear in g between table rows, a parabola in nu fitted to
 * 1/C through nu = 0, 0.25, 0.5 (the rule of the CONTACT code's linrol). */
#include <math.h>

#include "internal.h"
#include "kalker_table.h"

/* The nine table values at g (rows every 0.1 from 0.1) of one branch, linear in g.
 * The a > b branch ends in the a = b row of the other. */
static void row_at(double g, int a_gt_b, double out[9])
{
    double u = g * 10.0 - 1.0;
    int i = (int)floor(u);
    if (i < 0)
        i = 0;
    if (i > 8)
        i = 8;
    double w = u - i;
    if (w < 0.0)
        w = 0.0;
    if (w > 1.0)
        w = 1.0;
    const double *lo = a_gt_b ? kalker_a_gt_b[i] : kalker_a_le_b[i];
    const double *hi = a_gt_b ? (i == 8 ? kalker_a_le_b[9] : kalker_a_gt_b[i + 1])
                              : kalker_a_le_b[i + 1];
    for (int k = 0; k < 9; k++)
        out[k] = w == 0.0 ? lo[k] : lo[k] + w * (hi[k] - lo[k]);
}

static double in_nu(const double c[3], double nu)
{
    double inv = 8.0 * (nu - 0.25) * (nu - 0.5) / c[0] - 16.0 * (nu - 0.5) * nu / c[1] +
                 8.0 * nu * (nu - 0.25) / c[2];
    return 1.0 / inv;
}

void wrc__kalker_lookup(double a_over_b, double poisson, wrc_creep_coefficients *out)
{
    double row[9];
    if (a_over_b <= 1.0)
        row_at(a_over_b, 0, row);
    else
        row_at(1.0 / a_over_b, 1, row);
    out->c11 = in_nu(row + 0, poisson);
    out->c22 = in_nu(row + 3, poisson);
    out->c23 = in_nu(row + 6, poisson);
}

wrc_status wrc_kalker_coefficients(double a_over_b, double poisson, wrc_creep_coefficients *out,
                                   wrc_error *err)
{
    if (!out)
        return wrc__fail(err, WRC_NULL_POINTER, "out", NAN, "wrc_kalker_coefficients: out is NULL");
    if (!isfinite(a_over_b) || !(a_over_b > 0.0))
        return wrc__fail(err, WRC_INVALID_ARGUMENT, "a_over_b", a_over_b,
                         "a_over_b = %g: the semi-axis ratio must be a positive number", a_over_b);
    if (!isfinite(poisson) || poisson < 0.0 || poisson > 0.5)
        return wrc__fail(err, isfinite(poisson) ? WRC_OUT_OF_RANGE : WRC_INVALID_ARGUMENT,
                         "poisson", poisson,
                         "poisson = %g: Kalker's coefficients are tabulated for 0 <= nu <= 0.5",
                         poisson);
    if (a_over_b < WRC_KALKER_MIN_RATIO || a_over_b > WRC_KALKER_MAX_RATIO)
        return wrc__fail(err, WRC_OUT_OF_RANGE, "a_over_b", a_over_b,
                         "a_over_b = %g lies outside Kalker's table [%g, %g]; the library does "
                         "not extrapolate",
                         a_over_b, WRC_KALKER_MIN_RATIO, WRC_KALKER_MAX_RATIO);
    wrc__kalker_lookup(a_over_b, poisson, out);
    return WRC_OK;
}
