/* SPDX-License-Identifier: Apache-2.0 */
/* wrc-contact: an FMI 2.0 co-simulation slave over libwrc. One contact: the inputs (load,
 * material, friction, creepages, geometry) are read at each fmi2DoStep and the outputs
 * (Fx, Fy, Mz, adhesion, a, b) are the contact law at those inputs, i.e. a static map
 * sampled with the step's inputs held. The solver is created when initialisation ends,
 * from the parameters grid, bound, theory, geometry and backend; a refusal of the library
 * is an fmi2Error with its message sent to the logger. The value references are those of
 * modelDescription.xml.in. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include <wrc/wrc.h>

#ifndef WRC_FMU_GUID
#error "WRC_FMU_GUID must be defined by the build (fmu/CMakeLists.txt)"
#endif

enum { R_LOAD, R_YOUNG, R_POISSON, R_SHEAR, R_FRICTION, R_XI, R_ETA, R_PHI, R_A, R_B,
       R_ROLLING, R_WHEEL, R_RAIL, R_FX, R_FY, R_MZ, R_ADHESION, R_SEMI_A, R_SEMI_B, N_REAL };
enum { I_GRID_X, I_GRID_Y, I_GEOMETRY, I_BOUND, I_THEORY, N_INTEGER };
enum { S_BACKEND, N_STRING };
#define FIRST_OUTPUT R_FX

typedef struct {
    fmi2CallbackFunctions cb;
    char *name;
    double real[N_REAL];
    int integer[N_INTEGER];
    char backend[64];
    wrc_solver *solver;
    int logging;
} instance;

static void log_message(const instance *in, fmi2Status status, const char *fmt, ...)
{
    if (!in->cb.logger)
        return;
    char text[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    /* the logger formats its message: pass ours as an argument, never as the format */
    in->cb.logger(in->cb.componentEnvironment, in->name, status,
                  status == fmi2OK ? "logAll" : "logStatusError", "%s", text);
}

static void set_defaults(instance *in)
{
    /* the README's contact: steel, 60 kN, conical tread on a 0.3 m rail crown */
    const double real[N_REAL] = {60e3, 2.1e11, 0.28, 0.0, 0.3, 0.0, 0.0, 0.0, 0.8464, 2.406,
                                 0.46, INFINITY, 0.3, 0, 0, 0, 0, 0, 0};
    memcpy(in->real, real, sizeof real);
    in->integer[I_GRID_X] = 10;
    in->integer[I_GRID_Y] = 10;
    in->integer[I_GEOMETRY] = WRC_GEOMETRY_CURVATURES;
    in->integer[I_BOUND] = WRC_BOUND_ELLIPTIC;
    in->integer[I_THEORY] = WRC_THEORY_FASTSIM;
    snprintf(in->backend, sizeof in->backend, "serial");
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid,
                              fmi2String location, const fmi2CallbackFunctions *cb,
                              fmi2Boolean visible, fmi2Boolean logging)
{
    (void)location;
    (void)visible;
    if (!cb || !cb->allocateMemory || !cb->freeMemory)
        return NULL;
    instance probe = {.cb = *cb, .name = (char *)(name ? name : "wrc")};
    if (type != fmi2CoSimulation) {
        log_message(&probe, fmi2Error, "wrc-contact is a co-simulation FMU only");
        return NULL;
    }
    if (!guid || strcmp(guid, WRC_FMU_GUID) != 0) {
        log_message(&probe, fmi2Error, "GUID %s is not this FMU's %s", guid ? guid : "(null)",
                    WRC_FMU_GUID);
        return NULL;
    }
    instance *in = cb->allocateMemory(1, sizeof *in);
    size_t len = strlen(probe.name) + 1;
    char *copy = cb->allocateMemory(len, 1);
    if (!in || !copy) {
        if (in)
            cb->freeMemory(in);
        if (copy)
            cb->freeMemory(copy);
        return NULL;
    }
    memcpy(copy, probe.name, len);
    in->cb = *cb;
    in->name = copy;
    in->logging = logging;
    set_defaults(in);
    return in;
}

void fmi2FreeInstance(fmi2Component c)
{
    instance *in = c;
    if (!in)
        return;
    wrc_solver_destroy(in->solver);
    in->cb.freeMemory(in->name);
    in->cb.freeMemory(in);
}

