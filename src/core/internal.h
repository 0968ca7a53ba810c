/* SPDX-License-Identifier: Apache-2.0 */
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
/* The shortest "%.*g" of v that reads back as v (validate.c). */
const char *wrc__shortest(double v, char buf[32]);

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
extern const double wrc__hertz_table[][3]; /* m, n, r at sin(theta/2) = start + i * step */
extern const int wrc__hertz_table_count;
extern const double wrc__hertz_table_start, wrc__hertz_table_inverse_step;
extern const double wrc__hertz_table_measured_error; /* max relative error, measured */
/* Kalker's row at the start of each interval of the table (a guess for the preparation) */
extern const unsigned char wrc__hertz_table_kalker_row[];
/* cos(theta) at which the exact ellipse has minor/major = WRC_KALKER_MIN_RATIO. */
extern const double wrc__cos_theta_kalker_limit;

/* m, n, r by linear interpolation in the table; cos_theta must be within its range. */
void wrc__hertz_table_cos(double cos_theta, double *m, double *n, double *r_approach);

/* ---- Kalker ----------------------------------------------------------------------------- */
/* Interpolation at the semi-axes a, b (or a/b, 1) without range checks; a/b is clamped to
 * the table. */
void wrc__kalker_lookup(double a, double b, double poisson, wrc_creep_coefficients *out);
/* The same at g = min(a, b) / max(a, b) on branch a > b (kalker_lookup.h). */
void wrc__kalker_lookup_g(int branch, double g, double poisson, wrc_creep_coefficients *out);
/* The same, keeping the table's rows at the last WRC_KALKER_SLOTS values of nu, so that a
 * batch alternating a few materials does not rebuild them: the same bits, fewer
 * operations. The rows in use are rows[current] (fpgaemu reads them); setting valid to 0
 * empties the cache. */
#define WRC_KALKER_SLOTS 8
typedef struct wrc_kalker_cache {
    int valid;
    double poisson; /* the nu of rows[current] */
    int current, used, next; /* slots in use; the one to replace next when all are */
    double slot_poisson[WRC_KALKER_SLOTS];
    double rows[WRC_KALKER_SLOTS][2][10][3];
} wrc_kalker_cache;
void wrc__kalker_cached(wrc_kalker_cache *cache, double a, double b, double poisson,
                        wrc_creep_coefficients *out);
/* Makes rows[current] the rows at poisson (kept, or built into a slot). */
void wrc__kalker_cache_use(wrc_kalker_cache *cache, double poisson);
/* The reciprocals of Kalker's table, [branch][row][9] as kalker_table.h (for devices). */
const double *wrc__kalker_inverse_table(void);

/* ---- the solver's configuration, as the backends see it -------------------------------- */
/* Per-handle column tables of the fast kernels (fast_kernel.h). */
typedef struct wrc_tables {
    double *xr; /* x / a(y) of the traction points: (m0 - 2 (j + 1)) / m0 */
    double *xc; /* x / a(y) of the cell centres: xr + 1 / m0 */
    double *cb[2]; /* column factor of the bound: [elliptic] sqrt(1 - xr^2), [parabolic] 1 - xr^2 */
    double *yb;    /* y / b of the rows: (2 r + 1 - n0) / n0 */
    double *rs;    /* 1 - yb^2 = (a(y) / a)^2 */
    double *sq;    /* sqrt(1 - yb^2) = a(y) / a */
    /* The same in each kernel's precision, for vector loads: the row tables padded by
     * WRC_LANE_PAD entries (a vector may read past the last row), cb2 = cb^2 and rowb the
     * bound's row factor ([elliptic] sq, [parabolic] rs). */
#define WRC_LANE_TABLES(T)                                                               \
    struct {                                                                             \
        T *xr, *xc, *cb[2], *cb2[2], *yb, *sq, *rowb[2];                                 \
        T two_inv_m0, two_inv_n0; /* 2 / m0 and 2 / n0 in T: no division a call */       \
    }
    WRC_LANE_TABLES(double) lanes_double;
    WRC_LANE_TABLES(float) lanes_float;
#undef WRC_LANE_TABLES
    void *lanes_mem;
} wrc_tables;

