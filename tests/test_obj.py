"""OBJ models (issue 12): the reader, glm's normals and unitize, the scene field, the
renderer's .mtl groups, and each shipped model's picture against its exported C
program under Mesa."""

from __future__ import annotations

import ast
import dataclasses
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import codegen_harness as ch
from test_render_vs_mesa import compare
from tutor.geometry import GeometryError, ObjError, obj, object_model, shipped_models
from tutor.render.headless import Offscreen, render_scene
from tutor.scene import (ColorMaterial, Material, Object, SceneError, Transform, dumps_scene, load_scene, parse_scene,
                         save_scene)

ROOT = Path(__file__).resolve().parent.parent


def _write(tmp_path: Path, text: str | bytes, name: str = "m.obj") -> Path:
    p = tmp_path / name
    p.write_bytes(text.encode() if isinstance(text, str) else text)
    return p


SQUARE = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"


# -- the reader ------------------------------------------------------------------------------


def test_polygon_is_glms_fan(tmp_path):
    p = _write(tmp_path, SQUARE + "v 0.5 1.5 0\nf 1 2 3 5 4\n")
    m = obj.build_obj(p, normals="facet", unitize_model=False)
    corners = m.mesh.positions[m.mesh.indices]
    want = [[(0, 0, 0), (1, 0, 0), (1, 1, 0)], [(0, 0, 0), (1, 1, 0), (0.5, 1.5, 0)], [(0, 0, 0), (0.5, 1.5, 0), (0, 1, 0)]]
    assert np.array_equal(corners, np.array(want, dtype=np.float32))


def test_reference_forms_negative_indices_comments_and_crlf(tmp_path):
    text = ("# a comment\r\nv 0 0 0\r\nv 1 0 0 # trailing comment\r\nv 0 1 0\r\nvt 0 0\r\nvt 1 0\r\nvt 0 1\r\n"
            "vn 0 0 1\r\nvn 0 0 -1\r\n"
            "f 1/1/1 2/2/1 3/3/1\r\nf -3//-1 -2//-1 -1//-1\r\nf 1/1 2/2 3/3\r\nf -3 -2 -1\r\n")
    p = _write(tmp_path, text)
    m = obj.build_obj(p, normals="file", unitize_model=False)
    assert m.mesh.triangle_count == 4
    n = m.mesh.normals[m.mesh.indices]
    assert np.array_equal(n[0], np.tile([0, 0, 1], (3, 1))) and np.array_equal(n[1], np.tile([0, 0, -1], (3, 1)))
    corners = m.mesh.positions[m.mesh.indices]
    assert all(np.array_equal(corners[k], np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]])) for k in range(4))
    # the faces without vn take their facet normal, and the file is told so
    assert np.array_equal(n[2:], np.tile([0, 0, 1], (2, 3, 1)))
    assert m.warnings == (f"{p}:12: 2 triangles have no normals (v//n) although normals = \"file\"; "
                          "they take their facet normals",)


def test_groups_usemtl_and_mtllib(tmp_path):
    _write(tmp_path, "newmtl red\nKa 0.1 0 0\nKd 0.9 0 0\nKs 0.5 0.5 0.5\nKe 0.1 0.2 0.3\nNs 500\nd 0.5\n"
                     "# the next has only Kd: glm's defaults for the rest\nnewmtl blue\nKd 0 0 1\n", "m.mtl")
    text = ("mtllib m.mtl\n" + SQUARE + "g first\nusemtl red\nf 1 2 3\ng second\nusemtl blue\nf 1 3 4\n"
            "usemtl red\nf 2 3 4\n")
    m = obj.build_obj(_write(tmp_path, text))
    assert [(g.name, g.first, g.count) for g in m.groups] == [("red", 0, 2), ("blue", 2, 1)]
    red, blue = m.groups[0].material, m.groups[1].material
    assert red.ambient == (pytest.approx(0.1), 0.0, 0.0, 0.5) and red.diffuse == (pytest.approx(0.9), 0.0, 0.0, 0.5)
    assert red.emission[:3] == pytest.approx((0.1, 0.2, 0.3)) and red.shininess == pytest.approx(500 / 1000 * 128)
    assert blue.ambient == pytest.approx((0.2, 0.2, 0.2, 1.0)) and blue.specular == (0.0, 0.0, 0.0, 1.0)
    assert blue.shininess == 65.0 and m.warnings == ()
    # the triangles of each group follow the file's order: red's are faces 1 and 3
    corners = m.mesh.positions[m.mesh.indices]
    assert np.array_equal(corners[1][:, :2], obj.unitize(np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.0]]))[[1, 2, 3]][:, :2])


