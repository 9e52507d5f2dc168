"""The parameter-study package (quatbeam_study): 64 runs on a local Dask cluster with a progress
bar, equal to the same runs done serially; failures reported (status, call, log) without
stopping the others; small-load results against linear beam theory (tip deflection within
0.5 % of Timoshenko, first frequency within 1 % of Euler-Bernoulli); CSV/Parquet/plot output;
the command line."""

import math
import pathlib
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest

from quatbeam_study import examples, grid, read_table, run_study
from quatbeam_study.__main__ import parse_values

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def static64(fmu):
    return run_study(fmu, examples.static_cases(), **examples.STATIC)  # default: LocalCluster, 2 workers


def test_64_runs_on_a_local_dask_cluster_with_a_progress_bar(fmu, capfd):
    res = run_study(fmu, examples.static_cases(), **examples.STATIC)
    err = capfd.readouterr().err
    assert "64/64" in err and "run/s" in err  # tqdm's bar on stderr
    assert len(res.table) == 64 and (res.table["status"] == "OK").all()
    assert res.where.startswith("a local Dask cluster (2 worker")
    assert res.table["worker"].nunique() == 2
    assert res.table["reused_instance"].sum() == 62  # one extraction and instance per worker
    assert list(res.table["run"]) == list(range(64))


def test_dask_results_equal_the_serial_runs(fmu, static64):
    serial = run_study(fmu, examples.static_cases(), **examples.STATIC, scheduler="serial", progress=False)
    cols = ["tip.force.z", "EI2", "tip.position.z", "solver.iterations"]
    pd.testing.assert_frame_equal(static64.table[cols], serial.table[cols], check_exact=True)


def test_small_loads_agree_with_timoshenko_within_half_a_percent(static64):
    t = static64.table
    theory = np.array([examples.static_theory(c) for c in t[["tip.force.z", "EI2"]].to_dict(orient="records")])
    err = np.abs(t["tip.position.z"] / theory - 1)
    assert err.max() < 5e-3, err.max()
    assert err.max() < 1e-3  # measured 0.07 % at the largest deflection (2.6 % of L)


def test_an_invalid_parameter_is_a_reported_failure_and_the_others_run(fmu, client):
    cases = [{"tip.force.z": -1.0, "length": L} for L in (0.5, 1.0, -1.0, 2.0)] + [{"elements": 0}]
    res = run_study(fmu, cases, ["tip.position.z"], stop=1.0, step=1.0, fixed={"static": True},
                    address=client, progress=False)
    t = res.table
    assert list(t["status"]) == ["OK", "OK", "Error", "OK", "Error"]
    bad = t.iloc[2]
    assert bad["failed_call"] == "fmi2ExitInitializationMode"
    assert "length = -1 is not allowed" in bad["log"] and "[Error] logStatusError" in bad["log"]
    assert math.isnan(bad["tip.position.z"])
    assert "elements" in t.iloc[4]["log"]
    ok = t[t["status"] == "OK"]
    assert np.allclose(ok["tip.position.z"], [-(L ** 3) / (3 * 103.0835) - L / 5.6204e6 for L in (0.5, 1.0, 2.0)],
                       rtol=1e-3)
    report = res.report()
    assert "3 OK, 2 failed" in report and "run 2 (" in report and "length = -1 is not allowed" in report


def test_first_frequency_vs_length_within_one_percent_of_euler_bernoulli(fmu, client):
    res = run_study(fmu, examples.frequency_cases((0.8, 1.0, 1.6)), **examples.FREQUENCY, address=client,
                    progress=False)
    assert (res.table["status"] == "OK").all()
    for _, r in res.table.iterrows():
        eb, timo = examples.frequency_theory(r["length"])
        assert r["tip.position.z@freq"] == pytest.approx(eb, rel=0.01)
        assert r["tip.position.z@fft"] == pytest.approx(eb, rel=0.01)
        assert r["tip.position.z@freq"] == pytest.approx(timo, rel=0.01)
        # small load: the swing is twice the static deflection of linear theory
        assert r["tip.position.z@amplitude"] == pytest.approx(0.05 * r["length"] ** 3 / (3 * 103.0835), rel=0.02)


def test_convergence_in_elements_and_order(fmu, client):
    ref = run_study(fmu, [examples.REFERENCE], **examples.CONVERGENCE, scheduler="serial", progress=False).table.iloc[0]
    res = run_study(fmu, examples.convergence_cases(elements=(2, 4, 8), orders=(1, 2)), **examples.CONVERGENCE,
                    address=client, progress=False)
    t = res.table.assign(error=lambda d: np.hypot(d["tip.position.x"] - ref["tip.position.x"],
                                                  d["tip.position.z"] - ref["tip.position.z"]))
    for p, g in t.groupby("order"):
        e = g.sort_values("elements")["error"].to_numpy()
        rates = np.log2(e[:-1] / e[1:])
        assert np.all(rates > 2 * p - 0.3), (p, rates)  # order p: error ~ n^-2p at the tip
    assert abs(ref["tip.position.z"]) > 0.25  # a large deflection: the nonlinear regime


