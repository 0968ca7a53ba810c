#ifndef WRC_CREEPAGE_H
#define WRC_CREEPAGE_H

#include <wrc/status.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Creepages of a wheelset's two contacts from its kinematics (the paper's eq. 1-4, with
 * the curving term). Frame: x along the track in the running direction, y to the left,
 * z up; yaw psi positive nose-left; left wheel at y = +L_g, right wheel at y = -L_g.
 * With the absolute yaw rate Omega = psi_dot + V kappa:
 *   xi_L,R  = (R0 - r_L,R) / R0  -/+  L_g Omega / V
 *   eta     = y_dot / V - psi                     (both wheels)
 *   phi_L,R = Omega / V  -/+  sin(delta_L,R) / r_L,R
 * where delta is the contact angle, positive when the normal leans towards the track
 * centre (the flange side). The paper's right-wheel equations (3)-(4), written in a frame
 * whose y points right, are the left-wheel lines here. The rolling speed is V / R0. */

typedef struct wrc_wheelset_state {
    double speed;            /* V > 0 [m/s] */
    double lateral_velocity; /* y_dot, relative to the track [m/s] */
    double yaw;              /* psi, relative to the track [rad] */
    double yaw_rate;         /* psi_dot, relative to the track [rad/s] */
    double track_curvature;  /* kappa, positive for a curve to the left [1/m] */
    double nominal_radius;   /* R0 > 0 [m] */
    double half_gauge;       /* L_g > 0, half the distance between contact points [m] */
    double rolling_radius[2];/* r_L, r_R > 0 at the present contact points [m] */
    double contact_angle[2]; /* delta_L, delta_R [rad] */
} wrc_wheelset_state;

typedef struct wrc_creepage {
    double xi;  /* longitudinal [-] */
    double eta; /* lateral [-] */
    double phi; /* spin [rad/m] */
} wrc_creepage;

enum { WRC_LEFT = 0, WRC_RIGHT = 1 };

/* out[WRC_LEFT], out[WRC_RIGHT]; untouched on failure. */
WRC_API wrc_status wrc_wheelset_creepages(const wrc_wheelset_state *state, wrc_creepage out[2],
                                          wrc_error *err);

#ifdef __cplusplus
}
#endif

#endif
