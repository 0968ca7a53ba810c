/* SPDX-License-Identifier: Apache-2.0 */
/* The vehicle model of wrc sim against independent truths: the kinematic oscillation of a
 * free conical wheelset (Klingel), the pure-rolling offset on a curve, the irregularity's
 * variance against its PSD, the bogie's steady curving against the linear steady-curving
 * solution solved here, bounds on the 1200 m curve derived in docs/vehicle.md, the time
 * integration's convergence, and the run's handling of degenerate configurations. */
#include <stdlib.h>

#include "../src/sim/run.h"
#include "../src/sim/vehicle.h"
#include "test_util.h"

static wrc_solver *serial(void)
{
    wrc_options o;
    wrc_options_init(&o);
    o.backend = "serial";
    wrc_solver *s;
    assert_int_equal(wrc_solver_create(&o, &s, NULL), WRC_OK);
    return s;
}

/* m: the default vehicle at rest, nothing else set (the caller sets speed, track, options). */
static void default_model(sim_model *m)
{
    memset(m, 0, sizeof *m);
    sim_params_default(&m->p);
}

/* Prepares m, which must accept, and gives it a serial solver. */
static void prepare_serial(sim_model *m)
{
    char why[256];
    int rc = sim_model_prepare(m, why, sizeof why);
    if (rc != WRC_OK)
        print_message("sim_model_prepare: %s\n", why);
    assert_int_equal(rc, WRC_OK);
    m->solver = serial();
}

/* steps of 1 ms (with the model's substeps) from rest; cs: the last step's contacts */
static void run_from_rest(sim_model *m, sim_state *x, int steps, sim_contacts *cs)
{
    memset(x, 0, sizeof *x);
    int sub = sim_substeps(m, 1e-3);
    for (int i = 0; i < steps; i++)
        assert_int_equal(sim_step(m, x, 1e-3, sub, cs), WRC_OK);
}

/* The model prepared with the default profiles, then turned into a pure cone (no contact
 * angle, no contact-angle change: no spin from the contact angle, no gravitational
 * stiffness) for the classical conical-wheelset results. */
static void pure_cone(sim_model *m)
{
    char why[256];
    assert_int_equal(sim_model_prepare(m, why, sizeof why), WRC_OK);
    m->p.contact_angle = 0.0;
    m->profile.epsilon = 0.0;
    m->profile.wheel_radius = INFINITY;
}

/* A geometry from outside (what a profile module plugs in): a cone of conicity *ctx. */
static void cone_geometry(const void *ctx, double y, sim_wheelset_geometry *g)
{
    double lambda = *(const double *)ctx;
    g->r[WRC_LEFT] = 0.46 + lambda * y;
    g->r[WRC_RIGHT] = 0.46 - lambda * y;
    g->delta[WRC_LEFT] = g->delta[WRC_RIGHT] = 0.0;
    g->wheel_radius = INFINITY;
}

/* The free wheelset's wavelength from its zero crossings, released at 0.5 mm. */
static double rolling_wavelength(sim_model *m)
{
    m->solver = serial();
    sim_state x;
    memset(&x, 0, sizeof x);
    x.q[0] = 0.5e-3;
    sim_contacts cs;
    const double dt = 1e-3;
    int sub = sim_substeps(m, dt);
    double prev = x.q[0], crossings[8];
    int nc = 0;
    for (int i = 0; i < 20000 && nc < 8; i++) {
        assert_int_equal(sim_step(m, &x, dt, sub, &cs), WRC_OK);
        if ((prev > 0) != (x.q[0] > 0)) /* distance at each zero crossing, interpolated */
            crossings[nc++] = x.s - m->speed * dt * x.q[0] / (x.q[0] - prev);
        prev = x.q[0];
    }
    assert_true(nc >= 5);
    wrc_solver_destroy(m->solver);
    return 2.0 * (crossings[nc - 1] - crossings[0]) / (nc - 1);
}

static void free_wheelset_kinematic_wavelength(void **state)
{
    (void)state;
    /* Klingel: a free conical wheelset rolls in a sine of wavelength 2 pi sqrt(R0 L_g / lambda),
     * at low speed (inertia negligible against creep) and small amplitude (low creep).
     * Twice: the built-in model made a pure cone, and a cone through sim_geometry_fn. */
    for (int via_fn = 0; via_fn < 2; via_fn++) {
        sim_model m;
        memset(&m, 0, sizeof m);
        sim_params_default(&m.p);
        m.free_wheelset = 1;
        m.speed = 3.0;
        const double lambda = 0.15;
        if (via_fn) {
            m.p.conicity = lambda; /* for the expected wavelength only */
            m.geometry_fn = cone_geometry;
            m.geometry_ctx = &lambda;
            char why[256];
            assert_int_equal(sim_model_prepare(&m, why, sizeof why), WRC_OK);
        } else {
            pure_cone(&m);
        }
        double wavelength = rolling_wavelength(&m);
        double want = 2 * M_PI * sqrt(m.p.nominal_radius * m.p.half_gauge / m.p.conicity);
        print_message("kinematic wavelength %.3f m, Klingel %.3f m\n", wavelength, want);
        assert_close(wavelength, want, 0.03, 0);
    }
}

static void pure_rolling_offset_on_a_curve(void **state)
{
    (void)state;
    /* A wheelset held to the track by dampers and a yaw spring only, on a curve at the
     * balanced speed, settles with no yaw (nothing pushes it sideways) and so where both
     * wheels roll without longitudinal creep: y = -L_g R0 kappa / lambda. */
    sim_model m;
    default_model(&m);
    m.free_wheelset = 1;
    m.free_damping[0] = 2e5;
    m.free_damping[1] = 2e5;
    m.free_yaw_stiffness = 2e6;
    m.speed = 20.0;
    const double R = 600.0;
    m.track.curvature = 1.0 / R;
    m.track.cant = 1.5 * m.speed * m.speed / (9.81 * R); /* no cant deficiency */
    pure_cone(&m);
    m.solver = serial();
    sim_state x;
    memset(&x, 0, sizeof x);
    sim_contacts cs;
    for (int i = 0; i < 8000; i++)
        assert_int_equal(sim_step(&m, &x, 1e-3, sim_substeps(&m, 1e-3), &cs), WRC_OK);
    double want = -m.p.half_gauge * m.p.nominal_radius / (R * m.p.conicity);
    print_message("curving offset %.4f mm, pure rolling %.4f mm\n", 1e3 * x.q[0], 1e3 * want);
    assert_close(x.q[0], want, 0.02, 0);
    assert_true(fabs(x.v[0]) < 1e-5);
    wrc_solver_destroy(m.solver);
}

