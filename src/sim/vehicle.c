/* SPDX-License-Identifier: Apache-2.0 */
/* The vehicle model of `wrc sim`: x along the track, y to the left, z up, yaw nose-left;
 * linear suspension, non-linear contact from libwrc, classical RK4 in time.
 * The equations are written out in docs/vehicle.md. */
#define _POSIX_C_SOURCE 200809L
#include "vehicle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

void sim_params_default(sim_params *p)
{
    memset(p, 0, sizeof *p);
    p->wheelset_mass = 1813.0;          /* Manchester benchmark vehicle 1 (Iwnicki 1998) */
    p->wheelset_yaw_inertia = 1120.0;
    p->frame_mass = 2615.0;
    p->frame_yaw_inertia = 3067.0;
    p->body_mass_share = 32000.0 / 2;   /* car body over two bogies */
    p->primary_kx = 31.391e6;
    p->primary_ky = 3.884e6;
    p->primary_cx = 15e3;
    p->primary_cy = 2e3;
    p->secondary_kyaw = 2 * 160e3 * 1.0 * 1.0; /* x springs 160 kN/m at +-1 m (assumed): 2 k d^2 */
    p->semi_wheelbase = 1.28;
    p->primary_semi_spacing = 1.0;
    p->nominal_radius = 0.46;
    p->half_gauge = 0.752;
    p->conicity = 0.2;                  /* assumed: an equivalent conicity of S1002/UIC60 */
    p->contact_angle = 0.029;           /* S1002 on UIC60 1:40, centred */
    p->rail_radius = 0.3;               /* UIC60 head crown */
    p->wheel_load = 54.5e3;             /* (16000 + 2615 + 2 x 1813) kg g / 4 */
    p->cg_height = 1.2;                 /* assumed */
    p->flange_clearance = 6.5e-3;       /* S1002 on UIC60, vehicle-facts.md [D] */
    p->flange_stiffness = 20e6;         /* assumed: a stiff lateral rail spring */
    p->flange_angle = 70.0 * 3.14159265358979323846 / 180.0; /* S1002 flange flank (assumed) */
    p->flange_height = 0.028;           /* S1002 nominal */
    p->friction = 0.3;
    p->young = 2.1e11;
    p->poisson = 0.28;
}

int sim_geometry_load(const char *path, sim_geometry *g, char *why, size_t why_size)
{
    memset(g, 0, sizeof *g);
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(why, why_size, "cannot open '%s'", path);
        return 0;
    }
    char line[512];
    size_t cap = 0;
    int ok = 1;
    long lineno = 0;
    while (ok && fgets(line, sizeof line, f)) {
        lineno++;
        if (line[0] == '#' || lineno == 1) /* the header */
            continue;
        double y, dr, da;
        if (sscanf(line, "%lf,%lf,%lf", &y, &dr, &da) != 3 || !isfinite(y) || !isfinite(dr) ||
            !isfinite(da)) {
            snprintf(why, why_size, "%s:%ld: want y,delta_r,delta_angle (finite)", path, lineno);
            ok = 0;
            break;
        }
        if (g->n == cap) {
            cap = cap ? 2 * cap : 64;
            double *ny = realloc(g->y, cap * sizeof *ny), *nr = realloc(g->dr, cap * sizeof *nr),
                   *na = realloc(g->dangle, cap * sizeof *na);
            if (ny)
                g->y = ny;
            if (nr)
                g->dr = nr;
            if (na)
                g->dangle = na;
            if (!ny || !nr || !na) {
                snprintf(why, why_size, "out of memory");
                ok = 0;
                break;
            }
        }
        if (g->n && !(y > g->y[g->n - 1])) {
            snprintf(why, why_size, "%s:%ld: y must increase", path, lineno);
            ok = 0;
            break;
        }
        g->y[g->n] = y;
        g->dr[g->n] = dr;
        g->dangle[g->n] = da;
        g->n++;
    }
    fclose(f);
    if (ok && g->n < 2) {
        snprintf(why, why_size, "%s: fewer than two rows", path);
        ok = 0;
    }
    if (!ok)
        sim_geometry_free(g);
    return ok;
}

void sim_geometry_free(sim_geometry *g)
{
    free(g->y);
    free(g->dr);
    free(g->dangle);
    memset(g, 0, sizeof *g);
}

