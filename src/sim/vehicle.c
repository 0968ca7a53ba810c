/* The vehicle model of `wrc sim`: equations in vehicle.h's frame (x along the track, y to
 * the left, z up, yaw nose-left), linear suspension, non-linear contact from libwrc. */
#define _POSIX_C_SOURCE 200809L
#include "vehicle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define GRAVITY 9.81
#define RAIL_SPACING 1.5 /* m, between rail heads: cant angle = cant / 1.5 */

void sim_params_default(sim_params *p)
{
    memset(p, 0, sizeof *p);
    p->wheelset_mass = 1813.0;
    p->wheelset_yaw_inertia = 1120.0;
    p->frame_mass = 2615.0;
    p->frame_yaw_inertia = 3067.0;
    p->primary_kx = 31.391e6;
    p->primary_ky = 3.884e6;
    p->primary_cx = 15e3;
    p->primary_cy = 2e3;
    p->secondary_ky = 2 * 160e3;          /* two sides */
    p->secondary_kyaw = 2 * 160e3 * 1.0;  /* x springs at +-1 m (assumed): 2 k d^2 */
    p->semi_wheelbase = 1.28;
    p->primary_semi_spacing = 1.0;
    p->nominal_radius = 0.46;
    p->half_gauge = 0.752;
    p->conicity = 0.2;
    p->contact_angle = 0.029;
    p->rail_radius = 0.3;
    p->wheel_load = 54.5e3;
    p->cg_height = 1.2;
    p->flange_clearance = 6.5e-3;
    p->flange_stiffness = 20e6;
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
        if (sscanf(line, "%lf,%lf,%lf", &y, &dr, &da) != 3) {
            snprintf(why, why_size, "%s:%ld: want y,delta_r,delta_angle", path, lineno);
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
static void geometry_at(const sim_geometry *g, double y, double *dr, double *da)
{
    size_t lo = 0, hi = g->n - 1;
    if (y <= g->y[0]) {
        *dr = g->dr[0];
        *da = g->dangle[0];
        return;
    }
    if (y >= g->y[hi]) {
        *dr = g->dr[hi];
        *da = g->dangle[hi];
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

double sim_erri_psd(double A, double omega)
{
    const double oc = 0.8246, orr = 0.0206;
    return A * oc * oc / ((omega * omega + orr * orr) * (omega * omega + oc * oc));
}

/* splitmix64, for the phases */
static double uniform01(unsigned long long *z)
{
    unsigned long long x = (*z += 0x9E3779B97F4A7C15ull);
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    x ^= x >> 31;
    return (double)(x >> 11) / 9007199254740992.0;
}

int sim_track_irregularity(sim_track *t, double A, double lmin, double lmax, double period,
                           unsigned long seed)
{
    double d = 2 * M_PI / period, lo = 2 * M_PI / lmax, hi = 2 * M_PI / lmin;
    size_t n = (size_t)((hi - lo) / d);
    t->amp = malloc(n * sizeof *t->amp);
    t->omega = malloc(n * sizeof *t->omega);
    t->phase = malloc(n * sizeof *t->phase);
    if (!t->amp || !t->omega || !t->phase) {
        sim_track_free(t);
        return 0;
    }
    unsigned long long z = seed;
    for (size_t k = 0; k < n; k++) {
        double om = lo + (k + 0.5) * d; /* multiples of d: the sum repeats every period */
        om = d * floor(om / d + 0.5);
        t->omega[k] = om;
        t->amp[k] = sqrt(2.0 * sim_erri_psd(A, om) * d);
        t->phase[k] = 2 * M_PI * uniform01(&z);
    }
    t->n_waves = n;
    return 1;
}

void sim_track_free(sim_track *t)
{
    free(t->amp);
    free(t->omega);
    free(t->phase);
    t->amp = t->omega = t->phase = NULL;
    t->n_waves = 0;
}

void sim_track_at(const sim_track *t, double s, double *kappa, double *cant_angle, double *y,
                  double *dy)
{
    double share; /* of the full curve: 0 on the straight, rising along the transition */
    if (s <= t->straight_length)
        share = 0.0;
    else if (t->transition_length > 0 && s < t->straight_length + t->transition_length)
        share = (s - t->straight_length) / t->transition_length;
    else
        share = 1.0;
    *kappa = share * t->curvature;
    *cant_angle = share * t->cant / RAIL_SPACING;
    double v = 0, dv = 0;
    for (size_t k = 0; k < t->n_waves; k++) {
        double arg = t->omega[k] * s + t->phase[k];
        v += t->amp[k] * cos(arg);
        dv -= t->amp[k] * t->omega[k] * sin(arg);
    }
    *y = v;
    *dy = dv;
}

int sim_substeps(const sim_model *m, double dt)
{
    /* lateral creep rate 2 f22 / (m V) with f22 about 8 MN (this wheel load): keep
     * rate * h below 0.5 */
    double rate = 2.0 * 8e6 / (m->p.wheelset_mass * m->speed);
    int n = (int)ceil(rate * dt / 0.5);
    return n < 1 ? 1 : n > 1000 ? 1000 : n;
}

/* The contacts of wheelset w (0 leading, 1 trailing) at the state x. */
static wrc_status wheelset_contacts(const sim_model *m, const sim_state *x, int w,
                                    sim_contacts *cs, double *kappa_out, double *cant_out)
{
    const sim_params *p = &m->p;
    double sw = m->free_wheelset ? x->s : x->s + (w == 0 ? 1 : -1) * p->semi_wheelbase;
    double kappa, cant, yi, dyi;
    sim_track_at(&m->track, sw, &kappa, &cant, &yi, &dyi);
    *kappa_out = kappa;
    *cant_out = cant;
    double y = x->q[2 * w] - yi; /* relative to the irregular track */
    double dr, da;
    if (m->geometry) {
        geometry_at(m->geometry, y, &dr, &da);
    } else {
        dr = 2.0 * p->conicity * y;
        da = 0.0;
    }
    wrc_wheelset_state st;
    memset(&st, 0, sizeof st);
    st.speed = m->speed;
    st.lateral_velocity = x->v[2 * w] - m->speed * dyi;
    st.yaw = x->q[2 * w + 1] - dyi;
    st.yaw_rate = x->v[2 * w + 1];
    st.track_curvature = kappa;
    st.nominal_radius = p->nominal_radius;
    st.half_gauge = p->half_gauge;
    st.rolling_radius[WRC_LEFT] = p->nominal_radius + 0.5 * dr;
    st.rolling_radius[WRC_RIGHT] = p->nominal_radius - 0.5 * dr;
    st.contact_angle[WRC_LEFT] = p->contact_angle + 0.5 * da;
    st.contact_angle[WRC_RIGHT] = p->contact_angle - 0.5 * da;
    wrc_creepage cr[2];
    wrc_status s = wrc_wheelset_creepages(&st, cr, NULL);
    if (s)
        return s;
    /* quasi-static load transfer from the cant deficiency, outer wheel loaded */
    double dq = (2.0 * p->wheel_load / GRAVITY) * p->cg_height *
                (m->speed * m->speed * kappa - GRAVITY * cant) / (2.0 * p->half_gauge);
    for (int side = 0; side < 2; side++) {
        wrc_contact *c = &cs->c[2 * w + side];
        wrc_contact_init(c);
        c->load = fmax(p->wheel_load + (side == WRC_LEFT ? -dq : dq), 0.05 * p->wheel_load);
        c->young = p->young;
        c->poisson = p->poisson;
        c->friction = p->friction;
        c->geometry.kind = WRC_GEOMETRY_RADII;
        c->geometry.rolling_radius = st.rolling_radius[side];
        c->geometry.wheel_radius = INFINITY;
        c->geometry.rail_radius = p->rail_radius;
        c->xi = cr[side].xi;
        c->eta = cr[side].eta;
        c->phi = cr[side].phi;
    }
    cs->y_rel[w] = y;
    cs->flange[w] = fabs(y) > p->flange_clearance;
    return WRC_OK;
}

/* Forces on the wheelset w from its two contacts: lateral [N] and yaw moment [N m]. */
static void contact_forces(const sim_model *m, const sim_contacts *cs, int w, double *fy,
                           double *mz)
{
    const sim_params *p = &m->p;
    const wrc_result *L = &cs->r[2 * w], *R = &cs->r[2 * w + 1];
    const wrc_contact *cl = &cs->c[2 * w], *cr = &cs->c[2 * w + 1];
    double y = cs->y_rel[w];
    double dr, da;
    if (m->geometry)
        geometry_at(m->geometry, y, &dr, &da);
    else
        da = 0.0;
    double dl = p->contact_angle + 0.5 * da, drr = p->contact_angle - 0.5 * da;
    *fy = L->fy + R->fy - cl->load * sin(dl) + cr->load * sin(drr);
    if (fabs(y) > p->flange_clearance)
        *fy -= p->flange_stiffness * (fabs(y) - p->flange_clearance) * (y > 0 ? 1 : -1);
    *mz = -p->half_gauge * (L->fx - R->fx) + L->mz + R->mz;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

wrc_status sim_step(sim_model *m, sim_state *x, double dt, int substeps, sim_contacts *cs)
{
    m->solve_seconds = 0.0;
    const sim_params *p = &m->p;
    const double h = dt / substeps, V = m->speed;
    const int n_ws = m->free_wheelset ? 1 : 2;
    for (int sub = 0; sub < substeps; sub++) {
        double kappa[2], cant[2];
        for (int w = 0; w < n_ws; w++) {
            wrc_status s = wheelset_contacts(m, x, w, cs, &kappa[w], &cant[w]);
            if (s)
                return s;
        }
        double t0 = now();
        wrc_status s = wrc_solve(m->solver, cs->c, (size_t)(2 * n_ws), cs->r, NULL);
        m->solve_seconds += now() - t0;
        if (s)
            return s;
        double acc[SIM_DOF] = {0};
        for (int w = 0; w < n_ws; w++) {
            double fy, mz;
            contact_forces(m, cs, w, &fy, &mz);
            /* the track frame's centripetal acceleration less gravity on the cant */
            double lateral = V * V * kappa[w] - GRAVITY * cant[w];
            double ys = x->q[2 * w], ps = x->q[2 * w + 1];
            double vy = x->v[2 * w], vp = x->v[2 * w + 1];
            if (m->free_wheelset) {
                fy -= m->free_damping[0] * vy;
                mz -= m->free_damping[1] * vp + m->free_yaw_stiffness * ps;
            } else {
                double sgn = w == 0 ? 1.0 : -1.0, a = p->semi_wheelbase;
                double dy = ys - x->q[4] - sgn * a * x->q[5];
                double dvy = vy - x->v[4] - sgn * a * x->v[5];
                double fs = -2 * p->primary_ky * dy - 2 * p->primary_cy * dvy;
                double d2 = p->primary_semi_spacing * p->primary_semi_spacing;
                double ms = -2 * p->primary_kx * d2 * (ps - x->q[5]) -
                            2 * p->primary_cx * d2 * (vp - x->v[5]);
                fy += fs;
                mz += ms;
                /* the reactions on the frame */
                acc[4] -= fs / p->frame_mass;
                acc[5] -= (sgn * a * fs + ms) / p->frame_yaw_inertia;
            }
            acc[2 * w] += fy / p->wheelset_mass - lateral;
            acc[2 * w + 1] += mz / p->wheelset_yaw_inertia;
        }
        if (!m->free_wheelset) {
            double kappa_f, cant_f, yi, dyi;
            sim_track_at(&m->track, x->s, &kappa_f, &cant_f, &yi, &dyi);
            acc[4] += -p->secondary_ky * x->q[4] / p->frame_mass - (V * V * kappa_f - GRAVITY * cant_f);
            acc[5] += -p->secondary_kyaw * x->q[5] / p->frame_yaw_inertia;
        }
        /* semi-implicit Euler: velocities first, then positions with the new velocities */
        int dof = m->free_wheelset ? 2 : SIM_DOF;
        for (int i = 0; i < dof; i++) {
            x->v[i] += h * acc[i];
            x->q[i] += h * x->v[i];
        }
        x->t += h;
        x->s += h * V;
    }
    return WRC_OK;
}
