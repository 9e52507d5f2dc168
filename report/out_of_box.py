"""The benchmark scenes as a new user runs them: `simulate_fmu` of each scene FMU with no input
and its default experiment, plotted next to the published values of docs/scenes.md.

    .venv/bin/python -m quatbeam_report.out_of_box [--fmu-dir target/fmu] [--out out/out_of_box]
    cp out/out_of_box/*.png docs/img/          # the copy step that refreshes the docs' figures

Writes `<out>/scene_<s1|s2|s5|s6>.png` and prints the measured values; never writes tracked
files itself.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402


def s1(fmu_dir, out):
    r = simulate_fmu(str(fmu_dir / "right-angle.fmu"), output=["tip.position.z", "elbow.position.z"])
    t = r["time"]
    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.plot(t, r["tip.position.z"], label="free end (tip.position.z)")
    ax.plot(t, r["elbow.position.z"], label="elbow (elbow.position.z)")
    ax.plot([15.87], [-9.727], "kv", label="published: free end -9.727 at t = 15.87")
    ax.plot([25.25], [6.113], "k^", label="published: elbow 6.113 at t = 25.25")
    ax.set(xlabel="time t [s]", ylabel="out-of-plane displacement u_z [m]",
           title="S1 right-angle cantilever: fmpy simulate, no input")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "scene_s1.png", dpi=110)
    m = (t > 10) & (t < 20)
    k = np.argmin(r["tip.position.z"][m])
    e = (t > 20)
    j = np.argmax(r["elbow.position.z"][e])
    return (f"S1: free end {r['tip.position.z'][m][k]:.3f} at t = {t[m][k]:.2f}, "
            f"elbow {r['elbow.position.z'][e][j]:.3f} at t = {t[e][j]:.2f}")


def s2(fmu_dir, out):
    r = simulate_fmu(str(fmu_dir / "flying-spaghetti.fmu"), output=["energy.total", "endA.position.x"])
    t, e = r["time"], r["energy.total"]
    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.plot(t, e, label="energy.total")
    ax.axhline(875.0, color="k", ls="--", lw=0.8, label="published: about 875 after t = 5")
    ax.set(xlabel="time t [s]", ylabel="total energy [J]", title="S2 flying spaghetti: fmpy simulate, no input")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "scene_s2.png", dpi=110)
    after = e[t >= 5.0 - 1e-9]
    return f"S2: energy {after[0]:.2f} after the loads, spread {np.ptp(after) / after[0]:.1e} relative"


def s5(fmu_dir, out):
    r = simulate_fmu(str(fmu_dir / "bend-45.fmu"), output=[f"tip.position.{c}" for c in "xyz"])
    loads = [0, 300, 450, 600]
    converged = {300: (22.244, 58.778, 40.193), 450: (18.508, 52.237, 48.504), 600: (15.684, 47.150, 53.476)}
    fig, ax = plt.subplots(figsize=(7, 3.6))
    for c, mark in zip("xyz", "os^"):
        ax.plot(loads, r[f"tip.position.{c}"], mark + "-", label=f"tip.position.{c}")
        ax.plot(list(converged), [v["xyz".index(c)] for v in converged.values()], "k" + mark, mfc="none", ms=11)
    ax.plot([], [], "ko", mfc="none", label="published (converged, docs/scenes.md)")
    ax.set(xlabel="tip force F_z [N]", ylabel="tip position [m]", title="S5 45-degree bend: fmpy simulate, no input")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "scene_s5.png", dpi=110)
    rows = [[r["tip.position." + c][k + 1] for c in "xyz"] for k in range(3)]
    tips = ", ".join(f"{p}: ({', '.join(f'{x:.3f}' for x in row)})" for p, row in zip(converged, rows))
    return f"S5: tips {tips}"


def s6(fmu_dir, out):
    r = simulate_fmu(str(fmu_dir / "spin-up.fmu"), output=["tip.relative.position.y"])
    t, y = r["time"], r["tip.relative.position.y"]
    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.plot(t, y, label="tip.relative.position.y (deflection from the rotating chord)")
    ax.axvline(15.0, color="k", ls=":", lw=0.8, label="end of the spin-up (T_s = 15 s)")
    ax.set(xlabel="time t [s]", ylabel="tip deflection [m]",
           title="S6 spin-up to 6 rad/s: fmpy simulate, no input (published: bounded lag)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "scene_s6.png", dpi=110)
    return (f"S6: largest lag {np.abs(y[t < 15]).max():.3f} m during the spin-up, "
            f"{np.abs(y[t >= 15]).max():.4f} m after")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu-dir", type=pathlib.Path, default=pathlib.Path("target/fmu"))
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/out_of_box"))
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    for f in (s1, s2, s5, s6):
        print(f(a.fmu_dir, a.out))
    print(f"wrote {a.out}/scene_s1.png, scene_s2.png, scene_s5.png, scene_s6.png")


if __name__ == "__main__":
    main()
