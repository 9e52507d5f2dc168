"""The work-precision report from a fresh clone: quatbeam sweeps, peer runs, tables and plots.

    bash report/run.sh [--quick | --targets] [options]          (creates .venv-report, then runs this)
    .venv-report/bin/python report/run.py [--quick | --targets] [--only quatbeam,exudyn,elastica,bench,fmi] [--report-only]

Full run: raw records in target/perf/*.jsonl (+ fmi_overhead.json), docs/performance.md and docs/img/perf_*.png.
--scenes s2 (with --only quatbeam): run only these quatbeam sweeps; the other records in the
output folder are kept, and the report is remade from all of them.
--quick: a reduced sweep on a short horizon (S3/S3r to 0.05 s, S1 to t = 3, S2 to t = 6) with cheaper
references, written to target/perf-quick/ (its performance.md and img/ included); minutes.
--targets: the speed and accuracy targets of issues 13 and 12 in one short run (target/perf-targets/,
its performance.md and img/ included; about 10 min): the references as in the full run, the quatbeam
grids restricted to what finds the Pareto fronts near 1e-2, 1e-3 (S3) and 1e-2 to 1e-4 (S1), the
error-controlled runs (S1, S2, S3r, S3) with the fixed-step grids they are compared with, the
default FMU's discretisation, Exudyn's cells near its fronts (no PyElastica), and the FMU per-step
cost; with --base, the base version's sweep on the same S3 and S1 grids and its FMU, alternating.
--base DIR: binaries of an earlier version (DIR/sweep, DIR/fmu_step, DIR/quatbeam.fmu, DIR/label.txt),
made by report/build_base.sh COMMIT.
"""

import argparse
import datetime
import json
import math
import os
import platform
import hashlib
import shlex
import shutil
import subprocess
import sys
import time

from quatbeam_report import common

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def grid(scene, orders_elements_steps, scheme="mid", tag="sweep", **extra):
    cells = []
    for order, elements, steps in orders_elements_steps:
        for el in elements:
            for h in steps:
                cells.append(dict(scene=scene, el=el, order=order, h=h, scheme=scheme, tag=tag, **extra))
    return cells


SCENES = ("s3", "s3r", "s1", "s2")


