"""The example studies of docs/parameter-studies.md, on the S3 steel rod (d = 10 mm, the FMU's
default section; L/d = 100 at L = 1 m: slender). Run them all with

    python -m quatbeam_study examples            # out/studies/study_*.png, *.csv|parquet

- static: tip deflection vs tip load and vs EI (8 x 8 = 64 static runs) against Timoshenko
  P L^3/(3 EI) + P L/GA;
- frequency: first bending frequency vs length from the free vibration after a small tip load
  step (zero crossings of tip z) against Euler-Bernoulli and Timoshenko;
- convergence: tip response (static, large deflection: 30 % of L) in elements x order, against
  the finest mesh.
The case lists and experiments are functions, shared with tests/study/.
"""

from __future__ import annotations

import pathlib

import numpy as np

from . import analysis
from .study import grid, plot_study, run_study

ROOT = pathlib.Path(__file__).resolve().parents[1]
# the FMU's start values (S3 rod): EI = EI2 = EI3, GA = GA2 = GA3
ROD = {"EI": 103.0835, "GA": 5.6204e6, "rhoA": 0.616538, "rhoJ": 3.85336e-6}


# -- static tip deflection vs load and EI -------------------------------------------------------

def static_cases():
    """64 runs: tip.force.z in -0.5 .. -4 N, EI2 (bending under a z force is about section axis 2 = y) from
    0.5 to 2 times the rod's. The largest deflection is 2 % of L: linear theory holds."""
    loads = [-0.5 * i for i in range(1, 9)]
    ei = [ROD["EI"] * 2 ** (k / 3.5 - 1) for k in range(8)]
    return grid({"tip.force.z": loads, "EI2": ei})


STATIC = dict(outputs=["tip.position.z", "solver.iterations"], stop=1.0, step=1.0,
              fixed={"static": True, "elements": 4, "order": 2})


def static_theory(case, L=1.0):
    return analysis.tip_deflection(case["tip.force.z"], L, case["EI2"], ROD["GA"])


# -- first bending frequency vs length -------------------------------------------------------------

def frequency_cases(lengths=(0.6, 0.8, 1.0, 1.25, 1.6, 2.0)):
    return [{"length": L} for L in lengths]


FREQUENCY = dict(outputs=["tip.position.z@freq", "tip.position.z@fft", "tip.position.z@amplitude"],
                 stop=2.5, step=1e-3,
                 fixed={"tip.force.z": -0.05, "elements": 6, "order": 2, "maxStep": 1e-3})


def frequency_theory(L):
    return (analysis.first_frequency_eb(L, ROD["EI"], ROD["rhoA"]),
            analysis.first_frequency_timoshenko(L, ROD["EI"], ROD["rhoA"], ROD["GA"], ROD["rhoJ"]))


# -- convergence in elements and order ----------------------------------------------------------

def convergence_cases(elements=(1, 2, 3, 4, 6, 8), orders=(1, 2, 3, 4)):
    return grid({"order": list(orders), "elements": list(elements)})


CONVERGENCE = dict(outputs=["tip.position.x", "tip.position.z", "solver.iterations"], stop=1.0, step=1.0,
                   fixed={"static": True, "tip.force.z": -100.0})
REFERENCE = {"elements": 16, "order": 6}