/* The contact law at the current inputs into the outputs; the outputs are kept on
 * failure (the library writes nothing then). */
static fmi2Status evaluate(instance *in)
{
    const double *r = in->real;
    wrc_contact c;
    wrc_contact_init(&c);
    c.load = r[R_LOAD];
    c.young = r[R_YOUNG];
    c.poisson = r[R_POISSON];
    c.shear = r[R_SHEAR];
    c.friction = r[R_FRICTION];
    c.xi = r[R_XI];
    c.eta = r[R_ETA];
    c.phi = r[R_PHI];
    c.geometry.kind = (wrc_geometry_kind)in->integer[I_GEOMETRY];
    c.geometry.curvature_a = r[R_A];
    c.geometry.curvature_b = r[R_B];
    c.geometry.rolling_radius = r[R_ROLLING];
    c.geometry.wheel_radius = r[R_WHEEL];
    c.geometry.rail_radius = r[R_RAIL];
    wrc_result res;
    if (wrc_solve(in->solver, &c, 1, &res, NULL) != WRC_OK) {
        log_message(in, fmi2Error, "wrc_solve: %s", wrc_solver_last_error(in->solver)->message);
        return fmi2Error;
    }
    const double out[] = {res.fx, res.fy, res.mz, res.adhesion, res.a, res.b};
    memcpy(&in->real[FIRST_OUTPUT], out, sizeof out);
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    instance *in = c;
    if (!in)
        return fmi2Error;
    int geometry = in->integer[I_GEOMETRY];
    if (geometry != WRC_GEOMETRY_CURVATURES && geometry != WRC_GEOMETRY_RADII) {
        log_message(in, fmi2Error, "geometry = %d: 0 (curvatures A, B) or 1 (radii R, Rw, Rr)",
                    geometry);
        return fmi2Error;
    }
    wrc_options o;
    wrc_options_init(&o);
    o.backend = in->backend;
    o.grid_x = in->integer[I_GRID_X];
    o.grid_y = in->integer[I_GRID_Y];
    o.bound = (wrc_bound)in->integer[I_BOUND];
    o.theory = (wrc_theory)in->integer[I_THEORY];
    wrc_error err;
    wrc_solver_destroy(in->solver);
    in->solver = NULL;
    if (wrc_solver_create(&o, &in->solver, &err) != WRC_OK) {
        log_message(in, fmi2Error, "wrc_solver_create: %s", err.message);
        return fmi2Error;
    }
    return evaluate(in);
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior)
{
    (void)t;
    (void)no_prior;
    instance *in = c;
    if (!in || !in->solver || !(h >= 0.0))
        return fmi2Error;
    return evaluate(in);
}

/* Whether every reference of vr[0..n) is below limit; the first that is not is logged. */
static int refs_below(const instance *in, const fmi2ValueReference vr[], size_t n,
                      fmi2ValueReference limit, const char *type, const char *what)
{
    for (size_t k = 0; k < n; k++)
        if (vr[k] >= limit) {
            log_message(in, fmi2Error, "%s value reference %u is not %s here (0 to %u)",
                        type, vr[k], what, limit - 1);
            return 0;
        }
    return 1;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       const fmi2Real v[])
{
    instance *in = c;
    if (!in || !refs_below(in, vr, n, FIRST_OUTPUT, "Real", "an input"))
        return fmi2Error;
    for (size_t k = 0; k < n; k++)
        in->real[vr[k]] = v[k];
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       fmi2Real v[])
{
    instance *in = c;
    if (!in || !refs_below(in, vr, n, N_REAL, "Real", "a variable"))
        return fmi2Error;
    for (size_t k = 0; k < n; k++)
        v[k] = in->real[vr[k]];
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Integer v[])
{
    instance *in = c;
    if (!in || !refs_below(in, vr, n, N_INTEGER, "Integer", "a variable"))
        return fmi2Error;
    for (size_t k = 0; k < n; k++)
        in->integer[vr[k]] = v[k];
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          fmi2Integer v[])
{
    instance *in = c;
    if (!in || !refs_below(in, vr, n, N_INTEGER, "Integer", "a variable"))
        return fmi2Error;
    for (size_t k = 0; k < n; k++)
        v[k] = in->integer[vr[k]];
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                         const fmi2String v[])
{
    instance *in = c;
    if (!in)
        return fmi2Error;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != S_BACKEND || !v[k] || strlen(v[k]) >= sizeof in->backend) {
            log_message(in, fmi2Error, "string value reference %u: only 0 (backend, < 64 "
                        "characters)", vr[k]);
            return fmi2Error;
        }
        snprintf(in->backend, sizeof in->backend, "%s", v[k]);
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                         fmi2String v[])
{
    instance *in = c;
    if (!in)
        return fmi2Error;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != S_BACKEND)
            return fmi2Error;
        v[k] = in->backend;
    }
    return fmi2OK;
}

