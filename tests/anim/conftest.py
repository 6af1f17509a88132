"""Fixtures of the animation tests: a fresh Animator, and motion on whatever a test did."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from guikit import anim


@pytest.fixture
def clock() -> anim.Animator:
    return anim.Animator()


@pytest.fixture(autouse=True)
def _motion_on() -> Iterator[None]:
    anim.reduce_motion = False
    yield
    anim.reduce_motion = False
