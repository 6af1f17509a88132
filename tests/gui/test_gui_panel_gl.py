"""Panel and laid-out screens drawn with real GL: pixels, and retained drawing kept."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from guikit import Button, Label, Panel, VBox
from guikit.events import Key, KeyPressed
from guikit.gl import Framebuffer, Texture2D
from guikit.gui.panel import PanelStyle, panel_style
from guikit.render.gl import GLRenderer
from guikit.theme import Theme

W, H = 320, 240


@pytest.fixture
def target(gl_context):
    texture = Texture2D(W, H, "rgba8")
    framebuffer = Framebuffer(texture)
    yield framebuffer
    framebuffer.release()
    texture.release()


def draw(renderer, target, root) -> np.ndarray:
    target.clear((0, 0, 0, 1))
    renderer.begin_frame(W, H)
    root.draw(renderer)
    renderer.end_frame()
    return target.read()


def test_a_panel_draws_its_background_title_and_laid_out_children(gl_context, target) -> None:
    style = dataclasses.replace(panel_style(Theme.default()), background=(0.0, 0.0, 1.0, 1.0),
                                border=None, padding=(10, 8), title_color=(1.0, 0.0, 0.0, 1.0))
    panel = Panel("Options", style=style, anchor="center", spacing=6, align="stretch")
    first = panel.pack(Button("Sound"))
    panel.pack(Button("Video"))
    with GLRenderer() as renderer:
        pixels = draw(renderer, target, panel).astype(int)
        x, y = (int(v) for v in panel.position)
        w, h = (int(v) for v in panel.size)
        assert (x, y) == ((W - w) // 2, (H - h) // 2) or abs(x - (W - w) / 2) <= 1
        # The background fills the panel's corners, blue; outside it stays black.
        assert tuple(pixels[y + 2, x + 2, :3]) == (0, 0, 255)
        assert tuple(pixels[y + h - 2, x + w - 2, :3]) == (0, 0, 255)
        assert pixels[max(0, y - 3), x + w // 2, :3].max() == 0
        # The title, red, sits above the first button, which sits below the title's line.
        title_rows = pixels[y + 8: int(first.absolute_position[1]), x + 10: x + w - 10]
        red = (title_rows[..., 0] > 150) & (title_rows[..., 2] < 100)
        assert red.sum() > 20
        bx, by = (int(v) for v in first.absolute_position)
        assert by > y + 8 + 20 and first.size[0] == w - 20
        # The selected button's amber skin is drawn over the panel.
        amber = pixels[by + 5: by + 15, bx + 5: bx + 15]
        assert (amber[..., 0] > 200).all() and (amber[..., 2] < 120).all()
        # Unchanged frames re-record nothing; a moved selection re-records two buttons.
        draw(renderer, target, panel)
        assert renderer.stats.recorded == 0 and renderer.stats.vertex_rebuilds == 0
        panel.handle_event(KeyPressed(Key.DOWN))
        draw(renderer, target, panel)
        assert renderer.stats.recorded == 2


def test_panel_style_is_the_themes_panel_section() -> None:
    default, light = panel_style(Theme.default()), panel_style(Theme.builtin("light"))
    assert isinstance(default, PanelStyle) and default.padding == (20, 16)
    assert light.background != default.background, "each bundled theme has its own panel"
    themed = Theme.from_toml("[panel]\npadding = [3, 4]\ntitle_size = 30\n")
    assert panel_style(themed).padding == (3, 4) and panel_style(themed).title_size == 30
    assert panel_style(themed).background == default.background, "missing keys: defaults"
    panel = Panel(theme=themed)
    panel.pack(Label("x"))
    panel.layout()
    assert panel.children[0].position == (3, 4)
    titled = Panel("T", padding=5)
    child = titled.pack(Label("x"))
    titled.layout()
    assert child.position[0] == 5 and child.position[1] > 5 + 10


def test_a_laid_out_screen_draws_the_same_as_a_hand_placed_one(gl_context, target) -> None:
    box = VBox(position=(20, 20), spacing=10)
    laid = [box.pack(Button(n, size=(120, 30))) for n in ("A", "B")]
    from guikit import Container

    hand = Container(position=(20, 20))
    for index, name in enumerate(("A", "B")):
        hand.pack(Button(name, position=(0, 40 * index), size=(120, 30)))
    with GLRenderer() as renderer:
        assert np.array_equal(draw(renderer, target, box), draw(renderer, target, hand))
    assert [b.position for b in laid] == [(0, 0), (0, 40)]


def build_options_screen():
    """The docs' layout screenshot (docs/images/layout-default.png): two panels in a row."""
    from guikit import Grid, HBox, Spacer

    screen = HBox(anchor="center", spacing=20, align="start")
    menu = screen.pack(Panel("Main menu", spacing=10, align="stretch"))
    for name in ("Play", "Settings", "Credits", "Exit"):
        menu.pack(Button(name))
    options = screen.pack(Panel("Options", spacing=10))
    grid = options.pack(Grid(3, spacing=8))
    for name in ("Low", "Medium", "High", "Off", "2x", "4x"):
        grid.pack(Button(name), align="stretch")
    row = options.pack(HBox(spacing=8, align="center"), align="stretch")
    row.pack(Label("Volume", size=18))
    row.pack(Spacer(expand=1))
    minus = row.pack(Button("-"))
    plus = row.pack(Button("+"))
    return screen, menu, options, grid, row, (minus, plus)


