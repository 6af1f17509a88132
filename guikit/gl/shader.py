"""GLSL programs: compiling from strings, files or the package's shader folder.

A compile or link failure raises `ShaderError`, which names the file and the
stage and shows the driver's log next to the numbered source lines it points
at, as pyglet does. Sources may say ``#include "name.glsl"`` (resolved beside
the including file) and take ``defines``; ``#line`` directives keep the
driver's line numbers pointing into the right file.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
from OpenGL import GL

from guikit.gl.context import require_context
from guikit.gl.resource import GLObject

_STAGES = {
    "vertex": GL.GL_VERTEX_SHADER,
    "fragment": GL.GL_FRAGMENT_SHADER,
    "geometry": GL.GL_GEOMETRY_SHADER,
}
_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
# Mesa writes "0:12(5): error ...", NVIDIA "0(12) : error ...", AMD "ERROR: 0:12: ...".
_LOG_LOCATION = re.compile(r"(\d+)[:(](\d+)")


class ShaderError(RuntimeError):
    """A shader failed to compile or a program failed to link.

    Attributes:
        file: the file (or "<string>") the failing source came from.
        stage: "vertex", "fragment", "geometry" or "link".
        line: the first source line the driver's log names, or None.
        log: the driver's log, unchanged.
    """

    def __init__(self, message: str, *, file: str, stage: str, line: int | None, log: str):
        super().__init__(message)
        self.file = file
        self.stage = stage
        self.line = line
        self.log = log


@dataclass
class ShaderSource:
    """One stage's source after includes and defines, with the files it came from."""

    text: str = ""
    files: list[str] = field(default_factory=list)
    lines: list[list[str]] = field(default_factory=list)

    @classmethod
    def build(
        cls, text: str, file: str = "<string>", defines: Mapping[str, Any] | None = None
    ) -> ShaderSource:
        """Expand includes and insert defines after the #version line.

        Args:
            text: the GLSL source.
            file: where it came from; includes resolve beside it.
            defines: names to #define (a value of True defines the bare name).

        Raises:
            FileNotFoundError: naming an included file that does not exist.
        """
        source = cls()
        body = source._expand(text, file, depth=0)
        head, rest = _split_version(body)
        define_lines = [_define_line(name, value) for name, value in (defines or {}).items()]
        source.text = "\n".join([*head, *define_lines, *rest]) + "\n"
        return source

    def _expand(self, text: str, file: str, depth: int) -> list[str]:
        if depth > 16:
            raise RecursionError(f"{file}: #include nested more than 16 deep")
        index = len(self.files)
        self.files.append(file)
        lines = text.splitlines()
        self.lines.append(lines)
        out = [] if index == 0 else [f"#line 1 {index}"]
        for number, line in enumerate(lines, start=1):
            match = _INCLUDE.match(line)
            if match is None:
                out.append(line)
                continue
            included = _resolve_include(match.group(1), file, number)
            out.extend(self._expand(included.read_text(encoding="utf-8"), str(included), depth + 1))
            out.append(f"#line {number + 1} {index}")
        return out

    def describe(self, log: str) -> tuple[str, int | None, str]:
        """The file, the first line and a numbered excerpt for a driver log."""
        excerpt: list[str] = []
        first_file, first_line = self.files[0], None
        for log_line in log.splitlines():
            excerpt.append(f"  {log_line}")
            match = _LOG_LOCATION.search(log_line)
            if match is None:
                continue
            string_index, line_number = int(match.group(1)), int(match.group(2))
            if string_index >= len(self.files):
                continue
            if first_line is None:
                first_file, first_line = self.files[string_index], line_number
            lines = self.lines[string_index]
            if 1 <= line_number <= len(lines):
                excerpt.append(f"    {line_number:4d} | {lines[line_number - 1]}")
        return first_file, first_line, "\n".join(excerpt)


def _split_version(lines: list[str]) -> tuple[list[str], list[str]]:
    for i, line in enumerate(lines):
        if line.strip().startswith("#version"):
            return lines[: i + 1], [f"#line {i + 2} 0", *lines[i + 1 :]]
    return ["#version 330 core"], ["#line 1 0", *lines]


def _define_line(name: str, value: Any) -> str:
    if value is True:
        return f"#define {name}"
    if isinstance(value, float):
        return f"#define {name} {value!r}"
    return f"#define {name} {value}"


