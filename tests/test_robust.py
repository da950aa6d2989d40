"""Issue 13 ("nothing crashes, nothing is lost"), the command line's part: deep nesting, the
triangle budgets, output paths, and the minor CLI items. Each test fails on the code before it."""

from __future__ import annotations

import fcntl
import os
import stat
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from tutor import geometry
from tutor.cli import main
from tutor.codegen import cfmt, program_text
from tutor.scene import Light, Material, Object, Scene, SceneError, atomic_write, budget, load_scene, parse_scene
from tutor.scene import io as scene_io

ROOT = Path(__file__).resolve().parent.parent


def run(capsys, *argv: str) -> tuple[int, str, str]:
    try:
        rc = main(list(argv))
    except SystemExit as e:
        rc = e.code
    out, err = capsys.readouterr()
    return rc, out, err


def run_sub(*argv: str, timeout: float = 60) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tutor", *argv], cwd=ROOT, capture_output=True, timeout=timeout,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})


# -- deep nesting ---------------------------------------------------------------------------------

def _nested(where: str, depth: int) -> str:
    lists = "[" * depth + "1" + "]" * depth
    tables = "{a=" * depth + "1" + "}" * depth
    return {
        "title": f"title = {lists}\n",
        "ortho": f"[camera]\northo = {lists}\n",
        "vertices": f'[[objects]]\nshape = "triangles"\nvertices = {lists}\n',
        "transform": f'[[objects]]\nshape = "sphere"\ntransform = {lists}\n',
        "material": f'[[objects]]\nshape = "sphere"\nmaterial = {tables}\n',
        "unknown": f"whatever = {tables}\n",
        "clip": f"[state]\nclip_planes = [{lists}]\n",
    }[where]


@pytest.mark.parametrize("where", ["title", "ortho", "vertices", "transform", "material", "unknown", "clip"])
@pytest.mark.parametrize("depth", [340, 400, 990, 5000])
def test_deep_nesting_is_one_problem_not_a_recursion_error(where, depth):
    with pytest.raises(SceneError) as e:
        parse_scene(_nested(where, depth), "deep.toml")
    assert e.value.problems and all("\n" not in str(p) and len(str(p)) < 300 for p in e.value.problems)


@pytest.mark.parametrize("command", [["check"], ["render", "-o", "out.png"], ["export-c"]])
def test_every_command_says_one_line_for_a_deeply_nested_file(tmp_path, capsys, command):
    p = tmp_path / "deep.toml"
    p.write_text(_nested("ortho", 400), encoding="utf-8")
    rc, out, err = run(capsys, command[0], str(p), *command[1:])
    lines = (out + err).splitlines()
    assert rc == 1 and len(lines) == 1 and lines[0].startswith(f"{p}: camera.ortho: ")


# -- budgets --------------------------------------------------------------------------------------

def _spheres(n: int, slices: int, stacks: int) -> str:
    one = f'[[objects]]\nshape = "sphere"\nslices = {slices}\nstacks = {stacks}\n'
    return "format = 1\n" + one * n


def test_scene_wide_budget_names_the_total_and_the_largest_objects():
    # three spheres each under one object's limit (2 x 1000 x 999 triangles), 6 M together
    with pytest.raises(SceneError) as e:
        parse_scene(_spheres(3, 1000, 999) + '[[objects]]\nshape = "cube"\n')
    (p,) = e.value.problems
    assert p.path == "objects"
    assert "5,994,012 triangles" in p.message and f"{budget.MAX_SCENE_TRIANGLES:,}" in p.message
    assert "objects[0] 1,998,000" in p.message and "objects[3]" not in p.message


def test_scene_at_the_budget_loads():
    scene = parse_scene(_spheres(2, 1000, 1000))
    assert sum(budget.object_triangles(o) for o in scene.objects) == budget.MAX_SCENE_TRIANGLES


