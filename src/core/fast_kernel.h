/* SPDX-License-Identifier: Apache-2.0 */
/* The fast FASTSIM kernel: rows in SIMD lanes. Include after simd.h with REAL (double or
 * float), SQRT (sqrt or sqrtf), UNROLL (vectors in flight) and NAME defined; compiled once
 * per instruction set (src/core/fast_*.c) and chosen at run time from the CPU's features.
 *
 * The algebra is the reference kernel's (fastsim_kernel.h), rearranged so that the loop
 * over a row's cells holds no division and no square root but for slipping cells:
 * - the traction points x_j = a(y) xr_j, with xr_j = (m0 - 2 (j + 1)) / m0 shared by
 *   every row, so xr, xr + 1/m0 (the cell centres) and the bound's column factor come
 *   from tables made once per handle, as do the rows' y/b and a(y)/a;
 * - the bound factorises, f p_z = [scale sqrt(1 - yb^2)] [sqrt(1 - xr^2)] (elliptic) or
 *   [scale (1 - yb^2)] [1 - xr^2] (parabolic): a row factor times a column factor;
 * - the slip test compares squared magnitudes, so an adhering cell needs no sqrt, and
 *   when no lane of the group slips the sqrt and the division are skipped altogether;
 * - the spin moment is summed as a(y) sum(xr p_y) - y sum(p_x).
 * A first pass writes each row's constants into lane arrays (vectorised along the rows
 * of a contact); the second walks the cells with one row per lane. Lanes share nothing,
 * so a row's result does not depend on which lanes or threads its neighbours got. A call
 * of one contact whose rows fit in 3 vectors skips the lane arrays (ONE_FN, fast_one.h):
 * the same operations lane by lane, so the same bits. */

#include <string.h>

/* fast_one.h's short loops over its vectors unrolled whatever their bodies' size, so
 * that its arrays of vectors stay in registers */
#if defined(__clang__)
#define WRC_UNROLLED _Pragma("clang loop unroll(full)")
#elif defined(__GNUC__)
#define WRC_UNROLLED _Pragma("GCC unroll 4")
#else
#define WRC_UNROLLED
#endif
#define WRC_CAT_(a, b) a##b
#define WRC_CAT(a, b) WRC_CAT_(a, b)
#define GROUP_FN WRC_CAT(NAME, _group)
#define SUMS_FN WRC_CAT(NAME, _group_sums)
#define ROWS_FN WRC_CAT(NAME, _row_constants)
#define SLIP_FN WRC_CAT(NAME, _slip_k)
#define ONE_FN WRC_CAT(NAME, _one)
/* the diagnostic build's count: the lanes a vector's VRATIO_SQRT divided */
#ifdef VHALF_LO
#define WRC_DIVIDED_LANES(bits) \
    (((((bits) & VHALF_LO) != 0) + (((bits) & ~VHALF_LO) != 0)) * (VW / 2))
#else
#define WRC_DIVIDED_LANES(bits) VW
#endif
#if defined(WRC_SIMD_FLOAT)
#define LANE_TABLES(t) (&(t)->lanes_float)
#else
#define LANE_TABLES(t) (&(t)->lanes_double)
#endif

typedef struct {
    REAL *dxcx, *dxcy, *dxcsay, *rb, *ay, *y, *dA;
    REAL m0, two_inv_m0; /* grid_x and 2 / grid_x (the tables'), once a call, not once a group */
} WRC_CAT(NAME, _lanes);

/* A group's rows' sums, formed in vectors from its accumulators: to the chunk's quads
 * (fx, fy, mz, adhered area a row) and areas, or (quads NULL) row by row to rows[l0...]
 * (rows is NULL with quads: it is offset only when written to). */
