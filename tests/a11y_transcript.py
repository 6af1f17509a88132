"""Print what a screen reader reads of the demo's main menu, through AT-SPI.

Starts the private D-Bus and AT-SPI buses (tests/atspi_support.py), runs the demo
from its main menu in another process (tests/a11y_app.py demo), reads the
accessible tree over AT-SPI as Orca would, prints it, then invokes Play's
default action from the AT-SPI side and prints the game's tree once the game
has started. docs/accessibility.md quotes its output.

Run:  python tests/a11y_transcript.py
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent / "accessibility"))

from atspi_support import AccessibilityBus
from test_accessibility_atspi import AppProcess


def main() -> int:
    with AccessibilityBus() as bus, tempfile.TemporaryDirectory() as config:
        bus.set_enabled(True)
        demo = AppProcess(bus, "demo", config)
        reader = bus.reader()
        try:
            tree = reader.application_named("guikit demo", timeout=30)
            print("The main menu, as AT-SPI reports it:\n")
            print(tree.transcript(extents=True))
            play = tree.find("push button", "Play")
            print(f"\nPlay: actions {reader.action_names(play)}, extents {play.extents}")
            print("DoAction(0) on Play from the AT-SPI side ...")
            reader.do_action(play)
            demo.expect("state loadout", timeout=60)
            loadout = reader.wait_for(
                tree.bus_name, lambda t: any(n.name == "Start" for n in t.find_all("push button")),
                timeout=30, what="the Loadout's Start button")
            print("\nPlay opens the Loadout:\n")
            print(loadout.transcript(extents=True))
            start = loadout.find("push button", "Start")
            print("\nDoAction(0) on Start from the AT-SPI side ...")
            reader.do_action(start)
            demo.expect("state game", timeout=60)
            game = reader.wait_for(tree.bus_name, lambda t: t.find_all("progress bar"),
                                   timeout=30, what="the game's HUD")
            print("\nThe game has started; its HUD:\n")
            print(game.transcript(extents=True))
        finally:
            reader.close()
            demo.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
