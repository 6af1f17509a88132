"""Accessibility off: without the accesskit package, or without a D-Bus session, the game
runs as before and says so in one log line (only when accessibility was asked for)."""

from __future__ import annotations

import logging
import sys

import pytest

import guikit.accessibility as a11y
from guikit import Application


@pytest.fixture
def no_accesskit(monkeypatch):
    """accesskit cannot be imported (as when the a11y extra is not installed)."""
    monkeypatch.setitem(sys.modules, "accesskit", None)
    monkeypatch.setattr(a11y, "_ACCESSKIT", None)
    monkeypatch.setattr(a11y, "_IMPORT_FAILED", None)


@pytest.fixture(autouse=True)
def _shared_context_first(gl_context):
    """The session's shared GL window exists before these tests open Applications, as
    it does for every other test that opens one (the GL tests rely on that order)."""


def _records(caplog):
    return [r.getMessage() for r in caplog.records if r.name == "guikit.accessibility"]


def test_without_accesskit_enable_logs_one_line_and_returns_none(no_accesskit, caplog):
    assert not a11y.is_available()
    with caplog.at_level(logging.INFO, logger="guikit.accessibility"):
        assert a11y.enable(lambda: [], title="game") is None
    (line,) = _records(caplog)
    assert line.startswith("accessibility is off: the accesskit package is not installed")
    assert 'pip install "guikit[a11y]"' in line


def test_without_accesskit_the_application_runs_silently_unless_asked(no_accesskit, caplog):
    with caplog.at_level(logging.INFO, logger="guikit.accessibility"):
        with Application("off", (64, 48), headless=True, fixed_step_per_frame=True) as app:
            assert app.accessibility is None
        assert _records(caplog) == []  # not installed, not asked for: nothing to say
        with Application("asked", (64, 48), headless=True, fixed_step_per_frame=True,
                         accessibility=True) as app:
            assert app.accessibility is None
            app.run(frames=2)
    assert len(_records(caplog)) == 1


def test_without_a_session_bus_accessibility_stays_off_with_one_line(monkeypatch, tmp_path,
                                                                      caplog):
    monkeypatch.delenv("DBUS_SESSION_BUS_ADDRESS", raising=False)
    monkeypatch.setenv("XDG_RUNTIME_DIR", str(tmp_path))  # no "bus" socket in it
    reason = a11y.unavailable_reason()
    if sys.platform.startswith("linux"):
        assert reason is not None and "no D-Bus session bus" in reason
    with (caplog.at_level(logging.INFO, logger="guikit.accessibility"),
          Application("no bus", (64, 48), headless=True, fixed_step_per_frame=True) as app):
        assert app.accessibility is None
        app.run(frames=2)
    assert _records(caplog) == [f"accessibility is off: {reason}"]


def test_accessibility_false_never_starts_it(caplog):
    with (caplog.at_level(logging.INFO, logger="guikit.accessibility"),
          Application("never", (64, 48), headless=True, accessibility=False) as app):
        assert app.accessibility is None
    assert _records(caplog) == []
