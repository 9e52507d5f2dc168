"""Parameter studies through FMI variables, in parallel on Dask.

    from quatbeam_study import grid, run_study
    cases = grid({"tip.force.z": [-0.5, -1.0], "EI3": [50.0, 100.0]})
    res = run_study("target/fmu/quatbeam.fmu", cases, ["tip.position.z"], stop=1.0, step=1.0,
                    fixed={"static": True})
    res.table            # pandas DataFrame: one row per run, inputs, outputs, status, log
    res.write("out/study")  # out/study.csv, out/study.parquet (+ .png with plot=...)

A study is a list of cases (dicts of FMI variable -> value) run with one `Experiment`. Runs go
to a Dask cluster: a LocalCluster of `workers` single-threaded worker processes by default, or
the scheduler at `address` (`tcp://host:8786`, or a dask.distributed Client). The FMU's bytes
are scattered to every worker once; each worker extracts them once and reuses one instance per
thread with fmi2Reset. `scheduler="serial"` runs the same function in this process, in order.

Nothing is retried: failed runs come back as rows with status (Error, Discard, Fatal, Exception,
or WorkerDied for a worker that crashed, Lost for a run that no worker finished within
the stall timeout), the failing FMI call and the FMU's log, and the other
runs go on. The LocalCluster runs with distributed.scheduler.allowed-failures = 0 so a task whose
worker died is not silently re-run elsewhere; on your own cluster set the same option in the
scheduler's configuration.
"""

from __future__ import annotations

import itertools
import math
import pathlib
import sys
import time
import zipfile
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from quatbeam_fmu.harness import digest as _digest, unpack
from .runner import Experiment, describe_value, is_signal, run_case

META = ["run", "status", "failed_call", "message", "log", "worker", "reused_instance", "wall_s"]


def grid(axes: dict) -> list[dict]:
    """The Cartesian product of {name: values}, the last name varying fastest."""
    names = list(axes)
    return [dict(zip(names, combo)) for combo in itertools.product(*(list(axes[n]) for n in names))]


def read_table(path) -> list[dict]:
    """Cases from a CSV file: a header of FMI variable names, one run per row (an optional
    'run' column is ignored). Values are kept as written: numbers, true/false for Booleans;
    an empty cell leaves the variable at its start value in that run."""
    df = pd.read_csv(path)
    df = df.drop(columns=[c for c in df.columns if c == "run"])
    cases = []
    for row in df.to_dict(orient="records"):
        # an empty cell leaves that variable at its start value for this run
        cases.append({k: (v.item() if hasattr(v, "item") else v) for k, v in row.items()
                      if not (isinstance(v, float) and math.isnan(v))})
    return cases


@dataclass
class StudyResult:
    table: pd.DataFrame
    experiment: Experiment
    wall_s: float
    where: str
    # {column: unit} of the inputs and outputs (from the model description; "Hz" for @freq, @fft)
    units: dict = field(default_factory=dict)
    # with series=True: one row per run and communication point (run, time, the outputs read)
    series: pd.DataFrame | None = None

    @property
    def failed(self) -> pd.DataFrame:
        return self.table[self.table["status"] != "OK"]

    @property
    def ok(self) -> pd.DataFrame:
        return self.table[self.table["status"] == "OK"]

    def report(self) -> str:
        lines = [f"{len(self.table)} runs on {self.where} in {self.wall_s:.2f} s: "
                 f"{len(self.ok)} OK, {len(self.failed)} failed"]
        for _, r in self.failed.iterrows():
            params = ", ".join(f"{k}={r[k]}" for k in self.inputs)
            lines.append(f"  run {r['run']} ({params}): {r['status']} in {r['failed_call'] or '-'}: {r['message']}")
            for line in str(r["log"]).strip().splitlines()[-5:]:
                lines.append(f"      log: {line}")
        return "\n".join(lines)

    @property
    def inputs(self) -> list[str]:
        return [c for c in self.table.columns if c not in META and c not in self.experiment.outputs]

    def write(self, stem, plot: dict | None = None) -> list[pathlib.Path]:
        """Writes <stem>.csv and <stem>.parquet, <stem>_series.parquet if the time series were
        kept, and <stem>.png if plot = dict(x=, y=, hue=) (axes labelled with their units)."""
        stem = pathlib.Path(stem)
        stem.parent.mkdir(parents=True, exist_ok=True)
        out = [stem.with_name(stem.name + ".csv"), stem.with_name(stem.name + ".parquet")]
        self.table.to_csv(out[0], index=False)
        self.table.to_parquet(out[1], index=False)
        if self.series is not None:
            out.append(stem.with_name(stem.name + "_series.parquet"))
            self.series.to_parquet(out[-1], index=False)
        if plot:
            out.append(plot_study(self.table, path=stem.with_name(stem.name + ".png"), units=self.units, **plot))
        return out


