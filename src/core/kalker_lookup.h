/* SPDX-License-Identifier: Apache-2.0 */
/* The interpolation of Kalker's rows between table rows, inline for the preparation's
 * loop (prepare.c); kalker.c's lookups are the same code. */
#ifndef WRC_KALKER_LOOKUP_H
#define WRC_KALKER_LOOKUP_H

#include "internal.h"

/* g = a/b for a <= b, b/a for a > b: one division where the semi-axes are at hand. A NaN
 * (which validation keeps out) gives NaN: a <= b fails, and b / a is NaN. */
static inline double wrc__kalker_g(double a, double b)
{
    return a <= b ? a / b : b / a;
}

/* The row and weight of g in [0.1, 1]: between rows i and i + 1 with weight w. A NaN g
 * still gives row 0 and weight 0, never an index outside the table. */
static inline void wrc__kalker_locate_g(double g, int *i, double *w)
{
    double u = g * 10.0 - 1.0;
    /* g <= 1: the truncation is floor, clamped */
    int k = u >= 8.0 ? 8 : u >= 0.0 ? (int)u : 0;
    double wk = u - k;
    *i = k;
    *w = wk >= 0.0 ? (wk <= 1.0 ? wk : 1.0) : 0.0;
}

static inline void wrc__kalker_lerp(const double lo[3], const double hi[3], double w,
                                    wrc_creep_coefficients *out)
{
    out->c11 = w == 0.0 ? lo[0] : lo[0] + w * (hi[0] - lo[0]);
    out->c22 = w == 0.0 ? lo[1] : lo[1] + w * (hi[1] - lo[1]);
    out->c23 = w == 0.0 ? lo[2] : lo[2] + w * (hi[2] - lo[2]);
}

/* The coefficients at g (wrc__kalker_g) on branch a > b from the rows a cache holds at one
 * nu: rows is &wrc_kalker_cache.rows[slot][0][0][0], [branch][row][3]. */
static inline void wrc__kalker_from_rows(const double *rows, int branch, double g,
                                         wrc_creep_coefficients *out)
{
    int i;
    double w;
    wrc__kalker_locate_g(g, &i, &w);
    const double *lo = rows + 3 * (10 * branch + i);
    wrc__kalker_lerp(lo, lo + 3, w, out);
}

/* wrc__kalker_from_rows with a guess of g's row (WRC_KALKER_NO_ROW: none): where the
 * guess is right (u = 10 g - 1 in [row, row + 1), so that locate_g's row is it and its
 * weight u - row needs no clamp) the rows' loads need not wait on g, nor the weight on
 * the conversion of u to an integer and back; elsewhere locate_g. The same bits. */
#define WRC_KALKER_NO_ROW 100 /* never in [0, 1) from w below: g = min/max <= 1 */
static inline void wrc__kalker_from_rows_guessed(const double *rows, int branch, double g,
                                                 int row, wrc_creep_coefficients *out)
{
    /* u - row = fl(10 g) - (row + 1), one subtraction: fl(10 g) >= 1 minus 1 is exact, and
     * so is the difference of the two where it lies in [0, 1) (Sterbenz) */
    const double w = g * 10.0 - (double)(row + 1);
    if (w >= 0.0 && w < 1.0) {
        const double *lo = rows + 3 * (10 * branch + row);
        wrc__kalker_lerp(lo, lo + 3, w, out);
        return;
    }
    wrc__kalker_from_rows(rows, branch, g, out);
}

#endif