def test_table_input_and_files(fmu, tmp_path, client):
    table = tmp_path / "cases.csv"
    table.write_text("run,tip.force.z,EI2,elements\n0,-1.0,100.0,4\n1,-2.0,,4\n2,-1.0,50.0,2\n")
    cases = read_table(table)
    assert cases[1] == {"tip.force.z": -2.0, "elements": 4}  # empty cell: the start value
    res = run_study(fmu, cases, ["tip.position.z"], stop=1.0, step=1.0, fixed={"static": True}, address=client,
                    progress=False)
    files = res.write(tmp_path / "out" / "s", plot=dict(x="tip.force.z", y="tip.position.z"))
    assert [f.suffix for f in files] == [".csv", ".parquet", ".png"] and all(f.stat().st_size > 0 for f in files)
    back = pd.read_parquet(files[1])
    assert list(back["tip.position.z"]) == list(res.table["tip.position.z"])
    assert back["tip.position.z"][1] == pytest.approx(-2 / (3 * 103.0835), rel=1e-3)


def test_unknown_names_are_refused_before_running(fmu):
    with pytest.raises(KeyError, match="'EI'"):
        run_study(fmu, [{"EI": 1.0}], ["tip.position.z"], stop=1.0, step=1.0, scheduler="serial")
    with pytest.raises(ValueError, match="cannot be set"):
        run_study(fmu, [{"tip.position.z": 1.0}], ["tip.position.z"], stop=1.0, step=1.0, scheduler="serial")


def test_grid_and_values():
    assert grid({"a": [1, 2], "b": [3]}) == [{"a": 1, "b": 3}, {"a": 2, "b": 3}]
    assert parse_values("1,2,true") == [1, 2, True]
    assert parse_values("0:1:3") == [0.0, 0.5, 1.0]
    assert parse_values("1:100:3:log") == pytest.approx([1, 10, 100])


def test_command_line(fmu, tmp_path):
    stem = tmp_path / "cli"
    cmd = [sys.executable, "-m", "quatbeam_study", "run", str(fmu), "--serial", "--grid", "tip.force.z=-1,-2",
           "--grid", "length=1,-1", "--set", "static=true", "--output", "tip.position.z", "--stop", "1", "--step", "1",
           "--out", str(stem), "--plot-x", "tip.force.z", "--plot-y", "tip.position.z", "--plot-hue", "length"]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 1, p.stderr  # some runs failed: exit 1, files written all the same
    assert "4 runs on this process (serial)" in p.stdout and "2 OK, 2 failed" in p.stdout
    assert "length = -1 is not allowed" in p.stdout
    t = pd.read_csv(stem.with_suffix(".csv"))
    assert list(t["status"]) == ["OK", "Error", "OK", "Error"]
    assert stem.with_suffix(".png").exists() and stem.with_suffix(".parquet").exists()


def test_the_command_line_works_from_any_directory_and_answers_mistakes_in_one_line(fmu, tmp_path):
    base = [sys.executable, "-m", "quatbeam_study", "run", str(fmu), "--serial", "--no-progress",
            "--output", "tip.position.z", "--stop", "1", "--step", "1", "--out", str(tmp_path / "s")]
    p = subprocess.run(base + ["--grid", "tip.force.z=-1,-2", "--set", "static=true"], cwd=tmp_path,
                       capture_output=True, text=True)
    assert p.returncode == 0 and "2 OK, 0 failed" in p.stdout, p.stderr
    mistakes = {"--grid lenght=1,2": "no variables named 'lenght'",
                "--grid length=1:2": "expected a,b,c or START:STOP:NUM",
                "--grid length=1,2 --input length=0:1,1:2": "time-varying values need Real inputs, not: length",
                "--grid length": "expected NAME=VALUE"}
    for args, said in mistakes.items():
        p = subprocess.run(base + args.split(), cwd=tmp_path, capture_output=True, text=True)
        assert p.returncode == 2 and p.stdout == "", (args, p.stdout)
        assert p.stderr.count("\n") == 1 and said in p.stderr and "Traceback" not in p.stderr, (args, p.stderr)
        assert "/tmp" not in p.stderr.replace(str(fmu), "FMU"), p.stderr  # no temporary paths
    p = subprocess.run(base[:4] + ["missing.fmu"] + base[5:] + ["--grid", "length=1"], cwd=tmp_path,
                       capture_output=True, text=True)
    assert p.returncode == 2 and p.stderr.strip() == \
        "python -m quatbeam_study: error: cannot read the FMU missing.fmu: No such file or directory"


