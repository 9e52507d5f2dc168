"""The work-precision report, rendering step: one renderer per section of docs/performance.md,
each `section(p, out) -> [lines]` of a `perf_analysis.Perf` (the numbers) and an `Output`
(where the document and its plots go, and whether the run was --quick). `SECTIONS` is the
document in order; `render()` joins them.
"""

import math
import os
from dataclasses import dataclass

import numpy as np

from quatbeam_fmu.artefacts import ROOT
from quatbeam_report.perf_analysis import (CODES, LEVELS, PUBLISHED_S1, PUBLISHED_S2, S2_SECOND_HORIZON, best, cheapest, diff,
                                           extremum, fmi_layer, fmi_rust, pareto, s2_energy, s2_horizon, s2_time_runs,
                                           sweep_build)

CODE_NAMES = {"quatbeam": "quatbeam", "exudyn": "Exudyn 1.13.6", "pyelastica": "PyElastica 1.0.0",
              "quatbeam_base": "quatbeam, base version"}
# the order of the codes in the tables of all runs
CODE_ORDER = ("quatbeam", "quatbeam_base", "exudyn", "pyelastica")
SCENE_NAMES = {"s3": "S3 steel rod, step load", "s3r": "S3r steel rod, smooth ramp", "s1": "S1 right-angle cantilever",
               "s2": "S2 flying spaghetti"}


@dataclass
class Output:
    """Where the report goes: the run folder, the document, the plot folder, each scene's plot
    relative to the document; `quick` for a --quick run."""
    runs: str
    doc: str
    img: str
    images: dict
    quick: bool = False
    targets: bool = False


# ---------------------------------------------------------------------------------------------
# Formatting

# the marker tests/docs/test_docs.py reads on the line before a code block the docs test does not run
NOT_RUN = "<!-- docs-test: not run: {} -->"


def fe(x, digits=2):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    return f"{x:.{digits}e}"


def ft(s):
    """CPU seconds, readable."""
    if s is None:
        return "–"
    if s < 1e-3:
        return f"{s * 1e6:.0f} µs"
    if s < 1:
        return f"{s * 1e3:.1f} ms"
    return f"{s:.2f} s"


def lvl(x):
    return f"1e{int(round(math.log10(x)))}"


def fh(h):
    return f"{h:g}"


def cell_name(r):
    if r["code"].startswith("quatbeam"):
        s = f"{r['elements']}{' el/leg' if r['scene'] == 's1' else ' el'} × order {r['order']}, h = {fh(r['h'])}"
        if r.get("scheme", "mid") != "mid":
            s += f", {r['scheme']}"
        if r.get("placement", "equi") != "equi":
            s += f", {r['placement']}"
        if r.get("qp"):
            s += f", {r['qp']} GP"
        if r.get("tol") and abs(r["tol"] - 1e-8) > 1e-20:
            s += f", tol {r['tol']:g}"
        if r.get("step_tol"):
            s = s.replace(f"h = {fh(r['h'])}", f"h ≤ {fh(r['h'])}") + f", stepTolerance {r['step_tol']:g}"
        return s
    s = f"{r['elements']}{' el/leg' if r['scene'] == 's1' else ' el'}, h = {fh(r['h'])}"
    if r.get("adaptive"):
        s += " (adaptive step)"
    return s


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    for row in rows:
        out.append("| " + " | ".join(str(c) for c in row) + " |")
    return "\n".join(out)


def us(x, digits=1):
    return f"{x:.{digits}f} µs"


def sp(st):
    return f"{100 * st['spread']:.0f} %"


def iqr(st, digits=2):
    """The interquartile range over the rounds, for differences (a relative spread of a small median means little)."""
    q1, q3 = np.percentile(st["rounds_us"], [25, 75])
    return f"IQR {q1:.{digits}f} to {q3:.{digits}f} µs"


# ---------------------------------------------------------------------------------------------
# Pieces of sections


def bench_goal(bench):
    if not bench:
        return ["Per Newton iteration ≤ 3× one LU factorisation + solve (the one Newton uses)", "not measured in this run (`cargo bench --bench step`)", "not measured"]
    worst = max(c["iteration_per_lu"] for c in bench["cases"])
    return ["Per Newton iteration ≤ 3× one LU factorisation + solve (the one Newton uses)",
            "; ".join(f"{c['case']}: {c['iteration_per_lu']:.2f}×" for c in bench["cases"]),
            "met" if worst <= 3 else "**not met**"]


def bench_section(bench):
    L = ["### Split per Newton iteration: assembly, factorisation, solve (`cargo bench --bench step`)\n"]
    if not bench:
        L.append("Not measured in this run (`report/run.py` runs `cargo bench --bench step -- --json target/perf/bench_step.json`).\n")
        return L
    rows = [[c["case"], c["dofs"], f"{c['iterations_per_step']:.2f}", f"{c['step_us']:.1f}", f"{c['iteration_us']:.1f}",
             f"{c['assembly_us']:.1f}", f"{c['factor_us']:.1f}", f"{c['solve_us']:.1f}", f"{c['rest_us']:.1f}",
             f"{c['iteration_per_lu']:.2f}"] for c in bench["cases"]]
    L.append(f"S3 step load, h = {bench['h']}, medians over {bench['rounds']} interleaved rounds of {bench['steps']} steps, times in µs. "
             "Assembly = one residual + tangent assembly (`step_jacobian` minus its dense copy); factorisation = factor + "
             "solve of the solver Newton uses (`Auto`: the node-block banded LU on these patterns) minus its solve alone; "
             "solve = forward and back substitution on the factored matrix; rest = "
             "per iteration minus the three (per-step work and residual-only convergence checks, spread over the "
             "iterations; it can come out slightly negative because most final checks are residual-only and cheaper than a "
             "full assembly). docs/benchmarks.md has the full bench tables and their spread.\n")
    L.append(table(["case", "unknowns", "iterations / step", "step", "Newton iteration", "assembly", "factorisation", "solve",
                    "rest", "iteration / (factor + solve)"], rows))
    L.append("\nThe goal of issue 6 names one banded LU; the last column compares with the faster solver actually used, "
             "which is the stricter reading.\n")
    L.append("")
    return L


def fmi_goal(rec):
    if rec is None:
        return ["FMU cost per 1 ms step ≤ 20 µs", "not measured by this report", "pending"]
    tot = fmi_rust(rec)["fmu_lockstep"]["median_us"]
    layer = fmi_layer(rec)["median_us"]
    lib = fmi_rust(rec)["lib_lockstep"]["median_us"]
    return ["FMU cost per 1 ms step ≤ 20 µs (50× faster than real time)",
            f"{us(tot)} per doStep ({1000 / tot:.1f}× faster than real time); of it the FMI layer {us(layer, 2)}, "
            f"the library's physics the rest; fmpy adds {us(rec['fmpy_overhead_negligible_us'])}",
            "met" if tot <= 20 else (f"**not met** (the library's physics alone costs {lib / 20:.1f}× the target; "
                                     f"the FMI layer's own part is far below it)")]


