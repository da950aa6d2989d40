"""Parity of tutor.geometry with freeglut's glutSolid* (the installed freeglut 3.x).

One subprocess (tests/freeglut_capture.py, under a private Xvfb) draws every
case below with freeglut in GL feedback mode and writes an .npz: the
triangles GL emitted, in order, with each corner's object-space position and
normal (normals recovered by lighting). Each case then checks, against our
mesh drawn in the same order:

* the same number of triangles (degenerate ones included: Mesa's feedback
  reports zero-area triangles, e.g. at the sphere's poles, and so do we);
* every corner's position and normal within 1e-5 (TOL), in the same order
  inside every triangle;
* flat-shaded pictures (GL_FLAT, depth tested, two views) of freeglut's
  solid and of our mesh drawn with glDrawElements are identical, which pins
  the provoking vertex (Mesa's feedback ignores GL_FLAT).

Skipped, with the reason, only if Xvfb, freeglut or PyOpenGL is missing.
"""
from __future__ import annotations

import ctypes.util
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import tutor.geometry as geo

TOL = 1e-5
HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

try:
    import OpenGL  # noqa: F401

    _HAVE_PYOPENGL = True
except ImportError:  # pragma: no cover
    _HAVE_PYOPENGL = False

_MISSING = [
    what
    for what, ok in (
        ("Xvfb", shutil.which("Xvfb") is not None),
        ("freeglut (libglut)", ctypes.util.find_library("glut") is not None),
        ("PyOpenGL", _HAVE_PYOPENGL),
    )
    if not ok
]
pytestmark = pytest.mark.skipif(bool(_MISSING), reason=f"needs {', '.join(_MISSING)} for the freeglut oracle")

# (key, freeglut name, GLUT argument list, our function). The first teapot
# must be size 1: freeglut computes the teapot's normals once, on the first
# call in a process, at that call's size.
CASES = [
    ("teapot-default", "Teapot", [1.0], geo.teapot),
    ("teapot-small", "Teapot", [0.5], geo.teapot),
    ("teapot-large", "Teapot", [2.0], geo.teapot),
    ("teapot-odd", "Teapot", [1.3], geo.teapot),
    ("sphere-default", "Sphere", [1.0, 20, 16], geo.sphere),
    ("sphere-coarse", "Sphere", [0.7, 3, 2], geo.sphere),
    ("sphere-one-slice", "Sphere", [1.0, 1, 2], geo.sphere),
    ("sphere-fine", "Sphere", [1.5, 64, 48], geo.sphere),
    ("cube-default", "Cube", [1.0], geo.cube),
    ("cube-small", "Cube", [0.25], geo.cube),
    ("cube-large", "Cube", [2.5], geo.cube),
    ("cone-default", "Cone", [1.0, 1.0, 20, 16], geo.cone),
    ("cone-coarse", "Cone", [0.5, 2.0, 3, 1], geo.cone),
    ("cone-fine", "Cone", [1.2, 0.8, 64, 32], geo.cone),
    ("torus-default", "Torus", [0.25, 0.75, 28, 28], geo.torus),
    ("torus-coarse", "Torus", [0.1, 0.5, 3, 3], geo.torus),
    ("torus-flat", "Torus", [0.3, 0.6, 2, 5], geo.torus),
    ("torus-fine", "Torus", [0.2, 1.0, 64, 64], geo.torus),
    ("cylinder-default", "Cylinder", [1.0, 1.0, 20, 16], geo.cylinder),
    ("cylinder-coarse", "Cylinder", [0.3, 1.3, 3, 1], geo.cylinder),
    ("cylinder-fine", "Cylinder", [0.8, 2.0, 64, 32], geo.cylinder),
    ("tetrahedron", "Tetrahedron", [], geo.tetrahedron),
    ("octahedron", "Octahedron", [], geo.octahedron),
    ("dodecahedron", "Dodecahedron", [], geo.dodecahedron),
    ("icosahedron", "Icosahedron", [], geo.icosahedron),
    ("rhombic-dodecahedron", "RhombicDodecahedron", [], geo.rhombic_dodecahedron),
]
CASE_IDS = [c[0] for c in CASES]


def compare(mesh: geo.Mesh, pos: np.ndarray, nrm: np.ndarray, tol: float = TOL) -> dict:
    """Compare ``mesh`` with freeglut's feedback triangles.

    Parameters
    ----------
    mesh : Mesh
    pos, nrm : (T, 3, 3) float
        Corner positions and normals of the T triangles GL drew, in order.

    Returns
    -------
    dict
        ``problems`` (list of str, empty when they agree), ``pos_err`` and
        ``nrm_err`` (max abs differences, nan if the counts differ).
    """
    if pos.shape != (mesh.triangle_count, 3, 3):
        return {
            "problems": [f"freeglut drew {pos.shape[0]} triangles, the mesh has {mesh.triangle_count}"],
            "pos_err": float("nan"),
            "nrm_err": float("nan"),
        }
    dp = np.abs(mesh.triangle_vertices().astype(np.float64) - pos)
    dn = np.abs(mesh.triangle_normals().astype(np.float64) - nrm)
    problems = []
    for name, d in (("position", dp), ("normal", dn)):
        bad = np.argwhere(~(d <= tol))  # NaN counts as bad
        if len(bad):
            t, k, _ = bad[0]
            problems.append(
                f"{len(bad)} {name} components off by more than {tol}; first: triangle {t} corner {k}, "
                f"off by {d[t, k].max():.3g}"
            )
    return {"problems": problems, "pos_err": float(dp.max(initial=0.0)), "nrm_err": float(dn.max(initial=0.0))}


