"""The README's parameter-study example runs as written and gives Timoshenko's deflections."""
import contextlib
import io
import pathlib
import re
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_readme_parameter_study_example_runs_and_matches_timoshenko(monkeypatch):
    fmu = ROOT / "target" / "fmu" / "quatbeam.fmu"
    if not fmu.exists():
        subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True)
    block = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)[0]
    monkeypatch.chdir(ROOT)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(block, "README.md", "exec"), {})
    ei, ga = 103.0835, 5.6204e6  # start values of EI3 and GA2 (S3 rod)
    rows = [line.split() for line in out.getvalue().splitlines()]
    assert len(rows) == 3
    for length, z in rows:
        length, z = float(length), float(z)
        exact = -(length**3 / (3 * ei) + length / ga)
        assert abs(z / exact - 1) < 5e-3, (length, z, exact)
