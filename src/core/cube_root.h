/* SPDX-License-Identifier: Apache-2.0 */
/* A cube root for the Hertz part, without the frexp/ldexp calls of libm's cbrt (which were
 * a third of the Hertz part's time). Inline: it runs once for every contact of every
 * solve. */
#ifndef WRC_CUBE_ROOT_H
#define WRC_CUBE_ROOT_H

#include <math.h>
#include <stdint.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* cbrt(x) within 0.5 ulp plus the error of one last step (tests/test_hertz.c measures the
 * worst over the whole range of doubles, in ulps; an exact cube gives its root exactly).
 * How: x = m 2^(3q + r) with 1 <= m < 2 from the bits; cbrt(m) by a polynomial (relative
 * error 1.8e-6) times cbrt(2^r) times 2^q; that guess y rounded to 17 bits, so that y^3 is
 * exact and d = x - y^3 too (Sterbenz: y^3 is within a factor 2 of x); then
 * cbrt(x) = y (1 - s)^(-1/3) with s = d / x, |s| < 2e-5, by the series to s^3 (the next
 * term is below 1e-19 y). Outside [2^-1000, 2^1000] (y^3 could leave the normal range)
 * and for 0, negatives, infinities and NaN: libm's cbrt. */
static inline double wrc__cbrt_given_inverse(double x, double inv_x);

/* Its constants, shared with the preparation's lanes (prepare_avx2.c), which must give the
 * same bits: the polynomial's coefficients, cbrt(2) and cbrt(4), the series' terms. */
#define WRC_CBRT_P0 1.1447129481629714
#define WRC_CBRT_P1 0.127190822812266
#define WRC_CBRT_P2 (-0.014109073670682443)
#define WRC_CBRT_P3 0.0026107903428057204
#define WRC_CBRT_P4 (-0.000641948171379821)
#define WRC_CBRT_P5 0.00015852979140706935
/* The polynomial in v = m - 1.5 = u / 2, its coefficients scaled by powers of 2 (exactly)
 * so that it gives the bits of the one in u, without the multiplication by 2 on the chain:
 * p = (P0 + 2 P1 v) + v^2 ((4 P2 + 8 P3 v) + v^2 (16 P4 + 32 P5 v)), u^2 = 4 fl(v^2). */
#define WRC_CBRT_V1 (2.0 * WRC_CBRT_P1)
#define WRC_CBRT_V2 (4.0 * WRC_CBRT_P2)
#define WRC_CBRT_V3 (8.0 * WRC_CBRT_P3)
#define WRC_CBRT_V4 (16.0 * WRC_CBRT_P4)
#define WRC_CBRT_V5 (32.0 * WRC_CBRT_P5)
#define WRC_CBRT_2 1.2599210498948731648
#define WRC_CBRT_4 1.5874010519681994748
#define WRC_CBRT_S1 (1.0 / 3.0)
#define WRC_CBRT_S2 (2.0 / 9.0)
#define WRC_CBRT_S3 (14.0 / 81.0)
#define WRC_CBRT_LO 0x1p-1000 /* outside [LO, HI]: libm's cbrt */
#define WRC_CBRT_HI 0x1p1000
static inline double wrc__cbrt(double x)
{
    return wrc__cbrt_given_inverse(x, 1.0 / x);
}

/* The guess y of cbrt(x) rounded to 17 bits, x inside [WRC_CBRT_LO, WRC_CBRT_HI]. */
static inline double wrc__cbrt_guess(double x)
{
    static const double root_of_2_to[3] = {1.0, WRC_CBRT_2, WRC_CBRT_4};
#if defined(__SSE2__)
    /* The same operations on the bits in the vector register that holds x (no round trip
     * through a general register on the mantissa's chain: about 10 cycles fewer). */
    const __m128i bits = _mm_castpd_si128(_mm_set_sd(x));
    const __m128i t = _mm_add_epi64(_mm_srli_epi64(bits, 52), _mm_set1_epi64x(2046));
    /* t / 3 as (t 43691) >> 17: 3 * 43691 = 2^17 + 1, exact for t < 2^17 (t <= 4093) */
    const __m128i q = _mm_srli_epi64(_mm_mul_epu32(t, _mm_set1_epi64x(43691)), 17);
    const int r = _mm_cvtsi128_si32(_mm_sub_epi64(t, _mm_add_epi64(q, _mm_add_epi64(q, q))));
    const __m128i m_bits = _mm_or_si128(_mm_and_si128(bits, _mm_set1_epi64x(0x000FFFFFFFFFFFFFll)),
                                        _mm_set1_epi64x(0x3FF0000000000000ll));
    const double m = _mm_cvtsd_f64(_mm_castsi128_pd(m_bits));
    const double scale = _mm_cvtsd_f64(_mm_castsi128_pd(_mm_slli_epi64(q, 52)));
#else
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    const unsigned t = (unsigned)(bits >> 52) + 2046u; /* e + 3 * 1023, e = exponent of x */
    const unsigned q = t / 3u;                         /* floor(e / 3) + 1023 */
    const unsigned r = t - 3u * q;                     /* e - 3 floor(e / 3) */
    const uint64_t m_bits = (bits & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull;
    const uint64_t scale_bits = (uint64_t)q << 52;
    double m, scale;
    memcpy(&m, &m_bits, sizeof m);
    memcpy(&scale, &scale_bits, sizeof scale);
#endif
    /* cbrt(m) on [1, 2): the Chebyshev interpolant at 6 nodes, in u = 2 m - 3, evaluated
     * in v = m - 1.5 (exact) with the same bits (WRC_CBRT_V1..5) */
    const double v = m - 1.5, v2 = v * v;
    const double p = (WRC_CBRT_P0 + WRC_CBRT_V1 * v) +
                     v2 * ((WRC_CBRT_V2 + WRC_CBRT_V3 * v) + v2 * (WRC_CBRT_V4 + WRC_CBRT_V5 * v));
    /* p (cbrt(2^r) 2^q): the same bits as (p cbrt(2^r)) 2^q (2^q scales exactly), one
     * multiplication fewer after the polynomial */
    double y = p * (root_of_2_to[r] * scale);
#if defined(__SSE2__)
    __m128i y_bits = _mm_castpd_si128(_mm_set_sd(y));
    y_bits = _mm_and_si128(_mm_add_epi64(y_bits, _mm_set1_epi64x(1ll << 35)),
                           _mm_set1_epi64x(~((1ll << 36) - 1))); /* 17 significant bits, rounded */
    return _mm_cvtsd_f64(_mm_castsi128_pd(y_bits));
#else
    memcpy(&bits, &y, sizeof bits);
    bits = (bits + (1ull << 35)) & ~((1ull << 36) - 1); /* 17 significant bits, rounded */
    memcpy(&y, &bits, sizeof y);
    return y;
#endif
}

/* The same with inv_x = 1/x within a few ulps (its error enters the result 1e-5 times
 * reduced), so that a loop of cube roots need not wait on a division. */
static inline double wrc__cbrt_given_inverse(double x, double inv_x)
{
    if (!(x >= WRC_CBRT_LO && x <= WRC_CBRT_HI))
        return cbrt(x);
    const double y = wrc__cbrt_guess(x);
    const double s = (x - y * y * y) * inv_x;
    return y + y * s * (WRC_CBRT_S1 + s * (WRC_CBRT_S2 + s * WRC_CBRT_S3));
}

#endif
