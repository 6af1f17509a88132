"""The examples gallery: every example runs headless as its users run it, and shows what it says.

All the examples start at once (one process each, as `python examples/NAME.py --headless
--frames N --screenshot PATH` plus the options that put it in the state its gallery
picture shows), so the module costs about one example's time. Each test then reads its
example's screenshot. The pictures in docs/images/gallery/ are these screenshots: run

    GUIKIT_UPDATE_GALLERY=1 python -m pytest tests/project/test_examples.py

to write them there (and look at them) after changing an example.
"""

from __future__ import annotations

import ast
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
from embedding_support import REPO, child_env

from guikit.imageio import load_image

EXAMPLES = REPO / "examples"
GALLERY = REPO / "docs" / "images" / "gallery"
RUNS = {
    "custom_widget": ["--frames", "4"],
    "main_menu_settings": ["--frames", "4", "--screen", "settings"],
    "theme_live_reload": ["--frames", "6", "--recolour-at", "3"],
    "big_list": ["--frames", "4", "--jump", "50000"],
    "hud_pygame": ["--frames", "20"],
    "hud_pysdl2_gl": ["--frames", "20"],
    "dialog_flow": ["--frames", "4", "--answer", "save"],
    "gamepad_menu": ["--frames", "3", "--virtual-pad"],
    "text_entry": ["--frames", "4", "--fill", "Ada Lovelace,9,ada@example"],
    "pygame_surface_menu": ["--frames", "8"],
    "pygame_opengl_menu": ["--frames", "8"],
    "pysdl2_menu": ["--frames", "8"],
    "language_switch": ["--frames", "4", "--language", "ar"],
    "rich_dialogue": ["--frames", "150", "--follow-link"],
    "windows": ["--frames", "6", "--drag-title", "Stats:200,40"],
    "inventory": ["--frames", "8", "--drag", "bag1:hand", "--drag", "bag4:body",
                  "--drag", "bag2:head", "--hold"],
}
"""Each example and the options of its gallery run (besides --headless and --screenshot)."""

AMBER = (246, 189, 74)


