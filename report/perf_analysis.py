"""The work-precision report, analysis step: run records (JSON lines of examples/sweep.rs and the
peers, meta.json, the bench and FMI-overhead records) -> the numbers the document shows.

`analyse(recs)` measures every run against ONE common reference trajectory per scene
(quatbeam's finest run, tagged `reference`) and returns a `Perf`: the records (copies, each
with its errors `e`, ...), per scene the reference, the runs by code, the reference's step
study and mesh check, and the cheapest run per error level. Pure functions of the records; the
renderers (perf_sections.py) and the plots (perf_plots.py) only read the result.
"""

import glob
import json
import math
import os
from dataclasses import dataclass, field

import numpy as np

LEVELS = (1e-2, 1e-3, 1e-4)
CODES = ("quatbeam", "exudyn", "pyelastica")
SCENES = ("s3", "s3r", "s1", "s2")
PUBLISHED_S1 = dict(free_min=(-9.727, 15.87), elbow_max=(6.113, 25.25))
# docs/scenes.md S2 (Zupan & Zupan 2019, Example 5.1): total energy about 875 once the loads are off
# (t >= 5), constant to plotting accuracy up to t = 30; u_x of end A about 138 at t = 30
PUBLISHED_S2 = dict(energy=875.0, ux_a=138.0, end_a_x0=6.0)
S2_LOADS_OFF = 5.0
S2_SECOND_HORIZON = 10.0


def key_of(scene):
    """The trajectory the error e is measured on: S2 end A (where the loads act), else the tip."""
    return "end_a" if scene == "s2" else "tip"


def key2_of(scene):
    """The second recorded point (its error is listed, not used for e)."""
    return {"s1": "elbow", "s2": "end_b"}.get(scene)


# ---------------------------------------------------------------------------------------------
# Loading


def load(run_dir):
    recs = []
    for path in sorted(glob.glob(os.path.join(run_dir, "*.jsonl"))):
        if os.path.basename(path).startswith("cells_"):
            continue
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line:
                    recs.append(json.loads(line))
    return recs


def load_json(run_dir, name):
    """The JSON record `name` of the run folder (None if absent)."""
    path = os.path.join(run_dir, name)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def load_meta(run_dir):
    """meta.json of report/run.py ({} if absent)."""
    return load_json(run_dir, "meta.json") or {}


def load_bench(run_dir):
    """The split per Newton iteration from `cargo bench --bench step -- --json` (None if absent)."""
    return load_json(run_dir, "bench_step.json")


def load_fmi(run_dir):
    """The record of report/fmi_overhead.py, which embeds benches/fmu_step.rs records (None if absent)."""
    return load_json(run_dir, "fmi_overhead.json")


# ---------------------------------------------------------------------------------------------
# Errors


def reference(recs, scene):
    refs = [r for r in recs if r["code"] == "quatbeam" and r["scene"] == scene and r.get("tag") == "reference" and r["ok"]]
    return refs[-1] if refs else None


def err(rec, ref, key="tip", t_max=None):
    """max over output times (up to t_max if given) |r - r_ref| / total length; None for failed or
    incomplete runs."""
    if not rec["ok"] or ref is None or key not in rec or key not in ref:
        return None
    a = np.asarray(rec[key], float)
    b = np.asarray(ref[key], float)
    if a.shape != b.shape or abs(rec["t_end"] - ref["t_end"]) > 1e-12:
        return None
    n = len(a) if t_max is None else int(round(t_max / ref["output_dt"])) + 1
    return float(np.max(np.linalg.norm(a[:n] - b[:n], axis=1)) / ref["total_length"])


def diff(a, b, key=None):
    key = key or key_of(a["scene"])
    x = np.asarray(a[key], float)
    y = np.asarray(b[key], float)
    return float(np.max(np.linalg.norm(x - y, axis=1)) / a["total_length"])


def s2_energy(r):
    """S2: (total energy at the first sample t >= 5, max |E - E(5)| / E(5) over t >= 5, E at the end)."""
    if not r.get("energy") or not r.get("energy_t"):
        return None, None, None
    t = np.asarray(r["energy_t"], float)
    e = np.asarray(r["energy"], float)
    m = t >= S2_LOADS_OFF - 1e-9
    if not m.any():
        return None, None, None
    a = e[m]
    return float(a[0]), float(np.max(np.abs(a - a[0])) / abs(a[0])), float(a[-1])


