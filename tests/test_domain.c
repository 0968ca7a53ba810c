/* SPDX-License-Identifier: Apache-2.0 */
/* Issue 11, the library's classes: each example of the issue and more members of its class,
 * on every backend this machine has, in both precisions. Each test failed before the fix
 * (a crash, a NaN or inf with WRC_OK, |F| > f N, a multi-gigabyte allocation, a wrong
 * field or status) and passes after it. */
#include <limits.h>
#include <stdlib.h>

#include <wrc/experimental.h> /* wrc_fpgaemu_tasks */

#include "test_util.h"
#include "domain_check.h"
#include "internal.h"
#include "../fpgaemu/program.h"

/* The backends and precisions to run on: every available one, fpgaemu always in float. */
typedef struct variant {
    const char *backend;
    wrc_precision precision;
    wrc_kernel kernel;
} variant;

static const variant variants[] = {
    {"serial", WRC_PRECISION_DOUBLE, WRC_KERNEL_AUTO},
    {"serial", WRC_PRECISION_FLOAT, WRC_KERNEL_AUTO},
    {"serial", WRC_PRECISION_DOUBLE, WRC_KERNEL_REFERENCE},
    {"serial", WRC_PRECISION_FLOAT, WRC_KERNEL_REFERENCE},
    {"serial", WRC_PRECISION_DOUBLE, WRC_KERNEL_GENERIC},
    {"serial", WRC_PRECISION_FLOAT, WRC_KERNEL_GENERIC},
    {"openmp", WRC_PRECISION_DOUBLE, WRC_KERNEL_AUTO},
    {"openmp", WRC_PRECISION_FLOAT, WRC_KERNEL_AUTO},
    {"opencl", WRC_PRECISION_DOUBLE, WRC_KERNEL_AUTO},
    {"opencl", WRC_PRECISION_FLOAT, WRC_KERNEL_AUTO},
    {"fpgaemu", WRC_PRECISION_FLOAT, WRC_KERNEL_AUTO},
};
enum { N_VARIANTS = sizeof variants / sizeof variants[0] };

static int available(const char *name)
{
    for (size_t k = 0; k < wrc_backend_count(); k++) {
        wrc_backend_info info = {.struct_size = sizeof info};
        wrc_backend_query(k, &info);
        if (strcmp(info.name, name) == 0)
            return info.available;
    }
    return 0;
}

/* A solver of variant v, or NULL where its backend is not available here. */
static wrc_solver *make(const variant *v, int grid_x, int grid_y)
{
    if (!available(v->backend))
        return NULL;
    wrc_options o;
    wrc_options_init(&o);
    o.backend = v->backend;
    o.precision = v->precision;
    o.kernel = v->kernel;
    o.grid_x = grid_x;
    o.grid_y = grid_y;
    wrc_solver *s = NULL;
    wrc_error e;
    if (wrc_solver_create(&o, &s, &e) != WRC_OK)
        print_error("%s: %s\n", v->backend, e.message);
    assert_non_null(s);
    return s;
}

/* c must be refused on every variant with `want` naming `field`, the result untouched. */
static void refused_everywhere(const wrc_contact *c, wrc_status want, const char *field)
{
    for (int i = 0; i < N_VARIANTS; i++) {
        wrc_solver *s = make(&variants[i], 10, 10);
        if (!s)
            continue;
        wrc_result r, sentinel;
        memset(&r, 0x5a, sizeof r);
        memset(&sentinel, 0x5a, sizeof sentinel);
        wrc_status got = wrc_solve(s, c, 1, &r, NULL);
        const wrc_error *e = wrc_solver_last_error(s);
        if (got != want || strcmp(e->field, field) != 0)
            print_error("%s: want %s on %s, got %s on %s: %s\n", variants[i].backend,
                        wrc_status_name(want), field, wrc_status_name(got), e->field,
                        e->message);
        assert_int_equal(got, want);
        assert_string_equal(e->field, field);
        assert_non_null(strstr(e->message, field));
        assert_memory_equal(&r, &sentinel, sizeof r);
        wrc_solver_destroy(s);
    }
}

