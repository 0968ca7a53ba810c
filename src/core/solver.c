/* SPDX-License-Identifier: Apache-2.0 */
/* The solver handle: backend choice, creation, validation of a batch, dispatch; and the
 * backend listing, which probes by creating a handle. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

struct wrc_solver {
    wrc_config cfg;
    wrc_backend_kind kind;
    const wrc_backend_ops *ops;
    void *state;
    char device_option[256];
    wrc_tables *tables;
    wrc_error error;
    /* ops->solve_one where the backend has one (and validates), else NULL */
    wrc_status (*solve_one)(void *state, const wrc_config *cfg, const wrc_contact *contact,
                            wrc_result *result, wrc_error *err);
};

void wrc_contact_init(wrc_contact *c)
{
    if (!c)
        return;
    memset(c, 0, sizeof *c);
    c->young = 2.1e11;
    c->poisson = 0.28;
    c->friction = 0.3;
    c->geometry.kind = WRC_GEOMETRY_CURVATURES;
}

/* "auto": the available backend that ranks highest for general use. */
static wrc_status choose_auto(wrc_backend_kind *kind, wrc_error *err)
{
    int best = 0;
    for (int k = WRC_BACKEND_SERIAL; k <= WRC__BACKEND_KINDS; k++) {
        const wrc_backend_ops *ops = wrc__backend((wrc_backend_kind)k);
        char reason[256];
        if (ops->caps.auto_rank > best && wrc__backend_runnable(ops, reason, sizeof reason)) {
            best = ops->caps.auto_rank;
            *kind = (wrc_backend_kind)k;
        }
    }
    return best ? WRC_OK
                : wrc__fail(err, WRC_INTERNAL, "options.backend", NAN, "no backend is available");
}

/* The kind asked by options.backend_kind, or by name (options.backend, or WRC_BACKEND
 * under "auto"), or the best under "auto". */
static wrc_status choose_backend(const wrc_options *o, wrc_backend_kind *kind, wrc_error *err)
{
    const char *from = "options.backend", *name = o->backend;
    if (o->backend_kind != WRC_BACKEND_AUTO) {
        if (!wrc__backend(o->backend_kind))
            return wrc__fail(err, WRC_INVALID_ARGUMENT, "options.backend_kind",
                             (double)o->backend_kind,
                             "options.backend_kind = %d is not a wrc_backend_kind",
                             (int)o->backend_kind);
        const char *own = wrc__backend(o->backend_kind)->name;
        if (strcmp(name, "auto") != 0 && strcmp(name, own) != 0)
            return wrc__fail(err, WRC_INVALID_ARGUMENT, "options.backend_kind",
                             (double)o->backend_kind,
                             "options.backend_kind = %d (%s) and options.backend = \"%s\" "
                             "disagree: set one",
                             (int)o->backend_kind, own, name);
        name = own;
    } else if (strcmp(name, "auto") == 0) {
        const char *env = getenv("WRC_BACKEND");
        if (!env || !*env || strcmp(env, "auto") == 0)
            return choose_auto(kind, err);
        name = env;
        from = "WRC_BACKEND";
    }
    wrc_backend_kind k = wrc__backend_kind(name);
    if (k == WRC_BACKEND_AUTO) {
        char names[128];
        return wrc__fail(err, WRC_UNKNOWN_BACKEND, from, NAN,
                         "%s = \"%s\": no such backend (%s or auto)", from, name,
                         wrc__backend_names(names, sizeof names));
    }
    char reason[256];
    if (!wrc__backend_runnable(wrc__backend(k), reason, sizeof reason))
        return wrc__fail(err, WRC_BACKEND_UNAVAILABLE, from, NAN, "%s = \"%s\": %s", from, name,
                         reason);
    *kind = k;
    return WRC_OK;
}

static void free_handle(wrc_solver *h)
{
    wrc__tables_free(h->tables);
    free(h);
}

