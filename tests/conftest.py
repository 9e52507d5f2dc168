"""Fixtures shared by every Python test directory: the default-scene FMU."""

import pytest

from quatbeam_fmu import artefacts


@pytest.fixture(scope="session")
def beam_fmu():
    """$QUATBEAM_FMU (set by `cargo xtask test`), else a fresh `cargo xtask fmu`: never a stale FMU."""
    return artefacts.default_fmu()


@pytest.fixture(scope="session")
def doc_block():
    """`doc_block("docs/x.md", "<!-- docs-test: in FILE (WHAT) -->")`: the code of the block that
    follows the marker (the docs-test convention of tests/docs/test_docs.py)."""
    import pathlib
    import re

    root = pathlib.Path(__file__).resolve().parents[1]

    def get(doc: str, marker: str) -> str:
        text = (root / doc).read_text()
        assert text.count(marker) == 1, f"{doc}: the marker {marker!r} must be there once"
        return re.match(r"\s*```\w*\n(.*?)```", text[text.index(marker) + len(marker):], re.S).group(1)

    return get
