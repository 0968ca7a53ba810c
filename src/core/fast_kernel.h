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
 * Each lane carries one row of some contact of the chunk; lanes share nothing, so a row's
 * result does not depend on which lanes or threads its neighbours got. */

#define WRC_CAT_(a, b) a##b
#define WRC_CAT(a, b) WRC_CAT_(a, b)
#define GROUP_FN WRC_CAT(NAME, _group)

/* One group of U vectors (U VW rows), starting at row `base` of the chunk; `live` of them
 * are real, the others repeat the last and are not stored. */
static inline __attribute__((always_inline)) void
GROUP_FN(const wrc_config *cfg, const wrc_prepared *prep, size_t base, int live, int U,
         wrc_row_sum *out)
{
    enum { MAXL = VW * UNROLL };
    const int m0 = cfg->grid_x, n0 = cfg->grid_y;
    const wrc_tables *t = cfg->tables;
    const int parabolic = cfg->bound == WRC_BOUND_PARABOLIC;
    const double *cbt = t->cb[parabolic];
    const REAL inv_m0 = (REAL)1 / (REAL)m0, two_inv_n0 = (REAL)2 / (REAL)n0;
    REAL c_dxcx[MAXL], c_dxcy[MAXL], c_dxcsay[MAXL], c_rb[MAXL];
    REAL ay_l[MAXL] = {0}, y_l[MAXL] = {0}, dA_l[MAXL] = {0};
    size_t k = base / (size_t)n0;
    int r = (int)(base % (size_t)n0);
    for (int l = 0; l < U * VW; l++) {
        const wrc_prepared *p = &prep[k];
        REAL yb = (REAL)t->yb[r], sq = (REAL)t->sq[r];
        REAL y = (REAL)p->b * yb, ay = (REAL)p->a * sq;
        REAL dx = 2 * ay * inv_m0, dy = (REAL)p->b * two_inv_n0;
        c_dxcx[l] = dx * ((REAL)p->cx - (REAL)p->cs * y);
        c_dxcy[l] = dx * (REAL)p->cy;
        c_dxcsay[l] = dx * (REAL)p->cs * ay;
        c_rb[l] = (REAL)p->traction_scale * (parabolic ? (REAL)t->rs[r] : sq);
        ay_l[l] = ay;
        y_l[l] = y;
        dA_l[l] = dx * dy;
        if (l + 1 < live && ++r == n0) {
            r = 0;
            k++;
        }
    }
    V dxcx[UNROLL], dxcy[UNROLL], dxcsay[UNROLL], rb[UNROLL];
    V px[UNROLL], py[UNROLL], sfx[UNROLL], sfy[UNROLL], sxp[UNROLL], nslip[UNROLL];
    const V zero = VSET1(0), one = VSET1(1);
    for (int u = 0; u < U; u++) {
        dxcx[u] = VLOADU(c_dxcx + u * VW);
        dxcy[u] = VLOADU(c_dxcy + u * VW);
        dxcsay[u] = VLOADU(c_dxcsay + u * VW);
        rb[u] = VLOADU(c_rb + u * VW);
        px[u] = py[u] = sfx[u] = sfy[u] = sxp[u] = nslip[u] = zero;
    }
    for (int j = 0; j < m0; j++) {
        const V xr = VSET1((REAL)t->xr[j]), xc = VSET1((REAL)t->xc[j]);
        const V cb = VSET1((REAL)cbt[j]);
        V hx[UNROLL], hy[UNROLL], bnd[UNROLL], m2[UNROLL], slip[UNROLL];
        V any = zero;
        for (int u = 0; u < U; u++) {
            hx[u] = VSUB(px[u], dxcx[u]);
            hy[u] = VSUB(py[u], VFMADD(dxcsay[u], xc, dxcy[u]));
            bnd[u] = VMUL(rb[u], cb);
            m2[u] = VFMADD(hx[u], hx[u], VMUL(hy[u], hy[u]));
            slip[u] = VGT(m2[u], VMUL(bnd[u], bnd[u]));
            any = VOR(any, slip[u]);
        }
        if (VANY(any)) {
            for (int u = 0; u < U; u++) {
                V kk = VBLEND(one, VDIV(bnd[u], VSQRT(m2[u])), slip[u]);
                px[u] = VMUL(kk, hx[u]);
                py[u] = VMUL(kk, hy[u]);
                nslip[u] = VADD(nslip[u], VAND(slip[u], one));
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
            sxp[u] = VFMADD(xr, py[u], sxp[u]);
        }
    }
    REAL o_fx[MAXL] = {0}, o_fy[MAXL] = {0}, o_xp[MAXL] = {0}, o_ns[MAXL] = {0};
    for (int u = 0; u < U; u++) {
        VSTOREU(o_fx + u * VW, sfx[u]);
        VSTOREU(o_fy + u * VW, sfy[u]);
        VSTOREU(o_xp + u * VW, sxp[u]);
        VSTOREU(o_ns + u * VW, nslip[u]);
    }
    for (int l = 0; l < live; l++) {
        wrc_row_sum *s = &out[l];
        REAL dA = dA_l[l];
        s->fx = (double)(o_fx[l] * dA);
        s->fy = (double)(o_fy[l] * dA);
        s->mz = (double)((ay_l[l] * o_xp[l] - y_l[l] * o_fx[l]) * dA);
        s->adhered_area = (double)(((REAL)m0 - o_ns[l]) * dA);
        s->area = (double)((REAL)m0 * dA);
    }
}

void NAME(const wrc_config *cfg, const wrc_prepared *prep, size_t first, size_t end,
          wrc_row_sum *rows)
{
    size_t base = first;
    /* full groups of UNROLL vectors, then the rest one vector at a time */
    for (; end - base >= (size_t)(VW * UNROLL); base += VW * UNROLL)
        GROUP_FN(cfg, prep, base, VW * UNROLL, UNROLL, rows + (base - first));
    for (; base < end; base += VW) {
        int live = end - base < VW ? (int)(end - base) : VW;
        GROUP_FN(cfg, prep, base, live, 1, rows + (base - first));
    }
}

#undef GROUP_FN
#undef WRC_CAT
#undef WRC_CAT_