def run_study(fmu, cases: list[dict], outputs, stop: float, step: float, fixed: dict | None = None,
              skip: float = 0.0, scheduler: str = "dask", address=None, workers: int = 2,
              progress: bool = True, progress_file=None, inputs: dict | None = None,
              series: bool = False, stall_timeout: float = 600.0) -> StudyResult:
    """Runs every case; returns a StudyResult (rows in case order). `inputs`: time-varying
    inputs of every run {name: (times, values) | function of t}; `series`: keep every run's
    time series (StudyResult.series, written as <stem>_series.parquet). `stall_timeout`
    (Dask only): when no run finishes for this many seconds, the runs still out are reported
    as `Lost` rows and the study returns instead of waiting for ever (a hung worker, a
    cluster with no workers, a scheduler that lost the tasks)."""
    fmu = pathlib.Path(fmu)
    try:
        data = fmu.read_bytes()
    except OSError as e:
        raise FileNotFoundError(f"cannot read the FMU {fmu}: {e.strerror}") from None
    key = _digest(data)
    experiment = Experiment(stop=float(stop), step=float(step), outputs=tuple(outputs), fixed=dict(fixed or {}),
                            skip=float(skip), inputs=dict(inputs or {}), series=bool(series))
    try:
        unpacked = unpack(fmu, data)
    except zipfile.BadZipFile:
        raise ValueError(f"{fmu} is not an FMU (not a zip archive)") from None
    _check(unpacked, fmu, cases, experiment)
    t0 = time.perf_counter()
    bar = _bar(len(cases), progress, progress_file)
    records = []
    if scheduler == "serial":
        where = "this process (serial)"
        for i, case in enumerate(cases):
            records.append(run_case(i, case, experiment, key, data, fmu.name))
            bar.update(1)
    elif scheduler == "dask":
        records, where = _run_dask(cases, experiment, key, data, fmu.name, address, workers, bar, stall_timeout)
    else:
        raise ValueError(f"scheduler must be 'dask' or 'serial', not {scheduler!r}")
    bar.close()
    wall = time.perf_counter() - t0
    records.sort(key=lambda r: r["run"])
    kept = [(r["run"], r.pop("series")) for r in records if "series" in r]
    table = pd.DataFrame.from_records(records)
    ordered = ["run", *dict.fromkeys(k for c in cases for k in c), *experiment.outputs]
    table = table[ordered + [c for c in META if c not in ordered] + [c for c in table.columns if c not in ordered + META]]
    frames = [pd.DataFrame({"run": run, **s}) for run, s in kept]
    series_table = pd.concat(frames, ignore_index=True) if experiment.series and frames else None
    return StudyResult(table, experiment, wall, where, _units(unpacked, table.columns), series_table)


def _units(unpacked, columns) -> dict:
    """{column: unit} of the variables among `columns` (reducers: freq and fft in Hz; a
    variable without a unit: "1")."""
    names = unpacked.variables
    units = {}
    for c in columns:
        name, _, reducer = str(c).partition("@")
        if name in names:
            units[c] = "Hz" if reducer in ("freq", "fft") else (getattr(names[name], "unit", None) or "1")
    return units


def _failed_record(i, cases, experiment, status, message):
    return {"run": i, **{k: describe_value(v) for k, v in cases[i].items()}, "status": status, "failed_call": "",
            "message": message, "log": "", "worker": "", "reused_instance": False, "wall_s": math.nan,
            **{c: math.nan for c in experiment.outputs}}


