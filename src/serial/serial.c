/* SPDX-License-Identifier: Apache-2.0 */
/* The serial backend: the reference. Each contact in turn on the calling thread, through
 * the core's batch driver (core/batch.c); this file is only its vtable. */
#include <math.h>
#include <stdlib.h>

#include "../core/internal.h"

static wrc_status serial_create(const wrc_config *cfg, void **state, wrc_error *err)
{
    wrc_workspace *ws = calloc(1, sizeof *ws);
    if (!ws)
        return wrc__fail(err, WRC_OUT_OF_MEMORY, "", NAN, "could not allocate the workspace");
    wrc_status s = wrc__workspace_init(cfg, ws, err);
    if (s) {
        free(ws);
        return s;
    }
    *state = ws;
    return WRC_OK;
}

static void serial_destroy(void *state)
{
    if (!state)
        return;
    wrc__workspace_free(state);
    free(state);
}

static wrc_status serial_solve(void *state, const wrc_config *cfg, const wrc_contact *contacts,
                               size_t n, wrc_result *results, const wrc_cells *cells,
                               wrc_error *err)
{
    return wrc__validate_and_solve(cfg, state, contacts, n, results, cells, err);
}

const wrc_backend_ops wrc__serial_backend = {
    .name = "serial",
    .description = "reference: one contact after another on the calling thread",
    .caps = {.precision_forced = 0, .precision = WRC_PRECISION_DOUBLE, .cells = 1,
             .theories = WRC__THEORY_FASTSIM | WRC__THEORY_FASTSIM2 | WRC__THEORY_EXACT,
             .auto_rank = 1 /* below openmp */, .validates = 1},
    .probe = NULL,
    .create = serial_create,
    .destroy = serial_destroy,
    .solve = serial_solve,
    .device = NULL,
    .solve_one = wrc__validate_and_solve_one,
};
