"""Fixtures of the parameter-study tests: the beam FMU (as tests/fmu: $QUATBEAM_FMU or a fresh
`cargo xtask fmu`) and one shared local Dask cluster (2 single-threaded worker processes, no
silent re-runs) for the tests that do not exercise run_study's own default cluster."""

import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))


@pytest.fixture(scope="session")
def fmu():
    path = pathlib.Path(os.environ.get("QUATBEAM_FMU", ROOT / "target" / "fmu" / "quatbeam.fmu"))
    if "QUATBEAM_FMU" not in os.environ:
        subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True)
    assert path.exists(), f"{path} is missing (cargo xtask fmu)"
    return path


@pytest.fixture(scope="session")
def client():
    import dask
    from dask.distributed import Client, LocalCluster

    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=40)
        c = Client(cluster)
    yield c
    c.close()
    cluster.close()
