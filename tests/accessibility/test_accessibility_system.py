"""The system's accessibility settings, read through the real gsettings (Linux)."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest

from guikit.accessibility.system import SystemPreferences, system_preferences

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="GNOME's settings are read on Linux")


@pytest.fixture
def desktop(monkeypatch, tmp_path):
    """A private GSettings store (a keyfile under a temporary XDG_CONFIG_HOME)."""
    if shutil.which("gsettings") is None:
        pytest.fail("gsettings is missing: apt-get install -y libglib2.0-bin "
                    "gsettings-desktop-schemas")
    monkeypatch.setenv("GSETTINGS_BACKEND", "keyfile")
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path))

    def set_key(schema: str, key: str, value: str) -> None:
        subprocess.run(["gsettings", "set", schema, key, value], check=True, timeout=10)

    return set_key


def test_the_desktops_settings_become_the_games_defaults(desktop):
    desktop("org.gnome.desktop.interface", "enable-animations", "false")
    desktop("org.gnome.desktop.a11y.interface", "high-contrast", "true")
    desktop("org.gnome.desktop.a11y.applications", "screen-reader-enabled", "true")
    desktop("org.gnome.desktop.interface", "text-scaling-factor", "1.5")
    assert system_preferences() == SystemPreferences(
        reduce_motion=True, high_contrast=True, screen_reader=True, text_scale=1.5)
    desktop("org.gnome.desktop.interface", "enable-animations", "true")
    desktop("org.gnome.desktop.a11y.interface", "high-contrast", "false")
    prefs = system_preferences()
    assert (prefs.reduce_motion, prefs.high_contrast) == (False, False)


def test_without_gsettings_nothing_is_said(monkeypatch):
    monkeypatch.setenv("PATH", "/nonexistent")
    assert system_preferences() == SystemPreferences()
