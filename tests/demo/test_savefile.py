"""Saved files shared by two game instances, bad copies kept, modes kept (issue 19 items 1, 2, 23).

The multi-process tests start two real Python processes that save the same file
as fast as they can, together, and check that no score and no setting either of
them saved is ever lost.
"""

from __future__ import annotations

import json
import logging
import os
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import pytest

from demo.game.highscores import TABLE_SIZE, HighScoreTable
from demo.game.preferences import Preferences
from guikit import savefile
from guikit.events import Key
from guikit.input import KeyBindings

ROOT = Path(__file__).resolve().parents[2]
ENV = {**os.environ, "PYTHONPATH": str(ROOT)}
SAVES_EACH = int(os.environ.get("GUIKIT_SAVES_EACH", "60"))
"""Saves per process in the two-process tests (about 6 ms each here, fsync included);
GUIKIT_SAVES_EACH=N runs them longer."""
PAUSE = 0.003
"""Seconds between two saves of one process: without any, the process that holds the
lock takes it again at once and the other waits for all of its saves (the saves of a
game come seconds apart)."""


def start_together(script: str, *argument_lists: list[str]) -> list[subprocess.Popen[str]]:
    """Start one process per argument list; release them all at once when all are ready."""
    children = [subprocess.Popen([sys.executable, "-c", script, *arguments], env=ENV,
                                 stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
                for arguments in argument_lists]
    for child in children:
        assert child.stdout.readline().strip() == "ready"
    for child in children:
        child.stdin.write("go\n")
        child.stdin.flush()
    return children


def finish(children: list[subprocess.Popen[str]]) -> list[int]:
    """Wait for the processes; each one's count of saves that met the other's changes."""
    counts = []
    for child in children:
        out, _ = child.communicate(timeout=60)
        assert child.returncode == 0, out
        counts.append(int(out.split()[-1]))
    return counts


SCORES_SCRIPT = """
import sys, time
from demo.game.highscores import HighScoreTable
path, parity, count, pause = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
table = HighScoreTable.load(path)
print("ready", flush=True)
sys.stdin.readline()
met = 0  # saves that found the other process's new scores on disk
for k in range(1, count + 1):
    table.add(f"p{parity}-{k}", 2 * k + parity)
    held = set(map(id, table.entries))
    table.save(path)
    met += any(id(entry) not in held for entry in table.entries)
    time.sleep(pause)
print(met, flush=True)
"""


def test_two_processes_saving_high_scores_at_once_lose_no_score(tmp_path):
    # Issue 19 item 1: each instance wrote the table it had loaded, so the later save
    # wiped the other's new entries. One adds even scores, the other odd ones, rising,
    # each saving after every score: the file must end with the ten best of both.
    path = tmp_path / "highscores.json"
    children = start_together(SCORES_SCRIPT, [str(path), "0", str(SAVES_EACH), str(PAUSE)],
                              [str(path), "1", str(SAVES_EACH), str(PAUSE)])
    met = finish(children)
    table = HighScoreTable.load(path)
    best = sorted(range(2, 2 * SAVES_EACH + 2), reverse=True)[:TABLE_SIZE]
    assert [entry.score for entry in table.entries] == best
    assert [entry.name for entry in table.entries[:2]] == [f"p1-{SAVES_EACH}",
                                                          f"p0-{SAVES_EACH}"]
    assert table.problems == ()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["highscores.json",
                                                          "highscores.json.lock"]
    assert sum(met) >= 4, f"the saves hardly overlapped: {met}"


SETTINGS_SCRIPT = """
import json, sys, time
from demo.game.preferences import Preferences
path, name, other, count = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
pause, values = float(sys.argv[5]), [float(v) for v in sys.argv[6:]]
prefs = Preferences.load(path)
print("ready", flush=True)
sys.stdin.readline()
met, last_other = 0, None  # saves after which the other process's key had changed
for i in range(count):
    value = values[i % len(values)]
    prefs.set(name, value)
    assert prefs.save(path)
    with open(path, encoding="utf-8") as stream:
        saved = json.load(stream)["settings"]
    if saved[name] != value:
        sys.exit(f"save {i}: {name} is {saved[name]} on disk, this process saved {value}")
    met += last_other is not None and saved[other] != last_other
    last_other = saved[other]
    time.sleep(pause)
print(met, flush=True)
"""


def test_two_processes_saving_settings_at_once_lose_no_key(tmp_path):
    # Issue 19 item 1: one instance's field-of-view change was lost when the other saved
    # its music volume. After every save each process reads its own key back: the other
    # process's saves must never have put an old value back.
    path = tmp_path / "settings.json"
    children = start_together(
        SETTINGS_SCRIPT,
        [str(path), "fov", "music_volume", str(SAVES_EACH), str(PAUSE), "60", "75"],
        [str(path), "music_volume", "fov", str(SAVES_EACH), str(PAUSE), "0.1", "0.3"])
    met = finish(children)
    assert sum(met) >= 4, f"the saves hardly overlapped: {met}"
    saved = json.loads(path.read_text("utf-8"))["settings"]
    assert saved["fov"] == 75.0 and saved["music_volume"] == 0.3
    prefs = Preferences.load(path)
    assert (prefs.fov, prefs.music_volume) == (75.0, 0.3)
    assert prefs.master_volume == Preferences().master_volume


def test_a_save_merges_what_another_instance_saved_since_this_one_loaded(tmp_path):
    path = tmp_path / "highscores.json"
    HighScoreTable([]).save(path)
    first, second = HighScoreTable.load(path), HighScoreTable.load(path)
    first.add("Ada", 500)
    first.save(path)
    second.add("Grace", 900)
    second.save(path)
    assert [(e.name, e.score) for e in HighScoreTable.load(path).entries] == [
        ("Grace", 900), ("Ada", 500)]
    assert [e.name for e in second.entries] == ["Grace", "Ada"]  # memory follows the file
    grace = second.entries[0]
    second.save(path)  # nothing new: the same rows, written once each
    assert len(HighScoreTable.load(path).entries) == 2
    assert second.entries[0] is grace  # the row the Results screen highlights
    first.add("Twin", 700)  # the same row, value for value, added in both instances
    second.add("Twin", 700)
    twin = second.entries[1]
    first.save(path)
    second.save(path)
    rows = second.entries
    assert [(e.name, e.score) for e in rows] == [("Grace", 900), ("Twin", 700), ("Twin", 700),
                                                 ("Ada", 500)]
    assert rows[2] is twin and rows[1] is not twin  # each instance's row is its own


def test_a_settings_save_writes_only_the_settings_this_instance_changed(tmp_path):
    path = tmp_path / "settings.json"
    Preferences().save(path)
    first, second = Preferences.load(path), Preferences.load(path)
    first.set("fov", 80)
    assert first.changed() == ("fov",)
    assert first.save(path)
    assert first.changed() == ()
    second.music_volume = 0.2  # set directly, as the game's own toggles do
    assert second.save(path)
    again = Preferences.load(path)
    assert (again.fov, again.music_volume) == (80.0, 0.2)
    assert second.fov == 45.0  # not applied here, so not taken into this one's memory
    second.set("fov", 50)  # a change of its own still wins over the file's
    assert second.save(path)
    assert Preferences.load(path).fov == 50.0


def test_instances_that_found_no_file_merge_too_and_made_settings_write_everything(tmp_path):
    path = tmp_path / "settings.json"
    first, second = Preferences.load(path), Preferences.load(path)  # no file yet: defaults
    first.set("fov", 90)
    assert first.save(path)
    second.set("mute", True)
    assert second.save(path)
    loaded = Preferences.load(path)
    assert (loaded.fov, loaded.mute) == (90.0, True)
    assert Preferences(fov=60).save(path)  # made, not loaded: every setting is its own
    assert Preferences.load(path) == Preferences(fov=60)


def test_a_bad_value_on_disk_is_replaced_and_a_newer_file_is_moved_aside(tmp_path, caplog):
    path = tmp_path / "settings.json"
    path.write_text(json.dumps({"version": 1, "settings": {"fov": "wide", "mute": True}}))
    prefs = Preferences.load(path)
    prefs.set("vsync", False)
    assert prefs.save(path)
    saved = json.loads(path.read_text("utf-8"))["settings"]
    assert saved["fov"] == 45.0 and saved["mute"] is True and saved["vsync"] is False
    newer = json.dumps({"version": 2, "settings": {"fov": 90}})
    path.write_text(newer)
    with caplog.at_level(logging.WARNING):
        assert prefs.save(path)
    assert (tmp_path / "settings.json.newer").read_text() == newer
    assert "newer version" in caplog.text


@pytest.mark.parametrize("row", [{"name": "Bad", "score": "lots"}, {"name": 7, "score": 3},
                                 {"name": "Bad", "score": -5}, "not a row",
                                 {"name": "Bad", "score": 3, "seconds": 10 ** 400}])
def test_one_bad_row_keeps_the_good_rows_and_a_copy_of_the_file(tmp_path, caplog, row):
    # Issue 19 item 2: one bad row sent all ten rows to .bad, and the next save held
    # only the new score.
    path = tmp_path / "highscores.json"
    good = [{"name": f"P{i}", "score": 1000 - i, "seconds": 30.0, "orbs": 2} for i in range(9)]
    content = json.dumps({"version": 1, "scores": [*good[:4], row, *good[4:]]})
    path.write_text(content)
    with caplog.at_level(logging.WARNING):
        table = HighScoreTable.load(path)
    assert [e.name for e in table.entries] == [f"P{i}" for i in range(9)]
    assert "scores[4]" in table.problems[0]
    assert "9 good rows" in caplog.text and "scores[4]" in caplog.text
    assert (tmp_path / "highscores.json.bad").read_text() == content
    table.add("New", 995)
    caplog.clear()
    table.save(path)
    assert caplog.records == []  # the load warned about this file once already
    saved = HighScoreTable.load(path)
    assert [e.score for e in saved.entries] == [1000, 999, 998, 997, 996, 995, 995, 994, 993,
                                                992]
    assert saved.problems == ()
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "highscores.json", "highscores.json.bad", "highscores.json.lock"]  # one copy, not two