def _run_dask(cases, experiment, key, data, name, address, workers, bar, stall_timeout):
    import dask
    from dask.distributed import Client, LocalCluster, wait

    cluster = None
    if address is None:
        with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=40)
            client = Client(cluster)
    elif isinstance(address, Client):
        client = address
    else:
        client = Client(address)
    try:
        info = client.scheduler_info()
        where = (f"a local Dask cluster ({len(info['workers'])} worker processes)" if cluster is not None
                 else f"the Dask cluster at {client.scheduler.address} ({len(info['workers'])} workers)")
        blob = client.scatter(data, broadcast=True, hash=False)
        futures = [client.submit(run_case, i, case, experiment, key, blob, name, pure=False, retries=0,
                                 key=f"quatbeam-run-{key}-{i}-{time.time_ns()}")
                   for i, case in enumerate(cases)]
        index = {f.key: i for i, f in enumerate(futures)}
        records = []
        pending = set(futures)
        while pending:
            try:
                done, pending = wait(pending, timeout=stall_timeout, return_when="FIRST_COMPLETED")
            except TimeoutError:  # distributed.wait raises on its timeout instead of returning nothing
                done = set()
            if not done:  # nothing finished within the stall timeout: report what is out, do not hang
                for fut in sorted(pending, key=lambda f: index[f.key]):
                    records.append(_failed_record(
                        index[fut.key], cases, experiment, "Lost",
                        f"no result from {where} within {stall_timeout:g} s (a hung worker or a cluster without "
                        "workers); the run was cancelled"))
                    fut.cancel()
                    bar.update(1)
                break
            for fut in done:
                i = index[fut.key]
                if fut.status == "finished":
                    records.append(fut.result())
                else:  # the task itself failed: a worker died (KilledWorker) or the runner raised
                    exc = fut.exception()
                    status = "WorkerDied" if "KilledWorker" in type(exc).__name__ else "Exception"
                    records.append(_failed_record(i, cases, experiment, status, f"{type(exc).__name__}: {exc}"))
                bar.update(1)
        return records, where
    finally:
        if cluster is not None:
            client.close()
            cluster.close()
        elif not isinstance(address, Client):
            client.close()


def _check(unpacked, fmu, cases, experiment):
    """Unknown names are a mistake in the study, not a run failure: refuse before running
    (messages name the FMU as the caller gave it)."""
    names = unpacked.variables
    given = {k for c in cases for k in c} | set(experiment.fixed) | set(experiment.inputs)
    wrong = sorted(given - set(names))
    wrong += sorted({n for n, _ in experiment.columns()} - set(names))
    if wrong:
        raise KeyError(f"{fmu}: no variables named {', '.join(map(repr, wrong))}")
    settable = {"parameter", "input"}
    bad = sorted(k for k in given if names[k].causality not in settable)
    if bad:
        raise ValueError(f"{fmu}: not parameters or inputs (cannot be set): {', '.join(bad)}")
    signals = {k for c in [*cases, experiment.fixed] for k, v in c.items() if is_signal(v)} | set(experiment.inputs)
    bad = sorted(k for k in signals if names[k].causality != "input" or names[k].type != "Real")
    if bad:
        raise ValueError(f"{fmu}: time-varying values need Real inputs, not: {', '.join(bad)}")


class _NoBar:
    def update(self, n):
        pass

    def close(self):
        pass


def _bar(total, progress, file):
    if not progress:
        return _NoBar()
    from tqdm import tqdm
    return tqdm(total=total, desc="runs", unit="run", file=file or sys.stderr, mininterval=0.2)


def axis_label(column: str, units: dict | None) -> str:
    """'name (unit)'; a column of unknown unit is labelled as it is."""
    unit = (units or {}).get(column)
    return f"{column} ({unit})" if unit else column


def plot_study(table: pd.DataFrame, x: str, y, hue: str | None = None, path=None, logx=False, logy=False,
               title: str | None = None, reference=None, units: dict | None = None):
    """y (a column or a list) against x, one line per value of hue; failed runs as red crosses
    on the x axis. reference: optional callable x -> y drawn dashed (e.g. linear theory).
    units: {column: unit} for the axis labels (StudyResult.units)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ys = [y] if isinstance(y, str) else list(y)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ok = table[table["status"] == "OK"]
    groups = [(None, ok)] if hue is None else list(ok.groupby(hue))
    for col in ys:
        for value, g in groups:
            g = g.sort_values(x)
            unit = f" {units[hue]}" if units and hue in units and units[hue] != "1" else ""
            label = col if hue is None else f"{col}, {hue} = {value:g}{unit}" if isinstance(value, float) \
                else f"{col}, {hue} = {value}{unit}"
            ax.plot(g[x], g[col], "o-", ms=3, lw=1, label=label)
    if reference is not None:
        xs = np.linspace(ok[x].min(), ok[x].max(), 200)
        ax.plot(xs, [reference(v) for v in xs], "k--", lw=0.8, label="linear theory")
    bad = table[table["status"] != "OK"]
    if len(bad):
        ax.plot(bad[x], np.zeros(len(bad)), "rx", label=f"failed runs ({len(bad)})")
    ylabels = {axis_label(c, units) for c in ys}
    ax.set(xlabel=axis_label(x, units), ylabel=ylabels.pop() if len(ylabels) == 1 else "value", title=title or "")
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=120)
        plt.close(fig)
        return pathlib.Path(path)
    return fig
