"""Where the demo's states live: beside demo/ in a checkout, inside the package when installed.

The repository keeps `demo/` and `states/` as top-level folders, so `python -m demo`
runs from a checkout. The wheel installs them as `guikit_demo` and
`guikit_demo.states` instead: generic top-level names in site-packages would clash
with a user's own `states.py` in the working folder. Modules under states/ import
each other relatively, so they work under either name; demo/ reaches them through
`states_module`, which picks the name that matches how demo/ itself was imported.
"""

from __future__ import annotations

import importlib
import importlib.util
from pathlib import Path
from types import ModuleType

_CHECKOUT_STATES = Path(__file__).resolve().parent.parent / "states"


def _package_name() -> str:
    inside = f"{__package__}.states"
    if importlib.util.find_spec(inside) is not None:
        return inside  # installed: guikit_demo.states
    return "states"  # a checkout: the states/ folder beside demo/


STATES_PACKAGE = _package_name()
"""The import name of the demo's states package ("states" in a checkout)."""


def states_module(name: str | None = None) -> ModuleType:
    """The demo's states package, or one of its modules.

    Args:
        name: a module of the package (e.g. "actions"); None for the package itself.

    Raises:
        ImportError: in a checkout, when the name "states" finds some other package
            (a `states.py` earlier on the path) rather than the states/ folder beside demo/.
    """
    package = importlib.import_module(STATES_PACKAGE)
    if STATES_PACKAGE == "states" and _CHECKOUT_STATES.is_dir():
        found = Path(getattr(package, "__file__", None) or "?").resolve().parent
        if found != _CHECKOUT_STATES:
            raise ImportError(f"the demo needs its states package at {_CHECKOUT_STATES}, "
                              f"but 'states' was found at {found}")
    return package if name is None else importlib.import_module(f"{STATES_PACKAGE}.{name}")


__all__ = ["STATES_PACKAGE", "states_module"]
