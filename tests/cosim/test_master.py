"""The master helper quatbeam_fmu.master: inputs with their slopes (fmi2SetRealInputDerivatives)
against fmpy's simulate_fmu, which holds them. S1 (the right-angle FMU, its default experiment
h = 0.1 s over 30 s, the elbow force 50 t, 50 (2 - t), 0 of docs/scenes.md): with slopes the
elbow maximum is the library's 6.126 at t = 25.3 and the free-end minimum -9.714 at 15.9
(tests/dynamics.rs, s1_right_angle_published_behaviour); held, the helper reproduces fmpy's run
to round-off (6.134). fmpy 0.3.32's own slope path fails for any number of inputs but 9."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from quatbeam_fmu import artefacts
from quatbeam_fmu.master import SimulationError, signals_of, simulate

FORCE = ([0.0, 1.0, 2.0, 30.0], [0.0, 50.0, 0.0, 0.0])   # S1: 50 t, 50 (2 - t), then 0
OUT = ["elbow.position.z", "tip.position.z"]


@pytest.fixture(scope="module")
def s1():
    return artefacts.fmu_path("right-angle")


@pytest.fixture(scope="module")
def host_only(s1):
    """Start values that leave the elbow force to the host: a scene schedule of the load, if the
    scene has one (`elbow.schedule`, its scale), is switched off."""
    from quatbeam_fmu.harness import unpack
    return {"elbow.schedule": 0.0} if "elbow.schedule" in unpack(s1).variables else {}


def _extrema(r):
    k, j = np.argmax(r["elbow.position.z"]), np.argmin(r["tip.position.z"])
    return r["elbow.position.z"][k], r["time"][k], r["tip.position.z"][j], r["time"][j]


def test_with_slopes_s1_has_the_librarys_published_extrema(s1, host_only):
    r = simulate(s1, 30.0, 0.1, inputs={"elbow.force.z": FORCE}, outputs=OUT, start_values=host_only)
    elbow, t_elbow, tip, t_tip = _extrema(r)
    assert abs(elbow - 6.126) < 5e-4 and abs(t_elbow - 25.3) < 1e-9, (elbow, t_elbow)   # measured 6.12579
    assert abs(tip + 9.714) < 5e-4 and abs(t_tip - 15.9) < 1e-9, (tip, t_tip)            # measured -9.71404


def test_held_inputs_are_fmpys_and_cost_accuracy(s1, host_only):
    held = simulate(s1, 30.0, 0.1, inputs={"elbow.force.z": FORCE}, outputs=OUT, slopes=False, start_values=host_only)
    table = np.array(list(zip(*FORCE)), dtype=[("time", float), ("elbow.force.z", float)])
    fmpy = simulate_fmu(s1, stop_time=30.0, output_interval=0.1, input=table, output=OUT, start_values=host_only)
    # equal to the Newton error's echo: the two hosts interpolate the held input by their own
    # formulas (equal to round-off); where one of them then takes one kept-tangent iteration more
    # at a step, the two part by that step's Newton error (below 1.6e-10 of the unknowns at the
    # kappa = 1e-2 of docs/theory.md (6.5b)), which S1's 300 steps carry to 1.2e-11 m on its
    # 10 m legs (3.9e-12 at the kappa = 1e-3 before the ninth round of issue 13)
    for name in OUT:
        np.testing.assert_allclose(held[name], fmpy[name], rtol=0, atol=1e-10)
    elbow, t_elbow, _, _ = _extrema(held)
    assert abs(elbow - 6.134) < 5e-4 and abs(t_elbow - 25.3) < 1e-9, elbow                # measured 6.13390
    # fmpy's input format is accepted as it is
    again = simulate(s1, 30.0, 0.1, inputs=signals_of(table), outputs=OUT, slopes=False, start_values=host_only)
    np.testing.assert_array_equal(again["elbow.position.z"], held["elbow.position.z"])


def test_fmpys_slope_path_needs_exactly_nine_inputs(s1):
    table = np.array(list(zip(*FORCE)), dtype=[("time", float), ("elbow.force.z", float)])
    with pytest.raises(ValueError, match="same size"):
        simulate_fmu(s1, stop_time=1.0, output_interval=0.1, input=table, set_input_derivatives=True)


def test_slopes_make_the_input_coupling_second_order(beam_fmu):
    """A smooth tip force (1 N sin(2 pi 3 t)) on the default rod: against H = 1 ms, the error at the
    common communication points falls as H^2 with slopes (linear interpolation) and as H
    held (maxStep = 1 ms at every H: only the inputs differ). A piecewise-linear input with
    its corners on the grid is exact with slopes."""
    force = lambda t: np.sin(2 * np.pi * 3 * t)
    run = lambda H, slopes: simulate(beam_fmu, 0.4, H, inputs={"tip.force.z": force}, outputs=["tip.position.z"],
                                     slopes=slopes)["tip.position.z"]
    ref = run(1e-3, True)
    for slopes, order in ((True, 2.0), (False, 1.0)):
        e = [np.max(np.abs(run(H, slopes) - ref[::int(round(H / 1e-3))])) for H in (0.02, 0.01)]
        assert abs(np.log2(e[0] / e[1]) - order) < 0.3, (slopes, e)
    ramp = ([0.0, 0.2, 1.0], [0.0, 1.0, 1.0])
    exact = simulate(beam_fmu, 0.4, 1e-3, inputs={"tip.force.z": ramp}, outputs=["tip.position.z"])
    coarse = simulate(beam_fmu, 0.4, 0.04, inputs={"tip.force.z": ramp}, outputs=["tip.position.z"])
    # the same to the Newton error (2.8e-15 here, 1e-12 of the deflection): the runs' clocks, and so
    # their loads, differ in the last bits, and an iterate at the edge of the tolerance can pass
    # one iteration apart; held inputs are off by 6.7e-4
    np.testing.assert_allclose(coarse["tip.position.z"], exact["tip.position.z"][::40], rtol=0, atol=1e-13)


def test_names_are_checked_and_failures_say_why(beam_fmu):
    with pytest.raises(KeyError, match="lenght"):
        simulate(beam_fmu, 0.1, 0.01, start_values={"lenght": 2.0})
    with pytest.raises(ValueError, match="not Real inputs: length"):
        simulate(beam_fmu, 0.1, 0.01, inputs={"length": 2.0})
    with pytest.raises(SimulationError, match="fmi2ExitInitializationMode returned Error at t = 0: .*order = 7"):
        simulate(beam_fmu, 0.1, 0.01, start_values={"order": 7})


def test_the_docs_s1_snippet(s1, doc_block, monkeypatch, capsys):
    from quatbeam_fmu.artefacts import ROOT
    code = doc_block("docs/cosimulation.md", "<!-- docs-test: in tests/cosim/test_master.py (S1) -->")
    monkeypatch.chdir(ROOT)
    exec(compile(code.replace('"target/fmu/right-angle.fmu"', repr(str(s1))), "docs/cosimulation.md", "exec"), {})
    assert round(float(capsys.readouterr().out.split()[-1]), 4) == 6.1258
