"""What a GL frame cost: counts the tests and the benchmark read (no GL here)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class RenderStats:
    """What the last frame cost (reset by `begin_frame`).

    Attributes:
        draw_calls: GL draw calls issued (quad batches, layer composites and blits).
        quads: UI quads the frame shows.
        repainted_quads: quads rasterised this frame (0 when a cached layer was reused).
        vertex_rebuilds: times a flush's quads changed and were rebuilt.
        recorded: draw lists recorded (widgets re-recorded because they changed).
        texture_uploads: atlas regions uploaded to textures.
        flushes: flushes that drew something.
        composited_pixels: pixels a layer composite wrote to the host's framebuffer
            (copied or blended); 0 when no layer was composited.
        cleared_pixels: pixels of the host's framebuffer set by a clear (a backdrop
            drawn as a clear instead of a blended quad). The scissored clears with
            which a damage repaint puts back a one-colour backdrop are part of that
            repaint (`repainted_quads`), not counted here.
        direct_flushes: flushes drawn straight onto the host's framebuffer, without a
            cached layer (the layer would cost more for what changes there).
        kept_flushes: flushes whose UI the host's framebuffer still held (`cleared=False`):
            nothing, or only what changed, was drawn.
        composite_ms: wall time spent putting cached layers on screen. A GPU only
            queues that work; software GL (llvmpipe) copies an opaque layer right
            there, on the calling thread, so it shows up here.
    """

    draw_calls: int = 0
    quads: int = 0
    repainted_quads: int = 0
    vertex_rebuilds: int = 0
    recorded: int = 0
    texture_uploads: int = 0
    flushes: int = 0
    composited_pixels: int = 0
    cleared_pixels: int = 0
    direct_flushes: int = 0
    kept_flushes: int = 0
    composite_ms: float = 0.0
