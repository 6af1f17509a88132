"""The rich-text markup parser: every tag, nesting, escapes, paragraphs and malformed input."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from guikit.text.markup import (
    PLAIN,
    Format,
    ImageRef,
    MarkupSyntaxError,
    escape,
    parse_markup,
    strip_markup,
)


def runs(text: str) -> list[tuple[object, Format]]:
    return list(parse_markup(text).runs)


def test_the_styles_nest_and_close_in_order() -> None:
    parsed = parse_markup("a [b]b [i]bi[/i] [u]bu[/u] [s]bs[/s][/b] z")
    assert parsed.plain_text == "a b bi bu bs z"
    assert parsed.errors == ()
    looks = {text: (form.bold, form.italic, form.underline, form.strike)
             for text, form in parsed.runs}
    assert looks["bi"] == (True, True, False, False)
    assert looks["bu"] == (True, False, True, False)
    assert looks["bs"] == (True, False, False, True)
    assert looks[" z"] == (False, False, False, False)


def test_colour_size_and_font_carry_their_values() -> None:
    (text, form), = runs("[color=#ff8000][size=30][font=default-bold]x[/font][/size][/color]")
    assert text == "x"
    assert (form.color, form.size, form.font) == ("#ff8000", 30, "default-bold")
    assert runs("[color=accent]a[/color]")[0][1].color == "accent"
    assert runs("[color=@text]a[/color]")[0][1].color == "@text"
    assert runs("[color=red]a[/color]")[0][1].color == "red"
    assert runs("[font_size=12]a[/font_size]")[0][1].size == 12
    assert runs('[color="#abc"]a[/color]')[0][1].color == "#abc"


def test_inner_tags_override_outer_ones_and_outer_ones_come_back() -> None:
    parsed = parse_markup("[color=red]r[color=blue]b[/color]r2[/color]")
    assert [(text, form.color) for text, form in parsed.runs] == \
        [("r", "red"), ("b", "blue"), ("r2", "red")]


def test_lb_and_rb_are_literal_brackets_and_escape_round_trips() -> None:
    assert parse_markup("[lb]b[rb] not bold").plain_text == "[b] not bold"
    assert parse_markup("[lb]b[rb]").runs[0][1] == PLAIN
    for text in ("[b]", "a[0] = x]", "[[lb]]", "]["):
        parsed = parse_markup(escape(text))
        assert parsed.plain_text == text and parsed.errors == ()
    assert strip_markup("[b]x[/b]") == "x"


def test_links_record_target_and_range() -> None:
    parsed = parse_markup("Go [url=menu]to the menu[/url] or [url]https://x.org[/url].")
    assert [(link.target, link.start, link.end) for link in parsed.links] == \
        [("menu", 3, 14), ("https://x.org", 18, 31)]
    assert parsed.plain_text[3:14] == "to the menu"
    linked = [text for text, form in parsed.runs if form.link is not None]
    assert linked == ["to the menu", "https://x.org"]


def test_images_in_both_forms() -> None:
    parsed = parse_markup("a [img=coin] b [img=star width=24] c [img height=10]gem[/img]")
    assert parsed.plain_text == "a \ufffc b \ufffc c \ufffc"
    images = [content for content, _ in parsed.runs if isinstance(content, ImageRef)]
    assert [(i.name, i.width, i.height) for i in images] == \
        [("coin", None, None), ("star", 24, None), ("gem", None, 10)]
    assert images[1].offset == parsed.source.index("[img=star")


def test_alignment_tags_make_paragraphs_of_their_own() -> None:
    parsed = parse_markup("Intro [center]Title[/center] more\n[right]r1\nr2[/right]\nend")
    assert parsed.plain_text == "Intro \nTitle\n more\nr1\nr2\nend"
    assert parsed.aligns == ("start", "center", "start", "right", "right", "start")
    # At a paragraph's start or end no extra line break is made.
    parsed = parse_markup("[center]T[/center]\nBody")
    assert parsed.plain_text == "T\nBody" and parsed.aligns == ("center", "start")
    assert parse_markup("[left]a[/left]").aligns == ("left",)


def test_newlines_and_br_are_line_breaks() -> None:
    parsed = parse_markup("one\ntwo[br]three")
    assert parsed.plain_text == "one\ntwo\nthree"
    assert len(parsed.aligns) == 3


def test_effects_take_godots_parameters_and_defaults() -> None:
    wave = runs("[wave]w[/wave]")[0][1]
    assert wave.wave == (50.0, 5.0) and wave.animated
    assert runs("[wave amp=20 freq=2.5]w[/wave]")[0][1].wave == (20.0, 2.5)
    assert runs("[shake rate=10 level=3]s[/shake]")[0][1].shake == (10.0, 3.0)
    parsed = parse_markup("ab[fade start=2 length=4]cdefgh[/fade]")
    fade = parsed.runs[1][1].fade
    assert fade == (4, 4)  # from 2 characters into the tag, which starts at 2
    assert not parsed.runs[1][1].animated and parse_markup("[wave]x[/wave]").animated


@pytest.mark.parametrize("markup, shown, offset, words", [
    ("[b]never closed", "[b]never closed", 0, "never closed"),
    ("stray [/i]", "stray [/i]", 6, "closes nothing"),
    ("[blink]x[/blink]", "[blink]x[/blink]", 0, "unknown tag"),
    ("[color=#12]x[/color]", "[color=#12]x[/color]", 0, "not a colour"),
    ("[color=chartreuse]x[/color]", "[color=chartreuse]x[/color]", 0, "unknown colour"),
    ("[size=0]x[/size]", "[size=0]x[/size]", 0, "out of range"),
    ("[size=big]x[/size]", "[size=big]x[/size]", 0, "not a text size"),
    ("[b=1]x[/b]", "[b=1]x[/b]", 0, "takes no value"),
    ("[wave speed=3]x[/wave]", "[wave speed=3]x[/wave]", 0, "no parameter 'speed'"),
    ("[wave amp=loud]x[/wave]", "[wave amp=loud]x[/wave]", 0, "not a number"),
    ("[img=a width=0]", "[img=a width=0]", 0, "from 1 to 16384"),
    ("a [ b", "a [ b", 2, "starts no tag"),
    ("[color]x[/color]", "[color]x[/color]", 0, "needs a value"),
    ("[lb]x[/lb]", "[x[/lb]", 5, "has no closing tag"),
])
def test_malformed_markup_shows_as_text_with_an_error_at_its_offset(
        markup: str, shown: str, offset: int, words: str) -> None:
    parsed = parse_markup(markup)
    assert parsed.plain_text == shown
    first = parsed.errors[0]
    assert first.offset == offset and words in first.message, parsed.errors
    with pytest.raises(MarkupSyntaxError) as raised:
        parse_markup(markup, strict=True)
    assert isinstance(raised.value, ValueError)
    assert f"offset {offset}" in str(raised.value) and first.tag in str(raised.value)


def test_a_close_that_skips_inner_tags_closes_the_outer_one() -> None:
    parsed = parse_markup("[b]x[i]y[/b]z")
    assert parsed.plain_text == "x[i]yz"
    assert [(text, form.bold, form.italic) for text, form in parsed.runs] == \
        [("x[i]y", True, False), ("z", False, False)]
    assert len(parsed.errors) == 1 and parsed.errors[0].offset == 4
    assert "never closed" in parsed.errors[0].message


def test_tags_are_case_insensitive_and_spaces_around_values_are_allowed() -> None:
    parsed = parse_markup("[B]x[/b] [wave amp = 10]y[/WAVE]")
    assert parsed.errors == ()
    assert parsed.runs[0][1].bold and parsed.runs[2][1].wave == (10.0, 5.0)


def test_non_strings_are_refused() -> None:
    with pytest.raises(TypeError, match="markup must be a str"):
        parse_markup(b"[b]x[/b]")  # type: ignore[arg-type]


_PIECES = st.sampled_from(["[b]", "[/b]", "[i]", "[/i]", "[url=x]", "[/url]", "[center]",
                           "[/center]", "[color=red]", "[/color]", "[lb]", "[rb]", "[", "]",
                           "\n", "a", "word ", "[img=q]", "[size=9]", "[/size]", "[zz]",
                           "[wave]", "[/wave]", "[fade length=2]", "[/fade]"])


@settings(max_examples=300, deadline=None)
@given(st.lists(_PIECES, max_size=30))
def test_any_markup_parses_into_runs_that_make_the_plain_text(pieces: list[str]) -> None:
    text = "".join(pieces)
    parsed = parse_markup(text)
    joined = "".join("\ufffc" if isinstance(content, ImageRef) else content
                     for content, _ in parsed.runs)
    assert joined == parsed.plain_text
    assert len(parsed.aligns) == parsed.plain_text.count("\n") + 1
    for link in parsed.links:
        assert 0 <= link.start <= link.end <= len(parsed.plain_text)
    assert all(0 <= error.offset < max(1, len(text)) for error in parsed.errors)
    if parsed.errors:
        with pytest.raises(MarkupSyntaxError):
            parse_markup(text, strict=True)
    else:
        assert parse_markup(text, strict=True).plain_text == parsed.plain_text
