#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Writes the seed corpus (corpus/<target>/) and the regressions (regressions/<target>/)
of the fuzz targets, in the byte encoding of fuzz_input.h: a double is a 0 byte and its 8
bytes little-endian, an int a byte v + 8 (for -8..231) or 0xff and 4 bytes big-endian.
The regressions are the examples of issue 11 that crashed or returned NaN, inf or a
force over the bound before the fix; inputs the fuzzers found are copied beside them
(named fuzzed_*) and are not written by this script.
Run from this directory: python3 make_seeds.py"""
import os
import struct


def D(v):
    return b"\x00" + struct.pack("<d", v)


def I(v):
    if -8 <= v <= 231:
        return bytes([v + 8])
    return b"\xff" + struct.pack(">i", v)


def B(v):
    return bytes([v])


CURV, RADII, SEMI = 0, 1, 2


def contact(load=6e4, young=2.1e11, nu=0.28, shear=0.0, f=0.3, xi=1e-3, eta=0.0, phi=0.0,
            kind=CURV, g=(1.08, 1.67, 0.0)):
    return (D(load) + D(young) + D(nu) + D(shear) + D(f) + D(xi) + D(eta) + D(phi) + B(kind)
            + D(g[0]) + D(g[1]) + D(g[2]))


BACKENDS = {"serial": 0, "openmp": 1, "fpgaemu": 2}


def solve(backend="serial", gx=10, gy=10, bound=0, precision=0, kernel=0, contacts=None,
          hertz_mode=None):
    contacts = contacts or [contact()]
    e = bound | precision << 2 | kernel << 6
    mode = B(0) if hertz_mode is None else B(1) + B(hertz_mode)
    head = B(BACKENDS[backend]) + I(gx) + I(gy) + B(e) + mode + B(0) + B(0)
    return head + B(len(contacts) - 1) + b"".join(contacts)


def config(fields=None, clock=None):
    order = ["processors", "fpus0", "fpus1", "fpus2", "fpus3", "private", "separate",
             "lat_init0", "lat_init3", "lat_sub1", "iowr_base", "iowr_per_set", "iord",
             "buffer", "token_read", "token_pass", "comp2"]
    fields = fields or {}
    mask = 0
    body = b""
    for i, name in enumerate(order):
        if name in fields:
            mask |= 1 << i
            body += I(fields[name])
    if clock is not None:
        mask |= 1 << 20
        body += D(clock)
    return bytes([mask >> 16 & 255, mask >> 8 & 255, mask & 255]) + body


def emu_run(cfg=None, gx=10, gy=10, bound=0, contacts=None):
    contacts = contacts if contacts is not None else [contact()]
    return (cfg or config()) + I(gx) + I(gy) + B(bound) + B(len(contacts)) + b"".join(contacts)


def tasks(cfg=None, combined=1, specs=((1, -1, -1), (0, 0, -1), (3, 1, 0))):
    body = (cfg or config()) + I(len(specs)) + I(combined)
    for t, a, b in specs:
        # fuzz_fpgaemu_tasks maps x to x % (i + 2) - 1: a + 1 gives a
        body += I(t) + I(a + 1) + I(b + 1)
    return body


def creep(speed=30.0, ydot=0.0, yaw=0.0, yaw_rate=0.0, kappa=0.0, R0=0.46, Lg=0.75,
          r=(0.46, 0.46), delta=(0.05, 0.05)):
    return b"".join(D(v) for v in (speed, ydot, yaw, yaw_rate, kappa, R0, Lg, r[0], r[1],
                                   delta[0], delta[1]))


def hertz(c=None, mode=0, theta=1.0, k=0.5):
    return (c or contact()) + B(mode) + D(theta) + D(k)


wheel = dict(kind=RADII, g=(0.46, float("inf"), 0.3))
CORPUS = {
    "solve": {
        "typical_serial": solve(),
        "typical_openmp_float": solve("openmp", precision=1),
        "typical_fpgaemu": solve("fpgaemu"),
        "wheel_radii": solve(contacts=[contact(**wheel)]),
        "semi_axes_batch": solve(contacts=[contact(kind=SEMI, g=(6e-3, 4e-3, 0)),
                                           contact(xi=-2e-3, eta=1e-3, phi=0.5)]),
        "parabolic_reference": solve(bound=1, kernel=1, gx=7, gy=3),
        # four valid contacts of one kind: the preparation's AVX2 lanes (prepare_avx2.c)
        "lanes_curvatures": solve(contacts=[contact(g=(1.08 + k, 1.67, 0.1 * k), xi=1e-3 * k,
                                                    nu=0.28 + 0.01 * (k % 2)) for k in range(4)]),
        "lanes_radii_exact": solve(hertz_mode=1, contacts=[
            contact(kind=RADII, g=(0.46 - 0.01 * k, float("inf"), 0.3 + 0.05 * k), eta=-1e-3 * k)
            for k in range(4)]),
        "lanes_semi_axes": solve(contacts=[contact(kind=SEMI, g=(6e-3, 4e-3 + 1e-3 * k, 0),
                                                   phi=0.5 * k) for k in range(4)]),
        "edges": solve(contacts=[contact(load=1e-3, young=1e5, f=1e-6, xi=10, eta=-10,
                                         phi=100, g=(1e-4, 1e-4, 0))]),
    },
    "hertz": {"typical": hertz(), "exact_radii": hertz(contact(**wheel), mode=1, theta=0.5)},
    "kalker": {"typical": D(0.7) + D(0.28), "edge": D(10.0) + D(0.5)},
    "creepage": {"straight": creep(), "curve": creep(yaw_rate=0.01, kappa=1 / 1200, yaw=1e-3)},
    "fpgaemu_run": {"paper": emu_run(), "two": emu_run(contacts=[contact(), contact(xi=0)]),
                    "private_rows_apart": emu_run(config({"private": 1, "separate": 1})),
                    "parabolic_20": emu_run(gx=10, gy=20, bound=1)},
    "fpgaemu_tasks": {"fig7": tasks(), "combined": tasks(combined=4)},
}

NAN_GEOM = {}
REGRESSIONS = {
    "solve": {
        # class 1: SEGV through a NaN Kalker index (serial, openmp)
        "c1_load_1e308": solve(contacts=[contact(load=1e308)]),
        "c1_load_1e308_openmp": solve("openmp", contacts=[contact(load=1e308)]),
        "c1_young_1e-310": solve(contacts=[contact(young=1e-310)]),
        "c1_radius_1e-310": solve(contacts=[contact(kind=RADII, g=(1e-310, float("inf"), 0.3))]),
        "c1_curvatures_1e300": solve(contacts=[contact(g=(1e300, 1e300, 0))]),
        # class 2: fine in double, a NaN index in fpgaemu's single precision
        "c2_semi_axes_1e-50": solve("fpgaemu", contacts=[contact(kind=SEMI, g=(1e-50, 1e-50, 0))]),
        "c2_curvatures_1e39": solve("fpgaemu", contacts=[contact(g=(1e39, 1e39, 0))]),
        "c2_load_1e39": solve("fpgaemu", contacts=[contact(load=1e39)]),
        "c2_young_1e-39": solve("fpgaemu", contacts=[contact(young=1e-39)]),
        # class 3: WRC_OK with NaN or inf
        "c3_shear_1e308": solve(contacts=[contact(shear=1e308)]),
        "c3_creepage_1e308": solve(contacts=[contact(xi=1e308)]),
        "c3_semi_axes_1e155": solve(contacts=[contact(kind=SEMI, g=(1e155, 1e155, 0))]),
        "c3_semi_axes_1e300": solve(contacts=[contact(kind=SEMI, g=(1e300, 1e300, 0))]),
        "c3_semi_axes_1e-310": solve(contacts=[contact(kind=SEMI, g=(1e-310, 1e-310, 0))]),
        "c3_float_load_1e-310": solve(precision=1, contacts=[contact(load=1e-310)]),
        "c3_float_load_1e-200": solve(precision=1, contacts=[contact(load=1e-200)]),
        "c3_float_load_1e39": solve(precision=1, contacts=[contact(load=1e39)]),
        "c3_float_young_1e39": solve(precision=1, contacts=[contact(young=1e39)]),
        # class 4: a traction over the bound once hx*hx underflows
        "c4_zero_friction_denormal_serial": solve(contacts=[contact(f=0, xi=1e-300)]),
        "c4_zero_friction_float": solve(precision=1, contacts=[contact(f=0, xi=1e-36)]),
        "c4_zero_friction_reference": solve(kernel=1, contacts=[contact(f=0, xi=1e-300)]),
        "c4_zero_friction_fpgaemu": solve("fpgaemu", contacts=[contact(f=0, xi=1e-36)]),
        "c4_zero_friction_openmp": solve("openmp", precision=1, contacts=[contact(f=0, eta=1e-36)]),
        # class 5: fpgaemu at 4096 x 4096 took 2.9 GB
        "c5_fpgaemu_grid_4096": solve("fpgaemu", gx=4096, gy=4096),
    },
    "hertz": {"c3_curvatures_1e300": hertz(contact(g=(1e300, 1e300, 0)))},
    "kalker": {"c13_ratio_10.0000001": D(10.0000001) + D(0.28)},
    "creepage": {"c3_speed_tiny": creep(speed=1e-320), "c3_yaw_rate_huge": creep(yaw_rate=1e308)},
    "fpgaemu_run": {
        "c2_semi_axes_1e-50": emu_run(contacts=[contact(kind=SEMI, g=(1e-50, 1e-50, 0))]),
        "c5_separate_rows_4096": emu_run(config({"processors": 1, "separate": 1}), 4096, 4096),
        "c10_iowr_per_set_int_max_half": emu_run(config({"iowr_per_set": 2**31 // 2 - 1})),
        "c10_clock_inf": emu_run(config(clock=float("inf"))),
        "c10_clock_tiny": emu_run(config(clock=3.6e-304)),
        "c13_processors_0": emu_run(config({"processors": 0})),
        "c4_zero_friction": emu_run(contacts=[contact(f=0, xi=1e-36)]),
    },
    "fpgaemu_tasks": {"c5_many_sets": tasks(combined=4096 * 64)},
}

here = os.path.dirname(os.path.abspath(__file__))
for kind, table in (("corpus", CORPUS), ("regressions", REGRESSIONS)):
    for target, files in table.items():
        d = os.path.join(here, kind, target)
        os.makedirs(d, exist_ok=True)
        for name, data in files.items():
            with open(os.path.join(d, name), "wb") as f:
                f.write(data)