static inline __attribute__((always_inline)) void
SUMS_FN(const WRC_CAT(NAME, _lanes) * L, size_t l0, int live, int U, const V *sfx,
        const V *sfy, const V *sfy2, const V *nslip, wrc_row_sum *rows, REAL *quads, REAL *area)
{
    enum { MAXL = VW * UNROLL };
    REAL o[5][MAXL];
    const V m0v = VSET1(L->m0), two_inv_m0 = VSET1(L->two_inv_m0);
    for (int u = 0; u < U; u++) {
        size_t l = l0 + (size_t)(u * VW);
        V dA = VLOADU(L->dA + l);
        V fx = VMUL(sfx[u], dA), fy = VMUL(sfy[u], dA);
        V sxp = VSUB(VMUL(two_inv_m0, sfy2[u]), sfy[u]); /* sum of xr_j p_y,j */
        V mz = VMUL(VSUB(VMUL(VLOADU(L->ay + l), sxp), VMUL(VLOADU(L->y + l), sfx[u])), dA);
        V adhered = VMUL(VSUB(m0v, nslip[u]), dA);
        if (quads) {
            VSTORE_QUADS(quads + 4 * l, fx, fy, mz, adhered);
            VSTOREU(area + l, VMUL(m0v, dA));
            continue;
        }
        VSTOREU(o[0] + u * VW, fx);
        VSTOREU(o[1] + u * VW, fy);
        VSTOREU(o[2] + u * VW, mz);
        VSTOREU(o[3] + u * VW, adhered);
        VSTOREU(o[4] + u * VW, VMUL(m0v, dA));
    }
    for (int l = 0; !quads && l < live && l < U * VW; l++) {
        wrc_row_sum *s = &rows[l0 + (size_t)l];
        s->fx = (double)o[0][l];
        s->fy = (double)o[1][l];
        s->mz = (double)o[2][l];
        s->adhered_area = (double)o[3][l];
        s->area = (double)o[4][l];
    }
}

/* k of a vector at a cell where some lane of its group slips: bnd / |h| where the lane
 * slips, 1 where not; only vectors (AVX2: halves) with a slipping lane divide. zero_row:
 * k is also 0 where the bound is (f = 0). */
static inline __attribute__((always_inline)) V SLIP_FN(const REAL *rb, V cb, V m2, V slip,
                                                       const int zero_row)
{
    const V one = VSET1(1);
    V bnd = VMUL(VLOADU(rb), cb), k = one;
    const int bits = VANY(slip);
    if (bits) {
        k = VBLEND(one, VRATIO_SQRT(bnd, m2, bits), slip);
#ifdef WRC_COUNT_DIVIDER
        wrc__divider_lanes += WRC_DIVIDED_LANES(bits);
#endif
    }
    return zero_row ? VAND(VGT(bnd, VSET1(0)), k) : k;
}

/* One group of U vectors of rows, from lane index l0; `live` are stored. zero_row: some row
 * of the chunk has a zero bound (f = 0); a constant at each call, so that each case is
 * compiled apart. The loop over the cells is the kernel's time: per vector and cell 4
 * multiply-class and 7 add-class operations (the compare and the or among them) where no
 * lane slips (the slip test against rb^2 cb^2, so the bound itself is formed only where
 * some lane slips). A cell at which every lane slips takes its own path (no blend, no
 * mask; its count is one integer for the group, added at the end: exact). The trailing
 * edge column (pressure exactly 0) is peeled off the loop. One function, about 85 lines:
 * the cell loop and its accumulators, which must stay in registers from the first cell to
 * the last. */
