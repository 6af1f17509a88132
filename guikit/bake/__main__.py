"""``python -m guikit.bake``: see `guikit.bake.cli`."""

from __future__ import annotations

import sys

from guikit.bake.cli import main

if __name__ == "__main__":
    sys.exit(main())