def s2_parts(rec, ref):
    """S2 error split (over the whole horizon, / L): the chord |r_B - r_A| (rotation-invariant: shape
    and stretch) and the mid-chord (r_A + r_B) / 2 (close to the centre of mass, whose motion the
    total impulse fixes), against e itself; a small chord and mid-chord error with a large e is a
    rotation (tumbling phase) error."""
    A, B = np.asarray(rec["end_a"], float), np.asarray(rec["end_b"], float)
    Ar, Br = np.asarray(ref["end_a"], float), np.asarray(ref["end_b"], float)
    L = ref["total_length"]
    chord = float(np.max(np.abs(np.linalg.norm(B - A, axis=1) - np.linalg.norm(Br - Ar, axis=1))) / L)
    mid = float(np.max(np.linalg.norm((A + B) / 2 - (Ar + Br) / 2, axis=1)) / L)
    return chord, mid


def same_family(a, b):
    return all(a.get(k) == b.get(k) for k in ("scene", "code", "elements", "order", "scheme", "placement", "t_end", "tol", "step_tol", "host_inputs"))


def extremum(ts, u, lo, hi, sign):
    """Extremum of sign*u in [lo, hi] with parabolic refinement of the sampled maximum."""
    m = (ts >= lo) & (ts <= hi)
    idx = np.where(m)[0]
    i = idx[np.argmax(sign * u[m])]
    if 0 < i < len(u) - 1:
        y0, y1, y2 = u[i - 1], u[i], u[i + 1]
        den = y0 - 2 * y1 + y2
        if den != 0:
            dx = 0.5 * (y0 - y2) / den
            dt = ts[1] - ts[0]
            return float(ts[i] + dx * dt), float(y1 - 0.25 * (y0 - y2) * dx)
    return float(ts[i]), float(u[i])


# ---------------------------------------------------------------------------------------------
# Fronts, levels, the references' accuracy


def pareto(runs):
    """Runs with e, sorted by CPU; those better than every cheaper run."""
    front = []
    best = math.inf
    for r in sorted(runs, key=lambda r: r["cpu_s"]):
        if r["e"] is not None and r["e"] < best:
            front.append(r)
            best = r["e"]
    return front


def cheapest(runs, level):
    ok = [r for r in runs if r["e"] is not None and r["e"] <= level]
    return min(ok, key=lambda r: r["cpu_s"]) if ok else None


def best(runs):
    ok = [r for r in runs if r["e"] is not None]
    return min(ok, key=lambda r: r["e"]) if ok else None


def step_study(recs, ref):
    """The reference's family (same mesh and scheme), sorted by h: successive differences and
    observed orders; the estimated step error of the reference."""
    k = key_of(ref["scene"])
    fam = sorted([r for r in recs if r["ok"] and same_family(r, ref) and r.get("qp") == ref.get("qp") and len(r[k]) == len(ref[k])],
                 key=lambda r: r["h"])
    rows = []
    for i, r in enumerate(fam):
        d = diff(fam[i], fam[i - 1]) if i > 0 else None
        rows.append(dict(run=r, d_prev=d))
    orders = []
    for i in range(2, len(rows)):
        d1, d0 = rows[i]["d_prev"], rows[i - 1]["d_prev"]
        ratio = rows[i]["run"]["h"] / rows[i - 1]["run"]["h"]
        if d1 and d0 and ratio > 1:
            p = math.log(d1 / d0) / math.log(ratio)
            rows[i]["order"] = p
            orders.append(p)
    est = None
    if len(rows) >= 2:
        d = rows[1]["d_prev"]
        ratio = rows[1]["run"]["h"] / rows[0]["run"]["h"]
        p = rows[2].get("order") if len(rows) >= 3 else 2.0
        p = max(0.5, p if p is not None else 2.0)
        est = d / (ratio ** p - 1) if d is not None else None
    return rows, est


