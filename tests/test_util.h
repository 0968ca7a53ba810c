/* Shared helpers of the cmocka tests: explicit tolerances and seeded randomness. */
#ifndef WRC_TEST_UTIL_H
#define WRC_TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>
#include <wrc/wrc.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* |got - want| <= atol + rtol |want|, with both numbers printed on failure. */
#define assert_close(got, want, rtol, atol) \
    assert_close_impl((got), (want), (rtol), (atol), #got, __FILE__, __LINE__)

static inline void assert_close_impl(double got, double want, double rtol, double atol,
                                     const char *what, const char *file, int line)
{
    double err = fabs(got - want);
    if (!(err <= atol + rtol * fabs(want))) {
        print_error("%s:%d: %s = %.17g, want %.17g (error %.3g > atol %.3g + rtol %.3g)\n", file,
                    line, what, got, want, err, atol, rtol);
        _fail(file, line);
    }
}

/* A small deterministic generator (splitmix64); tests print their seeds. */
typedef struct test_rng {
    uint64_t state;
} test_rng;

static inline double rng_uniform(test_rng *r, double lo, double hi)
{
    uint64_t z = (r->state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * ((double)(z >> 11) / 9007199254740992.0);
}

/* A typical wheel-rail contact: steel, f = 0.3, curvatures of R = 0.46 m on a 0.3 m crown. */
static inline wrc_contact test_contact(double xi, double eta, double phi)
{
    wrc_contact c;
    wrc_contact_init(&c);
    c.load = 60e3;
    c.young = 2.1e11;
    c.poisson = 0.28;
    c.friction = 0.3;
    c.geometry.kind = WRC_GEOMETRY_RADII;
    c.geometry.rolling_radius = 0.46;
    c.geometry.wheel_radius = INFINITY;
    c.geometry.rail_radius = 0.3;
    c.xi = xi;
    c.eta = eta;
    c.phi = phi;
    return c;
}

#endif
