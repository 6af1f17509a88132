"""The game's sounds: written through SDL's disk audio driver, silent without a device."""

from __future__ import annotations

import logging
import time
import wave

import numpy as np
import pytest

import guikit.audio as audio_module
from demo import make_sounds
from demo.game import sound
from guikit.audio import AudioPlayer, Volumes


def read_wav(path):
    with wave.open(str(path), "rb") as stream:
        assert (stream.getnchannels(), stream.getsampwidth()) == (1, 2)
        return np.frombuffer(stream.readframes(stream.getnframes()), "<i2").astype(int)


def test_the_packaged_sounds_are_the_scripts_output(tmp_path):
    made = make_sounds.make_all(tmp_path)
    assert sorted(p.stem for p in made) == sorted([*sound.EFFECTS, sound.MUSIC])
    for path in made:
        shipped = read_wav(sound.SOUND_DIR / path.name)
        fresh = read_wav(path)
        assert len(shipped) == len(fresh)
        assert np.abs(shipped - fresh).max() <= 1, path.name  # last-bit libm differences only
        assert np.abs(fresh).max() > 3000, path.name  # audible, and never clipped:
        assert np.abs(fresh).max() < 32000, path.name
    music = read_wav(sound.SOUND_DIR / "music.wav")
    assert abs(music[0]) < 300 and abs(music[-1]) < 300  # the loop joins without a click
    assert np.abs(music).max() < np.abs(read_wav(sound.SOUND_DIR / "pickup.wav")).max()


def test_a_pickup_writes_non_silent_samples_through_the_disk_driver(tmp_path, monkeypatch):
    out = tmp_path / "audio.raw"
    monkeypatch.setenv("SDL_AUDIODRIVER", "disk")
    monkeypatch.setenv("SDL_DISKAUDIOFILE", str(out))
    player = AudioPlayer(sound.sound_files(), volumes=Volumes(master=1.0, effects=1.0))
    try:
        assert player.open(), player.reason
        time.sleep(0.3)  # the driver writes silence while nothing plays
        before = out.stat().st_size
        assert player.play("pickup")
        time.sleep(0.9)
    finally:
        player.close()
    samples = np.frombuffer(out.read_bytes(), "<i2").astype(int)
    mark = before // 2
    assert mark > 0 and len(samples) > mark + 44100  # stereo 44.1 kHz: at least half a second
    assert np.abs(samples[:mark]).max() == 0
    assert np.abs(samples[mark:]).max() > 4000


def test_mute_and_volumes_reach_the_mixer(tmp_path, monkeypatch):
    out = tmp_path / "audio.raw"
    monkeypatch.setenv("SDL_AUDIODRIVER", "disk")
    monkeypatch.setenv("SDL_DISKAUDIOFILE", str(out))
    player = AudioPlayer(sound.sound_files())
    try:
        assert player.open()
        player.set_muted(True)
        assert not player.play("pickup")  # muted: nothing starts
        player.set_muted(False)
        player.set_volume("effects", 0.25)
        assert player.volumes.effective_effects == pytest.approx(0.8 * 0.25)
        from sdl2 import sdlmixer

        assert sdlmixer.Mix_Volume(-1, -1) == round(128 * 0.2)
        player.set_volume("music", 0.5)
        assert sdlmixer.Mix_VolumeMusic(-1) == round(128 * 0.4)
    finally:
        player.close()


def test_bad_volumes_are_refused_with_the_value_named():
    player = AudioPlayer({})
    with pytest.raises(ValueError, match=r"1\.5"):
        player.set_volume("music", 1.5)
    with pytest.raises(ValueError, match="loudness"):
        player.set_volume("loudness", 0.5)
    with pytest.raises(ValueError, match="nan"):
        Volumes(master=float("nan"))
    with pytest.raises(KeyError, match="boom"):
        player.play("boom")


def test_without_an_audio_device_the_game_is_silent_and_says_so_once(monkeypatch, caplog):
    monkeypatch.setenv("SDL_AUDIODRIVER", "no-such-driver")
    monkeypatch.setattr(audio_module, "_told_silent", False)
    with caplog.at_level(logging.WARNING, logger="guikit.audio"):
        players = [AudioPlayer(sound.sound_files()) for _ in range(3)]
        for player in players:
            assert not player.open()
            assert not player.play("pickup") and not player.play_music()
            player.set_volume("master", 0.1)
            player.close()
    warnings = [r for r in caplog.records if r.name == "guikit.audio"]
    assert len(warnings) == 1 and "plays silently" in warnings[0].getMessage()


def test_the_context_player_is_made_once_and_plays_named_effects(monkeypatch, tmp_path):
    monkeypatch.setenv("SDL_AUDIODRIVER", "disk")
    monkeypatch.setenv("SDL_DISKAUDIOFILE", str(tmp_path / "audio.raw"))
    closed = []
    context = type("Context", (), {})()
    context.app = type("App", (), {"on_close": lambda self, f: closed.append(f)})()
    try:
        assert sound.play(context, "accept")
        player = context.audio
        assert sound.audio(context) is player and len(closed) == 1
        sound.start_music(context)
        assert player.music_playing
        sound.hold_music(context, True)
        assert player.music_paused
        sound.hold_music(context, False)
        assert not player.music_paused and player.music_playing
    finally:
        for close in closed:
            close()
    assert not context.audio.available
    assert not sound.play(None, "accept")


def test_an_offscreen_app_opens_no_audio_device_unless_a_driver_is_named(monkeypatch, caplog):
    monkeypatch.delenv("SDL_AUDIODRIVER", raising=False)
    monkeypatch.setattr(sound, "_told_offscreen", False)
    window = type("Window", (), {"headless": True})()
    closed = []
    app = type("App", (), {"window": window, "on_close": lambda self, f: closed.append(f)})()
    with caplog.at_level(logging.INFO, logger="demo.game.sound"):
        for _ in range(2):
            context = type("Context", (), {"app": app})()
            assert not sound.play(context, "pickup")
            assert not context.audio.available
    assert len([r for r in caplog.records if "without sound" in r.getMessage()]) == 1


def test_volumes_come_from_the_settings_and_follow_them():
    from demo.game.preferences import Preferences

    context = type("Context", (), {})()
    context.preferences = Preferences(master_volume=0.5, effects_volume=0.4, music_volume=0.2,
                                      mute=True)
    volumes = sound.volumes_for(context)
    assert (volumes.master, volumes.effects, volumes.music, volumes.muted) == (0.5, 0.4, 0.2, True)
    player = sound.audio(context)  # no application: made, never opened
    context.preferences.set("mute", False)
    sound.apply_volumes(context)
    assert player.volumes.effective_effects == pytest.approx(0.2)
    bare = type("Context", (), {})()
    bare_player = sound.audio(bare)
    bare_player.set_volume("music", 0.1)  # set straight on the player, as a screen may
    sound.apply_volumes(bare)
    assert bare_player.volumes.music == 0.1