wrc_status wrc_solver_create(const wrc_options *given, wrc_solver **out, wrc_error *err)
{
    wrc__clear_error(err);
    if (!out)
        return wrc__fail(err, WRC_NULL_POINTER, "solver", NAN, "wrc_solver_create: solver is NULL");
    *out = NULL;
    if (!given)
        return wrc__fail(err, WRC_NULL_POINTER, "options", NAN, "wrc_solver_create: options is NULL");
    wrc_options o;
    wrc_status s = wrc__options_read(given, &o, err);
    if (s)
        return s;
    wrc_backend_kind kind = WRC_BACKEND_AUTO;
    if (!o.backend)
        return wrc__fail(err, WRC_NULL_POINTER, "options.backend", NAN, "options.backend is NULL");
    if ((s = choose_backend(&o, &kind, err)))
        return s;
    const wrc_backend_ops *ops = wrc__backend(kind);
    wrc_solver *h = calloc(1, sizeof *h);
    if (!h)
        return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not allocate the handle");
    h->kind = kind;
    h->ops = ops;
    h->solve_one = ops->caps.validates ? ops->solve_one : NULL;
    if ((s = wrc__config_from_options(&o, &ops->caps, &h->cfg, err))) {
        free(h);
        return s;
    }
    if (o.device) {
        size_t len = strlen(o.device);
        if (len >= sizeof h->device_option) { /* never cut: a cut name would match another */
            free(h);
            return wrc__fail(err, WRC_INVALID_ARGUMENT, "options.device", (double)len,
                             "options.device is %zu characters long: at most %zu", len,
                             sizeof h->device_option - 1);
        }
        memcpy(h->device_option, o.device, len + 1);
        h->cfg.device = h->device_option;
    }
    h->tables = wrc__tables_create(h->cfg.grid_x, h->cfg.grid_y); /* as resolved */
    if (!h->tables) {
        free(h);
        return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not allocate the kernel tables");
    }
    h->cfg.tables = h->tables;
    wrc__clear_error(&h->error);
    if ((s = ops->create(&h->cfg, &h->state, err))) {
        free_handle(h);
        return s;
    }
    h->cfg.fpgaemu = NULL; /* the caller's: read at creation only */
    *out = h;
    return WRC_OK;
}

void wrc_solver_destroy(wrc_solver *h)
{
    if (!h)
        return;
    if (h->ops->destroy)
        h->ops->destroy(h->state);
    free_handle(h);
}

#if defined(__GNUC__)
#define WRC_SOLVER_COLD __attribute__((noinline, cold))
#define WRC_SOLVER_NOINLINE __attribute__((noinline))
#else
#define WRC_SOLVER_COLD
#define WRC_SOLVER_NOINLINE
#endif

/* The arguments wrc_solve refuses, with the handle's error: WRC_OK where none. Out of
 * line (and cold), as the fast test's loop below, so that a call that passes keeps a short
 * path. */
static WRC_SOLVER_COLD wrc_status refused_arguments(wrc_solver *h, const wrc_contact *contacts,
                                                    size_t n, const wrc_result *results,
                                                    const wrc_cells *cells)
{
    if (!contacts || !results)
        return wrc__fail(&h->error, WRC_NULL_POINTER, contacts ? "results" : "contacts", NAN,
                         "wrc_solve: %s is NULL", contacts ? "results" : "contacts");
    if (n == 0)
        return wrc__fail(&h->error, WRC_EMPTY_BATCH, "n", 0.0, "wrc_solve: the batch is empty (n = 0)");
    if (cells && (cells->px || cells->py || cells->slip) && !h->ops->caps.cells)
        return wrc__fail(&h->error, WRC_UNSUPPORTED, "cells", NAN,
                         "the %s backend gives no per-cell output (wrc_backend_info.cells): use "
                         "one that does for plots",
                         h->ops->name);
    return WRC_OK;
}

/* Everything is checked before anything is written, so a failure leaves no half batch:
 * here the fast test over the batch (in AVX2 lanes where the kernel is AVX2), for a
 * backend that does not check it itself (caps.validates); a contact the test refuses gets
 * the checks that name the field (it may still pass them). Out of line (not cold: every
 * call on such a backend takes it). */
static WRC_SOLVER_NOINLINE wrc_status refused_contact(wrc_solver *h, const wrc_contact *contacts,
                                                  size_t n)
{
    if (wrc__check_prepare_range(&h->cfg, contacts, 0, n, 0, NULL, NULL, NULL, &h->error) < n)
        return h->error.status;
    return WRC_OK;
}

/* only a failure writes h->error (wrc__fail: status, field, value, message), so a handle
 * whose last call succeeded has it clear already */
static int error_is_clear(const wrc_solver *h)
{
    return h->error.status == WRC_OK && !h->error.field[0] && !h->error.message[0];
}

/* wrc_solve but for one contact's shorter call. */
static WRC_SOLVER_NOINLINE wrc_status solve_checked(wrc_solver *h, const wrc_contact *contacts,
                                                    size_t n, wrc_result *results,
                                                    const wrc_cells *cells)
{
    if (!h)
        return WRC_NULL_POINTER;
    if (!error_is_clear(h))
        wrc__clear_error(&h->error);
    wrc_status s;
    if ((!contacts || !results || n == 0 || cells) &&
        (s = refused_arguments(h, contacts, n, results, cells)))
        return s;
    if (n == 1 && !cells && h->solve_one)
        return h->solve_one(h->state, &h->cfg, contacts, results, &h->error);
    if (!h->ops->caps.validates && (s = refused_contact(h, contacts, n)))
        return s;
    return h->ops->solve(h->state, &h->cfg, contacts, n, results, cells, &h->error);
}

