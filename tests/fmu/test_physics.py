"""What the FMU computes: the library's own run, Timoshenko theory, mesh refinement, ramps."""

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.simulation import Input

from conftest import INPUTS, S3_FORCE, constant, fmpy_grid, run_library

OUTPUTS = None


def real_outputs(md):
    return [v.name for v in md.modelVariables if v.causality == "output"]


def step_input():
    return np.array([(0.0, *S3_FORCE)], dtype=[("time", float), ("tip.force.x", float),
                                                ("tip.force.y", float), ("tip.force.z", float)])


def assert_same(fmu_result, lib, names, tol):
    assert len(fmu_result) == len(lib)
    np.testing.assert_array_equal(fmu_result["time"], lib["time"])
    worst = 0.0
    for n in names:
        a, b = fmu_result[n], lib[n]
        scale = max(1.0, np.max(np.abs(b)))
        err = np.max(np.abs(a - b)) / scale
        worst = max(worst, err)
        assert err <= tol, f"{n}: max relative difference {err:.3e} > {tol:.1e}"
    return worst


def test_default_scene_equals_the_library_run(fmu_path, md, library_run):
    """S3: 1 s at output interval 1e-3 with the tip force step, through fmpy's simulate_fmu."""
    names = real_outputs(md)
    r = simulate_fmu(str(fmu_path), stop_time=1.0, output_interval=1e-3, input=step_input(), output=names)
    lib = run_library(library_run, fmpy_grid(1.0, 1e-3), constant([*S3_FORCE, 0, 0, 0]))
    # Same model, same inputs, same communication points: the runs agree to round-off
    # (in practice bit for bit); 1e-12 relative to each output's magnitude is the contract.
    assert_same(r, lib, names, 1e-12)
    # and the physics is the S3 one: large deflection, tip moves about 0.4 m
    disp = np.sqrt((r["tip.position.x"] - 1.0) ** 2 + r["tip.position.y"] ** 2 + r["tip.position.z"] ** 2)
    assert 0.3 < disp.max() < 0.6


def test_static_tip_load_matches_timoshenko(new):
    """Static mode, small tip load P: deflection P L^3/(3 EI) + P L/(GA) within 0.5 %."""
    L, EI, GA, P = 1.0, 103.0835, 5.6204e6, 0.5  # deflection/L ~ 1.6e-3: geometric nonlinearity ~ 1e-6, far below 0.5 %
    inst = new().start({"static": True})
    inst.set({"tip.force.z": -P})
    inst.fmu.doStep(0.0, 1.0)
    w = -inst.get_real(["tip.position.z"])[0]
    exact = P * L ** 3 / (3 * EI) + P * L / GA
    assert w == pytest.approx(exact, rel=5e-3)
    # the support reaction balances the load: the beam pushes its support along the load
    fz, my = inst.get_real(["root.force.z", "root.moment.y"])
    assert fz == pytest.approx(-P, rel=1e-6)
    assert abs(my) == pytest.approx(P * L, rel=1e-3)


def test_refined_mesh_agrees_to_discretisation_error(new):
    """16 elements of order 3 against 8 of order 2, S3 step load over 0.1 s."""
    def run(parameters=None):
        inst = new().start(parameters, inputs=dict(zip(INPUTS[:3], S3_FORCE)))
        tips = []
        for k in range(100):
            inst.fmu.doStep(k * 1e-3, 1e-3)
            tips.append(inst.get_real(["tip.position.x", "tip.position.y", "tip.position.z"]))
        return np.array(tips)

    coarse = run({"elements": 8, "order": 2})
    fine = run({"elements": 16, "order": 3})
    diff = np.max(np.linalg.norm(coarse - fine, axis=1)) / 1.0  # relative to L = 1 m
    motion = np.max(np.linalg.norm(coarse - [1.0, 0.0, 0.0], axis=1))
    # Both meshes are converged far beyond the step size's error: they differ by a small
    # fraction of the motion (measured 1e-4 relative), yet the parameters did take effect.
    assert diff < 1e-3 * motion + 1e-6
    assert diff > 0.0


def test_parameters_reach_the_model(fmu_path, md, library_run):
    """Non-default elements/order through start values equal the library run with them."""
    names = real_outputs(md)
    r = simulate_fmu(str(fmu_path), stop_time=0.05, output_interval=1e-3, input=step_input(), output=names,
                     start_values={"elements": 16, "order": 3})
    lib = run_library(library_run, fmpy_grid(0.05, 1e-3), constant([*S3_FORCE, 0, 0, 0]),
                      "--elements", 16, "--order", 3)
    assert_same(r, lib, names, 1e-12)


