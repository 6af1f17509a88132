"""What the Game state draws: the SSAO scene, its lights and tuning, and a HUD of guikit Labels.

Keys (besides the bound actions Next AO Mode, Debug View, Pause Lights and
Toggle Panel): while the tuning panel is open, Up / Down choose a parameter and
Left / Right change it by one step (with Shift, ten steps). Every AO parameter
of `guikit.scene.params.SPECS` can be tuned this way while the game runs.

GL objects are made on the first draw, never at import or construction, and
freed by `release()`.
"""

from __future__ import annotations

import contextlib
import hashlib
import math
import threading
import time
import weakref
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Any

from guikit.events import Key, KeyMod
from guikit.gui.label import Label
from guikit.i18n import tr
from guikit.scene.autoscale import AutoScale
from guikit.scene.baked import available_modes
from guikit.scene.camera import FlyCamera
from guikit.scene.params import MODES, TUNABLE, AOParams, spec
from guikit.scene.scene import LIGHT_SPEED

from .actions import Action

DEBUG_CYCLE: tuple[tuple[str | None, bool], ...] = (
    (None, True),
    ("ambient", True), ("normals", True), ("depth", True),
    ("ambient", False), ("normals", False), ("depth", False),
)
"""Debug View steps through: off, then each view in the corner, then full screen."""

HUD_REFRESH = 0.25
"""Seconds between HUD text updates (re-laying text every frame would cost more than it shows)."""

HUD_TEXT_SIZE = 13


class SharedBaker:
    """One worker thread for every Game state's AO bake, and the bakes it has made.

    Leaving the Game state cannot stop a bake mid-way (its numba kernels run to
    the end), so instead a bake is *reused*: a request for a scene, mode ("baked"
    per vertex, "aomap" the texture atlas) and radius already baking, or baked,
    gets the same Future. Three quick exits and
    returns while a bake runs therefore cost one bake on one thread, not four.
    A queued bake that nobody waits for any more is cancelled when a different
    one is asked for, so a player stepping through radii does not queue them all.

    Args:
        keep: how many finished bakes to remember (a float per vertex, or an atlas).
    """

    def __init__(self, keep: int = 2) -> None:
        self.keep = keep
        self._lock = threading.Lock()
        self._executor: ThreadPoolExecutor | None = None
        self._jobs: dict[tuple[str, str, float], Future[Any]] = {}
        self._users: dict[tuple[str, str, float], weakref.WeakSet[Any]] = {}
        self.submitted = 0
        """How many bakes were started (reused requests do not count)."""

    def request(self, scene: Any, radius: float, user: Any,
                mode: str = "baked") -> Future[Any]:
        """The `mode` bake of `scene` for `radius`, started now or shared with earlier requests.

        Raises:
            ValueError: for a mode that is not baked ("baked" or "aomap").
        """
        bake = _bake_function(mode)
        key = (scene_fingerprint(scene), mode, float(radius))
        with self._lock:
            job = self._jobs.get(key)
            if job is None or job.cancelled() or (job.done() and job.exception() is not None):
                self._cancel_unwanted()
                if self._executor is None:
                    self._executor = ThreadPoolExecutor(max_workers=1,
                                                        thread_name_prefix="guikit-bake")
                job = self._executor.submit(bake, scene, float(radius))
                self._jobs[key] = job
                self.submitted += 1
                self._forget_old(key)
            self._users.setdefault(key, weakref.WeakSet()).add(user)
            return job

    def release(self, user: Any) -> None:
        """`user` no longer waits for its bakes (they finish, for the next one who asks)."""
        with self._lock:
            for users in self._users.values():
                users.discard(user)

    def _cancel_unwanted(self) -> None:
        for key, users in list(self._users.items()):
            if not users and self._jobs[key].cancel():
                del self._jobs[key], self._users[key]

    def _forget_old(self, newest: tuple[str, str, float]) -> None:
        finished = [k for k, job in self._jobs.items() if job.done() and k != newest]
        for key in finished[:max(0, len(self._jobs) - self.keep)]:
            del self._jobs[key]
            self._users.pop(key, None)

    @property
    def running(self) -> int:
        """Bakes started or queued and not finished."""
        with self._lock:
            return sum(not job.done() for job in self._jobs.values())


