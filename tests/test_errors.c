/* SPDX-License-Identifier: Apache-2.0 */
#define _POSIX_C_SOURCE 200809L /* setenv */
/* Bad input: every refusal has its documented status, names the field, and leaves the
 * outputs untouched. Also the status strings, the version and backend selection. */
#include <stdlib.h>

#include "test_util.h"

static wrc_solver *serial(void)
{
    wrc_options o;
    wrc_options_init(&o);
    o.backend = "serial";
    wrc_solver *s;
    assert_int_equal(wrc_solver_create(&o, &s, NULL), WRC_OK);
    return s;
}

/* Solves one contact expected to fail; checks status, field and untouched output. */
static void expect_refused(wrc_solver *s, const wrc_contact *c, wrc_status want,
                           const char *field)
{
    wrc_result r, sentinel;
    memset(&r, 0x33, sizeof r);
    memset(&sentinel, 0x33, sizeof sentinel);
    wrc_status got = wrc_solve(s, c, 1, &r, NULL);
    const wrc_error *e = wrc_solver_last_error(s);
    if (got != want || strcmp(e->field, field) != 0)
        print_error("want %s on '%s', got %s on '%s': %s\n", wrc_status_name(want), field,
                    wrc_status_name(got), e->field, e->message);
    assert_int_equal(got, want);
    assert_string_equal(e->field, field);
    assert_non_null(strstr(e->message, field));
    assert_int_equal(e->status, want);
    assert_memory_equal(&r, &sentinel, sizeof r);
}

static void contact_fields_are_checked(void **state)
{
    (void)state;
    wrc_solver *s = serial();
    const double bad_numbers[] = {NAN, INFINITY, -INFINITY};
    for (int k = 0; k < 3; k++) {
        double v = bad_numbers[k];
        wrc_contact c = test_contact(0, 0, 0);
        c.load = v;
        expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].load");
        c = test_contact(0, 0, 0);
        c.young = v;
        expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].young");
        c = test_contact(0, 0, 0);
        c.poisson = v;
        expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].poisson");
        c = test_contact(0, 0, 0);
        c.friction = v;
        expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].friction");
        c = test_contact(v, 0, 0);
        expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].xi");
        c = test_contact(0, v, 0);
        expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].eta");
        c = test_contact(0, 0, v);
        expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].phi");
        c = test_contact(0, 0, 0);
        c.shear = v;
        expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].shear");
    }
    wrc_contact c = test_contact(0, 0, 0);
    c.load = 0.0;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].load");
    c.load = -5.0;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].load");
    c = test_contact(0, 0, 0);
    c.young = 0.0;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].young");
    c = test_contact(0, 0, 0);
    c.poisson = 0.5;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].poisson");
    c.poisson = -1.0;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].poisson");
    c.poisson = -0.2; /* a valid material, but beyond Kalker's table */
    expect_refused(s, &c, WRC_OUT_OF_RANGE, "contacts[0].poisson");
    c = test_contact(0, 0, 0);
    c.friction = -0.1;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].friction");
    wrc_solver_destroy(s);
}

static void geometry_is_checked(void **state)
{
    (void)state;
    wrc_solver *s = serial();
    wrc_contact c = test_contact(0, 0, 0);
    c.geometry.wheel_radius = 0.2; /* concave throat tighter than the rail: A + B < 0 */
    c.geometry.rail_radius = 0.3;
    c.geometry.rolling_radius = 10.0;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].geometry");
    c = test_contact(0, 0, 0);
    c.geometry.rolling_radius = NAN;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].geometry.rolling_radius");
    c = test_contact(0, 0, 0);
    c.geometry.rail_radius = -0.3;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].geometry.rail_radius");
    c = test_contact(0, 0, 0);
    c.geometry.kind = WRC_GEOMETRY_CURVATURES;
    c.geometry.curvature_a = -1.0;
    c.geometry.curvature_b = 0.5;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].geometry");
    c.geometry.curvature_a = 1.0;
    c.geometry.curvature_b = 200.0; /* a/b far beyond 10 */
    expect_refused(s, &c, WRC_OUT_OF_RANGE, "contacts[0].geometry");
    c.geometry.kind = (wrc_geometry_kind)42;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].geometry.kind");
    c.geometry.kind = WRC_GEOMETRY_SEMI_AXES;
    c.geometry.semi_axis_a = 0.006;
    c.geometry.semi_axis_b = 0.0;
    expect_refused(s, &c, WRC_INVALID_ARGUMENT, "contacts[0].geometry.semi_axis_b");
    c.geometry.semi_axis_b = 0.0001;
    expect_refused(s, &c, WRC_OUT_OF_RANGE, "contacts[0].geometry");
    wrc_solver_destroy(s);
}

