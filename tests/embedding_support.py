"""Running pygame code in a child process, for the embedding tests.

The pytest process has pysdl2's SDL2 loaded (the GL fixture uses it), and
pygame brings a second SDL2: the two must never meet in one process. So every
test that touches pygame runs its pygame half in a fresh interpreter and gets
the results back pickled.
"""

from __future__ import annotations

import os
import pickle
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent

_EPILOGUE = """
import pickle as _pickle, os as _os, sys as _sys
with open(_os.environ["GUIKIT_TEST_RESULT"], "wb") as _out:
    _pickle.dump(result, _out)
"""


def child_env(video_driver: str) -> dict[str, str]:
    """The environment for a child: a headless SDL video driver, EGL for PyOpenGL."""
    env = dict(os.environ)
    env["SDL_VIDEODRIVER"] = video_driver
    env["PYOPENGL_PLATFORM"] = "egl"
    env["PYGAME_HIDE_SUPPORT_PROMPT"] = "1"
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")]))
    return env


def run_python(code: str, *, video_driver: str = "dummy", timeout: float = 60.0) -> Any:
    """Run `code` in a fresh interpreter and return the value it left in `result`.

    Args:
        code: Python source; it must assign the (picklable) variable `result`.
        video_driver: SDL_VIDEODRIVER for the child ("dummy" has no GL,
            "offscreen" gives an EGL context).
        timeout: seconds before the child is killed.

    Raises:
        AssertionError: with the child's stderr when it exits with an error.
    """
    with tempfile.TemporaryDirectory() as folder:
        result_path = Path(folder) / "result.pickle"
        env = child_env(video_driver)
        env["GUIKIT_TEST_RESULT"] = str(result_path)
        source = textwrap.dedent(code) + _EPILOGUE
        done = subprocess.run([sys.executable, "-c", source], env=env, cwd=REPO,
                              capture_output=True, text=True, timeout=timeout, check=False)
        if done.returncode != 0:
            raise AssertionError(f"child exited with {done.returncode}:\n{done.stderr[-4000:]}")
        with result_path.open("rb") as handle:
            return pickle.load(handle)


# -- GL state hygiene: what a host app sets, and everything that must survive guikit --------

_TEXTURE_UNITS = 8


def set_distinctive_gl_state(width: int, height: int) -> dict[str, int]:
    """Set GL state an app could plausibly have set, all of it away from the defaults.

    Makes (and leaves bound) a program, a vertex array with an element buffer, an
    array buffer, textures on every unit checked, and a framebuffer of
    `width` x `height` to draw into. Returns the object names, to free later.
    """
    from OpenGL import GL

    objects: dict[str, int] = {}
    vertex = GL.glCreateShader(GL.GL_VERTEX_SHADER)
    GL.glShaderSource(vertex, "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }")
    GL.glCompileShader(vertex)
    program = GL.glCreateProgram()
    GL.glAttachShader(program, vertex)
    GL.glLinkProgram(program)
    GL.glDeleteShader(vertex)
    objects["program"] = int(program)
    objects["vao"] = int(GL.glGenVertexArrays(1))
    GL.glBindVertexArray(objects["vao"])
    objects["elements"] = int(GL.glGenBuffers(1))
    GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, objects["elements"])
    objects["array"] = int(GL.glGenBuffers(1))
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, objects["array"])
    textures = [int(t) for t in GL.glGenTextures(_TEXTURE_UNITS + 1)]
    for unit in range(_TEXTURE_UNITS):
        GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
        GL.glBindTexture(GL.GL_TEXTURE_2D, textures[unit])
    target = textures[-1]
    GL.glBindTexture(GL.GL_TEXTURE_2D, target)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, width, height, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, None)
    GL.glBindTexture(GL.GL_TEXTURE_2D, textures[_TEXTURE_UNITS - 1])
    objects.update({f"texture{i}": t for i, t in enumerate(textures)})
    objects["framebuffer"] = int(GL.glGenFramebuffers(1))
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, objects["framebuffer"])
    GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_TEXTURE_2D,
                              target, 0)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glActiveTexture(GL.GL_TEXTURE2)
    GL.glUseProgram(program)
    for cap in (GL.GL_DEPTH_TEST, GL.GL_SCISSOR_TEST, GL.GL_CULL_FACE, GL.GL_STENCIL_TEST):
        GL.glEnable(cap)
    GL.glDisable(GL.GL_BLEND)
    GL.glBlendFuncSeparate(GL.GL_SRC_COLOR, GL.GL_DST_ALPHA, GL.GL_ZERO, GL.GL_SRC_ALPHA)
    GL.glBlendEquationSeparate(GL.GL_FUNC_SUBTRACT, GL.GL_MAX)
    GL.glDepthFunc(GL.GL_GREATER)
    GL.glDepthMask(GL.GL_FALSE)
    GL.glColorMask(GL.GL_TRUE, GL.GL_FALSE, GL.GL_TRUE, GL.GL_FALSE)
    GL.glViewport(3, 5, 17, 19)
    GL.glScissor(7, 11, 13, 17)
    GL.glCullFace(GL.GL_FRONT)
    GL.glFrontFace(GL.GL_CW)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 8)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 2)
    GL.glClearColor(0.25, 0.5, 0.75, 1.0)
    return objects