static void irregularity_variance_matches_the_psd(void **state)
{
    (void)state;
    sim_track t;
    memset(&t, 0, sizeof t);
    const double A = sim_irregularity_coefficient(SIM_IRREGULARITY_HIGH), period = 1000.0;
    assert_true(sim_track_irregularity(&t, A, SIM_BAND_MIN_M, SIM_BAND_MAX_M, period, test_seed(__func__, 12345)));
    /* the sample variance over one period against the PSD's integral over the band */
    const int n = 200000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; i++) {
        double k, c, y, dy;
        sim_track_at(&t, period * i / n, &k, &c, &y, &dy);
        sum += y;
        sum2 += y * y;
    }
    double var = sum2 / n - (sum / n) * (sum / n);
    double lo = 2 * M_PI / SIM_BAND_MAX_M, hi = 2 * M_PI / SIM_BAND_MIN_M, integral = 0;
    const int q = 100000;
    for (int i = 0; i < q; i++) { /* midpoint rule, fine enough to be exact here */
        double om = lo + (i + 0.5) * (hi - lo) / q;
        integral += sim_erri_psd(A, om) * (hi - lo) / q;
    }
    print_message("variance %.4g m^2, PSD integral %.4g m^2 (rms %.2f mm)\n", var, integral,
                  1e3 * sqrt(var));
    assert_close(var, integral, 0.03, 0); /* discrete wavelengths, finite band */
    /* the tabulated irregularity against the direct sum: cubic Hermite on value and slope
     * errs by at most h^4/384 max|y(4)| in value and h^3/(72 sqrt 3) max|y(4)| in slope
     * (standard bounds), with max|y(4)| <= sum amp_k omega_k^4 */
    double d4 = 0, h = SIM_TABLE_DS;
    for (size_t k = 0; k < t.n_waves; k++)
        d4 += t.amp[k] * pow(t.omega[k], 4);
    double direct[2][50];
    for (int i = 0; i < 50; i++) {
        double k_, c_;
        sim_track_at(&t, 3.7 * i + 0.013, &k_, &c_, &direct[0][i], &direct[1][i]);
    }
    assert_true(sim_track_tabulate(&t, -5.0, 400.0));
    for (int i = 0; i < 50; i++) {
        double k_, c_, y, dy;
        sim_track_at(&t, 3.7 * i + 0.013, &k_, &c_, &y, &dy);
        assert_close(y, direct[0][i], 0, pow(h, 4) / 384 * d4 + 1e-15);
        assert_close(dy, direct[1][i], 0, pow(h, 3) / (72 * sqrt(3.0)) * d4 + 1e-15);
    }
    print_message("table bounds: %.2e m, %.2e (rms %.2e m)\n", pow(h, 4) / 384 * d4,
                  pow(h, 3) / (72 * sqrt(3.0)) * d4, sqrt(var));
    sim_track_free(&t);
}

static void closed_loop_stays_bounded(void **state)
{
    (void)state;
    /* The bogie on a straight track with the high irregularity at 30 m/s, 3 s. */
    sim_model m;
    default_model(&m);
    m.speed = 30.0;
    assert_true(sim_track_irregularity(&m.track, sim_irregularity_coefficient(SIM_IRREGULARITY_HIGH),
                                       SIM_BAND_MIN_M, SIM_BAND_MAX_M, 1000.0, test_seed(__func__, 7)));
    char why[256];
    assert_int_equal(sim_model_prepare(&m, why, sizeof why), WRC_OK);
    int sub = sim_substeps(&m, 1e-3);
    m.solver = serial();
    sim_state x;
    memset(&x, 0, sizeof x);
    sim_contacts cs;
    double max_y = 0;
    for (int i = 0; i < 3000; i++) {
        assert_int_equal(sim_step(&m, &x, 1e-3, sub, &cs), WRC_OK);
        for (int k = 0; k < 4; k++)
            assert_true(hypot(cs.r[k].fx, cs.r[k].fy) <= cs.c[k].friction * cs.c[k].load * (1 + 1e-12));
        for (int d = 0; d < SIM_DOF; d++)
            assert_true(isfinite(x.q[d]) && isfinite(x.v[d]));
        max_y = fmax(max_y, fabs(cs.y_rel[0]));
    }
    assert_true(max_y < 0.02); /* the flange keeps it on the track */
    /* and a stable vehicle on a perfect track: a 3 mm disturbance dies away */
    sim_track_free(&m.track);
    memset(&x, 0, sizeof x);
    x.q[0] = x.q[2] = 3e-3;
    for (int i = 0; i < 10000; i++)
        assert_int_equal(sim_step(&m, &x, 1e-3, sub, &cs), WRC_OK);
    print_message("after 10 s: y1 = %.2e m\n", x.q[0]);
    assert_true(fabs(x.q[0]) < 0.3e-3);
    wrc_solver_destroy(m.solver);
}

/* ---- steady curving against the linear theory ---------------------------------------- */

/* J[r][c] = d(Fx, Fy, Mz)_r / d(xi, eta, phi)_c of one contact at zero creepage, by
 * central differences of the solver at creepages of 1e-8 (FASTSIM's force is linear plus
 * O(creepage^2) there): the linear creep coefficients this grid gives. */
static void linear_creep(wrc_solver *s, const wrc_contact *at, double J[3][3])
{
    const double d = 1e-8;
    for (int c = 0; c < 3; c++) {
        wrc_contact k[2] = {*at, *at};
        double *p0 = c == 0 ? &k[0].xi : c == 1 ? &k[0].eta : &k[0].phi;
        double *p1 = c == 0 ? &k[1].xi : c == 1 ? &k[1].eta : &k[1].phi;
        k[0].xi = k[0].eta = k[0].phi = k[1].xi = k[1].eta = k[1].phi = 0.0;
        *p0 = d;
        *p1 = -d;
        wrc_result r[2];
        assert_int_equal(wrc_solve(s, k, 2, r, NULL), WRC_OK);
        J[0][c] = (r[0].fx - r[1].fx) / (2 * d);
        J[1][c] = (r[0].fy - r[1].fy) / (2 * d);
        J[2][c] = (r[0].mz - r[1].mz) / (2 * d);
    }
}

/* Solves A x = b (n <= 8) by Gaussian elimination with partial pivoting. */
static void solve_linear(int n, double A[][8], double *b, double *x)
{
    for (int k = 0; k < n; k++) {
        int piv = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(A[i][k]) > fabs(A[piv][k]))
                piv = i;
        for (int j = 0; j < n; j++) {
            double t = A[k][j];
            A[k][j] = A[piv][j];
            A[piv][j] = t;
        }
        double t = b[k];
        b[k] = b[piv];
        b[piv] = t;
        assert_true(fabs(A[k][k]) > 0);
        for (int i = k + 1; i < n; i++) {
            double f = A[i][k] / A[k][k];
            for (int j = k; j < n; j++)
                A[i][j] -= f * A[k][j];
            b[i] -= f * b[k];
        }
    }
    for (int k = n - 1; k >= 0; k--) {
        double sum = b[k];
        for (int j = k + 1; j < n; j++)
            sum -= A[k][j] * x[j];
        x[k] = sum / A[k][k];
    }
}

