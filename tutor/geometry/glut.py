"""Sphere, cone, cylinder and torus, vertex for vertex as freeglut 3.x builds them.

Written from a reading of freeglut 3.4.0's ``src/fg_geometry.c`` (the facts:
vertex layout, strip layout and single-precision arithmetic); no code is
taken from it. freeglut computes in C ``float``, so the arithmetic below is
done in float32 in the same order (sin/cos of the float angle in double,
rounded to float; z and radius steps accumulated in float), which makes the
positions and normals agree with freeglut's to the last bit or so.

freeglut draws each of these shapes as triangle strips, one
``glDrawElements(GL_TRIANGLE_STRIP)`` per strip, every strip closing its
revolution by repeating its first pair of indices. The meshes list the
triangles GL assembles from those strips (see
:func:`tutor.geometry.mesh.strips_to_triangles`), degenerate ones included:
the pole triangles of the sphere, every other triangle of the cone's and
cylinder's cap fans. GL draws them (they have zero area and cover no pixel;
Mesa's feedback mode reports them too), so counts and order are GL's.

All four wind counter-clockwise (front faces outside). Their slice circle is
walked clockwise seen from +z (freeglut builds it with ``-slices``).

freeglut indexes with GLushort: above 65535 vertices its indices wrap and
what it draws is garbage (it prints a warning). These meshes use uint32 and
stay correct there, so parity with freeglut holds up to 65535 vertices.
"""
from __future__ import annotations

import numpy as np

from .mesh import Mesh, strips_to_triangles

_f32 = np.float32


def circle_table(n: int, half: bool) -> tuple[np.ndarray, np.ndarray]:
    """Sines and cosines of ``|n| + 1`` angles around a (half) circle, float32.

    Parameters
    ----------
    n : int
        Number of steps; a negative ``n`` walks the circle the other way.
    half : bool
        Cover 0..pi instead of 0..2pi.

    Returns
    -------
    sin, cos : (|n| + 1,) float32 each
        Entry 0 is (0, 1); the last entry is (0, -1) for a half circle and a
        copy of entry 0 for a full one.
    """
    size = abs(n)
    angle = _f32(1.0 if half else 2.0) * _f32(np.pi) / _f32(n if n != 0 else 1)
    steps = angle * np.arange(size + 1, dtype=_f32)  # float32 products
    sint = np.sin(steps.astype(np.float64)).astype(_f32)
    cost = np.cos(steps.astype(np.float64)).astype(_f32)
    sint[0], cost[0] = 0.0, 1.0
    if half:
        sint[size], cost[size] = 0.0, -1.0
    else:
        sint[size], cost[size] = sint[0], cost[0]
    return sint, cost


def _accumulate(start: float, step: np.float32, count: int) -> np.ndarray:
    """``count`` float32 values start, start+step, ... summed one by one in float32."""
    terms = np.full(count, step, dtype=_f32)
    terms[0] = _f32(start)
    return np.add.accumulate(terms, dtype=_f32)


