#!/usr/bin/env bash
# The work-precision report from a fresh clone (issue 6):
#   bash report/run.sh [--quick | --targets] [--base DIR] [--only quatbeam,exudyn,elastica,bench,fmi] [--report-only]
#   bash report/run.sh --split [--base DIR ...]   the split per step and per Newton iteration from callgrind
#     (report/callgrind_split.py: S1, S2, S3 of this checkout and of base versions, tables into docs/benchmarks.md;
#      needs valgrind and python3, no virtual environment)
# Creates .venv-report (python3.11 -m venv) with report/requirements.txt and this checkout's Python packages
# (pip install -e ., pyproject.toml), then runs report/run.py:
# builds examples/sweep.rs in release, runs the quatbeam sweeps and the peers (Exudyn, PyElastica)
# one after the other, then the FMI overhead (report/fmi_overhead.py: benches/fmu_step.rs, ctypes, fmpy),
# and writes docs/performance.md + docs/img/perf_*.png
# (--quick: a reduced sweep on a short horizon, written to target/perf-quick/;
#  --targets: the targets of issues 13 and 12 in one short run, written to target/perf-targets/;
#  --base DIR: an earlier version's binaries from report/build_base.sh COMMIT, measured in the same run).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--split" ]; then
  shift
  exec python3 report/callgrind_split.py "$@"
fi
PY=${PYTHON:-python3.11}
if [ ! -x .venv-report/bin/python ]; then
  "$PY" -m venv .venv-report
fi
.venv-report/bin/python -m pip install --quiet -r report/requirements.txt
.venv-report/bin/python -m pip install --quiet -e .
exec .venv-report/bin/python report/run.py "$@"
