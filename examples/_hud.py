"""The HUD the two HUD examples share: guikit widgets anchored to the window's corners.

It imports neither pygame nor pysdl2, so each game brings its own backend (two
SDLs in one process break). `Hud.show(...)` only assigns widget properties: a
frame where a value did not change redraws nothing.
"""

from __future__ import annotations

from guikit import Container, HBox, Label, ProgressBar, VBox


class Hud:
    """Score and health top left, the clock top right, a hint line at the bottom."""

    def __init__(self) -> None:
        self.root = Container()  # 0 x 0: its anchored children are placed in the window
        status = self.root.pack(VBox(anchor="top_left", anchor_offset=(16, 12), spacing=6))
        self.score = status.pack(Label("Score 0", size=24))
        health = status.pack(HBox(spacing=8, align="center"))
        health.pack(Label("Health", size=16))
        self.health = health.pack(ProgressBar(1.0, size=(160, 14)))
        self.clock = self.root.pack(Label("1:00", size=28))
        self.clock.anchor, self.clock.anchor_offset = "top_right", (-16, 12)
        self.hint = self.root.pack(Label("Arrows steer, Escape quits", size=15))
        self.hint.anchor, self.hint.anchor_offset = "bottom", (0, -10)

    def show(self, score: int, health: float, seconds_left: float) -> None:
        """Put the game's numbers on screen."""
        self.score.text = f"Score {score}"
        self.health.value = max(0.0, min(1.0, health))
        seconds = max(0, int(seconds_left))
        self.clock.text = f"{seconds // 60}:{seconds % 60:02d}"


class Game:
    """The game both examples draw: a ship circling, gems to collect, a clock running down."""

    def __init__(self, size: tuple[int, int]) -> None:
        self.size = size
        self.time = 0.0
        self.score = 0
        self.health = 1.0
        self.steer = 0.0
        self.angle = 0.0
        self.gems = [(0.2 + 0.6 * ((i * 37) % 11) / 10, 0.25 + 0.5 * ((i * 53) % 7) / 6)
                     for i in range(8)]

    def update(self, dt: float) -> None:
        """Move the ship, take the gems it touches, tick the clock."""
        self.time += dt
        self.angle += dt * (1.2 + self.steer)
        ship = self.ship()
        left = []
        for gem in self.gems:
            x, y = gem[0] * self.size[0], gem[1] * self.size[1]
            if abs(x - ship[0]) < 30 and abs(y - ship[1]) < 30:
                self.score += 100
            else:
                left.append(gem)
        self.gems = left
        self.health = max(0.0, 1.0 - self.time / 120.0)

    def ship(self) -> tuple[float, float]:
        """The ship's centre in window pixels."""
        import math

        w, h = self.size
        return (w / 2 + 0.3 * w * math.cos(self.angle), h / 2 + 0.3 * h * math.sin(self.angle))

    def squares(self) -> list[tuple[tuple[float, float, float, float], tuple[int, int, int]]]:
        """What to draw: (x, y, w, h) rectangles and their colours, gems then the ship."""
        w, h = self.size
        shapes = [((g[0] * w - 8, g[1] * h - 8, 16, 16), (64, 200, 190)) for g in self.gems]
        x, y = self.ship()
        shapes.append(((x - 14, y - 14, 28, 28), (246, 189, 74)))
        return shapes
