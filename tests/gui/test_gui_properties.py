"""Observable properties, change callbacks and weak callbacks that free their owners."""

from __future__ import annotations

import gc
import sys
import weakref

import pytest

import guikit
from guikit import Button, CallbackSlot, Component, Label, Observable, VBox, weak_callback


class Meter(Component):
    """A tiny widget written the way the docs say: observable properties, one line each."""

    on_change = CallbackSlot()
    value = Observable(0.0, convert=float, notify="on_change")
    caption = Observable("", convert=str, layout=True)

    def __init__(self, on_change=None) -> None:
        super().__init__(size=None)
        self.value = 0.0
        self.caption = ""
        self.on_change = on_change
        self.measured = 0

    @property
    def is_selectable(self) -> bool:
        return True

    def measure(self, theme):
        self.measured += 1
        return (10.0 * len(self._caption), 10.0)

    def draw(self, renderer) -> None:
        renderer.fill_rect((*self.position, *self.size), (1, 1, 1, 1))


def test_an_observable_compares_invalidates_and_notifies() -> None:
    seen: list[float] = []
    box = VBox()
    meter = box.pack(Meter(on_change=seen.append))
    box.layout()
    meter._dirty = False
    box._dirty = False
    meter.value = 0  # equal after conversion: nothing at all
    assert not meter.is_dirty and seen == []
    meter.value = "2.5"
    assert meter.value == 2.5 and seen == [2.5]
    assert meter.is_dirty and box.is_dirty
    assert not box._layout_dirty, "value does not affect the size"
    bound: list[str] = []
    meter.bind("caption", bound.append)
    meter.caption = "abc"
    assert bound == ["abc"] and box._layout_dirty
    box.layout()
    assert meter.size == (30.0, 10.0)
    with pytest.raises(AttributeError, match="observable"):
        meter.bind("nothing", print)


def test_labels_and_buttons_use_the_descriptor() -> None:
    label = Label("a")
    texts: list[str] = []
    label.bind("text", texts.append)
    label.text = 5
    assert label.text == "5" and texts == ["5"]
    with pytest.raises(ValueError, match="from 1 to 1024 pixels, got 0"):
        label.text_size = 0
    with pytest.raises(ValueError, match="from 1 to 1024 pixels, got -3"):
        Button("x", text_size=-3)


def test_callbacks_given_to_widgets_do_not_keep_their_owner_alive() -> None:
    clicks: list[str] = []

    class Screen:
        def __init__(self) -> None:
            self.box = VBox()
            self.play = self.box.pack(Button("Play", on_click=self.on_play))
            self.meter = self.box.pack(Meter(on_change=self.on_meter))
            self.meter.bind("caption", self.on_caption)
            self.quit = self.box.pack(Button("Quit", on_click=weak_callback(self.on_quit, "q")))

        def on_play(self) -> None:
            clicks.append("play")

        def on_meter(self, value) -> None:
            clicks.append(f"meter {value}")

        def on_caption(self, value) -> None:
            clicks.append(value)

        def on_quit(self, code) -> None:
            clicks.append(code)

    gc.collect()
    gc.disable()
    try:
        screen = Screen()
        play, meter, quit_ = screen.play, screen.meter, screen.quit
        play.activate()
        meter.value = 1
        meter.caption = "c"
        quit_.activate()
        assert clicks == ["play", "meter 1.0", "c", "q"]
        owner = weakref.ref(screen)
        del screen
        assert owner() is None, "the screen was freed without the cycle collector"
        play.activate()
        meter.value = 2
        meter.caption = "d"
        quit_.activate()
        assert clicks == ["play", "meter 1.0", "c", "q"]
        assert play.on_click is None
    finally:
        gc.enable()


def test_weak_callback_needs_a_bound_method() -> None:
    with pytest.raises(TypeError, match="bound method"):
        weak_callback(print)


def test_the_widget_export_list_is_the_one_list() -> None:
    from guikit.gui import EXPORTS

    for name in EXPORTS:
        assert getattr(guikit, name) is getattr(__import__("guikit.gui", fromlist=[name]), name)
        assert name in guikit.__all__
    with pytest.raises(AttributeError):
        guikit.NoSuchWidget  # noqa: B018


def test_every_observable_of_every_exported_widget_types_the_value_behind_it():
    """Widgets read `self._<name>` directly: type checkers must know its type."""
    import importlib
    import inspect

    from guikit.gui import EXPORTS
    from guikit.gui.component import Component

    missing = []
    for name, module in EXPORTS.items():
        kind = getattr(importlib.import_module(module), name)
        if not (inspect.isclass(kind) and issubclass(kind, Component)):
            continue
        annotated = set()
        for klass in kind.__mro__:
            annotated |= set(getattr(klass, "__annotations__", {}))
        for attr, value in inspect.getmembers(kind):
            if isinstance(value, Observable) and f"_{attr}" not in annotated:
                missing.append(f"{name}._{attr}")
    assert missing == [], f"add class annotations for {sorted(set(missing))}"


class Gauge(Component):
    """An Observable its __init__ never assigns, and one a subclass gives a new default."""

    level = Observable(1.0, convert=float)
    tint = Observable("grey")

    @property
    def is_selectable(self) -> bool:
        return False

    def measure(self, theme):
        return (1.0, 1.0)

    def draw(self, renderer) -> None:
        pass


class RedGauge(Gauge):
    tint = Observable("red")


def test_an_unassigned_observable_reads_its_default_and_its_first_assignment_is_no_change():
    gauge = RedGauge()
    seen: list[float] = []
    gauge.bind("level", seen.append)
    assert (gauge.level, gauge.tint, Gauge().tint) == (1.0, "red", "grey")
    assert not hasattr(gauge, "_level"), "nothing stored before the first assignment"
    gauge._dirty = False
    gauge.level = 3  # the first assignment stores, but is not a change
    assert gauge._level == 3.0 and seen == [] and not gauge.is_dirty
    gauge.level = 3.0  # equal: nothing
    assert seen == [] and not gauge.is_dirty
    gauge.level = 4
    assert seen == [4.0] and gauge.is_dirty


@pytest.mark.skipif(sys.implementation.name != "cpython" or sys.version_info[:2] != (3, 11),
                    reason="reads CPython 3.11's object pre-header")
def test_drawn_widgets_keep_their_attributes_inline(gl_context) -> None:
    """CPython 3.11 keeps an instance's attributes inline (several times faster to read
    and write) until its __dict__ is read or its class passes 29 attribute names: the
    framework's own paths (Observables, layout, drawing, looks, actions, direction, the
    accessibility description) must do neither to the common widgets."""
    import ctypes

    from guikit import Checkbox, Slider
    from guikit.accessibility.describe import describe
    from guikit.gui.direction import direction_of
    from guikit.render.gl import GLRenderer

    def inline(widget: object) -> bool:  # the values pointer, four words before the object
        word = ctypes.sizeof(ctypes.c_void_p)
        return bool(ctypes.c_void_p.from_address(id(widget) - 4 * word).value)

    box = VBox()
    widgets = [box, box.pack(Button("Play")), box.pack(Label("Score")),
               box.pack(Slider()), box.pack(Checkbox("Sound"))]
    with GLRenderer() as renderer:
        for text in ("Play", "Stop"):
            widgets[1].text = text
            renderer.begin_recording()
            box.draw(renderer)
            renderer.end_recording()
    for widget in widgets:
        assert widget.actions is not None and direction_of(widget) == "ltr"
        describe(widget)
    assert [type(w).__name__ for w in widgets if not inline(w)] == []
