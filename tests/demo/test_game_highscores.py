"""The high-score table and its file: order, names, and every way the file can be bad."""

from __future__ import annotations

import json
import logging

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from demo.game.highscores import (
    DEFAULT_NAME,
    NAME_LENGTH,
    TABLE_SIZE,
    HighScoreTable,
    clean_name,
    context_path,
    save_for,
    table_for,
)


def test_names_lose_control_characters_and_are_cut_to_sixteen():
    assert clean_name("Ada\x00\x07\n\tLovelace") == "AdaLovelace"
    assert clean_name("  Ada   Lovelace ") == "Ada Lovelace"  # runs of spaces closed up
    assert clean_name("x" * 40) == "x" * NAME_LENGTH
    assert clean_name("\u202eevil\u200b") == "evil"  # format characters too
    assert clean_name("   ") == DEFAULT_NAME
    assert clean_name("Zoë 🎮") == "Zoë 🎮"


def test_the_table_keeps_the_best_ten_best_first():
    table = HighScoreTable()
    for score in (300, 100, 500, 100, 200, 700, 50, 900, 400, 600, 800):
        table.add(f"p{score}", score)
    scores = [e.score for e in table.entries]
    assert scores == sorted(scores, reverse=True) and len(scores) == TABLE_SIZE
    assert 50 not in scores
    assert not table.qualifies(100) and table.qualifies(101)
    assert table.add("late", 100) is None
    assert table.add("tie", 300) == 7  # after the 300 already there
    assert not HighScoreTable().qualifies(0)


def test_bad_scores_are_refused_with_the_value_named():
    table = HighScoreTable()
    with pytest.raises(TypeError, match=r"1\.5"):
        table.add("a", 1.5)
    with pytest.raises(ValueError, match="-3"):
        table.add("a", -3)
    with pytest.raises(ValueError, match="nan"):
        table.add("a", 3, seconds=float("nan"))


def test_save_and_load_give_the_same_table(tmp_path):
    path = tmp_path / "cfg" / "highscores.json"
    table = HighScoreTable()
    table.add("Ada", 1200, 61.5, 7)
    table.add("Grace", 900, 90.0, 5)
    table.save(path)
    data = json.loads(path.read_text(encoding="utf-8"))
    assert data["version"] == 1 and data["scores"][0]["name"] == "Ada"
    loaded = HighScoreTable.load(path)
    assert loaded.entries == table.entries and loaded.problems == ()
    # No temporary left; the lock file stays (see guikit.savefile.locked).
    assert sorted(p.name for p in path.parent.iterdir()) == ["highscores.json",
                                                             "highscores.json.lock"]


@pytest.mark.parametrize(("content", "problem"), [
    (b"{\"version\": 1, \"scores\": [{\"name\": \"Ada\", \"sc", "not valid JSON"),  # truncated
    (b"\x89PNG\r\n\x1a\n\x00\x00", "not UTF-8"),  # binary
    (b"[" * 5000 + b"]" * 5000, "not valid JSON"),  # nested too deep for the parser
    (b"[1, 2]", "expected a JSON object"),
    (b"{\"version\": 1, \"scores\": {}}", "'scores' must be a list"),
    (b"{\"version\": 1, \"scores\": [{\"name\": 5, \"score\": 1}]}", "scores[0].name"),
    (b"{\"version\": 1, \"scores\": [{\"name\": \"a\", \"score\": -1}]}", "scores[0].score"),
    (b"{\"version\": 1, \"scores\": [{\"name\": \"a\", \"score\": true}]}", "scores[0].score"),
    (b"{\"scores\": []}", "unknown format version None"),
])
def test_a_corrupt_file_gives_an_empty_table_a_bad_copy_and_one_warning(tmp_path, caplog, content,
                                                                       problem):
    path = tmp_path / "highscores.json"
    path.write_bytes(content)
    with caplog.at_level(logging.WARNING):
        table = HighScoreTable.load(path)
    assert table.entries == [] and problem in table.problems[0]
    assert (tmp_path / "highscores.json.bad").read_bytes() == content
    assert not path.exists()
    warnings = [r for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warnings) == 1 and str(path) in warnings[0].getMessage()


