"""From `Info` to AccessKit: nodes and tree updates (the only module that builds them)."""

from __future__ import annotations

from typing import Any

from guikit.accessibility.info import Info
from guikit.accessibility.mirror import WINDOW_ID, Change

TOOLKIT_NAME = "guikit"


class NodeBuilder:
    """Turns Infos into `accesskit.Node`s, with the AccessKit enums looked up once."""

    def __init__(self, accesskit: Any) -> None:
        self._ak = accesskit
        self._roles: dict[str, Any] = {}
        self._actions = {name: getattr(accesskit.Action, name)
                         for name in ("CLICK", "FOCUS", "INCREMENT", "DECREMENT", "SET_VALUE",
                                      "EXPAND", "COLLAPSE", "SCROLL_INTO_VIEW")}
        toggled = accesskit.Toggled
        self._toggled = {True: toggled.TRUE, False: toggled.FALSE}
        self._live = {"POLITE": accesskit.Live.POLITE, "ASSERTIVE": accesskit.Live.ASSERTIVE}

    def role(self, name: str) -> Any:
        """The accesskit.Role of a role name."""
        role = self._roles.get(name)
        if role is None:
            role = self._roles[name] = getattr(self._ak.Role, name)
        return role

    def node(self, info: Info, children: tuple[int, ...]) -> Any:
        """One accesskit.Node."""
        ak = self._ak
        node = ak.Node(self.role(info.role))
        if info.role == "LABEL":
            node.set_value(info.value or info.name)  # a label's text is its value
            if info.name and info.value:
                node.set_label(info.name)
        else:
            if info.name:
                node.set_label(info.name)
            if info.value is not None:
                node.set_value(info.value)
        if info.description:
            node.set_description(info.description)
        if info.numeric is not None:
            value, low, high, step = info.numeric
            node.set_numeric_value(value)
            node.set_min_numeric_value(low)
            node.set_max_numeric_value(high)
            if step > 0:
                node.set_numeric_value_step(step)
        if info.placeholder:
            node.set_placeholder(info.placeholder)
        if info.bounds is not None:
            node.set_bounds(ak.Rect(*info.bounds))
        if info.pixel_scale is not None:
            # Bounds are in drawing pixels; screen readers want screen units (high DPI).
            sx, sy = info.pixel_scale
            node.set_transform(ak.Affine((1.0 / sx, 0.0, 0.0, 1.0 / sy, 0.0, 0.0)))
        if info.disabled:
            node.set_disabled()
        if info.toggled is not None:
            node.set_toggled(self._toggled[info.toggled])
        if info.expanded is not None:
            node.set_expanded(info.expanded)
        if info.selected is not None:
            node.set_selected(info.selected)
        if info.modal:
            node.set_modal()
        if info.hidden:
            node.set_hidden()
        if info.read_only:
            node.set_read_only()
        if info.clips_children:
            node.set_clips_children()
        if info.live is not None:
            node.set_live(self._live[info.live])
        if info.position_in_set is not None:
            node.set_position_in_set(info.position_in_set)
        if info.size_of_set is not None:
            node.set_size_of_set(info.size_of_set)
        actions = self._actions
        for action in info.actions:
            node.add_action(actions[action])
        if children:
            node.set_children(list(children))
        return node

    def update(self, changes: list[Change], focus: int, *, full: bool,
               toolkit_version: str = "") -> Any:
        """A TreeUpdate of `changes` with the focus on node `focus` (a whole tree: `full`)."""
        ak = self._ak
        update = ak.TreeUpdate(focus)
        if full:
            tree = ak.Tree(WINDOW_ID)
            tree.toolkit_name = TOOLKIT_NAME
            if toolkit_version:
                tree.toolkit_version = toolkit_version
            update.tree = tree
        nodes = update.nodes
        for node_id, info, children in changes:
            nodes.append((node_id, self.node(info, children)))
        return update


__all__ = ["TOOLKIT_NAME", "NodeBuilder"]
