/* SPDX-License-Identifier: Apache-2.0 */
/* A thin vector layer for the fast kernels: one set of names, mapped per instruction set
 * and precision before fast_kernel.h is included. Define WRC_SIMD_AVX2 or WRC_SIMD_SSE2
 * (or neither, for scalar lanes), and WRC_SIMD_FLOAT for single precision.
 * HVT, HVW and HV followed by the names above: the same at half the width where the
 * instruction set has one (AVX2: 128 bits; else the full width), for pass 1, whose
 * stores of a contact's last vector past its rows are then fewer, and for the last rows
 * of a call of one contact (a 128-bit operation is half a 256-bit one's micro-ops on
 * Zen 1). HVRATIO_SQRT divides every lane.
 * VSTORE_QUADS(q, a, b, c, d) transposes: row l's a, b, c, d to q[4 l .. 4 l + 3].
 * VRATIO_SQRT(b, m, bits) is b / sqrt(m) on the lanes that `bits` (VANY's) names, formed
 * as (b / m) sqrt(m): the division and the square root both wait only on m, so on a row's
 * chain of cells they overlap: 24 cycles on a 128-bit half on Zen 1, against 33 for sqrt
 * then divide (a 256-bit vector's halves pass the divider one after the other: 33 either
 * way), for one more multiplication and one more rounding (within 1.5 ulps of b / sqrt(m)
 * against 1). Where a lane slips m > b^2 >= 0, so b / m < 1 / b stays finite; the other
 * lanes' values (m = 0 gives inf or NaN) are blended away. */
#if defined(WRC_SIMD_AVX2)
#include <immintrin.h>
#if defined(WRC_SIMD_FLOAT)
typedef __m256 V;
#define VW 8
#define VSET1(x) _mm256_set1_ps(x)
#define VLOADU(p) _mm256_loadu_ps(p)
#define VSTOREU(p, v) _mm256_storeu_ps(p, v)
#define VADD(a, b) _mm256_add_ps(a, b)
#define VSUB(a, b) _mm256_sub_ps(a, b)
#define VMUL(a, b) _mm256_mul_ps(a, b)
#define VDIV(a, b) _mm256_div_ps(a, b)
#define VSQRT(a) _mm256_sqrt_ps(a)
#define VFMADD(a, b, c) _mm256_fmadd_ps(a, b, c) /* a b + c */
#define VGT(a, b) _mm256_cmp_ps(a, b, _CMP_GT_OQ)
#define VOR(a, b) _mm256_or_ps(a, b)
#define VAND(a, b) _mm256_and_ps(a, b)
#define VBLEND(a, b, mask) _mm256_blendv_ps(a, b, mask) /* mask ? b : a */
#define VANY(mask) _mm256_movemask_ps(mask)
typedef __m128 HVT;
#define HVW 4
#define HVSET1(x) _mm_set1_ps(x)
#define HVLOADU(p) _mm_loadu_ps(p)
#define HVSTOREU(p, v) _mm_storeu_ps(p, v)
#define HVMUL(a, b) _mm_mul_ps(a, b)
#define HVSUB(a, b) _mm_sub_ps(a, b)
#define HVADD(a, b) _mm_add_ps(a, b)
#define HVFMADD(a, b, c) _mm_fmadd_ps(a, b, c)
#define HVGT(a, b) _mm_cmp_ps(a, b, _CMP_GT_OQ)
#define HVOR(a, b) _mm_or_ps(a, b)
#define HVAND(a, b) _mm_and_ps(a, b)
#define HVBLEND(a, b, mask) _mm_blendv_ps(a, b, mask)
#define HVANY(mask) _mm_movemask_ps(mask)
#define HVRATIO_SQRT(b, m, bits) VRATIO128_(b, m)
/* b / sqrt(m) where `bits` (VANY of the lanes wanted) has any: on the 128-bit half that
 * holds them only, when the other has none (Zen 1 runs a 256-bit sqrt or division as two
 * halves); the other half's lanes are left unspecified. */