def fmi_summary(rec):
    """The set-up of the measurement and the verdict on the 20 µs target."""
    r = fmi_rust(rec)
    tot, lib = r["fmu_lockstep"], r["lib_lockstep"]
    tight = rec["rust_fmu_tight"]
    its = rec["iterations_per_step"]
    L = ["## FMI overhead\n"]
    L.append(f"The default scene (`scenes/cantilever.xml` = S3, with 8 elements of order 2, midpoint, maxStep = 1 ms, "
             f"Newton tolerance 1e-8, set before initialisation whatever its start values are) under the S3 tip force step F = (0, 30, −80) N, communication step 1 ms, "
             f"{rec['steps']} steps from t = 0 per round, {rec['rounds']} interleaved rounds (+1 warm-up) per "
             f"measurement; medians over rounds, spread = (max − min) / median. Measured {rec['started']} to "
             f"{rec['finished']}, commit {rec['git']}, {rec['rustc']}, Python {rec['python']}, fmpy {rec['fmpy']}; "
             f"load average {', '.join(f'{x:.2f}' for x in rec['load_start'])} at the start, "
             f"{', '.join(f'{x:.2f}' for x in rec['load_end'])} at the end (1, 5, 15 min; 2 cores shared with other work, "
             f"so absolute times move with the load; the differences and the negligible-step numbers much less).\n")
    verdict = ("**The 20 µs target is met**" if tot["median_us"] <= 20 else
               "**The 20 µs target is not met, and cannot be by the FMI layer**")
    L.append(f"{verdict}: the median doStep costs {us(tot['median_us'])} "
             f"through the exported functions ({1000 / tot['median_us']:.1f}× faster than real time, not 50×; the tight loop's "
             f"mean per round, preemptions of the shared machine included, is {us(tight['median_us'])}), and the "
             f"library alone needs {us(lib['median_us'])} for the identical work: {its:.2f} Newton iterations per step, "
             f"each an assembly of residual and tangent plus a banded LU (docs/benchmarks.md). The FMI layer's own part is "
             f"**{us(fmi_layer(rec)['median_us'], 2)} per step** in place and "
             f"**{us(r['micro_fmi_layer']['median_us'], 2)}** with warm caches (micro), well under 20 µs"
             + (f"; meeting the target needs a library step about {lib['median_us'] / 20:.1f}× cheaper" if lib["median_us"] > 20 else "")
             + ". fmpy adds "
             f"{us(rec['fmpy_overhead_negligible_us'])} per step on top (below).\n")
    return L


def fmi_harness(rec):
    """Rust harness: the exported functions against the library (benches/fmu_step.rs)."""
    r = fmi_rust(rec)
    tot, lib = r["fmu_lockstep"], r["lib_lockstep"]
    tight = rec["rust_fmu_tight"]
    L = []
    L.append("### Rust harness: the exported functions against the library (`benches/fmu_step.rs`)\n")
    L.append("Each step a host's four calls: fmi2SetReal of the 6 inputs, fmi2DoStep, fmi2GetReal of the 24 Real outputs, "
             "fmi2GetInteger of `solver.iterations`; the library does the same work through `Simulation` built from the "
             "same scene file with the same settings: `set_load` + `set_load_rate`, `advance(t + h − time, maxStep)`, and "
             "the same 25 outputs read through its accessors (energies included). Checked in every step, not timed: equal "
             "Newton iterations (the FMU's `solver.iterations` against `StepStats`) and bitwise equal outputs; the host "
             "logger is never called.\n")
    rows = [
        ["FMU, tight loop (mean per round)", us(tight["median_us"]), sp(tight), "SetReal + DoStep + GetReal + GetInteger, the run timed once"],
        ["library, tight loop (mean per round)", us(rec["rust_lib_tight"]["median_us"]), sp(rec["rust_lib_tight"]), "the same work through `Simulation`"],
        ["**FMU, lockstep (median step)**", f"**{us(tot['median_us'])}**", sp(tot), "every call timed, alternating with the library step by step"],
        ["**library, lockstep (median step)**", f"**{us(lib['median_us'])}**", sp(lib), "the same work"],
        ["FMU − library, lockstep", us(r["diff_lockstep"]["median_us"], 2), iqr(r["diff_lockstep"]),
         "median of the per-step differences at equal physical states: within the step's jitter"],
        ["  inputs: SetReal − (set_load + set_load_rate), lockstep", us(r["set_diff"]["median_us"], 2), iqr(r["set_diff"]), "calls timed in place"],
        ["  outputs: GetReal + GetInteger − accessors, lockstep", us(r["get_diff"]["median_us"], 2), iqr(r["get_diff"]), "calls timed in place"],
        ["  step: DoStep − advance, lockstep", us(r["dostep_diff"]["median_us"], 2), iqr(r["dostep_diff"]), "the difference of two ~180 µs numbers: noise"],
        ["  step: DoStep − (inputs + advance), negligible step", us(r["micro_dostep_negligible"]["median_us"] - r["micro_lib_negligible"]["median_us"], 3), "",
         "the layer's work in fmi2DoStep without the physics"],
    ]
    if "fmi_layer_in_place" in r:
        rows.append(["**FMI layer per step, in place**", f"**{us(r['fmi_layer_in_place']['median_us'], 2)}**", iqr(r["fmi_layer_in_place"]),
                     "the two lockstep call differences + the negligible-step doStep difference"])
    rows.append(["**FMI layer per step, micro (warm caches)**", f"**{us(r['micro_fmi_layer']['median_us'], 2)}**", iqr(r["micro_fmi_layer"]),
                 "the same three parts, each repeated at a fixed state"])
    L.append(table(["per communication step", "median", "spread (differences: interquartile range)", "what"], rows))
    L.append("")
    L.append("The FMU-minus-library difference of the tight loops is not a result: it is the difference of two "
             f"numbers of ~{tight['median_us']:.0f} µs whose round-to-round spread is larger than it (a round's mean takes in "
             "every preemption by the other work on the machine; the lockstep medians do not). The lockstep pairs "
             "cancel the state-dependent Newton cost, but a step's timing jitter of a few µs still hides what the layer adds "
             "inside fmi2DoStep; that part is measured without the physics: fmi2DoStep with h = 1e-13 s, which the library "
             "skips (no internal step), so the FMI layer's per-step work (argument and time checks, maxStep, inputs to "
             "loads, counts) is all that is timed, against the library's same call.\n")
    return L


def fmi_hosts(rec):
    """Python hosts on the packaged FMU (report/fmi_overhead.py)."""
    r = fmi_rust(rec)
    tight = rec["rust_fmu_tight"]
    L = []
    L.append("### Python hosts on the packaged FMU (`report/fmi_overhead.py`)\n")
    L.append("`target/fmu/quatbeam.fmu` in fmpy's `FMU2Slave` (setReal + doStep + getReal + getInteger per step, no recording), "
             "the same four C functions through ctypes with argument arrays built once, and `fmpy.simulate_fmu` over the "
             "same steps (inputs as a constant signal, the 25 outputs recorded, its instantiation and set-up included). "
             "Overheads are against the Rust harness's FMU loop; the negligible-step loops (the same four calls with "
             "h = 1e-13 s, no physics) give the host's own cost without the physics noise.\n")
    m = rec["micro"]
    rl = rec["rust_loop_negligible"]
    rows = [
        ["Rust harness (exported functions called from Rust)", us(tight["median_us"]), sp(tight), us(rl["median_us"], 2), "–"],
        ["ctypes", us(rec["ctypes_loop"]["median_us"]), sp(rec["ctypes_loop"]), us(m["ctypes_loop_negligible"]["median_us"], 2),
         us(rec["ctypes_overhead_negligible_us"], 2)],
        ["fmpy FMU2Slave", us(rec["fmpy_loop"]["median_us"]), sp(rec["fmpy_loop"]), us(m["fmpy_loop_negligible"]["median_us"], 2),
         f"**{us(rec['fmpy_overhead_negligible_us'], 2)}**"],
        ["fmpy.simulate_fmu (set-up included)", us(rec["simulate_fmu"]["median_us"]), sp(rec["simulate_fmu"]), "–",
         f"{us(rec['simulate_minus_rust_us'])} (from the loop)"],
    ]
    L.append(table(["host, per communication step", "with the physics (mean per round)", "spread", "negligible step (no physics)", "host's own cost (negligible-step loop − Rust's)"], rows))
    L.append("")
    L.append(f"From the loops with the physics, fmpy − Rust = {us(rec['fmpy_minus_rust_us'])} and ctypes − Rust = "
             f"{us(rec['ctypes_minus_rust_us'])} per step (separate processes, the harness runs alternating with chunks of the Python "
             f"rounds, so machine noise of the order of 10 % of the physics enters; the negligible-step column is the precise "
             f"number). fmpy − ctypes, interleaved in "
             f"one process: {us(rec['fmpy_minus_ctypes']['median_us'])} ({iqr(rec['fmpy_minus_ctypes'], 1)}). The calls "
             f"alone, at a fixed state: fmpy setReal {us(m['fmpy_set']['median_us'], 2)}, getReal + getInteger "
             f"{us(m['fmpy_get']['median_us'], 2)}; ctypes {us(m['ctypes_set']['median_us'], 2)} and "
             f"{us(m['ctypes_get']['median_us'], 2)}; from Rust {us(r['micro_set_real']['median_us'], 2)} and "
             f"{us(r['micro_get_real_int']['median_us'], 2)}.\n")
    return L


