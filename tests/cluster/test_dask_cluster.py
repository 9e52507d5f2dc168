"""Studies on a real Dask cluster, as docs/parameter-studies.md says to run them: a `dask scheduler`
and two `dask worker` processes started here on the loopback address (free ports chosen by the
system), the package installed in their environment (this venv: the editable install; a user's:
the wheel), the docs' 16-run snippet run as written against that scheduler, its results equal
to the same runs done serially. And the docs' dask-jobqueue configuration (SLURM), constructed
(its scheduler started on the loopback interface, its job script written), never submitted."""

import os
import pathlib
import re
import socket
import subprocess
import sys
import time

import pandas as pd
import pytest

from quatbeam_study import run_study

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOC = "docs/parameter-studies.md"
DASK = pathlib.Path(sys.executable).parent / "dask"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """`dask scheduler` + 2 `dask worker` (one single-threaded process each) on 127.0.0.1."""
    logs = tmp_path_factory.mktemp("dask-logs")
    address = f"tcp://127.0.0.1:{free_port()}"
    env = {**os.environ, "DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "0"}
    procs = []

    def start(name, *args):
        out = open(logs / f"{name}.log", "w")
        procs.append((subprocess.Popen([str(DASK), *args], stdout=out, stderr=subprocess.STDOUT, env=env,
                                       cwd=logs), out))

    start("scheduler", "scheduler", "--host", "127.0.0.1", "--port", address.rsplit(":", 1)[1], "--no-dashboard")
    for i in range(2):
        start(f"worker{i}", "worker", address, "--host", "127.0.0.1", "--nworkers", "1", "--nthreads", "1",
              "--no-dashboard", "--name", f"w{i}")
    from dask.distributed import Client
    try:
        deadline = time.time() + 60
        while True:
            try:
                client = Client(address, timeout=5)
                break
            except OSError:
                if time.time() > deadline:
                    raise
                time.sleep(0.5)
        client.wait_for_workers(2, timeout=60)
        client.close()
        yield address
    finally:
        for p, out in reversed(procs):
            p.terminate()
        for p, out in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
            out.close()


def test_the_docs_16_run_study_on_a_scheduler_and_two_workers_equals_serial_runs(cluster, beam_fmu, monkeypatch,
                                                                                  capsys, doc_block):
    code = doc_block(DOC, "<!-- docs-test: in tests/cluster/test_dask_cluster.py (existing cluster) -->")
    assert 'address="tcp://127.0.0.1:8786"' in code and 'if __name__ == "__main__":' in code
    code = code.replace('"tcp://127.0.0.1:8786"', repr(cluster)).replace('"target/fmu/quatbeam.fmu"', repr(str(beam_fmu)))
    monkeypatch.chdir(ROOT)
    ns = {"__name__": "__main__"}
    exec(compile(code, DOC, "exec"), ns)
    res = ns["res"]
    assert "16 runs on the Dask cluster at " + cluster + " (2 workers)" in capsys.readouterr().out
    assert len(res.table) == 16 and (res.table["status"] == "OK").all()
    assert res.table["worker"].nunique() == 2   # both worker processes ran cases
    serial = run_study(beam_fmu, ns["cases"], ["tip.position.z"], stop=1.0, step=1.0, fixed={"static": True},
                       scheduler="serial", progress=False)
    cols = ["tip.force.z", "EI2", "tip.position.z"]
    pd.testing.assert_frame_equal(res.table[cols], serial.table[cols], check_exact=True)


def test_the_docs_slurm_configuration_constructs_a_cluster_and_its_job_script(doc_block):
    code = doc_block(DOC, "<!-- docs-test: in tests/cluster/test_dask_cluster.py (dask-jobqueue) -->")
    assert 'if __name__ == "__main__":' in code
    ns = {"__name__": "docs"}  # the guarded part (scale and run) submits jobs: not run here
    # the loopback interface, and the dashboard on it (a free port), instead of the nodes' network
    local = 'interface="lo", scheduler_options={"dashboard_address": "127.0.0.1:0"}'
    exec(compile(code.replace('interface="ib0"', local), DOC, "exec"), ns)
    cluster = ns["slurm_cluster"]()
    try:
        script = cluster.job_script()
        for line in ("#SBATCH -A my-project", "#SBATCH -t 01:00:00", "#SBATCH --mem=2G",
                     "source $HOME/quatbeam-venv/bin/activate"):
            assert line in script.splitlines(), (line, script)
        assert re.search(r"^python -m distributed.cli.dask_worker tcp://127\.0\.0\.1:\d+ .*--nthreads 1 ", script, re.M)
        assert cluster.scheduler.allowed_failures == 0   # a crashed worker's run is reported, not re-run
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        assert len(cluster.workers) == 0   # nothing submitted
    finally:
        cluster.close()
