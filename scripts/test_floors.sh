#!/usr/bin/env bash
# CI's floor job: a second virtual environment, .venv-floors, with exactly the floors that
# pyproject.toml declares (scripts/floors.txt, made by scripts/floors.py), as wheels, and a
# short subset of the tests that touches every dependency: a false floor fails here.
# Needs what scripts/setup.sh installs (Xvfb, gcc, freeglut, Mesa); about 3 minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 scripts/floors.py --check
[ -x .venv-floors/bin/python ] || python3 -m venv .venv-floors
py=.venv-floors/bin/python
$py -m pip install -q --disable-pip-version-check --only-binary=:all: -r scripts/floors.txt
$py -m pip install -q --disable-pip-version-check --no-deps .
$py -m pip check
# each dependency at its floor: the CLI end to end (moderngl, numpy, pillow, tomli-w), the window's
# state and picking (pyrr, imgui-bundle), import-c (pycparser, pcpp), the catalog (Babel), the systems
$py -m pytest -p no:cacheprovider -q -x tests/test_cli.py tests/test_app_state.py tests/test_i18n.py \
    tests/test_gl_contexts.py tests/test_hidpi.py tests/test_consoles_and_paths.py tests/test_export_c_platforms.py \
    "tests/test_cimport.py::test_hostile_program_gives_one_line" tests/test_cimport_frontend.py
# the real window at the floors (imgui-bundle, glfw): a process of its own under Xvfb
TUTOR_WINDOW_TESTS=1 xvfb-run -a -s "-screen 0 2000x1200x24 -noreset" \
    $py -m pytest -p no:cacheprovider -q -x tests/window/test_gl_contexts.py tests/window/test_hidpi_window.py \
    "tests/window/test_app_window.py::test_drag_shininess_changes_scene_code_and_pixels_then_undo"
