/* SPDX-License-Identifier: Apache-2.0 */
/* A call of one contact's groups of rows (fast_kernel.h's ONE_FN), at one vector width:
 * included by fast_kernel.h with OPFX V (the full width) or HV (half of it, simd.h) and
 * OSFX, the suffix of the names it defines; undefines both. */
#define OP(x) WRC_CAT(OPFX, x)
#define OT WRC_CAT(OPFX, T)
#define OW OP(W)
#define O_VEC WRC_CAT(NAME, WRC_CAT(_one_vec, OSFX))
#define O_ROWS WRC_CAT(NAME, WRC_CAT(_one_rows, OSFX))
#define O_SUMS WRC_CAT(NAME, WRC_CAT(_one_sums, OSFX))
#define O_AREA WRC_CAT(NAME, WRC_CAT(_one_area, OSFX))
#define O_SLIP WRC_CAT(NAME, WRC_CAT(_one_slip, OSFX))
#define O_GROUP WRC_CAT(NAME, WRC_CAT(_one_group, OSFX))
#define O_STATE WRC_CAT(NAME, WRC_CAT(_one_state, OSFX))
#define O_FINISH WRC_CAT(NAME, WRC_CAT(_one_finish, OSFX))

/* A vector of one contact's rows: its constants, Sum S_j and slip count. */
typedef struct {
    OT dxcx, dxcy, dxcsay, rb, rb2, sfy2, nslip;
} O_VEC;

/* A group's state after its cells, for O_FINISH: its vectors, p, the sums S_j, and the
 * cells at which every row slipped. */
typedef struct {
    O_VEC m[2];
    OT px[2], py[2], sfx[2], sfy[2];
    int all_slip;
} O_STATE;

/* Pass 1 for U vectors of contact p's rows from row r0, lane by lane the operations of
 * PASS1_ROWS (the lanes past the rows read the tables' zero padding: h = 0, no slip). */
static inline __attribute__((always_inline)) void
O_ROWS(const wrc_config *cfg, const wrc_prepared *p, int r0, int U, O_VEC *m)
{
    const int parabolic = cfg->bound == WRC_BOUND_PARABOLIC;
    const REAL *ybt = LANE_TABLES(cfg->tables)->yb, *sqt = LANE_TABLES(cfg->tables)->sq;
    const REAL *rowbt = LANE_TABLES(cfg->tables)->rowb[parabolic];
    const OT a = OP(SET1)((REAL)p->a), b = OP(SET1)((REAL)p->b), cx = OP(SET1)((REAL)p->cx);
    const OT cy = OP(SET1)((REAL)p->cy), cs = OP(SET1)((REAL)p->cs);
    const OT scale = OP(SET1)((REAL)p->traction_scale);
    const OT tim = OP(SET1)(LANE_TABLES(cfg->tables)->two_inv_m0);
    WRC_UNROLLED
    for (int u = 0; u < U; u++) {
        const int r = r0 + u * OW;
        OT y = OP(MUL)(b, OP(LOADU)(ybt + r)), ay = OP(MUL)(a, OP(LOADU)(sqt + r));
        OT dx = OP(MUL)(ay, tim), rb = OP(MUL)(scale, OP(LOADU)(rowbt + r));
        m[u].dxcx = OP(MUL)(dx, OP(SUB)(cx, OP(MUL)(cs, y)));
        m[u].dxcy = OP(MUL)(dx, cy);
        m[u].dxcsay = OP(MUL)(OP(MUL)(dx, cs), ay);
        m[u].rb = rb;
        m[u].rb2 = OP(MUL)(rb, rb);
        m[u].sfy2 = m[u].nslip = OP(SET1)(0);
    }
}

/* The rows' sums of O_GROUP's vectors to o[0..3] (the forces, the moment, the adhered
 * area; O_AREA writes the area, o[4]), the operations of SUMS_FN (y, a(y) and dA formed
 * again as pass 1 forms them). */
