"""A private desktop accessibility stack for tests, and a screen reader's view of it.

`AccessibilityBus` starts what a Linux desktop session has and a test machine
lacks: a D-Bus session bus of its own (``dbus-daemon --session``), with a
temporary HOME and XDG folders and ``GSETTINGS_BACKEND=memory`` so that nothing
reaches the user's dconf. Turning accessibility on sets the session bus's
``org.a11y.Status.IsEnabled``, which D-Bus answers by starting the AT-SPI bus
launcher and, on the AT-SPI bus, the registry (Debian's at-spi2-core).

`AtspiReader` is the screen reader's side: plain D-Bus calls over jeepney from
this process to the applications the registry lists (names, roles, states,
values, extents, actions), the calls Orca makes.

The app under test runs in another process (`AccessibilityBus.environment()`
gives it the private bus), because AccessKit's adapter connects to the session
bus once per process, at its first Adapter.

A missing dbus-daemon or at-spi2-core raises `StackUnavailableError`: the tests fail
with that message, they never skip (`apt-get install -y dbus at-spi2-core`).
"""

from __future__ import annotations

import collections
import contextlib
import os
import shutil
import signal
import subprocess
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from jeepney import (
    DBusAddress,
    DBusErrorResponse,
    MatchRule,
    Properties,
    message_bus,
    new_method_call,
)
from jeepney.io.blocking import DBusConnection, open_dbus_connection

LAUNCHER = Path("/usr/libexec/at-spi-bus-launcher")
REGISTRY = Path("/usr/libexec/at-spi2-registryd")
SESSION_CONF = Path("/usr/share/dbus-1/session.conf")

ATSPI_ROOT = "/org/a11y/atspi/accessible/root"
ACCESSIBLE = "org.a11y.atspi.Accessible"
# AT-SPI's role names by number (AtspiRole, atspi-constants.h): AccessKit answers GetRole,
# not GetRoleName, so a reader names roles itself, as libatspi does.
ROLE_NAMES = (
    "invalid", "accelerator label", "alert", "animation", "arrow", "calendar", "canvas",
    "check box", "check menu item", "color chooser", "column header", "combo box",
    "date editor", "desktop icon", "desktop frame", "dial", "dialog", "directory pane",
    "drawing area", "file chooser", "filler", "focus traversable", "font chooser", "frame",
    "glass pane", "html container", "icon", "image", "internal frame", "label", "layered pane",
    "list", "list item", "menu", "menu bar", "menu item", "option pane", "page tab",
    "page tab list", "panel", "password text", "popup menu", "progress bar", "push button",
    "radio button", "radio menu item", "root pane", "row header", "scroll bar", "scroll pane",
    "separator", "slider", "spin button", "split pane", "status bar", "table", "table cell",
    "table column header", "table row header", "tearoff menu item", "terminal", "text",
    "toggle button", "tool bar", "tool tip", "tree", "tree table", "unknown", "viewport",
    "window", "extended", "header", "footer", "paragraph", "ruler", "application",
    "autocomplete", "editbar", "embedded", "entry", "chart", "caption", "document frame",
    "heading", "page", "section", "redundant object", "form", "link", "input method window",
    "table row", "tree item", "document spreadsheet", "document presentation", "document text",
    "document web", "document email", "comment", "list box", "grouping", "image map",
    "notification", "info bar", "level bar", "title bar", "block quote", "audio", "video",
    "definition", "article", "landmark", "log", "marquee", "math", "rating", "timer", "static",
    "math fraction", "math root", "subscript", "superscript", "description list",
    "description term", "description value", "footnote", "content deletion",
    "content insertion", "mark", "suggestion", "push button menu",
)
# AtspiStateType names by bit number.
STATE_NAMES = (
    "invalid", "active", "armed", "busy", "checked", "collapsed", "defunct", "editable",
    "enabled", "expandable", "expanded", "focusable", "focused", "has-tooltip", "horizontal",
    "iconified", "modal", "multi-line", "multiselectable", "opaque", "pressed", "resizable",
    "selectable", "selected", "sensitive", "showing", "single-line", "stale", "transient",
    "vertical", "visible", "manages-descendants", "indeterminate", "required", "truncated",
    "animated", "invalid-entry", "supports-autocompletion", "selectable-text", "is-default",
    "visited", "checkable", "has-popup", "read-only",
)


class StackUnavailableError(RuntimeError):
    """The session bus or the AT-SPI bus could not be started."""


def _require(path: Path, package: str) -> None:
    if not path.exists():
        raise StackUnavailableError(f"{path} is missing: install Debian's {package} "
                               f"(apt-get install -y {package})")


