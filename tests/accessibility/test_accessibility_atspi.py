"""A screen reader's view of a guikit app, through the real stack.

A private D-Bus session bus, the AT-SPI bus and its registry (Debian's dbus and
at-spi2-core) are started for this module; a guikit Application runs in another
process (tests/a11y_app.py) with accessibility on by default, and this process
reads its accessible tree over AT-SPI as Orca would, and acts on it. When the
bus cannot start the tests fail with the reason: they never skip.
"""

from __future__ import annotations

import queue
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from atspi_support import AccessibilityBus, AtspiReader
from jeepney import DBusAddress, DBusErrorResponse, new_method_call

APP = Path(__file__).parents[1] / "a11y_app.py"
ROOT = Path(__file__).resolve().parents[2]


class AppProcess:
    """The app under test: its stdout lines, and commands to its stdin."""

    def __init__(self, bus: AccessibilityBus, *args: str) -> None:
        env = bus.environment()
        env.update(SDL_VIDEODRIVER="offscreen", PYOPENGL_PLATFORM="egl",
                   SDL_AUDIODRIVER="dummy", PYTHONPATH=str(ROOT))
        self.process = subprocess.Popen(
            [sys.executable, str(APP), *args], stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1, env=env,
            cwd=ROOT)
        self.lines: queue.Queue[str] = queue.Queue()
        self.seen: list[str] = []
        threading.Thread(target=self._pump, daemon=True).start()
        self.expect("ready", timeout=60)

    def _pump(self) -> None:
        assert self.process.stdout is not None
        for line in self.process.stdout:
            self.lines.put(line.rstrip("\n"))

    def expect(self, wanted: str, *, timeout: float = 10.0) -> str:
        """Wait for a line starting with `wanted`; AssertionError with all output if none."""
        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            try:
                line = self.lines.get(timeout=max(0.01, left))
            except queue.Empty:
                line = None
            if line is not None:
                self.seen.append(line)
                if line.startswith(wanted):
                    return line
            if time.monotonic() >= deadline:
                raise AssertionError(f"the app never said {wanted!r}; it said:\n"
                                     + "\n".join(self.seen))

    def drain(self) -> list[str]:
        """The lines said since the last look."""
        out = []
        while True:
            try:
                out.append(self.lines.get_nowait())
            except queue.Empty:
                self.seen.extend(out)
                return out

    def send(self, command: str) -> None:
        assert self.process.stdin is not None
        self.process.stdin.write(command + "\n")
        self.process.stdin.flush()

    def close(self) -> None:
        if self.process.poll() is None:
            try:
                self.send("quit")
                self.process.wait(timeout=10)
            except (OSError, subprocess.TimeoutExpired):
                self.process.kill()
                self.process.wait()


@pytest.fixture(scope="module")
def bus():
    with AccessibilityBus() as started:
        started.set_enabled(True)
        yield started


@pytest.fixture(scope="module")
def reader(bus):
    connection = bus.reader()
    yield connection
    connection.close()


@pytest.fixture(scope="module")
def app(bus):
    process = AppProcess(bus, "widgets")
    yield process
    process.close()


def _tree(reader: AtspiReader, name: str = "a11y test app"):
    return reader.application_named(name)


def test_the_window_and_its_buttons_appear_with_names_roles_and_the_focus(app, reader):
    tree = _tree(reader)
    window = tree.children[0]
    assert (window.role_name, window.name) == ("frame", "a11y test app")
    buttons = [node.name for node in tree.find_all("push button")]
    assert buttons == ["Play", "Options", "Quit"]
    play = tree.find("push button", "Play")
    assert "focused" in play.states
    assert play.description == "Play the game"  # the tooltip
    assert "focused" not in tree.find("push button", "Options").states
    x, y, width, height = play.extents
    assert width > 20 and height > 10 and 0 <= x < 800 and 0 <= y < 600


def _stats(app):
    app.send("stats")
    line = app.expect("stats")
    return dict(part.split("=") for part in line.split()[1:])


def test_an_unchanged_frame_sends_nothing(app, reader):
    _tree(reader)
    before = _stats(app)["updates"]
    time.sleep(0.5)  # about 60 frames of the app's loop
    assert _stats(app)["updates"] == before


def test_a_slider_shows_its_value_and_range_and_takes_a_value(app, reader):
    slider = _tree(reader).find("slider", "Volume")  # named by the Label before it
    assert slider.value == (4.0, 0.0, 10.0)
    reader.set_value(slider, 7)
    app.expect("volume 7")
    tree = reader.wait_for(slider.bus_name, lambda t: t.find("slider").value[0] == 7,
                           what="the slider's new value")
    assert tree.find("slider").value == (7.0, 0.0, 10.0)


