"""Dialog: a modal message box with a title, wrapped text and a row of buttons.

Opened over a GUI tree (``dialog.open(over=root)``), it is a modal popup
(`guikit.gui.popup`): drawn above everything on a dimmed window, centred and kept
centred when the window is resized, and it takes all input until a button is
chosen. Focus starts on the first button and cannot leave the dialog (Tab, the
arrows and the D-pad move only between its buttons). Escape or controller B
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

import weakref
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui.button import Button
from guikit.gui.component import Component
from guikit.gui.kit import action_of, checked_labels, draw_box, split_lines
from guikit.gui.layout import HBox, Insets, VBox
from guikit.gui.popup import Popup, popups_of
from guikit.gui.properties import Observable
from guikit.gui.weak import CallbackSlot, weak_callback
from guikit.i18n.message import Msg
from guikit.input.actions import UIAction, is_press
from guikit.input.events import (
    ControllerButtonPressed,
    ControllerButtonReleased,
    KeyPressed,
    KeyReleased,
)
from guikit.text.font import Font
from guikit.theme import Color, Style, fields

if TYPE_CHECKING:
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.theme import Theme

_KEYS = (KeyPressed, KeyReleased, ControllerButtonPressed, ControllerButtonReleased)


@dataclass(frozen=True, eq=False)
class DialogStyle(Style):
    """How dialogs look: a rounded panel over a dimmed window.

    The buttons are ordinary Buttons (the [button] section).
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


class _TextBlock(Component):
    """The title or the message: text wrapped to the style's width."""

    text = Observable("", convert=str, layout=True, localized=True)
    _text: str  # the value behind `text`

    def __init__(self, text: str | Msg, role: str) -> None:
        super().__init__()
        self.text = text
        self._role = role

    @property
    def is_selectable(self) -> bool:
        return False

    def _look(self, theme: Theme) -> tuple[Font, int, Color, DialogStyle]:
        style = theme.style(DialogStyle, _section_of(self))
        if self._role == "title":
            return style.title_font, style.title_size, style.title_color, style
        return style.text_font, style.text_size, style.text_color, style

    def lines(self, theme: Theme) -> list[str]:
        """The text's lines, wrapped at the style's text width."""
        font, size, _color, style = self._look(theme)
        return split_lines(self._text, style.text_width,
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


def _section_of(component: Component) -> str:
    node: Any = component
    while node is not None:
        if isinstance(node, Dialog):
            return node.style_section
        node = node.parent
    return "dialog"


class Dialog(VBox):
    """A modal message box: title, text and buttons; answered once per opening.

    Args:
        title: the heading ("" for none).
        text: the message, wrapped to the style's `text_width` (newlines kept).
        buttons: the button labels, left to right; at least one.
        on_choice: called with the chosen label once the dialog has closed (held weakly
            when a bound method).
        cancel: the label Escape and B choose (one of `buttons`); None: the last one.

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
                 cancel: str | Msg | None = None, min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None) -> None:
        labels = checked_labels(buttons, "buttons")
        if len(set(labels)) != len(labels):
            raise ValueError(f"buttons must have different labels, got {list(labels)!r}")
        if cancel is None:
            cancel = labels[-1]
        elif cancel not in labels:
            raise ValueError(f"cancel {cancel!r} is not one of the buttons {list(labels)!r}")
        super().__init__(anchor="center", align="start", min_size=min_size, max_size=max_size)
        self._title_block = self.pack(_TextBlock(title, "title"))
        self._text_block = self.pack(_TextBlock(text, "text"))
        self._title_block.visible = bool(self._title_block.text)
        self._text_block.visible = bool(self._text_block.text)
        self._row = HBox(justify="center")
        self.pack(self._row, align="stretch")
        self._buttons: list[Button] = []
        # The answers as given (a Msg stays a Msg: on_choice gets what the caller gave).
        self._answers = labels
        for label in labels:
            button = Button(label, on_click=weak_callback(self.choose, label))
            self._buttons.append(self._row.pack(button))
        self.on_choice = on_choice
        self.cancel_label = cancel
        self.choice: str | Msg | None = None
        # Weak: the layer holds the open popup, and the popup holds this dialog.
        self._popup_ref: weakref.ref[Popup] | None = None
        self._styled_for: Theme | None = None

    # -- what it holds --------------------------------------------------------------------

    @classmethod
    def example(cls) -> Dialog:
        """A typical dialog (closed)."""
        return cls("Quit?", "Unsaved progress will be lost.", ("Quit", "Stay"))
    @property
    def title(self) -> str:
        """The heading."""
        return self._title_block.text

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

    # -- opening and answering --------------------------------------------------------------

    @property
    def is_open(self) -> bool:
        """Whether the dialog is shown (and taking all input)."""
        popup = None if self._popup_ref is None else self._popup_ref()
        return popup is not None and popup.is_open

    def open(self, *, over: Component) -> Dialog:
        """Show the dialog modally above `over`'s whole GUI tree, focus on the first button.

        Args:
            over: the GUI root the dialog covers (or any component in that tree).

        Returns:
            The dialog.

        Raises:
            TypeError: when `over` is not a Component inside a Container tree.
            ValueError: when the dialog is open already.
        """
        if not isinstance(over, Component):
            raise TypeError(f"open(over=...) needs a GUI root (a Container), got {over!r}")
        if self.is_open:
            raise ValueError(f"{self!r} is open already")
        layer = popups_of(over)
        self.choice = None
        self._apply_style(self.layout_theme if self.theme else over.layout_theme)
        popup = layer.open(self, modal=True, on_close=self._closed)
        self._popup_ref = weakref.ref(popup)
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

    def close(self) -> None:
        """Close without answering (on_choice is not called)."""
        popup = None if self._popup_ref is None else self._popup_ref()
        if popup is not None:
            popup.close()

    def _closed(self, _dismissed: bool) -> None:
        self._popup_ref = None

    # -- events ---------------------------------------------------------------------------

    def on_event(self, event: Event) -> bool:
        """Escape or B chooses the cancel button (on the release; the press is kept)."""
        if isinstance(event, _KEYS) and action_of(self, event) is UIAction.CANCEL:
            if not is_press(event):
                self.choose(self.cancel_label)
            return True
        return super().on_event(event)

    # -- layout and drawing ---------------------------------------------------------------

    def _apply_style(self, theme: Theme) -> None:
        if theme is self._styled_for:
            return
        self._styled_for = theme
        style = theme.style(DialogStyle, self.style_section)
        # Read while measuring: stored without a re-layout notice (layout is running).
        self.__dict__["_spacing"] = float(style.spacing)
        self._row.__dict__["_spacing"] = float(style.button_spacing)

    def content_insets(self, theme: Theme) -> Insets:
        """The style's padding."""
        pad_x, pad_y = theme.style(DialogStyle, self.style_section).padding
        return float(pad_x), float(pad_y), float(pad_x), float(pad_y)

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The column's size, at least the style's min_width wide."""
        self._apply_style(theme)
        width, height = super().measure(theme)
        return max(width, float(theme.style(DialogStyle, self.style_section).min_width)), height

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