def main(args) -> int:
    fmu = pathlib.Path(args.fmu) if args.fmu else ROOT / "target" / "fmu" / "quatbeam.fmu"
    if not fmu.exists():
        raise FileNotFoundError(f"no FMU {fmu}: give --fmu (the default-scene FMU, e.g. quatbeam pack cantilever.xml)")
    img, data = pathlib.Path(args.img), pathlib.Path(args.data)
    img.mkdir(parents=True, exist_ok=True)
    kw = dict(address=args.address, workers=args.workers)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # static
    res = run_study(fmu, static_cases(), **STATIC, **kw)
    res.write(data / "static")
    t = res.ok.copy()
    t["theory"] = [static_theory(c) for c in t[["tip.force.z", "EI2"]].to_dict(orient="records")]
    t["error %"] = 100 * (t["tip.position.z"] / t["theory"] - 1)
    print(res.report(), f"\n  static: max |error| vs Timoshenko {t['error %'].abs().max():.4f} %")
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for ei, g in t.groupby("EI2"):
        a.plot(-g["tip.force.z"], -g["tip.position.z"] * 1e3, "o", ms=3, label=f"EI = {ei:.0f} N m²")
        a.plot(-g["tip.force.z"], -g["theory"] * 1e3, "k-", lw=0.6)
    a.set(xlabel="tip load |P| (N)", ylabel="tip deflection (mm)", title="static tip deflection (lines: Timoshenko)")
    a.legend(fontsize=7)
    for p, g in t.groupby("tip.force.z"):
        b.plot(g["EI2"], g["error %"], "o-", ms=3, lw=0.8, label=f"P = {p:g} N")
    b.axhline(0.5, color="r", lw=0.6, ls="--")
    b.axhline(-0.5, color="r", lw=0.6, ls="--", label="±0.5 %")
    b.set(xlabel="EI (N m²)", ylabel="FMU / theory - 1 (%)", xscale="log", title="deviation from linear theory")
    b.legend(fontsize=6, ncol=2)
    fig.suptitle(f"64 static runs on {res.where}, {res.wall_s:.1f} s")
    fig.tight_layout()
    fig.savefig(img / "study_static.png", dpi=110)
    plt.close(fig)

    # frequency
    res = run_study(fmu, frequency_cases(), **FREQUENCY, **kw)
    res.write(data / "frequency")
    t = res.ok.copy()
    theory = np.array([frequency_theory(L) for L in t["length"]])
    t["EB"], t["Timoshenko"] = theory[:, 0], theory[:, 1]
    t["error EB %"] = 100 * (t["tip.position.z@freq"] / t["EB"] - 1)
    print(res.report(), "\n", t[["length", "tip.position.z@freq", "tip.position.z@fft", "EB", "Timoshenko", "error EB %"]]
          .to_string(index=False))
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    Ls = np.linspace(t["length"].min(), t["length"].max(), 100)
    a.plot(Ls, [frequency_theory(L)[0] for L in Ls], "k-", lw=0.8, label="Euler-Bernoulli")
    a.plot(t["length"], t["tip.position.z@freq"], "o", label="FMU, zero crossings")
    a.plot(t["length"], t["tip.position.z@fft"], "x", label="FMU, FFT peak")
    a.set(xlabel="length (m)", ylabel="first bending frequency (Hz)", xscale="log", yscale="log",
          title="S3 rod: f1 vs length")
    a.legend()
    b.plot(t["length"], t["error EB %"], "o-", label="zero crossings vs EB")
    b.plot(t["length"], 100 * (t["tip.position.z@freq"] / t["Timoshenko"] - 1), "s-", label="zero crossings vs Timoshenko")
    b.plot(t["length"], 100 * (t["tip.position.z@fft"] / t["EB"] - 1), "x-", label="FFT vs EB")
    b.axhline(1, color="r", lw=0.6, ls="--")
    b.axhline(-1, color="r", lw=0.6, ls="--", label="±1 %")
    b.set(xlabel="length (m)", ylabel="deviation (%)", title="deviation from beam theory")
    b.legend(fontsize=7)
    fig.suptitle(f"{len(t)} free-vibration runs (2.5 s, h = 1 ms) on {res.where}, {res.wall_s:.1f} s")
    fig.tight_layout()
    fig.savefig(img / "study_frequency.png", dpi=110)
    plt.close(fig)

    # convergence
    ref = run_study(fmu, [REFERENCE], **CONVERGENCE, scheduler="serial", progress=False).table.iloc[0]
    res = run_study(fmu, convergence_cases(), **CONVERGENCE, **kw)
    res.write(data / "convergence")
    t = res.ok.copy()
    t["error"] = np.hypot(t["tip.position.x"] - ref["tip.position.x"], t["tip.position.z"] - ref["tip.position.z"])
    print(res.report(), f"\n  reference (16 elements, order 6): tip ({ref['tip.position.x']:.6f}, {ref['tip.position.z']:.6f}) m")
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for p, g in t.groupby("order"):
        g = g[g["error"] > 1e-11]  # below: the Newton tolerance, not the mesh
        slope = -np.polyfit(np.log(g["elements"]), np.log(g["error"]), 1)[0]
        ax.loglog(g["elements"], g["error"], "o-", label=f"order {p}: error ~ n^-{slope:.1f}")
    ax.set(xlabel="elements (count)", ylabel="|tip - reference| (m)",
           title="tip under P = 100 N (static, large deflection): mesh convergence")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    fig.tight_layout()
    fig.savefig(img / "study_convergence.png", dpi=110)
    plt.close(fig)
    print(f"wrote {img}/study_static.png, study_frequency.png, study_convergence.png; data in {data}/")
    return 0


__all__ = ["static_cases", "STATIC", "static_theory", "frequency_cases", "FREQUENCY", "frequency_theory",
           "convergence_cases", "CONVERGENCE", "REFERENCE", "plot_study"]
