"""Write docs/images/bake_floor_aomap.png and bake_scene_atlas.png: baked AO maps of the demo.

The floor's own 1024 x 1024 map (64 rays per texel, rays 0.5 long, every other
object as occluder; its UV square cropped to the floor), and the whole
scene's atlas as `guikit.scene.aomap` bakes it for the game. Each image is the
map as a PNG shows it (v = 1 on top), so the floor's +z side is up.

Usage: python bench/bake_figures.py [--out docs/images]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from guikit.bake import bake_texture_ao
from guikit.bake.texture import map_to_image
from guikit.imageio import save_png
from guikit.scene.aomap import bake_scene_aomap
from guikit.scene.geometry import merge
from guikit.scene.scene import demo_scene

RADIUS = 0.5


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("docs/images"))
    args = parser.parse_args()
    scene = demo_scene()
    floor = scene.objects[0].mesh
    rest = merge([o.mesh for o in scene.objects[1:]])[0]
    started = time.perf_counter()
    access = bake_texture_ao(floor.positions, floor.indices.astype(np.int64), floor.uvs,
                             size=1024, rays=64, max_distance=RADIUS,
                             occluders=(rest.positions, rest.indices.astype(np.int64)),
                             name="floor")
    print(f"floor map 1024 x 1024, 64 rays: {time.perf_counter() - started:.2f} s")
    used = floor.uvs.reshape(-1, 2).max(axis=0)
    width, height = (np.ceil(used * 1024)).astype(int)
    save_png(args.out / "bake_floor_aomap.png", map_to_image(access[:height, :width]))
    started = time.perf_counter()
    atlas = bake_scene_aomap(scene, RADIUS, cache_dir=None)
    print(f"scene atlas 1024 x 1024: {time.perf_counter() - started:.2f} s (or loaded)")
    save_png(args.out / "bake_scene_atlas.png", map_to_image(atlas))


if __name__ == "__main__":
    main()
