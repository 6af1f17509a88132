# The module moved to guikit.input.events; this stub lets type checkers follow the old path.
from guikit.input.events import *  # noqa: F403
from guikit.input.events import TextInput as TextInput  # deprecated: TextTyped
from guikit.input.events import __all__ as __all__
