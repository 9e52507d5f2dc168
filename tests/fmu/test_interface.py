"""The packed FMU and its interface: validators, the variable table, the C signatures."""

import pathlib
import shutil
import subprocess
import sys
import zipfile

import fmpy
import pytest
from fmpy.validation import validate_fmu

from quatbeam_fmu.artefacts import ROOT


def test_validate_fmu_reports_nothing(fmu_path):
    assert validate_fmu(str(fmu_path)) == []


def test_fmutool_check(fmu_path):
    beside = pathlib.Path(sys.executable).parent / "fmutool"  # the venv's, even if not activated
    exe = str(beside) if beside.exists() else shutil.which("fmutool")
    if exe is None:
        pytest.skip("fmu-manipulation-toolbox not installed")
    r = subprocess.run([exe, "-input", str(fmu_path), "-check"], capture_output=True, text=True, timeout=300)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "No semantic error" in out and "compliant with FMI-2.0" in out, out


def test_archive_layout(fmu_path, md):
    names = set(zipfile.ZipFile(fmu_path).namelist())
    assert {"modelDescription.xml", "binaries/linux64/quatbeam.so", "documentation/index.html"} <= names
    html = zipfile.ZipFile(fmu_path).read("documentation/index.html").decode()
    for v in md.modelVariables:
        assert f"<code>{v.name}</code>" in html


def test_interface_names_units_and_blocks(md):
    by = {v.name: v for v in md.modelVariables}
    params = ["length", "axis.x", "axis.y", "axis.z", "EA", "GA2", "GA3", "GJ", "EI2", "EI3", "rhoA",
              "rhoJ1", "rhoJ2", "rhoJ3", "gravity.x", "gravity.y", "gravity.z", "damping", "elements",
              "order", "scheme", "beta", "gamma", "maxStep", "tolerance", "maxIterations", "static",
              "timeLimit", "followerLoad", "accuracy"]
    outputs = [f"tip.{q}.{c}" for q in ["position", "velocity", "acceleration"] for c in "xyz"]
    outputs += [f"tip.orientation.{c}" for c in "wxyz"] + [f"tip.angularVelocity.{c}" for c in "xyz"]
    outputs += [f"root.{q}.{c}" for q in ["force", "moment"] for c in "xyz"]
    outputs += ["energy.kinetic", "energy.strain", "solver.iterations"]
    inputs = [f"tip.{q}.{c}" for q in ["force", "moment"] for c in "xyz"]
    assert [n for n in by if by[n].causality == "parameter"] == params
    assert [n for n in by if by[n].causality == "input"] == inputs
    assert [n for n in by if by[n].causality == "output"] == outputs
    assert by["time"].causality == "independent"
    blocks = {"parameter": range(100, 200), "input": range(200, 300), "output": range(300, 400)}
    for v in md.modelVariables:
        assert v.description, v.name
        if v.causality in blocks:
            assert v.valueReference in blocks[v.causality], v.name
    assert by["elements"].type == "Integer" and by["elements"].start == "4"
    assert by["accuracy"].type == "Real" and by["accuracy"].start == "0"
    assert by["static"].type == "Boolean" and by["solver.iterations"].type == "Integer"
    assert by["length"].unit == "m" and by["EI2"].unit == "N.m2" and by["tip.force.x"].unit == "N"
    # only maxStep is tunable: the others define the model or the solver set up at initialisation
    assert [n for n in by if by[n].variability == "tunable"] == ["maxStep"]
    cs = md.coSimulation
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate and cs.canInterpolateInputs
    assert cs.canHandleVariableCommunicationStepSize and not cs.providesDirectionalDerivative
    assert cs.maxOutputDerivativeOrder == 0
    for u in md.outputs:
        assert u.dependencies == []


def test_start_values_in_display_units(fmu_path):
    # fmpy converts start values through the declared display units (mm for length)
    r = fmpy.simulate_fmu(str(fmu_path), stop_time=0.002, output_interval=1e-3,
                          start_values={"length": (500, "mm")}, output=["tip.position.x"])
    assert r["tip.position.x"][0] == pytest.approx(0.5, rel=1e-14)


def test_c_signatures_match_the_fmi_headers(fmu_path, tmp_path):
    """Assigns each export to its fmi2...TYPE pointer from fmpy's FMI 2.0.1 headers and links
    against the packed binary: signature drift fails to compile or link."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    headers = pathlib.Path(fmpy.__file__).parent / "c-code"
    if not (headers / "fmi2Functions.h").exists():
        pytest.skip("fmpy ships no FMI 2 headers")
    names = ["GetTypesPlatform", "GetVersion", "SetDebugLogging", "Instantiate", "FreeInstance",
             "SetupExperiment", "EnterInitializationMode", "ExitInitializationMode", "Terminate",
             "Reset", "GetReal", "GetInteger", "GetBoolean", "GetString", "SetReal", "SetInteger",
             "SetBoolean", "SetString", "GetFMUstate", "SetFMUstate", "FreeFMUstate",
             "SerializedFMUstateSize", "SerializeFMUstate", "DeSerializeFMUstate",
             "GetDirectionalDerivative", "SetRealInputDerivatives", "GetRealOutputDerivatives",
             "DoStep", "CancelStep", "GetStatus", "GetRealStatus", "GetIntegerStatus",
             "GetBooleanStatus", "GetStringStatus"]
    assert len(names) == 34
    src = ['#include "fmi2FunctionTypes.h"', "#include <stdio.h>"]
    src += [f"extern fmi2{n}TYPE fmi2{n};" for n in names]
    src += ["int main(void) {"]
    src += [f"  fmi2{n}TYPE* p_{n} = fmi2{n}; (void)p_{n};" for n in names]
    src += ['  printf("%s %s\\n", fmi2GetVersion(), fmi2GetTypesPlatform()); return 0; }']
    (tmp_path / "sig.c").write_text("\n".join(src))
    so_dir = tmp_path / "lib"
    so_dir.mkdir()
    with zipfile.ZipFile(fmu_path) as z:
        (so_dir / "libquatbeam.so").write_bytes(z.read("binaries/linux64/quatbeam.so"))
    subprocess.run([cc, "-std=c99", "-Wall", "-Werror", f"-I{headers}", "sig.c", f"-L{so_dir}", "-lquatbeam",
                    "-o", "sig"], cwd=tmp_path, check=True)
    r = subprocess.run(["./sig"], cwd=tmp_path, capture_output=True, text=True,
                       env={"LD_LIBRARY_PATH": str(so_dir)}, check=True)
    assert r.stdout.strip() == "2.0 default"