/* Linear interpolation in the table, clamped at its ends. */
static void table_at(const sim_geometry *g, double y, double *dr, double *da)
{
    size_t lo = 0, hi = g->n - 1;
    if (!(y > g->y[0]) || y >= g->y[hi]) {
        size_t k = y >= g->y[hi] ? hi : 0;
        *dr = g->dr[k];
        *da = g->dangle[k];
        return;
    }
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (g->y[mid] <= y)
            lo = mid;
        else
            hi = mid;
    }
    double w = (y - g->y[lo]) / (g->y[hi] - g->y[lo]);
    *dr = g->dr[lo] + w * (g->dr[hi] - g->dr[lo]);
    *da = g->dangle[lo] + w * (g->dangle[hi] - g->dangle[lo]);
}

int sim_profile_derive(const sim_params *p, sim_profile_model *out, char *why, size_t why_size)
{
    /* Wickens' linearised circular-arc profiles, with the wheelset's roll theta = lambda y / L_g:
     *   lambda = delta0 u / (1 - c u),  u = R_w / (R_w - R_r),  c = delta0 (R0 + R_r) / L_g
     *   epsilon = (L_g + lambda (R0 + R_w)) / (R_w - R_r)          (docs/vehicle.md) */
    const double d0 = p->contact_angle, lam = p->conicity, Rr = p->rail_radius;
    const double c = d0 * (p->nominal_radius + Rr) / p->half_gauge;
    double u = lam / (d0 + lam * c);
    if (!(d0 > 0) || !(u > 1.0) || !isfinite(u)) {
        snprintf(why, why_size,
                 "conicity %g with contact angle %g rad: circular-arc profiles need conicity > "
                 "%.4g (a concave tread)",
                 lam, d0, d0 / (1.0 - c));
        return 0;
    }
    out->wheel_radius = Rr * u / (u - 1.0);
    out->epsilon = (p->half_gauge + lam * (p->nominal_radius + out->wheel_radius)) /
                   (out->wheel_radius - Rr);
    return 1;
}

void sim_geometry_at(const sim_model *m, double y, sim_wheelset_geometry *g)
{
    if (m->geometry_fn) {
        m->geometry_fn(m->geometry_ctx, y, g);
        return;
    }
    const sim_params *p = &m->p;
    double dr, da;
    if (m->geometry) {
        table_at(m->geometry, y, &dr, &da);
    } else {
        /* the tread's linear model, held at the flange clearance beyond it: there the
         * flange spring takes over, and the extrapolated contact angle would reach 90 deg */
        double yc = fmax(-p->flange_clearance, fmin(p->flange_clearance, y));
        dr = 2.0 * p->conicity * yc;
        da = 2.0 * m->profile.epsilon * yc / p->half_gauge;
    }
    g->r[WRC_LEFT] = p->nominal_radius + 0.5 * dr;
    g->r[WRC_RIGHT] = p->nominal_radius - 0.5 * dr;
    g->delta[WRC_LEFT] = p->contact_angle + 0.5 * da;
    g->delta[WRC_RIGHT] = p->contact_angle - 0.5 * da;
    g->wheel_radius = m->profile.wheel_radius;
}

static int wheel_points(const sim_model *m, const wrc_wheelset_contact *g, int side, double q,
                        const wrc_contact_point *pt[2], double normal[2], wrc_error *err);

/* The centred contact's Hertz input: the cone's radii, or the profiles' curvatures. */
static wrc_status centred_contact(const sim_model *m, wrc_hertz_input *in, wrc_error *e)
{
    memset(in, 0, sizeof *in);
    in->young = m->p.young;
    in->poisson = m->p.poisson;
    if (m->profiles) {
        wrc_wheelset_contact g;
        wrc_wheelset_contact_init(&g);
        wrc_status s = wrc_geometry_table_lookup(m->profiles->table, 0.0, &g, e);
        if (s)
            return s;
        const wrc_contact_point *pt = &g.point[WRC_LEFT][g.touching[WRC_LEFT]];
        in->load = m->p.wheel_load / cos(pt->contact_angle);
        in->geometry.kind = WRC_GEOMETRY_CURVATURES;
        in->geometry.curvature_a = pt->curvature_a;
        in->geometry.curvature_b = pt->curvature_b;
        return WRC_OK;
    }
    sim_wheelset_geometry g;
    sim_geometry_at(m, 0.0, &g);
    in->load = m->p.wheel_load / cos(g.delta[0]);
    in->geometry.kind = WRC_GEOMETRY_RADII;
    in->geometry.rolling_radius = g.r[0];
    in->geometry.wheel_radius = g.wheel_radius;
    in->geometry.rail_radius = m->p.rail_radius;
    return WRC_OK;
}

