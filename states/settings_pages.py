"""The Graphics and Audio tabs of Settings: a name on the left, its widget on the right.

Every widget writes through `settings_apply.change`, so a setting takes effect
the moment it changes and the settings file is saved at once. A value the
widgets show is always read back from ``context.preferences``.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from guikit import Checkbox, Component, Dropdown, Label, Selector, Slider, VBox, i18n
from guikit.gui.layout import FormRow
from guikit.i18n import N_, Msg

from . import look
from .logic import language, preferences, settings_apply

if TYPE_CHECKING:
    from .base import DemoScreen

AO_QUALITIES, FPS_CAPS, RESOLUTIONS = (preferences.AO_QUALITIES, preferences.FPS_CAPS,
                                       preferences.RESOLUTIONS)

MODE_NAMES = {"ssao": "SSAO", "crytek": "Crytek", "gtao": "GTAO", "baked": N_("Baked (vertex)"),
              "aomap": N_("Baked (texture)"), "off": N_("Off")}
QUALITY_NAMES = {"low": N_("Low"), "medium": N_("Medium"), "high": N_("High")}
ON, OFF = N_("On"), N_("Off")


def weak_handler(method: Callable[..., Any], *args: Any) -> Callable[..., None]:
    """`method(*args, *values)` for a widget's callback, holding the method's object weakly.

    A widget holds a lambda strongly; a lambda over a page would keep the page (and the
    screen holding it) alive after the screen is popped.
    """
    weak_method = weakref.WeakMethod(method)  # type: ignore[arg-type]

    def call(*values: Any) -> None:
        bound = weak_method()
        if bound is not None:
            bound(*args, *values)

    return call


TOOLTIPS = {
    "language": N_("The language of every screen"),
    "ao_mode": N_("How ambient occlusion darkens creases: screen-space (ssao, crytek, gtao), "
                  "baked per vertex or into texture maps, or off"),
    "ao_quality": N_("More AO samples: smoother shading, slower frames"),
    "render_scale": N_("The 3D view's resolution; Auto lowers it to hold 30 frames a second"),
    "resolution": N_("The window's size when not fullscreen"),
    "fullscreen": N_("Fill the screen"),
    "vsync": N_("Wait for the display's refresh: no tearing"),
    "fps_cap": N_("The most frames a second when the display does not set the pace (vsync "
                  "off or refused): an idle menu then leaves the CPU alone"),
    "fov": N_("How wide the camera sees, in degrees"),
    "mouse_sensitivity": N_("How fast the mouse turns the view"),
    "mouse_capture": N_("Turn with the mouse without holding a button"),
    "show_frame_time": N_("The frame time in the corner of the game (F3)"),
    "reduce_motion": N_("Screens change at once and nothing slides, fades or shakes"),
    "master_volume": N_("Every sound"),
    "effects_volume": N_("Pickups, menu clicks and the clock"),
    "music_volume": N_("The background music"),
    "mute": N_("Silence without losing the volumes"),
}
"""What hovering each setting's control explains."""


def fps_cap_name(cap: float | str) -> str | Msg:
    """ "auto" as "Display", 0 as "Off" (both translated), 60.0 as "60"."""
    if cap == "auto":
        return Msg("Display")
    return Msg("Off") if not cap else f"{cap:g}"


def resolution_name(resolution: str) -> str:
    """ "1280x720" as the list shows it: "1280 x 720"."""
    return resolution.replace("x", " x ")


