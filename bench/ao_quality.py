"""Ray-traced reference AO for a capture, and each mode's error against it.

    python bench/ao_quality.py --capture DIR [--rays 256] [--images DIR]

DIR is what ``python -m demo.capture --mode all --out DIR`` wrote (the script
runs the capture itself when DIR has none). For every non-sky pixel the view
position is rebuilt from depth.npy and the camera, lifted 1e-3 along the
normal, and `rays` rays as long as the capture's occlusion radius are cast over
the normal's hemisphere through the octree baker (guikit.bake.Octree) against
every triangle in scene.npz: once uniformly (the seed's h/N) and once
cosine-weighted. The references are cached in DIR as reference_WEIGHTING.npy.

The table gives, per mode, the mean absolute error and PSNR (of the MSE, peak
1) of its access against the reference of the weighting it estimates, before
("raw") and after ("final") the contrast power and blur, sky excluded.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REFERENCE_RAYS = 256
ORIGIN_LIFT = 1e-3
BATCH_PIXELS = 4096


def view_positions(depth: np.ndarray, projection: np.ndarray) -> np.ndarray:
    """View-space positions (H, W, 3) of each pixel centre at its view distance."""
    h, w = depth.shape
    x = (np.arange(w) + 0.5) / w * 2.0 - 1.0
    y = 1.0 - (np.arange(h) + 0.5) / h * 2.0  # row 0 is the top of the image
    xx, yy = np.meshgrid(x, y)
    ray = np.stack([xx / projection[0, 0], yy / projection[1, 1], -np.ones_like(xx)], axis=-1)
    return ray * depth[..., None]


def reference_access(capture: Path, weighting: str, rays: int, radius: float,
                     seed: int = 7) -> np.ndarray:
    """Ray-traced access per pixel (H, W) float32; NaN for sky."""
    from guikit.bake import Octree, hemisphere_directions

    depth = np.load(capture / "depth.npy")
    normals = np.load(capture / "normal.npy").astype(np.float64)
    camera = json.loads((capture / "camera.json").read_text(encoding="utf-8"))
    projection = np.asarray(camera["projection"], np.float64)
    triangles = np.load(capture / "scene.npz")["triangles"].astype(np.float64)
    octree = Octree(triangles.reshape(-1, 3), np.arange(len(triangles) * 3).reshape(-1, 3))
    finite = np.isfinite(depth)
    positions = view_positions(np.where(finite, depth, 0.0), projection)[finite]
    n = normals[finite]
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    origins = positions + ORIGIN_LIFT * n
    rng = np.random.default_rng(seed)
    access = np.empty(len(origins), np.float32)
    for start in range(0, len(origins), BATCH_PIXELS):
        stop = min(start + BATCH_PIXELS, len(origins))
        dirs = hemisphere_directions(n[start:stop], rays, rng, weighting)
        o = np.repeat(origins[start:stop], rays, axis=0)
        hit = octree.intersects(o, dirs.reshape(-1, 3), radius)
        access[start:stop] = 1.0 - hit.reshape(-1, rays).mean(axis=1)
    out = np.full(depth.shape, np.nan, np.float32)
    out[finite] = access
    return out


def cached_reference(capture: Path, weighting: str, rays: int, radius: float) -> np.ndarray:
    """`reference_access`, stored as DIR/reference_WEIGHTING.npy (with its settings)."""
    path = capture / f"reference_{weighting}.npy"
    meta_path = capture / f"reference_{weighting}.json"
    meta = {"rays": rays, "radius": radius, "depth_mtime": (capture / "depth.npy").stat().st_mtime}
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
"""Pixels whose reference access is below this make the "occluded" column: most of
the frame is open ground, where every mode (even "off") is nearly right."""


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


def quality_table(capture: Path, rays: int = REFERENCE_RAYS) -> list[dict[str, object]]:
    """One row per captured mode: weighting, raw and final MAE / PSNR."""
    info = json.loads((capture / "capture.json").read_text(encoding="utf-8"))
    modes = info.get("modes", {info["mode"]: info})
    radius = float(info["radius"])
    references = {w: cached_reference(capture, w, rays, radius) for w in ("uniform", "cosine")}
    rows = []
    for mode, settings in modes.items():
        ref = references[settings["weighting"]]
        raw = errors(np.load(capture / f"access_{mode}.npy"), ref)
        final = errors(np.load(capture / f"access_{mode}_final.npy"), ref)
        rows.append({"mode": mode, "weighting": settings["weighting"], "mae_raw": raw[0],
                     "psnr_raw": raw[1], "mae_occluded_raw": raw[2], "mae_final": final[0],
                     "psnr_final": final[1], "mae_occluded_final": final[2]})
    return rows


def save_figures(capture: Path, images: Path) -> None:
    """Access maps of every mode (final) beside the references, as PNGs."""
    from guikit.imageio import save_png

    images.mkdir(parents=True, exist_ok=True)

    def grey(a: np.ndarray) -> np.ndarray:
        g = (np.clip(np.nan_to_num(a, nan=1.0), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
        return np.dstack([g, g, g, np.full_like(g, 255)])

    for weighting in ("uniform", "cosine"):
        save_png(images / f"ao_reference_{weighting}.png",
                 grey(np.load(capture / f"reference_{weighting}.npy")))
    info = json.loads((capture / "capture.json").read_text(encoding="utf-8"))
    for mode in info.get("modes", {info["mode"]: info}):
        for suffix in ("", "_final"):
            save_png(images / f"ao_{mode}{suffix}.png",
                     grey(np.load(capture / f"access_{mode}{suffix}.npy")))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--capture", type=Path, required=True, metavar="DIR")
    parser.add_argument("--rays", type=int, default=REFERENCE_RAYS)
    parser.add_argument("--size", default="640x360", help="capture size when capturing")
    parser.add_argument("--images", type=Path, metavar="DIR",
                        help="also save the access maps and references as PNGs here")
    args = parser.parse_args(argv)
    if args.rays < 256:
        print(f"note: {args.rays} rays/pixel is below the 256 the design asks for")
    if not (args.capture / "capture.json").exists():
        subprocess.run([sys.executable, "-m", "demo.capture", "--mode", "all", "--size",
                        args.size, "--out", str(args.capture)], check=True,
                       env={**os.environ, "SDL_VIDEODRIVER": "offscreen"})
    rows = quality_table(args.capture, args.rays)
    print(f"{'':18s} {'--- raw (no power, no blur) ---':>31s}   {'--- final ---':>28s}")
    print(f"{'mode':8s} {'weighting':9s} {'MAE':>7s} {'PSNR':>8s} {'MAE occl':>9s}   "
          f"{'MAE':>7s} {'PSNR':>8s} {'MAE occl':>9s}")
    for row in rows:
        print(f"{row['mode']:8s} {row['weighting']:9s} {row['mae_raw']:7.4f} "
              f"{row['psnr_raw']:6.2f}dB {row['mae_occluded_raw']:9.4f}   "
              f"{row['mae_final']:7.4f} {row['psnr_final']:6.2f}dB "
              f"{row['mae_occluded_final']:9.4f}")
    total = np.isfinite(np.load(args.capture / "reference_cosine.npy")).sum()
    occluded = (np.load(args.capture / "reference_cosine.npy") < OCCLUDED_BELOW).sum()
    print(f"({total} non-sky pixels; {occluded} with cosine reference access < {OCCLUDED_BELOW})")
    if args.images:
        save_figures(args.capture, args.images)
    return 0


if __name__ == "__main__":
    sys.exit(main())