/* The linear steady-curving equations of the bogie (docs/vehicle.md, "Steady curving"),
 * written out here independently of the simulator: x = (y1, psi1, y2, psi2, yf, psif),
 * linear creep F = J c per contact, the profile model linearised about the centre, the
 * primary springs with the track's heading +-a kappa and versine kappa a^2 / 2, the
 * quasi-static body's share m_b a_u on the frame. One function on purpose (74 lines): the
 * whole linear system in one place, to be read against docs/vehicle.md line by line. */
static void linear_steady_curving(const sim_model *m, wrc_solver *s, double x[6])
{
    const sim_params *p = &m->p;
    const double V = m->speed, kap = m->track.curvature, th = m->track.cant / 1.5;
    const double au = V * V * kap - 9.81 * th, a = p->semi_wheelbase, R0 = p->nominal_radius;
    const double Lg = p->half_gauge, lam = p->conicity, eps = m->profile.epsilon;
    const double s0 = sin(p->contact_angle), c0 = cos(p->contact_angle), t0 = tan(p->contact_angle);
    const double ky = 2 * p->primary_ky, kpsi = 2 * p->primary_kx * p->primary_semi_spacing * p->primary_semi_spacing;
    const double dQ = (2 * p->wheel_load / 9.81) * p->cg_height * au / (2 * Lg);
    const double Q[2] = {p->wheel_load - dQ, p->wheel_load + dQ};
    double J[2][3][3];
    for (int side = 0; side < 2; side++) {
        wrc_contact c;
        wrc_contact_init(&c);
        c.load = Q[side] / c0;
        c.young = p->young;
        c.poisson = p->poisson;
        c.friction = p->friction;
        c.geometry.kind = WRC_GEOMETRY_RADII;
        c.geometry.rolling_radius = R0;
        c.geometry.wheel_radius = m->profile.wheel_radius;
        c.geometry.rail_radius = p->rail_radius;
        linear_creep(s, &c, J[side]);
    }
    /* creepage of side i: c = c0_i + cy_i y + cpsi psi */
    const double g1 = c0 * eps / (Lg * R0) - s0 * lam / (R0 * R0);
    const double cc[2][3] = {{-Lg * kap, 0, kap - s0 / R0}, {Lg * kap, 0, kap + s0 / R0}};
    const double cy[2][3] = {{-lam / R0, 0, -g1}, {lam / R0, 0, -g1}};
    const double cp[3] = {0, -1, 0};
    double A[8][8] = {{0}}, b[8] = {0};
    for (int w = 0; w < 2; w++) {
        int iy = 2 * w, ip = 2 * w + 1;
        double ds = w == 0 ? a : -a;
        for (int side = 0; side < 2; side++) {
            double sgn_fx = side == 0 ? -Lg : Lg; /* yaw moment of Fx: -L_g (Fx_L - Fx_R) */
            for (int c = 0; c < 3; c++) {
                double fy0 = J[side][1][c], fx0 = J[side][0][c], mz0 = J[side][2][c];
                A[iy][iy] += c0 * fy0 * cy[side][c];
                A[iy][ip] += c0 * fy0 * cp[c];
                b[iy] -= c0 * fy0 * cc[side][c];
                double mom = sgn_fx * fx0 + mz0;
                A[ip][iy] += mom * cy[side][c];
                A[ip][ip] += mom * cp[c];
                b[ip] -= mom * cc[side][c];
            }
        }
        /* normal forces: -Q_L tan(delta_L) + Q_R tan(delta_R), linearised */
        A[iy][iy] += -(Q[0] + Q[1]) * eps / (Lg * c0 * c0);
        b[iy] -= -(Q[0] - Q[1]) * t0;
        /* primary springs: F = -ky (y + kap a^2/2 - yf - ds psif), M = -kpsi (psi + ds kap - psif) */
        A[iy][iy] -= ky;
        A[iy][4] += ky;
        A[iy][5] += ky * ds;
        b[iy] += ky * kap * a * a / 2;
        A[ip][ip] -= kpsi;
        A[ip][5] += kpsi;
        b[ip] += kpsi * ds * kap;
        b[iy] += p->wheelset_mass * au; /* inertia in the track frame */
        /* the reactions on the frame: lateral +ky(...), yaw ds ky (...) + kpsi (...) */
        A[4][iy] += ky;
        A[4][4] -= ky;
        A[4][5] -= ky * ds;
        b[4] -= ky * kap * a * a / 2;
        A[5][iy] += ds * ky;
        A[5][4] -= ds * ky;
        A[5][5] -= ds * ds * ky;
        b[5] -= ds * ky * kap * a * a / 2;
        A[5][ip] += kpsi;
        A[5][5] -= kpsi;
        b[5] -= kpsi * ds * kap;
    }
    A[5][5] -= p->secondary_kyaw;
    b[4] += (p->frame_mass + p->body_mass_share) * au;
    solve_linear(6, A, b, x);
}

static void steady_curving_matches_the_linear_theory(void **state)
{
    (void)state;
    /* R = 5000 m without cant at 30 m/s: a_u = 0.18 m/s^2, so the body's share, the load
     * transfer and the curving terms all act. The linear theory assumes no slip anywhere in
     * the contacts. With f = 0.3 this stiff bogie's leading contacts already slip in part
     * at 5000 m (the sim then lies 5 to 12 % off the linear solution, docs/vehicle.md), so
     * the test takes f = 0.6: FASTSIM's linear coefficients do not depend on f (asserted
     * below), only where slip begins does. */
    sim_model m;
    default_model(&m);
    m.speed = 30.0;
    m.p.friction = 0.6;
    m.track.transition_length = 150.0;
    m.track.curvature = 1.0 / 5000.0;
    prepare_serial(&m);
    double lin[6];
    linear_steady_curving(&m, m.solver, lin);
    { /* the linear coefficients at f = 0.3 and 0.6 are the same */
        wrc_contact c = test_contact(0, 0, 0);
        double J3[3][3], J6[3][3];
        linear_creep(m.solver, &c, J3);
        c.friction = 0.6;
        linear_creep(m.solver, &c, J6);
        for (int r = 0; r < 3; r++)
            for (int k = 0; k < 3; k++)
                assert_close(J6[r][k], J3[r][k], 1e-6, 1e-6 * fabs(J3[1][1]));
    }
    sim_state x;
    sim_contacts cs;
    run_from_rest(&m, &x, 12000, &cs); /* 5 s of transition, 7 s of curve */
    print_message("max |F| / (f N) = %.3f\n", m.ind.max_force_ratio);
    static const char *const name[] = {"y1", "psi1", "y2", "psi2", "yf", "psif"};
    for (int d = 0; d < 6; d++)
        print_message("%-4s sim %+.5e  linear %+.5e  (%+.2f %%)\n", name[d], x.q[d], lin[d],
                      100 * (x.q[d] - lin[d]) / lin[d]);
    for (int d = 0; d < 4; d++) /* the acceptance: 3 % */
        assert_close(x.q[d], lin[d], 0.03, 0);
    for (int d = 0; d < SIM_DOF; d++) /* and it is a steady state */
        assert_true(fabs(x.v[d]) < 1e-3 * fabs(lin[d < 4 ? d : 0]) + 1e-9);
    wrc_solver_destroy(m.solver);
}

