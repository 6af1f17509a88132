"""Frame time of the SSAO scene per AO mode, and the AO passes against their fetch bound.

    python bench/ssao_frame.py [--size 1280x720] [--rounds 8] [--scale 1.0] [--auto-fps 30]

Offscreen (SDL's offscreen driver; Mesa llvmpipe on a machine without a GPU).
For every mode it prints frames per second (frames drawn back to back, one
glFinish per frame) and the milliseconds of each pass (separate frames with
glFinish around each pass: GL timer queries on llvmpipe were not trustworthy).
The modes are measured in interleaved rounds, so that other load on a shared
machine falls on all of them alike.

The fetch bound: a plain fetch-loop shader, drawn over the AO map's size with
the same texture formats and access patterns the AO passes use, gives a fetch
rate per format in the same run. A pass's bound is the number of fetches it
makes divided by those rates (the AO and blur passes skip sky texels, so their
fetches are counted over the texels the sky mask leaves, read back from it);
the ratio pass time / bound (taken within each round, then the median) is
printed for the "ssao" pass and for the blur (edge test + all blur passes).
Medians throughout.

--scale runs the fixed-scale figures at a render scale (default 1: the 3D
passes at the full size). Then, unless --auto-fps 0, every mode runs with
`guikit.scene.autoscale.AutoScale` holding that frame rate from scale 1: the
scale it settled at, after how many seconds of frames, and the frame rate
over the frames after it settled (median frame time), the lights turning.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
from dataclasses import dataclass

import numpy as np

LOOP_FETCHES = 16
FETCH_FORMATS = ("depth24", "rgba16f", "rgba8")


@dataclass
class ModeTiming:
    mode: str
    fps: float
    frame_ms: float
    pass_ms: dict[str, float]
    old_lighting_ms: float = math.nan
    lighting_ratio: float = math.nan
    frame_cpu_ms: float = math.nan
    lighting_cpu_ratio: float = math.nan


def parse_size(text: str) -> tuple[int, int]:
    width, _, height = text.lower().partition("x")
    return int(width), int(height)


class FetchLoops:
    """Plain fetch-loop programs and textures, one per format, made once per run."""

    def __init__(self, ao_size: tuple[int, int], full_size: tuple[int, int]) -> None:
        from guikit.gl import Framebuffer, FullscreenTriangle, ShaderProgram, Texture2D

        vertex = (_shader_dir() / "fullscreen.vert.glsl").read_text(encoding="utf-8")
        rng = np.random.default_rng(5)
        self.ao_size = ao_size
        self._out = Texture2D(*ao_size, "rgba8")
        self._fbo = Framebuffer(self._out)
        self._triangle = FullscreenTriangle()
        self._loops = {}
        for fmt in FETCH_FORMATS:
            scatter = fmt == "depth24"  # SSAO reads the full-size depth at scattered points
            size = full_size if scatter else ao_size
            offsets = (rng.integers(-16, 17, (LOOP_FETCHES, 2)) if scatter else
                       np.stack([np.arange(LOOP_FETCHES) - LOOP_FETCHES // 2,
                                 np.zeros(LOOP_FETCHES, int)], 1))
            program = ShaderProgram(vertex, loop_shader(fmt, offsets, scatter))
            program["u_tex"] = 0
            self._loops[fmt] = (program, Texture2D(*size, fmt, filter="nearest"))

    def rates(self) -> dict[str, float]:
        """Fetches per second of each loop, one timed draw each (after a warm-up draw)."""
        from OpenGL import GL

        aw, ah = self.ao_size
        rates = {}
        self._fbo.use()
        for fmt, (program, texture) in self._loops.items():
            texture.use(0)
            program.use()
            self._triangle.draw()
            GL.glFinish()
            started = time.perf_counter()
            self._triangle.draw()
            GL.glFinish()
            rates[fmt] = LOOP_FETCHES * aw * ah / (time.perf_counter() - started)
        return rates

    def release(self) -> None:
        from OpenGL import GL

        GL.glUseProgram(0)  # a deleted program left current would upset later snapshots
        for program, texture in self._loops.values():
            program.release()
            texture.release()
        self._triangle.release()
        self._fbo.release()
        self._out.release()


def measure(renderer, camera, modes: list[str], rounds: int, loops: FetchLoops):
    """Interleaved rounds: each mode's frames and passes, and the fetch loops, every round.

    The machine is shared: interleaving spreads other load evenly over the modes,
    and the pass / fetch-bound ratios are taken within a round.
    """
    from OpenGL import GL

    frames = {m: [] for m in modes}
    frame_cpu = {m: [] for m in modes}
    passes = {m: {} for m in modes}
    old_lighting: dict[str, list[float]] = {m: [] for m in modes}
    lighting_ratio: dict[str, list[float]] = {m: [] for m in modes}
    lighting_cpu_ratio: dict[str, list[float]] = {m: [] for m in modes}
    ratios: dict[str, list[float]] = {"ao": [], "blur": []}
    all_rates: dict[str, list[float]] = {}
    covered = 0
    for index in range(rounds):
        for mode in modes:
            renderer.set_mode(mode)
            renderer.profile = False
            renderer.render(camera, 0.0)
            GL.glFinish()
            for i in range(3):
                started, cpu_started = time.perf_counter(), time.process_time()
                renderer.render(camera, 0.01 * (index + i))
                GL.glFinish()
                frames[mode].append(time.perf_counter() - started)
                frame_cpu[mode].append(time.process_time() - cpu_started)
            renderer.profile = True
            renderer.render(camera, 0.0)
            for name, ms in renderer.pass_ms.items():
                passes[mode].setdefault(name, []).append(ms)
            new_cpu = renderer.pass_cpu_ms["lighting"]
            # The old lighting shader (forward, depth test EQUAL) on the same frame.
            renderer.lighting = "forward"
            renderer.render(camera, 0.0)
            renderer.lighting = "deferred"
            old_lighting[mode].append(renderer.pass_ms["lighting"])
            lighting_ratio[mode].append(passes[mode]["lighting"][-1] / old_lighting[mode][-1])
            lighting_cpu_ratio[mode].append(new_cpu / renderer.pass_cpu_ms["lighting"])
            if mode == "ssao":
                rates = loops.rates()
                covered = covered_texels(renderer)
                bounds = fetch_bounds(renderer.params, renderer.ao_size, rates, covered)
                for name in ratios:
                    ratios[name].append(renderer.pass_ms[name] / bounds[name])
                for fmt, rate in rates.items():
                    all_rates.setdefault(fmt, []).append(rate)
    timings = []
    for mode in modes:
        median = statistics.median(frames[mode])
        timings.append(ModeTiming(mode, 1.0 / median, 1000.0 * median,
                                  {k: statistics.median(v) for k, v in passes[mode].items()},
                                  statistics.median(old_lighting[mode]),
                                  statistics.median(lighting_ratio[mode]),
                                  1000.0 * statistics.median(frame_cpu[mode]),
                                  statistics.median(lighting_cpu_ratio[mode])))
    rates = {fmt: statistics.median(v) for fmt, v in all_rates.items()}
    medians = {k: statistics.median(v) for k, v in ratios.items() if v}
    return timings, rates, medians, covered


@dataclass
class AutoRun:
    mode: str
    scale: float
    settled_s: float
    fps: float
    changes: int


def measure_auto(renderer, camera, modes: list[str], target_fps: float,
                 hold_s: float = 3.0, limit_s: float = 20.0) -> list[AutoRun]:
    """Each mode from scale 1 under AutoScale until the scale has held for `hold_s`
    seconds of frames (or `limit_s` have passed); fps over the frames it held."""
    from OpenGL import GL

    from guikit.scene.autoscale import AutoScale

    runs = []
    for mode in modes:
        renderer.set_mode(mode)
        renderer.profile = False
        auto = AutoScale(target_fps=target_fps)
        renderer.render_scale = auto.scale
        renderer.render(camera, 0.0)  # compiles, allocates: not timed
        GL.glFinish()
        clock, changed_at, held = 0.0, 0.0, []
        angle = 0.0
        # Held: hold_s seconds and at least three of the controller's windows
        # without a change (on a slow frame a window alone is seconds long).
        while (clock - changed_at < hold_s or len(held) < 3 * auto.window) \
                and clock < limit_s:
            started = time.perf_counter()
            angle += 0.003
            renderer.render(camera, angle)
            GL.glFinish()
            seconds = time.perf_counter() - started
            clock += seconds
            before = auto.scale
            renderer.render_scale = auto.update(seconds, mode)
            if auto.scale != before:
                changed_at, held = clock, []
            else:
                held.append(seconds)
        fps = 1.0 / statistics.median(held) if held else math.nan
        runs.append(AutoRun(mode, auto.scale, changed_at, fps, auto.changes))
    renderer.render_scale = 1.0
    return runs


def loop_shader(fmt: str, offsets: np.ndarray, scatter: bool) -> str:
    """A fragment shader that only sums len(offsets) fetches, unrolled, constant offsets.

    scatter: sample with texture() at points around 2x the pixel, as SSAO reads the
    full-size depth from the half-size map; otherwise texelFetch around the pixel, as
    the blur and mask read their own-size maps.
    """
    sampler = "sampler2D"
    lines = []
    for dx, dy in offsets:
        if scatter:
            lines.append(f"acc += vec4(texture(u_tex, (vec2(2 * c + ivec2({dx}, {dy})) + 0.5)"
                         " * inv_size));")
        else:
            lines.append(f"acc += vec4(texelFetch(u_tex, clamp(c + ivec2({dx}, {dy}), "
                         "ivec2(0), last), 0));")
    body = "\n    ".join(lines)
    return f"""#version 330 core
