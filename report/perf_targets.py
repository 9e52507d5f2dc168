"""The work-precision report, the targets of issues 13 (per-step speed) and 12 (accuracy on demand):
renderers of the sections that check them, from the analysis (perf_analysis.Perf) and the FMI
record (report/fmi_overhead.py), plus the work-precision plots of the error-controlled runs.

Every number comes from the run records, except the two reference points the issue names: the
numbers of docs/performance.md at main 4ed6e1b (`TODAYS_REPORT`), which the issue asks to beat by
a factor; the same run also measures the base version itself where `--base` was given.
"""

import math

import numpy as np

from quatbeam_report.perf_analysis import LEVELS, cheapest, pareto
from quatbeam_report.perf_plots import finish
from quatbeam_report.perf_sections import SCENE_NAMES, cell_name, fe, ft, lvl, table, us

# docs/performance.md at main 4ed6e1b (measured at a038665, `bash report/run.sh`, 2026-12-14): the
# cheapest quatbeam run per level and the FMU per doStep, the points issue 13 measures against
TODAYS_REPORT = {
    ("s3", 1e-2): (0.0498, "4 el × order 2, h = 0.001"),
    ("s3", 1e-3): (0.3697, "4 el × order 3, h = 0.000125"),
    ("s1", 1e-2): (0.0080, "2 el/leg × order 2, h = 0.2"),
    ("s1", 1e-3): (0.0435, "4 el/leg × order 2, h = 0.05"),
    ("s1", 1e-4): (0.3699, "4 el/leg × order 4, h = 0.0125"),
}
TODAYS_FMU_US = 104.2
TODAYS_CTYPES_US = 124.0

# issue 13: (scene, level) -> the least Exudyn / quatbeam CPU ratio asked for (None: no ratio asked)
RATIO_TARGETS = {("s3", 1e-2): 100, ("s3", 1e-3): None, ("s1", 1e-2): 100, ("s1", 1e-3): 100, ("s1", 1e-4): None}
# issue 13: at least this much faster than today's report
SPEEDUP_TARGETS = {("s3", 1e-3): 2.0, ("s1", 1e-4): 2.0}
LIB_TARGET_US = 20.0
CTYPES_TARGET_US = 30.0
ADAPTIVE_SCENES = ("s1", "s2", "s3r", "s3")


def _fixed(a):
    """The fixed-step quatbeam runs of the grid (midpoint, the default Newton tolerance)."""
    return [r for r in a["by_code"]["quatbeam"] if r.get("tag") == "sweep" and r.get("scheme", "mid") == "mid"
            and abs((r.get("tol") or 1e-8) - 1e-8) < 1e-20]


def _mesh(r):
    return (r["elements"], r["order"], r.get("qp"))


def _mesh_name(scene, mesh):
    el, order, qp = mesh
    return f"{el}{' el/leg' if scene == 's1' else ' el'} × order {order}" + (f", {qp} GP" if qp else "")


def _flag(a, lv):
    return " †" if a["u_ref"] and lv < 3 * a["u_ref"] else ""


def _run(r, key="e"):
    return f"{ft(r['cpu_s'])} — {cell_name(r)}, e = {fe(r[key])}" if r else "not reached"


def _its(r):
    """Newton iterations per step (and factorisations per step, where the record has them)."""
    if not r or not r.get("steps"):
        return "–"
    s = f"{r['newton'] / r['steps']:.2f}"
    return s + (f" ({r['factorisations'] / r['steps']:.2f})" if r.get("factorisations") is not None else "")


def speed_vs_exudyn(p):
    """Issue 13: S3 at 1e-2 and 1e-3, S1 at 1e-2 to 1e-4, quatbeam against Exudyn's cheapest run."""
    L = ["### Against Exudyn's cheapest run at the same error\n"]
    rows = []
    for (scene, lv), need in RATIO_TARGETS.items():
        a = p.scene.get(scene)
        if a is None:
            continue
        q = cheapest(a["by_code"]["quatbeam"], lv)
        ex = a["by_code"]["exudyn"]
        x = cheapest(ex, lv) if ex else None
        if not ex:
            xs, ratio, status = "not run", "–", "not measured"
        elif x is None:
            b = min((r for r in ex if r["e"] is not None), key=lambda r: r["e"], default=None)
            xs = f"not reached (best e = {fe(b['e'])}, {ft(b['cpu_s'])}, {cell_name(b)})" if b else "no successful run"
            ratio, status = "–", "Exudyn does not reach it" + ("" if q else "; nor does quatbeam")
        else:
            xs = _run(x)
            ratio_v = x["cpu_s"] / q["cpu_s"] if q else None
            ratio = f"**{ratio_v:,.0f}**" if ratio_v else "–"
            if need is None:
                status = "(no ratio asked)"
            elif ratio_v is None:
                status = "**not met** (quatbeam does not reach it)"
            else:
                status = ("met" if ratio_v >= need else "**not met**") + f" (≥ {need})"
        rows.append([SCENE_NAMES[scene].split(" ")[0], lvl(lv), _run(q) + _flag(a, lv), _its(q), xs, ratio, status])
    L.append(table(["scene", "level", "quatbeam cheapest", "its (factorisations) / step", "Exudyn 1.13.6 cheapest", "ratio", "target"], rows))
    L.append("\n† below three times the estimated error of the reference (not certified by it).\n")
    return L


