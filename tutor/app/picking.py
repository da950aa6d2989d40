"""Which object is under a point of the screen view, and where: a numpy ray cast.

The ray goes from the click through the scene's projection and each object's
modelview (inverted) into the object's own coordinates (:func:`ndc_ray`, a
pyrr ray), where it meets the object's triangles (Moller-Trumbore,
vectorized).  The hit nearest the eye in clip-space depth gives the object,
the point and the normal interpolated as GL interpolates it.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from pyrr import ray

from ..geometry import object_mesh, object_model
from ..lighting import transforms
from ..i18n import N_, _
from ..scene import Object, Scene
from .state import Pick


def _mesh(obj: Object):
    if obj.shape == "lines":  # no surface to hit
        raise ValueError("lines")
    if obj.draw_style not in (None, "fill"):  # a quadric drawn as lines: its solid
        obj = dataclasses.replace(obj, draw_style=None)
    return object_mesh(dataclasses.replace(obj, wire=None) if obj.wire else obj)  # a wire shape: its solid


def ndc_ray(inv: np.ndarray, x_ndc: float, y_ndc: float) -> np.ndarray | None:
    """The pyrr ray (origin on the near plane, unit direction) through normalized device point
    (x_ndc, y_ndc), in the coordinates that ``inv`` (an inverted projection x modelview) maps to;
    None where a plane maps to infinity (w = 0)."""
    a = inv @ np.array([x_ndc, y_ndc, -1.0, 1.0])
    b = inv @ np.array([x_ndc, y_ndc, 1.0, 1.0])
    if abs(a[3]) < 1e-15 or abs(b[3]) < 1e-15:
        return None
    a, b = a[:3] / a[3], b[:3] / b[3]
    return ray.create(a, b - a)


def ray_triangles(orig: np.ndarray, d: np.ndarray, v0: np.ndarray, v1: np.ndarray, v2: np.ndarray):
    """(triangle index, ray parameter t, barycentrics u and v) of the ray's nearest hit in front of its
    origin among the triangles (v0[i], v1[i], v2[i]), or None."""
    e1, e2 = v1 - v0, v2 - v0
    p = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = orig - v0
    u = np.einsum("ij,ij->i", s, p) * inv
    q = np.cross(s, e1)
    v = (q @ d) * inv
    t = np.einsum("ij,ij->i", e2, q) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 1e-9)
    if not hit.any():
        return None
    idx = np.flatnonzero(hit)
    k = idx[np.argmin(t[idx])]
    return int(k), float(t[k]), float(u[k]), float(v[k])


def pick(scene: Scene, uv: tuple[float, float], size: tuple[int, int]) -> Pick | None:
    """The object point under ``uv`` (0..1 across the view, v down) of a ``size`` view."""
    w, h = size
    x_ndc = 2.0 * uv[0] - 1.0
    y_ndc = 1.0 - 2.0 * uv[1]
    proj = transforms.projection(scene.camera, w, h)
    best = None
    for index, obj in enumerate(scene.objects):
        mv = transforms.modelview(scene, obj)
        m = proj @ mv
        try:
            inv = np.linalg.inv(m)
        except np.linalg.LinAlgError:
            continue
        r = ndc_ray(inv, x_ndc, y_ndc)
        if r is None:
            continue
        a, d = r
        try:
            mesh = _mesh(obj)
        except Exception:
            continue
        pos = np.asarray(mesh.positions, dtype=np.float64)
        tri = np.asarray(mesh.indices).reshape(-1, 3)
        r = ray_triangles(a, d, pos[tri[:, 0]], pos[tri[:, 1]], pos[tri[:, 2]])
        if r is None:
            continue
        k, t, u, v = r
        p_obj = a + t * d
        # depth in clip space decides between objects (t runs near -> far for each)
        clip = m @ np.append(p_obj, 1.0)
        depth = clip[2] / clip[3]
        if best is None or depth < best[0]:
            nrm = np.asarray(mesh.normals, dtype=np.float64)
            i0, i1, i2 = tri[k]
            n = (1 - u - v) * nrm[i0] + u * nrm[i1] + v * nrm[i2]
            if scene.state.shading == "flat":
                n = nrm[i2]  # GL_FLAT: the provoking (last) vertex's normal
            # which side the viewer sees: the triangle's winding on screen
            e1 = pos[i1] - pos[i0]
            e2 = pos[i2] - pos[i0]
            geo_n = np.cross(e1, e2)
            if obj.front_face == "cw":
                geo_n = -geo_n
            if np.linalg.det(mv[:3, :3]) < 0:
                geo_n = -geo_n
            front = float(np.dot(geo_n, d)) < 0.0
            mtl = object_model(obj).material_at(int(k)) if obj.shape == "obj" and obj.arg("materials") == "mtl" else None
            best = (depth, Pick(index, tuple(map(float, p_obj)), tuple(map(float, n)), (float(uv[0]), float(uv[1])),
                                front, mtl))
    return None if best is None else best[1]


def _specular_both(lt) -> str:
    """One light's two specular factors at the picked point: GL's Blinn and the lecture's Phong."""
    s = f"{lt.shininess:.4g}"
    return _("GL (N.H)^{s} = {blinn}   lecture (V.R)^{s} = {phong}   (V.R = {vr}; drawn: {model})").format(
        s=s, blinn=f"{lt.blinn_factor[0]:.4g}", phong=f"{lt.phong_factor[0]:.4g}", vr=f"{lt.r_dot_e[0]:.4g}",
        model=_(lt.specular_model))


