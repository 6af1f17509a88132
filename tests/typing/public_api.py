"""What a user's type checker sees of guikit's public API; .ci/run type-checks this file.

It is never run: mypy checks it (with warn_unused_ignores, so an ignore below that is not
needed, because the mistake it marks went unflagged, is itself an error).
"""

from __future__ import annotations

from typing import assert_type

from guikit import Button, Root, Slider, ToggleSwitch, VBox
from guikit.gui.slider import SliderStyle
from guikit.gui.toggle_switch import ToggleSwitchStyle
from guikit.theme import Theme

box = VBox(spacing=8)
slider = box.pack(Slider(0, 10))  # pack returns the type it was given
assert_type(slider, Slider)
assert_type(slider.value, float)  # an Observable reads as its value's type
assert_type(slider.style(Theme.default()), SliderStyle)  # a widget's own style type
switch = box.pack(ToggleSwitch("Sound"))
assert_type(switch.on, bool)
assert_type(switch.style(Theme.default()), ToggleSwitchStyle)
root = box.root
assert_type(root, Root)
assert_type(Button("Play").root, Root | None)
Button("Play", on_clik=print)  # type: ignore[call-arg]  # a misspelt keyword is flagged