def _ring_strips(first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """Strips alternating ``first[:, j], second[:, j]``, closed by repeating column 0.

    first, second : (P, S) int -> (P, 2 * (S + 1)) int
    """
    first = np.concatenate([first, first[:, :1]], axis=1)
    second = np.concatenate([second, second[:, :1]], axis=1)
    return np.stack([first, second], axis=-1).reshape(first.shape[0], -1)


def build_sphere(radius: float, slices: int, stacks: int) -> Mesh:
    """glutSolidSphere: ``slices * (stacks - 1) + 2`` vertices, ``2 * slices * stacks`` triangles.

    Vertex 0 is the north pole (+z), then ``stacks - 1`` rings of ``slices``
    vertices from north to south, then the south pole. Normals are the unit
    directions. One strip per stack.
    """
    r = _f32(radius)
    sin1, cos1 = circle_table(-slices, half=False)
    sin2, cos2 = circle_table(stacks, half=True)
    s2 = sin2[1:stacks, None]
    n_vert = slices * (stacks - 1) + 2
    normals = np.empty((n_vert, 3), dtype=_f32)
    normals[0] = (0.0, 0.0, 1.0)
    ring_n = normals[1:-1].reshape(stacks - 1, slices, 3)
    np.multiply(cos1[None, :slices], s2, out=ring_n[..., 0])
    np.multiply(sin1[None, :slices], s2, out=ring_n[..., 1])
    ring_n[..., 2] = cos2[1:stacks, None]
    normals[-1] = (0.0, 0.0, -1.0)
    positions = normals * r
    positions[0] = (0.0, 0.0, r)
    positions[-1] = (0.0, 0.0, -r)

    j = np.arange(slices)
    ring = 1 + np.arange(stacks - 1)[:, None] * slices + j[None, :]  # (stacks-1, slices)
    north = np.zeros((1, slices), dtype=np.int64)
    south = np.full((1, slices), n_vert - 1, dtype=np.int64)
    first = np.concatenate([ring[:1], ring[1:], south])  # lower ring of each stack
    second = np.concatenate([north, ring[:-1], ring[-1:]])  # upper ring of each stack
    # strip pairs: top (ring0[j], north), middle (ring[i+1][j], ring[i][j]), bottom (south, ring[-1][j])
    strips = _ring_strips(first, second)
    return Mesh(positions, normals, strips_to_triangles(strips), "ccw")


def build_cone(base: float, height: float, slices: int, stacks: int) -> Mesh:
    """glutSolidCone: ``slices * (stacks + 2) + 1`` vertices, ``2 * slices * (stacks + 1)`` triangles.

    Vertex 0 is the base center, then a base ring with normal -z (for the
    cap), then ``stacks + 1`` side rings from z = 0 to z = height (radius
    shrinking to ~0; the tip is a ring of coincident vertices, each with its
    own side normal). The base cap is one strip, then one strip per stack.
    """
    b = _f32(base)
    h = _f32(height)
    div = _f32(stacks if stacks > 0 else 1)
    z_step = h / div
    r_step = b / div
    hyp = np.sqrt(np.float64(h * h + b * b))
    cosn = _f32(np.float64(h) / hyp)
    sinn = _f32(np.float64(b) / hyp)
    sint, cost = circle_table(-slices, half=False)
    sint, cost = sint[:slices], cost[:slices]
    z = _accumulate(0.0, z_step, stacks + 1)
    r = _accumulate(float(b), -r_step, stacks + 1)

    n_vert = slices * (stacks + 2) + 1
    positions = np.empty((n_vert, 3), dtype=_f32)
    normals = np.empty((n_vert, 3), dtype=_f32)
    positions[0] = (0.0, 0.0, 0.0)
    normals[0] = (0.0, 0.0, -1.0)
    cap = slice(1, 1 + slices)
    positions[cap, 0] = cost * b
    positions[cap, 1] = sint * b
    positions[cap, 2] = 0.0
    normals[cap] = (0.0, 0.0, -1.0)
    side_p = positions[1 + slices :].reshape(stacks + 1, slices, 3)
    side_p[..., 0] = cost[None, :] * r[:, None]
    side_p[..., 1] = sint[None, :] * r[:, None]
    side_p[..., 2] = z[:, None]
    side_n = normals[1 + slices :].reshape(stacks + 1, slices, 3)
    side_n[..., 0] = cost * cosn
    side_n[..., 1] = sint * cosn
    side_n[..., 2] = sinn

    j = np.arange(slices)
    rings = 1 + np.arange(1, stacks + 1)[:, None] * slices + j[None, :]  # lower ring of each stack
    first = np.concatenate([np.zeros((1, slices), dtype=np.int64), rings])
    second = np.concatenate([1 + j[None, :], rings + slices])
    strips = _ring_strips(first, second)
    return Mesh(positions, normals, strips_to_triangles(strips), "ccw")


def build_cylinder(radius: float, height: float, slices: int, stacks: int) -> Mesh:
    """glutSolidCylinder: ``slices * (stacks + 3) + 2`` vertices, ``2 * slices * (stacks + 2)`` triangles.

    Vertex 0 is the bottom center (z = 0, normal -z), a bottom cap ring,
    ``stacks + 1`` side rings, a top cap ring (normal +z) and the top center
    (z = height). The top ring's z is freeglut's float ``z`` stepped once past
    the top and back, which can differ from ``height`` in the last bit.
    Strips: bottom cap, one per stack, top cap.
    """
    rad = _f32(radius)
    h = _f32(height)
    z_step = h / _f32(stacks if stacks > 0 else 1)
    sint, cost = circle_table(-slices, half=False)
    sint, cost = sint[:slices], cost[:slices]
    z = _accumulate(0.0, z_step, stacks + 2)  # z[stacks + 1] is one step past the top
    z_top = _f32(z[stacks + 1] - z_step)

    n_vert = slices * (stacks + 3) + 2
    positions = np.empty((n_vert, 3), dtype=_f32)
    normals = np.empty((n_vert, 3), dtype=_f32)
    ring_x = cost * rad
    ring_y = sint * rad
    rings_p = positions[1 : n_vert - 1].reshape(stacks + 3, slices, 3)
    rings_n = normals[1 : n_vert - 1].reshape(stacks + 3, slices, 3)
    rings_p[..., 0] = ring_x
    rings_p[..., 1] = ring_y
    rings_p[0, :, 2] = 0.0
    rings_p[1 : stacks + 2, :, 2] = z[: stacks + 1, None]
    rings_p[stacks + 2, :, 2] = z_top
    rings_n[0] = (0.0, 0.0, -1.0)
    rings_n[1 : stacks + 2, :, 0] = cost
    rings_n[1 : stacks + 2, :, 1] = sint
    rings_n[1 : stacks + 2, :, 2] = 0.0
    rings_n[stacks + 2] = (0.0, 0.0, 1.0)
    positions[0] = (0.0, 0.0, 0.0)
    normals[0] = (0.0, 0.0, -1.0)
    positions[-1] = (0.0, 0.0, h)
    normals[-1] = (0.0, 0.0, 1.0)

    j = np.arange(slices)
    rings = 1 + np.arange(1, stacks + 1)[:, None] * slices + j[None, :]
    top_ring = 1 + (stacks + 2) * slices + j[None, :]
    first = np.concatenate([np.zeros((1, slices), dtype=np.int64), rings, top_ring])
    second = np.concatenate([1 + j[None, :], rings + slices, np.full((1, slices), n_vert - 1)])
    strips = _ring_strips(first, second)
    return Mesh(positions, normals, strips_to_triangles(strips), "ccw")


def build_torus(inner_radius: float, outer_radius: float, sides: int, rings: int) -> Mesh:
    """glutSolidTorus: ``sides * rings`` vertices, ``2 * sides * rings`` triangles.

    Vertex ``ring * sides + side``; the rings go counter-clockwise around z,
    the sides of the tube clockwise. One strip per side, around all rings.
    """
    ir = _f32(inner_radius)
    orad = _f32(outer_radius)
    spsi, cpsi = circle_table(rings, half=False)
    sphi, cphi = circle_table(-sides, half=False)
    spsi, cpsi = spsi[:rings, None], cpsi[:rings, None]
    sphi, cphi = sphi[None, :sides], cphi[None, :sides]
    dist = orad + cphi * ir  # (1, sides)
    shape = (rings, sides)
    positions = np.stack(
        [cpsi * dist, spsi * dist, np.broadcast_to(sphi * ir, shape)], axis=-1
    ).reshape(-1, 3)
    normals = np.stack(
        [cpsi * cphi, spsi * cphi, np.broadcast_to(sphi, shape)], axis=-1
    ).reshape(-1, 3)

    i = np.arange(sides)[:, None]
    j = np.arange(rings)[None, :]
    ioff = np.where(i == sides - 1, -i, 1)
    first = j * sides + i  # (sides, rings)
    second = first + ioff
    strips = _ring_strips(first, second)
    return Mesh(positions, normals, strips_to_triangles(strips), "ccw")