#define VHALF_LO 0x0F
#define VRATIO128_(b, m) _mm_mul_ps(_mm_div_ps(b, m), _mm_sqrt_ps(m))
#define VRATIO_SQRT(b, m, bits)                                                          \
    (((bits) & VHALF_LO) && ((bits) & ~VHALF_LO)                                          \
         ? _mm256_mul_ps(_mm256_div_ps(b, m), _mm256_sqrt_ps(m))                          \
     : ((bits) & VHALF_LO)                                                                \
         ? _mm256_castps128_ps256(                                                        \
               VRATIO128_(_mm256_castps256_ps128(b), _mm256_castps256_ps128(m)))          \
         : _mm256_insertf128_ps(                                                          \
               b, VRATIO128_(_mm256_extractf128_ps(b, 1), _mm256_extractf128_ps(m, 1)), 1))
/* VW rows' four sums (a, b, c, d: one vector each) to q as a row after row of 4 */
#define VSTORE_QUADS(q, a, b, c, d)                                                      \
    do {                                                                             \
        __m256 lo_ = _mm256_unpacklo_ps(a, b), hi_ = _mm256_unpackhi_ps(a, b);       \
        __m256 lo2_ = _mm256_unpacklo_ps(c, d), hi2_ = _mm256_unpackhi_ps(c, d);     \
        __m256 r0_ = _mm256_shuffle_ps(lo_, lo2_, 0x44), r1_ = _mm256_shuffle_ps(lo_, lo2_, 0xEE); \
        __m256 r2_ = _mm256_shuffle_ps(hi_, hi2_, 0x44), r3_ = _mm256_shuffle_ps(hi_, hi2_, 0xEE); \
        _mm256_storeu2_m128((q) + 16, (q), r0_);                                     \
        _mm256_storeu2_m128((q) + 20, (q) + 4, r1_);                                 \
        _mm256_storeu2_m128((q) + 24, (q) + 8, r2_);                                 \
        _mm256_storeu2_m128((q) + 28, (q) + 12, r3_);                                \
    } while (0)
#else
typedef __m256d V;
#define VW 4
#define VSET1(x) _mm256_set1_pd(x)
#define VLOADU(p) _mm256_loadu_pd(p)
#define VSTOREU(p, v) _mm256_storeu_pd(p, v)
#define VADD(a, b) _mm256_add_pd(a, b)
#define VSUB(a, b) _mm256_sub_pd(a, b)
#define VMUL(a, b) _mm256_mul_pd(a, b)
#define VDIV(a, b) _mm256_div_pd(a, b)
#define VSQRT(a) _mm256_sqrt_pd(a)
#define VFMADD(a, b, c) _mm256_fmadd_pd(a, b, c)
#define VGT(a, b) _mm256_cmp_pd(a, b, _CMP_GT_OQ)
#define VOR(a, b) _mm256_or_pd(a, b)
#define VAND(a, b) _mm256_and_pd(a, b)
#define VBLEND(a, b, mask) _mm256_blendv_pd(a, b, mask)
#define VANY(mask) _mm256_movemask_pd(mask)
typedef __m128d HVT;
#define HVW 2
#define HVSET1(x) _mm_set1_pd(x)
#define HVLOADU(p) _mm_loadu_pd(p)
#define HVSTOREU(p, v) _mm_storeu_pd(p, v)
#define HVMUL(a, b) _mm_mul_pd(a, b)
#define HVSUB(a, b) _mm_sub_pd(a, b)
#define HVADD(a, b) _mm_add_pd(a, b)
#define HVFMADD(a, b, c) _mm_fmadd_pd(a, b, c)
#define HVGT(a, b) _mm_cmp_pd(a, b, _CMP_GT_OQ)
#define HVOR(a, b) _mm_or_pd(a, b)
#define HVAND(a, b) _mm_and_pd(a, b)
#define HVBLEND(a, b, mask) _mm_blendv_pd(a, b, mask)
#define HVANY(mask) _mm_movemask_pd(mask)
#define HVRATIO_SQRT(b, m, bits) VRATIO128_(b, m)
#define VHALF_LO 0x3
#define VRATIO128_(b, m) _mm_mul_pd(_mm_div_pd(b, m), _mm_sqrt_pd(m))
#define VRATIO_SQRT(b, m, bits)                                                          \
    (((bits) & VHALF_LO) && ((bits) & ~VHALF_LO)                                          \
         ? _mm256_mul_pd(_mm256_div_pd(b, m), _mm256_sqrt_pd(m))                          \
     : ((bits) & VHALF_LO)                                                                \
         ? _mm256_castpd128_pd256(                                                        \
               VRATIO128_(_mm256_castpd256_pd128(b), _mm256_castpd256_pd128(m)))          \
         : _mm256_insertf128_pd(                                                          \
               b, VRATIO128_(_mm256_extractf128_pd(b, 1), _mm256_extractf128_pd(m, 1)), 1))