def _bake_function(mode: str) -> Any:
    if mode == "baked":
        from guikit.scene.baked import bake_scene_access

        return bake_scene_access
    if mode == "aomap":
        from guikit.scene.aomap import bake_scene_aomap

        return bake_scene_aomap
    raise ValueError(f"no bake for AO mode {mode!r}; the baked modes are baked and aomap")


def scene_fingerprint(scene: Any) -> str:
    """A content hash of a scene's merged mesh (two loads of one scene hash the same)."""
    cached = getattr(scene, "_guikit_fingerprint", None)
    if cached is not None:
        return cached
    mesh = scene.merged
    digest = hashlib.blake2b(digest_size=16)
    digest.update(mesh.positions.tobytes())
    digest.update(mesh.indices.tobytes())
    fingerprint = digest.hexdigest()
    with contextlib.suppress(AttributeError):  # a scene that takes no attributes: no cache
        scene._guikit_fingerprint = fingerprint
    return fingerprint


BAKER = SharedBaker()
"""The process's one baker, shared by every GameScene."""

_DEMO_SCENE: list[Any] = []


def shared_demo_scene() -> Any:
    """The demo scene, loaded once per process (it is static data; each game reuses it)."""
    if not _DEMO_SCENE:
        from guikit.scene.scene import demo_scene

        _DEMO_SCENE.append(demo_scene())
    return _DEMO_SCENE[0]