def test_a_score_written_as_a_whole_float_is_that_score(tmp_path):
    path = tmp_path / "highscores.json"
    path.write_text(json.dumps({"version": 1, "scores": [{"name": "Ada", "score": 1200.0},
                                                         {"name": "Bob", "score": 900}]}))
    table = HighScoreTable.load(path)
    assert [(e.name, e.score) for e in table.entries] == [("Ada", 1200), ("Bob", 900)]
    assert table.problems == () and not (tmp_path / "highscores.json.bad").exists()


def test_integers_of_hundreds_of_digits_fall_back_instead_of_raising(tmp_path, caplog):
    # int -> float overflowed in math.isfinite: the loads that never raise raised.
    huge = "1" + "0" * 400
    settings = tmp_path / "settings.json"
    settings.write_text('{"version": 1, "settings": {"fov": HUGE, "mute": true}}'
                        .replace("HUGE", huge))
    with caplog.at_level(logging.WARNING):
        prefs = Preferences.load(settings)
    assert prefs.fov == 45.0 and prefs.mute is True
    assert "'fov' = (an integer of about 401 digits)" in caplog.text
    scores = tmp_path / "highscores.json"
    scores.write_text('{"version": 1, "scores": [{"name": "A", "score": 5, "seconds": HUGE},'
                      '{"name": "B", "score": 4}]}'.replace("HUGE", huge))
    assert [e.name for e in HighScoreTable.load(scores).entries] == ["B"]


