"""Every misuse a host can commit: the status, the logged message naming the culprit, and that
the instance (or a fresh one) still works afterwards."""

import ctypes
import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import INPUTS, S3_FORCE

FORCE = dict(zip(INPUTS[:3], S3_FORCE))
D = ctypes.c_double


def vrs(*refs):
    return (ctypes.c_uint * len(refs))(*refs)


def reals(*xs):
    return (ctypes.c_double * len(xs))(*xs)


def works(inst, t=None):
    """The instance still steps and gives finite outputs."""
    t = inst.fmu.getReal([inst.vr["time"]])[0] if t is None else t
    assert inst.raw("DoStep", D(t), D(1e-3), 1) == "OK", inst.log[-1:]
    assert np.all(np.isfinite(inst.get_real(inst.outputs())))


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_refused_and_nothing_changes(new, bad):
    inst = new().start(inputs=FORCE)
    vr = inst.vr
    st = inst.raw("SetReal", vrs(vr["tip.force.x"], vr["tip.force.y"]), 2, reals(1.0, bad))
    assert st == "Error"
    assert f"tip.force.y (vr {vr['tip.force.y']}) = {bad}".replace("nan", "NaN").lower() in inst.last().lower()
    assert "nothing was set" in inst.last()
    # atomic: the valid first value was not applied either
    assert inst.get_real(["tip.force.x", "tip.force.y"]).tolist() == [0.0, 30.0]
    works(inst, 0.0)


@pytest.mark.parametrize("name,value,expect", [
    ("length", 0.0, "parameter length = 0 is not allowed: it must be finite and > 0"),
    ("length", -1.0, "parameter length = -1 is not allowed"),
    ("EA", -5.0, "parameter EA = -5 is not allowed"),
    ("GJ", 0.0, "parameter GJ = 0 is not allowed"),
    ("EI3", -1e-3, "parameter EI3 = -0.001 is not allowed"),
    ("rhoA", 0.0, "parameter rhoA = 0 is not allowed"),
    ("rhoJ2", -1.0, "parameter rhoJ2 = -1 is not allowed"),
    ("damping", -0.1, "parameter damping = -0.1 is not allowed: it must be finite and >= 0"),
    ("maxStep", 0.0, "parameter maxStep = 0 is not allowed"),
    ("maxStep", 1e-12, "parameter maxStep = 0.000000000001 is not allowed: it must be at least 1e-9"),
    ("maxStep", 1e-301, "parameter maxStep = 1e-301 is not allowed: it must be at least 1e-9"),
    ("tolerance", -1.0, "parameter tolerance = -1 is not allowed: it must be from 1e-14 to 0.1"),
    ("tolerance", 1.0, "parameter tolerance = 1 is not allowed"),
    ("tolerance", 2.0, "parameter tolerance = 2 is not allowed"),
    ("tolerance", 5e-324, "parameter tolerance = 5e-324 is not allowed: it must be from 1e-14 to 0.1"),
    ("axis.x", 0.0, "axis = (0, 0, 0) are not allowed"),
])
def test_bad_real_parameter_is_refused_at_initialisation(new, name, value, expect):
    inst = new()
    if name == "axis.x":
        inst.set({"axis.x": 0.0, "axis.y": 0.0, "axis.z": 0.0})
    else:
        inst.set({name: value})
    inst.fmu.enterInitializationMode()
    assert inst.raw("ExitInitializationMode") == "Error"
    assert inst.last().startswith("fmi2ExitInitializationMode: ") and expect in inst.last(), inst.last()
    # still in initialisation mode: fix the value and go on
    inst.set({name: 1.0} if name != "axis.x" else {"axis.x": 1.0})
    if name in ("damping",):
        inst.set({name: 0.0})
    if name == "maxStep":
        inst.set({name: 1e-3})
    if name == "tolerance":
        inst.set({name: 1e-8})
    inst.fmu.exitInitializationMode()
    works(inst, 0.0)


