"""Random scenes that cover every field of the scene format (for oracle tests).

``random_scene(rng)`` draws a valid scene with one object; every field the
lighting equation reads is drawn from a range that includes its edge values
(shininess 0 and 128, cutoff 0/90/180, directional and positional lights with
w != 1, eye and world frames, all color-material modes and faces, two-sided
lighting with a distinct back material, separate specular, normalize and
rescale under non-uniform scales, colors above 1 and below 0).
"""

from __future__ import annotations

import numpy as np

from tutor.scene import (
    Camera,
    ColorMaterial,
    Light,
    LightModel,
    LookAt,
    Material,
    Object,
    Perspective,
    Scene,
    State,
    Transform,
)
from tutor.scene.model import COLOR_MATERIAL_MODES, FACES


def _color(rng: np.random.Generator, wild: bool = True) -> tuple[float, ...]:
    if wild and rng.random() < 0.1:
        return tuple(float(x) for x in rng.uniform(-0.3, 1.6, 4))
    c = rng.uniform(0, 1, 4)
    if rng.random() < 0.7:
        c[3] = 1.0
    return tuple(float(x) for x in c)


def _pick(rng, options):
    return options[int(rng.integers(len(options)))]


def random_light(rng: np.random.Generator, light_id: int) -> Light:
    directional = rng.random() < 0.35
    xyz = rng.normal(0, 3, 3)
    w = 0.0 if directional else float(_pick(rng, [1.0, 1.0, 1.0, 0.5, 2.0, -1.0]))
    spot = not directional and rng.random() < 0.5
    cutoff = 180.0
    if spot or (directional and rng.random() < 0.2):  # a spot cone on a directional light: GL applies it too
        cutoff = float(_pick(rng, [float(rng.uniform(1, 89)), 90.0, 45.0, float(rng.uniform(10, 80))]))
    att = (1.0, 0.0, 0.0)
    if rng.random() < 0.5:
        att = (float(rng.uniform(0.0, 1.5)), float(rng.uniform(0, 0.5)), float(rng.uniform(0, 0.2)))
        if att == (0.0, 0.0, 0.0):
            att = (1.0, 0.0, 0.0)
    return Light(
        id=light_id,
        enabled=bool(rng.random() < 0.9),
        frame=_pick(rng, ["world", "eye"]),
        position=(float(xyz[0]), float(xyz[1]), float(xyz[2]), w),
        ambient=_color(rng) if rng.random() < 0.7 else (0.0, 0.0, 0.0, 1.0),
        diffuse=_color(rng),
        specular=_color(rng),
        spot_direction=tuple(float(x) for x in rng.normal(0, 1, 3)),
        spot_exponent=float(_pick(rng, [0.0, float(rng.uniform(0, 20)), 128.0, float(rng.uniform(0, 128))])),
        spot_cutoff=cutoff,
        constant_attenuation=att[0],
        linear_attenuation=att[1],
        quadratic_attenuation=att[2],
    )


def random_material(rng: np.random.Generator) -> Material:
    return Material(
        ambient=_color(rng),
        diffuse=_color(rng),
        specular=_color(rng),
        emission=_color(rng) if rng.random() < 0.4 else (0.0, 0.0, 0.0, 1.0),
        shininess=float(_pick(rng, [0.0, 128.0, float(rng.uniform(0, 128)), float(rng.uniform(1, 30))])),
    )


def random_transform(rng: np.random.Generator) -> tuple[Transform, ...]:
    steps = []
    for _ in range(int(rng.integers(0, 4))):
        kind = _pick(rng, ["translate", "rotate", "scale"])
        if kind == "translate":
            v = tuple(float(x) for x in rng.normal(0, 1, 3))
        elif kind == "rotate":
            v = (float(rng.uniform(-180, 180)),) + tuple(float(x) for x in rng.normal(0, 1, 3))
        else:
            v = tuple(float(x) for x in rng.uniform(0.3, 2.5, 3) * rng.choice([-1, 1], 3, p=[0.1, 0.9]))
        steps.append(Transform(kind, v))
    return tuple(steps)


def random_scene(rng: np.random.Generator) -> Scene:
    n_lights = int(rng.integers(1, 9))
    ids = sorted(rng.choice(8, n_lights, replace=False).tolist())
    lights = tuple(random_light(rng, i) for i in ids)
    cm = None
    if rng.random() < 0.35:
        cm = ColorMaterial(face=_pick(rng, FACES), mode=_pick(rng, COLOR_MATERIAL_MODES))
    camera = Camera()
    if rng.random() < 0.7:
        eye = rng.normal(0, 4, 3)
        camera = Camera(
            look_at=LookAt(tuple(float(x) for x in eye), tuple(float(x) for x in rng.normal(0, 0.5, 3)), (0.0, 1.0, 0.0)),
            perspective=Perspective(60.0, 0.5, 50.0),
        )
    front = random_material(rng)
    back = random_material(rng) if rng.random() < 0.5 else None
    obj = Object(
        shape="sphere",
        transform=random_transform(rng),
        material=front,
        back_material=back,
        color=_color(rng),
    )
    return Scene(
        camera=camera,
        state=State(
            lighting=True,
            normalize=bool(rng.random() < 0.4),
            rescale_normal=bool(rng.random() < 0.3),
            color_material=cm,
        ),
        light_model=LightModel(
            ambient=_color(rng),
            local_viewer=bool(rng.random() < 0.5),
            two_side=bool(rng.random() < 0.5),
            color_control=_pick(rng, ["single_color", "separate_specular_color"]),
        ),
        lights=lights,
        objects=(obj,),
    )


def random_vertices(rng: np.random.Generator, n: int, unit_normals: bool | None = None):
    """(positions, normals, colors): n points near the origin, normals unit or not."""
    p = rng.normal(0, 1.2, (n, 3))
    nrm = rng.normal(0, 1, (n, 3))
    if unit_normals is None:
        unit_normals = rng.random() < 0.7
    if unit_normals:
        nrm /= np.linalg.norm(nrm, axis=1)[:, None]
    c = np.array([_color(rng) for _ in range(n)])
    return p, nrm, c
