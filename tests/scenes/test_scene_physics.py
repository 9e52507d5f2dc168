"""What the scene FMUs compute: S1, S2 and S6 equal the library's own runs (examples/scene_run.rs,
models from quatbeam::scenes, no scene file) to 1e-12; S6 driven by hub inputs converges to the
exact prescribed motion at first order in the communication step, second with input slopes;
S5 reaches the converged tip positions; the tumbling rod starts in rigid motion."""

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.simulation import Input

from quatbeam_fmu.harness import Slave
from quatbeam_fmu.loads import s1_force, s1_inputs, s2_inputs, s6_hub, s6_inputs
from scene_helpers import drive, fmu_path, grid, library, library_exact_s6, nominal, scene_fmu

TOL = 1e-12
# the hosts below give each benchmark's history as inputs: the scenes' own schedules off
OFF = {"right-angle": {"elbow.schedule": 0.0}, "flying-spaghetti": {"endA.schedule": 0.0},
       "spin-up": {"hub.schedule": 0.0}, "bend-45": {"tip.schedule": 0.0}}


def assert_same(fmu_rows, names, lib, tol=TOL):
    """Every output equal to the library's within tol relative to its magnitude."""
    assert fmu_rows.shape[0] == len(lib)
    worst = 0.0
    for k, n in enumerate(names):
        a, b = fmu_rows[:, k], lib[n]
        err = np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(b)))
        worst = max(worst, err)
        assert err <= tol, f"{n}: max relative difference {err:.3e} > {tol:.0e}"
    return worst


def fmu_run(scene, steps, inputs, params=None):
    u = scene_fmu(scene)
    inst = Slave(u)
    first = {k: v for k, (v, _) in inputs(*steps[0]).items()}
    inst.start(parameters={**OFF[scene], **(params or {})}, inputs=first)
    names = inst.outputs()
    rows = drive(inst, steps, inputs, names)
    its = inst.fmu.getInteger([u.vr["solver.iterations"]])[0]
    inst.free()
    return rows, names, its


@pytest.mark.parametrize("scene,key,inputs,t_end,h,input_names", [
    ("right-angle", "s1", s1_inputs, 30.0, 0.1, ["elbow.force.x", "elbow.force.y", "elbow.force.z"]),
    ("flying-spaghetti", "s2", s2_inputs, 30.0, 0.1,
     ["endA.force.x", "endA.force.y", "endA.force.z", "endA.moment.x", "endA.moment.y", "endA.moment.z"]),
])
def test_fmu_equals_the_library_run(scene, key, inputs, t_end, h, input_names):
    """S1 and S2 to t = 30 with their published load histories (values and slopes set by the
    host at every communication point): every output agrees with the library to 1e-12."""
    steps = grid(t_end, h)
    rows, names, its = fmu_run(scene, steps, nominal(inputs, h))
    lib = library(key, steps, nominal(inputs, h), input_names)
    assert_same(rows, names, lib)
    assert its == lib["solver.iterations"][-1]


def test_s1_through_simulate_fmu_equals_the_library_run():
    """fmpy's simulate_fmu with the S1 force as an input table (held over each step, no
    slopes): the library given the same held values agrees to 1e-12, and the response is S1's
    (free end reaches about -9.7 near t = 16 at fine resolution; 5 elements per leg at h = 0.1
    are within 0.2)."""
    t = np.array([0.0, 1.0, 2.0, 30.0])
    sig = np.array(list(zip(t, [s1_force(x) for x in t])), dtype=[("time", float), ("elbow.force.z", float)])
    u = scene_fmu("right-angle")
    names = [n for n in u.names("output") if u.variables[n].type == "Real"]
    r = simulate_fmu(str(fmu_path("right-angle")), stop_time=30.0, output_interval=0.1, input=sig, output=names,
                     start_values=OFF["right-angle"])
    steps = grid(30.0, 0.1)

    def held(x, h):  # the value fmpy sets at the left end of each step
        v, _ = Input.interpolate(time=x, t=sig["time"], table=np.stack([sig["elbow.force.z"]]), discrete=False,
                                 after_event=True)
        return {"elbow.force.z": (float(v[0]), 0.0)}

    lib = library("s1", steps, held, ["elbow.force.z"])
    assert_same(np.stack([r[n] for n in names], axis=1), names, lib)
    uz = r["tip.position.z"]
    k = np.argmin(uz)
    assert abs(uz[k] + 9.7) < 0.3 and 14.5 < r["time"][k] < 17.5, (uz[k], r["time"][k])


def test_s2_energy_after_the_loads():
    """S2: the total energy once the loads are off is Zupan & Zupan's (about 875) and constant."""
    rows, names, _ = fmu_run("flying-spaghetti", grid(30.0, 0.1), nominal(s2_inputs, 0.1))
    e = rows[:, names.index("energy.total")]
    after = e[50:]
    assert abs(after[0] - 875.0) < 0.02 * 875.0
    assert np.max(np.abs(after - after[0])) <= 1e-8 * after[0]


def test_s6_fmu_equals_the_library_run_with_the_same_inputs():
    """The driven support's inputs reach the library's set_drive: bitwise-level agreement."""
    steps = grid(20.0, 0.02)
    inputs = s6_inputs(6.0)
    rows, names, _ = fmu_run("spin-up", steps, inputs)
    lib = library("s6", steps, inputs, [f"hub.{q}.{c}" for q in ("velocity", "angularVelocity") for c in "xyz"])
    assert_same(rows, names, lib)