def test_the_most_objects_of_the_largest_spheres_is_refused_at_once():
    start = time.perf_counter()
    with pytest.raises(SceneError) as e:
        parse_scene(_spheres(scene_io.MAX_OBJECTS, 4096, 4096))
    assert time.perf_counter() - start < 5  # counted, not built
    assert any(p.path == "objects" and "triangles in all" in p.message for p in e.value.problems)
    assert any(p.path == "objects[0]" and "33,554,432 triangles" in p.message for p in e.value.problems)


def test_triangle_lists_have_a_scene_wide_vertex_limit():
    half = scene_io.MAX_TRIANGLE_VERTICES // 2 + 3
    half -= half % 3
    tri = '[[objects]]\nshape = "triangles"\nvertices = [' + ",".join(["[0,0]"] * half) + "]\n"
    with pytest.raises(SceneError) as e:
        parse_scene("format = 1\n" + tri + tri)
    assert [p.path for p in e.value.problems] == ["objects"]
    assert f"{2 * half:,} vertices" in e.value.problems[0].message


def test_transform_steps_have_a_scene_wide_limit():
    per = scene_io.MAX_TRANSFORM_STEPS // 2 + 1
    obj = '[[objects]]\nshape = "cube"\ntransform = [' + ", ".join(["{ scale = [1, 1, 1] }"] * per) + "]\n"
    with pytest.raises(SceneError) as e:
        parse_scene("format = 1\n" + obj + obj)
    assert [str(p) for p in e.value.problems] == [
        f"objects: the objects have {2 * per:,} transform steps in all, more than the limit of {scene_io.MAX_TRANSFORM_STEPS:,}"]
    assert len(parse_scene("format = 1\n" + obj).objects[0].transform) == per


def test_materials_have_a_limit_and_the_objects_names_still_resolve():
    n = scene_io.MAX_MATERIALS + 1
    mats = "".join(f"[materials.m{i}]\nshininess = 1\n" for i in range(n))
    with pytest.raises(SceneError) as e:
        parse_scene("format = 1\n" + mats + '[[objects]]\nshape = "cube"\nmaterial = "m7"\n')
    assert [str(p) for p in e.value.problems] == [f"materials: {n:,} materials is more than the limit of {scene_io.MAX_MATERIALS:,}"]


def test_the_benchmarks_materials_file_is_allowed_and_at_the_limits():
    from tutor.bench import limits

    scene = parse_scene(limits._materials())
    assert len(scene.materials) == scene_io.MAX_MATERIALS and len(scene.objects) == scene_io.MAX_OBJECTS
    assert sum(len(o.transform) for o in scene.objects) == scene_io.MAX_TRANSFORM_STEPS


@pytest.mark.parametrize("shape,args", [
    ("sphere", {"slices": 7, "stacks": 5}), ("sphere", {"slices": 1, "stacks": 2}),
    ("cone", {"slices": 7, "stacks": 5}), ("cylinder", {"slices": 7, "stacks": 5}), ("cylinder", {"slices": 1, "stacks": 1}),
    ("torus", {"sides": 7, "rings": 5}), *((s, {}) for s in budget.FIXED_TRIANGLES),
])
def test_counted_triangles_are_the_ones_geometry_builds(shape, args):
    full = {**geometry.DEFAULTS[shape], **args}
    assert budget.triangles_of(shape, full) == len(geometry.mesh_for(shape, **full).indices)


def test_one_objects_limit_is_the_geometry_limit():
    assert budget.MAX_OBJECT_TRIANGLES == geometry.MAX_TRIANGLES


def test_the_benchmarks_largest_soup_is_allowed_and_at_the_limits():
    from tutor.bench import limits

    text = limits._soup()
    scene = parse_scene(text)
    assert len(text.encode()) > 0.99 * scene_io.MAX_FILE_BYTES
    assert len(scene.objects[0].vertices) == scene_io.MAX_TRIANGLE_VERTICES