def test_a_second_bad_file_never_overwrites_the_first_copy(tmp_path):
    # Issue 19 item 2: a second bad file overwrote the first .bad.
    scores, settings, keys = (tmp_path / name for name in ("highscores.json", "settings.json",
                                                           "keys.json"))
    for attempt in range(3):
        scores.write_text(f"broken scores {attempt}")
        settings.write_text(f"broken settings {attempt}")
        keys.write_text(f"broken keys {attempt}")
        HighScoreTable.load(scores)
        Preferences.load(settings)
        KeyBindings.load(keys, {"jump": Key.SPACE})
    for path, text in ((scores, "scores"), (settings, "settings"), (keys, "keys")):
        kept = [savefile.aside_name(path, ".bad", n).read_text() for n in range(3)]
        assert kept == [f"broken {text} {n}" for n in range(3)]
        assert not savefile.aside_name(path, ".bad", 3).exists()


def test_two_partly_bad_files_in_turn_keep_two_copies(tmp_path):
    path = tmp_path / "highscores.json"
    contents = []
    for bad in ("x", "y"):
        contents.append(json.dumps({"version": 1, "scores": [{"name": "A", "score": 9},
                                                             {"name": "B", "score": bad}]}))
        path.write_text(contents[-1])
        HighScoreTable.load(path).save(path)
    assert [savefile.aside_name(path, ".bad", n).read_text() for n in range(2)] == contents


@pytest.mark.parametrize("mode", [0o644, 0o600, 0o640])
def test_rewriting_a_file_keeps_its_mode(tmp_path, mode):
    # Issue 19 item 23: rewriting a 0644 highscores.json left it 0600 (mkstemp's mode).
    path = tmp_path / "highscores.json"
    HighScoreTable([]).save(path)
    os.chmod(path, mode)
    table = HighScoreTable.load(path)
    table.add("Ada", 10)
    table.save(path)
    prefs_path = tmp_path / "settings.json"
    Preferences().save(prefs_path)
    os.chmod(prefs_path, mode)
    Preferences(fov=60).save(prefs_path)
    for saved in (path, prefs_path):
        assert stat.S_IMODE(saved.stat().st_mode) == mode


