"""Where the built artefacts of the checkout are: the FMUs (target/fmu) and the library reference
runs (target/release/examples/library_run, scene_run).

`cargo xtask test` and `cargo xtask stability` say where through QUATBEAM_FMU, QUATBEAM_FMU_DIR,
QUATBEAM_LIBRARY_RUN and QUATBEAM_SCENE_RUN; without them each is built once per process by
cargo (never a stale build). ROOT is the checkout this package is installed from (editable,
`pip install -e .`).
"""

from __future__ import annotations

import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENES = ["bend-45", "cantilever", "composite-beam", "driven-cantilever", "flying-spaghetti", "nrel5mw-blade", "right-angle",
          "spin-up", "tumbling"]
_built: set[tuple] = set()


def target_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


def cargo(*args):
    """`cargo ARGS` in the checkout, once per process for the same arguments."""
    if args not in _built:
        subprocess.run(["cargo", *args], cwd=ROOT, check=True)
        _built.add(args)


def _given(var, default, *build):
    if var in os.environ:
        return pathlib.Path(os.environ[var])
    cargo(*build)
    return default


def default_fmu() -> pathlib.Path:
    """The default-scene FMU, quatbeam.fmu ($QUATBEAM_FMU, else `cargo xtask fmu`)."""
    path = _given("QUATBEAM_FMU", target_dir() / "fmu" / "quatbeam.fmu", "xtask", "fmu")
    assert path.exists(), f"{path} is missing (cargo xtask fmu)"
    return path


def fmu_dir() -> pathlib.Path:
    """The folder with every scene FMU ($QUATBEAM_FMU_DIR, else `cargo xtask fmu --all`)."""
    return _given("QUATBEAM_FMU_DIR", target_dir() / "fmu", "xtask", "fmu", "--all")


def fmu_path(scene: str) -> pathlib.Path:
    p = fmu_dir() / f"{scene}.fmu"
    assert p.exists(), f"{p} is missing (cargo xtask fmu --all)"
    return p


def _example(var, name) -> pathlib.Path:
    path = _given(var, target_dir() / "release" / "examples" / name, "build", "--release", "--quiet", "--example", name)
    assert path.exists(), f"{path} is missing (cargo build --release --example {name})"
    return path


def library_run() -> pathlib.Path:
    """examples/library_run: the default scene through the library ($QUATBEAM_LIBRARY_RUN)."""
    return _example("QUATBEAM_LIBRARY_RUN", "library_run")


def scene_run() -> pathlib.Path:
    """examples/scene_run: any scene through the library ($QUATBEAM_SCENE_RUN)."""
    return _example("QUATBEAM_SCENE_RUN", "scene_run")