def fmi_states(rec):
    """The FMU state functions."""
    r = fmi_rust(rec)
    tot = r["fmu_lockstep"]
    L = []
    L.append("### FMU state functions (per call, at a state along the run)\n")
    rows = [[name, us(r[k]["median_us"], 2), sp(r[k])] for name, k in [
        ("fmi2GetFMUstate (new) + fmi2FreeFMUstate", "micro_get_fmu_state_new_free"),
        ("fmi2GetFMUstate (into an existing state)", "micro_get_fmu_state_reuse"),
        ("fmi2SetFMUstate", "micro_set_fmu_state"),
        ("fmi2SerializedFMUstateSize (state already encoded)", "micro_serialized_size"),
        (f"fmi2SerializeFMUstate ({r['state_bytes']} bytes, state already encoded)", "micro_serialize"),
        ("checkpoint per step: GetFMUstate + SerializedFMUstateSize + SerializeFMUstate", "micro_checkpoint"),
        ("fmi2DeSerializeFMUstate (into an existing state)", "micro_deserialize"),
        ("for comparison: the library's `Simulation::clone`", "micro_sim_clone"),
    ] if k in r]
    L.append(table(["call", "median", "spread"], rows))
    L.append("")
    g, st = r["micro_get_fmu_state_reuse"]["median_us"], r["micro_set_fmu_state"]["median_us"]
    L.append(f"A master that rolls back (GetFMUstate before each step, SetFMUstate on rejection) pays {us(g)} per step, "
             f"{us(st)} more per rejected step: a `Simulation` clone each, {100 * g / tot['median_us']:.0f} % of a step. "
             f"Checkpointing to bytes adds the encoding and its FNV-1a checksum, once per state (the size call encodes, "
             f"the serialize call copies). fmi2DeSerializeFMUstate checks the checksum and restores into a clone of the "
             f"last simulation it built for the same parameters.\n")
    return L


def fmi_baseline(rec):
    """The harness numbers before and after (if the record has a baseline)."""
    r = fmi_rust(rec)
    L = []
    b = rec.get("baseline")
    if b:
        br = b["rust"]
        keys = [("FMI layer per step, micro (warm caches)", "micro_fmi_layer"),
                ("fmi2DoStep with a negligible step", "micro_dostep_negligible"),
                ("fmi2SetReal (6)", "micro_set_real"),
                ("fmi2GetReal (24) + fmi2GetInteger (1)", "micro_get_real_int"),
                ("(SetReal − inputs) in place, lockstep", "set_diff"),
                ("(GetReal + GetInteger − reads) in place, lockstep", "get_diff"),
                ("checkpoint: GetFMUstate + SerializedFMUstateSize + SerializeFMUstate", "micro_checkpoint"),
                ("fmi2DeSerializeFMUstate", "micro_deserialize"),
                ("FMU, median step (lockstep, with the physics)", "fmu_lockstep"),
                ("library, median step (lockstep, the same work)", "lib_lockstep")]
        rows = [[name, us(br[k]["median_us"], 2), us(r[k]["median_us"], 2)] for name, k in keys if k in br and k in r]
        L.append("### Before and after: the base version's harness in the same run\n")
        how = (f"run alternating with the current harness, the same rounds, pooled the same way (binary "
               f"`{b.get('binary', '?')}`)" if b.get("interleaved") else "measured separately, not interleaved with this run")
        L.append(f"Baseline: {b['label']}; {how}. The baseline binary is the harness of this commit built against the base "
                 "version's library (`report/build_base.sh COMMIT`: a detached worktree of COMMIT with this commit's "
                 "`benches/fmu_step.rs` and `examples/sweep.rs`, built there).\n")
        L.append(table(["", "before", "after"], rows))
        L.append("")
    return L


def fmi_reproduce(rec):
    """The commands behind the record."""
    L = []
    L.append("Reproduce:\n")
    L.append(NOT_RUN.format("the FMI overhead stage of the report, minutes") + "\n```sh\n" + "\n".join(rec.get("commands", []))
             + "\ncargo bench --bench fmu_step    # the harness alone, tables on stdout\n```\n")
    return L


def fmi_section(rec):
    """## FMI overhead, from the record of report/fmi_overhead.py (None: not measured)."""
    if rec is None:
        return ["## FMI overhead\n", "Not measured in this run (`report/run.py --only fmi` runs `report/fmi_overhead.py`).\n"]
    return [line for part in (fmi_summary, fmi_harness, fmi_hosts, fmi_states, fmi_baseline, fmi_reproduce) for line in part(rec)]


