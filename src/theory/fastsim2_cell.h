/* SPDX-License-Identifier: Apache-2.0 */
/* FASTSIM2's cell step and the helpers it calls: static inline, shared by the scalar
 * row (fastsim2.c) and the lanes kernels (fastsim2_lanes.h), so that a lane that takes
 * a rare path runs exactly the scalar code. Internal to src/theory. */
#ifndef WRC_THEORY_FASTSIM2_CELL_H
#define WRC_THEORY_FASTSIM2_CELL_H

#include <math.h>

#include "fastsim2.h"
/* The integral of sqrt(1 - u^2) (elliptic) or 1 - u^2 (parabolic) from 0 to u. */
static inline double col_primitive(wrc_bound bound, double u)
{
    if (bound == WRC_BOUND_PARABOLIC)
        return u - u * u * u * (1.0 / 3.0);
    return 0.5 * (u * sqrt(fmax(0.0, 1.0 - u * u)) + asin(fmax(-1.0, fmin(1.0, u))));
}

typedef struct row_state {
    double ay, y, dx, rowf, k; /* half-length, y, cell length, bound's row factor, scale */
    double cx;                 /* x slip of the row (xi/L1 - y phi/L3) */
    double cy0, cs;            /* y slip eta/L2 + x phi/L3 = cy0 + cs x */
    int parabolic;             /* the bound */
    double kr, inv_k;          /* k rowf, its inverse */
    double k3;                 /* dx^3 / 12 */
    /* the adhesion path's constants: the y step -dx (cy0 + cs (x0 + x1) / 2) = dpy0 +
     * dpy1 (x0 + x1) = dpy0 + dpy1ay xs (xs = (x0 + x1) / ay from the tables), half the
     * cell, and the spin correction k3 cs, k3 (2 cy0 + 3 cs xm) = ca + cb (x0 + x1) */
    double dpy0, dpy1, dpy1ay, hdx, k3cs, ca, cb;
    double kr2; /* kr^2: the slip test |h|^2 > kr2 col^2 */
} row_state;

/* Row r's constants (s) and its strip width, the row's weight (the per-row part of
 * wrc__fastsim2_row, shared with the lanes kernels). */
static inline double row_setup(const wrc_config *cfg, const wrc_fastsim2_tables *t,
                               const wrc_prepared *p, int r, row_state *s)
{
    s->y = p->b * t->eta[r];
    s->ay = p->a * t->sq[r];
    s->dx = s->ay * t->two_inv_m;
    s->rowf = t->rowf[r];
    s->k = p->traction_scale * cfg->pressure_sum * t->inv_sum; /* f N / (a b S) on this grid */
    s->cx = p->cx - p->cs * s->y;
    s->cy0 = p->cy;
    s->parabolic = t->bound == WRC_BOUND_PARABOLIC;
    s->kr = s->k * s->rowf;
    s->inv_k = 1.0 / s->kr;
    s->k3 = s->dx * s->dx * s->dx * (1.0 / 12.0);
    s->cs = p->cs;
    s->dpy0 = -s->dx * s->cy0;
    s->dpy1 = -s->dx * (s->cs * 0.5);
    s->dpy1ay = s->dpy1 * s->ay;
    s->kr2 = s->kr * s->kr;
    s->hdx = 0.5 * s->dx;
    s->k3cs = s->k3 * s->cs;
    s->ca = 2.0 * s->k3 * s->cy0;
    s->cb = 1.5 * s->k3 * s->cs;
    return t->wrow[r] * p->b;
}

/* Where inside a cell the adhering traction p0 + t d first meets the bound (0 < t <= 1):
 * |p0 + t d|^2 = g(t)^2, a quadratic in t with F(0) <= 0 < F(1). g^2 is quadratic in t
 * for the elliptic bound, K^2 f^2 (1 - (u0 - t du)^2); the parabolic bound is taken
 * linear over the cell, g0 + t (g1 - g0), its error O(dx^2) at the crossing. */