uniform {sampler} u_tex;
out vec4 o;
void main() {{
    ivec2 c = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_tex, 0) - 1;
    vec2 inv_size = 1.0 / vec2(textureSize(u_tex, 0));
    vec4 acc = vec4(0.0);
    {body}
    o = acc;
}}
"""


def covered_texels(renderer) -> int:
    """AO-map texels the last frame's sky mask left to the AO and blur passes (not sky)."""
    return int(np.count_nonzero(renderer.sky_mask_texture.read()[..., 0] < 0.5))


def fetch_bounds(params, ao_size: tuple[int, int], rates: dict[str, float],
                 covered: int | None = None) -> dict[str, float]:
    """Milliseconds the ssao pass and the blur would take at the fetch-loop rates.

    Every AO-map texel: the sky mask's one depth fetch (depth24). Each texel not
    masked as sky (`covered`, default all): for ssao the normal (RGBA16F), p's
    depth and one depth per sample (depth24), the
    random vector (RGBA8). Blur: the edge test reads the centre's and 2 x 5 more
    guide texels and the AO texel, each blur pass 11 access texels (all RGBA8);
    with blur_count 0 a single copy pass reads 1.
    """
    pixels = ao_size[0] * ao_size[1]
    covered = pixels if covered is None else covered
    ssao = (pixels / rates["depth24"]
            + covered * (1 / rates["rgba16f"] + (1 + params.sample_count) / rates["depth24"]
                         + 1 / rates["rgba8"]))
    count = params.blur_iterations("ssao")
    fetches = 12 + 11 * 2 * count if count else 1
    blur = covered * fetches / rates["rgba8"]
    return {"ao": 1000.0 * ssao, "blur": 1000.0 * blur}


