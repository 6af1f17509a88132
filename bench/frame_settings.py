"""The same settings screen built with guikit and with pygame_gui, for bench/gui_frame.py.

At 1024x640: a Tabs (pygame_gui: UITabContainer) whose first page holds a Slider,
a Checkbox, a Dropdown, a Selector (pygame_gui has none: a label between two
arrow buttons, which is how one looks), a TextInput and a status Label, each
row with its caption; beside it a ListView of 1,000 rows (UISelectionList); and
a Dialog, opened only in the "dialog" case (guikit's is modal, so the other
cases could not drag the slider with it open).

The cases change the same thing in both libraries, through each library's own
input where it has one:

* unchanged: nothing happens;
* slider: the slider's thumb dragged with the mouse, a step every frame;
* label: the status Label's text changes every frame;
* hover: the pointer moves onto the next visible list row every frame;
* dialog: the dialog open over the screen, nothing changing.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

WIDTH, HEIGHT = 1024, 640
CASES = ("unchanged", "slider", "label", "hover", "dialog")
ROWS = 1000
LIST_X, LIST_Y, LIST_W, LIST_H, ROW_H = 640, 40, 340, 560, 28
TABS_X, TABS_Y, TABS_W, TABS_H = 40, 40, 560, 560
CAPTION_W, CONTROL_W, CONTROL_H, ROW_GAP = 170, 300, 36, 18
# The slider's row in the page (its thumb is dragged along this line).
SLIDER_ROW = 0
DRAG_STEPS = 40
BACKGROUND = (24, 28, 38)


def row_item(index: int) -> str:
    """The text of list row `index`."""
    return f"Saved game {index + 1:04d}"


def status_text(frame: int) -> str:
    """The status Label's text in frame `frame` (about 30 characters)."""
    return f"Autosave in {frame % 600 / 10:05.1f} s, slot {frame % 7 + 1}"


def drag_x(frame: int, left: float, width: float) -> float:
    """Where the pointer is along the slider in frame `frame` (back and forth)."""
    step = frame % (2 * DRAG_STEPS)
    if step >= DRAG_STEPS:
        step = 2 * DRAG_STEPS - step
    return left + 8 + (width - 16) * step / DRAG_STEPS


def hover_point(frame: int, visible_rows: int) -> tuple[float, float]:
    """The pointer on the next visible list row."""
    row = frame % max(1, visible_rows - 1)
    return LIST_X + LIST_W / 2, LIST_Y + 8 + row * ROW_H + ROW_H / 2


# -- guikit ---------------------------------------------------------------------------------


class GuikitScreen:
    """The screen in guikit, and what each case does to it a frame."""

    def __init__(self) -> None:
        from guikit import (
            Checkbox,
            Container,
            Dropdown,
            HBox,
            Label,
            ListView,
            Selector,
            Slider,
            Tabs,
            TextInput,
            VBox,
        )

        self.root = Container()
        self.root.window_size = (WIDTH, HEIGHT)
        page = VBox(spacing=ROW_GAP, padding=16)

        def row(caption: str, control: Any) -> Any:
            line = HBox(spacing=12, align="center")
            line.pack(Label(caption, size=16))
            line.pack(control)
            page.pack(line)
            return control

        self.slider = row("Music volume", Slider(0, 100, 40, step=1,
                                                 size=(CONTROL_W, CONTROL_H)))
        row("Vertical sync", Checkbox("On", True))
        row("Resolution", Dropdown(["1024x640", "1280x720", "1920x1080", "2560x1440"], 1,
                                   size=(CONTROL_W, CONTROL_H)))
        row("Quality", Selector(["Low", "Medium", "High", "Ultra"], 2,
                                size=(CONTROL_W, CONTROL_H)))
        row("Player name", TextInput("Player One", size=(CONTROL_W, CONTROL_H)))
        self.status = page.pack(Label(status_text(0), size=16))
        audio, controls = VBox(padding=16), VBox(padding=16)
        audio.pack(Label("Audio settings", size=16))
        controls.pack(Label("Controls", size=16))
        self.tabs = Tabs([("Video", page), ("Audio", audio), ("Controls", controls)],
                         position=(TABS_X, TABS_Y), size=(TABS_W, TABS_H))
        self.root.pack(self.tabs)
        self.list = self.root.pack(ListView([row_item(i) for i in range(ROWS)],
                                            row_height=ROW_H, size=(LIST_W, LIST_H),
                                            position=(LIST_X, LIST_Y)))
        self._dialog: Any = None
        self._dragging = False

    def _lay_out(self) -> None:
        self.root.layout()

    def prepare(self, case: str) -> Callable[[int], None] | None:
        """Get the screen ready for `case`; returns what to do each frame (None: nothing)."""
        from guikit import Dialog
        from guikit.events import MouseButtonPressed, MouseButtonReleased, MouseMoved

        self._lay_out()
        if self._dragging:
            x, y = self._slider_line()
            self.root.handle_event(MouseButtonReleased(x, y, 1))
            self._dragging = False
        if self._dialog is not None:
            self._dialog.close()
            self._dialog = None
        if case == "unchanged":
            return None
        if case == "label":
            def label(frame: int) -> None:
                self.status.text = status_text(frame)
            return label
        if case == "hover":
            def hover(frame: int) -> None:
                self.root.handle_event(MouseMoved(*hover_point(frame, self.list.visible_rows)))
            return hover
        if case == "slider":
            left, y = self._slider_line()
            width = self.slider.size[0]
            self.root.handle_event(MouseMoved(drag_x(0, left, width), y))
            self.root.handle_event(MouseButtonPressed(drag_x(0, left, width), y, 1))
            self._dragging = True
            start = self.slider.value

            def drag(frame: int) -> None:
                self.root.handle_event(MouseMoved(drag_x(frame + 1, left, width), y))

            drag(0)
            if self.slider.value == start or not self.slider.dragging:
                raise RuntimeError("guikit's slider did not follow the drag")
            return drag
        if case == "dialog":
            self._dialog = Dialog("Apply settings?", "The new resolution takes effect now.",
                                  ("Apply", "Cancel")).open(over=self.root)
            return None
        raise ValueError(case)

    def _slider_line(self) -> tuple[float, float]:
        x, y = self.slider.absolute_position
        return x, y + self.slider.size[1] / 2

    def draw(self, renderer: Any) -> None:
        """Draw the screen (the host cleared or filled the frame first)."""
        self.root.draw(renderer)