# -- output paths ---------------------------------------------------------------------------------

def test_a_fifo_is_never_replaced(tmp_path):
    fifo = tmp_path / "out.png"
    os.mkfifo(fifo)
    with pytest.raises(OSError, match="FIFO"):
        atomic_write(fifo, b"data")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)


def test_a_folder_is_never_replaced(tmp_path, capsys):
    (tmp_path / "d").mkdir()
    rc, out, err = run(capsys, "export-c", "light", "-o", str(tmp_path / "d"))
    assert rc == 1 and err.splitlines() == [f"tutor export-c: cannot write {tmp_path / 'd'}: is a folder; only a regular file is ever replaced"]


def test_a_symlink_is_written_through_to_its_target(tmp_path):
    target = tmp_path / "real.c"
    target.write_bytes(b"old")
    target.chmod(0o640)
    link = tmp_path / "link.c"
    link.symlink_to("real.c")
    atomic_write(link, b"new")
    assert link.is_symlink() and target.read_bytes() == b"new"
    assert stat.S_IMODE(target.stat().st_mode) == 0o640


def test_a_symlink_to_a_fifo_is_refused(tmp_path):
    os.mkfifo(tmp_path / "fifo")
    (tmp_path / "link").symlink_to("fifo")
    with pytest.raises(OSError, match="FIFO"):
        atomic_write(tmp_path / "link", b"data")
    assert stat.S_ISFIFO(os.lstat(tmp_path / "fifo").st_mode)


def test_an_empty_output_name_is_one_clear_line(capsys):
    rc, out, err = run(capsys, "export-c", "light", "-o", "")
    assert rc == 1 and err.splitlines() == ["tutor export-c: cannot write '': an empty file name"]


def test_dash_writes_to_stdout():
    r = run_sub("render", "light", "--size", "8x8", "-o", "-")
    assert r.returncode == 0 and r.stdout.startswith(b"\x89PNG\r\n\x1a\n")
    assert r.stderr.decode().splitlines() == ["tutor render: 8 x 8, screen view of " + load_scene("light").title]
    r = run_sub("export-c", "light", "-o", "-")
    assert r.returncode == 0 and r.stdout.decode() == program_text(load_scene("light"))


def test_stale_temp_files_are_removed_at_the_next_save_and_live_ones_kept(tmp_path):
    target = tmp_path / "scene.toml"
    stale = tmp_path / ".scene.toml.ab_12cd9.tmp"
    live = tmp_path / ".scene.toml.zz99yy88.tmp"
    other = tmp_path / ".other.toml.ab_12cd9.tmp"
    for p in (stale, live, other):
        p.write_bytes(b"half a save")
    with open(live, "rb") as held:
        fcntl.flock(held.fileno(), fcntl.LOCK_EX)  # a save in progress holds its temp file
        atomic_write(target, b"x")
        assert not stale.exists() and live.exists() and other.exists()
    assert target.read_bytes() == b"x"


def test_a_temp_removed_before_its_lock_is_made_again(tmp_path, monkeypatch):
    from tutor.scene import files

    real = files.tempfile.mkstemp
    calls = []

    def mkstemp_then_cleaned(**kw):
        fd, name = real(**kw)
        calls.append(name)
        if len(calls) == 1:
            os.unlink(name)  # another save's cleanup got there before the lock
        return fd, name

    monkeypatch.setattr(files.tempfile, "mkstemp", mkstemp_then_cleaned)
    atomic_write(tmp_path / "a.toml", b"whole")
    assert len(calls) == 2 and (tmp_path / "a.toml").read_bytes() == b"whole"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.toml"]


# -- minor CLI items ------------------------------------------------------------------------------

