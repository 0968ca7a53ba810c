/* SPDX-License-Identifier: Apache-2.0 */
/* The fast test and the preparation of four contacts at a time, one in each lane of an
 * AVX2 vector (prepare_lanes.h). Every operation is the scalar path's (validate.c's fast
 * test, prepare.c, cube_root.h, hertz_table.h, kalker_lookup.h) in its order; the file is
 * built with -ffp-contract=off, so no multiply-add is fused, and the bits are the same
 * (tests/test_prepare_lanes.c). Groups of mixed geometry kinds take the scalar path, and
 * so does Kalker's lookup for a lane whose nu the cache does not hold yet. */
#include <immintrin.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "cube_root.h"
#include "internal.h"
#include "kalker_lookup.h"
#include "prepare_lanes.h"
#include "prepare_scalar.h"

/* The members are read as rows of 4 doubles and transposed: their offsets are fixed. */
_Static_assert(offsetof(wrc_contact, load) == 0 && offsetof(wrc_contact, shear) == 24 &&
                   offsetof(wrc_contact, friction) == 32 && offsetof(wrc_contact, phi) == 56 &&
                   offsetof(wrc_contact, geometry) == 64,
               "wrc_contact's material and creepages: 8 doubles from offset 0");
_Static_assert(offsetof(wrc_geometry, curvature_a) == 8 &&
                   offsetof(wrc_geometry, curvature_b) == 16 &&
                   offsetof(wrc_geometry, rolling_radius) == 24 &&
                   offsetof(wrc_geometry, wheel_radius) == 32 &&
                   offsetof(wrc_geometry, rail_radius) == 40 &&
                   offsetof(wrc_geometry, semi_axis_a) == 48 &&
                   offsetof(wrc_geometry, semi_axis_b) == 56,
               "wrc_geometry: 7 doubles after the kind");
_Static_assert(offsetof(wrc_prepared, cy) == 32 && offsetof(wrc_prepared, c23) == 64,
               "wrc_prepared: 9 doubles");

typedef __m256d v4;

/* Every helper inlined, and the short loops over lanes and members unrolled, whatever the
 * optimisation level, so that their vectors stay in registers (gcc 12 at -O2 kept such
 * loops, and their arrays in memory: 35 % slower than -O3). */
#if defined(__GNUC__)
#define LANES static inline __attribute__((always_inline))
#else
#define LANES static inline
#endif
#if defined(__clang__)
#define UNROLLED _Pragma("clang loop unroll(full)")
#elif defined(__GNUC__)
#define UNROLLED _Pragma("GCC unroll 8")
#else
#define UNROLLED
#endif

LANES v4 set1(double x) { return _mm256_set1_pd(x); }
LANES v4 add(v4 a, v4 b) { return _mm256_add_pd(a, b); }
LANES v4 sub(v4 a, v4 b) { return _mm256_sub_pd(a, b); }
LANES v4 mul(v4 a, v4 b) { return _mm256_mul_pd(a, b); }
LANES v4 dvd(v4 a, v4 b) { return _mm256_div_pd(a, b); }
LANES v4 both(v4 a, v4 b) { return _mm256_and_pd(a, b); }
LANES v4 pick(v4 mask, v4 yes, v4 no) { return _mm256_blendv_pd(no, yes, mask); }

/* The lanes' constants as whole vectors in memory, so that the operations read them as
 * operands: gcc and clang otherwise load a uniform constant by a broadcast into a register
 * first, an instruction more (2 micro-ops on Zen 1) each time, since 16 registers do not
 * hold them all: 27 a group of 4 contacts, 1.1 ns a contact (measured). Their address
 * reaches the code through an empty asm, so that the compiler does not know their values
 * (it would broadcast them again). The same values, so the same bits. */