def speed_vs_today(p):
    """Issue 13: quatbeam's cheapest run per level now, against today's report and (--base) the base
    version's sweep on the same grid in this run."""
    L = ["### Against today's report and the base version\n"]
    base_label = (p.meta.get("base") or {}).get("label") or p.meta.get("steps", {}).get("quatbeam_base", {}).get("label")
    rows = []
    for (scene, lv), (t_cpu, t_run) in TODAYS_REPORT.items():
        a = p.scene.get(scene)
        if a is None:
            continue
        q = cheapest(a["by_code"]["quatbeam"], lv)
        b = cheapest(a["base"], lv) if a["base"] else None
        need = SPEEDUP_TARGETS.get((scene, lv))
        vs_today = t_cpu / q["cpu_s"] if q else None
        vs_base = b["cpu_s"] / q["cpu_s"] if q and b else None
        status = "–"
        if need:
            status = ("met" if vs_today and vs_today >= need else "**not met**") + f" (≥ {need:g}× today's report)"
        rows.append([SCENE_NAMES[scene].split(" ")[0], lvl(lv), _run(q), _its(q), f"{ft(t_cpu)} — {t_run}",
                     f"**{vs_today:.2f}×**" if vs_today else "–",
                     (_run(b) + f", {_its(b)} its / step") if b else ("not run" if not a["base"] else "not reached"),
                     f"{vs_base:.2f}×" if vs_base else "–", status])
    L.append(table(["scene", "level", "quatbeam cheapest (this run)", "its (factorisations) / step", "today's report (docs/performance.md at 4ed6e1b)",
                    "speed-up vs today's report", f"base version in this run ({base_label})" if base_label else "base version in this run",
                    "speed-up vs base, same run", "target"], rows))
    L.append("")
    L.append("Today's report was measured on 2026-12-14 at a038665 on this machine at another load; the base version's column runs "
             "the same cells in this run with the base's sweep binary (`--base`), so its speed-up is the one free of the machine's "
             "load. The cheapest run can move to another discretisation when the cost per step changes; both columns compare "
             "the cheapest run at the level, whichever it is.\n")
    return L


def _host_row(name, new, base, target=None):
    ratio = base / new if new and base else None
    tgt = ""
    if target:
        tgt = ("met" if new <= target else "**not met**") + f" (≤ {target:g} µs)"
    return [name, us(base) if base else "–", us(new), f"{ratio:.2f}×" if ratio else "–", tgt]


def loop_us(x, key):
    """The mean CPU per step of a loop of a harness or host record (thread CPU time), else its
    wall-clock number; None without the record."""
    if x is None:
        return None
    k = key + "_cpu" if key + "_cpu" in x else key
    return x[k]["median_us"] if k in x else None


