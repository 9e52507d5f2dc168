"""The benchmark scene FMUs reproduce their published behaviour out of the box: `simulate_fmu`
with no input and the scene's default experiment (what `fmpy simulate target/fmu/<scene>.fmu`
does) gives S1's free-end minimum and elbow maximum, S2's energy, S5's tips at the three loads
and S6's bounded lag (values of docs/scenes.md). The scenes' <schedule>s equal a host giving
the same histories as inputs with slopes (schedule switched off) to 1e-12, and inputs add on
top of a schedule."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from quatbeam_fmu.harness import Slave
from quatbeam_fmu.loads import s1_inputs, s2_inputs, s6_hub
from scene_helpers import drive, fmu_path, grid, library_exact_s6, nominal, scene_fmu


def run(scene, output, **kw):
    """fmpy's simulate_fmu as `fmpy simulate` runs it: no input, the default experiment."""
    return simulate_fmu(str(fmu_path(scene)), output=output, **kw)


def extremum(t, u, lo, hi, largest):
    m = (t >= lo) & (t <= hi)
    k = np.argmax(u[m]) if largest else np.argmin(u[m])
    return u[m][k], t[m][k]


def test_s1_right_angle_out_of_box():
    """docs/scenes.md S1: free end -9.727 at t = 15.87, elbow 6.113 at t = 25.25 (cross-checked
    fine references); the scene's mesh and step (5 order-2 elements per leg, h = 0.1) give
    -9.714 at 15.9 and 6.126 at 25.3, the values tests/dynamics.rs measures with the library."""
    r = run("right-angle", ["tip.position.z", "elbow.position.z"])
    t = r["time"]
    assert t[-1] == pytest.approx(30.0) and t[1] - t[0] == pytest.approx(0.1)
    umin, tmin = extremum(t, r["tip.position.z"], 10.0, 20.0, False)
    umax, tmax = extremum(t, r["elbow.position.z"], 20.0, 30.0, True)
    print(f"S1 out of the box: free end {umin:.4f} at {tmin:.2f}, elbow {umax:.4f} at {tmax:.2f}")
    assert abs(umin + 9.727) < 0.02 and abs(tmin - 15.87) < 0.1, (umin, tmin)
    assert abs(umax - 6.113) < 0.02 and abs(tmax - 25.25) < 0.1, (umax, tmax)
    assert abs(umin + 9.714) < 5e-4 and abs(umax - 6.126) < 5e-4


def test_s2_flying_spaghetti_out_of_box():
    """docs/scenes.md S2: total energy about 875 once the loads are off (t >= 5; 876.4 with the
    published mesh and step), constant to the Newton tolerance up to t = 30."""
    r = run("flying-spaghetti", ["energy.total"])
    t, e = r["time"], r["energy.total"]
    assert t[-1] == pytest.approx(30.0)
    after = e[t >= 5.0 - 1e-9]
    print(f"S2 out of the box: energy {after[0]:.4f}, relative spread {np.ptp(after) / after[0]:.2e}")
    assert abs(after[0] - 875.0) < 0.005 * 875.0
    assert abs(after[0] - 876.4) < 0.05
    assert np.ptp(after) <= 1e-8 * after[0]
    assert e[0] == 0.0 and e[t <= 5.0].max() > 800.0  # the loads did the work


def test_s5_bend_out_of_box():
    """docs/scenes.md S5: loads 300, 450, 600 at t = 1, 2, 3; tips within 0.05 of the
    mesh-converged values and within 0.3 of Simo & Vu-Quoc 1986 at 300 and 450."""
    r = run("bend-45", [f"tip.position.{c}" for c in "xyz"])
    tips = np.stack([r[f"tip.position.{c}"] for c in "xyz"], axis=1)
    assert list(r["time"]) == [0.0, 1.0, 2.0, 3.0]
    converged = [(22.244, 58.778, 40.193), (18.508, 52.237, 48.504), (15.684, 47.150, 53.476)]
    simo = [(22.33, 58.84, 40.08), (18.62, 52.32, 48.39)]
    print("S5 out of the box: tips", tips[1:])
    np.testing.assert_allclose(tips[0], (29.289, 70.711, 0.0), atol=1e-3)
    assert np.max(np.abs(tips[1:] - converged)) <= 0.05
    assert np.max(np.abs(tips[1:3] - simo)) <= 0.3