def breakdown(scene: Scene, p: Pick):
    """``shade()`` at the picked point: (Shading, the face's terms, the rows for the panel, the color).

    The face is the one the viewer sees (``p.front_facing``); its terms are None
    with lighting off.  Each row is (label, rgba tuple or None, extra text); the
    color is the face's rgba, clamped, as GL draws it.
    """
    from ..lighting import shade

    if p.material is not None:  # an OBJ model's group: lit with its .mtl material, as it is drawn
        objects = list(scene.objects)
        objects[p.object_index] = dataclasses.replace(objects[p.object_index], material=p.material, back_material=None)
        scene = dataclasses.replace(scene, objects=tuple(objects))
    shading = shade(scene, p.object_index, np.array([p.position]), np.array([p.normal]))
    back = not p.front_facing and shading.back_terms is not None
    terms = shading.back_terms if back else shading.front_terms
    total = (shading.back if back else shading.front)[0]
    rows: list[tuple[str, tuple | None, str]] = []
    if terms is None:
        rows.append((N_("lighting off: the color is glColor"), tuple(total), ""))
        return shading, None, rows, tuple(total)
    rows.append((N_("emission"), tuple(terms.emission[0]), "e_cm"))
    rows.append((N_("global ambient"), tuple(terms.scene_ambient[0]), "a_cm * a_cs"))
    for lt in terms.lights:
        rows.append((f"GL_LIGHT{lt.id}", None,
                     _("attenuation {att}   spot {spot}   N.L {nl}   N.H {nh}").format(
                         att=f"{lt.attenuation[0]:.4g}", spot=f"{lt.spot[0]:.4g}", nl=f"{lt.n_dot_l[0]:.4g}",
                         nh=f"{lt.n_dot_h[0]:.4g}")))
        rows.append((N_("  ambient"), tuple(lt.ambient[0]), "att * spot * a_cm * a_cl"))
        rows.append((N_("  diffuse"), tuple(lt.diffuse[0]), "att * spot * max(N.L,0) * d_cm * d_cl"))
        phong = lt.specular_model == "phong"
        rows.append((N_("  specular"), tuple(lt.specular[0]),
                     "att * spot * max(V.R,0)^s * s_cm * s_cl" if phong else "att * spot * max(N.H,0)^s * s_cm * s_cl"))
        rows.append((N_("  GL vs lecture"), None, _specular_both(lt)))
    return shading, terms, rows, tuple(total)