/* c must solve on every variant (and the fpgaemu emulation) and keep the promise. */
static void solved_everywhere(const wrc_contact *c)
{
    for (int i = 0; i < N_VARIANTS; i++) {
        wrc_solver *s = make(&variants[i], 10, 10);
        if (!s)
            continue;
        wrc_result r;
        wrc_status got = wrc_solve(s, c, 1, &r, NULL);
        if (got != WRC_OK)
            print_error("%s: %s\n", variants[i].backend, wrc_solver_last_error(s)->message);
        assert_int_equal(got, WRC_OK);
        wrc_options used = {.struct_size = sizeof used};
        wrc_solver_options(s, &used);
        char why[160];
        int ok = domain_result_ok(c, &r, 10, 10, used.precision, why, sizeof why);
        if (!ok)
            print_error("%s %s: %s\n", variants[i].backend,
                        used.precision == WRC_PRECISION_FLOAT ? "float" : "double", why);
        assert_true(ok);
        wrc_solver_destroy(s);
    }
}

static wrc_contact curvatures(double A, double B)
{
    wrc_contact c = test_contact(1e-3, 0, 0);
    c.geometry.kind = WRC_GEOMETRY_CURVATURES;
    c.geometry.curvature_a = A;
    c.geometry.curvature_b = B;
    return c;
}

static wrc_contact semi_axes(double a, double b)
{
    wrc_contact c = test_contact(1e-3, 0, 0);
    c.geometry.kind = WRC_GEOMETRY_SEMI_AXES;
    c.geometry.semi_axis_a = a;
    c.geometry.semi_axis_b = b;
    return c;
}

/* Class 1: Hertz semi-axes that overflow or underflow gave a NaN a/b, which the Kalker
 * lookup turned into an index far outside its table (SEGV on serial, openmp, opencl). */
static void class1_hertz_overflow_is_refused(void **state)
{
    (void)state;
    wrc_contact c = curvatures(1.08, 1.67);
    c.load = 1e308; /* the example */
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].load");
    c = curvatures(1.08, 1.67);
    c.young = 1e-310;
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].young");
    c = test_contact(1e-3, 0, 0);
    c.geometry.rolling_radius = 1e-310;
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].geometry.rolling_radius");
    c = curvatures(1e300, 1e300);
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].geometry.curvature_a");
    /* members of the class: each field alone at the edge of overflow or underflow */
    c = curvatures(1.08, 1e-300);
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].geometry.curvature_b");
    c = test_contact(1e-3, 0, 0);
    c.geometry.rail_radius = 1e-300;
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].geometry.rail_radius");
    c = curvatures(1.08, 1.67);
    c.load = 5e-324;
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].load");
    /* a load in range on a soft, flat body: the Hertz semi-axes (c0 = 112 m) would leave
     * the domain, though every field alone is in range */
    c = curvatures(WRC_CURVATURE_MIN, WRC_CURVATURE_MIN);
    c.load = 1e9;
    c.young = 1e7;
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].load");
}

/* The guards themselves: a NaN never becomes an index (the lookups clamp it to row 0). */
static void class1_indices_are_guarded_against_nan(void **state)
{
    (void)state;
    wrc_creep_coefficients k;
    wrc__kalker_lookup(NAN, 1.0, 0.28, &k);
    wrc__kalker_lookup(1.0, NAN, 0.28, &k);
    wrc__kalker_lookup(INFINITY, INFINITY, 0.28, &k);
    wrc__kalker_lookup(1e300, 1e-300, 0.28, &k); /* clamped to the table's last row */
    assert_true(isfinite(k.c11) && isfinite(k.c22) && isfinite(k.c23));
    wrc_kalker_cache cache = {0};
    wrc__kalker_cached(&cache, NAN, NAN, 0.28, &k);
    double m, n, r;
    wrc__hertz_table_cos(NAN, &m, &n, &r);
    wrc__hertz_table_cos(-1e300, &m, &n, &r);
    wrc__hertz_table_cos(1e300, &m, &n, &r);
    assert_true(isfinite(m) && isfinite(n) && isfinite(r));
}

