"""`python -m guikit.bake`: outputs, quiet pipes, clear errors."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from guikit.bake import bake_vertex_ao, shapes
from guikit.bake.cli import ProgressBar, main
from guikit.meshio import load_obj, save_obj


def run(*args: str | Path, cache: Path) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "GUIKIT_BAKE_CACHE": str(cache)}
    return subprocess.run([sys.executable, "-m", "guikit.bake", *map(str, args)],
                          capture_output=True, text=True, env=env, timeout=120)


@pytest.fixture
def mesh_file(tmp_path: Path) -> Path:
    floor = shapes.merge(shapes.box((0, 0, -1), (3, 3, 0)), shapes.box((0, 0, 0), (0.5, 3, 2)))
    path = tmp_path / "scene.obj"
    save_obj(path, *floor)
    return path


def test_writes_access_per_vertex_as_npy_quietly(mesh_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "ao.npy"
    result = run(mesh_file, "--rays", "16", "--out", out, cache=tmp_path / "cache")
    assert result.returncode == 0, result.stderr
    assert result.stdout == "" and result.stderr == ""  # not a terminal: no bar
    access = np.load(out)
    mesh = load_obj(mesh_file)
    assert np.array_equal(access, bake_vertex_ao(mesh.positions, mesh.indices, rays=16))
    assert list((tmp_path / "cache").glob("*.npy"))  # went through the cache


def test_writes_an_obj_with_access_as_vertex_colours(mesh_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "baked.obj"
    result = run(mesh_file, "--rays", "8", "--cosine", "--seed", "3", "--max-distance", "1.5",
                 "--out", out, cache=tmp_path / "cache")
    assert result.returncode == 0, result.stderr
    baked = load_obj(out)
    source = load_obj(mesh_file)
    assert np.array_equal(baked.positions, source.positions)
    assert np.array_equal(baked.indices, source.indices)
    expected = bake_vertex_ao(source.positions, source.indices, rays=8, seed=3,
                              max_distance=1.5, weighting="cosine")
    assert baked.colors is not None
    assert np.allclose(baked.colors, expected[:, None], atol=1e-5)
    assert expected.min() < 1.0  # the wall shades the floor


def test_default_output_sits_next_to_the_mesh(mesh_file: Path, tmp_path: Path) -> None:
    assert run(mesh_file, "--no-cache", cache=tmp_path / "cache").returncode == 0
    assert (mesh_file.parent / "scene.ao.npy").exists()
    assert not (tmp_path / "cache").exists()


@pytest.mark.parametrize(
    ("make_args", "message"),
    [
        (lambda d: [d / "missing.obj"], "missing.obj: no such file"),
        (lambda d: [d / "bad.obj"], "bad.obj:3: face position index 7 is out of range"),
        (lambda d: [d / "scene.obj", "--out", d / "ao.txt"], "output must end in .npy or .obj"),
        (lambda d: [d / "scene.obj", "--rays", "0"], "--rays must be at least 1"),
        (lambda d: [d / "scene.obj", "--out", d / "no" / "such" / "dir" / "x.obj"],
         "cannot write"),
        (lambda d: [d / "scene.obj", "--rays", "1000000000"],
         "--rays 1000000000: rays must be at most 65536 per point"),
    ],
)
def test_errors_are_one_clear_line_and_exit_status_2(
    mesh_file: Path, tmp_path: Path, make_args, message: str
) -> None:
    (tmp_path / "bad.obj").write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    before = sorted(tmp_path.rglob("*"))
    result = run(*make_args(tmp_path), cache=tmp_path / "cache")
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert sorted(tmp_path.rglob("*")) == before  # nothing written, not even the cache


@pytest.mark.parametrize(
    ("make_args", "message"),
    [
        (lambda d: [d / "scene.obj", "--rays", "many"],
         "argument --rays: invalid int value: 'many'"),
        (lambda d: [d / "scene.obj", "--texture", "0"],
         "--texture 0: size must be a positive integer, got 0"),
        (lambda d: [d / "scene.obj", "--texture", "99999"],
         "--texture 99999: size 99999 is larger than the largest map, 16384"),
        (lambda d: [d / "scene.obj", "--texture", "64", "--out", d / "ao.obj"],
         "ao.obj: output must end in .png or .npy"),
        (lambda d: [d / "scene.obj", "--texture", "64"], "scene.obj: has no UVs"),
        (lambda d: [d / "scene.obj", "--padding", "-2"], "--padding must be at least 0, got -2"),
        (lambda d: [d / "scene.obj", "--frobnicate"], "unrecognized arguments: --frobnicate"),
        (lambda d: [d], "is a folder, not an OBJ file"),
        (lambda d: [d / "scene.obj", "--out", d / "taken.npy"], "cannot write: it is a folder"),
    ],
)
def test_every_user_error_is_one_line_exit_2_and_writes_nothing(
    mesh_file: Path, tmp_path: Path, make_args, message: str, capsys
) -> None:
    (tmp_path / "taken.npy").mkdir()
    before = sorted(tmp_path.rglob("*"))
    args = [*map(str, make_args(tmp_path)), "--cache-dir", str(tmp_path / "cache")]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.startswith("guikit.bake: error: ") and message in err
    assert err.count("\n") == 1
    assert sorted(tmp_path.rglob("*")) == before


@pytest.fixture
def uv_mesh_file(tmp_path: Path) -> Path:
    """A unit cube with a UV atlas standing on a floor with UVs: a map with a contact band."""
    cube = shapes.uv_box((-0.5, 0.0, -0.5), (0.5, 1.0, 0.5))
    floor = shapes.uv_grid((-2.0, -2.0), (2.0, 2.0), cells=2)
    # The floor's chart squeezed into the bottom half, the cube's into the top.
    positions, indices = shapes.merge(floor[:2], cube[:2])
    uvs = np.vstack([floor[2] * [1.0, 0.45], cube[2] * [1.0, 0.45] + [0.0, 0.5]])
    path = tmp_path / "uvscene.obj"
    save_obj(path, positions, indices, uvs=uvs)
    return path


def test_texture_maps_are_written_as_8_bit_png_and_float_npy(uv_mesh_file: Path,
                                                            tmp_path: Path) -> None:
    from guikit.bake import bake_texture_ao
    from guikit.bake.texture import image_to_map
    from guikit.imageio import load_image

    png, npy = tmp_path / "ao.png", tmp_path / "ao.npy"
    result = run(uv_mesh_file, "--texture", "64", "--rays", "16", "--out", png,
                 cache=tmp_path / "cache")
    assert result.returncode == 0 and result.stderr == "", result.stderr
    assert run(uv_mesh_file, "--texture", "64", "--rays", "16", "--out", npy, "--no-cache",
               cache=tmp_path / "cache").returncode == 0
    mesh = load_obj(uv_mesh_file)
    expected = bake_texture_ao(mesh.positions, mesh.indices, mesh.uvs, size=64, rays=16,
                               name=str(uv_mesh_file))
    assert np.array_equal(np.load(npy), expected)
    image = load_image(png)
    assert image.shape == (64, 64, 4)
    assert np.abs(image_to_map(image[:, :, :3]) - expected).max() <= 0.5 / 255 + 1e-6
    assert expected[:28].min() < 0.3 < 0.95 < expected[:28].max()  # the floor's contact band
    assert len(list((tmp_path / "cache").glob("*.npy"))) == 1  # the .png bake was cached


def test_the_default_texture_output_is_a_png_next_to_the_mesh(uv_mesh_file: Path,
                                                             tmp_path: Path) -> None:
    result = run(uv_mesh_file, "--texture", "16", "--rays", "2", "--no-cache",
                 cache=tmp_path / "cache")
    assert result.returncode == 0, result.stderr
    assert (uv_mesh_file.parent / "uvscene.ao.png").stat().st_size > 0


def test_progress_bar_shows_triangles_rate_and_time_left() -> None:
    now = [100.0]

    class Sink:
        text = ""

        def write(self, s: str) -> None:
            self.text += s

        def flush(self) -> None:
            pass

    sink = Sink()
    bar = ProgressBar(sink, rays=32, width=10, clock=lambda: now[0])
    now[0] = 102.0
    bar(250_000, 1_000_000)  # 8M rays in 2 s; 3/4 left at that pace: 6 s
    assert sink.text == "\r[##........] 250000/1000000 triangles    4.00 Mrays/s    6.0 s left"
    now[0] = 108.0
    bar(1_000_000, 1_000_000)
    assert sink.text.endswith("[##########] 1000000/1000000 triangles    4.00 Mrays/s    0.0 s "
                              "left\n")
    assert "? s left" in bar.line(0, 1000)
    texels = ProgressBar(sink, rays=64, width=4, clock=lambda: now[0], unit="texels")
    assert "0/4096 texels" in texels.line(0, 4096)


def test_the_baker_imports_no_gl_sdl_or_pygame() -> None:
    code = ("import sys, guikit.bake, guikit.bake.cli, guikit.meshio; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in "
            "('sdl2', 'OpenGL', 'pygame')))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


def test_warnings_are_plain_lines(tmp_path: Path) -> None:
    mesh = tmp_path / "flat.obj"
    mesh.write_text("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n")
    result = run(mesh, "--no-cache", "--out", tmp_path / "ao.npy", cache=tmp_path / "cache")
    assert result.returncode == 0
    assert result.stderr == ("guikit.bake: warning: 1 zero-area triangle(s) skipped: they cast "
                             "no rays and occlude nothing\n")