def test_forward_references_and_mtl_names_with_spaces(tmp_path):
    # glm counts the vertices in a first pass, so a face may name a vertex written after it
    _write(tmp_path, "newmtl red\nKd 1 0 0\n", "my red.mtl")
    p = _write(tmp_path, "mtllib my red.mtl\nusemtl red\nf 1 2 3\n" + SQUARE + "f -4 -3 -2\n")
    m = obj.build_obj(p)
    assert m.mesh.triangle_count == 2 and m.groups[0].material.diffuse[:3] == (1.0, 0.0, 0.0)
    assert np.array_equal(m.mesh.positions[0:3], m.mesh.positions[3:6])
    with pytest.raises(ObjError, match=r":3: vertex index -1 is out of range \(1..4, or -1..-0 counted back"):
        obj.build_obj(_write(tmp_path, "mtllib my red.mtl\nusemtl red\nf 1 2 -1\n" + SQUARE))


def test_a_groups_material_named_after_its_faces_as_glm_reads_it(tmp_path):
    # Nate's al.obj lists every face first and only then "group NAME" + "usemtl NAME": glm gives
    # the whole group the material (its parser takes any word starting with g as a group)
    _write(tmp_path, "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n", "m.mtl")
    text = ("mtllib m.mtl\n" + SQUARE + "g a\nf 1 2 3\ng b\nf 1 3 4\nusemtl blue\nf 2 3 4\n"
            "group a\nusemtl red\n")
    m = obj.build_obj(_write(tmp_path, text))
    assert [(g.name, g.first, g.count) for g in m.groups] == [("red", 0, 1), ("blue", 1, 2)]


def test_missing_mtl_warns_and_falls_back_to_the_object(tmp_path):
    p = _write(tmp_path, "mtllib nowhere.mtl\n" + SQUARE + "usemtl red\nf 1 2 3\n")
    m = obj.build_obj(p)
    assert [g.material for g in m.groups] == [None]
    assert len(m.warnings) == 1 and f"{p}:1: mtllib nowhere.mtl" in m.warnings[0]


def test_unknown_material_warns(tmp_path):
    _write(tmp_path, "newmtl red\nKd 1 0 0\n", "m.mtl")
    m = obj.build_obj(_write(tmp_path, "mtllib m.mtl\n" + SQUARE + "usemtl green\nf 1 2 3\n"))
    assert m.groups[0].material is None and "usemtl green" in m.warnings[0] and ":6:" in m.warnings[0]


@pytest.mark.parametrize("text,line,words", [
    (SQUARE + "f 1 2 9\n", 5, "vertex index 9 is out of range"),
    (SQUARE + "f 1 2 -5\n", 5, "vertex index -5 is out of range"),
    (SQUARE + "f 1 2 0\n", 5, "vertex index 0 is out of range"),
    (SQUARE + "vn 0 0 1\nf 1//2 2//1 3//1\n", 6, "normal index 2 is out of range"),
    ("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", 2, "nan is not a finite number"),
    ("v 0 0 0\nv 1 0 inf\n", 2, "inf is not a finite number"),
    (SQUARE + "f 1 2\n", 5, "a face needs at least 3 vertices, got 2"),
    ("v 0 0\n", 1, "v needs 3 to 7 numbers, got 2"),
    ("v 0 0 zero\n", 1, "'zero' is not a number"),
    (SQUARE + "f 1 2 3/1/1/1\n", 5, "is not v, v/t, v//n or v/t/n"),
    (SQUARE + "f 1 2 3/4\n", 5, "texture coordinate index 4 is out of range"),
])
def test_bad_input_is_one_line_with_file_and_line(tmp_path, text, line, words):
    p = _write(tmp_path, text)
    with pytest.raises(ObjError) as e:
        obj.build_obj(p)
    message = str(e.value)
    assert message.startswith(f"{p}:{line}: ") and words in message and "\n" not in message


