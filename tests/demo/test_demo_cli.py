"""The demo's command line: every user error is one line naming the value, exit status 2,
and nothing written; a window too tall for the title's text, and a second app in one
process, both work quietly."""

from __future__ import annotations

import logging
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from demo import build_app
from demo.__main__ import main

ROOT = Path(__file__).resolve().parents[2]
READ_ONLY = Path("/sys")  # read-only even for root, who ignores permission bits


def _bad_arguments(tmp: Path) -> list[tuple[list[str], str]]:
    (tmp / "a-file").write_text("not a folder")
    return [
        (["--frames", "-1"], "'-1'"),
        (["--frames", "0"], "'0'"),
        (["--frames", "ten"], "'ten'"),
        (["--size", "-5x3"], "'-5x3'"),
        (["--size", "1280"], "'1280'"),
        (["--size", "0x720"], "'0x720'"),
        (["--size", "99999x10"], "'99999x10'"),
        (["--screenshot", str(tmp / "missing" / "shot.png")], str(tmp / "missing")),
        (["--screenshot", str(tmp)], str(tmp)),
        (["--screenshot", str(READ_ONLY / "guikit-shot.png")], str(READ_ONLY)),
        (["--tour-dir", str(READ_ONLY / "guikit-tour")], str(READ_ONLY)),
        (["--tour-dir", str(tmp / "a-file")], str(tmp / "a-file")),
        (["--config-dir", str(tmp / "a-file")], str(tmp / "a-file")),
    ]


def test_each_bad_argument_is_one_line_naming_it_with_status_2_and_writes_nothing(
        tmp_path, capsys):
    cases = _bad_arguments(tmp_path)
    before = sorted(tmp_path.rglob("*"))
    for argv, named in cases:
        with pytest.raises(SystemExit) as stopped:
            status = main([*argv, "--headless"])
            raise SystemExit(status)
        err = capsys.readouterr().err
        assert stopped.value.code == 2, (argv, err)
        lines = err.strip().splitlines()
        assert len(lines) == 1, (argv, err)
        assert named in lines[0] and "error" in lines[0], (argv, err)
        assert "Traceback" not in err
    assert sorted(tmp_path.rglob("*")) == before
    assert not (READ_ONLY / "guikit-tour").exists()


def test_a_bad_argument_exits_2_from_the_real_command(tmp_path):
    result = subprocess.run([sys.executable, "-m", "demo", "--frames", "-1", "--headless"],
                            capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert result.returncode == 2
    assert result.stderr.strip() == ("python -m demo: error: argument --frames: frames must be "
                                     "a whole number, 1 or more, got '-1' (see --help)")
    assert result.stdout == ""


def test_help_names_the_command_it_was_started_as():
    result = subprocess.run([sys.executable, "-m", "demo", "--help"], capture_output=True,
                            text=True, timeout=60, cwd=ROOT)
    assert result.returncode == 0
    assert result.stdout.startswith("usage: python -m demo ")
    for option in ("--headless", "--frames", "--screenshot", "--size", "--config-dir",
                   "--no-vsync", "--tour-dir", "--theme"):
        assert option in result.stdout


def test_a_window_taller_than_the_fonts_limit_shows_the_title(tmp_path):
    # 10,250 px high scaled the title's 72 px text past the 1024 px a font can rasterise.
    shot = tmp_path / "tall.png"
    status = main(["--headless", "--size", "200x10250", "--frames", "1", "--screenshot", str(shot),
                   "--config-dir", str(tmp_path / "config")])
    assert status == 0
    from guikit.imageio import load_image

    image = load_image(shot)
    assert image.shape == (10250, 200, 4)
    assert image[:, :, :3].std() > 5  # the gradient and the title were drawn


def test_a_second_app_in_one_process_logs_no_pyopengl_warning(tmp_path, caplog):
    with caplog.at_level(logging.WARNING):
        for _ in range(2):
            app = build_app(headless=True, size=(64, 36), config_dir=tmp_path)
            app.run(frames=1)
            app.close()
    assert "PyOpenGL" not in caplog.text


def test_a_screenshot_folder_removed_while_running_is_one_line_not_a_traceback(tmp_path):
    # The path is checked before the window opens; if it goes away during the run, the
    # save fails with one line, status 2.
    folder = tmp_path / "shots"
    folder.mkdir()
    code = (
        "import sys, shutil\n"
        "import demo.__main__ as m\n"
        "real = m.run\n"
        "def run(app, args, headless):\n"
        f"    shutil.rmtree({str(folder)!r})\n"
        "    real(app, args, headless)\n"
        "m.run = run\n"
        f"sys.exit(m.main(['--headless', '--frames', '1', '--screenshot', "
        f"{str(folder / 'x.png')!r}, '--config-dir', {str(tmp_path / 'cfg')!r}]))\n")
    env = {**os.environ, "SDL_VIDEODRIVER": "offscreen", "PYOPENGL_PLATFORM": "egl"}
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            timeout=60, cwd=ROOT, env=env)
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    assert str(folder) in result.stderr


