"""Test-suite wiring.

The real-window tests (tests/window/) run in a process of their own: a GLX
window cannot be made current in a process that has already made an EGL
context (the oracles and the headless renderer use EGL), so they are
collected only when TUTOR_WINDOW_TESTS is set, which
tests/test_app_window_process.py does for its subprocess.
"""

import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the helper modules (gl_oracle, ...)

collect_ignore_glob = [] if os.environ.get("TUTOR_WINDOW_TESTS") else ["window/*"]
