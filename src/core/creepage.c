/* Creepages from wheelset kinematics: the paper's eq. (1)-(4) with the curving term. */
#include <math.h>

#include "internal.h"

wrc_status wrc_wheelset_creepages(const wrc_wheelset_state *s, wrc_creepage out[2], wrc_error *err)
{
    if (!s || !out)
        return wrc__fail(err, WRC_NULL_POINTER, s ? "out" : "state", NAN,
                         "wrc_wheelset_creepages: the %s pointer is NULL", s ? "out" : "state");
    const double v[] = {s->speed, s->lateral_velocity, s->yaw, s->yaw_rate, s->track_curvature,
                        s->nominal_radius, s->half_gauge, s->rolling_radius[0],
                        s->rolling_radius[1], s->contact_angle[0], s->contact_angle[1]};
    static const char *const names[] = {"speed", "lateral_velocity", "yaw", "yaw_rate",
                                        "track_curvature", "nominal_radius", "half_gauge",
                                        "rolling_radius[0]", "rolling_radius[1]",
                                        "contact_angle[0]", "contact_angle[1]"};
    for (int i = 0; i < (int)(sizeof v / sizeof v[0]); i++) {
        if (!isfinite(v[i]))
            return wrc__fail(err, WRC_INVALID_ARGUMENT, names[i], v[i],
                             "%s = %g: must be a finite number", names[i], v[i]);
        /* speed, radii and half gauge must be positive */
        int positive = i == 0 || i == 5 || i == 6 || i == 7 || i == 8;
        if (positive && !(v[i] > 0.0))
            return wrc__fail(err, WRC_INVALID_ARGUMENT, names[i], v[i],
                             "%s = %g: must be positive", names[i], v[i]);
    }
    double V = s->speed, R0 = s->nominal_radius;
    double omega = s->yaw_rate + V * s->track_curvature; /* absolute yaw rate */
    double eta = s->lateral_velocity / V - s->yaw;
    for (int side = 0; side < 2; side++) {
        double sign = side == WRC_LEFT ? -1.0 : 1.0;
        double r = s->rolling_radius[side];
        out[side].xi = (R0 - r) / R0 + sign * s->half_gauge * omega / V;
        out[side].eta = eta;
        out[side].phi = omega / V + sign * sin(s->contact_angle[side]) / r;
    }
    return WRC_OK;
}