static inline __attribute__((always_inline)) void
GROUP_FN(const wrc_config *cfg, const WRC_CAT(NAME, _lanes) * L, size_t l0, int live, int U,
         int zero_row, wrc_row_sum *rows, REAL *quads, REAL *area)
{
    const int m0 = cfg->grid_x, parabolic = cfg->bound == WRC_BOUND_PARABOLIC;
    const REAL *xct = LANE_TABLES(cfg->tables)->xc;
    const REAL *cbt = LANE_TABLES(cfg->tables)->cb[parabolic];
    const REAL *cb2t = LANE_TABLES(cfg->tables)->cb2[parabolic];
    V dxcx[UNROLL], dxcy[UNROLL], dxcsay[UNROLL], rb2[UNROLL];
    V px[UNROLL], py[UNROLL], sfx[UNROLL], sfy[UNROLL], sfy2[UNROLL], nslip[UNROLL];
    const V zero = VSET1(0), one = VSET1(1);
    int all_slip = 0; /* cells at which every lane of the group slips */
    for (int u = 0; u < U; u++) {
        size_t o = l0 + (size_t)(u * VW);
        V rb = VLOADU(L->rb + o);
        dxcx[u] = VLOADU(L->dxcx + o);
        dxcy[u] = VLOADU(L->dxcy + o);
        dxcsay[u] = VLOADU(L->dxcsay + o);
        rb2[u] = VMUL(rb, rb);
        px[u] = py[u] = sfx[u] = sfy[u] = sfy2[u] = nslip[u] = zero;
    }
    for (int j = 0; j < m0 - 1; j++) {
        const V xc = VSET1(xct[j]), cb2 = VSET1(cb2t[j]);
        V hx[UNROLL], hy[UNROLL], m2[UNROLL], slip[UNROLL];
        V any = zero;
        for (int u = 0; u < U; u++) {
            hx[u] = VSUB(px[u], dxcx[u]);
            hy[u] = VSUB(py[u], VFMADD(dxcsay[u], xc, dxcy[u]));
            m2[u] = VFMADD(hx[u], hx[u], VMUL(hy[u], hy[u]));
            slip[u] = VGT(m2[u], VMUL(rb2[u], cb2));
            any = VOR(any, slip[u]);
        }
        /* a row with f = 0 masks k by bnd > 0 (a slipping lane has m2 > bnd^2 >= 0, so
         * its division is by a positive number) */
        if (VANY(any) || zero_row) {
            const V cb = VSET1(cbt[j]);
            V all = slip[0];
            for (int u = 1; u < U; u++)
                all = VAND(all, slip[u]);
            if (!zero_row && VANY(all) == (1 << VW) - 1) {
                /* every lane slips: no blend, no mask, the count kept as one integer */
                for (int u = 0; u < U; u++) {
                    V bnd = VMUL(VLOADU(L->rb + l0 + (size_t)(u * VW)), cb);
                    V k = VRATIO_SQRT(bnd, m2[u], (1 << VW) - 1);
#ifdef WRC_COUNT_DIVIDER
                    wrc__divider_lanes += VW;
#endif
                    px[u] = VMUL(k, hx[u]);
                    py[u] = VMUL(k, hy[u]);
                }
                all_slip++;
            } else {
                for (int u = 0; u < U; u++) {
                    V k = SLIP_FN(L->rb + l0 + (size_t)(u * VW), cb, m2[u], slip[u], zero_row);
                    px[u] = VMUL(k, hx[u]);
                    py[u] = VMUL(k, hy[u]);
                    nslip[u] = VADD(nslip[u], VAND(slip[u], one));
                }
            }
        } else {
            for (int u = 0; u < U; u++) {
                px[u] = hx[u];
                py[u] = hy[u];
            }
        }
        for (int u = 0; u < U; u++) {
            sfx[u] = VADD(sfx[u], px[u]);
            sfy[u] = VADD(sfy[u], py[u]);
            sfy2[u] = VADD(sfy2[u], sfy[u]);
        }
    }
    for (int u = 0; u < U; u++) /* exact: small integers */
        nslip[u] = VADD(nslip[u], VSET1((REAL)all_slip));
    /* the trailing edge: no traction (adds nothing to the sums), slipping where h != 0 */
    {
        const V xc = VSET1(xct[m0 - 1]);
        for (int u = 0; u < U; u++) {
            V hx = VSUB(px[u], dxcx[u]);
            V hy = VSUB(py[u], VFMADD(dxcsay[u], xc, dxcy[u]));
            V m2 = VFMADD(hx, hx, VMUL(hy, hy));
            nslip[u] = VADD(nslip[u], VAND(VGT(m2, zero), one));
        }
    }
    SUMS_FN(L, l0, live, U, sfx, sfy, sfy2, nslip, rows, quads, area);
}

/* the rows' sums of a call of one contact, lane by lane: fx, fy, mz, adhered area, area */
typedef REAL WRC_CAT(NAME, _one_sums)[5][3 * VW];
#define ONE_SUMS WRC_CAT(NAME, _one_sums)
typedef V VT;
/* divider lanes of a vector's VRATIO_SQRT (the diagnostic build's count) */
#define V_DIVIDED(bits) WRC_DIVIDED_LANES(bits)
#define HV_DIVIDED(bits) HVW
#define OPFX V
#define OSFX _v
#include "fast_one.h"
#if HVW < VW
#define OPFX HV
#define OSFX _hv
#include "fast_one.h"
#endif