@pytest.mark.parametrize("name,value,expect", [
    ("elements", 0, "parameter elements = 0 is not allowed: it must be from 1 to 10000"),
    ("elements", -3, "parameter elements = -3 is not allowed"),
    ("order", 0, "parameter order = 0 is not allowed: it must be from 1 to 6"),
    ("order", 7, "parameter order = 7 is not allowed: it must be from 1 to 6"),
    ("scheme", 2, "parameter scheme = 2 is not allowed: it must be from 0 to 1"),
    ("maxIterations", 0, "parameter maxIterations = 0 is not allowed"),
    ("maxIterations", 5000, "parameter maxIterations = 5000 is not allowed: it must be from 1 to 1000"),
])
def test_bad_integer_parameter_is_refused_at_initialisation(new, name, value, expect):
    inst = new()
    inst.set({name: value})
    inst.fmu.enterInitializationMode()
    assert inst.raw("ExitInitializationMode") == "Error"
    assert expect in inst.last(), inst.last()
    inst.fmu.reset()
    inst.start()
    works(inst, 0.0)


def test_a_model_beyond_the_memory_budget_is_refused_with_its_estimate(new):
    """10,000 elements of order 6 (782 MiB resident when built) are refused at
    fmi2ExitInitializationMode, before anything large is allocated; order 2 is fine."""
    inst = new()
    inst.set({"elements": 10000, "order": 6})
    inst.fmu.enterInitializationMode()
    assert inst.raw("ExitInitializationMode") == "Error"
    assert ("the model is too large: 1 segment with 10000 elements of order 6 in all (6 points each) make 60001 nodes"
            " and 60000 integration points, which need about 1.3 GiB; the limit is 512 MiB") in inst.last(), inst.last()
    inst.set({"order": 2})
    inst.fmu.exitInitializationMode()
    works(inst, 0.0)


def test_a_step_of_too_many_internal_steps_is_refused_and_nothing_changes(new):
    """maxStep = 1e-9 s (the floor) and a 1 ms step: a million internal steps, refused at once
    with fmi2Error; the state is unchanged, and a larger maxStep (tunable) continues."""
    inst = new().start(parameters={"maxStep": 1e-9}, inputs=FORCE)
    before = inst.get_real(inst.outputs())
    assert inst.raw("DoStep", D(0.0), D(1e-3), 1) == "Error"
    assert inst.last() == ("fmi2DoStep: the step from t = 0 of 0.001 s would take 1000000 internal steps of maxStep ="
                           " 0.000000001 s; the limit is 100000 per step: raise maxStep to at least 1e-8 s or take"
                           " shorter communication steps (nothing was done)"), inst.last()
    np.testing.assert_array_equal(inst.get_real(inst.outputs()), before)
    inst.set({"maxStep": 1e-4})
    works(inst, 0.0)


def test_a_max_step_far_above_the_step_is_the_step(new):
    """maxStep 1e6 and 1e9 times the communication step: every step is taken (the tip moves,
    Newton iterates), the same as with maxStep = the step (at 1e9 times the beam froze)."""
    runs = []
    for max_step in (1e-3, 1e3, 1e6):
        inst = new().start(parameters={"maxStep": max_step}, inputs=FORCE)
        for k in range(5):
            inst.fmu.doStep(k * 1e-3, 1e-3)
            assert inst.fmu.getInteger([inst.vr["solver.iterations"]])[0] > 0, max_step
        runs.append(inst.get_real(["tip.position.z"])[0])
    assert runs[0] < -1e-6 and runs[1] == runs[0] and runs[2] == runs[0], runs


def test_massless_beam_is_fine_in_static_mode_only(new):
    inst = new()
    inst.set({"rhoA": 0.0, "rhoJ1": 0.0, "rhoJ2": 0.0, "rhoJ3": 0.0, "static": True})
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    inst.fmu.exitInitializationMode()
    works(inst, 0.0)


def test_non_finite_parameter_is_refused_when_set(new):
    inst = new()
    assert inst.raw("SetReal", vrs(inst.vr["EA"]), 1, reals(math.nan)) == "Error"
    assert "EA (vr 110) = NaN refused" in inst.last()
    inst.start()
    assert inst.get_real(["EA"])[0] == 1.649336e7
    works(inst, 0.0)


def test_unknown_value_references(new):
    inst = new().start()
    assert inst.raw("SetReal", vrs(999), 1, reals(1.0)) == "Error"
    assert inst.last() == "fmi2SetReal: unknown value reference 999: no Real variable has it"
    out = reals(0.0)
    assert inst.raw("GetReal", vrs(150), 1, out) == "Error"  # 150 is an Integer
    assert "unknown value reference 150: no Real variable has it" in inst.last()
    ints = (ctypes.c_int * 1)()
    assert inst.raw("GetInteger", vrs(100), 1, ints) == "Error"
    assert inst.raw("GetString", vrs(0), 1, (ctypes.c_char_p * 1)()) == "Error"
    works(inst, 0.0)


