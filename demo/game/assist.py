"""The game's accessibility assists: what the Accessibility tab's settings do in play.

After the Game Accessibility Guidelines and Xbox's accessibility guidelines, each
setting of ``context.preferences`` (demo.game.preferences) has its piece here:

- `ui_scale` and `text_scale`: factors on every size and on every text size of the
  screens (`states.base.DemoScreen` and `states.look` read `scales`), exact through `Theme.scaled`;
- `high_contrast`: the bundled "high_contrast" theme on the renderer
  (`apply_theme`), the one the game started with back when it is turned off;
- `reduce_motion`: one key for the whole game, `guikit.anim.reduce_motion` where
  that package is (its tweens and transitions jump), and the orbs hold still
  and their glow stops pulsing (`orb_bob`, `orb_clock`; the camera has no bob or shake
  to stop);
- `hold_to_toggle`: a press of a movement key (or button) starts that movement and
  the next press stops it (`HoldToggle`), for players who cannot hold a key;
- `captions`: a caption in the HUD for each sound cue (`CAPTIONS`, `caption_for`);
- `safe_orb_colours`: the two kinds of orb in a blue / amber pair that stays apart in
  deuteranopia and protanopia (`orb_colours`);
- `screen_reader`: focus on the first control of each new screen
  (`focus_first_control`), and the HUD's score and time read on request.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Hashable
from typing import Any

from guikit.i18n import ntr, tr

logger = logging.getLogger(__name__)

ACCESSIBILITY_SETTINGS = ("ui_scale", "text_scale", "high_contrast", "reduce_motion",
                          "hold_to_toggle", "captions", "safe_orb_colours", "screen_reader")
"""The Accessibility tab's settings, in its order."""

HIGH_CONTRAST_THEME = "high_contrast"
"""The bundled theme the high-contrast setting draws with (guikit/data/themes/)."""

CAPTIONS: dict[str, Callable[..., str]] = {
    "pickup": lambda: tr("[orb collected]"),
    "warning": lambda n: ntr("[{n} second left]", "[{n} seconds left]", n),
}
"""The caption of each sound cue (demo.game.sound's effect names), in the current
language: "[orb collected]", "[10 seconds left]" (the warning takes the seconds, `n`)."""

CAPTION_SECONDS = 2.5
"""How long a caption stays in the HUD (a new one replaces it at once)."""

STANDARD_ORB_COLOURS = ("#59f2ff", "#ff8cf2")
"""(easy, hard) orbs: cyan and magenta, which deuteranopia draws almost alike."""
SAFE_ORB_COLOURS = ("#4dc3ff", "#ffb000")
"""(easy, hard) orbs with the colour-blind-safe setting: sky blue and amber (after Okabe
and Ito's palette), apart for normal vision, protanopia, deuteranopia and tritanopia."""
SAFE_MIN_DISTANCE = 40.0
"""The least CIEDE2000 distance the safe pair keeps under every simulated deficiency."""

ORB_BOB = 0.25
"""How far an orb bobs, in core radii (0 under reduce motion)."""


def preferences(context: Any) -> Any:
    """The context's Preferences (made with the defaults when it has none)."""
    from .settings_apply import preferences as prefs_of

    return prefs_of(context)


def enabled(context: Any, name: str) -> bool:
    """Whether the boolean setting `name` is on (False for a context without settings)."""
    prefs = getattr(context, "preferences", None)
    return bool(getattr(prefs, name, False))


# -- scale and theme -----------------------------------------------------------------------


def scales(context: Any = None) -> tuple[float, float]:
    """(UI scale, text scale) the screens draw with: the settings, 1 and 1 without any."""
    prefs = getattr(context, "preferences", None) if context is not None else _last_prefs[0]
    if prefs is None:
        return 1.0, 1.0
    return float(getattr(prefs, "ui_scale", 1.0)), float(getattr(prefs, "text_scale", 1.0))


_last_prefs: list[Any] = [None]


def remember_scales(context: Any) -> None:
    """Keep the context's settings as the ones `scales()` reads without a context (the
    screens' size helpers take a window height alone)."""
    _last_prefs[0] = getattr(context, "preferences", None)


def apply_theme(context: Any) -> None:
    """The high-contrast theme on the renderer, or the theme the game had before it."""
    from guikit.theme import Theme

    renderer = getattr(getattr(context, "app", None), "renderer", None)
    if renderer is None:
        return
    contrast = Theme.builtin(HIGH_CONTRAST_THEME)
    current = renderer.theme.base if hasattr(renderer.theme, "base") else renderer.theme
    if enabled(context, "high_contrast"):
        if current is not contrast:
            context.theme_before_contrast = current
            renderer.theme = contrast
    elif current is contrast:
        renderer.theme = getattr(context, "theme_before_contrast", None) or Theme.default()


# -- motion --------------------------------------------------------------------------------


def orb_bob(context: Any) -> float:
    """How far the orbs bob, in core radii: `ORB_BOB`, 0 under reduce motion."""
    return 0.0 if enabled(context, "reduce_motion") else ORB_BOB


def orb_clock(context: Any, clock: float) -> float:
    """The time the orbs' bob and glow pulse follow: the game's clock, or a standstill
    (0) under reduce motion, so nothing on screen moves or throbs by itself."""
    return 0.0 if enabled(context, "reduce_motion") else clock


