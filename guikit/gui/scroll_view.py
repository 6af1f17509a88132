"""ScrollView: a window of fixed size onto content that may be taller, scrolled vertically.

How it scrolls: the content is one child placed at (0, -offset), so hit testing,
`absolute_position` and directional navigation all see where each widget really
is, also those scrolled out of view (moving down from the last visible button
still finds the next one). Drawing stays retained: a scroll moves the content, so
the content's recorded drawing is replayed at the new offset and clipped to the
view; not one widget inside is drawn again.

Focus: whenever the focus lands on a widget inside (a key, a click, Tab, a
`grab_focus`), the view scrolls just enough to show it whole. When the content
has nothing focusable, the view itself takes the focus (through a child of its
own that draws nothing), so the keyboard and gamepad can still scroll it.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui import focus, navigation
from guikit.gui.component import Component
from guikit.gui.container import ComponentT, Container, _can_take_focus
from guikit.gui.scrollbar import (
    ThumbDrag,
    bar_style,
    draw_bar,
    reserved_width,
    thumb_rect,
    track_rect,
)
from guikit.gui.weak import CallbackSlot
from guikit.input.actions import UIAction, is_press
from guikit.input.events import (
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
)
from guikit.theme import Color, Style, fields

if TYPE_CHECKING:
    from guikit.input.events import Event
    from guikit.render.base import Rect, Renderer
    from guikit.theme import Theme


@dataclass(frozen=True, eq=False)
class ScrollViewStyle(Style):
    """How scroll views look and how far one input scrolls.

    Attributes:
        background: fill behind the content, or None for none.
        border: the frame's colour, or None for none.
        focus_border: the frame's colour while the view itself has the focus.
        border_width: the frame's thickness in pixels.
        disabled_overlay: laid over the content of a disabled view, or None.
        line_step: pixels an arrow key scrolls (content with nothing focusable).
        wheel_step: pixels one notch of the wheel scrolls.
    """

    section = "scroll_view"

    background: Color | None = fields.color(None)
    border: Color | None = fields.color("@line")
    focus_border: Color = fields.color("@accent")
    border_width: int = fields.pixels(1, 0, 16)
    disabled_overlay: Color | None = fields.color("@background/0.6")
    line_step: int = fields.pixels(40, 1, 1000)
    wheel_step: int = fields.pixels(48, 1, 1000)


class _ViewFocus(Component):
    """The view's own focus target, selectable only while the content has nothing to focus."""

    def __init__(self) -> None:
        super().__init__()

    @property
    def is_selectable(self) -> bool:
        """True while the scroll view's content holds no focusable widget."""
        view = self.parent
        return isinstance(view, ScrollView) and not _can_take_focus(view.content)

    def draw(self, renderer: Renderer) -> None:
        """Nothing: the view draws its own focus look."""


