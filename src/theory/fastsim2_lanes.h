/* SPDX-License-Identifier: Apache-2.0 */
/* The FASTSIM2 lanes kernel: rows in SIMD lanes, double precision. Include after simd.h
 * and fastsim2_cell.h with UNROLL (vectors of rows taken together: 1 in both builds, 2 and
 * 8 were slower on the machine measured) and NAME defined; compiled once per instruction set
 * (fastsim2_generic.c, fastsim2_avx2.c) and chosen at run time through the kernel table
 * (src/core/kernels.c).
 *
 * Each lane runs wrc__fastsim2_row's operations in the same order, with no fused
 * multiply-add (the AVX2 file is built with -ffp-contract=off), so its results are the
 * scalar row's bit for bit (tests/test_fastsim2_lanes.c checks this). A vector of rows:
 * - its set-up from the contacts' scalars broadcast and the row tables loaded whole;
 * - from the leading edge, while none of its lanes slips, only the adhering tractions and
 *   the slip test, two cells a test (the row sums of a row that has not slipped are
 *   adhesion_sums', taken where it first slips);
 * - then cell by cell the adhesion path for all lanes; where some lane slips, the
 *   slip-throughout path too; where some lane passes from adhesion into slip inside the
 *   cell, the crossing path too; the lanes blend the paths by their masks. The scalar
 *   code's branches on a lane's values are masks here, its branches on the cell (edges,
 *   bound) branches here too;
 * - the trailing cell (the bound 0 there, so every row that still has traction slips) by
 *   its own short forms, as the scalar row's;
 * - a row without friction (f = 0) is the scalar row's, computed by it. */

/* the diagnostic build (WRC_COUNT_DIVIDER): the lanes the divider works for, square roots
 * and divisions, VW a vector operation (fastsim2.h) */
#ifdef WRC_COUNT_DIVIDER
#define F2_COUNT_DIVIDER(roots, divisions) \
    (wrc__fastsim2_sqrt_lanes += (roots) * VW, wrc__fastsim2_div_lanes += (divisions) * VW)
#else
#define F2_COUNT_DIVIDER(roots, divisions) ((void)0)
#endif

#define F2_CAT_(a, b) a##b
#define F2_CAT(a, b) F2_CAT_(a, b)
#define F2_FN(x) F2_CAT(NAME, x)

#if defined(WRC_SIMD_AVX2)
#define F2_ANDNOT(a, b) _mm256_andnot_pd(a, b) /* ~a & b */
#elif defined(WRC_SIMD_SSE2)
#define F2_ANDNOT(a, b) _mm_andnot_pd(a, b)
#else
#define F2_ANDNOT(a, b) ((a) != 0 ? (REAL)0 : (b))
#endif

#if defined(WRC_SIMD_AVX2) && defined(__GNUC__)
/* The blend as one instruction: GCC 12 folds _mm256_blendv_pd into a select on the mask's
 * sign and rebuilds that sign with a compare against 0 before each blend (vpcmpgtq),
 * an instruction more a blend. The same select either way (mask ? b : a, lane by lane). */
static inline __m256d F2_FN(_blendv)(__m256d a, __m256d b, __m256d mask)
{
    __m256d r;
    __asm__("vblendvpd %3, %2, %1, %0" : "=x"(r) : "x"(a), "x"(b), "x"(mask));
    return r;
}
#undef VBLEND
#define VBLEND(a, b, mask) F2_FN(_blendv)(a, b, mask)
#endif

/* A vector of rows' constants and walks (state at the last traction point, cell sums). */
typedef struct {
    V dpx, dpy0, dpy1ay, kr, kr2, invk, ay, y, dx, cx, cy, cs;
    V kf2du2, kf2x2; /* crossing()'s k^2 rowf^2 times du^2, and times 2 */
} F2_FN(_rowc);
typedef struct {
    V px, py, g, ux, uy, slipping, fresh, fx, fy, mz, adh; /* fresh: as row_walk's */
} F2_FN(_walk);

/* A group of UNROLL vectors of rows, at the same cell: constants, walks, and per lane what
 * the row sums need. */
typedef struct {
    double ay[UNROLL][VW], width[UNROLL][VW];
    int live[UNROLL]; /* bit l: lane l has friction (else the scalar row's result, f = 0) */
    F2_FN(_rowc) K[UNROLL];
    F2_FN(_walk) W[UNROLL];
} F2_FN(_group);

/* The inputs of lanes i0 .. i0 + VW - 1 (rows of the contacts prep, grid_y each; i0 is row
 * r0 of contact k0) where a vector's rows span at most two contacts (grid_y >= VW): the
 * contacts' scalars broadcast and blended, the row tables loaded whole (they repeat their
 * rows after grid_y, so that the next contact's first rows follow). A lane past `end` is a
 * real row too (of the last contact in range), its result unused. */