def test_s6_spin_up_through_fmpy_stays_bounded():
    """w_s = 6 rad/s through simulate_fmu (hub rate as an input table): the tip lags the
    rotating chord during the spin-up, then oscillates about a small value; no growth."""
    t = np.linspace(0.0, 40.0, 2001)
    w = np.array([s6_hub(x, 6.0)[1] for x in t])
    sig = np.array(list(zip(t, w)), dtype=[("time", float), ("hub.angularVelocity.z", float)])
    r = simulate_fmu(str(fmu_path("spin-up")), stop_time=40.0, output_interval=0.02, input=sig, start_values=OFF["spin-up"],
                     output=["tip.relative.position.y", "tip.relative.position.x", "hub.orientation.w",
                             "hub.orientation.z", "tip.position.x", "tip.position.y", "hub.position.x",
                             "hub.position.y", "solver.quaternionNormError"])
    y, time = np.abs(r["tip.relative.position.y"]), r["time"]
    during, after1, after2 = (y[(time >= a) & (time < b)].max() for a, b in ((0, 15), (15, 27.5), (27.5, 40)))
    assert 1e-2 < during < 1.0  # bends, by under 10 % of L
    assert after1 < 0.05 and after2 <= 1.05 * after1, (during, after1, after2)
    assert np.max(r["solver.quaternionNormError"]) <= 1e-12
    # relative outputs are the global ones seen from the hub
    ang = 2 * np.arctan2(r["hub.orientation.z"], r["hub.orientation.w"])
    dx, dy = r["tip.position.x"] - r["hub.position.x"], r["tip.position.y"] - r["hub.position.y"]
    np.testing.assert_allclose(np.cos(ang) * dx + np.sin(ang) * dy, r["tip.relative.position.x"], atol=1e-9)
    np.testing.assert_allclose(-np.sin(ang) * dx + np.cos(ang) * dy, r["tip.relative.position.y"], atol=1e-9)


def test_s6_hub_inputs_converge_to_the_exact_motion():
    """The FMU driven by hub angular-velocity inputs theta'(t_k) at communication steps H
    against the library run with the exact hub angle at every internal step (h = 0.02, the
    scene's maxStep): the tip difference halves with H (first order) for held inputs and
    quarters (second order) when the host also gives the slopes theta''(t_k)."""
    T, h = 20.0, 0.02
    lib = library_exact_s6(h, T, 6.0)
    ref = np.stack([lib[f"tip.position.{c}"] for c in "xyz"], axis=1)
    names = [f"tip.position.{c}" for c in "xyz"]
    u = scene_fmu("spin-up")
    errors = {}
    for slopes in (False, True):
        errors[slopes] = []
        for H in (0.32, 0.16, 0.08):
            inst = Slave(u).start(parameters=OFF["spin-up"])
            rows = drive(inst, grid(T, H), s6_inputs(6.0, slopes), names)
            inst.free()
            m = int(round(H / h))
            errors[slopes].append(np.max(np.linalg.norm(rows - ref[::m], axis=1)))
    held, sloped = errors[False], errors[True]
    print("S6 tip difference for H = 0.32, 0.16, 0.08: held", held, "with slopes", sloped)
    for e in (held, sloped):
        assert all(np.isfinite(e))
    assert all(held[i] / held[i + 1] >= 1.8 for i in range(2)), held
    assert all(sloped[i] / sloped[i + 1] >= 3.5 for i in range(2)), sloped
    assert sloped[-1] < 0.01 * held[-1]


def test_s5_bend_reaches_the_converged_tips():
    """S5 static, tip force 300, 450, 600 in three fmi2DoSteps (5 load increments each): within
    0.05 of the mesh-converged values of docs/scenes.md S5."""
    u = scene_fmu("bend-45")
    inst = Slave(u).start(parameters=OFF["bend-45"])
    converged = {300: (22.244, 58.778, 40.193), 450: (18.508, 52.237, 48.504), 600: (15.684, 47.150, 53.476)}
    for k, (p, tip) in enumerate(converged.items()):
        inst.set({"tip.force.z": float(p)})
        inst.fmu.doStep(float(k), 1.0)
        got = inst.get_real([f"tip.position.{c}" for c in "xyz"])
        assert np.max(np.abs(got - tip)) <= 0.05, (p, got)
    fz = inst.get_real(["root.force.z"])[0]
    assert fz == pytest.approx(600.0, rel=1e-6)  # the beam pushes its support along the load
    inst.free()
    # the scene has no mass: dynamics is refused, naming the parameter
    inst = Slave(u)
    inst.set({"static": False})
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    assert inst.raw("ExitInitializationMode") == "Error"
    assert "parameter static = false is not allowed: the section has no mass data" in inst.last()
    inst.free()


def test_tumbling_starts_in_rigid_motion():
    """initial.* parameters give every node the rigid velocity v0 + w0 x (r - about)."""
    inst = Slave(scene_fmu("tumbling")).start()
    vb = inst.get_real([f"endB.velocity.{c}" for c in "xyz"])
    np.testing.assert_allclose(vb, np.cross([5.0, 0.0, 50.0], [0.5, 0.0, 0.0]), atol=1e-14)
    e = inst.get_real(["energy.kinetic", "energy.strain"])
    assert e[0] > 60 and e[1] == 0.0
    inst.free()
    inst = Slave(scene_fmu("tumbling")).start(parameters={"initial.angularVelocity.x": 0.0,
                                                          "initial.angularVelocity.z": 0.0})
    assert inst.get_real(["energy.kinetic"])[0] == 0.0
    inst.free()
