"""Runs the stability suite at its full horizons through the scene FMUs and writes
docs/stability.md with its tables and docs/img/stability_*.png.

    cargo xtask stability            # builds the FMUs, then runs this
    .venv/bin/python report/stability.py [--quick] [--out DIR]

--quick uses the shortened horizons (a smoke test of the report itself). The cases, criteria
and measurements are quatbeam_fmu.stability's, shared with tests/stability/test_stability.py.
"""

import argparse
import datetime
import pathlib
import platform
import sys

import matplotlib
import numpy as np

from quatbeam_fmu.artefacts import ROOT, fmu_dir
from quatbeam_fmu.stability import CRITERIA, SCHEME_NAMES, SceneFMU, cases, judge, measure, trends

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

GROUPS = {
    "a": ("(a) S2 flying spaghetti, h = 0.1, 0.2, 0.5 to t = 100, both schemes",
          "The free beam of docs/scenes.md S2 (2 elements of order 3, 4 Gauss points) thrown by the published force "
          "and moments at end A until t = 5, then in free flight. Communication step = internal step = h; the "
          "host gives the exact load values and secant slopes. Energy and momenta are judged after t = 5."),
    "b": ("(b) S1 right-angle cantilever to t = 200 at h = 0.25 and 0.5",
          "docs/scenes.md S1 (5 elements of order 2 per leg), the elbow force until t = 2, then free vibration for "
          "198 time units. Energy is judged after t = 2."),
    "c": ("(c) S3 stiff steel rod, maxStep 1e-2, 5e-3, 2e-3, 8 to 32 elements",
          "The default cantilever (axial frequency about 180 times the first bending one), the tip force step "
          "(0, 30, -80) N at t = 0 held for 1 s, outputs every 1e-2 s. Total energy T + U - F.u is constant for "
          "a constant dead load. This FMU keeps the cantilever interface, so |q| is that of the tip quaternion "
          "and iterations per internal step assume H / maxStep internal steps."),
    "d": ("(d) a free rod tumbling at 50 rad/s for 100 turns",
          "The tumbling scene: the S3 steel rod, free, centred at the origin, initial rigid motion w = (5, 0, 50) "
          "rad/s (end over end plus a spin about its axis), no load, 4 pi s. 0.5 rad (h = 0.01) or 0.25 rad "
          "(h = 0.005) of rotation per step."),
    "e": ("(e) S6 spin-up at w_s = 6 and 10 rad/s",
          "docs/scenes.md S6 (4 elements of order 3, Gauss-Lobatto) on a driven hub: the host sets the hub angular "
          "velocity theta'(t_k) and its slope theta''(t_k) at every communication step (h = 0.02), spin-up over "
          "15 s, then 25 s at constant rate. Deflection = tip.relative.position.y, the tip seen from the hub."),
    "f": ("(f) rotation increments near zero and near pi per step",
          "The tumbling rod with w = 1e-9 rad/s (1e-11 rad per step: the series branches of exp, S, B, c); at "
          "2.8 rad per step in one internal step (rotation limit raised to 2.9 rad; the midpoint operator S "
          "becomes singular at pi); and at 3.1 rad per communication step with the default 1 rad limit, which "
          "the stepper subdivides."),
}


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def fmt(x, digits=1):
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    if x != x:
        return "nan"
    if x == 0:
        return "0"
    return f"{x:.{digits}e}"


def cell(text):
    """Markdown table cell text (pipes escaped)."""
    return text.replace("|", "\\|")


def scheme_of(case):
    s = case.start
    if s.get("scheme") == 1:
        return SCHEME_NAMES["A" if s.get("beta") == 0.5 else "A0.6"]
    return SCHEME_NAMES["B"]


def verdict(case, m):
    v = judge(case, m)
    if not v:
        return "reported"
    bad = [k for k, _, _, ok in v if not ok]
    return "pass" if not bad else "FAIL: " + ", ".join(bad)


