/* SPDX-License-Identifier: Apache-2.0 */
/* The Hertz table's lookup, inline for the preparation's loop (prepare.c); hertz.c's
 * wrc__hertz_table_cos is the same code. */
#ifndef WRC_HERTZ_TABLE_H
#define WRC_HERTZ_TABLE_H

#include <math.h>

#include "internal.h"

/* The table's abscissa s = sin(theta / 2), from cos(theta) without acos. */
static inline double wrc__hertz_table_abscissa(double cos_theta)
{
    return sqrt(0.5 * (1.0 - cos_theta));
}

/* The table's row i at s = wrc__hertz_table_abscissa() and the weight *w within it. */
static inline int wrc__hertz_table_row(double s, double *w)
{
    /* the table is uniform in s, so the index is a product, not a search */
    double u = (s - wrc__hertz_table_start) * wrc__hertz_table_inverse_step;
    /* clamped so that a NaN or an out-of-range u never indexes outside the table */
    const int last = wrc__hertz_table_count - 2;
    int i = u >= (double)last ? last : u >= 0.0 ? (int)u : 0;
    *w = u - i;
    return i;
}

/* m, n, r interpolated between rows i and i + 1 at weight w. */
static inline void wrc__hertz_table_lerp(int i, double w, double *m, double *n,
                                         double *r_approach)
{
    const double *lo = wrc__hertz_table[i], *hi = wrc__hertz_table[i + 1];
    *m = lo[0] + w * (hi[0] - lo[0]);
    *n = lo[1] + w * (hi[1] - lo[1]);
    *r_approach = lo[2] + w * (hi[2] - lo[2]);
}

/* m, n, r by linear interpolation in the table at s = wrc__hertz_table_abscissa(). */
static inline void wrc__hertz_table_at_abscissa(double s, double *m, double *n,
                                                double *r_approach)
{
    double w;
    const int i = wrc__hertz_table_row(s, &w);
    wrc__hertz_table_lerp(i, isnan(w) ? 0.0 : w, m, n, r_approach);
}

/* The same for the preparation of a validated contact, whose abscissa is a number: no
 * guard for a NaN weight (a few cycles on one contact's longest chain), the same bits. */
static inline void wrc__hertz_table_at_valid(double s, double *m, double *n, double *r_approach)
{
    double w;
    const int i = wrc__hertz_table_row(s, &w);
    wrc__hertz_table_lerp(i, w, m, n, r_approach);
}

/* The same, returning the table's row (for wrc__hertz_table_kalker_row). */
static inline int wrc__hertz_table_at_valid_row(double s, double *m, double *n,
                                                double *r_approach)
{
    double w;
    const int i = wrc__hertz_table_row(s, &w);
    wrc__hertz_table_lerp(i, w, m, n, r_approach);
    return i;
}

/* m, n, r at cos(theta); see wrc__hertz_table_cos. */
static inline void wrc__hertz_table_at(double cos_theta, double *m, double *n, double *r_approach)
{
    wrc__hertz_table_at_abscissa(wrc__hertz_table_abscissa(cos_theta), m, n, r_approach);
}

#endif
