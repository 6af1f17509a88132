"""How long the fuzz tests run: a few seconds by default, far longer with --fuzz-long.

`pytest --fuzz-long` (or GUIKIT_FUZZ_LONG=1) multiplies every fuzz budget by
`LONG_FACTOR`; GUIKIT_FUZZ_SCALE=N multiplies it by N instead. The demo-app fuzz
run has its own event budget: GUIKIT_FUZZ_EVENTS=N sets it outright.
"""

from __future__ import annotations

import os

LONG_FACTOR = 100


def fuzz_scale() -> int:
    """The factor every fuzz budget is multiplied by (1 in the default suite)."""
    scale = os.environ.get("GUIKIT_FUZZ_SCALE")
    if scale:
        return max(1, int(scale))
    return LONG_FACTOR if os.environ.get("GUIKIT_FUZZ_LONG") else 1


def fuzz_examples(default: int) -> int:
    """Hypothesis examples to run for a test whose default-suite budget is `default`."""
    return default * fuzz_scale()


__all__ = ["LONG_FACTOR", "fuzz_examples", "fuzz_scale"]