/* A batch longer than the serial backend's chunk (256 contacts at 10x10) and than the
 * contacts its workspace holds prepared (1024, batch.c): it checks every contact before
 * writing anything, preparing the first 1024 from its checks, the rest a span at a time.
 * A refusal anywhere, in the first chunk, span or past them, leaves all results
 * untouched; a valid batch gives the bits of its contacts solved one at a time (the
 * preparation that wrc_solve of one contact runs is the same code, so equality is exact),
 * also at 20x20 (chunks of 204, spans of 1020 contacts) and under FASTSIM2. */
enum { BATCH_N = 2600 };
static void batch_contacts(wrc_contact *c)
{
    test_rng rng = {test_seed("a_batch_is_checked_whole", 15)};
    for (int k = 0; k < BATCH_N; k++) {
        c[k] = test_contact(rng_uniform(&rng, -2e-3, 2e-3), rng_uniform(&rng, -2e-3, 2e-3),
                            rng_uniform(&rng, -0.2, 0.2));
        c[k].load = rng_uniform(&rng, 20e3, 120e3);
        c[k].poisson = k % 3 ? 0.28 : 0.3;
        c[k].geometry.rail_radius = rng_uniform(&rng, 0.2, 0.4);
        if (k % 5 == 1) { /* the other two kinds too */
            c[k].geometry.kind = WRC_GEOMETRY_CURVATURES;
            c[k].geometry.curvature_a = rng_uniform(&rng, 0.8, 1.3);
            c[k].geometry.curvature_b = rng_uniform(&rng, 1.2, 2.5);
        } else if (k % 5 == 2) {
            c[k].geometry.kind = WRC_GEOMETRY_SEMI_AXES;
            c[k].geometry.semi_axis_a = rng_uniform(&rng, 4e-3, 7e-3);
            c[k].geometry.semi_axis_b = rng_uniform(&rng, 3e-3, 6e-3);
        }
    }
}

static void a_batch_is_checked_whole(void **state)
{
    (void)state;
    wrc_solver *s = serial();
    static wrc_contact c[BATCH_N];
    static wrc_result r[BATCH_N], sentinel[BATCH_N], one[BATCH_N];
    batch_contacts(c);
    const size_t bad_at[] = {0, 10, 255, 256, 300, 1023, 1024, 2100, BATCH_N - 1};
    for (size_t i = 0; i < sizeof bad_at / sizeof bad_at[0]; i++) {
        size_t k = bad_at[i];
        wrc_contact keep = c[k];
        int axes = c[k].geometry.kind == WRC_GEOMETRY_SEMI_AXES;
        if (axes)
            c[k].geometry.semi_axis_b = -1.0;
        else
            c[k].load = NAN;
        memset(r, 0x33, sizeof r);
        memset(sentinel, 0x33, sizeof sentinel);
        wrc_status got = wrc_solve(s, c, BATCH_N, r, NULL);
        char field[64];
        snprintf(field, sizeof field, "contacts[%zu].%s", k, axes ? "geometry.semi_axis_b" : "load");
        assert_int_equal(got, WRC_INVALID_ARGUMENT);
        assert_string_equal(wrc_solver_last_error(s)->field, field);
        assert_memory_equal(r, sentinel, sizeof r);
        c[k] = keep;
    }
    wrc_solver_destroy(s);
    for (int variant = 0; variant < 3; variant++) {
        wrc_options o;
        wrc_options_init(&o);
        o.backend = "serial";
        o.grid_x = o.grid_y = variant == 1 ? 20 : 10;
        o.theory = variant == 2 ? WRC_THEORY_FASTSIM2 : WRC_THEORY_FASTSIM;
        assert_int_equal(wrc_solver_create(&o, &s, NULL), WRC_OK);
        assert_int_equal(wrc_solve(s, c, BATCH_N, r, NULL), WRC_OK);
        for (int k = 0; k < BATCH_N; k++)
            assert_int_equal(wrc_solve(s, &c[k], 1, &one[k], NULL), WRC_OK);
        assert_memory_equal(r, one, sizeof r);
        wrc_solver_destroy(s);
    }
}