struct wrc_config;
struct wrc_prepared;
struct wrc_row_sum;
/* A fast kernel: rows first..end-1 of a chunk (row i is row i % n0 of prep[i / n0]),
 * their sums written to rows[0 .. end - first). scratch holds WRC_LANE_ARRAYS arrays of
 * end - first + WRC_LANE_PAD doubles (wrc__scratch_doubles()). */
typedef void (*wrc_rows_fn)(const struct wrc_config *cfg, const struct wrc_prepared *prep,
                            size_t first, size_t end, struct wrc_row_sum *rows, void *scratch);
/* FASTSIM2's lanes kernel (src/theory/fastsim2_lanes.h): rows first..end-1 as above, with
 * FASTSIM2's column tables; no scratch. */
struct wrc_fastsim2_tables;
typedef void (*wrc_fastsim2_rows_fn)(const struct wrc_config *cfg,
                                     const struct wrc_fastsim2_tables *t,
                                     const struct wrc_prepared *prep, size_t first, size_t end,
                                     struct wrc_row_sum *rows);
/* A fast kernel's whole contacts 0..count-1 (count n0 rows), their results written as
 * wrc_rows_fn followed by wrc__finish_rows() would write them, bit for bit. scratch holds
 * WRC_LANE_ARRAYS arrays of count n0 + WRC_LANE_PAD doubles. */
typedef void (*wrc_contacts_fn)(const struct wrc_config *cfg, const struct wrc_prepared *prep,
                                size_t count, wrc_result *results, void *scratch);