static void default_curve_within_derived_bounds(void **state)
{
    (void)state;
    /* The default 1200 m curve at its equilibrium speed, 10 s; the bounds are derived in
     * docs/vehicle.md ("Bounds on the 1200 m curve"), from the state and forces alone:
     *  1. kinematics and friction: psi1 - psi2 = -2 a kappa + (dpsi1 - dpsi2), each primary
     *     yaw deflection |dpsi_w| <= Mmax_w / k_psi, Mmax_w = f (N_L + N_R)(L_g + max(a, b));
     *  2. with the trailing wheelset at most as far from radial as the leading one and not
     *     under-radial (the classical bogie result): -(2 a kappa + D) <= psi1 <= -(a kappa - D/2);
     *  3. the leading wheelset's yaw equilibrium: its creep moment equals k_psi dpsi1 (to
     *     the damping and inertia of a steady state, 1 %), and |F| <= f N per contact. */
    sim_model m;
    default_model(&m);
    m.speed = 34.3;
    m.track.straight_length = 30.0;
    m.track.transition_length = 100.0;
    m.track.curvature = 1.0 / 1200.0;
    m.track.cant = 0.15;
    prepare_serial(&m);
    sim_state x;
    sim_contacts cs;
    run_from_rest(&m, &x, 10001, &cs);
    const sim_params *p = &m.p;
    const double a = p->semi_wheelbase, kap = m.track.curvature;
    const double kpsi = 2 * p->primary_kx * p->primary_semi_spacing * p->primary_semi_spacing;
    double Mmax[2], D = 0;
    for (int w = 0; w < 2; w++) {
        double arm = p->half_gauge + fmax(fmax(cs.r[2 * w].a, cs.r[2 * w].b), fmax(cs.r[2 * w + 1].a, cs.r[2 * w + 1].b));
        Mmax[w] = p->friction * (cs.c[2 * w].load + cs.c[2 * w + 1].load) * arm;
        D += Mmax[w] / kpsi;
    }
    double psi1 = x.q[1], psi2 = x.q[3];
    print_message("psi1 = %.4e, psi2 = %.4e, psif = %.4e rad; a kappa = %.4e, D = %.4e\n", psi1,
                  psi2, x.q[5], a * kap, D);
    for (int k = 0; k < 2; k++)
        print_message("leading %s: Fx = %+.0f N, Fy = %+.0f N, Mz = %+.1f N m, |F|/(f N) = %.3f\n",
                      k ? "right" : "left", cs.r[k].fx, cs.r[k].fy, cs.r[k].mz,
                      hypot(cs.r[k].fx, cs.r[k].fy) / (p->friction * cs.c[k].load));
    assert_true(fabs(psi1 - psi2 + 2 * a * kap) <= D);
    assert_true(psi1 >= -(2 * a * kap + D) && psi1 <= -(a * kap - D / 2));
    /* 3: the creep yaw moment against the primary yaw spring; the heading of the track at
     * the leading wheelset relative to the centre is +a kappa on the full curve */
    double moment = -p->half_gauge * (cs.r[0].fx - cs.r[1].fx) + cs.r[0].mz + cs.r[1].mz;
    double dpsi1 = psi1 + a * kap - x.q[5];
    print_message("creep yaw moment %.0f N m, k_psi dpsi1 %.0f N m\n", moment, kpsi * dpsi1);
    assert_close(moment, kpsi * dpsi1, 0.01, 0);
    for (int k = 0; k < 4; k++)
        assert_true(hypot(cs.r[k].fx, cs.r[k].fy) <= p->friction * cs.c[k].load * (1 + 1e-12));
    assert_false(cs.flange[0] || cs.flange[1]);
    for (int k = 0; k < 4; k++) /* a mean of the samples never exceeds their largest */
        assert_true(m.ind.y_over_q_2m[k].max <= m.ind.max_y_over_q[k] + 1e-12);
    wrc_solver_destroy(m.solver);
}

static void the_body_share_reaches_the_rails(void **state)
{
    (void)state;
    /* Global equilibrium in a steady curve above the equilibrium speed: the rails must
     * carry the unbalanced force of everything the bogie carries, wheelsets, frame and
     * its share of the body: sum of the wheel-rail lateral forces = (2 m_w + m_f + m_b) a_u.
     * (Without the body's share it would be 28 % short.) 1200 m, 150 mm, 40 m/s. */
    sim_model m;
    default_model(&m);
    m.speed = 40.0;
    m.track.transition_length = 100.0;
    m.track.curvature = 1.0 / 1200.0;
    m.track.cant = 0.15;
    prepare_serial(&m);
    sim_state x;
    sim_contacts cs;
    run_from_rest(&m, &x, 8001, &cs);
    const sim_params *p = &m.p;
    double au = m.speed * m.speed * m.track.curvature - 9.81 * m.track.cant / 1.5;
    double mass = 2 * p->wheelset_mass + p->frame_mass + p->body_mass_share;
    /* Y is the wheel on the rail, outward: the rail on the left wheel is -Y, on the right +Y */
    double rails = 0;
    for (int w = 0; w < 2; w++)
        rails += -cs.wheel_lateral[2 * w] + cs.wheel_lateral[2 * w + 1];
    print_message("rails %.1f N, (2 m_w + m_f + m_b) a_u = %.1f N (a_u %.3f m/s^2)\n", rails,
                  mass * au, au);
    assert_close(rails, mass * au, 0.005, 0); /* steady to 0.5 % after 5 s of curve */
    assert_false(cs.flange[0] || cs.flange[1]);
    wrc_solver_destroy(m.solver);
}

/* ---- time integration and degenerate runs -------------------------------------------- */

static void run_straight_on(double conicity, double speed, double step, int substeps,
                            sim_summary *o)
{
    sim_config c;
    sim_config_default(&c);
    c.conicity = conicity; /* 0: the profiles */
    c.curve = 0;
    c.irregularity = SIM_IRREGULARITY_HIGH;
    c.speed = speed;
    c.step = step;
    c.substeps = substeps;
    c.options.backend = "serial";
    wrc_status ls;
    char why[256];
    assert_int_equal(sim_run(&c, NULL, NULL, o, &ls, why, sizeof why), SIM_RUN_OK);
    sim_summary_free(o);
}

/* The cone: one RK4 substep per step is stable there (below its flange spring's rate). */
static void run_straight(double speed, double step, int substeps, sim_summary *o)
{
    run_straight_on(0.2, speed, step, substeps, o);
}