/* The rows' areas of a call of one contact to o[4]: nv full vectors, then the half one */
static inline __attribute__((always_inline)) void
WRC_CAT(NAME, _one_areas)(const wrc_config *cfg, const wrc_prepared *p, int nv, int half,
                          ONE_SUMS o)
{
    WRC_CAT(NAME, _one_area_v)(cfg, p, 0, nv, o);
#if HVW < VW
    if (half)
        WRC_CAT(NAME, _one_area_hv)(cfg, p, nv * VW, 1, o);
#else
    (void)half;
#endif
}

/* A call of one contact whose rows fit in U <= 3 vectors (no row with f = 0): the first
 * one or two full vectors as one group, the third (as a vector of half the width where
 * its rows fit in one, `half`) as a group of its own, with pass 1 in registers, no lane
 * arrays and no padding copies, the rows' sums in row order straight to the result, as
 * wrc__finish_rows() sums them (the areas m0 dA first where that measured faster:
 * below). The third group's cells run first, then the first
 * group's, and only then each group's trailing edge and sums (O_FINISH): the third's
 * divisions at its slipping cells (the last cells, mostly) overlap the first group's
 * cells. On Zen 1, against each vector a group of its own (the order before): within 2 %
 * with one contact repeated, 4 to 10 % faster when the contact changes from call to call
 * (its slip branches are then not learnt, and this has one group fewer: 10x10 and 12x12
 * double, 20x20 float; docs/kernels.md). (All 3 vectors in one cell loop, their
 * constants reloaded from memory at each cell so that px, py and the sums fit in the 16
 * registers, measured 2.5 % slower in double on Zen 1: a 256-bit load is two there.) */
static inline __attribute__((always_inline)) void
ONE_FN(const wrc_config *cfg, const wrc_prepared *p, wrc_result *out, const int U,
       const int half)
{
    const REAL *sqt = LANE_TABLES(cfg->tables)->sq; /* a(y) / a > 0; 0 in the padding */
    const int full = (1 << VW) - 1, nv = half ? U - 1 : U; /* vectors of the full width */
    /* the lanes of the last full-width vector that hold rows */
    const int last = half ? full : VANY(VGT(VLOADU(sqt + (U - 1) * VW), VSET1(0)));
    const int first = nv < 3 ? nv : 2; /* the first group's vectors */
    ONE_SUMS o;
    WRC_CAT(NAME, _one_state_v) st[2];
#if HVW < VW
    WRC_CAT(NAME, _one_state_hv) lone_half;
#endif
    /* the rows the vectors hold (no more than they write: a bound the compiler sees) */
    const int lanes = nv * VW + (half ? HVW : 0);
    const int n0 = cfg->grid_y < lanes ? cfg->grid_y : lanes;
    /* with 2 or 3 full AVX2 vectors, the areas first: their row-order sum then runs
     * beside the cells, not after them (measured on Zen 1: 5 % faster at double 10x10,
     * 2 to 3 % at double 12x12 and float 20x20; slower with 1 vector, float 10x10 by 5 %,
     * and with SSE2's 3 vectors, generic float 10x10 by 3 %) */
    const int area_first = nv > 1 && HVW < VW;
    REAL area = 0;
    if (area_first) {
        WRC_CAT(NAME, _one_areas)(cfg, p, nv, half, o);
        for (int r = 0; r < n0; r++)
            area += o[4][r];
    }
    if (nv == 3)
        WRC_CAT(NAME, _one_group_v)(cfg, p, 2 * VW, 1, last, &st[1]);
#if HVW < VW
    if (half)
        WRC_CAT(NAME, _one_group_hv)(cfg, p, nv * VW, 1,
                                     HVANY(HVGT(HVLOADU(sqt + nv * VW), HVSET1(0))),
                                     &lone_half);
#endif
    WRC_CAT(NAME, _one_group_v)(cfg, p, 0, first, nv == first ? last : full, &st[0]);
    if (nv == 3)
        WRC_CAT(NAME, _one_finish_v)(cfg, p, 2 * VW, 1, &st[1], o);
#if HVW < VW
    if (half)
        WRC_CAT(NAME, _one_finish_hv)(cfg, p, nv * VW, 1, &lone_half, o);
#endif
    WRC_CAT(NAME, _one_finish_v)(cfg, p, 0, first, &st[0], o);
    if (!area_first)
        WRC_CAT(NAME, _one_areas)(cfg, p, nv, half, o);
    REAL fx = 0, fy = 0, mz = 0, adhered = 0;
    for (int r = 0; r < n0; r++) {
        fx += o[0][r];
        fy += o[1][r];
        mz += o[2][r];
        adhered += o[3][r];
        if (!area_first)
            area += o[4][r];
    }
    wrc__set_result(out, p, (double)fx, (double)fy, (double)mz,
                    area > 0 ? (double)(adhered / area) : 0.0);
}