def _shader_dir():
    from pathlib import Path

    import guikit

    return Path(guikit.__file__).parent / "shaders"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=parse_size, default=(1280, 720))
    parser.add_argument("--rounds", type=int, default=8,
                        help="interleaved rounds (each: 3 frames + 1 profiled frame per mode)")
    parser.add_argument("--modes", default="ssao,crytek,gtao,baked,off")
    parser.add_argument("--scale", type=float, default=1.0,
                        help="render scale of the fixed-scale figures (0.25 .. 1)")
    parser.add_argument("--auto-fps", type=float, default=30.0,
                        help="frame rate AutoScale holds in the auto runs (0: no auto runs)")
    args = parser.parse_args(argv)
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from guikit.backends.sdl import SDLWindow
    from guikit.gl import gl_info
    from guikit.scene.baked import bake_scene_access
    from guikit.scene.camera import FlyCamera
    from guikit.scene.params import AOParams
    from guikit.scene.renderer import SceneRenderer
    from guikit.scene.scene import demo_scene

    width, height = args.size
    window = SDLWindow("ssao bench", args.size, headless=True, vsync=False)
    try:
        info = gl_info()
        scene = demo_scene()
        params = AOParams()
        baked = bake_scene_access(scene, params.radius)
        camera = FlyCamera()
        print(f"{info['renderer']} | {width}x{height} | {scene.triangle_count} triangles | "
              f"{os.cpu_count()} CPUs | {args.rounds} interleaved rounds | "
              f"render scale {args.scale:g}")
        modes = args.modes.split(",")
        with SceneRenderer(scene, width, height, params, baked_access=baked,
                           render_scale=args.scale) as renderer:
            loops = FetchLoops(renderer.ao_size, renderer.render_size)
            timings, rates, ratios, covered = measure(renderer, camera, modes,
                                                      args.rounds, loops)
            bounds = fetch_bounds(params, renderer.ao_size, rates, covered or None)
            ao_size = renderer.ao_size
            loops.release()
            auto_runs = (measure_auto(renderer, camera, modes, args.auto_fps)
                         if args.auto_fps > 0 else [])
        _report(timings, rates, bounds, ratios, ao_size)
        if covered:
            print(f"AO and blur passes ran on {covered} of {ao_size[0] * ao_size[1]} AO texels "
                  "(the rest: sky, skipped)")
        if auto_runs:
            print(f"\nAuto (target {args.auto_fps:g} fps, from scale 1):")
            print(f"{'mode':8s} {'scale':>6s} {'settled after':>14s} {'fps':>6s} {'changes':>8s}")
            for run in auto_runs:
                print(f"{run.mode:8s} {run.scale:6.2f} {run.settled_s:12.1f} s {run.fps:6.1f} "
                      f"{run.changes:8d}")
    finally:
        window.close()
    return 0