static void halving_the_substep_converges_on_profiles(void **state)
{
    (void)state;
    /* The same acceptance on S1002/UIC60: the profiles' geometric stiffness asks for 6
     * substeps at 1 ms (sim_substeps); 6, 12, 24 halve the substep. 30 m/s is the issue's
     * run (no flange contact); 60 m/s reaches the flange. */
    static const double speeds[2] = {30.0, 60.0};
    for (int v = 0; v < 2; v++) {
        sim_summary o[3];
        for (int k = 0; k < 3; k++) {
            run_straight_on(0.0, speeds[v], 1e-3, 6 << k, &o[k]);
            print_message("profiles, %.0f m/s, h = 1/%d ms: max shift %.4f mm, flange contact "
                          "%.4f s + %.4f s\n", speeds[v], 6 << k, 1e3 * o[k].ind.max_shift,
                          o[k].ind.flange_time[0], o[k].ind.flange_time[1]);
        }
        for (int k = 0; k < 2; k++) {
            assert_close(o[k].ind.max_shift, o[k + 1].ind.max_shift, 0.01, 0);
            double f0 = o[k].ind.flange_time[0] + o[k].ind.flange_time[1];
            double f1 = o[k + 1].ind.flange_time[0] + o[k + 1].ind.flange_time[1];
            assert_close(f0, f1, 0.05, 0);
        }
        if (v == 1)
            assert_true(o[2].ind.flange_time[0] > 0.05); /* the flange criterion is exercised */
    }
}

static void halving_the_step_converges(void **state)
{
    (void)state;
    /* The acceptance: halving the step changes the largest lateral shift by < 1 %
     * and the flange-contact time by < 5 %, on the straight high-irregularity track, 10 s.
     * One RK4 substep per step, so that the step really is halved (the substep rule
     * would give the same h at 1 and 0.5 ms). 30 m/s is the run; it has no flange
     * contact in this model, so 60 m/s, which has, checks the flange-contact time. */
    static const double speeds[2] = {30.0, 60.0}, steps[3] = {1e-3, 0.5e-3, 0.25e-3};
    for (int v = 0; v < 2; v++) {
        sim_summary o[3];
        for (int k = 0; k < 3; k++) {
            run_straight(speeds[v], steps[k], 1, &o[k]);
            print_message("%.0f m/s, h = %.2f ms: max shift %.4f mm, flange contact %.4f s + %.4f s\n",
                          speeds[v], 1e3 * steps[k], 1e3 * o[k].ind.max_shift,
                          o[k].ind.flange_time[0], o[k].ind.flange_time[1]);
        }
        for (int k = 0; k < 2; k++) {
            assert_close(o[k].ind.max_shift, o[k + 1].ind.max_shift, 0.01, 0);
            double f0 = o[k].ind.flange_time[0] + o[k].ind.flange_time[1];
            double f1 = o[k + 1].ind.flange_time[0] + o[k + 1].ind.flange_time[1];
            assert_close(f0, f1, 0.05, 0);
        }
        if (v == 1)
            assert_true(o[2].ind.flange_time[0] > 0.1); /* the flange criterion is exercised */
    }
}

/* The built-in profiles' table, made once for the profile tests. */
static const sim_profiles *shared_profiles(void)
{
    static sim_profiles p;
    static int made;
    if (!made) {
        sim_profile_setup setup;
        memset(&setup, 0, sizeof setup);
        char why[256];
        assert_int_equal(sim_profiles_create(&setup, &p, why, sizeof why), WRC_OK);
        made = 1;
    }
    return &p;
}

static double largest_contact_angle(void)
{
    const sim_profiles *p = shared_profiles();
    double largest = 0;
    for (size_t i = 0; i < wrc_geometry_table_rows(p->table); i++) {
        wrc_wheelset_contact c;
        wrc_wheelset_contact_init(&c);
        assert_int_equal(wrc_geometry_table_row(p->table, i, &c), WRC_OK);
        for (int k = 0; k < 4; k++)
            if (c.point[k / 2][k % 2].valid)
                largest = fmax(largest, c.point[k / 2][k % 2].contact_angle);
    }
    return largest;
}

static void derailment_is_flagged(void **state)
{
    (void)state;
    /* Straight, high irregularity: at 30 m/s the bogie stays off the flange; at 100 m/s it
     * hunts into the flange, far past it, with Y/Q above Nadal's limit. */
    static const double speeds[2] = {30.0, 100.0};
    for (int v = 0; v < 2; v++) {
        sim_config c;
        sim_config_default(&c);
        c.curve = 0;
        c.irregularity = SIM_IRREGULARITY_HIGH;
        c.speed = speeds[v];
        c.duration = 5.0;
        c.options.backend = "serial";
        sim_summary o;
        wrc_status ls;
        char why[256];
        assert_int_equal(sim_run(&c, NULL, NULL, &o, &ls, why, sizeof why), SIM_RUN_OK);
        double yq = fmax(fmax(o.ind.max_y_over_q[0], o.ind.max_y_over_q[1]),
                         fmax(o.ind.max_y_over_q[2], o.ind.max_y_over_q[3]));
        print_message("%.0f m/s: max shift %.2f mm (flange passed at %.2f mm), max Y/Q %.3f "
                      "(Nadal %.3f), derailment %d\n",
                      speeds[v], 1e3 * o.ind.max_shift, 1e3 * o.flange_passed_shift, yq,
                      o.nadal_limit, o.derailment);
        /* Nadal's limit at f = 0.3 for the profiles' largest contact angle, found here
         * from the table rows (S1002's flank: close to 70 degrees) */
        double tb = tan(largest_contact_angle());
        print_message("largest contact angle %.2f deg\n", atan(tb) * 180 / M_PI);
        assert_true(fabs(atan(tb) * 180 / M_PI - 70.0) < 1.0);
        assert_close(o.nadal_limit, (tb - 0.3) / (1 + 0.3 * tb), 1e-12, 0);
        assert_int_equal(o.derailment, v == 1);
        assert_int_equal(o.nadal_exceeded, v == 1);
        assert_int_equal(o.flange_passed, v == 1);
        assert_int_equal(o.nadal_exceeded, yq > o.nadal_limit);
        sim_summary_free(&o);
    }
}

typedef struct trace_count {
    size_t rows, calls;
    double last_t;
    int ordered;
} trace_count;

static int count_rows(void *ctx, const sim_trace_row *rows, size_t n)
{
    trace_count *c = ctx;
    for (size_t i = 0; i < n; i++) {
        c->ordered &= rows[i].x.t > c->last_t || (c->rows == 0 && rows[i].x.t == 0.0);
        c->last_t = rows[i].x.t;
        c->rows++;
    }
    c->calls++;
    return 1;
}

static int failing_writer(void *ctx, const sim_trace_row *rows, size_t n)
{
    (void)ctx;
    (void)rows;
    (void)n;
    return 0;
}

