/* The reference FASTSIM kernels, instantiated in double and float. */
#include <math.h>

#include "internal.h"

#define REAL double
#define SUFFIX
#include "fastsim_kernel.h"
#undef REAL
#undef SUFFIX

#define REAL float
#define SUFFIX _float
#include "fastsim_kernel.h"
#undef REAL
#undef SUFFIX

void wrc__finish_rows(const wrc_prepared *p, const wrc_row_sum *rows, int n_rows, wrc_result *out)
{
    double fx = 0, fy = 0, mz = 0, adhered = 0, area = 0;
    for (int r = 0; r < n_rows; r++) {
        fx += rows[r].fx;
        fy += rows[r].fy;
        mz += rows[r].mz;
        adhered += rows[r].adhered_area;
        area += rows[r].area;
    }
    out->fx = fx;
    out->fy = fy;
    out->mz = mz;
    out->adhesion = area > 0 ? adhered / area : 0.0;
    out->a = p->a;
    out->b = p->b;
    out->c11 = p->c11;
    out->c22 = p->c22;
    out->c23 = p->c23;
}