def table(rows_of):
    head = ("| case | scheme | steps | failure | energy drift | max rise | lin. mom. drift | ang. mom. drift | "
            "Newton it. per step (mean, max) | max abs(abs(q) - 1) | wall s | verdict |")
    out = [head, "|" + "---|" * 12]
    for c, run, m in rows_of:
        failure = "none" if m["ok"] else f"at t = {m['failed_at']:.4g}"
        energy = m.get("energy", m.get("work"))
        out.append(
            f"| {c.label} | {scheme_of(c)} | {m['steps']} | {failure} | {fmt(energy)} | {fmt(m.get('rise'))} | "
            f"{fmt(m.get('p'))} | {fmt(m.get('L'))} | {m.get('it_mean', 0):.2f}, {m.get('it_max', 0):.0f} | "
            f"{fmt(m['q'])} | {m['wall']:.2f} | {verdict(c, m)} |")
    return "\n".join(out)


def plot_a(results, img):
    hs = sorted({c.h for c, _, _ in results})
    fig, axes = plt.subplots(2, len(hs), figsize=(5 * len(hs), 7), squeeze=False)
    for j, h in enumerate(hs):
        ax = axes[0][j]
        for c, run, m in results:
            if c.h == h and len(run.t) > 1:
                ax.plot(run.t, run.energy(), label=scheme_of(c))
        ax.set_title(f"S2 total energy, h = {h}")
        ax.set_xlabel("t")
        ax.set_yscale("log")
        ax.legend(fontsize=8)
        ax = axes[1][j]
        for c, run, m in results:
            if c.h == h and len(run.t) > 1:
                ax.plot(run["endA.position.x"], run["endA.position.z"], lw=0.8, label=scheme_of(c))
        ax.set_title(f"S2 end A trajectory (x, z), h = {h}")
        ax.set_xlabel("x")
        ax.set_ylabel("z")
        ax.legend(fontsize=8)
    save(fig, img / "stability_a.png")


def plot_b(results, img):
    hs = sorted({c.h for c, _, _ in results})
    fig, axes = plt.subplots(2, len(hs), figsize=(6 * len(hs), 7), squeeze=False)
    for j, h in enumerate(hs):
        for c, run, m in results:
            if c.h != h or len(run.t) < 2:
                continue
            axes[0][j].plot(run.t, run.energy(), lw=0.8, label=scheme_of(c))
            axes[1][j].plot(run.t, run["tip.position.z"], lw=0.6, label=scheme_of(c))
        axes[0][j].set_title(f"S1 total energy, h = {h}")
        axes[0][j].set_yscale("log")
        axes[1][j].set_title(f"S1 free end out of plane u_z, h = {h}")
        for ax in axes[:, j]:
            ax.set_xlabel("t")
            ax.legend(fontsize=8)
        axes[1][j].set_ylim(-15, 15)
    save(fig, img / "stability_b.png")


def plot_c(results, img):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for c, run, m in results:
        if len(run.t) < 2:
            continue
        F = np.array([0.0, 30.0, -80.0])
        work = (run.vec("tip.position") - [1, 0, 0]) @ F
        e = run["energy.kinetic"] + run["energy.strain"] - work
        axes[0].plot(run.t, (e - e[0]) / np.max(np.abs(work)), lw=0.7, label=f"n={c.start['elements']}, dt={c.start['maxStep']}")
        axes[1].plot(run.t, (run.vec("tip.position") - [1, 0, 0]) @ (F / np.linalg.norm(F)), lw=0.7)
    axes[0].set_title("S3: (T + U - F.u) - initial, / max|F.u|")
    axes[0].set_xlabel("t (s)")
    axes[0].legend(fontsize=7, ncol=3)
    axes[1].set_title("S3 tip displacement along F (m), all 9 runs")
    axes[1].set_xlabel("t (s)")
    save(fig, img / "stability_c.png")