class AccessibilityBus:
    """A private D-Bus session with the AT-SPI bus behind it; `close()` ends it all."""

    def __init__(self) -> None:
        _require(Path(shutil.which("dbus-daemon") or "/usr/bin/dbus-daemon"), "dbus")
        _require(LAUNCHER, "at-spi2-core")
        _require(REGISTRY, "at-spi2-core")
        self._home = tempfile.TemporaryDirectory(prefix="guikit-a11y-")
        home = Path(self._home.name)
        runtime = home / "run"
        for sub in ("config", "cache", "data", "run"):
            (home / sub).mkdir(mode=0o700)
        self._env = {
            "HOME": str(home),
            "XDG_CONFIG_HOME": str(home / "config"),
            "XDG_CACHE_HOME": str(home / "cache"),
            "XDG_DATA_HOME": str(home / "data"),
            "XDG_RUNTIME_DIR": str(runtime),
            "GSETTINGS_BACKEND": "memory",
            "NO_AT_BRIDGE": "1",
        }
        conf = ["--config-file", str(SESSION_CONF)] if SESSION_CONF.exists() else ["--session"]
        env = {**os.environ, **self._env}
        env.pop("DBUS_SESSION_BUS_ADDRESS", None)
        env.pop("AT_SPI_BUS_ADDRESS", None)
        try:
            self._daemon = subprocess.Popen(
                ["dbus-daemon", *conf, "--nofork", "--nopidfile", "--print-address=1"],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                start_new_session=True)
        except OSError as error:
            raise StackUnavailableError(f"dbus-daemon could not start: {error}") from error
        line = self._daemon.stdout.readline().decode().strip() if self._daemon.stdout else ""
        if not line:
            error = self._daemon.stderr.read().decode() if self._daemon.stderr else ""
            self._daemon.kill()
            raise StackUnavailableError(f"dbus-daemon printed no address: {error.strip()}")
        self.address = line
        self._env["DBUS_SESSION_BUS_ADDRESS"] = line
        self._session: DBusConnection | None = None

    def environment(self, base: dict[str, str] | None = None) -> dict[str, str]:
        """`base` (default os.environ) with the private session's variables."""
        env = dict(os.environ if base is None else base)
        env.pop("AT_SPI_BUS_ADDRESS", None)
        env.update(self._env)
        return env

    @property
    def session(self) -> DBusConnection:
        """A connection of this process to the private session bus."""
        if self._session is None:
            self._session = open_dbus_connection(self.address)
        return self._session

    def set_enabled(self, enabled: bool, *, timeout: float = 10.0) -> None:
        """Set org.a11y.Status.IsEnabled (starting the AT-SPI bus launcher on first use)."""
        status = DBusAddress("/org/a11y/bus", bus_name="org.a11y.Bus",
                             interface="org.a11y.Status")
        message = Properties(status).set("IsEnabled", "b", enabled)
        try:
            reply = self.session.send_and_get_reply(message, timeout=timeout)
        except (DBusErrorResponse, TimeoutError, OSError) as error:
            raise StackUnavailableError(f"the AT-SPI bus launcher did not answer: {error}") \
                from error
        if reply.header.message_type.name == "error":
            raise StackUnavailableError(f"setting IsEnabled failed: {reply.body}")

    def atspi_address(self, *, timeout: float = 10.0) -> str:
        """The AT-SPI bus's address (org.a11y.Bus.GetAddress)."""
        bus = DBusAddress("/org/a11y/bus", bus_name="org.a11y.Bus", interface="org.a11y.Bus")
        try:
            reply = self.session.send_and_get_reply(new_method_call(bus, "GetAddress"),
                                                    timeout=timeout)
        except (DBusErrorResponse, TimeoutError, OSError) as error:
            raise StackUnavailableError(f"the AT-SPI bus gave no address: {error}") from error
        return reply.body[0]

    def reader(self) -> AtspiReader:
        """A screen reader's connection to the AT-SPI bus (accessibility must be on)."""
        return AtspiReader(open_dbus_connection(self.atspi_address()))

    def close(self) -> None:
        """Stop the session bus and everything D-Bus started on it; safe to call twice."""
        if self._session is not None:
            self._session.close()
            self._session = None
        daemon = getattr(self, "_daemon", None)
        if daemon is not None and daemon.poll() is None:
            # The launcher, the AT-SPI bus and the registry were started by this daemon,
            # in its session: end the whole process group, then the daemon.
            for group_signal in (signal.SIGTERM, signal.SIGKILL):
                try:
                    os.killpg(daemon.pid, group_signal)
                except ProcessLookupError:
                    break
                try:
                    daemon.wait(timeout=2)
                    break
                except subprocess.TimeoutExpired:
                    continue
        self._kill_launched()
        self._home.cleanup()

    def _kill_launched(self) -> None:
        # Bus-activated services run in their own sessions; find them by our HOME.
        marker = f"HOME={self._env['HOME']}".encode()
        for proc in Path("/proc").iterdir():
            if not proc.name.isdigit():
                continue
            try:
                environ = (proc / "environ").read_bytes()
            except OSError:
                continue
            if marker in environ.split(b"\0"):
                with contextlib.suppress(ProcessLookupError):
                    os.kill(int(proc.name), signal.SIGKILL)

    def __enter__(self) -> AccessibilityBus:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@dataclass