def fmu_per_step(p):
    """Issue 13: the default scene's cost per 1 ms doStep at 8 el. P2, 1 ms, before and after."""
    rec = p.fmi
    L = ["### The default scene per 1 ms doStep (8 el. P2, one internal step of 1 ms, S3 load)\n"]
    if rec is None:
        L.append("Not measured in this run (`report/run.py --only fmi`).\n")
        return L
    r = rec.get("rust_pooled") or rec["rust"][-1]
    b = rec.get("baseline")
    br = b["rust"] if b else None
    bh = rec.get("baseline_hosts")

    cpu = loop_us
    rows = [
        _host_row("library alone (`Simulation::advance` + inputs + the 25 outputs read), tight loop", cpu(r, "lib_tight"),
                  cpu(br, "lib_tight"), LIB_TARGET_US),
        _host_row("FMU through the C API (`benches/fmu_step.rs`), tight loop", cpu(r, "fmu_tight"), cpu(br, "fmu_tight")),
        _host_row("FMU through ctypes (`report/fmi_overhead.py`)", cpu(rec, "ctypes_loop"), cpu(bh, "ctypes_loop"), CTYPES_TARGET_US),
        _host_row("FMU through fmpy `FMU2Slave`", cpu(rec, "fmpy_loop"), cpu(bh, "fmpy_loop")),
        _host_row("library alone, lockstep median step (wall clock)", r["lib_lockstep"]["median_us"],
                  br["lib_lockstep"]["median_us"] if br else None),
        _host_row("FMU through the C API, lockstep median step (wall clock)", r["fmu_lockstep"]["median_us"],
                  br["fmu_lockstep"]["median_us"] if br else None),
    ]
    fac = lambda x: f"{x['factorizations_per_step']:.2f}" if x and x.get("factorizations_per_step") is not None else "–"
    rows.append(["Newton iterations per step", f"{br['iterations_per_step']:.2f}" if br else "–", f"{r['iterations_per_step']:.2f}", "", ""])
    rows.append(["factorisations per step", fac(br), fac(r), "", ""])
    label = b["label"] if b else "not measured (no --base)"
    timing = ("the mean per step of a round in this thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`, Python's "
              "`time.thread_time`), which leaves out the preemptions of the shared machine"
              if "lib_tight_cpu" in r else "the mean per step of a round in wall-clock time")
    L.append(f"Before = {label}; after = this run's build ({rec['git']}). Both in the same run, alternating chunk by chunk "
             f"({rec['rounds']} rounds of {rec['steps']} steps each, medians over rounds); the loops: {timing}; the lockstep rows: "
             f"the median step, every call timed by the wall clock. Today's report: {TODAYS_FMU_US} µs per doStep through the "
             f"C API, {TODAYS_CTYPES_US:.0f} µs through ctypes (issue 13), at a lower load.\n")
    L.append(table(["per 1 ms communication step", "before", "after", "before / after", "target"], rows))
    L.append("")
    sh = rec.get("shipped")
    if sh:
        s, shh = sh["rust"], rec.get("shipped_hosts")
        f = lambda x: us(x) if x is not None else "–"
        L.append(f"The default FMU **as shipped** (its start values: {s.get('discretisation', '?')}), the same loops: library "
                 f"{f(cpu(s, 'lib_tight'))}, C API {f(cpu(s, 'fmu_tight'))}, ctypes {f(cpu(shh, 'ctypes_loop'))}, fmpy "
                 f"{f(cpu(shh, 'fmpy_loop'))} per 1 ms doStep; {s['iterations_per_step']:.2f} Newton iterations, "
                 f"{s.get('factorizations_per_step', float('nan')):.2f} factorisations and "
                 f"{s.get('internal_steps_per_step', float('nan')):.2f} internal steps per doStep.\n")
    return L


def capped(r):
    """An error-controlled run whose every step was the largest allowed (the output interval): its
    error does not depend on the tolerance."""
    return r.get("rejected", 0) == 0 and r["steps"] <= round(r["t_end"] / r["h"]) + 1


def _fit(tols, errs):
    x, y = np.log(tols), np.log(errs)
    slope, icpt = np.polyfit(x, y, 1)
    return float(slope), float(np.exp(icpt))


def adaptive_rows(a):
    """Per mesh of the error-controlled runs: the runs by tolerance, their errors, estimates, and the
    cheapest fixed step of the same mesh at least as accurate."""
    out = {}
    fixed = _fixed(a)
    for r in sorted(a["adaptive"], key=lambda r: (r["elements"], r["order"], r.get("qp") or 0, -r["step_tol"])):
        out.setdefault(_mesh(r), []).append(r)
    res = []
    for mesh, runs in out.items():
        same = [f for f in fixed if _mesh(f) == mesh]
        rows = []
        for r in runs:
            f = cheapest(same, r["e"]) if r["e"] is not None else None
            g = cheapest(fixed, r["e"]) if r["e"] is not None else None
            rows.append(dict(run=r, fixed_same=f, fixed_any=g))
        res.append((mesh, rows))
    return res


