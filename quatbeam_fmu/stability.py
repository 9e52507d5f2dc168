"""The stability suite of issue 4: hard cases run through the scene FMUs, their fixed pass
criteria, and the measurements the report tabulates.

Shared by tests/stability/test_stability.py (inside `cargo xtask test`) and report/stability.py
(`cargo xtask stability` → docs/stability.md). Every run is a plain FMI master loop over the
harness's `Slave`: inputs and their slopes set at the left end of each communication step, one
`fmi2DoStep`, all outputs read back.
"""

import math
import pathlib
import time
from dataclasses import dataclass, field

import numpy as np

from . import artefacts
from .harness import Slave, unpack
from .loads import s1_inputs, s2_inputs, s3_inputs, s6_inputs


class SceneFMU:
    """A scene FMU extracted once, run many times (a fresh instance per run)."""

    def __init__(self, name, directory=None):
        self.name = name
        self.path = (pathlib.Path(directory) if directory else artefacts.fmu_dir()) / f"{name}.fmu"
        self.unpacked = unpack(self.path)
        self.vars = self.unpacked.variables

    def outputs(self):
        return self.unpacked.names("output")

    def run(self, h, t_end, start=None, inputs=None, outputs=None):
        """Steps from 0 to t_end with communication step h.

        start: {parameter: value}; inputs(t, h) -> {input: (value, slope)} at the left end of
        each step. Returns a Run; a step the FMU refuses (Discard or Error) ends the run.
        """
        outputs = outputs or self.outputs()
        real_names = [n for n in outputs if self.vars[n].type == "Real"]
        int_names = [n for n in outputs if self.vars[n].type == "Integer"]
        inst = Slave(self.unpacked, self.name)
        fmu, reals, ints = inst.fmu, inst.refs(real_names), inst.refs(int_names)
        rows, failed_at, message = [], None, ""
        wall = time.perf_counter()
        try:
            fmu.setupExperiment(startTime=0.0)
            inst.set(start or {})
            fmu.enterInitializationMode()
            if inputs:
                inst.set({n: x for n, (x, _) in inputs(0.0, h).items()})
            fmu.exitInitializationMode()

            def read(t):
                rows.append([t] + list(fmu.getReal(reals)) + [float(i) for i in fmu.getInteger(ints)])

            read(0.0)
            n = int(round(t_end / h))
            for k in range(n):
                t = k * h
                if inputs:
                    inst.set_inputs(inputs(t, h))
                try:
                    fmu.doStep(t, h)
                except Exception as e:  # fmpy raises on Discard and Error
                    failed_at, message = t, str(e)
                    break
                read((k + 1) * h)
        finally:
            wall = time.perf_counter() - wall
            inst.free()
        data = np.array(rows)
        columns = {"time": data[:, 0]}
        for i, nm in enumerate(real_names + int_names):
            columns[nm] = data[:, i + 1]
        return Run(columns=columns, failed_at=failed_at, message=message, wall=wall, h=h, t_end=t_end)


@dataclass
class Run:
    columns: dict
    failed_at: float
    message: str
    wall: float
    h: float
    t_end: float

    def __getitem__(self, name):
        return self.columns[name]

    @property
    def t(self):
        return self.columns["time"]

    @property
    def ok(self):
        return self.failed_at is None

    def vec(self, prefix):
        return np.stack([self.columns[f"{prefix}.{c}"] for c in "xyz"], axis=1)

    def after(self, t0):
        return self.t >= t0 - 1e-9

    def steps(self):
        return len(self.t) - 1

    def iterations_per_step(self):
        """Newton iterations per internal step (per communication step without solver.steps)."""
        it = self.columns["solver.iterations"][1:]
        st = self.columns.get("solver.steps")
        internal = st[1:].sum() if st is not None else len(it)
        return it.sum() / max(internal, 1), it.max() if len(it) else 0

    def energy(self):
        c = self.columns
        return c["energy.total"] if "energy.total" in c else c["energy.kinetic"] + c["energy.strain"]

    def energy_drift(self, t0):
        """max |E - E(t0)| / E(t0) over t >= t0."""
        e = self.energy()[self.after(t0)]
        return float(np.max(np.abs(e - e[0])) / abs(e[0]))

    def largest_energy_rise(self, t0):
        """Largest energy increase between consecutive outputs after t0, relative to E(t0)."""
        e = self.energy()[self.after(t0)]
        return float(np.max(np.diff(e)) / abs(e[0])) if len(e) > 1 else 0.0

    def momentum_drift(self, which, t0, scale=None):
        """max |p - p(t0)| / scale over t >= t0 (scale: |p(t0)| unless given)."""
        p = self.vec(f"momentum.{which}")[self.after(t0)]
        s = scale if scale is not None else np.linalg.norm(p[0])
        return float(np.max(np.linalg.norm(p - p[0], axis=1)) / s)

    def quaternion_error(self):
        if "solver.quaternionNormError" in self.columns:
            return float(np.max(self.columns["solver.quaternionNormError"]))
        # the cantilever's interface has no such output: | |q| - 1 | of its tip quaternion
        q = np.stack([self.columns[f"tip.orientation.{c}"] for c in "wxyz"], axis=1)
        return float(np.max(np.abs(np.linalg.norm(q, axis=1) - 1.0)))