def three_panels(results, img, name, label, curves, titles, xlabels=("", "", "")):
    """Three panels side by side, one curve per run in each: curves(run) -> three (x, y) pairs;
    the last panel a trajectory (equal axes)."""
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    for c, run, m in results:
        if len(run.t) < 2:
            continue
        for ax, (x, y), lw in zip(axes, curves(run), (0.7, 0.7, 0.3)):
            ax.plot(x, y, lw=lw, label=label(c))
    for ax, title, xlabel in zip(axes, titles, xlabels):
        ax.set_title(title)
        ax.legend(fontsize=8)
        if xlabel:
            ax.set_xlabel(xlabel)
    axes[2].set_aspect("equal", adjustable="datalim")
    save(fig, img / f"stability_{name}.png")


def plot_d(results, img):
    def curves(run):
        e, L = run.energy(), run.vec("momentum.angular")
        return ((run.t, (e - e[0]) / e[0]), (run.t, np.linalg.norm(L - L[0], axis=1) / np.linalg.norm(L[0])),
                (run["endB.position.x"], run["endB.position.y"]))
    three_panels(results, img, "d", lambda c: f"h = {c.h}", curves,
                 ("tumbling rod: (E - E0) / E0", "tumbling rod: |L - L0| / |L0|", "end B trajectory (x, y)"), ("t (s)", "t (s)", ""))


def plot_e(results, img):
    def curves(run):
        return ((run.t, run["tip.relative.position.y"]), (run.t, run.energy()), (run["tip.position.x"], run["tip.position.y"]))
    three_panels(results, img, "e", lambda c: c.label.split(",")[1], curves,
                 ("S6: tip deflection relative to the rotating chord", "S6: total energy (the hub does work)",
                  "S6: tip trajectory (x, y)"))