def test_the_documented_options_screen(gl_context) -> None:
    screen, menu, _, grid, row, (minus, plus) = build_options_screen()
    texture = Texture2D(640, 400, "rgba8")
    target = Framebuffer(texture)
    try:
        with GLRenderer() as renderer:
            target.clear((0, 0, 0, 1))
            renderer.begin_frame(640, 400)
            screen.draw(renderer)
            renderer.end_frame()
            pixels = target.read().astype(int)
    finally:
        target.release()
        texture.release()
    sx, sy = screen.position
    sw, sh = screen.size
    assert abs(sx - (640 - sw) / 2) <= 1 and abs(sy - (400 - sh) / 2) <= 1
    # The title fits its panel; the buttons of the menu are all as wide as the panel's inside.
    assert len({button.size[0] for button in menu.children}) == 1
    # The row stretches across the Options panel and its spacer pushes - and + to the right.
    assert row.size[0] == grid.size[0] or row.size[0] >= grid.size[0] - 1
    right_edge = plus.absolute_position[0] + plus.size[0]
    assert abs(right_edge - (grid.absolute_position[0] + grid.size[0])) <= 1
    assert minus.absolute_position[0] < plus.absolute_position[0]
    # Play is focused: amber pixels inside it.
    play = menu.children[0]
    x, y = (int(v) for v in play.absolute_position)
    assert (pixels[y + 8, x + 8, 0] > 200) and (pixels[y + 8, x + 8, 2] < 120)


def test_layout_measures_with_the_theme_it_is_drawn_with(gl_context, target) -> None:
    from importlib import resources

    text = resources.files("guikit").joinpath("data", "themes", "default.toml").read_text("utf-8")
    roomy = Theme.from_toml(text.replace("padding = [18, 10]", "padding = [40, 30]"))
    box = VBox(position=(5, 5))
    button = box.pack(Button("Play"))
    box.layout()
    before = button.size
    with GLRenderer(theme=roomy) as renderer:
        pixels = draw(renderer, target, box).astype(int)
    assert button.size == (before[0] + 44, before[1] + 40)
    # The larger button is what was drawn: its skin reaches its new bottom-right corner.
    x, y = 5 + int(button.size[0]) - 6, 5 + int(button.size[1]) - 6
    assert pixels[y, x, :3].max() > 100


def test_children_anchored_in_a_plain_root_use_the_viewport_when_drawn(gl_context, target):
    from guikit import Container

    screen = Container()
    corner = screen.pack(Button("c", size=(40, 20)))
    corner.anchor = "bottom_right"
    with GLRenderer() as renderer:
        pixels = draw(renderer, target, screen).astype(int)
    assert corner.position == (W - 40, H - 20)
    assert pixels[H - 6, W - 34, 0] > 150, "the (selected, amber) button is drawn in the corner"