/* Class 2: fine in double, out of range in single precision (fpgaemu's Hertz): a NaN index
 * in the emulated table look-up. */
static void class2_float_range_is_refused(void **state)
{
    (void)state;
    wrc_contact c = semi_axes(1e-50, 1e-50);
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].geometry.semi_axis_a");
    c = curvatures(1e39, 1e39);
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].geometry.curvature_a");
    c = curvatures(1.08, 1.67);
    c.load = 1e39;
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].load");
    c = curvatures(1.08, 1.67);
    c.young = 1e-39;
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].young");
    /* the emulation's own entry point, which validates the same way */
    wrc_fpgaemu_config cfg;
    wrc_fpgaemu_config_init(&cfg);
    wrc_fpgaemu_report rep = {.struct_size = sizeof rep};
    wrc_error e;
    c = semi_axes(1e-50, 1e-50);
    assert_int_equal(wrc_fpgaemu_run(&cfg, 10, 10, WRC_BOUND_ELLIPTIC, &c, 1, &rep, NULL, &e),
                     WRC_OUT_OF_RANGE);
    assert_string_equal(e.field, "contacts[0].geometry.semi_axis_a");
    /* the emulated floor clamps a NaN (and +-inf) to the table, so the index stays inside */
    const float inputs[] = {NAN, INFINITY, -INFINITY, -1e30f, 1e30f};
    for (int i = 0; i < 5; i++) {
        program p;
        wrc__prog_init(&p);
        int x = wrc__prog_input(&p);
        int fl = wrc__prog_op(&p, OP_FLOOR, x, 3);
        int ld = wrc__prog_op4(&p, OP_LOAD, fl, 0, 1, 0);
        assert_false(p.failed);
        float regs[8];
        memcpy(regs, p.init, (size_t)p.n_regs * sizeof *regs);
        regs[x] = inputs[i];
        static const float table[4] = {10, 11, 12, 13};
        const float *const tables[1] = {table};
        wrc__prog_run(&p, regs, tables);
        assert_true(regs[fl] >= 0 && regs[fl] <= 3);
        assert_true(regs[ld] >= 10 && regs[ld] <= 13);
        wrc__prog_free(&p);
    }
}

/* Class 3: WRC_OK with NaN or inf results. */
static void class3_nan_results_are_refused(void **state)
{
    (void)state;
    wrc_contact c = test_contact(1e-3, 0, 0);
    c.shear = 1e308;
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].shear");
    c = test_contact(1e308, 0, 0);
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].xi");
    c = test_contact(0, -1e20, 0);
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].eta");
    c = test_contact(0, 0, 1e200);
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].phi");
    const double big[] = {1e155, 1e200, 1e300};
    for (int i = 0; i < 3; i++) {
        c = semi_axes(big[i], big[i]);
        refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].geometry.semi_axis_a");
    }
    c = semi_axes(6e-3, 1e-310);
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].geometry.semi_axis_b");
    /* semi-axes in range, but a pressure 3 N / (2 pi a b) whose traction bound overflows
     * single precision */
    c = semi_axes(WRC_SEMI_AXIS_MIN, WRC_SEMI_AXIS_MIN);
    c.load = 1e9;
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].load");
    /* float's much wider NaN range: load 1e-310 .. 1e-200, above 1e39, young >= 1e39 */
    const double loads[] = {1e-310, 1e-250, 1e-200, 2e39};
    for (int i = 0; i < 4; i++) {
        c = test_contact(1e-3, 0, 0);
        c.load = loads[i];
        refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].load");
    }
    c = test_contact(1e-3, 0, 0);
    c.young = 1e39;
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].young");
    c = test_contact(1e-3, 0, 0);
    c.friction = 1e-300; /* a bound whose square underflows */
    refused_everywhere(&c, WRC_OUT_OF_RANGE, "contacts[0].friction");
}