class ScrollView(Container):
    """Shows `content` through a `size` window, with a scroll bar when it is taller.

    Input: the wheel over it, dragging the thumb or clicking the track, PageUp /
    PageDown / Home / End (UI actions, so rebindable), and Up / Down while the
    content has nothing focusable. With focusable content those keys move the focus
    (a page, or to the first / last widget) and the view follows it.

    Args:
        content: the component to scroll (often a VBox); it gets at least the view's
            width less the scroll bar, and at least the view's height.
        size: the view's (width, height) in pixels.
        position: (x, y) relative to the parent.
        on_scroll: called with the new offset whenever it changes (held weakly when a
            bound method).
        **options: as for Container (keys, actions, theme, visible, enabled).

    Raises:
        TypeError: when content is not a Component or size is not a pair of numbers.
        ValueError: when content is already packed elsewhere or size is negative.
    """

    family = "scroll"
    style_section = "scroll_view"
    sequential_navigation = False
    on_scroll = CallbackSlot()
    _clips_content = True
    """What lies outside the view is not seen: a long text inside draws only near the view."""


    def style(self, theme: Theme) -> ScrollViewStyle:
        """This view's style in `theme` (its `style_section`)."""
        return theme.style_for(self, ScrollViewStyle)

    def __init__(self, content: Component, *, size: tuple[float, float],
                 position: tuple[float, float] = (0.0, 0.0),
                 on_scroll: Callable[[float], object] | None = None,
                 **options: Any) -> None:
        if not isinstance(content, Component):
            raise TypeError(f"ScrollView content must be a Component, got {content!r}")
        if size is None:
            raise TypeError("ScrollView needs a size=(width, height)")
        super().__init__(position=position, size=size, **options)
        self._offset = 0.0
        self.on_scroll = on_scroll
        self._drag = ThumbDrag()
        self._thumb_hovered = False
        self._reveal: weakref.ref[Component] | None = None
        self._content = content
        self._scroll_watchers: weakref.WeakSet[Component] = weakref.WeakSet()
        self._view_focus = _ViewFocus()
        super().pack(self._view_focus)
        super().pack(content)

    # -- the content ----------------------------------------------------------------------

    @classmethod
    def example(cls) -> ScrollView:
        """A typical scroll view: a column of 20 labels through a 240 x 160 window."""
        from guikit.gui.label import Label
        from guikit.gui.layout import VBox

        column = VBox(spacing=6)
        for index in range(20):
            column.pack(Label(f"Line {index}"))
        return cls(column, size=(240, 160))
    @property
    def content(self) -> Component:
        """The scrolled component; setting another replaces it (scrolled to the top).

        The view's children are its own focus target (drawing nothing) and the content.
        """
        return self._content

    @content.setter
    def content(self, value: Component) -> None:
        if not isinstance(value, Component):
            raise TypeError(f"ScrollView content must be a Component, got {value!r}")
        if value is self._content:
            return
        if value.parent is not None:
            raise ValueError(f"{value!r} is already packed into {value.parent!r}")
        super().remove(self._content)
        self._content = value
        self._offset = 0.0
        super().pack(value)

    def pack(self, component: ComponentT) -> ComponentT:
        """A ScrollView holds exactly its content: pack into the content instead.

        Raises:
            TypeError: always.
        """
        raise TypeError("a ScrollView scrolls one content component; pack into its content")

    def remove(self, component: Component) -> None:
        """A ScrollView keeps its content: set `content` to replace it.

        Raises:
            TypeError: always.
        """
        raise TypeError("a ScrollView keeps its content; set view.content to replace it")

    # -- offset ---------------------------------------------------------------------------

    @property
    def scroll_offset(self) -> float:
        """How many pixels of the content are scrolled off the top (pending layout run)."""
        self.layout()
        return self._offset

    @scroll_offset.setter
    def scroll_offset(self, value: float) -> None:
        number = float(value)
        if not math.isfinite(number):
            raise ValueError(f"scroll_offset must be a finite number, got {value!r}")
        self.layout()
        self._set_offset(number)

    @property
    def max_scroll(self) -> float:
        """The largest offset: the content's height less the view's (0 when it fits)."""
        self.layout()
        return self._max_offset()

    def scroll_by(self, pixels: float) -> bool:
        """Scroll down by `pixels` (up when negative); True when the offset changed."""
        return self._set_offset(self._offset + float(pixels))

    def scroll_into_view(self, widget: Component) -> None:
        """Scroll just enough that `widget` (inside the content) is wholly visible.

        A widget taller than the view shows its top.
        """
        self.layout()
        self._show(widget)

    def _add_scroll_watcher(self, widget: Component) -> None:
        """Call `widget._view_scrolled()` whenever the view scrolls (held weakly): a long
        text inside draws only what is near the view, and redraws when that runs out."""
        self._scroll_watchers.add(widget)

    def _max_offset(self) -> float:
        return max(0.0, self._content._size[1] - self._size[1])

    def _set_offset(self, value: float) -> bool:
        clamped = min(max(0.0, value), self._max_offset())
        if clamped == self._offset:
            return False
        self._offset = clamped
        self._place_content()
        self.invalidate()
        for watcher in list(self._scroll_watchers):
            watcher._view_scrolled()  # type: ignore[attr-defined]
        callback = self.on_scroll
        if callback is not None:
            callback(clamped)
        return True

    def _place_content(self) -> None:
        content = self._content
        content._apply_rect(0.0, -self._offset, *content._size)

    def _show(self, widget: Component) -> None:
        content = self._content
        node: Component | None = widget
        while node is not None and node is not content:
            node = node.parent
        if node is None:
            return
        top = widget.absolute_position[1] - content.absolute_position[1]
        bottom = top + widget._size[1]
        height = self._size[1]
        offset = self._offset
        if bottom - top > height or top < offset:
            offset = top
        elif bottom > offset + height:
            offset = bottom - height
        self._set_offset(offset)

    # -- layout ---------------------------------------------------------------------------

    def arrange(self) -> None:
        """The content at its preferred size, at least the view's (less the bar's width)."""
        width, height = self._size
        self._view_focus._apply_rect(0.0, 0.0, width, height)
        content = self._content
        if not content._visible:
            return
        content_width, content_height = content.preferred_size
        if content_height > height:
            width = max(0.0, width - reserved_width(bar_style(self.layout_theme)))
        size = (max(content_width, width), max(content_height, height))
        content._apply_rect(0.0, -self._offset, *size)
        if isinstance(content, Container):
            content._layout_pass()
        self._offset = min(self._offset, self._max_offset())
        self._place_content()
        pending = self._reveal() if self._reveal is not None else None
        self._reveal = None
        if pending is not None:
            self._show(pending)

    def _descendant_focused(self, widget: Component) -> None:
        if widget is self._view_focus:
            return
        top = self.top
        if isinstance(top, Container) and not top.layout_pending:
            self._show(widget)
            return
        # Positions are stale until the pending layout runs: reveal it then.
        self._reveal = weakref.ref(widget)
        self._layout_dirty = True
        self._mark_ancestors()

    # -- hit testing ----------------------------------------------------------------------

    def _hit_local(self, x: float, y: float) -> Component | None:
        width, height = self._size
        if not (0.0 <= x < width and 0.0 <= y < height):
            return None  # what is scrolled out of view cannot be hit
        if self._in_bar(x):
            return None  # the view itself: its bar
        return super()._hit_local(x, y)

    def _in_bar(self, x: float) -> bool:
        if self._max_offset() <= 0:
            return False
        track = track_rect(self._size, bar_style(self.layout_theme))
        return x >= track[0] - bar_style(self.layout_theme).margin

    def _bar_geometry(self) -> tuple[Rect, Rect | None]:
        style = bar_style(self.layout_theme)
        track = track_rect(self._size, style)
        return track, thumb_rect(track, self._size[1], self._content._size[1], self._offset, style)

    # -- events ---------------------------------------------------------------------------

    def on_event(self, event: Event) -> bool:
        """Wheel, thumb and track, paging keys; then the containers' navigation."""
        if not (self._enabled and self._visible):
            return False
        if isinstance(event, MouseWheel):
            if self._max_offset() <= 0:
                return False  # nothing to scroll: an outer scroller may take it
            self.scroll_by(-event.dy * self._style().wheel_step)
            return True
        if isinstance(event, MouseButtonPressed | MouseMoved | MouseButtonReleased):
            return self._pointer(event)
        action = self.actions.action_for(event)
        if action in (UIAction.PAGE_UP, UIAction.PAGE_DOWN, UIAction.HOME, UIAction.END):
            if is_press(event):
                self._jump(action)
            return is_press(event)
        if super().on_event(event):
            return True
        if action in (UIAction.UP, UIAction.DOWN) and is_press(event):
            step = self._style().line_step * (1 if action is UIAction.DOWN else -1)
            # Nothing to focus that way: show what is left to read, then let the focus
            # leave on a fresh press (a held key stops at the end instead).
            return self.scroll_by(step) or bool(getattr(event, "repeat", False))
        return False

    def _style(self) -> ScrollViewStyle:
        return self.layout_theme.style_for(self, ScrollViewStyle)

    def _local(self, event: MouseButtonPressed | MouseMoved | MouseButtonReleased
               ) -> tuple[float, float]:
        ox, oy = self.absolute_position
        return event.x - ox, event.y - oy

    def _pointer(self, event: MouseButtonPressed | MouseMoved | MouseButtonReleased) -> bool:
        x, y = self._local(event)
        track, thumb = self._bar_geometry()
        if isinstance(event, MouseMoved):
            if self._drag.active and thumb is not None:
                self._set_offset(self._drag.offset(y, track, thumb, self._size[1],
                                                   self._content._size[1]))
                return True
            over = thumb is not None and self._in_bar(x) and thumb[1] <= y < thumb[1] + thumb[3]
            if over != self._thumb_hovered:
                self._thumb_hovered = over
                self.invalidate()
            return False
        if isinstance(event, MouseButtonReleased):
            if event.button == MouseButton.LEFT and self._drag.stop():
                self.invalidate()
                return True
            return False
        if event.button != MouseButton.LEFT:
            return False
        if thumb is not None and self._in_bar(x) and 0 <= y < self._size[1]:
            if thumb[1] <= y < thumb[1] + thumb[3]:
                self._drag.start(y, thumb)
                self.invalidate()
            else:
                self._page(1 if y >= thumb[1] + thumb[3] else -1)
            return True
        # A press on content that takes no focus: the view takes it, when it can.
        return self._view_focus.grab_focus()

    def on_removed(self) -> None:
        """A thumb drag ends when the view leaves its tree."""
        if self._drag.stop():
            self.invalidate()
        self._thumb_hovered = False

    def _page(self, direction: int) -> None:
        self.scroll_by(direction * max(1.0, self._size[1] - self._style().line_step))

    def _jump(self, action: UIAction) -> None:
        leaf = self.focused
        if leaf is None or leaf is self._view_focus:
            if action is UIAction.HOME:
                self._set_offset(0.0)
            elif action is UIAction.END:
                self._set_offset(self._max_offset())
            else:
                self._page(1 if action is UIAction.PAGE_DOWN else -1)
            return
        leaves = [widget for widget, _ in focus.focusable_leaves(self._content)]
        if action in (UIAction.HOME, UIAction.END):
            self._set_offset(0.0 if action is UIAction.HOME else self._max_offset())
            navigation.focus_on(leaves[0] if action is UIAction.HOME else leaves[-1])
            return
        self._page_focus(leaf, leaves, 1 if action is UIAction.PAGE_DOWN else -1)

    def _page_focus(self, leaf: Component, leaves: list[Component], direction: int) -> None:
        """Scroll a page and move the focus as far, to the widget nearest that spot."""
        origin = self._content.absolute_position[1]
        top = leaf.absolute_position[1] - origin
        before = self._offset
        self._page(direction)
        wanted = top + (self._offset - before) if self._offset != before \
            else top + direction * self._size[1]
        ahead = [w for w in leaves
                 if (w.absolute_position[1] - origin - top) * direction > 0.5]
        if not ahead:
            self._show(leaf)  # nothing further: keep the focused widget in view
            return
        target = min(ahead, key=lambda w: abs(w.absolute_position[1] - origin - wanted))
        navigation.focus_on(target)

    # -- drawing --------------------------------------------------------------------------

    def draw(self, renderer: Renderer) -> None:
        """The content's recorded drawing at the current offset, clipped; bar and frame."""
        if not self._visible:
            return
        root = self._prepare_top(renderer)
        if self._dirty or self._cache_key is not renderer.cache_key:
            self._rebuild(renderer)
        style = renderer.theme.style_for(self, ScrollViewStyle)
        x, y = self._position
        width, height = self._size
        rect = (x, y, width, height)
        if style.background is not None:
            renderer.fill_rect(rect, style.background)
        renderer.push_clip(rect)
        renderer.replay(self._drawing, self._position)
        if not self._enabled and style.disabled_overlay is not None:
            renderer.fill_rect(rect, style.disabled_overlay)
        renderer.pop_clip()
        own_focus = self._view_focus._is_selected
        draw_bar(renderer, self._position, self._size, height, self._content._size[1],
                 self._offset, active=self._drag.active or self._thumb_hovered or own_focus,
                 enabled=self._enabled)
        border = style.focus_border if own_focus and self._enabled else style.border
        if border is not None and style.border_width > 0:
            renderer.border_rect(rect, border, style.border_width)
        if root is not None:
            root.draw_popups(renderer)

    def __repr__(self) -> str:
        return f"<ScrollView {self._size[0]:g}x{self._size[1]:g} offset {self._offset:g}>"


__all__ = ["ScrollView", "ScrollViewStyle"]
