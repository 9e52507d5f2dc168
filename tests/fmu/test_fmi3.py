"""The FMI 3.0 FMU of every scene through fmpy's FMI 3 path: `validate_fmu` clean,
`simulate_fmu` runs, the same variables (names, value references, causalities) as the FMI 2.0
FMU, and the same numbers as the FMI 2.0 FMU of the scene to 1e-12 (bit for bit in practice:
both front ends drive one instance core)."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from quatbeam_fmu import artefacts

SCENES = ["quatbeam", *artefacts.SCENES]


def fmus(scene):
    d = artefacts.fmu_dir()
    two, three = d / f"{scene}.fmu", d / f"{scene}.fmi3.fmu"
    assert three.exists(), f"{three} is missing (cargo xtask fmu --all)"
    return two, three


@pytest.mark.parametrize("scene", SCENES)
def test_validates_and_matches_fmi2(scene):
    two, three = fmus(scene)
    assert validate_fmu(str(three)) == []
    md2, md3 = read_model_description(str(two)), read_model_description(str(three))
    assert md3.fmiVersion == "3.0"
    assert md3.instantiationToken == md2.guid
    assert md3.coSimulation.modelIdentifier == md2.coSimulation.modelIdentifier == "quatbeam"
    v2 = [(v.name, v.valueReference, v.causality, v.variability) for v in md2.modelVariables]
    v3 = [(v.name, v.valueReference, v.causality, v.variability) for v in md3.modelVariables]
    assert v3 == v2
    types = {v.type for v in md3.modelVariables}
    assert types <= {"Float64", "Int32", "Boolean"}, types
    r2 = simulate_fmu(str(two), stop_time=0.01, output_interval=1e-3)
    r3 = simulate_fmu(str(three), stop_time=0.01, output_interval=1e-3)
    assert r3.dtype.names == r2.dtype.names and len(r3) == len(r2) == 11
    for name in r2.dtype.names:
        np.testing.assert_allclose(r3[name], r2[name], rtol=0, atol=1e-12, err_msg=name)


def test_a_run_with_inputs_gives_the_same_numbers():
    """The default scene over 0.2 s with a varying tip load (fmpy sets the inputs at the left
    end of each step for both versions): every output identical to 1e-12."""
    two, three = fmus("cantilever")
    t = np.linspace(0.0, 0.2, 41)
    signals = np.array(
        list(zip(t, 5.0 * np.sin(30.0 * t), -80.0 - 200.0 * t, 2.0 * np.cos(20.0 * t))),
        dtype=[("time", float), ("tip.force.x", float), ("tip.force.z", float), ("tip.moment.y", float)],
    )
    kw = dict(stop_time=0.2, output_interval=2.5e-3, input=signals)
    r2, r3 = simulate_fmu(str(two), **kw), simulate_fmu(str(three), **kw)
    assert len(r3) == len(r2) == 81
    assert np.min(r2["tip.position.z"]) < -1e-4, "the load bends the beam"
    for name in r2.dtype.names:
        np.testing.assert_allclose(r3[name], r2[name], rtol=0, atol=1e-12, err_msg=name)


def test_a_refused_instantiation_token():
    """fmpy's FMU3Slave with another token: instantiation returns NULL with a logged reason."""
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave

    _, three = fmus("cantilever")
    md = read_model_description(str(three))
    messages = []

    def logger(env, status, category, message):
        messages.append(message.decode())

    d = extract(str(three))
    fmu = FMU3Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=d,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="x")
    with pytest.raises(Exception):
        fmu.instantiate(logMessage=logger)
    assert any("instantiationToken {00000000-0000-0000-0000-000000000000} does not match" in m for m in messages), messages
    fmu.freeLibrary()