static inline double crossing(const row_state *s, wrc_bound bound, double u0, double du, double g0,
                       double g1, double p0x, double p0y, double dx_, double dy_)
{
    double A, B;
    const double C = p0x * p0x + p0y * p0y - g0 * g0;
    if (bound == WRC_BOUND_PARABOLIC) {
        const double dg = g1 - g0;
        A = dx_ * dx_ + dy_ * dy_ - dg * dg;
        B = 2.0 * (p0x * dx_ + p0y * dy_) - 2.0 * g0 * dg;
    } else {
        const double kf2 = s->k * s->k * s->rowf * s->rowf;
        A = dx_ * dx_ + dy_ * dy_ + kf2 * du * du;
        B = 2.0 * (p0x * dx_ + p0y * dy_) - 2.0 * kf2 * u0 * du;
    }
    /* the root where F changes sign upwards; (-2C) / (B + disc) is the stable form of
     * (-B + disc) / (2A) for B >= 0. F(0) <= 0 < F(1) (the last point adhered, the
     * candidate slips), so where A is 0 or nearly, B > -C >= 0 and this form is the linear
     * root -C/B (exactly so at A = 0): no case of its own. Comparisons rather than fabs,
     * fmax and fmin: the lanes kernel makes the same ones */
    const double q = B * B - 4.0 * A * C;
    const double disc = sqrt(q > 0.0 ? q : 0.0);
    double t = B >= 0.0 ? (-2.0 * C) / (B + disc) : (-B + disc) / (2.0 * A);
    t = t > 0.0 ? t : 0.0;
    return 1.0 > t ? t : 1.0;
}

/* The traction at a slipping point: |p| = g, the slip condition taken at the middle of the
 * step (the trapezoidal rule: (a + p) parallel to v - p, with a the traction where the
 * step starts and v = a - dx c the adhering candidate) instead of at its end (FASTSIM:
 * p parallel to v, the implicit Euler rule, first order where spin turns the traction).
 * Solved exactly: (a + p) x (v - p) = a x v + p x w with w = a + v, so p lies on the line
 * p x w = v x a and on the circle |p| = g: p = (c n + tau w) / |w|^2 with c = v x a,
 * n = (w_y, -w_x) and tau = sqrt(g^2 |w|^2 - c^2), the root with p . w > 0 (for a parallel
 * to v it is g v / |v|). One square root and one division, neither waiting for the other
 * (a Newton step in the angle from v / |v|, used before, took two roots in a chain and a
 * division, and met the condition to second order only). Where v . w <= 0 or the line
 * misses the circle, FASTSIM's direction v / |v|. The unit direction p / g is returned in
 * (ux, uy) (inv_g = 1 / g), the traction is g times it, so |p| = g holds to rounding. */
static inline void slip_point(double ax, double ay, double vx, double vy, double g, double inv_g,
                              double *ux, double *uy)
{
    const double wx = ax + vx, wy = ay + vy;
    const double c = vx * ay - vy * ax;
    const double ww = wx * wx + wy * wy;
    const double dot = vx * wx + vy * wy;
    const double q = g * g * ww - c * c;
    if (dot > 0.0 && g > 0.0 && q > 0.0) {
        const double tau = sqrt(q), sc = inv_g / ww;
        *ux = (c * wy + tau * wx) * sc;
        *uy = (tau * wy - c * wx) * sc;
    } else {
        const double inv = 1.0 / sqrt(vx * vx + vy * vy);
        *ux = vx * inv;
        *uy = vy * inv;
    }
}

/* The cell's integral of the traction, from its leading (p0) to trailing point (p1). */
typedef struct cell_sum {
    double fx, fy, mz, adhered; /* adhered: length share of the cell in adhesion */
} cell_sum;

static inline void trapezoid(cell_sum *c, double len, double x0, double x1, double y, double p0x,
                      double p0y, double p1x, double p1y)
{
    c->fx += 0.5 * len * (p0x + p1x);
    c->fy += 0.5 * len * (p0y + p1y);
    c->mz += 0.5 * len * (x0 * p0y - y * p0x + x1 * p1y - y * p1x);
}

/* int_0^e sqrt(s (2 - s)) ds = sqrt(2) e^1.5 (2/3 - e/10 - e^2/112 - e^3/576 - 5e^4/11264
 * - ...): the elliptic bound's column factor integrated over the last e (in x / a(y))
 * before either edge, where it falls like sqrt(distance) (next term < 4e-5 e^6.5). */
static inline double edge_integral(double e)
{
    return 1.41421356237309505 * e * sqrt(e) *
           (2.0 / 3.0 - e * (0.1 + e * (1.0 / 112.0 + e * (1.0 / 576.0 + e * (5.0 / 11264.0)))));
}