/* ONE_FN for 1, 2 and 3 vectors (3h: the third at half the width), each a function of
 * its own (its registers allocated apart from the general path's) */
#define ONE_INSTANCE(name, u, half)                                                      \
    static __attribute__((noinline)) void WRC_CAT(NAME, name)(                            \
        const wrc_config *cfg, const wrc_prepared *p, wrc_result *out)                    \
    {                                                                                    \
        ONE_FN(cfg, p, out, u, half);                                                    \
    }
ONE_INSTANCE(_one1, 1, 0)
ONE_INSTANCE(_one2, 2, 0)
ONE_INSTANCE(_one3, 3, 0)
#if HVW < VW
ONE_INSTANCE(_one2h, 2, 1)
ONE_INSTANCE(_one3h, 3, 1)
#endif
#undef ONE_INSTANCE

/* Pass 1's rows r0..r1-1 of contact p into lanes o + r, in vectors of P##T (V or HV:
 * the full width or half of it), the same operations lane by lane either way. */
#define PASS1_ROWS(P, p, r0, r1, o)                                                      \
    do {                                                                                 \
        const P##T a_ = P##SET1((REAL)(p)->a), b_ = P##SET1((REAL)(p)->b);                  \
        const P##T cx_ = P##SET1((REAL)(p)->cx), cy_ = P##SET1((REAL)(p)->cy);              \
        const P##T cs_ = P##SET1((REAL)(p)->cs), scale_ = P##SET1((REAL)(p)->traction_scale); \
        const P##T bdy_ = P##SET1((REAL)(p)->b * two_inv_n0), tim_ = P##SET1(two_inv_m0);  \
        for (size_t r = (r0); r < (r1); r += P##W) {                                     \
            P##T y = P##MUL(b_, P##LOADU(ybt + r)), ay = P##MUL(a_, P##LOADU(sqt + r));      \
            P##T dx = P##MUL(ay, tim_);                                                  \
            P##STOREU(dxcx + ((o) + r), P##MUL(dx, P##SUB(cx_, P##MUL(cs_, y))));            \
            P##STOREU(dxcy + ((o) + r), P##MUL(dx, cy_));                                  \
            P##STOREU(dxcsay + ((o) + r), P##MUL(P##MUL(dx, cs_), ay));                      \
            P##STOREU(rb + ((o) + r), P##MUL(scale_, P##LOADU(rowbt + r)));                  \
            P##STOREU(ayl + ((o) + r), ay);                                              \
            P##STOREU(yl + ((o) + r), y);                                                \
            P##STOREU(dA + ((o) + r), P##MUL(dx, bdy_));                                   \
        }                                                                                \
    } while (0)
/* Pass 1: the rows' constants of rows first..end-1 into the lane arrays, contact by
 * contact, a vector of rows at a time from the handle's row tables: of VW rows, or of
 * HVW where a contact's rows then fill the vectors better (10 rows: 5 vectors of 2
 * doubles, 3 of 4 floats, not 3 of 4 and 2 of 8, whose stores past the rows are wasted).
 * A contact's last vector may write up to VW - 1 lanes past its rows: the next
 * contact's, which overwrites them, or the padding after the last. Returns 1 if some
 * contact has a zero bound (f = 0). */