def test_time_varying_inputs_with_series_equal_the_master_helper(fmu, tmp_path, client):
    """A ramp of the tip force (per run, over a grid of ramp heights given as tables) with each
    run's time series kept: every series equals quatbeam_fmu.master's run of the same case bit
    for bit (the same calls), on the cluster and serially."""
    from quatbeam_fmu.master import simulate
    ramps = [([0.0, 0.05, 1.0], [0.0, f, f]) for f in (-0.5, -1.0)]
    kw = dict(outputs=["tip.position.z", "tip.position.z@min"], stop=0.2, step=0.01, series=True,
              fixed={"elements": 4})
    res = run_study(fmu, grid({"tip.force.z": ramps, "EI2": [100.0, 200.0]}), **kw, address=client, progress=False)
    serial = run_study(fmu, grid({"tip.force.z": ramps, "EI2": [100.0, 200.0]}), **kw, scheduler="serial",
                       progress=False)
    assert (res.table["status"] == "OK").all()
    assert res.table["tip.force.z"][0] == "table 0:0 0.05:-0.5 1:-0.5"
    pd.testing.assert_frame_equal(res.series, serial.series, check_exact=True)
    assert len(res.series) == 4 * 21 and list(res.series.columns) == ["run", "time", "tip.position.z"]
    for run, (ramp, ei) in enumerate([(r, e) for r in ramps for e in (100.0, 200.0)]):
        m = simulate(fmu, 0.2, 0.01, inputs={"tip.force.z": ramp}, start_values={"EI2": ei, "elements": 4},
                     outputs=["tip.position.z"])
        s = res.series[res.series["run"] == run]
        np.testing.assert_array_equal(s["tip.position.z"].to_numpy(), m["tip.position.z"])
        assert res.table["tip.position.z@min"][run] == m["tip.position.z"].min()
    files = res.write(tmp_path / "ramp")
    assert files[2].name == "ramp_series.parquet"
    pd.testing.assert_frame_equal(pd.read_parquet(files[2]), res.series)
    # the same inputs for every run: Experiment.inputs
    same = run_study(fmu, [{"EI2": 100.0}], ["tip.position.z"], stop=0.2, step=0.01, fixed={"elements": 4},
                     inputs={"tip.force.z": ramps[0]}, scheduler="serial", progress=False)
    assert same.table["tip.position.z"][0] == res.table["tip.position.z"][0]


def test_a_stalled_cluster_reports_lost_runs_instead_of_hanging(fmu, client):
    """When no run finishes within the stall timeout the study returns: the runs still out come
    back as Lost rows that say why (here a timeout far below the time of one run)."""
    t0 = time.perf_counter()
    res = run_study(fmu, grid({"EI2": [100.0, 200.0, 300.0]}), ["tip.position.z"], stop=0.2, step=0.01,
                    fixed={"elements": 4}, address=client, progress=False, stall_timeout=1e-3)
    assert time.perf_counter() - t0 < 60
    assert list(res.table["run"]) == [0, 1, 2]
    lost = res.table[res.table["status"] == "Lost"]
    assert len(lost) >= 1 and set(res.table["status"]) <= {"OK", "Lost"}
    assert lost["tip.position.z"].isna().all()
    assert all("no result from the Dask cluster at" in m and "within 0.001 s" in m for m in lost["message"])
    # the cluster stays usable: the next study on it runs every case
    again = run_study(fmu, grid({"EI2": [100.0, 200.0]}), ["tip.position.z"], stop=0.2, step=0.01,
                      fixed={"elements": 4}, address=client, progress=False)
    assert (again.table["status"] == "OK").all()


def test_plot_axes_carry_units(fmu):
    res = run_study(fmu, grid({"tip.force.z": [-1.0, -2.0], "EI2": [100.0, 200.0]}),
                    ["tip.position.z", "solver.iterations", "tip.position.z@freq"], stop=1.0, step=1.0,
                    fixed={"static": True}, scheduler="serial", progress=False)
    assert res.units["tip.force.z"] == "N" and res.units["EI2"] == "N.m2" and res.units["tip.position.z"] == "m"
    assert res.units["solver.iterations"] == "1" and res.units["tip.position.z@freq"] == "Hz"
    from quatbeam_study import plot_study
    fig = plot_study(res.table, x="tip.force.z", y="tip.position.z", hue="EI2", units=res.units)
    ax = fig.axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("tip.force.z (N)", "tip.position.z (m)")
    assert ax.get_legend().get_texts()[0].get_text() == "tip.position.z, EI2 = 100 N.m2"