def test_null_pointers(new):
    inst = new().start()
    assert inst.raw("GetReal", None, 0, None) == "OK"  # nvr == 0: NULL arrays are legal
    assert inst.raw("SetReal", None, 0, None) == "OK"
    assert inst.raw("GetReal", None, 1, reals(0.0)) == "Error"
    assert inst.last() == "fmi2GetReal: argument vr is NULL"
    assert inst.raw("GetReal", vrs(300), 1, None) == "Error"
    assert inst.last() == "fmi2GetReal: argument value is NULL"
    assert inst.raw("SetReal", vrs(200), 1, None) == "Error"
    assert inst.raw("GetFMUstate", None) == "Error"
    assert inst.last() == "fmi2GetFMUstate: argument FMUstate is NULL"
    assert inst.raw("SetFMUstate", None) == "Error"
    assert inst.raw("GetBooleanStatus", 3, None) == "Error"
    assert inst.raw("SerializedFMUstateSize", None, None) == "Error"
    assert inst.raw("DeSerializeFMUstate", None, 10, None) == "Error"
    # a NULL component answers fmi2Error without touching anything
    assert inst.fmu._functions["fmi2DoStep"](None, D(0.0), D(1e-3), 1) == 3
    works(inst, 0.0)


def test_calls_out_of_order(new):
    inst = new()
    assert inst.raw("DoStep", D(0.0), D(1e-3), 1) == "Error"
    assert inst.last() == "fmi2DoStep: Illegal call sequence."
    assert inst.raw("GetReal", vrs(300), 1, reals(0.0)) == "Error"
    assert inst.last() == "fmi2GetReal: Illegal call sequence."
    assert inst.raw("ExitInitializationMode") == "Error"
    assert inst.last() == "fmi2ExitInitializationMode: Illegal call sequence."
    assert inst.raw("Terminate") == "Error"
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    assert inst.raw("SetupExperiment", 0, D(0), D(0), 0, D(0)) == "Error"
    assert inst.raw("EnterInitializationMode") == "Error"
    assert inst.raw("DoStep", D(0.0), D(1e-3), 1) == "Error"
    inst.fmu.exitInitializationMode()
    assert inst.raw("CancelStep") == "Error"
    assert inst.last() == "fmi2CancelStep: Illegal call sequence."
    works(inst, 0.0)
    inst.fmu.terminate()
    assert inst.raw("DoStep", D(1e-3), D(1e-3), 1) == "Error"
    assert inst.raw("SetReal", vrs(200), 1, reals(1.0)) == "Error"
    assert inst.get_real(["tip.position.x"])[0] > 0  # final values stay readable
    inst.fmu.reset()
    inst.start()
    works(inst, 0.0)


def test_fixed_parameters_and_outputs_cannot_be_set_while_stepping(new):
    inst = new().start()
    assert inst.raw("SetReal", vrs(inst.vr["EA"]), 1, reals(1e7)) == "Error"
    assert "cannot set EA (vr 110): it is a fixed parameter" in inst.last()
    assert inst.raw("SetReal", vrs(inst.vr["tip.position.x"]), 1, reals(1.0)) == "Error"
    assert "cannot set tip.position.x (vr 300): it is an output" in inst.last()
    assert inst.raw("SetReal", vrs(inst.vr["time"]), 1, reals(1.0)) == "Error"
    assert inst.raw("SetReal", vrs(inst.vr["maxStep"]), 1, reals(-1.0)) == "Error"
    assert "parameter maxStep = -1 is not allowed" in inst.last()
    assert inst.get_real(["maxStep"])[0] == 1e-3
    works(inst, 0.0)


def test_do_step_arguments(new):
    inst = new().start(stop=0.01)
    assert inst.raw("DoStep", D(0.5), D(1e-3), 1) == "Error"
    assert inst.last().startswith("fmi2DoStep: expected currentCommunicationPoint = 0.00000000000000000 but was 0.5")
    for h in (0.0, -1e-3, math.nan, math.inf):
        assert inst.raw("DoStep", D(0.0), D(h), 1) == "Error"
        assert "communicationStepSize" in inst.last() and "must be finite and > 0" in inst.last()
    assert inst.raw("DoStep", D(0.0), D(0.02), 1) == "Error"
    assert "is past stopTime = 0.01" in inst.last()
    works(inst, 0.0)
    works(inst, 1e-3 * (1 + 1e-14))  # a host's round-off is accepted


