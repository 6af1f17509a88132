"""Scenes of the Dropdown, Dialog, Tabs and Window widgets, for screenshots and render tests.

Run as a script to refresh docs/images/widgets_{dropdown,dialog,tabs,window}_{theme}.png:
    PYTHONPATH=. python tests/overlay_gallery.py docs/images
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from gallery_support import draw_with_gl, draw_with_software

from guikit import Button, Container, Dialog, Dropdown, Label, Slider, Tabs, VBox, Window
from guikit.events import Resized
from guikit.render.base import Renderer
from guikit.theme import Theme

W, H = 640, 400
SCENES = ("dropdown", "dialog", "tabs", "window")
RESOLUTIONS = ["640 x 360", "1280 x 720", "1600 x 900", "1920 x 1080", "2560 x 1440"]


class Scene:
    """Roots drawn in order over the theme's background."""

    def __init__(self, roots: list[Container], **parts: object) -> None:
        self.roots = roots
        self.parts = parts

    def __getitem__(self, name: str) -> object:
        return self.parts[name]

    def draw(self, renderer: Renderer) -> None:
        renderer.fill_rect((0, 0, W, H), renderer.theme.background)
        for root in self.roots:
            root.draw(renderer)


def dropdown_scene() -> Scene:
    """Three closed dropdowns (normal, focused, disabled) and one open over a sibling.

    The open one sits in a small box (`box`, 220 x 60) whose later-packed sibling button
    (`sibling`) lies where the list opens: the list must cover both.
    """
    labels = Container()
    states = Container()
    for row, (name, y) in enumerate((("normal", 40), ("focused", 100), ("disabled", 160))):
        labels.pack(Label(name, size=15, position=(30, y + 12)))
        dropdown = states.pack(Dropdown(RESOLUTIONS, row + 1, position=(120, y),
                                        size=(200, 44)))
        if name == "disabled":
            dropdown.enabled = False
    states.children[1].grab_focus()
    root = Container()
    box = root.pack(VBox(position=(370, 40), size=(220, 60)))
    opened = box.pack(Dropdown(RESOLUTIONS, 1, size=(220, 44)))
    sibling = root.pack(Button("Apply", position=(370, 120), size=(220, 44)))
    root.handle_event(Resized(W, H))
    labels.pack(Label("open", size=15, position=(370, 14)))
    opened.grab_focus()
    opened.open()
    return Scene([labels, states, root], opened=opened, box=box, sibling=sibling, root=root)


def menu() -> VBox:
    """A small main menu (the screen a dialog opens over)."""
    column = VBox(anchor="top", anchor_offset=(0, 12), spacing=10, align="stretch")
    column.pack(Label("Main Menu", size=36))
    for name in ("Continue", "Settings", "Quit"):
        column.pack(Button(name))
    return column


def dialog_scene() -> Scene:
    """A confirm-quit dialog over a menu, its first button focused."""
    root = menu()
    root.handle_event(Resized(W, H))
    chosen: list[str] = []
    dialog = Dialog("Quit the game?", "Progress since the last checkpoint will be lost. "
                    "Do you really want to quit to the desktop?", ("Quit", "Stay"),
                    on_choice=chosen.append)
    dialog.open(over=root)
    return Scene([root], dialog=dialog, root=root, chosen=chosen)


def settings_pages() -> list[tuple[str, Container]]:
    """Three pages of a settings screen."""
    video = VBox(spacing=10, align="start")
    video.pack(Dropdown(RESOLUTIONS, 1))
    video.pack(Button("Fullscreen"))
    audio = VBox(spacing=10)
    audio.pack(Button("Music: 80%"))
    audio.pack(Button("Effects: 60%"))
    keys = VBox(spacing=10)
    keys.pack(Button("Rebind keys"))
    return [("Video", video), ("Audio", audio), ("Keys", keys)]


def tabs_scene() -> Scene:
    """Tabs with the bar focused (left) and the focus in a page (right), one disabled."""
    roots = []
    tabs = []
    for x, focus in ((20, "bar"), (340, "page")):
        root = Container()
        widget = root.pack(Tabs(settings_pages(), selected_index=0 if focus == "bar" else 1,
                                position=(x, 30), size=(280, 200)))
        if focus == "page":
            widget.page.children[0].grab_focus()
        else:
            widget.bar.grab_focus()
        roots.append(root)
        tabs.append(widget)
    root = Container()
    pages = [("Video", VBox()), ("Audio", VBox()), ("Keys", VBox())]
    pages[0][1].pack(Dropdown(RESOLUTIONS, 1))
    disabled = root.pack(Tabs(pages, position=(20, 260), size=(600, 110)))
    disabled.enabled = False
    roots.append(root)
    return Scene(roots, bar_focused=tabs[0], page_focused=tabs[1], disabled=disabled)


def window_scene() -> Scene:
    """Two overlapping windows over a menu: Sound in front with the keyboard, Stats behind."""
    root = menu()
    root.handle_event(Resized(W, H))
    stats = VBox(spacing=8, align="stretch")
    stats.pack(Label("Orbs: 12"))
    stats.pack(Label("Left: 01:30"))
    stats.pack(Button("Close"))
    back = Window("Stats", stats, position=(30, 60), size=(230, 190)).open(over=root)
    sound = VBox(spacing=8, align="stretch")
    sound.pack(Label("Volume"))
    sound.pack(Slider(value=0.6))
    front = Window("Sound", sound, position=(190, 170), size=(260, 130)).open(over=root)
    return Scene([root], root=root, back=back, front=front)


def scene(name: str) -> Scene:
    """The scene called `name` (one of SCENES)."""
    return {"dropdown": dropdown_scene, "dialog": dialog_scene, "tabs": tabs_scene,
            "window": window_scene}[name]()


def render_gl(theme: Theme, drawn: Scene) -> np.ndarray:
    """The scene drawn by the GL renderer (a GL context must be current)."""
    return draw_with_gl(theme, drawn, (W, H))


def render_software(theme: Theme, drawn: Scene) -> np.ndarray:
    """The scene drawn by the software renderer."""
    return draw_with_software(theme, drawn, (W, H))


if __name__ == "__main__":
    import os

    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from guikit.backends.sdl import SDLWindow
    from guikit.imageio import save_png

    window = SDLWindow("screenshot", (64, 64), headless=True, vsync=False)
    window.make_current()
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    for theme_name in Theme.builtin_names():
        for name in SCENES:
            out = folder / f"widgets_{name}_{theme_name}.png"
            save_png(out, render_gl(Theme.builtin(theme_name), scene(name)))
            print(out)
    window.close()

