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

/* cbrt(x) within 1.25 ulp of the exact root (ulp: the spacing of the doubles at the exact
 * root; tests/test_hertz.c measures the worst over the whole range of doubles against the
 * cube in long double). How: x = m 2^(3q + r) with 1 <= m < 2 from the bits; y = cbrt(m)
 * by a polynomial (relative error E = 1.2310e-6) times cbrt(2^r) times 2^q; then one step
 * with the residual s = (x - y^3) (1/x) and the series cbrt(x) = y (1 - s)^(-1/3) =
 * y (1 + s/3 + 2 s^2/9 + 14 s^3/81 + ...) to s^2. The bound, with u = 2^-53 and the
 * result's error in ulps of the exact root c (u c < 1 ulp of c):
 * - 0.5: the last addition's rounding (where the result lies in the binade below c its
 *   ulp is half c's; where it rounds up into the binade above c it is the power of 2 next
 *   to c, nearer to c than the value before the rounding, so that this term and the
 *   others together stay under their sum);
 * - 0.6667: the residual's: fl(fl(y y) y) = y^3 (1 + eta), |eta| <= 2u/(1 - 2u); x - y^3
 *   is then exact (Sterbenz: y^3 within a factor 2 of x), so s is off by |eta| (1 - s) and
 *   a few u times |s| (the inverse, within 2u whether 1/x or den/num, and the product),
 *   2.00002 u in all, which the step divides by 3: (2.00002/3) u y;
 * - 0.079: the series cut after s^2: |s| <= 3 E (1 + E)^2 = 3.6930e-6, so the next terms
 *   are 14/81 |s|^3 (1 + 1e-5) = 8.71e-18 y, which is 0.0785 ulp (an ulp of c is more
 *   than u c = 1.11e-16 c);
 * - below 1e-4: the polynomial's own roundings and those of cbrt(2^r) and its product
 *   (under 1e-14 of y, which move s by 3e-14 and the cut terms by nothing visible) and the
 *   roundings of the correction itself (4u of a correction below 1.3e-6 y).
 * 0.5 + 0.6667 + 0.0785 + 0.0001 = 1.2453 <= 1.25. E is the polynomial's worst relative
 * error on [1, 2) (Remez, relative weight; tests/test_hertz.c measures it again, on a
 * grid fine enough that the error between its points adds under 1.3e-13). Exact cubes
 * need not give their roots exactly (the residual's rounding can be a whole ulp off).
 * Outside [2^-1000, 2^1000] (y^3 could leave the normal range) and for 0, negatives,
 * infinities and NaN: libm's cbrt. */
static inline double wrc__cbrt_given_inverse(double x, double inv_x);

/* Its constants, shared with the preparation's lanes (prepare_avx2.c), which must give the
 * same bits: the polynomial's coefficients in m (minimax for the relative error on [1, 2],
 * degree 5, found in v = m - 1.5 and expanded in m: in m no subtraction on the chain, and
 * sum |c_k| 2^k = 6.63 keeps its roundings below 1e-14), its error bound, cbrt(2) and
 * cbrt(4), the series' terms. */
#define WRC_CBRT_C0 0x1.e4b0cc6cb5b93p-2
#define WRC_CBRT_C1 0x1.ad234f657ddc2p-1
#define WRC_CBRT_C2 (-0x1.e07d7d12673cep-2)
#define WRC_CBRT_C3 0x1.9f49a9505d20fp-3
#define WRC_CBRT_C4 (-0x1.9cc438da5a897p-5)
#define WRC_CBRT_C5 0x1.5e85ba6411e36p-8
#define WRC_CBRT_POLY_ERROR 1.2310e-6 /* E above, a bound (the Remez level is 1.23096e-6) */
#define WRC_CBRT_BOUND_ULPS 1.25
#define WRC_CBRT_2 1.2599210498948731648
#define WRC_CBRT_4 1.5874010519681994748
#define WRC_CBRT_S1 (1.0 / 3.0)
#define WRC_CBRT_S2 (2.0 / 9.0)
#define WRC_CBRT_LO 0x1p-1000 /* outside [LO, HI]: libm's cbrt */
#define WRC_CBRT_HI 0x1p1000
static inline double wrc__cbrt(double x)
{
    return wrc__cbrt_given_inverse(x, 1.0 / x);
}

/* The guess y of cbrt(x), within E + 1e-14 relative, x inside [WRC_CBRT_LO, WRC_CBRT_HI]. */
static inline double wrc__cbrt_guess(double x)
{
    static const double root_of_2_to[3] = {1.0, WRC_CBRT_2, WRC_CBRT_4};
#if defined(__SSE2__)
    /* The same operations on the bits in the vector register that holds x (no round trip
     * through a general register on the mantissa's chain: about 10 cycles fewer). */
    const __m128i bits = _mm_castpd_si128(_mm_set_sd(x));
    const __m128i t = _mm_add_epi64(_mm_srli_epi64(bits, 52), _mm_set1_epi64x(2046));
    /* t / 3 as (t 43691) >> 17: 3 * 43691 = 2^17 + 1, so with t = 3 q + r,
     * t 43691 = q 2^17 + q + 43691 r, and q + 43691 r < 2^17 (q <= 1364): q exact for
     * t < 2^17 (t <= 4093), and r in the low 17 bits, which are q < 2^11 for r = 0,
     * 43691 + q < 2^16 with bit 15 set for r = 1, 87382 + q with bit 16 set and bit 15
     * clear for r = 2: r = (t 43691 >> 15) & 3 */
    const __m128i product = _mm_mul_epu32(t, _mm_set1_epi64x(43691));
    const __m128i q = _mm_srli_epi64(product, 17);
    const int r = _mm_cvtsi128_si32(_mm_srli_epi64(product, 15)) & 3;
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
    /* cbrt(m) on [1, 2): two chains of half the degree */
    const double m2 = m * m;
    const double p = (WRC_CBRT_C0 + WRC_CBRT_C1 * m) +
                     m2 * ((WRC_CBRT_C2 + WRC_CBRT_C3 * m) + m2 * (WRC_CBRT_C4 + WRC_CBRT_C5 * m));
    /* p (cbrt(2^r) 2^q): the same bits as (p cbrt(2^r)) 2^q (2^q scales exactly), one
     * multiplication fewer after the polynomial */
    return p * (root_of_2_to[r] * scale);
}

/* The same with inv_x = 1/x within 2 ulps (as den/num for x = num/den: its error enters
 * the result 4e-6 times reduced), so that a loop of cube roots need not wait on a
 * division. */
static inline double wrc__cbrt_given_inverse(double x, double inv_x)
{
    if (!(x >= WRC_CBRT_LO && x <= WRC_CBRT_HI))
        return cbrt(x);
    const double y = wrc__cbrt_guess(x);
    const double s = (x - y * y * y) * inv_x;
    return y + y * s * (WRC_CBRT_S1 + s * WRC_CBRT_S2);
}

#endif