class GameScene:
    """The 3D scene of the Game state, with its AO settings and HUD.

    Args:
        context: the demo's context (fonts); may be None.
        scene: the scene to draw (default: the demo scene, loaded on the first draw).
        params: AO settings to start from.
        profile: time each pass (glFinish around it) for the HUD.
    """

    def __init__(self, context: Any = None, *, scene: Any = None,
                 params: AOParams | None = None, profile: bool = True) -> None:
        self.context = context
        self.params = params or AOParams()
        self.mode = "ssao"
        self.light_angle = 0.0
        self.lights_paused = False
        self.debug_step = 0
        self.panel_visible = False
        self.selected = 0
        self.profile = profile
        self.frame_ms = 0.0
        # Dynamic resolution: "auto" lets auto_scale pick the 3D render scale
        # from the frame times; a number fixes it (see set_render_scale).
        self.render_scale_setting: float | str = 1.0
        self.auto_scale = AutoScale()
        self._scene = scene
        self._gl: Any = None  # the SceneRenderer, made on the first draw
        # The bake runs on a worker thread (its numba kernels release the GIL), so
        # choosing "baked" never freezes the game; until it is ready the frame is
        # drawn with no AO. Keyed by the radius, which is the bake's ray length.
        self._bake_job: tuple[tuple[str, float], Future[Any]] | None = None
        self._baked_radius: float | None = None
        self._ready: dict[str, float] = {}  # mode "aomap": the radius its map has
        self.baker = BAKER
        self._last_draw: float | None = None
        self._hud_age = math.inf
        self._labels: list[Label] = []
        self._drawn_frame: int | None = None
        self.readout_visible = False
        """Show the frame-time readout (the AO mode and timings; the tuning panel always
        shows). Off until the player asks for it (F3, or Settings)."""
        self.readout_rect: tuple[float, float, float, float] | None = None
        """Where the readout's panel was last drawn (x, y, width, height), None when hidden."""
        self.debug_inset: tuple[int, int, int, int] | None = None
        """Where Debug View's corner inset goes (x, y, width, height, y down); None: the
        scene renderer's own corner."""
        self.debug_inset_hidden = False
        """Draw no corner inset (the scene alone) while a corner step of Debug View is on:
        the game hides it in a small window and under the pause."""

    # -------------------------------------------------------------- controls
    def handle_action(self, action: Action) -> bool:
        """Apply one of the scene's actions; False for actions it does not own."""
        if action is Action.NEXT_AO_MODE:
            self.set_mode(MODES[(MODES.index(self.mode) + 1) % len(MODES)])
        elif action is Action.DEBUG_VIEW:
            self.debug_step = (self.debug_step + 1) % len(DEBUG_CYCLE)
        elif action is Action.PAUSE_LIGHTS:
            self.lights_paused = not self.lights_paused
        elif action is Action.TOGGLE_PANEL:
            self.panel_visible = not self.panel_visible
        else:
            return False
        self._hud_age = math.inf
        return True

    def handle_key(self, key: Key | int, mods: int = 0) -> bool:
        """Tuning keys while the panel is open; True when the key was used."""
        if not self.panel_visible:
            return False
        steps = 10 if mods & KeyMod.SHIFT else 1
        if key == Key.UP:
            self.selected = (self.selected - 1) % len(TUNABLE)
        elif key == Key.DOWN:
            self.selected = (self.selected + 1) % len(TUNABLE)
        elif key == Key.LEFT:
            self.params.step(TUNABLE[self.selected], -steps)
        elif key == Key.RIGHT:
            self.params.step(TUNABLE[self.selected], steps)
        else:
            return False
        self._hud_age = math.inf
        return True

    def set_mode(self, mode: str) -> None:
        """Switch the AO mode (ValueError naming an unknown one).

        "baked" without the bake extra (numba) is skipped: the mode goes to "off"
        and the log says once which extra to install."""
        if mode not in MODES:
            raise ValueError(f"unknown AO mode {mode!r}; choose one of {', '.join(MODES)}")
        self.mode = mode if mode in available_modes() else "off"

    def set_render_scale(self, value: float | str) -> None:
        """"auto" (hold `auto_scale.target_fps`) or a fixed 3D render scale, clamped to 0.25..1.

        Raises:
            ValueError: for anything else (naming the value).
        """
        if value == "auto":
            self.render_scale_setting = "auto"
        elif isinstance(value, int | float) and not isinstance(value, bool) and \
                math.isfinite(value):
            self.render_scale_setting = min(1.0, max(0.25, float(value)))
        else:
            raise ValueError(f"render scale must be 'auto' or a number, got {value!r}")
        self._hud_age = math.inf

    @property
    def render_scale(self) -> float:
        """The 3D render scale in use now."""
        if self._gl is not None:
            return self._gl.render_scale
        return self.auto_scale.scale if self.render_scale_setting == "auto" \
            else float(self.render_scale_setting)

    @property
    def debug_view(self) -> tuple[str | None, bool]:
        """(view name or None, in the corner?) of the current Debug View step."""
        return DEBUG_CYCLE[self.debug_step]

    def update(self, dt: float) -> None:
        """Turn the lights (0.1 rad/s, as in Luna's demo) unless they are paused."""
        if not self.lights_paused:
            self.light_angle = math.remainder(self.light_angle + LIGHT_SPEED * dt, 2 * math.pi)

    # ------------------------------------------------------------------ draw
    def draw(self, width: int, height: int, camera: FlyCamera, frame: int | None = None) -> None:
        """Render the scene into the bound (default) framebuffer at width x height.

        Args:
            width, height: the frame's size in pixels.
            camera: the camera to draw with.
            frame: the application's frame number. The frame time is the time between
                two frames drawn one after the other; after a frame the scene was not
                drawn in (Settings was open, a frozen pause showed its copy), the next
                one starts the measure again instead of counting the gap as a frame.
        """
        now = time.perf_counter()
        elapsed = math.nan
        consecutive = frame is None or self._drawn_frame is None or frame == self._drawn_frame + 1
        if self._last_draw is not None and consecutive:
            elapsed = now - self._last_draw
            ms = 1000.0 * elapsed
            self.frame_ms = ms if self.frame_ms == 0.0 else 0.9 * self.frame_ms + 0.1 * ms
        self._last_draw = now
        self._drawn_frame = frame
        renderer = self._renderer(width, height)
        mode = self.mode
        if mode in ("baked", "aomap") and not self._baked_access_ready(renderer, mode):
            mode = "off"
        if renderer.mode != mode:
            renderer.set_mode(mode)
        setting = self.render_scale_setting
        renderer.render_scale = self.auto_scale.update(elapsed, mode) if setting == "auto" \
            else setting
        view, corner = self.debug_view
        if corner and self.debug_inset_hidden:
            view = None
        renderer.debug_view, renderer.debug_corner = view, corner
        renderer.debug_corner_rect = self.debug_inset
        renderer.profile = self.profile
        renderer.render(camera, self.light_angle, None, (width, height))

    def _renderer(self, width: int, height: int) -> Any:
        from guikit.scene.renderer import SceneRenderer
        from guikit.scene.scene import demo_scene

        if self._gl is None:
            if self._scene is None:
                self._scene = demo_scene()
            self._gl = SceneRenderer(self._scene, width, height, self.params)
        elif self._gl.size != (width, height):
            self._gl.resize(width, height)
        return self._gl

    @property
    def baking(self) -> bool:
        """True while the per-vertex AO for mode "baked" is being computed."""
        return self._bake_job is not None and not self._bake_job[1].done()

    def request_bake(self, mode: str = "baked") -> Future[Any]:
        """Ask the shared baker for this scene's `mode` bake at the current radius."""
        from guikit.scene.scene import demo_scene

        if self._scene is None:
            self._scene = demo_scene()
        radius = self.params.radius
        future = self.baker.request(self._scene, radius, self, mode)
        self._bake_job = ((mode, radius), future)
        self._hud_age = math.inf
        return future

    def _baked_access_ready(self, renderer: Any, mode: str = "baked") -> bool:
        """Start or collect the background bake of `mode` ("baked" per vertex, "aomap"
        the atlas); True once the renderer has it."""
        radius = self.params.radius
        key = (mode, radius)
        if (self._baked_radius if mode == "baked" else self._ready.get(mode)) == radius:
            return True
        if self._bake_job is None or self._bake_job[0] != key:
            self.request_bake(mode)
        _, future = self._bake_job
        if not future.done():
            return False
        if mode == "baked":
            renderer.set_baked_access(future.result())
            self._baked_radius = radius
        else:
            from guikit.scene.aomap import scene_atlas

            renderer.set_aomap(future.result(), scene_atlas(self._scene)[0])
            self._ready[mode] = radius
        self._bake_job = None
        self._hud_age = math.inf
        return True

    def wait_for_bake(self, timeout: float | None = None) -> None:
        """Block until a running bake has finished (for tests and captures)."""
        if self._bake_job is not None:
            self._bake_job[1].result(timeout)

    @property
    def scene_renderer(self) -> Any:
        """The SceneRenderer of the last draw (None before the first one)."""
        return self._gl

    def draw_hud(self, renderer: Any, origin: tuple[float, float] = (0, 0)) -> None:
        """Queue the frame-time readout (and the tuning panel) on the 2D renderer.

        Args:
            renderer: the 2D renderer.
            origin: the readout panel's top-left corner (the game puts it under its score).
        """
        now = time.perf_counter()
        if self._hud_age == math.inf or now - self._hud_age >= HUD_REFRESH:
            size = getattr(renderer, "size", None)
            self._layout_hud(size[1] if size else None, origin)
            self._hud_age = now
        if not self._labels:
            self.readout_rect = None
            return
        right = max(label.position[0] + label.size[0] for label in self._labels)
        bottom = max(label.position[1] + label.size[1] for label in self._labels)
        self.readout_rect = (origin[0], origin[1], right + 6 - origin[0], bottom + 4 - origin[1])
        renderer.fill_rect(self.readout_rect, _colors(self.context).hud_panel)
        for label in self._labels:
            label.draw(renderer)

    def hud_lines(self) -> list[tuple[str, bool]]:
        """The HUD's text, line by line, with whether to draw it in the accent colour."""
        passes = list(self._gl.pass_ms.items()) if self._gl is not None else []
        timing = [f"{name} {ms:.1f}" for name, ms in passes]
        fps = 1000.0 / self.frame_ms if self.frame_ms > 0 else 0.0
        view, corner = self.debug_view
        mode_line = (tr("AO mode: {mode} (baking...)", mode=self.mode) if self.baking
                     else tr("AO mode: {mode}", mode=self.mode), True)
        if not self.panel_visible:
            if not self.readout_visible:
                return []
            ms, rate = f"{self.frame_ms:.1f}", f"{fps:.0f}"
            return [mode_line, (tr("frame {ms} ms ({fps} fps)", ms=ms, fps=rate), False)]
        lines = [
            mode_line,
            (f"frame {self.frame_ms:.1f} ms ({fps:.0f} fps), 3D at {self.render_scale:.2f}"
             + (" (auto)" if self.render_scale_setting == "auto" else "")
             + "; passes in ms:", False),
            ("  " + "  ".join(timing[:3]) if timing else "  -", False),
            ("  " + "  ".join(timing[3:]) if timing else "  -", False),
            (f"debug view: {view} ({'corner' if corner else 'full screen'})" if view
             else "debug view: off", False),
            (f"lights {'paused' if self.lights_paused else 'turning'}", False),
        ]
        if self.panel_visible:
            lines.append(("tuning: Up/Down choose, Left/Right change (Shift x10)", True))
            for index, name in enumerate(TUNABLE):
                value = getattr(self.params, name)
                s = spec(name)
                shown = f"{value:d}" if s.integer else f"{value:.2f}"
                marker = ">" if index == self.selected else " "
                lines.append((f"{marker} {name} = {shown}   [{s.low:g} .. {s.high:g}]",
                              index == self.selected))
        return lines

    def _layout_hud(self, screen_height: int | None = None,
                    origin: tuple[float, float] = (0, 0)) -> None:
        lines = self.hud_lines()
        font = _font(self.context)
        colors = _colors(self.context)
        # Shrink the text (down to 9 px) when the panel would run off the screen.
        # The text follows the window's height (13 px at 720 and up, 8 px at the least).
        base = HUD_TEXT_SIZE if not screen_height else \
            max(8, min(HUD_TEXT_SIZE, round(HUD_TEXT_SIZE * screen_height / 720)))
        line_height = round(base * 1.35)
        if screen_height and lines:
            room = screen_height - origin[1] - 12
            line_height = max(10, min(line_height, room // len(lines)))
        text_size = max(8, min(base, round(line_height / 1.35)))
        while len(self._labels) < len(lines):
            self._labels.append(Label("", font=font, size=text_size))
        del self._labels[len(lines):]
        for index, ((text, accent), label) in enumerate(zip(lines, self._labels, strict=True)):
            label.text = text
            label.text_size = text_size
            label.color = colors.hud_accent if accent else colors.hud_text
            label.position = (origin[0] + 6, origin[1] + 3 + index * line_height)

    @property
    def labels(self) -> list[Label]:
        """The HUD's labels as last laid out."""
        return list(self._labels)

    def release(self) -> None:
        """Free the GL objects; the next draw makes them again. Safe to call twice."""
        if self._gl is not None:
            self._gl.release()
            self._gl = None
        self._baked_radius = None
        self._ready.clear()
        self.baker.release(self)
        self._bake_job = None


def _font(context: Any) -> Any:
    from .._layout import states_module

    return states_module("look").font(context)


def _colors(context: Any) -> Any:
    from .._layout import states_module

    return states_module("look").colors(context)


__all__ = ["DEBUG_CYCLE", "HUD_REFRESH", "GameScene"]
