"""Synthesise the demo's sounds with numpy and write them as WAV files.

``python -m demo.make_sounds`` (re)writes ``guikit/data/sounds/*.wav``, the
package data the game plays: menu move, accept and back blips, the orb pickup chime,
the time-running-out beep, the results jingle and a quiet looping music bed.
Everything is computed from fixed notes and a seeded generator, so running it
again gives the same bytes (a test checks that the files in the package are
this script's output).
"""

from __future__ import annotations

import argparse
import wave
from collections.abc import Callable
from pathlib import Path

import numpy as np

from .game.sound import SOUND_DIR  # where the game reads them

RATE = 22050
"""Sample rate of every file (mono, 16-bit): plenty for these sounds, and small."""


def note(name: str) -> float:
    """The frequency of a note such as "A4" or "C#5" (A4 = 440 Hz)."""
    names = {"C": -9, "D": -7, "E": -5, "F": -4, "G": -2, "A": 0, "B": 2}
    semitone = names[name[0]] + (1 if "#" in name else 0)
    octave = int(name[-1])
    return 440.0 * 2.0 ** ((semitone + 12 * (octave - 4)) / 12.0)


def _time(seconds: float) -> np.ndarray:
    return np.arange(int(RATE * seconds)) / RATE


def envelope(t: np.ndarray, attack: float, decay: float) -> np.ndarray:
    """A quick linear attack and an exponential decay (time constant `decay`)."""
    rise = np.clip(t / max(attack, 1e-6), 0.0, 1.0)
    return rise * np.exp(-np.maximum(t - attack, 0.0) / decay)


def tone(freq: float, seconds: float, attack: float = 0.004, decay: float = 0.08,
         harmonics: tuple[float, ...] = (1.0,)) -> np.ndarray:
    """A note with a few harmonics (their amplitudes), enveloped."""
    t = _time(seconds)
    wave_ = sum(a * np.sin(2 * np.pi * freq * (k + 1) * t) for k, a in enumerate(harmonics))
    return np.asarray(wave_) * envelope(t, attack, decay)


def sequence(parts: list[tuple[float, np.ndarray]], seconds: float) -> np.ndarray:
    """Mix sounds starting at the given times into one `seconds` long buffer."""
    out = np.zeros(int(RATE * seconds))
    for start, sound in parts:
        begin = int(RATE * start)
        end = min(len(out), begin + len(sound))
        out[begin:end] += sound[: end - begin]
    return out


def menu_move() -> np.ndarray:
    return 0.35 * tone(note("E6"), 0.06, decay=0.018, harmonics=(1.0, 0.2))


def menu_accept() -> np.ndarray:
    return 0.4 * sequence([(0.0, tone(note("C6"), 0.1, decay=0.04, harmonics=(1.0, 0.3))),
                           (0.06, tone(note("G6"), 0.16, decay=0.06, harmonics=(1.0, 0.3)))],
                          0.24)


def menu_back() -> np.ndarray:
    return 0.4 * sequence([(0.0, tone(note("G5"), 0.1, decay=0.04, harmonics=(1.0, 0.3))),
                           (0.06, tone(note("C5"), 0.16, decay=0.06, harmonics=(1.0, 0.3)))],
                          0.24)


def pickup() -> np.ndarray:
    bell = (1.0, 0.0, 0.35, 0.0, 0.12)
    notes = [(0.0, "C6"), (0.05, "E6"), (0.10, "G6"), (0.15, "C7")]
    return 0.32 * sequence([(start, tone(note(n), 0.45, decay=0.16, harmonics=bell))
                            for start, n in notes], 0.65)


def warning() -> np.ndarray:
    # A soft square-ish beep: odd harmonics, short.
    return 0.3 * tone(note("A5"), 0.16, attack=0.003, decay=0.07,
                      harmonics=(1.0, 0.0, 0.33, 0.0, 0.2))


def results_jingle() -> np.ndarray:
    bell = (1.0, 0.4, 0.15)
    melody = [(0.0, "C5"), (0.16, "E5"), (0.32, "G5"), (0.48, "C6"), (0.72, "G5"), (0.88, "C6")]
    parts = [(start, tone(note(n), 0.6, decay=0.22, harmonics=bell)) for start, n in melody]
    parts += [(0.88, 0.5 * tone(note(n), 1.0, attack=0.02, decay=0.4, harmonics=bell))
              for n in ("C4", "E4", "G4")]
    return 0.3 * sequence(parts, 1.9)


def music() -> np.ndarray:
    """A 12-second loop: four soft pad chords with a slow arpeggio, quiet."""
    bar = 3.0
    chords = (("A3", "C4", "E4"), ("F3", "A3", "C4"), ("C3", "E3", "G3"), ("G3", "B3", "D4"))
    rng = np.random.default_rng(1)
    parts = []
    for index, chord in enumerate(chords):
        t = _time(bar)
        # Rises and falls inside its bar, so the loop joins without a click.
        swell = np.sin(np.pi * t / bar) ** 2
        pad = sum(np.sin(2 * np.pi * note(n) * t + rng.uniform(0, 2 * np.pi))
                  + 0.3 * np.sin(2 * np.pi * 2.0 * note(n) * 1.003 * t) for n in chord)
        parts.append((index * bar, 0.08 * swell * np.asarray(pad)))
        for step in range(6):
            n = chord[step % 3][:-1] + str(int(chord[step % 3][-1]) + 1)
            parts.append((index * bar + 0.5 * step,
                          0.06 * tone(note(n), 0.45, attack=0.01, decay=0.18,
                                      harmonics=(1.0, 0.25))))
    return sequence(parts, bar * len(chords))


SOUNDS: dict[str, Callable[[], np.ndarray]] = {
    "move": menu_move,
    "accept": menu_accept,
    "back": menu_back,
    "pickup": pickup,
    "warning": warning,
    "results": results_jingle,
    "music": music,
}
"""File stem to the function that makes it."""


def to_pcm(samples: np.ndarray) -> bytes:
    """Float samples in [-1, 1] as little-endian 16-bit PCM (clipped)."""
    clipped = np.clip(samples, -1.0, 1.0)
    return (clipped * 32767.0).round().astype("<i2").tobytes()


def write_wav(path: Path, samples: np.ndarray) -> None:
    """Write mono 16-bit samples at RATE."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with wave.open(str(path), "wb") as out:
        out.setnchannels(1)
        out.setsampwidth(2)
        out.setframerate(RATE)
        out.writeframes(to_pcm(samples))


PEAK = {"music": 0.3}
"""Loudest sample of each sound (0.7 where not named): the music stays in the background."""


def normalised(stem: str, samples: np.ndarray) -> np.ndarray:
    """`samples` scaled so their peak is the sound's PEAK (never clipping)."""
    peak = float(np.abs(samples).max())
    return samples * (PEAK.get(stem, 0.7) / peak) if peak > 0 else samples


def make_all(out_dir: Path = SOUND_DIR) -> list[Path]:
    """Write every sound into `out_dir`; the paths written."""
    written = []
    for stem, make in SOUNDS.items():
        path = Path(out_dir) / f"{stem}.wav"
        write_wav(path, normalised(stem, make()))
        written.append(path)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m demo.make_sounds", description=__doc__)
    parser.add_argument("--out", type=Path, default=SOUND_DIR, metavar="DIR",
                        help=f"where the WAV files go (default {SOUND_DIR})")
    args = parser.parse_args(argv)
    for path in make_all(args.out):
        print(f"wrote {path} ({path.stat().st_size} bytes)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
