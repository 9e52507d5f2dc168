"""Fixtures shared by every Python test directory: the default-scene FMU."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def beam_fmu():
    """$QUATBEAM_FMU (set by `cargo xtask test`), else a fresh `cargo xtask fmu`: never a stale FMU."""
    path = pathlib.Path(os.environ.get("QUATBEAM_FMU", ROOT / "target" / "fmu" / "quatbeam.fmu"))
    if "QUATBEAM_FMU" not in os.environ:
        subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True)
    assert path.exists(), f"{path} is missing (cargo xtask fmu)"
    return path
