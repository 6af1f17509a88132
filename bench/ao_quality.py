"""Ray-traced reference AO for a capture, and each mode's error against it.

    python bench/ao_quality.py --capture DIR [--rays 256] [--images DIR]

DIR is what ``python -m demo.capture --mode all --out DIR`` wrote (the script
runs the capture itself when DIR has none). For every non-sky pixel the view
position is rebuilt from depth.npy and the camera, lifted 0.01 along the
normal, and `rays` rays as long as the capture's occlusion radius are cast over
the normal's hemisphere with Embree (embreex; guikit.bake.Octree when it is
not installed) against every triangle in scene.npz, once uniformly (the
seed's h/N) and once cosine-weighted; pixels below 0.95 are traced again with
1,024 rays. The references are cached in DIR as reference_WEIGHTING.npy.

The table gives, per mode, the mean absolute error and PSNR (of the MSE, peak
1) of its access against the reference of the weighting it estimates, before
("raw") and after ("final") the contrast power and blur, sky excluded; then,
for the final map, over the pixels whose reference is below 0.9 (where AO
shows) the MAE and the mean signed error, the MAE over the open rest, and the
mean access where the reference is below 0.5 (column bases, the knot's
crevices) beside the reference's. With --images, PNGs of every map and, for
a 1280x720 capture, reference / mode / difference grids of the column bases
and the knot.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REFERENCE_RAYS = 256
ORIGIN_LIFT = 0.01
"""Rays start this far along the normal (the issue's reference does the same)."""
REFINE_BELOW = 0.95
REFINE_RAYS = 1024
BATCH_PIXELS = 4096


def view_positions(depth: np.ndarray, projection: np.ndarray) -> np.ndarray:
    """View-space positions (H, W, 3) of each pixel centre at its view distance."""
    h, w = depth.shape
    x = (np.arange(w) + 0.5) / w * 2.0 - 1.0
    y = 1.0 - (np.arange(h) + 0.5) / h * 2.0  # row 0 is the top of the image
    xx, yy = np.meshgrid(x, y)
    ray = np.stack([xx / projection[0, 0], yy / projection[1, 1], -np.ones_like(xx)], axis=-1)
    return ray * depth[..., None]


def trace_reference(depth: np.ndarray, normals: np.ndarray, projection: np.ndarray,
                    triangles: np.ndarray, weighting: str, rays: int, radius: float, *,
                    lift: float = ORIGIN_LIFT, refine_below: float = REFINE_BELOW,
                    refine_rays: int = REFINE_RAYS, tracer: str = "auto",
                    seed: int = 7) -> np.ndarray:
    """Ray-traced access per pixel (H, W) float32 from view depth, normals and triangles.

    Each non-sky pixel's view position is rebuilt from `depth` (distance along
    the view axis, row 0 at the top) and `projection`, lifted `lift` along its
    normal, and `rays` rays as long as `radius` are cast over the hemisphere
    ("uniform" or "cosine"); pixels whose access comes out below
    `refine_below` are traced again with `refine_rays` rays (where AO shows,
    its noise is then about 0.01). NaN for sky.

    tracer: "embree" (embreex, one thread), "octree" (guikit.bake.Octree) or
    "auto" (embree when embreex is installed).
    """
    from guikit.bake import hemisphere_directions

    occluded = _tracer(triangles.astype(np.float32).reshape(-1, 3, 3), tracer)
    finite = np.isfinite(depth)
    positions = view_positions(np.where(finite, depth, 0.0), projection)[finite]
    n = normals[finite].astype(np.float64)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    origins = positions + lift * n
    rng = np.random.default_rng(seed)

    def trace(pixels: np.ndarray, count: int) -> np.ndarray:
        out = np.empty(len(pixels), np.float32)
        for start in range(0, len(pixels), BATCH_PIXELS):
            batch = pixels[start:start + BATCH_PIXELS]
            dirs = hemisphere_directions(n[batch], count, rng, weighting).reshape(-1, 3)
            hit = occluded(np.repeat(origins[batch], count, axis=0), dirs, radius)
            out[start:start + len(batch)] = 1.0 - hit.reshape(-1, count).mean(axis=1)
        return out

    access = trace(np.arange(len(origins)), rays)
    if refine_rays > rays:
        again = np.nonzero(access < refine_below)[0]
        access[again] = trace(again, refine_rays)
    out = np.full(depth.shape, np.nan, np.float32)
    out[finite] = access
    return out


def _tracer(triangles: np.ndarray, tracer: str):
    """A function (origins, directions, length) -> bool hit per ray."""
    if tracer == "auto":
        tracer = "embree" if importlib.util.find_spec("embreex") else "octree"
    if tracer == "embree":
        from embreex import rtcore_scene
        from embreex.mesh_construction import TriangleMesh

        scene = rtcore_scene.EmbreeScene()
        TriangleMesh(scene, triangles)

        def embree(origins, directions, length):
            tfar = np.full(len(origins), length, np.float32)
            return scene.run(origins.astype(np.float32), directions.astype(np.float32),
                             dists=tfar, query="OCCLUDED") == 0
        return embree
    if tracer == "octree":
        from guikit.bake import Octree

        octree = Octree(triangles.reshape(-1, 3).astype(np.float64),
                        np.arange(len(triangles) * 3).reshape(-1, 3))
        return lambda origins, directions, length: octree.intersects(origins, directions, length)
    raise ValueError(f"tracer must be auto, embree or octree, got {tracer!r}")


def reference_access(capture: Path, weighting: str, rays: int, radius: float,
                     seed: int = 7, **options) -> np.ndarray:
    """`trace_reference` for a capture folder (depth.npy, normal.npy, camera.json, scene.npz)."""
    camera = json.loads((capture / "camera.json").read_text(encoding="utf-8"))
    return trace_reference(np.load(capture / "depth.npy"), np.load(capture / "normal.npy"),
                           np.asarray(camera["projection"], np.float64),
                           np.load(capture / "scene.npz")["triangles"], weighting, rays,
                           radius, seed=seed, **options)


def cached_reference(capture: Path, weighting: str, rays: int, radius: float) -> np.ndarray:
    """`reference_access`, stored as DIR/reference_WEIGHTING.npy (with its settings)."""
    path = capture / f"reference_{weighting}.npy"
    meta_path = capture / f"reference_{weighting}.json"
    meta = {"rays": rays, "radius": radius, "lift": ORIGIN_LIFT, "refine": [REFINE_BELOW,
            REFINE_RAYS], "depth_mtime": (capture / "depth.npy").stat().st_mtime}
    if path.exists() and meta_path.exists() and \
            json.loads(meta_path.read_text(encoding="utf-8")) == meta:
        return np.load(path)
    started = time.perf_counter()
    ref = reference_access(capture, weighting, rays, radius)
    print(f"  reference {weighting}: {rays} rays/pixel in {time.perf_counter() - started:.1f} s")
    np.save(path, ref)
    meta_path.write_text(json.dumps(meta), encoding="utf-8")
    return ref


OCCLUDED_BELOW = 0.9
"""Pixels whose reference access is below this make the "occluded" columns: most of
the frame is open ground, where every mode (even "off") is nearly right."""
DEEP_BELOW = 0.5


def errors(access: np.ndarray, reference: np.ndarray) -> tuple[float, float, float]:
    """(mean absolute error, PSNR in dB, MAE where the reference < OCCLUDED_BELOW),
    over the pixels where the reference is not NaN (sky)."""
    mask = np.isfinite(reference)
    diff = access[mask].astype(np.float64) - reference[mask]
    mse = float(np.mean(diff * diff))
    psnr = math.inf if mse == 0.0 else 10.0 * math.log10(1.0 / mse)
    occluded = reference[mask] < OCCLUDED_BELOW
    mae_occluded = float(np.mean(np.abs(diff[occluded]))) if occluded.any() else 0.0
    return float(np.mean(np.abs(diff))), psnr, mae_occluded


def occluded_errors(access: np.ndarray, reference: np.ndarray) -> tuple[float, float, float]:
    """(MAE, mean signed error) over the pixels whose reference access is below
    OCCLUDED_BELOW, and the MAE over the open ones (reference >= OCCLUDED_BELOW).
    A positive signed error: too bright (occlusion under-estimated)."""
    mask = np.isfinite(reference)
    diff = access.astype(np.float64) - reference
    occluded = mask & (reference < OCCLUDED_BELOW)
    open_ = mask & (reference >= OCCLUDED_BELOW)
    return (float(np.abs(diff[occluded]).mean()), float(diff[occluded].mean()),
            float(np.abs(diff[open_]).mean()))


def quality_table(capture: Path, rays: int = REFERENCE_RAYS) -> list[dict[str, object]]:
    """One row per captured mode: weighting, raw and final MAE / PSNR, and the final
    map's occluded MAE, signed error, open MAE and mean access where the
    reference is below DEEP_BELOW."""
    info = json.loads((capture / "capture.json").read_text(encoding="utf-8"))
    modes = info.get("modes", {info["mode"]: info})
    radius = float(info["radius"])
    references = {w: cached_reference(capture, w, rays, radius) for w in ("uniform", "cosine")}
    rows = []
    for mode, settings in modes.items():
        ref = references[settings["weighting"]]
        raw_access = np.load(capture / f"access_{mode}.npy")
        final_access = np.load(capture / f"access_{mode}_final.npy")
        raw, final = errors(raw_access, ref), errors(final_access, ref)
        mae, bias, open_mae = occluded_errors(final_access, ref)
        _, raw_bias, _ = occluded_errors(raw_access, ref)
        deep = np.isfinite(ref) & (ref < DEEP_BELOW)
        rows.append({"mode": mode, "weighting": settings["weighting"], "mae_raw": raw[0],
                     "psnr_raw": raw[1], "mae_occluded_raw": raw[2], "bias_raw": raw_bias,
                     "mae_final": final[0], "psnr_final": final[1],
                     "mae_occluded_final": mae, "bias_final": bias, "mae_open_final": open_mae,
                     "deep_final": float(final_access[deep].mean()) if deep.any() else math.nan,
                     "deep_reference": float(ref[deep].mean()) if deep.any() else math.nan})
    return rows


REGIONS = {"columns": (slice(380, 560), slice(80, 720)), "knot": (slice(340, 500),
                                                                 slice(540, 740))}
"""Crops of the 1280x720 starting view (rows, columns): the left row of column
bases, and the knot on its box."""


def _grey(a: np.ndarray) -> np.ndarray:
    g = (np.clip(np.nan_to_num(a, nan=1.0), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
    return np.dstack([g, g, g, np.full_like(g, 255)])


def _difference(d: np.ndarray) -> np.ndarray:
    """Signed error as colour: red where too bright, blue where too dark, white 0;
    full colour at an error of 0.25."""
    d = np.nan_to_num(d)
    r = np.clip(1.0 - np.maximum(-d, 0.0) * 4.0, 0.0, 1.0)
    b = np.clip(1.0 - np.maximum(d, 0.0) * 4.0, 0.0, 1.0)
    rgb = np.dstack([r, np.minimum(r, b), b, np.ones_like(r)])
    return (rgb * 255.0 + 0.5).astype(np.uint8)


def save_figures(capture: Path, images: Path, prefix: str = "ao") -> list[Path]:
    """Full-frame access maps beside the references, and for each region of
    REGIONS (when the capture is 1280x720) a grid: the reference, then each
    mode's final map and its difference to the reference of its weighting."""
    from guikit.imageio import save_png

    images.mkdir(parents=True, exist_ok=True)
    written = []
    refs = {w: np.load(capture / f"reference_{w}.npy") for w in ("uniform", "cosine")}
    for weighting, ref in refs.items():
        written.append(images / f"{prefix}_reference_{weighting}.png")
        save_png(written[-1], _grey(ref))
    info = json.loads((capture / "capture.json").read_text(encoding="utf-8"))
    modes = info.get("modes", {info["mode"]: info})
    finals = {}
    for mode, settings in modes.items():
        finals[mode] = (np.load(capture / f"access_{mode}_final.npy"), settings["weighting"])
        written.append(images / f"{prefix}_{mode}_final.png")
        save_png(written[-1], _grey(finals[mode][0]))
    if refs["cosine"].shape != (720, 1280):
        return written
    for name, crop in REGIONS.items():
        rows = [np.concatenate([_grey(refs["cosine"][crop]), _grey(refs["uniform"][crop])], 1)]
        for access, weighting in finals.values():
            rows.append(np.concatenate([_grey(access[crop]),
                                        _difference((access - refs[weighting])[crop])], 1))
        written.append(images / f"{prefix}_compare_{name}.png")
        save_png(written[-1], np.concatenate(rows, 0))
    return written


OLD_GTAO = {"gtao_steps": 6, "gtao_step_power": 2.0, "gtao_blur_sigma": 2.5,
            "gtao_thickness": 0.0}
"""gtao as it was before the contact-shadow work (XeGTAO's t^2 spacing, 6 steps,
no thickness, Luna's wide blur): the "before" of the gtao figures."""


def render_gtao_before(capture: Path) -> Path:
    """Render the capture's view (the demo scene from the starting camera) with
    OLD_GTAO and save its final access as access_gtao_before_final.npy.
    Opens its own offscreen window."""
    import dataclasses

    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from guikit.backends.sdl import SDLWindow
    from guikit.scene.camera import FlyCamera
    from guikit.scene.params import AOParams
    from guikit.scene.renderer import SceneRenderer
    from guikit.scene.scene import demo_scene

    height, width = np.load(capture / "depth.npy").shape
    window = SDLWindow("ao quality", (width, height), headless=True, vsync=False)
    try:
        params = dataclasses.replace(AOParams(), **OLD_GTAO)
        with SceneRenderer(demo_scene(), width, height, params) as renderer:
            renderer.set_mode("gtao")
            renderer.render(FlyCamera(), 0.0)
            path = capture / "access_gtao_before_final.npy"
            np.save(path, renderer.read_access())
    finally:
        window.close()
    return path


def save_gtao_figures(capture: Path, images: Path, prefix: str = "ao") -> list[Path]:
    """Per region: the cosine reference, gtao before, gtao now (top), and the
    differences of before and now (bottom, red: too bright, blue: too dark)."""
    from guikit.imageio import save_png

    ref = np.load(capture / "reference_cosine.npy")
    before = np.load(capture / "access_gtao_before_final.npy")
    now = np.load(capture / "access_gtao_final.npy")
    written = []
    for name, crop in REGIONS.items():
        white = np.full_like(_grey(ref[crop]), 255)
        top = np.concatenate([_grey(ref[crop]), _grey(before[crop]), _grey(now[crop])], 1)
        bottom = np.concatenate([white, _difference((before - ref)[crop]),
                                 _difference((now - ref)[crop])], 1)
        written.append(images / f"{prefix}_gtao_{name}.png")
        save_png(written[-1], np.concatenate([top, bottom], 0))
    return written


def print_table(rows: list[dict[str, object]]) -> None:
    print(f"{'':18s} {'--- raw (no power, no blur) ---':>31s}   {'--- final ---':>28s}"
          f"   {f'--- final, reference < {OCCLUDED_BELOW} / open / deep ---':>44s}")
    print(f"{'mode':8s} {'weighting':9s} {'MAE':>7s} {'PSNR':>8s} {'MAE occl':>9s}   "
          f"{'MAE':>7s} {'PSNR':>8s} {'MAE occl':>9s}   {'MAE occl':>8s} {'signed':>7s} "
          f"{'MAE open':>8s} {'deep':>5s} {'(ref)':>5s}")
    for row in rows:
        print(f"{row['mode']:8s} {row['weighting']:9s} {row['mae_raw']:7.4f} "
              f"{row['psnr_raw']:6.2f}dB {row['mae_occluded_raw']:9.4f}   "
              f"{row['mae_final']:7.4f} {row['psnr_final']:6.2f}dB "
              f"{row['mae_occluded_final']:9.4f}   {row['mae_occluded_final']:8.4f} "
              f"{row['bias_final']:+7.4f} {row['mae_open_final']:8.4f} "
              f"{row['deep_final']:5.2f} {row['deep_reference']:5.2f}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--capture", type=Path, required=True, metavar="DIR")
    parser.add_argument("--rays", type=int, default=REFERENCE_RAYS)
    parser.add_argument("--size", default="1280x720", help="capture size when capturing")
    parser.add_argument("--images", type=Path, metavar="DIR",
                        help="also save the access maps, references and region grids here")
    parser.add_argument("--prefix", default="ao", help="file name prefix of the images")
    parser.add_argument("--gtao-before", action="store_true",
                        help="also score gtao with its old settings (OLD_GTAO), rendered "
                             "here, and with --images save before / now figures")
    args = parser.parse_args(argv)
    if args.rays < 256:
        print(f"note: {args.rays} rays/pixel is below the 256 the design asks for")
    if not (args.capture / "capture.json").exists():
        subprocess.run([sys.executable, "-m", "demo.capture", "--mode", "all", "--size",
                        args.size, "--out", str(args.capture)], check=True,
                       env={**os.environ, "SDL_VIDEODRIVER": "offscreen"})
    rows = quality_table(args.capture, args.rays)
    print_table(rows)
    reference = np.load(args.capture / "reference_cosine.npy")
    print(f"({np.isfinite(reference).sum()} non-sky pixels; "
          f"{(reference < OCCLUDED_BELOW).sum()} with cosine reference access < "
          f"{OCCLUDED_BELOW}, {(reference < DEEP_BELOW).sum()} below {DEEP_BELOW}; "
          f"'signed' > 0: too bright)")
    if args.gtao_before:
        before = np.load(render_gtao_before(args.capture))
        mae, bias, open_mae = occluded_errors(before, reference)
        print(f"gtao with OLD_GTAO: MAE occl {mae:.4f}, signed {bias:+.4f}, MAE open "
              f"{open_mae:.4f}, deep {before[reference < DEEP_BELOW].mean():.2f}")
    if args.images:
        written = save_figures(args.capture, args.images, args.prefix)
        if args.gtao_before and reference.shape == (720, 1280):
            written += save_gtao_figures(args.capture, args.images, args.prefix)
        for path in written:
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