/* by 128-bit halves (rows 0 and 2 from ab0 and cd0, 1 and 3 from ab1 and cd1): no
 * cross-lane shuffle, which Zen 1 runs as 8 micro-ops */
#define VSTORE_QUADS(q, a, b, c, d)                                                      \
    do {                                                                             \
        __m256d ab0_ = _mm256_unpacklo_pd(a, b), ab1_ = _mm256_unpackhi_pd(a, b);     \
        __m256d cd0_ = _mm256_unpacklo_pd(c, d), cd1_ = _mm256_unpackhi_pd(c, d);     \
        _mm256_storeu2_m128d((q) + 8, (q), ab0_);                                    \
        _mm256_storeu2_m128d((q) + 10, (q) + 2, cd0_);                               \
        _mm256_storeu2_m128d((q) + 12, (q) + 4, ab1_);                               \
        _mm256_storeu2_m128d((q) + 14, (q) + 6, cd1_);                               \
    } while (0)
#endif
#elif defined(WRC_SIMD_SSE2)
#include <emmintrin.h>
#if defined(WRC_SIMD_FLOAT)
typedef __m128 V;
#define VW 4
#define VSET1(x) _mm_set1_ps(x)
#define VLOADU(p) _mm_loadu_ps(p)
#define VSTOREU(p, v) _mm_storeu_ps(p, v)
#define VADD(a, b) _mm_add_ps(a, b)
#define VSUB(a, b) _mm_sub_ps(a, b)
#define VMUL(a, b) _mm_mul_ps(a, b)
#define VDIV(a, b) _mm_div_ps(a, b)
#define VSQRT(a) _mm_sqrt_ps(a)
#define VFMADD(a, b, c) _mm_add_ps(_mm_mul_ps(a, b), c)
#define VGT(a, b) _mm_cmpgt_ps(a, b)
#define VOR(a, b) _mm_or_ps(a, b)
#define VAND(a, b) _mm_and_ps(a, b)
#define VBLEND(a, b, mask) _mm_or_ps(_mm_and_ps(mask, b), _mm_andnot_ps(mask, a))
#define VANY(mask) _mm_movemask_ps(mask)
#define VRATIO_SQRT(b, m, bits) VMUL(VDIV(b, m), VSQRT(m))
#define VSTORE_QUADS(q, a, b, c, d)                                                      \
    do {                                                                             \
        __m128 r0_ = (a), r1_ = (b), r2_ = (c), r3_ = (d);                           \
        _MM_TRANSPOSE4_PS(r0_, r1_, r2_, r3_);                                       \
        _mm_storeu_ps((q), r0_);                                                     \
        _mm_storeu_ps((q) + 4, r1_);                                                 \
        _mm_storeu_ps((q) + 8, r2_);                                                 \
        _mm_storeu_ps((q) + 12, r3_);                                                \
    } while (0)
