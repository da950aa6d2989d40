"""The uniform values of one draw, folded on the CPU (no GL here).

Mesa's trick: light x material products that do not vary per vertex are
multiplied once here, so the shader does not.  Everything is float32, ready
to write into a program; :func:`object_uniforms` is cached per
(scene, object) by the renderer, so a frame whose scene did not change costs
no numpy work at all.
"""

from __future__ import annotations

import math

import numpy as np

from ..lighting import transforms
from ..lighting.equation import light_eye, normal_inverse
from ..shaders.variants import object_slots
from ..scene import Scene, object_materials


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
    return out


def object_uniforms(scene: Scene, index: int) -> tuple[bytes, np.ndarray]:
    """``scene.objects[index]``'s slots 4.. of the ``u_object`` array (slots 0-3,
    the mvp, depend on the view and are put in front by the renderer) as float32
    bytes, and its modelview (float64).  Layout: tutor/shaders/uniforms.glsl."""
    obj = scene.objects[index]
    m = transforms.modelview(scene, obj)
    m3_inv = normal_inverse(m)
    row = m3_inv[2]
    rescale = 1.0 / math.sqrt(float(row @ row)) if float(row @ row) > 0 else 1.0
    slots = np.zeros((object_slots(None) - 4, 4))
    slots[0:4] = m.T  # columns
    slots[4:7, :3] = m3_inv  # transpose(inverse) as columns = rows of the inverse
    slots[7, 0] = rescale
    slots[8] = obj.color
    if not scene.state.lighting:
        return _f32(slots), m
    front, back = object_materials(scene, obj)
    lights = [L for L in sorted(scene.lights, key=lambda L: L.id) if L.enabled]
    nl = max(len(lights), 1)
    full = np.zeros((object_slots(len(lights)) - 4, 4))
    full[: len(slots)] = slots
    acs = np.asarray(scene.light_model.ambient)
    mats = (front, back)
    full[7, 1], full[7, 2] = front.shininess, back.shininess
    for f, mat in enumerate(mats):
        amb, dif, spe, emi = (np.asarray(c) for c in (mat.ambient, mat.diffuse, mat.specular, mat.emission))
        full[9 + f] = emi + amb * acs  # slot 13 + f
        full[11 + f], full[13 + f], full[15 + f], full[17 + f] = amb, dif, spe, emi
        for i, L in enumerate(lights):
            j = f * nl + i
            full[19 + j] = amb * L.ambient
            full[19 + 2 * nl + j] = dif * L.diffuse
            full[19 + 4 * nl + j] = spe * L.specular
    return _f32(full), m