/* The lateral force of the normal forces on a wheelset at shift y under static loads. */
static wrc_status normal_lateral_force(const sim_model *m, double y, double *f, wrc_error *e)
{
    wrc_wheelset_contact g;
    wrc_wheelset_contact_init(&g);
    wrc_status s = wrc_geometry_table_lookup(m->profiles->table, y, &g, e);
    if (s)
        return s;
    *f = 0.0;
    for (int side = 0; side < 2; side++) {
        const wrc_contact_point *pt[2];
        double normal[2];
        int n = wheel_points(m, &g, side, m->p.wheel_load, pt, normal, e);
        if (n < 0)
            return WRC_OUT_OF_RANGE;
        for (int i = 0; i < n; i++)
            *f += (side == WRC_LEFT ? -1.0 : 1.0) * normal[i] * sin(pt[i]->contact_angle);
    }
    return WRC_OK;
}

/* The profiles' largest lateral stiffness -dF/dy of the normal forces, sampled at a tenth
 * of the table's step over its range: it bounds the substep as the flange spring does
 * for the cone. Shifts where a point is not Hertzian are skipped: a run stops there. */
static void geometric_stiffness(sim_model *m)
{
    const double h = 0.1 * SIM_PROFILE_TABLE_STEP, lim = m->profiles->y_limit;
    const long n = (long)floor(2.0 * lim / h);
    double prev = 0.0, f;
    int have_prev = 0;
    wrc_error e;
    m->geometric_stiffness = 0.0;
    for (long i = 0; i <= n; i++) {
        int ok = normal_lateral_force(m, fmin(lim, -lim + (double)i * h), &f, &e) == WRC_OK;
        if (ok && have_prev)
            m->geometric_stiffness = fmax(m->geometric_stiffness, fabs(f - prev) / h);
        prev = f;
        have_prev = ok;
    }
}

wrc_status sim_model_prepare(sim_model *m, char *why, size_t why_size)
{
    int own_model = !m->geometry_fn && !m->geometry && !m->profiles;
    if (own_model && !sim_profile_derive(&m->p, &m->profile, why, why_size))
        return WRC_INVALID_ARGUMENT;
    if (m->geometry)
        m->profile.wheel_radius = INFINITY; /* a table carries no transverse radius: cones */
    wrc_error e;
    if (m->profiles) { /* the geometry's own values replace the cone's assumptions */
        m->p.nominal_radius = m->profiles->nominal_radius;
        m->p.flange_clearance = m->profiles->flange_shift;
        m->p.flange_angle = m->profiles->max_contact_angle;
        geometric_stiffness(m);
    }
    wrc_hertz_input in;
    wrc_hertz_result h;
    wrc_creep_coefficients k;
    wrc_status s = centred_contact(m, &in, &e);
    if (!s)
        s = wrc_hertz(&in, WRC_HERTZ_TABLE, &h, &e);
    if (!s)
        s = wrc_kalker_coefficients(h.a / h.b, m->p.poisson, &k, &e);
    if (s) {
        snprintf(why, why_size, "the centred contact: %s", e.message);
        return s;
    }
    double G = m->p.young / (2.0 * (1.0 + m->p.poisson));
    m->lateral_creep_coefficient = G * h.a * h.b * k.c22;
    sim_indicators_reset(&m->ind);
    return WRC_OK;
}

int sim_substeps(const sim_model *m, double dt)
{
    const sim_params *p = &m->p;
    double f = m->lateral_creep_coefficient > 0 ? m->lateral_creep_coefficient : 8e6;
    /* the fastest rates: lateral and yaw creep damping, flange and primary yaw springs */
    double creep = fmax(2.0 * f / (p->wheelset_mass * m->speed),
                        2.0 * f * p->half_gauge * p->half_gauge / (p->wheelset_yaw_inertia * m->speed));
    double d2 = p->primary_semi_spacing * p->primary_semi_spacing;
    double lateral = m->profiles ? m->geometric_stiffness : p->flange_stiffness;
    double omega = sqrt(fmax(lateral / p->wheelset_mass,
                             2.0 * p->primary_kx * d2 / p->wheelset_yaw_inertia));
    double n = ceil(dt * fmax(creep / 0.5, omega / 0.3));
    if (!(n <= SIM_MAX_SUBSTEPS)) /* also NaN and inf */
        return SIM_MAX_SUBSTEPS + 1;
    return n < 1 ? 1 : (int)n;
}

void sim_sliding_mean_reset(sim_sliding_mean *m)
{
    memset(m, 0, sizeof *m);
    m->max = NAN;
}