def _resolve_include(name: str, including_file: str, line: int) -> Path:
    base = Path(including_file).parent if including_file != "<string>" else _package_dir()
    candidate = base / name
    if not candidate.is_file():
        candidate = _package_dir() / name
    if not candidate.is_file():
        raise FileNotFoundError(f"{including_file}:{line}: included shader file {name!r} not found")
    return candidate


def _package_dir() -> Path:
    return Path(str(resources.files("guikit") / "shaders"))


def _compile(stage: str, source: ShaderSource) -> int:
    shader = GL.glCreateShader(_STAGES[stage])
    GL.glShaderSource(shader, source.text)
    GL.glCompileShader(shader)
    if GL.glGetShaderiv(shader, GL.GL_COMPILE_STATUS):
        return shader
    log = _as_text(GL.glGetShaderInfoLog(shader))
    GL.glDeleteShader(shader)
    file, line, excerpt = source.describe(log)
    where = f"{file}:{line}" if line is not None else file
    raise ShaderError(
        f"{stage} shader failed to compile ({where}):\n{excerpt}",
        file=file, stage=stage, line=line, log=log,
    )


def _as_text(log: bytes | str) -> str:
    return log.decode("utf-8", "replace") if isinstance(log, bytes) else str(log)


@dataclass(frozen=True)
class Uniform:
    """An active uniform: where it lives, its GL type and its array length."""

    location: int
    gl_type: int
    size: int


class ShaderProgram(GLObject):
    """A linked GLSL program.

    Uniforms are set by name: ``program["u_radius"] = 0.5``. Matrices are numpy
    arrays in the usual maths layout (row-major, ``M @ v``); they are transposed
    on upload. Names the driver optimised away are ignored, as GL ignores
    location -1, unless the program was made with ``strict=True``.

    Args:
        vertex: vertex shader source.
        fragment: fragment shader source.
        geometry: optional geometry shader source.
        defines: names to #define in every stage.
        name: a label for error messages (usually the file names).
        files: the file each stage came from, for error messages.
        strict: raise KeyError when setting a uniform the program does not have.
    """

    def __init__(
        self,
        vertex: str,
        fragment: str,
        geometry: str | None = None,
        *,
        defines: Mapping[str, Any] | None = None,
        name: str = "<string>",
        files: Mapping[str, str] | None = None,
        strict: bool = False,
    ):
        require_context(f"ShaderProgram {name}")
        super().__init__()
        self.name = name
        self.strict = strict
        files = dict(files or {})
        stages = {"vertex": vertex, "fragment": fragment}
        if geometry is not None:
            stages["geometry"] = geometry
        compiled: list[int] = []
        try:
            for stage, text in stages.items():
                source = ShaderSource.build(text, files.get(stage, name), defines)
                compiled.append(_compile(stage, source))
            self._id = self._link(compiled)
        finally:
            for shader in compiled:
                GL.glDeleteShader(shader)
        self._uniforms = self._query_uniforms()

    @classmethod
    def from_files(
        cls,
        vertex: str | Path,
        fragment: str | Path,
        geometry: str | Path | None = None,
        **kwargs: Any,
    ) -> ShaderProgram:
        """Build a program from GLSL files.

        Raises:
            FileNotFoundError: naming a shader file that does not exist.
        """
        paths = {"vertex": Path(vertex), "fragment": Path(fragment)}
        if geometry is not None:
            paths["geometry"] = Path(geometry)
        texts = {}
        for stage, path in paths.items():
            if not path.is_file():
                raise FileNotFoundError(f"{stage} shader file not found: {path}")
            texts[stage] = path.read_text(encoding="utf-8")
        kwargs.setdefault("name", " + ".join(p.name for p in paths.values()))
        return cls(
            texts["vertex"], texts["fragment"], texts.get("geometry"),
            files={stage: str(path) for stage, path in paths.items()}, **kwargs,
        )

    @classmethod
    def from_package(
        cls, vertex: str, fragment: str | None = None, **kwargs: Any
    ) -> ShaderProgram:
        """Build a program from guikit's own shader folder.

        ``from_package("ui")`` reads ``ui.vert.glsl`` and ``ui.frag.glsl``;
        ``from_package("fullscreen", "ssao")`` pairs two different names.

        Args:
            vertex: base name of the vertex shader.
            fragment: base name of the fragment shader (defaults to `vertex`).
            **kwargs: passed on to the constructor (defines, strict, ...).
        """
        folder = _package_dir()
        return cls.from_files(
            folder / f"{vertex}.vert.glsl", folder / f"{fragment or vertex}.frag.glsl", **kwargs
        )

    def _link(self, shaders: list[int]) -> int:
        program = GL.glCreateProgram()
        for shader in shaders:
            GL.glAttachShader(program, shader)
        GL.glLinkProgram(program)
        if GL.glGetProgramiv(program, GL.GL_LINK_STATUS):
            for shader in shaders:
                GL.glDetachShader(program, shader)
            return program
        log = _as_text(GL.glGetProgramInfoLog(program))
        GL.glDeleteProgram(program)
        raise ShaderError(
            f"program {self.name} failed to link:\n{log}",
            file=self.name, stage="link", line=None, log=log,
        )

    def _query_uniforms(self) -> dict[str, Uniform]:
        uniforms: dict[str, Uniform] = {}
        count = GL.glGetProgramiv(self._id, GL.GL_ACTIVE_UNIFORMS)
        for index in range(count):
            raw_name, size, gl_type = GL.glGetActiveUniform(self._id, index)
            name = _as_text(raw_name).split("\0", 1)[0]
            location = GL.glGetUniformLocation(self._id, name)
            if location < 0:
                continue  # a uniform-block member: set through its buffer, not here
            uniform = Uniform(location, int(gl_type), int(size))
            uniforms[name] = uniform
            if name.endswith("[0]"):
                uniforms[name[:-3]] = uniform
        return uniforms

    @property
    def uniforms(self) -> Mapping[str, Uniform]:
        """The active uniforms, by name (arrays also under their bare name)."""
        return self._uniforms

    def use(self) -> None:
        """Make this the current program."""
        GL.glUseProgram(self.id)

    def __setitem__(self, name: str, value: Any) -> None:
        uniform = self._uniforms.get(name)
        if uniform is None:
            if self.strict:
                known = ", ".join(sorted(self._uniforms)) or "none"
                raise KeyError(f"program {self.name} has no active uniform {name!r} (has: {known})")
            return
        GL.glUseProgram(self.id)
        _set_uniform(uniform, value)

    def _release(self) -> None:
        GL.glDeleteProgram(self._id)