def quatbeam_cells(quick):
    c = []
    if quick:
        c += [dict(scene="s3", el=8, order=4, h=2.5e-5, tag="reference"),
              dict(scene="s3", el=8, order=4, h=5e-5, tag="refcheck-step"),
              dict(scene="s3", el=4, order=4, h=2.5e-5, tag="refcheck-mesh")]
        c += grid("s3", [(2, [2, 4], [4e-3, 1e-3]), (4, [2], [1e-3, 5e-4])])
        c += [dict(scene="s3r", el=8, order=4, h=2.5e-5, tag="reference"),
              dict(scene="s3r", el=8, order=4, h=5e-5, tag="refcheck-step"),
              dict(scene="s3r", el=4, order=4, h=2.5e-5, tag="refcheck-mesh")]
        c += grid("s3r", [(2, [4], [1e-3]), (4, [2], [2e-3, 1e-3])])
        c += [dict(scene="s1", el=10, order=3, h=0.01, tag="reference"),
              dict(scene="s1", el=10, order=3, h=0.02, tag="refcheck-step"),
              dict(scene="s1", el=5, order=3, h=0.01, tag="refcheck-mesh")]
        c += grid("s1", [(2, [4], [0.1, 0.05]), (3, [2], [0.1])])
        c += [dict(scene="s2", el=4, order=4, h=0.0125, tol=1e-10, tag="reference"),
              dict(scene="s2", el=4, order=4, h=0.025, tol=1e-10, tag="refcheck-step"),
              dict(scene="s2", el=2, order=4, h=0.0125, tol=1e-10, tag="refcheck-mesh")]
        c += grid("s2", [(2, [2], [0.1]), (3, [2], [0.1, 0.05])])
        c.append(dict(scene="s2", el=2, order=3, h=0.1, qp=4, tag="published"))
        return c + adaptive_cells(True)
    # --- S3, step load. The step excites bending modes far above the first, so the time
    # error of every scheme converges slowly (pre-asymptotic, about first order in h for the
    # maximum over 1 s): the reference needs a very small step; the study of its accuracy is
    # the refcheck family (same mesh, h doubled four times) and a mesh check at its step.
    c.append(dict(scene="s3", el=16, order=4, h=7.8125e-6, tag="reference"))
    c += [dict(scene="s3", el=16, order=4, h=h, tag="refcheck-step") for h in (1.5625e-5, 3.125e-5, 6.25e-5, 1.25e-4)]
    c.append(dict(scene="s3", el=8, order=4, h=7.8125e-6, tag="refcheck-mesh"))
    c += grid("s3", [
        (1, [4, 8, 16, 32, 64], [4e-3, 2e-3, 1e-3, 5e-4]),
        (2, [2, 4, 8, 16, 32], [4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4]),
        (3, [2, 4, 8], [4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4]),
        (3, [16], [1e-3, 5e-4, 2.5e-4]),
        (4, [1, 2, 4, 8], [1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4]),
        (4, [1, 2, 4], [6.25e-5, 3.125e-5, 1.5625e-5]),
        (4, [16], [1e-3, 5e-4, 2.5e-4]),
    ])
    for scheme in ("bg:0.5:0.5", "bg:0.6:0.6"):
        c += grid("s3", [(2, [4, 8], [2e-3, 1e-3, 5e-4]), (4, [2], [2e-3, 1e-3, 5e-4])], scheme=scheme)
    # a looser Newton tolerance (Exudyn's 1e-6) on cheap cells
    c += grid("s3", [(2, [2, 4], [4e-3, 2e-3, 1e-3]), (4, [2], [2e-3, 1e-3])], tol=1e-6)
    # --- S3r, smooth ramp: the scheme's true order shows
    c.append(dict(scene="s3r", el=8, order=4, h=3.125e-5, tag="reference"))
    c += [dict(scene="s3r", el=8, order=4, h=h, tag="refcheck-step") for h in (6.25e-5, 1.25e-4, 2.5e-4)]
    c.append(dict(scene="s3r", el=4, order=4, h=3.125e-5, tag="refcheck-mesh"))
    c += grid("s3r", [
        (1, [8, 16, 32], [2e-3, 1e-3, 5e-4]),
        (2, [2, 4, 8], [8e-3, 4e-3, 2e-3, 1e-3, 5e-4]),
        (3, [1, 2, 4], [8e-3, 4e-3, 2e-3, 1e-3, 5e-4]),
        (4, [1, 2, 4], [1e-2, 8e-3, 4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4]),
    ])
    # --- S1, right-angle cantilever (elements per leg)
    c.append(dict(scene="s1", el=20, order=3, h=0.005, tag="reference"))
    c.append(dict(scene="s1", el=20, order=3, h=0.01, tag="refcheck-step"))
    c.append(dict(scene="s1", el=10, order=3, h=0.005, tag="refcheck-mesh"))
    c += grid("s1", [
        (1, [4, 8, 16, 32], [0.1, 0.05]),
        (2, [2, 4, 8, 16], [0.25, 0.2, 0.1, 0.05, 0.025]),
        (3, [1, 2, 4, 8], [0.25, 0.2, 0.1, 0.05, 0.025]),
        (4, [1, 2, 4], [0.25, 0.2, 0.1, 0.05, 0.025, 0.0125]),
    ])
    c += grid("s1", [(2, [2, 4], [0.2, 0.1]), (3, [2], [0.2, 0.1])], tol=1e-6)
    # --- S2, flying spaghetti (free flight to t = 30). A convergence check (4 el x order 4 at
    # h = 7.8e-4 against 8 el x order 4) showed: the step error dominates (second order: the
    # trajectory error over 30 s is 1.5e-4 at h = 3.1e-3, 3.1e-5 at 1.6e-3 on 4 x 4); the mesh
    # error of 4 x 4 is 6e-5 and falls about 28x per halving of the element size; the Newton
    # tolerance 1e-8 alone moves the trajectory by 5e-6 at h = 7.8e-4 (so 1e-10 for the
    # reference family). Reference: 8 el x order 4 at h = 2.5 / 6400, tolerance 1e-10 (~20 s).
    c.append(dict(scene="s2", el=8, order=4, h=3.90625e-4, tol=1e-10, tag="reference"))
    c += [dict(scene="s2", el=8, order=4, h=h, tol=1e-10, tag="refcheck-step") for h in (7.8125e-4, 1.5625e-3, 3.125e-3)]
    c.append(dict(scene="s2", el=4, order=4, h=3.90625e-4, tol=1e-10, tag="refcheck-mesh"))
    # the grid: library default quadrature (reduced, `order` points per element); every step
    # divides 2.5 (the load breaks) except 0.2, which divides neither 2.5 nor the output interval
    c += grid("s2", [
        (2, [1, 2, 4, 8], [0.2, 0.1, 0.05, 0.025, 0.0125]),
        (3, [1, 2, 4, 8], [0.2, 0.1, 0.05, 0.025, 0.0125, 6.25e-3]),
        (4, [1, 2, 4, 8], [0.2, 0.1, 0.05, 0.025, 0.0125, 6.25e-3]),
        (4, [2, 4], [3.125e-3]),
        (4, [4], [1.5625e-3]),
    ])
    # as published (Zupan & Zupan): 2 elements of order 3 with 4 Gauss points each
    c += grid("s2", [(3, [2], [0.2, 0.1, 0.05, 0.025, 0.0125])], tag="published", qp=4)
    # non-dissipative and dissipative beta-gamma (Newmark) on the published set-up (a free beam
    # needs full integration for its initial acceleration)
    c += grid("s2", [(3, [2], [0.1, 0.05])], scheme="bg:0.5:0.5", qp=4)
    c += grid("s2", [(3, [2], [0.1])], scheme="bg:0.6:0.6", qp=4)
    c += grid("s2", [(3, [2], [0.1, 0.05]), (4, [4], [0.05, 0.025])], tol=1e-6)
    return c + adaptive_fixed_cells(c) + adaptive_cells(False)


