"""Windowing and event backends. Each module imports its own library (pysdl2 or pygame)."""

import warnings

# pysdl2 announces on import that it found pysdl2-dll's SDL2, which is the
# normal case for guikit and only noise to a player.
warnings.filterwarnings("ignore", message="Using SDL2 binaries from pysdl2-dll")