void sim_sliding_mean_add(sim_sliding_mean *m, double value, double distance)
{
    const double width = SIM_MEAN_WINDOW_M / SIM_MEAN_BINS;
    if (!(distance > 0 && distance < INFINITY))
        return;
    for (;;) {
        double room = width - m->filled;
        if (distance < room) {
            if (distance > 0) { /* an infinite value times 0 m would be NaN */
                m->open += value * distance;
                m->filled += distance;
            }
            return;
        }
        /* the bin closes here, exactly at its width (no rounding drift of filled) */
        m->bin[m->next] = m->open + value * room;
        m->next = (m->next + 1) % SIM_MEAN_BINS;
        m->open = m->filled = 0.0;
        distance -= room;
        if (m->done < SIM_MEAN_BINS)
            m->done++;
        if (m->done == SIM_MEAN_BINS) { /* a whole window: summed afresh, no drift */
            double sum = 0.0;
            for (int k = 0; k < SIM_MEAN_BINS; k++)
                sum += m->bin[k];
            double mean = sum / SIM_MEAN_WINDOW_M;
            m->max = isnan(m->max) || mean > m->max ? mean : m->max;
        }
    }
}

void sim_indicators_reset(sim_indicators *ind)
{
    memset(ind, 0, sizeof *ind);
    for (int k = 0; k < 4; k++)
        sim_sliding_mean_reset(&ind->y_over_q_2m[k]);
}

/* The bodies' state at one RK4 stage. */
typedef struct stage {
    double t, s;
    double q[SIM_DOF], v[SIM_DOF];
} stage;

/* One contact's data: the material, the load and the creepages. */
static void fill_contact(const sim_params *p, double load, const wrc_creepage *cr, wrc_contact *c)
{
    wrc_contact_init(c);
    c->load = load;
    c->young = p->young;
    c->poisson = p->poisson;
    c->friction = p->friction;
    c->xi = cr->xi;
    c->eta = cr->eta;
    c->phi = cr->phi;
}

/* The cone's contacts of wheelset w at shift y: one per wheel at +-L_g. */
static wrc_status cone_contacts(const sim_model *m, wrc_wheelset_state *st, int w, double y,
                                sim_contacts *cs, wrc_error *err)
{
    const sim_params *p = &m->p;
    sim_wheelset_geometry g;
    sim_geometry_at(m, y, &g);
    for (int side = 0; side < 2; side++) {
        st->rolling_radius[side] = g.r[side];
        st->contact_angle[side] = g.delta[side];
    }
    wrc_creepage cr[2];
    wrc_status s = wrc_wheelset_creepages(st, cr, err);
    if (s)
        return s;
    for (int side = 0; side < 2; side++) {
        int k = 2 * w + side;
        wrc_contact *c = &cs->c[k];
        /* the normal force whose vertical part is Q */
        fill_contact(p, cs->wheel_vertical[k] / cos(g.delta[side]), &cr[side], c);
        c->geometry.kind = WRC_GEOMETRY_RADII;
        c->geometry.rolling_radius = g.r[side];
        c->geometry.wheel_radius = g.wheel_radius;
        c->geometry.rail_radius = p->rail_radius;
        cs->wheel[k] = k;
        cs->angle[k] = g.delta[side];
        cs->arm[k] = side == WRC_LEFT ? p->half_gauge : -p->half_gauge;
        cs->gap[k] = 0.0;
        cs->points[k] = 1;
    }
    cs->flange[w] = fabs(y) > p->flange_clearance;
    return WRC_OK;
}

/* The profiles' points of the wheel `side` at the looked-up contact g, with their loads
 * shared from Q by the elastic approach (wheel_rail.h); returns the loaded count (1, 2),
 * main point first, or -1 with err set. */
static int wheel_points(const sim_model *m, const wrc_wheelset_contact *g, int side, double q,
                        const wrc_contact_point *pt[2], double normal[2], wrc_error *err)
{
    int n = 0;
    for (int slot = 0; slot < 2; slot++)
        if (g->point[side][slot].valid)
            pt[n++] = &g->point[side][slot];
    if (n == 0) {
        err->status = WRC_OUT_OF_RANGE;
        snprintf(err->field, sizeof err->field, "geometry");
        err->value = g->lateral_shift;
        snprintf(err->message, sizeof err->message, "no contact point on a wheel at y = %g m",
                 g->lateral_shift);
        return -1;
    }
    if (n == 2 && pt[1]->gap < pt[0]->gap) { /* the touching point first */
        const wrc_contact_point *t = pt[0];
        pt[0] = pt[1], pt[1] = t;
    }
    double gap[2] = {0.0, 0.0}, delta[2] = {0.0, 0.0}, k[2] = {1.0, 1.0};
    for (int i = 0; i < n; i++) {
        /* interpolated rows may leave both gaps slightly apart from 0 */
        gap[i] = pt[i]->gap - pt[0]->gap;
        delta[i] = pt[i]->contact_angle;
    }
    for (int i = 0; i < n; i++) {
        if (n == 2 && sim_hertz_approach_constant(pt[i]->curvature_a, pt[i]->curvature_b,
                                                  m->p.young, m->p.poisson, &k[i], err))
            return -1;
        /* the other point is out of reach when its gap exceeds the approach of the
         * touching point alone: then it carries nothing */
        if (n == 2 && i == 0) {
            double alone = q / cos(delta[0]);
            if (gap[1] >= k[0] * cbrt(alone * alone) / cos(delta[0]))
                n = 1;
        }
    }
    (void)sim_share_load(n, gap, delta, k, q, normal);
    /* a point that only just touches (under 1e-6 of the wheel load, or 0.01 N, above the
     * library's smallest load of 0.001 N) is merged into the other: at most 1e-6 Q moved */
    double least = fmax(1e-6 * q, 0.01);
    for (int i = 0; n == 2 && i < 2; i++)
        if (normal[i] < least) {
            pt[0] = pt[1 - i];
            normal[0] = q / cos(pt[0]->contact_angle);
            normal[1] = 0.0;
            n = 1;
        }
    if (n == 2 && normal[1] > normal[0]) { /* main point first */
        const wrc_contact_point *t = pt[0];
        pt[0] = pt[1], pt[1] = t;
        double x = normal[0];
        normal[0] = normal[1], normal[1] = x;
    }
    return n;
}