static int ROWS_FN(const wrc_config *cfg, const wrc_prepared *prep, size_t first, size_t end,
                   const WRC_CAT(NAME, _lanes) * L)
{
    const size_t n0 = (size_t)cfg->grid_y;
    const REAL *ybt = LANE_TABLES(cfg->tables)->yb, *sqt = LANE_TABLES(cfg->tables)->sq;
    const REAL *rowbt = LANE_TABLES(cfg->tables)->rowb[cfg->bound == WRC_BOUND_PARABOLIC];
    const REAL two_inv_m0 = L->two_inv_m0, two_inv_n0 = LANE_TABLES(cfg->tables)->two_inv_n0;
    /* lanes written for a whole contact: ceil(n0 / width) width */
    const size_t wide = VW, narrow = HVW;
    const int half = (n0 + narrow - 1) / narrow * narrow < (n0 + wide - 1) / wide * wide;
    int zero_row = 0;
    /* the arrays in locals: the stores cannot then be taken to change L's pointers */
    REAL *restrict dxcx = L->dxcx, *restrict dxcy = L->dxcy, *restrict dxcsay = L->dxcsay;
    REAL *restrict rb = L->rb, *restrict ayl = L->ay, *restrict yl = L->y, *restrict dA = L->dA;
    /* the contact and row of `first` found once (one 64-bit division, not one a contact;
     * none for a whole chunk, which starts at row 0) */
    size_t k = first ? first / n0 : 0, r0 = first ? first % n0 : 0;
    for (size_t i = first; i < end; k++, r0 = 0) {
        const wrc_prepared *p = &prep[k];
        const size_t r1 = r0 + (end - i) < n0 ? r0 + (end - i) : n0;
        zero_row |= p->traction_scale == 0 || (REAL)p->traction_scale == 0;
        const size_t o = i - first - r0; /* wraps when r0 > first: o + r is the index */
        if (half)
            PASS1_ROWS(HV, p, r0, r1, o);
        else
            PASS1_ROWS(V, p, r0, r1, o);
        i += r1 - r0;
    }
    return zero_row;
}

/* Passes 1 and 2 over rows first..end-1: the rows' sums to `rows`, or (quads set) to
 * quads and area (see GROUP_FN). */
static inline __attribute__((always_inline)) void
WRC_CAT(NAME, _run)(const wrc_config *cfg, const wrc_prepared *prep, size_t first, size_t end,
                    wrc_row_sum *rows, REAL *S, REAL *quads, REAL *area)
{
    const size_t len = end - first, stride = len + WRC_LANE_PAD;
    WRC_CAT(NAME, _lanes) L = {S,
                               S + stride,
                               S + 2 * stride,
                               S + 3 * stride,
                               S + 4 * stride,
                               S + 5 * stride,
                               S + 6 * stride,
                               (REAL)cfg->grid_x,
                               LANE_TABLES(cfg->tables)->two_inv_m0};
    const int zero_row = ROWS_FN(cfg, prep, first, end, &L);
    /* the lanes of a last partial vector past the rows: zero (finite, h = 0 never slips,
     * no area), one vector store an array */
    const V zero = VSET1(0);
    VSTOREU(L.dxcx + len, zero);
    VSTOREU(L.dxcy + len, zero);
    VSTOREU(L.dxcsay + len, zero);
    VSTOREU(L.rb + len, zero);
    VSTOREU(L.ay + len, zero);
    VSTOREU(L.y + len, zero);
    VSTOREU(L.dA + len, zero);
    /* pass 2: full groups of UNROLL vectors, then the rest one vector at a time */
    size_t l = 0;
    if (zero_row) {
        for (; len - l >= (size_t)(VW * UNROLL); l += VW * UNROLL)
            GROUP_FN(cfg, &L, l, VW * UNROLL, UNROLL, 1, rows, quads, area);
        for (; l < len; l += VW)
            GROUP_FN(cfg, &L, l, len - l < VW ? (int)(len - l) : VW, 1, 1, rows, quads, area);
        return;
    }
    for (; len - l >= (size_t)(VW * UNROLL); l += VW * UNROLL)
        GROUP_FN(cfg, &L, l, VW * UNROLL, UNROLL, 0, rows, quads, area);
    for (; l < len; l += VW)
        GROUP_FN(cfg, &L, l, len - l < VW ? (int)(len - l) : VW, 1, 0, rows, quads, area);
}

void NAME(const wrc_config *cfg, const wrc_prepared *prep, size_t first, size_t end,
          wrc_row_sum *rows, void *scratch)
{
    WRC_CAT(NAME, _run)(cfg, prep, first, end, rows, scratch, NULL, NULL);
}

/* a contact's result from its rows' summed quad (fx, fy, mz, adhered area) and area */
#define SET_RESULT_FN(out, p, sum, total)                                                \
    wrc__set_result(out, p, (double)(sum)[0], (double)(sum)[1], (double)(sum)[2],        \
                    (total) > 0 ? (double)((sum)[3] / (total)) : 0.0)