class AccessibleNode:
    """One accessible object as AT-SPI reports it."""

    bus_name: str
    path: str
    role: int
    role_name: str
    name: str
    description: str
    states: set[str]
    interfaces: set[str]
    children: list[AccessibleNode] = field(default_factory=list)
    value: tuple[float, float, float] | None = None  # (current, minimum, maximum)
    extents: tuple[int, int, int, int] | None = None

    def walk(self) -> Iterator[AccessibleNode]:
        """This node and every descendant, depth first."""
        yield self
        for child in self.children:
            yield from child.walk()

    def find(self, role_name: str, name: str | None = None) -> AccessibleNode:
        """The first node below with `role_name` (and `name`); KeyError when none."""
        for node in self.walk():
            if node.role_name == role_name and (name is None or node.name == name):
                return node
        raise KeyError(f"no {role_name!r} named {name!r} in:\n{self.transcript()}")

    def find_all(self, role_name: str) -> list[AccessibleNode]:
        """Every node below with `role_name`."""
        return [node for node in self.walk() if node.role_name == role_name]

    def transcript(self, depth: int = 0, *, extents: bool = False) -> str:
        """An indented listing: role, name, states and value, as a screen reader sees them
        (with each object's window-relative extents x, y, width, height: `extents`)."""
        parts = [f"{'  ' * depth}[{self.role_name}] {self.name!r}"]
        if self.description:
            parts.append(f"description={self.description!r}")
        if self.value is not None:
            current, low, high = self.value
            parts.append(f"value={current:g} range={low:g}..{high:g}")
        shown = sorted(self.states & {"focused", "checked", "selected", "expanded", "modal"})
        if "enabled" not in self.states and self.role_name not in {"application", "window"}:
            shown.append("disabled")
        if shown:
            parts.append("{" + ", ".join(shown) + "}")
        if extents and self.extents is not None and self.role_name != "application":
            parts.append("at ({}, {}) {}x{}".format(*self.extents))
        lines = [" ".join(parts)]
        lines.extend(child.transcript(depth + 1, extents=extents) for child in self.children)
        return "\n".join(lines)