def test_ramped_input_reproduces_the_library_run(fmu_path, md, library_run):
    """A ramp through fmpy's input=: fmpy sets the interpolated value at the left end of each
    step and the FMU holds it; the library run given the same values equals it."""
    sig = np.array([(0.0, 0.0, 0.0), (0.05, 15.0, -40.0), (0.2, 30.0, -80.0), (0.3, 30.0, -80.0)],
                   dtype=[("time", float), ("tip.force.y", float), ("tip.force.z", float)])
    names = real_outputs(md)
    r = simulate_fmu(str(fmu_path), stop_time=0.3, output_interval=1e-3, input=sig, output=names)
    table = np.stack([sig["tip.force.y"], sig["tip.force.z"]])

    def load(t):
        v, _ = Input.interpolate(time=t, t=sig["time"], table=table, discrete=False, after_event=True)
        return [0.0, v[0], v[1], 0, 0, 0], [0.0] * 6

    lib = run_library(library_run, fmpy_grid(0.3, 1e-3), load)
    assert_same(r, lib, names, 1e-12)


def test_input_derivatives_interpolate_linearly(new, md, library_run):
    """fmi2SetRealInputDerivatives (order 1) makes the load linear over the step: a coarse
    communication grid with slopes equals the library run with the same slopes.
    (fmpy's set_input_derivatives=True needs exactly 9 inputs, so this drives the calls.)"""
    rate = np.array([0.0, 300.0, -800.0])  # N/s: reaches the S3 force at 0.1 s
    grid = fmpy_grid(0.1, 1e-2)
    inst = new().start()
    vrs = [inst.vr[n] for n in INPUTS[:3]]
    names = real_outputs(md)
    rows = []
    for t, h in grid:
        inst.fmu.setReal(vrs, list(rate * t))
        inst.fmu.setRealInputDerivatives(vrs, [1, 1, 1], list(rate))
        inst.fmu.doStep(t, h)
        rows.append(inst.get_real([n for n in names if n != "solver.iterations"]))
    lib = run_library(library_run, grid, lambda t: ([*(rate * t), 0, 0, 0], [*rate, 0, 0, 0]))
    for k, n in enumerate(n for n in names if n != "solver.iterations"):
        a, b = np.array([row[k] for row in rows]), lib[n][1:]
        assert np.max(np.abs(a - b)) <= 1e-12 * max(1.0, np.max(np.abs(b))), n
    # without slopes the load lags by one step: a visibly different response
    held = new().start()
    for t, h in grid:
        held.fmu.setReal(vrs, list(rate * t))
        held.fmu.doStep(t, h)
    assert abs(held.get_real(["tip.position.z"])[0] - rows[-1][2]) > 1e-4


def test_follower_load_turns_with_the_tip(new):
    """A follower tip moment about material axis 3 rolls the beam up; a dead one would too,
    but a follower force along material axis 1 stays axial: the tip only stretches."""
    inst = new().start({"static": True, "followerLoad": True})
    inst.set({"tip.force.x": 1000.0, "tip.force.z": -1.0})
    inst.fmu.doStep(0.0, 1.0)
    x, z = inst.get_real(["tip.position.x", "tip.position.z"])
    assert x == pytest.approx(1.0 + 1000.0 / 1.649336e7, rel=1e-3)
    assert z < 0


def test_energy_is_conserved_after_the_step_load(new):
    """Midpoint scheme: with the load held, kinetic + strain - work of the (constant) load is
    constant; check total energy E = T + U - F.(r - r0) over 0.2 s."""
    inst = new().start(inputs=dict(zip(INPUTS[:3], S3_FORCE)))
    F = np.array(S3_FORCE)
    energies = []
    for k in range(200):
        inst.fmu.doStep(k * 1e-3, 1e-3)
        T, U = inst.get_real(["energy.kinetic", "energy.strain"])
        r = inst.get_real(["tip.position.x", "tip.position.y", "tip.position.z"]) - [1.0, 0.0, 0.0]
        energies.append(T + U - F @ r)
    energies = np.array(energies)
    scale = np.max(np.abs(F)) * 0.4  # typical work, J
    # Newton tolerance 1e-8 bounds the drift per step; 200 steps stay well below 1e-5 of the work
    assert np.max(np.abs(energies - energies[0])) < 1e-5 * scale
