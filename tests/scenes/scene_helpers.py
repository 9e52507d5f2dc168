"""Helpers of the scene-FMU tests: each scene FMU extracted once (`unzipped`), the hosts' inputs
per scene, a host loop that sets inputs with their slopes, and runs of the library reference
(examples/scene_run.rs) on the same schedule. Instances are quatbeam_fmu's `Slave`; where the
FMUs and scene_run are comes from quatbeam_fmu.artefacts (built if the environment does not
say)."""

import csv
import os
import subprocess
import tempfile

import numpy as np

from quatbeam_fmu import loads
from quatbeam_fmu.artefacts import ROOT, SCENES, fmu_dir, fmu_path, scene_run
from quatbeam_fmu.harness import unpack

__all__ = ["INPUTS", "ROOT", "SCENES", "STEP", "drive", "fmu_dir", "fmu_path", "grid", "library", "library_exact_s6", "nominal",
           "scene_fmu"]


def scene_fmu(scene):
    """The scene's FMU, extracted once per process (quatbeam_fmu.harness.Unpacked)."""
    return unpack(fmu_path(scene))


def grid(stop, dt, t0=0.0):
    """Communication points t_k = t0 + k dt (what fmpy uses), as (t, h) pairs."""
    n = int(round((stop - t0) / dt))
    t = [t0 + k * dt for k in range(n + 1)]
    return [(t[k], t[k + 1] - t[k]) for k in range(n)]


def drive(inst, steps, inputs, names):
    """Runs an initialised instance over `steps` ((t, h) pairs); inputs(t, h) -> {name: (value,
    slope)} set with their slopes before each step. Returns the outputs `names` at t0 and after
    every step (rows)."""
    rows = [inst.get_real(names)]
    for t, h in steps:
        inst.set_inputs(inputs(t, h) if inputs else {})
        inst.fmu.doStep(t, h)
        rows.append(inst.get_real(names))
    return np.array(rows)


def library(scene, steps, inputs, input_names, *options):
    """examples/scene_run on the same schedule: a structured array named like the outputs."""
    with tempfile.TemporaryDirectory() as d:
        sched, out = os.path.join(d, "schedule.csv"), os.path.join(d, "out.csv")
        with open(sched, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t", "h"] + input_names + ["d" + n for n in input_names])
            for t, h in steps:
                ins = inputs(t, h) if inputs else {}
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

def nominal(inputs, h):
    """`inputs` with their secant slopes over the nominal step h, not over the grid's
    t_{k+1} - t_k (which differs from h by round-off)."""
    return lambda t, _h: inputs(t, h)


STEP = {"cantilever": 1e-3, "driven-cantilever": 1e-3, "right-angle": 0.1, "flying-spaghetti": 0.1, "bend-45": 0.25, "spin-up": 0.02,
        "tumbling": 0.01, "nrel5mw-blade": 0.01, "composite-beam": 1.0}
INPUTS = {
    "cantilever": loads.s3_inputs,
    # the root swung about z at 2 rad/s^2 (velocity of the root point zero) under a tip load
    "driven-cantilever": lambda t, h: {"root.angularVelocity.z": (2.0 * t, 2.0), "tip.force.z": (-80.0, 0.0)},
    "right-angle": nominal(loads.s1_inputs, STEP["right-angle"]),
    "flying-spaghetti": nominal(loads.s2_inputs, STEP["flying-spaghetti"]),
    "bend-45": lambda t, h: {"tip.force.z": (600.0 * t, 600.0)},
    "spin-up": loads.s6_inputs(6.0),
    "tumbling": lambda t, h: {},
    # the root held (zero drive inputs: the clamped blade under gravity of BeamDyn's case)
    "nrel5mw-blade": lambda t, h: {},
    # the published tip load of Wang et al. (2017), 150 lbf along z
    "composite-beam": lambda t, h: {"tip.force.z": (667.233242289075, 0.0)},
}
