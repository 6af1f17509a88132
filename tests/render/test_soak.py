"""bench/soak.py: its growth verdict, and one real round through the demo with its figures."""

from __future__ import annotations

import importlib.util
import math
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from demo import build_app

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def soak():
    spec = importlib.util.spec_from_file_location("bench_soak", ROOT / "bench" / "soak.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    try:
        spec.loader.exec_module(module)
        yield module
    finally:
        del sys.modules[spec.name]


def _sample(soak, **values):
    base = soak.Sample(minute=0.0, python_mb=30.0, python_peak_mb=40.0, python_total_mb=35.0,
                       rss_mb=250.0, files=6, threads=1, os_threads=7, gl={"Texture": 2},
                       frames=100,
                       frame_ms={}, game_frame_ms={})
    return replace(base, **values)


def test_steady_figures_are_no_growth(soak):
    samples = [_sample(soak, python_mb=30.0 + 0.5 * (i % 2), gl={"Texture": 2 + i % 2})
               for i in range(8)]
    assert soak.growth(samples) == []


def test_a_figure_that_keeps_rising_is_growth(soak):
    samples = [_sample(soak, gl={"Texture": 2 + i}, python_mb=30.0 + 3 * i) for i in range(8)]
    found = soak.growth(samples)
    assert any(line.startswith("gl_total grew from 2 to 9") for line in found)
    assert any(line.startswith("python_mb grew") for line in found)


def test_a_rise_that_levels_off_is_no_growth(soak):
    # A cache filling to its limit in the first intervals, then flat.
    values = [30.0, 40.0, 44.0, 45.0, 45.0, 45.0, 45.0, 45.0]
    assert soak.growth([_sample(soak, python_mb=value) for value in values]) == []


def test_one_round_visits_every_screen_and_measures(soak, tmp_path, monkeypatch):
    import tracemalloc

    monkeypatch.setattr(soak, "RESIZES", ((160, 90), (120, 200), (200, 120)))
    app = build_app(headless=True, size=(160, 90), config_dir=tmp_path)
    tracemalloc.start()
    try:
        with app:
            player = soak.Player(app, fly_frames=2)
            seen = set()
            real_frames = player.frames

            def frames(count):
                real_frames(count)
                seen.add(player.top())

            player.frames = frames
            player.play_round()
            sample = soak.measure(player, soak.GLCounter(), 0.0)
    finally:
        tracemalloc.stop()
    assert player.detours == {}
    assert {"title", "menu", "settings", "game", "pause"} <= seen
    assert sample.frames > 40 and sample.game_frame_ms["p50"] > 0
    assert sample.gl["Texture"] >= 1 and sample.gl["Program"] >= 1
    assert sample.files > 0 and sample.threads >= 1 and sample.rss_mb > 10
    assert math.isfinite(sample.python_mb) and sample.python_mb > 0
    # 40 pictures came and went: only the game's own (skins, icons) are held, and the
    # atlas stayed at its first page.
    assert 0 < sample.pictures < soak.PICTURES_PER_ROUND // 2
    assert sample.atlas_pages == 1 and sample.atlas_mb <= 16.0


def test_an_atlas_that_keeps_growing_is_growth(soak):
    samples = [_sample(soak, atlas_mb=1.0 + 4.0 * i, pictures=40 * i) for i in range(8)]
    found = soak.growth(samples)
    assert any(line.startswith("atlas_mb grew") for line in found)
    assert any(line.startswith("pictures grew") for line in found)


def test_a_cache_over_its_limit_is_reported(soak):
    assert soak.caches_within_limits(_sample(soak, caches={"font_layouts": 10})) == []
    over = soak.caches_within_limits(_sample(soak, caches={"text_templates": 10**6}))
    assert len(over) == 1 and "text_templates holds 1000000" in over[0]
