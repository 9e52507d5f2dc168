"""Helpers of the scene-FMU tests: where the FMUs and the library reference runs are (built if
the environment does not say), instances with a capturing logger, and runs of the library
reference (examples/scene_run.rs) on the schedule a host follows."""

import csv
import ctypes
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from quatbeam_study.fmi import logging_callbacks  # noqa: E402

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
SCENES = ["bend-45", "cantilever", "driven-cantilever", "flying-spaghetti", "right-angle", "spin-up", "tumbling"]
_built = set()


def _cargo(*args):
    subprocess.run(["cargo", *args], cwd=ROOT, check=True)


def fmu_dir():
    """target/fmu with every scene FMU (`cargo xtask fmu --all` unless QUATBEAM_FMU_DIR is set)."""
    if "QUATBEAM_FMU_DIR" in os.environ:
        return pathlib.Path(os.environ["QUATBEAM_FMU_DIR"])
    if "fmu" not in _built:
        _cargo("xtask", "fmu", "--all")  # fresh build: never test a stale FMU
        _built.add("fmu")
    return ROOT / "target" / "fmu"


def fmu_path(scene):
    p = fmu_dir() / f"{scene}.fmu"
    assert p.exists(), f"{p} is missing (cargo xtask fmu --all)"
    return p


def scene_run():
    """examples/scene_run (the library reference runs)."""
    if "QUATBEAM_SCENE_RUN" in os.environ:
        return pathlib.Path(os.environ["QUATBEAM_SCENE_RUN"])
    if "run" not in _built:
        _cargo("build", "--release", "--quiet", "--example", "scene_run")
        _built.add("run")
    return ROOT / "target" / "release" / "examples" / "scene_run"


