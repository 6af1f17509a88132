"""Every colour the demo draws comes from the theme: `--theme light` gives a light game.

The demo's own colours (backgrounds, headings, key and gamepad labels, the HUD's
panels, the pause's veil, the crosshair and arrow) live in a [demo] section that
both bundled themes carry; a theme without it falls back to the built-in colours
and says so once.
"""

from __future__ import annotations

import logging
import re
from pathlib import Path

import numpy as np
import pytest
from game_support import demo_app

from demo import screens
from demo.__main__ import main
from guikit.imageio import load_image
from guikit.screencheck import ProbeRenderer
from guikit.theme import Theme
from states import look

ROOT = Path(__file__).resolve().parents[2]
THEMES = ROOT / "guikit" / "data" / "themes"


@pytest.fixture(scope="module")
def app(tmp_path_factory):
    yield from demo_app(tmp_path_factory.mktemp("config"))


def test_both_bundled_themes_carry_every_demo_colour():
    names = {field for field in look.DemoStyle.__dataclass_fields__}
    for name in ("default", "light"):
        theme = Theme.builtin(name)
        assert set(theme.tables["demo"]) == names, name
        assert "demo" in theme.tables["theme"]["app_sections"]


def values(style):
    """The style's colours in 8-bit steps (a theme file writes them as #rrggbbaa)."""
    return {name: tuple(round(c * 255) for c in getattr(style, name))
            for name in look.DemoStyle.__dataclass_fields__}


def test_the_default_theme_s_demo_section_is_the_built_in_look():
    assert values(look.style_of(Theme.builtin("default"))) == values(look.builtin_colors())


def test_a_theme_naming_its_app_sections_loads_without_the_app_s_style():
    text = '[theme]\napp_sections = ["mygame"]\n[mygame]\nsky = "#123456"\n'
    assert Theme.from_toml(text).tables["mygame"]["sky"] == "#123456"
    with pytest.raises(ValueError, match="unknown section"):
        Theme.from_toml('[mygame]\nsky = "#123456"\n')
    with pytest.raises(ValueError, match="app_sections"):
        Theme.from_toml('[theme]\napp_sections = "mygame"\n')


def test_the_light_theme_gives_a_light_title_menu_and_game(app):
    light = look.style_of(Theme.builtin("light"))
    for name in ("title", "menu", "settings-controls", "results"):
        screens.set_theme(app, "light")
        screens.show(app, name)
        frame = screens.frame(app)
        top_left = frame[2, 2, :3].astype(int)
        assert np.abs(top_left - np.array(light.background_top[:3]) * 255).max() <= 3, name
    screens.set_theme(app, "default")
    dark = screens.frame(app)[2, 2, :3].astype(int)
    assert np.abs(dark - np.array(look.BACKGROUND_TOP[:3]) * 255).max() <= 3


def _colours_drawn(app, name, theme):
    probe = ProbeRenderer(app.size, theme=theme)
    screens.show(app, name)
    probe.begin_frame(*app.size)
    for state in screens.visible_states(app.stack):
        state.draw(probe)
    probe.end_frame()
    return {tuple(round(c, 3) for c in item.color) for item in probe.drawn if item.color}


def test_a_custom_theme_restyles_every_colour_the_demo_draws_itself(app, tmp_path):
    # Every demo colour a shade of green the built-in look never uses.
    fields = list(look.DemoStyle.__dataclass_fields__)
    greens = {name: f"#10{index * 8 + 40:02x}20" for index, name in enumerate(fields)}
    text = (THEMES / "default.toml").read_text(encoding="utf-8")
    text = re.sub(r"\[demo\].*", "", text, flags=re.S)
    text += "[demo]\n" + "".join(f'{name} = "{value}"\n' for name, value in greens.items())
    custom = Theme.from_toml(text, file=str(tmp_path / "green.toml"))
    app.renderer.theme = custom
    builtin = {tuple(round(c, 3) for c in getattr(look.builtin_colors(), name))
               for name in fields} - {tuple(round(c, 3) for c in (1.0, 1.0, 1.0, 1.0))}
    for name in screens.SCREENS:
        leaked = _colours_drawn(app, name, custom) & builtin
        assert not leaked, f"{name} draws built-in colours {leaked} under a theme of its own"
    app.renderer.theme = Theme.builtin("default")


def test_a_theme_without_the_demo_section_falls_back_with_one_warning(caplog, tmp_path):
    text = re.sub(r"\[demo\].*", "", (THEMES / "light.toml").read_text(encoding="utf-8"),
                  flags=re.S)
    bare = Theme.from_toml(text, file=str(tmp_path / "bare.toml"))
    with caplog.at_level(logging.WARNING, logger="states.look"):
        for _ in range(3):
            assert values(look.style_of(bare)) == values(look.builtin_colors())
    warnings = [r for r in caplog.records if "has no [demo] section" in r.getMessage()]
    assert len(warnings) == 1 and "bare.toml" in warnings[0].getMessage()


def test_python_m_demo_theme_light_draws_a_light_title(tmp_path, capsys):
    shot = tmp_path / "title.png"
    assert main(["--headless", "--frames", "3", "--screenshot", str(shot), "--theme", "light",
                 "--config-dir", str(tmp_path / "config")]) == 0
    light = look.style_of(Theme.builtin("light"))
    pixel = load_image(shot)[2, 2, :3].astype(int)
    assert np.abs(pixel - np.array(light.background_top[:3]) * 255).max() <= 3
