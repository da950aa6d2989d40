"""The uniform values of one draw, folded on the CPU (no GL here).

Mesa's trick: light x material products that do not vary per vertex are
multiplied once here, so the shader does not.  Everything is float32, ready
to write into a program.  :func:`object_uniforms` reads only an
:class:`ObjectInputs` record, and the renderer caches its result by that
record: whatever the folding reads is in the key, because it is the key.
The values are written where tutor/shaders/layout.py (the one declaration of
``u_object``) places them, by name.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..lighting import transforms
from ..lighting.equation import light_eye, normal_inverse
from ..scene import Camera, LookAt, Material, Scene, Transform, object_materials
from ..shaders.layout import object_layout, object_slots
from .fog import fog_uniforms


def _f32(a) -> bytes:
    return np.ascontiguousarray(a, dtype=np.float32).tobytes()


def mat4_bytes(m: np.ndarray) -> bytes:
    """A 4 x 4 matrix as the 64 bytes of a GL ``mat4`` uniform: float32, column-major."""
    return _f32(m.T)


def scene_uniforms(scene: Scene) -> dict[str, bytes]:
    """Uniforms shared by every object: the lights in eye space and the clip planes."""
    out: dict[str, bytes] = {}
    view = transforms.view_matrix(scene.camera)
    lights = [L for L in sorted(scene.lights, key=lambda L: L.id) if L.enabled]
    if scene.state.lighting and lights:
        pos, sdir, half, cos_cut, exp, att, la, ld, ls = [], [], [], [], [], [], [], [], []
        for L in lights:
            p, s = light_eye(scene, L)
            if p[3] != 0.0:
                pos.append((*(p[:3] / p[3]), 1.0))
            else:
                n = np.linalg.norm(p[:3])
                pos.append((*(p[:3] / n if n > 0 else p[:3]), 0.0))
            ns = np.linalg.norm(s)
            sdir.append(s / ns if ns > 0 else s)
            h = np.asarray(pos[-1][:3]) + (0.0, 0.0, 1.0)
            nh = np.linalg.norm(h)
            half.append(h / nh if nh > 0 else np.zeros(3))
            cos_cut.append(math.cos(math.radians(L.spot_cutoff)))
            exp.append(L.spot_exponent)
            att.append((L.constant_attenuation, L.linear_attenuation, L.quadratic_attenuation))
            la.append(L.ambient)
            ld.append(L.diffuse)
            ls.append(L.specular)
        out.update(
            u_light_position=_f32(pos),
            u_spot_direction=_f32(sdir),
            u_half_vector=_f32(half),
            u_spot_cos_cutoff=_f32(cos_cut),
            u_spot_exponent=_f32(exp),
            u_attenuation=_f32(att),
            u_light_ambient=_f32(la),
            u_light_diffuse=_f32(ld),
            u_light_specular=_f32(ls),
        )
    if scene.state.lighting:
        out["u_model_ambient"] = _f32(scene.light_model.ambient)
    if scene.state.clip_planes:
        inv_view = np.linalg.inv(view)
        out["u_clip_plane"] = _f32([np.asarray(p) @ inv_view for p in scene.state.clip_planes])
    out.update(fog_uniforms(scene))
    return out


Color = tuple[float, float, float, float]


@dataclass(frozen=True)
class SceneInputs:
    """What :func:`object_uniforms` reads of the scene, the same for every object:
    the viewing transform (the camera's look_at; not its projection), and with
    lighting on the enabled lights' colors (ambient, diffuse, specular; in id
    order) and the light model's ambient."""

    look_at: LookAt | None
    lighting: bool
    light_colors: tuple[tuple[Color, Color, Color], ...] = ()
    model_ambient: Color | None = None


@dataclass(frozen=True)
class ObjectInputs:
    """Everything :func:`object_uniforms` reads for one object (and the cache key
    of its result): the scene's part, the object's transforms and glColor, and
    with lighting on its (front, back) materials."""

    scene: SceneInputs
    transform: tuple[Transform, ...]
    color: Color
    materials: tuple[Material, Material] | None = None