static void null_pointers_and_empty_batch(void **state)
{
    (void)state;
    wrc_solver *s = serial();
    wrc_contact c = test_contact(0, 0, 0);
    wrc_result r;
    assert_int_equal(wrc_solve(NULL, &c, 1, &r, NULL), WRC_NULL_POINTER);
    assert_int_equal(wrc_solve(s, NULL, 1, &r, NULL), WRC_NULL_POINTER);
    assert_string_equal(wrc_solver_last_error(s)->field, "contacts");
    assert_int_equal(wrc_solve(s, &c, 1, NULL, NULL), WRC_NULL_POINTER);
    assert_string_equal(wrc_solver_last_error(s)->field, "results");
    assert_int_equal(wrc_solve(s, &c, 0, &r, NULL), WRC_EMPTY_BATCH);
    assert_string_equal(wrc_solver_last_error(s)->field, "n");
    /* a success clears the error, all of it, and a second success leaves it clear (the
     * handle clears only what a failure wrote) */
    for (int call = 0; call < 2; call++) {
        assert_int_equal(wrc_solve(s, &c, 1, &r, NULL), WRC_OK);
        assert_int_equal(wrc_solver_last_error(s)->status, WRC_OK);
        assert_string_equal(wrc_solver_last_error(s)->field, "");
        assert_string_equal(wrc_solver_last_error(s)->message, "");
        assert_true(isnan(wrc_solver_last_error(s)->value));
    }
    wrc_solver_destroy(s);
    wrc_solver_destroy(NULL);
    assert_null(wrc_solver_last_error(NULL));

    wrc_hertz_result h;
    memset(&h, 0x11, sizeof h);
    wrc_hertz_result sentinel = h;
    wrc_error e;
    assert_int_equal(wrc_hertz(NULL, WRC_HERTZ_TABLE, &h, &e), WRC_NULL_POINTER);
    wrc_hertz_input in = {1e4, 2.1e11, 0.28, {0}};
    assert_int_equal(wrc_hertz(&in, WRC_HERTZ_TABLE, NULL, &e), WRC_NULL_POINTER);
    /* zero curvatures: A + B = 0 */
    assert_int_equal(wrc_hertz(&in, WRC_HERTZ_TABLE, &h, &e), WRC_INVALID_ARGUMENT);
    assert_non_null(strstr(e.message, "A + B"));
    in.geometry.curvature_a = 1;
    in.geometry.curvature_b = 1;
    in.poisson = 0.7;
    assert_int_equal(wrc_hertz(&in, WRC_HERTZ_TABLE, &h, &e), WRC_INVALID_ARGUMENT);
    assert_string_equal(e.field, "poisson");
    assert_memory_equal(&h, &sentinel, sizeof h);
}

