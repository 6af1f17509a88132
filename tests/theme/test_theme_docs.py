"""docs/themes.md stays true: its Python blocks run and its theme file loads."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from guikit.theme import Theme

DOC = Path(__file__).resolve().parents[2] / "docs" / "themes.md"


def blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", DOC.read_text("utf-8"), re.S)


def test_the_python_examples_run(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(DOC.parent.parent)  # the reload example names a bundled file
    found = blocks("python")
    assert len(found) == 3
    for code in found:
        exec(compile(code, str(DOC), "exec", dont_inherit=True), {"__name__": "themes_md"})


def test_the_sample_theme_file_loads_as_written() -> None:
    (sample,) = blocks("toml")
    theme = Theme.from_toml(sample, file="themes.md")
    assert theme.name == "mine" and theme.button.padding == (18, 10)
    assert theme.title.font.name == "DejaVuSans-Bold.ttf"