static inline __attribute__((always_inline)) void
O_SUMS(const wrc_config *cfg, const wrc_prepared *p, int r0, int U, const OT *sfx,
       const OT *sfy, const O_VEC *m, int all_slip, ONE_SUMS o)
{
    const REAL *ybt = LANE_TABLES(cfg->tables)->yb, *sqt = LANE_TABLES(cfg->tables)->sq;
    const REAL two_inv_m0 = LANE_TABLES(cfg->tables)->two_inv_m0;
    const OT a = OP(SET1)((REAL)p->a), b = OP(SET1)((REAL)p->b), tim = OP(SET1)(two_inv_m0);
    const OT bdy = OP(SET1)((REAL)p->b * LANE_TABLES(cfg->tables)->two_inv_n0);
    const OT m0v = OP(SET1)((REAL)cfg->grid_x);
    WRC_UNROLLED
    for (int u = 0; u < U; u++) {
        const int r = r0 + u * OW;
        OT y = OP(MUL)(b, OP(LOADU)(ybt + r)), ay = OP(MUL)(a, OP(LOADU)(sqt + r));
        OT dA = OP(MUL)(OP(MUL)(ay, tim), bdy);
        OT nslip = OP(ADD)(m[u].nslip, OP(SET1)((REAL)all_slip)); /* exact: small integers */
        OT sxp = OP(SUB)(OP(MUL)(OP(SET1)(two_inv_m0), m[u].sfy2), sfy[u]); /* sum of xr_j p_y,j */
        OP(STOREU)(o[0] + r, OP(MUL)(sfx[u], dA));
        OP(STOREU)(o[1] + r, OP(MUL)(sfy[u], dA));
        OP(STOREU)(o[2] + r, OP(MUL)(OP(SUB)(OP(MUL)(ay, sxp), OP(MUL)(y, sfx[u])), dA));
        OP(STOREU)(o[3] + r, OP(MUL)(OP(SUB)(m0v, nslip), dA));
    }
}

/* The rows' areas m0 dA of U vectors from row r0 to o[4], formed as O_SUMS forms dA: they
 * need only pass 1's tables, so ONE_FN sums them before the cells. */
static inline __attribute__((always_inline)) void
O_AREA(const wrc_config *cfg, const wrc_prepared *p, int r0, int U, ONE_SUMS o)
{
    const REAL *sqt = LANE_TABLES(cfg->tables)->sq;
    const OT a = OP(SET1)((REAL)p->a), tim = OP(SET1)(LANE_TABLES(cfg->tables)->two_inv_m0);
    const OT bdy = OP(SET1)((REAL)p->b * LANE_TABLES(cfg->tables)->two_inv_n0);
    const OT m0v = OP(SET1)((REAL)cfg->grid_x);
    WRC_UNROLLED
    for (int u = 0; u < U; u++) {
        const int r = r0 + u * OW;
        OT dA = OP(MUL)(OP(MUL)(OP(MUL)(a, OP(LOADU)(sqt + r)), tim), bdy);
        OP(STOREU)(o[4] + r, OP(MUL)(m0v, dA));
    }
}

/* k of a vector at a cell where some lane of its group slips: bnd / |h| where the lane
 * slips, 1 where not (SLIP_FN's operations for a row with f > 0). */
static inline __attribute__((always_inline)) OT O_SLIP(OT rb, OT cb, OT m2, OT slip)
{
    const OT one = OP(SET1)(1);
    OT bnd = OP(MUL)(rb, cb), k = one;
    const int bits = OP(ANY)(slip);
    if (bits) {
        k = OP(BLEND)(one, OP(RATIO_SQRT)(bnd, m2, bits), slip);
#ifdef WRC_COUNT_DIVIDER
        wrc__divider_lanes += OP(_DIVIDED)(bits);
#endif
    }
    return k;
}

/* U vectors (U <= 2, a constant at each call) from row r0 of a call of one contact with
 * no row of f = 0, in one cell loop: pass 1 without the lane arrays, the state after the
 * cells to st (O_FINISH then adds the trailing edge and forms the rows' sums). Lane by
 * lane the operations of GROUP_FN, so the bits are the general path's. `last`:
 * the lanes of the last vector that hold rows (its lanes past them never slip; its k
 * there is left unspecified, never summed). One function of about 85 lines, as GROUP_FN:
 * the cell loop and its accumulators, which must stay in registers from the first cell
 * to the last. */
