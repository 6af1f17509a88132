"""What accessibility costs a frame, with a screen reader connected over a real AT-SPI bus.

A private D-Bus session and AT-SPI bus are started (tests/atspi_support.py), the
flag a screen reader sets is set, the demo's main menu runs in an offscreen
Application in this process with accessibility on, and a reader in this process
reads the whole accessible tree over AT-SPI once (so the app is registered and
known to a client) before the timing starts.

Figures (medians; Python-side time is `time.thread_time` of the main thread):

* unchanged: `Accessibility.update()` on a frame where nothing changed: the
  budget is 0.05 ms. The peer is the naive integration AccessKit's own pygame
  example suggests, rebuilding and sending the whole tree every frame; the ratio
  is printed.
* focus move: a Down key tap on the menu (two buttons redrawn, the focus sent).
* unchanged Settings: the same on the Settings screen (its Controls tab: about 60
  nodes), the biggest screen of the demo.
* buttons1000: the first tree of a menu of 1,000 buttons: describing every
  widget, the mirror, and building the AccessKit TreeUpdate (Python side; the
  budget is 50 ms), then AccessKit's own work sending it (`update_if_active`).

Run:  python bench/a11y_frame.py [--frames 2000] [--rounds 7]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))
os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")


def per_call(function, count: int) -> tuple[float, float]:
    """(thread seconds, wall seconds) per call of `function`, over `count` calls."""
    cpu, wall = time.thread_time(), time.perf_counter()
    for _ in range(count):
        function()
    return (time.thread_time() - cpu) / count, (time.perf_counter() - wall) / count


def wait_active(app, seconds: float = 15.0) -> None:
    deadline = time.monotonic() + seconds
    while not (app.accessibility.active and app.accessibility.updates_sent):
        app.run(frames=1)
        if time.monotonic() > deadline:
            raise SystemExit("the accessibility adapter never became active")


def naive_full_update(a11y, renderer) -> None:
    """The peer: the whole tree rebuilt and sent every frame."""
    tops = a11y._tops(a11y._size())
    window = __import__("guikit.accessibility.info", fromlist=["Info"]).Info(
        role="WINDOW", name=a11y._title())
    changes = a11y.mirror.changes(window, tops, full=True)
    update = a11y._nodes.update(changes, a11y._focus_id(a11y._focus_widget(tops)), full=False)
    a11y._adapter.send(update)


def thousand_buttons(app, rounds: int) -> tuple[float, float, int]:
    """(first tree's Python-side seconds, AccessKit's send seconds, nodes) for a screen
    of 1,000 buttons pushed over the menu."""
    from guikit import Button, State, VBox
    from guikit.accessibility.info import Info
    from guikit.accessibility.mirror import Mirror

    class Buttons(State):
        opaque = True

        def __init__(self, stack, context) -> None:
            super().__init__(stack, context)
            self.root = VBox(anchor="top")
            for index in range(1000):
                self.root.pack(Button(f"Button {index}"))

        def draw(self, renderer) -> None:
            self.root.draw(renderer)

    a11y = app.accessibility
    app.stack.register("buttons1000", Buttons)
    app.stack.push("buttons1000")
    app.stack.apply_pending_changes()
    app.run(frames=2)
    root = app.stack.top.root
    builds, totals = [], []
    count = 0
    for _ in range(rounds):
        # Python side alone: describe, mirror and build the TreeUpdate of the whole tree.
        started = time.thread_time()
        changes = Mirror().changes(Info(role="WINDOW", name="buttons"), [root], full=True)
        a11y._nodes.update(changes, 2, full=True)
        builds.append(time.thread_time() - started)
        count = len(changes)
        # The same as a new session's first update through the live adapter, sent.
        a11y._adapter._pending_full = False
        started = time.perf_counter()
        a11y.update(app.renderer)
        totals.append(time.perf_counter() - started)
    return statistics.median(builds), statistics.median(totals), count


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=2000)
    parser.add_argument("--rounds", type=int, default=7)
    args = parser.parse_args()

    from atspi_support import AccessibilityBus

    with AccessibilityBus() as bus, tempfile.TemporaryDirectory() as config:
        bus.set_enabled(True)
        os.environ.update({key: value for key, value in bus.environment().items()
                           if key not in os.environ or os.environ[key] != value})
        from a11y_app import demo_app

        app = demo_app(config)
        try:
            a11y = app.accessibility
            if a11y is None:
                raise SystemExit("accessibility did not start (is accesskit installed?)")
            wait_active(app)
            reader = bus.reader()
            tree = reader.application_named("guikit demo")
            nodes = sum(1 for _ in tree.walk())
            renderer = app.renderer
            for _ in range(5):
                app.run(frames=1)  # everything drawn: the tree is clean
            unchanged, peer, moves = [], [], []
            from guikit.events import Key, KeyPressed, KeyReleased

            menu = app.stack.top
            for _ in range(args.rounds):
                unchanged.append(per_call(lambda: a11y.update(renderer), args.frames)[0])
                peer.append(per_call(lambda: naive_full_update(a11y, renderer),
                                     max(50, args.frames // 20))[0])
                samples = []
                for _ in range(40):
                    menu.handle_event(KeyPressed(Key.DOWN))
                    menu.handle_event(KeyReleased(Key.DOWN))
                    started = time.thread_time()
                    a11y.update(renderer)
                    samples.append(time.thread_time() - started)
                    app.run(frames=1)
                moves.append(statistics.median(samples))
            app.stack.push("settings")
            app.stack.apply_pending_changes()
            for _ in range(5):
                app.run(frames=1)
            settings_nodes = len(a11y.mirror)
            settings = [per_call(lambda: a11y.update(renderer), args.frames)[0]
                        for _ in range(args.rounds)]
            app.stack.pop()
            app.stack.apply_pending_changes()
            build, send, count = thousand_buttons(app, args.rounds)
            load = os.getloadavg()
            reader.close()
        finally:
            app.close()

    base = statistics.median(unchanged)
    naive = statistics.median(peer)
    print(f"accessibility with a reader connected ({nodes} AT-SPI objects read), "
          f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    print(f"  unchanged frame   guikit {base * 1e3:8.4f} ms   naive full update "
          f"{naive * 1e3:8.4f} ms   ratio {naive / base:7.1f}x   (budget 0.05 ms)")
    print(f"  focus move        guikit {statistics.median(moves) * 1e3:8.4f} ms")
    print(f"  unchanged Settings guikit {statistics.median(settings) * 1e3:7.4f} ms "
          f"({settings_nodes} nodes)")
    print(f"  1,000 buttons     first tree {build * 1e3:7.2f} ms Python-side ({count} "
          f"nodes; budget 50 ms); with AccessKit's send {send * 1e3:7.2f} ms wall")
    print(f"  rounds: unchanged {[round(x * 1e6, 2) for x in unchanged]} us")
    return 0 if base <= 0.05e-3 and build < 0.05 else 1


if __name__ == "__main__":
    sys.exit(main())
