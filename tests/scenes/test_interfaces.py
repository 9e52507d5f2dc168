"""Each scene FMU: validators, exactly its scene's variables, and the one source of truth
(the scene file packed in resources/, the committed modelDescription/<scene>.xml)."""

import pathlib
import re
import shutil
import subprocess
import sys
import zipfile

import pytest
from fmpy.validation import validate_fmu

from scene_helpers import ROOT, SCENES, fmu_dir, fmu_path, scene_fmu

XYZ = ["x", "y", "z"]


def v(prefix):
    return [f"{prefix}.{c}" for c in XYZ]


def q(prefix):
    return [f"{prefix}.{c}" for c in "wxyz"]


SECTION = ["EA", "GA2", "GA3", "GJ", "EI2", "EI3"]
MASS = ["rhoA", "rhoJ1", "rhoJ2", "rhoJ3"]
ENV = v("gravity") + ["damping"]
SOLVER = ["scheme", "beta", "gamma", "maxStep", "tolerance", "maxIterations"]
ENERGY = ["energy.kinetic", "energy.strain", "energy.total"]
MOMENTA = v("momentum.linear") + v("momentum.angular")

# Written by hand from the scene descriptions of issue 4 and docs/scenes.md, not from the generator.
EXPECTED = {
    "cantilever": dict(
        parameters=["length"] + v("axis") + SECTION + MASS + ENV + ["elements", "order"] + SOLVER
        + ["static", "timeLimit", "followerLoad", "accuracy"],
        inputs=v("tip.force") + v("tip.moment"),
        outputs=v("tip.position") + v("tip.velocity") + v("tip.acceleration") + q("tip.orientation")
        + v("tip.angularVelocity") + v("root.force") + v("root.moment")
        + ["energy.kinetic", "energy.strain", "solver.iterations"]),
    "driven-cantilever": dict(
        parameters=["length"] + v("origin") + v("axis") + SECTION + MASS + ENV + ["elements", "order"] + SOLVER
        + ["timeLimit", "followerLoad"],
        inputs=v("tip.force") + v("tip.moment") + v("root.velocity") + v("root.angularVelocity"),
        outputs=v("tip.position") + v("tip.velocity") + v("tip.acceleration") + q("tip.orientation")
        + v("tip.angularVelocity") + v("root.position") + q("root.orientation") + v("root.force")
        + v("root.moment") + ["energy.kinetic", "energy.strain", "solver.iterations"]),
    "right-angle": dict(
        parameters=["leg1.length", "leg2.length"] + v("leg2.rotation") + v("rotation") + SECTION + MASS + ENV
        + ["leg1.elements", "leg2.elements", "order"] + SOLVER + ["timeLimit", "followerLoad", "elbow.schedule", "accuracy"],
        inputs=v("elbow.force"),
        outputs=v("root.force") + v("root.moment") + v("elbow.position") + v("elbow.velocity") + v("tip.position")
        + v("tip.velocity") + ENERGY + ["solver.iterations", "solver.steps", "solver.quaternionNormError"]),
    "flying-spaghetti": dict(
        parameters=["length"] + v("origin") + v("axis") + SECTION + MASS + ENV
        + ["elements", "order", "quadraturePoints"] + SOLVER + ["timeLimit", "followerLoad", "endA.schedule"],
        inputs=v("endA.force") + v("endA.moment"),
        outputs=v("endA.position") + v("endA.velocity") + q("endA.orientation") + v("endA.angularVelocity")
        + v("endB.position") + v("endB.velocity") + q("endB.orientation") + ENERGY + MOMENTA
        + ["solver.iterations", "solver.steps", "solver.quaternionNormError"]),
    "bend-45": dict(
        parameters=["radius", "angle"] + v("bend") + v("rotation") + SECTION
        + ["elements", "order", "tolerance", "maxIterations", "static", "loadSteps", "timeLimit", "followerLoad",
           "tip.schedule"],
        inputs=v("tip.force"),
        outputs=v("root.force") + v("root.moment") + v("tip.position") + q("tip.orientation")
        + ["energy.strain", "solver.iterations", "solver.steps"]),
    "spin-up": dict(
        parameters=["length"] + v("axis") + SECTION + MASS + ENV + ["elements", "order"] + SOLVER
        + ["timeLimit", "hub.schedule"],
        inputs=v("hub.velocity") + v("hub.angularVelocity"),
        outputs=v("hub.position") + q("hub.orientation") + v("hub.force") + v("hub.moment") + v("tip.position")
        + v("tip.velocity") + q("tip.orientation") + v("tip.relative.position") + v("tip.relative.velocity")
        + q("tip.relative.orientation") + ENERGY + ["solver.iterations", "solver.steps", "solver.quaternionNormError"]),
    "tumbling": dict(
        parameters=["length"] + v("origin") + v("axis") + SECTION + MASS + v("initial.velocity")
        + v("initial.angularVelocity") + v("initial.about") + ["elements", "order", "quadraturePoints"] + SOLVER
        + ["maxRotationPerStep", "timeLimit"],
        inputs=[],
        outputs=v("endA.position") + v("endA.velocity") + q("endA.orientation") + v("endB.position")
        + v("endB.velocity") + q("endB.orientation") + ENERGY + MOMENTA
        + ["solver.iterations", "solver.steps", "solver.halvings", "solver.quaternionNormError",
           "solver.compatibilityDrift"]),
    "nrel5mw-blade": dict(
        parameters=["blade.length"] + v("origin") + q("frame") + v("gravity") + [f"mu{i}" for i in range(1, 7)]
        + ["rootSection.at", "span25.at", "span50.at", "span75.at", "blade.elements", "order", "quadraturePoints"]
        + SOLVER + ["timeLimit", "aero.follower"],
        inputs=v("root.velocity") + v("root.angularVelocity")
        + [n for k in range(1, 7) for n in v(f"aero[{k}].force") + v(f"aero[{k}].moment")],
        outputs=v("root.position") + q("root.orientation") + v("root.force") + v("root.moment") + v("tip.position")
        + v("tip.velocity") + q("tip.orientation") + v("tip.angularVelocity")
        + v("rootSection.force") + v("rootSection.moment") + v("rootSection.localForce") + v("rootSection.localMoment")
        + v("span25.position") + q("span25.orientation") + v("span25.localForce") + v("span25.localMoment")
        + v("span50.position") + q("span50.orientation") + v("span50.velocity") + v("span50.angularVelocity")
        + v("span50.localForce") + v("span50.localMoment")
        + v("span75.position") + q("span75.orientation") + v("span75.localForce") + v("span75.localMoment")
        + ["energy.kinetic", "energy.strain", "solver.iterations"]),
    "composite-beam": dict(
        parameters=["length"] + v("axis") + ["rootSection.at", "elements", "order", "tolerance", "maxIterations", "static",
                                             "loadSteps", "timeLimit", "followerLoad"],
        inputs=v("tip.force") + v("tip.moment"),
        outputs=v("tip.position") + q("tip.orientation") + v("root.force") + v("root.moment")
        + v("rootSection.force") + v("rootSection.moment") + v("rootSection.localForce") + v("rootSection.localMoment")
        + ["energy.strain", "solver.iterations"]),
}