static inline __attribute__((always_inline)) void
O_GROUP(const wrc_config *cfg, const wrc_prepared *p, int r0, const int U, int last,
        O_STATE *st)
{
    const int m0 = cfg->grid_x, parabolic = cfg->bound == WRC_BOUND_PARABOLIC;
    const REAL *xct = LANE_TABLES(cfg->tables)->xc;
    const REAL *cbt = LANE_TABLES(cfg->tables)->cb[parabolic];
    const REAL *cb2t = LANE_TABLES(cfg->tables)->cb2[parabolic];
    O_VEC *m = st->m;
    OT px[2], py[2], sfx[2], sfy[2];
    const OT zero = OP(SET1)(0), one = OP(SET1)(1);
    int all_slip = 0; /* cells at which every row slips */
    O_ROWS(cfg, p, r0, U, m);
    WRC_UNROLLED
    for (int u = 0; u < U; u++)
        px[u] = py[u] = sfx[u] = sfy[u] = zero;
    for (int j = 0; j < m0 - 1; j++) {
        const OT xc = OP(SET1)(xct[j]), cb2 = OP(SET1)(cb2t[j]);
        OT hx[2], hy[2], m2[2], slip[2];
        OT any = zero;
        WRC_UNROLLED
        for (int u = 0; u < U; u++) {
            hx[u] = OP(SUB)(px[u], m[u].dxcx);
            hy[u] = OP(SUB)(py[u], OP(FMADD)(m[u].dxcsay, xc, m[u].dxcy));
            m2[u] = OP(FMADD)(hx[u], hx[u], OP(MUL)(hy[u], hy[u]));
            slip[u] = OP(GT)(m2[u], OP(MUL)(m[u].rb2, cb2));
            any = OP(OR)(any, slip[u]);
        }
        if (OP(ANY)(any)) {
            const OT cb = OP(SET1)(cbt[j]);
            int every = 1;
            WRC_UNROLLED
            for (int u = 0; u < U; u++)
                every &= OP(ANY)(slip[u]) == (u < U - 1 ? (1 << OW) - 1 : last);
            if (every) { /* every row slips: no blend, no mask, the count one integer */
                WRC_UNROLLED
                for (int u = 0; u < U; u++) {
                    const int bits = u < U - 1 ? (1 << OW) - 1 : last;
                    OT k = OP(RATIO_SQRT)(OP(MUL)(m[u].rb, cb), m2[u], bits);
                    (void)bits; /* the generic kernel's VRATIO_SQRT divides every lane */
#ifdef WRC_COUNT_DIVIDER
                    wrc__divider_lanes += OP(_DIVIDED)(bits);
#endif
                    px[u] = OP(MUL)(k, hx[u]);
                    py[u] = OP(MUL)(k, hy[u]);
                }
                all_slip++;
            } else {
                WRC_UNROLLED
                for (int u = 0; u < U; u++) {
                    OT k = O_SLIP(m[u].rb, cb, m2[u], slip[u]);
                    px[u] = OP(MUL)(k, hx[u]);
                    py[u] = OP(MUL)(k, hy[u]);
                    m[u].nslip = OP(ADD)(m[u].nslip, OP(AND)(slip[u], one));
                }
            }
        } else {
            WRC_UNROLLED
            for (int u = 0; u < U; u++) {
                px[u] = hx[u];
                py[u] = hy[u];
            }
        }
        WRC_UNROLLED
        for (int u = 0; u < U; u++) {
            sfx[u] = OP(ADD)(sfx[u], px[u]);
            sfy[u] = OP(ADD)(sfy[u], py[u]);
            m[u].sfy2 = OP(ADD)(m[u].sfy2, sfy[u]);
        }
    }
    WRC_UNROLLED
    for (int u = 0; u < U; u++) {
        st->px[u] = px[u];
        st->py[u] = py[u];
        st->sfx[u] = sfx[u];
        st->sfy[u] = sfy[u];
    }
    st->all_slip = all_slip;
}

/* The end of O_GROUP's group, apart so that another group's cells can run between: the
 * trailing edge (no traction, slipping where h != 0) and the rows' sums to o. */
static inline __attribute__((always_inline)) void
O_FINISH(const wrc_config *cfg, const wrc_prepared *p, int r0, const int U, O_STATE *st,
         ONE_SUMS o)
{
    const int m0 = cfg->grid_x;
    const OT xc = OP(SET1)(LANE_TABLES(cfg->tables)->xc[m0 - 1]);
    const OT zero = OP(SET1)(0), one = OP(SET1)(1);
    O_VEC *m = st->m;
    const OT *px = st->px, *py = st->py;
    WRC_UNROLLED
    for (int u = 0; u < U; u++) {
        OT hx = OP(SUB)(px[u], m[u].dxcx);
        OT hy = OP(SUB)(py[u], OP(FMADD)(m[u].dxcsay, xc, m[u].dxcy));
        OT m2 = OP(FMADD)(hx, hx, OP(MUL)(hy, hy));
        m[u].nslip = OP(ADD)(m[u].nslip, OP(AND)(OP(GT)(m2, zero), one));
    }
    O_SUMS(cfg, p, r0, U, st->sfx, st->sfy, m, st->all_slip, o);
}

#undef O_GROUP
#undef O_STATE
#undef O_FINISH
#undef O_SLIP
#undef O_SUMS
#undef O_AREA
#undef O_ROWS
#undef O_VEC
#undef OW
#undef OT
#undef OP
#undef OSFX
#undef OPFX
