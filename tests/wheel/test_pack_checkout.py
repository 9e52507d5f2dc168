"""The packer of the checkout's editable install (quatbeam_fmu.pack over target/release's binary):
FMI 2.0 and FMI 3.0 FMUs byte for byte those of `cargo xtask fmu` (and `--fmi3`) for the same
scene file, outside the repository."""

import pathlib
import subprocess
import sys

import pytest

from quatbeam_fmu import artefacts

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("fmi, flag, suffix", [(2, [], ".fmu"), (3, ["--fmi3"], ".fmi3.fmu")])
def test_the_checkout_packer_writes_the_bytes_of_cargo_xtask(tmp_path, fmi, flag, suffix):
    scene = tmp_path / "my-rod.xml"
    scene.write_text((ROOT / "scenes" / "cantilever.xml").read_text().replace('name="cantilever"', 'name="my-rod"'))
    subprocess.run(["cargo", "xtask", "fmu", str(scene), *flag, "--out", str(tmp_path / "xtask")], cwd=ROOT, check=True,
                   capture_output=True)
    r = subprocess.run([sys.executable, "-m", "quatbeam_fmu.pack", "my-rod.xml", "--fmi", str(fmi), "-o", "packed"],
                       cwd=tmp_path, capture_output=True, text=True, check=True)
    assert r.stdout.strip() == f"wrote packed/my-rod{suffix}"
    assert (tmp_path / "packed" / f"my-rod{suffix}").read_bytes() == (tmp_path / "xtask" / f"my-rod{suffix}").read_bytes()
    # the checkout's packer used the binary cargo xtask fmu built (the portable one)
    from quatbeam_fmu.pack import binary_path
    assert binary_path() == artefacts.target_dir() / "x86_64-unknown-linux-gnu" / "dist" / "libquatbeam.so"
