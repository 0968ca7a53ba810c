/* SPDX-License-Identifier: Apache-2.0 */
/* FASTSIM2: a second-order FASTSIM (after Vollebregt and Wilders, "FASTSIM2: a second-
 * order accurate frictional rolling contact algorithm", Comput. Mech. 47 (2011) 105-116).
 * Internal module; docs/exact.md says what it does and how it was checked.
 *
 * The same inputs as the reference FASTSIM (a wrc_config and a wrc_prepared: grid,
 * bound, semi-axes, traction scale, xi/L1, eta/L2, phi/L3) and the same grid of rows
 * and traction points, with what makes FASTSIM first order replaced:
 *  - the row integral of the traction by the trapezoidal rule over the traction points
 *    (FASTSIM takes each point's traction for its whole cell);
 *  - where a row passes from adhesion into slip inside a cell, the point where the
 *    traction meets the bound is found (a quadratic in the cell's coordinate), each part
 *    integrated on its own: FASTSIM loses the whole last cell's traction at the elliptic
 *    bound's zero at the trailing edge, 9.5 % of the force at 10x10;
 *  - in slip the bound is integrated over the cell in closed form;
 *  - the rows weighted by the strip integral of 1 - (y/b)^2 (the shape of the row
 *    forces in the linear range and of the elliptic bound), not by the midpoint rule.
 * The traction bound is normalised on this grid so that full slip gives f N exactly.
 *
 * No allocation: the column tables live in caller memory (wrc__fastsim2_tables_doubles
 * doubles). Double precision only. */
#ifndef WRC_THEORY_FASTSIM2_H
#define WRC_THEORY_FASTSIM2_H

#include <stddef.h>

#include "internal.h"

enum { WRC_FASTSIM2_ROW_PAD = 8 }; /* at least the widest lanes kernel's lanes - 1 */

typedef struct wrc_fastsim2_tables {
    int grid_x, grid_y;
    wrc_bound bound;
    double sum;     /* the grid's integral of the bound's shape over a b (S) */
    double *xr;     /* grid_x + 1 traction points, x / a(y): 1 - 2 i / grid_x */
    double *col;    /* the bound's column factor at the points */
    double *colint; /* grid_x cells: the column factor integrated over the cell in x / a(y) */
    double *width;  /* grid_y rows: strip weight (mean of 1 - eta^2 over the strip over
                       its value at the row) */
    double *inv_col;  /* 1 / col at the points (0 where col is 0): no division per cell */
    double *inv_pair; /* grid_x cells: 1 / (col[i-1] + col[i]) */
    double *colw;     /* grid_x cells: colint * inv_pair */
    double *xs;       /* grid_x + 1: xr[i - 1] + xr[i] (i >= 1), the y step's factor */
    double *col2;     /* grid_x + 1: col^2, the slip test's */
    /* grid_y rows, so that a row's set-up divides once (1 / (k rowf)): eta = y / b, sq =
     * sqrt(1 - eta^2) = a(y) / a, rowf the bound's row factor, wrow = width 2 / grid_y;
     * then WRC_FASTSIM2_ROW_PAD more, the rows again from row 0, so that the lanes
     * kernel loads a vector of rows that runs into the next contact's in one piece */
    double *eta, *sq, *rowf, *wrow;
    double two_inv_m, inv_sum; /* 2 / grid_x, 1 / sum */
} wrc_fastsim2_tables;

/* Doubles of memory the tables of this grid need. */
size_t wrc__fastsim2_tables_doubles(int grid_x, int grid_y);
/* Lays the tables out in mem (wrc__fastsim2_tables_doubles() doubles) and fills them. */
void wrc__fastsim2_tables_init(wrc_fastsim2_tables *t, double *mem, int grid_x, int grid_y,
                               wrc_bound bound);

/* Row r: its force, moment, adhered and total area; per-point output as FASTSIM (traction
 * of cell j at its trailing edge), each pointer NULL or grid_x entries. */
void wrc__fastsim2_row(const wrc_config *cfg, const wrc_fastsim2_tables *t,
                       const wrc_prepared *p, int r, wrc_row_sum *out, double *restrict px,
                       double *restrict py, unsigned char *restrict slip);
/* The whole contact: rows summed in order, out->a..c23 from p. cells as wrc_cells. */
void wrc__fastsim2(const wrc_config *cfg, const wrc_fastsim2_tables *t, const wrc_prepared *p,
                   wrc_result *out, double *px, double *py, unsigned char *slip);

#ifdef WRC_COUNT_DIVIDER
/* The diagnostic build: the lanes whose square roots and divisions FASTSIM2's lanes kernel
 * executed on this thread (VW a vector operation, wasted lanes included), as
 * wrc__divider_lanes counts the fast FASTSIM kernel's; bench kernels prices them. */
extern _Thread_local unsigned long long wrc__fastsim2_sqrt_lanes, wrc__fastsim2_div_lanes;
#endif

#endif
