"""Pictures for docs/motion.md: the easings, motion caught mid-way, windows, a drag.

    PYTHONPATH=. python -m demo.motion_shots docs/images
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

CELL_W, CELL_H = 168, 120
COLUMNS = 8
INK = (0.86, 0.89, 0.95, 1.0)
CURVE = (1.0, 0.74, 0.25, 1.0)
GUIDE = (0.30, 0.34, 0.44, 1.0)
PANEL = (0.09, 0.11, 0.16, 1.0)
BACK = (0.05, 0.06, 0.09, 1.0)


def easing_chart(path: Path) -> Path:
    """Every named easing as a small plot of value (up) against time (right)."""
    from guikit.anim import EASINGS
    from guikit.imageio import save_png
    from guikit.render.software import SoftwareRenderer

    # Two families a row (in, out, in_out, out_in each), linear last.
    names = [*(n for n in EASINGS if n != "linear"), "linear"]
    rows = -(-len(names) // COLUMNS)
    width, height = COLUMNS * CELL_W + 8, rows * CELL_H + 8
    renderer = SoftwareRenderer()
    renderer.begin_frame(width, height)
    renderer.fill_rect((0, 0, width, height), BACK)
    for index, name in enumerate(names):
        x0 = 8 + (index % COLUMNS) * CELL_W
        y0 = 8 + (index // COLUMNS) * CELL_H
        _plot(renderer, EASINGS[name], name, x0, y0)
    renderer.end_frame()
    return save_png(path, renderer.read_pixels())


def _plot(renderer, curve, name: str, x0: float, y0: float) -> None:
    renderer.fill_rect((x0, y0, CELL_W - 8, CELL_H - 8), PANEL)
    left, right = x0 + 10, x0 + CELL_W - 18
    # Value 0 and 1 lines, with room above and below for back's and elastic's overshoot.
    low, high = y0 + CELL_H - 24, y0 + 46
    renderer.fill_rect((left, low, right - left, 1), GUIDE)
    renderer.fill_rect((left, high, right - left, 1), GUIDE)
    steps = 600  # dense enough that the steep parts (circ, elastic) stay a line
    for step in range(steps + 1):
        t = step / steps
        value = curve(t)
        x = left + t * (right - left)
        y = low - value * (low - high)
        renderer.fill_rect((x - 1, y - 1, 2.5, 2.5), CURVE)
    renderer.text(name, (x0 + 8, y0 + 6), size=13, color=INK)


def transition_shots(out: Path, size: tuple[int, int] = (960, 540)) -> list[Path]:
    """The demo caught mid-way through its screen transitions: a slide and a fade."""
    import tempfile

    from guikit.events import Key
    from guikit.testing import Driver

    from . import build_app

    paths = []
    with tempfile.TemporaryDirectory() as config:
        app = build_app(headless=True, size=size, config_dir=config)
        with Driver(app) as drive:
            drive.tap(Key.RETURN)  # title -> menu (a fade)
            drive.step(3)
            paths.append(drive.screenshot(out / "motion-fade-title-menu.png"))
            drive.settle()
            drive.tap(Key.DOWN)
            drive.tap(Key.DOWN)
            drive.tap(Key.RETURN)  # Settings slides in from the right
            drive.step(2)
            paths.append(drive.screenshot(out / "motion-slide-settings.png"))
            drive.settle()
    return paths


def loadout_shots(out: Path, size: tuple[int, int] = (960, 540)) -> list[Path]:
    """The Loadout: a perk dragged halfway to a slot, a refused drop mid-shake, and the
    menu's buttons mid-way through their hover fade."""
    import tempfile

    from guikit.events import Key, MouseButtonPressed, MouseButtonReleased, MouseMoved
    from guikit.testing import Driver

    from . import build_app

    paths = []
    with tempfile.TemporaryDirectory() as config:
        app = build_app(headless=True, size=size, config_dir=config)
        with Driver(app) as drive:
            drive.tap(Key.RETURN)
            drive.settle()
            drive.tap(Key.RETURN)  # Play: the Loadout
            drive.settle()
            screen = app.stack.top
            drive.tap(Key.LEFT)  # Start to Back: both buttons fade (0.1 s, 6 frames)
            drive.step(2)
            paths.append(drive.screenshot(out / "motion-hover-fade.png"))
            drive.step(10)
            card = next(c for c in screen.cards if c.perk.id == "bounty")
            slot = screen.slots[1]
            (cx, cy), (sx, sy) = _centre(card), _centre(slot)
            drive.send(MouseMoved(cx, cy), MouseButtonPressed(cx, cy, 1))
            for step in range(1, 9):
                t = step / 10
                drive.send(MouseMoved(cx + (sx - cx) * t, cy + (sy - cy) * t))
            paths.append(drive.screenshot(out / "motion-drag-loadout.png"))
            for step in range(9, 11):
                t = step / 10
                drive.send(MouseMoved(cx + (sx - cx) * t, cy + (sy - cy) * t))
            drive.send(MouseButtonReleased(sx, sy, 1))
            drive.step(2)
            paths.append(drive.screenshot(out / "motion-drop-ease.png"))
        app.close()
    return paths


