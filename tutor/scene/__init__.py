"""The scene: OpenGL 1.x lighting state as plain data, its files and presets.

Imports nothing else of the tutor.
"""

from . import presets
from .edit import get_path, set_path
from .undefined import warnings, warnings_at
from .io import Problem, SceneError, atomic_write, dumps_scene, load_scene, parse_scene, save_scene, scene_from_dict, scene_to_dict
from .model import (
    Camera,
    ColorMaterial,
    Fog,
    Light,
    LightModel,
    LookAt,
    Material,
    Object,
    Perspective,
    Scene,
    State,
    Transform,
    WorldView,
)


def resolve_material(scene: Scene, ref) -> Material:
    """The Material an object's ``material`` field means (None: GL's default)."""
    if ref is None:
        return Material()
    if isinstance(ref, Material):
        return ref
    mats = scene.material_dict
    if ref in mats:
        return mats[ref]
    return presets.material(ref)


def object_materials(scene: Scene, obj: Object) -> tuple[Material, Material]:
    """(front, back) materials of an object: without back_material both faces share it."""
    front = resolve_material(scene, obj.material)
    back = front if obj.back_material is None else resolve_material(scene, obj.back_material)
    return front, back


__all__ = [
    "Camera", "ColorMaterial", "Fog", "Light", "LightModel", "LookAt", "Material", "Object", "Perspective",
    "Problem", "Scene", "SceneError", "State", "Transform", "atomic_write", "dumps_scene", "get_path", "load_scene",
    "object_materials", "parse_scene", "presets", "resolve_material", "save_scene", "scene_from_dict",
    "scene_to_dict", "set_path", "warnings", "warnings_at", "WorldView",
]