def mesh_check(recs, ref):
    cands = [r for r in recs if r["ok"] and r["code"] == "quatbeam" and r["scene"] == ref["scene"] and r.get("tag") == "refcheck-mesh"
             and abs(r["h"] - ref["h"]) < 1e-15 and len(r[key_of(ref["scene"])]) == len(ref[key_of(ref["scene"])])]
    if not cands:
        return None, None
    r = cands[-1]
    d = diff(r, ref)
    # conservative: at least second order in the element size
    return r, d / 3.0


# ---------------------------------------------------------------------------------------------
# Provenance and the FMI record


def sweep_build(meta):
    """The build of the quatbeam sweep binary: the run's own, or (a partial run without the sweeps)
    the one recorded with the quatbeam stages."""
    if meta.get("quatbeam_build"):
        return meta["quatbeam_build"]
    builds = [st["build"] for k, st in meta.get("steps", {}).items() if k.startswith("quatbeam_") and st.get("build")]
    return builds[0] if builds else {}


def fmi_rust(rec):
    """The harness numbers, pooled over the rounds of all its runs (they alternate with the Python rounds)."""
    return rec.get("rust_pooled") or rec["rust"][-1]


def fmi_layer(rec):
    """The FMI layer's own cost per step, in place (benches/fmu_step.rs; older records: micro)."""
    r = fmi_rust(rec)
    return r.get("fmi_layer_in_place") or r["micro_fmi_layer"]


# ---------------------------------------------------------------------------------------------
# The analysis


@dataclass
class Perf:
    """Everything the document shows, computed from the records."""
    recs: list                  # every record (copies), with e (and e_elbow, e_end_b, e_10, ...)
    scenes: list                # the scenes with records, in SCENES order
    scene: dict                 # per scene: ref, by_code, study, est_step, mesh_run, est_mesh, u_ref
    summary: dict               # (scene, level, code) -> cheapest runs; "pyelastica_best"
    meta: dict = field(default_factory=dict)
    fmi: dict | None = None
    bench: dict | None = None


def scene_analysis(recs, scene):
    """Errors of every run of `scene` against its reference (set on the records), the runs by
    code (the reference left out), the reference's step study and mesh check, and its
    estimated error u_ref."""
    ref = reference(recs, scene)
    runs = [r for r in recs if r["scene"] == scene]
    for r in runs:
        r["e"] = err(r, ref, key_of(scene)) if ref is not None and r is not ref else (0.0 if r is ref else None)
        r["e_elbow"] = err(r, ref, "elbow") if scene == "s1" and ref is not None and r is not ref else None
        if scene == "s2":
            r["e_end_b"] = err(r, ref, "end_b") if ref is not None and r is not ref else None
            r["e_10"] = err(r, ref, "end_a", S2_SECOND_HORIZON) if ref is not None and r is not ref else None
    # the error-controlled runs and the default FMU's run are shown apart (docs: the targets
    # section), not in the fixed-step fronts; the base version's runs (code quatbeam_base) too
    apart = ("adaptive", "default-fmu", "timeref")
    by_code = {c: [r for r in runs if r["code"] == c and r is not ref and r.get("tag") not in apart] for c in CODES}
    adaptive = [r for r in runs if r["code"] == "quatbeam" and r.get("tag") == "adaptive"]
    timeref = [r for r in runs if r["code"] == "quatbeam" and r.get("tag") == "timeref" and r["ok"]]
    time_errors(adaptive, timeref, key_of(scene))
    base = [r for r in runs if r["code"] == "quatbeam_base"]
    default_fmu = [r for r in runs if r["code"] == "quatbeam" and r.get("tag") == "default-fmu"]
    study, est_step = step_study(recs, ref) if ref else ([], None)
    mesh_run, est_mesh = mesh_check(recs, ref) if ref else (None, None)
    u_ref = (est_step or 0.0) + (est_mesh or 0.0) if ref else None
    return dict(ref=ref, by_code=by_code, study=study, est_step=est_step, mesh_run=mesh_run, est_mesh=est_mesh, u_ref=u_ref,
                adaptive=adaptive, base=base, default_fmu=default_fmu[-1] if default_fmu else None)


