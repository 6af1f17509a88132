"""Running pygame code in a child process, for the embedding tests.

The pytest process has pysdl2's SDL2 loaded (the GL fixture uses it), and
pygame brings a second SDL2: the two must never meet in one process. So every
test that touches pygame runs its pygame half in a fresh interpreter and gets
the results back pickled.
"""

from __future__ import annotations

import os
import pickle
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent

_EPILOGUE = """
import pickle as _pickle, os as _os, sys as _sys
with open(_os.environ["GUIKIT_TEST_RESULT"], "wb") as _out:
    _pickle.dump(result, _out)
"""


def child_env(video_driver: str) -> dict[str, str]:
    """The environment for a child: a headless SDL video driver, EGL for PyOpenGL."""
    env = dict(os.environ)
    env["SDL_VIDEODRIVER"] = video_driver
    env["PYOPENGL_PLATFORM"] = "egl"
    env["PYGAME_HIDE_SUPPORT_PROMPT"] = "1"
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")]))
    return env


def run_python(code: str, *, video_driver: str = "dummy", timeout: float = 60.0) -> Any:
    """Run `code` in a fresh interpreter and return the value it left in `result`.

    Args:
        code: Python source; it must assign the (picklable) variable `result`.
        video_driver: SDL_VIDEODRIVER for the child ("dummy" has no GL,
            "offscreen" gives an EGL context).
        timeout: seconds before the child is killed.

    Raises:
        AssertionError: with the child's stderr when it exits with an error.
    """
    with tempfile.TemporaryDirectory() as folder:
        result_path = Path(folder) / "result.pickle"
        env = child_env(video_driver)
        env["GUIKIT_TEST_RESULT"] = str(result_path)
        source = textwrap.dedent(code) + _EPILOGUE
        done = subprocess.run([sys.executable, "-c", source], env=env, cwd=REPO,
                              capture_output=True, text=True, timeout=timeout, check=False)
        if done.returncode != 0:
            raise AssertionError(f"child exited with {done.returncode}:\n{done.stderr[-4000:]}")
        with result_path.open("rb") as handle:
            return pickle.load(handle)
