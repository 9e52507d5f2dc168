"""The figures of docs/cosimulation.md (cosim_*.png) and the numbers quoted there:

    .venv/bin/python examples/cosim/plots.py [--out out/cosim] [--beam target/fmu/quatbeam.fmu]
                                             [--driven target/fmu/driven-cantilever.fmu]
                                             [--only closed-loop,tip-body,chain]

Builds the partner FMUs with pythonfmu into target/cosim/, runs the masters of cosim.py and
prints settling times, convergence orders and frequencies. The figures go to --out (default
out/cosim, never a tracked file); the docs' copies are updated by hand:
`cp out/cosim/cosim_*.png docs/img/`.
"""

import argparse
import math
import pathlib
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from quatbeam_cosim import cosim  # noqa: E402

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


def _release_load(t, T=0.1, F=-0.05):
    """tests/cosim/test_chain.py's load: ramp 0.1 s, hold, ramp down 0.4-0.5 s, then free."""
    def ramp(t):
        return 0.5 * (1 - math.cos(math.pi * min(t, T) / T))
    s = ramp(t) if t < 0.4 else ramp(max(0.0, 0.5 - t))
    return [0.0, 0.0, F * s, 0.0, 0.0, 0.0]


def chain_figures(beam, driven, img):
    rod = dict(cosim.SOFT_ROD)
    L = rod["length"]
    stop, h_ref = 2.0, 2.5e-4
    ref = cosim.single_beam(beam, h_ref, stop, rod, _release_load, maxStep=h_ref)
    rows = []
    for H in (4e-3, 2e-3, 1e-3, 5e-4):
        t0 = time.process_time()
        r = cosim.chain(beam, driven, H, stop, rod, _release_load)
        cpu = time.process_time() - t0
        s = cosim.single_beam(beam, H, stop, rod, _release_load, maxStep=H)
        rr = ref[:: int(round(H / h_ref))]
        rows.append((H, np.max(np.abs(r["z"] - rr["z"])) / L, np.max(np.abs(s["z"] - rr["z"])) / L,
                     np.max(np.abs(r["z"] - s["z"])) / L, np.max(r["gap"]) / L, np.mean(r["evaluations"][1:]), cpu))
    print("chain (b): H, chain vs reference, single vs reference, chain vs single, gap (all / L), "
          "evaluations per step, CPU s")
    for i, row in enumerate(rows):
        order = math.log2(rows[i - 1][1] / row[1]) if i else float("nan")
        print(f"  {row[0]:.1e}  {row[1]:.3e}  {row[2]:.3e}  {row[3]:.2e}  {row[4]:.1e}  {row[5]:.2f}  "
              f"{row[6]:.2f}  order {order:.2f}")
    H = 2e-3
    long = cosim.chain(beam, driven, H, 20.5, rod, _release_load)
    single = cosim.single_beam(beam, H, 20.5, rod, _release_load, maxStep=H)
    expl = cosim.chain(beam, driven, 1e-3, 0.02, rod, _release_load, coupling="explicit")
    expl_ref = cosim.single_beam(beam, 1e-3, 0.02, rod, _release_load, maxStep=1e-3)
    free = long[long["time"] > 0.5]
    early = np.max(np.abs(free["z"][free["time"] < 3.0]))
    late = np.max(np.abs(free["z"][free["time"] > 17.5]))
    print(f"  20.5 s at H = {H:g}: amplitude early {early:.6f} late {late:.6f} (ratio {late / early:.5f}), "
          f"chain vs single {np.max(np.abs(long['z'] - single['z'])) / L:.2e} L, gap {np.max(long['gap']) / L:.1e} L, "
          f"evaluations per step {np.mean(long['evaluations'][1:]):.2f}")
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(15, 4))
    a.plot(long["time"], long["z"] * 1e3, lw=0.5, label="chain A + B (H = 2 ms)")
    a.plot(single["time"], single["z"] * 1e3, "--", lw=0.5, label="single beam (h = 2 ms)")
    a.set(xlabel="time (s)", ylabel="tip z (mm)", title="20 s of free vibration after the release")
    a.legend(fontsize=7)
    b.semilogy(long["time"][1:], np.abs(long["z"] - single["z"])[1:] / L + 1e-18, lw=0.5, label="implicit, H = 2 ms")
    b.semilogy(expl["time"][1:], np.abs(expl["z"] - expl_ref["z"])[1:] / L + 1e-18, "r", lw=1,
               label="explicit (Jacobi), H = 1 ms: diverges")
    b.set(xlabel="time (s)", ylabel="|z_chain - z_single| / L", title="chain vs single beam, same step")
    b.legend(fontsize=7)
    Hs = np.array([row[0] for row in rows])
    c.loglog(Hs, [row[1] for row in rows], "o-", label="chain vs reference")
    c.loglog(Hs, [row[2] for row in rows], "x--", label="single beam vs reference")
    c.loglog(Hs, rows[-1][1] * (Hs / Hs[-1]) ** 2, "k:", lw=0.8, label="slope 2")
    c.set(xlabel="communication step H (s)", ylabel="max |z - z_ref| / L, 0-2 s",
          title=f"convergence (reference: single beam, h = {h_ref:g})")
    c.legend(fontsize=7)
    fig.suptitle("(b) two half beams (cantilever FMU + driven-cantilever FMU), interface Newton with rollback")
    fig.tight_layout()
    fig.savefig(img / "cosim_chain.png", dpi=110)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--out", default="out/cosim", help="folder of the figures (default out/cosim)")
    p.add_argument("--beam", default=str(cosim.beam_fmu_default()))
    p.add_argument("--driven", default=None, help="the driven-cantilever FMU (default: cosim.find_driven_fmu())")
    p.add_argument("--only", default="closed-loop,tip-body,chain")
    args = p.parse_args()
    only = set(args.only.split(","))
    img = pathlib.Path(args.out)
    img.mkdir(parents=True, exist_ok=True)
    out = cosim.ROOT / "target" / "cosim"
    if "closed-loop" in only:
        closed_loop_figures(args.beam, cosim.build_partner("PDController", out), img, out)
    if "tip-body" in only:
        tip_body_figures(args.beam, cosim.build_partner("TipBody", out), img)
    if "chain" in only:
        driven = args.driven or cosim.find_driven_fmu()
        if driven is None:
            raise SystemExit("no driven-cantilever FMU: cargo xtask fmu driven-cantilever")
        chain_figures(args.beam, driven, img)


if __name__ == "__main__":
    main()
