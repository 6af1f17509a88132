"""The "game" state: the 3D scene and a free-fly camera driven by the bound keys.

Held keys are tracked from KeyPressed / KeyReleased and checked every fixed
step with `KeyBindings.is_held`, the book's real-time actions, so movement is
smooth and independent of key repeat. Escape, on key *pressed* as in the book,
pushes "pause"; the pause state's update returns False, which stops `clock`.

The scene is drawn by `draw_scene` through `states.game_scene.GameScene` (the
SSAO scene, its tuning keys and its HUD).
"""

from __future__ import annotations

from typing import Any

from guikit import State, StateStack
from guikit.events import (
    Event,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.scene.camera import FlyCamera

from . import look, settings_apply
from .actions import Action
from .game_scene import GameScene

MOVE_SPEED = 6.0
"""Camera speed in scene units per second."""

MOUSE_TURN = 0.005
"""Radians the camera turns per pixel of mouse drag."""

START_POSITION = (0.0, 2.0, -15.0)
START_PITCH = -0.12


def make_camera() -> FlyCamera:
    """The camera the game starts with: behind the scene's centre, looking slightly down."""
    return FlyCamera(position=START_POSITION, yaw=0.0, pitch=START_PITCH)


class GameState(State):
    """The 3D view; moves the camera while bound keys are held.

    Attributes:
        camera: the fly camera (`camera.position` is a numpy (3,) array).
        clock: game time in seconds; it stops while the game is paused.
        keys_down: the keys held now, as seen by this state.
    """

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.bindings = context.bindings
        self.camera = make_camera()
        self.clock = 0.0
        self.keys_down: set[Key] = set()
        self._view = GameScene(context)
        # AO mode and quality, render scale, field of view: the Settings screen's, now
        # and whenever they change (also from Settings opened over the pause).
        settings_apply.attach_game(context, self._view, self.camera)
        self._drag_from: tuple[float, float] | None = None

    def handle_event(self, event: Event) -> bool:
        """Track held keys; Escape pressed pushes "pause"."""
        if isinstance(event, KeyPressed):
            if event.key == Key.ESCAPE and not event.repeat:
                self.request_stack_push("pause")
            elif not self._scene_key(event):
                self.keys_down.add(event.key)
        elif isinstance(event, KeyReleased):
            self.keys_down.discard(event.key)
        else:
            self._mouse_look(event)
        return True

    def _mouse_look(self, event: Event) -> None:
        """Dragging with a mouse button held turns the camera (right turns right)."""
        if isinstance(event, MouseButtonPressed):
            self._drag_from = (event.x, event.y)
        elif isinstance(event, MouseButtonReleased):
            self._drag_from = None
        elif isinstance(event, MouseMoved) and self._drag_from is not None:
            dx, dy = event.x - self._drag_from[0], event.y - self._drag_from[1]
            # A positive yaw turns towards +x, the camera's left at yaw 0.
            self.camera.turn(-MOUSE_TURN * dx, -MOUSE_TURN * dy)
            self._drag_from = (event.x, event.y)

    def _scene_key(self, event: KeyPressed) -> bool:
        """The scene's actions (mode, debug view, lights, panel) and tuning keys."""
        if event.repeat:
            return self._view.handle_key(event.key, event.mods)
        action = self.bindings.action_for(event.key)
        if action is not None and self._view.handle_action(action):
            return True
        return self._view.handle_key(event.key, event.mods)

    def update(self, dt: float) -> bool:
        """Advance the clock and move the camera for the held movement keys."""
        self.clock += dt
        self._view.update(dt)
        held = self.bindings.is_held
        keys = self.keys_down
        forward = held(Action.MOVE_FORWARD, keys) - held(Action.MOVE_BACK, keys)
        right = held(Action.MOVE_RIGHT, keys) - held(Action.MOVE_LEFT, keys)
        up = held(Action.MOVE_UP, keys) - held(Action.MOVE_DOWN, keys)
        if forward or right or up:
            step = MOVE_SPEED * dt
            self.camera.move(forward * step, right * step, up * step)
        return True

    def on_activate(self) -> None:
        """Back from pause: keys released while paused never reached us, so forget them."""
        self.keys_down.clear()
        self._drag_from = None

    def on_destroy(self) -> None:
        """Release the scene's GL objects."""
        self._view.release()

    def draw(self, renderer: Any) -> None:
        """Draw the 3D scene; 2D overlays (pause) queued later are drawn on top of it.

        The scene draws with GL directly, so the 2D renderer's queue is flushed
        first, and the GL state is put back afterwards: the renderer must find the
        bindings it left (a scene leaving its vertex array bound once made the
        pause overlay vanish).
        """
        from guikit.gl import GLStateSnapshot

        renderer.flush()
        with GLStateSnapshot():
            self.draw_scene(renderer)
        self._view.draw_hud(renderer)

    def draw_scene(self, renderer: Any) -> None:
        """Draw the 3D scene into the default framebuffer."""
        width, height = look.screen_size(self.context)
        self._view.draw(width, height, self.camera)


__all__ = ["MOUSE_TURN", "MOVE_SPEED", "START_PITCH", "START_POSITION", "GameState", "make_camera"]