def gl_state() -> dict[str, object]:
    """Everything `set_distinctive_gl_state` sets (and a little more), read back from GL."""
    from OpenGL import GL

    get = GL.glGetIntegerv

    def ints(name: int) -> tuple[int, ...]:
        value = get(name)
        return tuple(int(v) for v in (value if hasattr(value, "__len__") else [value]))

    state: dict[str, object] = {}
    for label, name in (
        ("program", GL.GL_CURRENT_PROGRAM), ("vao", GL.GL_VERTEX_ARRAY_BINDING),
        ("array", GL.GL_ARRAY_BUFFER_BINDING), ("elements", GL.GL_ELEMENT_ARRAY_BUFFER_BINDING),
        ("draw_framebuffer", GL.GL_DRAW_FRAMEBUFFER_BINDING),
        ("read_framebuffer", GL.GL_READ_FRAMEBUFFER_BINDING),
        ("active_texture", GL.GL_ACTIVE_TEXTURE), ("viewport", GL.GL_VIEWPORT),
        ("scissor", GL.GL_SCISSOR_BOX), ("depth_func", GL.GL_DEPTH_FUNC),
        ("blend_src_rgb", GL.GL_BLEND_SRC_RGB), ("blend_dst_rgb", GL.GL_BLEND_DST_RGB),
        ("blend_src_alpha", GL.GL_BLEND_SRC_ALPHA), ("blend_dst_alpha", GL.GL_BLEND_DST_ALPHA),
        ("blend_eq_rgb", GL.GL_BLEND_EQUATION_RGB), ("blend_eq_alpha", GL.GL_BLEND_EQUATION_ALPHA),
        ("cull_face_mode", GL.GL_CULL_FACE_MODE), ("front_face", GL.GL_FRONT_FACE),
        ("unpack_alignment", GL.GL_UNPACK_ALIGNMENT), ("pack_alignment", GL.GL_PACK_ALIGNMENT),
        ("unpack_row_length", GL.GL_UNPACK_ROW_LENGTH),
    ):
        state[label] = ints(name)
    for label, cap in (("blend", GL.GL_BLEND), ("depth_test", GL.GL_DEPTH_TEST),
                       ("scissor_test", GL.GL_SCISSOR_TEST), ("cull_face", GL.GL_CULL_FACE),
                       ("stencil_test", GL.GL_STENCIL_TEST)):
        state[label] = bool(GL.glIsEnabled(cap))
    state["depth_mask"] = bool(GL.glGetBooleanv(GL.GL_DEPTH_WRITEMASK))
    state["color_mask"] = tuple(bool(v) for v in GL.glGetBooleanv(GL.GL_COLOR_WRITEMASK))
    clear = GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE)
    state["clear_color"] = tuple(round(float(v), 4) for v in clear)
    active = int(get(GL.GL_ACTIVE_TEXTURE))
    for unit in range(_TEXTURE_UNITS):
        GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
        state[f"texture_unit{unit}"] = int(get(GL.GL_TEXTURE_BINDING_2D))
    GL.glActiveTexture(active)
    return state


def read_bound_framebuffer(width: int, height: int) -> object:
    """The bound framebuffer's pixels, RGBA uint8 rows top first (alignment kept)."""
    import numpy as np
    from OpenGL import GL

    pack = int(GL.glGetIntegerv(GL.GL_PACK_ALIGNMENT))
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    out = np.empty((height, width, 4), np.uint8)
    GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, out)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, pack)
    return np.flipud(out)


