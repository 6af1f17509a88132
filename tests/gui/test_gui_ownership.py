"""Ownership: strong children, weak parents, freed at once without the cycle collector."""

from __future__ import annotations

import gc
import weakref

from guikit import Button, Container, Label


def test_parent_is_none_once_the_container_is_gone() -> None:
    menu = Container()
    play = menu.pack(Button("Play"))
    assert play.parent is menu
    del menu
    assert play.parent is None


def test_dropping_the_container_frees_the_tree_without_gc() -> None:
    gc.collect()
    gc.disable()
    try:
        menu = Container()
        inner = menu.pack(Container(position=(10, 10)))
        buttons = [inner.pack(Button(f"B{i}", on_click=print)) for i in range(3)]
        label = menu.pack(Label("Title"))
        refs = [weakref.ref(obj) for obj in (menu, inner, label, *buttons)]
        menu.select_next()
        inner.select_next()
        del menu, inner, buttons, label
        assert [ref() for ref in refs] == [None] * len(refs)
    finally:
        gc.enable()


def test_a_removed_child_lives_on_by_itself() -> None:
    menu = Container()
    button = menu.pack(Button("Keep"))
    menu.remove(button)
    other = Container()
    other.pack(button)
    assert button.parent is other


def test_a_weak_method_callback_does_not_keep_its_owner_alive() -> None:
    clicks: list[str] = []

    class Menu:
        def __init__(self) -> None:
            self.container = Container()
            handler = weakref.WeakMethod(self.on_play)
            self.container.pack(Button("Play", on_click=lambda: (m := handler()) and m()))

        def on_play(self) -> None:
            clicks.append("play")

    gc.disable()
    try:
        owner = Menu()
        owner.container.children[0].activate()
        assert clicks == ["play"]
        ref = weakref.ref(owner)
        button = owner.container.children[0]
        del owner
        assert ref() is None
        button.activate()  # the owner is gone: nothing happens, nothing raises
        assert clicks == ["play"]
    finally:
        gc.enable()
