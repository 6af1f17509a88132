"""The SSAO scene renderer: shadow map, normal/depth pass, AO, blur, lighting.

The frame, as in Luna's DirectX 12 SSAO demo:

1. shadow: the main light's 2048^2 depth map (PCF when sampled), redrawn
   only when the lights turn.
2. normals: view-space normals into RGBA16F (cleared to (0, 0, 1, 0)) and the
   scene depth into a 24-bit depth texture.
3. ao: a sky mask at `resolution_scale` of the window (a depth buffer the AO
   and blur passes test against, so llvmpipe skips sky blocks; it also writes
   the sky's values into every AO map), then a full-screen pass ("ssao",
   "crytek" or "gtao") writing the access and the blur's guide (normal, view
   depth), both packed into RGBA8 (see ao_common.glsl).
4. blur: the edge test once (each texel's bits for its neighbours ahead,
   added to the AO map), then `blur_count` (gtao: `gtao_blur_count`)
   bilateral iterations, horizontal then vertical, ping-ponging two AO maps;
   the last pass writes the plain access map the lighting samples.
5. lighting: the scene again with depth test EQUAL and depth writes off, the
   access scaling only the ambient term; then the sky where depth is 1.
6. present: the colour is blitted to the target, with an optional debug view.

Dynamic resolution: passes 2 to 5 draw at `render_scale` (0.25 to 1) of the
output size (`render_size`), and present upscales the colour to the target
with bilinear filtering; whatever the host draws afterwards (the GUI, the
HUD) is at native resolution. `guikit.scene.autoscale.AutoScale` picks the
scale from measured frame times.

Sizes from a window system are taken as they come (`resize` never raises): a
zero, negative or non-finite size skips frames until a real size arrives, and
a size past `MAX_RENDER_SIZE` renders at that size and upscales; each logs
one warning.

Every GL object is made in the constructor and resized by `resize`; `render`
allocates none (an AO program for a new sample / slice / step count is
compiled once, on the first frame that needs it). Importing this module
imports PyOpenGL but calls no GL.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable

import numpy as np
from OpenGL import GL

from guikit.gl import (
    Buffer,
    Framebuffer,
    FullscreenTriangle,
    GLStateSnapshot,
    ShaderProgram,
    Texture2D,
    VertexArray,
)
from guikit.scene import ssao
from guikit.scene.camera import FlyCamera
from guikit.scene.params import MODES, AOParams
from guikit.scene.scene import Scene

AO_MODES = ("ssao", "crytek", "gtao")
"""Modes that compute an AO map on the GPU each frame."""

DEBUG_VIEWS = ("ambient", "normals", "depth")
PASSES = ("shadow", "normals", "ao", "blur", "lighting", "present")
"""Pass names, in frame order, as keys of `SceneRenderer.pass_ms`."""
LIGHTING = ("deferred", "forward")
"""How the lighting pass shades (`SceneRenderer.lighting`): "deferred", once per
geometry pixel from the normal pass's normal, material index and depth (the
default, for every mode whose access is a screen map or none), or "forward",
the scene drawn again with depth test EQUAL (the "baked" and "aomap" modes,
whose access lives on the vertices or in the atlas, always shade this way)."""

SHADOW_SIZE = 2048
"""The shadow map's side at render scale 1; it scales with the render scale
(see `shadow_size_for`), so that a shadow texel keeps its size on screen."""
MIN_SHADOW_SIZE = 512
MAX_RENDER_SIZE = 8192
"""The 3D passes never render wider or taller than this (llvmpipe's textures go
to 16384, but a float target that size would take gigabytes); larger outputs
are upscaled by the present blit."""
MIN_RENDER_SCALE = 0.25
_log = logging.getLogger(__name__)
_LAYOUT = ((0, 3, "f4"), (1, 3, "f4"), (2, 3, "f4"), (3, 1, "f4"), (4, 1, "f4"), (5, 1, "f4"),
           (6, 1, "f4"))
_SKY_CLEAR = (0.0, 0.0, 1.0, 0.0)
_UNIT_NORMAL, _UNIT_DEPTH, _UNIT_AO, _UNIT_RANDOM, _UNIT_SHADOW, _UNIT_GUIDE = 0, 1, 2, 3, 4, 5
# Mode "aomap": the same vertices split at UV seams, with their atlas UV, and the map.
_LAYOUT_UV = (*_LAYOUT, (7, 2, "f4"))
_UNIT_AOMAP = 6


class SceneRenderer:
    """Draws a `Scene` with one of the AO modes into a framebuffer.

    Args:
        scene: what to draw (uploaded once: the scene is static).
        width: frame width in pixels.
        height: frame height in pixels.
        params: AO settings, shared with whoever tunes them (read each frame).
        baked_access: per-vertex access for mode "baked" (one value per vertex of
            `scene.merged`), or None (baked mode then shows access 1).
        profile: call glFinish around each pass and record `pass_ms` (costs a
            little pipelining; llvmpipe's timer queries are not trustworthy)
            and `pass_cpu_ms`, the CPU time the process spent on it (all
            threads: llvmpipe's rasterizer threads and the caller's vertex
            work), which other load on a shared machine moves far less.
        render_scale: fraction of the output size the 3D passes draw at, 0.25 to 1.

    Raises:
        guikit.gl.GLContextError: no GL context is current.
        ValueError: baked_access has the wrong length, or render_scale is not a number.
    """

    def __init__(self, scene: Scene, width: int, height: int, params: AOParams | None = None,
                 *, baked_access: np.ndarray | None = None, profile: bool = False,
                 render_scale: float = 1.0) -> None:
        self.scene = scene
        self.params = params if params is not None else AOParams()
        self.mode = "ssao"
        self.debug_view: str | None = None
        self.debug_corner = True
        # Where the corner inset goes (x, y, width, height; y down, target pixels); None:
        # the top-right third. A host with a HUD there moves it out of the way.
        self.debug_corner_rect: tuple[int, int, int, int] | None = None
        self.profile = profile
        self.overdraw_probe = False
        self.lighting = "deferred"
        self.pass_ms = dict.fromkeys(PASSES, 0.0)
        self.pass_cpu_ms = dict.fromkeys(PASSES, 0.0)
        self._shadow_angle: float | None = None
        self._shadow_rect: tuple[int, int, int, int] | None = None  # x0, y0, x1, y1
        self._objects: list = []
        self._render_scale = _checked_scale(render_scale)
        self.size = frame_size(width, height)
        self.render_size = _render_size(self.size, self._render_scale)
        # Making GL objects binds them (and setting uniforms uses programs): leave
        # the host's bindings as they were.
        with GLStateSnapshot():
            self._make_geometry(baked_access)
            self._make_programs()
            self._make_targets()
            self._set_constant_uniforms()
            for mode in AO_MODES:  # the default settings' programs: no stall on a switch
                self.mode = mode
                self._ao_program()
        self.mode = "ssao"

    # ----------------------------------------------------------- construction
    def _keep(self, obj):
        self._objects.append(obj)
        return obj

    def _make_geometry(self, baked_access: np.ndarray | None) -> None:
        self._vertex_buffer = self._keep(Buffer(self.scene.vertex_data(baked_access),
                                                usage="static"))
        indices = self.scene.merged.indices.astype(np.uint32).ravel()
        self._index_buffer = self._keep(Buffer(indices, target="element", usage="static"))
        self._index_count = len(indices)
        self._vao = self._keep(VertexArray(self._vertex_buffer, _LAYOUT, self._index_buffer))
        self._caster_corners = _caster_box_corners(self.scene)
        self._fullscreen = self._keep(FullscreenTriangle())

    def _make_programs(self) -> None:
        def program(vertex: str, fragment: str) -> ShaderProgram:
            return self._keep(ShaderProgram.from_package(vertex, fragment))

        self._shadow_program = program("scene_depth", "scene_depth")
        self._normal_program = program("scene_normals", "scene_normals")
        strengths = np.array([lt.strength for lt in self.scene.lights], np.float32)
        # Lights of zero strength (Luna's third) would cost a fill-bound pass for nothing.
        self._light_count = max(1, int(np.count_nonzero(strengths.max(axis=1) > 0.0)))
        # Lit programs per (access source, output), made when first needed; the
        # lit colour's are made here, so a mode switch does not stall.
        self._lit_programs: dict[tuple[int, int], ShaderProgram] = {}
        for source in range(3):
            self._lit_program(source, 0)
        self._sky_programs = [self._keep(ShaderProgram.from_package(
            "scene_sky", defines={"OUTPUT": output})) for output in range(3)]
        self._deferred_programs: dict[tuple[int, bool], ShaderProgram] = {}
        for has_access in (True, False):
            self._deferred_program(0, has_access)
        # AO programs take their loop counts as #defines (unrolled loops run
        # faster on llvmpipe); one program per setting, made when first needed.
        self._ao_program_cache: dict[tuple, ShaderProgram] = {}
        # Blur programs per kernel width (made when first needed; the default
        # settings' here), see _blur_program_set.
        self._blur_programs: dict[float, dict[str, ShaderProgram]] = {}
        for mode in AO_MODES:
            self._blur_program_set(self.params.blur_sigma(mode))
        self._mask_program = self._keep(ShaderProgram.from_package(
            "fullscreen", "blur_mask", defines={
                "NORMAL_THRESHOLD": float(ssao.BLUR_NORMAL_THRESHOLD),
                "DEPTH_THRESHOLD": float(ssao.BLUR_DEPTH_THRESHOLD)}))
        self._sky_mask_program = program("fullscreen", "ssao_sky_mask")
        self._debug_program = program("fullscreen", "scene_debug")

    def _blur_program_set(self, sigma: float) -> dict[str, ShaderProgram]:
        """One blur program per direction (and one for the last pass, one to copy) for a
        kernel width.

        Constant offsets and weights let llvmpipe fold each tap's address
        arithmetic, so each width is its own set, compiled on first use.
        """
        programs = self._blur_programs.get(sigma)
        if programs is None:
            radius = ssao.blur_radius(sigma)
            weights = ", ".join(f"{w:.8f}" for w in ssao.blur_weights(sigma, radius))
            programs = {name: self._keep(ShaderProgram.from_package("fullscreen", "blur", defines={
                            "BLUR_WEIGHTS": f"float[{2 * radius + 1}]({weights})",
                            "BLUR_RADIUS": radius, "DIRECTION": direction,
                            "AXIS": axis, "COPY": int(name == "copy"), "PACK_OUTPUT": pack}))
                        for name, direction, axis, pack in (
                            ("horizontal", "ivec2(1, 0)", 0, 1), ("vertical", "ivec2(0, 1)", 1, 1),
                            ("vertical_last", "ivec2(0, 1)", 1, 0), ("copy", "ivec2(0)", 0, 0))}
            for blur in programs.values():
                blur["u_input"] = _UNIT_AO
            self._blur_programs[sigma] = programs
        return programs

    def _make_targets(self) -> None:
        w, h = self.render_size
        self.normal_texture = self._keep(Texture2D(w, h, "rgba16f", filter="nearest"))
        # Clamp, not Luna's white border: llvmpipe's border path is slow, and the
        # AO shaders treat off-screen samples as far (depth_at in ao_common.glsl).
        self.depth_texture = self._keep(Texture2D(w, h, "depth24", filter="nearest"))
        self.colour_texture = self._keep(Texture2D(w, h, "rgba8", filter="nearest"))
        self._normal_fbo = self._keep(Framebuffer(self.normal_texture, self.depth_texture))
        self._colour_fbo = self._keep(Framebuffer(self.colour_texture, self.depth_texture))
        # Clamp, not a border: the shadow frustum holds the whole scene, and
        # llvmpipe's border path is slow.
        self.shadow_size = shadow_size_for(self._render_scale)
        self.shadow_texture = self._keep(Texture2D(self.shadow_size, self.shadow_size, "depth24"))
        self.shadow_texture.use()
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_COMPARE_MODE,
                           GL.GL_COMPARE_REF_TO_TEXTURE)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_COMPARE_FUNC, GL.GL_LEQUAL)
        self._shadow_fbo = self._keep(Framebuffer(depth=self.shadow_texture))
        aw, ah = ssao.half_size(w, h, self.params.resolution_scale)
        # Two packed access maps to ping-pong (the access and, once the edge test
        # has run, each texel's edge bits) and the blur guide (normal, view
        # depth), all RGBA8 (llvmpipe's fast format, see ao_common.glsl); the
        # last blur pass writes the plain access (8 bits are plenty once blurred)
        # into a map the lighting samples with linear filtering, as Luna's.
        self.ao_textures = [self._keep(Texture2D(aw, ah, "rgba8", filter="nearest"))
                            for _ in range(2)]
        self.guide_texture = self._keep(Texture2D(aw, ah, "rgba8", filter="nearest"))
        self.access_texture = self._keep(Texture2D(aw, ah, "rgba8", filter="linear"))
        # The sky mask (depth 1 over sky, 0 over geometry), shared by every AO
        # map's framebuffer: the AO and blur passes test against it.
        self.sky_mask_texture = self._keep(Texture2D(aw, ah, "depth24", filter="nearest"))
        mask = self.sky_mask_texture
        self._sky_mask_fbo = self._keep(Framebuffer(
            [self.ao_textures[0], self.guide_texture, self.ao_textures[1], self.access_texture],
            mask))
        self._ao_fbo = self._keep(Framebuffer([self.ao_textures[0], self.guide_texture], mask))
        self._ao_fbos = [self._keep(Framebuffer(t, mask)) for t in self.ao_textures]
        self._access_fbo = self._keep(Framebuffer(self.access_texture, mask))
        self._ao_scale = self.params.resolution_scale
        self.random_texture = self._keep(Texture2D(
            ssao.RANDOM_MAP_SIZE, ssao.RANDOM_MAP_SIZE, "rgba8", ssao.random_vector_map(),
            filter="linear", wrap="repeat"))
        self.ao_result = self.access_texture
        self._clear_ao()

    def _ao_program(self) -> ShaderProgram:
        """The program for the current mode and loop counts (compiled on first use)."""
        p = self.params
        counts: tuple[float, ...] = (
            (p.gtao_slices, p.gtao_steps, p.gtao_step_power, p.gtao_thickness)
            if self.mode == "gtao" else (p.sample_count,))
        key = (self.mode, *counts)
        program = self._ao_program_cache.get(key)
        if program is None:
            if self.mode == "gtao":
                defines = {"SLICES": counts[0], "STEPS": counts[1],
                           "STEP_POWER": f"{float(counts[2]):.6f}",
                           "THICKNESS": f"{float(counts[3]):.6f}",
                           "USE_THICKNESS": int(counts[3] > 0.0)}
            else:
                vectors = ", ".join("vec3({:.8f}, {:.8f}, {:.8f})".format(*v)
                                    for v in ssao.offset_vectors())
                defines = {"SAMPLE_COUNT": counts[0], "OFFSETS": f"vec3[14]({vectors})"}
            program = self._keep(ShaderProgram.from_package("fullscreen", self.mode,
                                                            defines=defines))
            program["u_normal_map"] = _UNIT_NORMAL
            program["u_depth_map"] = _UNIT_DEPTH
            program["u_random_map"] = _UNIT_RANDOM
            self._ao_program_cache[key] = program
        return program

    def _lit_program(self, access_source: int, output: int) -> ShaderProgram:
        """The lighting program for an access source and output (compiled on first use)."""
        key = (access_source, output)
        program = self._lit_programs.get(key)
        if program is None:
            program = self._keep(ShaderProgram.from_package("scene_lit", defines={
                "LIGHT_COUNT": self._light_count, "ACCESS_SOURCE": access_source,
                "OUTPUT": output}))
            program["u_ao_map"] = _UNIT_AO
            program["u_shadow_map"] = _UNIT_SHADOW
            program["u_ambient"] = np.asarray(self.scene.ambient, np.float32)
            program["u_aomap"] = _UNIT_AOMAP
            self._lit_programs[key] = program
        return program

    def _deferred_program(self, output: int, has_access: bool) -> ShaderProgram:
        """The deferred lighting program for an output, with or without the AO map.

        The scene's materials, ambient light and light strengths are compiled in
        (see scene_deferred.frag.glsl: llvmpipe reloads fragment-shader uniforms
        lane by lane); only the directions change per frame.
        """
        key = (output, has_access)
        program = self._deferred_programs.get(key)
        if program is None:
            count = self._light_count
            strengths = ", ".join(_vec3(lt.strength) for lt in self.scene.lights[:count])
            program = self._keep(ShaderProgram.from_package("scene_deferred", defines={
                "LIGHT_COUNT": count, "OUTPUT": output, "HAS_ACCESS": int(has_access),
                "LIGHT_STRENGTH": f"vec3[{count}]({strengths})",
                "MATERIAL_PICK": _material_pick(self.scene)}))
            program["u_normal_map"] = _UNIT_NORMAL
            program["u_depth_map"] = _UNIT_DEPTH
            program["u_ao_map"] = _UNIT_AO
            program["u_shadow_map"] = _UNIT_SHADOW
            self._deferred_programs[key] = program
        return program

    def _set_constant_uniforms(self) -> None:
        self._sky_mask_program["u_depth_map"] = _UNIT_DEPTH
        self._mask_program["u_access"] = _UNIT_AO
        self._mask_program["u_guide"] = _UNIT_GUIDE
        self._debug_program["u_ao_map"] = _UNIT_AO
        self._debug_program["u_normal_map"] = _UNIT_NORMAL
        self._debug_program["u_depth_map"] = _UNIT_DEPTH
        self._debug_program["u_depth_range"] = 60.0
        self._light_strength = np.array([lt.strength for lt in self.scene.lights], np.float32)

    def _clear_ao(self) -> None:
        self._access_fbo.clear((1.0, 1.0, 1.0, 1.0))

    # ----------------------------------------------------------------- public
    def resize(self, width: int, height: int) -> None:
        """Set the output size; the render targets follow (contents become undefined).

        Never raises for a size a window system may send: a zero, negative or
        non-finite size skips frames until a real one comes, and one past
        `MAX_RENDER_SIZE` renders at that and upscales (see `frame_size`).
        """
        self.size = frame_size(width, height)
        self._fit_targets()

    @property
    def render_scale(self) -> float:
        """Fraction of the output size the 3D passes draw at (0.25 to 1; clamped when set).

        Raises:
            ValueError: when set to something that is not a finite number.
        """
        return self._render_scale

    @render_scale.setter
    def render_scale(self, value: float) -> None:
        self._render_scale = _checked_scale(value)
        self._fit_targets()

    def _fit_targets(self) -> None:
        """Resize the render targets to `render_size` if the size or scale changed it."""
        size = _render_size(self.size, self._render_scale)
        shadow = shadow_size_for(self._render_scale)
        if size == self.render_size and self._ao_scale == self.params.resolution_scale \
                and shadow == self.shadow_size:
            return
        self.render_size = size
        with GLStateSnapshot():
            self._normal_fbo.resize(*size)
            self._colour_fbo.resize(*size)
            self._resize_ao()
            if shadow != self.shadow_size:
                self.shadow_size = shadow
                self._shadow_fbo.resize(shadow, shadow)
                # New contents: the next frame redraws (and first clears) all of it.
                self._shadow_angle = self._shadow_rect = None

    def _resize_ao(self) -> None:
        aw, ah = ssao.half_size(*self.render_size, self.params.resolution_scale)
        for texture in (*self.ao_textures, self.guide_texture, self.access_texture,
                        self.sky_mask_texture):
            texture.resize(aw, ah)
        for fbo in (self._sky_mask_fbo, self._ao_fbo, *self._ao_fbos, self._access_fbo):
            fbo.resize(aw, ah)
        self._ao_scale = self.params.resolution_scale

    @property
    def ao_size(self) -> tuple[int, int]:
        """Size of the AO maps in pixels."""
        return self.ao_textures[0].size

    def set_mode(self, mode: str) -> None:
        """Switch the AO mode ("ssao", "crytek", "gtao", "baked" or "off").

        Raises:
            ValueError: naming an unknown mode.
        """
        if mode not in MODES:
            raise ValueError(f"unknown AO mode {mode!r}; choose one of {', '.join(MODES)}")
        self.mode = mode
        if mode not in AO_MODES:
            # The debug view of the AO map then shows plain white, not a stale map.
            with GLStateSnapshot():
                self._clear_ao()

    def set_aomap(self, access_map: np.ndarray, uvs: np.ndarray) -> None:
        """Give mode "aomap" the scene's AO atlas (see guikit.scene.aomap).

        Args:
            access_map: (S, S) access, row 0 at v = 0 (as bake_scene_aomap gives it).
            uvs: (T, 3, 2) atlas UVs of `scene.merged`'s triangle corners.
        """
        from guikit.scene.aomap import split_uv_seams

        source, uv, indices = split_uv_seams(self.scene.merged, uvs)
        data = np.ascontiguousarray(np.hstack([self.scene.vertex_data()[source], uv]))
        size = np.shape(access_map)
        with GLStateSnapshot():
            for old in getattr(self, "_aomap_objects", ()):  # a map for another radius
                old.release()
                self._objects.remove(old)
            buffer = Buffer(data, usage="static")
            index = Buffer(indices.ravel(), target="element", usage="static")
            self._aomap_vao = VertexArray(buffer, _LAYOUT_UV, index)
            self._aomap_texture = Texture2D(size[1], size[0], "r16f", filter="linear",
                                            data=np.ascontiguousarray(access_map, np.float32))
            self._aomap_objects = (self._aomap_vao, self._aomap_texture, index, buffer)
            for obj in reversed(self._aomap_objects):
                self._keep(obj)

    def set_baked_access(self, access: np.ndarray) -> None:
        """Replace the per-vertex access used by mode "baked" (one value per vertex)."""
        with GLStateSnapshot():
            self._vertex_buffer.write(self.scene.vertex_data(access))

    def render(self, camera: FlyCamera, light_angle: float,
               target: Framebuffer | None = None,
               target_size: tuple[int, int] | None = None) -> None:
        """Draw one frame.

        Args:
            camera: the viewpoint; its projection uses this renderer's aspect.
            light_angle: how far the lights have turned about +y, radians.
            target: framebuffer to draw into, or None for the window's.
            target_size: the target's size (defaults to the renderer's size).
                A target of zero area (a minimised window) draws nothing.
        """
        out_w, out_h = target_size or (target.size if target is not None else self.size)
        if min(self.size) <= 0 or out_w <= 0 or out_h <= 0:
            return  # nothing to see; frame_size has logged the size once
        with GLStateSnapshot():
            if self._ao_scale != self.params.resolution_scale:
                self._resize_ao()
            self._frame_setup(camera, light_angle)
            GL.glEnable(GL.GL_CULL_FACE)
            GL.glDisable(GL.GL_BLEND)
            GL.glDisable(GL.GL_SCISSOR_TEST)
            GL.glDepthMask(GL.GL_TRUE)  # the passes' depth clears obey it
            if light_angle != self._shadow_angle:
                # The scene is static: the shadow map changes only when the lights
                # turn (not while they are paused).
                self._timed("shadow", self._shadow_pass)
                self._shadow_angle = light_angle
            else:
                self.pass_ms["shadow"] = self.pass_cpu_ms["shadow"] = 0.0
            self._timed("normals", self._normal_pass)
            if self.mode in AO_MODES:
                self._timed("ao", self._ao_pass)
                self._timed("blur", self._blur_passes)
            else:
                for name in ("ao", "blur"):
                    self.pass_ms[name] = self.pass_cpu_ms[name] = 0.0
            self._timed("lighting", self._lighting_pass)
            self._timed("present", lambda: self._present(target, target_size))

    def release(self) -> None:
        """Free every GL object; safe to call twice."""
        if self._objects:
            # A deleted program that is still current would make the next
            # state snapshot restore an invalid name.
            current = int(GL.glGetIntegerv(GL.GL_CURRENT_PROGRAM))
            if any(isinstance(o, ShaderProgram) and o.id == current for o in self._objects):
                GL.glUseProgram(0)
        for obj in reversed(self._objects):
            obj.release()
        self._objects.clear()

    def __enter__(self) -> SceneRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()

    # ---------------------------------------------------------------- frame
    def _timed(self, name: str, run: Callable[[], None]) -> None:
        if not self.profile:
            run()
            return
        GL.glFinish()
        started, cpu_started = time.perf_counter(), time.process_time()
        run()
        GL.glFinish()
        self.pass_ms[name] = 1000.0 * (time.perf_counter() - started)
        self.pass_cpu_ms[name] = 1000.0 * (time.process_time() - cpu_started)

    def _frame_setup(self, camera: FlyCamera, light_angle: float) -> None:
        w, h = self.size  # the output's aspect: the render size is rounded up
        self.view = camera.view_matrix()
        self.proj = camera.projection_matrix(w / h)
        self.view_proj = self.proj @ self.view
        self.eye = camera.position.astype(np.float32)
        self.lights = self.scene.lights_at(light_angle)
        light_view, light_proj = self.scene.shadow_matrices(self.lights[0])
        self.light_view_proj = light_proj @ light_view

    def _draw_scene(self) -> None:
        self._vao.draw(self._index_count)

    def _shadow_pass(self) -> None:
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthMask(GL.GL_TRUE)  # before the clear, which obeys it
        GL.glDepthFunc(GL.GL_LESS)
        # Only the texels the casters can reach are cleared and drawn: the rest
        # keep the far depth of the first, full clear (about 1 ms of 5).
        x0, y0, x1, y1 = self._shadow_scissor()
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glScissor(x0, y0, x1 - x0, y1 - y0)
        self._shadow_fbo.clear()
        GL.glColorMask(False, False, False, False)
        # Slope-scaled bias against shadow acne on surfaces at grazing angles.
        GL.glEnable(GL.GL_POLYGON_OFFSET_FILL)
        GL.glPolygonOffset(1.5, 2.0)
        self._shadow_program["u_light_view_proj"] = self.light_view_proj
        self._shadow_program.use()
        first = self.scene.shadow_index_start
        self._vao.draw(self._index_count - first, first=first)
        GL.glDisable(GL.GL_POLYGON_OFFSET_FILL)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glColorMask(True, True, True, True)

    def _shadow_scissor(self) -> tuple[int, int, int, int]:
        """The shadow-map rectangle to clear and draw this time (x0, y0, x1, y1).

        It holds the casters' bounding boxes as the light sees them now (so it
        holds every texel they cover) and the rectangle drawn last time (so the
        texels they covered then are cleared back to far): every texel outside
        it is still at the far depth, as after a full clear. The first pass
        clears the whole map.
        """
        clip = self._caster_corners @ self.light_view_proj.T.astype(np.float64)
        texels = (clip[:, :2] / clip[:, 3:4] * 0.5 + 0.5) * self.shadow_size
        low = np.floor(texels.min(axis=0)) - 1  # a texel of slack each side
        high = np.ceil(texels.max(axis=0)) + 1
        x0, y0, x1, y1 = (int(np.clip(v, 0, self.shadow_size)) for v in (*low, *high))
        now = (x0, y0, x1, y1)
        last = self._shadow_rect or (0, 0, self.shadow_size, self.shadow_size)
        self._shadow_rect = now
        return (min(now[0], last[0]), min(now[1], last[1]),
                max(now[2], last[2]), max(now[3], last[3]))

    def _normal_pass(self) -> None:
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthMask(GL.GL_TRUE)  # before the clear, which obeys it
        GL.glDepthFunc(GL.GL_LESS)
        self._normal_fbo.clear(_SKY_CLEAR, 1.0)
        prog = self._normal_program
        prog["u_view"] = self.view
        prog["u_view_proj"] = self.view_proj
        prog.use()
        self._draw_scene()

    def _ao_pass(self) -> None:
        p = self.params
        prog = self._ao_program()
        self.normal_texture.use(_UNIT_NORMAL)
        self.depth_texture.use(_UNIT_DEPTH)
        self._sky_mask_fbo.use()
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_ALWAYS)
        GL.glDepthMask(GL.GL_TRUE)
        self._sky_mask_program.use()
        self._fullscreen.draw()
        self._skip_sky()
        self._ao_fbo.use()
        self.random_texture.use(_UNIT_RANDOM)
        prog["u_proj"] = self.proj
        prog["u_inv_proj"] = np.linalg.inv(self.proj)
        prog["u_proj_tex"] = ssao.texture_matrix() @ self.proj
        prog["u_radius"] = p.radius
        prog["u_far_fade"] = (p.far_fade_start, p.far_fade_end)
        if self.mode == "gtao":
            aw, ah = self.ao_size
            prog["u_ao_size"] = (float(aw), float(ah))
            prog["u_proj_scale"] = 0.5 * ah * float(self.proj[1, 1])
            prog["u_falloff"] = p.gtao_falloff
            prog["u_power"] = p.gtao_power
        else:
            prog["u_fade_start"] = p.fade_start
            prog["u_fade_end"] = p.fade_end
            prog["u_epsilon"] = p.epsilon
            prog["u_power"] = p.power
        prog.use()
        self._fullscreen.draw()

    @staticmethod
    def _skip_sky() -> None:
        # The full-screen triangle lies at depth 0.5: it passes over geometry
        # (mask 0) and fails over sky (mask 1), where llvmpipe then skips whole
        # blocks. The mask is left as it is.
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_GREATER)
        GL.glDepthMask(GL.GL_FALSE)

    def _blur_passes(self) -> None:
        """Edge test, then 2 x blur_count passes; the last writes the plain access map.

        The edge test copies the AO map (ao_textures[0]) into ao_textures[1]
        with each texel's edge bits added; the blur passes start from there.
        With blur_count 0 a single copy pass unpacks the AO map.
        """
        count = self.params.blur_iterations(self.mode)
        self._skip_sky()
        source = 0
        if count:
            self._ao_fbos[1].use()
            self.ao_textures[0].use(_UNIT_AO)
            self.guide_texture.use(_UNIT_GUIDE)
            self._mask_program.use()
            self._fullscreen.draw()
            source = 1
        programs = self._blur_program_set(self.params.blur_sigma(self.mode))
        steps = [programs[d] for _ in range(count) for d in ("horizontal", "vertical")]
        # The last pass writes the plain access (its own program: see blur.frag.glsl).
        steps = [*steps[:-1], programs["vertical_last"]] if steps else [programs["copy"]]
        for index, prog in enumerate(steps):
            last = index == len(steps) - 1
            (self._access_fbo if last else self._ao_fbos[1 - source]).use()
            self.ao_textures[source].use(_UNIT_AO)
            prog.use()
            self._fullscreen.draw()
            source = 1 - source

    def _access_source(self) -> int:
        if self.mode in AO_MODES:
            return 0
        if self.mode == "aomap" and getattr(self, "_aomap_vao", None) is not None:
            return 3
        return 1 if self.mode == "baked" else 2

    def _lighting_pass(self, output: int | None = None, fbo: Framebuffer | None = None) -> None:
        if output is None:
            output = 2 if self.overdraw_probe else 0
        (fbo or self._colour_fbo).use()
        if self.overdraw_probe:
            GL.glClearColor(0.0, 0.0, 0.0, 0.0)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            GL.glEnable(GL.GL_BLEND)
            GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthMask(GL.GL_FALSE)
        self.ao_result.use(_UNIT_AO)
        self.shadow_texture.use(_UNIT_SHADOW)
        source = self._access_source()
        if self.lighting == "deferred" and source in (0, 2):
            self._deferred_shading(output, has_access=source == 0)
        else:
            self._forward_shading(source, output)
        GL.glDepthFunc(GL.GL_LEQUAL)
        GL.glDisable(GL.GL_CULL_FACE)
        sky = self._sky_programs[output]
        sky["u_inv_view_proj"] = np.linalg.inv(self.view_proj)
        sky.use()
        self._fullscreen.draw()
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glDisable(GL.GL_BLEND)
        GL.glDepthFunc(GL.GL_LESS)
        GL.glDepthMask(GL.GL_TRUE)

    def _forward_shading(self, source: int, output: int) -> None:
        """The scene drawn again with depth test EQUAL: each pixel shaded once."""
        GL.glDepthFunc(GL.GL_EQUAL)
        prog = self._lit_program(source, output)
        if source == 3:
            self._aomap_texture.use(_UNIT_AOMAP)
        prog["u_view_proj"] = self.view_proj
        prog["u_view_proj_tex"] = ssao.texture_matrix() @ self.view_proj
        prog["u_shadow_transform"] = ssao.texture_matrix() @ self.light_view_proj
        prog["u_eye"] = self.eye
        prog["u_light_dir"] = np.array([lt.direction for lt in self.lights], np.float32)
        prog["u_light_strength"] = self._light_strength
        prog.use()
        if source == 3:
            self._aomap_vao.draw(self._index_count)
        else:
            self._draw_scene()

    def _deferred_shading(self, output: int, has_access: bool) -> None:
        """One full-screen triangle at the far plane, depth test GREATER: each geometry
        pixel shaded once from the normal pass's targets, sky blocks skipped.

        The depth texture is read while it is the framebuffer's depth buffer;
        with depth writes off that is no feedback loop.
        """
        GL.glDepthFunc(GL.GL_GREATER)
        GL.glDisable(GL.GL_CULL_FACE)
        self.normal_texture.use(_UNIT_NORMAL)
        self.depth_texture.use(_UNIT_DEPTH)
        prog = self._deferred_program(output, has_access)
        view = self.view.astype(np.float64)
        prog["u_unproject"] = (1.0 / float(self.proj[0, 0]), 1.0 / float(self.proj[1, 1]))
        prog["u_depth_to_z"] = (float(self.proj[2, 2]), float(self.proj[2, 3]))
        prog["u_view_to_shadow"] = (ssao.texture_matrix() @ self.light_view_proj
                                    @ np.linalg.inv(view)).astype(np.float32)
        directions = np.array([lt.direction for lt in self.lights], np.float64)
        prog["u_light_dir"] = (directions @ view[:3, :3].T).astype(np.float32)
        prog.use()
        self._fullscreen.draw()
        GL.glEnable(GL.GL_CULL_FACE)

    def _present(self, target: Framebuffer | None, target_size: tuple[int, int] | None) -> None:
        w, h = self.render_size
        tw, th = target_size or (target.size if target is not None else self.size)
        target_id = target.id if target is not None else 0
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._colour_fbo.id)
        GL.glReadBuffer(GL.GL_COLOR_ATTACHMENT0)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, target_id)
        # Bilinear upscale of a scaled render; same size: a plain copy.
        scaled = (w, h) != (tw, th)
        GL.glBlitFramebuffer(0, 0, w, h, 0, 0, tw, th, GL.GL_COLOR_BUFFER_BIT,
                             GL.GL_LINEAR if scaled else GL.GL_NEAREST)
        if self.debug_view is not None:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target_id)
            self._draw_debug(tw, th)

    def _draw_debug(self, tw: int, th: int) -> None:
        if self.debug_corner and self.debug_corner_rect is not None:
            x, y, cw, ch = self.debug_corner_rect
            GL.glViewport(x, th - y - ch, cw, ch)
        elif self.debug_corner:
            cw, ch = tw // 3, th // 3
            GL.glViewport(tw - cw - 8, th - ch - 8, cw, ch)
        else:
            GL.glViewport(0, 0, tw, th)
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glDisable(GL.GL_CULL_FACE)
        self.ao_result.use(_UNIT_AO)
        self.normal_texture.use(_UNIT_NORMAL)
        self.depth_texture.use(_UNIT_DEPTH)
        prog = self._debug_program
        prog["u_view"] = DEBUG_VIEWS.index(self.debug_view)
        prog["u_proj"] = self.proj
        prog.use()
        self._fullscreen.draw()

    def blur_map(self, access: np.ndarray, guide: np.ndarray) -> np.ndarray:
        """Run the bilateral blur (the current mode's iterations) on given maps.

        For tests and figures: packs `access` (H, W) and `guide` (H, W, 4: view
        normal xyz, view depth) into the AO maps as an AO pass would, blurs them
        as a frame does and reads the plain access back. Rows are in GL order
        (row 0 at the bottom).

        Raises:
            ValueError: when the shapes do not match the AO map size.
        """
        aw, ah = self.ao_size
        if access.shape != (ah, aw) or guide.shape != (ah, aw, 4):
            raise ValueError(f"need access ({ah}, {aw}) and guide ({ah}, {aw}, 4), got "
                             f"{access.shape} and {guide.shape}")
        with GLStateSnapshot():
            GL.glDepthMask(GL.GL_TRUE)  # the clear obeys it
            self._access_fbo.clear((1.0, 1.0, 1.0, 1.0), 0.0)  # sky mask: all geometry
            self.ao_textures[0].write(ssao.pack_access(access))
            self.guide_texture.write(ssao.pack_guide(guide[..., :3], guide[..., 3]))
            GL.glDisable(GL.GL_BLEND)
            self._blur_passes()
            return self.access_texture.read()[:, :, 0] / np.float32(255.0)

    # ------------------------------------------------------- capture helpers
    def read_normals(self) -> np.ndarray:
        """View-space normals of the last frame, float32 (H, W, 3), row 0 at the top."""
        return np.flipud(self.normal_texture.read()[:, :, :3]).copy()

    def read_view_depth(self) -> np.ndarray:
        """Distance along the view axis of the last frame, float32 (H, W), +inf for sky."""
        depth = np.flipud(self.depth_texture.read()[:, :, 0]).astype(np.float64)
        z_ndc = 2.0 * depth - 1.0
        a, b = float(self.proj[2, 2]), float(self.proj[2, 3])
        with np.errstate(divide="ignore"):
            distance = b / (z_ndc + a)
        distance[depth >= 1.0] = np.inf
        return distance.astype(np.float32)

    def read_access(self) -> np.ndarray:
        """The access the last frame's lighting applied, per window pixel, float32 (H, W).

        Makes (and frees) a float target: meant for captures, not for every frame.
        (Per render pixel: at render_scale 1, one per window pixel.)
        """
        w, h = self.render_size
        with GLStateSnapshot(), Texture2D(w, h, "rgba32f") as texture, \
                Framebuffer(texture, self.depth_texture) as fbo:
            GL.glEnable(GL.GL_CULL_FACE)
            self._lighting_pass(output=1, fbo=fbo)
            image = fbo.read(fmt="rgba32f")
        return np.ascontiguousarray(image[:, :, 0])

    def read_colour(self) -> np.ndarray:
        """The last frame's lit image, uint8 (H, W, 4), row 0 at the top."""
        return self._colour_fbo.read()


_size_warnings: set[str] = set()


def _warn_once(kind: str, message: str, *args: object) -> None:
    if kind not in _size_warnings:
        _size_warnings.add(kind)
        _log.warning(message + " (logged once)", *args)


def frame_size(width: float, height: float) -> tuple[int, int]:
    """The output size to use for what a window system reported: the one guard
    every size passes through (constructor, resize).

    Zero, negative or non-finite sides become 0 (frames are then skipped, as
    for a minimised window); each kind of odd size logs one warning.
    """
    sides = []
    for value in (width, height):
        try:
            number = float(value)
        except (TypeError, ValueError):
            number = math.nan
        if not math.isfinite(number) or number < 1:
            _warn_once("empty", "scene frame size %rx%r has no area: frames are skipped "
                       "until a real size arrives", width, height)
            number = 0.0
        sides.append(int(min(number, 2.0**31 - 1)))
    return sides[0], sides[1]


def _render_size(size: tuple[int, int], scale: float) -> tuple[int, int]:
    """What the 3D passes draw at for an output size: scaled, 1..MAX_RENDER_SIZE per side."""
    out = []
    for side in size:
        scaled = math.ceil(side * scale)
        if scaled > MAX_RENDER_SIZE:
            _warn_once("huge", "scene frame size %r is past %d: rendering at %d and upscaling",
                       size, MAX_RENDER_SIZE, MAX_RENDER_SIZE)
        out.append(max(1, min(MAX_RENDER_SIZE, scaled)))
    return out[0], out[1]


def shadow_size_for(render_scale: float) -> int:
    """The shadow map's side at a render scale: SHADOW_SIZE x scale, in steps of
    128 texels, at least MIN_SHADOW_SIZE (its pass would otherwise be a fixed
    cost that no render scale lowers: 8 of the 58 ms of a 1280x720 frame)."""
    return max(MIN_SHADOW_SIZE, round(SHADOW_SIZE * render_scale / 128) * 128)


def _checked_scale(value: float) -> float:
    try:
        scale = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"render_scale must be a number, got {value!r}") from None
    if not math.isfinite(scale):
        raise ValueError(f"render_scale must be finite, got {value!r}")
    return min(1.0, max(MIN_RENDER_SCALE, scale))


