/* A two-axle vehicle unit in the loop with libwrc: two wheelsets (lateral and yaw) on
 * primary springs to a frame (lateral and yaw), the car body taken to follow the track.
 * Public parameters: one bogie of the Manchester benchmark vehicle 1 (Iwnicki 1998).
 * Used by `wrc sim` and the tests; not part of the installed library. */
#ifndef WRC_SIM_VEHICLE_H
#define WRC_SIM_VEHICLE_H

#include <stddef.h>
#include <wrc/wrc.h>

typedef struct sim_params {
    double wheelset_mass, wheelset_yaw_inertia;     /* kg, kg m^2 */
    double frame_mass, frame_yaw_inertia;
    double primary_kx, primary_ky, primary_cx, primary_cy; /* per axlebox: N/m, N s/m */
    double secondary_ky, secondary_kyaw;            /* per bogie: N/m, N m/rad */
    double semi_wheelbase, primary_semi_spacing;    /* m */
    double nominal_radius, half_gauge;              /* R0, L_g */
    double conicity, contact_angle;                 /* lambda, delta0 at the centre [rad] */
    double rail_radius;                             /* m */
    double wheel_load;                              /* static, per wheel [N] */
    double cg_height;                               /* for the load transfer on curves [m] */
    double flange_clearance, flange_stiffness;      /* m, N/m */
    double friction, young, poisson;
} sim_params;

/* Manchester benchmark bogie values (vehicle-facts.md of the project's references). */
void sim_params_default(sim_params *p);

/* A wheel-rail geometry table (from a CSV file: y, r_L - r_R... see sim_geometry_load). */
typedef struct sim_geometry {
    size_t n;
    double *y, *dr, *dangle; /* lateral shift, rolling-radius difference r_L - r_R, delta_L - delta_R */
} sim_geometry;

/* CSV with columns y, delta_r, delta_angle (header row), y increasing. 1 on success. */
int sim_geometry_load(const char *path, sim_geometry *g, char *why, size_t why_size);
void sim_geometry_free(sim_geometry *g);

/* The track: a curve entered through a clothoid, or straight; plus an alignment
 * irregularity (ERRI B176 form) synthesised from a seed. */
typedef struct sim_track {
    double straight_length, transition_length; /* m */
    double curvature;                          /* of the full curve, positive left [1/m] */
    double cant;                               /* rail height difference [m], 1.5 m rail spacing */
    /* irregularity: y(s) = sum amp_k cos(omega_k s + phase_k) */
    size_t n_waves;
    double *amp, *omega, *phase;
} sim_track;

/* One-sided ERRI alignment PSD S(Omega) [m^2 / (rad/m)], A in m rad. */
double sim_erri_psd(double A, double omega);
/* Synthesises the irregularity over wavelengths [lmin, lmax] with period `period` m. */
int sim_track_irregularity(sim_track *t, double A, double lmin, double lmax, double period,
                           unsigned long seed);
void sim_track_free(sim_track *t);
/* Curvature, cant angle, and alignment (value and slope) at distance s. */
void sim_track_at(const sim_track *t, double s, double *kappa, double *cant_angle, double *y,
                  double *dy);

enum { SIM_DOF = 6 }; /* y1, psi1, y2, psi2, y_frame, psi_frame (1: leading wheelset) */

typedef struct sim_state {
    double t, s;              /* time [s], distance [m] */
    double q[SIM_DOF], v[SIM_DOF];
} sim_state;

/* One step's contact-law data: inputs and results for the 4 contacts
 * (0 leading left, 1 leading right, 2 trailing left, 3 trailing right). */
typedef struct sim_contacts {
    wrc_contact c[4];
    wrc_result r[4];
    double y_rel[2];          /* wheelset displacement relative to the track [m] */
    int flange[2];            /* in flange contact */
} sim_contacts;

typedef struct sim_model {
    sim_params p;
    sim_track track;
    const sim_geometry *geometry; /* NULL: conical wheels */
    double speed;
    int free_wheelset;            /* tests: one wheelset, no suspension (q[0], q[1] only) */
    double free_damping[2];       /* tests: lateral and yaw dampers to the track [N s/m, N m s] */
    double free_yaw_stiffness;    /* tests: a yaw spring to the track [N m/rad] */
    wrc_solver *solver;
    double solve_seconds;         /* wall time in wrc_solve during the last sim_step */
} sim_model;

/* Advances by dt with `substeps` semi-implicit Euler steps; the contact laws are called
 * once per substep with all the model's contacts (4, or 2 for a free wheelset). The last
 * call's data are left in *cs. Returns the library's status. */
wrc_status sim_step(sim_model *m, sim_state *x, double dt, int substeps, sim_contacts *cs);

/* Substeps needed for stability at this speed (the creep time constant m V / (2 f22)). */
int sim_substeps(const sim_model *m, double dt);

#endif
