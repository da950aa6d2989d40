"""What shading and tessellation get wrong, measured at run time (by the app, ``auto`` and the benchmark).

groundtruth.py: the equation per pixel on the exact surfaces (ray-cast) and
the error of a picture against it; tessellation.py: tessellation levels and
``auto`` (the coarsest setting that is good enough); sweep.py: flat, Gouraud
and per-pixel shading timed and measured at each level, and the Pareto front.
The truths with no closed form: teapot_truth.py (the teapot's Bezier
patches, ray-cast and refined by Newton), obj_truth.py (an OBJ model's own
triangles), both cast through meshcast.py (rays against big meshes);
drawn_truth.py (the renderer's own meshes lit per pixel, to check shading);
render_truth.py (``tutor render --truth``).
"""
