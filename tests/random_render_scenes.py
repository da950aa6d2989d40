"""Random whole scenes to render (for the image comparisons with Mesa).

Every field of the format is drawn: 1 to 4 objects of every GLUT shape and
triangle lists (with per-vertex colors), transforms, named/inline/back
materials, all 8 lights of every kind, the light model, flat and smooth
shading, normalize/rescale, depth test, cull face, color material, clip
planes, clear color, ortho and perspective cameras.

States in which Mesa departs from the specification (tests/mesa_quirks.py:
shininess 0 with an attenuated or spot light; back-face color material with
two-sided lighting; pow overflow from long unnormalized normals) are not
drawn here: the tutor computes the specification there, so a picture of
them cannot match Mesa's; those cases are pinned down in
tests/test_lighting_oracle.py instead.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from random_scenes import _color, _pick, random_light, random_material
from tutor.scene import (
    Camera,
    ColorMaterial,
    LightModel,
    LookAt,
    Object,
    Perspective,
    Scene,
    State,
    Transform,
)
from tutor.scene.model import COLOR_MATERIAL_MODES, FACES

SHAPES = ("sphere", "cube", "cone", "torus", "cylinder", "teapot", "tetrahedron", "octahedron",
          "dodecahedron", "icosahedron", "rhombic_dodecahedron", "triangles")


def _args(rng, shape):
    if shape == "sphere":
        return (("radius", float(rng.uniform(0.4, 1.0))), ("slices", int(rng.integers(3, 40))), ("stacks", int(rng.integers(2, 30))))
    if shape == "cube":
        return (("size", float(rng.uniform(0.5, 1.4))),)
    if shape in ("cone", "cylinder"):
        first = "base" if shape == "cone" else "radius"
        return ((first, float(rng.uniform(0.3, 0.9))), ("height", float(rng.uniform(0.5, 1.5))),
                ("slices", int(rng.integers(3, 30))), ("stacks", int(rng.integers(1, 12))))
    if shape == "torus":
        return (("inner_radius", float(rng.uniform(0.1, 0.3))), ("outer_radius", float(rng.uniform(0.4, 0.8))),
                ("sides", int(rng.integers(3, 30))), ("rings", int(rng.integers(3, 30))))
    if shape == "teapot":
        return (("size", float(rng.uniform(0.4, 0.8))),)
    return ()


def _material(rng):
    m = random_material(rng)
    if m.shininess == 0.0:  # Q1/Q2: shininess 0 is where Mesa departs from the spec
        m = dc.replace(m, shininess=float(rng.uniform(1.0, 128.0)))
    return m


def _triangles(rng) -> dict:
    n = 3 * int(rng.integers(1, 6))
    verts = tuple(tuple(float(x) for x in rng.uniform(-1, 1, 3)) for _ in range(n))
    kw = {"vertices": verts}
    if rng.random() < 0.5:
        nr = rng.normal(0, 1, (n, 3))
        nr /= np.linalg.norm(nr, axis=1)[:, None]
        kw["normals"] = tuple(tuple(float(x) for x in v) for v in nr)
    if rng.random() < 0.6:
        kw["colors"] = tuple(tuple(float(x) for x in rng.uniform(0, 1, 4)) for _ in range(n))
    return kw


def _scaled(c, k):
    return (c[0] * k, c[1] * k, c[2] * k, c[3])


def random_render_scene(rng: np.random.Generator, size=(160, 120)) -> Scene:
    normalize = bool(rng.random() < 0.4)
    rescale = bool(rng.random() < 0.3)
    objects = []
    for k in range(int(rng.integers(1, 5))):
        shape = _pick(rng, SHAPES)
        steps = [Transform("translate", tuple(float(x) for x in rng.uniform(-0.8, 0.8, 3)))]
        if rng.random() < 0.7:
            steps.append(Transform("rotate", (float(rng.uniform(-180, 180)),) + tuple(float(x) for x in rng.normal(0, 1, 3))))
        if rng.random() < 0.5:
            lo = 0.4 if normalize else 0.7  # Q4: no long unnormalized normals under a high shininess
            steps.append(Transform("scale", tuple(float(x) for x in rng.uniform(lo, 1.4, 3))))
        extra = _triangles(rng) if shape == "triangles" else {}
        objects.append(Object(
            shape=shape,
            args=_args(rng, shape),
            transform=tuple(steps),
            material=_material(rng),
            back_material=_material(rng) if rng.random() < 0.4 else None,
            color=_color(rng, wild=False),
            front_face=_pick(rng, ["ccw", "cw"]) if rng.random() < 0.3 else None,
            **extra,
        ))
    ids = sorted(rng.choice(8, int(rng.integers(1, 9)), replace=False).tolist())
    k = 1.6 / len(ids)  # keep the sum of several lights mostly below saturation
    lights = tuple(
        dc.replace(L, ambient=_scaled(L.ambient, k), diffuse=_scaled(L.diffuse, k), specular=_scaled(L.specular, k))
        for L in (random_light(rng, i) for i in ids)
    )
    two_side = bool(rng.random() < 0.5)
    cm = None
    if rng.random() < 0.35:
        faces = ("front",) if two_side else FACES  # Q3: no back-face color material with two-sided lighting
        mode = _pick(rng, COLOR_MATERIAL_MODES)
        cm = ColorMaterial(face=_pick(rng, faces), mode=mode)
        if two_side and mode == "emission":
            cm = ColorMaterial(face=_pick(rng, FACES), mode=mode)
    eye = rng.normal(0, 1, 3)
    eye = eye / np.linalg.norm(eye) * rng.uniform(3.5, 5.0)
    look = LookAt(tuple(float(x) for x in eye), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    if rng.random() < 0.7:
        camera = Camera(look_at=look, perspective=Perspective(float(rng.uniform(40, 70)), 0.5, 30.0))
    else:
        camera = Camera(look_at=look, ortho=(-2.0, 2.0, -2.0, 2.0, 0.5, 30.0))
    # planes keep the side with the origin (d > 0), so something stays to see
    planes = tuple(
        tuple(float(x) for x in np.r_[rng.normal(0, 1, 3), rng.uniform(0.1, 0.8)]) for _ in range(int(rng.choice([0, 0, 1, 2])))
    )
    return Scene(
        title="random",
        size=size,
        clear_color=tuple(float(x) for x in np.r_[rng.uniform(0, 0.3, 3), 1.0]),
        camera=camera,
        state=State(
            lighting=bool(rng.random() < 0.9),
            shading=_pick(rng, ["smooth", "flat"]),
            normalize=normalize,
            rescale_normal=rescale,
            depth_test=bool(rng.random() < 0.85),
            cull_face=_pick(rng, ["none"] * 5 + ["back", "back", "front", "front_and_back"]),
            color_material=cm,
            clip_planes=planes,
        ),
        light_model=LightModel(
            ambient=_scaled(_color(rng, wild=False), 0.4),
            local_viewer=bool(rng.random() < 0.5),
            two_side=two_side,
            color_control=_pick(rng, ["single_color", "separate_specular_color"]),
        ),
        lights=lights,
        objects=tuple(objects),
    )