/* The elliptic bound's integral over the last e before the trailing edge divided by the
 * bound where it starts, edge_integral(e) / sqrt(e (2 - e)) = int_0^e sqrt(s (2 - s)) ds /
 * sqrt(e (2 - e)), over e: its Taylor series sum c_k e^k, c_k = 2/3, 1/15, 1/35, 4/315,
 * 4/693, 8/3003, 8/6435, 64/109395, 64/230945 (c_(k+1) / c_k -> 1/2), through e^8 in
 * Estrin's form. Relative error (against the closed form, tests/test_fastsim2.c) 1e-10 at
 * e = 0.2 (the trailing cell at 10 cells), 5e-7 at 0.5, 3e-4 at 1, each below
 * edge_integral's own. No root and no division: the trailing cell's slip part needs no
 * |q| (q lies on the bound, |q| = k rowf sqrt(e (2 - e))). Here e <= 2 / grid_x <= 1. */
static inline double edge_ratio(double e)
{
    const double e2 = e * e, e4 = e2 * e2;
    const double a0 = 2.0 / 3.0 + e * (1.0 / 15.0), a1 = 1.0 / 35.0 + e * (4.0 / 315.0);
    const double a2 = 4.0 / 693.0 + e * (8.0 / 3003.0), a3 = 8.0 / 6435.0 + e * (64.0 / 109395.0);
    const double b0 = a0 + a1 * e2, b1 = a2 + a3 * e2;
    return b0 + (b1 + e4 * (64.0 / 230945.0)) * e4;
}

/* The slip part of a cell that begins to slip at xc: the bound's integral between u_c and
 * u_1, along the mean direction of the tractions q and p at its ends (|q| = gq, the bound
 * at the crossing, |p| = g). Next to an edge under the elliptic bound the trapezoidal rule
 * underestimates the square root's integral from its zero by a quarter, an error that does
 * not shrink with the cell (at small creepage the trailing slip zone is smaller than a
 * cell; at large creepage the leading cell slips almost whole); the parabolic bound is
 * integrated exactly wherever slip begins. */
static inline void edge_slip(cell_sum *c, const row_state *s, double uc, double u1, double xc,
                             double x1, double gq, double g, double qx, double qy, double px,
                             double py)
{
    double integral;
    if (s->parabolic) /* a polynomial: exact */
        integral = col_primitive(WRC_BOUND_PARABOLIC, uc) - col_primitive(WRC_BOUND_PARABOLIC, u1);
    else
        integral = u1 < 0.0 ? edge_integral(1.0 + uc) - edge_integral(1.0 + u1)
                            : edge_integral(1.0 - u1) - edge_integral(1.0 - uc);
    const double gsum = gq + g;
    if (!(gsum > 0.0))
        return;
    const double f = s->k * s->rowf * s->ay * integral / gsum;
    const double fx = f * (qx + px), fy = f * (qy + py);
    c->fx += fx;
    c->fy += fy;
    c->mz += 0.5 * (xc + x1) * fy - s->y * fx;
}

/* The slip part of the trailing cell (u1 = -1), where the bound and so the new traction p
 * are 0: edge_slip() with edge_integral(0) = 0 and |p| = 0, so without p's direction (the
 * same sums: adding p's zeros changes no bit but a zero's sign). Elliptic: the integral
 * over |q| = k rowf sqrt(e (2 - e)) (e = 1 + uc) is ay e edge_ratio(e); parabolic: over
 * |q| = gq, the crossing's bound. */
static inline void trailing_slip(cell_sum *c, const row_state *s, double uc, double xc,
                                 double x1, double gq, double qx, double qy)
{
    double f;
    if (s->parabolic) {
        if (!(gq > 0.0))
            return;
        const double integral = col_primitive(WRC_BOUND_PARABOLIC, uc) -
                                col_primitive(WRC_BOUND_PARABOLIC, -1.0);
        f = s->k * s->rowf * s->ay * integral / gq;
    } else {
        const double e = 1.0 + uc;
        f = s->ay * e * edge_ratio(e);
    }
    const double fx = f * qx, fy = f * qy;
    c->fx += fx;
    c->fy += fy;
    c->mz += 0.5 * (xc + x1) * fy - s->y * fx;
}

