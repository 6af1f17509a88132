"""assets/subset_fonts.py, the script that makes the shipped CJK and emoji subsets."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from guikit.text import Font

ROOT = Path(__file__).resolve().parents[2]
FONTS = ROOT / "guikit" / "data" / "fonts"


def _script():
    path = ROOT / "assets" / "subset_fonts.py"
    spec = importlib.util.spec_from_file_location("subset_fonts", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_character_set_is_kana_jis_level_1_and_the_strings_file() -> None:
    script = _script()
    kanji = script.jis_level1_kanji()
    assert len(kanji) == 2965 and kanji[0] == "亜" and "日" in kanji and "語" in kanji
    wanted = script.cjk_characters()
    assert {ord(c) for c in "あアーン、。\uff01"} <= wanted
    assert {ord(c) for c in script.strings_characters()} <= wanted


def test_rerunning_the_script_makes_a_font_that_draws_the_strings(tmp_path: Path) -> None:
    script = _script()
    # The shipped subset is a valid source too; a few of the game's strings are kept
    # (the whole set takes seconds: `python assets/subset_fonts.py` does that).
    strings = "スコア設定遊び方新記録日本語"
    out = script.make_cjk(FONTS / "NotoSansCJKjp-Subset.otf", 0, tmp_path / "again.otf",
                          {ord(char) for char in strings})
    again = Font(out)
    assert all(again.has_glyph(char) for char in strings)
    assert not again.has_glyph("猫")
    assert again.shape(strings, 20).width > 0