# ------------------------------------------------------------------ the cases

@dataclass
class Case:
    """One run of the suite and its pass criteria."""
    key: str
    group: str
    scene: str
    h: float
    t_end: float
    t_short: float
    start: dict = field(default_factory=dict)
    inputs: object = None
    expect_ok: bool = True  # False: a known failure to report (trapezoidal scheme A)
    label: str = ""


def scheme(kind):
    return {"B": {"scheme": 0}, "A": {"scheme": 1, "beta": 0.5, "gamma": 0.5},
            "A0.6": {"scheme": 1, "beta": 0.6, "gamma": 0.6}}[kind]


SCHEME_NAMES = {"B": "B (midpoint)", "A": "A trapezoidal (1/2, 1/2)", "A0.6": "A dissipative (0.6, 0.6)"}


def cases():
    out = []
    # (a) S2 flying spaghetti at h = 0.1, 0.2, 0.5 to t = 100, scheme B and scheme A
    for h in (0.1, 0.2, 0.5):
        for k in ("B", "A", "A0.6"):
            out.append(Case(f"a-S2-{k}-h{h}", "a", "flying-spaghetti", h, 100.0, 30.0,
                            {**scheme(k), "maxStep": h, "endA.schedule": 0.0}, s2_inputs,
                            expect_ok=(k != "A" or h < 0.2), label=f"S2, scheme {SCHEME_NAMES[k]}, h = {h}"))
    # (b) S1 to t = 200 at h = 0.25 and 0.5
    for h in (0.25, 0.5):
        for k in ("B", "A", "A0.6"):
            out.append(Case(f"b-S1-{k}-h{h}", "b", "right-angle", h, 200.0, 50.0,
                            {**scheme(k), "maxStep": h, "elbow.schedule": 0.0}, s1_inputs,
                            expect_ok=(k != "A"), label=f"S1, scheme {SCHEME_NAMES[k]}, h = {h}"))
    # (c) S3 stiff rod: maxStep 1e-2, 5e-3, 2e-3, 8 to 32 elements, output every 1e-2 s
    for n in (8, 16, 32):
        for ms in (1e-2, 5e-3, 2e-3):
            out.append(Case(f"c-S3-n{n}-dt{ms}", "c", "cantilever", 1e-2, 1.0, 0.2,
                            {"elements": n, "maxStep": ms}, s3_inputs,
                            label=f"S3, {n} elements, maxStep = {ms}"))
    # (d) free rod tumbling at 50 rad/s (and 5 rad/s about its axis) for 100 turns
    turns = 100 * 2 * math.pi / 50.0
    for h in (0.01, 0.005):
        out.append(Case(f"d-tumble-h{h}", "d", "tumbling", h, turns, turns / 10,
                        {"maxStep": h}, None, label=f"tumbling rod, 50 rad/s, h = {h}"))
    # (e) S6 spin-up at w_s = 6 and 10 rad/s, hub rate input with slopes
    for ws in (6.0, 10.0):
        out.append(Case(f"e-S6-ws{ws:g}", "e", "spin-up", 0.02, 40.0, 22.0, {"hub.schedule": 0.0}, s6_inputs(ws),
                        label=f"S6 spin-up, w_s = {ws:g} rad/s, h = 0.02"))
    # (f) rotation increments near zero and near pi per step (tumbling rod)
    w = np.array([0.1, 0.0, 1.0])
    out.append(Case("f-tiny", "f", "tumbling", 0.01, 2.0, 2.0,
                    {"initial.angularVelocity.x": 1e-9 * w[0], "initial.angularVelocity.z": 1e-9 * w[2],
                     "maxStep": 0.01}, None, label="tumbling rod, 1e-11 rad per step"))
    for rate, limit, key in ((2.8, 2.9, "f-2.8"), (3.1, 1.0, "f-3.1-split")):
        h = rate / 50.25
        out.append(Case(key, "f", "tumbling", h, 2.0, 2.0,
                        {"initial.angularVelocity.x": 0.0, "initial.angularVelocity.z": 50.25,
                         "maxStep": h, "maxRotationPerStep": limit}, None,
                        label=f"tumbling rod, {rate} rad per communication step, rotation limit {limit} rad"))
    return out


# ------------------------------------------------------------------ measurements and criteria

#: The fixed pass criteria (also printed in docs/stability.md).
CRITERIA = {
    "q": ("| |q| - 1 | over every stored quaternion (tip quaternion for S3)", 1e-12),
    "energy": ("energy drift of the unloaded phase, max |E - E0| / E0 (scheme B)", 1e-7),
    "rise": ("largest energy rise between outputs, relative, dissipative beta-gamma", 1e-8),
    "p": ("linear momentum drift where no load acts, relative", 1e-12),
    "L": ("angular momentum drift where no load acts, relative (not an invariant of scheme B: bounded, shrinking with h)", 2e-2),
    "work": ("S3: drift of T + U - F.u (constant dead load) relative to max |F.u|", 1e-7),
    "lag": ("S6: tip deflection relative to the chord during the spin-up, / L", 0.1),
    "after": ("S6: tip deflection relative to the chord after the spin-up, / L", 0.01),
    "grow": ("S6: last-window deflection over the previous window", 1.05),
    "rigid": ("near-zero rotation: end position against the rigid rotation, m", 1e-12),
}