# error-controlled runs (issue 12): per scene the meshes (elements, order, Gauss points or None for
# the library's reduced rule) and the step tolerances; the largest step is the output interval (the
# runs advance one output interval per call, as an FMU host with communication steps at the output
# times). S2 with full integration: with the reduced rule a free beam's mass matrix is singular and
# the error control fails at the first step (docs/accuracy.md). S3 (a step load into the stiff rod)
# on coarse meshes only: on finer ones the estimate resolves the modes the step load excites
# (docs/accuracy.md, "A host's tolerance"), hundreds of thousands of steps per second.
ADAPTIVE = {
    "s1": ([(4, 2, None), (2, 4, None)], [1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6]),
    "s2": ([(2, 4, 5), (4, 4, 5)], [1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6]),
    "s3r": ([(1, 4, None), (2, 4, None)], [1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5]),
    "s3": ([(2, 2, None), (1, 4, None)], [1e-2, 3e-3, 1e-3, 3e-4, 1e-4]),
}
# the output interval of examples/sweep.rs: the largest step of the error-controlled runs
OUTPUT_DT = {"s1": 0.1, "s2": 0.1, "s3r": 1e-3, "s3": 1e-3}
# the fixed steps the error-controlled runs are compared with (per scene, on their meshes)
ADAPTIVE_FIXED_STEPS = {
    "s1": [0.25, 0.2, 0.1, 0.05, 0.025, 0.0125],
    "s2": [0.1, 0.05, 0.025, 0.0125, 6.25e-3, 3.125e-3, 1.5625e-3],
    "s3r": [8e-3, 4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4],
    "s3": [4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4],
}


# the time reference of each error-controlled mesh: fixed steps h and 2h on the same mesh (Newton
# tolerance 1e-10) with the same inputs (linear over each output interval), Richardson-extrapolated by the analysis: the time error alone of the adaptive
# runs (tolerance proportionality and the estimate's honesty concern the time error; the error
# against the converged reference adds the mesh's)
TIME_REFERENCE_STEP = {"s1": 1e-3, "s2": 5e-4, "s3r": 1.25e-5, "s3": 1.25e-5}


def with_qp(cell, qp):
    return dict(cell, qp=qp) if qp else cell


