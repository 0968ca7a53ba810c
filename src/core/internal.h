/* Internal declarations shared by the core and the backends. Not installed. */
#ifndef WRC_INTERNAL_H
#define WRC_INTERNAL_H

#include <stddef.h>
#include <wrc/wrc.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- errors -------------------------------------------------------------------------- */
/* Fills *err (if not NULL) and returns status. The message is formatted from fmt. */
wrc_status wrc__fail(wrc_error *err, wrc_status status, const char *field, double value,
                     const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
void wrc__clear_error(wrc_error *err);

/* ---- elliptic integrals and exact Hertz ------------------------------------------------ */
/* K, E from the complementary modulus kp = sqrt(1 - k^2), 0 < kp <= 1 (accurate near k = 1). */
void wrc__elliptic_kp(double kp, double *K, double *E);
/* Exact Hertz coefficients at cos(theta) in [0, 1): major m, minor n, approach r, and the
 * complementary modulus kp = sqrt(1 - e^2), which is also the axis ratio minor / major. */
void wrc__hertz_exact_cos(double cos_theta, double *m, double *n, double *r_approach,
                          double *kp);
/* cos(theta) of the ellipse with axis ratio kp = minor / major (0 < kp <= 1). */
double wrc__hertz_cos_theta_of_ratio(double kp);

/* ---- generated Hertz table (tools/gen_hertz_table.c) ---------------------------------- */
extern const double wrc__hertz_table[][3]; /* m, n, r at theta = start + i * step */
extern const int wrc__hertz_table_count;
extern const double wrc__hertz_table_start_rad, wrc__hertz_table_step_rad;
extern const double wrc__hertz_table_measured_error; /* max relative error, measured */
/* cos(theta) at which the exact ellipse has minor/major = WRC_KALKER_MIN_RATIO. */
extern const double wrc__cos_theta_kalker_limit;

/* m, n, r by linear interpolation in the table; cos_theta must be within its range. */
void wrc__hertz_table_cos(double cos_theta, double *m, double *n, double *r_approach);

/* ---- Kalker ----------------------------------------------------------------------------- */
/* Interpolation without range checks; a_over_b is clamped to the table. */
void wrc__kalker_lookup(double a_over_b, double poisson, wrc_creep_coefficients *out);

/* ---- the solver's configuration, as the backends see it -------------------------------- */
typedef struct wrc_config {
    int grid_x, grid_y;
    wrc_bound bound;
    wrc_hertz_mode hertz_mode;
    wrc_precision precision;
    wrc_fastsim_form form;
    int threads;
    const char *device;
    wrc_strategy strategy;
    /* Discrete normalisation of the pressure: the grid sum of shape(x, y) dx dy / (a b),
     * so that p_z = N shape / (a b S) integrates to N on the grid exactly. Depends only on
     * the grid and the bound. */
    double pressure_sum;
} wrc_config;

/* The contact after the "Hertz part": everything FASTSIM needs, in the paper's split. */
typedef struct wrc_prepared {
    double a, b;
    double traction_scale; /* f N / (a b S): the traction bound is this times shape */
    double cx, cy, cs;     /* xi / L1, eta / L2, phi / L3 (eq. 15-18) */
    double c11, c22, c23;
} wrc_prepared;

/* Hertz part + FASTSIM of one validated contact, as the serial backend does it. */
void wrc__solve_one(const wrc_config *cfg, const wrc_contact *c, size_t k, wrc_result *out,
                    const wrc_cells *cells);

/* Checks one contact so that wrc__prepare() cannot fail on it. index names it. */
wrc_status wrc__validate_contact(const wrc_config *cfg, const wrc_contact *c, size_t index,
                                 wrc_error *err);
/* Hertz + Kalker + flexibilities for a validated contact. */
void wrc__prepare(const wrc_config *cfg, const wrc_contact *c, wrc_prepared *p);
/* The grid sum S of wrc_config.pressure_sum. */
double wrc__pressure_sum(int grid_x, int grid_y, wrc_bound bound);

/* Reference FASTSIM of one contact (src/core/fastsim_ref.c), double and float. cells
 * point at this contact's grid_x * grid_y block (members may be NULL). */
void wrc__fastsim_ref(const wrc_config *cfg, const wrc_prepared *p, wrc_result *out,
                      double *px, double *py, unsigned char *slip);
void wrc__fastsim_ref_float(const wrc_config *cfg, const wrc_prepared *p, wrc_result *out,
                            double *px, double *py, unsigned char *slip);
/* One row r of the restructured form: its force, moment and adhered area. */
typedef struct wrc_row_sum {
    double fx, fy, mz, adhered_area, area;
} wrc_row_sum;
void wrc__fastsim_row(const wrc_config *cfg, const wrc_prepared *p, int r, wrc_row_sum *s,
                      double *px, double *py, unsigned char *slip);
void wrc__fastsim_row_float(const wrc_config *cfg, const wrc_prepared *p, int r,
                            wrc_row_sum *s, double *px, double *py, unsigned char *slip);
/* Result of a contact from its row sums in row order (the final summation). */
void wrc__finish_rows(const wrc_config *cfg, const wrc_prepared *p, const wrc_row_sum *rows,
                      int n_rows, wrc_result *out);

/* ---- backends --------------------------------------------------------------------------- */
typedef struct wrc_backend_ops {
    const char *name;
    const char *description;
    /* 1 if the backend can run here; otherwise 0 with the reason written. */
    int (*probe)(char *reason, size_t reason_size);
    wrc_status (*create)(const wrc_config *cfg, void **state, wrc_error *err);
    void (*destroy)(void *state);
    /* Contacts are validated; results and cells (may be NULL) cover the n contacts. */
    wrc_status (*solve)(void *state, const wrc_config *cfg, const wrc_contact *contacts,
                        size_t n, wrc_result *results, const wrc_cells *cells,
                        wrc_error *err);
    const char *(*device)(void *state);
} wrc_backend_ops;

typedef enum wrc_backend_id {
    WRC_BACKEND_SERIAL = 0,
    WRC_BACKEND_OPENMP,
    WRC_BACKEND_OPENCL,
    WRC_BACKEND_FPGAEMU,
    WRC_BACKEND_COUNT
} wrc_backend_id;

/* The table of compiled-in backends, NULL where not built. */
const wrc_backend_ops *wrc__backend(wrc_backend_id id);
/* The id of a backend name, or -1. */
int wrc__backend_id(const char *name);
extern const wrc_backend_ops wrc__serial_backend;

/* Per-cell block of contact k. */
static inline size_t wrc__cell_offset(const wrc_config *cfg, size_t k)
{
    return k * (size_t)cfg->grid_x * (size_t)cfg->grid_y;
}

#endif
