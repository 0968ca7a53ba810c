/* SPDX-License-Identifier: Apache-2.0 */
/* A two-axle vehicle unit in the loop with libwrc: two wheelsets (lateral and yaw) on
 * primary springs to a bogie frame (lateral and yaw); the car body is quasi-static: it
 * follows the track in yaw and loads the frame through the secondary suspension with its
 * share of the unbalanced lateral force. Public parameters: one bogie of the Manchester
 * benchmark vehicle 1 (Iwnicki 1998). Equations and sources: docs/vehicle.md.
 * Used by `wrc sim` and the tests; not part of the installed library. */
#ifndef WRC_SIM_VEHICLE_H
#define WRC_SIM_VEHICLE_H

#include <stddef.h>
#include <wrc/wrc.h>

#include "track.h"
#include "wheel_rail.h"

typedef struct sim_params {
    double wheelset_mass, wheelset_yaw_inertia;     /* kg, kg m^2 */
    double frame_mass, frame_yaw_inertia;
    double body_mass_share;                         /* the car body's mass per bogie [kg] */
    double primary_kx, primary_ky, primary_cx, primary_cy; /* per axlebox: N/m, N s/m */
    double secondary_kyaw;                          /* frame to body, per bogie [N m/rad] */
    double semi_wheelbase, primary_semi_spacing;    /* m */
    double nominal_radius, half_gauge;              /* R0, L_g */
    double conicity, contact_angle;                 /* lambda, delta0 at the centre [rad] */
    double rail_radius;                             /* rail head transverse radius [m] */
    double wheel_load;                              /* static, per wheel, vertical [N] */
    double cg_height;                               /* for the load transfer on curves [m] */
    double flange_clearance, flange_stiffness;      /* m, N/m */
    double flange_angle, flange_height;             /* rad, m: Nadal and the flange-passed shift */
    double friction, young, poisson;
} sim_params;

/* Manchester benchmark bogie values; see docs/vehicle.md for each source. */
void sim_params_default(sim_params *p);

/* The wheelset's contact geometry at a lateral shift y relative to the track: what every
 * part of the model (rolling radii, spin, normal-force directions, gravitational
 * stiffness, Hertz) takes its geometry from. */
typedef struct sim_wheelset_geometry {
    double r[2];          /* rolling radii, WRC_LEFT / WRC_RIGHT [m] */
    double delta[2];      /* contact angles, positive leaning to the track centre [rad] */
    double wheel_radius;  /* wheel transverse radius at the contacts, concave > 0 [m] */
} sim_wheelset_geometry;

/* A geometry from elsewhere (a real-profile module): fills *g for the shift y [m]. */
typedef void (*sim_geometry_fn)(const void *ctx, double y, sim_wheelset_geometry *g);

/* A tabulated geometry (CSV y, delta_r, delta_angle: r_L - r_R and delta_L - delta_R). */
typedef struct sim_geometry {
    size_t n;
    double *y, *dr, *dangle;
} sim_geometry;

/* CSV with columns y, delta_r, delta_angle (header row), y increasing. 1 on success. */
int sim_geometry_load(const char *path, sim_geometry *g, char *why, size_t why_size);
void sim_geometry_free(sim_geometry *g);

/* The default geometry: linearised circular-arc profiles (Wickens): wheel tread radius
 * R_w over rail head radius R_r, contact angle delta0 at the centre. From the conicity
 * lambda and delta0 it derives R_w and the contact-angle parameter epsilon, so that
 *   r_L,R = R0 +- lambda y,   delta_L,R = delta0 +- epsilon y / L_g.
 * Returns 0 (and why) when lambda is too small for a concave tread with this delta0. */
typedef struct sim_profile_model {
    double wheel_radius, epsilon;
} sim_profile_model;
int sim_profile_derive(const sim_params *p, sim_profile_model *out, char *why, size_t why_size);

enum { SIM_DOF = 6 }; /* y1, psi1, y2, psi2, y_frame, psi_frame (1: leading wheelset) */

typedef struct sim_state {
    double t, s;              /* time [s], distance of the bogie centre [m] */
    double q[SIM_DOF], v[SIM_DOF]; /* each body relative to the design track at its place */
} sim_state;

/* One evaluation's contact-law data and the wheel-rail forces they give. Wheels: 0
 * leading left, 1 leading right, 2 trailing left, 3 trailing right. Contacts 0..3 are
 * the wheels' main points (on profiles: the one carrying the larger load); with real
 * profiles a wheel's second loaded point (tread and flange) follows from 4 on, so one
 * wrc_solve batch holds 4 to 8 contacts (2 to 4 for a free wheelset). */
enum { SIM_MAX_CONTACTS = 8 };
typedef struct sim_contacts {
    int n;                                /* contacts in the batch */
    wrc_contact c[SIM_MAX_CONTACTS];
    wrc_result r[SIM_MAX_CONTACTS];
    int wheel[SIM_MAX_CONTACTS];          /* the wheel of each contact */
    double angle[SIM_MAX_CONTACTS];       /* contact angle, + towards the track centre [rad] */
    double arm[SIM_MAX_CONTACTS];         /* lateral place from the wheelset centre, left + [m] */
    double gap[SIM_MAX_CONTACTS];         /* the point's vertical gap before loading [m] */
    int points[4];                        /* loaded points per wheel (1 or 2) */
    double y_rel[2];          /* wheelset shift relative to the irregular track [m] */
    double wheel_lateral[4];  /* Y: lateral force of the wheel on the rail, positive outward [N] */
    double wheel_vertical[4]; /* Q: vertical wheel load [N] */
    int flange[2];            /* cone: beyond the flange clearance; profiles: a flange point loaded */
    int beyond_table;         /* profiles: a shift past the table's range (past the flange) */
    int slender;              /* contacts passed at Kalker's table end (a/b beyond 10) */
} sim_contacts;

