"""The "loadout" screen, between Play and the round: three of six perks into three slots.

Everything here is drag and drop (`guikit.gui.drag`), by any of the three inputs:

- the mouse drags a perk card into a slot, a slot's perk into another slot (they
  move or swap), or a slot's perk back onto the cards (the slot empties);
- the keyboard and a gamepad focus a card or a slot (arrows, D-pad), pick it up with
  Return / A, move it between the slots with the arrows or Tab, drop it with Return /
  A and put it back with Escape / B.

A perk is in one slot at most: a card already slotted is refused by the other slots
(the slot shakes; drag the slot itself to move it). A perk eases into its slot from
where it was dropped. Start (focused first, so Return goes straight on with the
saved choice) plays with what is chosen (up to three; a new player has none, and a
round without perks is the plain game); Back and Escape return to the menu. Every change is
saved at once (`demo.game.perks.save_loadout`, beside the settings) and kept in
``context.loadout``, which the round reads.
"""

from __future__ import annotations

import logging
import math
import weakref
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from guikit import Button, Grid, HBox, Label, Spacer, anim, i18n
from guikit.gui.component import Component
from guikit.gui.drag import drop_hint, is_dragged
from guikit.gui.kit import draw_box
from guikit.i18n import Msg, tr
from guikit.input.actions import UIAction, is_press
from guikit.input.events import ControllerButtonPressed, Event, KeyPressed, Resized

from . import ids, look
from .base import DemoScreen
from .logic import perks, sound

logger = logging.getLogger(__name__)

SETTLE_SECONDS = 0.28
"""How long a dropped perk takes to ease into its slot."""
SHAKE_PIXELS = 9.0
SHAKE_STEPS = (1.0, -0.8, 0.55, -0.3, 0.0)
"""A refused drop's shake: the slot's offset, as fractions of SHAKE_PIXELS, in turn."""
SHAKE_STEP_SECONDS = 0.045
DESIGN_WIDTH = 1000
"""The width the screen is designed in: three 300-pixel cards, their two 16-pixel gaps and a
margin either side; a narrower window scales the screen down to it."""
REFUSE_COLOR = (1.0, 0.36, 0.30, 1.0)
CARD_FILL = (0.10, 0.12, 0.18, 0.92)
CARD_FOCUS = (0.18, 0.21, 0.30, 0.96)
SLOT_FILL = (0.06, 0.07, 0.11, 0.85)


@dataclass(frozen=True)
class PerkDrag:
    """What a drag on this screen carries: a perk, and the slot it comes from (None: a card)."""

    perk_id: str
    from_slot: int | None = None

    def __str__(self) -> str:
        return tr(perks.PERK_BY_ID[self.perk_id].name)


def _text(renderer: Any, text: str, at: tuple[float, float], size: int, color: Any,
          font: Any) -> None:
    renderer.text(text, (round(at[0]), round(at[1])), font=font, size=size, color=color)


class PerkChip(Component):
    """What follows the pointer during a drag: the perk's name on its colour."""

    def __init__(self, perk: perks.Perk, size: tuple[float, float], text_size: int,
                 font: Any) -> None:
        super().__init__(size=size)
        self.perk = perk
        self.text_size = text_size
        self.font = font

    @property
    def is_selectable(self) -> bool:
        return False

    def draw(self, renderer: Any) -> None:
        x, y = self.position
        width, height = self.size
        draw_box(renderer, (x, y, width, height), self.perk.color, radius=8)
        name = tr(self.perk.name)
        text_width, text_height = renderer.measure(name, self.font, self.text_size)
        _text(renderer, name, (x + (width - text_width) / 2,
                                         y + (height - text_height) / 2),
              self.text_size, (0.05, 0.05, 0.08, 1.0), self.font)


class _PerkWidget(Component):
    """What cards and slots share: the screen they belong to, focus and a perk's chip."""

    def __init__(self, screen: LoadoutScreen) -> None:
        super().__init__()
        # Weak: the screen holds its widgets, and a popped screen must free at once.
        self._screen = weakref.ref(screen)

    @property
    def screen(self) -> LoadoutScreen:
        """The Loadout screen the widget belongs to."""
        screen = self._screen()
        if screen is None:
            raise RuntimeError(f"{self!r} outlived its Loadout screen")
        return screen

    @property
    def is_selectable(self) -> bool:
        return True

    def drag_preview(self, data: Any) -> Component | None:
        screen = self.screen
        return PerkChip(perks.PERK_BY_ID[data.perk_id], screen.chip_size, screen.px(18),
                        look.font(screen.context, bold=True))

    def drop_refused(self, data: Any) -> None:
        self.screen.shake(self)

    def measure(self, theme: Any) -> tuple[float, float]:
        return self.screen.card_size