/* Contacts 0..count-1 whole: the rows' sums stay in the scratch (quads and areas, written
 * by vector stores), and each contact's are summed in row order in REAL, the operations
 * of wrc__finish_rows() on the same values, so the bits are those of NAME() followed by
 * wrc__finish_rows() (the openmp backend's rows strategy). */
static __attribute__((noinline)) void
WRC_CAT(NAME, _contacts_lanes)(const wrc_config *cfg, const wrc_prepared *prep, size_t count,
                               wrc_result *results, void *scratch)
{
    const size_t n0 = (size_t)cfg->grid_y, len = count * n0, stride = len + WRC_LANE_PAD;
    REAL *S = scratch, *area = S + WRC_LANE_ARRAYS_ROWS * stride, *quads = area + stride;
    WRC_CAT(NAME, _run)(cfg, prep, 0, len, NULL, S, quads, area);
    /* a row's four sums as one vector (GCC's vector extension: one add a row, lane by
     * lane the IEEE additions of the scalar code); two contacts at a time, whose chains
     * of additions are independent (one contact's waits 3 cycles an addition) */
    typedef REAL quad __attribute__((vector_size(4 * sizeof(REAL))));
    size_t k = 0;
    for (; k + 1 < count; k += 2) {
        const REAL *q = quads + 4 * k * n0, *ar = area + k * n0;
        quad sum = {0, 0, 0, 0}, sum2 = {0, 0, 0, 0};
        REAL total = 0, total2 = 0;
        for (size_t r = 0; r < n0; r++) {
            quad row, row2;
            memcpy(&row, q + 4 * r, sizeof row);
            memcpy(&row2, q + 4 * (n0 + r), sizeof row2);
            sum += row;
            sum2 += row2;
            total += ar[r];
            total2 += ar[n0 + r];
        }
        SET_RESULT_FN(&results[k], &prep[k], sum, total);
        SET_RESULT_FN(&results[k + 1], &prep[k + 1], sum2, total2);
    }
    for (; k < count; k++) {
        const REAL *q = quads + 4 * k * n0, *ar = area + k * n0;
        quad sum = {0, 0, 0, 0};
        REAL total = 0;
        for (size_t r = 0; r < n0; r++) {
            quad row;
            memcpy(&row, q + 4 * r, sizeof row);
            sum += row;
            total += ar[r];
        }
        SET_RESULT_FN(&results[k], &prep[k], sum, total);
    }
}

/* Contacts 0..count-1 whole: a call of one contact whose rows fit in 3 vectors (and no
 * zero bound) by ONE_FN, the rest through the lane arrays (NAME_contacts_lanes; a
 * function of its own so that the test here leaves its code as it was). */
void WRC_CAT(NAME, _contacts)(const wrc_config *cfg, const wrc_prepared *prep, size_t count,
                              wrc_result *results, void *scratch)
{
    const size_t n0 = (size_t)cfg->grid_y, u = (n0 + VW - 1) / VW; /* vectors of rows */
    if (count != 1 || u > 3 || prep->traction_scale == 0 || (REAL)prep->traction_scale == 0) {
        WRC_CAT(NAME, _contacts_lanes)(cfg, prep, count, results, scratch);
        return;
    }
#if HVW < VW
    if (u > 1 && n0 - (u - 1) * VW <= HVW) { /* the last vector's rows fit in half of one */
        if (u == 2)
            WRC_CAT(NAME, _one2h)(cfg, prep, results);
        else
            WRC_CAT(NAME, _one3h)(cfg, prep, results);
        return;
    }
#endif
    if (u == 1)
        WRC_CAT(NAME, _one1)(cfg, prep, results);
    else if (u == 2)
        WRC_CAT(NAME, _one2)(cfg, prep, results);
    else
        WRC_CAT(NAME, _one3)(cfg, prep, results);
}

#undef ROWS_FN
#undef SET_RESULT_FN
#undef PASS1_ROWS
#undef SLIP_FN
#undef ONE_FN
#undef ONE_SUMS
#undef V_DIVIDED
#undef HV_DIVIDED
#undef WRC_UNROLLED
#undef LANE_TABLES
#undef WRC_DIVIDED_LANES
#undef GROUP_FN
#undef SUMS_FN
#undef WRC_CAT
#undef WRC_CAT_
