"""Properties of the GLUT solids in tutor.geometry (no GL needed).

Parity with freeglut itself is in test_geometry_freeglut.py.
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import tutor.geometry as geo
from tutor.geometry import GeometryError, Mesh, mesh_for
from tutor.geometry.mesh import MAX_TRIANGLES, strips_to_triangles

# (shape, args, freeglut's vertex count, triangle count GL draws)
COUNT_CASES = [
    ("sphere", dict(radius=1.0, slices=20, stacks=16), 20 * 15 + 2, 2 * 20 * 16),
    ("sphere", dict(radius=0.5, slices=3, stacks=2), 3 * 1 + 2, 2 * 3 * 2),
    ("sphere", dict(radius=2.0, slices=64, stacks=48), 64 * 47 + 2, 2 * 64 * 48),
    ("cone", dict(base=1.0, height=1.0, slices=20, stacks=16), 20 * 18 + 1, 2 * 20 * 17),
    ("cone", dict(base=0.5, height=2.0, slices=3, stacks=1), 3 * 3 + 1, 2 * 3 * 2),
    ("cylinder", dict(radius=1.0, height=1.0, slices=20, stacks=16), 20 * 19 + 2, 2 * 20 * 18),
    ("cylinder", dict(radius=0.3, height=1.3, slices=3, stacks=1), 3 * 4 + 2, 2 * 3 * 3),
    ("torus", dict(inner_radius=0.25, outer_radius=0.75, sides=28, rings=28), 28 * 28, 2 * 28 * 28),
    ("torus", dict(inner_radius=0.1, outer_radius=0.5, sides=2, rings=3), 2 * 3, 2 * 2 * 3),
    ("cube", dict(size=1.0), 24, 12),
    ("teapot", dict(size=1.0), 2048, 3136),
    ("tetrahedron", {}, 12, 4),
    ("octahedron", {}, 24, 8),
    ("dodecahedron", {}, 60, 36),
    ("icosahedron", {}, 60, 20),
    ("rhombic_dodecahedron", {}, 48, 24),
]

CLOSED = [
    ("sphere", {}), ("sphere", dict(slices=3, stacks=2)), ("sphere", dict(slices=7, stacks=5)),
    ("cone", {}), ("cone", dict(slices=3, stacks=1)),
    ("cylinder", {}), ("cylinder", dict(slices=5, stacks=2)),
    ("torus", {}), ("torus", dict(sides=3, rings=4)),
    ("cube", {}), ("cube", dict(size=2.5)),
    ("tetrahedron", {}), ("octahedron", {}), ("dodecahedron", {}), ("icosahedron", {}),
    ("rhombic_dodecahedron", {}),
]
ALL = CLOSED + [("teapot", {}), ("teapot", dict(size=0.5))]


def _id(case):
    shape, args = case[0], case[1]
    return shape + ("(" + ",".join(f"{k}={v}" for k, v in args.items()) + ")" if args else "")


def face_normals(mesh: Mesh) -> tuple[np.ndarray, np.ndarray]:
    """Unnormalized face normals (M, 3) float64 and their lengths (M,)."""
    t = mesh.triangle_vertices().astype(np.float64)
    n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    return n, np.linalg.norm(n, axis=1)


def welded(mesh: Mesh, tol: float = 1e-5) -> np.ndarray:
    """Triangles over positions merged within ``tol`` (freeglut duplicates vertices for normals)."""
    keys = np.round(mesh.positions.astype(np.float64) / tol).astype(np.int64)
    _, weld = np.unique(keys, axis=0, return_inverse=True)
    return weld.reshape(-1)[mesh.indices.astype(np.int64)]


@pytest.mark.parametrize("shape,args,n_vert,n_tri", COUNT_CASES, ids=[_id(c) for c in COUNT_CASES])
def test_counts_layout_and_dtypes(shape, args, n_vert, n_tri):
    mesh = mesh_for(shape, **args)
    assert mesh.positions.shape == (n_vert, 3) and mesh.positions.dtype == np.float32
    assert mesh.normals.shape == (n_vert, 3) and mesh.normals.dtype == np.float32
    assert mesh.indices.shape == (n_tri, 3) and mesh.indices.dtype == np.uint32
    assert mesh.colors is None
    assert mesh.front_face == ("cw" if shape == "teapot" else "ccw")
    # freeglut's vertex arrays have no unused vertex
    assert np.array_equal(np.unique(mesh.indices), np.arange(n_vert))
    assert np.all(np.isfinite(mesh.positions)) and np.all(np.isfinite(mesh.normals))


@pytest.mark.parametrize("shape,args", ALL, ids=[_id(c) for c in ALL])
def test_normals_have_unit_length(shape, args):
    mesh = mesh_for(shape, **args)
    length = np.linalg.norm(mesh.normals.astype(np.float64), axis=1)
    if shape == "icosahedron":
        # freeglut 3.x's icosahedron_n table is not normalized (length 0.9575);
        # parity keeps it, as GL (without GL_NORMALIZE) lights with it.
        assert np.abs(length - 0.95745).max() < 1e-4
        return
    if shape == "rhombic_dodecahedron":
        # same for the 8 slanted faces of rhombicdodecahedron_n (length sqrt(1/2))
        slanted = np.r_[0:16, 32:48]
        assert np.abs(length[slanted] - np.sqrt(0.5)).max() < 1e-6
        assert np.abs(length[16:32] - 1.0).max() < 1e-6
        return
    assert np.abs(length - 1.0).max() < 1e-6


@pytest.mark.parametrize("shape,args", CLOSED, ids=[_id(c) for c in CLOSED])
def test_closed_solids_are_watertight_and_consistently_wound(shape, args):
    mesh = mesh_for(shape, **args)
    tri = welded(mesh)
    keep = (tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 0] != tri[:, 2])
    tri = tri[keep]
    directed = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    # every directed edge once (consistent orientation), and its reverse present (closed)
    uniq, counts = np.unique(directed, axis=0, return_counts=True)
    assert counts.max() == 1, "an edge is used twice in the same direction"
    forward = {tuple(e) for e in uniq}
    assert all((b, a) in forward for a, b in forward), "an edge has no opposite (hole)"
    # outward: positive signed volume for counter-clockwise front faces
    t = mesh.triangle_vertices().astype(np.float64)
    volume = np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])).sum() / 6.0
    assert volume > 0


@pytest.mark.parametrize("shape,args", ALL, ids=[_id(c) for c in ALL])
def test_winding_agrees_with_front_face_and_normals(shape, args):
    mesh = mesh_for(shape, **args)
    n, length = face_normals(mesh)
    big = length > 1e-6 * length.max()  # skip the degenerate (zero-area) triangles
    if shape == "teapot":
        # The forced-normal rows: the lid's tip (patches 12-15), whose tiny
        # triangles really wind the other way (its control points are
        # (0, 0, 3.15), (0, -0.002, 3.15), (0.002, 0, 3.15)), and the
        # bottom's center (patches 20-23), whose slivers are edge-on.
        forced = np.zeros(mesh.vertex_count, dtype=bool)
        for patch in (12, 13, 14, 15, 20, 21, 22, 23):
            forced[patch * 64 : patch * 64 + 8] = True
        at_forced = forced[mesh.indices].any(axis=1)
        assert at_forced.sum() == 8 * 7 * 2
        big &= ~at_forced
    mean_normal = mesh.triangle_normals().astype(np.float64).sum(axis=1)
    agree = np.einsum("ij,ij->i", n[big], mean_normal[big])
    sign = 1.0 if mesh.front_face == "ccw" else -1.0
    assert np.all(sign * agree > 0)


def test_degenerate_triangles_are_the_documented_ones():
    # sphere: half the triangles of the two pole strips repeat the pole
    s = geo.sphere(1.0, 20, 16)
    repeated = (s.indices[:, 0] == s.indices[:, 1]) | (s.indices[:, 1] == s.indices[:, 2]) | (
        s.indices[:, 0] == s.indices[:, 2]
    )
    assert repeated.sum() == 2 * 20
    # cone: half the base strip; cylinder: half of each cap strip
    c = geo.cone(1.0, 1.0, 20, 16)
    assert ((c.indices[:, 0] == c.indices[:, 2]) | (c.indices[:, 0] == c.indices[:, 1])).sum() == 20
    y = geo.cylinder(1.0, 1.0, 20, 16)
    rep = (y.indices[:, 0] == y.indices[:, 1]) | (y.indices[:, 1] == y.indices[:, 2]) | (y.indices[:, 0] == y.indices[:, 2])
    assert rep.sum() == 2 * 20


def test_teapot_forced_normals():
    t = geo.teapot(1.0)
    # input patch 3 (lid top) and 5 (bottom) come 4th and 6th, each with 4 copies of 64 vertices
    for patch, normal in ((3, (0.0, 1.0, 0.0)), (5, (0.0, -1.0, 0.0))):
        for copy in range(4):
            first_row = t.normals[(patch * 4 + copy) * 64 : (patch * 4 + copy) * 64 + 8]
            assert np.array_equal(first_row, np.tile(np.float32(normal), (8, 1)))


def test_strip_assembly_follows_gl():
    tri = strips_to_triangles(np.array([[10, 11, 12, 13, 14]]))
    assert tri.tolist() == [[10, 11, 12], [12, 11, 13], [12, 13, 14]]


def test_cube_size_and_sphere_radius_scale_positions():
    assert np.allclose(np.abs(geo.cube(3.0).positions), 1.5)
    s = geo.sphere(2.0, 8, 6)
    assert np.allclose(np.linalg.norm(s.positions, axis=1), 2.0, atol=1e-6)
    assert np.allclose(s.positions, 2.0 * s.normals, atol=1e-6)


# --- errors -----------------------------------------------------------------------


@pytest.mark.parametrize(
    "call,pattern",
    [
        (lambda: geo.sphere(1.0, 0, 16), r"slices must be >= 1"),
        (lambda: geo.sphere(1.0, 20, 1), r"stacks must be >= 2"),
        (lambda: geo.sphere(1.0, 2.5, 16), r"slices must be an integer"),
        (lambda: geo.sphere(float("nan"), 20, 16), r"radius must be finite"),
        (lambda: geo.cone(1.0, 1.0, 20, 0), r"stacks must be >= 1"),
        (lambda: geo.cone(0.0, 0.0, 20, 2), r"base and height"),
        (lambda: geo.cylinder(1.0, 1.0, -3, 2), r"slices must be >= 1"),
        (lambda: geo.torus(0.25, 0.75, 1, 28), r"sides must be >= 2"),
        (lambda: geo.torus(0.25, 0.75, 28, 1), r"rings must be >= 2"),
        (lambda: geo.cube("big"), r"size must be a real number"),
        (lambda: geo.sphere(1.0, 1001, 1000), r"2,002,000 triangles, more than the limit of 2,000,000"),
        (lambda: geo.torus(0.25, 0.75, 1000, 1001), r"limit of 2,000,000"),
        (lambda: geo.cylinder(1.0, 1.0, 1000, 999), r"limit of 2,000,000"),
        (lambda: geo.cone(1.0, 1.0, 1000, 1000), r"limit of 2,000,000"),
        (lambda: mesh_for("dodecahedron", size=2), r"dodecahedron has no argument size"),
        (lambda: mesh_for("klein_bottle"), r"unknown shape 'klein_bottle'"),
    ],
)
def test_bad_arguments_raise_clear_errors(call, pattern):
    with pytest.raises(GeometryError, match=pattern):
        call()
    assert issubclass(GeometryError, ValueError)


def test_limit_is_inclusive():
    assert MAX_TRIANGLES == 2_000_000
    geo.mesh_for("sphere", slices=1000, stacks=1000)  # exactly 2,000,000: allowed
    geo.cache_clear()


# --- caching ------------------------------------------------------------------------


def test_meshes_are_cached_shared_and_read_only():
    geo.cache_clear()
    assert geo.cache_info().currsize == 0  # nothing is built before it is asked for
    a = geo.sphere()
    b = mesh_for("sphere", radius=1, slices=20, stacks=16)
    c = geo.sphere(1.0, 20.0, 16)  # equal arguments, other spellings
    assert a is b is c
    assert geo.cache_info().currsize == 1
    assert mesh_for("torus") is geo.torus(0.25, 0.75, 28, 28)
    assert geo.cache_info().currsize == 2
    assert geo.sphere(1.0, 21, 16) is not a
    with pytest.raises(ValueError):
        a.positions[0, 0] = 5.0
    with pytest.raises(ValueError):
        a.indices[0, 0] = 1


def test_defaults():
    assert geo.DEFAULTS["sphere"] == {"radius": 1.0, "slices": 20, "stacks": 16}
    assert geo.DEFAULTS["torus"] == {"inner_radius": 0.25, "outer_radius": 0.75, "sides": 28, "rings": 28}
    assert mesh_for("cone") is geo.cone(1, 1, 20, 16)
    assert mesh_for("cylinder") is geo.cylinder(1, 1, 20, 16)
    assert mesh_for("teapot") is geo.teapot(1)
    assert mesh_for("cube") is geo.cube(1)


# --- triangles() ----------------------------------------------------------------------


def test_triangles_face_normals_and_2d_vertices():
    m = geo.triangles([[0, 0], [1, 0], [0, 1]])
    assert m.positions.tolist() == [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    assert m.normals.tolist() == [[0, 0, 1]] * 3
    assert m.indices.tolist() == [[0, 1, 2]]
    assert m.front_face == "ccw" and m.colors is None
    m = geo.triangles([[0, 0, 0], [0, 0, 2], [0, 2, 0], [0, 0, 0], [1, 0, 0], [2, 0, 0]])
    assert np.allclose(m.normals[:3], [[-1, 0, 0]] * 3)  # flat, per-vertex copies
    assert m.normals[3:].tolist() == [[0, 0, 1]] * 3  # zero area: GL's initial normal


def test_triangles_given_normals_and_colors():
    m = geo.triangles(
        [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
        normals=[[0, 0, 2], [0, 0, 1], [1, 0, 0]],
        colors=[[1, 0, 0, 1], [0, 1, 0, 0.5], [0, 0, 1, 0.25]],
    )
    assert m.normals.tolist() == [[0, 0, 2], [0, 0, 1], [1, 0, 0]]  # as given
    assert m.colors.dtype == np.float32 and m.colors.shape == (3, 4)
    assert m.colors[1].tolist() == [0, 1, 0, 0.5]
    rgb = geo.triangles([[0, 0], [1, 0], [0, 1]], colors=[[1, 0, 0]] * 3)
    assert rgb.colors.tolist() == [[1, 0, 0, 1]] * 3  # RGB gets alpha 1


@pytest.mark.parametrize(
    "kwargs,pattern",
    [
        (dict(vertices=[[0, 0, 0], [1, 0, 0]]), r"in threes"),
        (dict(vertices=[[0, 0, 0, 0]] * 3), r"vertices must be a list of \[2 or 3\]"),
        (dict(vertices=[[0, 0]] * 3, normals=[[0, 0, 1]] * 2), r"normals has 2 entries"),
        (dict(vertices=[[0, 0]] * 3, colors=[[1, 1]] * 3), r"colors must be"),
        (dict(vertices=[[0, float("inf")]] * 3), r"finite"),
    ],
)
def test_triangles_errors(kwargs, pattern):
    with pytest.raises(GeometryError, match=pattern):
        geo.triangles(**kwargs)


# --- property-based --------------------------------------------------------------


@settings(max_examples=40, deadline=None)
@given(
    shape=st.sampled_from(["sphere", "cone", "cylinder", "torus"]),
    a=st.integers(min_value=3, max_value=40),
    b=st.integers(min_value=2, max_value=30),
    size=st.floats(min_value=0.1, max_value=5.0),
)
def test_round_solids_properties(shape, a, b, size):
    if shape == "torus":
        b = max(b, 3)  # with 2 rings (or sides) freeglut's torus is flat, edge-on
        mesh = geo.torus(size * 0.3, size, a, b)
        expected = (a * b, 2 * a * b)
    elif shape == "sphere":
        mesh = geo.sphere(size, a, b)
        expected = (a * (b - 1) + 2, 2 * a * b)
    elif shape == "cone":
        mesh = geo.cone(size, size * 1.5, a, b)
        expected = (a * (b + 2) + 1, 2 * a * (b + 1))
    else:
        mesh = geo.cylinder(size, size * 1.5, a, b)
        expected = (a * (b + 3) + 2, 2 * a * (b + 2))
    assert (mesh.vertex_count, mesh.triangle_count) == expected
    assert np.abs(np.linalg.norm(mesh.normals, axis=1) - 1.0).max() < 1e-6
    n, length = face_normals(mesh)
    big = length > 1e-6 * length.max()
    agree = np.einsum("ij,ij->i", n[big], mesh.triangle_normals().astype(np.float64).sum(axis=1)[big])
    assert np.all(agree > 0)
