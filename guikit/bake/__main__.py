"""``python -m guikit.bake``: see `guikit.bake.cli`."""

from __future__ import annotations

import ast
import sys
from pathlib import Path

from guikit.bake import NUMBA_MISSING


def _help_without_numba() -> str:
    """What the baker does (cli.py's own docstring, read without importing numba), and
    the one line saying what to install to bake."""
    source = Path(__file__).with_name("cli.py").read_text(encoding="utf-8")
    about = ast.get_docstring(ast.parse(source)) or "Bake ambient occlusion of an OBJ mesh."
    return f"{about}\n\nThe options are listed once numba is installed. {NUMBA_MISSING}\n"


if __name__ == "__main__":
    if NUMBA_MISSING is not None:
        if {"-h", "--help"} & set(sys.argv[1:]):
            # Asking what the command does needs no numba; only baking does.
            print(_help_without_numba(), end="")
            sys.exit(0)
        print(NUMBA_MISSING, file=sys.stderr)
        sys.exit(1)
    from guikit.bake.cli import main

    sys.exit(main())
