"""The OpenGL lighting equation in numpy, with its per-term breakdown.

``shade(scene, object_index, positions, normals)`` lights vertices exactly as
the fixed-function pipeline does; nothing here imports GL.
"""

from .equation import FaceTerms, LightTerms, Shading, eye_space, light_eye, shade
from . import transforms

__all__ = ["FaceTerms", "LightTerms", "Shading", "eye_space", "light_eye", "shade", "transforms"]