# -- host GL state that changes what guikit draws (issue 19, items 4 and 13) ---------------

HOSTILE_STATES = ("sampler", "unpack_row_length", "unpack_skip_rows", "pixel_unpack_buffer",
                  "polygon_line", "rasterizer_discard", "logic_op_xor")
"""Each one a host may leave set, and each one changed guikit's drawing (or raised)."""
MULTISAMPLED_HOSTILE_STATES = ("sample_coverage", "sample_alpha_to_coverage", "sample_mask")
"""These change only what is drawn into a multisampled framebuffer."""


def set_hostile_state(name: str) -> dict[str, int]:
    """Set one of `HOSTILE_STATES` as a host would leave it; returns the objects it made."""
    from OpenGL import GL

    made: dict[str, int] = {}
    if name == "sampler":
        # Mipmapped filtering on textures that have no mipmaps: every sample is black.
        made["sampler"] = int(GL.glGenSamplers(1))
        GL.glSamplerParameteri(made["sampler"], GL.GL_TEXTURE_MIN_FILTER,
                               GL.GL_LINEAR_MIPMAP_LINEAR)
        GL.glSamplerParameteri(made["sampler"], GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
        GL.glBindSampler(0, made["sampler"])
    elif name == "unpack_row_length":
        GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 7)
    elif name == "unpack_skip_rows":
        GL.glPixelStorei(GL.GL_UNPACK_SKIP_ROWS, 3)
    elif name == "pixel_unpack_buffer":
        made["buffer"] = int(GL.glGenBuffers(1))
        GL.glBindBuffer(GL.GL_PIXEL_UNPACK_BUFFER, made["buffer"])
        GL.glBufferData(GL.GL_PIXEL_UNPACK_BUFFER, 64, None, GL.GL_STREAM_DRAW)
    elif name == "polygon_line":
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    elif name == "rasterizer_discard":
        GL.glEnable(GL.GL_RASTERIZER_DISCARD)
    elif name == "logic_op_xor":
        GL.glEnable(GL.GL_COLOR_LOGIC_OP)
        GL.glLogicOp(GL.GL_XOR)
    elif name == "sample_coverage":
        GL.glEnable(GL.GL_SAMPLE_COVERAGE)
        GL.glSampleCoverage(0.25, GL.GL_FALSE)
    elif name == "sample_alpha_to_coverage":
        GL.glEnable(GL.GL_SAMPLE_ALPHA_TO_COVERAGE)
    elif name == "sample_mask":
        GL.glEnable(GL.GL_SAMPLE_MASK)
        GL.glSampleMaski(0, 0x1)
    else:
        raise ValueError(name)
    return made


def hostile_state_value(name: str) -> object:
    """The state `set_hostile_state(name)` set, read back from GL."""
    import numpy as np
    from OpenGL import GL

    get = GL.glGetIntegerv
    if name == "sampler":
        active = int(get(GL.GL_ACTIVE_TEXTURE))
        GL.glActiveTexture(GL.GL_TEXTURE0)
        value = int(get(GL.GL_SAMPLER_BINDING))
        GL.glActiveTexture(active)
        return value
    if name == "unpack_row_length":
        return int(get(GL.GL_UNPACK_ROW_LENGTH))
    if name == "unpack_skip_rows":
        return int(get(GL.GL_UNPACK_SKIP_ROWS))
    if name == "pixel_unpack_buffer":
        return int(get(GL.GL_PIXEL_UNPACK_BUFFER_BINDING))
    if name == "polygon_line":
        return tuple(int(v) for v in get(GL.GL_POLYGON_MODE))[:1]
    if name == "rasterizer_discard":
        return bool(GL.glIsEnabled(GL.GL_RASTERIZER_DISCARD))
    if name == "logic_op_xor":
        return bool(GL.glIsEnabled(GL.GL_COLOR_LOGIC_OP)), int(get(GL.GL_LOGIC_OP_MODE))
    if name == "sample_coverage":
        return bool(GL.glIsEnabled(GL.GL_SAMPLE_COVERAGE))
    if name == "sample_alpha_to_coverage":
        return bool(GL.glIsEnabled(GL.GL_SAMPLE_ALPHA_TO_COVERAGE))
    if name == "sample_mask":
        return bool(GL.glIsEnabled(GL.GL_SAMPLE_MASK)), int(
            np.asarray(GL.glGetIntegeri_v(GL.GL_SAMPLE_MASK_VALUE, 0)).ravel()[0])
    raise ValueError(name)


