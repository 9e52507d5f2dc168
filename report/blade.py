"""The NREL 5-MW blade under a gravity step against OpenFAST BeamDyn (docs/blade.md).

BeamDyn's regression case bd_5MW_dynamic_gravity_Az00: the blade clamped at (0, 0, 1) m along
+z, at rest and undeformed at t = 0, gravity (0, -9.8, 0) m/s2 from t = 0, 0..30 s; BeamDyn's
tip displacements and root moment at the listed times, extremes and 20..30 s means are those of
the data README (OpenFAST main, March 2026). quatbeam runs the scene FMU
target/fmu/nrel5mw-blade.fmu (the driven root held at zero velocity: clamped) through the
harness, with the parameters of each run as start values.

    python -m quatbeam_report.blade            # the study: reference, convergence, BeamDyn, CPU, plots
    python -m quatbeam_report.blade --quick    # a 2 s horizon (a smoke run)

Writes out/blade/*.json and docs/img/blade-*.png, prints the tables of docs/blade.md.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import time

import numpy as np

from quatbeam_fmu import Slave
from quatbeam_fmu.artefacts import ROOT, fmu_path

# BeamDyn's values (data README): t -> (dx, dy, dz, Mx or None)
BEAMDYN = {
    0.5: (0.09674689, -0.8793278, -0.008200127, 5.448470e6),
    1.0: (0.2270896, -0.05759482, -7.67442e-4, None),
    5.0: (0.1696712, -0.7755185, -6.507162e-3, None),
    10.0: (-5.263701e-3, -0.2502084, -5.89178e-4, None),
    20.0: (4.037403e-3, -0.5256468, -2.776016e-3, None),
    30.0: (0.04797749, -0.5950079, -3.606819e-3, 4.270817e6),
}
BEAMDYN_EXTREMES = dict(dy_min=-0.8801793, dy_min_t=0.49, dx_range=(-0.1672, 0.3153), mx_max=6.117424e6)
BEAMDYN_MEANS = dict(dy=-0.4298, mx=3.3719e6)
BEAMDYN_CPU_30S = 2.8  # s, 0.95 ms per 10 ms step (data README)
TIP0 = np.array([0.0, 0.0, 62.5])  # undeformed tip: root at (0, 0, 1), 61.5 m along z
G_FIRST_MOMENT = 9.8 * 3.4544e5  # N.m: the static root moment, g times the first mass moment

OUT = ROOT / "out" / "blade"
IMG = ROOT / "docs" / "img"


def run(elements: int, order: int, dt: float, t_end: float, quadrature: int = 6, scheme: str = "midpoint") -> dict:
    """One run of the blade FMU: tip displacement and root moment at every communication step
    dt (maxStep = dt), and the CPU time of the stepping (process time: fmpy's calls included)."""
    params = {"blade.elements": elements, "order": order, "quadraturePoints": quadrature, "maxStep": dt,
              "scheme": 1 if scheme == "beta-gamma" else 0}
    names = ["tip.position.x", "tip.position.y", "tip.position.z", "root.moment.x"]
    slave = Slave(fmu_path("nrel5mw-blade"), name=f"blade-{elements}x{order}")
    try:
        slave.start(params)
        n = int(round(t_end / dt))
        ts = np.arange(n + 1) * dt
        rows = np.empty((n + 1, 4))
        rows[0] = slave.get_real(names)
        cpu = time.process_time()
        wall = time.perf_counter()
        for k in range(n):
            slave.step(ts[k], dt)
            rows[k + 1] = slave.get_real(names)
        cpu = time.process_time() - cpu
        wall = time.perf_counter() - wall
        iterations = None
    finally:
        slave.free()
    disp = rows[:, :3] - TIP0
    return dict(elements=elements, order=order, quadrature=quadrature, dt=dt, scheme=scheme, t=ts.tolist(), dx=disp[:, 0].tolist(),
                dy=disp[:, 1].tolist(), dz=disp[:, 2].tolist(), mx=rows[:, 3].tolist(), cpu=cpu, wall=wall,
                iterations=iterations)


def at(r: dict, key: str, t: float) -> float:
    """Value of series `key` at time t (linear between communication points)."""
    return float(np.interp(t, r["t"], r[key]))


def summary(r: dict) -> dict:
    """The compared numbers: values at BeamDyn's times, extremes, 20..30 s means."""
    ts = np.asarray(r["t"])
    out = {f"{k}@{t:g}": at(r, k, t) for t in BEAMDYN if t <= ts[-1] + 1e-9 for k in ("dx", "dy", "dz", "mx")}
    dy = np.asarray(r["dy"])
    out["dy_min"] = float(dy.min())
    out["dy_min_t"] = float(ts[dy.argmin()])
    out["dx_min"] = float(np.min(r["dx"]))
    out["dx_max"] = float(np.max(r["dx"]))
    out["mx_max"] = float(np.max(r["mx"][1:]))
    window = ts >= 20.0 - 1e-9
    if window.sum() > 1:
        out["dy_mean"] = float(np.trapezoid(dy[window], ts[window]) / (ts[window][-1] - ts[window][0]))
        mx = np.asarray(r["mx"])
        out["mx_mean"] = float(np.trapezoid(mx[window], ts[window]) / (ts[window][-1] - ts[window][0]))
    return out


def differences(a: dict, b: dict, t_max: float) -> dict:
    """Largest |a - b| of the tip displacement (m) and the root moment (N.m) on b's grid up to t_max."""
    tb = np.asarray(b["t"])
    keep = tb <= t_max + 1e-9
    out = {}
    for k in ("dx", "dy", "dz", "mx"):
        ia = np.interp(tb[keep], a["t"], a[k])
        out[k] = float(np.max(np.abs(ia - np.asarray(b[k])[keep])))
    return out


def plots(r: dict, path_tip: pathlib.Path, path_mx: pathlib.Path, ref: dict | None = None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.asarray(r["t"])
    bt = sorted(BEAMDYN)
    fig, ax = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for i, k in enumerate(("dx", "dy", "dz")):
        ax[i].plot(t, r[k], lw=0.8, label=f"quatbeam ({r['elements']} elements of order {r['order']}, dt = {r['dt']} s)")
        if ref is not None:
            ax[i].plot(ref["t"], ref[k], lw=0.6, ls="--", color="k", label="quatbeam converged" if i == 0 else None)
        ax[i].plot(bt, [BEAMDYN[x][i] for x in bt], "o", ms=5, mfc="none", color="C3", label="BeamDyn")
        ax[i].set_ylabel(f"tip {k} (m)")
        ax[i].grid(alpha=0.3)
    ax[1].axhline(BEAMDYN_MEANS["dy"], color="C3", lw=0.6, ls="--", label="BeamDyn mean 20..30 s")
    ax[0].legend(fontsize=8, loc="upper right")
    ax[2].set_xlabel("t (s)")
    fig.suptitle("NREL 5-MW blade, gravity step: tip displacement")
    fig.tight_layout()
    fig.savefig(path_tip, dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(t[1:], np.asarray(r["mx"][1:]) / 1e6, lw=0.8, label="quatbeam root.moment.x")
    pts = [x for x in bt if BEAMDYN[x][3] is not None]
    ax.plot(pts, [BEAMDYN[x][3] / 1e6 for x in pts], "o", ms=5, mfc="none", color="C3", label="BeamDyn")
    ax.axhline(BEAMDYN_MEANS["mx"] / 1e6, color="C3", lw=0.6, ls="--", label="BeamDyn mean 20..30 s")
    ax.axhline(G_FIRST_MOMENT / 1e6, color="k", lw=0.6, ls=":", label="g x first mass moment")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("root Mx (MN.m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path_mx, dpi=110)
    plt.close(fig)


def table_beamdyn(s: dict) -> str:
    lines = ["| t (s) | quantity | BeamDyn | quatbeam | difference |", "|---|---|---|---|---|"]
    for t, (dx, dy, dz, mx) in BEAMDYN.items():
        for name, v in (("dx", dx), ("dy", dy), ("dz", dz), ("mx", mx)):
            key = f"{name}@{t:g}"
            if v is None or key not in s:
                continue
            lines.append(f"| {t:g} | tip {name} | {v:.6g} | {s[key]:.6g} | {s[key] - v:+.3g} |" if name != "mx"
                         else f"| {t:g} | root Mx | {v:.6g} | {s[key]:.6g} | {s[key] - v:+.3g} |")
    e = BEAMDYN_EXTREMES
    if "dy_mean" in s:
        lines.append(f"| 0..30 | tip dy minimum | {e['dy_min']:.6g} (t = {e['dy_min_t']}) | {s['dy_min']:.6g} (t = {s['dy_min_t']:.2f}) | {s['dy_min'] - e['dy_min']:+.3g} |")
        lines.append(f"| 0..30 | tip dx range | {e['dx_range'][0]} .. {e['dx_range'][1]} | {s['dx_min']:.4g} .. {s['dx_max']:.4g} | |")
        lines.append(f"| 0..30 | root Mx maximum | {e['mx_max']:.6g} | {s['mx_max']:.6g} | {s['mx_max'] - e['mx_max']:+.3g} |")
        lines.append(f"| 20..30 | tip dy mean | {BEAMDYN_MEANS['dy']} | {s['dy_mean']:.5g} | {s['dy_mean'] - BEAMDYN_MEANS['dy']:+.3g} |")
        lines.append(f"| 20..30 | root Mx mean | {BEAMDYN_MEANS['mx']:.5g} | {s['mx_mean']:.5g} | {s['mx_mean'] - BEAMDYN_MEANS['mx']:+.3g} |")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="2 s horizon, fewer runs")
    ap.add_argument("--t-end", type=float, default=None)
    ap.add_argument("--elements", type=int, default=6, help="elements of the compared run")
    ap.add_argument("--order", type=int, default=4, help="order of the compared run")
    ap.add_argument("--dt", type=float, default=0.01, help="step of the compared run (s)")
    ap.add_argument("--quadrature", type=int, default=6, help="Gauss points per element of the compared run")
    args = ap.parse_args(argv)
    t_end = args.t_end or (2.0 if args.quick else 30.0)
    OUT.mkdir(parents=True, exist_ok=True)
    IMG.mkdir(parents=True, exist_ok=True)

    # the compared run, at BeamDyn's step
    main_run = run(args.elements, args.order, args.dt, t_end, quadrature=args.quadrature)
    s = summary(main_run)
    (OUT / "main.json").write_text(json.dumps(main_run))
    print(f"## quatbeam {args.elements} elements of order {args.order}, dt = {args.dt} s: CPU {main_run['cpu']:.3f} s "
          f"for {t_end:g} s ({main_run['cpu'] / t_end * 1e3:.1f} ms per simulated second; BeamDyn {BEAMDYN_CPU_30S / 30 * 1e3:.0f})")
    print(table_beamdyn(s))

    # errors against a converged reference: at BeamDyn's listed times (the only times BeamDyn's
    # own error is known) and the largest over the horizon
    ref = run(24, 6, 0.0025, t_end, quadrature=8)
    (OUT / "reference.json").write_text(json.dumps(ref))
    listed = [t for t in BEAMDYN if t <= t_end + 1e-9]

    def at_listed(r):
        return max(abs(at(r, k, t) - at(ref, k, t)) for t in listed for k in ("dx", "dy", "dz"))

    bd_err = max(abs(BEAMDYN[t][i] - at(ref, k, t)) for t in listed for i, k in enumerate(("dx", "dy", "dz")))
    rows = ["| elements | order | Gauss points | dt (s) | tip error at BeamDyn's times (m) | largest tip error 0..T (m) | root Mx error 0..T (N.m) | CPU for the run (s) | CPU per simulated s (ms) |",
            "|---|---|---|---|---|---|---|---|---|"]
    rows.append(f"| BeamDyn: 1 | 5 | trapezoid at 49 stations | 0.01 | {bd_err:.2e} | | | {BEAMDYN_CPU_30S * t_end / 30:.2f} (0.95 ms per step) | {BEAMDYN_CPU_30S / 30 * 1e3:.0f} |")
    cases = [(2, 4, 6, 0.01), (4, 4, 6, 0.01), (6, 4, 6, 0.01), (8, 4, 6, 0.01), (4, 2, 4, 0.01), (8, 2, 4, 0.01),
             (16, 2, 4, 0.01), (2, 6, 8, 0.01), (4, 6, 8, 0.01), (4, 4, 6, 0.02), (6, 4, 6, 0.02), (6, 4, 6, 0.025),
             (6, 3, 4, 0.02), (12, 2, 3, 0.02), (8, 4, 6, 0.005), (8, 4, 6, 0.0025), (1, 5, 10, 0.01)]
    if args.quick:
        cases = cases[:3]
    conv = []
    for e, p, q, dt in cases:
        r = run(e, p, dt, t_end, quadrature=q)
        d = differences(r, ref, t_end)
        tip = max(d["dx"], d["dy"], d["dz"])
        conv.append(dict(elements=e, order=p, quadrature=q, dt=dt, listed=at_listed(r), tip=tip, mx=d["mx"], cpu=r["cpu"]))
        rows.append(f"| {e} | {p} | {q} | {dt:g} | {at_listed(r):.2e} | {tip:.2e} | {d['mx']:.3g} | {r['cpu']:.3f} | {r['cpu'] / t_end * 1e3:.1f} |")
    (OUT / "convergence.json").write_text(json.dumps(dict(beamdyn_error=bd_err, cases=conv)))
    print(f"\n## accuracy and CPU, 0..{t_end:g} s, against 24 elements of order 6 (8 Gauss points) at dt = 0.0025 s "
          f"(its CPU {ref['cpu']:.2f} s)")
    print("\n".join(rows))
    # BeamDyn's step against quatbeam's own converged one over the whole horizon
    plots(main_run, IMG / "blade-tip.png", IMG / "blade-root-moment.png", ref)
    print(f"\nwrote {IMG / 'blade-tip.png'}, {IMG / 'blade-root-moment.png'}, {OUT}/*.json")


if __name__ == "__main__":
    main()
