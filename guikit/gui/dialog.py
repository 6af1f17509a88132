"""Dialog: a modal message box with a title, wrapped text and a row of buttons.

A Dialog is a `guikit.gui.window.Window` opened modally: over a GUI tree
(``dialog.open(over=root)``) it is a modal popup (`guikit.gui.popup`), drawn above
everything on a dimmed window, centred and kept centred when the window is resized
(until its heading drags it elsewhere), and it takes all input until a button is
chosen; a click outside it does nothing. Focus starts on the first button and
cannot leave the dialog (Tab, the arrows and the D-pad move only between its
buttons). Escape or controller B
chooses the cancel button (the last one unless given). `on_choice(label)` is
called exactly once per opening, after the dialog has closed.

From a State (a confirm-quit dialog), open it over the state's GUI root; the
state keeps routing its events to that root and drawing it as usual::

    def handle_event(self, event):
        cancel = DEFAULT_ACTIONS.action_for(event) is UIAction.CANCEL and is_press(event)
        if cancel and not self.gui.popups.has_modal:
            Dialog("Quit?", "Unsaved progress will be lost.", ("Quit", "Stay"),
                   on_choice=self._answered).open(over=self.gui)
            return True
        return self.gui.handle_event(event)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui.button import Button
from guikit.gui.component import Component
from guikit.gui.kit import action_of, checked_labels, draw_box, split_lines
from guikit.gui.layout import HBox, Insets, VBox
from guikit.gui.popup import popups_of
from guikit.gui.properties import Observable
from guikit.gui.weak import CallbackSlot, weak_callback
from guikit.gui.window import Window, WindowStyle, section_of
from guikit.i18n.message import Msg
from guikit.input.actions import UIAction, is_press
from guikit.input.events import (
    ControllerButtonPressed,
    ControllerButtonReleased,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
)
from guikit.text.font import Font
from guikit.theme import Color, fields

if TYPE_CHECKING:
    from guikit.gui.root import Root
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.theme import Theme

_KEYS = (KeyPressed, KeyReleased, ControllerButtonPressed, ControllerButtonReleased)


@dataclass(frozen=True, eq=False)
class DialogStyle(WindowStyle):
    """How dialogs look: a rounded panel over a dimmed window.

    A window style (a Dialog is a Window: `grip` serves a resizable one; the title
    bar's own fills and the close button's colours go unused, the heading being its
    title bar) with the text's fonts and sizes. The buttons are ordinary Buttons (the
    [button] section).
    """

    section = "dialog"

    fill: Color = fields.color("@surface")
    border: Color | None = fields.color("@field_border")
    border_width: int = fields.pixels(1, 0, 16)
    corner_radius: int = fields.pixels(10, 0, 64)
    padding: tuple[int, int] = fields.padding((28, 22))
    spacing: int = fields.pixels(16, 0, 256)
    button_spacing: int = fields.pixels(12, 0, 256)
    backdrop: Color = fields.color("#00000099")
    title_font: Font = fields.font("default-bold")
    title_size: int = fields.text_size(24)
    title_color: Color = fields.color("@text_bright")
    text_font: Font = fields.font()
    text_size: int = fields.text_size(18)
    text_color: Color = fields.color("@surface_text")
    line_gap: int = fields.pixels(4, 0, 64)
    text_width: int = fields.pixels(440, 40, 4096)
    min_width: int = fields.pixels(300, 0, 4096)
    window_margin: int = fields.pixels(12, 0, 256)
    """The least room the dialog leaves to the window's edges: in a window (or at a text
    size) that has less, its text wraps narrower and its buttons stack."""


SHRINK_STEPS = (1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.25)
"""What a Dialog multiplies its text sizes by, in turn, until it fits the window's height
(the theme's sizes first; a quarter of them at the least: a theme scaled up four times,
its text as the unscaled theme's)."""


def _shrunk(size: int, factor: float, theme: Theme) -> int:
    """Text `size` times `factor`, not below the theme's smallest text size (nor above
    `size`)."""
    if factor >= 1.0:
        return size
    return max(min(size, theme.text_limits[0]), round(size * factor))


class _TextBlock(Component):
    """The title or the message: text wrapped to the width its Dialog gives it (`wrap`):
    the style's, the buttons' row's, or the narrower room the window leaves."""

    text = Observable("", convert=str, layout=True, localized=True)
    _text: str  # the value behind `text`

    def __init__(self, text: str | Msg, role: str) -> None:
        super().__init__()
        self.text = text
        self._role = role
        self.wrap: float | None = None  # the width its Dialog wraps it at, once measured
        self.shrink = 1.0  # likewise: what the text size is multiplied by

    @property
    def is_selectable(self) -> bool:
        return False

    def _look(self, theme: Theme) -> tuple[Font, int, Color, DialogStyle]:
        style = theme.style(DialogStyle, section_of(self, "dialog"))
        if self._role == "title":
            font, size, color = style.title_font, style.title_size, style.title_color
        else:
            font, size, color = style.text_font, style.text_size, style.text_color
        return font, _shrunk(size, self.shrink, theme), color, style

    def lines(self, theme: Theme) -> list[str]:
        """The text's lines, wrapped at `wrap` (the style's text width until its Dialog
        measures it)."""
        font, size, _color, style = self._look(theme)
        width = style.text_width if self.wrap is None else self.wrap
        return split_lines(self._text, width,
                           lambda line: font.measure(line, size)[0])

    def measure(self, theme: Theme) -> tuple[float, float]:
        font, size, _color, style = self._look(theme)
        lines = self.lines(theme)
        widest = max(font.measure(line, size)[0] for line in lines)
        line_height = font.metrics(size).box_height + style.line_gap
        return float(widest), float(len(lines) * line_height - style.line_gap)

    def draw(self, renderer: Renderer) -> None:
        font, size, color, style = self._look(renderer.theme)
        x, y = self._position
        line_height = font.metrics(size).box_height + style.line_gap
        for row, line in enumerate(self.lines(renderer.theme)):
            if line:
                renderer.text(line, (round(x), round(y + row * line_height)), font=font,
                              size=size, color=color)


class _ButtonRow(HBox):
    """The dialog's buttons side by side, or one above the other (`stacked`: a window too
    narrow for the row), each then as wide as the dialog."""

    def __init__(self) -> None:
        super().__init__(justify="center")
        self.stacked = False

    def side_by_side_width(self) -> float:
        """The width the buttons need side by side."""
        widths = [child.preferred_size[0] for child in self._laid_out()]
        return sum(widths) + self._spacing * max(0, len(widths) - 1)

    def stack(self, stacked: bool) -> bool:
        """Lay the buttons out in a column (True) or a row; whether that changed."""
        if stacked == self.stacked:
            return False
        self.stacked = stacked
        # A VBox's arrangement, buttons stretched across; read while measuring, so
        # stored without a re-layout notice (the dialog is measuring).
        self._axis = 1 if stacked else 0
        self.__dict__["_align"] = "stretch" if stacked else "start"
        self._preferred = None
        self._layout_dirty = True
        return True


class Dialog(Window):
    """A modal message box: title, text and buttons; answered once per opening.

    A Dialog is a `Window` shown modally (``Window.open(modal=True)``): its title bar
    is the heading's row (the top padding strip when there is no title), which drags
    it. Its defaults differ from a Window's: not resizable (its text and buttons size
    it), movable, and closable meaning that Escape / B chooses the cancel button (it
    draws no close button: the cancel button is that button). Until it is dragged it
    stays centred in the window, also when the window is resized; once dragged it
    stays where it was put (and on screen). It never gets bigger than the window less
    the style's `window_margin`: its text wraps narrower and its buttons stack, then
    its texts shrink (`SHRINK_STEPS`) while it is still too tall or too wide.

    Args:
        title: the heading ("" for none).
        text: the message, wrapped to the style's `text_width` or the buttons' row,
            whichever is wider (newlines kept).
        buttons: the button labels, left to right; at least one.
        on_choice: called with the chosen label once the dialog has closed (held weakly
            when a bound method).
        cancel: the label Escape and B choose (one of `buttons`); None: the last one.
        closable: Escape / B choose `cancel`; False: only a button answers.
        movable: the heading's row drags the dialog.
        resizable: the edges resize it (never below the size its content needs).

    Raises:
        TypeError: when buttons is not a sequence of strings or a callback is not callable.
        ValueError: when buttons is empty, holds a label twice, or cancel is not a button.
    """

    family = "overlay"
    style_section = "dialog"
    on_choice = CallbackSlot()

    def style(self, theme: Theme) -> DialogStyle:
        """This dialog's style in `theme` (its `style_section`)."""
        return theme.style_for(self, DialogStyle)

    def __init__(self, title: str | Msg, text: str | Msg,
                 buttons: Sequence[str | Msg] = ("OK",), *,
                 on_choice: Callable[[Any], object] | None = None,
                 cancel: str | Msg | None = None, closable: bool = True,
                 movable: bool = True, resizable: bool = False,
                 min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None) -> None:
        labels = checked_labels(buttons, "buttons")
        if len(set(labels)) != len(labels):
            raise ValueError(f"buttons must have different labels, got {list(labels)!r}")
        if cancel is None:
            cancel = labels[-1]
        elif cancel not in labels:
            raise ValueError(f"cancel {cancel!r} is not one of the buttons {list(labels)!r}")
        self._title_block = _TextBlock("", "title")  # Window's init sets its text
        self._column = VBox(align="start")
        super().__init__(title, self._column, closable=closable, movable=movable,
                         resizable=resizable, min_size=min_size, max_size=max_size)
        self._close_button.visible = False  # Escape / B and the cancel button close it
        self.anchor = "center"  # centred in the window until it is dragged
        self._column.pack(self._title_block)
        self._text_block = self._column.pack(_TextBlock(text, "text"))
        self._title_block.visible = bool(self._title_block.text)
        self._text_block.visible = bool(self._text_block.text)
        self._row = _ButtonRow()
        self._column.pack(self._row, align="stretch")
        self._buttons: list[Button] = []
        # The answers as given (a Msg stays a Msg: on_choice gets what the caller gave).
        self._answers = labels
        for label in labels:
            button = Button(label, on_click=weak_callback(self.choose, label))
            self._buttons.append(self._row.pack(button))
        self.on_choice = on_choice
        self.cancel_label = cancel
        self.choice: str | Msg | None = None
        self._styled_for: Theme | None = None
        self._given_sizes: dict[int, int | None] = {}  # button -> its own text size

    # -- what it holds --------------------------------------------------------------------

    @classmethod
    def example(cls) -> Dialog:
        """A typical dialog (closed)."""
        return cls("Quit?", "Unsaved progress will be lost.", ("Quit", "Stay"))

    @property
    def title(self) -> str:
        """The heading (a str, or a guikit.i18n.Msg to set it)."""
        return self._title_block.text

    @title.setter
    def title(self, value: str | Msg) -> None:
        self._title_block.text = value
        self._title_block.visible = bool(self._title_block.text)

    @property
    def text(self) -> str:
        """The message."""
        return self._text_block.text

    @property
    def buttons(self) -> tuple[Button, ...]:
        """The Buttons, left to right."""
        return tuple(self._buttons)

    @property
    def labels(self) -> tuple[str, ...]:
        """The button labels, left to right."""
        return tuple(button.text for button in self._buttons)

    def message_lines(self, theme: Theme | None = None) -> list[str]:
        """The message as it is wrapped on screen."""
        return self._text_block.lines(theme or self.layout_theme)

    def pack(self, component: Any, **options: Any) -> Any:
        """Add a component under the buttons (a Dialog's column takes more widgets)."""
        return self._column.pack(component, **options)

    # -- opening and answering --------------------------------------------------------------

    def open(self, *, over: Component | Root, modal: bool = True) -> Dialog:
        """Show the dialog modally above `over`'s whole GUI tree, focus on the first button.

        Args:
            over: the GUI root the dialog covers (a Root, or any component of its tree).
            modal: must stay True (a Dialog is always modal).

        Returns:
            The dialog.

        Raises:
            TypeError: when `over` is not a Component inside a Container tree.
            ValueError: when the dialog is open already, or `modal` is False.
        """
        from guikit.gui.root import Root

        host = over.content if isinstance(over, Root) else over
        if not isinstance(host, Component):
            raise TypeError(f"open(over=...) needs a GUI root (a Container), got {over!r}")
        if not modal:
            raise ValueError("a Dialog is always modal; use a Window for a modeless panel")
        if self.is_open:
            raise ValueError(f"{self!r} is open already")
        popups_of(host)  # a TypeError when `over` is in no tree
        self.choice = None
        self._apply_style(self.layout_theme if self.theme else host.layout_theme)
        super().open(over=host, modal=True)
        self._buttons[0].grab_focus()
        return self

    def choose(self, label: str | Msg) -> None:
        """Answer with `label` (as its button does): close, then call `on_choice(label)`.

        Only the first answer of an opening counts; a closed dialog ignores this.

        Raises:
            ValueError: when `label` is not one of the buttons.
        """
        label = self._answer_for(label)
        if not self.is_open or self.choice is not None:
            return
        self.choice = label
        self.close()
        callback = self.on_choice
        if callback is not None:
            callback(label)

    def _answer_for(self, label: Any) -> Any:
        """The answer `label` names: one as given, or a button's text as shown."""
        if label in self._answers:
            return label
        for answer, shown in zip(self._answers, self.labels, strict=True):
            if label == shown:
                return answer
        raise ValueError(f"{label!r} is not one of the buttons {list(self.labels)!r}")

    def _modal_backdrop(self) -> None:
        return None  # drawn by `draw`, in the theme it is drawn with

    def _centre(self, window: tuple[float, float]) -> None:
        # Centred by its anchor until dragged; a dragged dialog is kept on the screen.
        if self.anchor is None:
            self.move_to(*self.rect[:2])

    def start_gesture(self, event: MouseButtonPressed) -> bool:
        """Begin a drag (or resize); the dialog stops following the window's centre."""
        if not super().start_gesture(event):
            return False
        if self.anchor is not None:
            x, y, _width, _height = self.rect
            self.anchor = None
            self.position = (x, y)
        return True

    # -- events ---------------------------------------------------------------------------

    def on_event(self, event: Event) -> bool:
        """Escape or B chooses the cancel button when closable (on the release; the press
        is kept); a dialog that is not closable keeps both."""
        if isinstance(event, _KEYS) and action_of(self, event) is UIAction.CANCEL:
            if self.closable and not is_press(event):
                self.choose(self.cancel_label)
            return True
        return super(Window, self).on_event(event)

    # -- layout and drawing ---------------------------------------------------------------

    def _apply_style(self, theme: Theme) -> None:
        if theme is self._styled_for:
            return
        self._styled_for = theme
        style = theme.style(DialogStyle, self.style_section)
        # Read while measuring: stored without a re-layout notice (layout is running).
        self._column.__dict__["_spacing"] = float(style.spacing)
        self._row.__dict__["_spacing"] = float(style.button_spacing)

    @property
    def smallest(self) -> tuple[float, float]:
        """The least size a resize leaves: `min_size`, else what its content needs."""
        if self._own_min is not None:
            return (float(self._own_min[0]), float(self._own_min[1]))
        return self.measure(self.layout_theme)

    def title_bar_rect(self) -> tuple[float, float, float, float]:
        """The heading's row (the top padding and the title), in window pixels."""
        x, y, width, _height = self.rect
        top = self.content_insets(self.layout_theme)[1]
        if self._title_block.visible:
            top += self._title_block.size[1]
        return x, y, width, top

    def content_insets(self, theme: Theme) -> Insets:
        """The style's padding."""
        pad_x, pad_y = theme.style(DialogStyle, self.style_section).padding
        return float(pad_x), float(pad_y), float(pad_x), float(pad_y)

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The column's size plus the padding, at least the style's min_width wide; fitted
        to the window first (`_fit_room`)."""
        self._apply_style(theme)
        room = self._fit_room(theme)
        left, top, right, bottom = self.content_insets(theme)
        width, height = self._column.preferred_size
        least = min(float(self.style(theme).min_width), room + left + right)
        return max(width + left + right, least), height + top + bottom

    def _room(self, theme: Theme) -> tuple[float, float]:
        """How big the column may be: the window less the style's margins and the padding
        (unbounded while the window's size is not known)."""
        window = self.window_size
        if window is None:
            return math.inf, math.inf
        margin = self.style(theme).window_margin
        left, top, right, bottom = self.content_insets(theme)
        return (max(1.0, window[0] - 2 * margin - left - right),
                max(1.0, window[1] - 2 * margin - top - bottom))

    def _fit_room(self, theme: Theme) -> float:
        """Keep the dialog within the window (a small window, a large text size): the text
        wraps narrower and the buttons stack to fit its width, and then, while it is
        taller than the window or still wider (a caption or a word longer than the room),
        every text shrinks a step (`SHRINK_STEPS`); returns the width of the room."""
        width, height = self._room(theme)
        for factor in SHRINK_STEPS:
            self._fit_width(theme, width, factor)
            # Wider too: a stacked button's caption (or a word) wider than a portrait
            # window's room at the theme's size.
            column_width, column_height = self._column.preferred_size
            if column_height <= height and column_width <= width:
                break
        return width

    def _fit_width(self, theme: Theme, room: float, factor: float) -> None:
        """The texts at `factor` of their sizes, the buttons side by side when they fit in
        `room`, else stacked, and the texts wrapped at the style's `text_width`, or at the
        buttons' row when it is wider (the dialog is that wide anyway: "lost." on a line
        of its own under a wide row reads as a mistake), within `room`."""
        changed = False
        for button in self._buttons:
            changed |= self._shrink_button(button, theme, factor)
        if changed:
            self._row._preferred = None
            self._row._layout_dirty = True
        row = self._row.side_by_side_width()
        changed |= self._row.stack(row > room)
        widest = max(float(self.style(theme).text_width), 0.0 if self._row.stacked else row)
        wrap = min(room, widest)
        for block in (self._title_block, self._text_block):
            if block.wrap != wrap or block.shrink != factor:
                block.wrap, block.shrink = wrap, factor
                block._preferred = None
                changed = True
        if changed:  # measured during the dialog's own measure: no notices, just stale
            self._column._preferred = None
            self._column._layout_dirty = True

    def _shrink_button(self, button: Button, theme: Theme, factor: float) -> bool:
        """A button's caption at `factor` of its size (the one it was given, else the
        theme's); whether that changed it."""
        given = self._given_sizes.setdefault(id(button), button.text_size)
        size = given if factor >= 1.0 else _shrunk(given or button.style(theme).text_size,
                                                   factor, theme)
        if size == button.text_size:
            return False
        button.__dict__["_text_size"] = size  # quietly: the dialog is measuring
        button._preferred = None
        button.invalidate()
        return True

    def invalidate_placement(self) -> None:
        """Placed in a window of another size: measured again too (its room changed)."""
        self._preferred = None
        super().invalidate_placement()

    def arrange(self) -> None:
        """The column fills the dialog inside the padding (no close button)."""
        left, top, right, bottom = self.content_insets(self.layout_theme)
        width, height = self._size
        self._close_button._apply_rect(0.0, 0.0, 0.0, 0.0)
        self._column._apply_rect(left, top, max(0.0, width - left - right),
                                 max(0.0, height - top - bottom))

    def draw(self, renderer: Renderer) -> None:
        """The veil over the window, then the panel and its content (in the drawn theme)."""
        if self.theme is None and renderer.theme is not self._styled_for:
            self._apply_style(renderer.theme)
            self.remeasure()
        if self.is_open:
            backdrop = renderer.theme.style(DialogStyle, self.style_section).backdrop
            renderer.fill_rect((0.0, 0.0, *renderer.size), backdrop)
        super().draw(renderer)

    def draw_background(self, renderer: Renderer) -> None:
        """The rounded panel, in the dialog's own coordinates."""
        style = renderer.theme.style(DialogStyle, self.style_section)
        width, height = self._size
        draw_box(renderer, (0.0, 0.0, width, height), style.fill, border=style.border,
                 border_width=style.border_width, radius=style.corner_radius)

    def __repr__(self) -> str:
        return f"<Dialog {self.title!r} {list(self.labels)!r}>"


__all__ = ["Dialog", "DialogStyle"]
