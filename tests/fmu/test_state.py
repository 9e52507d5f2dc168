"""FMU state, serialisation, several instances, reset: all bit for bit."""

import numpy as np

from conftest import INPUTS, S3_FORCE

FORCE = dict(zip(INPUTS[:3], S3_FORCE))


def steps(inst, t0, n, h=1e-3):
    out = []
    for k in range(n):
        inst.fmu.doStep(t0 + k * h, h)
        out.append(inst.get_real(inst.outputs()))
    return np.array(out)


def test_get_step_set_step_is_bit_identical(new):
    inst = new().start(inputs=FORCE)
    steps(inst, 0.0, 20)
    state = inst.fmu.getFMUstate()
    first = steps(inst, 0.02, 30)
    inst.fmu.setFMUstate(state)
    again = steps(inst, 0.02, 30)
    np.testing.assert_array_equal(first, again)
    inst.fmu.freeFMUstate(state)


def test_serialize_into_a_second_instance(new):
    a = new("a").start(inputs=FORCE)
    steps(a, 0.0, 20)
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    a.fmu.freeFMUstate(state)
    expected = steps(a, 0.02, 30)

    b = new("b")  # freshly instantiated, never initialised
    restored = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(restored)
    b.fmu.freeFMUstate(restored)
    np.testing.assert_array_equal(steps(b, 0.02, 30), expected)


def test_two_instances_stepped_alternately_equal_their_solo_runs(new):
    def solo(real):
        inst = new().start(real, inputs=FORCE)
        return steps(inst, 0.0, 40)

    ra, rb = {"length": 1.0}, {"length": 0.8, "EI2": 150.0, "EI3": 150.0}
    sa, sb = solo(ra), solo(rb)
    a, b = new("a").start(ra, inputs=FORCE), new("b").start(rb, inputs=FORCE)
    out_a, out_b = [], []
    for k in range(40):
        a.fmu.doStep(k * 1e-3, 1e-3)
        b.fmu.doStep(k * 1e-3, 1e-3)
        out_a.append(a.get_real(a.outputs()))
        out_b.append(b.get_real(b.outputs()))
    np.testing.assert_array_equal(np.array(out_a), sa)
    np.testing.assert_array_equal(np.array(out_b), sb)
    assert not np.array_equal(sa, sb)


def test_reset_then_rerun_is_bit_identical(new):
    inst = new()
    inst.start({"elements": 8}, inputs=FORCE)
    first = steps(inst, 0.0, 30)
    inst.fmu.terminate()
    inst.fmu.reset()
    # reset restores every start value: elements is back to 4, so set the same as before
    inst.start({"elements": 8}, inputs=FORCE)
    np.testing.assert_array_equal(steps(inst, 0.0, 30), first)
    inst.fmu.reset()
    inst.start(inputs=FORCE)
    assert inst.fmu.getInteger([inst.vr["elements"]]) == [4]


def test_outputs_are_valid_right_after_initialisation(new):
    inst = new().start(inputs=FORCE)
    x, y, z, w = inst.get_real(["tip.position.x", "tip.position.y", "tip.position.z", "tip.orientation.w"])
    assert (x, y, z, w) == (1.0, 0.0, 0.0, 1.0)
    ax, ay, az = inst.get_real(["tip.acceleration.x", "tip.acceleration.y", "tip.acceleration.z"])
    assert ay > 0 and az < 0 and abs(ax) < 1e-6 * abs(az)  # consistent initial acceleration
    assert inst.fmu.getInteger([inst.vr["solver.iterations"]]) == [0]


def test_declared_initial_dependencies_hold(new):
    """InitialUnknowns: only the tip acceleration depends on the inputs at t0."""
    base, loaded = new().start(), new().start(inputs=FORCE)
    for name in base.outputs():
        if base.get_real([name])[0] != loaded.get_real([name])[0]:
            assert name.startswith("tip.acceleration."), name
    assert np.all(base.get_real(["tip.acceleration.y", "tip.acceleration.z"]) != loaded.get_real(["tip.acceleration.y", "tip.acceleration.z"]))


def test_tunable_max_step_changes_between_steps(new):
    inst = new().start(inputs=FORCE)
    inst.fmu.doStep(0.0, 1e-3)
    one = inst.fmu.getInteger([inst.vr["solver.iterations"]])[0]
    inst.set({"maxStep": 2.5e-4})
    inst.fmu.doStep(1e-3, 1e-3)
    four = inst.fmu.getInteger([inst.vr["solver.iterations"]])[0]
    assert four > one  # four internal steps instead of one


def test_final_tiny_step_is_taken(new):
    """OMSimulator closes with a step of about 1e-13 s."""
    inst = new().start(inputs=FORCE, stop=0.01 + 1e-13)
    steps(inst, 0.0, 10)
    before = inst.get_real(inst.outputs())
    inst.fmu.doStep(0.01, 1e-13)
    after = inst.get_real(inst.outputs())
    assert np.all(np.isfinite(after))
    np.testing.assert_allclose(after, before, rtol=1e-6, atol=1e-9)
    assert inst.fmu.getReal([inst.vr["time"]])[0] == 0.01 + 1e-13