def s2_reference(recs, a):
    """S2: the reference against the published behaviour (energy after the loads, u_x of end A at
    t = 30), the published set-up, and how the error grows in time."""
    L = []
    ref = a["ref"]
    e5, drift, _ = s2_energy(ref)
    t_last = s2_horizon(ref)
    ux = np.asarray(ref["end_a"], float)[-1, 0] - PUBLISHED_S2["end_a_x0"]
    if e5 is not None:
        L.append(f"Checked against the published behaviour (docs/scenes.md S2: Zupan & Zupan 2019, Example 5.1, computed with 2 elements "
                 f"of order 3, 4 Gauss points, h = 0.1: total energy about {PUBLISHED_S2['energy']:g} once the loads are off, "
                 f"constant to plotting accuracy; u_x of end A about {PUBLISHED_S2['ux_a']:g} at t = 30). The reference: total "
                 f"energy **{e5:.2f} at t = 5**, constant to **{fe(drift)}** (max |E − E(5)| / E(5) up to t = {t_last:g}), "
                 f"{100 * (e5 / PUBLISHED_S2['energy'] - 1):+.1f} % from the published value (explained below); "
                 + (f"u_x of end A at t = 30 **{ux:.2f}** (published about {PUBLISHED_S2['ux_a']:g}).\n" if t_last >= 30 - 1e-9
                    else f"(horizon {t_last:g}: too short for the published u_x at t = 30).\n"))
    # the published set-up and its neighbours: energy and u_x
    pub = [r for r in recs if r["scene"] == "s2" and r["code"] == "quatbeam" and r["elements"] == 2 and r["order"] == 3]
    rows = []
    for r in [ref] + [r for r in recs if r["scene"] == "s2" and r.get("tag") == "refcheck-mesh"] + sorted(
            pub, key=lambda r: (r.get("qp") or 0, r.get("scheme", "mid"), r.get("tol", 1e-8), -r["h"])):
        if not r["ok"]:
            rows.append([cell_name(r), r.get("tag", ""), "FAILED", "–", "–", "–", "–"])
            continue
        E, d, _ = s2_energy(r)
        ux_r = np.asarray(r["end_a"])[-1, 0] - PUBLISHED_S2["end_a_x0"]
        rows.append([cell_name(r), r.get("tag", ""), f"{E:.2f}" if E is not None else "–", fe(d),
                     f"{ux_r:.2f}" if t_last >= 30 - 1e-9 else "–", fe(r.get("e")) if r is not ref else "0 (reference)",
                     fe(r.get("e_10")) if r is not ref else "0"])
    L.append("The published set-up (2 elements of order 3: with 4 Gauss points as published, `published`, and with the library's "
             "reduced rule, 3 points), next to the reference and its mesh check:\n")
    L.append(table(["run", "tag", "E after the loads (t = 5)", "energy drift t ≥ 5", "u_x(A) at t = 30", "e (0–30)", "e (0–10)"], rows))
    L.append("")
    fine_pub = [r for r in pub if r["ok"] and r.get("qp") == 4 and r.get("scheme", "mid") == "mid" and abs(r.get("tol", 1e-8) - 1e-8) < 1e-20]
    if fine_pub and e5 is not None:
        fp = min(fine_pub, key=lambda r: r["h"])
        Ep = s2_energy(fp)[0]
        L.append(f"The published ≈ {PUBLISHED_S2['energy']:g} matches quatbeam on the published mesh, not the converged beam "
                 f"(so the 1 % is, as far as these runs tell, the discretisation error of that mesh): "
                 f"quatbeam's published set-up gives {Ep:.2f} at its smallest step (h = {fh(fp['h'])}), the converged reference "
                 f"{e5:.2f} ({100 * (e5 / Ep - 1):+.1f} %). The energy after the loads is the work the loads did, which depends "
                 f"on the motion of end A while they act: 2 elements of order 3 with full integration (4 points) respond "
                 f"differently from the converged beam"
                 + (lambda red: f"; with reduced integration the same mesh gives {s2_energy(red)[0]:.2f} (h = {fh(red['h'])}, "
                    f"{100 * (s2_energy(red)[0] / e5 - 1):+.2f} % from the reference)" if red else "")(
                     min([r for r in pub if r["ok"] and not r.get("qp") and r.get("scheme", "mid") == "mid"
                          and abs(r.get("tol", 1e-8) - 1e-8) < 1e-20], key=lambda r: r["h"], default=None))
                 + ".\n")
        red_fine = min([r for r in pub if r["ok"] and not r.get("qp") and r.get("scheme", "mid") == "mid"
                        and abs(r.get("tol", 1e-8) - 1e-8) < 1e-20 and r.get("e") is not None], key=lambda r: r["e"], default=None)
        if red_fine and fp.get("e") is not None:
            L.append(f"The same holds for the trajectory: the published set-up's error levels off at e = {fe(fp['e'])} "
                     f"(h = {fh(fp['h'])}: its mesh error with 4 Gauss points), the same mesh with reduced integration reaches "
                     f"{fe(red_fine['e'])} ({cell_name(red_fine)}); the grid therefore uses the library's reduced rule.\n")
    # the error in time
    q = s2_time_runs(a)  # with e_5, e_chord, e_mid (perf_analysis.s2_time_errors)
    if q and t_last > S2_SECOND_HORIZON + 1e-9:
        ratio = float(np.median([r["e"] / r["e_10"] for r in q]))
        ratio5 = float(np.median([r["e_10"] / r["e_5"] for r in q if r["e_5"]]))
        rot = float(np.median([max(r["e_chord"], r["e_mid"]) / r["e"] for r in q]))
        L.append(f"**The error grows in time: a phase drift of the tumbling.** Over the {len(q)} quatbeam runs with e < 0.5, the "
                 f"median of e(0–30) / e(0–10) is {ratio:.1f} and of e(0–10) / e(0–5) {ratio5:.1f}: after the loads the error "
                 f"grows about linearly with time. The error of the chord length |r_B − r_A| (shape and stretch, invariant "
                 f"under rotation) and of the mid-chord (r_A + r_B) / 2 (near the centre of mass, whose motion the total impulse "
                 f"fixes) are a median {100 * rot:.0f} % of e (the larger of the two): the bulk of e is the beam "
                 f"turning at a slightly wrong rate, a rotation phase error that accumulates over the free flight. The headline keeps "
                 f"the published horizon of docs/scenes.md (0 to 30); e over 0 to 10 is given as a second horizon (5 s of free "
                 f"flight) in the headline section.\n")
        show = {id(r): r for r in q if r.get("tag") == "published" and abs(r["h"] - 0.1) < 1e-12}
        for lv in LEVELS:
            c = cheapest(a["by_code"]["quatbeam"], lv)
            if c is not None and c.get("e_10"):
                show[id(c)] = c
        rows = [[cell_name(r), fe(r["e_5"]), fe(r["e_10"]), fe(r["e"]), fe(r["e_chord"]), fe(r["e_mid"])]
                for r in sorted(show.values(), key=lambda r: -r["e"])]
        L.append("Selected runs (the published set-up at h = 0.1 and the headline runs), errors / L:\n")
        L.append(table(["run", "e (0–5)", "e (0–10)", "e (0–30)", "chord length (0–30)", "mid-chord (0–30)"], rows))
        L.append("")
    bg = [r for r in recs if r["scene"] == "s2" and r["code"] == "quatbeam" and r.get("scheme", "mid") != "mid"]
    if bg:
        parts = []
        for r in bg:
            if r["ok"]:
                E, d, Eend = s2_energy(r)
                parts.append(f"{cell_name(r)}: E(5) = {E:.2f}, E(30) = {Eend:.2f} (drift {fe(d)}), e = {fe(r.get('e'))}")
            else:
                parts.append(f"{cell_name(r)}: failed at t = {r.get('fail_time')}")
        L.append("Beta-gamma (Newmark) on the published set-up, for comparison with the energy-conserving midpoint scheme: "
                 + "; ".join(parts) + "."
                 + (" All completed to the end of the horizon: the loss of energy stability and of Newton convergence at "
                    "h ≥ 0.1 that Simo, Tarnow & Doblaré (1995) report for Newmark-type rotation updates (docs/scenes.md S2) does not "
                    "show in this formulation's beta-gamma scheme here; it does not conserve the energy (drift above)."
                    if all(r["ok"] for r in bg) else "") + "\n")
    return L


# ---------------------------------------------------------------------------------------------
# The sections, in document order


def headline(p, out):
    """Title, the cheapest run per error level against the peers, S2 over two horizons, S3 at PyElastica's best."""
    L, scenes, analysis, summary = [], p.scenes, p.scene, p.summary
    quick_note = ("\n> **Quick smoke-test run** (`--quick`): short horizon (S3/S3r to 0.05 s, S1 to t = 3, S2 to t = 6), few cells, cheaper "
                  "references. These numbers only show that the machinery works; they are not the benchmark.\n") if out.quick else ""
    L.append("# Performance: speed against error, side by side with peer codes\n")
    L.append("Generated by `report/make_report.py` from the run records of `report/run.py`; every number below comes from "
             "the run described in [Reproduce](#reproduce).\n" + quick_note)
    L.append("## Headline: cheapest run that reaches each error level\n")
    L.append("Error e = max over the output times of |r_tip(t) − r_ref(t)| / total length (docs/scenes.md; S2: r_A, end A, "
             "where the loads act, over the whole horizon 0 to 30), with **one common "
             "reference trajectory per scene for every code**: quatbeam's finest run (see [References](#references-and-their-accuracy)). "
             "CPU = single-thread CPU seconds of the solve only (model set-up excluded). Ratio = peer CPU / quatbeam CPU at the same level.\n")
    hrows = []
    for scene in scenes:
        a = analysis[scene]
        for lv in LEVELS:
            q = summary.get((scene, lv, "quatbeam"))
            hr = [SCENE_NAMES[scene].split(" ")[0], lvl(lv)]
            flag = " †" if a["u_ref"] and lv < 3 * a["u_ref"] else ""
            hr.append(f"{ft(q['cpu_s'])}{flag} — {cell_name(q)}, e = {fe(q['e'])}" if q else "not reached")
            for code in ("exudyn", "pyelastica"):
                runs = a["by_code"][code]
                if not runs:
                    hr.append("not run" if scene in ("s3r", "s2") or code == "pyelastica" else "–")
                    continue
                p, _ = summary[(scene, lv, code)]
                if p:
                    ratio = p["cpu_s"] / q["cpu_s"] if q else None
                    hr.append(f"{ft(p['cpu_s'])} — {cell_name(p)}, e = {fe(p['e'])}" + (f"; **ratio {ratio:,.0f}**" if ratio else ""))
                else:
                    b = best(runs)
                    hr.append(f"not reached (best e = {fe(b['e'])}, {ft(b['cpu_s'])}, {cell_name(b)})" if b else "no successful run")
            hrows.append(hr)
    L.append(table(["scene", "level", "quatbeam", CODE_NAMES["exudyn"], CODE_NAMES["pyelastica"]], hrows))
    L.append("\n† below three times the estimated error of the reference itself: the run agrees with the reference to this "
             "level, but the reference cannot certify it (see the convergence study below).\n")
    if "s2" in analysis and analysis["s2"]["ref"] and analysis["s2"]["ref"]["t_end"] > S2_SECOND_HORIZON + 1e-9:
        a = analysis["s2"]
        q2 = [r for r in a["by_code"]["quatbeam"] if r.get("e_10") is not None]
        rows2 = []
        for lv in LEVELS:
            c = min([r for r in q2 if r["e_10"] <= lv], key=lambda r: r["cpu_s"], default=None)
            c30 = summary.get(("s2", lv, "quatbeam"))
            rows2.append([lvl(lv), f"{ft(c30['cpu_s'])} — {cell_name(c30)}, e = {fe(c30['e'])}" if c30 else "not reached",
                          f"{ft(c['cpu_s'])} — {cell_name(c)}, e(t ≤ 10) = {fe(c['e_10'])}" if c else "not reached"])
        L.append("**S2 over two horizons.** S2 is a free, tumbling beam: after the loads (t ≥ 5) a small error in its spin "
                 "becomes a phase error of the rotation that grows with time (see [S2](#s2-flying-spaghetti) under References), "
                 "so the error over the published horizon 0 to 30 (docs/scenes.md; the headline) is several times the error over 0 to 10 "
                 "(a second horizon, 5 s of free flight):\n")
        L.append(table(["level", "quatbeam, e over 0 ≤ t ≤ 30 (headline)", "quatbeam, e over 0 ≤ t ≤ 10"], rows2))
        L.append("")

    # PyElastica's best reachable error on S3
    if "pyelastica_best" in summary:
        b = best(analysis["s3"]["by_code"]["pyelastica"])
        pe_cheapest, q, ratio = summary["pyelastica_best"]
        L.append(f"**S3 at PyElastica's best reachable error** (e = {fe(b['e'])}, {ft(pe_cheapest['cpu_s'])}, {cell_name(pe_cheapest)}): "
                 + (f"quatbeam reaches it in {ft(q['cpu_s'])} ({cell_name(q)}, e = {fe(q['e'])}): **ratio {ratio:,.0f}**.\n" if q else "quatbeam does not reach it.\n"))
    return L