class PerkCard(_PerkWidget):
    """One of the six perks: its name, what it does, and the slot it is in (if any)."""

    skipped_when_refusing = True  # the keys move a card's perk between the slots only

    def __init__(self, screen: LoadoutScreen, perk: perks.Perk) -> None:
        super().__init__(screen)
        self.perk = perk
        # A screen reader hears the card as a button: its perk, what it does, its slot.
        self.accessible_role = "button"
        self.name_for_readers()

    def name_for_readers(self) -> None:
        """The card's accessible name and description, in the current language."""
        slot = self.screen.loadout.slot_of(self.perk.id)
        name = tr(self.perk.name)
        where = "" if slot is None else ", " + tr("In slot {n}", n=slot + 1)
        self.accessible_name = name + where
        self.accessible_description = tr(self.perk.summary)

    def drag_data(self, position: tuple[float, float]) -> Any:
        return PerkDrag(self.perk.id)

    def can_drop(self, data: Any, position: tuple[float, float]) -> bool:
        # A slot's perk dropped back on the cards leaves its slot.
        return isinstance(data, PerkDrag) and data.from_slot is not None

    def drop(self, data: Any, position: tuple[float, float]) -> None:
        self.screen.clear_slot(data.from_slot)

    def draw(self, renderer: Any) -> None:
        screen = self.screen
        x, y = self.position
        width, height = self.size
        slot = screen.loadout.slot_of(self.perk.id)
        hint = drop_hint(self)
        focused = self.is_selected or self.hovered
        fill = CARD_FOCUS if focused else CARD_FILL
        border = screen.colors.accent if (focused or hint == "accept") else None
        alpha = 0.35 if is_dragged(self) else 1.0
        rtl = self.is_layout_rtl  # the stripe and the text start at the right

        def start(text_width: float) -> float:
            return x + width - pad - text_width if rtl else x + pad

        def end(text_width: float) -> float:
            return x + pad if rtl else x + width - pad - text_width

        with renderer.effect(opacity=alpha):
            draw_box(renderer, (x, y, width, height), fill, border=border,
                     border_width=max(1, screen.px(2)), radius=screen.px(10))
            stripe = screen.px(8)
            draw_box(renderer, (x + width - stripe if rtl else x, y, stripe, height),
                     self.perk.color, radius=screen.px(4))
            pad = screen.px(16)
            bold, regular = look.font(screen.context, True), look.font(screen.context)
            for text, top, size, color, font in (
                    (tr(self.perk.name), 12, 21, screen.colors.heading, bold),
                    (tr(self.perk.summary), 44, 15, screen.colors.subtle, regular)):
                text_width, _ = renderer.measure(text, font, screen.px(size))
                _text(renderer, text, (start(text_width), y + screen.px(top)), screen.px(size),
                      color, font)
            if slot is not None:
                tag = tr("In slot {n}", n=slot + 1)
                tag_width, _ = renderer.measure(tag, regular, screen.px(14))
                _text(renderer, tag, (end(tag_width), y + screen.px(14)),
                      screen.px(14), screen.colors.accent, regular)


class PerkSlot(_PerkWidget):
    """One of the three slots: empty, or holding a perk (which can be dragged out)."""

    def __init__(self, screen: LoadoutScreen, index: int) -> None:
        super().__init__(screen)
        self.index = index
        self.accessible_role = "button"
        self.name_for_readers()

    def name_for_readers(self) -> None:
        """The slot's accessible name: its number and the perk in it (or empty)."""
        perk = self.perk
        held = tr("Empty") if perk is None else tr(perk.name)
        self.accessible_name = tr("Slot {n}", n=self.index + 1) + ": " + held

    @property
    def perk(self) -> perks.Perk | None:
        """The perk in the slot, or None."""
        perk_id = self.screen.loadout.slots[self.index]
        return None if perk_id is None else perks.PERK_BY_ID[perk_id]

    def drag_data(self, position: tuple[float, float]) -> Any:
        perk = self.perk
        return None if perk is None else PerkDrag(perk.id, self.index)

    def can_drop(self, data: Any, position: tuple[float, float]) -> bool:
        if not isinstance(data, PerkDrag):
            return False
        if data.from_slot is not None:
            return data.from_slot != self.index  # slot to slot: the two move or swap
        return self.screen.loadout.slot_of(data.perk_id) is None  # a perk fills one slot

    def drop(self, data: Any, position: tuple[float, float]) -> None:
        self.screen.put(self.index, data, position)

    def draw(self, renderer: Any) -> None:
        screen = self.screen
        x, y = self.position
        width, height = self.size
        hint = drop_hint(self)
        focused = self.is_selected or self.hovered
        border = (REFUSE_COLOR if hint == "refuse" else screen.colors.accent
                  if hint == "accept" or focused else screen.colors.subtle)
        perk = self.perk
        regular = look.font(screen.context)
        draw_box(renderer, (x, y, width, height), SLOT_FILL, border=border,
                 border_width=max(1, screen.px(3 if hint or focused else 1)),
                 radius=screen.px(12))
        label = tr("Slot {n}", n=self.index + 1)
        label_width, _ = renderer.measure(label, regular, screen.px(14))
        left = x + width - screen.px(14) - label_width if self.is_layout_rtl \
            else x + screen.px(14)
        _text(renderer, label, (left, y + screen.px(10)), screen.px(14), screen.colors.subtle,
              regular)
        if perk is None:
            empty = tr("Empty")
            text_width, _ = renderer.measure(empty, regular, screen.px(18))
            _text(renderer, empty, (x + (width - text_width) / 2, y + height / 2 - screen.px(6)),
                  screen.px(18), screen.colors.subtle, regular)
            return
        alpha = 0.35 if is_dragged(self) else 1.0
        chip_w, chip_h = screen.chip_size
        with renderer.effect(opacity=alpha):
            chip = (x + (width - chip_w) / 2, y + height - chip_h - screen.px(12), chip_w, chip_h)
            draw_box(renderer, chip, perk.color, radius=screen.px(8))
            bold = look.font(screen.context, True)
            name = tr(perk.name)
            text_width, text_height = renderer.measure(name, bold, screen.px(18))
            _text(renderer, name, (chip[0] + (chip_w - text_width) / 2,
                                        chip[1] + (chip_h - text_height) / 2),
                  screen.px(18), (0.05, 0.05, 0.08, 1.0), bold)


