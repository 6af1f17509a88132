"""`Root`: the one object per widget tree that owns what the whole tree shares.

A tree of widgets is a top `Container` (its `content`) and everything packed into
it. The containers keep their children, the selection path (which child is on
the way to the focused widget), layout and retained drawing. The Root keeps the
rest, the state of the tree as a whole:

- the input state: the focus (`focused`, `focus`, `release_focus`), the widget
  under the pointer (`hovered`), the pointer capture, and the keys and buttons
  held (a press the GUI consumed has its release consumed too);
- the popup layer (`popups`: open Dropdown lists, Dialogs), each popup with a
  Root of its own;
- the window size the top is anchored in, the theme layout measures with, the
  UI action map, the text service text fields use;
- time: `update(dt)` advances everything that asked for it with `add_ticker`
  (a TooltipLayer's hover clock; animations, caret blink and text reveal later).

`Root.handle_event(event)` routes an event through the tree (see
`guikit.gui.routing`), `draw(renderer)` lays out what changed and draws the tree
and then its popups, `update(dt)` runs the tickers.

A plain Container used as the top of a tree (the book's flat menu) makes its Root
itself, on first use: ``menu.handle_event(event)`` and ``menu.draw(renderer)``
go through it, and ``menu.root`` (or any widget's ``.root``) returns it. Make one
yourself to give a tree its theme, window size or text service up front::

    root = Root(VBox(anchor="center"), theme=Theme.builtin("light"))
    play = root.content.pack(Button("Play"))
    root.handle_event(event); root.update(dt); root.draw(renderer)

Ownership: a Root made by hand holds its content; the content holds it only
weakly. A Root a container made for itself is held by the container and holds
the container weakly. Either way there is no reference cycle: dropping the last
reference frees the whole tree at once.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable
from typing import TYPE_CHECKING

from guikit.gui import focus, routing
from guikit.gui.routing import Router
from guikit.gui.weak import weak_ref_callable
from guikit.input.actions import DEFAULT_ACTIONS, UIActions

if TYPE_CHECKING:
    from guikit.backends.text_service import TextService
    from guikit.gui.component import Component
    from guikit.gui.container import Container
    from guikit.gui.drag import DragAndDrop
    from guikit.gui.popup import PopupLayer
    from guikit.gui.window import WindowLayer
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.theme import Theme


class Ticker:
    """One registration for time (`Root.add_ticker`); `cancel()` ends it.

    A ticker ends by itself when its callback was a bound method whose object is
    gone, or when its owner is gone or has left the root's tree.
    """

    __slots__ = ("__weakref__", "_callback", "_owner", "_root")

    def __init__(self, root: Root, tick: Callable[[float], object],
                 owner: Component | None) -> None:
        self._root = weakref.ref(root)
        self._callback = weak_ref_callable(tick)
        self._owner = None if owner is None else weakref.ref(owner)

    @property
    def active(self) -> bool:
        """Whether the ticker still runs on its root's `update`."""
        root = self._root()
        return root is not None and self in root._tickers and self._live(root)

    def cancel(self) -> None:
        """Stop calling the tick (safe to call twice, or after it ended by itself)."""
        root = self._root()
        if root is not None and self in root._tickers:
            root._tickers.remove(self)

    def _live(self, root: Root) -> bool:
        if self._callback() is None:
            return False
        if self._owner is None:
            return True
        owner = self._owner()
        return owner is not None and owner.root is root

    def _tick(self, dt: float) -> None:
        callback = self._callback()
        if callback is not None:
            callback(dt)