def test_failed_step_discards_and_rolls_back(new):
    inst = new().start(inputs=FORCE)
    for k in range(3):
        inst.fmu.doStep(k * 1e-3, 1e-3)
    good = inst.fmu.getFMUstate()
    before = inst.get_real(inst.outputs())
    inst.set({"tip.force.z": -1e14})
    assert inst.raw("DoStep", D(3e-3), D(1e-3), 1) == "Discard"
    status, category, message = inst.log[-1]
    assert (status, category) == ("Discard", "logStatusDiscard")
    # the last failure of the halvings: Newton's iterates diverge, or their tangent turns singular
    assert "the step from t = 0.003 to t = 0.004 failed" in message
    assert "Newton did not converge" in message or "tangent matrix is singular" in message, message
    terminated = ctypes.c_int()
    assert inst.raw("GetBooleanStatus", 3, ctypes.byref(terminated)) == "OK" and terminated.value == 1
    last = ctypes.c_double()
    assert inst.raw("GetRealStatus", 2, ctypes.byref(last)) == "OK" and last.value == 0.003
    np.testing.assert_array_equal(inst.get_real(inst.outputs()), before)  # state of the last good time
    assert inst.raw("DoStep", D(3e-3), D(1e-3), 1) == "Error"  # StepFailed: no more steps
    inst.set({"tip.force.z": -80.0})  # hosts may keep setting inputs after a discard
    inst.fmu.setFMUstate(good)
    works(inst, 3e-3)
    inst.fmu.freeFMUstate(good)


def test_simulate_fmu_stops_cleanly_on_discard(fmu_path):
    sig = np.array([(0.0, -80.0), (0.005, -80.0), (0.005, -1e14), (0.02, -1e14)],
                   dtype=[("time", float), ("tip.force.z", float)])
    r = simulate_fmu(str(fmu_path), stop_time=0.02, output_interval=1e-3, input=sig, output=["tip.position.z"])
    assert r["time"][-1] == pytest.approx(0.005)  # fmpy read fmi2Terminated and stopped


def test_corrupted_or_truncated_state_is_refused(new):
    inst = new().start(inputs=FORCE)
    inst.fmu.doStep(0.0, 1e-3)
    state = inst.fmu.getFMUstate()
    blob = bytearray(inst.fmu.serializeFMUstate(state))
    expected = None
    cases = {
        "truncated": bytes(blob[:-9]),
        "header only": bytes(blob[:20]),
        "empty-ish": bytes(blob[:3]),
        "flipped byte": bytes(blob[:200] + bytes([blob[200] ^ 0x40]) + blob[201:]),
        "wrong magic": b"XXXXXXXX" + bytes(blob[8:]),
        "appended": bytes(blob) + b"\0",
    }
    for what, data in cases.items():
        buf = ctypes.create_string_buffer(data, len(data))
        out = ctypes.c_void_p()
        assert inst.raw("DeSerializeFMUstate", buf, len(data), ctypes.byref(out)) == "Error", what
        assert out.value is None, what
        assert inst.last().startswith("fmi2DeSerializeFMUstate: the serialized state"), what
    msgs = " | ".join(inst.messages("Error"))
    for word in ("truncated", "checksum mismatch", "wrong magic", "length mismatch"):
        assert word in msgs, word
    # the instance is unchanged: it continues exactly like a copy restored from the state
    inst.fmu.doStep(1e-3, 1e-3)
    expected = inst.get_real(inst.outputs())
    inst.fmu.setFMUstate(state)
    inst.fmu.doStep(1e-3, 1e-3)
    np.testing.assert_array_equal(inst.get_real(inst.outputs()), expected)
    small = ctypes.create_string_buffer(10)
    assert inst.raw("SerializeFMUstate", state, small, 10) == "Error"
    assert "is too small" in inst.last()
    inst.fmu.freeFMUstate(state)


def test_wrong_guid_is_refused(new):
    bad = new(instantiate=False, guid="{00000000-0000-0000-0000-000000000000}")
    with pytest.raises(Exception):
        bad.instantiate()
    assert bad.log and bad.log[-1][0] == "Error"
    assert "fmuGUID {00000000-0000-0000-0000-000000000000} does not match" in bad.last()
    good = new().start()
    works(good, 0.0)


