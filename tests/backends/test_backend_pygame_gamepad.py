"""Game controllers and key repeat in a pygame-ce game, through pygame's own SDL.

In a child process (pygame and pysdl2 must not share one): a virtual game
controller plugged into pygame's bundled SDL with SDL's virtual joystick API
(through ctypes, `guikit.testing.VirtualController("pygame")`), so SDL and
pygame make every event themselves; key presses pushed as raw SDL_KEYDOWN
events into the same SDL, which pygame's own key repeat (pygame.key.set_repeat)
then copies.
"""

from __future__ import annotations

import pytest
from embedding_support import run_python

from guikit import events as ev

_CHILD = r"""
import ctypes, struct, time
import pygame
import pygame.base
from guikit import events as ev
from guikit.backends import pygame as gp
from guikit.testing import Driver, VirtualController

pygame.display.init()
screen = pygame.display.set_mode((160, 120))
pygame.event.get()

class Recorder:
    def __init__(self):
        self.events = []
    def handle_event(self, event):
        if not isinstance(event, (ev.MouseMoved, ev.Resized)):
            self.events.append(event)
        return isinstance(event, (ev.ControllerButtonPressed, ev.ControllerButtonReleased,
                                  ev.KeyPressed, ev.KeyReleased))
    def draw(self, renderer):
        pass

root = Recorder()
overlay = gp.SurfaceOverlay(root)

def pump():
    return [overlay.handle_event(event) for event in pygame.event.get()]

result = {}
pad = VirtualController("pygame")
pump()
result["added"] = list(root.events)
result["opened"] = overlay.controllers.ids
root.events.clear()
pad.press("a")
pad.move("left_x", 1.0)
pad.move("trigger_left", 1.0)
taken = pump()
result["pressed"] = list(root.events)
result["taken_any"] = any(taken)
root.events.clear()
for _ in range(24):          # 0.4 s of frames: the stick's right repeats once
    overlay.update(1 / 60)
result["repeats"] = list(root.events)
root.events.clear()
pad.release("a")
pad.move("left_x", 0.0)
pump()
result["released"] = list(root.events)
root.events.clear()
pad.close()
pump()
result["removed"] = list(root.events)
result["closed"] = overlay.controllers.ids
root.events.clear()

# Keys: raw SDL_KEYDOWN into pygame's SDL; pygame's own repeat makes the copies.
sdl = ctypes.CDLL(pygame.base.__file__)
def push_key(kind, sym, scancode):
    data = bytearray(56)
    struct.pack_into("<IIIBBBBiiHI", data, 0, kind, 0, 0, 1, 0, 0, 0, scancode, sym, 0, 0)
    assert sdl.SDL_PushEvent(ctypes.create_string_buffer(bytes(data), 56)) == 1
pygame.key.set_repeat(60, 30)
push_key(0x300, pygame.K_DOWN, 81)
time.sleep(0.2)
pump()
push_key(0x301, pygame.K_DOWN, 81)
pump()
pygame.key.set_repeat()
result["keys"] = list(root.events)
root.events.clear()

every = [ev.ControllerButtonPressed(ev.ControllerButton.Y, 4),
         ev.ControllerButtonReleased(ev.ControllerButton.DPAD_LEFT, 4),
         ev.ControllerAxisMoved(ev.ControllerAxis.RIGHT_X, -1.0, 4),
         ev.ControllerAxisMoved(ev.ControllerAxis.TRIGGER_RIGHT, 1.0, 4),
         ev.ControllerAdded(9), ev.ControllerRemoved(9)]
for made in every:
    pygame.event.post(gp.to_pygame_event(made))
result["every"] = every
result["round_trip"] = gp.translate_all(pygame.event.get())

with Driver(root, through_sdl=True, controller=3) as drive:
    drive.tap_button("start")
    drive.hold_button("dpad_up", 25)
    drive.press("Down")
    drive.send(ev.KeyPressed(ev.Key.DOWN))  # pygame's repeat copy: the key is still down
    drive.release("Down")
result["driven"] = list(root.events)
overlay.release()
import sys
result["sdl2_loaded"] = "sdl2" in sys.modules
"""


@pytest.fixture(scope="module")
def child() -> dict:
    return run_python(_CHILD, video_driver="offscreen")


def test_a_virtual_controller_in_pygames_sdl_is_opened(child):
    (added,) = child["added"]
    assert isinstance(added, ev.ControllerAdded)
    assert child["opened"] == (added.controller,)


def test_its_buttons_and_axes_reach_the_gui_scaled(child):
    pad = child["added"][0].controller
    pressed = child["pressed"]
    assert ev.ControllerButtonPressed(ev.ControllerButton.A, pad) in pressed
    assert ev.ControllerAxisMoved(ev.ControllerAxis.LEFT_X, 1.0, pad) in pressed
    assert ev.ControllerAxisMoved(ev.ControllerAxis.TRIGGER_LEFT, 1.0, pad) in pressed
    # the stick to the right is a D-pad right press, through the overlay's repeat timer
    assert ev.ControllerButtonPressed(ev.ControllerButton.DPAD_RIGHT, pad,
                                      from_stick=True) in pressed
    assert child["taken_any"]


def test_held_buttons_repeat_from_the_overlays_update(child):
    pad = child["added"][0].controller
    assert sorted(child["repeats"], key=lambda e: e.button) == [
        ev.ControllerButtonPressed(ev.ControllerButton.A, pad, repeat=True),
        ev.ControllerButtonPressed(ev.ControllerButton.DPAD_RIGHT, pad, repeat=True,
                                   from_stick=True)]


def test_releases_and_unplugging(child):
    pad = child["added"][0].controller
    assert ev.ControllerButtonReleased(ev.ControllerButton.A, pad) in child["released"]
    assert ev.ControllerButtonReleased(ev.ControllerButton.DPAD_RIGHT, pad,
                                       from_stick=True) in child["released"]
    assert child["removed"][-1] == ev.ControllerRemoved(pad)
    assert child["closed"] == ()


def test_pygames_key_repeat_copies_arrive_as_repeats(child):
    keys = child["keys"]
    assert keys[0] == ev.KeyPressed(ev.Key.DOWN, 0, False, 81)
    assert len(keys) >= 4  # the press, at least two copies, the release
    assert all(k == ev.KeyPressed(ev.Key.DOWN, 0, True, 81) for k in keys[1:-1])
    assert keys[-1] == ev.KeyReleased(ev.Key.DOWN, 0, 81)


def test_controller_events_round_trip_through_pygames_queue(child):
    assert child["round_trip"] == child["every"]


def test_the_driver_presses_buttons_through_pygames_queue(child):
    start, up = ev.ControllerButton.START, ev.ControllerButton.DPAD_UP
    driven = child["driven"]
    assert driven[:2] == [ev.ControllerButtonPressed(start, 3),
                          ev.ControllerButtonReleased(start, 3)]
    assert driven[2:5] == [ev.ControllerButtonPressed(up, 3),
                           ev.ControllerButtonPressed(up, 3, repeat=True),
                           ev.ControllerButtonReleased(up, 3)]
    assert driven[5:] == [ev.KeyPressed(ev.Key.DOWN, 0, False, 81),
                          ev.KeyPressed(ev.Key.DOWN, 0, True, 81),
                          ev.KeyReleased(ev.Key.DOWN, 0, 81)]


def test_the_pygame_side_never_loads_pysdl2(child):
    assert child["sdl2_loaded"] is False
