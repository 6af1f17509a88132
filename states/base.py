"""What every screen of the demo shares, on `guikit.states.Screen`.

`DemoScreen` is a Screen designed at 720 pixels high, scaled with the window and
drawn over the demo's gradient, whose labels take their colours from the theme's
[demo] section. `ColumnScreen` is the Title, Menu, Pause, Results and High Scores
screen: a centred column of headings, gaps and button columns, declared once in
`build()`, that `layout_for` sizes for the window and fits into it
(`look.fit_column`). A screen says what it holds; no screen repeats how it is
laid out or drawn.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any, ClassVar

from guikit import Button, Label, Spacer, VBox, i18n
from guikit.i18n import Msg
from guikit.states import Screen

from . import look

MIN_SCALE = look.MIN_SCALE
"""The least the widgets shrink (`look.MIN_SCALE`)."""


class DemoScreen(Screen):
    """A Screen designed at `look.DESIGN_HEIGHT`, in the demo's colours and background.

    `colors` are the theme's [demo] colours; every label marked with `look.role` (as
    `look.heading` marks them) is painted in its colour whenever the screen is laid
    out, so a new theme recolours the screen.

    The player's UI scale and text size (the Accessibility tab's, `look.user_scales`)
    are part of the scale: `scale_for` multiplies the window's factor by the UI scale,
    `text_factor_for` gives the theme's text the text size on top, and `text_px` sizes
    a label's text alike. A change of either lays the screen out again when next drawn.
    """

    design_height: ClassVar[float | None] = look.DESIGN_HEIGHT
    min_scale: ClassVar[float] = MIN_SCALE
    max_scale: ClassVar[float] = look.MAX_SCALE
    min_text_size: ClassVar[int] = look.MIN_TEXT_SIZE


    @property
    def colors(self) -> look.DemoStyle:
        """The demo's colours in the screen's theme."""
        return look.style_of(self.base_theme)

    max_text_size: ClassVar[int] = look.MAX_TEXT_SIZE

    def scale_for(self, size: tuple[int, int]) -> float:
        """The window's factor times the player's UI scale, in steps of 1/40, at least
        `min_scale` (`look.theme_scale`)."""
        return look.theme_scale(size[1])

    def text_factor_for(self, size: tuple[int, int]) -> float:
        """The player's text size, on top of `scale_for`, the theme's body text growing
        only up to `look.LARGE_TEXT` (`look.theme_text_factor`)."""
        return look.theme_text_factor(size[1], self.base_theme.text_size)

    def text_px(self, design_size: float) -> int:
        """A text size designed at 720 pixels high, scaled as the theme's text is (the
        player's text size too, large text only up to `look.LARGE_TEXT`), within
        `look.MIN_TEXT_SIZE`..`look.MAX_TEXT_SIZE`."""
        return look.theme_text(design_size, self.window_size[1])

    def layout_for(self, size: tuple[int, int]) -> None:
        """Paint the marked labels in the theme's colours (subclasses then size things)."""
        self._laid_out_with = self._layout_inputs()
        look.paint(self.colors, self.root)

    def _layout_inputs(self) -> tuple[str, tuple[float, float]]:
        return i18n.current_language(), look.user_scales()

    def draw(self, renderer: Any) -> None:
        """As every Screen; another language since the last layout (its captions are as wide
        as its words) or another UI scale or text size lays the screen out again first, as
        a new theme does."""
        if self._layout_inputs() != getattr(self, "_laid_out_with", None):
            self.relayout()
        super().draw(renderer)

    def draw_background(self, renderer: Any) -> None:
        """The theme's gradient when opaque (nothing otherwise: the states below show)."""
        if self.opaque:
            width, height = renderer.size
            look.draw_background(renderer, width, height, self.colors)

    def needs_redraw(self) -> bool:
        """False: nothing on a demo screen moves by itself unless it says so."""
        return False