def goals(p, out):
    """The goals of issue 6, measured here."""
    L, analysis, summary, fmi, bench = [], p.scene, p.summary, p.fmi, p.bench
    L.append("### The goals of issue 6, measured here\n")
    grows = []

    def goal_ratio(scene, lv, need):
        if (scene, lv, "exudyn") not in summary:
            return ["–", "not measured"]
        p, q = summary[(scene, lv, "exudyn")]
        if q is None:
            return ["quatbeam does not reach the level", "**not met**"]
        if p is None:
            return [f"Exudyn does not reach it; quatbeam {ft(q['cpu_s'])}", "met (Exudyn cannot)"]
        ratio = p["cpu_s"] / q["cpu_s"]
        return [f"{ratio:,.0f}× ({ft(p['cpu_s'])} vs {ft(q['cpu_s'])})", "met" if ratio >= need else "**not met**"]

    grows.append(["S1 at 1e-2: ≥ 100× less CPU than Exudyn's cheapest"] + goal_ratio("s1", 1e-2, 100))
    grows.append(["S1 at 1e-3: ≥ 100× less CPU than Exudyn's cheapest"] + goal_ratio("s1", 1e-3, 100))
    grows.append(["S3 at 1e-2: ≥ 100× less CPU than Exudyn's cheapest"] + goal_ratio("s3", 1e-2, 100))
    for lv in (1e-3, 1e-4):
        q = summary.get(("s3", lv, "quatbeam"))
        a = analysis.get("s3")
        cert = "" if not (a and a["u_ref"] and lv < 3 * a["u_ref"]) else " (†: below 3× the reference's own estimated error)"
        grows.append([f"S3 at {lvl(lv)}: reached, CPU stated", f"{ft(q['cpu_s'])}, {cell_name(q)}, e = {fe(q['e'])}{cert}" if q else "not reached",
                      ("met" if not cert else "reached, not certified") if q else "**not met**"])
    if "pyelastica_best" in summary:
        pe, q, ratio = summary["pyelastica_best"]
        grows.append(["S3 at PyElastica's best error: ≥ 2,000× (aim 10,000×)",
                      f"{ratio:,.0f}× ({ft(pe['cpu_s'])} vs {ft(q['cpu_s'])})" if ratio else "not reached",
                      ("met" + (", aim reached" if ratio >= 1e4 else "") if ratio >= 2000 else "**not met**") if ratio else "**not met**"])
    grows.append(fmi_goal(fmi))
    grows.append(bench_goal(bench))
    L.append(table(["goal", "measured", "status"], grows))
    L.append("")
    return L


def method(p, out):
    """How it was measured."""
    L = []
    L.append("## How it was measured\n")
    L.append("- **Same work, same run, same machine.** `report/run.py` runs every code one after the other in one session on "
             "this machine (no two timed runs at once). Scenes, loads and output times are those of docs/scenes.md.")
    L.append("- **One common reference per scene.** quatbeam's finest run (tagged `reference`) is the reference for all codes; "
             "peers are *not* measured against themselves. Its own accuracy is estimated below from a step sequence on the "
             "same mesh and a coarser-mesh run at the same step.")
    L.append("- **Outputs.** S3/S3r: tip (last node) every 1e-3 s from 0 to 1 s; S2: end A (node 0, loaded) and end B (last node) "
             "every 0.1 from 0 to 30, and the total energy (kinetic + strain, its evaluation not timed); S1: free end (last node) and elbow every 0.1 from 0 "
             "to 30. A run whose step does not divide the output interval is sampled by cubic Hermite interpolation of the "
             "step states (position, velocity) — quatbeam at h > 1e-3 on S3, Exudyn at h > 0.1 on S1.")
    L.append("- **CPU time.** quatbeam: `CLOCK_THREAD_CPUTIME_ID` of the solving thread around `initialize` and the stepping "
             "loop (model build and solver set-up excluded); the median of up to 5 repeats while the repeats add up to less "
             "than 1 s. Exudyn: process CPU time around `mbs.SolveDynamic` (model building and `Assemble` excluded), one "
             "thread, median of up to 3 repeats under 1 s. PyElastica: process CPU time of the stepping loop after `finalize`, "
             "numba JIT warmed up on a small rod first, one run per cell (these runs are long).")
    L.append("- **Peer set-ups** as in docs/peers.md: Exudyn `ObjectBeamGeometricallyExact` with `NodeRigidBodyEP`, "
             "`ObjectConnectorCoordinate` clamp, S1 elbow by two nodes and `ObjectJointGeneric` on all six axes, "
             "generalized-alpha with spectral radius 0.9, modified Newton, relative tolerance 1e-6, EigenSparse, one thread, "
             "fixed step (a failed cell is run again with its adaptive step reduction and flagged). PyElastica "
             "`CosseratRod.straight_rod` with its shear and bend matrices replaced by diag(GA2, GA3, EA) and diag(EI2, EI3, GJ), "
             "`OneEndFixedBC`, a forcing class adding the tip force, `PositionVerlet`. PyElastica has no S1 set-up (docs/peers.md) "
             "and neither peer was run on S3r.")
    L.append("- **quatbeam** (library API, `examples/sweep.rs`): Newton tolerance 1e-8 (its default), midpoint scheme unless "
             "a beta-gamma scheme is named, equispaced nodes, reduced integration (the library's default, `order` Gauss points "
             "per element; runs marked \"N GP\" use N points: on S2 the published set-up, 2 elements of order 3 with 4 Gauss "
             "points, is run that way, tagged `published`); failing steps are halved by the library "
             "(counted as `halvings`). S2's loads (force (p/10, 0, 0), moment (0, p, p/2) at end A, dead) are applied linear over "
             "each step between their end values: exact for every step dividing 2.5 (all of the sweep's but h = 0.2).")
    L.append("- **Failures are results**: every failed run (no convergence, instability) is listed in [Failures](#failures).\n")
    return L


