"""One run of a study, as executed on a Dask worker (or in-process for the serial path).

Each worker process extracts the FMU once (cached by content digest) and keeps one instance per
thread, reused across runs with fmi2Reset. A failed run frees its instance (the next run on that
worker instantiates afresh), so a failure cannot leak into the runs after it. Nothing is retried:
the failure comes back as a record with the FMI status, the failing call, and the FMU's log.
"""

from __future__ import annotations

import os
import socket
import threading
import time
import traceback
from dataclasses import dataclass, field

import numpy as np

from . import analysis
from quatbeam_fmu.harness import STATUS, FMICallException, Slave, unpack
from quatbeam_fmu.master import as_signal


@dataclass(frozen=True)
class Experiment:
    """What every run of a study does: its values are set as start values (parameters and
    inputs, before fmi2EnterInitializationMode; such inputs stay held), then the FMU is stepped
    from 0 to `stop` in communication steps `step`; `outputs` are read at every communication
    point (incl. t = 0) and reduced per `name@reducer` (default: the final value).

    Time-varying inputs: `inputs` {name: (times, values) | function of t} for every run, or a
    case value of that form for one run; each is set at every communication point with its
    slope over the step (fmi2SetRealInputDerivatives: linear between the points, as
    quatbeam_fmu.master does). `series`: keep each run's time series of the outputs."""
    stop: float
    step: float
    outputs: tuple
    fixed: dict = field(default_factory=dict)
    skip: float = 0.0            # reducers see only t >= skip (e.g. drop a start transient)
    inputs: dict = field(default_factory=dict)
    series: bool = False

    def columns(self):
        return [analysis.split(c) for c in self.outputs]


def is_signal(value) -> bool:
    """A time-varying input value: a function of t or a (times, values) pair."""
    return callable(value) or (isinstance(value, (tuple, list)) and len(value) == 2
                               and all(isinstance(v, (tuple, list, np.ndarray)) for v in value))


def describe_value(value):
    """A case value as the study table shows it (signals as text)."""
    if callable(value):
        return f"function {getattr(value, '__name__', type(value).__name__)}"
    if is_signal(value):
        return "table " + " ".join(f"{t:g}:{v:g}" for t, v in zip(*value))
    return value


_CACHE: dict = {}
_LOCK = threading.Lock()


def _instance(digest: str, data, path_hint: str):
    key = (digest, threading.get_ident())
    with _LOCK:
        entry = _CACHE.get(key)
        if entry is None:
            unpacked = unpack(path_hint, data() if callable(data) else data)
            entry = _CACHE[key] = {"unpacked": unpacked, "slave": None, "runs": 0}
    if entry["slave"] is None:
        entry["slave"] = Slave(entry["unpacked"], f"study-{os.getpid()}")
    else:
        entry["slave"].reset()
    entry["runs"] += 1
    return entry


def run_case(run: int, values: dict, experiment: Experiment, digest: str, data=None, path_hint: str = "model.fmu"):
    """Runs one case; returns a flat record (never raises for an FMI failure)."""
    t_wall = time.perf_counter()
    record = {"run": run, **{k: describe_value(v) for k, v in values.items()}, "status": "OK", "failed_call": "",
              "message": "", "log": "",
              "worker": f"{socket.gethostname()}:{os.getpid()}", "reused_instance": False}
    entry = _instance(digest, data, path_hint)
    slave = entry["slave"]
    record["reused_instance"] = entry["runs"] > 1
    cols = experiment.columns()
    names = sorted({name for name, _ in cols})
    merged = {**experiment.fixed, **values}
    signals = {k: as_signal(k, v) for k, v in {**experiment.inputs, **merged}.items() if is_signal(v)}
    held = {k: v for k, v in merged.items() if k not in signals}
    try:
        slave.start(held, inputs={k: u(0.0) for k, u in signals.items()}, stop=experiment.stop)
        refs = slave.refs(names)
        types = {slave.vars[n].type for n in names}
        read = (lambda: slave.fmu.getReal(refs)) if types == {"Real"} else (lambda: slave.get(names))
        n = int(round(experiment.stop / experiment.step))
        series = np.empty((n + 1, len(names)))
        times = np.arange(n + 1) * experiment.step
        series[0] = read()
        h = experiment.step
        for k in range(n):
            t = k * h
            if signals:
                slave.set_inputs({name: (u(t), (u(t + h) - u(t)) / h) for name, u in signals.items()})
            slave.step(t, h)
            series[k + 1] = read()
        if experiment.series:
            record["series"] = {"time": times, **{name: series[:, i].copy() for i, name in enumerate(names)}}
        sel = times >= experiment.skip
        for column, (name, reducer) in zip(experiment.outputs, cols):
            y = series[sel, names.index(name)]
            record[column] = analysis.REDUCERS[reducer](times[sel], y)
        record["log"] = slave.log_text()
    except FMICallException as e:
        record.update(status=STATUS[e.status] if 0 <= e.status < len(STATUS) else str(e.status),
                      failed_call=e.function, message=str(e), log=slave.log_text())
        _drop(entry)
    except Exception as e:  # a bad name or type in the table, a reducer failing: reported too
        record.update(status="Exception", failed_call="", message=f"{type(e).__name__}: {e}",
                      log=slave.log_text() + "\n" + traceback.format_exc(limit=3))
        _drop(entry)
    for column in experiment.outputs:
        record.setdefault(column, float("nan"))
    record["wall_s"] = time.perf_counter() - t_wall
    return record


def _drop(entry):
    slave, entry["slave"] = entry["slave"], None
    if slave is not None:
        slave.free()