class SettingsPage:
    """A grid of (name, widget) rows bound to settings.

    Args:
        context: the demo's context (`preferences` is made when missing).
        on_saved: called with False when a change could not be saved (True when it was).

    Attributes:
        widget: the page's root (a VBox of rows, each a FormRow: name, widget, readout).
        rows: the rows.
        names: the label of each row, by setting.
        controls: the focusable widget of each row, by setting.
    """

    def __init__(self, context: Any, on_saved: Callable[[bool], None]) -> None:
        self.context = context
        self._on_saved = on_saved
        self.widget = VBox(align="center")
        self.rows: list[FormRow] = []
        self.names: dict[str, Label] = {}
        self.controls: dict[str, Component] = {}
        self._readouts: dict[str, tuple[Label, Callable[[Any], str]]] = {}
        self._colors = look.builtin_colors()  # the screen's, from the first fit on
        self._build()
        self.refresh()

    @property
    def prefs(self) -> Any:
        """The context's Preferences."""
        return settings_apply.preferences(self.context)

    def _build(self) -> None:  # pragma: no cover - each page has its own
        raise NotImplementedError

    # -- rows ---------------------------------------------------------------------------------

    def _row(self, name: str, title: str, control: Component,
             extra: tuple[Component, ...] = ()) -> Component:
        control.tooltip = Msg(TOOLTIPS[name]) if name in TOOLTIPS else ""
        row = self.widget.pack(FormRow(align="center"))
        self.rows.append(row)
        label = look.role(Label(Msg(title), font=look.font(self.context)), "subtle")
        self.names[name] = row.pack(label)
        row.pack(control)
        for widget in extra:
            row.pack(widget)
        self.controls[name] = control
        return control

    def _slider(self, name: str, title: str, low: float, high: float, step: float,
                readout: Callable[[Any], str]) -> Slider:
        slider = Slider(low, high, getattr(self.prefs, name), step=step,
                        on_change=weak_handler(self._change, name))
        label = look.role(Label("", font=look.font(self.context, bold=True)), "accent")
        self._readouts[name] = (label, readout)
        self._row(name, title, slider, (label,))
        return slider

    def _checkbox(self, name: str, title: str) -> Checkbox:
        box = Checkbox(Msg(OFF), getattr(self.prefs, name),
                       on_change=weak_handler(self._change, name))
        # Its caption is "On"/"Off": a screen reader names it by its row instead.
        box.accessible_name = title
        self._row(name, title, box)
        return box

    def _change(self, name: str, value: Any) -> None:
        saved = settings_apply.change(self.context, name, value)
        self.refresh()
        self._on_saved(saved)

    # -- showing the values -------------------------------------------------------------------

    def refresh(self) -> None:
        """Show the current settings in every widget and readout."""
        prefs = self.prefs
        for name, control in self.controls.items():
            if isinstance(control, Checkbox):
                control.checked = bool(getattr(prefs, name))
                control.text = Msg(ON if control.checked else OFF)
            elif isinstance(control, Slider) and isinstance(getattr(prefs, name), float):
                control.value = getattr(prefs, name)
        for name, (label, readout) in self._readouts.items():
            label.text = readout(getattr(prefs, name))

    def fit(self, screen: DemoScreen, width: int | None = None) -> None:
        """Text sizes and gaps for `screen`'s window (the widgets follow its theme).

        The names make a column as wide as the longest, and every row is as wide as the
        widest, so the widgets line up in a second column, the block centred on the page.
        When a row needs more than the page's `width` side by side (a small window, a
        long language), every row stacks: its name above its controls, all from the
        start side, so the names and the controls still line up.
        """
        self._colors = screen.colors
        self.widget.spacing = screen.px(4)
        self.widget.padding = (0, screen.px(4))
        for label in self.names.values():
            label.text_size = screen.text_px(19)
            label.min_size = (0, 0)
        for label, _ in self._readouts.values():
            label.text_size = screen.text_px(17)
            # Room for the longest readout, so a changing value never moves the row.
            label.min_size = (screen.px(56), 0)
        name_width = max(label.preferred_size[0] for label in self.names.values())
        for label in self.names.values():
            label.min_size = (name_width + screen.px(16), 0)
        choosers = [c for c in self.controls.values() if isinstance(c, Selector | Dropdown)]
        for chooser in choosers:
            chooser.min_size = (0, 0)
            chooser.max_size = (math.inf, math.inf)
        if choosers:  # the selectors and the drop-down one width: a tidy column
            chooser_width = max(c.preferred_size[0] for c in choosers)
            for chooser in choosers:
                chooser.min_size = (chooser_width, 0)
        for slider in (c for c in self.controls.values() if isinstance(c, Slider)):
            slider.max_size = (self.slider_width(screen, slider), math.inf)
        for row in self.rows:
            row.spacing = screen.px(12)
            row.line_gap = screen.px(2)
            row.min_size = (0, 0)
            row.stacked = False
        # A vertical scroll bar may take its width off the page.
        room = None if width is None else width - screen.px(20)
        if room is not None and any(row.side_by_side_width() > room for row in self.rows):
            for label in self.names.values():
                label.min_size = (0, 0)  # no name column: each name has its own line
            # A name longer than the page on its own line (pseudo at a text size of 200%
            # in a portrait window): smaller, then wrapped.
            look.fit_width(self.names.values(), room)
            for row in self.rows:
                row.stacked = True
            for chooser in choosers:  # the widest chooser's width, but within the page
                if isinstance(chooser, Selector):  # a longer option is drawn smaller
                    fits = max(0.0, room)  # (a window dragged tiny leaves none)
                    chooser.min_size = (min(chooser.min_size[0], fits), 0)
                    chooser.max_size = (fits, math.inf)
                else:
                    need = chooser.measure(chooser.layout_theme)[0]
                    chooser.min_size = (max(need, min(chooser.min_size[0], room)), 0)
            self._narrow_sliders(room)
        row_width = max(row.preferred_size[0] for row in self.rows)
        row_height = max(screen.px(40), *(row.preferred_size[1] for row in self.rows))
        for row in self.rows:
            row.min_size = (row_width, row_height)


    def _narrow_sliders(self, room: float) -> None:
        """Stacked rows whose controls' line is wider than `room` (a slider beside its
        readout, and Auto in the render-scale row, in a portrait window) give up the
        sliders' width: the readout and the switch are text and stay whole."""
        for row in self.rows:
            controls = row.children[1:]
            sliders = [c for c in controls if isinstance(c, Slider)]
            if not sliders:
                continue
            line = sum(c.preferred_size[0] for c in controls) \
                + row.spacing * max(0, len(controls) - 1)
            excess = line - room
            for slider in sliders:
                if excess <= 0:
                    break
                width = slider.preferred_size[0]
                narrower = max(0.0, width - excess)
                slider.max_size = (narrower, slider.max_size[1])
                excess -= width - slider.preferred_size[0]

    def slider_width(self, screen: DemoScreen, slider: Slider) -> float:
        """The most a slider is wide on this page before a narrow page takes some
        (any width: the theme's)."""
        return math.inf