#: Start of the unloaded phase per group.
UNLOADED = {"a": 5.0, "b": 2.0, "d": 0.0, "f": 0.0}


def rot(w, t):
    """Rotation matrix of the rotation vector w t (Rodrigues)."""
    th = np.asarray(w, float) * t
    a = np.linalg.norm(th)
    if a < 1e-300:
        return np.eye(3)
    k = th / a
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K


def measure(case, run):
    """The numbers of one run: what the tables show and the criteria judge."""
    m = {"ok": run.ok, "failed_at": run.failed_at, "steps": run.steps(), "wall": run.wall,
         "q": run.quaternion_error() if len(run.t) else float("nan")}
    if "solver.iterations" in run.columns and run.steps() > 0:
        it = run["solver.iterations"][1:]
        if "solver.steps" in run.columns:
            internal = run["solver.steps"][1:]
        else:  # the cantilever reports no step count: H / maxStep internal steps per fmi2DoStep
            internal = np.full(len(it), max(1, round(case.h / case.start.get("maxStep", case.h))))
        m["it_mean"] = float(it.sum() / max(internal.sum(), 1))
        m["it_max"] = float(np.max(it / np.maximum(internal, 1)))
        m["halvings"] = float(run["solver.halvings"].sum()) if "solver.halvings" in run.columns else None
    if not run.ok or run.steps() == 0:
        return m
    t0 = UNLOADED.get(case.group)
    if t0 is not None:
        m["energy"] = run.energy_drift(t0)
        m["rise"] = run.largest_energy_rise(t0)
        if "momentum.linear.x" in run.columns:
            p = run.vec("momentum.linear")[run.after(t0)]
            mass = 0.616538 if case.scene == "tumbling" else 10.0
            scale = max(np.linalg.norm(p[0]), math.sqrt(2 * mass * run["energy.kinetic"][run.after(t0)][0]))
            m["p"] = run.momentum_drift("linear", t0, scale=scale)
            m["L"] = run.momentum_drift("angular", t0)
    if case.group == "c":
        F = np.array([0.0, 30.0, -80.0])
        work = (run.vec("tip.position") - [1.0, 0.0, 0.0]) @ F
        e = run["energy.kinetic"] + run["energy.strain"] - work
        m["work"] = float(np.max(np.abs(e - e[0])) / np.max(np.abs(work)))
        m["tip_disp"] = float(np.max(np.linalg.norm(run.vec("tip.position") - [1.0, 0.0, 0.0], axis=1)))
    if case.group == "e":
        y, t = np.abs(run["tip.relative.position.y"]) / 10.0, run.t
        end = t[-1]
        mid = 15.0 + (end - 15.0) / 2
        m["lag"] = float(y[t < 15.0].max())
        m["after"] = float(y[t >= 15.0].max())
        m["grow"] = float(y[t >= mid].max() / max(y[(t >= 15.0) & (t < mid)].max(), 1e-300))
    if case.key == "f-tiny":
        w = [case.start["initial.angularVelocity.x"], 0.0, case.start["initial.angularVelocity.z"]]
        rb = run.vec("endB.position")
        m["rigid"] = float(max(np.linalg.norm(rb[k] - rot(w, t) @ [0.5, 0.0, 0.0]) for k, t in enumerate(run.t)))
    return m


def judge(case, m):
    """[(criterion key, value, limit, passed)] for one run; trapezoidal scheme A is reported,
    not judged (docs/theory.md section 9: its failures are a finding)."""
    if case.start.get("scheme") == 1 and case.start.get("beta") == 0.5:
        return []
    out = [("ok", 0.0 if m["ok"] else 1.0, 0.0, m["ok"])]
    if not m["ok"]:
        return out
    keys = ["q"]
    dissipative = case.start.get("scheme") == 1
    if case.group in ("a", "b", "d", "f"):
        keys.append("rise" if dissipative else "energy")
    if "p" in m:
        keys.append("p")
        if not dissipative:
            keys.append("L")
    keys += [k for k in ("work", "lag", "after", "grow", "rigid") if k in m]
    for k in keys:
        lim = CRITERIA[k][1]
        out.append((k, m[k], lim, bool(m[k] <= lim)))
    return out


def trends(measured):
    """Cross-run criteria: scheme B's angular momentum drift shrinks with h (S2, tumbling)."""
    out = []
    for prefix, label in (("a-S2-B-h", "S2 scheme B"), ("d-tumble-h", "tumbling rod")):
        pts = sorted((c.h, m["L"]) for c, m in measured if c.key.startswith(prefix) and "L" in m)
        if len(pts) >= 2:
            ok = all(a[1] < b[1] for a, b in zip(pts, pts[1:]))
            out.append((f"{label}: angular momentum drift shrinks with h", pts, ok))
    return out
