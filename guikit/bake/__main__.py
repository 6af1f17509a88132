"""``python -m guikit.bake``: see `guikit.bake.cli`."""

from __future__ import annotations

import sys

from guikit.bake import NUMBA_MISSING

if __name__ == "__main__":
    if NUMBA_MISSING is not None:
        print(NUMBA_MISSING, file=sys.stderr)
        sys.exit(1)
    from guikit.bake.cli import main

    sys.exit(main())
