"""guikit.testing in a pygame process: through pygame's own queue, never loading pysdl2."""

from __future__ import annotations

from embedding_support import run_python

from guikit import events as ev

_CHILD = r"""
import sys
import pygame
from guikit import Button, Container, testing
from guikit import events as ev
from guikit.testing import Driver

chosen = []
menu = Container()
for row, name in enumerate(("Play", "Settings", "Exit")):
    menu.pack(Button(name, position=(0, 60 * row),
                     on_click=lambda name=name: chosen.append(name)))

class Recorder:
    def __init__(self):
        self.events = []
    def handle_event(self, event):
        self.events.append(event)
        return True

recorder = Recorder()
with Driver(recorder, through_sdl=True) as drive:
    library = drive.sdl_library
    drive.tap("Down")
    drive.type_text("ok")
    drive.click(10, 20, button=ev.MouseButton.RIGHT)
    drive.scroll(dy=2)
    drive.resize(640, 480)
    drive.quit()

with Driver(menu, through_sdl=True) as drive:
    drive.tap("Down")
    drive.tap("Return")
    drive.click(100, 130)
testing.tap(menu, "Up", through_sdl=True)
result = {"library": library, "events": recorder.events, "chosen": chosen,
          "selected": menu.selected.text, "sdl2": "sdl2" in sys.modules}
"""


def test_driver_uses_pygames_queue_and_pygames_translation() -> None:
    child = run_python(_CHILD)
    assert child["library"] == "pygame"
    assert child["events"] == [
        ev.KeyPressed(ev.Key.DOWN, 0, False, 81),  # SDL's scancode for Down, filled in
        ev.KeyReleased(ev.Key.DOWN, 0, 81),
        ev.TextTyped("o"), ev.TextTyped("k"),
        ev.MouseMoved(10.0, 20.0),
        ev.MouseButtonPressed(10.0, 20.0, 3), ev.MouseButtonReleased(10.0, 20.0, 3),
        ev.MouseWheel(0.0, 2.0),
        ev.Resized(640, 480),
        ev.Quit(),
    ]
    assert child["chosen"] == ["Settings", "Exit"]
    assert child["selected"] == "Settings"  # Up from Exit
    assert child["sdl2"] is False


def test_importing_the_testing_helper_and_software_renderer_loads_no_sdl_or_gl() -> None:
    loaded = run_python("""
import sys
import guikit.testing, guikit.render.software, guikit.backends._overlay
result = [name for name in ("sdl2", "pygame", "OpenGL") if name in sys.modules]
""")
    assert loaded == []