def test_not_utf8_names_the_line(tmp_path):
    p = _write(tmp_path, SQUARE.encode() + b"g caf\xe9\nf 1 2 3\n")
    with pytest.raises(ObjError, match=rf"^{p}:5: not UTF-8"):
        obj.build_obj(p)


def test_over_budget(tmp_path, monkeypatch):
    monkeypatch.setattr(obj, "MAX_TRIANGLES", 2)
    p = _write(tmp_path, SQUARE + "f 1 2 3\nf 1 2 3 4\n")
    with pytest.raises(ObjError, match=rf"^{p}:6: more than 2 triangles"):
        obj.build_obj(p)
    monkeypatch.setattr(obj, "MAX_OBJ_BYTES", 10)
    with pytest.raises(ObjError, match=rf"^{p}: the file is {p.stat().st_size} bytes; the limit is 10"):
        obj.build_obj(p)


def test_no_faces(tmp_path):
    p = _write(tmp_path, SQUARE)
    with pytest.raises(ObjError, match=rf"^{p}: no faces"):
        obj.build_obj(p)


# -- glm's normals and unitize, against independent computations -------------------------------


def _glm_vertex_normals(positions, triangles, angle):
    """glmVertexNormals as its comment describes it, in plain Python (float64)."""
    facets = []
    for a, b, c in triangles:
        n = np.cross(positions[b] - positions[a], positions[c] - positions[a])
        facets.append(n / np.linalg.norm(n) if np.linalg.norm(n) > 0 else n)  # zero area: (0, 0, 0), not glm's 0/0
    cos_angle = math.cos(math.radians(angle))
    out = np.zeros((len(triangles), 3, 3))
    for v in range(len(positions)):
        members = [t for t in range(len(triangles)) if v in triangles[t]][::-1]  # newest first, as glm links them
        if not members:
            continue
        ref = facets[members[0]]
        averaged = [t for t in members if float(np.dot(facets[t], ref)) > cos_angle]
        avg = sum(facets[t] for t in averaged) if averaged else np.zeros(3)
        avg = avg / np.linalg.norm(avg) if np.linalg.norm(avg) > 0 else avg
        for t in members:
            out[t, list(triangles[t]).index(v)] = avg if t in averaged else facets[t]
    return out


@pytest.mark.parametrize("model,angle", [("fish", 90.0), ("fish", 30.0), ("car", 90.0), ("goblet", 45.0)])
def test_vertex_normals_are_glms(model, angle):
    path = dict(shipped_models())[model]
    parsed = obj.parse_obj(path.read_text(), str(path))
    positions = obj.unitize(np.asarray(parsed.positions)).astype(np.float64)
    tris = [tuple(t) for t in np.reshape(parsed.tri_v, (-1, 3))]
    want = _glm_vertex_normals(positions, tris, angle)
    m = obj.build_obj(path, normals="smooth", smoothing_angle=angle, materials="object")
    got = m.mesh.normals[m.mesh.indices]
    assert np.abs(got - want).max() < 2e-6


def test_smoothing_angle_keeps_a_cubes_edges():
    text = ("v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
            "f 5 6 7 8\nf 2 1 4 3\nf 6 2 3 7\nf 1 5 8 4\nf 8 7 3 4\nf 1 2 6 5\n")
    parsed = obj.parse_obj(text, "cube")
    tris = [tuple(t) for t in np.reshape(parsed.tri_v, (-1, 3))]
    pos = np.asarray(parsed.positions, dtype=np.float64)
    for angle, hard in ((89.0, True), (90.0, True), (91.0, False)):
        got = obj.vertex_normals(np.array(tris), obj.facet_normals(pos[np.array(tris)]), angle)
        assert np.abs(got - _glm_vertex_normals(pos, tris, angle)).max() < 1e-6
        assert (np.abs(np.abs(got).max(axis=2) - 1) < 1e-6).all() == hard  # axis normals: hard edges


