"""The FMU's log in words a user can act on: no Rust syntax (`Some(..)`, `1..=6`, `Real(-80.0)`,
`::`, debug quoting) and no internal setting names (snake_case) in any message, traces and
refusals alike, over a session that sets values of every type, refuses bad ones and steps."""

import ctypes
import re

RUST = re.compile(r"Some\(|None\b|\.\.=|\b(Real|Integer|Boolean|String)\(|::|\b[a-z]+_[a-z_]+\b|\{ ")


def clean(message):
    """The message without file paths (a temporary directory may contain anything)."""
    return re.sub(r"(/[^\s,;]*)+", "/PATH", message)


def test_no_rust_syntax_in_any_message(new):
    inst = new(instantiate=False)
    inst.instantiate(logging_on=True)
    inst.fmu.setDebugLogging(True, [])
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    inst.set({"order": 7})  # out of range: refused at exit of initialisation
    assert inst.raw("ExitInitializationMode") == "Error"
    inst.set({"order": 2, "static": False, "EA": 1.649336e7})
    inst.set({"tip.force.z": -80.0})
    assert inst.raw("ExitInitializationMode") == "OK"
    assert inst.raw("DoStep", ctypes.c_double(0.0), ctypes.c_double(-1.0), 1) == "Error"  # negative step
    assert inst.raw("DoStep", ctypes.c_double(0.0), ctypes.c_double(1e-3), 1) == "OK"
    messages = inst.messages()
    assert any("tip.force.z = -80" in m for m in messages), messages  # a trace shows the value as written
    assert any("order" in m and "7" in m for m in messages), messages
    bad = [m for m in messages if RUST.search(clean(m))]
    assert not bad, bad
