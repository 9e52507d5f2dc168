"""Docs that run: every code block of README.md and docs/*.md is run by a test or marked as not
run, with the reason.

The convention (README.md, "Documentation"): an HTML comment on the line before the block,

    <!-- docs-test: sh -->                   run here with bash in the checkout (exit status 0)
    <!-- docs-test: in FILE (WHAT) -->       run by the test FILE, which names this same marker
    <!-- docs-test: not run: REASON -->      not run, for REASON

and a Python block without a marker is run here as a script (`__name__ == "__main__"`, in the
checkout; `target/fmu/` is where this run's FMUs are). A block is a fenced block or an indented
(four-space) code block after a paragraph."""

import os
import pathlib
import re
import subprocess
from dataclasses import dataclass

import pytest

from quatbeam_fmu import artefacts

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOCS = ["README.md", *sorted(str(p.relative_to(ROOT)) for p in (ROOT / "docs").glob("*.md"))]
MARKER = re.compile(r"^<!-- docs-test: (?:(?P<sh>sh)|in (?P<file>\S+) \((?P<what>[^)]+)\)|not run: (?P<reason>.+?)) -->$")
LIST_ITEM = re.compile(r"^\s*([-*+]|\d+[.)])\s")


@dataclass
class Block:
    doc: str
    line: int
    lang: str
    code: str
    marker: str | None

    @property
    def id(self):
        return f"{self.doc}:{self.line}"


def blocks(doc: str) -> list[Block]:
    lines = (ROOT / doc).read_text().split("\n")
    found = []

    def marker_before(i):
        j = i - 1
        while j >= 0 and not lines[j].strip():
            j -= 1
        return lines[j].strip() if j >= 0 and lines[j].strip().startswith("<!-- docs-test:") else None

    i = 0
    while i < len(lines):
        fence = re.match(r"^\s*```(\w*)\s*$", lines[i])
        if fence:
            j = i + 1
            while not re.match(r"^\s*```\s*$", lines[j]):
                j += 1
            found.append(Block(doc, i + 1, fence.group(1), "\n".join(lines[i + 1:j]) + "\n", marker_before(i)))
            i = j + 1
            continue
        if lines[i].startswith("    ") and lines[i].strip() and i >= 2 and not lines[i - 1].strip():
            k = i - 2
            while k >= 0 and not lines[k].strip():
                k -= 1
            paragraph = lines[k] if k >= 0 else ""
            if not paragraph.startswith(" ") and not LIST_ITEM.match(paragraph) and not paragraph.startswith("|"):
                j = i
                while j < len(lines) and (lines[j].startswith("    ") or not lines[j].strip()):
                    j += 1
                code = "\n".join(line[4:] for line in lines[i:j]).strip("\n") + "\n"
                found.append(Block(doc, i + 1, "", code, marker_before(i)))
                i = j
                continue
        i += 1
    return found


ALL = [b for doc in DOCS for b in blocks(doc)]


def test_the_docs_have_blocks():
    assert len(ALL) > 20 and {b.doc for b in ALL} >= {"README.md", "docs/cosimulation.md", "docs/parameter-studies.md"}


def test_every_block_is_run_or_marked_not_run_with_a_reason():
    problems = []
    for b in ALL:
        if b.marker is None:
            if b.lang != "python":
                problems.append(f"{b.id}: a {b.lang or 'plain'} block without a docs-test marker")
            continue
        m = MARKER.match(b.marker)
        if m is None:
            problems.append(f"{b.id}: malformed marker {b.marker!r}")
        elif m["reason"] is not None and len(m["reason"].split()) < 3:
            problems.append(f"{b.id}: say why the block is not run, not {m['reason']!r}")
        elif m["file"] is not None:
            test = ROOT / m["file"]
            if not test.is_file() or b.marker not in test.read_text():
                problems.append(f"{b.id}: {m['file']} does not name the marker {b.marker!r}")
            if [x.marker for x in ALL].count(b.marker) > 1:
                problems.append(f"{b.id}: the marker {b.marker!r} is not unique")
    assert problems == [], "\n".join(problems)


def _fmus_here(code: str) -> str:
    """`target/fmu/` of the docs is this run's folder of FMUs."""
    return code.replace('"target/fmu/', f'"{artefacts.fmu_dir()}/')


@pytest.mark.parametrize("block", [b for b in ALL if b.marker is None and b.lang == "python"], ids=lambda b: b.id)
def test_python_block_runs_as_a_script(block, monkeypatch, beam_fmu):
    if "run_study(" in block.code or "LocalCluster" in block.code:
        assert 'if __name__ == "__main__":' in block.code, "a script that starts Dask needs the guard"
    monkeypatch.chdir(ROOT)
    exec(compile(_fmus_here(block.code), block.id, "exec"), {"__name__": "__main__"})


@pytest.mark.parametrize("block", [b for b in ALL if b.marker == "<!-- docs-test: sh -->"], ids=lambda b: b.id)
def test_sh_block_runs(block, beam_fmu):
    r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", block.code], cwd=ROOT, capture_output=True, text=True,
                       env=os.environ)
    assert r.returncode == 0, f"{block.id}:\n{block.code}\n--- stdout\n{r.stdout[-3000:]}\n--- stderr\n{r.stderr[-3000:]}"