class ColumnScreen(DemoScreen):
    """A centred column: headings, gaps and button columns, each with its design size.

    Build it with `add_heading`, `add_gap` and `add_buttons` (in the order they show); the layout
    sizes each for the window (with `look.scaled`, which keeps shrinking below 360
    pixels, where the theme stops at `MIN_SCALE`), then fits the column into the
    window. `offset` moves the column below the centre (design pixels).
    """

    offset: ClassVar[float] = 0.0

    def __init__(self, stack: Any, context: Any) -> None:
        self._text_sizes: list[tuple[Any, float]] = []
        self._gaps: list[tuple[Spacer, float]] = []
        self._button_boxes: list[tuple[VBox, float]] = []
        self.buttons: dict[str, Button] = {}
        super().__init__(stack, context)

    # -- what build() packs -------------------------------------------------------------------

    def add_heading(self, text: str | Msg, size: float, *, color: str = "heading",
                    bold: bool = True, into: VBox | None = None) -> Label:
        """Pack a heading label of `size` design pixels, in the theme's `color`."""
        box = self.root if into is None else into  # an empty box is falsy: no `or`
        label = box.pack(look.heading(self.context, text, color=color, bold=bold))
        return self.sized(label, size)

    def sized(self, widget: Any, text_size: float) -> Any:
        """Give `widget` a text size of `text_size` design pixels at every layout."""
        self._text_sizes.append((widget, text_size))
        return widget

    def add_gap(self, height: float) -> Spacer:
        """Pack an empty gap `height` design pixels high (the first room given up when
        the window is too short)."""
        spacer = self.root.pack(Spacer())
        self._gaps.append((spacer, height))
        return spacer

    def add_buttons(self, entries: Iterable[tuple[str, Callable[[], Any]]], *,
                      spacing: float = 16) -> VBox:
        """Pack a column of equally wide menu buttons, one per (caption, callback); each
        is in `buttons` by the caption given (whatever it shows)."""
        entries = list(entries)
        box = self.root.pack(look.menu_buttons(self.context, entries))
        self._button_boxes.append((box, spacing))
        self.buttons.update(zip((str(text) for text, _ in entries), box.children, strict=True))
        return box

    # -- the layout ---------------------------------------------------------------------------

    def design_px(self, design_pixels: float) -> int:
        """A length designed at 720 pixels high, for this window (`look.scaled`)."""
        return look.scaled(design_pixels, self.window_size[1])

    def layout_for(self, size: tuple[int, int]) -> None:
        """Size every part for the window, then fit the column into it."""
        super().layout_for(size)
        width, height = size
        # As wide as the window less its margins: a portrait window (360 x 640) is far
        # narrower than the 16:9 design, and its title would run off both edges.
        room = max(1, width - 2 * look.edge_margin(height))
        for widget, text_size in self._text_sizes:
            widget.text_size = look.scaled_text(text_size, height)
        look.fit_width([widget for widget, _ in self._text_sizes
                        if isinstance(widget, Label)], room)
        for spacer, gap in self._gaps:
            spacer.size = (0, look.scaled(gap, height))
        for box, spacing in self._button_boxes:
            look.fit_menu_buttons(box, height, room=room)
            box.spacing = look.scaled(spacing, height)
        self.fit_parts(size)
        self.root.anchor_offset = (0, look.scaled(self.offset, height))
        look.fit_column(self.root, size, gaps=[spacer for spacer, _ in self._gaps],
                        boxes=[box for box, _ in self._button_boxes],
                        area=self.column_area(size))

    def column_area(self, size: tuple[int, int]) -> tuple[float, float, float, float] | None:
        """Hook: the room (x, y, width, height) the column fits in; None: the window less
        `look.edge_margin`."""
        return None

    def fit_parts(self, size: tuple[int, int]) -> None:
        """Hook: size what is neither a heading, a gap nor a button column (before the
        column is fitted)."""


__all__ = ["MIN_SCALE", "ColumnScreen", "DemoScreen"]