static void trace_is_buffered_and_timed_apart(void **state)
{
    (void)state;
    /* every step's row reaches the writer, in order, in chunks (not one call per step),
     * and a failing writer stops the run with SIM_RUN_TRACE */
    sim_config c;
    sim_config_default(&c);
    c.duration = 2.5;
    c.options.backend = "serial";
    sim_summary o;
    wrc_status ls;
    char why[256];
    trace_count tc = {0, 0, -1.0, 1};
    assert_int_equal(sim_run(&c, count_rows, &tc, &o, &ls, why, sizeof why), SIM_RUN_OK);
    assert_int_equal(tc.rows, o.steps);
    assert_int_equal(o.steps, 2500);
    assert_true(tc.ordered);
    assert_true(tc.calls >= 2 && tc.calls < o.steps / 100);
    assert_true(o.trace_seconds >= 0 && o.loop_seconds > 0);
    assert_close(o.real_time_factor, 2.5 / o.loop_seconds, 1e-12, 0);
    assert_true(o.latency_median <= o.latency_p99 && o.latency_p99 <= o.latency_p999 &&
                o.latency_p999 <= o.latency_max);
    assert_close(o.budget, c.step, 0, 0);
    sim_summary_free(&o);
    assert_int_equal(sim_run(&c, failing_writer, NULL, &o, &ls, why, sizeof why), SIM_RUN_TRACE);
}

static void degenerate_runs_get_a_clear_error(void **state)
{
    (void)state;
    sim_config c;
    sim_config_default(&c);
    c.options.backend = "serial";
    sim_summary o;
    wrc_status ls;
    char why[256];
    /* a duration shorter than one step: no steps, an error, no statistics of nothing */
    c.duration = 0.0004;
    assert_int_equal(sim_run(&c, NULL, NULL, &o, &ls, why, sizeof why), SIM_RUN_BAD_CONFIG);
    print_message("%s\n", why);
    assert_non_null(strstr(why, "shorter than one step"));
    /* a tiny speed: the substep count is computed in double and refused, not overflowed */
    c.duration = 1.0;
    c.speed = 1e-12;
    assert_int_equal(sim_run(&c, NULL, NULL, &o, &ls, why, sizeof why), SIM_RUN_BAD_CONFIG);
    print_message("%s\n", why);
    sim_model m;
    default_model(&m);
    for (double v = 1e-300; v < 1; v *= 1e7) {
        m.speed = v;
        assert_int_equal(sim_substeps(&m, 1e-3), SIM_MAX_SUBSTEPS + 1);
    }
    m.speed = 30.0;
    assert_true(sim_substeps(&m, 1e-3) >= 1 && sim_substeps(&m, 1e-3) <= 4);
    /* one step exactly: a defined result */
    c.speed = 34.3;
    c.duration = 0.001;
    assert_int_equal(sim_run(&c, NULL, NULL, &o, &ls, why, sizeof why), SIM_RUN_OK);
    assert_int_equal(o.steps, 1);
    assert_true(o.latency_max >= o.latency_median && o.latency_median > 0);
    sim_summary_free(&o);
}

/* ---- real profiles (S1002 on UIC60) ------------------------------------------------------ */

static void profiles_centred_stays_centred(void **state)
{
    (void)state;
    /* Symmetry: a centred wheelset pair on straight, perfect track with symmetric profiles
     * feels equal and opposite forces on its wheels, so it stays centred. Rounding of sums
     * of forces of 1e5 N at 1e-16 gives 1e-11 N, which moves a body far less than 1e-9 m. */
    sim_config c;
    sim_config_default(&c);
    c.curve = 0;
    c.duration = 1.0;
    c.options.backend = "serial";
    sim_summary o;
    wrc_status ls;
    char why[256];
    assert_int_equal(sim_run(&c, NULL, NULL, &o, &ls, why, sizeof why), SIM_RUN_OK);
    assert_true(o.profiles);
    print_message("centred: max shift %.3e m, yaw %.3e rad\n", o.ind.max_shift, o.final_state.q[1]);
    assert_true(o.ind.max_shift < 1e-9);
    for (int d = 0; d < SIM_DOF; d++)
        assert_true(fabs(o.final_state.q[d]) < 1e-9);
    sim_summary_free(&o);
}

static void profiles_kinematic_wavelength(void **state)
{
    (void)state;
    /* Klingel with the profiles' equivalent conicity: a free wheelset at low speed rolls in
     * a sine of wavelength 2 pi sqrt(R0 s / lambda_eq), lambda_eq = wrc_equivalent_conicity
     * at its amplitude, s = 0.75 m (the wheel profiles' origins). The amplitude drifts a
     * little over the run, so the expected wavelength is the range that lambda_eq gives over
     * the amplitudes seen, widened by the 3 % the cone's test allows for inertia and creep. */
    const sim_profiles *pr = shared_profiles();
    sim_model m;
    default_model(&m);
    m.free_wheelset = 1;
    m.speed = 3.0;
    m.profiles = pr;
    prepare_serial(&m);
    sim_state x;
    memset(&x, 0, sizeof x);
    x.q[0] = 2e-3;
    sim_contacts cs;
    int sub = sim_substeps(&m, 1e-3);
    double prev = x.q[0], crossings[8], amp_lo = INFINITY, amp_hi = 0, amp = 0;
    int nc = 0;
    for (int i = 0; i < 40000 && nc < 8; i++) {
        assert_int_equal(sim_step(&m, &x, 1e-3, sub, &cs), WRC_OK);
        amp = fmax(amp, fabs(x.q[0]));
        if ((prev > 0) != (x.q[0] > 0)) {
            crossings[nc++] = x.s - m.speed * 1e-3 * x.q[0] / (x.q[0] - prev);
            if (nc > 1) { /* the half period just ended */
                amp_lo = fmin(amp_lo, amp);
                amp_hi = fmax(amp_hi, amp);
            }
            amp = 0;
        }
        prev = x.q[0];
    }
    assert_true(nc >= 5);
    double wavelength = 2.0 * (crossings[nc - 1] - crossings[0]) / (nc - 1);
    double lam_lo, lam_hi; /* conicity falls with amplitude on S1002/UIC60 */
    assert_int_equal(wrc_equivalent_conicity(pr->table, amp_lo, &lam_hi, NULL), WRC_OK);
    assert_int_equal(wrc_equivalent_conicity(pr->table, amp_hi, &lam_lo, NULL), WRC_OK);
    double lo = fmin(lam_lo, lam_hi), hi = fmax(lam_lo, lam_hi);
    double want_lo = 2 * M_PI * sqrt(pr->nominal_radius * 0.75 / hi);
    double want_hi = 2 * M_PI * sqrt(pr->nominal_radius * 0.75 / lo);
    print_message("profiles: wavelength %.3f m; amplitude %.2f..%.2f mm, lambda_eq %.4f..%.4f, "
                  "Klingel %.3f..%.3f m\n", wavelength, 1e3 * amp_lo, 1e3 * amp_hi, lo, hi,
                  want_lo, want_hi);
    assert_true(wavelength >= 0.97 * want_lo && wavelength <= 1.03 * want_hi);
    wrc_solver_destroy(m.solver);
}

