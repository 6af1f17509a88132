"""Tabs: a bar of titled tabs over the page of the selected one.

Each tab wears its state's skin ([tabs.normal], .selected under the pointer, .pressed
while the mouse holds it, .active for the tab shown, .focused for the tab shown while
the bar has the focus), and eases from one to the next over the style's `transition`
seconds as the other widgets do (guikit.gui.kit.fade, one fade per tab).

Q/E (the UI actions PREVIOUS_TAB / NEXT_TAB, the controller's shoulder buttons) switch
tabs from anywhere inside, wrapping round; a click on a tab switches to it, and so do
Left/Right while the bar has the focus. Down moves the focus from the bar into the
page, Up from the page's top widget back to the bar (the Tabs is a VBox: the core's
geometric moves do it). Only the selected page is packed, so the others are neither
drawn nor reachable; they are still the Tabs' (`Component.holder`): measured in its
theme, and a change of their size reaches it, so it stays as large as its largest page.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

from guikit.gui.component import Component
from guikit.gui.container import Container
from guikit.gui.kit import (
    action_of,
    checked_index,
    enabled_in_tree,
    fit_text_size,
    state_look,
)
from guikit.gui.layout import Insets, VBox
from guikit.gui.weak import CallbackSlot
from guikit.i18n import live
from guikit.i18n.message import Msg
from guikit.input.actions import UIAction, is_press
from guikit.input.events import (
    ControllerButtonPressed,
    ControllerButtonReleased,
    KeyPressed,
    KeyReleased,
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.text.font import Font
from guikit.theme import Color, Skin, Skins, Style, fields

if TYPE_CHECKING:
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.theme import Theme

_KEYS = (KeyPressed, KeyReleased, ControllerButtonPressed, ControllerButtonReleased)
_SWITCH = {UIAction.NEXT_TAB: 1, UIAction.PREVIOUS_TAB: -1}


TAB_STATES = ("normal", "selected", "pressed", "active", "focused")
"""A tab's skin states: not shown, under the pointer, held by the mouse, shown, shown
while the bar has the focus (an optional "disabled" skin is read too)."""

_SHOWN = frozenset(("pressed", "active", "focused"))
"""The states of the tab whose page is shown (it stands lit on the line)."""

_TAB_LOOKS = {"normal": ("@field", "@text/0.7"), "selected": ("@line", "@text/0.7"),
              "pressed": ("@accent/0.6", "@accent_text"),
              "active": ("@field_border", "@text_bright"),
              "focused": ("@accent", "@accent_text"), "disabled": ("@field", "@text_disabled")}
# A state's (fill, text) where the theme gives no [tabs.<state>] table: from the palette,
# so that any theme tells the tab shown from the others.


class TabSkins(Skins):
    """A tab bar's skins by state (TAB_STATES). Disabled, every tab wears the "disabled"
    skin (or the normal one dimmed) except the one shown: its active face with the
    disabled text colour, so that a disabled bar still says which page is up."""

    __slots__ = ("_shown_disabled",)

    def __init__(self, skins: Any) -> None:
        super().__init__(skins)
        self._shown_disabled: Skin | None = None

    def for_state(self, state: str, *, enabled: bool = True) -> Skin:
        """The skin of a tab in `state` (see the class docstring for a disabled one)."""
        if enabled or state not in _SHOWN:
            return super().for_state(state, enabled=enabled)
        if self._shown_disabled is None:
            active, disabled = super().for_state("active"), super().for_state(state, enabled=False)
            self._shown_disabled = Skin(active.image, active.margins, disabled.text_color,
                                        active.outset, active.tint)
        return self._shown_disabled


@dataclass(frozen=True, eq=False)
class TabsStyle(Style):
    """How tabs look: a row of rounded tabs on a line, each in its state's skin.

    The skins ([tabs.normal], [tabs.selected] under the pointer, [tabs.pressed] while the
    mouse holds it, [tabs.active] the tab shown, [tabs.focused] the tab shown while the
    bar has the focus, optional [tabs.disabled]) are boxes of `corner_radius` (with the
    section's `border_width` and `glow_size`) whose lower corners the line hides; the
    tab shown stands lit on the line. A state the theme does not give takes its colours
    from the palette. A change of state eases over `transition` seconds.
    """

    section = "tabs"
    moved: ClassVar[Mapping[str, str]] = {
        "fill": "give it as [tabs.normal] fill",
        "text": "give it as [tabs.normal] text",
        "hover_fill": "the tab under the pointer is [tabs.selected]: give its fill there",
        "selected_fill": "the tab shown is [tabs.active]: give its fill there",
        "selected_text": "the tab shown is [tabs.active]: give its text there",
        "focus_fill": "the tab shown while the bar has the focus is [tabs.focused]: give its "
                      "fill there",
        "focus_text": "the tab shown while the bar has the focus is [tabs.focused]: give its "
                      "text there",
        "disabled_text": "give it as [tabs.disabled] text",
    }
    """The flat keys of guikit 0.1's tabs, which now wear a skin per state."""

    font: Font = fields.font("default-bold")
    text_size: int = fields.text_size(18)
    min_text_size: int = fields.text_size(10)
    """The smallest the titles are drawn when the widest is wider than the bar's
    `max_size` (a portrait window, a long language at a large text size): all of them
    alike, a step smaller at a time (`guikit.gui.kit.fit_text_size`)."""
    tab_padding: tuple[int, int] = fields.padding((18, 9))
    tab_spacing: int = fields.pixels(4, 0, 256)
    corner_radius: int = fields.pixels(6, 0, 64)
    page_gap: int = fields.pixels(14, 0, 256)
    line: Color = fields.color("@field_border")
    line_width: int = fields.pixels(2, 0, 16)
    skins: TabSkins = fields.skins(TAB_STATES, kind=TabSkins, defaults=_TAB_LOOKS)
    transition: float = fields.number(0.0, 0.0, 5.0)
    """Seconds a change of a tab's state takes to fade in; 0 snaps (guikit.gui.kit.fade)."""


def _pages(value: Any) -> list[tuple[str | Msg, Component]]:
    if isinstance(value, str | bytes) or not isinstance(value, Sequence):
        raise TypeError(f"pages must be a sequence of (title, Component) pairs, got {value!r}")
    pages = []
    for entry in value:
        if not (isinstance(entry, tuple | list) and len(entry) == 2):
            raise TypeError(f"each page must be a (title, Component) pair, got {entry!r}")
        title, page = entry
        if not isinstance(title, str | Msg):
            raise TypeError(f"a tab title must be a string (or a Msg), got {title!r}")
        if not isinstance(page, Component):
            raise TypeError(f"page {title!r} must be a Component, got {page!r}")
        if page.parent is not None:
            raise ValueError(f"page {title!r} ({page!r}) is packed into {page.parent!r} "
                             "already")
        pages.append((title, page))
    if not pages:
        raise ValueError("pages must not be empty")
    if len({id(page) for _, page in pages}) != len(pages):
        raise ValueError("a page can be in the tabs only once")
    return pages


class _TabBar(Component):
    """The row of tabs: focusable; a click or Left/Right (while focused) switches."""

    def __init__(self, tabs: Tabs) -> None:
        super().__init__()
        self._tabs_ref = weakref.ref(tabs)  # weak: the Tabs holds the bar
        self._hover: int | None = None
        self._pressed: int | None = None  # the tab a left press went down on, till release
        self._pad_x = 0.0  # the side padding the last run of tabs took (see _squeeze)
        self._text_size = 0  # the titles' size in the last run of tabs (see _fitted_size)

    @property
    def is_selectable(self) -> bool:
        return True

    @property
    def _tabs(self) -> Tabs:
        tabs = self._tabs_ref()
        if tabs is None:
            raise ReferenceError("the Tabs of this bar is gone")
        return tabs

    def _style(self, theme: Theme) -> TabsStyle:
        return theme.style(TabsStyle, self._tabs.style_section)

    def _squeeze(self, style: TabsStyle, text_widths: list[float]) -> tuple[float, float]:
        """The tabs' side padding and spacing: the style's, or less when the bar's
        `max_size` width cannot hold them (a narrow window, a long language); the padding
        keeps 2 pixels, so the titles never touch. Where even that is too wide, the
        style's, and the tabs run on in a second row (`_run_of_tabs`)."""
        pad_x, spacing = float(style.tab_padding[0]), float(style.tab_spacing)
        count = len(text_widths)
        room = self._max_size[0] - sum(text_widths)
        slack = 2 * pad_x * count + spacing * max(0, count - 1)
        if room >= slack or slack <= 0 or room < 4 * min(pad_x, 2.0) * count:
            return pad_x, spacing  # room enough, or too little even squeezed: rows then
        share = max(0.0, room) / slack
        return max(min(pad_x, 2.0), math.floor(pad_x * share)), math.floor(spacing * share)

    def _fitted_size(self, style: TabsStyle) -> int:
        """The titles' text size: the style's, or smaller (down to `min_text_size`) when
        the widest title with its padding is wider than the bar's `max_size`: rows
        of tabs hold the others, but a tab wider than the bar alone ran off it."""
        titles = self._tabs.titles
        if not titles:
            return style.text_size

        def measure(text: str, size: int) -> float:
            return float(style.font.measure(text, size)[0])

        widest = max(titles, key=lambda title: measure(title, style.text_size))
        # A tab alone on its row keeps the style's padding (`_squeeze` gives rows that).
        room = self._max_size[0] - 2 * float(style.tab_padding[0])
        return fit_text_size(measure, widest, style.text_size, style.min_text_size, room)[0]

    def _run_of_tabs(self, theme: Theme) -> list[tuple[float, float, float, float]]:
        """Each tab's rectangle from the bar's left end."""
        style = self._style(theme)
        pad_y = style.tab_padding[1]
        text_size = self._text_size = self._fitted_size(style)
        height = style.font.metrics(text_size).box_height + 2 * pad_y
        text_widths = [float(style.font.measure(title, text_size)[0])
                       for title in self._tabs.titles]
        pad_x, spacing = self._squeeze(style, text_widths)
        self._pad_x = pad_x
        rects, x, y = [], 0.0, 0.0
        for text_width in text_widths:
            width = text_width + 2 * pad_x
            if x > 0 and x + width > self._max_size[0]:
                # Squeezed and still too wide: the tabs go on in another row above the
                # line, rather than past the bar's end.
                x, y = 0.0, y + height + spacing
            rects.append((x, y, float(width), float(height)))
            x += width + spacing
        return rects

    def tab_rects(self, theme: Theme) -> list[tuple[float, float, float, float]]:
        """Each tab's rectangle, relative to the bar: from the left, or from the right in a
        right-to-left layout."""
        rects = self._run_of_tabs(theme)
        if self.is_layout_rtl:
            width = max(self._size[0], *(x + w for x, _y, w, _h in rects))
            rects = [(width - x - w, y, w, h) for x, y, w, h in rects]
        return rects

    def measure(self, theme: Theme) -> tuple[float, float]:
        style = self._style(theme)
        rects = self._run_of_tabs(theme)
        last = rects[-1]
        return max(x + w for x, _y, w, _h in rects), last[1] + last[3] + style.line_width

    def tab_at(self, x: float, y: float) -> int | None:
        """The tab under window pixel (x, y), or None."""
        left, top = self.absolute_position
        for index, (tx, ty, tw, th) in enumerate(self.tab_rects(self.layout_theme)):
            if left + tx <= x < left + tx + tw and top + ty <= y < top + ty + th:
                return index
        return None

    def handle_event(self, event: Event) -> bool:
        if not enabled_in_tree(self):
            return False
        if isinstance(event, _KEYS):
            action = action_of(self, event)
            step = None if action is None else {UIAction.LEFT: -1, UIAction.RIGHT: 1}.get(action)
            if step is not None and self.is_layout_rtl:
                step = -step  # the tabs run from the right: Left goes to the next one
            if step is None:
                return False
            if is_press(event):
                self._tabs._switch(step, wrap=False)
            return True
        if isinstance(event, MouseMoved):
            hover = self.tab_at(event.x, event.y)
            if hover != self._hover:
                self._hover = hover
                self.invalidate()
            return False
        if isinstance(event, MouseButtonPressed) and event.button == MouseButton.LEFT:
            index = self.tab_at(event.x, event.y)
            if index is not None:
                self._set_pressed(index)
                self._tabs.selected_index = index
            return index is not None
        if isinstance(event, MouseButtonReleased):
            if event.button == MouseButton.LEFT:
                self._set_pressed(None)
            return True
        return False

    def _set_pressed(self, index: int | None) -> None:
        if index != self._pressed:
            self._pressed = index
            self.invalidate()

    def _set_hovered(self, value: bool) -> None:
        if not value:
            self._hover = None
        super()._set_hovered(value)

    def on_removed(self) -> None:
        """A press on a tab ends with the tree (its release will not come here)."""
        self._pressed = None
        super().on_removed()

    def _tab_state(self, index: int, shown: int, enabled: bool) -> str:
        """The skin state tab `index` shows (see TAB_STATES)."""
        if index == shown:
            if index == self._pressed and enabled:
                return "pressed"
            return "focused" if self._is_selected and enabled else "active"
        return "selected" if index == self._hover and enabled else "normal"

    def draw(self, renderer: Renderer) -> None:
        style = self._style(renderer.theme)
        x, y = self._position
        width, height = self._size
        enabled = enabled_in_tree(self)
        shown = self._tabs.selected_index
        rects = self.tab_rects(renderer.theme)
        radius, pad_y = style.corner_radius, style.tab_padding[1]
        looks = []
        for index, (tx, ty, tw, th) in enumerate(rects):
            # Each tab fades on its own (part=index): a hover repaints that tab only.
            look = state_look(self, style, self._tab_state(index, shown, enabled), enabled,
                              part=index)
            looks.append(look)
            skin = look.skin(style.skins)
            # Taller by the radius: the line below hides the box's lower rounded corners.
            skin.draw(renderer, (x + tx, y + ty, tw, th + radius))
            renderer.text(self._tabs.titles[index],
                          (round(x + tx + self._pad_x), round(y + ty + pad_y)),
                          font=style.font, size=self._text_size, color=skin.text_color)
        if not style.line_width:
            return
        line_y = y + height - style.line_width
        renderer.fill_rect((x, line_y, width, style.line_width), style.line)
        bottom_row = rects[-1][1]
        for look, (tx, ty, tw, th) in zip(looks, rects, strict=True):
            # The tab shown stands lit on the line (a tab of an upper row does not stand
            # on it): its skin shows through there, fading in and out with its look.
            previous = look.previous[0] if look.previous is not None else None
            if ty != bottom_row or (look.state not in _SHOWN and previous not in _SHOWN):
                continue
            segment = (x + tx, line_y, tw, style.line_width)
            for state, state_enabled in look.passes(renderer):
                if state in _SHOWN:
                    # The box again, clipped to the segment; taller, so that its lower
                    # corners round off below the line, not in it.
                    renderer.push_clip(segment)
                    style.skins.for_state(state, enabled=state_enabled).draw(
                        renderer, (x + tx, y + ty, tw, th + 2 * radius + style.line_width))
                    renderer.pop_clip()
                else:
                    renderer.fill_rect(segment, style.line)


class Tabs(VBox):
    """A tab bar and the page of the selected tab.

    Args:
        pages: (title, Component) pairs; at least one; each page unpacked.
        selected_index: the tab shown first.
        on_change: called with the new selected index after every switch (held weakly
            when a bound method).
        **options: as for VBox (size, anchor, padding, ...).

    Raises:
        TypeError: when pages is not a sequence of (str, Component) pairs.
        ValueError: when it is empty, a page is packed elsewhere, or the index is out of
            range.
    """

    family = "overlay"
    style_section = "tabs"
    on_change = CallbackSlot()


    def style(self, theme: Theme) -> TabsStyle:
        """This tabs's style in `theme` (its `style_section`)."""
        return theme.style_for(self, TabsStyle)

    def __init__(self, pages: Sequence[tuple[str, Component]], *, selected_index: int = 0,
                 on_change: Callable[[int], object] | None = None, **options: Any) -> None:
        self._page_list = _pages(pages)
        index = checked_index(selected_index, len(self._page_list), "selected_index")
        options.setdefault("align", "stretch")
        super().__init__(**options)
        self._selected = index
        self._bar = self.pack(_TabBar(self), align="stretch")  # its line spans the Tabs
        self.titles = tuple(title for title, _ in self._page_list)
        self.pack(self._page_list[index][1], expand=1)
        for _, page in self._page_list:
            # The Tabs is as tall as its tallest page, shown or not: a page not packed
            # still tells the Tabs when its size changes.
            page._set_holder(self)
        self.on_change = on_change

    @classmethod
    def example(cls) -> Tabs:
        """Typical tabs: two pages of a label each."""
        from guikit.gui.label import Label

        return cls([("Video", Label("Resolution")), ("Audio", Label("Volume"))])

    @property
    def titles(self) -> tuple[str, ...]:
        """The tab titles as shown, left to right; set one per tab (a str or a Msg)."""
        return self._titles

    @titles.setter
    def titles(self, value: Sequence[str | Msg]) -> None:
        given = tuple(value)
        if len(given) != len(self._page_list) or not all(
                isinstance(title, str | Msg) for title in given):
            raise TypeError(f"titles must be {len(self._page_list)} strings (or Msg), one "
                            f"per tab, got {given!r}")
        shown = tuple(str(title) for title in live.localize(self, "titles", given))
        if shown != self.__dict__.get("_titles"):
            self._titles = shown
            self._bar.invalidate_layout()
            self._bar.invalidate()

    @property
    def pages(self) -> tuple[Component, ...]:
        """Every page, in tab order (only the selected one is packed)."""
        return tuple(page for _, page in self._page_list)

    @property
    def bar(self) -> Component:
        """The tab bar (a focusable widget)."""
        return self._bar

    @property
    def page(self) -> Component:
        """The page shown now."""
        return self._page_list[self._selected][1]

    @property
    def selected_index(self) -> int:
        """The selected tab; setting it shows that page (ValueError out of range)."""
        return self._selected

    @selected_index.setter
    def selected_index(self, value: int) -> None:
        index = checked_index(value, len(self._page_list), "selected_index")
        if index == self._selected:
            return
        old = self.page
        focus_inside = self._holds_focus()
        self._selected = index
        super().remove(old)
        self.pack(self.page, expand=1)
        if focus_inside:
            self._bar.grab_focus()
        self._bar.invalidate()
        callback = self.on_change
        if callback is not None:
            callback(index)

    def remove(self, component: Component) -> None:
        """Take out a child other than the bar and the page shown (those are the Tabs' own).

        Raises:
            ValueError: for the tab bar or the page shown: removing either left the
                Tabs switching to and from a page it no longer held. Switch tabs with
                `selected_index`; build a new Tabs for other pages.
        """
        if component is self._bar:
            raise ValueError(f"the tab bar of {self!r} cannot be removed: it belongs to the "
                             "Tabs")
        if component is self.page:
            raise ValueError(f"{component!r} is the page of tab {self.titles[self._selected]!r}"
                             f" of {self!r}; a Tabs keeps its pages (switch tabs with "
                             "selected_index, or build a new Tabs)")
        super().remove(component)

    def _holds_focus(self) -> bool:
        root = self.root
        node = root.focused
        while node is not None:
            if node is self:
                return True
            node = node.parent
        return False

    def _switch(self, step: int, *, wrap: bool) -> None:
        count = len(self._page_list)
        index = self._selected + step
        if wrap:
            index %= count
        self.selected_index = max(0, min(count - 1, index))

    def on_event(self, event: Event) -> bool:
        """Q/E and the shoulder buttons switch tabs (on the press, wrapping round)."""
        if isinstance(event, _KEYS) and self._enabled and self._visible:
            action = action_of(self, event)
            step = None if action is None else _SWITCH.get(action)
            if step is not None:
                if is_press(event):
                    self._switch(step, wrap=True)
                return True
        return super().on_event(event)

    def _forget_measurements(self) -> None:
        """The theme changed: the pages not shown are measured in it too."""
        super()._forget_measurements()
        for page in self.pages:
            if page.parent is None:
                if isinstance(page, Container):
                    page.remeasure()
                else:
                    page._forget_measurements()

    def content_insets(self, theme: Theme) -> Insets:
        """The box's padding (the gap under the bar is spacing)."""
        # Read while measuring: the theme's gap, stored without a re-layout notice.
        self.__dict__["_spacing"] = float(theme.style(TabsStyle, self.style_section).page_gap)
        return super().content_insets(theme)

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The bar, and the largest page, so switching tabs never resizes the Tabs."""
        left, top, right, bottom = self.content_insets(theme)
        bar_w, bar_h = self._bar.preferred_size
        sizes = [page.preferred_size for page in self.pages]
        width = max([bar_w, *(w for w, _ in sizes)])
        height = bar_h + self._spacing + max(h for _, h in sizes)
        return width + left + right, height + top + bottom

    def __repr__(self) -> str:
        return f"<Tabs {list(self.titles)!r} showing {self.titles[self._selected]!r}>"


__all__ = ["TAB_STATES", "TabSkins", "Tabs", "TabsStyle"]