static void class3_hertz_and_creepages(void **state)
{
    (void)state;
    wrc_hertz_input in = {6e4, 2.1e11, 0.28, {0}};
    in.geometry.kind = WRC_GEOMETRY_CURVATURES;
    in.geometry.curvature_a = 1e300; /* gave a = b = 0 and p0 = inf with WRC_OK */
    in.geometry.curvature_b = 1e300;
    wrc_hertz_result h, sentinel;
    memset(&h, 0x5a, sizeof h);
    memset(&sentinel, 0x5a, sizeof sentinel);
    wrc_error e;
    assert_int_equal(wrc_hertz(&in, WRC_HERTZ_TABLE, &h, &e), WRC_OUT_OF_RANGE);
    assert_string_equal(e.field, "geometry.curvature_a");
    assert_memory_equal(&h, &sentinel, sizeof h);
    in.geometry.curvature_a = in.geometry.curvature_b = 1.5;
    in.load = 1e-320;
    assert_int_equal(wrc_hertz(&in, WRC_HERTZ_EXACT, &h, &e), WRC_OUT_OF_RANGE);
    assert_string_equal(e.field, "load");
    /* at the corners of its domain wrc_hertz gives finite, positive numbers */
    const double loads[] = {WRC_LOAD_MIN, WRC_LOAD_MAX}, youngs[] = {WRC_YOUNG_MIN, WRC_YOUNG_MAX};
    const double curv[] = {WRC_CURVATURE_MIN, WRC_CURVATURE_MAX};
    for (int i = 0; i < 8; i++) {
        in.load = loads[i & 1];
        in.young = youngs[(i >> 1) & 1];
        in.geometry.curvature_a = in.geometry.curvature_b = curv[i >> 2];
        assert_int_equal(wrc_hertz(&in, WRC_HERTZ_TABLE, &h, &e), WRC_OK);
        assert_true(isfinite(h.a) && h.a > 0 && isfinite(h.b) && h.b > 0);
        assert_true(isfinite(h.peak_pressure) && h.peak_pressure > 0 && isfinite(h.approach));
    }
    /* creepages: a tiny speed or a huge yaw rate gave +-inf */
    wrc_wheelset_state s = {30.0, 0.0, 0.0, 0.0, 0.0, 0.46, 0.75, {0.46, 0.46}, {0.05, 0.05}};
    wrc_creepage out[2], untouched[2];
    memset(out, 0x5a, sizeof out);
    memcpy(untouched, out, sizeof out);
    s.speed = 1e-320;
    assert_int_equal(wrc_wheelset_creepages(&s, out, &e), WRC_OUT_OF_RANGE);
    assert_string_equal(e.field, "speed");
    s.speed = 30.0;
    s.yaw_rate = 1e308;
    assert_int_equal(wrc_wheelset_creepages(&s, out, &e), WRC_OUT_OF_RANGE);
    assert_string_equal(e.field, "yaw_rate");
    assert_memory_equal(out, untouched, sizeof out);
    /* the worst corner of the state's domain stays finite */
    wrc_wheelset_state w = {WRC_SPEED_MIN, WRC_LATERAL_VELOCITY_MAX, WRC_YAW_MAX,
                            WRC_YAW_RATE_MAX, WRC_TRACK_CURVATURE_MAX, WRC_WHEEL_RADIUS_MIN,
                            WRC_HALF_GAUGE_MAX, {WRC_WHEEL_RADIUS_MAX, WRC_WHEEL_RADIUS_MIN},
                            {WRC_CONTACT_ANGLE_MAX, -WRC_CONTACT_ANGLE_MAX}};
    assert_int_equal(wrc_wheelset_creepages(&w, out, &e), WRC_OK);
    for (int k = 0; k < 2; k++)
        assert_true(isfinite(out[k].xi) && isfinite(out[k].eta) && isfinite(out[k].phi));
}