def adaptive_cells(quick):
    c = []
    for scene, (meshes, tols) in ADAPTIVE.items():
        if quick:
            meshes, tols = meshes[:1], tols[2:7:2]
        for el, order, qp in meshes:
            for tol in tols:
                c.append(with_qp(dict(scene=scene, el=el, order=order, h=OUTPUT_DT[scene], step_tol=tol, tag="adaptive"), qp))
            for k in (1, 2):
                h = TIME_REFERENCE_STEP[scene] * k * (8 if quick else 1)
                c.append(with_qp(dict(scene=scene, el=el, order=order, h=h, tol=1e-10, host_inputs=1, tag="timeref"), qp))
    return c


def adaptive_fixed_cells(have=()):
    """The fixed-step cells on the error-controlled runs' meshes, less those in `have`."""
    key = lambda x: (x["scene"], x["el"], x["order"], x["h"], x.get("qp"), x.get("scheme", "mid"), x.get("tol"))
    seen = {key(x) for x in have}
    c = []
    for scene, (meshes, _) in ADAPTIVE.items():
        for el, order, qp in meshes:
            for h in ADAPTIVE_FIXED_STEPS[scene]:
                x = with_qp(dict(scene=scene, el=el, order=order, h=h, scheme="mid", tag="sweep"), qp)
                if key(x) not in seen:
                    seen.add(key(x))
                    c.append(x)
    return c


def default_fmu_cell(log):
    """The default FMU's discretisation (the built-in scene, scenes/cantilever.xml: S3, at its start
    values, its accuracy table applied: `cargo bench --bench fmu_step -- --discretisation`) as a
    sweep cell tagged `default-fmu`; the FMU lands on every 1 ms communication point, so a maxStep
    above 1 ms steps at 1 ms (one that does not divide it at 1 ms / ceil(1 ms / maxStep)); with a
    step tolerance the cell is error-controlled with the communication step as its largest step."""
    r = sh(["cargo", "bench", "--bench", "fmu_step", "--", "--discretisation"], log, capture_output=True, text=True)
    d = json.loads(r.stdout.strip().splitlines()[-1])
    comm = 1e-3
    h = comm / math.ceil(comm / min(d["max_step"], comm) * (1 - 1e-12))
    cell = dict(scene="s3", el=d["elements"], order=d["order"], h=h, tag="default-fmu")
    if d["step_tolerance"] > 0:
        cell.update(step_tol=d["step_tolerance"], h=min(d["max_step"], comm))
    return cell


def targets_quatbeam_cells():
    """The --targets run: the references as in the full run, the grids near the targets' levels."""
    full = quatbeam_cells(False)
    c = [x for x in full if x["tag"] != "sweep" and x["tag"] not in ("published",)]
    # S3 near 1e-2 and 1e-3 (the full run's fronts: 2-8 el. P2 at 4e-3 to 2.5e-4, P3 and P4 below)
    c += grid("s3", [
        (2, [2, 4, 8], [4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4]),
        (3, [2, 4], [2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4]),
        (4, [1, 2, 4], [2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4, 6.25e-5]),
    ])
    # S1 near 1e-2 to 1e-4
    c += grid("s1", [
        (2, [2, 4, 8], [0.25, 0.2, 0.1, 0.05, 0.025]),
        (3, [1, 2, 4], [0.2, 0.1, 0.05, 0.025]),
        (4, [1, 2, 4], [0.1, 0.05, 0.025, 0.0125]),
    ])
    # the fixed steps of the meshes the adaptive runs use, for the cost at equal error
    return c + adaptive_fixed_cells(c)


def targets_exudyn_cells():
    """Exudyn near its fronts (the full run's): S3 at 1e-2 (16 el, 1 ms) with the cheaper runs that
    miss it and its most accurate run (64 el, 0.25 ms); S1 at 1e-2 and 1e-3 likewise."""
    s3 = [(8, 1e-3), (8, 2e-3), (16, 1e-3), (32, 1e-3), (32, 5e-4), (64, 2.5e-4)]
    s1 = [(8, 0.25), (16, 0.25), (16, 0.1), (16, 0.05), (32, 0.05), (32, 0.025)]
    return [dict(scene="s3", el=el, h=h) for el, h in s3] + [dict(scene="s1", el=el, h=h) for el, h in s1]


