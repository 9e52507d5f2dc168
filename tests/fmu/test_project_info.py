"""What `fmpy info` shows a user about the FMU's origin: the release (generationTool
"quatbeam <version>" and version, the workspace version of Cargo.toml, listed in CHANGELOG.md)
and the generation date (ISO 8601 UTC, the build time or SOURCE_DATE_EPOCH)."""

import datetime
import re
import subprocess
import sys
import tomllib

from fmpy import read_model_description

from quatbeam_fmu.artefacts import ROOT


def workspace_version():
    return tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["package"]["version"]


def test_fmpy_info_names_the_release_and_the_date(beam_fmu):
    out = subprocess.run([sys.executable, "-m", "fmpy", "info", str(beam_fmu)], capture_output=True, text=True,
                         check=True).stdout
    fields = dict(re.findall(r"^\s{2}(\w[\w ]*?)\s{2,}(.*)$", out, re.M))
    version = workspace_version()
    assert fields["Generation Tool"] == f"quatbeam {version}", out
    assert read_model_description(str(beam_fmu)).version == version  # fmpy info does not print it
    date = datetime.datetime.fromisoformat(fields["Generation Date"].replace("Z", "+00:00"))
    assert date.tzinfo is not None and date.utcoffset() == datetime.timedelta(0), out
    assert datetime.datetime(2026, 1, 1, tzinfo=datetime.timezone.utc) <= date <= datetime.datetime.now(
        datetime.timezone.utc) + datetime.timedelta(minutes=5), date
    changelog = (ROOT / "CHANGELOG.md").read_text()
    assert f"## [{version}]" in changelog, "every released version has its CHANGELOG entry"