# -- colours -------------------------------------------------------------------------------


def orb_colours(context: Any) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """(easy, hard) orb colours as linear-free RGB floats 0..1, as the setting chooses."""
    from guikit.accessibility.colour import rgba

    pair = SAFE_ORB_COLOURS if enabled(context, "safe_orb_colours") else STANDARD_ORB_COLOURS
    easy, hard = (rgba(colour)[:3] for colour in pair)
    return easy, hard


# -- captions ------------------------------------------------------------------------------


def caption_for(cue: str, **detail: Any) -> str:
    """The caption of sound cue `cue` in the current language ("" for a cue without one).

    Raises:
        ValueError: when the caption needs a detail that is not given (naming it).
    """
    caption = CAPTIONS.get(cue)
    if caption is None:
        return ""
    try:
        return caption(**detail)
    except TypeError as error:
        raise ValueError(f"the caption of cue {cue!r} does not take {sorted(detail)} "
                         f"({error})") from None


# -- hold to toggle ------------------------------------------------------------------------


class HoldToggle:
    """Held inputs that a press latches and the next press lets go.

    The game reads `held` (its set of keys or buttons down). With `active()` False
    a press adds and a release removes, as a held key does. With it True, an input
    `latches(input)` says is a movement one toggles on each press and ignores its
    release; pressing it while its opposite (`opposite(input)`) is latched stops the
    opposite instead of adding to it, so a player reverses with one press. Other
    inputs stay held ones.

    Args:
        held: the set the game reads (changed in place).
        active: whether hold-to-toggle is on now.
        latches: whether an input toggles (a movement key or button).
        opposite: the inputs that move the other way along the same axis.
    """

    def __init__(self, held: set[Any], active: Callable[[], bool],
                 latches: Callable[[Hashable], bool],
                 opposite: Callable[[Hashable], tuple[Hashable, ...]]) -> None:
        self.held = held
        self._active = active
        self._latches = latches
        self._opposite = opposite

    def press(self, item: Hashable, *, repeat: bool = False) -> None:
        """An input pressed; a key's auto-repeat (`repeat`) toggles nothing."""
        if not (self._active() and self._latches(item)):
            self.held.add(item)
            return
        if repeat:
            return
        if item in self.held:
            self.held.discard(item)
            return
        others = [other for other in self._opposite(item) if other in self.held]
        if others:
            self.held.difference_update(others)
        else:
            self.held.add(item)

    def release(self, item: Hashable) -> None:
        """An input let go."""
        if not (self._active() and self._latches(item)):
            self.held.discard(item)


def movement_toggle(held: set[Any], context: Any, bindings: Any) -> HoldToggle:
    """A HoldToggle over `held` for the demo's movement actions (the bound keys and buttons
    of Move Forward/Back/Left/Right/Up/Down), on while the setting is."""
    from .actions import Action

    pairs = {Action.MOVE_FORWARD: Action.MOVE_BACK, Action.MOVE_LEFT: Action.MOVE_RIGHT,
             Action.MOVE_UP: Action.MOVE_DOWN}
    pairs.update({minus: plus for plus, minus in list(pairs.items())})

    def action_of(item: Hashable) -> Any:
        action = bindings.action_for(item)
        return action if action in pairs else None

    def opposite(item: Hashable) -> tuple[Hashable, ...]:
        action = action_of(item)
        if action is None:
            return ()
        return tuple(bound for bound in held if action_of(bound) is pairs[action])

    return HoldToggle(held, lambda: enabled(context, "hold_to_toggle"),
                      lambda item: action_of(item) is not None, opposite)


# -- screen reader -------------------------------------------------------------------------


def focus_first_control(state: Any) -> Any:
    """Give the focus to the first control of `state`'s screen (in tab order); returns it,
    or None when the screen has none."""
    from guikit.gui.focus import tab_target

    roots = getattr(state, "widget_roots", None)
    for root in roots() if callable(roots) else ():
        first = tab_target(root, None, 1)
        if first is not None:
            first.grab_focus()
            return first
    return None


def first_focus(factory: Callable[..., Any]) -> Callable[..., Any]:
    """`factory` (a state's) that, in screen-reader mode, focuses the first control of
    the screen it builds."""

    def build(stack: Any, context: Any, **kwargs: Any) -> Any:
        state = factory(stack, context, **kwargs)
        if enabled(context, "screen_reader"):
            focus_first_control(state)
        return state

    build.__name__ = getattr(factory, "__name__", "build")
    return build


def announce(context: Any, text: str) -> bool:
    """Have a screen reader say `text` now (polite); False when none is listening."""
    bridge = getattr(getattr(context, "app", None), "accessibility", None)
    if bridge is None or not text:
        return False
    bridge.announce(text)
    return True


__all__ = ["ACCESSIBILITY_SETTINGS", "CAPTIONS", "CAPTION_SECONDS", "HIGH_CONTRAST_THEME",
           "ORB_BOB", "SAFE_MIN_DISTANCE", "SAFE_ORB_COLOURS", "STANDARD_ORB_COLOURS",
           "HoldToggle", "announce", "apply_theme", "caption_for", "enabled",
           "first_focus", "focus_first_control", "movement_toggle", "orb_bob", "orb_clock",
           "orb_colours",
           "preferences", "remember_scales", "scales"]
