"""Callbacks that do not keep the demo's states alive (guikit's own helper, re-exported).

`guikit.gui.weak.weak_callback` wraps a bound method (and arguments) into a callable
that holds its object weakly; a widget also holds a bound method given to it directly
weakly (`Button(on_click=self._on_play)`), so a popped state is freed at once.
"""

from __future__ import annotations

from guikit.gui.weak import weak_callback

__all__ = ["weak_callback"]
