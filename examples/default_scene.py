"""The default scene (S3 steel rod cantilever, tip force step F = (0, 30, -80) N) simulated in
fmpy for 1 s at output interval 1e-3 s: prints a short summary and writes
out/default_scene.png (tip trajectory). Run by `cargo xtask demo`, or by hand:

    .venv/bin/python examples/default_scene.py target/fmu/quatbeam.fmu
"""

import pathlib
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FORCE = (0.0, 30.0, -80.0)
STOP, DT = 1.0, 1e-3


def main(fmu):
    names = [f"tip.{q}.{c}" for q in ("force", "moment") for c in "xyz"]
    signal = np.array([(0.0, *FORCE, 0.0, 0.0, 0.0)], dtype=[("time", float)] + [(n, float) for n in names])
    steps = 0

    def count(*_):
        nonlocal steps
        steps += 1
        return True

    outputs = ["tip.position.x", "tip.position.y", "tip.position.z", "energy.kinetic", "energy.strain",
               "solver.iterations"]
    t0 = time.perf_counter()
    r = simulate_fmu(str(fmu), stop_time=STOP, output_interval=DT, input=signal, output=outputs,
                     step_finished=count)
    wall = time.perf_counter() - t0
    d = np.stack([r["tip.position.x"] - 1.0, r["tip.position.y"], r["tip.position.z"]], axis=1)
    norm = np.linalg.norm(d, axis=1)
    print(f"quatbeam default scene: S3 steel rod, L = 1 m, tip force {FORCE} N from t = 0, {STOP} s")
    print(f"  final tip displacement  ({d[-1, 0]:+.4f}, {d[-1, 1]:+.4f}, {d[-1, 2]:+.4f}) m, |u| = {norm[-1]:.4f} m")
    print(f"  |u| min / max           {norm.min():.4f} / {norm.max():.4f} m (max at t = {r['time'][norm.argmax()]:.3f} s)")
    print(f"  tip z min / max         {r['tip.position.z'].min():+.4f} / {r['tip.position.z'].max():+.4f} m")
    print(f"  doStep calls            {steps}, Newton iterations per step {r['solver.iterations'][1:].mean():.2f}")
    print(f"  wall time               {wall:.2f} s ({wall / max(steps, 1) * 1e3:.2f} ms per doStep)")

    out = ROOT / "out"
    out.mkdir(exist_ok=True)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    # The motion stays in the plane of the beam axis and the load: draw the tip path there.
    f_hat = np.array(FORCE) / np.linalg.norm(FORCE)
    a.plot(d @ f_hat * 1e3, r["tip.position.x"] * 1e3, lw=0.8)
    a.plot([0], [1e3], "ko", ms=4, label="undeformed tip")
    a.set(xlabel="tip displacement along F (mm)", ylabel="tip x (mm)", title="tip path in the plane of x and F",
          aspect="equal")
    a.legend(loc="lower left")
    for k, c in enumerate("xyz"):
        b.plot(r["time"], d[:, k] * 1e3, lw=0.8, label=f"u_{c}")
    b.set(xlabel="time (s)", ylabel="tip displacement (mm)", title="tip displacement")
    b.legend(loc="best")
    fig.suptitle("quatbeam FMU in fmpy: S3 steel rod cantilever, tip force step")
    fig.tight_layout()
    fig.savefig(out / "default_scene.png", dpi=120)
    print(f"  plot                    {out / 'default_scene.png'}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ROOT / "target" / "fmu" / "quatbeam.fmu")
