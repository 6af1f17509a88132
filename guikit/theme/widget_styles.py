"""The styles of the book's widgets: labels (and titles) and buttons.

They live here, not in guikit.gui, only because `Theme.label` / `Theme.button`
predate per-widget styles; a new widget declares its style in its own module.
"""

from __future__ import annotations

from dataclasses import dataclass

from guikit.text.font import Font
from guikit.theme import fields
from guikit.theme.color import Color
from guikit.theme.skins import ButtonSkins
from guikit.theme.style import Style


@dataclass(frozen=True, eq=False)
class LabelStyle(Style):
    """How labels look: font and colour (labels keep their own text size).

    [title] is a variant for large headings: what it does not give comes from [label].
    """

    section = "label"
    variants = ("title",)

    font: Font = fields.font()
    color: Color = fields.color("@text")


@dataclass(frozen=True, eq=False)
class ButtonStyle(Style):
    """How buttons look: font, text size, padding and per-state skins.

    The skins' shape comes from [button] corner_radius, border_width and glow_size;
    each state's colours from [button.normal], [button.selected], [button.pressed]
    and the optional [button.disabled].
    """

    section = "button"

    font: Font = fields.font()
    text_size: int = fields.text_size()
    padding: tuple[int, int] = fields.padding((16, 8))
    transition: float = fields.number(0.0, 0.0, 5.0)
    """Seconds a change of state (normal, selected, pressed, disabled) takes to fade in;
    0 snaps (guikit.gui.kit.SkinFade)."""
    skins: ButtonSkins = fields.skins(kind=ButtonSkins)
