"""Skins: how one state of a widget looks (a 9-slice image and a text colour), per state name.

Skins are keyed by state *names* ("normal", "selected", "pressed", "disabled", or
whatever a widget calls its states): the theme knows no widget's state enum, the
widget maps its state to a name when it draws.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

from guikit.resources import Picture
from guikit.theme.color import WHITE, Color, fade

if TYPE_CHECKING:
    from guikit.render.base import Renderer

DISABLED = "disabled"
"""The state name a widget that is not enabled draws with."""


@dataclass(frozen=True, eq=False)
class Skin:
    """How one state of a widget looks: a 9-slice image, and the text colour on it.

    Attributes:
        image: the picture, stretched with its corners kept.
        margins: (left, top, right, bottom) pixels of the image that do not stretch.
        text_color: colour of the caption drawn on it.
        outset: pixels the image reaches beyond the widget on every side (a glow).
        tint: multiplies the image's colours.
    """

    image: Picture
    margins: tuple[int, int, int, int]
    text_color: Color = WHITE
    outset: int = 0
    tint: Color = WHITE

    def draw(self, renderer: Renderer, rect: tuple[float, float, float, float]) -> None:
        """Draw the skin stretched over `rect` (x, y, width, height)."""
        x, y, width, height = rect
        out = self.outset
        renderer.nine_slice(self.image, (x - out, y - out, width + 2 * out, height + 2 * out),
                            self.margins, tint=self.tint)

    def dimmed(self) -> Skin:
        """This skin greyed out, for a disabled widget whose theme gives no disabled skin."""
        return Skin(self.image, self.margins, fade(self.text_color, 0.45), self.outset,
                    (0.55, 0.55, 0.55, 0.8))


class Skins(Mapping[str, Skin]):
    """A widget's skins by state name; the first state is the one others fall back to.

    Args:
        skins: state name -> skin; must hold at least one skin.
    """

    __slots__ = ("_base", "_dimmed", "_skins")

    def __init__(self, skins: Mapping[str, Skin]) -> None:
        if not skins:
            raise ValueError("Skins needs at least one skin")
        self._skins = dict(skins)
        self._base = next(iter(self._skins.values()))
        self._dimmed: Skin | None = None

    def __getitem__(self, state: str) -> Skin:
        return self._skins[state]

    def __iter__(self) -> Iterator[str]:
        return iter(self._skins)

    def __len__(self) -> int:
        return len(self._skins)

    def for_state(self, state: str, *, enabled: bool = True) -> Skin:
        """The skin for a state name; a missing state falls back to the first one.

        A widget that is not enabled gets the "disabled" skin, or the first skin dimmed.
        """
        if not enabled:
            disabled = self._skins.get(DISABLED)
            if disabled is None:
                if self._dimmed is None:
                    self._dimmed = self._base.dimmed()
                disabled = self._dimmed
            return disabled
        return self._skins.get(state, self._base)

    @classmethod
    def from_states(cls, skins: Mapping[str, Skin]) -> Skins:
        """Skins read from a theme, state name -> skin (subclasses pick their states)."""
        return cls(skins)

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {', '.join(self._skins)}>"


class ButtonSkins(Skins):
    """A button's skins: normal, selected, pressed and an optional disabled one."""

    __slots__ = ()

    def __init__(self, normal: Skin, selected: Skin, pressed: Skin,
                 disabled: Skin | None = None) -> None:
        states = {"normal": normal, "selected": selected, "pressed": pressed}
        if disabled is not None:
            states[DISABLED] = disabled
        super().__init__(states)

    @property
    def normal(self) -> Skin:
        """The skin of an idle button."""
        return self["normal"]

    @property
    def selected(self) -> Skin:
        """The skin of the selected (focused or hovered) button."""
        return self["selected"]

    @property
    def pressed(self) -> Skin:
        """The skin of a pressed (or latched toggle) button."""
        return self["pressed"]

    @property
    def disabled(self) -> Skin | None:
        """The theme's disabled skin, or None (a dimmed normal skin is drawn then)."""
        return self.get(DISABLED)

    @classmethod
    def from_states(cls, skins: Mapping[str, Skin]) -> ButtonSkins:
        """Skins read from a theme: normal, selected and pressed, disabled optional."""
        return cls(skins["normal"], skins["selected"], skins["pressed"], skins.get(DISABLED))

    @classmethod
    def from_images(
        cls,
        normal: Picture,
        selected: Picture,
        pressed: Picture,
        margins: int | tuple[int, int, int, int],
        *,
        text_color: Color = WHITE,
    ) -> ButtonSkins:
        """Skins from three pictures (the book's normal / selected / pressed textures)."""
        left, top, right, bottom = (margins,) * 4 if isinstance(margins, int) else margins
        edges = (left, top, right, bottom)
        return cls(*(Skin(image, edges, text_color) for image in (normal, selected, pressed)))