def adaptive_section(p, out, images):
    """Issue 12: error-controlled runs next to the fixed steps, tolerance proportionality, the
    quality of the accumulated estimate."""
    L = ["## Error-controlled steps (issue 12)\n"]
    scenes = [s for s in ADAPTIVE_SCENES if s in p.scene and p.scene[s]["adaptive"]]
    if not scenes:
        L.append("No error-controlled runs in this run.\n")
        return L
    L.append("`SolverSettings::error_control` (the FMU's `stepTolerance`) with the largest step = the output interval; each run "
             "advances one output interval per call with the loads linear over it, as an FMU host with communication steps at "
             "the output times (S1 and S2: exact, their loads are piecewise linear with breaks at output times; S3r: the ramp "
             "linear over each 1 ms). Error e as in the headline, against the same reference. Estimate = the accumulated "
             "estimate at the end (`accumulated_error_estimate`, relative to the length), compared with the time error. Slope = "
             "least-squares slope of log(time error) over log(tolerance), fitted on the runs whose time error is above 3× "
             "the time reference's own; time error = against the Richardson extrapolation of two fixed-step runs (h, 2h, "
             "Newton tolerance 1e-10) on the same mesh, so that the mesh error, which no step control can see, is left out; "
             "C tol^slope the fitted line; ‡: every step was the largest allowed (the tolerance did not act: left out of the fit). Cost = CPU of the adaptive run / CPU of the cheapest "
             "fixed-step run (same mesh; any mesh of the grid) with e at most the adaptive run's.\n")
    summary = []
    for scene in scenes:
        a = p.scene[scene]
        L.append(f"### {SCENE_NAMES[scene]}\n")
        if scene in images:
            L.append(f"![{SCENE_NAMES[scene]}, error-controlled]({images[scene]})\n")
        for m, rows in adaptive_rows(a):
            t = []
            for x in rows:
                r, f, g = x["run"], x["fixed_same"], x["fixed_any"]
                et = r.get("e_time")
                fac = r["accumulated_estimate"] / et if et and r.get("accumulated_estimate") is not None else None
                t.append([f"{r['step_tol']:g}" + (" ‡" if capped(r) else ""), fe(r["e"]) + _flag(a, r["e"] or 1), fe(et), fe(r.get("accumulated_estimate")),
                          f"{fac:.2f}" if fac else "–", ft(r["cpu_s"]), r["steps"], r.get("rejected", "–"), _its(r),
                          (f"{r['cpu_s'] / f['cpu_s']:.2f} (h = {f['h']:g})" if f else "no fixed step reaches it"),
                          (f"{r['cpu_s'] / g['cpu_s']:.2f} ({cell_name(g)})" if g else "–")])
            mesh = _mesh_name(scene, m)
            tr = next((x["run"] for x in rows if x["run"].get("e_time_ref") is not None), None)
            L.append(f"**{mesh}**" + (f" (time reference: h = {tr['time_ref_h']:g} and {2 * tr['time_ref_h']:g} extrapolated, "
                                      f"the finer run's own error {fe(tr['e_time_ref'])})" if tr else "") + "\n")
            L.append(table(["step tolerance", "e (vs reference)", "time error", "estimate", "estimate / time error", "CPU", "steps",
                            "rejected", "its / step", "cost vs fixed, same mesh", "cost vs fixed, any mesh"], t))
            L.append("")
            floor = 3 * tr["e_time_ref"] if tr else None
            ok = [x["run"] for x in rows if x["run"].get("e_time") and floor is not None and x["run"]["e_time"] > floor
                  and not capped(x["run"])]
            if len(ok) >= 3:
                tols, errs = [r["step_tol"] for r in ok], [r["e_time"] for r in ok]
                slope, c = _fit(tols, errs)
                es = [r["e_time"] for r in sorted(ok, key=lambda r: -r["step_tol"])]
                mono = all(es[i + 1] <= es[i] for i in range(len(es) - 1))
                within = max(max(e / (c * t ** slope), c * t ** slope / e) for t, e in zip(tols, errs))
                facs = [r["accumulated_estimate"] / r["e_time"] for r in ok if r.get("accumulated_estimate") is not None]
                decades = math.log10(max(tols) / min(tols))
                lin_c = float(np.exp(np.mean([math.log(e / t) for t, e in zip(tols, errs)])))
                lin_within = max(max(e / (lin_c * t), lin_c * t / e) for t, e in zip(tols, errs))
                summary.append([SCENE_NAMES[scene].split(" ")[0], mesh, f"{decades:.1f}", f"{slope:.2f}",
                                "yes" if mono else "**no**", f"{lin_within:.1f}",
                                f"{min(facs):.2f} to {max(facs):.2f}" if facs else "–"])
                L.append(f"Time error: fitted slope {slope:.2f} over {decades:.1f} decades of tolerance ({len(ok)} runs above 3× the "
                         f"time reference's error, ‡ runs left out), monotone: {'yes' if mono else 'no'}; largest distance from the fitted line "
                         f"{within:.1f}×, from C tol (slope 1, C = {lin_c:.2g}) {lin_within:.1f}×; estimate / time error "
                         f"{min(facs):.2f} to {max(facs):.2f}.\n")
            else:
                L.append("Fewer than three runs above 3× the time reference's error: no slope fitted.\n")
    if summary:
        L.insert(2, "### Summary: tolerance proportionality and the estimate\n")
        L.insert(3, table(["scene", "mesh", "decades", "fitted slope", "monotone", "max factor from C × tol", "estimate / error"], summary)
                 + "\n\nThe issue asks: monotone, within 10× of C × tol over at least three decades; the estimate within 10× of "
                   "the measured error and never under by more.\n")
    return L


