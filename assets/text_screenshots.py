# ruff: noqa: RUF001 (the sample lines are other scripts on purpose)
"""Draw docs/images/text-*.png: shaping, bidi, fallback and a right-to-left field.

Run:  python assets/text_screenshots.py   (software renderer; no window needed)
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from guikit import Label, TextInput, VBox  # noqa: E402
from guikit.backends.text_service import MemoryTextService  # noqa: E402
from guikit.imageio import save_png  # noqa: E402
from guikit.render.software import SoftwareRenderer  # noqa: E402

LINES = [
    ("Latin ligatures and kerning: office affine flow AVATAR To", "auto"),
    ("Arabic, joined: مرحبا بالعالم — النقاط: 12345", "auto"),
    ("Hebrew in English: the word שָׁלוֹם (shalom) means peace", "auto"),
    ("Devanagari: नमस्ते दुनिया, क्षत्रिय", "auto"),
    ("Japanese: スコア 12345 時間切れ！ 新記録！", "auto"),
    ("Colour emoji: 😀 🎮 🏆 ⭐ 👍🏽 🇯🇵", "auto"),
    ("No font has it: \U0010fffd (a visible box)", "auto"),
    ("123 abc", "rtl"),
]


def draw(width: int, height: int, path: Path) -> None:
    box = VBox(spacing=6, padding=14)
    box.text_service = MemoryTextService()
    for text, direction in LINES:
        box.pack(Label(text, size=20, direction=direction))
    box.pack(TextInput("اكتب اسمك هنا", size=(min(420, width - 28), 40)))
    box.pack(TextInput("office → affine", size=(min(420, width - 28), 40)))
    box.layout()
    renderer = SoftwareRenderer()
    renderer.begin_frame(width, height)
    renderer.fill_rect((0, 0, width, height), renderer.theme.background)
    box.draw(renderer)
    renderer.end_frame()
    save_png(path, renderer.read_pixels())
    print(path)


def draw_wrapped(width: int, height: int, path: Path) -> None:
    """Tooltips wrapped by the layout engine in a small window: Japanese breaks between
    characters (never before 、 or 。), Arabic wraps right to left."""
    from guikit.gui.tooltip import Tooltip

    tips = [
        ("制限時間内にできるだけ多くのオーブを集めよう。矢印キーかWASDで動き、マウスで見回します。",
         "auto"),
        ("اجمع أكبر عدد من الكرات قبل انتهاء الوقت، ثم احفظ نتيجتك في جدول النقاط.", "auto"),
        ("Wrapped at words: the quick brown fox jumps over the lazy dog 😀", "auto"),
    ]
    renderer = SoftwareRenderer()
    renderer.begin_frame(width, height)
    renderer.fill_rect((0, 0, width, height), renderer.theme.background)
    top = 8.0
    for text, direction in tips:
        bubble = Tooltip(text)
        bubble.direction = direction
        bubble.max_width = width - 16
        bubble.position = (8, top)
        bubble.draw(renderer)
        top += bubble.measure(renderer.theme)[1] + 8
    renderer.end_frame()
    save_png(path, renderer.read_pixels())
    print(path)


if __name__ == "__main__":
    draw(760, 420, ROOT / "docs" / "images" / "text-scripts-760x420.png")
    draw_wrapped(320, 260, ROOT / "docs" / "images" / "text-wrapped-320x260.png")