class AtspiReader:
    """Reads applications and their accessible trees from the AT-SPI bus."""

    def __init__(self, connection: DBusConnection) -> None:
        self.connection = connection

    def close(self) -> None:
        """Drop the connection (as a screen reader that quits does)."""
        self.connection.close()

    def _call(self, bus_name: str, path: str, interface: str, method: str,
              signature: str | None = None, body: tuple = (), timeout: float = 5.0) -> tuple:
        address = DBusAddress(path, bus_name=bus_name, interface=interface)
        message = new_method_call(address, method, signature, body)
        reply = self.connection.send_and_get_reply(message, timeout=timeout)
        if reply.header.message_type.name == "error":
            raise DBusErrorResponse(reply)
        return reply.body

    def _property(self, bus_name: str, path: str, interface: str, name: str) -> object:
        address = DBusAddress(path, bus_name=bus_name, interface=interface)
        reply = self.connection.send_and_get_reply(Properties(address).get(name), timeout=5.0)
        if reply.header.message_type.name == "error":
            raise DBusErrorResponse(reply)
        return reply.body[0][1]

    def applications(self) -> list[tuple[str, str]]:
        """(bus name, path) of every application the registry lists."""
        children = self._call("org.a11y.atspi.Registry", ATSPI_ROOT, ACCESSIBLE, "GetChildren")
        return [tuple(child) for child in children[0]]

    def application_named(self, name: str, *, timeout: float = 10.0) -> AccessibleNode:
        """Wait for an application whose window is named `name`; its whole tree."""
        deadline = time.monotonic() + timeout
        seen: list[str] = []
        while True:
            seen = []
            for bus_name, path in self.applications():
                try:
                    app = self.read(bus_name, path)
                except (DBusErrorResponse, TimeoutError):
                    continue
                seen.extend(child.name for child in app.children)
                if any(child.name == name for child in app.children):
                    return app
            if time.monotonic() > deadline:
                raise TimeoutError(f"no application with a window {name!r} appeared "
                                   f"(windows seen: {seen})")
            time.sleep(0.05)

    def node(self, bus_name: str, path: str) -> AccessibleNode:
        """One object, without its children."""
        role = int(self._call(bus_name, path, ACCESSIBLE, "GetRole")[0])
        role_name = ROLE_NAMES[role] if 0 <= role < len(ROLE_NAMES) else f"role {role}"
        name = str(self._property(bus_name, path, ACCESSIBLE, "Name"))
        description = str(self._property(bus_name, path, ACCESSIBLE, "Description"))
        words = self._call(bus_name, path, ACCESSIBLE, "GetState")[0]
        states = {state for bit, state in enumerate(STATE_NAMES)
                  if (words[bit // 32] >> (bit % 32)) & 1}
        interfaces = set(self._call(bus_name, path, ACCESSIBLE, "GetInterfaces")[0])
        node = AccessibleNode(bus_name, path, role, role_name, name, description, states,
                              interfaces)
        if "org.a11y.atspi.Value" in interfaces:
            value = "org.a11y.atspi.Value"
            node.value = tuple(float(self._property(bus_name, path, value, key))  # type: ignore[assignment]
                               for key in ("CurrentValue", "MinimumValue", "MaximumValue"))
        if "org.a11y.atspi.Component" in interfaces:
            # Coordinate type 1: relative to the window.
            extents = self._call(bus_name, path, "org.a11y.atspi.Component", "GetExtents",
                                 "u", (1,))[0]
            node.extents = tuple(int(v) for v in extents)  # type: ignore[assignment]
        return node

    def read(self, bus_name: str, path: str = ATSPI_ROOT, *, limit: int = 5000) -> AccessibleNode:
        """An object and every descendant (at most `limit` objects)."""
        root = self.node(bus_name, path)
        stack = [root]
        count = 1
        while stack:
            parent = stack.pop()
            children = self._call(parent.bus_name, parent.path, ACCESSIBLE, "GetChildren")[0]
            for child_bus, child_path in children:
                count += 1
                if count > limit:
                    raise RuntimeError(f"more than {limit} accessible objects")
                child = self.node(child_bus, child_path)
                parent.children.append(child)
                stack.append(child)
        return root

    def listen(self, interface: str, member: str) -> None:
        """Receive the AT-SPI event signals `interface`.`member` (see `next_event`)."""
        rule = MatchRule(type="signal", interface=interface, member=member)
        bus = message_bus
        reply = self.connection.send_and_get_reply(bus.AddMatch(rule), timeout=5.0)
        if reply.header.message_type.name == "error":
            raise DBusErrorResponse(reply)
        self._events: collections.deque = getattr(self, "_events", collections.deque())
        self._handles = getattr(self, "_handles", [])
        self._handles.append(self.connection.filter(rule, queue=self._events))

    def next_event(self, *, timeout: float = 10.0) -> tuple:
        """The body of the next event signal asked for with `listen`."""
        return self.connection.recv_until_filtered(self._events, timeout=timeout).body

    def do_action(self, node: AccessibleNode, index: int = 0) -> bool:
        """Invoke an object's action (0: its default action, "click")."""
        return bool(self._call(node.bus_name, node.path, "org.a11y.atspi.Action", "DoAction",
                               "i", (index,))[0])

    def action_names(self, node: AccessibleNode) -> list[str]:
        """The names of an object's actions."""
        count = int(self._property(node.bus_name, node.path, "org.a11y.atspi.Action",
                                   "NActions"))
        return [str(self._call(node.bus_name, node.path, "org.a11y.atspi.Action",
                               "GetName", "i", (i,))[0]) for i in range(count)]

    def grab_focus(self, node: AccessibleNode) -> bool:
        """Ask for the focus to move to an object (Component.GrabFocus)."""
        return bool(self._call(node.bus_name, node.path, "org.a11y.atspi.Component",
                               "GrabFocus")[0])

    def set_value(self, node: AccessibleNode, value: float) -> None:
        """Set an object's current value (Value.CurrentValue)."""
        address = DBusAddress(node.path, bus_name=node.bus_name,
                              interface="org.a11y.atspi.Value")
        message = Properties(address).set("CurrentValue", "d", float(value))
        reply = self.connection.send_and_get_reply(message, timeout=5.0)
        if reply.header.message_type.name == "error":
            raise DBusErrorResponse(reply)

    def wait_for(self, bus_name: str, predicate, *, timeout: float = 10.0,
                 what: str = "the tree to change") -> AccessibleNode:
        """Re-read the application until `predicate(tree)` holds; the tree then."""
        deadline = time.monotonic() + timeout
        while True:
            try:
                tree = self.read(bus_name)
                if predicate(tree):
                    return tree
            except (DBusErrorResponse, TimeoutError, KeyError):
                tree = None
            if time.monotonic() > deadline:
                shown = tree.transcript() if tree is not None else "(unreadable)"
                raise TimeoutError(f"timed out waiting for {what}; the tree:\n{shown}")
            time.sleep(0.05)
