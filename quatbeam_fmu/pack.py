"""The scene packer: a scene file → an FMU, with no Rust toolchain.

    quatbeam pack my-beam.xml                 # → my-beam.fmu beside the scene file (the scene's name)
    quatbeam pack my-beam.xml -o out/beam.fmu
    quatbeam pack my-beam.xml --fmi 3         # the FMI 3.0 FMU, my-beam.fmi3.fmu
    python -m quatbeam_fmu.pack my-beam.xml   # the same

The work is done by the quatbeam binary itself (its C exports `quatbeam_describe_scene` and
`quatbeam_pack_scene`, loaded with ctypes): the scene is compiled and its start values are
checked with the rules and messages of the running FMU (a zero length, a negative EA, order 7
or a tolerance of 2 are refused here, not at the first simulation), and the FMU holds the
model description, that same binary as binaries/linux64/quatbeam.so, the scene file as
resources/scene.xml and documentation/index.html: byte for byte what `cargo xtask fmu` writes.

The binary is the one installed with this package (quatbeam_fmu/binaries/linux64/quatbeam.so,
inside the wheel); in a development checkout (editable install) it is the binary `cargo xtask
fmu` builds and packs (target/x86_64-unknown-linux-gnu/dist/libquatbeam.so, the portable build;
target/dist/libquatbeam.so with --native); $QUATBEAM_BINARY overrides both.
"""

from __future__ import annotations

import argparse
import ctypes
import os
import pathlib
import sys

PACKAGED = pathlib.Path(__file__).resolve().parent / "binaries" / "linux64" / "quatbeam.so"
FMI_VERSIONS = (2, 3)


class PackError(Exception):
    """A scene the packer refuses, or an FMU it cannot write: the message says why."""


def binary_path() -> pathlib.Path:
    """The quatbeam binary this packer uses and puts into the FMUs."""
    if os.environ.get("QUATBEAM_BINARY"):
        return pathlib.Path(os.environ["QUATBEAM_BINARY"])
    if PACKAGED.exists():
        return PACKAGED
    from . import artefacts  # a development checkout: the binary cargo xtask fmu built
    target = artefacts.target_dir()
    portable = target / "x86_64-unknown-linux-gnu" / "dist" / "libquatbeam.so"
    native = target / "dist" / "libquatbeam.so"
    return portable if portable.exists() or not native.exists() else native


_LIBS: dict[str, ctypes.CDLL] = {}


def _library(path: pathlib.Path) -> ctypes.CDLL:
    key = str(path)
    if key not in _LIBS:
        if not path.exists():
            raise PackError(f"the quatbeam binary {path} is missing: reinstall the quatbeam package, or in a "
                            "checkout run `cargo xtask fmu`")
        lib = ctypes.CDLL(key)
        lib.quatbeam_describe_scene.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_size_t]
        lib.quatbeam_describe_scene.restype = ctypes.c_ssize_t
        lib.quatbeam_pack_scene.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_int,
                                            ctypes.c_char_p, ctypes.c_size_t]
        lib.quatbeam_pack_scene.restype = ctypes.c_int
        _LIBS[key] = lib
    return _LIBS[key]


def _scene_text(scene) -> str:
    path = pathlib.Path(scene)
    try:
        return path.read_text(encoding="utf-8")
    except OSError as e:
        raise PackError(f"cannot read the scene file {path}: {e.strerror}") from None
    except UnicodeDecodeError:
        raise PackError(f"the scene file {path} is not UTF-8 text") from None


def _folder(scene) -> bytes:
    """The scene file's folder: where the files it refers to (section tables) are."""
    return str(pathlib.Path(scene).resolve().parent).encode()


def describe(scene, binary=None, fmi: int = 2) -> str:
    """The modelDescription.xml (FMI `fmi`: 2 or 3) of the scene file `scene` (its start values
    checked first)."""
    lib = _library(pathlib.Path(binary or binary_path()))
    text = _scene_text(scene).encode()
    size = 1 << 16
    while True:
        buf = ctypes.create_string_buffer(size)
        n = lib.quatbeam_describe_scene(text, _folder(scene), fmi, buf, size)
        if abs(n) < size:
            break
        size = abs(n) + 1
    if n < 0:
        raise PackError(f"{scene}: {buf.value.decode()}")
    return buf.value.decode()


def pack(scene, out=None, binary=None, fmi: int = 2) -> pathlib.Path:
    """Packs the scene file `scene` into an FMU of FMI version `fmi` (2 or 3); returns its path.
    `out`: the FMU file, or a folder for `<scene name>.fmu` (`.fmi3.fmu` for FMI 3; default:
    the scene file's folder)."""
    scene = pathlib.Path(scene)
    binary = pathlib.Path(binary or binary_path())
    lib = _library(binary)
    text = _scene_text(scene).encode()
    target = pathlib.Path(out) if out is not None else scene.resolve().parent
    msg = ctypes.create_string_buffer(4096)
    if target.suffix != ".fmu":
        # a folder: the FMU is named after the scene (its name attribute), which describe() checks
        import xml.etree.ElementTree as ET
        name = ET.fromstring(describe(scene, binary, fmi)).get("modelName", "quatbeam.model").removeprefix("quatbeam.")
        target = target / (f"{name}.fmu" if fmi == 2 else f"{name}.fmi{fmi}.fmu")
    target.parent.mkdir(parents=True, exist_ok=True)
    rc = lib.quatbeam_pack_scene(text, _folder(scene), str(binary).encode(), str(target).encode(), fmi, msg, len(msg))
    if rc != 0:
        raise PackError(f"{scene}: {msg.value.decode()}")
    return target


def main(argv=None, prog="python -m quatbeam_fmu.pack") -> int:
    parser = argparse.ArgumentParser(prog=prog, description="Packs a quatbeam scene file into an FMI 2.0 "
                                     "co-simulation FMU (start values checked as the FMU checks them).")
    parser.add_argument("scene", help="the scene file (format: scenes/README.md of the quatbeam repository)")
    parser.add_argument("-o", "--out", help="the FMU file, or a folder for <scene name>.fmu "
                        "(default: the scene file's folder)")
    parser.add_argument("--fmi", type=int, choices=FMI_VERSIONS, default=2, help="the FMI version (default 2)")
    args = parser.parse_args(argv)
    try:
        path = pack(args.scene, args.out, fmi=args.fmi)
    except PackError as e:
        print(f"{parser.prog}: {e}", file=sys.stderr)
        return 1
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
