"""A tween's writes to a widget's position, offset and opacity (the trusted setters), and
its tree check when trees change: the same values, errors and redraws as the properties."""

from __future__ import annotations

import math

import pytest

from guikit import anim
from guikit.anim.easing import EASINGS
from guikit.gui.button import Button
from guikit.gui.container import Container


@pytest.fixture
def clock():
    return anim.Animator()


@pytest.fixture(autouse=True)
def _motion_on():
    anim.reduce_motion = False
    yield
    anim.reduce_motion = False


def _clean(box: Container) -> None:
    """What a draw leaves: nothing dirty, nothing stale."""
    box._stale.clear()
    for child in box.children:
        child._mark_clean()
    box._mark_clean()


@pytest.mark.parametrize("name, start, end, ease", [
    ("position", (3.0, 4.0), (50.0, -20.0), "in_out_back"),
    ("offset", (0.0, 0.0), (-7.5, 12.0), "out_elastic"),
    ("opacity", 1.0, 0.25, "out_cubic"),
])
def test_mid_values_are_the_closed_form_and_redraw_only_the_moved_widget(clock, name, start,
                                                                        end, ease):
    box = Container()
    moved, still = box.pack(Button("a")), box.pack(Button("b"))
    setattr(moved, name, start)
    anim.tween(moved, name, end, 1.0, ease=ease, animator=clock)
    curve = EASINGS[ease]
    for step in range(1, 4):
        _clean(box)
        clock.update(0.2)
        amount = curve(0.2 * step)
        if isinstance(start, tuple):
            want = tuple(a + (b - a) * amount for a, b in zip(start, end, strict=True))
        else:
            want = start + (end - start) * amount
        assert getattr(moved, name) == want  # exactly: the same arithmetic as the lerp
        assert all(type(v) is float for v in (want if isinstance(want, tuple) else (want,)))
        assert moved.is_dirty and not still.is_dirty and box._stale == {moved}


def test_an_opacity_eased_past_1_is_the_setters_value_error(clock):
    button = Button("a")
    button.opacity = 0.5
    anim.tween(button, "opacity", 1.0, 1.0, ease="out_back", animator=clock)
    with pytest.raises(ValueError, match="opacity must be a number from 0 to 1"):
        for _ in range(10):
            clock.update(0.1)


def test_a_position_that_overflows_is_the_setters_value_error(clock):
    button = Button("a")
    anim.tween(button, "position", (1.7e308, 0.0), 1.0, ease="out_back", animator=clock)
    with pytest.raises(ValueError, match="position must be two finite numbers"):
        for _ in range(10):
            clock.update(0.1)


def test_a_custom_easing_goes_through_the_property_and_its_checks(clock):
    button = Button("a")
    anim.tween(button, "position", (10.0, 0.0), 1.0, ease=lambda t: math.nan, animator=clock)
    with pytest.raises(ValueError, match="position must be two finite numbers"):
        clock.update(0.5)
    button2 = Button("b")
    anim.tween(button2, "position", (10.0, 0.0), 1.0, ease=lambda t: 1, animator=clock)
    clock.update(0.5)
    assert button2.position == (10.0, 0.0) and type(button2.position[0]) is float


class _Clamped(Button):
    """A widget that redefines position: a tween must write through its setter."""

    @property
    def position(self) -> tuple[float, float]:
        return self._position

    @position.setter
    def position(self, value: tuple[float, float]) -> None:
        self._position = (min(float(value[0]), 5.0), float(value[1]))
        self.invalidate()


def test_a_redefined_property_gets_every_value_through_its_own_setter(clock):
    button = _Clamped("a")
    anim.tween(button, "position", (100.0, 0.0), 1.0, ease="linear", animator=clock)
    clock.update(0.5)
    assert button.position == (5.0, 0.0)


def test_a_widget_moved_to_another_tree_between_updates_ends_its_tween(clock):
    first, second = Container(), Container()
    button = first.pack(Button("a"))
    t = anim.tween(button, "position", (50.0, 0.0), 1.0, animator=clock)
    clock.update(0.1)
    first.remove(button)
    second.pack(button)
    clock.update(0.1)
    assert t.cancelled


def test_a_tree_that_changes_elsewhere_keeps_its_tweens_running(clock):
    top = Container()
    inner = top.pack(Container())
    button = inner.pack(Button("a"))
    t = anim.tween(button, "position", (50.0, 0.0), 1.0, ease="linear", animator=clock)
    clock.update(0.1)
    other = top.pack(Button("b"))  # the tree's generation moves: the check walks again
    top.remove(other)
    clock.update(0.1)
    assert not t.done and button.position[0] == pytest.approx(10.0)
    top.remove(inner)  # and the walk still sees it leave
    clock.update(0.1)
    assert t.cancelled


def test_packing_and_removing_bump_both_trees_generations():
    top, alone = Container(), Container()
    button = alone.pack(Button("a"))
    before = (top._tree_generation, alone._tree_generation)
    top.pack(alone)
    assert top._tree_generation > before[0] and alone._tree_generation > before[1]
    before_top = top._tree_generation
    alone.remove(button)
    assert top._tree_generation > before_top