static void options_are_checked(void **state)
{
    (void)state;
    wrc_options o;
    wrc_solver *s = (wrc_solver *)&o; /* must be reset to NULL on failure */
    wrc_error e;
    const int bad_grids[][2] = {{1, 10}, {10, 0}, {-3, 10}, {WRC_GRID_MAX + 1, 10}, {10, 100000}};
    const wrc_status want[] = {WRC_INVALID_ARGUMENT, WRC_INVALID_ARGUMENT, WRC_INVALID_ARGUMENT,
                               WRC_OUT_OF_RANGE, WRC_OUT_OF_RANGE};
    for (int k = 0; k < 5; k++) {
        wrc_options_init(&o);
        o.backend = "serial";
        o.grid_x = bad_grids[k][0];
        o.grid_y = bad_grids[k][1];
        assert_int_equal(wrc_solver_create(&o, &s, &e), want[k]);
        assert_null(s);
        assert_non_null(strstr(e.field, "grid"));
    }
    wrc_options_init(&o);
    o.backend = "quantum";
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_UNKNOWN_BACKEND);
    assert_non_null(strstr(e.message, "quantum"));
    wrc_options_init(&o);
    o.threads = -1;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_INVALID_ARGUMENT);
    assert_string_equal(e.field, "options.threads");
    wrc_options_init(&o);
    o.bound = (wrc_bound)7;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_INVALID_ARGUMENT);
    assert_int_equal(wrc_solver_create(NULL, &s, &e), WRC_NULL_POINTER);
    assert_int_equal(wrc_solver_create(&o, NULL, &e), WRC_NULL_POINTER);
    /* a device name is never cut (issue 11, class 10: a cut string changed its meaning) */
    char long_name[301];
    memset(long_name, 'x', 300);
    long_name[300] = '\0';
    wrc_options_init(&o);
    o.backend = "serial";
    o.device = long_name;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_INVALID_ARGUMENT);
    assert_null(s);
    assert_string_equal(e.field, "options.device");
    /* a theory the backend does not run is refused naming the option, never run as another */
    wrc_options_init(&o);
    o.backend = "fpgaemu";
    o.theory = WRC_THEORY_EXACT;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_UNSUPPORTED);
    assert_null(s);
    assert_string_equal(e.field, "options.theory");
    o.theory = (wrc_theory)9;
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_INVALID_ARGUMENT);
    assert_string_equal(e.field, "options.theory");
    /* a backend that is not built or cannot run is an error, never a silent fallback */
    for (size_t k = 0; k < wrc_backend_count(); k++) {
        wrc_backend_info info = {.struct_size = sizeof info};
        assert_int_equal(wrc_backend_query(k, &info), WRC_OK);
        if (info.available)
            continue;
        wrc_options_init(&o);
        o.backend = info.name;
        assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_BACKEND_UNAVAILABLE);
        assert_true(strlen(info.reason) > 0);
    }
    assert_int_equal(wrc_backend_query(wrc_backend_count(), NULL), WRC_NULL_POINTER);
}

static void auto_follows_the_environment(void **state)
{
    (void)state;
    wrc_options o;
    wrc_options_init(&o);
    wrc_solver *s;
    wrc_error e;
    setenv("WRC_BACKEND", "serial", 1);
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_OK);
    assert_string_equal(wrc_solver_backend(s), "serial");
    wrc_solver_destroy(s);
    setenv("WRC_BACKEND", "nonsense", 1);
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_UNKNOWN_BACKEND);
    assert_non_null(strstr(e.message, "WRC_BACKEND"));
    /* the variable overrides "auto" only */
    o.backend = "serial";
    assert_int_equal(wrc_solver_create(&o, &s, &e), WRC_OK);
    wrc_solver_destroy(s);
    unsetenv("WRC_BACKEND");
}

static void statuses_and_version(void **state)
{
    (void)state;
    static const wrc_status all[] = {
#define WRC_STATUS_LIST_(name, value, text) WRC_##name,
        WRC_STATUS_MAP(WRC_STATUS_LIST_)
#undef WRC_STATUS_LIST_
    };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
        assert_true(strncmp(wrc_status_name(all[i]), "WRC_", 4) == 0);
        assert_true(strlen(wrc_status_string(all[i])) > 5);
        for (size_t j = 0; j < i; j++)
            assert_true(strcmp(wrc_status_name(all[i]), wrc_status_name(all[j])) != 0);
    }
    assert_int_equal(WRC_OK, 0);
    assert_string_equal(wrc_status_name(WRC_INVALID_ARGUMENT), "WRC_INVALID_ARGUMENT");
    assert_string_equal(wrc_status_name((wrc_status)12345), "WRC_UNKNOWN_STATUS");
    assert_int_equal(wrc_version_number(), WRC_VERSION_NUMBER);
    assert_string_equal(wrc_version(), WRC_VERSION_STRING);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(contact_fields_are_checked),
        cmocka_unit_test(geometry_is_checked),
        cmocka_unit_test(a_batch_is_checked_whole),
        cmocka_unit_test(null_pointers_and_empty_batch),
        cmocka_unit_test(options_are_checked),
        cmocka_unit_test(auto_follows_the_environment),
        cmocka_unit_test(statuses_and_version),
    };
    return cmocka_run_group_tests_name("errors", tests, NULL, NULL);
}