def clear_hostile_state(name: str, made: dict[str, int]) -> None:
    """Undo `set_hostile_state(name)` and free what it made."""
    from OpenGL import GL

    GL.glBindSampler(0, 0)
    GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 0)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_ROWS, 0)
    GL.glBindBuffer(GL.GL_PIXEL_UNPACK_BUFFER, 0)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    for cap in (GL.GL_RASTERIZER_DISCARD, GL.GL_COLOR_LOGIC_OP, GL.GL_SAMPLE_COVERAGE,
                GL.GL_SAMPLE_ALPHA_TO_COVERAGE, GL.GL_SAMPLE_MASK):
        GL.glDisable(cap)
    GL.glLogicOp(GL.GL_COPY)
    GL.glSampleCoverage(1.0, GL.GL_FALSE)
    GL.glSampleMaski(0, 0xFFFFFFFF)
    if "sampler" in made:
        GL.glDeleteSamplers(1, [made["sampler"]])
    if "buffer" in made:
        GL.glDeleteBuffers(1, [made["buffer"]])


def draw_menu_under_each_hostile_state(make_overlay, width: int, height: int, *,
                                       samples: int = 0) -> dict:
    """Draw a menu with a fresh overlay under no hostile state, then under each one.

    Args:
        make_overlay: a function of a root that returns a GL overlay (pygame's or
            pysdl2's) for the current context.
        width: the framebuffer width.
        height: the framebuffer height.
        samples: draw into a framebuffer of this many samples (0: not multisampled),
            under `MULTISAMPLED_HOSTILE_STATES` instead, and read it resolved.

    Returns:
        "reference" (the pixels with no hostile state), and per state: the pixels
        ("<name>.pixels"), the state read back after drawing ("<name>.after") and before
        ("<name>.before"), or "<name>.error" when drawing raised.
    """
    from OpenGL import GL

    from guikit import Button, Container, Label

    def menu():
        root = Container(position=(20, 20))
        root.pack(Label("Options", size=22))
        for row, name in enumerate(("Video", "Audio", "Back")):
            root.pack(Button(name, position=(0, 40 + 44 * row), size=(150, 36)))
        return root

    texture = int(GL.glGenTextures(1))
    GL.glBindTexture(GL.GL_TEXTURE_2D, texture)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, width, height, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, None)
    resolved = int(GL.glGenFramebuffers(1))
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, resolved)
    GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_TEXTURE_2D,
                              texture, 0)
    framebuffer, renderbuffer = resolved, 0
    if samples:
        renderbuffer = int(GL.glGenRenderbuffers(1))
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, renderbuffer)
        GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, samples, GL.GL_RGBA8, width,
                                            height)
        framebuffer = int(GL.glGenFramebuffers(1))
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0,
                                     GL.GL_RENDERBUFFER, renderbuffer)

    def read() -> object:
        if samples:
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, framebuffer)
            GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, resolved)
            GL.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                                 GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, resolved)
        pixels = read_bound_framebuffer(width, height).copy()
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
        return pixels

    def frame(state: str | None) -> tuple[object, object, object]:
        GL.glClearColor(0.05, 0.1, 0.2, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        root = menu()
        made = set_hostile_state(state) if state else {}
        before = hostile_state_value(state) if state else None
        overlay = make_overlay(root)
        for _ in range(2):  # the first frame uploads the atlas, the second reuses it
            overlay.draw((width, height))
        root.select_next()
        overlay.draw((width, height))
        after = hostile_state_value(state) if state else None
        overlay.release()
        if state:
            clear_hostile_state(state, made)
        return read(), before, after

    out: dict = {"reference": frame(None)[0]}
    for state in MULTISAMPLED_HOSTILE_STATES if samples else HOSTILE_STATES:
        try:
            out[f"{state}.pixels"], out[f"{state}.before"], out[f"{state}.after"] = frame(state)
        except Exception as error:  # reported by the test of that state
            out[f"{state}.error"] = repr(error)[:300]
            clear_hostile_state(state, {})
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glDeleteFramebuffers(1, [resolved])
    if samples:
        GL.glDeleteFramebuffers(1, [framebuffer])
        GL.glDeleteRenderbuffers(1, [renderbuffer])
    GL.glDeleteTextures([texture])
    return out
