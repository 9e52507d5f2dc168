"""The FMI overhead, host side: the packaged default-scene FMU (target/fmu/quatbeam.fmu) stepped by
Python hosts, next to the Rust tight-loop harness (benches/fmu_step.rs) on the same machine.

    .venv-report/bin/python report/fmi_overhead.py --out target/perf/fmi_overhead.json [--quick]
        [--rust-json PATH]   (use a saved harness record instead of running `cargo bench --bench fmu_step`)

Per round (interleaved, +1 warm-up round), from the state after fmi2ExitInitializationMode
(fmi2Reset + set-up between runs, untimed), STEPS communication steps of 1 ms under the S3 tip
force step F = (0, 30, -80) N, each step: set the 6 inputs, doStep, get the 24 Real outputs and
the Integer output solver.iterations:
  * fmpy: FMU2Slave.setReal + doStep + getReal + getInteger (fmpy 0.3.32's wrappers, no
    simulate_fmu recording);
  * ctypes: the same four C functions of the same loaded library called through ctypes with
    argument arrays built once (the cheapest a Python host can do);
  * simulate_fmu (reported separately): fmpy.simulate_fmu over the same STEPS steps with the
    inputs as a constant signal and the same outputs recorded, including its instantiation.
Micro timings at a fixed state: the set and get calls alone through fmpy and through ctypes, and
the whole host step with a negligible step (h = 1e-13 s, which the library skips: the interface
cost without the physics), against the harness's same loop.

Discretisation: by default the issue-13 set-up whatever the scene's start values are: 8 elements of
order 2, maxStep = 1 ms, fixed steps (the parameters elements, order, maxStep, and accuracy and
stepTolerance where the FMU has them, set before initialisation, in the harness the same);
--as-shipped-too also measures the FMU with its start values (the default FMU as a user gets it),
the harness run with --as-shipped. --baseline-bin / --baseline-fmu: the harness binary and the FMU
of an earlier version, run alternating with the current ones (the same rounds), for a
before/after ratio in one run.

fmpy's own overhead per step = fmpy loop - the Rust harness's FMU loop (same machine, the
harness runs alternating with chunks of the Python rounds; noisy, as the physics dominates both), and precisely the
same difference of the negligible-step loops; fmpy's wrappers alone = fmpy - ctypes (same
process, interleaved). All numbers are medians over rounds with the spread (max - min) / median.
"""

import argparse
import ctypes
import datetime
import json
import os
import platform
import shlex
import subprocess
import sys
import time

import numpy as np

from quatbeam_fmu.artefacts import ROOT, target_dir
from quatbeam_fmu.harness import Slave

H = 1e-3
# a step the library skips (below 1e-9 maxStep): the host loop without the physics
EPS = 1e-13
# harness runs alternating with the Python rounds
CHUNKS = 5
FORCE = (0.0, 30.0, -80.0)
INPUTS = ["tip.force.x", "tip.force.y", "tip.force.z", "tip.moment.x", "tip.moment.y", "tip.moment.z"]
INPUT_VALUES = [FORCE[0], FORCE[1], FORCE[2], 0.0, 0.0, 0.0]
# the issue-13 set-up (benches/fmu_step.rs `todays_discretisation`): set where the FMU has them
TODAYS = dict(elements=8, order=2, maxStep=H)
TODAYS_OFF = dict(accuracy=0, stepTolerance=0.0)


def median(v):
    return float(np.median(v))


def spread(v):
    m = median(v)
    return float((max(v) - min(v)) / abs(m)) if m else float("nan")


def stat(v, scale=1e6):
    v = [x * scale for x in v]
    return dict(median_us=median(v), spread=spread(v), rounds_us=[round(x, 4) for x in v])


def pool(runs):
    """Every harness number pooled over the rounds of all harness runs."""
    pooled = {}
    for key, v in runs[0].items():
        if isinstance(v, dict) and "rounds_us" in v:
            pooled[key] = stat([x * 1e-6 for rec in runs if key in rec for x in rec[key]["rounds_us"]])
        else:
            pooled[key] = v
    pooled["rounds"] = sum(rec["rounds"] for rec in runs)
    return pooled


