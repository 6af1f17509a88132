"""The demo game's logic, apart from its screens (which are in states/).

- `actions`: the player's actions and their default keys and buttons (the bindings file).
- `collision`: the arena the camera's sphere slides in.
- `objective`: the orbs, the round, its score and its result.
- `game_scene`: the SSAO scene the game is played in, its AO modes and tuning keys.
- `orb_render`: the glowing orbs drawn into the scene.
- `autopilot`: key holds that fly the camera to a point (the tour and the tests).
- `highscores`: the top-10 table and its file.
- `preferences`, `settings_apply`, `game_settings`: the Settings' values, their file,
  and what each one changes in the window, the sound and the game.
- `sound`: the effects and the music.
- `mouse_capture`: relative mouse mode for captured-mouse look.

Installed, this package is `guikit_demo.game`; the screens reach it through
`states.logic`.
"""