def exudyn_cells(quick):
    if quick:
        return ([dict(scene="s3", el=el, h=h) for el, h in ((4, 1e-3), (8, 1e-3), (8, 2e-3))]
                + [dict(scene="s1", el=el, h=h) for el, h in ((4, 0.1), (4, 0.25))])
    s3 = [(el, h) for el in (4, 8, 16, 32) for h in (1e-3, 5e-4, 2.5e-4)] + [(64, 5e-4), (64, 2.5e-4)]
    s3 += [(4, 2e-3), (8, 2e-3), (16, 2e-3), (16, 5e-3)]  # docs/peers.md: these fail; recorded as failures
    s1 = [(el, h) for el in (4, 8, 16, 32) for h in (0.1, 0.05, 0.025)]
    s1 += [(8, 0.25), (16, 0.25), (8, 0.5)]
    return [dict(scene="s3", el=el, h=h) for el, h in s3] + [dict(scene="s1", el=el, h=h) for el, h in s1]


def elastica_cells(quick):
    if quick:
        return [dict(scene="s3", el=16, h=1.6e-6), dict(scene="s3", el=16, h=5e-6)]
    # docs/peers.md: largest stable step about 1.6e-6 (1.0e-6 at 128 elements); 128 elements take
    # about 42 s and are run once; one cell above the stability limit is recorded as a failure.
    # 1.6e-6 is unstable from 32 elements on with this set-up: those cells are kept (failures) and
    # the meshes are run again at 1.25e-6.
    return [dict(scene="s3", el=el, h=h) for el, h in ((16, 1.6e-6), (32, 1.6e-6), (32, 1.25e-6), (64, 1.6e-6), (64, 1.25e-6),
                                                        (128, 1e-6), (16, 2.5e-6))]


def wait_quiet(threshold, max_wait):
    """Waits until the 1-minute load average is below threshold (the machine is shared)."""
    if threshold <= 0:
        return os.getloadavg()[0]
    t0 = time.time()
    while os.getloadavg()[0] >= threshold and time.time() - t0 < max_wait:
        time.sleep(10)
    load = os.getloadavg()[0]
    print(f"  load {load:.2f} after waiting {time.time() - t0:.0f} s (threshold {threshold})", flush=True)
    return load


def sh(cmd, log, **kw):
    line = " ".join(shlex.quote(str(x)) for x in cmd)
    print(f"+ {line}", flush=True)
    log.append(line)
    t0 = time.time()
    r = subprocess.run(cmd, cwd=ROOT, **kw)
    if r.returncode != 0:
        raise SystemExit(f"command failed ({r.returncode}): {line}")
    print(f"  ({time.time() - t0:.0f} s)", flush=True)
    return r


def src_hash():
    """sha256 over the library sources and the sweep example (the work tree may hold uncommitted changes)."""
    h = hashlib.sha256()
    files = []
    for base in ("src", "examples"):
        for dirpath, _, names in os.walk(os.path.join(ROOT, base)):
            files += [os.path.join(dirpath, n) for n in names if n.endswith(".rs")]
    for path in sorted(files) + [os.path.join(ROOT, "Cargo.toml"), os.path.join(ROOT, "Cargo.lock")]:
        if os.path.exists(path):
            h.update(os.path.relpath(path, ROOT).encode())
            with open(path, "rb") as f:
                h.update(f.read())
    return h.hexdigest()[:16]


def capture(cmd):
    try:
        return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True).stdout.strip()
    except OSError:
        return ""


