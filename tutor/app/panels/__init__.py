"""The window's panels: plain functions of (scene, ui_state) that draw widgets and return edits.

Panels never call GL: they show the views' textures by name and put requests
(open a file, pick a point...) on ``UiState.requests`` for the main loop.
"""