/* the lane arrays: 7 of row constants, and the rows' areas and quads (4) of sums */
#define WRC_LANE_ARRAYS_ROWS 7
#define WRC_LANE_ARRAYS (WRC_LANE_ARRAYS_ROWS + 5)
#define WRC_LANE_PAD 16
static inline size_t wrc__scratch_doubles(size_t rows)
{
    return WRC_LANE_ARRAYS * (rows + WRC_LANE_PAD);
}
typedef struct wrc_config {
    int grid_x, grid_y;
    wrc_bound bound;
    wrc_hertz_mode hertz_mode;
    wrc_precision precision;      /* as the backend computes (its caps may force one) */
    wrc_fastsim_form form;
    int threads;
    wrc_strategy strategy;
    /* the backends' typed options, as given: read at their creation only */
    const char *device;
    const wrc_fpgaemu_config *fpgaemu;
    int opencl_device;
    wrc_opencl_hertz opencl_hertz;
    wrc_theory theory;
    wrc_kernel kernel;            /* as resolved: never AUTO */
    const wrc_tables *tables;
    wrc_rows_fn rows_double, rows_float; /* the fast kernels of `kernel` (NULL: reference) */
    wrc_contacts_fn contacts_double, contacts_float; /* the same, whole contacts finished */
    wrc_fastsim2_rows_fn fastsim2_rows;  /* FASTSIM2's of `kernel` (NULL: its scalar rows) */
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

/* A contact's result: its forces and adhesion (each kernel forms them in its own precision
 * and order), with the ellipse and Kalker's coefficients of its preparation. */
static inline void wrc__set_result(wrc_result *out, const wrc_prepared *p, double fx,
                                   double fy, double mz, double adhesion)
{
    out->fx = fx;
    out->fy = fy;
    out->mz = mz;
    out->adhesion = adhesion;
    out->a = p->a;
    out->b = p->b;
    out->c11 = p->c11;
    out->c22 = p->c22;
    out->c23 = p->c23;
}

/* One row of the restructured form: its force, moment and adhered area. */
typedef struct wrc_row_sum {
    double fx, fy, mz, adhered_area, area;
} wrc_row_sum;

/* Hertz's m and n inside Kalker's table (a/b in [0.1, 10]): at its end the exact
 * solution gives m = 4.0141, n = 0.40141 (tests/test_domain.c checks both bounds, the
 * table mode's 1e-3 interpolation error included). c0^3 must then lie in
 * [LO3, HI3] for the semi-axes to stay in their range (validate.c, prepare_avx2.c). */
#define WRC_HERTZ_M_MAX 4.02
#define WRC_HERTZ_N_MIN 0.401
#define WRC_HERTZ_SCALE_HI3                                                                  \
    ((WRC_SEMI_AXIS_MAX / WRC_HERTZ_M_MAX) * (WRC_SEMI_AXIS_MAX / WRC_HERTZ_M_MAX) *        \
     (WRC_SEMI_AXIS_MAX / WRC_HERTZ_M_MAX))
#define WRC_HERTZ_SCALE_LO3                                                                  \
    ((WRC_SEMI_AXIS_MIN / WRC_HERTZ_N_MIN) * (WRC_SEMI_AXIS_MIN / WRC_HERTZ_N_MIN) *        \
     (WRC_SEMI_AXIS_MIN / WRC_HERTZ_N_MIN))

/* What the fast test of a contact of curvatures or radii computes and the preparation
 * reads, so that neither the curvatures nor cos(theta) is evaluated twice (these members
 * are not set for given semi-axes); then the preparation's own values. */
typedef struct wrc_checked {
    double A, B;                /* the relative curvatures, eq. (5)-(7) */
    double cos_theta;           /* |B - A| / (A + B) */
    double half_cos_theta;      /* cos theta / 2, exactly (prepare_scalar.h) */
    double scale_num, scale_den; /* Hertz's scale c0^3 = scale_num / scale_den */
    double c0_cubed, inverse_c0_cubed; /* scale_num / scale_den and its inverse */
    double abscissa;                   /* the Hertz table's, sin(theta / 2) */
    /* the preparation's values between its passes (prepare.c), for every kind */
    double kalker_g, inverse, root_ab; /* Kalker's g, 1 / (a b h) (G = E / h), sqrt(a b) */
    int kalker_row;      /* a guess of Kalker's row (wrc__kalker_from_rows_guessed) */
    int kalker_branch;   /* Kalker's branch a > b (for Hertz's, from m and n) */
} wrc_checked;

/* Hertz part + reference FASTSIM of one validated contact. */
void wrc__solve_one(const wrc_config *cfg, const wrc_contact *c, size_t k, wrc_result *out,
                    const wrc_cells *cells);

/* Scratch for the fast kernels: a chunk of contacts' Hertz parts and row sums. Made at
 * handle creation, so that solving allocates nothing. */
typedef struct wrc_workspace {
    size_t chunk; /* contacts per chunk of the kernels' lane arrays */
    size_t held;  /* contacts prep and checked hold (>= chunk): a batch of up to this many
                     is checked and prepared in one pass, its chunks then run from prep */
    wrc_prepared *prep;
    wrc_checked *checked; /* what validation computed on the held contacts */
    wrc_row_sum *rows;
    double *scratch; /* the fast kernels' lane arrays for a chunk's rows */
    wrc_kalker_cache kalker;
    /* the other theories' memory, made here for cfg->theory (else NULL): FASTSIM2's
     * column tables (a wrc_fastsim2_tables with its doubles), the exact theory's options
     * (a wrc_exact_options first: tests reach its sweep limit there) and workspace
     * (batch.c). One workspace is used by one thread at a time. */
    void *fastsim2;
    void *exact;
    wrc_error error; /* a failure of this workspace's last batch (openmp: per thread) */
} wrc_workspace;
wrc_status wrc__workspace_init(const wrc_config *cfg, wrc_workspace *ws, wrc_error *err);
void wrc__workspace_free(wrc_workspace *ws);
/* Contacts [0, n): by cfg->theory. FASTSIM: the fast kernel chunk by chunk, or the
 * reference when the handle asks for it or cells are wanted; FASTSIM2 likewise (its
 * lanes kernel or its scalar rows); the exact theory contact by contact. The serial backend, and each openmp thread's share. Only the
 * exact theory can fail (WRC_INTERNAL: no convergence), with the detail in ws->error. */
wrc_status wrc__solve_batch(const wrc_config *cfg, wrc_workspace *ws,
                            const wrc_contact *contacts, size_t n, size_t k0,
                            wrc_result *results, const wrc_cells *cells);
/* The serial backend's solve: wrc_solve's validation of contacts [0, n) (nothing written
 * before every contact passes) fused with wrc__solve_batch(k0 = 0), FASTSIM's fast kernel
 * preparing its first chunk from what the checks computed. A failure of either is in *err;
 * a batch that failed after validation is spoilt (wrc__spoil_batch). */
wrc_status wrc__validate_and_solve(const wrc_config *cfg, wrc_workspace *ws,
                                   const wrc_contact *contacts, size_t n, wrc_result *results,
                                   const wrc_cells *cells, wrc_error *err);
/* The same for one contact and no per-cell output (wrc_backend_ops.solve_one); state is
 * the backend's workspace. */
wrc_status wrc__validate_and_solve_one(void *state, const wrc_config *cfg,
                                       const wrc_contact *contact, wrc_result *result,
                                       wrc_error *err);
/* Marks a failed batch's outputs: every result and cell of contacts [0, n) set to NaN (the
 * slip flags to 0), so that no half-written batch passes for a solved one. */
void wrc__spoil_batch(const wrc_config *cfg, size_t n, wrc_result *results,
                      const wrc_cells *cells);
/* FASTSIM2's lanes kernel (cfg->fastsim2_rows, not NULL) on rows [first, end) of the
 * contacts prep, with the tables of ws, as wrc_rows_fn. */
void wrc__fastsim2_rows_ws(const wrc_config *cfg, const wrc_workspace *ws,
                           const wrc_prepared *prep, size_t first, size_t end,
                           wrc_row_sum *rows);
/* FASTSIM2 row r of contact p with the tables of ws (made by wrc__workspace_init). */
void wrc__fastsim2_row_ws(const wrc_config *cfg, const wrc_workspace *ws,
                          const wrc_prepared *p, int r, wrc_row_sum *s, double *px, double *py,
                          unsigned char *slip);
/* The checks of options that depend on the theory (batch.c), and its default grid. */
wrc_status wrc__theory_check(const wrc_options *o, wrc_error *err);
void wrc__theory_default_grid(wrc_theory t, int *grid_x, int *grid_y);
/* Kernel choice (kernels.c): resolves AUTO, sets cfg->kernel and the fast kernels. */
wrc_status wrc__choose_kernel(wrc_kernel asked, wrc_config *cfg, wrc_error *err);
const char *wrc__kernel_name(wrc_kernel k);
int wrc__cpu_has_avx2(void);
wrc_tables *wrc__tables_create(int grid_x, int grid_y);
void wrc__tables_free(wrc_tables *t);
/* The fast kernels per instruction set. */
void wrc__rows_generic(const wrc_config *, const wrc_prepared *, size_t, size_t, wrc_row_sum *,
                       void *);
void wrc__rows_generic_float(const wrc_config *, const wrc_prepared *, size_t, size_t,
                             wrc_row_sum *, void *);
void wrc__rows_avx2(const wrc_config *, const wrc_prepared *, size_t, size_t, wrc_row_sum *,
                    void *);
void wrc__rows_avx2_float(const wrc_config *, const wrc_prepared *, size_t, size_t,
                          wrc_row_sum *, void *);
#ifdef WRC_COUNT_DIVIDER
/* The diagnostic build's count of divider lanes (a square root and a division each) the
 * fast kernels ran on this thread: VW for each vector that took them at a cell. */
extern _Thread_local unsigned long long wrc__divider_lanes;
#endif
void wrc__rows_generic_contacts(const wrc_config *, const wrc_prepared *, size_t, wrc_result *,
                                void *);
void wrc__rows_generic_float_contacts(const wrc_config *, const wrc_prepared *, size_t,
                                      wrc_result *, void *);
void wrc__rows_avx2_contacts(const wrc_config *, const wrc_prepared *, size_t, wrc_result *,
                             void *);
void wrc__rows_avx2_float_contacts(const wrc_config *, const wrc_prepared *, size_t,
                                   wrc_result *, void *);
void wrc__fastsim2_rows_generic(const wrc_config *, const struct wrc_fastsim2_tables *,
                                const wrc_prepared *, size_t, size_t, wrc_row_sum *);
void wrc__fastsim2_rows_avx2(const wrc_config *, const struct wrc_fastsim2_tables *,
                             const wrc_prepared *, size_t, size_t, wrc_row_sum *);

/* Checks one contact so that wrc__prepare() cannot fail on it. index names it. */
wrc_status wrc__validate_contact(const wrc_config *cfg, const wrc_contact *c, size_t index,
                                 wrc_error *err);
/* Its two halves (validate.c): the fast test of the whole domain, and the checks that name
 * the failing field (WRC_OK where nothing fails). The first accepts nothing the second
 * refuses (tested). */
int wrc__contact_in_domain(const wrc_contact *c);
wrc_status wrc__validate_contact_detailed(const wrc_config *cfg, const wrc_contact *c,
                                          size_t index, wrc_error *err);
/* wrc__contact_in_domain, with *g filled for curvatures or radii whatever the verdict (a
 * contact it refuses and wrc__validate_contact_detailed accepts is prepared from it). */
int wrc__contact_checked(const wrc_contact *c, wrc_checked *g);
/* The first k in [first, n) that wrc__contact_checked refuses, or n; g[k] filled for
 * k < kept. */
size_t wrc__first_refused(const wrc_contact *c, size_t first, size_t n, wrc_checked *g,
                          size_t kept);
/* Hertz + Kalker + flexibilities for a validated contact. cache may be NULL; a cache is
 * used by one thread at a time. */
void wrc__prepare(const wrc_config *cfg, const wrc_contact *c, wrc_prepared *p,
                  wrc_kalker_cache *cache);
/* The same for contacts c[0, n) from what wrc__contact_checked() filled in on each
 * (g[k] for c[k]; the preparation adds to it): the same bits. */
void wrc__prepare_many(const wrc_config *cfg, const wrc_contact *c, wrc_checked *g,
                       size_t n, wrc_prepared *p, wrc_kalker_cache *cache);
/* 1 where the handle prepares four contacts at a time in AVX2 lanes (its kernel is
 * AVX2): wrc__check_prepare() then stands for wrc__first_refused() + wrc__prepare_many(),
 * with the same bits (prepare_lanes.h). */
int wrc__prepare_in_lanes(const wrc_config *cfg);
/* The fast test on contacts [first, n), those below kept that pass it prepared into p[k]
 * (not NULL cache); returns the first it refuses, or n, whose p[k] is not written. Only
 * where wrc__prepare_in_lanes(). */
size_t wrc__check_prepare(const wrc_config *cfg, const wrc_contact *c, size_t first, size_t n,
                          size_t kept, wrc_prepared *p, wrc_kalker_cache *cache);
/* A call of one contact through FASTSIM's fast kernel, the generic build's (prepare.c;
 * prepare_lanes.h's wrc__solve_one_avx2 on the AVX2 kernel): checked (a refusal in *err)
 * and prepared into ws->prep, then solved. */
wrc_status wrc__solve_one_scalar(const wrc_config *cfg, wrc_workspace *ws,
                                 const wrc_contact *c, wrc_result *result, wrc_error *err);
/* The fast test of one contact and, where it passes, its preparation into *p, kept in
 * registers between the two (prepare_scalar.h): 1, or 0 where the test refuses it (*p not
 * written). The bits of wrc__contact_checked() then wrc__prepare_many(). For the tests:
 * a call of one contact takes wrc__solve_one_scalar or wrc__solve_one_avx2. */
int wrc__check_prepare_single(const wrc_config *cfg, const wrc_contact *c, wrc_prepared *p,
                              wrc_kalker_cache *cache);
/* The first contact in [first, n) that the fast test refuses, or n: the lanes' test where
 * wrc__prepare_in_lanes() (kept 0: nothing prepared), else wrc__first_refused()'s. */
size_t wrc__first_refused_by(const wrc_config *cfg, const wrc_contact *c, size_t first,
                             size_t n);
/* wrc_solve's checks of contacts [first, end) (the fast test, then the checks that name the
 * field where it refuses), those below `kept` prepared into p with them (in lanes; else
 * from their records g, which it writes), the bits of wrc__prepare() on each: end, or the
 * first contact the checks refuse, its detail in *err (p, g and cache unused for kept 0). */
size_t wrc__check_prepare_range(const wrc_config *cfg, const wrc_contact *c, size_t first,
                                size_t end, size_t kept, wrc_prepared *p, wrc_checked *g,
                                wrc_kalker_cache *cache, wrc_error *err);
/* The kernel that finishes whole contacts in the handle's precision (NULL: reference). */
static inline wrc_contacts_fn wrc__contacts_kernel(const wrc_config *cfg)
{
    return cfg->precision == WRC_PRECISION_FLOAT ? cfg->contacts_float : cfg->contacts_double;
}
/* The preparation of validated contacts c[0, n) into p, by the lanes or the scalar path
 * (g: n records for the latter): the bits of wrc__prepare() on each. */
void wrc__prepare_validated(const wrc_config *cfg, const wrc_contact *c, size_t n,
                            wrc_checked *g, wrc_prepared *p, wrc_kalker_cache *cache);
/* The lanes' cube root of 4 values (for the tests): 1, or 0 where there are no lanes. */
int wrc__cbrt_in_lanes(const double x[4], const double inv_x[4], double out[4]);
/* The grid sum S of wrc_config.pressure_sum. */
double wrc__pressure_sum(int grid_x, int grid_y, wrc_bound bound);

/* Reference FASTSIM of one contact (src/core/fastsim_ref.c), double and float. cells
 * point at this contact's grid_x * grid_y block (members may be NULL). */
void wrc__fastsim_ref(const wrc_config *cfg, const wrc_prepared *p, wrc_result *out,
                      double *px, double *py, unsigned char *slip);
void wrc__fastsim_ref_float(const wrc_config *cfg, const wrc_prepared *p, wrc_result *out,
                            double *px, double *py, unsigned char *slip);
/* Row r of the restructured form, by the reference kernel. */
void wrc__fastsim_row(const wrc_config *cfg, const wrc_prepared *p, int r, wrc_row_sum *s,
                      double *px, double *py, unsigned char *slip);
void wrc__fastsim_row_float(const wrc_config *cfg, const wrc_prepared *p, int r,
                            wrc_row_sum *s, double *px, double *py, unsigned char *slip);
/* Result of a contact from its row sums in row order (the final summation). */
void wrc__finish_rows(const wrc_config *cfg, const wrc_prepared *p, const wrc_row_sum *rows,
                      int n_rows, wrc_result *out);

/* ---- backends --------------------------------------------------------------------------- */
/* What a backend runs, so that the core asks it instead of testing which one it is. */
#define WRC__THEORY_BIT(t) WRC_THEORY_BIT(t)
#define WRC__THEORY_FASTSIM WRC__THEORY_BIT(WRC_THEORY_FASTSIM)
#define WRC__THEORY_FASTSIM2 WRC__THEORY_BIT(WRC_THEORY_FASTSIM2)
#define WRC__THEORY_EXACT WRC__THEORY_BIT(WRC_THEORY_EXACT)
/* "fastsim", "fastsim2", "exact" */
const char *wrc__theory_name(wrc_theory t);
typedef struct wrc_backend_caps {
    int precision_forced;    /* 1: always computes in `precision`, whatever is asked */
    wrc_precision precision;
    int cells;               /* gives per-cell output */
    unsigned theories;       /* WRC__THEORY_* it runs */
    int auto_rank;           /* preference under "auto" (highest available wins); 0: never */
    int validates;           /* 1: solve validates the contacts itself, as wrc_solve would */
} wrc_backend_caps;

typedef struct wrc_backend_ops {
    const char *name;        /* the one place each name is written */
    const char *description;
    wrc_backend_caps caps;
    /* 1 if the backend can run here (cheap: no solver made); otherwise 0 with the reason
     * written. NULL: always. */
    int (*probe)(char *reason, size_t reason_size);
    wrc_status (*create)(const wrc_config *cfg, void **state, wrc_error *err);
    void (*destroy)(void *state);
    /* Contacts are validated (unless caps.validates); results and cells (may be NULL;
     * never wanted from a backend without caps.cells) cover the n contacts. */
    wrc_status (*solve)(void *state, const wrc_config *cfg, const wrc_contact *contacts,
                        size_t n, wrc_result *results, const wrc_cells *cells,
                        wrc_error *err);
    const char *(*device)(void *state); /* NULL: "cpu" */
    /* Writes the backend's own options in force into a full-size *o (NULL: none). */
    void (*options)(void *state, wrc_options *o);
    /* Optional: the whole log of the handle's program build; state NULL: the log of the
     * calling thread's last failed build (wrc_solver_build_log). */
    const char *(*build_log)(void *state);
    /* Optional, only with caps.validates: solve for n = 1 and no per-cell output, with
     * one contact's shorter call (wrc_solve's arguments checked already). NULL: solve. */
    wrc_status (*solve_one)(void *state, const wrc_config *cfg, const wrc_contact *contact,
                            wrc_result *result, wrc_error *err);
} wrc_backend_ops;

/* The backend of a kind (WRC_BACKEND_SERIAL..): NULL for AUTO or out of range; a vtable
 * without create where the backend is not compiled in (its name and why). */
const wrc_backend_ops *wrc__backend(wrc_backend_kind kind);
#define WRC__BACKEND_KINDS 4 /* the kinds after AUTO (checked in registry.c) */
/* The kind of a backend name, or WRC_BACKEND_AUTO for none. */
wrc_backend_kind wrc__backend_kind(const char *name);
/* 1 if compiled in and its probe passes; else 0 with the reason written. */
int wrc__backend_runnable(const wrc_backend_ops *ops, char *reason, size_t size);
/* "serial, openmp, ..." into buf: for messages. */
const char *wrc__backend_names(char *buf, size_t size);
extern const wrc_backend_ops wrc__serial_backend;

/* ---- options --------------------------------------------------------------------------- */
/* *full = the caller's first struct_size bytes over the defaults; a struct_size below
 * WRC_OPTIONS_SIZE_V1 fails naming options.struct_size. */
wrc_status wrc__options_read(const wrc_options *given, wrc_options *full, wrc_error *err);
/* Checks full-size options and builds the configuration the backends see, the one place
 * it is built: every field, the pressure sum, the kernel. caps (NULL: none) may force the
 * precision. Tables are the caller's (cfg->tables NULL). */
wrc_status wrc__config_from_options(const wrc_options *o, const wrc_backend_caps *caps,
                                    wrc_config *cfg, wrc_error *err);

/* Per-cell block of contact k. */
static inline size_t wrc__cell_offset(const wrc_config *cfg, size_t k)
{
    return k * (size_t)cfg->grid_x * (size_t)cfg->grid_y;
}

#endif