#define V4(x) {x, x, x, x}
#define V4I(x) {(long long)(x), (long long)(x), (long long)(x), (long long)(x)}
typedef struct lane_constants {
    v4 sign, half, one, two, three, ten, kalker_last_row, thirty, inf;
    v4 load_min, load_max, young_min, young_max, shear_min, shear_max, friction_min,
        friction_max, creepage_max, spin_max;
    v4 radius_min, radius_max, cancellation, curvature_min, curvature_max, scale_hi3,
        scale_lo3, semi_axis_min, semi_axis_max, two_pi, ratio_min, ratio_max, pressure_min,
        pressure_max;
    v4 cbrt_c[6], cbrt_2, cbrt_4, cbrt_s1, cbrt_s2, cbrt_lo, cbrt_hi;
    v4 three_eighths, four_over_pi;
    __m256i exponent_bias, third, mantissa, one_bits;
} lane_constants;
static const lane_constants lane_k = {
    .sign = V4(-0.0), .half = V4(0.5), .one = V4(1.0), .two = V4(2.0), .three = V4(3.0),
    .ten = V4(10.0), .kalker_last_row = V4(8.0), .thirty = V4(30.0), .inf = V4(INFINITY),
    .load_min = V4(WRC_LOAD_MIN), .load_max = V4(WRC_LOAD_MAX),
    .young_min = V4(WRC_YOUNG_MIN), .young_max = V4(WRC_YOUNG_MAX),
    .shear_min = V4(WRC_SHEAR_MIN), .shear_max = V4(WRC_SHEAR_MAX),
    .friction_min = V4(WRC_FRICTION_MIN), .friction_max = V4(WRC_FRICTION_MAX),
    .creepage_max = V4(WRC_CREEPAGE_MAX), .spin_max = V4(WRC_SPIN_MAX),
    .radius_min = V4(WRC_RADIUS_MIN), .radius_max = V4(WRC_RADIUS_MAX),
    .cancellation = V4(WRC_RADII_CANCELLATION),
    .curvature_min = V4(WRC_CURVATURE_MIN), .curvature_max = V4(WRC_CURVATURE_MAX),
    .scale_hi3 = V4(WRC_HERTZ_SCALE_HI3), .scale_lo3 = V4(WRC_HERTZ_SCALE_LO3),
    .semi_axis_min = V4(WRC_SEMI_AXIS_MIN), .semi_axis_max = V4(WRC_SEMI_AXIS_MAX),
    .two_pi = V4(2.0 * M_PI), .ratio_min = V4(WRC_KALKER_MIN_RATIO),
    .ratio_max = V4(WRC_KALKER_MAX_RATIO), .pressure_min = V4(WRC_PRESSURE_MIN),
    .pressure_max = V4(WRC_PRESSURE_MAX),
    .cbrt_c = {V4(WRC_CBRT_C0), V4(WRC_CBRT_C1), V4(WRC_CBRT_C2), V4(WRC_CBRT_C3),
               V4(WRC_CBRT_C4), V4(WRC_CBRT_C5)},
    .cbrt_2 = V4(WRC_CBRT_2), .cbrt_4 = V4(WRC_CBRT_4), .cbrt_s1 = V4(WRC_CBRT_S1),
    .cbrt_s2 = V4(WRC_CBRT_S2), .cbrt_lo = V4(WRC_CBRT_LO), .cbrt_hi = V4(WRC_CBRT_HI),
    .three_eighths = V4(3.0 / 8.0), .four_over_pi = V4(4.0 / M_PI),
    .exponent_bias = V4I(2046), .third = V4I(43691), .mantissa = V4I(0x000FFFFFFFFFFFFFll),
    .one_bits = V4I(0x3FF0000000000000ll),
};
LANES const lane_constants *constants(void)
{
    const lane_constants *k = &lane_k;
    __asm__("" : "+r"(k)); /* (not volatile: the compiler may take it once for all uses) */
    return k;
}
#define K(member) (constants()->member)

LANES v4 vabs(v4 v) { return _mm256_andnot_pd(K(sign), v); }
/* x >= lo ? (x <= hi ? x : hi) : lo, a NaN x giving lo: the scalar clamps' ternaries (for
 * lo <= hi), as one maximum and one minimum rather than two comparisons and blends */