_FLOAT_VECTORS = {
    GL.GL_FLOAT: (1, GL.glUniform1fv),
    GL.GL_FLOAT_VEC2: (2, GL.glUniform2fv),
    GL.GL_FLOAT_VEC3: (3, GL.glUniform3fv),
    GL.GL_FLOAT_VEC4: (4, GL.glUniform4fv),
}
_INT_VECTORS = {
    GL.GL_INT: (1, GL.glUniform1iv),
    GL.GL_BOOL: (1, GL.glUniform1iv),
    GL.GL_INT_VEC2: (2, GL.glUniform2iv),
    GL.GL_INT_VEC3: (3, GL.glUniform3iv),
    GL.GL_INT_VEC4: (4, GL.glUniform4iv),
}
_MATRICES = {
    GL.GL_FLOAT_MAT2: (4, GL.glUniformMatrix2fv),
    GL.GL_FLOAT_MAT3: (9, GL.glUniformMatrix3fv),
    GL.GL_FLOAT_MAT4: (16, GL.glUniformMatrix4fv),
}


def _set_uniform(uniform: Uniform, value: Any) -> None:
    data: np.ndarray
    setter: Any  # PyOpenGL's glUniform* functions, typed apart per arity
    if uniform.gl_type in _MATRICES:
        width, setter = _MATRICES[uniform.gl_type]
        data = np.ascontiguousarray(value, dtype=np.float32).reshape(-1, width)
        setter(uniform.location, data.shape[0], GL.GL_TRUE, data)
    elif uniform.gl_type in _FLOAT_VECTORS:
        width, setter = _FLOAT_VECTORS[uniform.gl_type]
        data = np.ascontiguousarray(value, dtype=np.float32).reshape(-1, width)
        setter(uniform.location, data.shape[0], data)
    elif uniform.gl_type in _INT_VECTORS:
        width, setter = _INT_VECTORS[uniform.gl_type]
        data = np.ascontiguousarray(value, dtype=np.int32).reshape(-1, width)
        setter(uniform.location, data.shape[0], data)
    else:
        # Samplers and images take a texture unit number.
        data = np.ascontiguousarray(value, dtype=np.int32).reshape(-1)
        GL.glUniform1iv(uniform.location, data.shape[0], data)
