"""Shared fixtures of the FMU tests: the packed FMU, one unzip directory, instances with a
capturing logger, raw FMI calls that return the status instead of raising, and the library
reference run (examples/library_run.rs)."""

import csv
import ctypes
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from quatbeam_study.fmi import logging_callbacks  # noqa: E402

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
INPUTS = ["tip.force.x", "tip.force.y", "tip.force.z", "tip.moment.x", "tip.moment.y", "tip.moment.z"]
S3_FORCE = (0.0, 30.0, -80.0)


def _cargo(*args):
    subprocess.run(["cargo", *args], cwd=ROOT, check=True)


@pytest.fixture(scope="session")
def fmu_path(beam_fmu):
    return beam_fmu


@pytest.fixture(scope="session")
def library_run():
    path = pathlib.Path(os.environ.get("QUATBEAM_LIBRARY_RUN", ROOT / "target" / "release" / "examples" / "library_run"))
    if "QUATBEAM_LIBRARY_RUN" not in os.environ:
        _cargo("build", "--release", "--quiet", "--example", "library_run")
    assert path.exists(), f"{path} is missing"
    return path


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    return extract(str(fmu_path), unzipdir=str(tmp_path_factory.mktemp("fmu")))


@pytest.fixture(scope="session")
def md(fmu_path):
    return read_model_description(str(fmu_path))


@pytest.fixture(scope="session")
def vr(md):
    return {v.name: v.valueReference for v in md.modelVariables}


class Instance:
    """An FMU2Slave whose log messages are kept in `.log` as (status, category, message)."""

    def __init__(self, md, unzipdir, name="beam", guid=None):
        self.md = md
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.log = []
        self.fmu = FMU2Slave(guid=guid or md.guid, unzipDirectory=unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        # one process-wide logger routed by componentEnvironment (quatbeam_study.fmi)
        self.callbacks, self._log_id = logging_callbacks(self)

    def _record(self, status, category, message):
        self.log.append((STATUS[status], category.decode(), message.decode()))

    def instantiate(self):
        self.fmu.instantiate(callbacks=self.callbacks)
        return self

    def raw(self, function, *args):
        """Calls fmi2<function> on this instance and returns the status (no exception)."""
        return STATUS[self.fmu._functions["fmi2" + function](self.fmu.component, *args)]

    def messages(self, status=None):
        return [m for s, _, m in self.log if status is None or s == status]

    def last(self):
        return self.log[-1][2] if self.log else ""

    def start(self, real=None, integer=None, boolean=None, t0=0.0, stop=None, inputs=None):
        f = self.fmu
        f.setupExperiment(startTime=t0, stopTime=stop)
        self.set(real, integer, boolean)
        f.enterInitializationMode()
        if inputs:
            self.set(inputs)
        f.exitInitializationMode()
        return self

    def set(self, real=None, integer=None, boolean=None):
        if real:
            self.fmu.setReal([self.vr[k] for k in real], list(real.values()))
        if integer:
            self.fmu.setInteger([self.vr[k] for k in integer], list(integer.values()))
        if boolean:
            self.fmu.setBoolean([self.vr[k] for k in boolean], list(boolean.values()))

    def get(self, names):
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def outputs(self):
        return [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]

    def free(self):
        self.fmu.freeInstance()


@pytest.fixture
def new(md, unzipdir):
    """Factory of instances, freed at the end of the test."""
    made = []

    def make(name="beam", instantiate=True, guid=None):
        inst = Instance(md, unzipdir, name, guid)
        if instantiate:
            inst.instantiate()
            made.append(inst)
        return inst

    yield make
    for inst in made:
        try:
            inst.free()
        except Exception:
            pass


def fmpy_grid(stop, dt, t0=0.0):
    """The communication points fmpy's simulate_fmu uses: t_k = t0 + k dt, h = t_{k+1} - t_k."""
    n = int(round((stop - t0) / dt))
    t = [t0 + k * dt for k in range(n + 1)]
    return [(t[k], t[k + 1] - t[k]) for k in range(n)]


def write_schedule(path, grid, load):
    """load(t) -> (values[6], slopes[6]) as the host sets them at t."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "h"] + INPUTS + ["d" + n for n in INPUTS])
        for t, h in grid:
            v, d = load(t)
            w.writerow([repr(float(t)), repr(float(h))] + [repr(float(x)) for x in v] + [repr(float(x)) for x in d])


def run_library(exe, grid, load, *options):
    """Runs examples/library_run on the grid; returns a structured array named like the FMU outputs."""
    with tempfile.TemporaryDirectory() as d:
        sched, out = os.path.join(d, "schedule.csv"), os.path.join(d, "out.csv")
        write_schedule(sched, grid, load)
        subprocess.run([str(exe), sched, out, *map(str, options)], check=True)
        return np.genfromtxt(out, delimiter=",", names=True, deletechars="")


def constant(values):
    return lambda t: (list(values), [0.0] * 6)
