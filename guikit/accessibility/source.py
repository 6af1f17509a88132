"""Where the accessible trees come from: the one seam between accessibility and the core.

Everything this package needs to know about how a widget tree is put together
(its top, its focus, its popups, whether it changed since it was last drawn, how
to lay it out for a renderer) is asked here, so a change in the core (a `Root`
object owning focus and popups, a new change notification) is a change in this
file alone.

The change notification is the retained renderer's: a widget whose look or
place changed is `is_dirty` until the next draw, and so is every container
above it. An accessibility pass runs after the events and updates of a frame
and before its draw, so it sees exactly what the draw is about to redraw.
"""

from __future__ import annotations

import weakref
from typing import Any


def is_container(value: Any) -> bool:
    """Whether `value` is a Container (the class flag the core keeps for its hot loops)."""
    kind = type(value)
    return bool(getattr(kind, "is_container", getattr(kind, "_is_container", False)))


def top_of(tree: Any) -> Any:
    """The top container of a tree given as its Root or as its top container."""
    content = getattr(tree, "content", None)
    if content is not None and not is_container(tree):
        return content  # a Root
    return tree


def focused_in(top: Any) -> Any:
    """The focused widget of a tree (None when nothing is focused)."""
    return getattr(top, "focused", None)


def open_popups(top: Any) -> list[tuple[Any, bool]]:
    """(content, modal) of each popup open over a tree that takes events, bottom first.

    Reads the layer without making one (a tree asked for its popups would get an
    empty layer made for it).
    """
    root = _root_of(top)
    has = getattr(root, "has_popups", None)
    if has is not None and not callable(has):
        layer = root.popups if has else None
    else:
        layer = getattr(top, "_popup_layer", None)
    if layer is None:
        return []
    return [(popup.content, popup.modal) for popup in layer.popups if not popup.passive]


def is_dirty(widget: Any) -> bool:
    """Whether the widget changed since it was last drawn (the renderer's notification)."""
    return widget.is_dirty


WATCHED = ("text", "value", "checked", "index", "options", "tooltip", "title", "placeholder",
           "minimum", "maximum", "step")
"""The observable properties whose changes a screen reader hears of even when the flags
do not say so (see `watch`)."""

_WATCHED_BY_CLASS: dict[type, tuple[str, ...]] = {}


def watch(widget: Any, touched: Any) -> None:
    """Call `touched(widget)` whenever one of the widget's `WATCHED` observable properties
    changes (through `Component.bind`; the widget holds the callback, which holds the
    widget only weakly)."""
    names = _WATCHED_BY_CLASS.get(type(widget))
    if names is None:
        from guikit.gui.properties import Observable

        names = tuple(name for name in WATCHED
                      if isinstance(getattr(type(widget), name, None), Observable))
        _WATCHED_BY_CLASS[type(widget)] = names
    if not names:
        return
    from guikit.gui.weak import weak_ref_callable

    ref = weakref.ref(widget)
    touched_ref = weak_ref_callable(touched)  # a bound method (the mirror's): held weakly

    def changed(_value: Any) -> None:
        target, callback = ref(), touched_ref()
        if target is not None and callback is not None:
            callback(target)

    # bind() holds a plain function strongly: the widget keeps `changed` alive, and
    # `changed` keeps neither the widget nor the mirror alive.
    for name in names:
        widget.bind(name, changed)


def prepare(top: Any, window_size: tuple[float, float] | None) -> None:
    """Lay a tree out as its next draw will, so the bounds read now are the ones drawn:
    anchored in the window (when the tree was given no size of its own) and arranged."""
    root = _root_of(top)
    if window_size is not None and getattr(root, "window_size", None) is None:
        root.window_size = window_size
    layout = getattr(root, "layout", None)
    if layout is not None:
        layout()


def trees_of_state(state: Any) -> list[Any]:
    """The widget trees a state shows: `state.accessible_trees()` when it has one, else
    the top containers among its attributes that are laid out in a window (a page of
    Tabs not shown, a Dialog not open are not), and the `root` of an attribute that
    holds one (a HUD object, a tooltip layer)."""
    explicit = getattr(state, "accessible_trees", None)
    if explicit is not None:
        return [top_of(tree) for tree in explicit()]
    tops: list[Any] = []
    for value in vars(state).values():
        kind = _kind(type(value))
        if kind is _SKIP:
            continue
        if kind is _HOLDER:
            value = value.__dict__.get("root")
            if value is None:
                continue
            kind = _kind(type(value))
        if kind is _ROOT:
            value = value.content
        elif kind is not _CONTAINER:
            continue
        if (value is not None and value.parent is None and value.visible
                and value not in tops and window_size_of(value) is not None
                and not _is_popup_content(value)):
            tops.append(value)
    return tops


# What a state's attribute can be, by its class (asked once per class: the scan runs
# every frame, over every attribute of every state shown).
_SKIP, _CONTAINER, _ROOT, _HOLDER = "skip", "container", "root", "holder"
_KINDS: dict[type, str] = {}


def _kind(cls: type) -> str:
    kind = _KINDS.get(cls)
    if kind is None:
        if getattr(cls, "is_container", getattr(cls, "_is_container", False)):
            kind = _CONTAINER
        elif hasattr(cls, "content") and hasattr(cls, "focused") and hasattr(cls, "popups"):
            kind = _ROOT
        elif cls.__module__ == "builtins" or not hasattr(cls, "__dict__") \
                or "__dict__" not in dir(cls):
            kind = _SKIP
        else:
            kind = _HOLDER
        _KINDS[cls] = kind
    return kind


def _root_of(top: Any) -> Any:
    """The object that keeps a tree's window size and layout: its Root, or the top."""
    root = getattr(top, "root", top)
    return top if root is None else root


def window_size_of(top: Any) -> tuple[float, float] | None:
    """The window size a tree is anchored in (None: never laid out in a window)."""
    return getattr(_root_of(top), "window_size", None)


def _is_popup_content(top: Any) -> bool:
    # A Dialog (or any popup content) is shown through its tree's popup layer.
    return hasattr(top, "is_open") and hasattr(top, "choose")


def visible_states(stack: Any) -> list[Any]:
    """The states a stack draws: from the topmost opaque one up (all when none is)."""
    states = list(getattr(stack, "states", ()))
    for index in range(len(states) - 1, -1, -1):
        if getattr(states[index], "opaque", False):
            return states[index:]
    return states


__all__ = ["WATCHED", "focused_in", "is_container", "is_dirty", "open_popups", "prepare", "top_of",
           "trees_of_state", "visible_states", "watch"]