def test_s6_spin_up_out_of_box():
    """docs/scenes.md S6: the tip lags the rotating chord during the spin-up (t <= 15), then
    oscillates about a small value without growth; the hub turns by the prescribed angle
    theta(t) and the run equals the library driven by the exact hub motion (examples/scene_run
    s6-exact, same h) to 2e-3 of L = 10."""
    r = run("spin-up", ["tip.relative.position.y"] + [f"tip.position.{c}" for c in "xyz"]
            + ["hub.orientation.w", "hub.orientation.z"])
    t, y = r["time"], np.abs(r["tip.relative.position.y"])
    assert t[-1] == pytest.approx(30.0)
    during, after1, after2 = (y[(t >= a) & (t < b)].max() for a, b in ((0, 15), (15, 22.5), (22.5, 30.01)))
    print(f"S6 out of the box: lag during the spin-up {during:.4f}, after {after1:.5f}, {after2:.5f}")
    assert 1e-2 < during < 1.0
    assert after1 < 0.05 and after2 <= 1.05 * after1
    angle = 2 * np.arctan2(r["hub.orientation.z"], r["hub.orientation.w"])
    ts, ws = 15.0, 6.0
    theta = np.where(t <= ts, ws / ts * (t * t / 2 + (ts / (2 * np.pi)) ** 2 * (np.cos(2 * np.pi * t / ts) - 1)),
                     ws * (t - ts / 2))
    wrapped = np.angle(np.exp(1j * (angle - theta)))
    assert np.max(np.abs(wrapped)) < 1e-4, np.max(np.abs(wrapped))
    lib = library_exact_s6(0.02, 30.0, ws)
    tip = np.stack([r[f"tip.position.{c}"] for c in "xyz"], axis=1)
    # fmpy doubles the output interval until at most 1000 points: 0.04 here, two internal steps
    rows = np.rint(t / 0.02).astype(int)
    np.testing.assert_allclose(lib["time"][rows], t, atol=1e-9)
    ref = np.stack([lib[f"tip.position.{c}"][rows] for c in "xyz"], axis=1)
    diff = np.max(np.linalg.norm(tip - ref, axis=1))
    print(f"S6 out of the box against the exact hub motion: {diff:.3e}")
    assert diff < 2e-3


def secant_hub(t, h):
    """S6's hub rate at t with the secant slope over [t, t + h]."""
    w0, w1 = s6_hub(t, 6.0)[1], s6_hub(t + h, 6.0)[1]
    return {"hub.angularVelocity.z": (w0, (w1 - w0) / h)}


@pytest.mark.parametrize("scene,off,inputs,h,stop", [
    ("right-angle", {"elbow.schedule": 0.0}, nominal(s1_inputs, 0.1), 0.1, 5.0),
    ("flying-spaghetti", {"endA.schedule": 0.0}, nominal(s2_inputs, 0.1), 0.1, 8.0),
    ("spin-up", {"hub.schedule": 0.0}, lambda t, h: secant_hub(t, h), 0.02, 4.0),
])
def test_a_schedule_equals_the_host_inputs_it_replaces(scene, off, inputs, h, stop):
    """The schedule evaluated by the core at every internal step equals a host that switches it
    off and gives the same history as inputs with secant slopes (breakpoints on the step grid):
    every output to 1e-11 of its quantity's magnitude (rates and reactions 1e-9)."""
    u = scene_fmu(scene)
    steps = grid(stop, h)
    a = Slave(u, "scheduled").start()
    names = a.outputs()
    scheduled = drive(a, steps, None, names)
    a.free()
    b = Slave(u, "hosted").start(parameters=off, inputs={k: v for k, (v, _) in inputs(*steps[0]).items()})
    hosted = drive(b, steps, inputs, names)
    b.free()
    quantity = [n.rsplit(".", 1)[0] for n in names]
    for k, n in enumerate(names):
        same = [j for j, q in enumerate(quantity) if q == quantity[k]]
        scale = max(1.0, np.max(np.abs(hosted[:, same])))
        err = np.max(np.abs(scheduled[:, k] - hosted[:, k])) / scale
        # positions, orientations, energies to 1e-11; rates and reactions to 1e-9: the
        # histories differ by round-off (different formulas), amplified by the axial stiffness
        # (measured: positions 8.5e-15, S6 hub force 3.7e-10), and where that round-off makes one
        # of the two take one Newton iteration more in a step they part by the step's Newton
        # error: S6's steps of 0.02 s inherit the factorisation since docs/theory.md (6.5h), and
        # an inherited step stops at 1e-4 of the tolerance 1e-8 (measured: positions 5.1e-13,
        # orientations 9.0e-13, energies 4.5e-12; 1e-12 was the bound before)
        tol = 1e-11 if quantity[k].split(".")[-1] in ("position", "orientation", "energy") else 1e-9
        assert err <= tol, f"{scene} {n}: {err:.3e}"
    assert np.max(np.abs(scheduled[-1])) > 0.0


def test_inputs_add_to_a_schedule():
    """S5 with its schedule (300 at t = 1) and a tip force input of 150 reaches the tip of 450
    given by the input alone (schedule off), and a schedule scale of 1.5 gives 450 alone."""
    u = scene_fmu("bend-45")
    names = [f"tip.position.{c}" for c in "xyz"]

    def tip(params, fz):
        inst = Slave(u).start(parameters=params)
        inst.set({"tip.force.z": fz})
        inst.fmu.doStep(0.0, 1.0)
        out = inst.get_real(names)
        inst.free()
        return out

    both = tip({}, 150.0)
    alone = tip({"tip.schedule": 0.0}, 450.0)
    scaled = tip({"tip.schedule": 1.5}, 0.0)
    np.testing.assert_allclose(both, alone, rtol=0, atol=1e-9)
    np.testing.assert_allclose(scaled, alone, rtol=0, atol=1e-9)
    np.testing.assert_allclose(alone, (18.508, 52.237, 48.504), atol=0.05)