# -- pygame_gui -----------------------------------------------------------------------------


class PygameGuiScreen:
    """The screen in pygame_gui 0.6, and what each case does to it a frame."""

    def __init__(self) -> None:
        import pygame
        import pygame_gui
        from pygame_gui import elements as el

        rect = pygame.Rect
        self.pygame = pygame
        self.manager = pygame_gui.UIManager((WIDTH, HEIGHT))
        manager = self.manager
        self.tabs = el.UITabContainer(rect(TABS_X, TABS_Y, TABS_W, TABS_H), manager)
        video = self.tabs.add_tab("Video", "#video")
        self.tabs.add_tab("Audio", "#audio")
        self.tabs.add_tab("Controls", "#controls")
        page = self.tabs.get_tab_container(video)
        top = 50

        def place(index: int) -> tuple[Any, Any]:
            y = top + index * (CONTROL_H + ROW_GAP)
            return rect(16, y, CAPTION_W, CONTROL_H), rect(16 + CAPTION_W + 12, y, CONTROL_W,
                                                            CONTROL_H)

        captions = ("Music volume", "Vertical sync", "Resolution", "Quality", "Player name")
        spots = [place(i) for i in range(len(captions))]
        for caption, (label_rect, _) in zip(captions, spots, strict=True):
            el.UILabel(label_rect, caption, manager, container=page)
        self.slider = el.UIHorizontalSlider(spots[0][1], 40, (0, 100), manager, container=page)
        el.UICheckBox(spots[1][1].topleft, "On", manager, container=page, initial_state=True)
        el.UIDropDownMenu(["1024x640", "1280x720", "1920x1080", "2560x1440"], "1280x720",
                          spots[2][1], manager, container=page)
        x, y, w, h = spots[3][1]
        el.UIButton(rect(x, y, h, h), "<", manager, container=page)
        el.UILabel(rect(x + h, y, w - 2 * h, h), "High", manager, container=page)
        el.UIButton(rect(x + w - h, y, h, h), ">", manager, container=page)
        el.UITextEntryLine(spots[4][1], manager, container=page, initial_text="Player One")
        status_y = top + len(captions) * (CONTROL_H + ROW_GAP)
        self.status = el.UILabel(rect(16, status_y, CAPTION_W + 12 + CONTROL_W, CONTROL_H),
                                 status_text(0), manager, container=page)
        self.list = el.UISelectionList(rect(LIST_X, LIST_Y, LIST_W, LIST_H),
                                       [row_item(i) for i in range(ROWS)], manager)
        self._dialog: Any = None
        self._dragging = False

    def prepare(self, case: str, pump: Callable[[], None]) -> Callable[[int], None] | None:
        """Get the screen ready for `case` (`pump` runs a frame); returns the per-frame change."""
        pygame = self.pygame
        if self._dragging:
            pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONUP, button=1,
                                                 pos=pygame.mouse.get_pos(), touch=False))
            pump()
            self._dragging = False
        if self._dialog is not None:
            self._dialog.kill()
            self._dialog = None
            pump()
        if case == "unchanged":
            return None
        if case == "label":
            def label(frame: int) -> None:
                self.status.set_text(status_text(frame))
            return label
        if case == "hover":
            visible = LIST_H // ROW_H

            def hover(frame: int) -> None:
                x, y = hover_point(frame, visible)
                pygame.mouse.set_pos((round(x), round(y)))
            return hover
        if case == "slider":
            thumb = self.slider.sliding_button.rect
            left, width = self.slider.rect.x, self.slider.rect.width
            y = thumb.centery
            pygame.mouse.set_pos(thumb.center)
            pump()
            pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONDOWN, button=1,
                                                 pos=thumb.center, touch=False))
            pump()
            self._dragging = True
            start = self.slider.get_current_value()

            def drag(frame: int) -> None:
                pygame.mouse.set_pos((round(drag_x(frame + DRAG_STEPS // 2, left, width)), y))

            for frame in range(3):
                drag(frame)
                pump()
            if self.slider.get_current_value() == start:
                raise RuntimeError("pygame_gui's slider did not follow the drag")
            return drag
        if case == "dialog":
            from pygame_gui.windows import UIConfirmationDialog

            self._dialog = UIConfirmationDialog(
                self.pygame.Rect(312, 220, 400, 200), "The new resolution takes effect now.",
                self.manager, window_title="Apply settings?", action_short_name="Apply")
            pump()
            return None
        raise ValueError(case)