def _centre(widget) -> tuple[float, float]:
    x, y = widget.absolute_position
    return x + widget.size[0] / 2, y + widget.size[1] / 2


def _menu(theme, size: tuple[int, int], names: tuple[str, ...], heading_size: int):
    """A Root of a centred "Main Menu" column: the heading, then a button per name."""
    from guikit import Button, Label, Root, VBox

    menu = VBox(anchor="center", spacing=12, align="stretch")
    menu.pack(Label("Main Menu", size=heading_size))
    for name in names:
        menu.pack(Button(name))
    return Root(menu, theme=theme, window_size=size)


def window_shot(out: Path, size: tuple[int, int] = (800, 450)) -> Path:
    """Two Windows over a menu, drawn by the GL renderer: Sound in front with the keys."""
    from guikit import Button, Label, Slider, VBox, Window
    from guikit.backends.sdl import SDLWindow
    from guikit.gl import Framebuffer, Texture2D
    from guikit.imageio import save_png
    from guikit.render.gl import GLRenderer
    from guikit.theme import Theme

    theme = Theme.builtin("default")
    root = _menu(theme, size, ("Continue", "Settings", "Quit"), heading_size=44)
    stats = VBox(spacing=8, align="stretch")
    for line in ("Orbs: 12 / 30", "Time left: 01:30", "Best: 4200"):
        stats.pack(Label(line))
    stats.pack(Button("Close"))
    Window("Stats", stats, position=(40, 60), size=(250, 230)).open(over=root)
    sound = VBox(spacing=8, align="stretch")
    sound.pack(Label("Music"))
    sound.pack(Slider(value=0.7))
    sound.pack(Label("Effects"))
    sound.pack(Slider(value=0.4))
    Window("Sound", sound, position=(470, 150), size=(290, 210)).open(over=root)
    window = SDLWindow("shots", (64, 64), headless=True, vsync=False)
    window.make_current()
    try:
        with Texture2D(*size, "rgba8") as texture, Framebuffer(texture) as target, \
                GLRenderer(theme) as renderer:
            target.clear(theme.background)
            renderer.begin_frame(*size)
            root.draw(renderer)
            renderer.end_frame()
            return save_png(out / "motion-windows.png", target.read())
    finally:
        window.close()


def _fade_cells(renderer: Any, root: Any, size: tuple[int, int], change: Callable[[], object],
                seconds: float) -> list[Any]:
    """The frames before `change`, mid-way through its `seconds` of transition, and after."""
    cells = [_cell(renderer, root, size)]
    change()
    _cell(renderer, root, size)  # the change is seen: the fades start
    root.update(seconds / 2)
    cells.append(_cell(renderer, root, size))
    root.update(seconds)
    cells.append(_cell(renderer, root, size))
    return cells


