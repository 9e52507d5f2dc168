"""(a) Closed loop: the PD(+I) controller FMU holds the tip of the soft rod cantilever under
gravity at z = +5 cm. Stated: |z - 0.05| <= 1 mm from t = 2.0 s on at H = 1 ms (measured 1.63 s),
|z - 0.05| < 0.1 mm at t = 3 s; the response converges at first order in H (successive
differences, measured p = 1.08 and 1.13); the SSP system run by fmpy's SSP master settles too."""

import math

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from quatbeam_cosim import cosim

SET, TOL, T_SETTLE, STOP = 0.05, 1e-3, 2.0, 3.0
LOOP = cosim.Loop(maxStep=5e-4)


@pytest.fixture(scope="module")
def runs(beam_fmu, ctrl_fmu):
    return {H: cosim.closed_loop(beam_fmu, ctrl_fmu, H, STOP, LOOP) for H in (5e-4, 1e-3, 2e-3, 4e-3)}


def test_controller_fmu_is_valid_apart_from_pythonfmus_missing_initial_unknowns(ctrl_fmu):
    problems = [p for p in validate_fmu(str(ctrl_fmu)) if "InitialUnknowns" not in p]
    assert problems == []


def test_settles_at_the_set_point(runs):
    r = runs[1e-3]
    t_s = cosim.settling(r, SET, TOL)
    assert t_s <= T_SETTLE, f"settled (1 mm) only at {t_s} s"
    assert abs(r["y"][-1] - SET) < 1e-4
    # the gravity it holds: the force converges to the static value of linear theory,
    # 3 EI z / L^3 + 3/8 rhoA g L (tip force for the set point + the weight's tip equivalent)
    rod = LOOP.beam
    linear = 3 * rod["EI2"] * SET / rod["length"] ** 3 + 3 / 8 * rod["rhoA"] * 9.81 * rod["length"]
    assert r["u"][-1] == pytest.approx(linear, rel=0.01)


def test_pure_pd_leaves_the_static_offset_of_linear_theory(beam_fmu, ctrl_fmu):
    """Without the integral the loop settles where Kp (set - z) balances the beam: the offset
    (set - z) = (k_b set + W) / (k_b + Kp), k_b = 3 EI / L^3, W = 3/8 rhoA g L."""
    loop = cosim.Loop(gains={"Kp": 20.0, "Kd": 0.2, "Ki": 0.0})
    r = cosim.closed_loop(beam_fmu, ctrl_fmu, 2e-3, 3.0, loop)
    rod = loop.beam
    kb = 3 * rod["EI2"] / rod["length"] ** 3
    W = 3 / 8 * rod["rhoA"] * 9.81 * rod["length"]
    offset = (kb * SET + W) / (kb + loop.gains["Kp"])
    assert SET - r["y"][-1] == pytest.approx(offset, rel=0.02)


def test_converges_at_first_order_in_the_communication_step(runs):
    Hs = sorted(runs)
    d = [np.max(np.abs(runs[b]["y"] - runs[a]["y"][::2])) for a, b in zip(Hs[:-1], Hs[1:])]
    orders = np.log2(np.array(d[1:]) / np.array(d[:-1]))
    assert d[0] < 3e-4  # 1 ms vs 0.5 ms: 0.2 mm at most over the transient
    assert np.all(orders > 0.8) and orders[0] < 1.5, (d, orders)


def test_ssp_system_runs_in_fmpy_and_settles(beam_fmu, ctrl_fmu, runs, tmp_path):
    ssp = cosim.ssp_file(tmp_path / "closed_loop.ssp", beam_fmu, ctrl_fmu, LOOP, 5e-4)
    r = cosim.closed_loop_ssp(ssp, 1e-3, STOP)
    assert cosim.settling(r, SET, TOL) <= 2.5
    # Jacobi (one step more delay) against the Gauss-Seidel master: the same loop within O(H)
    ref = runs[5e-4]
    assert np.max(np.abs(r["y"] - np.interp(r["time"], ref["time"], ref["y"]))) < 2e-3


def test_too_large_a_step_destabilises_the_loop(beam_fmu, ctrl_fmu):
    r = cosim.closed_loop(beam_fmu, ctrl_fmu, 16e-3, 3.2, LOOP)
    assert math.isinf(cosim.settling(r, SET, TOL))


def test_the_docs_master_loop_reproduces_the_figures_run(beam_fmu, ctrl_fmu, doc_block, monkeypatch, capsys):
    """The snippet of docs/cosimulation.md, run as written (in the checkout: target/fmu, target/cosim),
    ends where closed_loop's H = 1 ms run of the figure and table ends, bit for bit: the set point."""
    from quatbeam_fmu.artefacts import ROOT
    code = doc_block("docs/cosimulation.md", "<!-- docs-test: in tests/cosim/test_closed_loop.py (the master loop) -->")
    monkeypatch.chdir(ROOT)
    exec(compile(code.replace('"target/fmu/quatbeam.fmu"', repr(str(beam_fmu))), "docs/cosimulation.md", "exec"), {})
    z = float(capsys.readouterr().out.split()[-1])
    figure = cosim.closed_loop(beam_fmu, ctrl_fmu, 1e-3, STOP, LOOP)
    assert z == figure["y"][-1]
    assert abs(z - SET) < 1e-4 and (z - SET) * 1e3 == pytest.approx(-0.052, abs=5e-4)   # the table's -0.052 mm


def test_the_docs_ssp_snippet_settles(beam_fmu, doc_block, monkeypatch, capsys):
    from quatbeam_fmu.artefacts import ROOT
    code = doc_block("docs/cosimulation.md", "<!-- docs-test: in tests/cosim/test_closed_loop.py (the SSP) -->")
    monkeypatch.chdir(ROOT)
    exec(compile(code.replace('"target/fmu/quatbeam.fmu"', repr(str(beam_fmu))), "docs/cosimulation.md", "exec"), {})
    assert abs(float(capsys.readouterr().out.split()[-1]) - SET) < 2e-3