/* Class 4: once the numbers reach the denormal range hx*hx underflows and the slip test
 * let a traction over the bound through (|F| > f N by 6.6e8). Zero friction with a creepage
 * whose square underflows is the sharpest member: f N = 0, so any force is over. */
static void class4_no_force_over_the_bound(void **state)
{
    (void)state;
    const double tiny[] = {1e-300, 1e-160, 1e-30, 1e-20, 4.9e-324};
    for (int i = 0; i < 5; i++) {
        wrc_contact c = test_contact(tiny[i], -tiny[i], 0);
        c.friction = 0;
        solved_everywhere(&c);
        c = test_contact(0, 0, tiny[i]);
        c.friction = 0;
        solved_everywhere(&c);
        /* the smallest friction with creepages near the float underflow */
        c = test_contact(tiny[i], tiny[i], tiny[i]);
        c.friction = WRC_FRICTION_MIN;
        solved_everywhere(&c);
    }
    /* the smallest bound the domain allows: f and the pressure at their minima */
    wrc_contact c = semi_axes(1.0, 1.0);
    c.load = 2.0 * M_PI * WRC_PRESSURE_MIN / 3.0 * 1.0001;
    c.friction = WRC_FRICTION_MIN;
    c.xi = 1e-20;
    c.eta = 10;
    solved_everywhere(&c);
}

/* Class 5: allocations sized from inputs are bounded: a status, never gigabytes. */
static void class5_memory_is_bounded(void **state)
{
    (void)state;
    wrc_options o;
    wrc_options_init(&o);
    o.backend = "fpgaemu";
    o.grid_x = o.grid_y = 4096; /* took 2.9 GB and 10 s */
    wrc_solver *s = NULL;
    wrc_error e;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_OUT_OF_RANGE);
    assert_null(s);
    assert_non_null(strstr(e.message, "WRC_FPGAEMU_MAX_SETS"));
    wrc_fpgaemu_config cfg;
    wrc_fpgaemu_config_init(&cfg);
    cfg.processors = 1;
    cfg.separate_rows = 1; /* took 7.2 GB */
    wrc_contact c = test_contact(1e-3, 0, 0);
    wrc_fpgaemu_report rep = {.struct_size = sizeof rep};
    assert_int_equal(wrc_fpgaemu_run(&cfg, 4096, 4096, WRC_BOUND_ELLIPTIC, &c, 1, &rep, NULL, &e),
                     WRC_OUT_OF_RANGE);
    assert_string_equal(e.field, "grid");
    /* just inside the limit it runs: 430 x 430 cells, about 22 sets a cell */
    cfg.processors = 2;
    cfg.separate_rows = 0;
    assert_int_equal(wrc_fpgaemu_run(&cfg, 430, 430, WRC_BOUND_ELLIPTIC, &c, 1, &rep, NULL, &e),
                     WRC_OK);
    /* wrc_fpgaemu_tasks with 100000 tasks of 4096 operand sets (took 16 GB) */
    enum { N = 100000 };
    int *types = calloc(N, sizeof *types), *a = malloc(N * sizeof *a), *b = malloc(N * sizeof *b);
    int *order = malloc(2 * N * sizeof *order);
    assert_true(types && a && b && order);
    for (int i = 0; i < N; i++)
        a[i] = b[i] = -1;
    double cycles = -1;
    wrc_fpgaemu_config_init(&cfg);
    assert_int_equal(wrc_fpgaemu_tasks(&cfg, types, a, b, N, 4096, order, &cycles, NULL),
                     WRC_OUT_OF_RANGE);
    assert_true(cycles == -1);
    assert_int_equal(wrc_fpgaemu_tasks(&cfg, types, a, b, N, 8, order, &cycles, NULL), WRC_OK);
    assert_true(isfinite(cycles) && cycles > 0);
    free(types);
    free(a);
    free(b);
    free(order);
}