def widget_fade_shot(out: Path) -> Path:
    """A check box, a switch and a list box each taking the focus from a button: the frame
    before, mid-way through the 0.1 s style transition, and after (left to right)."""
    import numpy as np

    from guikit import Button, Checkbox, Dropdown, Root, ToggleSwitch, VBox, anim
    from guikit.imageio import save_png
    from guikit.render.software import SoftwareRenderer
    from guikit.theme import Theme

    anim.reduce_motion = False
    theme = Theme.builtin("default")
    size = (240, 116)
    renderer = SoftwareRenderer(theme)
    rows = []
    for make in (lambda: Checkbox("Vertical sync", True), lambda: ToggleSwitch("Music", True),
                 lambda: Dropdown(["High", "Low"])):
        column = VBox(anchor="center", spacing=12, align="stretch")
        column.pack(Button("Start"))
        widget = column.pack(make())
        root = Root(column, theme=theme, window_size=size)
        root.update(1 / 60)  # the tree's time runs, so its styles ease
        cells = _fade_cells(renderer, root, size, widget.grab_focus,
                            theme.style_for(widget).transition)
        rows.append(np.concatenate(cells, axis=1))
    return save_png(out / "motion-widget-fades.png", np.concatenate(rows, axis=0))


def tab_fade_shot(out: Path) -> Path:
    """A tab bar with the focus: the pointer comes onto a tab (top), and Right switches to
    the next tab (bottom): the frame before, mid-way through the 0.1 s transition, and
    after (left to right). Each tab fades on its own."""
    import numpy as np

    from guikit import Label, Root, Tabs, anim
    from guikit.events import Key, KeyPressed, KeyReleased, MouseMoved
    from guikit.imageio import save_png
    from guikit.render.software import SoftwareRenderer
    from guikit.theme import Theme

    anim.reduce_motion = False
    theme = Theme.builtin("default")
    size = (320, 96)
    renderer = SoftwareRenderer(theme)
    rows = []
    for change in ("hover", "switch"):
        tabs = Tabs([("Video", Label("Resolution")), ("Audio", Label("Volume")),
                     ("Keys", Label("Bindings"))], anchor="center")
        root = Root(tabs, theme=theme, window_size=size)
        root.update(1 / 60)  # the tree's time runs, so its styles ease
        root.layout()

        def act(change: str = change, tabs: Tabs = tabs, root: Root = root) -> None:
            if change == "hover":
                bx, by = tabs.bar.absolute_position
                tx, ty, tw, th = tabs.bar.tab_rects(theme)[2]
                root.handle_event(MouseMoved(bx + tx + tw / 2, by + ty + th / 2))
            else:
                tabs.bar.handle_event(KeyPressed(Key.RIGHT))
                tabs.bar.handle_event(KeyReleased(Key.RIGHT))

        cells = _fade_cells(renderer, root, size, act, tabs.style(theme).transition)
        rows.append(np.concatenate(cells, axis=1))
    return save_png(out / "motion-tab-fades.png", np.concatenate(rows, axis=0))


def _cell(renderer, root, size):
    renderer.begin_frame(*size)
    renderer.fill_rect((0, 0, *size), root.layout_theme.background)
    root.draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()


def dialog_shot(out: Path, size: tuple[int, int] = (720, 420)) -> Path:
    """A Dialog (a modal Window) dragged by its heading off the centre of a dimmed menu."""
    from guikit import Dialog
    from guikit.imageio import save_png
    from guikit.input.events import MouseButtonPressed, MouseButtonReleased, MouseMoved
    from guikit.render.software import SoftwareRenderer
    from guikit.theme import Theme

    theme = Theme.builtin("default")
    root = _menu(theme, size, ("Play", "Settings", "Quit"), heading_size=40)
    dialog = Dialog("Quit the game?", "Progress since the last checkpoint will be lost.",
                    ("Quit", "Cancel")).open(over=root)
    root.layout()
    x, y, _w, bar = dialog.title_bar_rect()
    start = (x + 60, y + bar / 2)
    root.handle_event(MouseMoved(*start))
    root.handle_event(MouseButtonPressed(*start, 1))
    root.handle_event(MouseMoved(start[0] - 130, start[1] + 90))
    root.handle_event(MouseButtonReleased(start[0] - 130, start[1] + 90, 1))
    renderer = SoftwareRenderer(theme)
    return save_png(out / "motion-dialog-drag.png", _cell(renderer, root, size))


def main(argv: list[str]) -> int:
    out = Path(argv[0]) if argv else Path("docs/images")
    out.mkdir(parents=True, exist_ok=True)
    print(easing_chart(out / "motion-easings.png"))
    for path in (*transition_shots(out), *loadout_shots(out), window_shot(out),
                 widget_fade_shot(out), tab_fade_shot(out), dialog_shot(out)):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