class GraphicsPage(SettingsPage):
    """AO mode and quality, render scale, resolution, fullscreen, vsync, field of view,
    mouse sensitivity, captured-mouse look and the frame-time readout."""

    _window_size: tuple[int, int] | None = None
    _showing = False

    def _build(self) -> None:
        from guikit.scene.baked import available_modes

        prefs = self.prefs
        self.modes = tuple(mode for mode in MODE_NAMES if mode in available_modes())
        current = prefs.ao_mode if prefs.ao_mode in self.modes else self.modes[0]
        self._row("ao_mode", N_("AO mode"), Selector(
            [Msg(MODE_NAMES[mode]) for mode in self.modes], self.modes.index(current),
            on_change=weak_handler(self._choice_changed, "ao_mode")))
        self._row("ao_quality", N_("AO quality"), Selector(
            [Msg(QUALITY_NAMES[q]) for q in AO_QUALITIES], AO_QUALITIES.index(prefs.ao_quality),
            wrap=False, on_change=weak_handler(self._choice_changed, "ao_quality")))
        self.auto_scale = Checkbox(Msg("Auto"), prefs.render_scale == "auto",
                                   on_change=weak_handler(self._auto_scale_changed))
        scale = 1.0 if prefs.render_scale == "auto" else prefs.render_scale
        self.render_scale = Slider(0.25, 1.0, scale, step=0.05,
                                   on_change=weak_handler(self._change, "render_scale"))
        self._scale_label = Label("", font=look.font(self.context, bold=True))
        self._row("render_scale", N_("Render scale"), self.render_scale,
                  (self._scale_label, self.auto_scale))
        self._row("resolution", N_("Resolution"), Dropdown(
            [resolution_name(r) for r in RESOLUTIONS], RESOLUTIONS.index(prefs.resolution),
            on_change=weak_handler(self._choice_changed, "resolution")))
        self._checkbox("fullscreen", N_("Fullscreen"))
        self._checkbox("vsync", N_("Vsync"))
        caps = list(FPS_CAPS)
        if self.prefs.fps_cap not in caps:
            caps.append(self.prefs.fps_cap)  # a cap from the file that the list lacks
        self.fps_caps = tuple(caps)
        self._row("fps_cap", N_("Frame cap"), Selector(
            [fps_cap_name(cap) for cap in self.fps_caps], self.fps_caps.index(self.prefs.fps_cap),
            wrap=False, on_change=weak_handler(self._choice_changed, "fps_cap")))
        self._slider("fov", N_("Field of view"), 30.0, 100.0, 1.0,
                     lambda v: f"{v:.0f}\N{DEGREE SIGN}")
        # Each language by its own name (the same in every language): a player who cannot
        # read the current one still finds theirs. Below the rows tuned most, within the
        # first screenful of the page.
        self.languages = tuple(code for code, _name in language.options())
        self._row("language", N_("Language"), Selector(
            [name for _code, name in language.options()], self._language_index(),
            on_change=weak_handler(self._choice_changed, "language")))
        self._slider("mouse_sensitivity", N_("Mouse sensitivity"), 0.2, 3.0, 0.1,
                     lambda v: f"{v:.1f}x")
        self._checkbox("mouse_capture", N_("Captured mouse look"))
        self._checkbox("show_frame_time", N_("Frame time readout"))
        self._checkbox("reduce_motion", N_("Reduce motion"))

    @property
    def mode(self) -> Selector:
        """The AO mode Selector."""
        return self.controls["ao_mode"]  # type: ignore[return-value]

    @property
    def quality(self) -> Selector:
        """The AO quality Selector."""
        return self.controls["ao_quality"]  # type: ignore[return-value]

    @property
    def resolution(self) -> Dropdown:
        """The window-size Dropdown (disabled while fullscreen)."""
        return self.controls["resolution"]  # type: ignore[return-value]

    def show_window_size(self, size: tuple[int, int]) -> None:
        """Show the window's real size in the Resolution list (the player may have dragged it).

        A size the list offers is chosen there; another one is shown as an extra, last
        entry. The setting stays as it is (`--size` or a dragged window are not saved):
        choosing an entry is what changes it.
        """
        self._window_size = (int(size[0]), int(size[1]))
        if self.prefs.fullscreen:
            return
        width, height = self._window_size
        name = f"{width}x{height}"
        shown = [resolution_name(r) for r in RESOLUTIONS]
        dropdown = self.resolution
        self._showing = True
        try:
            if name in RESOLUTIONS:
                if tuple(dropdown.options) != tuple(shown):
                    dropdown.options = shown
                dropdown.index = RESOLUTIONS.index(name)
            else:
                dropdown.options = [*shown, resolution_name(name)]
                dropdown.index = len(shown)
        finally:
            self._showing = False

    def _language_index(self) -> int:
        """The row of the language shown now (its base language: de_AT is Deutsch)."""
        shown = i18n.current_language().split("_", 1)[0]
        return self.languages.index(shown) if shown in self.languages else 0

    def _choice_changed(self, name: str, _shown: Any) -> None:
        if self._showing:
            return  # the page showing a value (the window's size) is no choice of the player's
        if name == "resolution" and self.resolution.index >= len(RESOLUTIONS):
            return  # the window's own size, shown as it is: nothing to change
        choices = {"language": (self.languages, self.controls["language"]),
                   "ao_mode": (self.modes, self.mode), "ao_quality": (AO_QUALITIES, self.quality),
                   "resolution": (RESOLUTIONS, self.resolution),
                   "fps_cap": (self.fps_caps, self.controls["fps_cap"])}
        values, widget = choices[name]
        self._change(name, values[widget.index])

    def _auto_scale_changed(self, checked: bool) -> None:
        self._change("render_scale", "auto" if checked else self.render_scale.value)

    def refresh(self) -> None:
        """Show the current settings; the size and scale controls follow their switches."""
        super().refresh()
        prefs = self.prefs
        self.controls["language"].index = self._language_index()
        if prefs.ao_mode in self.modes:
            self.mode.index = self.modes.index(prefs.ao_mode)
        self.quality.index = AO_QUALITIES.index(prefs.ao_quality)
        if prefs.fps_cap in self.fps_caps:
            self.controls["fps_cap"].index = self.fps_caps.index(prefs.fps_cap)
        if self._window_size is None or prefs.fullscreen:
            self._showing = True
            try:
                self.resolution.options = [resolution_name(r) for r in RESOLUTIONS]
                self.resolution.index = RESOLUTIONS.index(prefs.resolution)
            finally:
                self._showing = False
        else:
            self.show_window_size(self._window_size)
        self.resolution.enabled = not prefs.fullscreen
        auto = prefs.render_scale == "auto"
        self.auto_scale.checked = auto
        self.render_scale.enabled = not auto
        if not auto:
            self.render_scale.value = prefs.render_scale
        self._scale_label.text = f"{round(self.render_scale.value * 100)}%"
        self._paint_scale()

    def _paint_scale(self) -> None:
        """The render-scale readout: subtle while Auto chooses the scale."""
        auto = self.prefs.render_scale == "auto"
        self._scale_label.color = self._colors.subtle if auto else self._colors.accent

    def fit(self, screen: DemoScreen, width: int | None = None) -> None:
        """As for every page, with the render-scale readout sized like the others."""
        self._scale_label.text_size = screen.text_px(17)
        self._scale_label.min_size = (screen.px(56), 0)
        super().fit(screen, width)
        self._paint_scale()

    def slider_width(self, screen: DemoScreen, slider: Slider) -> float:
        """The render scale's narrower than the other sliders: its row also holds the
        Auto switch."""
        return screen.px(170) if slider is self.render_scale else math.inf


class AudioPage(SettingsPage):
    """Master, effects and music volume, and mute."""

    def _build(self) -> None:
        def percent(value: float) -> str:
            return f"{round(value * 100)}%"

        self._slider("master_volume", N_("Master volume"), 0.0, 1.0, 0.05, percent)
        self._slider("effects_volume", N_("Effects"), 0.0, 1.0, 0.05, percent)
        self._slider("music_volume", N_("Music"), 0.0, 1.0, 0.05, percent)
        self._checkbox("mute", N_("Mute"))


__all__ = ["MODE_NAMES", "QUALITY_NAMES", "AudioPage", "GraphicsPage", "SettingsPage",
           "resolution_name", "weak_handler"]