/* A sliding mean over SIM_MEAN_WINDOW_M of track, advanced in bins of
 * SIM_MEAN_WINDOW_M / SIM_MEAN_BINS (EN 14363 takes Y/Q as a 2 m sliding mean). */
#define SIM_MEAN_WINDOW_M 2.0
#define SIM_MEAN_BINS 20
typedef struct sim_sliding_mean {
    double bin[SIM_MEAN_BINS]; /* the signal's integral over each of the last bins [m] */
    double open;               /* its integral over the bin being filled [m] */
    double filled;             /* how far that bin is filled [m] */
    int done, next;            /* bins completed (up to SIM_MEAN_BINS), the ring's next slot */
    double max;                /* largest mean over a whole window; NaN before the first */
} sim_sliding_mean;
void sim_sliding_mean_reset(sim_sliding_mean *m);
/* The signal held at value over the next distance metres of track. */
void sim_sliding_mean_add(sim_sliding_mean *m, double value, double distance);

/* Safety indicators accumulated by sim_step (reset with sim_indicators_reset). */
typedef struct sim_indicators {
    double max_y_over_q[4];   /* largest Y/Q per wheel, instantaneous */
    sim_sliding_mean y_over_q_2m[4]; /* Y/Q per wheel, its 2 m sliding mean (.max: largest) */
    double max_unloading;     /* largest (Q0 - Q) / Q0 over the wheels */
    double max_shift;         /* largest |y_rel| of either wheelset [m] */
    double max_force_ratio;   /* largest |F| / (f N) */
    double flange_time[2];    /* time beyond the flange clearance per wheelset [s] */
    double prev_y[2];         /* last sample, for the flange-time interpolation */
    int have_prev;
} sim_indicators;
void sim_indicators_reset(sim_indicators *ind);

typedef struct sim_model {
    sim_params p;
    sim_track track;
    sim_geometry_fn geometry_fn;  /* if set, the geometry (with geometry_ctx); else: */
    const void *geometry_ctx;
    const sim_geometry *geometry; /* a table; NULL: the linearised circular-arc profiles */
    const sim_profiles *profiles; /* real profiles (takes precedence over all the above) */
    double geometric_stiffness;   /* profiles: the largest lateral stiffness of the normal
                                     forces, by prepare, for the step control [N/m] */
    sim_profile_model profile;    /* filled by sim_model_prepare */
    double speed;
    int free_wheelset;            /* tests: one wheelset, no suspension (q[0], q[1] only) */
    double free_damping[2];       /* tests: lateral and yaw dampers to the track [N s/m, N m s] */
    double free_yaw_stiffness;    /* tests: a yaw spring to the track [N m/rad] */
    double free_lateral_force;    /* tests: a steady lateral force on it, + left [N] */
    wrc_solver *solver;
    double lateral_creep_coefficient; /* f22 per wheel at the static load [N], by prepare */
    double solve_seconds;         /* wall time in wrc_solve during the last sim_step */
    double geometry_seconds;      /* wall time in the contact geometry (profiles: table
                                     lookup and load sharing) during the last sim_step */
    int max_batch;                /* the largest wrc_solve batch of the last sim_step */
    size_t slender_contacts;      /* contact evaluations passed at a/b = 10 (all steps) */
    wrc_error error;              /* the detail when sim_step fails */
    sim_indicators ind;
} sim_model;

/* Derives the profile model and the creep coefficient the step control needs. With real
 * profiles it also takes R0, the flange-contact shift (as the flange clearance) and the
 * largest contact angle (Nadal's) from them, and scans their lateral stiffness.
 * Returns WRC_OK, or a status with the reason in why. */
wrc_status sim_model_prepare(sim_model *m, char *why, size_t why_size);

/* The geometry of a wheelset at shift y relative to the track. */
void sim_geometry_at(const sim_model *m, double y, sim_wheelset_geometry *g);

/* Advances by dt in `substeps` classical Runge-Kutta (RK4) steps; the contact laws are
 * called 4 times per substep with all the model's contacts (4, or 2 for a free
 * wheelset). *cs receives the contacts at the step's start state; the indicators are
 * updated at every substep's start. Returns the library's status. */
wrc_status sim_step(sim_model *m, sim_state *x, double dt, int substeps, sim_contacts *cs);

/* Substeps per step of dt so that each RK4 substep h keeps h / tau_creep <= 0.5 and
 * h omega <= 0.3 for the stiffest spring: flange (cone) or the profiles' geometric
 * stiffness, or primary yaw (docs/vehicle.md).
 * Computed in double, so it never overflows: a count above SIM_MAX_SUBSTEPS (a speed too
 * slow for this step, or zero) is returned as SIM_MAX_SUBSTEPS + 1. */
#define SIM_MAX_SUBSTEPS 1000
int sim_substeps(const sim_model *m, double dt);

#endif