@pytest.mark.parametrize(("umask", "mode"), [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_a_new_file_gets_the_umasks_mode(tmp_path, umask, mode):
    old = os.umask(umask)
    try:
        HighScoreTable([]).save(tmp_path / "highscores.json")
        savefile.write_json_atomically(tmp_path / "other.json", {})
    finally:
        os.umask(old)
    for name in ("highscores.json", "other.json"):
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == mode


HOLD_LOCK = """
import sys, time
from pathlib import Path
from guikit import savefile
with savefile.locked(Path(sys.argv[1])):
    print("ready", flush=True)
    time.sleep(float(sys.argv[2]))
"""


def test_a_save_waits_for_another_processs_lock_and_gives_up_with_a_warning(tmp_path, caplog,
                                                                            monkeypatch):
    path = tmp_path / "highscores.json"
    holder = subprocess.Popen([sys.executable, "-c", HOLD_LOCK, str(path), "0.4"], env=ENV,
                              stdout=subprocess.PIPE, text=True)
    assert holder.stdout.readline().strip() == "ready"
    started = time.monotonic()
    table = HighScoreTable()
    table.add("Ada", 10)
    table.save(path)  # waits for the other process's save
    assert time.monotonic() - started > 0.2
    holder.wait()
    holder = subprocess.Popen([sys.executable, "-c", HOLD_LOCK, str(path), "5"], env=ENV,
                              stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "ready"
        monkeypatch.setattr(savefile, "LOCK_TIMEOUT", 0.2)
        context = type("Context", (), {})()
        context.bindings_path = tmp_path / "keys.json"
        from demo.game.highscores import save_for, table_for

        table_for(context).add("Grace", 20)
        with caplog.at_level(logging.WARNING):
            assert not save_for(context)
        assert "held by another process" in caplog.text
        assert [e.name for e in context.highscores.entries] == ["Grace", "Ada"]
    finally:
        holder.kill()
        holder.wait()
    assert save_for(context)  # the dead holder's lock went with it
    assert [e.name for e in HighScoreTable.load(path).entries] == ["Grace", "Ada"]


SAVE_FOREVER = """
import sys
from demo.game.highscores import HighScoreTable
from demo.game.preferences import Preferences
scores, settings = sys.argv[1], sys.argv[2]
table, prefs = HighScoreTable.load(scores), Preferences.load(settings)
print("ready", flush=True)
score = 1
while True:
    table.add("Ada", score)
    table.save(scores)
    prefs.set("fov", 30 + score % 70)
    assert prefs.save(settings)
    score += 1
"""
KILLS = int(os.environ.get("GUIKIT_SAVE_KILLS", "3"))
"""Saves killed with SIGKILL in the test below (GUIKIT_SAVE_KILLS=150 for the long run)."""


def test_saves_killed_midway_leave_whole_files_and_free_the_locks(tmp_path):
    scores, settings = tmp_path / "highscores.json", tmp_path / "settings.json"
    for kill in range(KILLS):
        child = subprocess.Popen([sys.executable, "-c", SAVE_FOREVER, str(scores),
                                  str(settings)], env=ENV, stdout=subprocess.PIPE, text=True)
        assert child.stdout.readline().strip() == "ready"
        time.sleep((0.05, 0.13, 0.21)[kill % 3] + 0.001 * (kill % 37))
        child.send_signal(signal.SIGKILL)
        child.wait()
        table = HighScoreTable.load(scores)
        assert table.problems == ()  # always one whole save or the other
        assert 30 <= Preferences.load(settings).fov < 100
        table.add("Bob", 10 ** 6 + kill)
        with savefile.locked(scores, timeout=1.0):  # the killed save's lock is free
            pass
        table.save(scores)
        assert HighScoreTable.load(scores).entries[0].name == "Bob"
        assert sorted(p.name for p in tmp_path.iterdir()) == [
            "highscores.json", "highscores.json.lock", "settings.json", "settings.json.lock"]


def test_a_read_only_place_loads_the_defaults_and_a_save_only_warns(caplog):
    # /sys is read-only even for root: no lock file can be made there.
    target = Path("/sys/highscores.json")
    assert HighScoreTable.load(target).entries == []
    assert Preferences.load(Path("/sys/settings.json")) == Preferences()
    context = type("Context", (), {"bindings_path": Path("/sys/keys.json")})()
    from demo.game.highscores import save_for

    with caplog.at_level(logging.WARNING):
        assert not save_for(context)
        assert not Preferences(fov=60).save(Path("/sys/settings.json"))
    assert "cannot save the high scores" in caplog.text and "settings not saved" in caplog.text
