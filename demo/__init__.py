"""The guikit demo game: Title, Menu, Settings, Game (an SSAO scene) and Pause."""