def capture(cmd):
    try:
        return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True).stdout.strip()
    except OSError:
        return ""


def run_rust(json_path, rounds, steps, extra=()):
    cmd = ["cargo", "bench", "--bench", "fmu_step", "--", "--json", json_path, "--rounds", str(rounds), "--steps", str(steps), *extra]
    print("+ " + " ".join(cmd), flush=True)
    r = subprocess.run(cmd, cwd=ROOT)
    if r.returncode != 0:
        raise SystemExit(f"command failed ({r.returncode}): {' '.join(cmd)}")
    with open(json_path) as f:
        return json.load(f), " ".join(cmd)


class Host:
    """One instance of the FMU (the harness's Slave over fmpy's FMU2Slave), plus raw ctypes
    handles on the same loaded library."""

    def __init__(self, fmu_path, as_shipped=False, name="overhead"):
        self.inst = Slave(fmu_path, name)
        # parameters set after each fmi2Reset, before the set-up (empty: the start values)
        self.params = {} if as_shipped else dict(TODAYS, **{k: v for k, v in TODAYS_OFF.items() if k in self.inst.vars})
        self.md = self.inst.md
        self.unzipdir = self.inst.unpacked.unzipdir
        self.vr_in = self.inst.refs(INPUTS)
        self.out_names = self.inst.outputs(None)
        self.vr_out = self.inst.refs(self.inst.outputs("Real"))
        self.vr_int = self.inst.refs(self.inst.outputs("Integer"))
        assert len(self.vr_out) == 24 and len(self.vr_int) == 1, (len(self.vr_out), len(self.vr_int))
        self.slave = self.inst.fmu
        dll = self.slave.dll
        self.c = self.slave.component
        # raw C functions (fmpy has set their argtypes/restype)
        self.SetReal, self.DoStep, self.GetReal, self.GetInteger = dll.fmi2SetReal, dll.fmi2DoStep, dll.fmi2GetReal, dll.fmi2GetInteger
        self.a_vr_in = (ctypes.c_uint * 6)(*self.vr_in)
        self.a_in = (ctypes.c_double * 6)(*INPUT_VALUES)
        self.a_vr_out = (ctypes.c_uint * 24)(*self.vr_out)
        self.a_out = (ctypes.c_double * 24)()
        self.a_vr_int = (ctypes.c_uint * 1)(*self.vr_int)
        self.a_int = (ctypes.c_int * 1)()

    def start(self):
        s = self.slave
        s.reset()
        if self.params:
            self.inst.set(self.params)
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setReal(self.vr_in, INPUT_VALUES)
        s.exitInitializationMode()

    def run_fmpy(self, steps):
        self.start()
        s, vr_in, vr_out, vr_int = self.slave, self.vr_in, self.vr_out, self.vr_int
        its = 0
        c0 = time.thread_time()
        t0 = time.perf_counter()
        for k in range(steps):
            s.setReal(vr_in, INPUT_VALUES)
            s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            y = s.getReal(vr_out)
            its += s.getInteger(vr_int)[0]
        dt = time.perf_counter() - t0
        self.cpu = (time.thread_time() - c0) / steps
        return dt / steps, its, y

    def run_ctypes(self, steps):
        self.start()
        c, SetReal, DoStep, GetReal, GetInteger = self.c, self.SetReal, self.DoStep, self.GetReal, self.GetInteger
        vi, xi, vo, xo, vn, xn = self.a_vr_in, self.a_in, self.a_vr_out, self.a_out, self.a_vr_int, self.a_int
        its = 0
        c0 = time.thread_time()
        t0 = time.perf_counter()
        for k in range(steps):
            if SetReal(c, vi, 6, xi) or DoStep(c, k * H, H, 1) or GetReal(c, vo, 24, xo) or GetInteger(c, vn, 1, xn):
                raise RuntimeError(f"a call failed at step {k}")
            its += xn[0]
        dt = time.perf_counter() - t0
        self.cpu = (time.thread_time() - c0) / steps
        return dt / steps, its, list(xo)

    def run_simulate(self, steps):
        from fmpy import simulate_fmu

        names = ["time"] + INPUTS
        sig = np.array([(0.0, *INPUT_VALUES), (steps * H, *INPUT_VALUES)], dtype=[(n, np.float64) for n in names])
        t0 = time.perf_counter()
        res = simulate_fmu(self.unzipdir, model_description=self.md, fmi_type="CoSimulation", start_time=0.0,
                           stop_time=steps * H, step_size=H, output_interval=H, input=sig, output=self.out_names)
        dt = time.perf_counter() - t0
        assert len(res) >= steps, len(res)
        return dt / steps

    def micro(self, seconds=2e-3, samples=5):
        """Seconds per call of the set and get calls alone (fmpy and ctypes), at the current state."""
        s, vr_in, vr_out, vr_int = self.slave, self.vr_in, self.vr_out, self.vr_int
        c, SetReal, GetReal, GetInteger = self.c, self.SetReal, self.GetReal, self.GetInteger
        vi, xi, vo, xo, vn, xn = self.a_vr_in, self.a_in, self.a_vr_out, self.a_out, self.a_vr_int, self.a_int
        DoStep = self.DoStep
        clock = [s.getReal([0])[0]]  # the FMU's time (vr 0), advanced by EPS per negligible step

        def fmpy_loop():
            s.setReal(vr_in, INPUT_VALUES)
            s.doStep(currentCommunicationPoint=clock[0], communicationStepSize=EPS)
            clock[0] += EPS
            s.getReal(vr_out)
            s.getInteger(vr_int)

        def ctypes_loop():
            if SetReal(c, vi, 6, xi) or DoStep(c, clock[0], EPS, 1) or GetReal(c, vo, 24, xo) or GetInteger(c, vn, 1, xn):
                raise RuntimeError("a call failed")
            clock[0] += EPS

        cases = {
            "fmpy_set": lambda: s.setReal(vr_in, INPUT_VALUES),
            "fmpy_get": lambda: (s.getReal(vr_out), s.getInteger(vr_int)),
            "ctypes_set": lambda: SetReal(c, vi, 6, xi),
            "ctypes_get": lambda: (GetReal(c, vo, 24, xo), GetInteger(c, vn, 1, xn)),
            "fmpy_loop_negligible": fmpy_loop,
            "ctypes_loop_negligible": ctypes_loop,
        }
        out = {}
        for name, f in cases.items():
            f()
            t = time.perf_counter()
            f()
            n = max(1, int(seconds / max(time.perf_counter() - t, 1e-9)))
            per = []
            for _ in range(samples):
                t = time.perf_counter()
                for _ in range(n):
                    f()
                per.append((time.perf_counter() - t) / n)
            out[name] = median(per)
        return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(target_dir(), "perf", "fmi_overhead.json"))
    ap.add_argument("--fmu", default=os.path.join(target_dir(), "fmu", "quatbeam.fmu"))
    ap.add_argument("--rounds", type=int, default=25)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--quick", action="store_true", help="5 rounds")
    ap.add_argument("--rust-json", default=None, help="a saved benches/fmu_step.rs record (skips the Rust runs)")
    ap.add_argument("--no-build", action="store_true", help="do not run `cargo xtask fmu` first")
    ap.add_argument("--wait-quiet", type=float, default=0.0, metavar="LOAD",
                    help="first wait (up to --max-wait s) until the 1-minute load average is below LOAD")
    ap.add_argument("--max-wait", type=float, default=900.0)
    ap.add_argument("--baseline", default=None, metavar="PATH",
                    help="a benches/fmu_step.rs record of an earlier version, kept in the record for a before/after table (measured separately)")
    ap.add_argument("--baseline-bin", default=None, metavar="PATH",
                    help="a benches/fmu_step.rs binary built from an earlier version, run alternating with the current "
                         "harness, for a before/after table")
    ap.add_argument("--baseline-label", default="baseline", help="what the baseline is (commit, description)")
    ap.add_argument("--baseline-fmu", default=None, metavar="PATH",
                    help="the packaged default FMU of an earlier version: its ctypes and fmpy loops run interleaved with the "
                         "current FMU's, for a before/after table")
    ap.add_argument("--as-shipped-too", action="store_true",
                    help="also measure the FMU with its start values (harness --as-shipped, ctypes, fmpy)")
    args = ap.parse_args()
    rounds = 5 if args.quick else args.rounds
    steps = args.steps
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    commands = []
    if not args.no_build:
        print("+ cargo xtask fmu", flush=True)
        subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True)
        commands.append("# which first runs: cargo xtask fmu")
    if args.wait_quiet > 0:
        t0 = time.time()
        while os.getloadavg()[0] >= args.wait_quiet and time.time() - t0 < args.max_wait:
            time.sleep(10)
        print(f"  load {os.getloadavg()[0]:.2f} after waiting {time.time() - t0:.0f} s (threshold {args.wait_quiet})", flush=True)
    started = datetime.datetime.now().astimezone().isoformat(timespec="seconds")
    load_start = os.getloadavg()

    rust = []
    rust_json = os.path.splitext(args.out)[0] + "_rust_{}.json"
    # the harness and the Python rounds alternate in chunks, so that a busy spell of the shared
    # machine hits both alike
    chunks = max(1, min(CHUNKS, rounds))
    per_chunk = [rounds // chunks + (1 if i < rounds % chunks else 0) for i in range(chunks)]
    if args.rust_json:
        with open(args.rust_json) as f:
            rust.append(json.load(f))
        commands.append(f"(saved harness record {os.path.relpath(args.rust_json, ROOT)})")

    import fmpy
    host = Host(args.fmu)
    # further hosts in the same process, interleaved round by round: the earlier version's FMU
    # (issue-13 set-up) and the current FMU with its start values
    extra = {}
    if args.baseline_fmu:
        extra["baseline"] = Host(args.baseline_fmu, name="baseline")
    if args.as_shipped_too:
        extra["shipped"] = Host(args.fmu, as_shipped=True, name="shipped")
    xr = {k: dict(fmpy=[], ctypes=[], fmpy_cpu=[], ctypes_cpu=[], its=None) for k in extra}
    shipped_runs = []
    r = dict(fmpy=[], ctypes=[], fmpy_cpu=[], ctypes_cpu=[], simulate=[], fmpy_set=[], fmpy_get=[], ctypes_set=[], ctypes_get=[],
             fmpy_loop_negligible=[], ctypes_loop_negligible=[])
    its = {}
    done = 0
    baseline_runs = []
    for chunk, n in enumerate(per_chunk):
        if args.baseline_bin:
            path = os.path.splitext(args.out)[0] + f"_baseline_{chunk}.json"
            cmd = [args.baseline_bin, "--json", path, "--rounds", str(n), "--steps", str(steps)]
            print("+ " + " ".join(cmd), flush=True)
            subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
            with open(path) as f:
                baseline_runs.append(json.load(f))
        if args.as_shipped_too:
            path = os.path.splitext(args.out)[0] + f"_shipped_{chunk}.json"
            rec, cmd = run_rust(path, n, steps, ["--as-shipped"])
            shipped_runs.append(rec)
            if chunk == 0:
                commands.append("# and in every chunk, the FMU with its start values: "
                                + cmd.replace(path, os.path.relpath(path.replace(f"_{chunk}.json", "_K.json"), ROOT)))
        if not args.rust_json:
            rec, cmd = run_rust(rust_json.format(chunk), n, steps)
            rust.append(rec)
            if chunk == 0:
                commands.append(f"# and then {chunks} times, alternating with its Python rounds: "
                                + cmd.replace(rust_json.format(chunk), os.path.relpath(rust_json.format("K"), ROOT)))
        for k in range(n + (1 if chunk == 0 else 0)):
            warm_up = chunk == 0 and k == 0
            order = ("fmpy", "ctypes") if (done + k) % 2 == 0 else ("ctypes", "fmpy")
            res = {}
            cpu = {}
            for name in order:
                res[name] = host.run_fmpy(steps) if name == "fmpy" else host.run_ctypes(steps)
                cpu[name] = host.cpu
            assert res["fmpy"][1] == res["ctypes"][1], "Newton iterations differ between the fmpy and ctypes runs"
            assert res["fmpy"][2] == res["ctypes"][2], "outputs differ between the fmpy and ctypes runs"
            its = res["fmpy"][1]
            xres = {}
            for key, h in extra.items():
                for name in order:
                    xres.setdefault(key, {})[name] = h.run_fmpy(steps) if name == "fmpy" else h.run_ctypes(steps)
                    xres[key][name + "_cpu"] = h.cpu
                xa = xres[key]
                assert xa["fmpy"][1] == xa["ctypes"][1], f"{key}: Newton iterations differ between the fmpy and ctypes runs"
                assert xa["fmpy"][2] == xa["ctypes"][2], f"{key}: outputs differ between the fmpy and ctypes runs"
                xr[key]["its"] = xa["fmpy"][1]
            m = host.micro()
            sim = host.run_simulate(steps)
            if warm_up:
                continue
            r["fmpy"].append(res["fmpy"][0])
            r["ctypes"].append(res["ctypes"][0])
            r["fmpy_cpu"].append(cpu["fmpy"])
            r["ctypes_cpu"].append(cpu["ctypes"])
            for key, xa in xres.items():
                for name in ("fmpy", "ctypes"):
                    xr[key][name].append(xa[name][0])
                    xr[key][name + "_cpu"].append(xa[name + "_cpu"])
            r["simulate"].append(sim)
            for key, v in m.items():
                r[key].append(v)
            print(f"  round {len(r['fmpy'])}/{rounds}: fmpy {res['fmpy'][0] * 1e6:.1f} us, ctypes {res['ctypes'][0] * 1e6:.1f} us, "
                  f"simulate_fmu {sim * 1e6:.1f} us per step", flush=True)
        done += n
    host.inst.free()
    for h in extra.values():
        h.inst.free()

    pooled = pool(rust)
    # the harness's FMU loop: the median over the rounds of both harness runs
    rust_fmu = [x * 1e-6 for rec in rust for x in rec["fmu_tight"]["rounds_us"]]
    rust_lib = [x * 1e-6 for rec in rust for x in rec["lib_tight"]["rounds_us"]]
    rust_loop_eps = [x * 1e-6 for rec in rust for x in rec["micro_loop_negligible"]["rounds_us"]]
    if abs(its - rust[0]["iterations_per_step"] * steps) > 0.5:
        raise SystemExit(f"the FMU in fmpy took {its} Newton iterations, the harness {rust[0]['iterations_per_step'] * steps}")
    fm, ct, rf = median(r["fmpy"]), median(r["ctypes"]), median(rust_fmu)
    record = dict(
        started=started,
        finished=datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        load_start=load_start,
        load_end=os.getloadavg(),
        git=capture(["git", "rev-parse", "--short", "HEAD"]) + (" (modified work tree)" if capture(["git", "status", "--porcelain", "--untracked-files=no"]) else ""),
        rustc=capture(["rustc", "-V"]),
        python=sys.version.split()[0],
        fmpy=fmpy.__version__,
        platform=platform.platform(),
        rounds=rounds,
        steps=steps,
        h=H,
        iterations_per_step=its / steps,
        commands=[".venv-report/bin/python report/fmi_overhead.py " + shlex.join(sys.argv[1:])] + commands,
        rust=rust,
        rust_pooled=pooled,
        rust_fmu_tight=stat(rust_fmu),
        rust_lib_tight=stat(rust_lib),
        fmpy_loop=stat(r["fmpy"]),
        ctypes_loop=stat(r["ctypes"]),
        # the same loops, this thread's CPU time (the machine's preemptions left out)
        fmpy_loop_cpu=stat(r["fmpy_cpu"]),
        ctypes_loop_cpu=stat(r["ctypes_cpu"]),
        simulate_fmu=stat(r["simulate"]),
        fmpy_minus_rust_us=(fm - rf) * 1e6,
        ctypes_minus_rust_us=(ct - rf) * 1e6,
        fmpy_minus_ctypes=stat([a - b for a, b in zip(r["fmpy"], r["ctypes"])]),
        simulate_minus_rust_us=(median(r["simulate"]) - rf) * 1e6,
        micro={k: stat(r[k]) for k in ("fmpy_set", "fmpy_get", "ctypes_set", "ctypes_get", "fmpy_loop_negligible", "ctypes_loop_negligible")},
        # the host loop without the physics (negligible step), against the harness's same loop
        rust_loop_negligible=stat(rust_loop_eps),
        fmpy_overhead_negligible_us=(median(r["fmpy_loop_negligible"]) - median(rust_loop_eps)) * 1e6,
        ctypes_overhead_negligible_us=(median(r["ctypes_loop_negligible"]) - median(rust_loop_eps)) * 1e6,
    )
    for key, x in xr.items():
        record[f"{key}_hosts"] = dict(fmpy_loop=stat(x["fmpy"]), ctypes_loop=stat(x["ctypes"]), fmpy_loop_cpu=stat(x["fmpy_cpu"]),
                                      ctypes_loop_cpu=stat(x["ctypes_cpu"]), iterations_per_step=x["its"] / steps)
    if "baseline" in xr:
        record["baseline_hosts"]["fmu"] = os.path.relpath(os.path.abspath(args.baseline_fmu), ROOT)
    if shipped_runs:
        record["shipped"] = dict(rust=pool(shipped_runs))
        # (iterations per step times steps is a float: 1735.0000000000002 for 1735)
        if abs(xr["shipped"]["its"] - shipped_runs[0]["iterations_per_step"] * steps) > 0.5:
            raise SystemExit(f"the shipped FMU in fmpy took {xr['shipped']['its']} Newton iterations, "
                             f"the harness {shipped_runs[0]['iterations_per_step'] * steps}")
    if baseline_runs:
        record["baseline"] = dict(label=args.baseline_label, rust=pool(baseline_runs), interleaved=True,
                                  binary=os.path.relpath(os.path.abspath(args.baseline_bin), ROOT))
        if "baseline" in xr and abs(xr["baseline"]["its"] - baseline_runs[0]["iterations_per_step"] * steps) > 0.5:
            raise SystemExit(f"the baseline FMU in fmpy took {xr['baseline']['its']} Newton iterations, "
                             f"its harness {baseline_runs[0]['iterations_per_step'] * steps}")
    elif args.baseline:
        with open(args.baseline) as f:
            record["baseline"] = dict(label=args.baseline_label, rust=json.load(f), interleaved=False)
    else:
        # keep a baseline an earlier run of this record carried
        try:
            with open(args.out) as f:
                old = json.load(f)
            if "baseline" in old:
                b = old["baseline"]
                record["baseline"] = dict(b, interleaved=False,
                                          label=f"{b['label']} (kept from the run of {old.get('started', '?')}, not re-measured)")
        except (OSError, ValueError):
            pass
    with open(args.out, "w") as f:
        json.dump(record, f, indent=1)
    print(f"per step: Rust harness FMU {rf * 1e6:.1f} us (library {median(rust_lib) * 1e6:.1f} us), "
          f"ctypes {ct * 1e6:.1f} us, fmpy {fm * 1e6:.1f} us, simulate_fmu {median(r['simulate']) * 1e6:.1f} us; "
          f"fmpy's own overhead {(fm - rf) * 1e6:.1f} us per step; without the physics (negligible step): "
          f"harness {median(rust_loop_eps) * 1e6:.2f} us, ctypes {median(r['ctypes_loop_negligible']) * 1e6:.2f} us, "
          f"fmpy {median(r['fmpy_loop_negligible']) * 1e6:.2f} us")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
