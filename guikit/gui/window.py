"""Window: a movable, resizable, closable panel above a tree, and the layer that stacks them.

A `Window` is a titled container holding one content component. Opened on a
tree (``window.open(over=root)``), it lives in that tree's `WindowLayer`
(``root.windows``): drawn above the whole tree and below its popups, in window
pixels, each window the top of a tree of its own (its own focus and pointer
capture, like a popup). What it does:

- a left press on the title bar and a move drag it; it stops at the screen's edges;
- a press within `WindowStyle.grip` pixels of an edge or a corner and a move
  resize it (`resizable`), never below `min_size` nor beyond the screen;
- the close button (`closable`), or Escape / the gamepad's B while the window has
  the keyboard, closes it and calls `on_close()`;
- a press anywhere on a window brings it to the front and gives it the keyboard;
  a press outside every window gives the keyboard back to the tree;
- Ctrl+Tab (Ctrl+Shift+Tab backwards) and the gamepad's Back button cycle the
  keyboard through the windows and the tree, bringing each window to the front;
- when the screen is resized, every window is moved (and shrunk, not below its
  `min_size`) back onto it.

While a window has the keyboard, every key and controller event goes to it and
none reaches the tree below. Pointer events over a window never reach the tree.

The arithmetic of moves and resizes is `guikit.gui.window_geometry`.
`modal=True` in `open` shows the window as a modal popup instead (centred, over a
dimmed screen, taking all input until it closes; its title bar still drags it): what
a `guikit.gui.dialog.Dialog` is.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui import window_geometry as geometry
from guikit.gui.component import Component
from guikit.gui.kit import Pressable, action_of, draw_box, enabled_in_tree
from guikit.gui.layout import Insets, LayoutBox
from guikit.gui.properties import Observable
from guikit.gui.weak import CallbackSlot
from guikit.input.actions import DEFAULT_ACTIONS, UIAction, is_press
from guikit.input.events import (
    ControllerAxisMoved,
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyMod,
    KeyPressed,
    KeyReleased,
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
    Resized,
    TextEditing,
    TextTyped,
)
from guikit.text.font import Font
from guikit.theme import Color, Style, fields

if TYPE_CHECKING:
    from guikit.gui.popup import Popup
    from guikit.gui.root import Root
    from guikit.i18n.message import Msg
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.theme import Theme

_KEYS = (KeyPressed, KeyReleased, ControllerButtonPressed, ControllerButtonReleased)
_KEYBOARD = (*_KEYS, ControllerAxisMoved, TextTyped, TextEditing)
"""What a window with the keyboard takes from the tree."""
_POINTER = (MouseMoved, MouseButtonPressed, MouseButtonReleased, MouseWheel)
CYCLE_BUTTONS = (ControllerButton.BACK,)
"""The controller buttons that cycle the keyboard between windows (Ctrl+Tab's twin)."""


@dataclass(frozen=True, eq=False)
class WindowStyle(Style):
    """How windows look: a panel with a title bar (the theme's [window] section)."""

    section = "window"

    fill: Color = fields.color("@surface")
    border: Color | None = fields.color("@field_border")
    border_active: Color | None = fields.color("@accent")
    border_width: int = fields.pixels(1, 0, 16)
    corner_radius: int = fields.pixels(8, 0, 64)
    bar_fill: Color = fields.color("@field")
    bar_fill_active: Color = fields.color("@accent/0.35")
    title_font: Font = fields.font("default-bold")
    title_size: int = fields.text_size(18)
    title_color: Color = fields.color("@text_bright")
    bar_padding: tuple[int, int] = fields.padding((12, 7))
    padding: tuple[int, int] = fields.padding((14, 12))
    close_color: Color = fields.color("@text")
    close_hover: Color = fields.color("@text_bright")
    close_hover_fill: Color = fields.color("@accent/0.6")
    grip: int = fields.pixels(6, 1, 64)
    backdrop: Color = fields.color("#00000099")


class _CloseButton(Pressable[WindowStyle], Component[WindowStyle]):
    """The title bar's close button: a click closes the window (it never takes focus: the
    keyboard closes with Escape)."""

    redraw_on_arm = True
    style_section = "window"

    def style(self, theme: Theme) -> WindowStyle:
        window = self.parent  # its window's style (a Dialog's is a DialogStyle)
        if isinstance(window, Window):
            return window.style(theme)
        return theme.style(WindowStyle, section_of(self))

    @property
    def is_selectable(self) -> bool:
        return False

    def click(self) -> None:
        if enabled_in_tree(self):
            self.on_tap()

    def on_tap(self) -> None:
        window = self.parent
        if isinstance(window, Window):
            window.close()

    def measure(self, theme: Theme) -> tuple[float, float]:
        side = float(_bar_height(self.style(theme)) - 8)
        return side, side

    def handle_event(self, event: Event) -> bool:
        if isinstance(event, MouseMoved):
            return False
        return super().handle_event(event)

    def draw(self, renderer: Renderer) -> None:
        style = self.style(renderer.theme)
        x, y = self._position
        width, height = self._size
        hot = self.hovered or self.armed
        if hot:
            draw_box(renderer, (x, y, width, height), style.close_hover_fill, radius=4)
        color = style.close_hover if hot else style.close_color
        size = max(8, round(height * 0.8))
        text_width, text_height = renderer.measure("\u00d7", font=style.title_font, size=size)
        renderer.text("\u00d7", (round(x + (width - text_width) / 2),
                            round(y + (height - text_height) / 2)),
                      font=style.title_font, size=size, color=color)


def section_of(component: Component, default: str = "window") -> str:
    """The style section of the nearest Window at or above `component` (a Dialog's is
    "dialog"), or `default` when it is in none."""
    node: Any = component
    while node is not None:
        if isinstance(node, Window):
            return node.style_section
        node = node.parent
    return default


def _bar_height(style: WindowStyle) -> int:
    return style.title_font.metrics(style.title_size).box_height + 2 * style.bar_padding[1]


class Window(LayoutBox):
    """A titled panel that can be dragged, resized and closed, above a tree.

    Args:
        title: the title bar's text.
        content: the component shown under the title bar, stretched to fill the window.
        closable: show a close button, and let Escape / B close the window.
        movable: the title bar drags the window.
        resizable: the edges and corners resize the window.
        size: the window's (width, height) in pixels; None: the content's preferred size
            plus the title bar and padding.
        min_size: the smallest the window may be resized to (None: the title bar's
            height plus the padding, and 120 pixels wide).
        max_size: the largest its layout makes it (the screen bounds it anyway).
        on_close: called with no argument once the window has closed (held weakly when
            a bound method).
        position: where the window opens (window pixels); None: centred in the screen
            when first opened.

    Raises:
        TypeError: when content is not a Component, or a callback is not callable.
        ValueError: when content is packed elsewhere already.
    """

    family = "overlay"
    style_section = "window"
    on_close = CallbackSlot()
    title = Observable("", convert=str, layout=True, localized=True,
                       doc="The title bar's text (a str, or a guikit.i18n.Msg).")
    _title: str

    def style(self, theme: Theme) -> WindowStyle:
        """This window's style in `theme` (its `style_section`)."""
        return theme.style_for(self, WindowStyle)

    def __init__(self, title: str | Msg, content: Component, *, closable: bool = True,
                 movable: bool = True, resizable: bool = True,
                 size: tuple[float, float] | None = None,
                 min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None,
                 on_close: Callable[[], object] | None = None,
                 position: tuple[float, float] | None = None) -> None:
        if not isinstance(content, Component):
            raise TypeError(f"a Window's content must be a Component, got {content!r}")
        super().__init__(size=size, min_size=min_size, max_size=max_size, align="stretch")
        self.title = title
        self.closable = bool(closable)
        self.movable = bool(movable)
        self.resizable = bool(resizable)
        self.on_close = on_close
        self._own_min = min_size
        self._opened_at = position
        self._close_button = super().pack(_CloseButton())
        self._close_button.visible = self.closable
        self.content = super().pack(content)
        self._layer: weakref.ref[WindowLayer] | None = None
        self._popup: weakref.ref[Popup] | None = None
        self._gesture: tuple[str, float, float, geometry.Rect] | None = None
        self._keyboard = False
        self._placed = False

    @classmethod
    def example(cls) -> Window:
        """A typical window: a title over a short column of labels (closed)."""
        from guikit.gui.label import Label
        from guikit.gui.layout import VBox

        column = VBox(spacing=6)
        column.pack(Label("Orbs: 12"))
        column.pack(Label("Time: 01:30"))
        return cls("Stats", column)

    def pack(self, component: Any, **_options: Any) -> Any:
        """A Window holds one content component, given to its constructor.

        Raises:
            TypeError: always (put a layout box in the window and pack into it).
        """
        raise TypeError("a Window holds one content component; pack into it instead")

    # -- geometry -------------------------------------------------------------------------

    @property
    def rect(self) -> geometry.Rect:
        """(x, y, width, height) in window pixels (laid out first)."""
        self.layout()
        return (*self._position, *self._size)

    @property
    def smallest(self) -> geometry.Size:
        """The least size a resize leaves (`min_size`, or the title bar and padding)."""
        if self._own_min is not None:
            return (float(self._own_min[0]), float(self._own_min[1]))
        style = self.style(self.layout_theme)
        return 120.0, float(_bar_height(style) + 2 * style.padding[1])

    def title_bar_rect(self) -> geometry.Rect:
        """The title bar's rectangle, in window pixels."""
        x, y, width, _height = self.rect
        return x, y, width, float(_bar_height(self.style(self.layout_theme)))

    def move_to(self, x: float, y: float) -> None:
        """Put the window's top-left corner at (x, y), kept on the screen."""
        self._set_rect(geometry.kept_on_screen((x, y, *self.rect[2:]), self._screen(),
                                               self.smallest))

    def resize_to(self, width: float, height: float) -> None:
        """Make the window `width` x `height`, clamped between `min_size` and the screen."""
        x, y, _w, _h = self.rect
        self._set_rect(geometry.kept_on_screen((x, y, width, height), self._screen(),
                                               self.smallest))

    def _set_rect(self, rect: geometry.Rect) -> None:
        x, y, width, height = (float(round(value)) for value in rect)
        # A move keeps a size that is not whole pixels (and the window sized by its
        # content): only a real change of size fixes it.
        if abs(width - self._size[0]) >= 1 or abs(height - self._size[1]) >= 1:
            self.size = (width, height)
        self.position = (x, y)
        layer = self.layer
        if layer is not None:
            layer.invalidate()
        elif self._popup is not None:
            self.invalidate_background()  # a modal one: its popup layer repaints it

    def _screen(self) -> geometry.Size:
        layer = self.layer
        screen = layer.screen_size if layer is not None else None
        if screen is None:
            popup = None if self._popup is None else self._popup()
            screen = popup.content.window_size if popup is not None else None
        if screen is None:
            screen = self.window_size
        return screen if screen is not None else (1e9, 1e9)

    # -- opening and closing --------------------------------------------------------------

    @property
    def layer(self) -> WindowLayer | None:
        """The WindowLayer the window is open in, or None."""
        return None if self._layer is None else self._layer()

    @property
    def is_open(self) -> bool:
        """Whether the window is shown (in a layer, or as a modal popup)."""
        layer = self.layer
        if layer is not None and self in layer.windows:
            return True
        popup = None if self._popup is None else self._popup()
        return popup is not None and popup.is_open

    @property
    def has_keyboard(self) -> bool:
        """Whether the window's layer gives it the keys (drawn with the active border)."""
        return self._keyboard

    def open(self, *, over: Component | Root, modal: bool = False) -> Window:
        """Show the window above `over`'s tree, at the front, with the keyboard.

        Args:
            over: a widget of the tree (or its Root) the window opens over.
            modal: show it as a modal popup (centred on a dimmed screen, all input to it
                until it closes) instead of in the tree's WindowLayer.

        Returns:
            The window.

        Raises:
            ValueError: when it is open already.
        """
        if self.is_open:
            raise ValueError(f"{self!r} is open already")
        root = over if not isinstance(over, Component) else over.root
        if root is None:
            raise TypeError(f"{over!r} is in no tree, so it has no window layer")
        if modal:
            popup = root.popups.open(self, modal=True, on_resize=self._centre,
                                     on_close=self._modal_closed,
                                     backdrop=self._modal_backdrop())
            self._popup = weakref.ref(popup)
            self._keyboard = True
        else:
            root.windows.add(self)
        return self

    def close(self) -> None:
        """Close the window and call `on_close()` (nothing when it is closed already)."""
        if not self.is_open:
            return
        layer = self.layer
        if layer is not None:
            layer.remove(self)
        popup = None if self._popup is None else self._popup()
        if popup is not None:
            popup.close()
        callback = self.on_close
        if callback is not None:
            callback()

    def _centre(self, window: tuple[float, float]) -> None:
        width, height = self.preferred_size
        self.move_to((window[0] - width) / 2, (window[1] - height) / 2)

    def _modal_backdrop(self) -> Color | None:
        """The veil a modal window's popup draws under it."""
        return self.style(self.layout_theme).backdrop

    def _modal_closed(self, _dismissed: bool) -> None:
        self._popup = None
        self._keyboard = False

    def _set_keyboard(self, value: bool) -> None:
        if value != self._keyboard:
            self._keyboard = value
            self.invalidate_background()

    # -- the pointer's gestures -----------------------------------------------------------

    def gesture_at(self, x: float, y: float) -> str | None:
        """What a left press at window pixel (x, y) starts: "move", an edge name, or None."""
        if self.resizable:
            edge = geometry.edge_at(self.rect, x, y, self.style(self.layout_theme).grip)
            if edge is not None:
                return edge
        if self.movable:
            bar = self.title_bar_rect()
            if bar[0] <= x < bar[0] + bar[2] and bar[1] <= y < bar[1] + bar[3] \
                    and not self._close_button.contains_point(x, y):
                return "move"
        return None

    def start_gesture(self, event: MouseButtonPressed) -> bool:
        """Begin a move or resize for a left press (True when one began)."""
        if event.button != MouseButton.LEFT:
            return False
        kind = self.gesture_at(event.x, event.y)
        if kind is None:
            return False
        self._gesture = (kind, float(event.x), float(event.y), self.rect)
        return True

    def continue_gesture(self, event: Event) -> bool:
        """Follow the pointer during a gesture; a left release ends it. False: none runs."""
        if self._gesture is None:
            return False
        kind, start_x, start_y, start = self._gesture
        if isinstance(event, MouseMoved):
            dx, dy = event.x - start_x, event.y - start_y
            screen = self._screen()
            if kind == "move":
                self._set_rect(geometry.moved(start, dx, dy, screen))
            else:
                self._set_rect(geometry.resized(start, kind, dx, dy, self.smallest, screen))
        elif isinstance(event, MouseButtonReleased) and event.button == MouseButton.LEFT:
            self._gesture = None
        return True

    @property
    def gesture(self) -> str | None:
        """The gesture in progress ("move", an edge name) or None."""
        return None if self._gesture is None else self._gesture[0]

    def on_removed(self) -> None:
        """A move or resize in progress ends with the window's tree."""
        self._gesture = None
        super().on_removed()

    # -- events ---------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """A modal window runs its own moves and resizes (its popup hands it every pointer
        event; in a WindowLayer the layer runs them); the rest is routed in its tree."""
        if self._popup is not None and isinstance(event, _POINTER):
            if self._gesture is not None:
                return self.continue_gesture(event)
            if isinstance(event, MouseButtonPressed) and self.start_gesture(event):
                self.root.clear_hover()
                return True
        return super().handle_event(event)

    def on_event(self, event: Event) -> bool:
        """Escape or B closes a closable window (on the release; the press is kept)."""
        if self.closable and isinstance(event, _KEYS) \
                and action_of(self, event) is UIAction.CANCEL:
            if not is_press(event):
                self.close()
            return True
        return super().on_event(event)

    # -- layout and drawing ---------------------------------------------------------------

    def content_insets(self, theme: Theme) -> Insets:
        """The padding, below the title bar."""
        style = self.style(theme)
        pad_x, pad_y = style.padding
        return float(pad_x), float(_bar_height(style) + pad_y), float(pad_x), float(pad_y)

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The content plus the padding and the title bar, at least the title's width."""
        style = self.style(theme)
        left, top, right, bottom = self.content_insets(theme)
        width, height = self.content.preferred_size if self.content.visible else (0.0, 0.0)
        title_width, _ = style.title_font.measure(self._title, style.title_size)
        bar = title_width + 2 * style.bar_padding[0] + _bar_height(style)
        return max(width + left + right, bar), height + top + bottom

    def arrange(self) -> None:
        """The close button at the bar's right end, the content filling the rest."""
        theme = self.layout_theme
        style = self.style(theme)
        width, height = self._size
        bar = _bar_height(style)
        side = self._close_button.preferred_size[0]
        self._close_button._apply_rect(round(width - style.bar_padding[0] / 2 - side),
                                       round((bar - side) / 2), side, side)
        left, top, right, bottom = self.content_insets(theme)
        self.content._apply_rect(left, top, max(0.0, width - left - right),
                                 max(0.0, height - top - bottom))

    def draw_background(self, renderer: Renderer) -> None:
        """The panel, its title bar and title, in the window's own coordinates."""
        style = self.style(renderer.theme)
        width, height = self._size
        bar = _bar_height(style)
        border = style.border_active if self._keyboard else style.border
        draw_box(renderer, (0.0, 0.0, width, height), style.fill, border=border,
                 border_width=style.border_width, radius=style.corner_radius)
        draw_box(renderer, (0.0, 0.0, width, float(bar)),
                 style.bar_fill_active if self._keyboard else style.bar_fill,
                 radius=style.corner_radius)
        renderer.push_clip((0.0, 0.0, max(0.0, width - bar), float(bar)))
        renderer.text(self._title, style.bar_padding, font=style.title_font,
                      size=style.title_size, color=style.title_color)
        renderer.pop_clip()

    def _property_changed(self, name: str, value: Any) -> None:
        if name == "title":
            self.invalidate_background()
        super()._property_changed(name, value)

    def __repr__(self) -> str:
        return f"<Window {self._title!r}>"