class LoadoutScreen(DemoScreen):
    """Choose the round's three perks (see the module docstring).

    Attributes:
        cards: the six PerkCards, in `demo.game.perks.PERKS` order.
        slots: the three PerkSlots.
        start_button, back_button: the screen's buttons.
    """

    def build(self) -> None:
        context = self.context
        self.loadout: perks.Loadout = getattr(context, "loadout", None) or perks.DEFAULT_LOADOUT
        context.loadout = self.loadout
        self.heading = self.root.pack(look.heading(context, Msg("Loadout")))
        self.hint = self.root.pack(look.heading(context, Msg("Drag three perks into the slots"),
                                                color="subtle", bold=False))
        self._gap1 = self.root.pack(Spacer())
        self.card_grid = self.root.pack(Grid(3))
        self.cards = [self.card_grid.pack(PerkCard(self, perk)) for perk in perks.PERKS]
        self._gap2 = self.root.pack(Spacer())
        self.slot_row = self.root.pack(HBox())
        self.slots = [self.slot_row.pack(PerkSlot(self, index)) for index in range(perks.SLOTS)]
        self._gap3 = self.root.pack(Spacer())
        self.button_row = self.root.pack(HBox())
        self.back_button = self.button_row.pack(Button(Msg("Back"), on_click=self.back))
        self.start_button = self.button_row.pack(Button(Msg("Start"), on_click=self.start))
        self.notice = self.root.pack(Label("", color=self.colors.accent))
        self._refresh()
        self.start_button.grab_focus()
        # The cards and slots draw their text themselves: a new language redraws them.
        self._language_hook = i18n.on_language_change(self._language_changed)

    def _language_changed(self, _language: str) -> None:
        self._redraw_perks()

    def scale_for(self, size: tuple[int, int]) -> float:
        """By the height as every demo screen, but no more than the width holds: the
        three cards side by side need `DESIGN_WIDTH` design pixels (a tall, narrow window
        scaled by its height alone pushed the outer cards off its sides)."""
        by_width = size[0] / DESIGN_WIDTH
        step = self.scale_step
        if step > 0:
            by_width = round(math.floor(by_width / step) * step, 9)
        return max(self.min_scale, min(super().scale_for(size), by_width))

    @property
    def card_size(self) -> tuple[float, float]:
        """A card's (and a slot's) size at this window's scale."""
        return float(self.px(300)), float(self.px(84))

    @property
    def chip_size(self) -> tuple[float, float]:
        """The perk chip's size (in a slot, and under the pointer)."""
        return float(self.px(200)), float(self.px(36))

    def layout_for(self, size: tuple[int, int]) -> None:
        super().layout_for(size)
        self.heading.text_size = self.px(52)
        self.hint.text_size = self.px(18)
        self.notice.text_size = self.px(17)
        self.card_grid.spacing = (self.px(16), self.px(14))
        self.slot_row.spacing = self.px(16)
        self.button_row.spacing = self.px(20)
        for gap, height in ((self._gap1, 22), (self._gap2, 26), (self._gap3, 26)):
            gap.size = (1, self.px(height))
        for widget in (*self.cards, *self.slots):
            widget.invalidate_layout()
        for button in (self.back_button, self.start_button):
            button.text_size = self.px(21)
            button.size = (self.px(180), self.px(52))

    # -- the choice ------------------------------------------------------------------------

    def put(self, index: int, data: PerkDrag, position: tuple[float, float]) -> None:
        """Put the dragged perk in slot `index` (from another slot: move or swap), ease it in."""
        before = self.loadout
        self.loadout = before.put(index, data.perk_id)
        slot = self.slots[index]
        drag = self.gui.drag
        # From where the chip was let go to the slot: the chip eases the rest of the way.
        x, y = slot.absolute_position
        width, height = slot.size
        came_from = drag.pointer
        source = drag.source
        if not drag.by_pointer and source is not None:  # picked up by a key: from where it was
            sx, sy = source.absolute_position
            came_from = (sx + source.size[0] / 2, sy + source.size[1] / 2)
        start = (came_from[0] - (x + width / 2), came_from[1] - (y + height / 2))
        self._settle(slot, start)
        if data.from_slot is not None and before.slots[index] is not None:
            other = self.slots[data.from_slot]  # the swapped perk slides across
            ox, oy = other.absolute_position
            self._settle(other, (x - ox, y - oy))
        sound.play(self.context, "accept")
        self._changed()

    def clear_slot(self, index: int | None) -> None:
        """Empty slot `index` (a slot's perk dropped back on the cards)."""
        if index is None:
            return
        self.loadout = self.loadout.cleared(index)
        sound.play(self.context, "back")
        self._changed()

    def shake(self, widget: Component) -> None:
        """A refused drop: `widget` shakes from side to side."""
        sound.play(self.context, "warning")
        perk = getattr(self.gui.drag.data, "perk_id", None)
        slot = self.loadout.slot_of(perk) if perk else None
        if slot is not None:
            self.notice.text = Msg("{perk} is in slot {n} already",
                                   perk=Msg(perks.PERK_BY_ID[perk].name), n=slot + 1)
        anim.animator_for(widget).cancel_all(widget)
        steps = [anim.tween(widget, "offset", (SHAKE_PIXELS * share, 0.0), SHAKE_STEP_SECONDS,
                            ease="out_sine") for share in SHAKE_STEPS]
        anim.sequence(*steps)

    def _settle(self, widget: Component, start: tuple[float, float]) -> None:
        widget.offset = start
        anim.tween(widget, "offset", (0.0, 0.0), SETTLE_SECONDS, ease="out_back")

    def _changed(self) -> None:
        self.context.loadout = self.loadout
        self.notice.text = ""
        folder = _save_folder(self.context)
        if folder is not None:
            try:
                perks.save_loadout(self.loadout, folder)
            except OSError as error:
                logger.warning("could not save the loadout in %s: %s", folder, error)
                self.notice.text = Msg("The loadout could not be saved")
        self._refresh()

    def _refresh(self) -> None:
        chosen = len(self.loadout.perks)
        self.hint.text = (Msg("Drag three perks into the slots") if chosen < perks.SLOTS
                          else Msg("Ready: Start, or drag to change"))
        self._redraw_perks()

    def _redraw_perks(self) -> None:
        """After a change of the loadout or the language: each card and slot is drawn
        again, and tells screen readers its new name."""
        for widget in (*self.cards, *self.slots):
            widget.name_for_readers()
            widget.invalidate()

    # -- leaving ---------------------------------------------------------------------------

    def start(self) -> None:
        """Play a round with the perks chosen (fewer than three, or none, is allowed)."""
        self.request_stack_pop()
        # The first round of a session starts with the intro (which then starts it).
        first = not getattr(self.context, "intro_seen", False)
        self.request_stack_push(ids.INTRO if first else ids.GAME, "fade", look.FADE_SECONDS)

    def back(self) -> None:
        """Back to the menu."""
        sound.play(self.context, "back")
        self.request_stack_pop()
        self.request_stack_push(ids.MENU, look.BACK, look.SLIDE_SECONDS)

    def handle_event(self, event: Event) -> bool:
        """The tree first (a drag takes Escape to cancel itself); an Escape or B left over
        goes back to the menu."""
        if isinstance(event, Resized):
            return super().handle_event(event)
        consumed = self.route(event)
        if not consumed and isinstance(event, KeyPressed | ControllerButtonPressed) \
                and is_press(event) and not getattr(event, "repeat", False) \
                and self.gui.actions.action_for(event) is UIAction.CANCEL:
            self.back()
        return False


def _save_folder(context: Any) -> Path | None:
    path = getattr(context, "preferences_path", None)
    return None if path is None else Path(path).parent


__all__ = ["DESIGN_WIDTH", "LoadoutScreen", "PerkCard", "PerkChip", "PerkDrag", "PerkSlot"]