def test_a_checkbox_shows_its_state_and_its_default_action_toggles_it(app, reader):
    box = _tree(reader).find("check box", "Subtitles")
    assert "checked" in box.states
    assert reader.action_names(box) == ["click"]
    assert reader.do_action(box)
    app.expect("subtitles False")
    reader.wait_for(box.bus_name,
                    lambda t: "checked" not in t.find("check box", "Subtitles").states,
                    what="the check box to clear")


def test_the_default_action_on_a_button_activates_it(app, reader):
    play = _tree(reader).find("push button", "Play")
    assert reader.do_action(play)
    app.expect("clicked Play")


def test_a_dropdown_opens_from_its_default_action_and_an_option_is_chosen(app, reader):
    combo = _tree(reader).find("combo box", "Difficulty")
    assert combo.description.startswith("Easy")
    assert reader.do_action(combo)
    tree = reader.wait_for(combo.bus_name, lambda t: t.find("list item", "Hard"),
                           what="the open list")
    options = [item.name for item in tree.find("list", "Difficulty").children]
    assert options == ["Easy", "Hard"]
    assert "focused" in tree.find("list item", "Easy").states  # the chosen one, highlighted
    assert reader.do_action(tree.find("list item", "Hard"))
    app.expect("difficulty Hard")
    tree = reader.wait_for(combo.bus_name, lambda t: not t.find_all("list item"),
                           what="the list to close")
    assert tree.find("combo box", "Difficulty").description.startswith("Hard")


def test_focusing_a_tab_chooses_it(app, reader):
    tree = _tree(reader)
    tabs = tree.find_all("page tab")
    assert [tab.name for tab in tabs] == ["Video", "Audio"]
    assert "selected" in tabs[0].states and "selected" not in tabs[1].states
    assert reader.grab_focus(tabs[1])
    app.expect("tab 1")
    tree = reader.wait_for(tree.bus_name,
                           lambda t: "focused" in t.find("page tab", "Audio").states,
                           what="the Audio tab to take the focus")
    assert "selected" in tree.find("page tab", "Audio").states
    assert tree.find("label", "Audio settings")


def test_a_dialog_is_a_dialog_holding_the_focus_and_nothing_behind_it_can_be_clicked(app,
                                                                                    reader):
    bus_name = _tree(reader).bus_name
    app.send("dialog")
    tree = reader.wait_for(bus_name, lambda t: t.find("dialog", "Quit the game?"),
                           what="the dialog")
    dialog = tree.find("dialog", "Quit the game?")
    assert dialog.description == "Your progress is saved."
    assert [button.name for button in dialog.children] == ["Quit", "Cancel"]
    assert "focused" in dialog.children[0].states
    # Modal: a click on the menu behind it is refused, as the mouse's would be.
    reader.do_action(tree.find("push button", "Play"))
    app.send("stats")
    app.expect("stats")
    assert not any(line == "clicked Play" for line in app.drain())
    assert reader.do_action(dialog.children[1])
    app.expect("chose Cancel")
    reader.wait_for(bus_name, lambda t: not t.find_all("dialog"), what="the dialog to close")


def test_a_request_for_a_widget_that_is_gone_is_dropped(app, reader):
    bus_name = _tree(reader).bus_name
    app.send("dialog")
    tree = reader.wait_for(bus_name, lambda t: t.find("dialog", "Quit the game?"),
                           what="the dialog")
    cancel = tree.find("push button", "Cancel")
    assert reader.do_action(cancel)
    app.expect("chose Cancel")
    reader.wait_for(bus_name, lambda t: not t.find_all("dialog"), what="the dialog to close")
    # The node is gone now: AT-SPI answers with an error (accesskit_unix knows the node is
    # defunct), or the request reaches the app and is dropped there with a log line.
    app.send("stats")
    before = int(app.expect("stats").rsplit("dropped=", 1)[1])
    try:
        reader.do_action(cancel)
        refused = False
    except DBusErrorResponse as error:
        refused = True
        assert "UnknownObject" in str(error) or "Defunct" in str(error) or "Unknown" in str(
            error), error
    app.send("stats")
    after = int(app.expect("stats").rsplit("dropped=", 1)[1])
    assert refused or after == before + 1
    assert not any(line.startswith("chose") for line in app.drain())
    assert _tree(reader).find("push button", "Play")  # still answering


def test_a_flood_of_requests_and_a_reader_that_hangs_up_do_not_block_the_game(app, bus):
    flood = bus.reader()
    play = _tree(flood).find("push button", "Options")
    address = DBusAddress(play.path, bus_name=play.bus_name, interface="org.a11y.atspi.Action")
    # 10,000 DoAction calls sent without waiting for a reply, then the reader disconnects.
    for _ in range(10_000):
        flood.connection.send(new_method_call(address, "DoAction", "i", (0,)))
    flood.close()
    started = time.monotonic()
    app.send("stats")
    line = app.expect("stats", timeout=30)
    elapsed = time.monotonic() - started
    fields = dict(part.split("=") for part in line.split()[1:])
    assert int(fields["done"]) + int(fields["dropped"]) > 0
    after = bus.reader()
    try:
        assert _tree(after).find("push button", "Play")  # the app still answers readers
    finally:
        after.close()
    clicks = sum(line == "clicked Options" for line in app.drain())
    assert clicks <= 10_000
    assert elapsed < 30


