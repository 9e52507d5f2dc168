"""The toolkit wheel as a user meets it: installed into a fresh venv (the wheel and fmpy, from the
package registry, pinned by requirements.txt), a user's scene file in a folder outside the
repository packed with `quatbeam pack` and simulated with fmpy; the FMU is byte for byte the one
`cargo xtask fmu` writes for the same file; start values the FMU would refuse are refused when
packing, with the FMU's own message, in one line."""

import os
import pathlib
import shutil
import subprocess
import sys
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

# a user's scene: the S3 rod at half length, static, a 1 N tip load as the input's start value
SCENE = (ROOT / "scenes" / "cantilever.xml").read_text().replace('name="cantilever"', 'name="my-beam"') \
    .replace('<segment length="1"', '<segment length="0.5"').replace('static="false"', 'static="true"') \
    .replace('force="0 0 0"', 'force="0 0 -1"')
EI, GA, L = 103.0835, 5.6204e6, 0.5


def _wheel() -> pathlib.Path:
    if os.environ.get("QUATBEAM_WHEEL"):
        return pathlib.Path(os.environ["QUATBEAM_WHEEL"]).resolve()
    out = subprocess.run(["cargo", "xtask", "wheel"], cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return pathlib.Path(out.split("wrote ")[-1].strip())


README_BLOCK = "<!-- docs-test: in tests/wheel/test_wheel.py (the toolkit) -->"


@pytest.fixture(scope="module")
def user(tmp_path_factory, doc_block):
    """The README's toolkit commands, run as written in a user's folder outside the repository
    (the wheel and a scene file copied there): a fresh venv with only the wheel and fmpy (from
    the package registry, versions pinned by requirements.txt through PIP_CONSTRAINT), the scene
    packed, the FMU simulated by fmpy's command line."""
    home = tmp_path_factory.mktemp("wheel-user")
    assert ROOT not in home.parents
    wheel = _wheel()
    shutil.copy(wheel, home / wheel.name)
    (home / "my-beam.xml").write_text(SCENE)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("QUATBEAM_", "PYTHON", "VIRTUAL_ENV"))}
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep) if ".venv" not in p)
    block = doc_block("README.md", README_BLOCK)
    r = subprocess.run(["bash", "-e", "-c", block], cwd=home, env={**env, "PIP_CONSTRAINT": str(ROOT / "requirements.txt")},
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    venv = home / "beam-venv"
    return dict(py=venv / "bin" / "python", bin=venv / "bin", home=home, env=env, wheel=wheel, csv=home / "my-beam.csv")


def _run(user, *cmd, check=True):
    return subprocess.run([str(c) for c in cmd], cwd=user["home"], env=user["env"], capture_output=True, text=True,
                          check=check)


def test_the_wheel_carries_the_binary_and_a_platform_tag(user):
    names = zipfile.ZipFile(user["wheel"]).namelist()
    assert "quatbeam_fmu/binaries/linux64/quatbeam.so" in names
    import tomllib
    version = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    # the toolkit's version is the library's (the FMU's generationTool and version attributes)
    assert version == tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["package"]["version"]
    assert user["wheel"].name.startswith(f"quatbeam-{version}-py3-none-manylinux")
    assert user["wheel"].name.endswith("_x86_64.whl")
    # the package in the venv is the wheel's, not this checkout
    where = _run(user, user["py"], "-c", "import quatbeam_fmu; print(quatbeam_fmu.__file__)").stdout
    assert "site-packages" in where and str(ROOT) not in where


def test_a_users_scene_packs_and_runs_in_a_fresh_venv(user):
    # the README's commands packed my-beam.xml into my-beam.fmu and fmpy simulated its default experiment
    import csv
    rows = list(csv.DictReader(open(user["csv"])))
    assert float(rows[-1]["time"]) == pytest.approx(1.0)
    z = float(rows[-1]["tip.position.z"])
    exact = -(L**3 / (3 * EI) + L / GA)  # Timoshenko, 0.08 % of L: linear
    assert abs(z / exact - 1) < 1e-3, (z, exact)
    # python -m quatbeam_fmu.pack with -o, from another directory
    (user["home"] / "elsewhere").mkdir(exist_ok=True)
    subprocess.run([str(user["py"]), "-m", "quatbeam_fmu.pack", "../my-beam.xml", "-o", "../fmus/rod.fmu"],
                   cwd=user["home"] / "elsewhere", env=user["env"], check=True, capture_output=True)
    assert (user["home"] / "fmus" / "rod.fmu").read_bytes() == (user["home"] / "my-beam.fmu").read_bytes()


def test_the_wheel_packs_the_bytes_of_cargo_xtask_fmu(user, tmp_path):
    _run(user, user["bin"] / "quatbeam", "pack", "my-beam.xml", "-o", "same.fmu")
    subprocess.run(["cargo", "xtask", "fmu", str(user["home"] / "my-beam.xml"), "--out", str(tmp_path / "xtask.fmu")],
                   cwd=ROOT, check=True, capture_output=True)
    assert (tmp_path / "xtask.fmu").read_bytes() == (user["home"] / "same.fmu").read_bytes()


@pytest.mark.parametrize("edit, name", [('<segment length="0.5"', '<segment length="0"'),
                                        ('EA="1.649336e7"', 'EA="-1"'),
                                        ('<discretisation order="2"', '<discretisation order="7"'),
                                        ('tolerance="1e-8"', 'tolerance="2"')])
def test_values_the_fmu_refuses_are_refused_when_packing_with_its_message(user, edit, name):
    (user["home"] / "bad.xml").write_text(SCENE.replace(edit, name))
    r = _run(user, user["bin"] / "quatbeam", "pack", "bad.xml", check=False)
    assert r.returncode == 1 and r.stdout == "" and not (user["home"] / "bad.fmu").exists()
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr, r.stderr
    # the FMU's own message for the same value, set as a start value of the good FMU
    attr, value = name.split("=")
    attr = {"<segment length": "length", "<discretisation order": "order"}.get(attr, attr)
    value = value.strip('"')
    code = ("from fmpy import simulate_fmu\nimport sys\n"
            "msgs = []\n"
            "def log(*a): msgs.append(a[-1].decode())\n"
            "try:\n"
            f"    simulate_fmu('my-beam.fmu', start_values={{'{attr}': {value}}}, logger=log, stop_time=0.1)\n"
            "except Exception:\n"
            "    pass\n"
            "print([m for m in msgs if 'not allowed' in m][0])\n")
    fmu_message = _run(user, user["py"], "-c", code).stdout.strip()
    said = fmu_message.split(": ", 1)[1] if fmu_message.startswith("fmi2") else fmu_message
    assert said in r.stderr, (said, r.stderr)
