"""The figures of docs/cosimulation.md (docs/img/cosim_*.png) and the numbers quoted there:

    .venv/bin/python examples/cosim/plots.py [--img docs/img] [--beam target/fmu/quatbeam.fmu]

Builds the partner FMUs with pythonfmu into target/cosim/, runs the masters of cosim.py and
prints settling times, convergence orders and frequencies.
"""

import argparse
import math
import pathlib
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim  # noqa: E402

SET, TOL = 0.05, 1e-3


def closed_loop_figures(beam, ctrl, img, out):
    loop = cosim.Loop(maxStep=5e-4)
    Hs = [5e-4, 1e-3, 2e-3, 4e-3, 8e-3]
    runs = {}
    for H in Hs:
        t0 = time.perf_counter()
        runs[H] = cosim.closed_loop(beam, ctrl, H, 3.0, loop)
        print(f"closed loop H = {H * 1e3:g} ms: settles (1 mm) at {cosim.settling(runs[H], SET, TOL):.3f} s, "
              f"z(3 s) - set = {(runs[H]['y'][-1] - SET) * 1e3:+.4f} mm, {time.perf_counter() - t0:.2f} s wall")
    ssp = cosim.ssp_file(out / "closed_loop.ssp", beam, ctrl, loop, 5e-4)
    sspr = {H: cosim.closed_loop_ssp(ssp, H, 3.0) for H in (1e-3, 2e-3)}
    for H, r in sspr.items():
        print(f"SSP (fmpy Jacobi) H = {H * 1e3:g} ms: settles at {cosim.settling(r, SET, TOL):.3f} s")
    unstable = cosim.closed_loop(beam, ctrl, 16e-3, 3.2, loop)

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for H in (5e-4, 2e-3, 8e-3):
        a.plot(runs[H]["time"], runs[H]["y"] * 1e3, lw=0.9, label=f"fmpy master, H = {H * 1e3:g} ms")
    a.plot(sspr[1e-3]["time"], sspr[1e-3]["y"] * 1e3, "--", lw=0.9, label="SSP (fmpy), H = 1 ms")
    a.plot(unstable["time"], unstable["y"] * 1e3, ":", lw=0.7, color="grey", label="H = 16 ms (unstable)")
    a.axhspan((SET - TOL) * 1e3, (SET + TOL) * 1e3, color="g", alpha=0.15, label="set point ± 1 mm")
    a.set(xlabel="time (s)", ylabel="tip z (mm)", ylim=(-20, 90), title="tip held at z = 50 mm under gravity")
    a.legend(fontsize=7, loc="lower right")
    for H in (5e-4, 2e-3, 8e-3):
        b.plot(runs[H]["time"], runs[H]["u"], lw=0.9, label=f"H = {H * 1e3:g} ms")
    b.set(xlabel="time (s)", ylabel="controller force tip.force.z (N)", ylim=(-0.5, 2.5), title="control force")
    b.legend(fontsize=7)
    fig.suptitle("(a) quatbeam cantilever (soft rod, 4 elements) + PD(+I) controller FMU (pythonfmu)")
    fig.tight_layout()
    fig.savefig(img / "cosim_closed_loop.png", dpi=110)
    plt.close(fig)

    d = [np.max(np.abs(runs[b]["y"] - runs[a]["y"][::2])) for a, b in zip(Hs[:-1], Hs[1:])]
    orders = np.log2(np.array(d[1:]) / np.array(d[:-1]))
    print("closed loop: max |z_H - z_H/2| =", ", ".join(f"{x * 1e3:.4f} mm" for x in d),
          "; orders", ", ".join(f"{p:.2f}" for p in orders))
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.loglog([H * 1e3 for H in Hs[1:]], np.array(d) * 1e3, "o-", label="max |z(H) - z(H/2)|")
    ax.loglog([1, 8], [d[0] * 1e3, d[0] * 1e3 * 8], "k--", lw=0.7, label="slope 1")
    for H, p in zip(Hs[2:], orders):
        ax.annotate(f"p = {p:.2f}", (H * 1e3, d[Hs.index(H) - 1] * 1e3), textcoords="offset points", xytext=(5, -12),
                    fontsize=8)
    ax.set(xlabel="communication step H (ms)", ylabel="difference (mm)",
           title="(a) closed loop: convergence in the communication step")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    fig.tight_layout()
    fig.savefig(img / "cosim_convergence.png", dpi=110)
    plt.close(fig)