def test_a_file_name_with_a_newline_prints_one_line(tmp_path, capsys):
    p = tmp_path / "two\nlines.toml"
    p.write_text("format = 1\nbogus = 1\n", encoding="utf-8")
    for name in (str(p), str(tmp_path / "missing\n.toml")):
        rc, out, err = run(capsys, "check", name)
        assert rc == 1 and len(out.splitlines()) == 1 and out.startswith(repr(name) + ": ")


def test_the_picture_size_has_a_pixel_limit(tmp_path, capsys):
    with pytest.raises(SceneError) as e:
        parse_scene("format = 1\nsize = [16384, 16384]\n")
    assert [str(p) for p in e.value.problems] == ["size: 16384 x 16384 is 268,435,456 pixels, more than the limit of 16,777,216 (4096 x 4096)"]
    assert parse_scene("format = 1\nsize = [16384, 1024]\n").size == (16384, 1024)
    rc, out, err = run(capsys, "render", "light", "--size", "8192x8192", "-o", str(tmp_path / "x.png"))
    assert rc == 1 and len(err.splitlines()) == 1 and "67,108,864 pixels, more than the limit of 16,777,216" in err


def test_a_flood_of_problems_is_cut_at_a_hundred_lines(tmp_path, capsys):
    p = tmp_path / "keys.toml"
    p.write_text("".join(f"k{i} = 0\n" for i in range(5000)), encoding="utf-8")
    rc, out, err = run(capsys, "check", str(p))
    lines = out.splitlines()
    assert rc == 1 and len(lines) == 101 and lines[0].startswith(f"{p}: k0: unknown key")
    assert lines[-1] == f"{p}: ... and 4,900 more problems"
    rc, out, err = run(capsys, "export-c", str(p))
    assert rc == 1 and err.splitlines()[-1] == f"{p}: ... and 4,900 more problems"


def test_a_negative_size_names_the_rule(capsys):
    rc, out, err = run(capsys, "render", "light", "--size", "-5x5", "-o", "x.png")
    assert rc == 1 and len(err.splitlines()) == 1 and "width and height must be within 1..16384" in err


@pytest.mark.parametrize("argv", [["render", "light"], ["check"], ["frobnicate"], ["render", "light", "-o", "x", "--view", "up"]])
def test_argparse_errors_are_one_line(capsys, argv):
    rc, out, err = run(capsys, *argv)
    assert rc == 1 and len(err.splitlines()) == 1 and "error: " in err and "usage: tutor" in err


