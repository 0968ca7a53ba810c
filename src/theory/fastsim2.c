/* SPDX-License-Identifier: Apache-2.0 */
/* FASTSIM2, second order (see fastsim2.h for what differs from FASTSIM and why). */
#include <math.h>

#include "fastsim2_cell.h"

#ifdef WRC_COUNT_DIVIDER
_Thread_local unsigned long long wrc__fastsim2_sqrt_lanes, wrc__fastsim2_div_lanes;
#endif

size_t wrc__fastsim2_tables_doubles(int grid_x, int grid_y)
{
    return 8 * (size_t)(grid_x + 1) + (size_t)grid_y + 4 * (size_t)(grid_y + WRC_FASTSIM2_ROW_PAD);
}

void wrc__fastsim2_tables_init(wrc_fastsim2_tables *t, double *mem, int grid_x, int grid_y,
                               wrc_bound bound)
{
    const int m = grid_x, n = grid_y;
    t->grid_x = m;
    t->grid_y = n;
    t->bound = bound;
    t->xr = mem;
    t->col = mem + (m + 1);
    t->colint = mem + 2 * (m + 1);
    t->inv_col = mem + 3 * (m + 1);
    t->inv_pair = mem + 4 * (m + 1);
    t->colw = mem + 5 * (m + 1);
    t->xs = mem + 6 * (m + 1);
    t->col2 = mem + 7 * (m + 1);
    t->width = mem + 8 * (m + 1);
    t->eta = t->width + n;
    t->sq = t->eta + (n + WRC_FASTSIM2_ROW_PAD);
    t->rowf = t->sq + (n + WRC_FASTSIM2_ROW_PAD);
    t->wrow = t->rowf + (n + WRC_FASTSIM2_ROW_PAD);
    t->two_inv_m = 2.0 / m;
    for (int i = 0; i <= m; i++) {
        const double u = (double)(m - 2 * i) / m; /* exactly +-1 at the ends */
        t->xr[i] = u;
        t->col[i] = bound == WRC_BOUND_PARABOLIC ? 1.0 - u * u : sqrt(fmax(0.0, 1.0 - u * u));
        t->inv_col[i] = t->col[i] > 0.0 ? 1.0 / t->col[i] : 0.0;
        t->col2[i] = t->col[i] * t->col[i];
        t->xs[i] = i > 0 ? t->xr[i - 1] + u : 0.0;
        if (i > 0) {
            t->colint[i - 1] = col_primitive(bound, t->xr[i - 1]) - col_primitive(bound, u);
            t->inv_pair[i - 1] = 1.0 / (t->col[i - 1] + t->col[i]);
            t->colw[i - 1] = t->colint[i - 1] * t->inv_pair[i - 1];
        }
    }
    /* Row weights: the strip mean of 1 - eta^2 is 1 - eta_r^2 - h^2/3 (h = 1/n). S is the
     * weighted sum of the rows' exact integrals of the shape: a (1 - eta^2) pi/2
     * (elliptic) or a (1 - eta^2)^1.5 4/3 (parabolic), over a b. */
    const double h = 1.0 / n;
    double sum = 0.0;
    for (int r = 0; r < n; r++) {
        const double eta = (double)(2 * r + 1 - n) / n, rs = 1.0 - eta * eta;
        t->width[r] = (rs - h * h / 3.0) / rs;
        const double row = bound == WRC_BOUND_PARABOLIC ? rs * sqrt(rs) * 4.0 / 3.0
                                                         : rs * M_PI / 2.0;
        sum += t->width[r] * 2.0 * h * row;
        t->eta[r] = eta;
        t->sq[r] = sqrt(rs);
        t->rowf[r] = bound == WRC_BOUND_PARABOLIC ? rs : sqrt(rs);
        t->wrow[r] = t->width[r] * 2.0 / n;
    }
    for (int r = n; r < n + WRC_FASTSIM2_ROW_PAD; r++) { /* the rows again, for the lanes */
        t->eta[r] = t->eta[r % n];
        t->sq[r] = t->sq[r % n];
        t->rowf[r] = t->rowf[r % n];
        t->wrow[r] = t->wrow[r % n];
    }
    t->sum = sum;
    t->inv_sum = 1.0 / sum;
}


void wrc__fastsim2_row(const wrc_config *cfg, const wrc_fastsim2_tables *t,
                       const wrc_prepared *p, int r, wrc_row_sum *out, double *restrict px_out,
                       double *restrict py_out, unsigned char *restrict slip_out)
{
    const int m = t->grid_x;
    row_state s;
    const double width = row_setup(cfg, t, p, r, &s);
    if (!(s.kr > 0.0)) {
        frictionless_row(t, &s, width, out, px_out, py_out, slip_out);
        return;
    }
    row_walk w = {0.0, 0.0, 0.0, 0.0, 0.0, 0, 1};
    cell_sum c = {0.0, 0.0, 0.0, 0.0};
    double x0 = s.ay; /* the leading edge */
    const int cells = px_out || py_out || slip_out;
    for (int i = 1; i <= m; i++) {
        const double x1 = s.ay * t->xr[i];
        const double dpy = s.dpy0 + s.dpy1ay * t->xs[i];
        const int slips = cell_step(t, &s, &w, i, x0, x1, dpy, &c);
        x0 = x1;
        if (cells) {
            if (px_out)
                px_out[i - 1] = w.px;
            if (py_out)
                py_out[i - 1] = w.py;
            if (slip_out)
                slip_out[i - 1] = (unsigned char)slips;
        }
    }
    if (w.fresh) /* no point slipped (pure rolling): the adhesion sums to the trailing edge */
        adhesion_sums(&s, x0, &c);
    out->fx = c.fx * width;
    out->fy = c.fy * width;
    out->mz = c.mz * width;
    /* the adhered length is a sum of cell parts: kept within the row's length, so that
     * rounding cannot make the adhesion exceed 1 (sums of smaller terms stay smaller) */
    const double length = 2.0 * s.ay;
    out->adhered_area = (c.adhered < length ? c.adhered : length) * width;
    out->area = length * width;
}

void wrc__fastsim2(const wrc_config *cfg, const wrc_fastsim2_tables *t, const wrc_prepared *p,
                   wrc_result *out, double *px, double *py, unsigned char *slip)
{
    const size_t m = (size_t)t->grid_x;
    double fx = 0.0, fy = 0.0, mz = 0.0, adhered = 0.0, area = 0.0;
    for (int r = 0; r < t->grid_y; r++) {
        wrc_row_sum s;
        const size_t o = (size_t)r * m;
        wrc__fastsim2_row(cfg, t, p, r, &s, px ? px + o : NULL, py ? py + o : NULL,
                          slip ? slip + o : NULL);
        fx += s.fx;
        fy += s.fy;
        mz += s.mz;
        adhered += s.adhered_area;
        area += s.area;
    }
    wrc__set_result(out, p, fx, fy, mz, area > 0.0 ? adhered / area : 0.0);
}