def test_unsupported_functions_say_so(new):
    inst = new().start()
    assert inst.raw("GetDirectionalDerivative", vrs(300), 1, vrs(200), 1, reals(1.0), reals(0.0)) == "Error"
    assert "providesDirectionalDerivative" in inst.last()
    assert inst.raw("GetRealOutputDerivatives", vrs(300), 1, (ctypes.c_int * 1)(1), reals(0.0)) == "Error"
    assert "maxOutputDerivativeOrder" in inst.last()
    assert inst.raw("SetRealInputDerivatives", vrs(200), 1, (ctypes.c_int * 1)(2), reals(1.0)) == "Error"
    assert "derivative order 2 is not supported" in inst.last()
    assert inst.raw("SetRealInputDerivatives", vrs(300), 1, (ctypes.c_int * 1)(1), reals(1.0)) == "Error"
    assert "is not an input" in inst.last()
    st = ctypes.c_int()
    assert inst.raw("GetStatus", 0, ctypes.byref(st)) == "Error"
    assert inst.raw("GetIntegerStatus", 0, ctypes.byref(st)) == "Error"
    assert inst.raw("GetRealStatus", 3, ctypes.byref(ctypes.c_double())) == "Error"
    works(inst, 0.0)


def test_logging_categories_and_percent_signs(new):
    inst = new(name="beam %s %n %%")
    assert inst.raw("SetDebugLogging", 1, 1, (ctypes.c_char_p * 1)(b"noSuchCategory")) == "Error"
    assert "unknown log category \"noSuchCategory\"" in inst.last()
    assert inst.raw("SetDebugLogging", 1, 1, (ctypes.c_char_p * 1)(b"logSolver")) == "OK"
    inst.start(inputs=FORCE)
    inst.fmu.doStep(0.0, 1e-3)
    assert inst.log[-1][1] == "logSolver" and "Newton iterations" in inst.log[-1][2]
    assert not any(c == "logCalls" for _, c, _ in inst.log)
    assert inst.raw("SetReal", vrs(999), 1, reals(1.0)) == "Error"  # message with the odd name
    inst.fmu.setDebugLogging(True, [])
    inst.set({"tip.force.z": -50.0})
    assert any(c == "logCalls" and "tip.force.z = -50" in m for _, c, m in inst.log)
    works(inst, 1e-3)


def test_model_exchange_is_refused(new):
    probe = new(instantiate=False)
    f = probe.fmu._functions["fmi2Instantiate"]
    c = f(b"me", 0, probe.md.guid.encode(), b"file:///tmp", ctypes.byref(probe.callbacks), 0, 0)
    assert c is None
    assert "fmuType = 0 is not supported" in probe.last() and "co-simulation only" in probe.last()


def test_beta_gamma_scheme_limits(new):
    inst = new()
    inst.set({"beta": 1.5, "scheme": 1})
    inst.fmu.enterInitializationMode()
    assert inst.raw("ExitInitializationMode") == "Error"
    assert "parameter beta = 1.5 is not allowed: it must be in (0, 1]" in inst.last()
    inst.set({"beta": 0.3025, "gamma": 0.6})
    inst.fmu.exitInitializationMode()
    works(inst, 0.0)


@pytest.mark.parametrize("static", [False, True])
def test_an_input_whose_effect_overflows_is_never_ok(new, static):
    """A tip force of 1e308 N (finite, so the setter takes it): the step is not reported as a
    success with non-finite outputs (issue 14). Whatever the status, every output read after it
    is finite, and a rollback to the state before the step works."""
    inst = new().start(parameters={"static": static}, inputs=FORCE)
    state = ctypes.c_void_p()
    assert inst.raw("GetFMUstate", ctypes.byref(state)) == "OK"
    assert inst.raw("SetReal", vrs(inst.vr["tip.force.z"]), 1, reals(-1e308)) == "OK"
    status = inst.raw("DoStep", D(0.0), D(1e-3), 1)
    assert status in ("Discard", "Error"), status
    assert np.all(np.isfinite(inst.get_real(inst.outputs())))
    assert inst.raw("SetFMUstate", state) == "OK"
    assert inst.raw("SetReal", vrs(inst.vr["tip.force.z"]), 1, reals(-80.0)) == "OK"
    works(inst, 0.0)
