"""The "game" state: collect the glowing orbs in the SSAO scene before the time runs out.

Held keys are tracked from KeyPressed / KeyReleased and checked every fixed
step with `KeyBindings.is_held`, the book's real-time actions, so movement is
smooth and independent of key repeat. A controller's left stick moves and its
right stick looks; its triggers fly down and up. The camera is a sphere that
slides along the scene's colliders (`demo.game.collision`) and stays in the arena.

Escape (on key *pressed*, as in the book) or a controller's Start pushes
"pause", and so does unplugging the controller mid-game; the pause state's
update returns False, which stops the clock. When the time runs out or every
orb is taken, the round's result goes into ``context.last_result`` and the
state gives way to "results".

The scene is drawn by `demo.game.game_scene.GameScene` (the SSAO scene, its
tuning keys and the frame-time readout), the orbs by `demo.game.orb_render`, the
HUD by `states.hud`.
"""

from __future__ import annotations

import logging
import math
from typing import Any

from guikit import State, StateStack
from guikit.events import (
    ControllerAxis,
    ControllerAxisMoved,
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    ControllerRemoved,
    Event,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.scene.camera import FlyCamera

from . import ids, look
from .frozen_frame import FrozenFrame
from .hud import GAMEPAD, KEYBOARD, GameHud, hint_texts
from .hud_captions import READ_BUTTON, READ_KEY
from .hud_marks import screen_direction
from .logic import actions, assist, collision, game_scene, game_settings, objective, perks, sound

Action = actions.Action
Arena, arena_for_scene = collision.Arena, collision.arena_for_scene
GameScene, shared_demo_scene = game_scene.GameScene, game_scene.shared_demo_scene
apply_to_game, remember = game_settings.apply_to_game, game_settings.remember
setting = game_settings.setting
DEFAULT_SEED, ORB_RADIUS = objective.DEFAULT_SEED, objective.ORB_RADIUS
ROUND_SECONDS, Round, RoundResult = objective.ROUND_SECONDS, objective.Round, objective.RoundResult
place_orbs, PICKUP_REACH = objective.place_orbs, objective.PICKUP_REACH
boosted_orbs, effects_of = perks.boosted_orbs, perks.effects_of

log = logging.getLogger(__name__)

MOVE_SPEED = 6.0
"""Camera speed in scene units per second."""

MOUSE_TURN = math.radians(0.12)
"""Radians the camera turns per pixel of mouse drag at sensitivity 1: 0.12 degrees, so a
600-pixel drag turns about 72 degrees (the Settings slider scales it 0.2x to 3x)."""

STICK_TURN = 2.4
"""Radians per second the camera turns with the right stick pushed all the way."""

STICK_DEADZONE = 0.18
"""Stick travel ignored around the centre (worn sticks never rest at exactly 0)."""

DEBUG_INSET_MIN_WIDTH = 160
"""Debug View's corner inset is drawn only where it gets this many pixels across (a
window of 480x270 or more): smaller, it is too small to read and crowds the HUD's text."""
START_POSITION = (0.0, 2.0, -15.0)
START_PITCH = -0.12
NEAR_PLANE = 0.15
"""Near enough that the view never cuts into a wall the camera's sphere touches."""

READOUT_KEY = Key.F3
"""Shows or hides the frame-time readout."""

FLASH_SECONDS = 1.2
"""How long "+100" stays beside the score after a pickup."""


def make_camera() -> FlyCamera:
    """The camera the game starts with: behind the scene's centre, looking slightly down."""
    return FlyCamera(position=START_POSITION, yaw=0.0, pitch=START_PITCH, near=NEAR_PLANE)


def frame_size(renderer: Any, context: Any) -> tuple[int, int]:
    """The size of the frame being drawn: the renderer's, else the context's window size."""
    frame = getattr(renderer, "size", None)
    if frame and min(frame) >= 1:
        return int(frame[0]), int(frame[1])
    return look.screen_size(context)


def stick(value: float) -> float:
    """A stick axis with the dead zone removed and the rest rescaled to -1..1."""
    if not math.isfinite(value) or abs(value) <= STICK_DEADZONE:
        return 0.0
    travel = (abs(value) - STICK_DEADZONE) / (1.0 - STICK_DEADZONE)
    return math.copysign(min(1.0, travel), value)


class GameState(State):
    """The 3D view and the round being played.

    Attributes:
        camera: the fly camera (`camera.position` is a numpy (3,) array).
        clock: game time in seconds; it stops while the game is paused.
        keys_down: the keys held now, as seen by this state.
        round: the orbs, score and time left (`demo.game.objective.Round`).
        arena: the colliders the camera slides along.
        last_device: "keyboard" or "gamepad", whichever was used last (for the hint).
    """

    opaque = True
    draws_directly = True  # the 3D scene: transitions draw it still, the screens move over it

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.bindings = context.bindings
        self.camera = make_camera()
        self.clock = 0.0
        self.keys_down: set[Key] = set()
        self.buttons_down: set[ControllerButton] = set()
        self.axes: dict[ControllerAxis, float] = {}
        self.last_device = KEYBOARD
        scene = shared_demo_scene()
        self.arena: Arena = arena_for_scene(scene)
        seed = getattr(context, "orb_seed", DEFAULT_SEED)
        duration = getattr(context, "round_seconds", ROUND_SECONDS)
        loadout = getattr(context, "loadout", None)
        self.perks = effects_of(loadout)
        """What the loadout's perks change in this round (demo.game.perks)."""
        self.round = Round(boosted_orbs(place_orbs(self.arena, seed), self.perks),
                           duration=duration + self.perks.extra_seconds,
                           reach=PICKUP_REACH + self.perks.reach_bonus,
                           perks=tuple(p.name for p in loadout.perks) if loadout else ())
        self._view = GameScene(context, scene=scene)
        self.hud = GameHud(context)
        # Hold-to-toggle (the Accessibility tab): a press latches a movement, the next
        # stops it; off, these are the plain held sets.
        self._held_keys = assist.movement_toggle(self.keys_down, context, self.bindings)
        self._held_buttons = assist.movement_toggle(self.buttons_down, context, self.bindings)
        self._orbs: Any = None  # the OrbRenderer, made on the first draw
        self._drag_from: tuple[float, float] | None = None
        self._mouse_from: tuple[float, float] | None = None
        self._relative_mouse = False
        self._finished = False
        self._flash_until = 0.0
        # The camera as it was before the last fixed update, and what that update turned
        # it: the view is drawn between the two, by how far time has gone into the next.
        self._previous_position = self.camera.position.copy()
        self._step_turn = (0.0, 0.0)
        self._frozen = FrozenFrame()
        apply_to_game(self)
        sound.start_music(context)

    # -- input --------------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Track held keys and sticks; Escape or Start pressed pushes "pause"."""
        if isinstance(event, KeyPressed):
            self.last_device = KEYBOARD
            if event.key == Key.ESCAPE and not event.repeat:
                self._pause()
            elif event.key == READOUT_KEY and not event.repeat:
                self._view.readout_visible = not self._view.readout_visible
                remember(self.context, "show_frame_time", self._view.readout_visible)
            elif event.key == READ_KEY and not event.repeat and self._reads_aloud():
                self.hud.captions.read(self.round)
            elif not self._scene_key(event):
                self._held_keys.press(event.key, repeat=event.repeat)
        elif isinstance(event, KeyReleased):
            self._held_keys.release(event.key)
        elif isinstance(event, ControllerButtonPressed):
            self.last_device = GAMEPAD
            if event.from_stick:
                pass  # the stick leaning, as D-pad presses for the menus: it moves as an axis
            elif event.button == ControllerButton.START and not event.repeat:
                self._pause()
            elif event.button == READ_BUTTON and not event.repeat and self._reads_aloud():
                self.hud.captions.read(self.round)
            elif not event.repeat:
                action = self.bindings.action_for(event.button)
                if action is None or not self._view.handle_action(action):
                    self._held_buttons.press(event.button)
        elif isinstance(event, ControllerButtonReleased):
            self._held_buttons.release(event.button)
        elif isinstance(event, ControllerAxisMoved):
            self.axes[event.axis] = event.value
            if abs(event.value) > STICK_DEADZONE:
                self.last_device = GAMEPAD
        elif isinstance(event, ControllerRemoved):
            # A controller pulled out mid-game would leave the camera drifting on its
            # last stick values, and the player without a way to play: pause.
            self.axes.clear()
            self.buttons_down.clear()
            self._pause()
        else:
            self._mouse_look(event)
        return True

    def _reads_aloud(self) -> bool:
        """Screen-reader mode: the read key is not bound to an action of the player's."""
        return assist.enabled(self.context, "screen_reader")

    def _pause(self) -> None:
        self._set_relative_mouse(False)
        sound.hold_music(self.context, True)
        self.request_stack_push(ids.PAUSE, "fade", look.FADE_SECONDS)

    def _mouse_look(self, event: Event) -> None:
        """Dragging with a mouse button held turns the camera (right turns right).

        With the captured-mouse setting (``context.mouse_capture``), moving the
        mouse turns it without a button.
        """
        if isinstance(event, MouseButtonPressed):
            self._drag_from = (event.x, event.y)
        elif isinstance(event, MouseButtonReleased):
            self._drag_from = None
        elif isinstance(event, MouseMoved):
            if not (math.isfinite(event.x) and math.isfinite(event.y)):
                return  # a broken pointer position must not turn the view into nan
            self.last_device = KEYBOARD
            start = self._drag_from
            if self.captured_mouse and not self._relative_mouse:
                start = self._mouse_from
            if start is not None:
                self._turn(event.x - start[0], event.y - start[1])
            if self._drag_from is not None:
                self._drag_from = (event.x, event.y)
            self._mouse_from = (event.x, event.y)

    def _turn(self, dx: float, dy: float) -> None:
        sensitivity = setting(self.context, "mouse_sensitivity", 1.0)
        # A positive yaw turns towards +x, the camera's left at yaw 0.
        self.camera.turn(-MOUSE_TURN * sensitivity * dx, -MOUSE_TURN * sensitivity * dy)

    @property
    def captured_mouse(self) -> bool:
        """True when the captured-mouse look setting is on."""
        return bool(setting(self.context, "mouse_capture", False))

    def _set_relative_mouse(self, enabled: bool) -> None:
        from .logic import mouse_capture

        self._relative_mouse = mouse_capture.set_relative_mode(self.context, enabled)

    @property
    def scene_view(self) -> GameScene:
        """The 3D view (AO mode, tuning, the frame-time readout)."""
        return self._view

    def _scene_key(self, event: KeyPressed) -> bool:
        """The scene's actions (mode, debug view, lights, panel) and tuning keys."""
        if event.repeat:
            return self._view.handle_key(event.key, event.mods)
        action = self.bindings.action_for(event.key)
        if action is not None and self._view.handle_action(action):
            return True
        return self._view.handle_key(event.key, event.mods)

    # -- the round ----------------------------------------------------------------------------

    def update(self, dt: float) -> bool:
        """Advance the clock, move the camera, take the orbs it touches, end the round."""
        if self._finished:
            return True
        self.clock += dt
        self._previous_position = self.camera.position.copy()
        self._frozen.forget()
        self._view.update(dt)
        if self.captured_mouse and not self._relative_mouse:
            self._set_relative_mouse(True)
        if self._relative_mouse:
            from .logic import mouse_capture

            self._turn(*mouse_capture.relative_motion())
        self._move(dt)
        taken = self.round.collect_near(self.camera.position, self.arena.radius)
        self.hud.captions.update(dt)
        if taken:
            sound.play(self.context, "pickup")
            self.hud.captions.cue("pickup")
            points = sum(self.round.orbs[i].points for i in taken)
            self.hud.flash(f"+{points}")
            if self.perks.seconds_per_orb and not self.round.finished:
                self.round.time_left += self.perks.seconds_per_orb * len(taken)
            self._flash_until = self.clock + FLASH_SECONDS
        elif self.clock >= self._flash_until:
            self.hud.flash("")
        for seconds in self.round.tick(dt * self.perks.clock_rate(self.round.time_left)):
            sound.play(self.context, "warning")
            self.hud.captions.cue("warning", n=seconds)
        if self.round.finished:
            self._finish()
        return True

    def _move(self, dt: float) -> None:
        axes = self.axes
        # A leaning stick also arrives as D-pad presses (guikit's repeat timer makes
        # them for menus); on an axis where the stick leans, the stick's analog value
        # wins, so the two do not add up to double speed.
        forward = self._axis(Action.MOVE_FORWARD, Action.MOVE_BACK,
                             -stick(axes.get(ControllerAxis.LEFT_Y, 0.0)))
        right = self._axis(Action.MOVE_RIGHT, Action.MOVE_LEFT,
                           stick(axes.get(ControllerAxis.LEFT_X, 0.0)))
        up = self._axis(Action.MOVE_UP, Action.MOVE_DOWN,
                        stick(axes.get(ControllerAxis.TRIGGER_RIGHT, 0.0))
                        - stick(axes.get(ControllerAxis.TRIGGER_LEFT, 0.0)))
        look_x = stick(axes.get(ControllerAxis.RIGHT_X, 0.0))
        look_y = stick(axes.get(ControllerAxis.RIGHT_Y, 0.0))
        yaw, pitch = self.camera.yaw, self.camera.pitch
        if look_x or look_y:
            self.camera.turn(-STICK_TURN * dt * look_x, -STICK_TURN * dt * look_y)
        self._step_turn = (math.remainder(self.camera.yaw - yaw, 2 * math.pi),
                           self.camera.pitch - pitch)
        if forward or right or up:
            camera = self.camera
            step = MOVE_SPEED * self.perks.speed_factor * dt
            delta = step * (forward * camera.forward + right * camera.right + up * camera.up)
            camera.position = self.arena.move(camera.position, delta)

    def _axis(self, plus: Action, minus: Action, analog: float) -> float:
        """One movement axis, -1..1: held keys, plus the analog input or else the buttons."""
        held = self.bindings.is_held
        keys = held(plus, self.keys_down) - held(minus, self.keys_down)
        buttons = held(plus, (), self.buttons_down) - held(minus, (), self.buttons_down)
        return max(-1.0, min(1.0, keys + (analog if analog else buttons)))

    def _finish(self) -> None:
        self._finished = True
        self._set_relative_mouse(False)
        self.context.last_result = RoundResult.of(self.round)
        self.request_stack_pop()
        self.request_stack_push(ids.RESULTS, "fade", 2 * look.FADE_SECONDS)

    def on_activate(self) -> None:
        """Back from pause: apply what Settings changed, and forget the keys held before
        (their releases went to the pause screen)."""
        self._frozen.forget()
        apply_to_game(self)
        sound.apply_volumes(self.context)
        sound.hold_music(self.context, False)
        self.keys_down.clear()
        self.buttons_down.clear()
        self.axes.clear()
        self._drag_from = None
        self._mouse_from = None

    def on_destroy(self) -> None:
        """Release the scene's and the orbs' GL objects, and the mouse; the music goes on."""
        self._set_relative_mouse(False)
        sound.hold_music(self.context, False)
        self._view.release()
        self._frozen.release()
        if self._orbs is not None:
            self._orbs.release()
            self._orbs = None

    # -- drawing ------------------------------------------------------------------------------

    def hints(self) -> list[str]:
        """The hint lines (longest first) for the keys bound now and the device used last."""
        return hint_texts(self.bindings, self.last_device, self.captured_mouse)

    def draw(self, renderer: Any) -> None:
        """Draw the 3D scene and the orbs, then queue the HUD; overlays (pause) go on top.

        The scene draws with GL directly, so the 2D renderer's queue is flushed
        first, and the GL state is put back afterwards: the renderer must find the
        bindings it left (a scene leaving its vertex array bound once made the
        pause overlay vanish). A renderer that draws no 3D (`draws_3d` False, as
        guikit.screencheck's probe) gets the HUD alone.
        """
        from guikit.gl import GLStateSnapshot

        renderer.flush()
        size = frame_size(renderer, self.context)
        camera = self.view_camera()
        self.hud.update(self.round, size, self.hints())
        if size[0] > 0 and size[1] > 0 and getattr(renderer, "draws_3d", True):
            with GLStateSnapshot():
                self.draw_scene(renderer, camera)
        # Under the pause the marks would only clutter its menu: they show while playing.
        playing = self._stack_top() is self
        self.hud.crosshair.visible = playing
        readout = self._view.readout_rect
        self.hud.aim(self._nearest_orb_direction(camera, size) if playing else None,
                     (readout,) if readout is not None else ())
        self.hud.draw(renderer)
        if playing:  # frozen under the pause, the frame time means nothing
            self._view.draw_hud(renderer, origin=self.hud.readout_origin)
        else:
            self._view.readout_rect = None

    @property
    def previous_position(self) -> Any:
        """Where the camera was before the last fixed update (the view is drawn from there
        to `camera.position`, see `view_camera`)."""
        return self._previous_position.copy()

    def view_camera(self) -> FlyCamera:
        """The camera the frame is drawn with: between the last two fixed updates.

        Updates come 60 times a second; at a lower frame rate several run per frame,
        and at a higher one some frames have none. Drawing the camera where it was
        `update_fraction` of the way from its previous position to its current one
        keeps motion smooth at any frame rate (the view is at most one update
        behind). Mouse look turns at once; the stick's turn is interpolated too.
        While another state is on top (the pause) the game is frozen: as it is.
        """
        camera = self.camera
        app = getattr(self.context, "app", None)
        alpha = float(getattr(app, "update_fraction", 1.0))
        on_top = self._stack_top() is self
        if not on_top or alpha >= 1.0:
            return camera
        back = 1.0 - alpha
        position = self._previous_position + alpha * (camera.position - self._previous_position)
        drawn = FlyCamera(position=tuple(position), yaw=camera.yaw - back * self._step_turn[0],
                          pitch=camera.pitch - back * self._step_turn[1], fov_y=camera.fov_y,
                          near=camera.near, far=camera.far)
        return drawn

    def _stack_top(self) -> Any:
        try:
            return self.stack.top
        except RuntimeError:  # the stack is gone
            return None

    def _nearest_orb_direction(self, camera: FlyCamera,
                               size: tuple[int, int]) -> tuple[float, float] | None:
        """Where the nearest orb still to take is from the view's centre, when out of view."""
        remaining = [self.round.orbs[i].position for i in self.round.remaining]
        if not remaining:
            return None
        nearest = min(remaining, key=lambda p: float(((camera.position - p) ** 2).sum()))
        aspect = size[0] / max(1, size[1])
        # In view a little inside the edges: an orb half out of the frame gets its arrow.
        return screen_direction(camera.view_matrix(), camera.projection_matrix(aspect), nearest,
                                margin=0.04)

    def draw_scene(self, renderer: Any, camera: FlyCamera | None = None) -> None:
        """Draw the 3D scene and the orbs into the default framebuffer, at its size.

        The frame's size, not the last Resized's: a posted or stale Resized must not
        make the scene allocate targets for a window that does not exist. Under the
        pause (another state on top, no update since) the last frame is shown again
        instead: nothing in it has moved.
        """
        from .logic import orb_render

        width, height = frame_size(renderer, self.context)
        frozen = self._stack_top() is not self
        if frozen and self._frozen.show((width, height)):
            return
        camera = camera or self.view_camera()
        inset = self.debug_inset_rect((width, height))
        self._view.debug_inset = inset
        # Under the pause (or its question) the inset would sit beside the menu's text:
        # it shows while playing, as the crosshair and the readout do.
        self._view.debug_inset_hidden = frozen or inset is None
        self._view.draw(width, height, camera, frame=getattr(
            getattr(self.context, "app", None), "frames", None))
        if self._orbs is None:
            self._orbs = orb_render.OrbRenderer()
        orbs = [(self.round.orbs[i].position, self.round.orbs[i].hard)
                for i in self.round.remaining]
        self._orbs.draw(orbs, camera, self._view.scene_renderer, (width, height),
                        ORB_RADIUS, assist.orb_clock(self.context, self.clock),
                        colours=assist.orb_colours(self.context),
                        bob=assist.orb_bob(self.context))
        if frozen:
            self._frozen.keep((width, height))

    def debug_inset_rect(self, size: tuple[int, int]) -> tuple[int, int, int, int] | None:
        """Where the Debug View's corner inset goes (x, y, width, height, y down), or None
        where it is not drawn.

        On the right, under the time panel and above the hint line (the HUD's free
        middle), a third of the window wide at most, in the window's shape; None where
        that leaves it under `DEBUG_INSET_MIN_WIDTH` pixels across (a small window).
        """
        width, height = size
        fx, fy, fw, fh = self.hud.free_area
        if fw <= 0 or fh <= 0:
            return None
        inset_h = min(height / 3, fh)
        inset_w = min(width / 3, fw, inset_h * width / max(1, height))
        if inset_w < DEBUG_INSET_MIN_WIDTH:
            return None
        inset_h = inset_w * height / max(1, width)
        x = fx + fw - inset_w
        return (round(x), round(fy), max(1, round(inset_w)), max(1, round(inset_h)))

    def needs_redraw(self) -> bool:
        """Every frame while played; frozen under the pause, never by itself."""
        return self._stack_top() is self

    def widget_roots(self) -> list[Any]:
        """The roots of what the screen shows (for the player's-eye checks)."""
        return [self.hud.root]

    def drawn_extras(self) -> dict[str, tuple[float, float, float, float]]:
        """What the game's HUD draws that is no widget: the readout's panel."""
        readout = self._view.readout_rect
        return {} if readout is None else {"frame-time readout": readout}

    def scene_extras(self) -> dict[str, tuple[float, float, float, float]]:
        """What the 3D view draws in a rectangle of its own: the debug view's inset (while
        playing, in a window large enough for it)."""
        view, corner = self._view.debug_view
        if view is None or not corner or self._stack_top() is not self:
            return {}
        inset = self.debug_inset_rect(look.screen_size(self.context))
        return {} if inset is None else {"debug view inset": inset}


__all__ = ["DEBUG_INSET_MIN_WIDTH", "FLASH_SECONDS", "MOUSE_TURN", "MOVE_SPEED", "NEAR_PLANE",
           "READOUT_KEY", "START_PITCH",
           "START_POSITION", "GameState", "make_camera", "stick"]
