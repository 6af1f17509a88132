"""Ambient-occlusion settings with documented ranges, adjustable while the game runs.

Every field of `AOParams` has a `ParamSpec` giving its range and step; `set`
and `step` clamp to the range, so a tuning key can never push a value out of
it. Distances are view-space world units.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from guikit.scene.ssao import BLUR_SIGMA

MODES = ("ssao", "crytek", "gtao", "baked", "aomap", "off")
"""The ambient-occlusion modes, in the order Next AO Mode cycles through them."""

WEIGHTING = {"ssao": "cosine", "crytek": "uniform", "gtao": "cosine", "baked": "uniform",
             "aomap": "uniform", "off": "uniform"}
"""Which ray-traced AO each mode estimates: "uniform" is the seed's h/N over the
hemisphere; "cosine" weights each direction by n . d (what the n . v term of
Luna's SSAO and GTAO's arc integral estimate)."""


@dataclass(frozen=True)
class ParamSpec:
    """Range and step of one tunable parameter."""

    low: float
    high: float
    step: float
    integer: bool = False
    doc: str = ""


SPECS: dict[str, ParamSpec] = {
    "radius": ParamSpec(0.05, 4.0, 0.05, doc="occlusion radius (view units)"),
    "fade_start": ParamSpec(0.0, 4.0, 0.05, doc="depth gap where occlusion starts fading"),
    "fade_end": ParamSpec(0.05, 8.0, 0.05, doc="depth gap where occlusion has faded out"),
    "epsilon": ParamSpec(0.0, 0.5, 0.01, doc="depth gap below which a sample is the surface"),
    "power": ParamSpec(0.25, 12.0, 0.25, doc="contrast exponent on the access"),
    "sample_count": ParamSpec(1, 14, 1, integer=True, doc="offset vectors used (ssao, crytek)"),
    "blur_count": ParamSpec(0, 6, 1, integer=True, doc="bilateral blur iterations (H + V)"),
    "resolution_scale": ParamSpec(0.25, 1.0, 0.25, doc="AO map size / window size"),
    "far_fade_start": ParamSpec(1.0, 500.0, 5.0, doc="view depth where AO starts fading out"),
    "far_fade_end": ParamSpec(2.0, 1000.0, 5.0, doc="view depth beyond which AO is off"),
    "gtao_slices": ParamSpec(1, 8, 1, integer=True, doc="gtao directions per pixel"),
    "gtao_steps": ParamSpec(1, 16, 1, integer=True, doc="gtao depth samples per side of a slice"),
    "gtao_step_power": ParamSpec(1.0, 3.0, 0.25, doc="gtao step spacing: t^this (XeGTAO: 2)"),
    "gtao_thickness": ParamSpec(0.0, 2.0, 0.05, doc="gtao: depth assumed behind each sample"),
    "gtao_power": ParamSpec(0.25, 6.0, 0.25, doc="gtao contrast exponent"),
    "gtao_falloff": ParamSpec(0.05, 1.0, 0.05, doc="gtao fade-out band, fraction of radius"),
    "gtao_blur_count": ParamSpec(0, 6, 1, integer=True, doc="gtao's blur iterations"),
    "gtao_blur_sigma": ParamSpec(0.5, 2.5, 0.25, doc="gtao's blur kernel width (AO texels)"),
}


@dataclass
class AOParams:
    """The settings of the AO passes. Defaults are Luna's demo's.

    Attributes:
        radius: occlusion radius, 0.5.
        fade_start: occlusion fade start, 0.2.
        fade_end: occlusion fade end, 1.0.
        epsilon: surface epsilon, 0.05.
        power: contrast power applied to the access, 6 (Luna). gtao uses its own
            `gtao_power` so that it can stay unbiased against ray tracing.
        sample_count: offsets per pixel (1..14), 14.
        blur_count: blur iterations, 3.
        resolution_scale: AO map size relative to the window, 0.5 (half width and height).
        far_fade_start / far_fade_end: view depths between which AO fades to none.
        gtao_slices / gtao_steps: gtao's directions and samples per side (3, 12).
        gtao_step_power: step j of n lies at ((j + jitter) / n) ^ this of the
            radius; 1 (even spacing), where XeGTAO uses 2: the horizons of
            contact shadows lie near the radius, and t^2 put one step in six there.
        gtao_power: gtao's contrast exponent (1: unbiased).
        gtao_falloff: the last fraction of the radius over which gtao's samples fade out.
        gtao_blur_count: blur iterations for gtao, 2: its raw values are smoother
            than ssao's (XeGTAO denoises with a single pass), and more iterations
            wash out thin contact shadows.
        gtao_blur_sigma: gtao's Gaussian (1 AO texel, where ssao keeps Luna's 2.5,
            which spread its contact bands into the open floor).
    """

    radius: float = 0.5
    fade_start: float = 0.2
    fade_end: float = 1.0
    epsilon: float = 0.05
    power: float = 6.0
    sample_count: int = 14
    blur_count: int = 3
    resolution_scale: float = 0.5
    far_fade_start: float = 30.0
    far_fade_end: float = 60.0
    gtao_slices: int = 3
    gtao_steps: int = 8
    gtao_step_power: float = 1.0
    gtao_thickness: float = 0.5
    gtao_power: float = 1.0
    gtao_falloff: float = 0.05
    gtao_blur_count: int = 2
    gtao_blur_sigma: float = 1.0

    def set(self, name: str, value: float) -> None:
        """Set `name` to `value`, clamped into its range.

        Raises:
            KeyError: naming an unknown parameter.
        """
        spec = _spec(name)
        value = min(spec.high, max(spec.low, float(value)))
        # Rounded so that steps of 0.05 read 0.6, not 0.6000000000000001.
        setattr(self, name, round(value) if spec.integer else round(value, 9))
        self._keep_order()

    def step(self, name: str, steps: int) -> None:
        """Move `name` by `steps` of its step size (negative steps go down)."""
        self.set(name, getattr(self, name) + steps * _spec(name).step)

    def _keep_order(self) -> None:
        # The fades are ranges: keep start below end whichever one moved.
        if self.fade_end <= self.fade_start:
            self.fade_end = self.fade_start + SPECS["fade_end"].step
        if self.far_fade_end <= self.far_fade_start:
            self.far_fade_end = self.far_fade_start + SPECS["far_fade_end"].step

    def blur_iterations(self, mode: str) -> int:
        """The blur iterations `mode` uses (gtao has its own count)."""
        return self.gtao_blur_count if mode == "gtao" else self.blur_count

    def blur_sigma(self, mode: str) -> float:
        """The blur kernel's sigma in AO texels for `mode` (gtao has its own)."""
        return self.gtao_blur_sigma if mode == "gtao" else BLUR_SIGMA

    def as_dict(self) -> dict[str, Any]:
        """All settings by name."""
        return dataclasses.asdict(self)


def _spec(name: str) -> ParamSpec:
    try:
        return SPECS[name]
    except KeyError:
        raise KeyError(f"unknown AO parameter {name!r}; known: {', '.join(SPECS)}") from None


TUNABLE = tuple(SPECS)
"""Names the tuning panel offers, in order."""


def spec(name: str) -> ParamSpec:
    """The range and step of parameter `name` (KeyError naming it if unknown)."""
    return _spec(name)


__all__ = ["MODES", "SPECS", "TUNABLE", "WEIGHTING", "AOParams", "ParamSpec", "spec"]