/* Class 13: the error says it all. */
static void class13_error_detail(void **state)
{
    (void)state;
    wrc_error e;
    double m, n, r;
    assert_int_equal(wrc_hertz_coefficients(1.0, WRC_HERTZ_TABLE, &m, NULL, &r, &e),
                     WRC_NULL_POINTER);
    assert_string_equal(e.field, "n");
    assert_int_equal(wrc_hertz_coefficients(1.0, WRC_HERTZ_TABLE, &m, &n, NULL, &e),
                     WRC_NULL_POINTER);
    assert_string_equal(e.field, "r_approach");
    wrc_creep_coefficients k;
    assert_int_equal(wrc_kalker_coefficients(10.0000001, 0.28, &k, &e), WRC_OUT_OF_RANGE);
    assert_non_null(strstr(e.message, "10.0000001"));
    assert_int_equal(wrc_kalker_coefficients(0.09999999999999999, 0.28, &k, &e), WRC_OUT_OF_RANGE);
    assert_non_null(strstr(e.message, "0.09999999999999999"));
    wrc_contact c = test_contact(1e-3, 0, 0);
    wrc_fpgaemu_report rep = {.struct_size = sizeof rep};
    assert_int_equal(wrc_fpgaemu_run(NULL, 10, 10, WRC_BOUND_ELLIPTIC, &c, 1, &rep, NULL, &e),
                     WRC_NULL_POINTER);
    assert_string_equal(e.field, "config");
    /* the configuration's checks: every field bounded, names as the config's */
    wrc_fpgaemu_config cfg;
    wrc_fpgaemu_config_init(&cfg);
    cfg.iowr_per_set = INT_MAX / 2; /* overflowed a signed int and returned garbage with OK */
    assert_int_equal(wrc_fpgaemu_run(&cfg, 10, 10, WRC_BOUND_ELLIPTIC, &c, 1, &rep, NULL, &e),
                     WRC_INVALID_ARGUMENT);
    assert_string_equal(e.field, "fpgaemu.iowr_per_set");
    wrc_fpgaemu_config_init(&cfg);
    cfg.clock_hz = INFINITY;
    assert_int_equal(wrc_fpgaemu_run(&cfg, 10, 10, WRC_BOUND_ELLIPTIC, &c, 1, &rep, NULL, &e),
                     WRC_INVALID_ARGUMENT);
    assert_string_equal(e.field, "fpgaemu.clock_hz");
    cfg.clock_hz = 3.6e-304; /* found by the fuzzer: an infinite latency_s with WRC_OK */
    assert_int_equal(wrc_fpgaemu_run(&cfg, 10, 10, WRC_BOUND_ELLIPTIC, &c, 1, &rep, NULL, &e),
                     WRC_INVALID_ARGUMENT);
    wrc_fpgaemu_config_init(&cfg);
    cfg.latency_initial[WRC_FPU_SQRT] = INT_MAX;
    assert_int_equal(wrc_fpgaemu_run(&cfg, 10, 10, WRC_BOUND_ELLIPTIC, &c, 1, &rep, NULL, &e),
                     WRC_INVALID_ARGUMENT);
    assert_string_equal(e.field, "fpgaemu.latency_initial[3]");
    wrc_fpgaemu_config_init(&cfg);
    cfg.processors = -1; /* 0 is the documented WRC_FPGAEMU_PROCESSORS_BY_GRID; below: refused */
    assert_int_equal(wrc_fpgaemu_run(&cfg, 10, 10, WRC_BOUND_ELLIPTIC, &c, 1, &rep, NULL, &e),
                     WRC_INVALID_ARGUMENT);
    assert_string_equal(e.field, "fpgaemu.processors");
    /* a design through the solver that the grid cannot take is refused, naming the field
     * (the device string that once carried processors=0 is no more: fpgaemu refuses one) */
    wrc_options o;
    wrc_options_init(&o);
    o.backend = "fpgaemu";
    wrc_fpgaemu_config_init(&cfg);
    cfg.processors = 3;
    o.fpgaemu = &cfg;
    wrc_solver *s = NULL;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_INVALID_ARGUMENT);
    assert_null(s);
    assert_string_equal(e.field, "fpgaemu.processors");
    o.fpgaemu = NULL;
    o.device = "processors=0";
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_INVALID_ARGUMENT);
    assert_null(s);
}

