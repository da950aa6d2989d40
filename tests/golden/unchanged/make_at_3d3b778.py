# Made once from main at 3d3b778 (before issue 11's refactor): every preset, both views,
# and the screen view under each of the three shadings.
import dataclasses, sys
from pathlib import Path
from PIL import Image
from tutor.scene import load_scene, presets
from tutor.render.headless import render_scene
out = Path(sys.argv[1])
for name in presets.scene_names():
    s = load_scene(name)
    for view in ("screen", "world"):
        Image.fromarray(render_scene(s, view=view)).save(out / f"{name}.{view}.png", optimize=True)
    for shading, (model, pp) in {"flat": ("flat", False), "smooth": ("smooth", False), "per-pixel": ("smooth", True)}.items():
        st = dataclasses.replace(s.state, shade_model=model, per_pixel=pp)
        img = render_scene(dataclasses.replace(s, state=st), view="screen")
        Image.fromarray(img).save(out / f"{name}.screen.{shading}.png", optimize=True)