def scene_inputs(scene: Scene) -> SceneInputs:
    """The part of every object's :class:`ObjectInputs` that the scene gives (once a scene)."""
    if not scene.state.lighting:
        return SceneInputs(scene.camera.look_at, False)
    colors = tuple((L.ambient, L.diffuse, L.specular)
                   for L in sorted(scene.lights, key=lambda L: L.id) if L.enabled)
    return SceneInputs(scene.camera.look_at, True, colors, scene.light_model.ambient)


def object_inputs(scene: Scene, index: int, shared: SceneInputs) -> ObjectInputs:
    """``scene.objects[index]``'s inputs (``shared``: :func:`scene_inputs` of ``scene``)."""
    obj = scene.objects[index]
    materials = object_materials(scene, obj) if shared.lighting else None
    return ObjectInputs(shared, obj.transform, obj.color, materials)


#: u_mvp's slots: it depends on the view, so the renderer writes it in front of
#: the rest, which :func:`object_uniforms` packs (layout.py keeps it first).
MVP_SLOTS = 4


def pack(num_lights: int | None, values: dict[str, object]) -> np.ndarray:
    """``values`` (by field name; a matrix as GLSL reads it, a per-face or
    per-light field as rows) placed in a (slots, 4) float64 array where
    :func:`tutor.shaders.layout.object_layout` of ``num_lights`` puts them."""
    layout = object_layout(num_lights)
    out = np.zeros((object_slots(num_lights), 4))
    for name, value in values.items():
        p = layout[name]
        v = np.asarray(value, dtype=np.float64)
        if p.kind == "float":
            out[p.slot, p.component:p.component + p.count] = v
        elif p.kind == "vec4":
            out[p.slot:p.slot + p.count] = v.reshape(p.count, 4)
        else:  # a matrix: its columns, one a slot
            n = int(p.kind[-1])
            out[p.slot:p.slot + n, :n] = v.T
    return out


def object_uniforms(inputs: ObjectInputs) -> tuple[bytes, np.ndarray]:
    """One object's ``u_object`` values after u_mvp (which depends on the view
    and is put in front by the renderer) as float32 bytes, and its modelview
    (float64).  Reads ``inputs`` and nothing else."""
    shared = inputs.scene
    m = transforms.view_matrix(Camera(look_at=shared.look_at)) @ transforms.transform_matrix(inputs.transform)
    m3_inv = normal_inverse(m)
    row = m3_inv[2]
    rescale = 1.0 / math.sqrt(float(row @ row)) if float(row @ row) > 0 else 1.0
    values = {"u_modelview": m, "u_normal_matrix": m3_inv.T, "u_rescale": rescale, "u_color": inputs.color}
    if not shared.lighting:
        return _f32(pack(None, values)[MVP_SLOTS:]), m
    front, back = inputs.materials
    acs = np.asarray(shared.model_ambient)
    light = np.asarray(shared.light_colors, dtype=np.float64).reshape(-1, 3, 4)
    faces = [{k: np.asarray(getattr(mat, k), dtype=np.float64) for k in ("ambient", "diffuse", "specular", "emission")}
             for mat in (front, back)]
    values["u_shininess"] = (front.shininess, back.shininess)
    values["u_scene_color"] = [f["emission"] + f["ambient"] * acs for f in faces]
    for k in ("ambient", "diffuse", "specular", "emission"):
        values["u_mat_" + k] = [f[k] for f in faces]
    n = len(shared.light_colors)
    for t, k in enumerate(("ambient", "diffuse", "specular")):
        # front face at [i], back at [NUM_LIGHTS + i]; NUM_LIGHTS is at least 1
        products = np.zeros((2, max(n, 1), 4))
        products[:, :n] = np.asarray([f[k] for f in faces])[:, None, :] * light[None, :, t]
        values[f"u_{k}_product"] = products.reshape(-1, 4)
    return _f32(pack(n, values)[MVP_SLOTS:]), m
