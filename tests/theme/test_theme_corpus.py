"""Bad theme files: a corpus with the expected message of each, and random input.

Every file under tests/data/themes/ is wrong in one way; tests/data/themes/expected.json
holds the exact message its ThemeError must give ({file} and {folder} stand for its path
and folder; a trailing "..." matches the start only). Files under good/ must load.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from guikit.theme import Theme, ThemeError
from guikit.theme.source import decode, parse

CORPUS = Path(__file__).parents[1] / "data" / "themes"
EXPECTED: dict[str, str] = json.loads((CORPUS / "expected.json").read_text("utf-8"))
EXAMPLES = int(os.environ.get("GUIKIT_FUZZ_EXAMPLES", "150"))


def test_every_bad_file_has_an_expected_message_and_every_message_a_file() -> None:
    assert sorted(EXPECTED) == sorted(path.name for path in CORPUS.glob("*.toml"))


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_bad_theme_file_gives_its_expected_message(name: str) -> None:
    path = CORPUS / name
    with pytest.raises(ThemeError) as caught:
        Theme.load(path)
    message = str(caught.value)
    expected = EXPECTED[name].replace("{file}", str(path)).replace("{folder}", str(CORPUS))
    if expected.endswith("..."):
        assert message.startswith(expected[:-3]), message
    else:
        assert message == expected
    assert caught.value.file == str(path)


@pytest.mark.parametrize("path", sorted((CORPUS / "good").glob("*.toml")), ids=lambda p: p.name)
def test_good_files_load_a_byte_order_mark_included(path: Path) -> None:
    assert Theme.load(path).name == path.stem


def test_a_bom_file_reads_its_values() -> None:
    theme = Theme.load(CORPUS / "good" / "bom.toml")
    assert theme.label.color == pytest.approx((0x10 / 255, 0x20 / 255, 0x30 / 255, 1.0))


@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.binary(max_size=400))
def test_random_bytes_give_a_theme_or_a_theme_error(data: bytes) -> None:
    try:
        Theme.from_toml(decode(data, "fuzz.toml"), file="fuzz.toml")
    except ThemeError as error:
        assert str(error).startswith("fuzz.toml: ")


_SCALARS = (st.booleans() | st.integers() | st.integers(min_value=-(10 ** 40), max_value=10 ** 40)
            | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=12)
            | st.sampled_from(["#fff", "#ff00ff80", "default-bold", "default", "#12345"]))
_VALUES = st.recursive(_SCALARS, lambda inner: st.lists(inner, max_size=4)
                       | st.dictionaries(st.text(max_size=6), inner, max_size=3), max_leaves=12)
_KEYS = st.sampled_from(["fill", "fill_bottom", "border", "text", "glow", "tint", "highlight",
                         "image", "slice", "font", "text_size", "padding", "corner_radius",
                         "border_width", "glow_size", "color", "name", "background", "size",
                         "normal", "selected", "pressed", "disabled", "other"])
_SECTIONS = st.sampled_from(["theme", "font", "label", "title", "button", "button.normal",
                             "button.selected", "button.disabled", "nowhere"])


@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(_SECTIONS, _KEYS, _VALUES), max_size=6))
def test_random_tables_give_a_theme_or_a_theme_error(entries) -> None:
    tables: dict = {}
    for section, key, value in entries:
        table = tables
        for part in section.split("."):
            table = table.setdefault(part, {})
            if not isinstance(table, dict):
                break
        else:
            table[key] = value
    try:
        theme = Theme.from_tables(tables, file="fuzz.toml")
    except ThemeError as error:
        assert str(error).startswith("fuzz.toml: ")
    else:
        assert len(theme.button.skins) >= 3


def test_nesting_is_an_error_at_any_stack_depth() -> None:
    """The depth check does not depend on how deep the caller's stack already is."""
    deep = "a = " + "[" * 17 + "]" * 17

    def nest(levels: int):
        if levels:
            return nest(levels - 1)
        with pytest.raises(ThemeError, match="nested deeper than 16 levels"):
            parse(deep, "deep.toml")

    nest(400)