class WindowLayer:
    """The windows open over one tree, back to front (a Root's `windows`).

    Args:
        root: the Root whose tree the windows cover.
    """

    def __init__(self, root: Root) -> None:
        self._root = weakref.ref(root)
        self.windows: list[Window] = []
        self._order: list[Window] = []
        self._keyboard: Window | None = None
        self._pressed: Window | None = None
        self._moving: Window | None = None
        self._screen: tuple[float, float] | None = None

    # -- the stack ------------------------------------------------------------------------

    @property
    def screen_size(self) -> tuple[float, float] | None:
        """The screen the windows stay on (the tree's window size, else the last drawn)."""
        root = self._root()
        if root is not None and root.window_size is not None:
            return root.window_size
        return self._screen

    @property
    def front(self) -> Window | None:
        """The frontmost window, or None."""
        return self.windows[-1] if self.windows else None

    @property
    def keyboard(self) -> Window | None:
        """The window the keys go to, or None (they go to the tree)."""
        return self._keyboard

    def add(self, window: Window) -> None:
        """Open `window` at the front with the keyboard (centred unless it has a position).

        Raises:
            ValueError: when it is open, or packed into a container.
        """
        if window in self.windows:
            raise ValueError(f"{window!r} is open already")
        if window.parent is not None:
            raise ValueError(f"{window!r} is packed into {window.parent!r}; a window is the "
                             "top of a tree of its own")
        root = self._root()
        if root is not None:
            own = window.root
            if own.theme is None:
                own.theme = root.theme
            if own.actions is DEFAULT_ACTIONS:
                own.actions = root.actions  # the tree's bindings hold in its windows too
        window._layer = weakref.ref(self)
        self.windows.append(window)
        self._order.append(window)
        window._placed = False
        self._place(window)
        self.give_keyboard(window)
        self.invalidate()

    def _place(self, window: Window) -> None:
        # Where a window opens, once the screen is known (at `add`, else its first draw).
        screen = self.screen_size
        if screen is None or window._placed:
            return
        window._placed = True
        window.window_size = screen
        if window._opened_at is None:
            window._centre(screen)
        else:
            window.move_to(*window._opened_at)

    def remove(self, window: Window) -> None:
        """Take `window` out of the layer (no `on_close`; `Window.close` calls this)."""
        if window not in self.windows:
            return
        self.windows.remove(window)
        self._order.remove(window)
        window._gesture = None
        window._set_keyboard(False)
        for slot in ("_pressed", "_moving"):
            if getattr(self, slot) is window:
                setattr(self, slot, None)
        if self._keyboard is window:
            self._keyboard = None
            if self.windows:
                self.give_keyboard(self.windows[-1])
        self.invalidate()

    def raise_window(self, window: Window) -> None:
        """Bring `window` to the front."""
        if window in self.windows and self.windows[-1] is not window:
            self.windows.remove(window)
            self.windows.append(window)
            self.invalidate()

    def give_keyboard(self, window: Window | None) -> None:
        """Send the keys to `window` (brought to the front), or to the tree (None)."""
        if self._keyboard is not None and self._keyboard is not window:
            self._keyboard._set_keyboard(False)
        self._keyboard = window
        if window is not None:
            window._set_keyboard(True)
            self.raise_window(window)
            self.invalidate()

    def cycle(self, backwards: bool = False) -> Window | None:
        """Give the keyboard to the next window in opening order (the tree comes after
        the last one); returns the window that has it now, or None for the tree."""
        stops: list[Window | None] = [None, *self._order]
        index = stops.index(self._keyboard) if self._keyboard in stops else 0
        step = -1 if backwards else 1
        self.give_keyboard(stops[(index + step) % len(stops)])
        return self._keyboard

    def window_at(self, x: float, y: float) -> Window | None:
        """The frontmost visible window under window pixel (x, y), or None."""
        for window in reversed(self.windows):
            if window.visible:
                left, top, width, height = window.rect
                if left <= x < left + width and top <= y < top + height:
                    return window
        return None

    def invalidate(self) -> None:
        """Redraw the tree under the windows on the next frame."""
        root = self._root()
        if root is not None:
            root.invalidate()

    # -- events ---------------------------------------------------------------------------

    def dispatch(self, event: Event) -> bool | None:
        """Offer an event to the windows: True when they took it, None for the tree."""
        if not self.windows:
            return None
        if isinstance(event, Resized):
            self._screen = screen = (float(event.width), float(event.height))
            for window in list(self.windows):
                window.handle_event(event)
                window._set_rect(geometry.kept_on_screen(window.rect, screen, window.smallest))
            return None
        if isinstance(event, MouseMoved | MouseButtonPressed | MouseButtonReleased
                      | MouseWheel):
            return self._pointer(event)
        if isinstance(event, KeyPressed | KeyReleased) and event.key == Key.TAB \
                and event.mods & KeyMod.CTRL:
            if isinstance(event, KeyPressed):
                self.cycle(backwards=bool(event.mods & KeyMod.SHIFT))
            return True
        if isinstance(event, ControllerButtonPressed | ControllerButtonReleased) \
                and event.button in CYCLE_BUTTONS:
            if isinstance(event, ControllerButtonPressed):
                self.cycle()
            return True
        keyboard = self._keyboard
        if keyboard is None:
            return None
        if isinstance(event, _KEYBOARD):
            keyboard.handle_event(event)
            return True
        return None

    def _pointer(self, event: Event) -> bool | None:
        moving = self._moving
        if moving is not None:
            moving.continue_gesture(event)
            if moving.gesture is None:
                self._moving = None
            return True
        pressed = self._pressed
        if pressed is not None:
            pressed.handle_event(event)
            if isinstance(event, MouseButtonReleased):
                self._pressed = None
            return True
        x, y = getattr(event, "x", None), getattr(event, "y", None)
        if x is None or y is None:
            root = self._root()
            pointer = root.pointer if root is not None else None
            x, y = pointer if pointer is not None else (-1.0, -1.0)
        hit = self.window_at(x, y)
        for window in self.windows:
            if window is not hit and window.root.hovered is not None:
                window.root.clear_hover()
        if hit is None:
            if isinstance(event, MouseButtonPressed):
                self.give_keyboard(None)
            return None
        root = self._root()
        if root is not None:
            root.clear_hover()
        if isinstance(event, MouseButtonPressed):
            self.give_keyboard(hit)
            if hit.start_gesture(event):
                self._moving = hit
                return True
            self._pressed = hit
        hit.handle_event(event)
        return True

    # -- drawing --------------------------------------------------------------------------

    def draw(self, renderer: Renderer) -> None:
        """Draw every window, back to front."""
        root = self._root()
        size = (float(renderer.size[0]), float(renderer.size[1]))
        if (root is None or root.window_size is None) and self._screen != size:
            self._screen = size  # no Resized told the size: the viewport is the screen
            for window in self.windows:
                if window._placed:
                    window.window_size = size
                    window.move_to(*window.rect[:2])
        for window in list(self.windows):
            self._place(window)
            window.draw(renderer)


__all__ = ["CYCLE_BUTTONS", "Window", "WindowLayer", "WindowStyle"]