static inline __attribute__((always_inline)) void
F2_FN(_inputs)(const wrc_fastsim2_tables *t, const wrc_prepared *prep, size_t k0, size_t r0,
               size_t end, V *in)
{
    static const double iota[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    const size_t n0 = (size_t)t->grid_y;
    const wrc_prepared *p0 = &prep[k0], *p1 = (k0 + 1) * n0 < end ? p0 + 1 : p0;
    in[0] = VSET1(p0->a), in[1] = VSET1(p0->b), in[2] = VSET1(p0->traction_scale);
    in[3] = VSET1(p0->cx), in[4] = VSET1(p0->cy), in[5] = VSET1(p0->cs);
    if (r0 + VW > n0) { /* the vector runs into the next contact's rows: lanes of p1 */
        const V next = VGT(VLOADU(iota), VSET1((double)(n0 - r0) - 0.5));
        in[0] = VBLEND(in[0], VSET1(p1->a), next);
        in[1] = VBLEND(in[1], VSET1(p1->b), next);
        in[2] = VBLEND(in[2], VSET1(p1->traction_scale), next);
        in[3] = VBLEND(in[3], VSET1(p1->cx), next);
        in[4] = VBLEND(in[4], VSET1(p1->cy), next);
        in[5] = VBLEND(in[5], VSET1(p1->cs), next);
    }
    in[6] = VLOADU(t->eta + r0);
    in[7] = VLOADU(t->sq + r0);
    in[8] = VLOADU(t->rowf + r0);
    in[9] = VLOADU(t->wrow + r0);
}

/* The same, lane by lane, for grids of fewer rows than lanes (padding lanes repeat the
 * last row, end - 1). */
static void F2_FN(_inputs_gathered)(const wrc_fastsim2_tables *t, const wrc_prepared *prep,
                                    size_t i0, size_t end, V *in)
{
    const size_t n0 = (size_t)t->grid_y;
    double v[10][VW];
    for (int l = 0; l < VW; l++) {
        const size_t i = i0 + (size_t)l < end ? i0 + (size_t)l : end - 1;
        const wrc_prepared *p = &prep[i / n0];
        const size_t r = i % n0;
        const double row[10] = {p->a,  p->b,      p->traction_scale, p->cx,      p->cy,
                                p->cs, t->eta[r], t->sq[r],          t->rowf[r], t->wrow[r]};
        for (int q = 0; q < 10; q++)
            v[q][l] = row[q];
    }
    for (int q = 0; q < 10; q++)
        in[q] = VLOADU(v[q]);
}

/* Lanes i0 .. i0 + VW - 1 (row r0 of contact k0): row_setup's expressions for vector u of
 * a group. */
static inline __attribute__((always_inline)) void
F2_FN(_setup)(const wrc_config *cfg, const wrc_fastsim2_tables *t, const wrc_prepared *prep,
              size_t i0, size_t k0, size_t r0, size_t end, F2_FN(_group) * G, int u)
{
    V in[10];
    if (t->grid_y >= VW)
        F2_FN(_inputs)(t, prep, k0, r0, end, in);
    else
        F2_FN(_inputs_gathered)(t, prep, i0, end, in);
    const V a = in[0], b = in[1], scale = in[2], pcx = in[3], cy = in[4], cs = in[5];
    const V eta = in[6], sq = in[7], rowf = in[8], wrow = in[9];
    const V zero = VSET1(0), one = VSET1(1), neg = VSET1(-1.0);
    F2_FN(_rowc) *K = &G->K[u];
    const V y = VMUL(b, eta), ay = VMUL(a, sq), dx = VMUL(ay, VSET1(t->two_inv_m));
    const V kk = VMUL(VMUL(scale, VSET1(cfg->pressure_sum)), VSET1(t->inv_sum));
    const V cx = VSUB(pcx, VMUL(cs, y)), kr = VMUL(kk, rowf), ndx = VMUL(neg, dx);
    /* no friction: the scalar row's result, the lane a quiet stand-in */
    const V live = VGT(kr, zero);
    G->live[u] = (int)VANY(live);
    const V k = VBLEND(one, kk, live);
    K->kr = VBLEND(one, kr, live);
    K->invk = VBLEND(one, VDIV(one, kr), live);
    F2_COUNT_DIVIDER(0, 1);
    K->dpx = VAND(live, VMUL(ndx, cx));
    K->dpy0 = VAND(live, VMUL(ndx, cy));
    K->dpy1ay = VMUL(VAND(live, VMUL(ndx, VMUL(cs, VSET1(0.5)))), ay);
    K->kr2 = VMUL(K->kr, K->kr);
    K->ay = ay, K->y = y, K->dx = dx;
    K->cx = cx, K->cy = cy, K->cs = cs;
    const V kf2 = VMUL(VMUL(VMUL(k, k), rowf), rowf);
    K->kf2du2 = VMUL(VMUL(kf2, VSET1(t->two_inv_m)), VSET1(t->two_inv_m));
    K->kf2x2 = VMUL(VSET1(2.0), kf2);
    VSTOREU(G->ay[u], ay);
    VSTOREU(G->width[u], VMUL(wrow, b));
    F2_FN(_walk) *W = &G->W[u];
    W->px = W->py = W->g = W->ux = W->uy = W->slipping = zero;
    W->fx = W->fy = W->mz = W->adh = zero;
    W->fresh = VGT(one, zero);
}

/* adhesion_sums() for every lane: the sums s (fx, fy, mz, adhered) from the leading edge to
 * x in adhesion, in closed form. */
static inline __attribute__((always_inline)) void
F2_FN(_adhesion_sums)(const F2_FN(_rowc) * K, V x, V *s)
{
    const V third = VSET1(1.0 / 3.0), half = VSET1(0.5);
    const V d = VSUB(K->ay, x), d2 = VMUL(d, d), mid = VMUL(half, VADD(K->ay, x));
    const V h2 = VMUL(VSET1(-0.5), d2), fx = VMUL(h2, K->cx);
    const V inner = VADD(VMUL(K->cy, VSUB(VMUL(half, K->ay), VMUL(d, third))),
                         VMUL(VMUL(half, K->cs), VMUL(mid, mid)));
    s[0] = fx;
    s[1] = VMUL(h2, VADD(K->cy, VMUL(K->cs, VMUL(VADD(VMUL(VSET1(2.0), K->ay), x), third))));
    s[2] = VSUB(VSUB(VSET1(0), VMUL(d2, inner)), VMUL(K->y, fx));
    s[3] = d;
}

/* Where `fresh` (no point slipped yet), the walk's sums set to the adhesion sums to x. */
static inline __attribute__((always_inline)) void
F2_FN(_settle)(const F2_FN(_rowc) * K, F2_FN(_walk) * W, V x, V fresh)
{
    V a[4];
    F2_FN(_adhesion_sums)(K, x, a);
    W->fx = VBLEND(W->fx, a[0], fresh), W->fy = VBLEND(W->fy, a[1], fresh);
    W->mz = VBLEND(W->mz, a[2], fresh), W->adh = VBLEND(W->adh, a[3], fresh);
}

/* slip_point for every lane: the unit direction (ux, uy) of the traction at a slipping
 * point, from the traction a where the step starts and the candidate v. FASTSIM's
 * direction v / |v|, slip_point's rare case, is computed only where a lane of `active`
 * needs it. */
static inline __attribute__((always_inline)) void
F2_FN(_dir)(V ax, V ay, V vx, V vy, V g, V inv_g, V active, V *ux, V *uy)
{
    const V zero = VSET1(0), one = VSET1(1);
    const V wx = VADD(ax, vx), wy = VADD(ay, vy);
    const V c = VSUB(VMUL(vx, ay), VMUL(vy, ax));
    const V ww = VADD(VMUL(wx, wx), VMUL(wy, wy));
    const V dot = VADD(VMUL(vx, wx), VMUL(vy, wy));
    const V q = VSUB(VMUL(VMUL(g, g), ww), VMUL(c, c));
    const V ok = VAND(VAND(VGT(dot, zero), VGT(g, zero)), VGT(q, zero));
    /* the other lanes' operands made harmless (no root of a negative, no 0 / 0) */
    const V tau = VSQRT(VAND(ok, q)), sc = VDIV(inv_g, VBLEND(one, ww, ok));
    F2_COUNT_DIVIDER(1, 1);
    *ux = VMUL(VADD(VMUL(c, wy), VMUL(tau, wx)), sc);
    *uy = VMUL(VSUB(VMUL(tau, wy), VMUL(c, wx)), sc);
    const V fall = F2_ANDNOT(ok, active);
    if (VANY(fall)) {
        const V vv = VADD(VMUL(vx, vx), VMUL(vy, vy));
        const V inv = VDIV(one, VSQRT(VBLEND(one, vv, fall)));
        F2_COUNT_DIVIDER(1, 1);
        *ux = VBLEND(*ux, VMUL(vx, inv), fall);
        *uy = VBLEND(*uy, VMUL(vy, inv), fall);
    }
}

/* Slip throughout the cell (cell_step's second branch) for every lane of a vector: the
 * new unit direction (nux, nuy) and the cell's integral (bfx, bfy). */
static inline __attribute__((always_inline)) void
F2_FN(_slip)(const F2_FN(_rowc) * K, const F2_FN(_walk) * W, V hx, V hy, V g, V inv_col,
             V inv_pair, V colw, V active, V *nux, V *nuy, V *bfx, V *bfy)
{
    const V one = VSET1(1);
    F2_FN(_dir)(W->px, W->py, hx, hy, g, VMUL(K->invk, inv_col), active, nux, nuy);
    const V ddx = VSUB(W->ux, *nux), ddy = VSUB(W->uy, *nuy), ip = VMUL(K->invk, inv_pair);
    const V qq = VMUL(VMUL(VMUL(VMUL(W->g, g), VADD(VMUL(ddx, ddx), VMUL(ddy, ddy))), ip), ip);
    const V series = VADD(one, VMUL(qq, VADD(VSET1(0.5), VMUL(VSET1(0.375), qq))));
    const V gi = VMUL(VMUL(K->ay, colw), series);
    *bfx = VMUL(gi, VADD(VMUL(W->g, W->ux), VMUL(g, *nux)));
    *bfy = VMUL(gi, VADD(VMUL(W->g, W->uy), VMUL(g, *nuy)));
}

/* crossing() for every lane: where in the cell (0..1) the adhering traction p0 + t d meets
 * the bound (g0 at the start, g1 at the end, u0 = xr[i-1], du = 2 / grid_x). */
static inline __attribute__((always_inline)) V
F2_FN(_crossing)(const F2_FN(_rowc) * K, int parabolic, V u0, V du, V g0, V g1, V p0x, V p0y,
                 V dx_, V dy_)
{
    const V zero = VSET1(0), one = VSET1(1), two = VSET1(2.0);
    const V C = VSUB(VADD(VMUL(p0x, p0x), VMUL(p0y, p0y)), VMUL(g0, g0));
    const V d2 = VADD(VMUL(dx_, dx_), VMUL(dy_, dy_));
    const V pd2 = VMUL(two, VADD(VMUL(p0x, dx_), VMUL(p0y, dy_)));
    V A, B;
    if (parabolic) {
        const V dg = VSUB(g1, g0);
        A = VSUB(d2, VMUL(dg, dg));
        B = VSUB(pd2, VMUL(VMUL(two, g0), dg));
    } else {
        A = VADD(d2, K->kf2du2);
        B = VSUB(pd2, VMUL(VMUL(K->kf2x2, u0), du));
    }
    const V q = VSUB(VMUL(B, B), VMUL(VMUL(VSET1(4.0), A), C));
    const V disc = VSQRT(VBLEND(zero, q, VGT(q, zero)));
    /* crossing()'s two quotients as one: numerator and denominator chosen per lane */
    const V dn = VGT(zero, B);
    const V num = VBLEND(VMUL(VSET1(-2.0), C), VADD(VSUB(zero, B), disc), dn);
    V t = VDIV(num, VBLEND(VADD(B, disc), VMUL(two, A), dn));
    F2_COUNT_DIVIDER(1, 1);
    t = VBLEND(zero, t, VGT(t, zero));
    return VBLEND(one, t, VGT(one, t));
}

/* edge_integral() for every lane: the elliptic bound's column factor integrated over the
 * last e before an edge, by its series. */
static inline __attribute__((always_inline)) V F2_FN(_edge_integral)(V e)
{
    const V tail = VADD(VSET1(1.0 / 576.0), VMUL(e, VSET1(5.0 / 11264.0)));
    const V poly = VSUB(VSET1(2.0 / 3.0),
                        VMUL(e, VADD(VSET1(0.1), VMUL(e, VADD(VSET1(1.0 / 112.0),
                                                               VMUL(e, tail))))));
    F2_COUNT_DIVIDER(1, 0);
    return VMUL(VMUL(VMUL(VSET1(1.41421356237309505), e), VSQRT(e)), poly);
}

/* edge_ratio() for every lane. */
static inline __attribute__((always_inline)) V F2_FN(_edge_ratio)(V e)
{
    const V e2 = VMUL(e, e), e4 = VMUL(e2, e2);
    const V a0 = VADD(VSET1(2.0 / 3.0), VMUL(e, VSET1(1.0 / 15.0)));
    const V a1 = VADD(VSET1(1.0 / 35.0), VMUL(e, VSET1(4.0 / 315.0)));
    const V a2 = VADD(VSET1(4.0 / 693.0), VMUL(e, VSET1(8.0 / 3003.0)));
    const V a3 = VADD(VSET1(8.0 / 6435.0), VMUL(e, VSET1(64.0 / 109395.0)));
    const V b0 = VADD(a0, VMUL(a1, e2)), b1 = VADD(a2, VMUL(a3, e2));
    return VADD(b0, VMUL(VADD(b1, VMUL(e4, VSET1(64.0 / 230945.0))), e4));
}

/* The trapezoid of a cell part of length len from (xa, pa) to (xb, pb), added to f. */
static inline __attribute__((always_inline)) void
F2_FN(_trapezoid)(V *fx, V *fy, V *mz, V len, V xa, V xb, V y, V pax, V pay, V pbx, V pby)
{
    const V hl = VMUL(VSET1(0.5), len);
    *fx = VADD(*fx, VMUL(hl, VADD(pax, pbx)));
    *fy = VADD(*fy, VMUL(hl, VADD(pay, pby)));
    *mz = VADD(*mz, VMUL(hl, VSUB(VADD(VSUB(VMUL(xa, pay), VMUL(y, pax)), VMUL(xb, pby)),
                                  VMUL(y, pbx))));
}

/* The slip part of a cell that begins to slip at (uc, xc): edge_slip() for every lane. */
static inline __attribute__((always_inline)) void
F2_FN(_edge_slip)(const F2_FN(_rowc) * K, int parabolic, double u1s, V uc, V xc, V x1, V gq,
                  V g, V qx, V qy, V px, V py, V *fx, V *fy, V *mz)
{
    const V one = VSET1(1), third = VSET1(1.0 / 3.0), u1 = VSET1(u1s), zero = VSET1(0);
    V integral;
    if (parabolic)
        integral = VSUB(VSUB(uc, VMUL(VMUL(VMUL(uc, uc), uc), third)),
                        VSUB(u1, VMUL(VMUL(VMUL(u1, u1), u1), third)));
    else if (u1s < 0.0)
        integral = VSUB(F2_FN(_edge_integral)(VADD(one, uc)), F2_FN(_edge_integral)(VADD(one, u1)));
    else
        integral = VSUB(F2_FN(_edge_integral)(VSUB(one, u1)), F2_FN(_edge_integral)(VSUB(one, uc)));
    const V gsum = VADD(gq, g), on = VGT(gsum, zero);
    const V f = VDIV(VMUL(VMUL(K->kr, K->ay), integral), VBLEND(one, gsum, on));
    F2_COUNT_DIVIDER(0, 1);
    const V efx = VMUL(f, VADD(qx, px)), efy = VMUL(f, VADD(qy, py));
    *fx = VBLEND(*fx, VADD(*fx, efx), on);
    *fy = VBLEND(*fy, VADD(*fy, efy), on);
    *mz = VBLEND(*mz, VADD(*mz, VSUB(VMUL(VMUL(VSET1(0.5), VADD(xc, x1)), efy), VMUL(K->y, efx))),
                 on);
}

/* Adhesion to slip inside cell i < grid_x (cell_enter) for every lane of a vector,
 * blended into W (already the other paths' walk) where `enter` is set; old is the walk
 * before the cell. */
static inline __attribute__((always_inline)) void
F2_FN(_enter)(const wrc_fastsim2_tables *t, const F2_FN(_rowc) * K, const F2_FN(_walk) * old,
              F2_FN(_walk) * W, int i, V enter, V x0, V x1, V dpy, V hx, V hy, V g)
{
    const int parabolic = t->bound == WRC_BOUND_PARABOLIC;
    const V one = VSET1(1);
    const V tc = F2_FN(_crossing)(K, parabolic, VSET1(t->xr[i - 1]), VSET1(t->two_inv_m), old->g, g,
                                  old->px, old->py, K->dpx, dpy);
    const V qx = VADD(old->px, VMUL(tc, K->dpx)), qy = VADD(old->py, VMUL(tc, dpy));
    const V xc = VSUB(x0, VMUL(tc, K->dx));
    V ux, uy;
    F2_FN(_dir)(qx, qy, hx, hy, g, VMUL(K->invk, VSET1(t->inv_col[i])), enter, &ux, &uy);
    const V nx = VMUL(g, ux), ny = VMUL(g, uy);
    V fx = old->fx, fy = old->fy, mz = old->mz;
    F2_FN(_trapezoid)(&fx, &fy, &mz, VMUL(tc, K->dx), x0, xc, K->y, old->px, old->py, qx, qy);
    if (i == 1 || parabolic) {
        const V uc = VSUB(VSET1(t->xr[i - 1]), VMUL(tc, VSET1(t->two_inv_m)));
        V gq; /* |q| as cell_enter takes it */
        if (parabolic) {
            gq = VADD(old->g, VMUL(tc, VSUB(g, old->g)));
        } else {
            gq = VSQRT(VADD(VMUL(qx, qx), VMUL(qy, qy)));
            F2_COUNT_DIVIDER(1, 0);
        }
        F2_FN(_edge_slip)(K, parabolic, t->xr[i], uc, xc, x1, gq, g, qx, qy, nx, ny, &fx, &fy,
                          &mz);
    } else {
        F2_FN(_trapezoid)(&fx, &fy, &mz, VMUL(VSUB(one, tc), K->dx), xc, x1, K->y, qx, qy, nx,
                          ny);
    }
    W->px = VBLEND(W->px, nx, enter), W->py = VBLEND(W->py, ny, enter);
    W->ux = VBLEND(W->ux, ux, enter), W->uy = VBLEND(W->uy, uy, enter);
    W->fx = VBLEND(W->fx, fx, enter), W->fy = VBLEND(W->fy, fy, enter);
    W->mz = VBLEND(W->mz, mz, enter);
    W->adh = VBLEND(W->adh, VADD(old->adh, VMUL(tc, K->dx)), enter);
}

/* A vector's cell: its points, y step, candidate traction h, bound g, slip mask, and the
 * walk's sums after the cell if it adheres (the adhesion path). */
typedef struct {
    V x0, x1, xs, dpy, hx, hy, g, slips, fx, fy, mz, adh;
} F2_FN(_cand);

/* The adhesion path of cell i for one vector: the trapezoid, and its correction where the
 * walk adhered. */
static inline __attribute__((always_inline)) void
F2_FN(_adhere)(const wrc_fastsim2_tables *t, const F2_FN(_rowc) * K, const F2_FN(_walk) * W,
               int i, F2_FN(_cand) * h)
{
    h->x0 = VMUL(K->ay, VSET1(t->xr[i - 1]));
    h->x1 = VMUL(K->ay, VSET1(t->xr[i]));
    h->xs = VADD(h->x0, h->x1);
    h->dpy = VADD(K->dpy0, VMUL(K->dpy1ay, VSET1(t->xs[i])));
    h->hx = VADD(W->px, K->dpx);
    h->hy = VADD(W->py, h->dpy);
    h->g = VMUL(K->kr, VSET1(t->col[i]));
    h->slips = VGT(VADD(VMUL(h->hx, h->hx), VMUL(h->hy, h->hy)), VMUL(K->kr2, VSET1(t->col2[i])));
    /* the sums are needed only where a lane adheres after a slip: a fresh lane's are
     * adhesion_sums', a slipping lane's the slip paths' */
    const V need = F2_ANDNOT(VOR(W->fresh, h->slips), VGT(VSET1(1), VSET1(0)));
    if (!VANY(need)) {
        h->fx = W->fx, h->fy = W->fy, h->mz = W->mz, h->adh = W->adh;
        return;
    }
    /* row_setup's hdx, k3cs, ca and cb, formed here only (a lane without friction never
     * adheres after a slip; its sums are the scalar row's) */
    const V hdx = VMUL(VSET1(0.5), K->dx);
    const V k3 = VMUL(VMUL(VMUL(K->dx, K->dx), K->dx), VSET1(1.0 / 12.0));
    const V k3cs = VMUL(k3, K->cs), ca = VMUL(VMUL(VSET1(2.0), k3), K->cy);
    const V cb = VMUL(VMUL(VSET1(1.5), k3), K->cs);
    const V sx = VADD(W->px, h->hx), sy = VADD(W->py, h->hy);
    h->fx = VADD(W->fx, VMUL(hdx, sx));
    const V tfy = VADD(W->fy, VMUL(hdx, sy));
    const V tmz = VADD(W->mz, VMUL(hdx, VSUB(VADD(VMUL(h->x0, W->py), VMUL(h->x1, h->hy)),
                                               VMUL(K->y, sx))));
    h->fy = VBLEND(VSUB(tfy, k3cs), tfy, W->slipping);
    h->mz = VBLEND(VSUB(tmz, VADD(ca, VMUL(cb, h->xs))), tmz, W->slipping);
    h->adh = VADD(W->adh, VBLEND(K->dx, hdx, W->slipping));
}

/* Cell i's walk where a vector's lanes adhere (the candidate and the adhesion path's sums),
 * and its slip mask. */
static inline __attribute__((always_inline)) void F2_FN(_adhered)(F2_FN(_walk) * W,
                                                                 const F2_FN(_cand) * h)
{
    W->px = h->hx, W->py = h->hy, W->g = h->g, W->slipping = h->slips;
    W->fx = h->fx, W->fy = h->fy, W->mz = h->mz, W->adh = h->adh;
}

/* Cell i's slip-throughout path (cell_slip) for a vector, blended with the adhesion path by
 * the slip mask (lanes that enter slip are set by _enter after). */
static inline __attribute__((always_inline)) void
F2_FN(_through)(const wrc_fastsim2_tables *t, const F2_FN(_rowc) * K, F2_FN(_walk) * W, int i,
                const F2_FN(_cand) * h)
{
    const V s = h->slips;
    V nux, nuy, bfx, bfy;
    F2_FN(_slip)(K, W, h->hx, h->hy, h->g, VSET1(t->inv_col[i]), VSET1(t->inv_pair[i - 1]),
                 VSET1(t->colw[i - 1]), VAND(s, W->slipping), &nux, &nuy, &bfx, &bfy);
    const V bmz = VADD(W->mz, VSUB(VMUL(VMUL(VSET1(0.5), h->xs), bfy), VMUL(K->y, bfx)));
    W->px = VBLEND(h->hx, VMUL(h->g, nux), s);
    W->py = VBLEND(h->hy, VMUL(h->g, nuy), s);
    W->ux = VBLEND(W->ux, nux, s);
    W->uy = VBLEND(W->uy, nuy, s);
    W->fx = VBLEND(h->fx, VADD(W->fx, bfx), s);
    W->fy = VBLEND(h->fy, VADD(W->fy, bfy), s);
    W->mz = VBLEND(h->mz, bmz, s);
    W->adh = VBLEND(h->adh, W->adh, s);
    W->g = h->g;
    W->slipping = s;
}

/* Cell i < grid_x (points i-1 -> i) of a vector of rows: the adhesion path for every lane;
 * where some lane slips, the slip-throughout path if some lane slips throughout, the
 * crossing path if some lane enters slip. */
static inline __attribute__((always_inline)) void
F2_FN(_cell)(const wrc_fastsim2_tables *t, const F2_FN(_rowc) * K, F2_FN(_walk) * W, int i)
{
    F2_FN(_cand) h;
    F2_FN(_adhere)(t, K, W, i, &h);
    if (!VANY(h.slips)) { /* (a fresh lane's sums are settled when it slips) */
        F2_FN(_adhered)(W, &h);
        return;
    }
    const V thru = VAND(h.slips, W->slipping), enter = F2_ANDNOT(W->slipping, h.slips);
    F2_FN(_walk) old = *W;
    W->fresh = F2_ANDNOT(h.slips, old.fresh);
    if (VANY(thru))
        F2_FN(_through)(t, K, W, i, &h);
    else
        F2_FN(_adhered)(W, &h);
    if (VANY(enter)) {
        F2_FN(_settle)(K, &old, h.x0, VAND(enter, old.fresh));
        F2_FN(_enter)(t, K, &old, W, i, enter, h.x0, h.x1, h.dpy, h.hx, h.hy, h.g);
    }
}

/* The cells of a vector from the leading edge while none of its lanes slips: only the
 * walk's tractions (its sums are adhesion_sums', taken when a lane first slips), in
 * registers; returns the first cell where some lane's candidate slips (grid_x + 1: none).
 * Most rows adhere for most cells. */
static inline __attribute__((always_inline)) int
F2_FN(_adhesion)(const wrc_fastsim2_tables *t, const F2_FN(_rowc) * K, F2_FN(_walk) * W)
{
    V px = W->px, py = W->py;
    const V dpx = K->dpx, dpy0 = K->dpy0, dpy1ay = K->dpy1ay, kr2 = K->kr2;
    int i = 1;
    /* two cells a test (one branch, half the loop's bookkeeping), then the odd one */
    for (; i < t->grid_x; i += 2) {
        const V hx = VADD(px, dpx), hy = VADD(py, VADD(dpy0, VMUL(dpy1ay, VSET1(t->xs[i]))));
        const V hx2 = VADD(hx, dpx);
        const V hy2 = VADD(hy, VADD(dpy0, VMUL(dpy1ay, VSET1(t->xs[i + 1]))));
        const V s1 = VGT(VADD(VMUL(hx, hx), VMUL(hy, hy)), VMUL(kr2, VSET1(t->col2[i])));
        const V s2 = VGT(VADD(VMUL(hx2, hx2), VMUL(hy2, hy2)), VMUL(kr2, VSET1(t->col2[i + 1])));
        if (VANY(VOR(s1, s2))) {
            if (!VANY(s1))
                px = hx, py = hy, i++;
            W->px = px, W->py = py, W->g = i > 1 ? VMUL(K->kr, VSET1(t->col[i - 1])) : W->g;
            return i;
        }
        px = hx2, py = hy2;
    }
    if (i == t->grid_x) {
        const V hx = VADD(px, dpx), hy = VADD(py, VADD(dpy0, VMUL(dpy1ay, VSET1(t->xs[i]))));
        if (!VANY(VGT(VADD(VMUL(hx, hx), VMUL(hy, hy)), VMUL(kr2, VSET1(t->col2[i])))))
            px = hx, py = hy, i++;
    }
    W->px = px, W->py = py;
    if (i > 1) /* the bound at the last point */
        W->g = VMUL(K->kr, VSET1(t->col[i - 1]));
    return i;
}

/* The trailing cell's slip-throughout lanes (cell_slip at i = grid_x): the bound's integral
 * from its leading end, g0 u0 over the cell; the sums f blended where `thru`. */
static inline __attribute__((always_inline)) void
F2_FN(_trail_through)(const wrc_fastsim2_tables *t, const F2_FN(_rowc) * K,
                      const F2_FN(_walk) * W, const F2_FN(_cand) * h, V thru, V *f)
{
    const V gi = VMUL(K->ay, VSET1(t->colw[t->grid_x - 1]));
    const V bfx = VMUL(gi, W->px), bfy = VMUL(gi, W->py); /* g0 u0, as trailing cell_slip */
    const V bmz = VADD(W->mz, VSUB(VMUL(VMUL(VSET1(0.5), h->xs), bfy), VMUL(K->y, bfx)));
    f[0] = VBLEND(f[0], VADD(W->fx, bfx), thru);
    f[1] = VBLEND(f[1], VADD(W->fy, bfy), thru);
    f[2] = VBLEND(f[2], bmz, thru);
    f[3] = VBLEND(f[3], W->adh, thru);
}

/* The trailing cell's lanes that enter slip (cell_enter at i = grid_x): the adhering part to
 * the crossing, then trailing_slip; the sums f blended where `enter`. */
static inline __attribute__((always_inline)) void
F2_FN(_trail_enter)(const wrc_fastsim2_tables *t, const F2_FN(_rowc) * K,
                    const F2_FN(_walk) * W, const F2_FN(_cand) * h, V enter, V *f)
{
    const int m = t->grid_x, parabolic = t->bound == WRC_BOUND_PARABOLIC;
    const V u0 = VSET1(t->xr[m - 1]), du = VSET1(t->two_inv_m), half = VSET1(0.5);
    const V tc = F2_FN(_crossing)(K, parabolic, u0, du, W->g, h->g, W->px, W->py, K->dpx, h->dpy);
    const V qx = VADD(W->px, VMUL(tc, K->dpx)), qy = VADD(W->py, VMUL(tc, h->dpy));
    const V xc = VSUB(h->x0, VMUL(tc, K->dx)), uc = VSUB(u0, VMUL(tc, du));
    V efx = W->fx, efy = W->fy, emz = W->mz;
    F2_FN(_trapezoid)(&efx, &efy, &emz, VMUL(tc, K->dx), h->x0, xc, K->y, W->px, W->py, qx, qy);
    V sl, on = enter; /* trailing_slip's factor, and where the slip part adds to the sums */
    if (parabolic) {
        const V third = VSET1(1.0 / 3.0), m1 = VSET1(-1.0);
        const V integral = VSUB(VSUB(uc, VMUL(VMUL(VMUL(uc, uc), uc), third)),
                                VSUB(m1, VMUL(VMUL(VMUL(m1, m1), m1), third)));
        const V gq = VADD(W->g, VMUL(tc, VSUB(h->g, W->g)));
        on = VAND(enter, VGT(gq, VSET1(0)));
        sl = VDIV(VMUL(VMUL(K->kr, K->ay), integral), VBLEND(VSET1(1.0), gq, on));
        F2_COUNT_DIVIDER(0, 1);
    } else {
        const V e = VADD(VSET1(1.0), uc);
        sl = VMUL(VMUL(K->ay, e), F2_FN(_edge_ratio)(e));
    }
    const V sfx = VMUL(sl, qx), sfy = VMUL(sl, qy);
    const V smz = VSUB(VMUL(VMUL(half, VADD(xc, h->x1)), sfy), VMUL(K->y, sfx));
    f[0] = VBLEND(VBLEND(f[0], efx, enter), VADD(efx, sfx), on);
    f[1] = VBLEND(VBLEND(f[1], efy, enter), VADD(efy, sfy), on);
    f[2] = VBLEND(VBLEND(f[2], emz, enter), VADD(emz, smz), on);
    f[3] = VBLEND(f[3], VADD(W->adh, VMUL(tc, K->dx)), enter);
}

/* The trailing cell (i = grid_x) of a vector, where the bound is 0: cell_step with
 * cell_enter's and cell_slip's trailing-edge forms (no new direction, no edge series at the
 * edge itself); a lane adheres there only if its candidate is exactly 0. Only the sums are
 * kept: the walk ends here. */
static inline __attribute__((always_inline)) void
F2_FN(_trailing)(const wrc_fastsim2_tables *t, const F2_FN(_rowc) * K, F2_FN(_walk) * W)
{
    const int m = t->grid_x;
    F2_FN(_cand) h;
    F2_FN(_adhere)(t, K, W, m, &h);
    V f[4] = {h.fx, h.fy, h.mz, h.adh};
    const V thru = VAND(h.slips, W->slipping), enter = F2_ANDNOT(W->slipping, h.slips);
    if (VANY(thru))
        F2_FN(_trail_through)(t, K, W, &h, thru, f);
    if (VANY(enter)) {
        F2_FN(_walk) old = *W;
        F2_FN(_settle)(K, &old, h.x0, VAND(enter, old.fresh));
        F2_FN(_trail_enter)(t, K, &old, &h, enter, f);
    }
    W->fx = f[0], W->fy = f[1], W->mz = f[2], W->adh = f[3];
    W->fresh = F2_ANDNOT(h.slips, W->fresh);
}

/* The rows' sums of lanes [0, count) of vector u of a group after its last cell: a whole
 * vector of rows with friction as vectors (AVX2: transposed, a row's first four sums in one
 * store), the others lane by lane. The same products either way. */
static void F2_FN(_finish)(const wrc_config *cfg, const wrc_fastsim2_tables *t,
                           const wrc_prepared *prep, size_t i0, const F2_FN(_group) * G, int u,
                           int count, wrc_row_sum *out)
{
    const F2_FN(_walk) *W = &G->W[u];
    if (count == VW && G->live[u] == (1 << VW) - 1) {
        const V width = VLOADU(G->width[u]), length = VMUL(VSET1(2.0), VLOADU(G->ay[u]));
        const V fx = VMUL(W->fx, width), fy = VMUL(W->fy, width), mz = VMUL(W->mz, width);
        const V adh = VMUL(VBLEND(length, W->adh, VGT(length, W->adh)), width);
        double area[VW];
        VSTOREU(area, VMUL(length, width));
#if defined(WRC_SIMD_AVX2) && VW == 4
        const __m256d ab0 = _mm256_unpacklo_pd(fx, fy), ab1 = _mm256_unpackhi_pd(fx, fy);
        const __m256d cd0 = _mm256_unpacklo_pd(mz, adh), cd1 = _mm256_unpackhi_pd(mz, adh);
        _mm256_storeu_pd(&out[0].fx, _mm256_permute2f128_pd(ab0, cd0, 0x20));
        _mm256_storeu_pd(&out[1].fx, _mm256_permute2f128_pd(ab1, cd1, 0x20));
        _mm256_storeu_pd(&out[2].fx, _mm256_permute2f128_pd(ab0, cd0, 0x31));
        _mm256_storeu_pd(&out[3].fx, _mm256_permute2f128_pd(ab1, cd1, 0x31));
        for (int l = 0; l < VW; l++)
            out[l].area = area[l];
#else
        double o[4][VW];
        VSTOREU(o[0], fx);
        VSTOREU(o[1], fy);
        VSTOREU(o[2], mz);
        VSTOREU(o[3], adh);
        for (int l = 0; l < VW; l++) {
            out[l].fx = o[0][l];
            out[l].fy = o[1][l];
            out[l].mz = o[2][l];
            out[l].adhered_area = o[3][l];
            out[l].area = area[l];
        }
#endif
        return;
    }
    double fx[VW], fy[VW], mz[VW], adh[VW];
    VSTOREU(fx, W->fx);
    VSTOREU(fy, W->fy);
    VSTOREU(mz, W->mz);
    VSTOREU(adh, W->adh);
    const size_t n0 = (size_t)t->grid_y;
    for (int l = 0; l < count; l++) {
        const size_t i = i0 + (size_t)l;
        if (!(G->live[u] >> l & 1)) {
            wrc__fastsim2_row(cfg, t, &prep[i / n0], (int)(i % n0), &out[l], NULL, NULL, NULL);
            continue;
        }
        const double width = G->width[u][l], length = 2.0 * G->ay[u][l];
        out[l].fx = fx[l] * width;
        out[l].fy = fy[l] * width;
        out[l].mz = mz[l] * width;
        out[l].adhered_area = (adh[l] < length ? adh[l] : length) * width;
        out[l].area = length * width;
    }
}

/* Rows [first, end) of the contacts prep (grid_y rows each, row i of contact i / grid_y),
 * their sums in rows[0, end - first): wrc__fastsim2_row's, bit for bit. A group's vectors
 * past `end` repeat its first vector, their sums unused. */
void NAME(const wrc_config *cfg, const wrc_fastsim2_tables *t, const wrc_prepared *prep,
          size_t first, size_t end, wrc_row_sum *rows)
{
    const int m = t->grid_x;
    const size_t n0 = (size_t)t->grid_y;
    size_t kv = first / n0, rv = first % n0; /* the contact and row of the next vector */
    for (size_t i0 = first; i0 < end; i0 += (size_t)(UNROLL * VW)) {
        F2_FN(_group) G;
        for (int u = 0; u < UNROLL; u++) {
            const size_t v0 = i0 + (size_t)(u * VW);
            if (v0 < end) {
                F2_FN(_setup)(cfg, t, prep, v0, kv, rv, end, &G, u);
                for (rv += VW; rv >= n0; rv -= n0) /* no division a vector */
                    kv++;
            } else {
                G.K[u] = G.K[0];
                G.W[u] = G.W[0];
            }
        }
        /* each vector's adhesion prefix, then the vectors' remaining cells side by side
         * (independent chains of roots and divisions; with UNROLL 1, one vector's) */
        int start[UNROLL], lo = m + 1;
        for (int u = 0; u < UNROLL; u++) {
            start[u] = i0 + (size_t)(u * VW) < end ? F2_FN(_adhesion)(t, &G.K[u], &G.W[u]) : m + 1;
            lo = start[u] < lo ? start[u] : lo;
        }
        for (int i = lo; i < m; i++)
            for (int u = 0; u < UNROLL; u++)
                if (i >= start[u])
                    F2_FN(_cell)(t, &G.K[u], &G.W[u], i);
        for (int u = 0; u < UNROLL && i0 + (size_t)(u * VW) < end; u++) {
            if (start[u] <= m)
                F2_FN(_trailing)(t, &G.K[u], &G.W[u]);
            if (VANY(G.W[u].fresh)) /* rows that never slipped (pure rolling) */
                F2_FN(_settle)(&G.K[u], &G.W[u], VMUL(G.K[u].ay, VSET1(t->xr[m])), G.W[u].fresh);
        }
        for (int u = 0; u < UNROLL; u++) {
            const size_t v0 = i0 + (size_t)(u * VW);
            if (v0 < end) {
                const size_t count = end - v0 < (size_t)VW ? end - v0 : (size_t)VW;
                F2_FN(_finish)(cfg, t, prep, v0, &G, u, (int)count, rows + (v0 - first));
            }
        }
    }
}

#undef F2_COUNT_DIVIDER
#undef F2_ANDNOT
#undef F2_FN
#undef F2_CAT
#undef F2_CAT_
