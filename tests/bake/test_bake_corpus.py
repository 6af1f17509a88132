"""The bad-OBJ corpus (tests/data/obj): every file refused in one line, exit 2, nothing written."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from guikit.bake.cli import EXIT_ERROR, main

CORPUS = Path(__file__).parents[1] / "data" / "obj"
EXPECTED = json.loads((CORPUS / "expected.json").read_text())


def test_the_corpus_and_its_expectations_match() -> None:
    assert sorted(EXPECTED) == sorted(p.name for p in CORPUS.glob("*.obj"))


# Every file with a texture bake; those not about UVs with a per-vertex bake too.
CASES = [(name, True) for name in sorted(EXPECTED)] + [
    (name, False) for name in sorted(EXPECTED) if not EXPECTED[name]["texture_only"]]


@pytest.mark.parametrize(("name", "texture"), CASES,
                         ids=[f"{n}-{'texture' if t else 'vertex'}" for n, t in CASES])
def test_each_bad_file_is_one_line_naming_it_and_exit_status_2(
    name: str, texture: bool, tmp_path: Path, capsys
) -> None:
    expected = EXPECTED[name]
    path = CORPUS / name
    out = tmp_path / ("ao.png" if texture else "ao.npy")
    args = [str(path), "--out", str(out), "--cache-dir", str(tmp_path / "cache"), "--rays", "4"]
    if texture:
        args += ["--texture", "16"]
    assert main(args) == EXIT_ERROR
    captured = capsys.readouterr()
    where = f"{path}:{expected['line']}: " if expected["line"] is not None else f"{path}: "
    assert captured.err.startswith(f"guikit.bake: error: {where}{expected['message']}")
    assert captured.err.count("\n") == 1 and captured.err.endswith("\n")
    assert captured.out == ""
    assert list(tmp_path.iterdir()) == []  # no output, no cache, no temporary file