def time_errors(adaptive, timeref, key):
    """The time error of every error-controlled run: against the Richardson extrapolation
    y_h + (y_h - y_2h) / 3 of the two fixed-step runs of its mesh (tag `timeref`, second order);
    sets `e_time` on the runs and `e_time_ref` (|y_h - y_2h| / 3, the fine run's own estimated
    error, a bound on the extrapolation's) ."""
    mesh = lambda r: (r["elements"], r["order"], r.get("qp"), r.get("scheme", "mid"), r["t_end"])
    for r in adaptive:
        pair = sorted([x for x in timeref if mesh(x) == mesh(r)], key=lambda x: x["h"])
        r["e_time"] = r["e_time_ref"] = None
        if len(pair) < 2 or not r["ok"] or abs(pair[1]["h"] / pair[0]["h"] - 2) > 1e-9:
            continue
        a, b, y = (np.asarray(x[key], float) for x in (pair[0], pair[1], r))
        if a.shape != b.shape or a.shape != y.shape:
            continue
        extra = a + (a - b) / 3.0
        L = r["total_length"]
        r["e_time"] = float(np.max(np.linalg.norm(y - extra, axis=1)) / L)
        r["e_time_ref"] = float(np.max(np.linalg.norm(a - b, axis=1)) / L / 3.0)
        r["time_ref_h"] = pair[0]["h"]


def s2_horizon(ref):
    """The last output time of the S2 reference."""
    return (len(ref["end_a"]) - 1) * ref["output_dt"]


def s2_time_runs(a):
    """The S2 quatbeam runs whose error growth in time is studied (e < 0.5 and an e_10)."""
    return [r for r in a["by_code"]["quatbeam"] if r.get("e") is not None and r["e"] < 0.5 and r.get("e_10")]


def s2_time_errors(a):
    """S2 over a horizon past the second one: per studied run the error up to the loads' end
    (e_5) and the chord / mid-chord split (e_chord, e_mid), set on the records."""
    ref = a["ref"]
    q = s2_time_runs(a)
    if q and s2_horizon(ref) > S2_SECOND_HORIZON + 1e-9:
        for r in q:
            r["e_5"] = err(r, ref, "end_a", S2_LOADS_OFF)
            r["e_chord"], r["e_mid"] = s2_parts(r, ref)


def summarise(scenes, analysis):
    """The cheapest run per scene, level and code: (scene, level, "quatbeam") -> run or None,
    (scene, level, peer) -> (peer's cheapest, quatbeam's) where the peer ran; and
    "pyelastica_best" -> (PyElastica's cheapest at its best error on S3, quatbeam's cheapest
    there, the CPU ratio)."""
    summary = {}
    for scene in scenes:
        a = analysis[scene]
        for lv in LEVELS:
            q = cheapest(a["by_code"]["quatbeam"], lv)
            summary[(scene, lv, "quatbeam")] = q
            for code in ("exudyn", "pyelastica"):
                if a["by_code"][code]:
                    summary[(scene, lv, code)] = (cheapest(a["by_code"][code], lv), q)
    if "s3" in analysis and analysis["s3"]["by_code"]["pyelastica"]:
        a = analysis["s3"]
        b = best(a["by_code"]["pyelastica"])
        if b:
            q = cheapest(a["by_code"]["quatbeam"], b["e"])
            ratio = b["cpu_s"] / q["cpu_s"] if q else None
            pe_cheapest = cheapest(a["by_code"]["pyelastica"], b["e"])
            summary["pyelastica_best"] = (pe_cheapest, q, ratio)
    return summary


def analyse(recs, meta=None, fmi=None, bench=None):
    """The numbers of the report from the records (which are copied, not changed)."""
    recs = [dict(r) for r in recs]
    scenes = [s for s in SCENES if any(r["scene"] == s for r in recs)]
    analysis = {scene: scene_analysis(recs, scene) for scene in scenes}
    if "s2" in analysis and analysis["s2"]["ref"] is not None:
        s2_time_errors(analysis["s2"])
    return Perf(recs=recs, scenes=scenes, scene=analysis, summary=summarise(scenes, analysis), meta=meta or {}, fmi=fmi,
                bench=bench)