/* A point's ellipse for the contact laws: its curvatures A, B. Kalker's coefficients end
 * at a/b = 10 (or 0.1), which a flange point passes (a/b near 20: long in the rolling
 * direction); such a contact is passed as the ellipse of the same area at the table's
 * end, a/b = 10 (docs/vehicle.md, "Slender flange contacts"). a/b < B/A holds for every
 * Hertz ellipse, so Hertz is solved here only where B/A or A/B exceeds 10. */
static wrc_status point_geometry(const sim_model *m, const wrc_contact_point *pt, double load,
                                 wrc_geometry *g, wrc_error *err)
{
    if (!pt->hertzian) {
        err->status = WRC_OUT_OF_RANGE;
        snprintf(err->field, sizeof err->field, "geometry");
        err->value = pt->curvature_b;
        snprintf(err->message, sizeof err->message,
                 "a loaded point touches conformally (B = %.3g 1/m <= 0, wheel y %.2f mm): not "
                 "a Hertzian contact, which the contact laws need", pt->curvature_b,
                 1e3 * pt->wheel_y);
        return WRC_OUT_OF_RANGE;
    }
    g->kind = WRC_GEOMETRY_CURVATURES;
    g->curvature_a = pt->curvature_a;
    g->curvature_b = pt->curvature_b;
    double ratio = pt->curvature_b / pt->curvature_a;
    if (ratio <= WRC_KALKER_MAX_RATIO && ratio >= WRC_KALKER_MIN_RATIO)
        return WRC_OK;
    wrc_hertz_input in = {.load = load, .young = m->p.young, .poisson = m->p.poisson, .geometry = *g};
    wrc_hertz_result h;
    wrc_status s = wrc_hertz(&in, WRC_HERTZ_TABLE, &h, err);
    if (s == WRC_OUT_OF_RANGE)
        s = wrc_hertz(&in, WRC_HERTZ_EXACT, &h, err);
    if (s)
        return s;
    /* just inside the table end, clear of the rounding of a / b */
    double g_ab = h.a / h.b, lim = g_ab > 1 ? WRC_KALKER_MAX_RATIO * (1 - 1e-9) : WRC_KALKER_MIN_RATIO * (1 + 1e-9);
    if (g_ab <= WRC_KALKER_MAX_RATIO && g_ab >= WRC_KALKER_MIN_RATIO)
        return WRC_OK;
    g->kind = WRC_GEOMETRY_SEMI_AXES;
    g->semi_axis_a = sqrt(h.a * h.b * lim);
    g->semi_axis_b = sqrt(h.a * h.b / lim);
    return WRC_OK;
}

/* The profiles' contacts of wheelset w at shift y: one or two points per wheel; a second
 * loaded point joins the batch after the main ones. */