def default_fmu(p):
    """Issue 12: the default FMU's error over its horizon and CPU per doStep before and after re-tuning."""
    L = ["## The default FMU before and after re-tuning\n"]
    a = p.scene.get("s3")
    if a is None:
        return L + ["S3 not run.\n"]
    before = [r for r in a["by_code"]["quatbeam"] if r["elements"] == 8 and r["order"] == 2 and abs(r["h"] - 1e-3) < 1e-15
              and r.get("scheme", "mid") == "mid" and not r.get("qp") and abs((r.get("tol") or 1e-8) - 1e-8) < 1e-20]
    before = before[-1] if before else None
    after = a["default_fmu"]
    rec = p.fmi
    per_before = loop_us(rec["rust_pooled"], "fmu_tight") if rec else None
    per_after = loop_us(rec["shipped"]["rust"], "fmu_tight") if rec and rec.get("shipped") else None
    rows = [["before: 8 el. P2, maxStep = 1 ms", fe(before["e"]) if before else "not run", ft(before["cpu_s"]) if before else "–",
             us(per_before) if per_before else "–"]]
    if after:
        name = cell_name(after) + (f", stepTolerance {after['step_tol']:g}" if after.get("step_tol") else "")
        rows.append([f"after (scenes/cantilever.xml as shipped: {name})", fe(after["e"]), ft(after["cpu_s"]),
                     us(per_after) if per_after else "–"])
    L.append("Error over the 1 s horizon against the S3 reference (the sweep's cell, outputs every 1 ms), CPU of the 1 s "
             "solve (sweep), and the C-API cost per 1 ms doStep (`benches/fmu_step.rs`, default and `--as-shipped`), this run:\n")
    L.append(table(["default FMU", "e over 1 s", "CPU for 1 s (library)", "per 1 ms doStep (C API)"], rows))
    L.append("")
    return L


def targets(p, out, images=None):
    """The section on the targets of issues 13 and 12 (speed first, then accuracy)."""
    L = ["## Issue 13: per-step speed, the targets measured\n"]
    L += speed_vs_exudyn(p)
    L += speed_vs_today(p)
    L += fmu_per_step(p)
    L += adaptive_section(p, out, images or {})
    L += default_fmu(p)
    return L


def plot_adaptive(scene, a, path, title):
    """Error against CPU: the fixed-step runs of the adaptive runs' meshes (per mesh its front) and
    the error-controlled runs (per mesh a curve over the tolerances)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9.8, 5.4), dpi=120)
    colors = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]
    fixed = [r for r in _fixed(a) if r["e"] is not None]
    allfront = pareto(fixed)
    if allfront:
        ax.plot([r["cpu_s"] for r in allfront], [r["e"] for r in allfront], "-", color="0.55", lw=1.2,
                label="fixed steps: front of the whole grid")
    for i, (m, rows) in enumerate(adaptive_rows(a)):
        c = colors[i % len(colors)]
        mesh = _mesh_name(scene, m)
        same = sorted([r for r in fixed if _mesh(r) == m], key=lambda r: r["cpu_s"])
        if same:
            ax.plot([r["cpu_s"] for r in same], [r["e"] for r in same], ":s", ms=4, color=c, label=f"{mesh}, fixed steps")
        ad = [x["run"] for x in rows if x["run"]["e"] is not None]
        if ad:
            ax.plot([r["cpu_s"] for r in ad], [r["e"] for r in ad], "-o", ms=5, color=c, label=f"{mesh}, error-controlled")
            for r in ad:
                ax.annotate(f"{r['step_tol']:g}", (r["cpu_s"], r["e"]), fontsize=6, xytext=(3, 3), textcoords="offset points", color=c)
    for lv in LEVELS:
        ax.axhline(lv, color="0.6", lw=0.7, ls=":")
    if a["u_ref"]:
        ax.axhspan(1e-12, 3 * a["u_ref"], color="0.85", alpha=0.6, lw=0, label="below 3 x estimated reference error")
    es = [r["e"] for r in fixed + [x["run"] for _, rows in adaptive_rows(a) for x in rows] if r["e"]]
    finish(fig, ax, es, "error / L (as the headline)", title, path)
