# The module moved to guikit.input.repeat; this stub lets type checkers follow the old path.
from guikit.input.repeat import *  # noqa: F403
from guikit.input.repeat import __all__ as __all__