#else
typedef __m128d V;
#define VW 2
#define VSET1(x) _mm_set1_pd(x)
#define VLOADU(p) _mm_loadu_pd(p)
#define VSTOREU(p, v) _mm_storeu_pd(p, v)
#define VADD(a, b) _mm_add_pd(a, b)
#define VSUB(a, b) _mm_sub_pd(a, b)
#define VMUL(a, b) _mm_mul_pd(a, b)
#define VDIV(a, b) _mm_div_pd(a, b)
#define VSQRT(a) _mm_sqrt_pd(a)
#define VFMADD(a, b, c) _mm_add_pd(_mm_mul_pd(a, b), c)
#define VGT(a, b) _mm_cmpgt_pd(a, b)
#define VOR(a, b) _mm_or_pd(a, b)
#define VAND(a, b) _mm_and_pd(a, b)
#define VBLEND(a, b, mask) _mm_or_pd(_mm_and_pd(mask, b), _mm_andnot_pd(mask, a))
#define VANY(mask) _mm_movemask_pd(mask)
#define VRATIO_SQRT(b, m, bits) VMUL(VDIV(b, m), VSQRT(m))
#define VSTORE_QUADS(q, a, b, c, d)                                                      \
    do {                                                                             \
        _mm_storeu_pd((q), _mm_unpacklo_pd(a, b));                                   \
        _mm_storeu_pd((q) + 2, _mm_unpacklo_pd(c, d));                               \
        _mm_storeu_pd((q) + 4, _mm_unpackhi_pd(a, b));                               \
        _mm_storeu_pd((q) + 6, _mm_unpackhi_pd(c, d));                               \
    } while (0)
#endif
#else
/* scalar lanes: the same kernel, one row at a time, for any processor */
typedef REAL V;
#define VW 1
#define VSET1(x) ((REAL)(x))
#define VLOADU(p) (*(p))
#define VSTOREU(p, v) (*(p) = (v))
#define VADD(a, b) ((a) + (b))
#define VSUB(a, b) ((a) - (b))
#define VMUL(a, b) ((a) * (b))
#define VDIV(a, b) ((a) / (b))
#define VSQRT(a) SQRT(a)
#define VFMADD(a, b, c) ((a) * (b) + (c))
#define VGT(a, b) ((REAL)((a) > (b))) /* 1 or 0 */
#define VOR(a, b) ((REAL)((a) != 0 || (b) != 0))
#define VAND(a, b) ((a) != 0 ? (b) : (REAL)0)
#define VBLEND(a, b, mask) ((mask) != 0 ? (b) : (a))
#define VANY(mask) ((mask) != 0)
#define VRATIO_SQRT(b, m, bits) VMUL(VDIV(b, m), VSQRT(m))
#define VSTORE_QUADS(q, a, b, c, d) ((q)[0] = (a), (q)[1] = (b), (q)[2] = (c), (q)[3] = (d))
#endif
#ifndef HVW /* no narrower vector: pass 1 at the full width */
typedef V HVT;
#define HVW VW
#define HVSET1(x) VSET1(x)
#define HVLOADU(p) VLOADU(p)
#define HVSTOREU(p, v) VSTOREU(p, v)
#define HVMUL(a, b) VMUL(a, b)
#define HVSUB(a, b) VSUB(a, b)
#define HVADD(a, b) VADD(a, b)
#define HVFMADD(a, b, c) VFMADD(a, b, c)
#define HVGT(a, b) VGT(a, b)
#define HVOR(a, b) VOR(a, b)
#define HVAND(a, b) VAND(a, b)
#define HVBLEND(a, b, mask) VBLEND(a, b, mask)
#define HVANY(mask) VANY(mask)
#define HVRATIO_SQRT(b, m, bits) VRATIO_SQRT(b, m, bits)
#endif
