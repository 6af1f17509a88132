"""Controller navigation for the Results and High Scores buttons, until guikit's focus lands.

The book's Container answers keys and the mouse only; this maps the UI actions
of a controller's buttons (D-pad up/down, A) onto it, through
`guikit.actions.DEFAULT_ACTIONS` like the widgets will. Delete it once the
focus system drives containers from UI actions itself.
"""

from __future__ import annotations

from typing import Any

from guikit.actions import DEFAULT_ACTIONS, UIAction
from guikit.events import ControllerButtonPressed, Event


def navigate(container: Any, event: Event) -> bool:
    """Move the selection or activate the selected button for a controller press."""
    if not isinstance(event, ControllerButtonPressed):
        return False
    action = DEFAULT_ACTIONS.action_for(event)
    if action is UIAction.UP:
        container.select_previous()
    elif action is UIAction.DOWN:
        container.select_next()
    elif action is UIAction.ACCEPT and not event.repeat and container.selected is not None:
        container.selected.activate()
    else:
        return False
    return True


__all__ = ["navigate"]