class Root:
    """The tree's input state, popups, window, theme, actions, text service and time.

    Args:
        content: the top container of the tree (it must have no parent and no Root
            of its own made by hand); None: set `content` later.
        theme: the theme layout measures with (None: the theme the tree is drawn
            with, else `Theme.default()`).
        actions: the UI action map of the tree (None: `guikit.actions.DEFAULT_ACTIONS`;
            a container's own `actions=` still overrides it below that container).
        window_size: the window the top is anchored in (None: set by each Resized
            event, or taken from the renderer's viewport when drawn).
        text_service: where text fields start text input and read the clipboard
            (None: the one a backend installed, `guikit.backends.text_service.active()`).

    Raises:
        TypeError: when content is not a Container.
        ValueError: when content is packed into another container, or has a Root.
    """

    def __init__(self, content: Container | None = None, *, theme: Theme | None = None,
                 actions: UIActions | None = None,
                 window_size: tuple[float, float] | None = None,
                 text_service: TextService | None = None) -> None:
        self._content: Container | None = None
        self._content_ref: weakref.ref[Container] | None = None
        self._router = Router()
        self._popups: PopupLayer | None = None
        self._windows: WindowLayer | None = None
        self._drag: DragAndDrop | None = None
        self._window_size: tuple[float, float] | None = None
        self._theme = theme
        self._drawn_theme: Theme | None = None
        self._actions = actions
        self._text_service = text_service
        self._tickers: list[Ticker] = []
        self._time = 0.0
        self.window_size = window_size
        if content is not None:
            self.content = content

    @classmethod
    def for_container(cls, container: Container) -> Root:
        """The Root a top container makes for itself on first use (the container holds
        it; it holds the container weakly). Containers call this; make yours with
        `Root(content)`."""
        root = cls()
        root._content_ref = weakref.ref(container)
        return root

    # -- the tree -------------------------------------------------------------------------

    @property
    def content(self) -> Container | None:
        """The top container of the tree, or None.

        Setting another takes the old one out of this Root (it makes a Root of its own
        when next used) and clears the input state and popups.
        """
        if self._content is not None:
            return self._content
        return None if self._content_ref is None else self._content_ref()

    @content.setter
    def content(self, value: Container | None) -> None:
        from guikit.gui.container import Container

        old = self.content
        if value is old:
            return
        if value is not None:
            if not isinstance(value, Container):
                raise TypeError(f"a Root's content must be a Container, got {value!r}")
            if value.parent is not None:
                raise ValueError(f"{value!r} is packed into {value.parent!r}; a Root's "
                                 "content must be the top of its tree")
            value.attach_root(self)  # refuses a container another Root holds
        self.reset()
        if old is not None:
            old.attach_root(None)
        self._content = value
        self._content_ref = None
        if value is not None:
            value.remeasure()

    # -- configuration --------------------------------------------------------------------

    @property
    def theme(self) -> Theme | None:
        """The theme layout measures with, or None (the drawing theme / the default)."""
        return self._theme

    @theme.setter
    def theme(self, value: Theme | None) -> None:
        if value is not self._theme:
            self._theme = value
            content = self.content
            if content is not None:
                content.remeasure()
            if self._popups is not None:
                self._popups.follow_theme(value)

    @property
    def layout_theme(self) -> Theme:
        """The theme measurements use: `theme`, else the one last drawn with, else the
        holder's (`Component.holder`), else `Theme.default()` (measuring needs fonts only,
        no GL)."""
        theme = self._theme or self._drawn_theme
        if theme is None:
            holder = None if self.content is None else self.content.holder
            if holder is not None:  # a Tabs' page not shown: measured as when it shows
                return holder.layout_theme
            from guikit.theme import Theme

            theme = Theme.default()
        return theme

    @property
    def actions(self) -> UIActions:
        """The tree's UI action map (`guikit.actions.DEFAULT_ACTIONS` unless given)."""
        return self._actions if self._actions is not None else DEFAULT_ACTIONS

    @actions.setter
    def actions(self, value: UIActions | None) -> None:
        self._actions = value

    @property
    def window_size(self) -> tuple[float, float] | None:
        """The window's size the top is anchored in (set by Resized, or by hand)."""
        return self._window_size

    @window_size.setter
    def window_size(self, value: tuple[float, float] | None) -> None:
        new = None if value is None else (float(value[0]), float(value[1]))
        if new is not None and not all(math.isfinite(side) and side >= 0 for side in new):
            raise ValueError(f"window_size must be two finite numbers >= 0, got {value!r}")
        if new != self._window_size:
            self._window_size = new
            content = self.content
            if content is not None:
                content.invalidate_placement()

    @property
    def text_service(self) -> TextService:
        """Where the tree's text fields start text input and read the clipboard: the one
        given, else the one a backend installed (`guikit.backends.text_service.active()`)."""
        if self._text_service is not None:
            return self._text_service
        from guikit.backends import text_service

        return text_service.active()

    @text_service.setter
    def text_service(self, value: TextService | None) -> None:
        self._text_service = value

    # -- focus ----------------------------------------------------------------------------

    @property
    def focused(self) -> Component | None:
        """The focused widget: the end of the content's selection path, or None."""
        content = self.content
        return None if content is None else content.focused

    def focus(self, widget: Component) -> bool:
        """Make `widget` the focused one (selecting the path to it through its containers).

        Returns:
            False (and nothing changes) when it cannot take the focus (`widget.focusable`).

        Raises:
            ValueError: when `widget` is not in this tree.
        """
        if widget.root is not self:
            raise ValueError(f"{widget!r} is not in this Root's tree")
        if not widget.focusable:
            return False
        content = self.content
        assert content is not None  # the widget is in the tree, so there is one
        content.select_path_to(widget)
        return True

    def release_focus(self, widget: Component) -> None:
        """Take the focus from `widget`: it goes to the next widget in tab order, or, with
        no other, nothing in the tree is focused until the next move, click or pack."""
        content = self.content
        if content is None:
            return
        target = focus.tab_target(content, widget, 1)
        if target is not None and target is not widget:
            content.select_path_to(target)
        else:
            content.clear_focus()

    @property
    def wants_text_input(self) -> bool:
        """Whether the focused widget takes typed text (a backend may start IME input)."""
        focused = self.focused
        return focused is not None and focused.accepts_text

    # -- pointer --------------------------------------------------------------------------

    @property
    def hovered(self) -> Component | None:
        """The focusable widget under the pointer, or None."""
        return self._router.hover

    def clear_hover(self) -> None:
        """Nothing is hovered until the pointer moves again (after a keyboard move)."""
        self._router.set_hover(None)

    @property
    def pointer(self) -> tuple[float, float] | None:
        """Where the pointer was last seen, in window pixels, or None."""
        return self._router.pointer

    @property
    def pointer_capture(self) -> Component | None:
        """The component receiving every pointer event until the release, or None."""
        return self._router.capture

    def capture_pointer(self, widget: Component) -> None:
        """Send every pointer event to `widget` until the left button's release."""
        self._router.capture = widget

    def release_pointer(self) -> None:
        """End a pointer capture early."""
        self._router.capture = None

    def forget_input(self, event: Event) -> None:
        """Forget that the key or button of `event` is down (a popup took its release)."""
        self._router.forget(event)

    def reset(self) -> None:
        """Forget the input state (hover, capture, held keys) and close every popup."""
        self._router.set_hover(None)
        self._router.capture = None
        self._router.down.clear()
        self._router.consumed.clear()
        if self._popups is not None:
            self._popups.close_all()

    def left_tree(self, component: Component) -> None:
        """`component` (and what it holds) was just taken out of this tree: it keeps no
        hover, capture or popup of this root."""
        if _inside(self._router.capture, component):
            self._router.capture = None
        if _inside(self._router.hover, component):
            self._router.set_hover(None)
        if self._popups is not None and self._popups.popups:
            # A popup owned by what just left (an open Dropdown's list) closes now, not at
            # the next event: it would otherwise stay open, and modal, over a tree it left.
            self._popups.prune()

    # -- popups ---------------------------------------------------------------------------

    @property
    def popups(self) -> PopupLayer:
        """The popups drawn above the whole tree (made on first use)."""
        if self._popups is None:
            from guikit.gui.popup import PopupLayer

            self._popups = PopupLayer(self)
        return self._popups

    @property
    def has_popups(self) -> bool:
        """Whether any popup is open (without making the layer)."""
        return self._popups is not None and bool(self._popups.popups)

    @property
    def windows(self) -> WindowLayer:
        """The movable windows over the tree, under its popups (made on first use; see
        `guikit.gui.window`)."""
        if self._windows is None:
            from guikit.gui.window import WindowLayer

            self._windows = WindowLayer(self)
        return self._windows

    @property
    def has_windows(self) -> bool:
        """Whether any window is open (without making the layer)."""
        return self._windows is not None and bool(self._windows.windows)

    @property
    def drag(self) -> DragAndDrop:
        """The tree's drag and drop (made on first use; see `guikit.gui.drag`)."""
        if self._drag is None:
            from guikit.gui.drag import DragAndDrop

            self._drag = DragAndDrop(self)
        return self._drag

    @property
    def dragging(self) -> bool:
        """Whether a drag is in progress in the tree."""
        return self._drag is not None and self._drag.active

    # -- time -----------------------------------------------------------------------------

    def add_ticker(self, tick: Callable[[float], object], *,
                   owner: Component | None = None) -> Ticker:
        """Call `tick(dt)` on every `update(dt)` until the returned Ticker is cancelled.

        This is how a widget asks for time (a hover delay, an animation, a caret that
        blinks): register while it needs time, cancel when done. A bound method is held
        weakly; with `owner`, the ticker also ends once the owner is gone or has left
        this tree (a removed widget stops ticking).

        Raises:
            TypeError: when tick is not callable.
        """
        if not callable(tick):
            raise TypeError(f"a ticker must be callable, got {tick!r}")
        ticker = Ticker(self, tick, owner)
        self._tickers.append(ticker)
        return ticker

    @property
    def time(self) -> float:
        """The seconds `update` has advanced the tree by, in all (0: its time never ran, so
        nothing in it can animate: a style transition snaps)."""
        return self._time

    def update(self, dt: float) -> None:
        """Advance time by `dt` seconds: every live ticker runs once, in order added.

        Raises:
            ValueError: when dt is negative or not finite.
        """
        seconds = float(dt)
        if not (math.isfinite(seconds) and seconds >= 0):
            raise ValueError(f"dt must be a finite number of seconds >= 0, got {dt!r}")
        self._time += seconds
        for ticker in list(self._tickers):
            if not ticker._live(self):
                ticker.cancel()
            else:
                ticker._tick(seconds)
        if self._windows is not None:
            for window in list(self._windows.windows):
                window.root.update(seconds)  # each window is a tree of its own

    # -- events, layout, drawing ----------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Route one event through the tree (popups first); True when consumed.

        An exception from a widget's handler or callback propagates to the caller; the
        tree stays usable (no widget keeps the pointer captured).
        """
        content = self.content
        if content is None:
            return False
        try:
            return routing.dispatch(self, self._router, content, event)
        except BaseException:
            self._router.capture = None
            raise

    def layout(self) -> None:
        """Run the pending layout of the whole tree now (drawing and events run it)."""
        content = self.content
        if content is not None:
            content.layout()

    def prepare(self, renderer: Renderer) -> None:
        """Before the top draws: measure with the theme drawn (unless the tree has its
        own), anchor in the viewport when no window size was given, run the layout."""
        content = self.content
        if content is None:
            return
        if self._theme is None and renderer.theme is not self._drawn_theme:
            self._drawn_theme = renderer.theme
            content.remeasure()
        if self._window_size is None:
            self.window_size = renderer.size
        content.layout()

    def draw(self, renderer: Renderer) -> None:
        """Lay out what changed, draw the tree, then its popups above everything."""
        content = self.content
        if content is not None:
            content.draw(renderer)  # the top prepares and draws the popups itself

    def draw_popups(self, renderer: Renderer) -> None:
        """Draw the open windows, then the popups (the top container does, after the tree)."""
        if self.has_windows:
            self.windows.draw(renderer)
        if self.has_popups:
            self.popups.draw(renderer)  # above everything, unclipped
        if self.dragging:
            self.drag.draw(renderer)  # the dragged item's preview, over it all

    def invalidate(self) -> None:
        """Redraw the tree on the next frame (the popups changed)."""
        content = self.content
        if content is not None:
            content.invalidate()

    def __repr__(self) -> str:
        return f"<Root of {self.content!r}>"


def _inside(widget: Component | None, component: Component) -> bool:
    node = widget
    while node is not None:
        if node is component:
            return True
        node = node.parent
    return False


__all__ = ["Root", "Ticker"]