/* Validation's fast path (a contact inside the domain) and the checks that name the
 * failing field agree, on the domain's edges and on values just outside them. */
static void fast_and_detailed_validation_agree(void **state)
{
    (void)state;
    uint64_t seed = 77;
    print_message("seed %llu\n", (unsigned long long)seed);
    const double nudge[] = {1.0, 1.0 - 1e-15, 1.0 + 1e-15, -1.0, 0.0, NAN};
    int inside = 0, total = 0;
    for (int k = 0; k < 20000; k++) {
        wrc_contact c = domain_sample(&seed);
        /* push one field across its edge now and then */
        double *fields[] = {&c.load, &c.young, &c.poisson, &c.shear, &c.friction, &c.xi,
                            &c.eta, &c.phi, &c.geometry.curvature_a, &c.geometry.curvature_b,
                            &c.geometry.rolling_radius, &c.geometry.wheel_radius,
                            &c.geometry.rail_radius, &c.geometry.semi_axis_a,
                            &c.geometry.semi_axis_b};
        uint64_t pick = domain_next(&seed);
        *fields[pick % 15] *= nudge[(pick >> 8) % 6];
        wrc_config cfg = {0};
        int fast = wrc__contact_in_domain(&c);
        wrc_status slow = wrc__validate_contact_detailed(&cfg, &c, 0, NULL);
        if (fast != (slow == WRC_OK))
            print_error("sample %d: fast %d, detailed %s\n", k, fast, wrc_status_name(slow));
        assert_int_equal(fast, slow == WRC_OK);
        inside += fast;
        total++;
    }
    print_message("%d of %d inside the domain\n", inside, total);
    assert_true(inside > total / 10 && inside < total);
}

/* The bounds behind the semi-axes check: Hertz's m and n inside Kalker's table. */
static void hertz_coefficients_bound_the_semi_axes(void **state)
{
    (void)state;
    double theta = acos(wrc__cos_theta_kalker_limit);
    for (int mode = 0; mode < 2; mode++) {
        double m, n, r;
        assert_int_equal(wrc_hertz_coefficients(theta, (wrc_hertz_mode)mode, &m, &n, &r, NULL),
                         WRC_OK);
        print_message("at a/b = 10 (%s): m = %.6f, n = %.6f\n", mode ? "exact" : "table", m, n);
        assert_true(m <= 4.02 && n >= 0.401); /* WRC_HERTZ_M_MAX, WRC_HERTZ_N_MIN in internal.h */
        assert_int_equal(wrc_hertz_coefficients(0.5 * M_PI, (wrc_hertz_mode)mode, &m, &n, &r, NULL),
                         WRC_OK);
        assert_true(m <= 4.02 && n >= 0.401);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(class1_hertz_overflow_is_refused),
        cmocka_unit_test(class1_indices_are_guarded_against_nan),
        cmocka_unit_test(class2_float_range_is_refused),
        cmocka_unit_test(class3_nan_results_are_refused),
        cmocka_unit_test(class3_hertz_and_creepages),
        cmocka_unit_test(class4_no_force_over_the_bound),
        cmocka_unit_test(class5_memory_is_bounded),
        cmocka_unit_test(class13_error_detail),
        cmocka_unit_test(hertz_coefficients_bound_the_semi_axes),
        cmocka_unit_test(fast_and_detailed_validation_agree),
    };
    return cmocka_run_group_tests_name("domain", tests, NULL, NULL);
}
