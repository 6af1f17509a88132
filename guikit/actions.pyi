# The module moved to guikit.input.actions; this stub lets type checkers follow the old path.
from guikit.input.actions import *  # noqa: F403
from guikit.input.actions import __all__ as __all__