def test_the_getting_started_page_documents_every_demo_option():
    from demo.__main__ import build_parser

    readme = (ROOT / "docs" / "getting-started.md").read_text(encoding="utf-8")
    options = [option for action in build_parser()._actions for option in action.option_strings
               if option.startswith("--")]
    assert len(options) >= 7
    for option in options:
        assert f"`{option}" in readme, option
    assert "guikit-demo" in readme and "guikit[bake]" in readme and "guikit[pygame]" in readme


def _theme_with_selected_fill(path: Path, color: str) -> Path:
    path.write_text(f'[button.selected]\nfill = "{color}"\nfill_bottom = "{color}"\n',
                    encoding="utf-8")
    return path


def test_a_broken_or_missing_theme_is_one_line_naming_the_file_and_status_2(tmp_path, capsys):
    broken = tmp_path / "broken.toml"
    broken.write_text('[button.selected]\nfill = "not a colour"\n', encoding="utf-8")
    not_toml = tmp_path / "not-toml.toml"
    not_toml.write_text("[button\nfill = ", encoding="utf-8")
    missing = tmp_path / "missing.toml"
    before = sorted(tmp_path.rglob("*"))
    for theme, named in ((broken, "button.selected.fill"), (not_toml, "TOML"),
                         (missing, "light")):
        status = main(["--headless", "--frames", "1", "--theme", str(theme),
                       "--config-dir", str(tmp_path / "config")])
        err = capsys.readouterr().err
        assert status == 2, err
        lines = err.strip().splitlines()
        assert len(lines) == 1, err
        assert str(theme) in lines[0] and "--theme" in lines[0] and named in lines[0], err
    assert sorted(tmp_path.rglob("*")) == before, "nothing written, not even the config folder"


def _selected_fill(app, tmp_path, name):
    from guikit.imageio import load_image

    image = load_image(app.screenshot(tmp_path / f"{name}.png"))
    play = app.stack.top.buttons["Play"]
    x, y = play.absolute_position
    return image[int(y + play.size[1] * 0.75), int(x + 12), :3].astype(int)


def test_theme_light_and_a_theme_file_reloaded_when_saved(tmp_path):
    from demo.__main__ import apply_theme
    from guikit.events import Key, KeyPressed, KeyReleased
    from guikit.testing import Driver

    app = build_app(headless=True, size=(640, 360), config_dir=tmp_path / "config")
    try:
        app.post(KeyPressed(Key.RETURN))
        app.post(KeyReleased(Key.RETURN))
        app.run(frames=2)
        Driver(app).settle()  # the menu fades in from the title
        amber = _selected_fill(app, tmp_path, "default")
        assert amber[0] > 150 and amber[2] < 100, amber

        apply_theme(app, "light")
        app.run(frames=2)
        cobalt = _selected_fill(app, tmp_path, "light")
        assert cobalt[2] > 150 and cobalt[2] > cobalt[0] + 60, cobalt

        theme = _theme_with_selected_fill(tmp_path / "mine.toml", "#20d040")
        apply_theme(app, str(theme))
        app.run(frames=2)
        green = _selected_fill(app, tmp_path, "green")
        assert green[1] > 150 and green[0] < 100 and green[2] < 100, green

        time.sleep(0.3)  # the watcher looks at the file every 0.25 s
        _theme_with_selected_fill(theme, "#e02020")
        os.utime(theme, (time.time() + 5, time.time() + 5))  # a new mtime, however coarse
        app.run(frames=2)
        red = _selected_fill(app, tmp_path, "red")
        assert red[0] > 150 and red[1] < 100, red

        time.sleep(0.3)
        theme.write_text("[button.selected]\nfill = 3\n", encoding="utf-8")  # a broken save
        os.utime(theme, (time.time() + 10, time.time() + 10))
        app.run(frames=2)
        assert app.is_running
        assert np.abs(_selected_fill(app, tmp_path, "kept") - red).max() <= 3, \
            "a broken save keeps the last good theme"
    finally:
        app.close()
