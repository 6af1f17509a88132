"""The "settings" state: Controls, Graphics, Audio and Accessibility tabs.

Controls is the rebinding list (`states.controls_page`); Graphics and Audio are
rows of sliders, check boxes, selectors and a drop-down (`states.settings_pages`;
Accessibility is `states.accessibility_page`)
whose every change applies at once and is saved (`demo.game.settings_apply`).
Q/E (the shoulder buttons on a gamepad) switch tabs, the arrows (D-pad) move
and change, Return (A) chooses, Escape (B) goes back to where Settings was
opened from: the Menu or the Pause screen. Each page scrolls when the window is
too small for it.
"""

from __future__ import annotations

import math
from typing import Any

from guikit import Button, HBox, Label, ScrollView, Tabs, VBox
from guikit.actions import UIAction, is_press
from guikit.events import (
    ControllerButtonPressed,
    ControllerButtonReleased,
    Event,
    KeyPressed,
    KeyReleased,
    Resized,
)
from guikit.i18n import N_, Msg

from . import look
from .accessibility_page import AccessibilityPage
from .base import DemoScreen
from .common import weak_callback
from .controls_page import (
    CANCEL_BUTTON,
    CANCEL_KEY,
    WAITING_BUTTON_TEXT,
    WAITING_TEXT,
    ControlsPage,
)
from .logic import actions
from .settings_pages import AudioPage, GraphicsPage, weak_handler

Action = actions.Action

NOTICE_SECONDS = 4.0
"""How long a notice ("Move Left is now on D") stays up."""

TAB_TITLES = (N_("Controls"), N_("Graphics"), N_("Audio"), N_("Accessibility"))
HINTS = {
    "Controls": N_("Return or A: rebind   Q/E or LB/RB: tabs   Escape or B: back"),
    "Graphics": N_("Left/Right: change   Q/E or LB/RB: tabs   Escape or B: back"),
    "Audio": N_("Left/Right: change   Q/E or LB/RB: tabs   Escape or B: back"),
    "Accessibility": N_("Left/Right: change   Q/E or LB/RB: tabs   Escape or B: back"),
}
SHORT_HINT = N_("Q/E: tabs   Esc/B: back")
"""The hint when the window is too narrow for the long one."""
TEXT_CUTS = (1.0, 0.85, 0.7, 0.6, 0.5)
"""What the screen multiplies the player's text size by, in turn, while its page gets less
than `MIN_PAGE_SHARE` of the window (never below the text at 100%)."""
MIN_PAGE_SHARE = 0.4
"""The share of the window's height the page keeps at the least: at 320x180 and a text
size of 200% the tabs, the hint line and the footer left the page 15 to 40 px, one row
or a strip of one."""

COMPACT_HEIGHT = 400
"""Below this window height the screen drops its heading."""


