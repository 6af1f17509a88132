# The module moved to guikit.input.event_guard; this stub lets type checkers follow the old path.
from guikit.input.event_guard import *  # noqa: F403
from guikit.input.event_guard import __all__ as __all__
