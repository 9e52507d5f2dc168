"""Command line of quatbeam_study.

    python -m quatbeam_study run FMU (--grid NAME=VALUES ... | --table CASES.csv)
        [--set NAME=VALUE ...] [--input NAME=T:V,T:V,... ...] --output NAME[@REDUCER] ...
        --stop T --step H [--skip T] [--series]
        [--address tcp://HOST:8786 | --workers N | --serial] [--out STEM]
        [--plot-x NAME --plot-y COLUMN [--plot-hue NAME] [--logx] [--logy]] [--no-progress]
    python -m quatbeam_study examples [--fmu FMU] [--img out/studies] [--data out/studies]

VALUES: a comma list (1,2,4), or START:STOP:NUM (linspace), or START:STOP:NUM:log (geomspace).
REDUCER: final (default), min, max, mean, amplitude, freq (zero crossings), fft.
--input: a time-varying input of every run, linear between the points T:V (held after the
last), set with its slope at every communication point.
Writes STEM.csv, STEM.parquet (STEM_series.parquet with --series: every run's time series;
STEM.png with --plot-x/--plot-y), prints a report of the failed runs (status, failing FMI
call, FMU log); exits with 1 if any run failed, 2 for a mistake in the command (one line on
stderr), 0 otherwise.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np


def parse_values(text: str):
    if ":" in text:
        parts = text.split(":")
        if len(parts) not in (3, 4) or (len(parts) == 4 and parts[3] != "log"):
            raise ValueError(f"expected a,b,c or START:STOP:NUM or START:STOP:NUM:log, got {text!r}")
        start, stop, num = float(parts[0]), float(parts[1]), int(parts[2])
        if len(parts) > 3 and parts[3] == "log":
            return [float(v) for v in np.geomspace(start, stop, num)]
        return [float(v) for v in np.linspace(start, stop, num)]
    return [_scalar(v) for v in text.split(",")]


def _scalar(text: str):
    t = text.strip()
    if t.lower() in ("true", "false"):
        return t.lower() == "true"
    try:
        return int(t)
    except ValueError:
        return float(t)


def _pair(text: str):
    name, sep, value = text.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    return name.strip(), value.strip()


def parse_signal(text: str):
    """T:V,T:V,... → (times, values)."""
    try:
        points = [tuple(float(x) for x in p.split(":")) for p in text.split(",")]
        if any(len(p) != 2 for p in points):
            raise ValueError
    except ValueError:
        raise ValueError(f"expected T:V,T:V,... (times and values), got {text!r}") from None
    times, values = zip(*points)
    return list(times), list(values)


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, as every other mistake
        raise CommandError(message)


class CommandError(Exception):
    """A mistake in the command: reported in one line, exit status 2."""


def main(argv=None, prog="python -m quatbeam_study") -> int:
    try:
        return _main(argv, prog)
    except (CommandError, KeyError, ValueError, OSError) as e:
        message = e.args[0] if isinstance(e, KeyError) and e.args else str(e)
        print(f"{prog}: error: {message}", file=sys.stderr)
        return 2


def _main(argv, prog) -> int:
    parser = _Parser(prog=prog, description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run a study", formatter_class=argparse.RawDescriptionHelpFormatter,
                         description=__doc__)
    run.add_argument("fmu")
    run.add_argument("--grid", action="append", type=_pair, default=[], metavar="NAME=VALUES")
    run.add_argument("--table", help="CSV of cases: a header of variable names, one run per row")
    run.add_argument("--set", action="append", type=_pair, default=[], metavar="NAME=VALUE",
                     help="a value for every run")
    run.add_argument("--input", action="append", type=_pair, default=[], metavar="NAME=T:V,T:V,...",
                     help="a time-varying input of every run (linear between the points)")
    run.add_argument("--output", action="append", required=True, metavar="NAME[@REDUCER]")
    run.add_argument("--series", action="store_true", help="keep every run's time series (STEM_series.parquet)")
    run.add_argument("--stop", type=float, required=True)
    run.add_argument("--step", type=float, required=True)
    run.add_argument("--skip", type=float, default=0.0, help="reducers see t >= SKIP only")
    run.add_argument("--address", help="scheduler address of a running Dask cluster")
    run.add_argument("--workers", type=int, default=2, help="worker processes of the local cluster")
    run.add_argument("--stall-timeout", type=float, default=600.0, metavar="S",
                     help="report the runs still out as Lost when none finishes for S seconds (default 600)")
    run.add_argument("--serial", action="store_true", help="run in this process, no Dask")
    run.add_argument("--out", default="out/study", help="output stem (default out/study)")
    run.add_argument("--plot-x")
    run.add_argument("--plot-y", action="append")
    run.add_argument("--plot-hue")
    run.add_argument("--logx", action="store_true")
    run.add_argument("--logy", action="store_true")
    run.add_argument("--no-progress", action="store_true")
    ex = sub.add_parser("examples", help="the example studies of docs/parameter-studies.md")
    ex.add_argument("--fmu", default=None)
    ex.add_argument("--img", default="out/studies", help="folder of the figures (default out/studies; the docs' "
                    "copies: cp out/studies/study_*.png docs/img/)")
    ex.add_argument("--data", default="out/studies")
    ex.add_argument("--address")
    ex.add_argument("--workers", type=int, default=2)
    args = parser.parse_args(argv)

    if args.command == "examples":
        from . import examples
        return examples.main(args)

    from .study import grid, read_table, run_study

    if bool(args.grid) == bool(args.table):
        parser.error("give either --grid (one or more) or --table")
    cases = read_table(args.table) if args.table else grid({n: parse_values(v) for n, v in args.grid})
    fixed = {n: _scalar(v) for n, v in args.set}
    inputs = {n: parse_signal(v) for n, v in args.input}
    res = run_study(args.fmu, cases, args.output, stop=args.stop, step=args.step, fixed=fixed, skip=args.skip,
                    scheduler="serial" if args.serial else "dask", address=args.address, workers=args.workers,
                    stall_timeout=args.stall_timeout,
                    progress=not args.no_progress, inputs=inputs, series=args.series)
    plot = None
    if args.plot_x and args.plot_y:
        plot = dict(x=args.plot_x, y=args.plot_y, hue=args.plot_hue, logx=args.logx, logy=args.logy)
    files = res.write(args.out, plot=plot)
    print(res.report())
    print("wrote " + ", ".join(map(str, files)))
    return 1 if len(res.failed) else 0


if __name__ == "__main__":
    sys.exit(main())
