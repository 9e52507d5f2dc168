"""Fixtures of the co-simulation tests: the beam FMU (as in tests/fmu: $QUATBEAM_FMU, or a fresh
`cargo xtask fmu`), the partner FMUs built with pythonfmu from examples/cosim/ into a temporary
directory (never committed as binaries), and the masters module examples/cosim/cosim.py."""

import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "cosim"))
sys.path.insert(0, str(ROOT))

import cosim  # noqa: E402


@pytest.fixture(scope="session")
def beam_fmu():
    path = pathlib.Path(os.environ.get("QUATBEAM_FMU", ROOT / "target" / "fmu" / "quatbeam.fmu"))
    if "QUATBEAM_FMU" not in os.environ:
        subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True)
    assert path.exists(), f"{path} is missing (cargo xtask fmu)"
    return path


@pytest.fixture(scope="session")
def partners(tmp_path_factory):
    dest = tmp_path_factory.mktemp("partners")
    return {name: cosim.build_partner(name, dest) for name in ("PDController", "TipBody")}


@pytest.fixture(scope="session")
def ctrl_fmu(partners):
    return partners["PDController"]


@pytest.fixture(scope="session")
def body_fmu(partners):
    return partners["TipBody"]