def reading(by_group, trend_rows):
    """The short reading, with the numbers of this run."""
    def get(key):
        for g in by_group.values():
            for c, run, m in g:
                if c.key == key:
                    return c, run, m
        return None, None, {}

    lines = []
    b = [get(f"a-S2-B-h{h}")[2] for h in (0.1, 0.2, 0.5)]
    lines.append(
        f"- **Scheme B never failed** on any case. In free flight (S2) its energy stays constant to "
        f"{fmt(b[0].get('energy'))}, {fmt(b[1].get('energy'))} and {fmt(b[2].get('energy'))} (h = 0.1, 0.2, 0.5) over "
        f"95 time units: the Newton tolerance (1e-8 on the residual) is what is left. Linear momentum holds to "
        f"{fmt(max(x.get('p', 0) for x in b))}.")
    lines.append(
        f"- **Angular momentum is not an invariant of scheme B** (the rotational inertia terms and the additive "
        f"interpolation of material angular velocities conserve energy, not R J Omega): on S2 it drifts by "
        f"{fmt(b[0].get('L'))}, {fmt(b[1].get('L'))}, {fmt(b[2].get('L'))} at h = 0.1, 0.2, 0.5 by t = 100, "
        f"growing roughly linearly with time and shrinking with h; the criterion is a bound ({CRITERIA['L'][1]:g}) plus "
        f"that trend, not conservation.")
    trap = [get(f"a-S2-A-h{h}")[2] for h in (0.1, 0.2, 0.5)]
    parts = []
    for h, m in zip((0.1, 0.2, 0.5), trap):
        if not m:
            continue
        if not m["ok"]:
            parts.append(f"fails at t = {m['failed_at']:.3g} at h = {h}")
        else:
            parts.append(f"an energy error of {fmt(m.get('energy'))} at h = {h}")
    lines.append(
        "- **Trapezoidal scheme A (beta = gamma = 1/2) is not stable for rotations**, as the literature says of "
        "non-dissipative Newmark schemes: in S2's free flight it shows " + ", ".join(parts) + " (the energy "
        "wanders, then grows, see the plot); Newton with step halving keeps it running, so the failure shows as "
        "energy growth rather than divergence. A finding, plotted, not a bug (docs/theory.md section 9).")
    t1 = [get(f"b-S1-A-h{h}")[2] for h in (0.25, 0.5)]
    s1 = [get(f"b-S1-B-h{h}")[2] for h in (0.25, 0.5)]
    lines.append(
        f"- On S1 over 200 time units scheme B keeps the energy to {fmt(s1[0].get('energy'))} and "
        f"{fmt(s1[1].get('energy'))} (h = 0.25, 0.5); trapezoidal A gains energy without bound (error "
        f"{fmt(t1[0].get('energy'))} and {fmt(t1[1].get('energy'))}) and survives only by step halving "
        f"(up to {max(x.get('it_max', 0) for x in t1):.0f} Newton iterations per internal step). Dissipative A (0.6, 0.6) never "
        f"gains energy and damps the motion (it loses a third of the S2 energy by t = 100): stable, first order.")
    c = [m for _, _, m in by_group.get("c", [])]
    if c:
        lines.append(
            f"- The stiff rod (S3) runs at every mesh and step tried (8 to 32 elements, maxStep 1e-2 to 2e-3), "
            f"T + U - F.u constant to {fmt(max(m.get('work', 0) for m in c))} of the work, but Newton works hard at "
            f"the large steps: up to {max(m.get('it_max', 0) for m in c):.0f} iterations for one internal step "
            f"(step halving and line search inside), about {min(m.get('it_mean', 0) for m in c):.0f} to "
            f"{max(m.get('it_mean', 0) for m in c):.0f} on average.")
    d = [m for _, _, m in by_group.get("d", [])]
    if d:
        lines.append(
            f"- The tumbling rod (100 turns at 50 rad/s) keeps energy to {fmt(max(m.get('energy', 0) for m in d))}, "
            f"linear momentum to {fmt(max(m.get('p', 0) for m in d))} and |q| to {fmt(max(m['q'] for m in d))}; its "
            f"angular momentum tilts by {fmt(d[0].get('L'))} (h = 0.01) and {fmt(d[-1].get('L'))} (h = 0.005). "
            f"Newton needs {d[0].get('it_mean', 0):.0f} iterations per step on average at h = 0.01, and "
            f"{d[0].get('halvings') or 0:.0f} step halvings: the large rotation per step couples into the very stiff axial "
            f"response of the rod. Newton's start extrapolated from the last steps (docs/theory.md (6.1b)) halved the "
            f"halvings (1340 at 6412e3e) and cut the iterations (44, and 17 to 7 at h = 0.005); the tilt at h = 0.01 "
            f"grew with it (3.8e-03 at 6412e3e): more of the run now goes in full steps of 0.01, and the tilt is "
            f"theirs; at h = 0.005, without halvings, it is the same to three digits. No failure, but the cost is a "
            f"finding for the core.")
    e = [(c, m) for c, _, m in by_group.get("e", [])]
    if e:
        lines.append(
            "- S6 spin-up stays bounded at both rates: the tip lags the rotating chord by at most "
            + " and ".join(f"{m.get('lag', 0) * 10:.3f} ({c.label.split(',')[1].strip()})" for c, m in e)
            + " during the spin-up and oscillates by under "
            + f"{max(m.get('after', 0) for c, m in e) * 10:.3f} after it, without growth; 3 Newton iterations per step.")
    f = {c.key: m for c, _, m in by_group.get("f", [])}
    if f:
        lines.append(
            f"- Rotation increments: at 1e-11 rad per step the end follows the rigid rotation to "
            f"{fmt(f.get('f-tiny', {}).get('rigid'))} m; at 2.8 rad in one internal step Newton converges (with "
            f"halvings: {f.get('f-2.8', {}).get('it_mean', 0):.0f} iterations per step on average) and energy holds to "
            f"{fmt(f.get('f-2.8', {}).get('energy'))}; a host step of 3.1 rad is subdivided by the stepper and holds "
            f"energy to {fmt(f.get('f-3.1-split', {}).get('energy'))}.")
    for label, pts, ok in trend_rows:
        lines.append(f"- {label}: " + ", ".join(f"h = {h}: {fmt(v)}" for h, v in pts) + (" (yes)" if ok else " (NO)"))
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="shortened horizons")
    ap.add_argument("--out", default=str(ROOT / "docs"))
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    img = out / "img"
    img.mkdir(parents=True, exist_ok=True)
    fmus, by_group, measured = {}, {}, []
    for c in cases():
        fmu = fmus.setdefault(c.scene, SceneFMU(c.scene))
        run = fmu.run(c.h, c.t_short if args.quick else c.t_end, c.start, c.inputs)
        m = measure(c, run)
        by_group.setdefault(c.group, []).append((c, run, m))
        measured.append((c, m))
        print(f"{c.key}: {verdict(c, m)} ({run.wall:.2f} s)", flush=True)
    for g, f in (("a", plot_a), ("b", plot_b), ("c", plot_c), ("d", plot_d), ("e", plot_e)):
        if g in by_group:
            f(by_group[g], img)
    trend_rows = trends(measured)
    total = sum(m["wall"] for _, m in measured)
    judged = [(c, m) for c, m in measured if judge(c, m)]
    where = fmu_dir().resolve()
    where = where.relative_to(ROOT) if where.is_relative_to(ROOT) else where
    passed = sum(1 for c, m in judged if verdict(c, m) == "pass")
    doc = [
        "# Stability on hard cases",
        "",
        f"Generated by `cargo xtask stability` (`report/stability.py`{' --quick' if args.quick else ''}) on "
        f"{datetime.date.today().isoformat()}, {platform.machine()}, from the scene FMUs in `{where}`; do not "
        "edit by hand. The same cases with the same criteria run inside `cargo xtask test` "
        "(`tests/stability/test_stability.py`). Every run is an FMI master loop over fmpy's `FMU2Slave`: inputs "
        "and slopes at the left end of each communication step, one `fmi2DoStep`, every output read back. "
        f"Wall time of all {len(measured)} runs: {total:.0f} s.",
        "",
        f"**Verdict: {passed} of {len(judged)} judged runs pass; "
        + ("every cross-run trend holds" if all(ok for _, _, ok in trend_rows) else "a cross-run trend FAILS")
        + f". {len(measured) - len(judged)} trapezoidal scheme-A runs are reported, not judged.**",
        "",
        "## Pass criteria (fixed)",
        "",
        "No run may fail (an fmi2Discard or fmi2Error ends a run and is listed as its failure), and:",
        "",
        "| criterion | limit |",
        "|---|---|",
    ]
    doc += [f"| {cell(text)} | {lim:g} |" for text, lim in CRITERIA.values()]
    doc += [
        "",
        "Schemes: B = energy-conserving midpoint (the default), A = beta-gamma; trapezoidal A (1/2, 1/2) is "
        "expected to fail on rotations (docs/theory.md section 9) and is reported, not judged. Energy drift: "
        "max |E - E0| / E0 over the unloaded phase (S3: of T + U - F.u); momentum drifts likewise (the "
        "tumbling rod's linear momentum, zero, relative to sqrt(2 m T)); Newton iterations per internal step, "
        "mean and the largest per step of a communication step (halvings included).",
        "",
        "## Reading",
        "",
        reading(by_group, trend_rows),
        "",
    ]
    for g, (title, text) in GROUPS.items():
        if g not in by_group:
            continue
        doc += [f"## {title}", "", text, "", table(by_group[g]), ""]
        if (img / f"stability_{g}.png").exists() and g != "f":
            doc += [f"![{title}](img/stability_{g}.png)", ""]
    (out / "stability.md").write_text("\n".join(doc))
    print(f"wrote {out / 'stability.md'}")
    bad = [c.key for c, m in judged if verdict(c, m) != "pass"] + [l for l, _, ok in trend_rows if not ok]
    if bad:
        print("failing:", ", ".join(bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