def test_a_file_from_a_newer_version_is_kept_aside_not_called_corrupt(tmp_path, caplog):
    path = tmp_path / "highscores.json"
    path.write_text(json.dumps({"version": 99, "scores": "whatever 99 means"}))
    with caplog.at_level(logging.WARNING):
        table = HighScoreTable.load(path)
    assert table.entries == [] and "newer version" in table.problems[0]
    assert (tmp_path / "highscores.json.newer").exists()
    assert not (tmp_path / "highscores.json.bad").exists()
    assert len(caplog.records) == 1


def test_a_byte_order_mark_is_accepted(tmp_path):
    path = tmp_path / "highscores.json"
    path.write_bytes(b"\xef\xbb\xbf" + json.dumps(
        {"version": 1, "scores": [{"name": "Ada", "score": 5}]}).encode())
    assert HighScoreTable.load(path).entries[0].name == "Ada"


def test_an_unwritable_place_keeps_the_scores_in_memory_and_warns_once(tmp_path, caplog):
    # A file where the config folder should be: nothing can be written under it
    # (chmod would not stop root, who runs these tests in containers).
    blocker = tmp_path / "config"
    blocker.write_text("not a folder")
    context = type("Context", (), {})()
    context.bindings_path = blocker / "keys.json"
    table = table_for(context)
    assert table.entries == []
    table.add("Ada", 10)
    with caplog.at_level(logging.WARNING):
        assert not save_for(context)
    assert len(caplog.records) == 1 and "cannot save the high scores" in caplog.text
    assert table_for(context).entries[0].name == "Ada"
    assert context_path(context) == blocker / "highscores.json"


def test_temporaries_left_by_a_killed_save_are_removed_on_load(tmp_path):
    path = tmp_path / "highscores.json"
    HighScoreTable([]).save(path)
    dead = _a_dead_process_id()
    for index in range(3):  # named as guikit.savefile names them: the writer's pid first
        (tmp_path / f"highscores.json.{dead}-{index}abc.tmp").write_text("{")
    (tmp_path / "keys.json.x.tmp").write_text("{")  # someone else's: left alone
    HighScoreTable.load(path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["highscores.json",
                                                          "highscores.json.lock",
                                                          "keys.json.x.tmp"]


def _a_dead_process_id() -> int:
    import os

    for pid in range(4_000_000, 3_000_000, -7919):
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return pid
        except OSError:
            continue
    raise RuntimeError("no free process id found")


@settings(max_examples=60, deadline=None)
@given(st.binary(max_size=300))
def test_load_never_raises_on_random_bytes(tmp_path_factory, content):
    path = tmp_path_factory.mktemp("fuzz") / "highscores.json"
    path.write_bytes(content)
    table = HighScoreTable.load(path)
    assert len(table.entries) <= TABLE_SIZE
    for entry in table.entries:
        assert entry.score >= 0


@pytest.mark.parametrize("size, all_visible", [((1280, 720), True), ((320, 180), False)])
def test_the_high_scores_screen_lists_every_row_and_scrolls_when_small(tmp_path, size,
                                                                       all_visible):
    from types import SimpleNamespace

    from demo.game.actions import DEFAULT_KEYS
    from guikit import ListView, StateStack
    from guikit.events import Key, KeyPressed, KeyReleased
    from guikit.input import KeyBindings
    from states import HIGHSCORES, register_states

    context = SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS), window_size=size,
                              bindings_path=tmp_path / "keys.json")
    table = table_for(context)
    for index in range(TABLE_SIZE):
        table.add(f"P{index}", 1000 - index, 30.0, 3)
    context.last_entry = table.entries[0]
    stack = StateStack(context)
    register_states(stack)
    stack.push(HIGHSCORES)
    stack.apply_pending_changes()
    screen = stack.top
    view = screen.list_view
    assert isinstance(view, ListView) and len(view) == TABLE_SIZE
    assert [row[1] for row in screen.rows] == [f"P{i}" for i in range(TABLE_SIZE)]
    assert screen.gui.focused is view and view.selected_index == 0
    assert (view.visible_rows >= TABLE_SIZE) is all_visible
    for _ in range(TABLE_SIZE - 1):
        stack.handle_event(KeyPressed(Key.DOWN))
        stack.handle_event(KeyReleased(Key.DOWN))
    assert view.selected_index == TABLE_SIZE - 1
    assert (view.scroll_offset > 0) is not all_visible, "the last row scrolled into view"
    stack.handle_event(KeyPressed(Key.DOWN))  # past the last row: to Back
    assert screen.gui.focused is screen.back_button