class Unzipped:
    """A scene FMU extracted once."""

    def __init__(self, scene, unzipdir=None):
        self.scene = scene
        self.path = fmu_path(scene)
        self.md = read_model_description(str(self.path))
        self.dir = unzipdir or extract(str(self.path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.var = {v.name: v for v in self.md.modelVariables}

    def names(self, causality):
        return [v.name for v in self.md.modelVariables if v.causality == causality]


class Instance:
    """An FMU2Slave whose log messages are kept in `.log` as (status, category, message)."""

    def __init__(self, u, name="beam", guid=None):
        self.u, self.md, self.vr = u, u.md, u.vr
        self.log = []
        self.fmu = FMU2Slave(guid=guid or u.md.guid, unzipDirectory=u.dir,
                             modelIdentifier=u.md.coSimulation.modelIdentifier, instanceName=name)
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

    def last(self):
        return self.log[-1][2] if self.log else ""

    def set(self, values):
        for name, x in values.items():
            kind = self.u.var[name].type
            {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger, "Boolean": self.fmu.setBoolean}[kind](
                [self.vr[name]], [x])

    def start(self, params=None, inputs=None, t0=0.0):
        self.fmu.setupExperiment(startTime=t0)
        if params:
            self.set(params)
        self.fmu.enterInitializationMode()
        if inputs:
            self.set(inputs)
        self.fmu.exitInitializationMode()
        return self

    def get(self, names):
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def real_outputs(self):
        return [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]

    def free(self):
        self.fmu.freeInstance()


def grid(stop, dt, t0=0.0):
    """Communication points t_k = t0 + k dt (what fmpy uses), as (t, h) pairs."""
    n = int(round((stop - t0) / dt))
    t = [t0 + k * dt for k in range(n + 1)]
    return [(t[k], t[k + 1] - t[k]) for k in range(n)]


def drive(inst, steps, inputs, names):
    """Runs an initialised instance over `steps` ((t, h) pairs); inputs(t) -> {name: (value,
    slope)} set with their slopes before each step. Returns the outputs `names` at t0 and after
    every step (rows)."""
    rows = [inst.get(names)]
    for t, h in steps:
        ins = inputs(t) if inputs else {}
        if ins:
            refs = [inst.vr[n] for n in ins]
            inst.fmu.setReal(refs, [v for v, _ in ins.values()])
            inst.fmu.setRealInputDerivatives(refs, [1] * len(refs), [d for _, d in ins.values()])
        inst.fmu.doStep(t, h)
        rows.append(inst.get(names))
    return np.array(rows)


def library(scene, steps, inputs, input_names, *options):
    """examples/scene_run on the same schedule: a structured array named like the outputs."""
    with tempfile.TemporaryDirectory() as d:
        sched, out = os.path.join(d, "schedule.csv"), os.path.join(d, "out.csv")
        with open(sched, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t", "h"] + input_names + ["d" + n for n in input_names])
            for t, h in steps:
                ins = inputs(t) if inputs else {}
                vals = [ins.get(n, (0.0, 0.0)) for n in input_names]
                w.writerow([repr(float(t)), repr(float(h))] + [repr(float(v)) for v, _ in vals]
                           + [repr(float(s)) for _, s in vals])
        subprocess.run([str(scene_run()), scene, sched, out, *map(str, options)], check=True)
        return np.genfromtxt(out, delimiter=",", names=True, deletechars="")


def library_exact_s6(h, t_end, ws):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "out.csv")
        subprocess.run([str(scene_run()), "s6-exact", out, "--h", repr(h), "--t-end", repr(t_end), "--ws", repr(ws)],
                       check=True)
        return np.genfromtxt(out, delimiter=",", names=True, deletechars="")


# ------------------------------------------------------------------ the hosts' inputs per scene

def s1_force(t):
    """S1 elbow force F_z (SCENES.md)."""
    return 50.0 * t if t <= 1.0 else (50.0 * (2.0 - t) if t <= 2.0 else 0.0)


def s2_p(t):
    """S2 load history p(t) (SCENES.md)."""
    return 80.0 * t if t <= 2.5 else (400.0 - 80.0 * t if t <= 5.0 else 0.0)


def s6_hub(t, ws, ts=15.0):
    """S6 hub angle, rate and acceleration (SCENES.md)."""
    if t <= ts:
        c, w = (ts / (2 * np.pi)) ** 2, 2 * np.pi / ts
        return (ws / ts * (t * t / 2 + c * (np.cos(w * t) - 1)), ws / ts * (t - c * w * np.sin(w * t)),
                ws / ts * (1 - c * w * w * np.cos(w * t)))
    return ws * (t - ts / 2), ws, 0.0


def _secant(f, h):
    def inputs(t):
        return f(t), (f(t + h) - f(t)) / h
    return inputs


def s1_inputs(h):
    def inputs(t):
        f0, f1 = s1_force(t), s1_force(t + h)
        return {"elbow.force.z": (f0, (f1 - f0) / h)}
    return inputs


def s2_inputs(h):
    def inputs(t):
        p0, p1 = s2_p(t), s2_p(t + h)
        d = (p1 - p0) / h
        return {"endA.force.x": (p0 / 10, d / 10), "endA.moment.y": (p0, d), "endA.moment.z": (p0 / 2, d / 2)}
    return inputs


def s6_inputs(ws, slopes=True):
    def inputs(t):
        _, w, dw = s6_hub(t, ws)
        return {"hub.angularVelocity.z": (float(w), float(dw) if slopes else 0.0)}
    return inputs


STEP = {"cantilever": 1e-3, "driven-cantilever": 1e-3, "right-angle": 0.1, "flying-spaghetti": 0.1, "bend-45": 0.25, "spin-up": 0.02,
        "tumbling": 0.01}
INPUTS = {
    "cantilever": lambda t: {"tip.force.y": (30.0, 0.0), "tip.force.z": (-80.0, 0.0)},
    # the root swung about z at 2 rad/s^2 (velocity of the root point zero) under a tip load
    "driven-cantilever": lambda t: {"root.angularVelocity.z": (2.0 * t, 2.0), "tip.force.z": (-80.0, 0.0)},
    "right-angle": s1_inputs(STEP["right-angle"]),
    "flying-spaghetti": s2_inputs(STEP["flying-spaghetti"]),
    "bend-45": lambda t: {"tip.force.z": (600.0 * t, 600.0)},
    "spin-up": s6_inputs(6.0),
    "tumbling": lambda t: {},
}
