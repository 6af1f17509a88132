"""The GL wrappers against a real offscreen context: pixels drawn and read back."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from OpenGL import GL

from guikit.gl import (
    Buffer,
    Framebuffer,
    FramebufferError,
    FullscreenTriangle,
    GLStateSnapshot,
    ShaderError,
    ShaderProgram,
    Texture2D,
    VertexArray,
)

TRIANGLE_VS = """
#version 330 core
layout(location = 0) in vec2 a_position;
void main() { gl_Position = vec4(a_position, 0.0, 1.0); }
"""
SOLID_FS = """
#version 330 core
uniform vec4 u_color;
out vec4 frag;
void main() { frag = u_color; }
"""


@pytest.fixture
def target(gl_context):
    color = Texture2D(64, 64, "rgba8")
    depth = Texture2D(64, 64, "depth24")
    fbo = Framebuffer(color, depth)
    yield fbo
    for thing in (fbo, color, depth):
        thing.release()


def test_clear_colour_reads_back(target):
    target.clear((1.0, 0.5, 0.0, 1.0))
    pixels = target.read()
    assert pixels.shape == (64, 64, 4)
    assert tuple(pixels[10, 10]) == (255, 128, 0, 255)


def test_triangle_covers_known_pixels_in_its_colour(target):
    program = ShaderProgram(TRIANGLE_VS, SOLID_FS)
    # Lower-left half of the viewport: the triangle (-1,-1) (1,-1) (-1,1).
    vertices = np.array([[-1, -1], [1, -1], [-1, 1]], np.float32)
    buffer = Buffer(vertices)
    vao = VertexArray(buffer, [(0, 2, "f4")])
    target.clear((0.0, 0.0, 1.0, 1.0))
    program.use()
    program["u_color"] = (0.0, 1.0, 0.0, 1.0)
    vao.draw(3)
    pixels = target.read()  # row 0 is the top of the image
    assert tuple(pixels[60, 4]) == (0, 255, 0, 255)  # bottom-left: inside
    assert tuple(pixels[4, 60]) == (0, 0, 255, 255)  # top-right: outside, still the clear colour
    for thing in (vao, buffer, program):
        thing.release()


def test_fullscreen_triangle_covers_every_pixel(target):
    from guikit.gl.shader import _package_dir

    vs = (_package_dir() / "fullscreen.vert.glsl").read_text()
    fs = """
    #version 330 core
    in vec2 v_uv;
    out vec4 frag;
    void main() { frag = vec4(v_uv, 0.0, 1.0); }
    """
    program = ShaderProgram(vs, fs)
    triangle = FullscreenTriangle()
    target.clear((0.0, 0.0, 1.0, 1.0))
    program.use()
    triangle.draw()
    pixels = target.read().astype(int)
    assert (pixels[:, :, 2] == 0).all()  # no clear colour left anywhere
    assert pixels[63, 0, 0] < 8 and pixels[0, 63, 0] > 247  # u grows to the right
    assert pixels[63, 0, 1] < 8 and pixels[0, 0, 1] > 247  # v grows upwards
    triangle.release()
    program.release()


def test_shader_error_names_file_stage_and_line(gl_context, tmp_path):
    bad = tmp_path / "broken.frag.glsl"
    bad.write_text("#version 330 core\nout vec4 frag;\nvoid main() {\n    frag = vec4(oops);\n}\n")
    good = tmp_path / "ok.vert.glsl"
    good.write_text(TRIANGLE_VS)
    with pytest.raises(ShaderError) as caught:
        ShaderProgram.from_files(good, bad)
    error = caught.value
    assert error.stage == "fragment"
    assert error.file == str(bad)
    assert error.line == 4
    message = str(error)
    assert "broken.frag.glsl" in message and "oops" in message
    assert "4 |     frag = vec4(oops);" in message


def test_shader_error_line_survives_defines_and_includes(gl_context, tmp_path):
    (tmp_path / "common.glsl").write_text("float twice(float x) { return 2.0 * x; }\n")
    frag = tmp_path / "uses.frag.glsl"
    frag.write_text('#version 330 core\n#include "common.glsl"\nout vec4 frag;\n'
                    "void main() {\n    frag = vec4(twice(nothing));\n}\n")
    vert = tmp_path / "v.vert.glsl"
    vert.write_text(TRIANGLE_VS)
    with pytest.raises(ShaderError) as caught:
        ShaderProgram.from_files(vert, frag, defines={"QUALITY": 2, "FAST": True})
    assert caught.value.file == str(frag)
    assert caught.value.line == 5


def test_missing_shader_file_is_named(gl_context, tmp_path):
    vertex = tmp_path / "fine.vert.glsl"
    vertex.write_text(TRIANGLE_VS)
    with pytest.raises(FileNotFoundError, match=r"fragment shader file not found: .*nowhere"):
        ShaderProgram.from_files(vertex, tmp_path / "nowhere.frag.glsl")


def test_strict_program_names_unknown_uniform(gl_context):
    program = ShaderProgram(TRIANGLE_VS, SOLID_FS, strict=True)
    with pytest.raises(KeyError, match="u_colour"):
        program["u_colour"] = (1, 1, 1, 1)
    program.release()


def test_incomplete_framebuffer_raises_with_status_name(gl_context):
    with pytest.raises(FramebufferError) as caught:
        Framebuffer([])
    assert caught.value.status == "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT"
    assert "INCOMPLETE_MISSING_ATTACHMENT" in str(caught.value)


@pytest.mark.parametrize("fmt", ["rgba8", "r8", "r16f", "rgba16f", "r32f"])
def test_texture_round_trip(gl_context, fmt):
    texture = Texture2D(4, 3, fmt)
    rng = np.random.default_rng(1)
    data = rng.random((3, 4, texture.components)).astype(np.float32)
    if texture.format_name in ("rgba8", "r8"):
        data = (data * 255).astype(np.uint8)
    texture.write(data)
    back = texture.read()
    tolerance = 1e-3 if fmt.endswith("16f") else 0
    np.testing.assert_allclose(back.astype(np.float64), data.astype(np.float64),
                               atol=tolerance)
    texture.release()


def test_texture_write_checks_extent_and_channels(gl_context):
    texture = Texture2D(4, 4, "rgba8")
    with pytest.raises(ValueError, match="does not fit"):
        texture.write(np.zeros((5, 4, 4), np.uint8))
    with pytest.raises(ValueError, match="4 channels"):
        texture.write(np.zeros((4, 4, 3), np.uint8))
    with pytest.raises(ValueError, match="unknown texture format"):
        Texture2D(4, 4, "rgba9")
    texture.release()


def test_framebuffer_resize_keeps_it_usable(target):
    target.resize(32, 16)
    target.clear((0.0, 1.0, 0.0, 1.0))
    pixels = target.read()
    assert pixels.shape == (16, 32, 4)
    assert tuple(pixels[15, 31]) == (0, 255, 0, 255)


def test_release_is_idempotent_and_blocks_use(gl_context):
    with Texture2D(2, 2) as texture:
        pass
    assert texture.released
    texture.release()
    with pytest.raises(RuntimeError, match="released"):
        texture.use()


def test_depth_attachment_reads_back(target):
    target.clear(depth=0.25)
    depth = target.read(fmt="depth")
    assert depth.shape == (64, 64, 1)
    np.testing.assert_allclose(depth, 0.25, atol=1e-6)


def test_snapshot_restores_state(target):
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_ONE, GL.GL_ZERO)
    GL.glViewport(1, 2, 30, 40)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_EQUAL)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 2)
    with GLStateSnapshot():
        GL.glDepthFunc(GL.GL_LESS)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glDisable(GL.GL_BLEND)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glViewport(0, 0, 5, 5)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    assert GL.glIsEnabled(GL.GL_BLEND)
    assert not GL.glIsEnabled(GL.GL_DEPTH_TEST)
    assert list(GL.glGetIntegerv(GL.GL_VIEWPORT)) == [1, 2, 30, 40]
    assert GL.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING) == target.id
    assert GL.glGetIntegerv(GL.GL_BLEND_SRC_RGB) == GL.GL_ONE
    assert GL.glGetIntegerv(GL.GL_DEPTH_FUNC) == GL.GL_EQUAL
    assert GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT) == 2


def test_gl_object_without_context_is_a_clear_error():
    code = (
        "from guikit.gl import Texture2D, GLContextError\n"
        "try:\n    Texture2D(4, 4)\n"
        "except GLContextError as e:\n    print('CLEAR', e)\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 0, result.stderr
    assert "CLEAR" in result.stdout and "current OpenGL context" in result.stdout
