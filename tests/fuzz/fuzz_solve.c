/* SPDX-License-Identifier: Apache-2.0 */
/* Fuzz target: wrc_solver_create + wrc_solve on the host backends (serial, openmp,
 * fpgaemu), both precisions, with options and a batch of contacts from the bytes. OpenCL
 * is left out: PoCL compiles a kernel per handle (seconds under ASan) and its own
 * allocations are not ours to check; the conformance suite covers it on the same domain.
 * Promise: a refusal has a message and writes no result; WRC_OK gives finite results
 * within the friction limit (tests/domain_check.h). */
#include "fuzz_input.h"
#include "internal.h"

static const char *const backends[] = {"serial", "openmp", "fpgaemu", "auto", "nosuch"};

static void decode_options(fuzz_in *in, wrc_options *o, wrc_fpgaemu_config *design)
{
    wrc_options_init(o);
    o->backend = backends[fuzz_byte(in) % 5];
    o->grid_x = fuzz_int(in);
    o->grid_y = fuzz_int(in);
    uint8_t e = fuzz_byte(in);
    o->bound = (wrc_bound)(e & 3);             /* 2, 3: not a bound */
    o->precision = (wrc_precision)((e >> 2) & 1);
    o->form = (wrc_fastsim_form)((e >> 3) & 1);
    o->strategy = (wrc_strategy)((e >> 4) & 3); /* 3: not a strategy */
    o->kernel = (wrc_kernel)((e >> 6) & 3);
    if (fuzz_byte(in) & 1)
        o->hertz_mode = (wrc_hertz_mode)(fuzz_byte(in) % 3);
    o->threads = fuzz_byte(in) % 4;
    uint8_t d = fuzz_byte(in);
    if (d % 4 == 1) {
        wrc_fpgaemu_config_init(design); /* a typed design, any values */
        design->processors = fuzz_int(in);
        for (int t = 0; t < WRC_FPU_TYPES; t++)
            design->fpus[t] = fuzz_int(in);
        design->private_fpus = (d & 4) != 0;
        o->fpgaemu = design;
    } else if (d % 4 == 2) {
        o->device = "private"; /* a device string: refused by fpgaemu, a name part on opencl */
    }
}

/* The preparation in AVX2 lanes (src/core/prepare_avx2.c) on the batch: the same first
 * refused contact as the scalar fast test, and the scalar path's bits on those before it
 * (nothing to check where the CPU or the build has no lanes). */
static void lanes_agree(const wrc_contact *c, size_t n, wrc_hertz_mode mode)
{
    enum { MAX = 4 };
    wrc_options o;
    wrc_options_init(&o);
    o.kernel = WRC_KERNEL_AVX2;
    o.hertz_mode = mode == WRC_HERTZ_EXACT ? WRC_HERTZ_EXACT : WRC_HERTZ_TABLE;
    wrc_config cfg;
    if (n > MAX || wrc__config_from_options(&o, NULL, &cfg, NULL) != WRC_OK ||
        !wrc__prepare_in_lanes(&cfg))
        return;
    wrc_checked g[MAX];
    wrc_prepared got[MAX], want;
    wrc_kalker_cache lanes_cache = {0}, scalar_cache = {0};
    size_t first = wrc__first_refused(c, 0, n, g, 0);
    if (wrc__check_prepare(&cfg, c, 0, n, n, got, &lanes_cache) != first)
        fuzz_fail("the preparation's lanes and the scalar fast test refuse different contacts");
    for (size_t k = 0; k < first; k++) {
        wrc__prepare(&cfg, &c[k], &want, &scalar_cache);
        if (memcmp(&got[k], &want, sizeof want) != 0)
            fuzz_fail("the preparation's lanes and the scalar path give different bits");
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_in in = {data, size};
    wrc_options o;
    wrc_fpgaemu_config design;
    decode_options(&in, &o, &design);
    /* keep a run short: large grids only where they are refused at once (fpgaemu) */
    if ((long long)o.grid_x * o.grid_y > 300000 && strcmp(o.backend, "fpgaemu") != 0)
        return 0;
    wrc_solver *s = NULL;
    wrc_error e;
    wrc_status st = wrc_solver_create(&o, &s, &e);
    if (st != WRC_OK) {
        if (s || e.message[0] == '\0')
            fuzz_fail("a failed create left a handle or no message");
        if (st == WRC_OUT_OF_MEMORY)
            fuzz_fail("WRC_OUT_OF_MEMORY: an allocation sized from the options was attempted");
        return 0;
    }
    enum { MAX_BATCH = 4 };
    size_t n = 1 + fuzz_byte(&in) % MAX_BATCH;
    wrc_contact c[MAX_BATCH];
    for (size_t k = 0; k < n; k++) {
        c[k] = fuzz_contact(&in);
        /* validation's fast path agrees with the checks that name the field */
        wrc_config cfg = {0};
        int fast = wrc__contact_in_domain(&c[k]);
        if (fast != (wrc__validate_contact_detailed(&cfg, &c[k], k, NULL) == WRC_OK))
            fuzz_fail("validation's fast path and its detailed checks disagree");
    }
    lanes_agree(c, n, o.hertz_mode);
    wrc_result r[MAX_BATCH], sentinel[MAX_BATCH];
    memset(r, 0xa5, sizeof r);
    memcpy(sentinel, r, sizeof r);
    st = wrc_solve(s, c, n, r, NULL);
    fuzz_check_refusal(st, wrc_solver_last_error(s), r, sentinel, sizeof r);
    if (st == WRC_OK) {
        wrc_options used = {.struct_size = sizeof used};
        wrc_solver_options(s, &used);
        for (size_t k = 0; k < n; k++) {
            char why[160];
            if (!domain_result_ok(&c[k], &r[k], used.grid_x, used.grid_y, used.precision, why,
                                  sizeof why))
                fuzz_fail(why);
        }
    } else if (st != WRC_INVALID_ARGUMENT && st != WRC_OUT_OF_RANGE) {
        fuzz_fail("wrc_solve refused valid-looking input with an unexpected status");
    }
    wrc_solver_destroy(s);
    return 0;
}