def test_unitize_is_glms():
    v = np.array([[-1.0, 0.0, 2.0], [3.0, 1.0, 2.5], [0.0, -4.0, 3.0]])
    # glm: width |max| + |min| per axis, scale 2 / the largest, about the box's center
    extent = np.abs(v.max(0)) + np.abs(v.min(0))
    want = (v - (v.max(0) + v.min(0)) / 2) * (2 / extent.max())
    assert np.abs(obj.unitize(v) - want).max() < 1e-6


# -- the scene field -------------------------------------------------------------------------


def _obj_scene_text(path: str, extra: str = "") -> str:
    return f'format = 1\n[state]\nlighting = true\n[[lights]]\nid = 0\n[[objects]]\nshape = "obj"\npath = "{path}"\n{extra}'


def test_path_is_relative_to_the_scene_file_and_saved_relative(tmp_path):
    (tmp_path / "models").mkdir()
    _write(tmp_path / "models", SQUARE + "f 1 2 3 4\n")
    scene_file = tmp_path / "scene.toml"
    scene_file.write_text(_obj_scene_text("models/m.obj", 'normals = "facet"\nsmoothing_angle = 45\nunitize = false\n'))
    scene = load_scene(scene_file)
    o = scene.objects[0]
    assert o.arg_dict == {"path": str(tmp_path / "models" / "m.obj"), "normals": "facet", "smoothing_angle": 45.0,
                          "unitize": False, "materials": "mtl"}
    assert object_model(o).mesh.triangle_count == 2
    other = tmp_path / "elsewhere"
    other.mkdir()
    save_scene(scene, other / "copy.toml")
    assert 'path = "../models/m.obj"' in (other / "copy.toml").read_text()
    assert load_scene(other / "copy.toml") == scene


@pytest.mark.parametrize("extra,where,words", [
    ("", None, None),
    ('normals = "vertex"\n', "objects[0].normals", "'vertex' is not one of 'file', 'facet', 'smooth'"),
    ("smoothing_angle = 200\n", "objects[0].smoothing_angle", "0..180"),
    ('unitize = "yes"\n', "objects[0].unitize", None),
    ('materials = "none"\n', "objects[0].materials", "'mtl', 'object'"),
    ("radius = 1\n", "objects[0].radius", "unknown key"),
])
def test_scene_field_values_are_checked(extra, where, words):
    text = _obj_scene_text("m.obj", extra)
    if where is None:
        assert parse_scene(text).objects[0].arg("path") == "m.obj"  # no scene file: kept as written
        return
    with pytest.raises(SceneError) as e:
        parse_scene(text)
    assert where in str(e.value) and (words is None or words in str(e.value))


def test_scene_field_path_is_required():
    with pytest.raises(SceneError, match=r"objects\[0\].path: missing"):
        parse_scene('format = 1\n[[objects]]\nshape = "obj"\n')
    with pytest.raises(SceneError, match=r"objects\[0\].path: empty"):
        parse_scene(_obj_scene_text(""))


def test_bad_obj_through_the_cli_is_one_line(tmp_path):
    _write(tmp_path, SQUARE + "f 1 2 7\n")
    (tmp_path / "s.toml").write_text(_obj_scene_text("m.obj"))
    for command in (["render", str(tmp_path / "s.toml"), "-o", str(tmp_path / "o.png")],
                    ["export-c", str(tmp_path / "s.toml"), "-o", str(tmp_path / "o.c")]):
        r = subprocess.run([sys.executable, "-m", "tutor", *command], cwd=ROOT, capture_output=True, text=True)
        assert r.returncode == 1, r.stderr
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and f"{tmp_path / 'm.obj'}:5: vertex index 7 is out of range" in lines[0], r.stderr


# -- the shipped models ----------------------------------------------------------------------