def test_every_scene_file_has_an_fmu_and_expectations():
    files = sorted(p.stem for p in (ROOT / "scenes").glob("*.xml"))
    assert files == sorted(SCENES) == sorted(EXPECTED)
    for s in SCENES:
        assert fmu_path(s).exists()


@pytest.mark.parametrize("scene", SCENES)
def test_validate_fmu_reports_nothing(scene):
    assert validate_fmu(str(fmu_path(scene))) == []


@pytest.mark.parametrize("scene", SCENES)
def test_fmutool_check(scene):
    beside = pathlib.Path(sys.executable).parent / "fmutool"
    exe = str(beside) if beside.exists() else shutil.which("fmutool")
    if exe is None:
        pytest.skip("fmu-manipulation-toolbox not installed")
    r = subprocess.run([exe, "-input", str(fmu_path(scene)), "-check"], capture_output=True, text=True, timeout=300)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "No semantic error" in out and "compliant with FMI-2.0" in out, out


@pytest.mark.parametrize("scene", SCENES)
def test_variables_are_exactly_the_scenes(scene):
    """Lists the FMU's variables: only what its scene describes, nothing of another scene."""
    u = scene_fmu(scene)
    e = EXPECTED[scene]
    assert u.names("parameter") == e["parameters"]
    assert u.names("input") == e["inputs"]
    assert u.names("output") == e["outputs"]
    assert u.names("independent") == ["time"]
    assert len(u.md.modelVariables) == 1 + len(e["parameters"]) + len(e["inputs"]) + len(e["outputs"])
    mine = set(e["inputs"] + e["outputs"])
    for other, oe in EXPECTED.items():
        foreign = set(oe["inputs"] + oe["outputs"]) - mine
        assert not foreign & set(u.vr), f"{scene} has {other}'s {sorted(foreign & set(u.vr))}"
    # every numeric datum is a parameter with a start value and a description
    for var in u.md.modelVariables:
        assert var.description, var.name
        if var.causality in ("parameter", "input"):
            assert var.start is not None, var.name
    # value-reference blocks
    # blocks of 100, or of 1000 for scenes too large for that (scenes/README.md)
    b = 100 if all(var.valueReference < 400 for var in u.md.modelVariables) else 1000
    blocks = {"independent": range(0, b), "parameter": range(b, 2 * b), "input": range(2 * b, 3 * b),
              "output": range(3 * b, 4 * b)}
    for var in u.md.modelVariables:
        assert var.valueReference in blocks[var.causality], var.name
    cs = u.md.coSimulation
    assert cs.modelIdentifier == "quatbeam" and cs.canInterpolateInputs and cs.canGetAndSetFMUstate
    assert u.md.modelName == f"quatbeam.{scene}"