static wrc_status profile_contacts(const sim_model *m, wrc_wheelset_state *st, int w, double y,
                                   sim_contacts *cs, wrc_error *err)
{
    const sim_profiles *pr = m->profiles;
    wrc_wheelset_contact g;
    wrc_wheelset_contact_init(&g);
    cs->beyond_table |= fabs(y) > pr->y_limit;
    double yc = fmax(-pr->y_limit, fmin(pr->y_limit, y)); /* the run stops past it */
    wrc_status s = wrc_geometry_table_lookup(pr->table, yc, &g, err);
    if (s)
        return s;
    cs->flange[w] = 0;
    const wrc_contact_point *pt[2][2];
    double normal[2][2], rolling = 0.0;
    int n[2];
    for (int side = 0; side < 2; side++) {
        n[side] = wheel_points(m, &g, side, cs->wheel_vertical[2 * w + side], pt[side],
                               normal[side], err);
        if (n[side] < 0)
            return WRC_OUT_OF_RANGE;
        double nr = 0.0, nn = 0.0; /* the wheel's load-weighted rolling radius */
        for (int i = 0; i < n[side]; i++) {
            nr += normal[side][i] * pt[side][i]->rolling_radius;
            nn += normal[side][i];
        }
        rolling += 0.5 * nr / nn;
    }
    /* the wheelset spins freely: it rolls at V / rolling, the mean of its wheels' radii,
     * so that the longitudinal creepages of one point per wheel cancel (docs/vehicle.md) */
    st->nominal_radius = rolling;
    for (int side = 0; side < 2; side++) {
        const int wheel = 2 * w + side;
        cs->points[wheel] = n[side];
        for (int i = 0; i < n[side]; i++) {
            const wrc_contact_point *p = pt[side][i];
            int k = i == 0 ? wheel : cs->n++;
            double arm = p->track_y - yc;
            /* each point's own creepages: its radius, angle (spin) and lateral arm */
            st->half_gauge = fabs(arm);
            st->rolling_radius[0] = st->rolling_radius[1] = p->rolling_radius;
            st->contact_angle[0] = st->contact_angle[1] = p->contact_angle;
            wrc_creepage cr[2];
            if ((s = wrc_wheelset_creepages(st, cr, err)))
                return s;
            fill_contact(&m->p, normal[side][i], &cr[side], &cs->c[k]);
            if ((s = point_geometry(m, p, normal[side][i], &cs->c[k].geometry, err)))
                return s;
            cs->slender += cs->c[k].geometry.kind == WRC_GEOMETRY_SEMI_AXES;
            cs->wheel[k] = wheel;
            cs->angle[k] = p->contact_angle;
            cs->arm[k] = arm;
            cs->gap[k] = p->gap;
            cs->flange[w] |= p->flange;
        }
    }
    return WRC_OK;
}

/* The contacts of wheelset w (0 leading, 1 trailing) at the stage x. */
static wrc_status wheelset_contacts(const sim_model *m, const stage *x, int w, sim_contacts *cs,
                                    double *unbalanced, wrc_error *err)
{
    const sim_params *p = &m->p;
    double sw = m->free_wheelset ? x->s : x->s + (w == 0 ? 1 : -1) * p->semi_wheelbase;
    double kappa, cant, yi, dyi;
    sim_track_at(&m->track, sw, &kappa, &cant, &yi, &dyi);
    double y = x->q[2 * w] - yi; /* relative to the irregular track */
    *unbalanced = m->speed * m->speed * kappa - SIM_GRAVITY * cant;
    wrc_wheelset_state st = {.speed = m->speed,
                             .lateral_velocity = x->v[2 * w] - m->speed * dyi,
                             .yaw = x->q[2 * w + 1] - dyi,
                             .yaw_rate = x->v[2 * w + 1],
                             .track_curvature = kappa,
                             .nominal_radius = p->nominal_radius,
                             .half_gauge = p->half_gauge};
    /* quasi-static load transfer from the cant deficiency, outer (right) wheel loaded */
    double dq = (2.0 * p->wheel_load / SIM_GRAVITY) * p->cg_height * *unbalanced /
                (2.0 * p->half_gauge);
    for (int side = 0; side < 2; side++)
        cs->wheel_vertical[2 * w + side] =
            fmax(p->wheel_load + (side == WRC_LEFT ? -dq : dq), 0.05 * p->wheel_load);
    cs->y_rel[w] = y;
    return m->profiles ? profile_contacts(m, &st, w, y, cs, err) : cone_contacts(m, &st, w, y, cs, err);
}

/* Wheel-rail forces on wheelset w in the track frame: lateral [N] and yaw moment [N m];
 * fills Y (the wheel on the rail, positive outward) for the indicators. Every point's
 * normal force and creep force are resolved by its own contact angle. */