wrc_status wrc_solve(wrc_solver *h, const wrc_contact *contacts, size_t n, wrc_result *results,
                     const wrc_cells *cells)
{
    /* One contact, its arguments good and the handle's error clear: straight to the
     * backend's solve_one (a tail call, no frame here); everything else, and every
     * refusal, in solve_checked. */
    if (h && n == 1 && contacts && results && !cells && h->solve_one && error_is_clear(h))
        return h->solve_one(h->state, &h->cfg, contacts, results, &h->error);
    return solve_checked(h, contacts, n, results, cells);
}

const wrc_error *wrc_solver_last_error(const wrc_solver *h)
{
    return h ? &h->error : NULL;
}

const char *wrc_solver_backend(const wrc_solver *h)
{
    return h ? h->ops->name : NULL;
}

const char *wrc_solver_kernel(const wrc_solver *h)
{
    return h ? wrc__kernel_name(h->cfg.kernel) : NULL;
}

const char *wrc_solver_device(const wrc_solver *h)
{
    if (!h)
        return NULL;
    return h->ops->device ? h->ops->device(h->state) : "cpu";
}

const char *wrc_solver_build_log(const wrc_solver *h)
{
    if (h)
        return h->ops->build_log ? h->ops->build_log(h->state) : "";
    /* no handle: the calling thread's last failed build, whichever backend built it */
    for (int kind = WRC_BACKEND_AUTO + 1; kind <= WRC__BACKEND_KINDS; kind++) {
        const wrc_backend_ops *ops = wrc__backend((wrc_backend_kind)kind);
        const char *log = ops && ops->build_log ? ops->build_log(NULL) : NULL;
        if (log && *log)
            return log;
    }
    return "";
}

wrc_backend_kind wrc_solver_backend_kind(const wrc_solver *h)
{
    return h ? h->kind : WRC_BACKEND_AUTO;
}

wrc_status wrc_solver_options(const wrc_solver *h, wrc_options *o)
{
    if (!h || !o)
        return WRC_NULL_POINTER;
    if (o->struct_size < WRC_OPTIONS_SIZE_V1)
        return WRC_INVALID_ARGUMENT; /* too small to hold the first released layout */
    wrc_options full;
    wrc_options_init(&full);
    full.backend = h->ops->name;
    full.backend_kind = h->kind;
    full.grid_x = h->cfg.grid_x;
    full.grid_y = h->cfg.grid_y;
    full.bound = h->cfg.bound;
    full.hertz_mode = h->cfg.hertz_mode;
    full.precision = h->cfg.precision;
    full.form = h->cfg.form;
    full.threads = h->cfg.threads;
    full.strategy = h->cfg.strategy;
    full.kernel = h->cfg.kernel;
    full.device = h->cfg.device;
    full.opencl_device = h->cfg.opencl_device;
    full.opencl_hertz = h->cfg.opencl_hertz;
    full.theory = h->cfg.theory;
    if (h->ops->options)
        h->ops->options(h->state, &full);
    size_t keep = o->struct_size; /* the caller's size: nothing written past it */
    memcpy(o, &full, keep < sizeof full ? keep : sizeof full);
    o->struct_size = keep;
    return WRC_OK;
}

/* Available means that a solver can be made: create one with the defaults (and the
 * environment, as any caller's "auto" would see it), and keep its refusal as the reason. */
static int can_create(wrc_backend_kind kind, char *reason, size_t size)
{
    wrc_options o;
    wrc_options_init(&o);
    o.backend_kind = kind;
    wrc_solver *s;
    wrc_error e;
    if (wrc_solver_create(&o, &s, &e) != WRC_OK) {
        size_t len = strlen(e.message); /* as much of the message as fits */
        len = len < size ? len : size - 1;
        memcpy(reason, e.message, len);
        reason[len] = '\0';
        return 0;
    }
    wrc_solver_destroy(s);
    return 1;
}

wrc_status wrc_backend_query(size_t index, wrc_backend_info *info)
{
    if (!info)
        return WRC_NULL_POINTER;
    if (index >= wrc_backend_count() || info->struct_size < WRC_BACKEND_INFO_SIZE_V1)
        return WRC_INVALID_ARGUMENT;
    wrc_backend_kind kind = (wrc_backend_kind)(index + 1);
    const wrc_backend_ops *ops = wrc__backend(kind);
    wrc_backend_info full;
    memset(&full, 0, sizeof full);
    full.struct_size = info->struct_size;
    full.name = ops->name;
    full.description = ops->description;
    full.compiled = ops->create != NULL;
    full.kind = kind;
    full.precision_forced = ops->caps.precision_forced;
    full.precision = ops->caps.precision;
    full.cells = ops->caps.cells;
    full.theories = ops->caps.theories;
    full.available = wrc__backend_runnable(ops, full.reason, sizeof full.reason) &&
                     can_create(kind, full.reason, sizeof full.reason);
    memcpy(info, &full, info->struct_size < sizeof full ? info->struct_size : sizeof full);
    return WRC_OK;
}
