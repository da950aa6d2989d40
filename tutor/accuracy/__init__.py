"""What shading and tessellation get wrong, measured at run time (by the app, ``auto`` and the benchmark).

groundtruth.py: the equation per pixel on the exact surfaces (ray-cast) and
the error of a picture against it; tessellation.py: tessellation levels and
``auto`` (the coarsest setting that is good enough); sweep.py: flat, Gouraud
and per-pixel shading timed and measured at each level, and the Pareto front.
"""
