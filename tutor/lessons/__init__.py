"""Lessons and exercises: the lecture's order as a path through the tutor, with feedback.

``catalog``: the lessons; ``exercises``: the exercise files (presets/exercises);
``scoring``: the share of pixels within 2/255 of the target; ``hints``: the
field most likely wrong, from the equation's term breakdown; ``perturb``:
random single-field perturbations and how often the hint names the field;
``progress``: solved state and attempts, kept in the settings directory.
No imgui here; GL only through the renderer (tutor.render).
"""
