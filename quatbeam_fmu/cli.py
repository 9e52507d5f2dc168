"""The `quatbeam` command of the toolkit:

    quatbeam pack SCENE.xml [-o OUT.fmu]      a scene file → an FMU (quatbeam_fmu.pack)
    quatbeam study run FMU ...                a parameter study (python -m quatbeam_study)
    quatbeam version                          the toolkit's version and its binary
"""

from __future__ import annotations

import sys


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    command, rest = (argv[0], argv[1:]) if argv else ("", [])
    if command == "pack":
        from . import pack
        return pack.main(rest, prog="quatbeam pack")
    if command == "study":
        from quatbeam_study.__main__ import main as study
        return study(rest, prog="quatbeam study")
    if command == "version":
        from importlib.metadata import PackageNotFoundError, version

        from .pack import binary_path
        try:
            v = version("quatbeam")
        except PackageNotFoundError:
            v = "(not installed)"
        print(f"quatbeam {v}, binary {binary_path()}")
        return 0
    print(__doc__.strip(), file=sys.stderr)
    return 0 if command in ("-h", "--help") else 2


if __name__ == "__main__":
    sys.exit(main())
