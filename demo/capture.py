"""`python -m demo.capture`: render the starting view offscreen and save what AO needs checking.

    python -m demo.capture --size 640x360 --out DIR [--mode MODE]

MODE is one of ssao, crytek, gtao, baked, off, or "all" (default: ssao).
Writes into DIR (arrays have row 0 at the top of the image):

- view.png: the lit frame (of the first mode); view_MODE.png for each mode.
- depth.npy: float32 (H, W), view-space distance along the view axis, +inf for sky.
- normal.npy: float32 (H, W, 3), view-space unit normals.
- access_MODE.npy: float32 (H, W), ambient access before the contrast power and
  the blur; access_MODE_final.npy after them (what the lighting applies).
- camera.json: "view" and "projection", 4x4 nested lists, row-major, OpenGL
  conventions (the camera looks down -z, clip z in [-1, 1]).
- scene.npz: "triangles", float32 (T, 3, 3), every triangle in the same view space.
- capture.json: "mode", "radius", "weighting" ("uniform" or "cosine": which AO
  the mode estimates) and the mode's other parameters; with several modes also
  "modes", the same for each.

With --hud it also saves hud.png: the game's view of the first mode as the Game
state draws it, with the HUD, the tuning panel and the ambient map in the corner;
and debug_ambient.png, debug_normals.png, debug_depth.png: the debug views.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import sys
from pathlib import Path

import numpy as np

from guikit.scene.params import MODES, WEIGHTING, AOParams

_MODE_KEYS = {
    "ssao": ("radius", "fade_start", "fade_end", "epsilon", "power", "sample_count",
             "blur_count", "resolution_scale", "far_fade_start", "far_fade_end"),
    "crytek": ("radius", "epsilon", "power", "sample_count", "blur_count", "resolution_scale",
               "far_fade_start", "far_fade_end"),
    "gtao": ("radius", "gtao_slices", "gtao_steps", "gtao_falloff", "gtao_power", "gtao_blur_count",
             "resolution_scale", "far_fade_start", "far_fade_end"),
    "baked": ("radius", "bake_rays"),
    "aomap": ("radius", "aomap_size", "aomap_rays"),
    "off": ("radius",),
}


def parse_size(text: str) -> tuple[int, int]:
    """Parse "WIDTHxHEIGHT" for argparse."""
    width, sep, height = text.lower().partition("x")
    if not sep or not width.isdigit() or not height.isdigit() or int(width) < 1 or int(height) < 1:
        raise argparse.ArgumentTypeError(f"size must look like 640x360, got {text!r}")
    return int(width), int(height)


def mode_settings(mode: str, params: AOParams) -> dict[str, object]:
    """The capture.json entry for one mode: its weighting and parameters."""
    from guikit.scene.aomap import ATLAS_RAYS, ATLAS_SIZE
    from guikit.scene.baked import BAKE_RAYS

    values = {**params.as_dict(), "bake_rays": BAKE_RAYS, "aomap_size": ATLAS_SIZE,
              "aomap_rays": ATLAS_RAYS}
    settings: dict[str, object] = {"mode": mode, "weighting": WEIGHTING[mode]}
    settings.update({key: values[key] for key in _MODE_KEYS[mode]})
    return settings


def _save_json(path: Path, data: object) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2), encoding="utf-8")
    os.replace(tmp, path)


def _save_npy(path: Path, array: np.ndarray) -> None:
    tmp = path.with_name(path.name + ".tmp.npy")
    np.save(tmp, array)
    os.replace(tmp, path)


def _save_npz(path: Path, **arrays: np.ndarray) -> None:
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(tmp, **arrays)
    os.replace(tmp, path)


def run_capture(out: Path, size: tuple[int, int], modes: list[str],
                params: AOParams | None = None, scene=None,
                bake_cache: str | os.PathLike[str] | None = None) -> dict[str, object]:
    """Render each mode from the starting camera and write the files (needs a current GL context).

    Args:
        out: output folder (created).
        size: (width, height) of the frame.
        modes: the modes to capture, first one gives view.png and capture.json's top level.
        params: AO settings (defaults: the game's).
        scene: the scene (default: the demo scene).
        bake_cache: cache folder for mode "baked".

    Returns:
        What capture.json holds.

    Raises:
        ValueError: naming an unknown mode.
    """
    from guikit.imageio import save_png
    from guikit.scene.camera import FlyCamera
    from guikit.scene.renderer import SceneRenderer
    from guikit.scene.scene import demo_scene

    for mode in modes:
        if mode not in MODES:
            raise ValueError(f"unknown mode {mode!r}; choose from {', '.join(MODES)} or all")
    params = params or AOParams()
    scene = scene or demo_scene()
    out.mkdir(parents=True, exist_ok=True)
    camera = FlyCamera()
    width, height = size
    baked = None
    if "baked" in modes:
        from guikit.scene.baked import bake_scene_access

        baked = bake_scene_access(scene, params.radius, cache_dir=bake_cache)
    with SceneRenderer(scene, width, height, params, baked_access=baked) as renderer:
        if "aomap" in modes:
            from guikit.scene.aomap import bake_scene_aomap, scene_atlas

            renderer.set_aomap(bake_scene_aomap(scene, params.radius, cache_dir=bake_cache),
                               scene_atlas(scene)[0])
        for index, mode in enumerate(modes):
            renderer.set_mode(mode)
            raw = dataclasses.replace(params, power=1.0, gtao_power=1.0, blur_count=0,
                                      gtao_blur_count=0)
            renderer.params = raw
            renderer.render(camera, 0.0)
            _save_npy(out / f"access_{mode}.npy", renderer.read_access())
            renderer.params = params
            renderer.render(camera, 0.0)
            _save_npy(out / f"access_{mode}_final.npy", renderer.read_access())
            colour = renderer.read_colour()
            save_png(out / f"view_{mode}.png", colour)
            if index == 0:
                save_png(out / "view.png", colour)
                _save_npy(out / "depth.npy", renderer.read_view_depth())
                _save_npy(out / "normal.npy", renderer.read_normals())
                view = renderer.view.astype(np.float64)
                _save_json(out / "camera.json", {"view": view.tolist(),
                                                 "projection": renderer.proj.tolist()})
                _save_npz(out / "scene.npz", triangles=scene.triangles(view))
    info = mode_settings(modes[0], params)
    if len(modes) > 1:
        info["modes"] = {mode: mode_settings(mode, params) for mode in modes}
    _save_json(out / "capture.json", info)
    return info


def capture_hud(path: Path, size: tuple[int, int], mode: str) -> None:
    """Save the Game state's view (scene, HUD, tuning panel, ambient-map corner) as PNG.

    Needs a current GL context whose default framebuffer is `size`.
    """
    from guikit.gl import Framebuffer, read_pixels
    from guikit.imageio import save_png
    from guikit.render.gl import GLRenderer

    from ._layout import states_module
    from .game.actions import Action
    from .game.game_scene import GameScene

    make_camera = states_module("game").make_camera

    scene = GameScene()
    scene.set_mode(mode)
    scene.handle_action(Action.TOGGLE_PANEL)
    scene.handle_action(Action.DEBUG_VIEW)  # the ambient map in the corner
    camera = make_camera()
    width, height = size
    with GLRenderer() as ui:
        for frame in range(10):  # frames past the first (shader compiles), lights turning
            if frame == 1:
                scene.wait_for_bake()  # modes "baked", "aomap" show their bake, not the stand-in
            scene.update(1.0 / 30.0)
            Framebuffer.use_default(width, height)
            ui.begin_frame(width, height)
            scene.draw(width, height, camera)
            scene.draw_hud(ui)
            scene._hud_age = float("inf")  # re-lay the text with the latest timings
            ui.end_frame()
        save_png(path, read_pixels(0, 0, width, height))
    # The debug views, full screen, beside it.
    renderer = scene._gl
    for view in ("ambient", "normals", "depth"):
        renderer.debug_view, renderer.debug_corner = view, False
        renderer.render(camera, scene.light_angle, None, size)
        save_png(path.with_name(f"debug_{view}.png"), read_pixels(0, 0, width, height))
    scene.release()


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m demo.capture", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=parse_size, default=(640, 360), metavar="WxH",
                        help="frame size (default 640x360)")
    parser.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder")
    parser.add_argument("--mode", default="ssao", choices=[*MODES, "all"],
                        help="AO mode to capture, or all (default ssao)")
    parser.add_argument("--hud", action="store_true",
                        help="also save hud.png, the game's view with its HUD")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from guikit.backends.sdl import SDLWindow
    from guikit.scene.baked import available_modes, baked_mode_missing

    if args.mode == "baked" and baked_mode_missing():
        print(baked_mode_missing(), file=sys.stderr)
        return 1
    modes = list(available_modes()) if args.mode == "all" else [args.mode]
    window = SDLWindow("guikit capture", args.size, headless=True, vsync=False)
    try:
        run_capture(args.out, args.size, modes)
        if args.hud:
            capture_hud(args.out / "hud.png", args.size, modes[0])
    finally:
        window.close()
    print(f"captured {', '.join(modes)} at {args.size[0]}x{args.size[1]} into {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