def references(p, out):
    """Per scene the reference, its step study and mesh check, the published checks (S1, S2)."""
    L, recs, scenes, analysis = [], p.recs, p.scenes, p.scene
    L.append("## References and their accuracy\n")
    for scene in scenes:
        a = analysis[scene]
        ref = a["ref"]
        if ref is None:
            L.append(f"- {SCENE_NAMES[scene]}: **no reference run** — errors not computed.\n")
            continue
        L.append(f"### {SCENE_NAMES[scene]}\n")
        L.append(f"Reference: quatbeam {cell_name(ref)}, {ref['dofs']} unknowns, {ref['steps']} steps, {ref['newton']} Newton "
                 f"iterations, {ft(ref['cpu_s'])}.\n")
        if a["study"]:
            srows = []
            for row in a["study"]:
                r = row["run"]
                srows.append([fh(r["h"]), fe(r["e"]) if r is not ref else "0 (reference)", fe(row["d_prev"]),
                              f"{row['order']:.2f}" if row.get("order") is not None else "–", ft(r["cpu_s"])])
            L.append("Step sequence on the reference's mesh (e against the reference; difference to the next smaller step; "
                     "observed order from successive differences):\n")
            L.append(table(["h", "e vs reference", "difference to next smaller h", "observed order", "CPU"], srows))
            L.append("")
        if a["mesh_run"]:
            L.append(f"Mesh check at the reference's step: {cell_name(a['mesh_run'])} differs from the reference by "
                     f"{fe(diff(a['mesh_run'], ref))}.\n")
        L.append(f"Estimated error of the reference: step part {fe(a['est_step'])} (Richardson with the observed order), mesh part "
                 f"≤ {fe(a['est_mesh'])} (coarse-mesh difference / 3); total **{fe(a['u_ref'])}**. Errors below "
                 f"3 × {fe(a['u_ref'])} = {fe(3 * a['u_ref'] if a['u_ref'] else None)} are marked † (not certified).\n")
        if scene == "s1":
            ts = np.arange(len(ref["tip"])) * ref["output_dt"]
            tip = np.asarray(ref["tip"])[:, 2]
            elb = np.asarray(ref["elbow"])[:, 2]
            if ts[-1] >= 26:
                t1, u1 = extremum(ts, tip, 10, 20, -1)
                t2, u2 = extremum(ts, elb, 20, 30, 1)
                L.append(f"Checked against the published behaviour (docs/scenes.md S1, cross-checked values): free-end out-of-plane "
                         f"minimum **{u1:.3f} at t = {t1:.2f}** (published {PUBLISHED_S1['free_min'][0]} at {PUBLISHED_S1['free_min'][1]}); "
                         f"elbow maximum **{u2:.3f} at t = {t2:.2f}** (published {PUBLISHED_S1['elbow_max'][0]} at {PUBLISHED_S1['elbow_max'][1]}).\n")
            else:
                L.append("(Horizon too short for the published extrema check.)\n")
        if scene == "s2":
            L.extend(s2_reference(recs, a))
        peers_here = [(c, best(a["by_code"][c])) for c in ("exudyn", "pyelastica") if a["by_code"][c]]
        if peers_here:
            L.append("Agreement of the peers' most accurate runs with this reference: " + "; ".join(
                f"{CODE_NAMES[c]} {cell_name(b)}: {fe(b['e'])}" for c, b in peers_here if b) + ".\n")
    return L


def plots(p, out):
    """The work-precision plots (made by perf_plots.py)."""
    L = []
    L.append("## Work-precision plots\n")
    L.append("Log-log error against CPU time; quatbeam one curve per element order (the Pareto front of that order, all its "
             "runs as faint dots; beta-gamma runs as triangles), the peers as separate curves (front) and markers (all runs). "
             "Dotted lines: 1e-2, 1e-3, 1e-4; grey band: below 3× the reference's estimated error.\n")
    for scene in p.scenes:
        L.append(f"![{SCENE_NAMES[scene]}]({out.images[scene]})\n")
    return L


def fronts(p, out):
    """The Pareto front of every code per scene."""
    L, scenes, analysis = [], p.scenes, p.scene
    L.append("## Pareto fronts\n")
    for scene in scenes:
        a = analysis[scene]
        L.append(f"### {SCENE_NAMES[scene]}\n")
        for code in CODES:
            runs = a["by_code"][code]
            if not runs:
                continue
            front = pareto(runs)
            prow = []
            for r in front:
                per_step = r["cpu_s"] / r["steps"] if r.get("steps") else None
                per_it = r["cpu_s"] / r["newton"] if r.get("newton") else None
                prow.append([cell_name(r), fe(r["e"]), ft(r["cpu_s"]), r.get("steps", "–"), r.get("newton") if r.get("newton") is not None else "–",
                             ft(per_step), ft(per_it), r.get("dofs", "–")])
            L.append(f"**{CODE_NAMES[code]}**\n")
            L.append(table(["run", "e", "CPU", "steps", "Newton iterations", "CPU / step", "CPU / iteration", "unknowns"], prow))
            L.append("")
    return L


def failures(p, out):
    """Failed runs, S2 runs that lost the phase, diverged runs, step halvings."""
    L, recs, scenes = [], p.recs, p.scenes
    L.append("## Failures\n")
    frows = []
    for scene in scenes:
        for r in [r for r in recs if r["scene"] == scene and not r["ok"]]:
            frows.append([SCENE_NAMES[scene].split(" ")[0], CODE_NAMES[r["code"]], cell_name(r), f"{r['fail_time']:g}" if r.get("fail_time") is not None else "–",
                          ft(r.get("cpu_s")), (r.get("failure") or "")[:160].replace("|", "/")])
    L.append(table(["scene", "code", "run", "last good output t", "CPU until then", "reason"], frows) if frows else "No run failed.")
    L.append("")
    div = [r for r in recs if r["ok"] and r.get("e") is not None and r["e"] > 0.5 and r["scene"] != "s2"]
    lost = [r for r in recs if r["ok"] and r.get("e") is not None and r["e"] > 0.5 and r["scene"] == "s2"]
    if lost:
        L.append("S2 runs that completed with e above 0.5 (end A more than half the length away from the reference's at some "
                 "time): a free beam tumbles, so a large e means the phase of the rotation is lost by t = 30, not necessarily a "
                 "divergence; the energy drift after the loads (t ≥ 5) tells the two apart:\n")
        L.append(table(["run", "e (0–30)", "e (0–10)", "E(5)", "energy drift t ≥ 5", "internal steps", "CPU"],
                       [[cell_name(r), fe(r["e"]), fe(r.get("e_10")), (lambda E: f"{E:.2f}" if E is not None else "–")(s2_energy(r)[0]),
                         fe(s2_energy(r)[1]), r.get("steps", "–"), ft(r["cpu_s"])] for r in lost]))
        L.append("")
    if div:
        L.append("Runs that completed without an error but diverged (tip error above half the length: not a solution):\n")
        L.append(table(["scene", "code", "run", "e", "internal steps", "CPU"],
                       [[r["scene"], CODE_NAMES[r["code"]], cell_name(r), fe(r["e"]), r.get("steps", "–"), ft(r["cpu_s"])] for r in div]))
        L.append("")
    halv = [r for r in recs if r["code"] == "quatbeam" and r.get("halvings")]
    if halv:
        L.append("quatbeam runs that needed step halvings (completed, counted in their CPU time): " + "; ".join(
            f"{r['scene']} {cell_name(r)}: {r['halvings']}" for r in halv) + ".\n")
    return L


def cost(p, out):
    """Cost per step and per Newton iteration from the sweep, then the bench split."""
    L, scenes, analysis = [], p.scenes, p.scene
    L.append("## Cost per step and per Newton iteration (quatbeam, from the sweep)\n")
    crow = []
    for scene in scenes:
        q = [r for r in analysis[scene]["by_code"]["quatbeam"] if r["ok"] and r.get("newton")]
        seen = set()
        for r in sorted(q, key=lambda r: (r["order"], r["elements"], r["h"])):
            key = (r["order"], r["elements"])
            if key in seen or r.get("scheme", "mid") != "mid":
                continue
            seen.add(key)
            crow.append([scene, r["elements"], r["order"], r["dofs"], fh(r["h"]), f"{r['newton'] / r['steps']:.2f}",
                         ft(r["cpu_s"] / r["steps"]), ft(r["cpu_s"] / r["newton"]), f"{1e9 * r['cpu_s'] / r['newton'] / r['dofs']:.0f} ns"])
    L.append("One row per (elements, order): the run with the smallest step of that mesh (steady state of Newton).\n")
    L.append(table(["scene", "elements", "order", "unknowns", "h", "iterations / step", "CPU / step", "CPU / iteration", "per iteration and unknown"], crow))
    L.append("")
    L.extend(bench_section(p.bench))
    return L