/* The row's sums in adhesion from the leading edge to x, in closed form: before its first
 * slip a row's tractions are the adhesion polynomials p_x = -cx d, p_y = -cy0 d - cs d (ay +
 * x) / 2 (d = ay - x), whose integrals the cell-by-cell trapezoid with its correction gives
 * exactly too (to rounding): int p_x = -cx d^2/2, int p_y = -d^2/2 (cy0 + cs (2 ay + x)/3),
 * int x p_y = -d^2 (cy0 (ay/2 - d/3) + cs/2 ((ay + x)/2)^2). The lanes kernel computes the
 * same expressions in the same order. */
static inline void adhesion_sums(const row_state *s, double x, cell_sum *c)
{
    const double d = s->ay - x, d2 = d * d, mid = 0.5 * (s->ay + x), h2 = -0.5 * d2;
    const double fx = h2 * s->cx;
    const double inner = s->cy0 * (0.5 * s->ay - d * (1.0 / 3.0)) + 0.5 * s->cs * (mid * mid);
    c->fx = fx;
    c->fy = h2 * (s->cy0 + s->cs * ((2.0 * s->ay + x) * (1.0 / 3.0)));
    c->mz = 0.0 - d2 * inner - s->y * fx;
    c->adhered = d;
}

/* The walk along a row: the traction at the last point and whether it slipped; fresh: no
 * point has slipped yet, the sums are adhesion_sums' (taken when it first slips). */
typedef struct row_walk {
    double px, py, g, ux, uy; /* traction, bound there, its unit direction when slipping */
    int slipping, fresh;
} row_walk;

/* Cell i's candidate traction h (the adhering step from the last point) and its bound g. */
typedef struct cell_cand {
    double dpx, dpy, hx, hy, g;
} cell_cand;

/* Adhesion to slip inside cell i: the cell split at the crossing; (nx, ny) the new point's
 * traction. At the trailing edge (i = grid_x) the bound is 0: so is the traction, and its
 * direction is not needed (the walk ends there). */
static inline void cell_enter(const wrc_fastsim2_tables *t, const row_state *s, row_walk *w,
                              int i, double x0, double x1, const cell_cand *h, cell_sum *c,
                              double *nx, double *ny)
{
    const double tc = crossing(s, t->bound, t->xr[i - 1], t->two_inv_m, w->g, h->g, w->px,
                               w->py, h->dpx, h->dpy);
    const double qx = w->px + tc * h->dpx, qy = w->py + tc * h->dpy, xc = x0 - tc * s->dx;
    const double uc = t->xr[i - 1] - tc * t->two_inv_m;
    trapezoid(c, tc * s->dx, x0, xc, s->y, w->px, w->py, qx, qy);
    c->adhered += tc * s->dx;
    /* |q|: the bound where the crossing put q (the parabolic one as crossing() takes it,
     * linear over the cell) */
    const double gq = w->g + tc * (h->g - w->g);
    if (i == t->grid_x) {
        *nx = *ny = w->ux = w->uy = 0.0;
        trailing_slip(c, s, uc, xc, x1, gq, qx, qy);
        return;
    }
    slip_point(qx, qy, h->hx, h->hy, h->g, s->inv_k * t->inv_col[i], &w->ux, &w->uy);
    *nx = h->g * w->ux;
    *ny = h->g * w->uy;
    if (i == 1 || s->parabolic)
        edge_slip(c, s, uc, t->xr[i], xc, x1, s->parabolic ? gq : sqrt(qx * qx + qy * qy), h->g,
                  qx, qy, *nx, *ny);
    else
        trapezoid(c, (1.0 - tc) * s->dx, xc, x1, s->y, qx, qy, *nx, *ny);
}

/* Slip throughout cell i: the bound's integral along the mean direction; (nx, ny) the new
 * point's traction. At the trailing edge g = 0: the new traction is 0, qq = 0, and the
 * integral is the leading end's (the same bits without the new direction). */