def test_at_least_five_models_ship_and_the_script_made_them():
    names = [n for n, _ in shipped_models()]
    assert len(names) >= 5 and "soccerball" in names
    for _, path in shipped_models():
        assert path.with_suffix(".mtl").is_file()
        assert "made by scripts/make_models.py" in path.read_text().splitlines()[0]


#: The CPU features and libraries a float result could depend on, each turned another way (issue 24:
#: the soccer ball was out of date on another machine: a vertex merged by a key rounded to 6 decimals).
MACHINES = {"native": {}, "no X86_V3 kernels": {"NPY_DISABLE_CPU_FEATURES": "X86_V3"},
            "OpenBLAS as a Prescott, one thread": {"OPENBLAS_CORETYPE": "Prescott", "OPENBLAS_NUM_THREADS": "1",
                                                  "OMP_NUM_THREADS": "1"},
            "another hash seed": {"PYTHONHASHSEED": "12345"}}


@pytest.mark.parametrize("machine", list(MACHINES))
def test_make_models_writes_the_committed_bytes_on_every_cpu(machine):
    env = {**os.environ, **MACHINES[machine]}
    r = subprocess.run([sys.executable, "scripts/make_models.py", "--check"], cwd=ROOT, capture_output=True, text=True,
                       env=env, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "presets/models/ is up to date", r.stdout + r.stderr


def test_make_models_check_fails_on_one_changed_byte(tmp_path):
    run = [sys.executable, "scripts/make_models.py", "--out", str(tmp_path)]
    assert subprocess.run(run, cwd=ROOT, capture_output=True, timeout=120).returncode == 0
    path = tmp_path / "soccerball.obj"
    assert path.read_bytes() == (obj.models_dir() / "soccerball.obj").read_bytes()
    data = bytearray(path.read_bytes())
    data[-3] ^= 1
    path.write_bytes(bytes(data))
    r = subprocess.run([*run, "--check"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 1 and r.stdout.strip() == "out of date: soccerball.obj", r.stdout


def test_make_models_uses_no_float_kernels_and_merges_vertices_by_exact_keys():
    """No numpy (its SIMD kernels and BLAS differ between CPUs); a vertex is shared by the key it
    was made with, so two copies of one point that differ in the last bit are still one vertex."""
    tree = ast.parse((ROOT / "scripts" / "make_models.py").read_text())
    imported = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    imported |= {n.module.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    assert not imported & {"numpy", "scipy"}, imported
    sys.path.insert(0, str(ROOT / "scripts"))
    try:
        import make_models
    finally:
        sys.path.remove(str(ROOT / "scripts"))
    b = make_models.Builder()
    x = 0.1234565  # on the boundary of round(x, 6): one ulp decides, as between two CPUs
    b.face("g", "m", [(("a",), (x, 0, 0)), (("b",), (1, 0, 0)), (("c",), (0, 1, 0))])
    b.face("g", "m", [(("a",), (math.nextafter(x, 1), 0, 0)), (("c",), (0, 1, 0)), (("d",), (0, 0, 1))])
    assert len(b.vertices) == 4 and b.faces[1][2][0] == b.faces[0][2][0]


def test_soccer_ball_has_black_pentagons_and_white_hexagons():
    m = object_model(load_scene("lightposition").objects[0])
    groups = {g.name: g for g in m.groups}
    assert set(groups) == {"black", "white"} and m.warnings == ()
    assert groups["black"].material.diffuse[0] < 0.2 < 0.9 < groups["white"].material.diffuse[0]
    assert groups["white"].count == 2 * groups["black"].count  # 20 hexagons of 6 sides, 12 pentagons of 5


def test_mtl_groups_are_drawn_with_their_materials():
    scene = load_scene("lightposition")
    o = scene.objects[0]
    plain = dataclasses.replace(o, args=tuple((k, "object" if k == "materials" else v) for k, v in o.args))
    mtl_img = render_scene(scene).astype(int)
    plain_img = render_scene(dataclasses.replace(scene, objects=(plain,))).astype(int)
    lit = plain_img.max(axis=2) > 100  # the lit side of the ball in GL's default material
    black = lit & ((plain_img - mtl_img).max(axis=2) > 60)  # ... much darker where the .mtl's black panels are
    assert lit.sum() > 10_000 and 0.1 < black.sum() / lit.sum() < 0.5, black.sum() / lit.sum()


def model_scene(name: str):
    """lightposition's set-up with one shipped model in place of the soccer ball, turned to show its sides."""
    scene = load_scene("lightposition")
    o = scene.objects[0]
    path = str(dict(shipped_models())[name])
    return dataclasses.replace(scene, size=(200, 200), objects=(
        dataclasses.replace(o, args=tuple((k, path if k == "path" else v) for k, v in o.args),
                            transform=(Transform("rotate", (35.0, 1.0, 1.0, 0.0)),)),))


_MISSING = ch.missing_tools()


@pytest.fixture(scope="module")
def display():
    if _MISSING:
        pytest.skip(f"missing {_MISSING}")
    with ch.Xvfb() as d:
        yield d


@pytest.mark.parametrize("name", [n for n, _ in shipped_models()] + ["lightposition"])
def test_model_matches_its_exported_c_under_mesa(display, tmp_path, name):
    scene = load_scene(name) if name == "lightposition" else model_scene(name)
    ref = ch.compile_and_dump(scene, tmp_path, display=display)
    off = Offscreen(*scene.size)
    try:
        ours = off.render(scene)
    finally:
        off.release()
    stats = compare(ref, ours, f"obj-{name}")
    assert stats["ok"] and stats["within_1"] >= 0.999, stats
    assert len(np.unique(ref.reshape(-1, 3), axis=0)) > 50, "a blank reference"
    assert not (tmp_path / Path(scene.objects[0].arg("path")).name).exists()  # the program read no file


def test_exported_c_holds_the_model_as_arrays():
    from tutor.codegen import program_text

    text = program_text(load_scene("lightposition"))
    mentions = [line.strip() for line in text.splitlines() if "soccerball" in line]
    assert mentions and all(line.startswith("/*") for line in mentions)  # named in a comment, never opened
    assert "static const GLfloat obj0_vertices[" in text and "glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, obj0_mtl0_diffuse)" in text


def test_a_round_trip_of_an_obj_scene_keeps_its_picture(tmp_path):
    scene = load_scene("lightposition")
    save_scene(scene, tmp_path / "lp.toml")
    again = load_scene(tmp_path / "lp.toml")
    assert again == scene and np.array_equal(render_scene(again), render_scene(scene))
    assert 'path = "../models/soccerball.obj"' in dumps_scene(scene, ROOT / "presets" / "scenes")


def test_other_arguments_are_refused_by_the_builder():
    with pytest.raises(GeometryError, match="normals must be one of"):
        obj.build_obj("x.obj", normals="vertex")
    with pytest.raises(GeometryError, match="materials must be one of"):
        obj.build_obj("x.obj", materials="none")
    assert Object(shape="obj").arg_dict == {"path": "", "normals": "smooth", "smoothing_angle": 90.0,
                                            "unitize": True, "materials": "mtl"}


# -- the window's model edits (File > Import model, the Models menu) --------------------------


def test_use_model_replaces_the_selected_shape_and_keeps_its_material(tmp_path):
    from tutor.app.models import use_model
    from tutor.scene import Scene, set_path

    scene = load_scene("lightmaterial")
    before = scene.objects[0]
    path = dict(shipped_models())["goblet"]
    edit, warnings = use_model(scene, 0, path)
    after = set_path(scene, edit.path, edit.new)
    o = after.objects[0]
    assert o.shape == "obj" and o.arg("path") == str(path) and warnings == ()
    assert (o.material, o.transform, o.color) == (before.material, before.transform, before.color)
    assert object_model(o).mesh.triangle_count > 100
    edit, _ = use_model(Scene(), 3, path)  # no object yet: a new one
    assert edit.path == "objects" and edit.new[0].arg("path") == str(path)
    _write(tmp_path, SQUARE + "f 1 2\n")
    with pytest.raises(ObjError, match=r"m.obj:5: a face needs at least 3 vertices"):
        use_model(scene, 0, tmp_path / "m.obj")


def test_why_this_color_on_a_black_panel_uses_its_mtl_material():
    from tutor.app.picking import breakdown, pick

    scene = load_scene("lightposition")
    # per-pixel: the picture evaluates the equation where the breakdown does (Gouraud interpolates colors)
    scene = dataclasses.replace(scene, state=dataclasses.replace(scene.state, shading="per-pixel"))
    img = render_scene(scene).astype(int)
    o = scene.objects[0]
    plain = dataclasses.replace(o, args=tuple((k, "object" if k == "materials" else v) for k, v in o.args))
    lit = render_scene(dataclasses.replace(scene, objects=(plain,))).max(axis=2) > 150
    def inside(mask):  # pixels whose 9 x 9 neighbourhood is all in the mask: away from the seams
        out = mask.copy()
        for dy in range(-4, 5):
            for dx in range(-4, 5):
                out &= np.roll(np.roll(mask, dy, axis=0), dx, axis=1)
        return np.argwhere(out)

    black = inside(lit & (img.max(axis=2) < 60))
    white = inside(lit & (img.min(axis=2) > 150))
    assert len(black) and len(white)
    h, w = img.shape[:2]
    for (y, x), mtl in ((black[len(black) // 2], "black"), (white[len(white) // 2], "white")):
        p = pick(scene, ((x + 0.5) / w, (y + 0.5) / h), (w, h))
        groups = {g.name: g.material for g in object_model(o).groups}
        assert p is not None and p.material == groups[mtl]
        total = np.asarray(breakdown(scene, p)[3][:3]) * 255
        wrong = np.asarray(breakdown(scene, dataclasses.replace(p, material=None))[3][:3]) * 255
        # within 3/255 (the ray through the pixel's center is not quite where the rasterizer samples)
        assert np.abs(total - img[y, x]).max() <= 3, (total, img[y, x])
        assert mtl == "white" or np.abs(wrong - img[y, x]).max() > 30, (wrong, img[y, x])  # the object's own


def _mixed_scene(tmp_path):
    """Two faces with no usemtl (the object's red material), two .mtl green ones: the exported
    program must set the object's material again after the green group."""
    _write(tmp_path, "newmtl green\nKa 0 0.3 0\nKd 0 0.8 0\nKs 0.5 0.5 0.5\nNs 200\n", "m.mtl")
    p = _write(tmp_path, "mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0 0 0.5\n"
                         "usemtl green\nf 3 4 5\nf 4 1 5\nusemtl\nf 1 2 5\nf 2 3 5\n")
    base = load_scene("lightposition")
    o = base.objects[0]
    o = dataclasses.replace(o, args=tuple((k, str(p) if k == "path" else v) for k, v in o.args),
                            material=Material(diffuse=(0.9, 0.1, 0.1, 1.0)), color=(0.2, 0.4, 1.0, 1.0))
    return dataclasses.replace(base, size=(160, 160), objects=(o,))


@pytest.mark.parametrize("variant", ["mixed", "color_material", "two_side"])
def test_groups_with_and_without_mtl_match_the_exported_c(display, tmp_path, variant):
    scene = _mixed_scene(tmp_path)
    assert [g.material is None for g in object_model(scene.objects[0]).groups] == [False, True]
    if variant == "color_material":
        scene = dataclasses.replace(scene, state=dataclasses.replace(scene.state, color_material=ColorMaterial()))
    if variant == "two_side":
        scene = dataclasses.replace(scene, light_model=dataclasses.replace(scene.light_model, two_side=True))
    ref = ch.compile_and_dump(scene, tmp_path / "c", display=display)
    off = Offscreen(*scene.size)
    try:
        ours = off.render(scene)
    finally:
        off.release()
    stats = compare(ref, ours, f"obj-groups-{variant}")
    assert stats["ok"], stats
    red = (ref[..., 0].astype(int) > 2 * ref[..., 1]) & (ref[..., 0] > 60)
    green = (ref[..., 1].astype(int) > 2 * ref[..., 0]) & (ref[..., 1] > 60)
    assert variant == "color_material" or (red.sum() > 500 and green.sum() > 500)  # both materials drawn


# -- the first pass: counting an OBJ file's lines, streamed ------------------------------------------

_WORDS = ["v 1 2 3", "v", "v#", "f#", "f 1 2 3#", "vn\t0 0 1", "vn 0 0 1", "vt 0 0", "f 1 2 3", "f 1 2 3 4 5", "f 1 2",
          "f", "# c", "f 1 2 3 # x", "  f 1 2 3 4", "\tv 1 1 1", "", "fx 1 2 3", "g x", "f  1\t2   3 ", "vt", "vn",
          "vnx 1", "f 1 2 3\r", "é", "f 1 2 3 4 5 6 7 8 9"]


def test_the_block_count_agrees_with_the_line_by_line_count(tmp_path):
    """tutor.scene.budget counts plain blocks with numpy and odd ones line by line; both must give
    the counts and the stopping line the reader's own line-by-line reading gives."""
    import random

    from tutor.scene import budget
    from tutor.scene.files import text_blocks, text_lines

    rng = random.Random(24)
    path = tmp_path / "t.obj"
    for _ in range(1500):
        breaks = ["\n", "\r\n", "\r", "\x0c", "\u2028"] if rng.random() < 0.1 else ["\n"]
        text = "".join(rng.choice(_WORDS) + rng.choice(breaks) for _ in range(rng.randint(0, 40)))
        path.write_bytes(text.encode())
        limits = rng.choice([2, 5, 1000]), rng.choice([2, 5, 1000])
        want = budget.count_obj_lines(enumerate(text.splitlines(), 1), *limits)
        assert budget.count_obj_blocks(text_blocks(path, 1 << 20, 1 << 20), *limits) == want, repr(text)
        assert list(text_lines(path, 1 << 20, 1 << 20)) == list(enumerate(text.splitlines(), 1)), repr(text)


def test_a_large_file_is_streamed_in_blocks_with_its_line_numbers(tmp_path):
    from tutor.scene import budget
    from tutor.scene.files import text_blocks

    path = tmp_path / "big.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\n" + "f 1 2 3\n" * 300_000 + "f 1 2 3 1 2 3\n")
    blocks = list(text_blocks(path, 1 << 30, 1 << 20))
    assert len(blocks) > 1 and blocks[0][0] == 0 and blocks[1][0] == blocks[0][1].count("\n")
    assert budget.count_obj_blocks(iter(blocks)) == budget.ObjCounts(3, 0, 0, 300_004)
    stopped = budget.count_obj_blocks(iter(blocks), max_triangles=200_000)
    assert (stopped.over, stopped.line) == ("triangles", 200_004)


def test_a_face_too_large_for_float32_is_one_line_in_every_command(tmp_path):
    """Coordinates in float32's range whose cross product is not (1e20 with unitize = false): glm's float32
    facet normal overflows. Each command refuses it naming the line, with no numpy warning on stderr."""
    (tmp_path / "m.obj").write_text("v 0 0 0\nv 1e20 0 0\nv 0 1e20 0\nf 1 2 3\n")
    scene = tmp_path / "s.toml"
    scene.write_text('format = 1\n[[objects]]\nshape = "obj"\npath = "m.obj"\nunitize = false\n')
    for args in (["check", str(scene)], ["render", str(scene), "-o", str(tmp_path / "x.png")],
                 ["export-c", str(scene), "-o", str(tmp_path / "x.c")]):
        r = subprocess.run([sys.executable, "-m", "tutor", *args], cwd=ROOT, capture_output=True, text=True, timeout=120)
        out = (r.stdout + r.stderr).strip().splitlines()
        assert r.returncode == 1 and len(out) == 1, (args, out)
        assert "m.obj:4: this face is too large for float32" in out[0] and "Warning" not in out[0], (args, out)