def tip_body_figures(beam, body, img):
    s = cosim.TipMass()
    rod = s.beam
    mu = s.mass / (rod["rhoA"] * rod["length"])
    f_spring = cosim.eb_frequency(rod["EI2"], rod["rhoA"], rod["length"],
                                  cosim.eb_tip_mass_lambda(mu, s.k * rod["length"] ** 3 / rod["EI2"]))
    f_rigid = cosim.eb_frequency(rod["EI2"], rod["rhoA"], rod["length"], cosim.eb_tip_mass_lambda(mu))
    print(f"tip body: Euler-Bernoulli f1 with the tip mass on the spring {f_spring:.5f} Hz, rigid {f_rigid:.5f} Hz")
    runs = {}
    for H in (2.5e-4, 5e-4, 1e-3):
        runs[H] = cosim.tip_body(beam, body, H, 4.0, s)
        f = cosim.frequency(runs[H]["time"], runs[H]["z"])
        print(f"tip body H = {H * 1e3:g} ms: f1 = {f:.5f} Hz ({(f / f_spring - 1) * 100:+.3f} % vs EB + spring)")
    bad = cosim.tip_body(beam, body, 2e-3, 12.0, s)
    good = cosim.tip_body(beam, body, 1e-3, 12.0, s)
    print(f"tip body H = 1 ms over 12 s: max |z| = {np.max(np.abs(good['z'])) * 1e3:.3f} mm; H = 2 ms: "
          f"{'diverged at t = %.3f s' % bad['time'][-1] if len(bad) < 6001 else 'max |z| = %.3g m' % np.max(np.abs(bad['z']))}")
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    r = runs[5e-4]
    a.plot(r["time"], r["z"] * 1e3, lw=0.9, label="beam tip z")
    a.plot(r["time"], r["bz"] * 1e3, "--", lw=0.8, label="body z")
    sag = s.mass * s.gravity * rod["length"] ** 3 / (3 * rod["EI2"])
    a.axhline(sag * 1e3, color="k", lw=0.6, label="static sag m g L³/(3 EI)")
    a.set(xlabel="time (s)", ylabel="z (mm)", title=f"H = 0.5 ms: f1 = {cosim.frequency(r['time'], r['z']):.4f} Hz "
          f"(EB {f_spring:.4f} Hz)")
    a.legend(fontsize=7)
    b.semilogy(good["time"], np.abs(good["fz"] - s.mass * s.gravity) + 1e-9, lw=0.6, label="H = 1 ms, |F - m g|")
    b.semilogy(bad["time"], np.abs(bad["fz"] - s.mass * s.gravity) + 1e-9, lw=0.6, color="r", label="H = 2 ms, |F - m g| (unstable)")
    b.set(xlabel="time (s)", ylabel="|attachment force - weight| (N)",
          title="explicit coupling over 12 s: stability limit")
    b.legend(fontsize=7)
    fig.suptitle(f"(c) soft rod + TipBody FMU (m = {s.mass} kg = {mu:g} x rod, spring k = {s.k:g} N/m, "
                 f"damper c = {s.c:g} N s/m)")
    fig.tight_layout()
    fig.savefig(img / "cosim_tip_body.png", dpi=110)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--img", default=str(cosim.ROOT / "docs" / "img"))
    p.add_argument("--beam", default=str(cosim.beam_fmu_default()))
    args = p.parse_args()
    img = pathlib.Path(args.img)
    img.mkdir(parents=True, exist_ok=True)
    out = cosim.ROOT / "target" / "cosim"
    ctrl = cosim.build_partner("PDController", out)
    body = cosim.build_partner("TipBody", out)
    closed_loop_figures(args.beam, ctrl, img, out)
    tip_body_figures(args.beam, body, img)
    driven = cosim.find_driven_fmu()
    print("chain (b):", f"driven-root FMU {driven}" if driven else "no driven-root FMU yet (issue 4): skipped")


if __name__ == "__main__":
    main()
