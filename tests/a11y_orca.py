"""Hear what Orca, the Linux screen reader, says of the demo's main menu.

Not part of the suite (Orca takes seconds to start and needs an X display): run it
by hand with Debian's orca and xvfb installed (``apt-get install -y orca xvfb``).
It starts the private D-Bus and AT-SPI buses (tests/atspi_support.py), an Xvfb
display for Orca's GTK, Orca itself with speech output disabled and its debug log
on (Orca logs every utterance as ``SPEECH OUTPUT: '...'`` before it would speak
it), and the demo's main menu (tests/a11y_app.py demo). It moves the focus with
the arrow keys as a player would, then prints what Orca said. Exit status 1 when
Orca said none of the menu's buttons.

Run:  python tests/a11y_orca.py
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent / "accessibility"))

from atspi_support import AccessibilityBus
from test_accessibility_atspi import AppProcess

KEYS = ("down", "down", "down")
SPOKEN = re.compile(r"SPEECH OUTPUT: '(.*)'(?:\{.*\})?$", re.MULTILINE)


def main() -> int:
    for tool in ("orca", "Xvfb"):
        if shutil.which(tool) is None:
            print(f"{tool} is missing: apt-get install -y orca xvfb", file=sys.stderr)
            return 2
    with AccessibilityBus() as bus, tempfile.TemporaryDirectory() as folder:
        bus.set_enabled(True)
        env = bus.environment()
        display = ":97"
        xvfb = subprocess.Popen(["Xvfb", display, "-screen", "0", "1024x768x24"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        log = Path(folder) / "orca.log"
        prefs = Path(folder) / "orca-prefs"
        prefs.mkdir()
        orca = None
        demo = None
        try:
            time.sleep(1)
            env["DISPLAY"] = display
            # Speech off: with no audio, speech-dispatcher would block Orca on its first
            # utterance; the debug log has every utterance all the same.
            orca = subprocess.Popen(["orca", "--replace", "-d", "speech", "-u", str(prefs),
                                     "--debug-file", str(log)], env=env,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(6)
            demo = AppProcess(bus, "demo", folder)
            time.sleep(6)
            for key in KEYS:
                demo.send(f"key {key}")
                time.sleep(6)
            time.sleep(4)  # Orca runs behind the game under load
        finally:
            if demo is not None:
                demo.close()
            if orca is not None:
                orca.kill()
                orca.wait()
            xvfb.terminate()
            xvfb.wait()
        said = [match.group(1) for match in SPOKEN.finditer(log.read_text(errors="replace"))]
    print(f"Orca said, as the demo's main menu opened and the arrows moved "
          f"({', '.join(KEYS)}):")
    for utterance in said:
        print(f"  {utterance}")
    return 0 if any("push button" in utterance for utterance in said) else 1


if __name__ == "__main__":
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    sys.exit(main())