def test_a_title_with_a_newline_prints_one_summary_line(tmp_path, capsys):
    p = tmp_path / "t.toml"
    p.write_text('format = 1\ntitle = "two\\nlines"\n', encoding="utf-8")
    rc, out, err = run(capsys, "render", str(p), "--size", "4x4", "-o", str(tmp_path / "t.png"))
    assert rc == 0 and out.splitlines() == [f"{tmp_path / 't.png'}: 4 x 4, screen view of 'two\\nlines'"]


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
@pytest.mark.parametrize("argv", [["check", "light"], ["export-c", "hw5"]])
def test_a_full_stdout_is_one_line(argv):
    with open("/dev/full", "wb") as full:
        r = subprocess.run([sys.executable, "-m", "tutor", *argv], cwd=ROOT, stdout=full, stderr=subprocess.PIPE,
                           timeout=60, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert r.returncode == 1 and r.stderr.decode().splitlines() == ["tutor: cannot write the output: No space left on device"]


@pytest.mark.parametrize("bench", ["speed", "lighting", "geometry", "accuracy", "limits"])
def test_benchmark_argument_errors_are_one_line(capsys, bench):
    rc, out, err = run(capsys, "bench", bench, "--bogus")
    assert rc == 1 and len(err.splitlines()) == 1
    assert err.startswith(f"tutor bench {bench}: error: unrecognized arguments: --bogus (usage: tutor bench {bench} [-h]")


def test_a_fifo_with_no_writer_does_not_block(tmp_path):
    fifo = tmp_path / "scene.toml"
    os.mkfifo(fifo)
    r = run_sub("check", str(fifo), timeout=30)
    assert r.returncode == 1 and r.stdout.decode().splitlines() == [f"{fifo}: cannot be read: a FIFO (named pipe) with nothing to read (no writer)"]


def test_a_fifo_with_a_writer_is_read(tmp_path):
    fifo = tmp_path / "scene.toml"
    os.mkfifo(fifo)

    def write() -> None:
        with open(fifo, "w") as f:
            time.sleep(0.3)
            f.write('format = 1\ntitle = "piped"\n')

    t = threading.Thread(target=write)
    t.start()
    time.sleep(0.1)  # the writer is waiting in open() until the tutor opens the FIFO
    try:
        assert load_scene(fifo).title == "piped"
    finally:
        t.join(10)


def test_math_h_only_for_the_infinity_macro():
    assert cfmt.needs_math_h("GLfloat p[] = { -INFINITY, 1.0f };")
    for text in ("GLfloat INFINITY_ambient[] = { 1.0f };", "/* INFINITY */", 'glutCreateWindow("INFINITY");', "X_INFINITY"):
        assert not cfmt.needs_math_h(text), text


def test_a_material_named_infinity_builds_cleanly_with_and_without_math_h(tmp_path):
    gcc = subprocess.run(["which", "gcc"], capture_output=True).returncode == 0
    mats = (("INFINITY", Material()), ("sqrt", Material()), ("main", Material()))
    objs = tuple(Object("sphere", material=name) for name, _ in mats)
    plain = Scene(title="INFINITY", materials=mats, objects=objs)
    infinite = Scene(materials=mats, objects=objs, lights=(Light(id=0, position=(1e39, 0.0, 0.0, 1.0)),))
    for scene, want in ((plain, False), (infinite, True)):
        text = program_text(scene)
        assert ("#include <math.h>" in text) == want
        if gcc:
            src = tmp_path / "scene.c"
            src.write_text(text)
            r = subprocess.run(["gcc", "-Wall", "-Wextra", "-std=c99", "-fsyntax-only", str(src)], capture_output=True, text=True)
            if "GL/glut.h" in r.stderr and "No such file" in r.stderr:
                pytest.skip("no GL headers")
            assert r.returncode == 0 and r.stderr == ""


# -- a kill -9 during a save ---------------------------------------------------------------------

_WRITER = """
import sys
from tutor.scene import atomic_write
payloads = [bytes([65 + k]) * (32 << 20) for k in range(2)]
print("ready", flush=True)
k = 0
while True:
    atomic_write(sys.argv[1], payloads[k % 2])
    k += 1
"""


def test_a_kill_during_save_leaves_a_whole_file_and_the_next_save_removes_the_temp(tmp_path):
    target = tmp_path / "scene.toml"
    atomic_write(target, b"C" * 100)
    whole = {b"C" * 100, b"A" * (32 << 20), b"B" * (32 << 20)}
    left_behind = 0
    for _ in range(4):
        proc = subprocess.Popen([sys.executable, "-c", _WRITER, str(target)], cwd=ROOT, stdout=subprocess.PIPE,
                                env={**os.environ, "PYTHONPATH": str(ROOT)})
        try:
            assert proc.stdout.readline() == b"ready\n"
            deadline = time.monotonic() + 30
            while not list(tmp_path.glob(".scene.toml.*.tmp")) and time.monotonic() < deadline:
                time.sleep(0.0005)
        finally:
            proc.kill()  # SIGKILL: no cleanup runs
            proc.wait()
            proc.stdout.close()
        assert target.read_bytes() in whole
        left_behind += bool(list(tmp_path.glob(".scene.toml.*.tmp")))
    assert left_behind  # some kill landed inside a save (else this test showed nothing)
    atomic_write(target, b"D")
    assert target.read_bytes() == b"D" and sorted(p.name for p in tmp_path.iterdir()) == ["scene.toml"]
