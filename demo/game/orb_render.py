"""Draws the orbs into the 3D view: glowing billboards tested against the scene's depth.

The scene renderer (guikit.scene) draws a static scene and blits its colour to
the window; it keeps its depth in the public `depth_texture`. The orbs are drawn
after it, as camera-facing quads blended additively: a bright core shaded as a
sphere and a soft halo. Each fragment compares the orb's depth with the scene's
depth at that pixel, so a column in front hides the orb (no change to the scene
renderer was needed). Made on the first draw, freed by `release`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

_VERTEX = """
#version 330 core
layout(location = 0) in vec2 a_corner;
layout(location = 1) in vec4 a_orb;     // centre xyz, hard (1) or easy (0)
uniform mat4 u_view;
uniform mat4 u_proj;
uniform float u_radius;
uniform float u_halo;
uniform float u_time;
out vec2 v_corner;
out float v_hard;
out float v_view_z;
out float v_pulse;
void main() {
    float phase = a_orb.x * 1.7 + a_orb.z;
    v_pulse = 0.85 + 0.15 * sin(u_time * 3.0 + phase);
    // A slow bob, a fraction of the core's radius: alive, yet always where it is picked up.
    vec3 bobbed = a_orb.xyz + vec3(0.0, 0.25 * u_radius * sin(u_time * 1.6 + phase), 0.0);
    vec4 centre = u_view * vec4(bobbed, 1.0);
    float size = u_radius * u_halo;
    // The quad sits a radius in front of the centre, so the core's front is not clipped.
    vec4 corner = centre + vec4(a_corner * size, u_radius, 0.0);
    v_corner = a_corner * u_halo;
    v_hard = a_orb.w;
    v_view_z = corner.z;
    gl_Position = u_proj * corner;
}
"""

_FRAGMENT = """
#version 330 core
in vec2 v_corner;
in float v_hard;
in float v_view_z;
in float v_pulse;
uniform sampler2D u_scene_depth;
uniform vec2 u_depth_scale;   // scene depth texels per window pixel (the render scale)
uniform vec2 u_near_far;
out vec4 colour;
float view_z_of(float depth) {
    float n = u_near_far.x, f = u_near_far.y;
    float ndc = depth * 2.0 - 1.0;
    return -2.0 * n * f / (f + n - ndc * (f - n));
}
void main() {
    float d = length(v_corner);   // 1 at the core's edge
    ivec2 texel = min(ivec2(gl_FragCoord.xy * u_depth_scale), textureSize(u_scene_depth, 0) - 1);
    float scene_z = view_z_of(texelFetch(u_scene_depth, texel, 0).r);
    // Hidden behind scene geometry (view z grows more negative with distance).
    if (v_view_z < scene_z - 0.02) discard;
    vec3 easy = vec3(0.35, 0.95, 1.0);
    vec3 hard = vec3(1.0, 0.55, 0.95);
    vec3 tint = mix(easy, hard, v_hard);
    float core = 1.0 - smoothstep(0.82, 1.0, d);
    float shade = sqrt(max(0.0, 1.0 - d * d));
    float halo = exp(-2.2 * max(d - 0.7, 0.0)) * (1.0 - smoothstep(2.0, 3.0, d));
    vec3 light = tint * (0.55 * halo * v_pulse) + core * mix(tint, vec3(1.0), 0.6 * shade);
    colour = vec4(light, 1.0);
}
"""

HALO = 3.0
"""The halo's extent in core radii."""


class OrbRenderer:
    """Draws orbs over a frame the scene renderer just drew."""

    def __init__(self) -> None:
        self._program: Any = None
        self._quad: Any = None
        self._instances: Any = None
        self._vao: Any = None
        self._capacity = 0

    def _make(self, capacity: int) -> None:
        from guikit.gl import Buffer, ShaderProgram, VertexArray

        if self._program is None:
            self._program = ShaderProgram(_VERTEX, _FRAGMENT, name="orb")
            corners = np.array([-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1], np.float32)
            self._quad = Buffer(corners, usage="static")
        if capacity > self._capacity:
            if self._vao is not None:
                self._vao.release()
                self._instances.release()
            self._instances = Buffer(np.zeros((capacity, 4), np.float32), usage="dynamic")
            self._vao = VertexArray()
            self._vao.attribute(0, self._quad, 2)
            self._vao.attribute(1, self._instances, 4, divisor=1)
            self._capacity = capacity

    def draw(self, orbs: Sequence[tuple[tuple[float, float, float], bool]], camera: Any,
             scene_renderer: Any, window_size: tuple[int, int], radius: float,
             time: float) -> None:
        """Draw `orbs` ((centre, hard) pairs) into the bound framebuffer.

        Args:
            orbs: the orbs still to collect.
            camera: the FlyCamera the scene was drawn with.
            scene_renderer: the SceneRenderer that drew the frame (for its depth).
            window_size: the framebuffer's size in pixels.
            radius: the orbs' core radius.
            time: seconds, for the pulse.
        """
        if not orbs:
            return
        from OpenGL import GL

        self._make(max(16, len(orbs)))
        data = np.array([(*centre, 1.0 if hard else 0.0) for centre, hard in orbs], np.float32)
        self._instances.write(data)
        width, height = window_size
        # The 3D passes draw at the render scale: the depth lies in a texture smaller
        # than the window (its own size, not the renderer's output size), so each
        # window pixel reads the depth texel it was drawn from.
        depth_width, depth_height = scene_renderer.depth_texture.size
        program = self._program
        program["u_view"] = camera.view_matrix()
        program["u_proj"] = camera.projection_matrix(width / height)
        program["u_radius"] = float(radius)
        program["u_halo"] = HALO
        program["u_time"] = float(time)
        program["u_depth_scale"] = np.array([depth_width / width, depth_height / height],
                                            np.float32)
        program["u_near_far"] = np.array([camera.near, camera.far], np.float32)
        program["u_scene_depth"] = 0
        GL.glViewport(0, 0, width, height)
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE)
        scene_renderer.depth_texture.use(0)
        program.use()
        self._vao.draw(6, instances=len(orbs))
        GL.glDisable(GL.GL_BLEND)

    def release(self) -> None:
        """Free the GL objects; safe to call twice."""
        for obj in (self._vao, self._instances, self._quad, self._program):
            if obj is not None:
                obj.release()
        self._program = self._quad = self._instances = self._vao = None
        self._capacity = 0


__all__ = ["HALO", "OrbRenderer"]