def fmi(p, out):
    """The FMI overhead."""
    return fmi_section(p.fmi)


def reading(p, out):
    """The reading of the numbers."""
    L, recs, analysis, summary = [], p.recs, p.scene, p.summary
    L.append("## Reading\n")
    reading = []
    if "s3" in analysis and analysis["s3"]["u_ref"]:
        a = analysis["s3"]
        st = a["study"]
        ords = [row.get("order") for row in st if row.get("order") is not None]
        reading.append(f"- **S3 is hard for every time integrator.** The step load excites bending modes far above the first; "
                       f"their phase errors accumulate over the 1 s horizon, so the maximum tip error converges slowly in the "
                       f"step (observed orders {', '.join(f'{o:.2f}' for o in ords)} on the reference's mesh) even though the "
                       f"scheme is second order. The reference therefore needs a very small step, and its estimated error "
                       f"({fe(a['u_ref'])}) bounds what can be certified on S3.")
    if "s3r" in analysis and analysis["s3r"]["study"]:
        ords = [row.get("order") for row in analysis["s3r"]["study"] if row.get("order") is not None]
        if ords:
            reading.append(f"- **S3r shows the scheme's true order**: observed {', '.join(f'{o:.2f}' for o in ords)} under the "
                           f"smooth ramp (second order expected for the midpoint scheme).")
    if "s2" in analysis and analysis["s2"]["ref"]:
        a = analysis["s2"]
        E, d, _ = s2_energy(a["ref"])
        mids = [r for r in a["by_code"]["quatbeam"] if r["ok"] and r.get("scheme", "mid") == "mid" and r.get("energy")]
        drifts = [(s2_energy(r)[1], r) for r in mids if s2_energy(r)[1] is not None]
        d8 = [d for d, r in drifts if abs(r.get("tol", 1e-8) - 1e-8) < 1e-20]
        fails = [r for r in a["by_code"]["quatbeam"] if not r["ok"]]
        ords = [row.get("order") for row in a["study"] if row.get("order") is not None]
        if drifts:
            dmax, rmax = max(drifts, key=lambda x: x[0])
            hmax = max(r["h"] for _, r in drifts)
            reading.append(f"- **S2: the midpoint scheme keeps the energy after the loads** in all {len(drifts)} successful midpoint runs, "
                           f"h = {fh(hmax)} included: drift at most {fe(max(d8) if d8 else None)} relative at the default Newton tolerance 1e-8 "
                           f"({fe(dmax)} for {cell_name(rmax)}), so the energy is no measure of accuracy here; the trajectory error "
                           f"over 30 s is dominated by the phase drift of the tumbling"
                           + (f", which converges at the scheme's second order (observed {', '.join(f'{o:.2f}' for o in ords)} in the "
                              f"reference's step study)" if ords else "") + "."
                           + (f" {len(fails)} S2 run(s) failed (listed under Failures)." if fails else ""))
    for scene in ("s3", "s1"):
        if scene not in analysis:
            continue
        for lv in (1e-2, 1e-3):
            if (scene, lv, "exudyn") in summary:
                p, q = summary[(scene, lv, "exudyn")]
                if p and q:
                    reading.append(f"- {SCENE_NAMES[scene].split(' ')[0]} at {lvl(lv)}: quatbeam {ft(q['cpu_s'])} "
                                   f"({cell_name(q)}) against Exudyn {ft(p['cpu_s'])} ({cell_name(p)}): {p['cpu_s'] / q['cpu_s']:,.0f}×.")
                elif q and not p:
                    reading.append(f"- {SCENE_NAMES[scene].split(' ')[0]} at {lvl(lv)}: Exudyn does not reach it in its sweep; "
                                   f"quatbeam needs {ft(q['cpu_s'])} ({cell_name(q)}).")
    if "pyelastica_best" in summary:
        pe, q, ratio = summary["pyelastica_best"]
        if q:
            reading.append(f"- PyElastica's best S3 error {fe(pe['e'])} costs {ft(pe['cpu_s'])} ({pe['steps']} explicit steps, "
                           f"{ft(pe['cpu_s'] / pe['steps'])} per step); quatbeam reaches it {ratio:,.0f}× cheaper.")
    if "s3" in analysis and analysis["s3"]["by_code"]["pyelastica"]:
        a = analysis["s3"]
        b = best(a["by_code"]["pyelastica"])
        if b:
            T = np.asarray(b["tip"])
            R = np.asarray(a["ref"]["tip"])
            n10 = max(2, len(T) // 10)
            early = float(np.max(np.linalg.norm(T[:n10] - R[:n10], axis=1)) / a["ref"]["total_length"])
            unstable = [r for r in a["by_code"]["pyelastica"] if not r["ok"]]
            reading.append(f"- PyElastica's error grows with time: {fe(early)} over the first tenth of the horizon, {fe(b['e'])} over "
                           f"1 s ({cell_name(b)}). Its response is slightly too stiff (first order in 1/n: the clamped first element "
                           f"cannot bend), so its phase drifts against the common reference; docs/peers.md's 0.045 at 128 elements was "
                           f"measured against a finer run of PyElastica itself, which shares that bias."
                           + (f" Unstable cells: {', '.join(cell_name(r) for r in unstable)}." if unstable else ""))
    many = [r for r in recs if r["code"] == "quatbeam" and r["ok"] and r.get("steps") and r["steps"] > 3 * r["t_end"] / r["h"]]
    if many:
        reading.append("- quatbeam's internal step control can multiply the work: " + "; ".join(
            f"{r['scene']} {cell_name(r)} took {r['steps']} internal steps instead of {r['t_end'] / r['h']:.0f} ({r['halvings']} halvings, {ft(r['cpu_s'])})"
            for r in many) + ". The library subdivides a step whose rotation per step exceeds its limit and halves a step whose "
            "Newton iteration fails, recursively; these runs completed and are counted at their full cost.")
    reading.append("- Where a quatbeam row is marked †, the run agrees with the reference better than the reference is known to "
                   "be accurate: such claims need a finer reference (smaller step) first.")
    L.extend(reading)
    L.append("")
    return L


def all_runs(p, out):
    """Every run per scene (folded)."""
    L, recs, scenes = [], p.recs, p.scenes
    L.append("## All runs\n")
    for scene in scenes:
        arows = []
        for r in sorted([r for r in recs if r["scene"] == scene], key=lambda r: (CODE_ORDER.index(r["code"]), r.get("order", 1), r["elements"], -r["h"], r.get("scheme", ""), r.get("qp") or 0, r.get("tol") or 0, -(r.get("step_tol") or 0))):
            row = [CODE_NAMES[r["code"]], cell_name(r), r.get("tag", "") or "", "ok" if r["ok"] else "FAILED", fe(r.get("e")),
                   fe(r.get("e_elbow")) if scene == "s1" else "", ft(r.get("cpu_s")), len(r.get("cpu_all") or []),
                   r.get("steps", "–"), r.get("newton") if r.get("newton") is not None else "–"]
            if scene == "s2":
                E, d, _ = s2_energy(r) if r["ok"] else (None, None, None)
                row[5] = fe(r.get("e_end_b"))
                row[5:6] = [row[5], fe(r.get("e_10")), f"{E:.2f}" if E is not None else "–", fe(d)]
            arows.append(row)
        L.append(f"<details><summary>{SCENE_NAMES[scene]}: {len(arows)} runs</summary>\n")
        if scene == "s2":
            head = ["code", "run", "tag", "status", "e (end A, 0–30)", "e (end B, 0–30)", "e (end A, 0–10)", "E(5)", "energy drift t ≥ 5",
                    "CPU (median)", "repeats", "steps", "Newton"]
        else:
            head = ["code", "run", "tag", "status", "e (tip)", "e (elbow)" if scene == "s1" else "", "CPU (median)", "repeats", "steps", "Newton"]
        L.append(table(head, arows))
        L.append("\n</details>\n")
    return L


def reproduce(p, out):
    """The commands of the run, the machine and the stages' provenance."""
    L, recs, meta = [], p.recs, p.meta
    L.append("## Reproduce\n")
    base = meta.get("base")
    L.append("From a fresh clone (Rust toolchain, python3.11; about "
             + ("a few minutes" if out.quick else "ten minutes of CPU" if out.targets else "half an hour of CPU") + "):\n")
    mode = " --quick" if out.quick else " --targets" if out.targets else ""
    if base:
        L.append(NOT_RUN.format("the report's run with the base version, minutes") + "\n```sh\nbash report/build_base.sh 4ed6e1b    # the base version's sweep, harness and FMU into target/base/4ed6e1b\n"
                 f"bash report/run.sh{mode} --base {base['dir']}\n```\n")
    else:
        L.append(NOT_RUN.format("the report's run, minutes") + f"\n```sh\nbash report/run.sh{mode}\n```\n")
    L.append("`report/run.sh` creates `.venv-report` (python3.11 -m venv), installs `report/requirements.txt` "
             "(exudyn 1.13.6, pyelastica 1.0.0, numpy, matplotlib, fmpy 0.3.32), builds `examples/sweep.rs` in release and runs "
             "`report/run.py`, which writes the cell lists and runs, one after the other:\n")
    steps = meta.get("steps", {})
    if steps:
        L.append(NOT_RUN.format("the report's stages by hand, minutes each") + "\n```sh\ncargo build --release --example sweep")
        for k in ("quatbeam_s3", "quatbeam_s3r", "quatbeam_s1", "quatbeam_s2", "quatbeam_base", "exudyn", "elastica", "fmi"):
            if k in steps:
                L.append(f"{steps[k]['command']}    # {steps[k]['wall_s']:.0f} s wall")
        L.append(f".venv-report/bin/python report/make_report.py --runs {os.path.relpath(out.runs, ROOT)} --doc {os.path.relpath(out.doc, ROOT)} --img {os.path.relpath(out.img, ROOT)}"
                 + (" --quick" if out.quick else "") + (" --targets" if out.targets else ""))
        L.append("```\n")
    kept = [(k, st["references_kept"]) for k, st in steps.items() if st.get("references_kept")]
    if kept:
        L.append("References kept (`--keep-references`: not run again): " + "; ".join(
            f"{k.replace('quatbeam_', '').upper()}: {x['runs']} runs of the stage started {x.get('started', '?')}, sweep built "
            f"{(x.get('build') or {}).get('built', '?')} from {(x.get('build') or {}).get('git', '?')}" for k, x in kept) + ".\n")
    L.append("One quatbeam scene, the other records kept: `.venv-report/bin/python report/run.py --only quatbeam --scenes s2`; "
             "`--report-only` remakes this page from the records in `target/perf/`. "
             "A single cell: `cargo run --release --example sweep -- scene=s3,el=4,order=4,h=5e-4` (JSON line on stdout; "
             "S2: `scene=s2,el=2,order=3,h=0.1,qp=4`); "
             "`.venv-report/bin/python report/peers_exudyn.py --out x.jsonl scene=s1,el=16,h=0.1`; "
             "`.venv-report/bin/python report/peers_elastica.py --out x.jsonl el=32,h=1.6e-6`.\n")
    L.append("### Machine\n")
    m = meta.get("machine", {})
    L.append(table(["", ""], [
        ["CPU", m.get("cpu", "?")], ["cores", m.get("cores", "?")],
        ["load average at start / end (1, 5, 15 min)", f"{', '.join(f'{x:.2f}' for x in meta.get('load_start', []))} / {', '.join(f'{x:.2f}' for x in meta.get('load_end', []))}"],
        ["platform", meta.get("platform", "?")], ["rustc", meta.get("rustc", "?")], ["python", meta.get("python", "?")],
        ["packages", ", ".join(f"{k} {v}" for k, v in meta.get("packages", {}).items())],
        ["quatbeam commit" + (" (the last stage run; all stages below)" if meta.get("partial_runs") else ""), meta.get("git", "?")],
        ["quatbeam sweep binary", (lambda b: f"built {b.get('built', '?')} from {b.get('git', '?')}, sources sha256 {b.get('src_sha256', '?')} (src/, examples/, Cargo.*)")(sweep_build(meta))], ["run", f"{meta.get('started', '?')} to {meta.get('finished', '?')}"],
    ]))
    builds = {k: st for k, st in steps.items() if st.get("build")}
    if len({(st["build"].get("src_sha256"), st["build"].get("git")) for st in builds.values()}) > 1 or meta.get("partial_runs"):
        L.append("\nThe stages were not all run in one session (`--scenes` / `--only` runs added to earlier records):\n")
        L.append(table(["stage", "session started", "sweep binary"], [
            [k, st.get("started", "?"), (f"built {st['build'].get('built', '?')} from {st['build'].get('git', '?')}, sources sha256 "
                                         f"{st['build'].get('src_sha256', '?')}") if st.get("build") else "–"]
            for k, st in steps.items()]))
        L.append("\nStages built from different commits or sources (the hash covers `src/`, `examples/` and `Cargo.*`) ran "
                 "different builds of the library at a different machine load: compare CPU times within a scene, not across "
                 "such stages; a full run (`bash report/run.sh`) puts every stage on one build.")
    loads = [r["load1"] for r in recs if isinstance(r.get("load1"), (int, float)) and math.isfinite(r["load1"])]
    if loads:
        L.append(f"\n1-minute load average recorded with each run: median {float(np.median(loads)):.2f}, range "
                 f"{min(loads):.2f} to {max(loads):.2f} (1.0 = one core busy: the timed run itself).")
    L.append("\nThe machine has 2 cores shared with other work; CPU times (not wall times) are reported, which load affects "
             "less, but cache and memory-bandwidth sharing still adds noise of the order of 10–30 %.\n")
    return L


def not_covered(p, out):
    """What this report does not measure."""
    L, fmi = [], p.fmi
    L.append("## Not covered here\n")
    L.append(("The FMI overhead (FMU through fmpy and a tight-loop harness) and the" if not fmi else "The")
             + " split of the cost per iteration into assembly, factorisation and solve "
             + ("are parts" if not fmi else "is a part") + " of issue 6 that this report does not measure yet. "
             "S2 is run by quatbeam only (the issue asks for peers on S3 and S1), with Zupan & Zupan's inertia "
             "rhoJ = diag(10, 10, 10); Simo & Vu-Quoc's variant diag(20, 10, 10) (docs/scenes.md S2) is not swept "
             "(`inertia=simo` runs it cell by cell).\n")
    return L


SECTIONS = (headline, goals, method, references, plots, fronts, failures, cost, fmi, reading, all_runs, reproduce, not_covered)


def targets_title(p, out):
    """Title of the page of a --targets run."""
    meta = p.meta
    return ["# Performance: the targets of issues 13 and 12 (a `--targets` run)\n",
            "Generated by `report/make_report.py --targets` from the run records of `report/run.py --targets`, last stage "
            f"measured at {meta.get('git', '?')}, finished {meta.get('finished', '?')}"
            + (" (the stages were run in more than one session: each stage's start and build are listed under "
               "[Reproduce](#reproduce))" if meta.get("partial_runs") else "")
            + "; every number below comes from those runs (commands in [Reproduce](#reproduce)). The whole work-precision "
              "report follows below, from its own run (`bash report/run.sh`).\n"]


def render(p, out, sections=SECTIONS) -> str:
    """docs/performance.md from the analysis `p` (the sections in order)."""
    lines = []
    for section in sections:
        lines.extend(section(p, out))
    return "\n".join(lines)