/* ---- the rest of the interface: trivial, or refused as modelDescription.xml says ------ */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n,
                               const fmi2String categories[])
{
    (void)n;
    (void)categories;
    instance *in = c;
    if (!in)
        return fmi2Error;
    in->logging = on;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol,
                               fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop)
{
    (void)tol_defined;
    (void)tol;
    (void)start;
    (void)stop_defined;
    (void)stop;
    return c ? fmi2OK : fmi2Error;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) { return c ? fmi2OK : fmi2Error; }
fmi2Status fmi2Terminate(fmi2Component c) { return c ? fmi2OK : fmi2Error; }

fmi2Status fmi2Reset(fmi2Component c)
{
    instance *in = c;
    if (!in)
        return fmi2Error;
    wrc_solver_destroy(in->solver);
    in->solver = NULL;
    set_defaults(in);
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          fmi2Boolean v[])
{
    (void)c;
    (void)vr;
    (void)v;
    return n == 0 ? fmi2OK : fmi2Error; /* the FMU has no Boolean variables */
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Boolean v[])
{
    (void)c;
    (void)vr;
    (void)v;
    return n == 0 ? fmi2OK : fmi2Error;
}

static fmi2Status refuse(fmi2Component c, const char *what)
{
    if (c)
        log_message(c, fmi2Error, "%s is not supported (see modelDescription.xml)", what);
    return fmi2Error;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s)
{
    (void)s;
    return refuse(c, "fmi2GetFMUstate");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s)
{
    (void)s;
    return refuse(c, "fmi2SetFMUstate");
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s)
{
    (void)s;
    return refuse(c, "fmi2FreeFMUstate");
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *size)
{
    (void)s;
    (void)size;
    return refuse(c, "fmi2SerializedFMUstateSize");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n)
{
    (void)s;
    (void)b;
    (void)n;
    return refuse(c, "fmi2SerializeFMUstate");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n,
                                   fmi2FMUstate *s)
{
    (void)b;
    (void)n;
    (void)s;
    return refuse(c, "fmi2DeSerializeFMUstate");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[],
                                        size_t nu, const fmi2ValueReference z[], size_t nz,
                                        const fmi2Real dv[], fmi2Real dz[])
{
    (void)u;
    (void)nu;
    (void)z;
    (void)nz;
    (void)dv;
    (void)dz;
    return refuse(c, "fmi2GetDirectionalDerivative");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                       size_t n, const fmi2Integer order[],
                                       const fmi2Real v[])
{
    (void)vr;
    (void)n;
    (void)order;
    (void)v;
    return refuse(c, "fmi2SetRealInputDerivatives");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                        size_t n, const fmi2Integer order[], fmi2Real v[])
{
    (void)vr;
    (void)n;
    (void)order;
    (void)v;
    return refuse(c, "fmi2GetRealOutputDerivatives");
}
fmi2Status fmi2CancelStep(fmi2Component c) { return refuse(c, "fmi2CancelStep"); }

/* doStep always completes synchronously: the status queries have nothing to report. */
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v)
{
    (void)k;
    (void)v;
    return refuse(c, "fmi2GetStatus");
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v)
{
    (void)k;
    (void)v;
    return refuse(c, "fmi2GetRealStatus");
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer *v)
{
    (void)k;
    (void)v;
    return refuse(c, "fmi2GetIntegerStatus");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v)
{
    (void)k;
    (void)v;
    return refuse(c, "fmi2GetBooleanStatus");
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String *v)
{
    (void)k;
    (void)v;
    return refuse(c, "fmi2GetStringStatus");
}