def run_peer(key, script, cells, out, t_end, log, args, env=None):
    """Writes the cells of a peer code (horizons shortened to t_end per scene) to
    out/cells_<key>.jsonl, runs report/<script> on them into out/<key>.jsonl; returns the stage's
    record for meta.json (its command and wall time)."""
    path = os.path.join(out, f"cells_{key}.jsonl")
    with open(path, "w") as f:
        for cell in cells:
            if cell["scene"] in t_end:
                cell = dict(cell, t_end=t_end[cell["scene"]])
            f.write(json.dumps(cell) + "\n")
    res = os.path.join(out, f"{key}.jsonl")
    if os.path.exists(res):
        os.remove(res)
    wait_quiet(args.wait_quiet, args.max_wait)
    t0 = time.time()
    with open(path) as fin:
        sh([sys.executable, os.path.join(HERE, script), "--out", res], log, stdin=fin, env=env)
    return dict(command=f".venv-report/bin/python report/{script} --out {os.path.relpath(res, ROOT)} < {os.path.relpath(path, ROOT)}",
                wall_s=time.time() - t0, started=datetime.datetime.fromtimestamp(t0).astimezone().isoformat(timespec="seconds"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="reduced sweep on a short horizon (smoke test)")
    ap.add_argument("--targets", action="store_true", help="the targets of issues 13 and 12 in one short run (target/perf-targets)")
    ap.add_argument("--base", default=None, metavar="DIR",
                    help="binaries of an earlier version (report/build_base.sh): its sweep on the S3 and S1 grids and its "
                         "FMU per step, alternating with the current ones")
    ap.add_argument("--only", default=None,
                    help="which codes to run (comma list; bench = cargo bench --bench step, the split per "
                         "Newton iteration; fmi = the FMI overhead, report/fmi_overhead.py)")
    ap.add_argument("--report-only", action="store_true", help="remake the report from the existing records")
    ap.add_argument("--scenes", default=",".join(SCENES),
                    help="which quatbeam sweeps to run (comma list of s3,s3r,s1,s2); the records of the others are kept")
    ap.add_argument("--out-dir", default=None)
    ap.add_argument("--doc", default=None, help="where performance.md goes")
    ap.add_argument("--img", default=None, help="where the PNG plots go")
    ap.add_argument("--wait-quiet", type=float, default=0.0, metavar="LOAD",
                    help="before each timed stage wait (up to --max-wait s) until the 1-minute load average is below LOAD")
    ap.add_argument("--max-wait", type=float, default=900.0)
    ap.add_argument("--keep-references", action="store_true",
                    help="keep the reference runs (tags reference, refcheck-*) of the earlier run in the output folder instead of "
                         "running them again (their run and build are recorded in meta.json; the page says so)")
    args = ap.parse_args()
    if args.quick and args.targets:
        raise SystemExit("--quick and --targets are two different runs: choose one")
    if args.only is None:
        args.only = "quatbeam,exudyn,fmi" if args.targets else "quatbeam,exudyn,elastica,bench,fmi"
    base = None
    if args.base:
        base = os.path.abspath(args.base)
        need = (["sweep"] if "quatbeam" in args.only.split(",") else []) + (["fmu_step", "quatbeam.fmu"] if "fmi" in args.only.split(",") else [])
        missing = [f for f in need if not os.path.exists(os.path.join(base, f))]
        if missing:
            raise SystemExit(f"--base {args.base}: {', '.join(missing)} missing (report/build_base.sh COMMIT makes them)")
        label_path = os.path.join(base, "label.txt")
        base_label = open(label_path).read().strip() if os.path.exists(label_path) else os.path.basename(base)

    sub = "perf-quick" if args.quick else "perf-targets" if args.targets else "perf"
    out = args.out_dir or os.path.join(ROOT, "target", sub)
    separate = args.quick or args.targets
    doc = args.doc or (os.path.join(out, "performance.md") if separate else os.path.join(ROOT, "docs", "performance.md"))
    img = args.img or (os.path.join(out, "img") if separate else os.path.join(ROOT, "docs", "img"))
    os.makedirs(out, exist_ok=True)
    py = sys.executable
    quick = ["--quick"] if args.quick else []
    t_end = {"s3": 0.05, "s3r": 0.05, "s1": 3.0, "s2": 6.0} if args.quick else {}
    log = []
    meta_path = os.path.join(out, "meta.json")
    only = set(args.only.split(","))
    if not args.report_only:
        meta = dict(
            started=datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            quick=args.quick,
            targets=args.targets,
            base=dict(dir=os.path.relpath(base, ROOT), label=base_label) if base else None,
            load_start=os.getloadavg(),
            machine=common.machine_info(),
            platform=platform.platform(),
            python=sys.version.split()[0],
            rustc=capture(["rustc", "-V"]),
            git=capture(["git", "rev-parse", "--short", "HEAD"]) + (" (modified work tree)" if capture(["git", "status", "--porcelain", "--untracked-files=no"]) else ""),
            packages={},
            steps={},
        )
        for pkg in ("exudyn", "pyelastica", "numpy", "matplotlib", "numba"):
            try:
                from importlib.metadata import version
                meta["packages"][pkg] = version(pkg)
            except Exception:
                pass
        if "quatbeam" in only:
            sh(["cargo", "build", "--release", "--example", "sweep"], log)
            built = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), "release", "examples", "sweep")
            # a private copy: other cargo runs (tests build every example) must not swap the
            # binary, and with it the library version, in the middle of the sweep
            os.makedirs(os.path.join(out, "bin"), exist_ok=True)
            sweep = os.path.join(out, "bin", "sweep")
            shutil.copy2(built, sweep)
            meta["quatbeam_build"] = dict(git=meta["git"], src_sha256=src_hash(), built=datetime.datetime.now().astimezone().isoformat(timespec="seconds"))
            cells = targets_quatbeam_cells() if args.targets else quatbeam_cells(args.quick)
            if not args.quick:
                cells.append(default_fmu_cell(log))
            run_scenes = [s for s in args.scenes.split(",") if s]
            unknown = set(run_scenes) - set(SCENES)
            if unknown:
                raise SystemExit(f"--scenes: unknown {sorted(unknown)} (known: {', '.join(SCENES)})")
            for scene in [s for s in SCENES if s in run_scenes]:
                path = os.path.join(out, f"cells_quatbeam_{scene}.jsonl")
                with open(path, "w") as f:
                    for cell in cells:
                        if cell["scene"] == scene:
                            if scene in t_end:
                                cell = dict(cell, t_end=t_end[scene])
                            f.write(json.dumps(cell) + "\n")
                res = os.path.join(out, f"quatbeam_{scene}.jsonl")
                kept = []
                if args.keep_references:
                    # the reference family of the earlier run of this folder, not run again
                    if os.path.exists(res):
                        with open(res) as f:
                            kept = [line for line in f if line.strip() and json.loads(line).get("tag", "").startswith(("reference", "refcheck"))]
                    if kept:
                        with open(path) as f:
                            rest = [line for line in f if not json.loads(line).get("tag", "").startswith(("reference", "refcheck"))]
                        with open(path, "w") as f:
                            f.writelines(rest)
                wait_quiet(args.wait_quiet, args.max_wait)
                t0 = time.time()
                with open(path) as fin, open(res + ".new", "w") as fout:
                    sh([sweep, "--tag", "sweep"], log, stdin=fin, stdout=fout)
                with open(res + ".new") as fin, open(res, "w") as fout:
                    fout.writelines(kept)
                    fout.write(fin.read())
                os.remove(res + ".new")
                step = dict(command=f"{os.path.relpath(sweep, ROOT)} < {os.path.relpath(path, ROOT)} > {os.path.relpath(res, ROOT)}",
                            wall_s=time.time() - t0, build=meta["quatbeam_build"],
                            started=datetime.datetime.fromtimestamp(t0).astimezone().isoformat(timespec="seconds"))
                if kept:
                    old_meta = json.load(open(meta_path)) if os.path.exists(meta_path) else {}
                    old_step = old_meta.get("steps", {}).get(f"quatbeam_{scene}", {})
                    step["references_kept"] = dict(runs=len(kept), started=old_step.get("started"), build=old_step.get("build"))
                meta["steps"][f"quatbeam_{scene}"] = step
            if base:
                # the base version's sweep on the S3 and S1 grids (the fixed-step cells), its
                # records marked code = quatbeam_base (the analysis keeps them out of the fronts)
                bcells = [c for c in cells if c["scene"] in ("s3", "s1") and c["tag"] == "sweep" and c["scene"] in run_scenes]
                path = os.path.join(out, "cells_quatbeam_base.jsonl")
                with open(path, "w") as f:
                    for cell in bcells:
                        if cell["scene"] in t_end:
                            cell = dict(cell, t_end=t_end[cell["scene"]])
                        f.write(json.dumps(dict(cell, tag="base")) + "\n")
                res = os.path.join(out, "quatbeam_base.jsonl")
                raw = res + ".raw"
                wait_quiet(args.wait_quiet, args.max_wait)
                t0 = time.time()
                with open(path) as fin, open(raw, "w") as fout:
                    sh([os.path.join(base, "sweep")], log, stdin=fin, stdout=fout)
                with open(raw) as fin, open(res, "w") as fout:
                    for line in fin:
                        if line.strip():
                            rec = json.loads(line)
                            rec["code"] = "quatbeam_base"
                            fout.write(json.dumps(rec, separators=(",", ":")) + "\n")
                os.remove(raw)
                meta["steps"]["quatbeam_base"] = dict(command=f"{os.path.relpath(os.path.join(base, 'sweep'), ROOT)} < {os.path.relpath(path, ROOT)} "
                                                      f"(records marked code = quatbeam_base) > {os.path.relpath(res, ROOT)}",
                                                      wall_s=time.time() - t0, label=base_label,
                                                      started=datetime.datetime.fromtimestamp(t0).astimezone().isoformat(timespec="seconds"))
        if "exudyn" in only:
            cells = targets_exudyn_cells() if args.targets else exudyn_cells(args.quick)
            meta["steps"]["exudyn"] = run_peer("exudyn", "peers_exudyn.py", cells, out, t_end, log, args)
        if "elastica" in only:
            env = dict(os.environ, NUMBA_NUM_THREADS="1", OMP_NUM_THREADS="1")
            meta["steps"]["elastica"] = run_peer("elastica", "peers_elastica.py", elastica_cells(args.quick), out, t_end, log, args,
                                                 env=env)
        if "bench" in only:
            # the split per Newton iteration (assembly, factorisation, solve): benches/step.rs
            res = os.path.join(out, "bench_step.json")
            wait_quiet(args.wait_quiet, args.max_wait)
            t0 = time.time()
            sh(["cargo", "bench", "--bench", "step", "--", "--json", res], log)
            meta["steps"]["bench"] = dict(command=f"cargo bench --bench step -- --json {os.path.relpath(res, ROOT)}",
                                          wall_s=time.time() - t0)
        if "fmi" in only:
            # the FMU through the exported functions (benches/fmu_step.rs), ctypes and fmpy
            res = os.path.join(out, "fmi_overhead.json")
            wait_quiet(args.wait_quiet, args.max_wait)
            t0 = time.time()
            extra = ["--as-shipped-too"]
            if base:
                extra += ["--baseline-bin", os.path.join(base, "fmu_step"), "--baseline-fmu", os.path.join(base, "quatbeam.fmu"),
                          "--baseline-label", base_label]
            sh([py, os.path.join(HERE, "fmi_overhead.py"), "--out", res] + quick + extra, log)  # after wait_quiet above
            meta["steps"]["fmi"] = dict(command=f".venv-report/bin/python report/fmi_overhead.py --out {os.path.relpath(res, ROOT)}"
                                        + (" --quick" if args.quick else "") + " " + " ".join(
                                            os.path.relpath(x, ROOT) if x.startswith("/") else shlex.quote(x) for x in extra),
                                        wall_s=time.time() - t0,
                                        started=datetime.datetime.fromtimestamp(t0).astimezone().isoformat(timespec="seconds"))
        meta["finished"] = datetime.datetime.now().astimezone().isoformat(timespec="seconds")
        meta["load_end"] = os.getloadavg()
        old = {}
        everything = {"quatbeam", "exudyn", "fmi"} if args.targets else {"quatbeam", "exudyn", "elastica", "bench", "fmi"}
        partial = not everything <= only or set(args.scenes.split(",")) != set(SCENES)
        if os.path.exists(meta_path) and partial:
            with open(meta_path) as f:
                old = json.load(f)
            old_steps = old.get("steps", {})
            # stages kept from the earlier run keep that run's provenance
            for k, st in old_steps.items():
                if k.startswith("quatbeam_") and "build" not in st and "quatbeam_build" in old:
                    st["build"] = old["quatbeam_build"]
                st.setdefault("started", old.get("started"))
            old_steps.update(meta["steps"])
            meta["steps"] = old_steps
            meta["partial_runs"] = old.get("partial_runs", []) + [dict(only=sorted(only), scenes=args.scenes, started=meta["started"],
                                                                       finished=meta["finished"], load_start=meta["load_start"], load_end=meta["load_end"])]
            meta["started"] = min(x for x in (old.get("started"), meta["started"]) if x)
            if not meta.get("base"):
                meta["base"] = old.get("base")
            meta["load_start"] = old.get("load_start", meta["load_start"])
        with open(meta_path, "w") as f:
            json.dump(meta, f, indent=1)
    sh([py, os.path.join(HERE, "make_report.py"), "--runs", out, "--doc", doc, "--img", img] + quick
       + (["--targets"] if args.targets else []), log)


if __name__ == "__main__":
    main()
