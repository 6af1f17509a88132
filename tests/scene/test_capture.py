"""`python -m demo.capture` output: files, dtypes, shapes, ranges, conventions; the reference."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from demo.capture import build_parser, parse_size, run_capture
from guikit.scene.geometry import box, grid, scaling, translation
from guikit.scene.scene import TILE, Scene, SceneObject

ROOT = Path(__file__).resolve().parents[2]
W, H = 96, 54


def load_bench(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "bench" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def scene() -> Scene:
    # A floor and a wall straight ahead of the starting camera, sky above.
    wall = box().transformed(translation(0, 1.5, -5) @ scaling(6, 3, 0.4))
    return Scene([SceneObject("floor", grid(20, 30, 60, 40), TILE),
                  SceneObject("wall", wall, TILE)])


@pytest.fixture
def capture(gl_context, tmp_path, scene) -> Path:
    out = tmp_path / "cap"
    run_capture(out, (W, H), ["ssao", "gtao", "off"], scene=scene)
    return out


def test_capture_writes_every_file_with_its_shape_and_range(capture, scene):
    names = {p.name for p in capture.iterdir()}
    expected = {"view.png", "depth.npy", "normal.npy", "camera.json", "scene.npz",
                "capture.json"}
    for mode in ("ssao", "gtao", "off"):
        expected |= {f"access_{mode}.npy", f"access_{mode}_final.npy", f"view_{mode}.png"}
    assert expected <= names
    depth = np.load(capture / "depth.npy")
    normal = np.load(capture / "normal.npy")
    assert depth.dtype == np.float32 and depth.shape == (H, W)
    assert normal.dtype == np.float32 and normal.shape == (H, W, 3)
    sky = np.isinf(depth)
    assert sky[0].all() and not sky[-1].any()  # row 0 is the top of the image: sky
    assert np.all(depth[~sky] > 1.0) and np.all(depth[~sky] < 40.0)
    assert np.allclose(np.linalg.norm(normal[~sky], axis=1), 1.0, atol=2e-3)
    for mode in ("ssao", "gtao", "off"):
        for suffix in ("", "_final"):
            access = np.load(capture / f"access_{mode}{suffix}.npy")
            assert access.dtype == np.float32 and access.shape == (H, W)
            assert access.min() >= 0.0 and access.max() <= 1.0
    assert np.all(np.load(capture / "access_off_final.npy") == 1.0)
    assert np.load(capture / "access_ssao_final.npy").min() < 0.95  # the floor-wall corner


def test_camera_json_and_scene_triangles_share_the_view_space(capture, scene):
    camera = json.loads((capture / "camera.json").read_text())
    view, projection = np.array(camera["view"]), np.array(camera["projection"])
    assert view.shape == (4, 4) and projection.shape == (4, 4)
    assert projection[3, 2] == -1.0  # OpenGL: w = -z, the camera looks down -z
    assert np.allclose(view @ [0, 2, -15, 1], [0, 0, 0, 1], atol=1e-5)  # the starting camera
    triangles = np.load(capture / "scene.npz")["triangles"]
    assert triangles.dtype == np.float32 and triangles.shape == (scene.triangle_count, 3, 3)
    world = scene.triangles()
    assert np.allclose(triangles, world @ view[:3, :3].T + view[:3, 3], atol=1e-4)
    # The centre pixel sees the wall's front face (z = -5.2): 9.8 units ahead.
    depth = np.load(capture / "depth.npy")
    assert depth[H // 2, W // 2] == pytest.approx(9.8, rel=2e-3)
    normal = np.load(capture / "normal.npy")
    assert np.allclose(normal[H // 2, W // 2], (0, 0, 1), atol=1e-3)  # facing the camera


def test_capture_json_names_mode_radius_weighting_and_parameters(capture):
    info = json.loads((capture / "capture.json").read_text())
    assert info["mode"] == "ssao" and info["radius"] == 0.5 and info["weighting"] == "cosine"
    assert {"fade_start", "fade_end", "epsilon", "power", "sample_count"} <= set(info)
    assert info["modes"]["gtao"]["weighting"] == "cosine"
    assert info["modes"]["off"]["weighting"] == "uniform"


def test_the_reference_sees_the_corner_and_scores_the_modes(capture):
    quality = load_bench("ao_quality")
    ref = quality.reference_access(capture, "cosine", rays=64, radius=0.5)
    depth = np.load(capture / "depth.npy")
    assert np.array_equal(np.isnan(ref), np.isinf(depth))
    floor_rows = ref[-8:]  # near the camera, far from the wall: open
    assert floor_rows.mean() > 0.97
    assert np.nanmin(ref) < 0.8  # where the floor meets the wall
    mae, psnr, _ = quality.errors(np.load(capture / "access_off_final.npy"), ref)
    assert mae == pytest.approx(np.nanmean(1.0 - ref), rel=1e-5) and psnr > 10


def test_command_line_rejects_bad_sizes_and_modes():
    assert parse_size("640x360") == (640, 360)
    with pytest.raises(Exception, match="640x360"):
        parse_size("640by360")
    with pytest.raises(SystemExit):
        build_parser().parse_args(["--out", "x", "--mode", "rtx"])
    args = build_parser().parse_args(["--out", "x", "--mode", "all", "--size", "320x180"])
    assert args.mode == "all" and args.size == (320, 180)