def near(pixels: np.ndarray, colour: tuple[int, int, int], tolerance: int = 24) -> np.ndarray:
    """Where pixels are within tolerance of colour on every channel."""
    return (np.abs(pixels[..., :3].astype(int) - colour) <= tolerance).all(axis=-1)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Run every example at once; name -> (the finished process, its screenshot)."""
    out = tmp_path_factory.mktemp("examples")
    started = {}
    for name, options in RUNS.items():
        shot = out / f"{name}.png"
        video = "dummy" if name.startswith("pygame_surface") else "offscreen"
        process = subprocess.Popen(
            [sys.executable, str(EXAMPLES / f"{name}.py"), "--headless", "--screenshot",
             str(shot), *options], cwd=out, env=child_env(video), stdout=subprocess.PIPE,
            stderr=subprocess.PIPE, text=True)
        started[name] = (process, shot)
    done = {}
    for name, (process, shot) in started.items():
        stdout, stderr = process.communicate(timeout=180)
        done[name] = (subprocess.CompletedProcess(process.args, process.returncode, stdout,
                                                  stderr), shot)
    if os.environ.get("GUIKIT_UPDATE_GALLERY"):
        GALLERY.mkdir(parents=True, exist_ok=True)
        for name, (result, shot) in done.items():
            if result.returncode == 0:
                shutil.copy(shot, GALLERY / f"{name}.png")
    return done


def shot_of(runs, name: str) -> tuple[np.ndarray, str]:
    result, shot = runs[name]
    assert result.returncode == 0, result.stderr[-3000:]
    return load_image(shot), result.stdout


# ------------------------------------------------------------------------ the gallery
def test_every_example_is_run_here_and_pictured_in_the_gallery():
    found = {path.stem for path in EXAMPLES.glob("*.py") if not path.name.startswith("_")}
    assert found == set(RUNS)
    page = (REPO / "docs" / "gallery.md").read_text("utf-8")
    for name in RUNS:
        assert (GALLERY / f"{name}.png").is_file(), name
        assert f"images/gallery/{name}.png" in page and f"examples/{name}.py" in page, name


@pytest.mark.parametrize("name", sorted(RUNS))
def test_each_example_says_at_its_top_what_it_is_and_how_to_run_it(name):
    source = (EXAMPLES / f"{name}.py").read_text("utf-8")
    doc = ast.get_docstring(ast.parse(source))
    assert doc and len(doc.splitlines()[0]) < 100
    assert f"python examples/{name}.py" in doc and "--headless --frames" in " ".join(doc.split())


@pytest.mark.parametrize("name", sorted(RUNS))
def test_each_example_runs_headless_and_saves_its_screenshot(runs, name):
    pixels, _ = shot_of(runs, name)
    assert pixels.ndim == 3 and pixels.shape[2] == 4
    assert len(np.unique(pixels[..., :3].reshape(-1, 3), axis=0)) > 20  # not a blank frame


# ----------------------------------------------------------------- what each one shows
def test_custom_widget_draws_its_stars_from_the_ratings(runs):
    pixels, _ = shot_of(runs, "custom_widget")
    # Three rows of five 28-pixel stars: 4 + 3 + 5 filled, the rest in the empty colour.
    filled = near(pixels, AMBER, 10).sum() / 28**2
    empty = near(pixels, (0x3A, 0x41, 0x50), 6).sum() / 28**2
    assert round(filled) == 12 and round(empty) == 3


def test_settings_screen_lays_out_every_control_inside_its_panel(runs):
    pixels, _ = shot_of(runs, "main_menu_settings")
    amber = np.argwhere(near(pixels, AMBER, 30))  # the slider's fill and thumb
    assert len(amber) > 200
    top, left = amber.min(axis=0)
    bottom, right = amber.max(axis=0)
    assert 0 < left < right < pixels.shape[1] and 0 < top < bottom < pixels.shape[0] / 2


def test_theme_live_reload_draws_the_edited_colour(runs):
    pixels, stdout = shot_of(runs, "theme_live_reload")
    assert stdout.startswith("watching ")
    assert near(pixels, (0x3F, 0xC1, 0xB0), 12).sum() > 2000  # the selected button, recoloured
    assert near(pixels, AMBER, 12).sum() < 50  # no amber fill left


def test_big_list_shows_the_jumped_to_row_selected_with_dark_text(runs):
    pixels, _ = shot_of(runs, "big_list")
    rows = np.where(near(pixels, AMBER, 12).sum(axis=1) > 300)[0]
    assert len(rows) >= 20  # one selected row's fill, 30 pixels high
    band = pixels[rows.min():rows.max() + 1, 70:560, :3].astype(int)
    dark = (band.max(axis=2) < 90).sum()
    assert dark > 150  # its custom columns drawn in the selected tone, not light on amber


def test_the_hud_is_the_same_over_pygame_surfaces_and_pysdl2_gl(runs):
    surface, _ = shot_of(runs, "hud_pygame")
    gl, _ = shot_of(runs, "hud_pysdl2_gl")
    assert surface.shape == gl.shape
    for box in ((slice(0, 80), slice(0, 260)), (slice(0, 60), slice(680, 800)),
                (slice(440, 480), slice(250, 550))):
        a, b = surface[box][..., :3].astype(int), gl[box][..., :3].astype(int)
        assert (a.max(axis=2) > 150).sum() > 100  # text and the bar are there
        assert np.abs(a - b).max(axis=2).mean() < 3  # and look the same in both renderers


def test_dialog_flow_asks_its_second_question_after_save(runs):
    pixels, stdout = shot_of(runs, "dialog_flow")
    assert stdout == ""  # no answer yet: the flow waits on the overwrite question
    buttons = np.argwhere(near(pixels, (240, 170, 60), 40))
    assert len(buttons) > 1000  # the focused Overwrite button
    assert buttons[:, 1].max() < pixels.shape[1] / 2 + 40  # left of Cancel


def test_gamepad_menu_is_played_with_sdls_virtual_controller(runs):
    pixels, stdout = shot_of(runs, "gamepad_menu")
    assert stdout.strip().splitlines() == ["chose Co-op"]
    amber = np.argwhere(near(pixels, (240, 170, 60), 40))
    assert len(amber) > 1000 and 190 < amber[:, 0].mean() < 250  # the third button lit


def test_text_entry_marks_the_wrong_fields_and_disables_create(runs):
    pixels, stdout = shot_of(runs, "text_entry")
    red = np.argwhere(near(pixels, (240, 115, 115), 40))
    assert len(red) > 100
    rows = set(red[:, 0] // 52)  # two messages, on the Age and E-mail rows
    assert len(rows) == 2
    assert "created" not in stdout


def test_language_switch_shows_the_menu_in_arabic_mirrored(runs):
    pixels, stdout = shot_of(runs, "language_switch")
    assert stdout.strip().splitlines() == ["ar (rtl): بقيت 3 كرات"]  # Arabic's form for 3
    amber = near(pixels, AMBER, 30)
    counts = amber.sum(axis=1)
    chooser = np.where(counts > 190)[0]  # the focused Language selector's face
    below = np.arange(len(counts)) > chooser.max() + 10
    bar = np.where((counts > 100) & (counts < 160) & below)[0]  # the volume slider's fill
    assert len(chooser) > 10 and len(bar) >= 3
    chooser_x = np.where(amber[chooser].any(axis=0))[0]
    bar_x = np.where(amber[bar].any(axis=0))[0]
    # The volume slider's fill ends where its track does, at the right: it fills from the right.
    assert abs(bar_x.max() - chooser_x.max()) <= 4 and bar_x.min() - chooser_x.min() > 40
    # The Language caption is right of its selector (the selector's glowing rim aside).
    band = pixels[chooser.min():chooser.max() + 1, :, :3]
    text_x = np.where((band.min(axis=2) > 140).any(axis=0))[0]
    text_x = text_x[(text_x < chooser_x.min() - 6) | (text_x > chooser_x.max() + 6)]
    assert len(text_x) > 4 and text_x.min() > chooser_x.max()


def test_rich_dialogue_types_its_line_out_then_follows_the_link(runs):
    pixels, stdout = shot_of(runs, "rich_dialogue")
    revealed, followed = stdout.strip().splitlines()
    characters, frame = (int(word) for word in re.findall(r"\d+", revealed)[1:3])
    # 50 characters a second at one 1/60 s step a frame: typed out, not shown at once.
    assert revealed.startswith("line 1:") and abs(frame - characters / 50 * 60) <= 2
    assert followed == "followed map"
    cyan = np.argwhere(near(pixels, (0x4F, 0xD8, 0xFF), 30))  # [color=#4fd8ff]cyan orbs
    assert len(cyan) > 80
    focused = np.argwhere(near(pixels, AMBER, 20))  # the followed link, on its focus fill
    assert len(focused) > 600
    assert abs(focused[:, 0].mean() - cyan[:, 0].mean()) < 12  # on the same line
    assert focused[:, 1].min() > cyan[:, 1].max()  # after the orbs
    note = pixels[:cyan[:, 0].min() - 40, :, :3].min(axis=2) > 170  # the note, above the box
    assert note.sum() > 300


def test_windows_a_dragged_title_bar_moves_its_window_to_the_front(runs):
    pixels, stdout = shot_of(runs, "windows")
    sound, stats = stdout.strip().splitlines()  # back to front
    assert sound.startswith("Sound at (330, 150)")
    assert stats.startswith("Stats at (240, 130)") and stats.endswith("the keyboard")
    x, y, width, height = (int(n) for n in re.findall(r"\d+", stats)[:4])
    # Its border is the accent colour (it has the keyboard), drawn over the Sound window.
    top = near(pixels[y:y + 2, x + 10:x + width - 10], AMBER, 60).any(axis=0)
    right = near(pixels[y + 10:y + height - 10, x + width - 2:x + width], AMBER, 60).any(axis=1)
    assert top.mean() > 0.9 and right.mean() > 0.9


def test_inventory_drops_where_an_item_fits_and_refuses_elsewhere(runs):
    pixels, stdout = shot_of(runs, "inventory")
    assert stdout.strip().splitlines() == ["Sword: bag1 -> hand",
                                           "refused: Potion does not go in body"]
    middle = pixels.shape[1] * 0.64  # the Bag panel is left of it, Equipped right
    sword = np.argwhere(near(pixels, (120, 161, 219), 12))
    assert len(sword) > 2000 and sword[:, 1].min() > middle  # in the hand slot only
    potion = np.argwhere(near(pixels, (92, 194, 115), 12))
    assert len(potion) > 2000 and potion[:, 1].max() < middle  # still in the bag
    helmet = np.argwhere(near(pixels, (178, 124, 78), 12))  # held: its preview, 85% opaque
    assert len(helmet) > 2000 and helmet[:, 1].min() > middle  # over the head slot
    accept = np.argwhere(near(pixels, AMBER, 30))
    assert (accept[:, 1] > middle).sum() > 200  # the head slot's accept border


def test_language_switch_catalogs_pass_the_i18n_check(monkeypatch):
    # A message added to the example without its three translations fails here.
    from guikit.i18n.__main__ import main as i18n_tool

    monkeypatch.chdir(REPO)  # the template names its sources from the checkout's root
    assert i18n_tool(["check", "--domain", "language_switch", "--folder", "examples/locale",
                      "examples/language_switch.py"]) == 0


@pytest.mark.parametrize("name", sorted(RUNS))
def test_each_example_imports_the_current_paths_not_the_deprecated_ones(name):
    # An example is what users copy: it must not teach guikit.events, guikit.actions...
    from guikit._moved import MOVED

    tree = ast.parse((EXAMPLES / f"{name}.py").read_text("utf-8"))
    imported = {node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)}
    imported |= {alias.name for node in ast.walk(tree) if isinstance(node, ast.Import)
                 for alias in node.names}
    assert not imported & set(MOVED), imported & set(MOVED)


def test_python_blocks_name_only_examples_that_exist():
    # The gallery page and the tutorial point at examples by path: each exists.
    for page in ("gallery.md", "writing-a-widget.md"):
        text = (REPO / "docs" / page).read_text("utf-8")
        for name in re.findall(r"examples/(\w+)\.py", text):
            assert (EXAMPLES / f"{name}.py").is_file(), (page, name)
