# SPDX-License-Identifier: Apache-2.0
"""wrc-contact.fmu through FMPy, the real importer: its modelDescription.xml validates,
and a creepage ramp simulated with fmpy.simulate_fmu gives at every recorded point what
`wrc solve` gives for the same inputs."""
import json
import subprocess

import numpy as np
import pytest

import wrc

fmpy = pytest.importorskip("fmpy")
from fmpy.validation import validate_fmu  # noqa: E402

OUTPUTS = ("Fx", "Fy", "Mz", "adhesion", "a", "b")
JSON_KEYS = {"Fx": "Fx", "Fy": "Fy", "Mz": "Mz", "adhesion": "adhesion", "a": "a", "b": "b"}


def test_model_description_validates():
    assert validate_fmu(wrc.fmu_path()) == []


def cli_solve(wrc_cli, xi, eta, extra=()):
    """`wrc solve --json` at the FMU's default inputs (modelDescription.xml's starts)."""
    out = subprocess.run([wrc_cli, "solve", "--load", "60000", "--young", "2.1e11",
                          "--poisson", "0.28", "--friction", "0.3", "--curvatures",
                          "0.8464,2.406", "--creepage", f"{xi!r},{eta!r},0",
                          "--backend", "serial", "--json", *extra],
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out)


def ramp(stop, xi_end, eta_end):
    return np.array([(0.0, 0.0, 0.0), (stop, xi_end, eta_end)],
                    dtype=[("time", np.float64), ("xi", np.float64), ("eta", np.float64)])


@pytest.mark.parametrize("grid", [(10, 10), (20, 14)])
def test_creepage_ramp_matches_wrc_solve(wrc_cli, grid):
    result = fmpy.simulate_fmu(wrc.fmu_path(), start_time=0.0, stop_time=1.0,
                               output_interval=0.125, input=ramp(1.0, 4e-3, -2e-3),
                               start_values={"grid_x": grid[0], "grid_y": grid[1]},
                               output=["xi", "eta", *OUTPUTS])
    assert len(result) == 9
    # the ramp reaches saturation: the forces must change along it
    assert len(np.unique(result["Fx"])) > 5
    for row in result:
        ref = cli_solve(wrc_cli, float(row["xi"]), float(row["eta"]),
                        ["--grid", f"{grid[0]}x{grid[1]}"])
        for name in OUTPUTS:
            # the CLI prints %.10g: 5e-11 relative; forces near zero get f N * 1e-10
            floor = 0.3 * 60000 * 1e-10 if name in ("Fx", "Fy", "Mz") else 0.0
            assert row[name] == pytest.approx(ref[JSON_KEYS[name]], rel=1e-9, abs=floor), \
                (name, row["time"])


def test_radii_geometry_matches_wrc_solve(wrc_cli):
    result = fmpy.simulate_fmu(wrc.fmu_path(), stop_time=0.5, output_interval=0.25,
                               start_values={"geometry": 1, "xi": 1e-3, "Rw": 2.0},
                               output=list(OUTPUTS))
    out = subprocess.run([wrc_cli, "solve", "--load", "60000", "--young", "2.1e11",
                          "--poisson", "0.28", "--friction", "0.3", "--radii", "0.46,2,0.3",
                          "--creepage", "1e-3,0,0", "--backend", "serial", "--json"],
                         capture_output=True, text=True, check=True).stdout
    ref = json.loads(out)
    assert result["Fx"][-1] == pytest.approx(ref["Fx"], rel=1e-9)
    assert result["a"][-1] == pytest.approx(ref["a"], rel=1e-9)


def test_a_refusal_of_the_library_fails_the_simulation(capsys):
    # nu = 0.7 is outside (-1, 0.5): wrc_solve refuses it, the FMU returns fmi2Error (3)
    # and sends the library's message to the importer's logger
    with pytest.raises(Exception, match="fmi2ExitInitializationMode failed with status 3"):
        fmpy.simulate_fmu(wrc.fmu_path(), stop_time=0.1, output_interval=0.05,
                          start_values={"nu": 0.7})
    assert "contacts[0].poisson = 0.7" in capsys.readouterr().out


def test_theory_parameter_is_passed_through(wrc_cli, capsys):
    """theory = 1, 2 (FASTSIM2, exact): the backend runs it, or creation fails naming it."""
    for theory in (1, 2):
        try:
            result = fmpy.simulate_fmu(wrc.fmu_path(), stop_time=0.1, output_interval=0.05,
                                       start_values={"theory": theory, "xi": 1e-3})
        except Exception as e:  # fmpy raises a plain Exception on an fmi2Error
            assert "fmi2ExitInitializationMode failed with status 3" in str(e)
            assert "options.theory" in capsys.readouterr().out
            continue
        assert abs(result["Fx"][-1]) <= 0.3 * 60000


def test_bad_value_references_are_refused_with_a_message(tmp_path, capsys):
    """An output set, or a reference past the last variable read, is fmi2Error (3) with the
    reference named on the logger; the inputs stay as they were."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(wrc.fmu_path())
    refs = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(wrc.fmu_path(), str(tmp_path)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
    slave.instantiate()
    try:
        with pytest.raises(Exception, match="fmi2SetReal failed with status 3"):
            slave.setReal([refs["xi"], refs["Fx"]], [1e-3, 1.0])
        assert f"Real value reference {refs['Fx']} is not an input" in capsys.readouterr().out
        assert slave.getReal([refs["xi"]]) == [0.0]
        past = max(v.valueReference for v in md.modelVariables if v.type == "Real") + 1
        with pytest.raises(Exception, match="fmi2GetReal failed with status 3"):
            slave.getReal([past])
        assert f"Real value reference {past} is not a variable" in capsys.readouterr().out
        with pytest.raises(Exception, match="fmi2SetInteger failed with status 3"):
            slave.setInteger([99], [1])
        assert "Integer value reference 99 is not a variable" in capsys.readouterr().out
    finally:
        slave.freeInstance()
