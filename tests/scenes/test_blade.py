"""The blade-grade scene FMUs (nrel5mw-blade, composite-beam): their section tables travel in
resources/ and are read there, a short run of BeamDyn's gravity case and the composite beam's
static benchmark through the FMU, and bad tables refused at instantiation with a message that
names the station. (Validators and exact variable lists: test_interfaces.py.)"""

import zipfile

import numpy as np
import pytest
from fmpy import extract
from fmpy.validation import validate_fmu

from quatbeam_fmu import Slave, Unpacked
from scene_helpers import fmu_path

# BeamDyn, bd_5MW_dynamic_gravity_Az00 at t = 0.5 s (../shared data README): tip dy, root Mx
BEAMDYN_DY, BEAMDYN_MX = -0.8793278, 5.448470e6
TIP0 = np.array([0.0, 0.0, 62.5])


@pytest.mark.parametrize("scene", ["nrel5mw-blade", "composite-beam"])
def test_validates(scene):
    assert validate_fmu(str(fmu_path(scene))) == []


def test_the_table_travels_in_resources():
    with zipfile.ZipFile(fmu_path("nrel5mw-blade")) as z:
        packed = z.read("resources/nrel5mw-sections.csv").decode()
    from scene_helpers import ROOT
    assert packed == (ROOT / "scenes" / "nrel5mw-sections.csv").read_text()


def test_gravity_step_to_half_a_second():
    """The scene's start values (6 elements of order 4, dt = 0.01 s): tip dy at 0.5 s within
    2.5 % of BeamDyn's (BeamDyn's own single element is 1.4 % off the converged solution,
    docs/blade.md) and the root moment within 1.5 %; the root holds still."""
    s = Slave(fmu_path("nrel5mw-blade")).start()
    try:
        for k in range(50):
            s.step(k * 0.01, 0.01)
        tip = s.get_real(["tip.position.x", "tip.position.y", "tip.position.z"]) - TIP0
        mx = s.get_real(["root.moment.x"])[0]
        root = s.get_real(["root.position.x", "root.position.y", "root.position.z"])
    finally:
        s.free()
    assert abs(tip[1] / BEAMDYN_DY - 1) < 0.025, tip
    assert abs(mx / BEAMDYN_MX - 1) < 0.015, mx
    assert tip[0] > 0.08 and tip[2] < 0, tip
    np.testing.assert_array_equal(root, [0.0, 0.0, 1.0])


def test_composite_beam_static_benchmark():
    """One static doStep under the published 150 lbf tip load: BeamDyn's converged tip
    displacement (Wang et al. 2017) to 2e-4 relative with the scene's 4 elements of order 4."""
    s = Slave(fmu_path("composite-beam")).start(inputs={"tip.force.z": 667.233242289075})
    try:
        s.step(0.0, 1.0)
        tip = s.get_real(["tip.position.x", "tip.position.y", "tip.position.z"]) - np.array([0.254, 0.0, 0.0])
    finally:
        s.free()
    published = np.array([-9.02726627566299e-2, -6.47488486259036e-2, 1.22973648292371]) * 0.0254
    np.testing.assert_allclose(tip, published, rtol=2e-4)


def _instantiate_with_table(tmp_path, edit):
    """The blade FMU extracted with its table edited by `edit(lines) -> lines`: the instantiate
    error and the FMU's log."""
    d = extract(str(fmu_path("nrel5mw-blade")), unzipdir=str(tmp_path / "u"))
    csv = tmp_path / "u" / "resources" / "nrel5mw-sections.csv"
    csv.write_text("\n".join(edit(csv.read_text().splitlines())) + "\n")
    inst = Slave(Unpacked.at(fmu_path("nrel5mw-blade"), d), instantiate=False)
    with pytest.raises(Exception):
        inst.instantiate()
    return inst.log_text()


def test_a_bad_table_is_refused_naming_the_station(tmp_path):
    def unsymmetric(lines):
        header = next(i for i, l in enumerate(lines) if l.startswith("eta,"))
        cols = lines[header].split(",")
        row = lines[header + 3].split(",")
        row[cols.index("K15")] = "1e8"
        lines[header + 3] = ",".join(row)
        return lines

    log = _instantiate_with_table(tmp_path, unsymmetric)
    assert "nrel5mw-sections.csv line" in log and "(station 3): the stiffness matrix is not symmetric" in log, log


def test_an_edited_table_is_another_fmu(tmp_path):
    """A valid edit of the table changes the interface's GUID: the FMU refuses to run with a
    modelDescription made for the other table."""
    log = _instantiate_with_table(tmp_path, lambda lines: [l.replace("972948000.0", "972948001.0", 1) for l in lines])
    assert "does not match the interface of the scene file" in log, log