def test_a_pygame_overlay_is_exposed_under_the_host_windows_title(bus, reader):
    host = AppProcess(bus, "pygame")
    try:
        tree = reader.application_named("a11y pygame host")
        assert [b.name for b in tree.find_all("push button")] == ["Resume", "Quit to desktop"]
        assert "focused" in tree.find("push button", "Resume").states
        assert reader.do_action(tree.find("push button", "Quit to desktop"))
        host.expect("clicked Quit to desktop")
    finally:
        host.close()


def _focused(tree):
    return [node for node in tree.walk() if "focused" in node.states
            and node.role_name not in ("frame", "application")]


# What a screen reader must find on each screen of the demo's tour (by the tour's name for
# the screen): (role, name) pairs that must be there, and whether a widget has the focus.
DEMO_SCREENS = {
    "title": ([("label", "Press any key or button to start")], False),
    "menu": ([("label", "Main Menu"), ("push button", "Play"), ("push button", "Exit")], True),
    "highscores-empty": ([("label", "High Scores"), ("push button", "Back")], True),
    "settings-controls": ([("page tab", "Controls"), ("push button", "Reset to defaults")],
                          True),
    "settings-graphics": ([("page tab", "Graphics"), ("slider", "Field of view")], True),
    "settings-audio": ([("page tab", "Audio"), ("slider", "Master volume")], True),
    "settings-accessibility": ([("page tab", "Accessibility"), ("slider", "UI scale"),
                                ("slider", "Text size"), ("check box", "High contrast"),
                                ("check box", "Screen reader mode")], True),
    "loadout": ([("label", "Loadout"), ("push button", "Start")], True),
    "game": ([("progress bar", None)], False),
    "game-orb-collected": ([("progress bar", None)], False),
    "pause": ([("label", "Game Paused"), ("push button", "Resume")], True),
    "pause-confirm": ([("dialog", "Leave this game?")], True),
    "results-name": ([("entry", None)], True),
    "results": ([("push button", "Play again")], True),
    "highscores": ([("list item", None), ("push button", "Back")], True),
    "menu-quit": ([("dialog", "Quit the game?")], True),
}


def test_every_screen_of_the_demo_reads_right_through_at_spi(bus, reader, tmp_path):
    """The demo's own offscreen tour, read over AT-SPI at each of its screens."""
    tour = AppProcess(bus, "tour", str(tmp_path))
    seen = []
    try:
        while True:
            name = tour.expect("screen ", timeout=120).split(" ", 1)[1]
            seen.append(name)
            tree = reader.application_named("guikit demo", timeout=20)
            transcript = tree.transcript()
            wanted, focused = DEMO_SCREENS.get(name, ([], True))
            for role, label in wanted:
                assert tree.find(role, label), f"{name}:\n{transcript}"
            if focused:
                assert len(_focused(tree)) == 1, f"{name}: one focused widget\n{transcript}"
            if name == "settings-audio":
                volume = tree.find("slider", "Master volume")
                assert volume.value[1:] == (0.0, 1.0), transcript
            if name == "settings-accessibility":
                scale = tree.find("slider", "UI scale")
                assert scale.value == (1.0, 0.75, 2.0), transcript
                assert "checked" not in tree.find("check box", "High contrast").states
            if name.endswith("confirm") or name == "menu-quit":
                dialog = tree.find_all("dialog")[0]
                assert _focused(tree)[0] in dialog.children, transcript
            tour.send("next")
            if name == "menu-quit":
                break
        tour.expect("tour done", timeout=30)
    finally:
        tour.close()
    assert set(DEMO_SCREENS) <= set(seen), f"the tour showed {seen}"


def test_a_describer_that_fails_turns_accessibility_off_and_the_game_goes_on(bus):
    app = AppProcess(bus, "widgets")
    try:
        app.send("break")
        app.expect("subtitles False")
        line = app.expect("accessibility is off: describing the widgets failed")
        assert "accessibility is off" in line
        app.send("stats")
        app.expect("stats")  # still running frames
    finally:
        app.close()
    assert app.process.returncode == 0


def test_an_announcement_is_spoken(app, bus):
    listener = bus.reader()
    try:
        listener.listen("org.a11y.atspi.Event.Object", "Announcement")
        app.send("announce Ten seconds left")
        body = listener.next_event(timeout=10)
        assert "Ten seconds left" in repr(body)
    finally:
        listener.close()
