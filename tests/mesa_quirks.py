"""Where Mesa 22.3's fixed-function emulation departs from the GL specification.

The tutor computes what OpenGL 2.1 section 2.14.1 specifies.  Mesa (the
oracle on this machine) differs in three places, all in its generated vertex
program (src/mesa/main/ffvertex_prog.c); tests/test_lighting_oracle.py leaves
the affected vertices out of the main comparison and pins each difference down
in a test of its own, so a change in Mesa or in the tutor shows up.

Q1  When the front shininess is 0 (and, with two-sided lighting, the back
    one too) Mesa builds a "shininess is zero" program.  For a light with
    attenuation or a spot cone it then runs LIT on (n.L, n.L, n.L, n.L), so
    the specular factor is pow(n.L, n.L) instead of 1 where n.L > 0.
Q2  Otherwise LIT computes pow(max(n.H, 0), shininess); for a face whose
    shininess is 0 where n.L > 0 but n.H <= 0, that is pow(0, 0), which
    llvmpipe does not evaluate as 1.
Q3  With two-sided lighting and color material tracking a back-face
    ambient, diffuse or specular color, Mesa computes the per-vertex light
    product with a write mask of X only: the back color's green, blue and
    alpha come from an uninitialised register.  Red is right.
Q4  Mesa computes in float32: where pow(n.H, shininess) overflows it (only
    with unnormalized normals longer than 1 and a high shininess) the term is
    inf, and inf x 0 = NaN clamps to 1.  The tutor computes in float64.
"""

from __future__ import annotations

import numpy as np

from tutor.scene import Scene, object_materials


def shininess_is_zero_key(scene: Scene) -> bool:
    front, back = object_materials(scene, scene.objects[0])
    return front.shininess == 0.0 and (not scene.light_model.two_side or back.shininess == 0.0)


def quirk_masks(scene: Scene, shading) -> tuple[np.ndarray, np.ndarray]:
    """Boolean (N,) masks of the front and back colors that a quirk affects."""
    n = shading.front.shape[0]
    masks = []
    zero_key = shininess_is_zero_key(scene)
    front_mat, back_mat = object_materials(scene, scene.objects[0])
    cm = scene.state.color_material
    for face, terms, mat in (("front", shading.front_terms, front_mat), ("back", shading.back_terms, back_mat)):
        m = np.zeros(n, dtype=bool)
        if terms is None:  # one-sided: the back shows the front color
            masks.append(masks[0].copy() if masks else m)
            continue
        lights = {L.id: L for L in scene.lights}
        for lt in terms.lights:
            L = lights[lt.id]
            lit = lt.n_dot_l > 0.0
            if zero_key and (L.attenuated and L.position[3] != 0.0 or L.spot):
                m |= lit  # Q1
            if not zero_key and mat.shininess == 0.0:
                m |= lit & (lt.n_dot_h <= 0.0)  # Q2
            with np.errstate(over="ignore"):
                big = np.power(np.maximum(lt.n_dot_h, 0.0), mat.shininess) > 1e30
            m |= lit & big  # Q4
        if (
            face == "back"
            and cm is not None
            and cm.face in ("back", "front_and_back")
            and cm.mode != "emission"
        ):
            m[:] = True  # Q3
        masks.append(m)
    return masks[0], masks[1]