@pytest.mark.parametrize("scene", SCENES)
def test_one_source_of_truth(scene):
    """The FMU carries its scene file and the modelDescription generated from it, equal to the
    committed copy (which the Rust test keeps up to date with the scene file)."""
    with zipfile.ZipFile(fmu_path(scene)) as z:
        names = set(z.namelist())
        assert {"modelDescription.xml", "binaries/linux64/quatbeam.so", "resources/scene.xml",
                "documentation/index.html"} <= names
        assert z.read("resources/scene.xml").decode() == (ROOT / "scenes" / f"{scene}.xml").read_text()
        # the packed copy adds its generation date (one attribute line); the committed one has none
        packed = z.read("modelDescription.xml").decode()
        dated = re.search(r'\n  generationDateAndTime="(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"', packed)
        assert dated, "generationDateAndTime in ISO 8601 UTC"
        assert packed.replace(dated.group(0), "", 1) == (ROOT / "modelDescription" / f"{scene}.xml").read_text()
        html = z.read("documentation/index.html").decode()
    for var in scene_fmu(scene).md.modelVariables:
        assert f"<code>{var.name}</code>" in html


def test_the_default_fmu_is_the_cantilever():
    a, b = zipfile.ZipFile(fmu_dir() / "quatbeam.fmu"), zipfile.ZipFile(fmu_path("cantilever"))
    for name in ("modelDescription.xml", "resources/scene.xml", "binaries/linux64/quatbeam.so"):
        assert a.read(name) == b.read(name), name


def test_initial_unknowns_declare_the_acceleration_dependencies():
    """Only accelerations depend on the load inputs at t0 (consistent initial acceleration)."""
    for scene in SCENES:
        u = scene_fmu(scene)
        index = {var.name: i + 1 for i, var in enumerate(u.md.modelVariables)}
        inputs = sorted(index[n] for n in u.names("input") if ".force." in n or ".moment." in n)
        for unknown in u.md.initialUnknowns:
            deps = sorted(index[d.name] for d in unknown.dependencies)
            if ".acceleration." in unknown.variable.name:
                assert deps == inputs, (scene, unknown.variable.name)
            else:
                assert deps == [], (scene, unknown.variable.name)
        for unknown in u.md.outputs:
            assert unknown.dependencies == [], (scene, unknown.variable.name)