static inline void cell_slip(const wrc_fastsim2_tables *t, const row_state *s, row_walk *w,
                             int i, double x0, double x1, const cell_cand *h, cell_sum *c,
                             double *nx, double *ny)
{
    const double u0x = w->ux, u0y = w->uy, g = h->g;
    double fx, fy;
    if (i == t->grid_x) {
        const double gi = s->ay * t->colw[i - 1];
        fx = gi * w->px; /* g0 u0: the slipping point's traction, that product itself */
        fy = gi * w->py;
        *nx = *ny = w->ux = w->uy = 0.0;
    } else {
        slip_point(w->px, w->py, h->hx, h->hy, g, s->inv_k * t->inv_col[i], &w->ux, &w->uy);
        *nx = g * w->ux;
        *ny = g * w->uy;
        /* the mean direction, weighted by the bound at the ends (the cell's centroid of g
         * lies towards the larger end): v = (g0 u0 + g1 u1)/(g0 + g1) has the length
         * sqrt(1 - qq), qq = g0 g1 |u0 - u1|^2/(g0 + g1)^2, inverted to O(qq^2) */
        const double ddx = u0x - w->ux, ddy = u0y - w->uy, inv = s->inv_k * t->inv_pair[i - 1];
        const double qq = w->g * g * (ddx * ddx + ddy * ddy) * inv * inv;
        /* k rowf ay colint / (g0 + g) = ay colint / (col0 + col) */
        const double gi = s->ay * t->colw[i - 1] * (1.0 + qq * (0.5 + 0.375 * qq));
        fx = gi * (w->g * u0x + g * w->ux);
        fy = gi * (w->g * u0y + g * w->uy);
    }
    c->fx += fx;
    c->fy += fy;
    c->mz += 0.5 * (x0 + x1) * fy - s->y * fx;
}

/* Cell i of the row (points i-1 -> i): the new point's traction, the cell's integral. */
static inline int cell_step(const wrc_fastsim2_tables *t, const row_state *s, row_walk *w, int i,
                            double x0, double x1, double dpy, cell_sum *c)
{
    cell_cand h;
    h.dpx = -s->dx * s->cx; /* exact: the slip c is linear in x */
    h.dpy = dpy;
    h.hx = w->px + h.dpx;
    h.hy = w->py + dpy;
    h.g = s->kr * t->col[i];
    const int slips = h.hx * h.hx + h.hy * h.hy > s->kr2 * t->col2[i];
    double nx = h.hx, ny = h.hy;
    if (slips && !w->slipping) {
        if (w->fresh)
            adhesion_sums(s, x0, c);
        w->fresh = 0;
        cell_enter(t, s, w, i, x0, x1, &h, c, &nx, &ny);
    } else if (slips) {
        cell_slip(t, s, w, i, x0, x1, &h, c, &nx, &ny);
    } else if (!w->fresh) { /* the trapezoid, and in adhesion its correction: p_y is quadratic in x
              * (p_y'' = phi/L3 = cs), the rule's error -dx^3/12 f'' taken off for p_y and
              * x p_y (f'' = 2 p_y' + x p_y'' = 2 c_y + x cs at the cell's middle xm) */
        const double sx = w->px + nx, sy = w->py + ny;
        c->fx += s->hdx * sx;
        c->fy += s->hdx * sy;
        c->mz += s->hdx * ((x0 * w->py + x1 * ny) - s->y * sx);
        if (!w->slipping) {
            c->fy -= s->k3cs;
            c->mz -= s->ca + s->cb * (x0 + x1);
        }
        c->adhered += w->slipping ? 0.5 * s->dx : s->dx;
    }
    w->px = nx;
    w->py = ny;
    w->g = h.g;
    w->slipping = slips;
    return slips;
}

/* Without friction (f = 0) the bound is 0: no traction, and a point slips where its rigid
 * slip is not zero (the steps of a row would divide by the bound). */
static inline void frictionless_row(const wrc_fastsim2_tables *t, const row_state *s, double width,
                             wrc_row_sum *out, double *px_out, double *py_out,
                             unsigned char *slip_out)
{
    for (int i = 1; i <= t->grid_x; i++) {
        const double x = s->ay * t->xr[i];
        if (px_out)
            px_out[i - 1] = 0.0;
        if (py_out)
            py_out[i - 1] = 0.0;
        if (slip_out)
            slip_out[i - 1] = (unsigned char)(s->cx != 0.0 || s->cy0 + s->cs * x != 0.0);
    }
    const int adheres = s->cx == 0.0 && s->cy0 == 0.0 && s->cs == 0.0;
    out->fx = out->fy = out->mz = 0.0;
    out->area = 2.0 * s->ay * width;
    out->adhered_area = adheres ? out->area : 0.0;
}

#endif
