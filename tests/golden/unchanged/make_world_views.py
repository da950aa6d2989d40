# Remade for issue 12 (Nate's world view: side view, light lines, spot direction, labelled eye vector
# and eye-frame axes, translucent near and solid far plane, glyphs sized in pixels): the world view
# of every preset. The screen views are the pictures of make_at_3d3b778.py, unchanged.
# Run from the repository root: PYTHONPATH=. python tests/golden/unchanged/make_world_views.py tests/golden/unchanged
import sys
from pathlib import Path
from PIL import Image
from tutor.scene import load_scene, presets
from tutor.render.headless import render_scene
out = Path(sys.argv[1])
for name in presets.scene_names():
    Image.fromarray(render_scene(load_scene(name), view="world")).save(out / f"{name}.world.png", optimize=True)