/* Y/Q and the load split of wheel k in cs checked against the model's statement. */
static void check_wheel(const sim_model *m, const sim_contacts *cs, int wheel, int *two_flange)
{
    double vertical = 0, lo = 0, hi = 0, y_min_approach = INFINITY, y_max_approach = -INFINITY;
    int n = 0, flange = 0;
    for (int k = 0; k < cs->n; k++) {
        if (cs->wheel[k] != wheel)
            continue;
        double N = cs->c[k].load, d = cs->angle[k], mu = cs->c[k].friction;
        vertical += N * cos(d);
        lo += N * (sin(d) - mu * cos(d)); /* |Fy| <= mu N */
        hi += N * (sin(d) + mu * cos(d));
        flange |= d > 30 * M_PI / 180;
        n++;
        /* the rigid approach of the wheel from this point: the exact Hertz approach at its
         * own load along the normal, made vertical, plus its gap */
        if (cs->c[k].geometry.kind == WRC_GEOMETRY_CURVATURES) {
            wrc_hertz_input in = {.load = N, .young = m->p.young, .poisson = m->p.poisson,
                                  .geometry = cs->c[k].geometry};
            wrc_hertz_result h;
            assert_int_equal(wrc_hertz(&in, WRC_HERTZ_EXACT, &h, NULL), WRC_OK);
            double approach = h.approach / cos(d) + cs->gap[k];
            y_min_approach = fmin(y_min_approach, approach);
            y_max_approach = fmax(y_max_approach, approach);
        }
    }
    double q = cs->wheel_vertical[wheel];
    assert_close(vertical, q, 1e-9, 0); /* vertical equilibrium */
    double Y = cs->wheel_lateral[wheel];
    assert_true(Y >= lo * (1 - 1e-9) - 1e-6 && Y <= hi * (1 + 1e-9) + 1e-6);
    if (n == 2 && isfinite(y_max_approach) && y_max_approach > y_min_approach) {
        /* both points see one approach; the table mode's approach is within its stated
         * 1e-3 relative error, and the gaps interpolate between rows: 2e-3 of it */
        assert_true(y_max_approach - y_min_approach <= 2e-3 * y_max_approach);
    }
    if (n == 2 && flange)
        *two_flange = 1;
}

/* A free wheelset at 10 m/s, 300 ms, released at y0 [m] and pushed by `push` [N] to the
 * left (held in yaw by a spring); every step checked by check_wheel. Counts the steps
 * with a loaded flange point on the left wheel and with two loaded points on it. */
static void flange_run(double y0, double push, int *flange_steps, int *two_steps)
{
    sim_model m;
    default_model(&m);
    m.free_wheelset = 1;
    m.speed = 10.0;
    m.free_damping[0] = 2e5;
    m.free_damping[1] = 2e5;
    m.free_yaw_stiffness = 1e7;
    m.free_lateral_force = push;
    m.profiles = shared_profiles();
    prepare_serial(&m);
    sim_state x;
    memset(&x, 0, sizeof x);
    x.q[0] = y0;
    sim_contacts cs;
    int sub = sim_substeps(&m, 1e-3), two_flange = 0;
    *flange_steps = *two_steps = 0;
    for (int i = 0; i < 300; i++) {
        assert_int_equal(sim_step(&m, &x, 1e-3, sub, &cs), WRC_OK);
        for (int w = 0; w < 2; w++)
            check_wheel(&m, &cs, w, &two_flange);
        *two_steps += cs.points[0] == 2;
        *flange_steps += cs.flange[0];
    }
    print_message("y0 %.2f mm, push %.0f kN: %d of 300 steps in flange contact, %d with two "
                  "points on the left wheel; max Y/Q %.3f\n", 1e3 * y0, 1e-3 * push,
                  *flange_steps, *two_steps, m.ind.max_y_over_q[0]);
    wrc_solver_destroy(m.solver);
}

static void profiles_flange_contact_shares_the_load(void **state)
{
    (void)state;
    /* At every step the loads' vertical parts sum to Q, two loaded points share one
     * approach (checked with the exact Hertz approach), and Y/Q lies within what the
     * contact angles and Coulomb's |Fy| <= f N allow. Two runs: pushed by 40 kN into
     * flange contact and held there; released past the onset, through the tread's
     * two-point region. New S1002 on UIC60 in the benchmark set-up climbs the flange root
     * with one point (wrc geometry reports no jump), so tread and flange never share a
     * wheel here: profiles_two_point_load_split covers that split. */
    const sim_profiles *pr = shared_profiles();
    int flange_steps, two_steps;
    flange_run(pr->flange_shift, 40e3, &flange_steps, &two_steps);
    assert_true(flange_steps == 300);
    flange_run(pr->flange_shift + 0.3e-3, 0.0, &flange_steps, &two_steps);
    assert_true(flange_steps > 0 && two_steps > 0);
}

static void profiles_two_point_load_split(void **state)
{
    (void)state;
    /* sim_share_load against a different algorithm: bisection on the rigid approach d of
     * sum_i cos(delta_i) ((d - g_i) cos(delta_i) / k_i)^(3/2) = Q, for a tread point and a
     * flange point (70 degrees) with the approach constants of their Hertz ellipses, at gaps
     * from 0 to past the approach (then the flange carries nothing). */
    double k[2];
    assert_int_equal(sim_hertz_approach_constant(1.08, 4.2, 2.1e11, 0.28, &k[0], NULL), WRC_OK);
    assert_int_equal(sim_hertz_approach_constant(0.5, 4.0, 2.1e11, 0.28, &k[1], NULL), WRC_OK);
    const double delta[2] = {0.03, 70 * M_PI / 180}, q = 54.5e3;
    static const double gaps[5] = {0.0, 10e-6, 40e-6, 80e-6, 500e-6};
    for (int j = 0; j < 5; j++) {
        double gap[2] = {0.0, gaps[j]}, normal[2];
        double d = sim_share_load(2, gap, delta, k, q, normal);
        double lo = 0, hi = 1e-2;
        for (int it = 0; it < 200; it++) {
            double mid = 0.5 * (lo + hi), sum = 0;
            for (int i = 0; i < 2; i++) {
                double u = (mid - gap[i]) * cos(delta[i]);
                sum += u > 0 ? cos(delta[i]) * pow(u / k[i], 1.5) : 0;
            }
            *(sum > q ? &hi : &lo) = mid;
        }
        print_message("gap %.0f um: d %.4e m (bisection %.4e), N %.0f + %.0f N\n", 1e6 * gaps[j],
                      d, lo, normal[0], normal[1]);
        assert_close(d, lo, 1e-9, 1e-15);
        assert_close(normal[0] * cos(delta[0]) + normal[1] * cos(delta[1]), q, 1e-12, 0);
        for (int i = 0; i < 2; i++) {
            double u = (lo - gap[i]) * cos(delta[i]);
            assert_close(normal[i], u > 0 ? pow(u / k[i], 1.5) : 0, 1e-8, 1e-6);
        }
    }
}