LANES v4 clamp(v4 x, v4 lo, v4 hi)
{
    return _mm256_min_pd(_mm256_max_pd(x, lo), hi); /* max(NaN, lo) is lo */
}
LANES v4 ge(v4 a, v4 b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
LANES v4 le(v4 a, v4 b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
LANES v4 gt(v4 a, v4 b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
LANES v4 in(v4 v, v4 lo, v4 hi) { return both(ge(v, lo), le(v, hi)); }
LANES v4 zero_or_in(v4 v, v4 lo, v4 hi)
{
    return _mm256_or_pd(_mm256_cmp_pd(v, _mm256_setzero_pd(), _CMP_EQ_OQ), in(v, lo, hi));
}
/* truncation of a v >= 0 (as (int) v, which the scalar path then adds back as double) */
LANES v4 trunc4(v4 v) { return _mm256_round_pd(v, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC); }

/* Two doubles at base + at[j] for each lane j, as two vectors: first[j] = base[at[j]],
 * second[j] = base[at[j] + 1]. Loads and shuffles: a gather costs more here (Zen 1). */
LANES void load_pairs(const double *base, const int at[4], v4 *first, v4 *second)
{
    const v4 x = _mm256_set_m128d(_mm_loadu_pd(base + at[2]), _mm_loadu_pd(base + at[0]));
    const v4 y = _mm256_set_m128d(_mm_loadu_pd(base + at[3]), _mm_loadu_pd(base + at[1]));
    *first = _mm256_unpacklo_pd(x, y);
    *second = _mm256_unpackhi_pd(x, y);
}

/* Lane indices from exact small integers held as doubles. */
LANES void lane_indices(v4 at, int out[4])
{
    _mm_storeu_si128((__m128i *)(void *)out, _mm256_cvttpd_epi32(at));
}

/* The 4 doubles at byte offset `at` of each of 4 contacts, transposed: out[i] holds
 * member i of the 4 lanes. By pairs of 128-bit loads (a 256-bit lane-crossing shuffle
 * costs 8 micro-ops on Zen 1). */
LANES void load_members(const wrc_contact *const cp[4], size_t at, v4 out[4])
{
    const double *d[4];
    UNROLLED
    for (int j = 0; j < 4; j++)
        d[j] = (const double *)(const void *)((const char *)cp[j] + at);
    UNROLLED
    for (int h = 0; h < 2; h++) {
        const v4 x = _mm256_set_m128d(_mm_loadu_pd(d[2] + 2 * h), _mm_loadu_pd(d[0] + 2 * h));
        const v4 y = _mm256_set_m128d(_mm_loadu_pd(d[3] + 2 * h), _mm_loadu_pd(d[1] + 2 * h));
        out[2 * h] = _mm256_unpacklo_pd(x, y);
        out[2 * h + 1] = _mm256_unpackhi_pd(x, y);
    }
}

/* One group's inputs, a vector each, and what the fast test computes from them. */
typedef struct lanes {
    v4 load, young, poisson, shear, friction, xi, eta, phi;
    v4 A, B, half_cos_theta, num, den; /* curvatures or radii: as contact_verdict's */
    v4 semi_a, semi_b;                 /* given semi-axes */
} lanes;

/* contact_verdict's first test: the material, friction and creepages. */
LANES v4 material_ok(const lanes *l)
{
    v4 ok = both(in(l->load, K(load_min), K(load_max)),
                 in(l->young, K(young_min), K(young_max)));
    ok = both(ok, both(ge(l->poisson, _mm256_setzero_pd()),
                       _mm256_cmp_pd(l->poisson, K(half), _CMP_LT_OQ)));
    ok = both(ok, both(zero_or_in(l->shear, K(shear_min), K(shear_max)),
                       zero_or_in(l->friction, K(friction_min), K(friction_max))));
    ok = both(ok, both(le(vabs(l->xi), K(creepage_max)), le(vabs(l->eta), K(creepage_max))));
    return both(ok, le(vabs(l->phi), K(spin_max)));
}

/* The half curvature 0.5 / R of prepare_scalar.h (0 for an infinite R: +-0 there, and B =
 * 0.5/R_r - 0.5/R_w takes the same bits of either zero where it is in its range), and in
 * *ok whether R is in its range or infinite (validate.c's NaN, which fails B's range test). */
LANES v4 half_curvature(v4 r, v4 *ok)
{
    const v4 m = vabs(r);
    *ok = _mm256_or_pd(in(m, K(radius_min), K(radius_max)),
                       _mm256_cmp_pd(m, K(inf), _CMP_EQ_OQ));
    return dvd(K(half), r);
}

/* curvatures_in_domain's test for radii, before the curvatures' own range; r: the rolling,
 * wheel and rail radii. */
LANES v4 radii_curvatures(const v4 r[3], lanes *l)
{
    v4 wheel_ok;
    const v4 kw = half_curvature(r[1], &wheel_ok), krail = dvd(K(half), r[2]);
    l->A = dvd(K(half), r[0]);
    l->B = sub(krail, kw);
    /* the rail's radius positive, and in range or infinite: R itself tested, not |R| (the
     * same verdict); and where it passes, |0.5/R| is 0.5/R */
    const v4 rail_ok = _mm256_or_pd(in(r[2], K(radius_min), K(radius_max)),
                                    _mm256_cmp_pd(r[2], K(inf), _CMP_EQ_OQ));
    /* akr > akw ? akr : akw, as max_pd is (in the lanes the rail's test passes) */
    const v4 larger = _mm256_max_pd(krail, vabs(kw));
    /* (a NaN B, which the scalar test refuses by isnan, fails the caller's range test) */
    const v4 ok = both(in(r[0], K(radius_min), K(radius_max)), both(wheel_ok, rail_ok));
    const v4 cancels = _mm256_cmp_pd(l->B, mul(K(cancellation), larger), _CMP_LT_OQ);
    return _mm256_andnot_pd(cancels, ok);
}

/* The rest of contact_verdict for curvatures or radii: the lanes that pass. */
LANES v4 hertz_verdict(const wrc_contact *const cp[4], int kind, lanes *l)
{
    v4 g[4], ok;
    if (kind == WRC_GEOMETRY_CURVATURES) {
        load_members(cp, 72, g); /* curvature_a, curvature_b, rolling, wheel */
        l->A = g[0];
        l->B = g[1];
        ok = _mm256_castsi256_pd(_mm256_set1_epi64x(-1)); /* all lanes */
    } else {
        load_members(cp, 88, g); /* rolling, wheel, rail, semi_a */
        ok = radii_curvatures(g, l);
    }
    ok = both(ok, both(in(l->A, K(curvature_min), K(curvature_max)),
                       in(l->B, K(curvature_min), K(curvature_max))));
    const v4 sum = add(l->A, l->B);
    l->half_cos_theta = dvd(vabs(sub(l->B, l->A)), add(sum, sum)); /* (prepare_scalar.h) */
    l->num = mul(mul(K(three), l->load), sub(K(one), mul(l->poisson, l->poisson)));
    l->den = mul(mul(K(two), l->young), sum);
    /* cos theta <= limit as cos theta / 2 <= limit / 2 (scaled exactly) */
    ok = both(ok, le(l->half_cos_theta, set1(0.5 * wrc__cos_theta_kalker_limit)));
    ok = both(ok, _mm256_cmp_pd(l->num, mul(K(scale_hi3), l->den), _CMP_LE_OQ));
    return both(ok, _mm256_cmp_pd(l->num, mul(K(scale_lo3), l->den), _CMP_GE_OQ));
}

/* contact_verdict for given semi-axes. */
LANES v4 semi_axes_verdict(const wrc_contact *const cp[4], lanes *l)
{
    v4 g[4];
    load_members(cp, 96, g); /* wheel, rail, semi_a, semi_b */
    l->semi_a = g[2];
    l->semi_b = g[3];
    v4 ok = both(in(l->semi_a, K(semi_axis_min), K(semi_axis_max)),
                 in(l->semi_b, K(semi_axis_min), K(semi_axis_max)));
    const v4 ratio = dvd(l->semi_a, l->semi_b);
    const v4 p0 = dvd(mul(K(three), l->load), mul(mul(K(two_pi), l->semi_a), l->semi_b));
    ok = both(ok, in(ratio, K(ratio_min), K(ratio_max)));
    return both(ok, in(p0, K(pressure_min), K(pressure_max)));
}

/* cube_root.h's guess y of cbrt(x) for x inside [WRC_CBRT_LO, WRC_CBRT_HI]. */
LANES v4 cbrt_guess4(v4 x)
{
    const __m256i bits = _mm256_castpd_si256(x);
    const __m256i t = _mm256_add_epi64(_mm256_srli_epi64(bits, 52), K(exponent_bias));
    /* t / 3 as (t 43691) >> 17 and r = t - 3 q in bits 15 and 16 (cube_root.h) */
    const __m256i product = _mm256_mul_epu32(t, K(third));
    const __m256i q = _mm256_srli_epi64(product, 17);
    const __m256i mantissa = _mm256_and_si256(bits, K(mantissa));
    const __m256i m_bits = _mm256_or_si256(mantissa, K(one_bits));
    const v4 m = _mm256_castsi256_pd(m_bits), scale = _mm256_castsi256_pd(_mm256_slli_epi64(q, 52));
    const v4 m2 = mul(m, m); /* (cube_root.h's polynomial) */
    const v4 *c = K(cbrt_c);
    const v4 p = add(add(c[0], mul(c[1], m)),
                     mul(m2, add(add(c[2], mul(c[3], m)), mul(m2, add(c[4], mul(c[5], m))))));
    /* the blends read the sign bits only: bit 15 (r = 1) and bit 16 (r = 2) moved there */
    const v4 r1 = _mm256_castsi256_pd(_mm256_slli_epi64(product, 48));
    const v4 r2 = _mm256_castsi256_pd(_mm256_slli_epi64(product, 47));
    const v4 root = pick(r1, K(cbrt_2), pick(r2, K(cbrt_4), K(one)));
    return mul(p, mul(root, scale));
}

/* cube_root.h's last step from the guess y. */
LANES v4 cbrt_step4(v4 x, v4 inv_x, v4 y)
{
    const v4 s = mul(sub(x, mul(mul(y, y), y)), inv_x);
    return add(y, mul(mul(y, s), add(K(cbrt_s1), mul(s, K(cbrt_s2)))));
}

/* The cube root of cube_root.h in each lane; libm's outside [WRC_CBRT_LO, WRC_CBRT_HI]
 * where `anywhere` (else x must lie inside: c0^3 of a contact the fast test accepts lies
 * in [WRC_HERTZ_SCALE_LO3, WRC_HERTZ_SCALE_HI3], far inside). */
LANES v4 cbrt4(v4 x, v4 inv_x, int anywhere)
{
    v4 root3 = cbrt_step4(x, inv_x, cbrt_guess4(x));
    const int inside =
        anywhere ? _mm256_movemask_pd(both(ge(x, K(cbrt_lo)), le(x, K(cbrt_hi)))) : 0xF;
    if (inside != 0xF) {
        double xs[4], out[4];
        _mm256_storeu_pd(xs, x);
        _mm256_storeu_pd(out, root3);
        for (int j = 0; j < 4; j++)
            if (!(inside >> j & 1))
                out[j] = cbrt(xs[j]);
        root3 = _mm256_loadu_pd(out);
    }
    return root3;
}

void wrc__cbrt_lanes_avx2(const double x[4], const double inv_x[4], double out[4])
{
    _mm256_storeu_pd(out, cbrt4(_mm256_loadu_pd(x), _mm256_loadu_pd(inv_x), 1));
}

/* hertz_table.h's row and weight at the abscissa s: at[j], the lane's first double. */
LANES void table_locate(v4 s, int at[4], v4 *w)
{
    const v4 u = mul(sub(s, set1(wrc__hertz_table_start)), set1(wrc__hertz_table_inverse_step));
    const v4 i = trunc4(clamp(u, _mm256_setzero_pd(), set1((double)(wrc__hertz_table_count - 2))));
    /* (the scalar path's NaN w is 0: only in lanes that are not prepared, whose w is unused) */
    *w = sub(u, i);
    lane_indices(mul(i, K(three)), at); /* rows of 3: m, n, r */
}

/* hertz_table.h's m and n at the row and weight table_locate() found. */
LANES void table_mn(const int at[4], v4 w, v4 *m, v4 *n)
{
    const double *t = &wrc__hertz_table[0][0];
    v4 m0, n0, m1, n1;
    load_pairs(t, at, &m0, &n0);
    load_pairs(t + 3, at, &m1, &n1);
    *m = add(m0, mul(w, sub(m1, m0)));
    *n = add(n0, mul(w, sub(n1, n0)));
}

/* The exact m and n of the lanes in `want` (elliptic integrals: lane by lane); 1 elsewhere. */
static void exact_mn(v4 cos_theta, int want, v4 *m, v4 *n)
{
    double c[4], mm[4] = {1, 1, 1, 1}, nn[4] = {1, 1, 1, 1}, r;
    _mm256_storeu_pd(c, cos_theta);
    for (int j = 0; j < 4; j++)
        if (want >> j & 1)
            wrc__hertz_exact_cos(c[j], &mm[j], &nn[j], &r, NULL);
    *m = _mm256_loadu_pd(mm);
    *n = _mm256_loadu_pd(nn);
}

/* What a group carries between the passes: after the first, Hertz's inputs; after the
 * second, Hertz's coefficients and c0; after the third, the ellipse and what the
 * flexibilities divide by (prepare.c's ellipses()). */
typedef struct ellipse_lanes {
    v4 a, b, kalker_g, inverse, root_ab; /* root_ab: sqrt(a b) */
    v4 branch;                           /* Kalker's branch: prepare.c's kalker_branch */
} ellipse_lanes;
/* The members the last pass reads, as prepare.c's flexibilities() forms them first. */
typedef struct material_lanes {
    v4 poisson, xi, eta, phi;
    v4 modulus;      /* the given shear modulus, or E: G = modulus / h */
    v4 friction_load; /* f N */
} material_lanes;
typedef struct group_state {
    material_lanes mat;
    int kind;     /* the group's geometry kind; -1: done by the scalar path */
    int prepared; /* the lanes to prepare */
    v4 h;         /* G = (E or the given shear) / h */
    v4 c0_cubed, inverse_c0_cubed, at, major_along_x; /* at: the table's abscissa, or cos */
    v4 m, n, c0;                                      /* Hertz's coefficients and scale */
    ellipse_lanes e;
    /* The Hertz table's and Kalker's rows, located a pass before their loads so that these
     * need not wait on the index's chain (the row, the slot, the conversion, the store): */
    int table_at[4];  /* each lane's first double in wrc__hertz_table */
    v4 table_w;       /* the interpolation weight */
    int kalker_at[4]; /* each lane's first double in cache->rows */
    v4 kalker_w;
    int kalker_new;   /* the lanes of `prepared` whose nu the cache did not hold */
} group_state;

/* shear_divisor() of prepare.c, G's numerator and f N, for the last pass. */
LANES void material_of(const lanes *l, group_state *s)
{
    const v4 shear_given = gt(l->shear, _mm256_setzero_pd());
    s->h = pick(shear_given, K(one), mul(K(two), add(K(one), l->poisson)));
    s->mat.modulus = pick(shear_given, l->shear, l->young);
    s->mat.friction_load = mul(l->friction, l->load);
    s->mat.poisson = l->poisson, s->mat.xi = l->xi, s->mat.eta = l->eta, s->mat.phi = l->phi;
}

/* Hertz's m and n (the table's or the exact ones), from the first pass's inputs. */
LANES void hertz_coefficients(const wrc_config *cfg, group_state *s)
{
    if (cfg->hertz_mode == WRC_HERTZ_EXACT)
        exact_mn(s->at, s->prepared, &s->m, &s->n);
    else
        table_mn(s->table_at, s->table_w, &s->m, &s->n);
}

/* Hertz's ellipse and what the flexibilities divide by, from m, n and c0. */
LANES void hertz_ellipses(group_state *s)
{
    const v4 m = s->m, n = s->n, c0 = s->c0;
    const v4 mn = mul(m, n);
    const v4 inverse_mnh = dvd(K(one), mul(mn, s->h)), root_mn = _mm256_sqrt_pd(mn);
    s->e.kalker_g = dvd(n, m);
    const v4 along_a = pick(s->major_along_x, m, n), along_b = pick(s->major_along_x, n, m);
    s->e.branch = _mm256_cmp_pd(along_a, along_b, _CMP_GT_OQ); /* (m > n or n > m, as a's) */
    const v4 inverse_c0 = mul(mul(c0, c0), s->inverse_c0_cubed);
    s->e.a = mul(along_a, c0);
    s->e.b = mul(along_b, c0);
    s->e.inverse = mul(mul(inverse_mnh, inverse_c0), inverse_c0);
    s->e.root_ab = mul(root_mn, c0);
}

LANES void semi_axes_ellipses(const lanes *l, group_state *s)
{
    const v4 a = l->semi_a, b = l->semi_b, a_le_b = _mm256_cmp_pd(a, b, _CMP_LE_OQ);
    s->e.a = a;
    s->e.b = b;
    s->e.kalker_g = dvd(pick(a_le_b, a, b), pick(a_le_b, b, a)); /* wrc__kalker_g */
    s->e.branch = _mm256_cmp_pd(a, b, _CMP_GT_OQ);
    const v4 ab = mul(a, b);
    s->e.inverse = dvd(K(one), mul(ab, s->h));
    s->e.root_ab = _mm256_sqrt_pd(ab);
}

/* The material members of the group's contacts. */
LANES void load_material(const wrc_contact *const cp[4], lanes *l)
{
    v4 m[8];
    load_members(cp, 0, m);
    load_members(cp, 32, m + 4);
    l->load = m[0], l->young = m[1], l->poisson = m[2], l->shear = m[3];
    l->friction = m[4], l->xi = m[5], l->eta = m[6], l->phi = m[7];
}

/* The offset in cache->rows of each lane's nu, and the lanes of `want` it does not hold. */
LANES int kalker_slots(const wrc_kalker_cache *cache, v4 nu, int want, v4 *offset)
{
    v4 found = _mm256_setzero_pd(), at = _mm256_setzero_pd();
    const int used = cache->valid ? cache->used : 0; /* an invalid cache holds none */
    for (int s = 0; s < used; s++) {
        const v4 hit = _mm256_cmp_pd(nu, set1(cache->slot_poisson[s]), _CMP_EQ_OQ);
        found = _mm256_or_pd(found, hit);
        at = _mm256_or_pd(at, both(hit, set1(60.0 * s))); /* rows[slot][2][10][3]; one hit */
    }
    *offset = at;
    return want & ~_mm256_movemask_pd(found);
}

/* wrc__kalker_locate_g in each lane, and the row's place in the cache (from the slots it
 * holds now): s->kalker_at, kalker_w and kalker_new. */
LANES void kalker_locate(const wrc_kalker_cache *cache, group_state *s)
{
    const ellipse_lanes *e = &s->e;
    v4 offset;
    s->kalker_new = kalker_slots(cache, s->mat.poisson, s->prepared, &offset);
    const v4 u = sub(mul(e->kalker_g, K(ten)), K(one));
    const v4 row = trunc4(clamp(u, _mm256_setzero_pd(), K(kalker_last_row)));
    s->kalker_w = clamp(sub(u, row), _mm256_setzero_pd(), K(one));
    const v4 at = add(add(offset, _mm256_and_pd(e->branch, K(thirty))), mul(row, K(three)));
    lane_indices(at, s->kalker_at);
}

/* The lanes' coefficients through wrc__kalker_cache_use, lane by lane in contact order as
 * the scalar loop goes, where a nu is new to the cache (which it then changes). */
static void kalker_new_nu(wrc_kalker_cache *cache, const group_state *s, v4 c[3])
{
    double nu[4], br[4], g[4], out[3][4] = {{0}};
    _mm256_storeu_pd(nu, s->mat.poisson);
    _mm256_storeu_pd(br, _mm256_and_pd(s->e.branch, K(one)));
    _mm256_storeu_pd(g, s->e.kalker_g);
    for (int j = 0; j < 4; j++) {
        if (!(s->prepared >> j & 1))
            continue;
        wrc_creep_coefficients kc;
        wrc__kalker_cache_use(cache, nu[j]);
        wrc__kalker_from_rows(&cache->rows[cache->current][0][0][0], br[j] != 0.0, g[j], &kc);
        out[0][j] = kc.c11, out[1][j] = kc.c22, out[2][j] = kc.c23;
    }
    for (int k = 0; k < 3; k++)
        c[k] = _mm256_loadu_pd(out[k]);
}

/* Kalker's coefficients of the prepared lanes (prepare.c's flexibilities() lookup) at the
 * rows kalker_locate() found: by loads. */
LANES void kalker_lanes(const wrc_kalker_cache *cache, const group_state *s, v4 c[3])
{
    const double *rows = &cache->rows[0][0][0][0];
    v4 lo[3], hi[3]; /* c11, c22, c23 of row k and of k + 1: 6 doubles from rows + i */
    load_pairs(rows, s->kalker_at, &lo[0], &lo[1]);
    load_pairs(rows + 2, s->kalker_at, &lo[2], &hi[0]);
    load_pairs(rows + 4, s->kalker_at, &hi[1], &hi[2]);
    /* wrc__kalker_lerp, whose w == 0 ? lo : lo + w (hi - lo) is lo + w (hi - lo) bit for
     * bit: the table's entries are positive and finite, so at w = 0 that is lo + 0 */
    UNROLLED
    for (int k = 0; k < 3; k++)
        c[k] = add(lo[k], mul(s->kalker_w, sub(hi[k], lo[k])));
}

/* The flexibilities folded into the slips (flexibilities() of prepare.c): the prepared
 * contact's 9 members, a vector each. */
LANES void flexibilities(const group_state *s, const v4 c[3], double inverse_sum, v4 out[9])
{
    const ellipse_lanes *e = &s->e;
    const material_lanes *l = &s->mat;
    const v4 inv_ab = mul(e->inverse, s->h), inv_a = mul(e->b, inv_ab);
    const v4 G_over_a = mul(mul(l->modulus, e->b), e->inverse);
    out[0] = e->a;
    out[1] = e->b;
    out[2] = mul(mul(l->friction_load, inv_ab), set1(inverse_sum));
    out[3] = mul(mul(mul(l->xi, K(three_eighths)), c[0]), G_over_a);
    out[4] = mul(mul(mul(l->eta, K(three_eighths)), c[1]), G_over_a);
    out[5] = mul(mul(mul(mul(mul(l->phi, K(four_over_pi)), c[2]), G_over_a), e->root_ab), inv_a);
    out[6] = c[0];
    out[7] = c[1];
    out[8] = c[2];
}

/* The 9 members' vectors written to the prepared contacts of the lanes in `lanes_out`:
 * members in pairs, unpacked to (contact 0, 2) and (1, 3) and stored by halves. */
LANES void store_prepared(const v4 f[9], int lanes_out, wrc_prepared *p)
{
    double *d[4];
    UNROLLED
    for (int j = 0; j < 4; j++)
        d[j] = &p[j].a;
    UNROLLED
    for (int m = 0; m < 8; m += 2) {
        const v4 even = _mm256_unpacklo_pd(f[m], f[m + 1]);
        const v4 odd = _mm256_unpackhi_pd(f[m], f[m + 1]);
        const __m128d half[4] = {_mm256_castpd256_pd128(even), _mm256_castpd256_pd128(odd),
                                 _mm256_extractf128_pd(even, 1), _mm256_extractf128_pd(odd, 1)};
        UNROLLED
        for (int j = 0; j < 4; j++)
            if (lanes_out == 0xF || lanes_out >> j & 1)
                _mm_storeu_pd(d[j] + m, half[j]);
    }
    const __m128d c23_lo = _mm256_castpd256_pd128(f[8]), c23_hi = _mm256_extractf128_pd(f[8], 1);
    const __m128d c23[4] = {c23_lo, _mm_unpackhi_pd(c23_lo, c23_lo), c23_hi,
                            _mm_unpackhi_pd(c23_hi, c23_hi)};
    UNROLLED
    for (int j = 0; j < 4; j++)
        if (lanes_out == 0xF || lanes_out >> j & 1)
            _mm_store_sd(&p[j].c23, c23[j]);
}

/* A group the lanes do not take (mixed or unknown geometry kinds, or fewer than 4
 * contacts): the scalar path, contact by contact. Returns the lanes the fast test refuses. */
#if defined(__GNUC__)
__attribute__((noinline)) /* out of the blocks' loops, which it would otherwise swell */
#endif
static int scalar_group(const wrc_config *cfg, const wrc_contact *c, int count, int prepared,
                        wrc_prepared *p, wrc_kalker_cache *cache)
{
    int refused = 0;
    for (int j = 0; j < count; j++) {
        wrc_checked g;
        if (j < prepared ? !wrc__check_prepare_one(cfg, &c[j], &p[j], cache)
                         : !wrc__contact_verdict(&c[j], &g))
            refused |= 1 << j;
    }
    return refused;
}

/* The first pass on 4 contacts: the fast test, and Hertz's inputs (c0^3, its inverse and
 * the table's abscissa) or the given ellipse. Returns the lanes it refuses; s->prepared:
 * those passing below `prepared`. */
LANES int first_pass(const wrc_config *cfg, const wrc_contact *c, int prepared,
                      wrc_prepared *p, wrc_kalker_cache *cache, group_state *s)
{
    const int kind = (int)c[0].geometry.kind;
    int mixed = kind != WRC_GEOMETRY_CURVATURES && kind != WRC_GEOMETRY_RADII &&
                kind != WRC_GEOMETRY_SEMI_AXES;
    const wrc_contact *const cp[4] = {&c[0], &c[1], &c[2], &c[3]};
    UNROLLED
    for (int j = 1; j < 4; j++)
        mixed |= (int)c[j].geometry.kind != kind;
    s->kind = mixed ? -1 : kind;
    s->prepared = 0;
    if (mixed)
        return scalar_group(cfg, c, 4, prepared, p, cache);
    lanes group_lanes, *l = &group_lanes; /* only the material's members are kept */
    load_material(cp, l);
    const int semi = kind == WRC_GEOMETRY_SEMI_AXES;
    const v4 ok_lanes =
        both(material_ok(l), semi ? semi_axes_verdict(cp, l) : hertz_verdict(cp, kind, l));
    const int ok = _mm256_movemask_pd(ok_lanes);
    s->prepared = ok & ((1 << prepared) - 1);
    if (s->prepared) {
        material_of(l, s);
        if (semi) {
            semi_axes_ellipses(l, s);
        } else {
            s->c0_cubed = dvd(l->num, l->den);
            s->inverse_c0_cubed = dvd(l->den, l->num);
            s->at = cfg->hertz_mode == WRC_HERTZ_EXACT
                        ? add(l->half_cos_theta, l->half_cos_theta) /* cos theta */
                        : _mm256_sqrt_pd(sub(K(half), l->half_cos_theta));
            /* the major axis lies along the direction of the smaller relative curvature */
            s->major_along_x = _mm256_cmp_pd(l->A, l->B, _CMP_LE_OQ);
        }
    }
    return 0xF & ~ok;
}

/* The last pass: Kalker's coefficients, the flexibilities, the prepared contacts. */
LANES void last_pass(wrc_prepared *p, wrc_kalker_cache *cache, group_state *s,
                      double inverse_sum, int *cache_changed)
{
    v4 kc[3], f[9];
    if (*cache_changed) /* by an earlier group's new nu: its slots again */
        kalker_locate(cache, s);
    if (s->kalker_new) {
        kalker_new_nu(cache, s, kc);
        *cache_changed = 1;
    } else {
        kalker_lanes(cache, s, kc);
    }
    flexibilities(s, kc, inverse_sum, f);
    store_prepared(f, s->prepared, p);
}

/* Groups are taken in blocks, each pass over the whole block, as the scalar path takes its
 * contacts: shorter bodies, whose chains neighbouring groups can overlap. The passes: the
 * fast test with c0^3, its inverse and the table's abscissa; the table's rows located; the
 * cube roots' guesses; their last steps; the table's m and n; the ellipses, with Kalker's
 * rows located; Kalker's coefficients, the flexibilities and the stores. A row is located (its lanes' indices
 * stored) a pass before it is loaded, so that the loads do not wait on the index's chain. */
enum { BLOCK_GROUPS = 16 };

/* Contacts [k, k + 4 groups) of c: returns the first refused, or SIZE_MAX. */
static size_t block(const wrc_config *cfg, const wrc_contact *c, size_t k, size_t groups,
                    size_t kept, wrc_prepared *p, wrc_kalker_cache *cache, double inverse_sum)
{
    group_state s[BLOCK_GROUPS];
    size_t refused_at = SIZE_MAX, g = 0;
    while (g < groups && refused_at == SIZE_MAX) {
        const size_t at = k + 4 * g;
        const int prepared = at >= kept ? 0 : kept - at < 4 ? (int)(kept - at) : 4;
        /* (kept 0, the test alone: p may be NULL, and is not offset) */
        const int refused = first_pass(cfg, c + at, prepared, prepared ? p + at : p, cache, &s[g]);
        if (refused)
            refused_at = at + (size_t)__builtin_ctz((unsigned)refused);
        g++;
    }
    if (cfg->hertz_mode != WRC_HERTZ_EXACT) /* located before their loads, as Kalker's rows */
        for (size_t i = 0; i < g; i++)
            if (s[i].prepared && s[i].kind != WRC_GEOMETRY_SEMI_AXES)
                table_locate(s[i].at, s[i].table_at, &s[i].table_w);
    /* the cube roots in loops of their own, the guess and the last step apart (a chain
     * each half as long, more groups in flight): cbrt4() with anywhere 0 */
    for (size_t i = 0; i < g; i++)
        if (s[i].prepared && s[i].kind != WRC_GEOMETRY_SEMI_AXES)
            s[i].c0 = cbrt_guess4(s[i].c0_cubed);
    for (size_t i = 0; i < g; i++)
        if (s[i].prepared && s[i].kind != WRC_GEOMETRY_SEMI_AXES)
            s[i].c0 = cbrt_step4(s[i].c0_cubed, s[i].inverse_c0_cubed, s[i].c0);
    for (size_t i = 0; i < g; i++)
        if (s[i].prepared && s[i].kind != WRC_GEOMETRY_SEMI_AXES)
            hertz_coefficients(cfg, &s[i]);
    for (size_t i = 0; i < g; i++) {
        if (s[i].prepared && s[i].kind != WRC_GEOMETRY_SEMI_AXES)
            hertz_ellipses(&s[i]);
        if (s[i].prepared)
            kalker_locate(cache, &s[i]);
    }
    int cache_changed = 0;
    for (size_t i = 0; i < g; i++)
        if (s[i].prepared)
            last_pass(p + k + 4 * i, cache, &s[i], inverse_sum, &cache_changed);
    return refused_at;
}

int wrc__check_prepare_one_avx2(const wrc_config *cfg, const wrc_contact *c, wrc_prepared *p,
                                wrc_kalker_cache *cache)
{
    return wrc__check_prepare_one(cfg, c, p, cache);
}

wrc_status wrc__solve_one_avx2(const wrc_config *cfg, wrc_workspace *ws, const wrc_contact *c,
                               wrc_result *result, wrc_error *err)
{
    return wrc__solve_one_contact(cfg, ws, c, result, err);
}

size_t wrc__check_prepare_avx2(const wrc_config *cfg, const wrc_contact *c, size_t first,
                               size_t n, size_t kept, wrc_prepared *p, wrc_kalker_cache *cache)
{
    size_t k = first;
    if (n - k == 1 && kept > k) /* a call of one contact: straight to the scalar path */
        return wrc__check_prepare_one(cfg, &c[k], &p[k], cache) ? n : k;
    const double inverse_sum = n - k >= 4 ? 1.0 / cfg->pressure_sum : 0.0; /* (the lanes') */
    while (n - k >= 4) {
        const size_t groups = (n - k) / 4 < BLOCK_GROUPS ? (n - k) / 4 : BLOCK_GROUPS;
        const size_t refused = block(cfg, c, k, groups, kept, p, cache, inverse_sum);
        if (refused != SIZE_MAX)
            return refused;
        k += 4 * groups;
    }
    /* the last 0 to 3: the scalar path */
    const int count = (int)(n - k);
    const int prepared = k >= kept ? 0 : kept - k < (size_t)count ? (int)(kept - k) : count;
    const int refused = scalar_group(cfg, c + k, count, prepared, prepared ? p + k : p, cache);
    return refused ? k + (size_t)__builtin_ctz((unsigned)refused) : n;
}
