"""The README's examples run as written: the parameter study gives Timoshenko's deflections, and
the library snippet is examples/readme.rs verbatim (built and run here)."""
import contextlib
import io
import pathlib
import subprocess

from quatbeam_fmu import artefacts

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_readme_parameter_study_example_runs_and_matches_timoshenko(monkeypatch, beam_fmu, doc_block):
    block = doc_block("README.md", "<!-- docs-test: in tests/docs/test_readme.py (parameter study) -->")
    monkeypatch.chdir(ROOT)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(block.replace('"target/fmu/quatbeam.fmu"', repr(str(beam_fmu))), "README.md", "exec"), {})
    ei, ga = 103.0835, 5.6204e6  # start values of EI3 and GA2 (S3 rod)
    rows = [line.split() for line in out.getvalue().splitlines()]
    assert len(rows) == 3
    for length, z in rows:
        length, z = float(length), float(z)
        exact = -(length**3 / (3 * ei) + length / ga)
        assert abs(z / exact - 1) < 5e-3, (length, z, exact)


def test_readme_library_snippet_is_the_example_and_runs(doc_block, beam_fmu):
    block = doc_block("README.md", "<!-- docs-test: in tests/docs/test_readme.py (library) -->")
    source = (ROOT / "examples" / "readme.rs").read_text()
    inside = source.split("// README begin\n")[1].split("// README end")[0]
    strip = lambda text: [line.removeprefix("    ") for line in text.strip().splitlines()]
    assert strip(inside) == strip(block)
    exe = artefacts.target_dir() / "release" / "examples" / "readme"
    artefacts.cargo("build", "--release", "--quiet", "--example", "readme")
    x, y, z = (float(v) for v in subprocess.run([str(exe)], check=True, capture_output=True, text=True)
               .stdout.replace("│", " ").replace("┌", " ").replace("┐", " ").replace("└", " ").replace("┘", " ").split())
    # the default scene at 8 elements of order 2 (its start value is 4 since the re-tuning) is the same
    # model (S3, maxStep 1 ms): its FMU ends there too
    from quatbeam_fmu.master import simulate
    r = simulate(beam_fmu, 1.0, 1e-3, inputs={"tip.force.y": 30.0, "tip.force.z": -80.0},
                 outputs=["tip.position.x", "tip.position.y", "tip.position.z"], start_values={"elements": 8})
    for value, name in zip((x, y, z), ("x", "y", "z")):
        assert abs(value - r[f"tip.position.{name}"][-1]) < 1e-12, name