static void profiles_default_curve_within_derived_bounds(void **state)
{
    (void)state;
    /* The bounds 1 and 2 of default_curve_within_derived_bounds hold for any geometry
     * (kinematics and friction only; docs/vehicle.md): here on S1002/UIC60, with each
     * wheel's creep moment bound taken over all of its points. */
    sim_model m;
    default_model(&m);
    m.profiles = shared_profiles();
    m.speed = 34.3;
    m.track.straight_length = 30.0;
    m.track.transition_length = 100.0;
    m.track.curvature = 1.0 / 1200.0;
    m.track.cant = 0.15;
    prepare_serial(&m);
    sim_state x;
    sim_contacts cs;
    run_from_rest(&m, &x, 8000, &cs);
    const sim_params *p = &m.p;
    const double a = p->semi_wheelbase, kap = m.track.curvature;
    const double kpsi = 2 * p->primary_kx * p->primary_semi_spacing * p->primary_semi_spacing;
    double D = 0;
    for (int w = 0; w < 2; w++) {
        double load = 0, arm = 0;
        for (int k = 0; k < cs.n; k++)
            if (cs.wheel[k] / 2 == w) {
                load += cs.c[k].load;
                arm = fmax(arm, fabs(cs.arm[k]) + fmax(cs.r[k].a, cs.r[k].b));
            }
        D += p->friction * load * arm / kpsi;
    }
    double psi1 = x.q[1], psi2 = x.q[3];
    print_message("profiles: psi1 = %.4e, psi2 = %.4e rad; a kappa = %.4e, D = %.4e; %d contacts\n",
                  psi1, psi2, a * kap, D, cs.n);
    assert_true(fabs(psi1 - psi2 + 2 * a * kap) <= D);
    assert_true(psi1 >= -(2 * a * kap + D) && psi1 <= -(a * kap - D / 2));
    wrc_solver_destroy(m.solver);
}

/* Feeds v(s) held over pieces of random length (0 to 0.23 m, so pieces span bin edges) from
 * s = 0 to length, each piece at v of its midpoint; the breaks listed are piece edges too. */
static void feed(sim_sliding_mean *m, double (*v)(double), double length, const double *breaks,
                 int n_breaks, test_rng *rng)
{
    double s = 0.0;
    int b = 0;
    while (s < length) {
        double e = fmin(s + rng_uniform(rng, 0.0, 0.23), length);
        if (b < n_breaks && e >= breaks[b])
            e = breaks[b++];
        sim_sliding_mean_add(m, v((s + e) / 2), e - s);
        s = e;
    }
}
static double constant(double s) { (void)s; return 0.7; }
static double box(double s) { return s >= 3.0 && s < 3.5 ? 1.0 : 0.0; }
static double ramp(double s) { return s; }

static void sliding_mean_of_known_signals(void **state)
{
    (void)state;
    /* Truths: the mean of a constant is it; a box of height 1 and 0.5 m lies whole in some
     * 2 m window, so the largest mean is 0.5 / 2; the midpoint rule is exact for a ramp, and
     * its largest window is the last, [L - 2, L], mean L - 1. Every window ends on a 0.1 m
     * bin edge. The bounds are rounding: about 100 pieces and 20 bins, each a few ulps. */
    test_rng rng = {test_seed(__func__, 11)};
    sim_sliding_mean m;
    sim_sliding_mean_reset(&m);
    sim_sliding_mean_add(&m, 5.0, 1.95); /* no whole window yet */
    sim_sliding_mean_add(&m, 5.0, 0.0);
    sim_sliding_mean_add(&m, 5.0, NAN); /* no distance: ignored */
    assert_true(isnan(m.max));
    sim_sliding_mean_add(&m, 5.0, 0.06); /* 2.01 m: one (bin edges are rounded, to 1e-15 m) */
    assert_close(m.max, 5.0, 1e-14, 0);

    sim_sliding_mean_reset(&m);
    feed(&m, constant, 10.0, NULL, 0, &rng);
    assert_close(m.max, 0.7, 1e-14, 0);

    sim_sliding_mean_reset(&m);
    const double edges[] = {3.0, 3.5};
    feed(&m, box, 10.0, edges, 2, &rng);
    assert_close(m.max, 0.25, 1e-14, 0);

    sim_sliding_mean_reset(&m); /* to 9.05 m: the last whole window is [7, 9] */
    const double window[] = {7.0, 9.0};
    feed(&m, ramp, 9.05, window, 2, &rng);
    assert_close(m.max, 8.0, 1e-13, 0);

    /* a lifted wheel in the run (an infinite Y/Q) stays infinite, never NaN */
    sim_sliding_mean_reset(&m);
    sim_sliding_mean_add(&m, 0.1, 3.0);
    sim_sliding_mean_add(&m, INFINITY, 0.01);
    sim_sliding_mean_add(&m, 0.1, 3.0);
    assert_true(isinf(m.max));
}

/* "profiles" runs only the real-profile tests, "cone" all the others (ctest runs both as
 * two tests, the profiles' labelled slow: minutes under the sanitizers); no argument: all. */
int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "profiles") == 0)
        cmocka_set_test_filter("*profiles*");
    else if (argc > 1 && strcmp(argv[1], "cone") == 0)
        cmocka_set_skip_filter("*profiles*");
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(free_wheelset_kinematic_wavelength),
        cmocka_unit_test(pure_rolling_offset_on_a_curve),
        cmocka_unit_test(irregularity_variance_matches_the_psd),
        cmocka_unit_test(closed_loop_stays_bounded),
        cmocka_unit_test(steady_curving_matches_the_linear_theory),
        cmocka_unit_test(default_curve_within_derived_bounds),
        cmocka_unit_test(the_body_share_reaches_the_rails),
        cmocka_unit_test(halving_the_step_converges),
        cmocka_unit_test(halving_the_substep_converges_on_profiles),
        cmocka_unit_test(derailment_is_flagged),
        cmocka_unit_test(sliding_mean_of_known_signals),
        cmocka_unit_test(trace_is_buffered_and_timed_apart),
        cmocka_unit_test(degenerate_runs_get_a_clear_error),
        cmocka_unit_test(profiles_centred_stays_centred),
        cmocka_unit_test(profiles_kinematic_wavelength),
        cmocka_unit_test(profiles_flange_contact_shares_the_load),
        cmocka_unit_test(profiles_two_point_load_split),
        cmocka_unit_test(profiles_default_curve_within_derived_bounds),
    };
    return test_run_group("vehicle", tests);
}