static void contact_forces(const sim_model *m, sim_contacts *cs, int w, double *fy, double *mz)
{
    const sim_params *p = &m->p;
    double y = cs->y_rel[w], lateral[2] = {0.0, 0.0};
    *mz = 0.0;
    for (int k = 0; k < cs->n; k++) {
        if (cs->wheel[k] / 2 != w)
            continue;
        int side = cs->wheel[k] % 2;
        const wrc_result *r = &cs->r[k];
        double n = cs->c[k].load, d = cs->angle[k];
        double toward_centre = side == WRC_LEFT ? -1.0 : 1.0;
        lateral[side] += r->fy * cos(d) + toward_centre * n * sin(d);
        *mz += -cs->arm[k] * r->fx + r->mz;
    }
    if (!m->profiles && fabs(y) > p->flange_clearance) /* the cone's flange spring */
        lateral[y > 0 ? WRC_LEFT : WRC_RIGHT] +=
            -p->flange_stiffness * (fabs(y) - p->flange_clearance) * (y > 0 ? 1 : -1);
    for (int side = 0; side < 2; side++) /* the reaction, the wheel on the rail, outward */
        cs->wheel_lateral[2 * w + side] = (side == WRC_LEFT ? -1.0 : 1.0) * lateral[side];
    *fy = lateral[0] + lateral[1];
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The primary suspension of wheelset w: force and moment on the wheelset, and their
 * reactions on the frame about its centre. The wheelset's coordinates are relative to
 * the track at its own place; the track there is turned by `heading` and offset by the
 * versine `offset` from the tangent at the bogie centre (both move at speed V). */
static void primary(const sim_model *m, const stage *x, int w, double *f_ws, double *m_ws,
                    double *f_fr, double *m_fr)
{
    const sim_params *p = &m->p;
    double ds = (w == 0 ? 1.0 : -1.0) * p->semi_wheelbase, heading, offset;
    sim_track_relative(&m->track, x->s, ds, &heading, &offset);
    double kappa_c = sim_track_curvature(&m->track, x->s);
    double heading_rate = m->speed * (sim_track_curvature(&m->track, x->s + ds) - kappa_c);
    double offset_rate = m->speed * (heading - ds * kappa_c);
    double dy = x->q[2 * w] + offset - x->q[4] - ds * x->q[5];
    double dpsi = x->q[2 * w + 1] + heading - x->q[5];
    double dvy = x->v[2 * w] + offset_rate - x->v[4] - ds * x->v[5];
    double dvpsi = x->v[2 * w + 1] + heading_rate - x->v[5];
    double d2 = p->primary_semi_spacing * p->primary_semi_spacing;
    double fs = -2.0 * p->primary_ky * dy - 2.0 * p->primary_cy * dvy;
    double ms = -2.0 * p->primary_kx * d2 * dpsi - 2.0 * p->primary_cx * d2 * dvpsi;
    *f_ws = fs;
    *m_ws = ms;
    *f_fr = -fs;
    *m_fr = -(ds * fs + ms);
}

/* Accelerations of the bodies at the stage x; the contacts go to *cs. */
static wrc_status derivatives(sim_model *m, const stage *x, double acc[SIM_DOF], sim_contacts *cs)
{
    const sim_params *p = &m->p;
    const int n_ws = m->free_wheelset ? 1 : 2;
    const double V2 = m->speed * m->speed;
    double unbalanced[2];
    cs->n = 2 * n_ws; /* the main points; second points are appended */
    cs->beyond_table = 0;
    cs->slender = 0;
    double t0 = now();
    for (int w = 0; w < n_ws; w++) {
        wrc_status s = wheelset_contacts(m, x, w, cs, &unbalanced[w], &m->error);
        if (s)
            return s;
    }
    m->max_batch = cs->n > m->max_batch ? cs->n : m->max_batch;
    m->slender_contacts += (size_t)cs->slender;
    m->geometry_seconds += now() - t0;
    t0 = now();
    wrc_status s = wrc_solve(m->solver, cs->c, (size_t)cs->n, cs->r, NULL);
    m->solve_seconds += now() - t0;
    if (s) {
        m->error = *wrc_solver_last_error(m->solver);
        return s;
    }
    memset(acc, 0, SIM_DOF * sizeof *acc);
    for (int w = 0; w < n_ws; w++) {
        double sw = m->free_wheelset ? x->s : x->s + (w == 0 ? 1 : -1) * p->semi_wheelbase;
        double fy, mz;
        contact_forces(m, cs, w, &fy, &mz);
        if (m->free_wheelset) {
            fy += m->free_lateral_force - m->free_damping[0] * x->v[0];
            mz -= m->free_damping[1] * x->v[1] + m->free_yaw_stiffness * x->q[1];
        } else {
            double f_ws, m_ws, f_fr, m_fr;
            primary(m, x, w, &f_ws, &m_ws, &f_fr, &m_fr);
            fy += f_ws;
            mz += m_ws;
            acc[4] += f_fr / p->frame_mass;
            acc[5] += m_fr / p->frame_yaw_inertia;
        }
        /* in the track frame: its centripetal acceleration less gravity on the cant, and
         * the turning rate of the track's direction */
        acc[2 * w] += fy / p->wheelset_mass - unbalanced[w];
        acc[2 * w + 1] += mz / p->wheelset_yaw_inertia - V2 * sim_track_curvature_rate(&m->track, sw);
    }
    if (!m->free_wheelset) {
        double a_c = V2 * sim_track_curvature(&m->track, x->s) -
                     SIM_GRAVITY * sim_track_cant_angle(&m->track, x->s);
        /* the quasi-static body pushes the frame with its share of the unbalanced force */
        acc[4] += -p->body_mass_share * a_c / p->frame_mass - a_c;
        acc[5] += -p->secondary_kyaw * x->q[5] / p->frame_yaw_inertia -
                  V2 * sim_track_curvature_rate(&m->track, x->s);
    }
    return WRC_OK;
}

/* Time during which |y| > c on a segment of length h along which y is linear. */
static double time_beyond(double ya, double yb, double c, double h)
{
    double total = 0.0;
    for (int sign = -1; sign <= 1; sign += 2) {
        double a = sign * ya - c, b = sign * yb - c; /* > 0: beyond */
        if (a > 0 && b > 0)
            total += h;
        else if (a > 0 || b > 0)
            total += h * fmax(a, b) / fabs(a - b);
    }
    return total;
}

static void update_indicators(sim_model *m, const sim_contacts *cs, double h)
{
    sim_indicators *ind = &m->ind;
    const int n_ws = m->free_wheelset ? 1 : 2;
    for (int k = 0; k < 2 * n_ws; k++) {
        double q = cs->wheel_vertical[k];
        ind->max_y_over_q[k] = fmax(ind->max_y_over_q[k], cs->wheel_lateral[k] / q);
        /* a lifted wheel (Q = 0) counts as an unbounded Y/Q in the mean, not as 0/0 */
        double y_over_q = q > 0 ? cs->wheel_lateral[k] / q : INFINITY;
        sim_sliding_mean_add(&ind->y_over_q_2m[k], y_over_q, m->speed * h);
        ind->max_unloading = fmax(ind->max_unloading, (m->p.wheel_load - q) / m->p.wheel_load);
    }
    for (int k = 0; k < cs->n; k++) {
        double ratio = hypot(cs->r[k].fx, cs->r[k].fy) / (cs->c[k].friction * cs->c[k].load);
        ind->max_force_ratio = fmax(ind->max_force_ratio, ratio);
    }
    for (int w = 0; w < n_ws; w++) {
        ind->max_shift = fmax(ind->max_shift, fabs(cs->y_rel[w]));
        if (ind->have_prev)
            ind->flange_time[w] += time_beyond(ind->prev_y[w], cs->y_rel[w], m->p.flange_clearance, h);
        ind->prev_y[w] = cs->y_rel[w];
    }
    ind->have_prev = 1;
}

wrc_status sim_step(sim_model *m, sim_state *x, double dt, int substeps, sim_contacts *cs)
{
    m->solve_seconds = 0.0;
    m->geometry_seconds = 0.0;
    m->max_batch = 0;
    const double h = dt / substeps;
    const int dof = m->free_wheelset ? 2 : SIM_DOF;
    static const double at[4] = {0.0, 0.5, 0.5, 1.0}, weight[4] = {1.0, 2.0, 2.0, 1.0};
    sim_contacts scratch;
    for (int sub = 0; sub < substeps; sub++) {
        stage st = {x->t, x->s, {0}, {0}};
        double kq[SIM_DOF] = {0}, kv[SIM_DOF] = {0}, dq[SIM_DOF] = {0}, dv[SIM_DOF] = {0};
        for (int k = 0; k < 4; k++) {
            st.t = x->t + at[k] * h;
            st.s = x->s + at[k] * h * m->speed;
            for (int i = 0; i < dof; i++) { /* the previous stage's slopes */
                st.q[i] = x->q[i] + at[k] * h * kq[i];
                st.v[i] = x->v[i] + at[k] * h * kv[i];
            }
            double acc[SIM_DOF];
            wrc_status s = derivatives(m, &st, acc, k == 0 && sub == 0 ? cs : &scratch);
            if (s)
                return s;
            if (k == 0)
                update_indicators(m, sub == 0 ? cs : &scratch, h);
            for (int i = 0; i < dof; i++) {
                kq[i] = st.v[i];
                kv[i] = acc[i];
                dq[i] += weight[k] * kq[i];
                dv[i] += weight[k] * kv[i];
            }
        }
        for (int i = 0; i < dof; i++) {
            x->q[i] += h / 6.0 * dq[i];
            x->v[i] += h / 6.0 * dv[i];
        }
        x->t += h;
        x->s += h * m->speed;
    }
    return WRC_OK;
}