class SettingsState(DemoScreen):
    """Tabs of settings; the states below see no events.

    Attributes:
        tabs: the Tabs (`tabs.selected_index`: 0 Controls, 1 Graphics, 2 Audio,
            3 Accessibility).
        controls: the Controls page (`states.controls_page.ControlsPage`).
        graphics: the Graphics page; audio: the Audio page; accessibility: the
            Accessibility page (`states.accessibility_page.AccessibilityPage`).
        binding_buttons, key_labels, button_labels, reset_button: the Controls page's.
        back_button: leaves the screen.
        notice: the text of the notice shown now ("" when none).
    """

    # Hovering a setting for half a second explains it (the pages' rows say what).
    tooltips_enabled = True
    _text_cut = 1.0
    _page_height = 0

    def relayout(self) -> None:
        """Lay out as every screen; where the page is left less than `MIN_PAGE_SHARE` of the
        window (a small window, a large text size), again with less of the player's text
        size (`TEXT_CUTS`, down to 100%): the settings are what the screen is for."""
        least = 1 / max(1.0, look.text_factor(self.window_size[1]))
        for cut in TEXT_CUTS:
            self._text_cut = max(cut, least)
            super().relayout()
            if self._page_height >= MIN_PAGE_SHARE * self.window_size[1] or cut <= least:
                break
        self._rest_views()

    def _rest_views(self) -> None:
        """Every page at its top, then the shown one scrolled just enough to show the
        focus: an offset kept from a smaller layout (the first, or a cut one) left the
        Controls page's header row cut in half at the view's top edge."""
        for view in self._views:
            view.scroll_offset = 0
        focused = self.gui.focused
        if focused is not None:
            self.tabs.page.scroll_into_view(focused)

    def text_factor_for(self, size: tuple[int, int]) -> float:
        """The theme's text factor (`DemoScreen`), times the cut `relayout` chose."""
        factor = super().text_factor_for(size)
        return max(min(factor, 1.0), round(factor * self._text_cut, 2))

    def text_px(self, design_size: float) -> int:
        """The screen's own text (`DemoScreen`), times the cut `relayout` chose."""
        size = super().text_px(design_size)
        return max(min(size, look.MIN_TEXT_SIZE), round(size * self._text_cut))

    def make_root(self) -> VBox:
        """A column from the top of the window: the pages take what room is left."""
        return VBox(anchor="top", align="center")

    def build(self) -> None:
        """The heading, the three pages in Tabs, the notice line and the footer."""
        context = self.context
        self.notice = ""
        self._notice_left = 0.0
        self._back_armed = False
        self.controls = ControlsPage(context, weak_handler(self._show_notice))
        self.graphics = GraphicsPage(context, weak_handler(self._saved))
        self.audio = AudioPage(context, weak_handler(self._saved))
        self.accessibility = AccessibilityPage(context, weak_handler(self._saved))
        self.binding_buttons = self.controls.binding_buttons
        self.key_labels = self.controls.key_labels
        self.button_labels = self.controls.button_labels
        self.reset_button = self.controls.reset_button
        self.heading = self.root.pack(look.heading(context, Msg("Settings")))
        self._views = [ScrollView(page.widget, size=(1, 1))
                       for page in self._pages]
        self.tabs = self.root.pack(Tabs(list(zip(map(Msg, TAB_TITLES), self._views, strict=True)),
                                        on_change=self._tab_changed))
        self.notice_label = self.root.pack(Label("", font=look.font(context)))
        self.footer = self.root.pack(HBox(justify="center"))
        self.footer.pack(self.reset_button)
        self.back_button = self.footer.pack(Button(Msg("Back"),
                                                   on_click=weak_callback(self._back)))
        self.binding_buttons[next(iter(self.binding_buttons))].grab_focus()

    # -- what the tests and the tour read -------------------------------------------------

    @property
    def container(self) -> Any:
        """The Controls page's grid of rows."""
        return self.controls.grid

    @property
    def waiting_action(self) -> Action | None:
        """The action waiting for its new key, or None."""
        return self.controls.waiting_action

    @property
    def _pages(self) -> tuple[Any, ...]:
        return self.controls, self.graphics, self.audio, self.accessibility

    @property
    def page(self) -> Any:
        """The page object shown now (ControlsPage, GraphicsPage, AudioPage or
        AccessibilityPage)."""
        return self._pages[self.tabs.selected_index]

    # -- notices ----------------------------------------------------------------------------

    def _show_notice(self, text: str | Msg) -> None:
        self.notice = str(text)
        self._notice_left = NOTICE_SECONDS
        self.notice_label.text = text
        self.notice_label.color = self.colors.accent
        self._fit_line()

    def _fit_line(self) -> None:
        """The notice (or hint) line at its size, smaller (down to 9 px) where it is too wide."""
        width = self.window_size[0]
        label = self.notice_label
        label.text_size = self.text_px(16)
        while label.preferred_size[0] > width * 0.98 and label.text_size > look.MIN_TEXT_SIZE:
            label.text_size -= 1

    def _saved(self, saved: bool) -> None:
        if not saved:
            self._show_notice(Msg("Could not save the settings (they apply until you quit)"))

    def _show_hint(self) -> None:
        hint = HINTS[TAB_TITLES[self.tabs.selected_index]]
        label = self.notice_label
        label.text = Msg(hint)
        label.color = self.colors.subtle
        label.text_size = self.text_px(16)
        if label.preferred_size[0] > self.window_size[0] * 0.96:
            label.text = Msg(SHORT_HINT)
        self._fit_line()

    def _tab_changed(self, index: int) -> None:
        self.reset_button.visible = index == 0
        # A setting shown on two tabs (Reduce motion: Graphics and Accessibility) reads
        # the same on both: the page coming up shows the settings as they are now.
        refresh = getattr(self.page, "refresh", None)
        if callable(refresh):
            refresh()
        if not self.notice:
            self._show_hint()

    # -- the state ----------------------------------------------------------------------------

    def _back(self) -> None:
        self.request_stack_pop(look.BACK, look.SLIDE_SECONDS)

    def handle_event(self, event: Event) -> bool:
        """Rebind, go back on Escape or B let go, or let the widgets have the event.

        Never passes it down (but a Resized). Escape or B that closes an open drop-down
        stays there: only a press seen with nothing open arms the way back.
        """
        if isinstance(event, Resized):
            return super().handle_event(event)
        if self.waiting_action is not None:
            self.controls.handle_while_waiting(event, self.gui)
            return False
        if _is_back(event, pressed=True) and not event.repeat:  # type: ignore[union-attr]
            self._back_armed = not self.gui.has_popups
            if self._back_armed:
                return False
        elif _is_back(event, pressed=False) and self._back_armed:
            self._back_armed = False
            self._back()
            return False
        if not self.gui.has_popups and self._switch_tab(event):
            return False
        return super().handle_event(event)

    def _switch_tab(self, event: Event) -> bool:
        """Q/E and the shoulder buttons switch tabs from anywhere on the screen.

        Taken before the widgets see them: a focused slider would read a shoulder
        button as a big step, and here the tabs come first.
        """
        step = {UIAction.NEXT_TAB: 1, UIAction.PREVIOUS_TAB: -1}.get(
            self.gui.actions.action_for(event))  # type: ignore[arg-type]
        if step is None:
            return False
        if is_press(event):
            count = len(self.tabs.titles)
            self.tabs.selected_index = (self.tabs.selected_index + step) % count
        return True

    def update(self, dt: float) -> bool:
        """Let the notice time out, and the tooltips' hover clock run."""
        super().update(dt)
        if self._notice_left > 0.0:
            self._notice_left -= dt
            if self._notice_left <= 0.0 and self.waiting_action is None:
                self.notice = ""
                self._show_hint()
        return True

    def needs_redraw(self) -> bool:
        """True: a notice times out and a tooltip shows by the clock."""
        return True

    # -- layout and drawing -------------------------------------------------------------------

    def layout_for(self, size: tuple[int, int]) -> None:
        """The pages as large as the window leaves them, the footer clear of its edge."""
        super().layout_for(size)
        look.paint(self.colors, *self._views)  # the pages not shown are not under root
        width, height = size
        self.graphics.refresh()
        self.graphics.show_window_size(_window_units(self.context, size))
        gap = self.px(10)
        self.root.spacing = gap
        self.root.padding = (0, self.px(12), 0, 0)
        self.heading.text_size = self.text_px(40)
        # A short window keeps its rows for the settings: the tabs say where we are.
        self.heading.visible = height >= COMPACT_HEIGHT
        self.notice_label.text_size = self.text_px(16)
        self.footer.spacing = self.px(20)
        self._fit_footer(width - 2 * look.edge_margin(height))
        page_width = max(1, min(width - 2 * self.px(16), self.px(820)))
        # Four tabs in a long language are wider than a small window: they squeeze their
        # padding to the page's width rather than run off the window.
        self.tabs.bar.max_size = (page_width, 10_000)
        self.controls.fit(self, page_width)
        self.graphics.fit(self, page_width)
        self.audio.fit(self, page_width)
        self.accessibility.fit(self, page_width)
        if not self.notice:
            self._show_hint()
        heading = self.heading.preferred_size[1] + gap if self.heading.visible else 0
        used = (self.root.padding[1] + heading
                + self.tabs.bar.preferred_size[1] + self.tabs.spacing
                + self.notice_label.preferred_size[1] + self.back_button.size[1]
                + 2 * gap + self.px(14))
        page_height = max(1, height - round(used))
        self._size_pages(page_width, page_height)
        # The estimate above is only that (the Tabs' own gaps): measure where the footer
        # ended up and give the pages less, so the buttons keep their margin from the
        # bottom edge (flush against it, they read as cut off).
        self.root.layout()
        bottom = self.footer.absolute_position[1] + self.footer.size[1]
        excess = bottom - (height - look.edge_margin(height))
        if excess > 0 and page_height > 1:
            page_height = max(1, page_height - math.ceil(excess))
            self._size_pages(page_width, page_height)
        self._page_height = page_height

    def _fit_footer(self, room: float) -> None:
        """Reset and Back at their design size, or in a window (or at a text size) where
        the two are wider than `room`, only as wide as their captions, their text smaller
        (down to `look.MIN_TEXT_SIZE`) if they still are."""
        buttons = [self.reset_button, self.back_button]  # both: the worst case, every tab
        size = self.text_px(19)
        while True:
            needs = []
            for button in buttons:
                button.text_size = size
                needs.append(button.measure(self.theme))
            widths = [max(self.px(220), need_w) for need_w, _h in needs]
            gaps = self.footer.spacing * max(0, len(buttons) - 1)
            if sum(widths) + gaps > room:
                widths = [need_w for need_w, _h in needs]
            if sum(widths) + gaps <= room or size <= look.MIN_TEXT_SIZE:
                break
            size -= 1
        for button, width, (_w, need_h) in zip(buttons, widths, needs, strict=True):
            button.size = (width, max(self.px(44), need_h))

    def _size_pages(self, width: int, height: int) -> None:
        """Every page's view the same size (the Tabs are as tall as their tallest page)."""
        for view in self._views:
            view.size = (width, height)

    def draw_background(self, renderer: Any) -> None:
        """The gradient, and the panel behind the page shown."""
        super().draw_background(renderer)
        view = self.tabs.page
        (left, top), (view_width, view_height) = view.absolute_position, view.size
        margin = self.px(8)
        renderer.fill_rect((left - margin, top - margin, view_width + 2 * margin,
                            view_height + 2 * margin), self.colors.page)


def _window_units(context: Any, frame: tuple[int, int]) -> tuple[int, int]:
    """The window's size in screen units (what Resolution means), else the `frame`'s."""
    window = getattr(getattr(context, "app", None), "window", None)
    size = getattr(window, "window_size", None)
    if size and min(size) >= 1:
        return int(size[0]), int(size[1])
    return frame


def _is_back(event: Event, *, pressed: bool) -> bool:
    """Escape or B, pressed (`pressed`) or let go."""
    if isinstance(event, KeyPressed if pressed else KeyReleased):
        return event.key == CANCEL_KEY  # type: ignore[union-attr]
    kind = ControllerButtonPressed if pressed else ControllerButtonReleased
    return isinstance(event, kind) and event.button == CANCEL_BUTTON  # type: ignore[union-attr]


__all__ = ["HINTS", "NOTICE_SECONDS", "TAB_TITLES", "WAITING_BUTTON_TEXT", "WAITING_TEXT",
           "SettingsState"]
