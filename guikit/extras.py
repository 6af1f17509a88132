"""Optional dependencies: which extra brings each, and one clear line when it is missing.

numba (the AO baker) and pygame-ce (the pygame backend) are extras, not
requirements: `pip install "guikit[bake]"`, `pip install "guikit[pygame]"`. A
feature that needs one asks here first, so a missing package gives one line
naming the extra to install rather than a traceback from deep in an import.
"""

from __future__ import annotations

import importlib.util

EXTRAS = {"numba": "bake", "pygame": "pygame", "distributed": "farm"}
"""The import name of each optional dependency, and the guikit extra that installs it."""


class MissingExtraError(ImportError):
    """An optional dependency is not installed; the message says which extra brings it."""


def missing_extra(module: str, feature: str) -> str | None:
    """None when `module` can be imported, else one line saying what to install.

    Finds the module without importing it (numba takes a second to import).

    Args:
        module: an import name from `EXTRAS`, e.g. "numba".
        feature: what needs it, for the message (e.g. "python -m guikit.bake").
    """
    try:
        found = importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):  # blocked, or a half-imported module
        found = False
    if found:
        return None
    return (f"{feature} needs {module}, which is not installed: "
            f"pip install \"guikit[{EXTRAS[module]}]\"")


def require(module: str, feature: str) -> None:
    """Raise MissingExtraError (with `missing_extra`'s line) unless `module` can be imported."""
    message = missing_extra(module, feature)
    if message is not None:
        raise MissingExtraError(message)


__all__ = ["EXTRAS", "MissingExtraError", "missing_extra", "require"]