def _report(timings: list[ModeTiming], rates: dict[str, float], bounds: dict[str, float],
            ratios: dict[str, float], ao_size: tuple[int, int]) -> None:
    names = list(timings[0].pass_ms)
    print(f"\n{'mode':8s} {'fps':>6s} {'frame ms':>9s} {'cpu ms':>7s}  "
          + " ".join(f"{n:>9s}" for n in names)
          + f" {'old light':>9s} {'new/old':>8s} {'cpu n/o':>8s}")
    for t in timings:
        print(f"{t.mode:8s} {t.fps:6.1f} {t.frame_ms:9.1f} {t.frame_cpu_ms:7.1f}  "
              + " ".join(f"{t.pass_ms[n]:9.2f}" for n in names)
              + f" {t.old_lighting_ms:9.2f} {t.lighting_ratio:7.2f}x {t.lighting_cpu_ratio:7.2f}x")
    print("(lighting: the deferred pass; old light: the old forward shader, depth test EQUAL, "
          "on the same frame of each round; new/old: median of the per-round ratios of wall "
          "time, target <= 0.5x; cpu n/o: the same of the CPU time the process spent on the "
          "pass, all threads, which other load moves less; cpu ms: CPU time of a whole frame; "
          "baked, and aomap once its atlas is set, shade forward in both; without an atlas "
          "aomap shades as off)")
    print("\nfetch loop (" + f"{ao_size[0]}x{ao_size[1]}, {LOOP_FETCHES} fetches/pixel): "
          + ", ".join(f"{fmt} {rate / 1e9:.2f} G/s" for fmt, rate in rates.items()))
    ssao = next((t for t in timings if t.mode == "ssao"), None)
    if ssao is not None:
        for name in ("ao", "blur"):
            print(f"ssao {name:5s}: {ssao.pass_ms[name]:6.2f} ms, fetch bound "
                  f"{bounds[name]:6.2f} ms (median rates); median ratio within a round "
                  f"{ratios[name]:.2f}x (target <= 1.5x)")
        print(f"whole frame with ssao: {ssao.fps:.1f} fps (target >= 20)")
    off = next((t for t in timings if t.mode == "off"), None)
    if off is not None:
        print(f"whole frame with off: {off.fps:.1f} fps (target >= 30)")
    print(f"load average: {', '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    sys.exit(main())