def _vec3(values) -> str:
    return "vec3({:.8f}, {:.8f}, {:.8f})".format(*values)


def _material_pick(scene: Scene) -> str:
    """GLSL statements setting albedo, ambient and surface from the float `material`.

    A chain of compare-and-selects over the scene's materials (index i is
    written as the float i, so `material > i - 0.5` picks it and every later
    one); surface is (Fresnel F0, shininess m, (m + 8) / 8), as scene_lit works
    them out per pixel.
    """
    ambient = np.asarray(scene.ambient, np.float64)
    statements = []
    for index, m in enumerate(scene.materials):
        shininess = max((1.0 - m.roughness) * 256.0, 1.0)
        values = (_vec3(m.albedo), _vec3(ambient * np.asarray(m.albedo, np.float64)),
                  _vec3((m.fresnel, shininess, (shininess + 8.0) / 8.0)))
        for name, value in zip(("albedo", "ambient", "surface"), values, strict=True):
            statements.append(f"{name} = {value};" if index == 0 else
                              f"{name} = material > {index - 0.5} ? {value} : {name};")
    return " ".join(statements)


def _caster_box_corners(scene: Scene) -> np.ndarray:
    """The 8 corners of the bounding box of each object the shadow pass draws.

    Returns:
        float64 (8 x objects, 4): homogeneous world-space points.
    """
    corners = []
    start = 0
    for obj in scene.objects:
        if start >= scene.shadow_index_start:
            low, high = obj.mesh.positions.min(axis=0), obj.mesh.positions.max(axis=0)
            corners += [(x, y, z, 1.0) for x in (low[0], high[0]) for y in (low[1], high[1])
                        for z in (low[2], high[2])]
        start += 3 * obj.mesh.triangle_count
    return np.array(corners, np.float64)


__all__ = ["AO_MODES", "DEBUG_VIEWS", "LIGHTING", "MAX_RENDER_SIZE", "MIN_RENDER_SCALE", "PASSES",
           "SHADOW_SIZE", "SceneRenderer", "frame_size", "shadow_size_for"]