def _start_xvfb() -> tuple[subprocess.Popen, str]:
    read_fd, write_fd = os.pipe()
    proc = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
        pass_fds=(write_fd,),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.close(write_fd)
    with os.fdopen(read_fd) as pipe:
        number = pipe.readline().strip()  # Xvfb picks a free display and reports it
    if not number:
        proc.kill()
        raise RuntimeError("Xvfb did not start")
    return proc, ":" + number


@pytest.fixture(scope="session")
def freeglut_capture(tmp_path_factory):
    """Run the oracle once per session; return the loaded .npz as a dict."""
    tmp = tmp_path_factory.mktemp("freeglut")
    cases_file = tmp / "cases.json"
    cases_file.write_text(json.dumps([{"key": k, "shape": s, "args": a} for k, s, a, _ in CASES]))
    meshes = {}
    for key, _, args, fn in CASES:
        mesh = fn(*args)
        meshes[f"{key}/positions"] = mesh.positions
        meshes[f"{key}/normals"] = mesh.normals
        meshes[f"{key}/indices"] = mesh.indices
    meshes_file = tmp / "meshes.npz"
    np.savez(meshes_file, **meshes)
    out_file = tmp / "capture.npz"
    xvfb, display = _start_xvfb()
    try:
        env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
        env["DISPLAY"] = display
        env["PYTHONPATH"] = os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")])
        run = subprocess.run(
            [sys.executable, str(HERE / "freeglut_capture.py"), str(cases_file), str(out_file), str(meshes_file)],
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
        )
    finally:
        xvfb.terminate()
        try:
            xvfb.wait(timeout=10)
        except subprocess.TimeoutExpired:
            xvfb.kill()
    assert run.returncode == 0, f"freeglut capture failed:\n{run.stdout}\n{run.stderr}"
    with np.load(out_file) as data:
        return {k: data[k] for k in data.files}


def test_oracle_is_fixed_function_freeglut_3(freeglut_capture):
    version = int(freeglut_capture["info/glut_version"])
    assert version >= 30000, f"freeglut 3.x expected, GLUT_VERSION {version}"
    assert "Core" not in str(freeglut_capture["info/version"]), "the oracle needs a compatibility context"


@pytest.mark.parametrize("key,name,args,fn", CASES, ids=CASE_IDS)
def test_matches_freeglut(freeglut_capture, key, name, args, fn):
    mesh = fn(*args)
    counts = freeglut_capture[f"{key}/count"]
    assert np.all(counts == 3), "freeglut drew a polygon that is not a triangle (clipped?)"
    result = compare(mesh, freeglut_capture[f"{key}/pos"], freeglut_capture[f"{key}/nrm"])
    assert not result["problems"], "; ".join(result["problems"])


@pytest.mark.parametrize("key,name,args,fn", CASES, ids=CASE_IDS)
def test_flat_shaded_picture_matches_freeglut(freeglut_capture, key, name, args, fn):
    theirs = freeglut_capture[f"{key}/flat_glut"]
    ours = freeglut_capture[f"{key}/flat_mesh"]
    t = fn(*args).triangle_vertices().astype(np.float64)
    area = np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).sum()
    if area > 1e-6:  # (a one-slice sphere has no area: nothing to see)
        assert (np.abs(theirs[..., :3].astype(int) - 128).max(axis=-1) > 1).sum() > 50, "nothing was drawn"
    differing = int((theirs != ours).any(axis=-1).sum())
    assert differing == 0, f"{differing} pixels differ"


def test_parity_report(freeglut_capture):
    """Every case's worst difference, printed (see with -s), and all within 1e-5."""
    rows = []
    worst = 0.0
    for key, _, args, fn in CASES:
        r = compare(fn(*args), freeglut_capture[f"{key}/pos"], freeglut_capture[f"{key}/nrm"])
        worst = max(worst, r["pos_err"], r["nrm_err"])
        rows.append(f"{key:22s} triangles {fn(*args).triangle_count:6d}  pos {r['pos_err']:.2e}  nrm {r['nrm_err']:.2e}")
    print("\nfreeglut parity (max abs difference):\n" + "\n".join(rows))
    assert worst <= 1e-5, worst


# --- negative controls: the comparison must catch a single wrong value ------------------


@pytest.fixture
def sphere_capture(freeglut_capture):
    return geo.sphere(1.0, 20, 16), freeglut_capture["sphere-default/pos"], freeglut_capture["sphere-default/nrm"]


def _perturbed(mesh: geo.Mesh, positions=None, normals=None, indices=None) -> geo.Mesh:
    return geo.Mesh(
        mesh.positions if positions is None else positions,
        mesh.normals if normals is None else normals,
        mesh.indices if indices is None else indices,
        mesh.front_face,
    )


def test_compare_flags_one_moved_vertex(sphere_capture):
    mesh, pos, nrm = sphere_capture
    assert not compare(mesh, pos, nrm)["problems"]
    moved = mesh.positions.copy()
    moved[157, 1] += 3 * TOL
    assert compare(_perturbed(mesh, positions=moved), pos, nrm)["problems"]


def test_compare_flags_one_wrong_normal(sphere_capture):
    mesh, pos, nrm = sphere_capture
    bent = mesh.normals.copy()
    bent[42, 2] -= 3 * TOL
    problems = compare(_perturbed(mesh, normals=bent), pos, nrm)["problems"]
    assert problems and "normal" in problems[0]


def test_compare_flags_rotated_triangle_and_missing_triangle(sphere_capture):
    mesh, pos, nrm = sphere_capture
    rotated = mesh.indices.copy()
    rotated[100] = rotated[100, [1, 2, 0]]  # same triangle, other provoking vertex
    assert compare(_perturbed(mesh, indices=rotated), pos, nrm)["problems"]
    assert compare(_perturbed(mesh, indices=mesh.indices[:-1]), pos, nrm)["problems"]
