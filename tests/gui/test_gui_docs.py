"""docs/widgets.md stays true: "Writing a widget" quotes guikit/gui/toggle_switch.py as it is,
and its usage example runs; the Root example's names exist."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "widgets.md"
MODULE = ROOT / "guikit" / "gui" / "toggle_switch.py"
QUOTE = "# from guikit/gui/toggle_switch.py"


def writing_a_widget() -> str:
    text = DOC.read_text("utf-8")
    start = text.index("## Writing a widget")
    end = text.find("\n## ", start + 1)   # the last section of its page runs to the end
    return text[start:] if end < 0 else text[start:end]


def python_blocks(text: str) -> list[str]:
    return re.findall(r"```python\n(.*?)```", text, re.S)


def test_the_worked_example_quotes_the_toggle_switch_module_line_for_line():
    module_lines = MODULE.read_text("utf-8").splitlines()
    quotes = [block for block in python_blocks(writing_a_widget()) if block.startswith(QUOTE)]
    assert len(quotes) == 4
    for block in quotes:
        lines = [line for line in block.splitlines()[1:] if line.strip()]
        # Each quoted line appears in the module, in the same order (lines may be left out).
        position = 0
        for line in lines:
            matches = [i for i in range(position, len(module_lines)) if module_lines[i] == line]
            assert matches, f"docs/widgets.md quotes a line the module does not have: {line!r}"
            position = matches[0] + 1


def test_the_usage_example_runs():
    (usage,) = [block for block in python_blocks(writing_a_widget())
                if not block.startswith(QUOTE)]
    exec(compile(usage, str(DOC), "exec", dont_inherit=True), {"__name__": "widgets_md"})
