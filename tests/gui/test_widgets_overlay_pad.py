"""Tabs, Dropdown and Dialog driven by a real SDL virtual controller through an Application."""

from __future__ import annotations

import sdl2

from guikit import Application, Button, Dialog, Dropdown, State, Tabs, VBox
from guikit.events import Resized


def test_a_virtual_controller_drives_tabs_a_dropdown_and_a_dialog(gl_context):
    from guikit.testing import VirtualController

    answers: list[str] = []

    class Settings(State):
        def __init__(self, stack, context) -> None:
            super().__init__(stack, context)
            video = VBox(spacing=8)
            self.quality = video.pack(Dropdown(["Low", "Medium", "High"]))
            video.pack(Button("Quit", on_click=self.confirm))
            audio = VBox()
            audio.pack(Button("Volume"))
            self.gui = VBox(anchor="center")
            self.tabs = self.gui.pack(Tabs([("Video", video), ("Audio", audio)]))
            context.screen = self

        def confirm(self) -> None:
            Dialog("Quit?", "Leave the game?", ("Quit", "Stay"),
                   on_choice=answers.append).open(over=self.gui)

        def handle_event(self, event) -> bool:
            self.gui.handle_event(event)
            return False

        def draw(self, renderer) -> None:
            self.gui.draw(renderer)

    app = Application("pad widgets", (480, 360), headless=True, vsync=False,
                      fixed_step_per_frame=True)
    try:
        sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)
        app.stack.register("settings", Settings)
        app.stack.push("settings")
        app.stack.apply_pending_changes()
        screen = app.context.screen
        with VirtualController("pysdl2") as pad:
            def tap(button: str) -> None:
                pad.press(button)
                app.run(frames=1)
                pad.release(button)
                app.run(frames=1)

            app.run(frames=1)
            tap("right_shoulder")
            assert screen.tabs.selected_index == 1
            tap("left_shoulder")
            assert screen.tabs.selected_index == 0
            tap("dpad_down")
            assert screen.gui.focused is screen.quality
            tap("a")
            assert screen.quality.is_open
            tap("dpad_down")
            tap("dpad_down")
            tap("a")
            assert not screen.quality.is_open and screen.quality.value == "High"
            tap("dpad_down")
            tap("a")
            assert screen.gui.popups.has_modal
            tap("dpad_down")  # cannot leave the dialog
            tap("right_shoulder")  # nor switch the tabs under it
            assert screen.tabs.selected_index == 0 and answers == []
            tap("b")
            assert answers == ["Stay"] and not screen.gui.popups.has_modal
        app.run(frames=1)  # the unplug event leaves SDL's queue
    finally:
        app.close()
        gl_context.make_current()


def test_the_testing_driver_drives_them_through_real_sdl_events(gl_context):
    from guikit import Container
    from guikit.testing import Driver

    sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)
    changes: list[str] = []
    root = Container()
    dropdown = root.pack(Dropdown(["Low", "Medium", "High"], position=(20, 20), size=(160, 40),
                                  on_change=changes.append))
    root.handle_event(Resized(400, 300))
    drive = Driver(root, through_sdl=True)
    drive.tap("Return")
    assert dropdown.is_open
    drive.tap("Down")
    drive.tap("Return")
    assert changes == ["Medium"]
    drive.click(60, 40)  # opens
    x, y, _w, h = dropdown.list_rect
    drive.click(x + 10, y + h - 8)  # the last row
    assert changes == ["Medium", "High"] and not dropdown.is_open
    drive.tap_button("a")
    drive.tap_button("b")
    assert not dropdown.is_open and changes == ["Medium", "High"]
