"""Hostile scene files, generated (hypothesis), through load, render and export in-process.

Each file is a valid scene with one to three of its fields (or new keys) replaced by a
hostile value: nesting hundreds deep, numbers at and beyond float32's and float64's ranges,
nan and inf, subnormals, huge integers, wrong types, control characters and long strings,
tessellations and object counts over the triangle budget, dates, empty tables.  The only
exception allowed out of loading is SceneError, each of its problems one line; a scene that
loads renders (both views) and exports (the program and the snippet) without any exception.
"""

from __future__ import annotations

import json
import math
from dataclasses import fields

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from tutor.codegen import program_text, snippet_text
from tutor.scene import (Camera, Light, LightModel, LookAt, Material, Object, Perspective, Scene, SceneError, State,
                         dumps_scene, load_scene, parse_scene, scene_to_dict)
from tutor.scene.model import SHAPE_ARGS
from tutor.scene import io as scene_io


class Raw(str):
    """TOML text written as it is (nesting too deep to build as Python values)."""


def toml_value(v) -> str:
    if isinstance(v, Raw):
        return str(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def toml_text(doc: dict) -> str:
    return "".join(f"{json.dumps(k)} = {toml_value(v)}\n" for k, v in doc.items())


# every name a scene file may use (the model's fields, GLUT's arguments), and one it may not
KEYS = sorted(
    {f.name for cls in (Scene, Camera, LookAt, Perspective, State, LightModel, Light, Material, Object) for f in fields(cls)}
    | {name for args in SHAPE_ARGS.values() for name, _ in args}
    | set(scene_io.TOP_KEYS) | {"ambient_and_diffuse", "face", "mode", "rotate", "scale", "translate", "x"}
)
NUMBERS = [0, -0.0, 1e-320, 5e-324, 1e-45, 1e-38, 3.4028234e38, 3.5e38, 1e39, 1e308, -1e308, math.inf, -math.inf,
           math.nan, 10**30, 2**63, -(2**63), -1, 1, 2, 4096, 4097, 10**6, 90.0001, 180, 128.5, 0.5]


def hostile() -> st.SearchStrategy:
    depth = st.integers(200, 1500)
    leaf = st.one_of(
        st.sampled_from(NUMBERS), st.floats(allow_nan=True, allow_infinity=True), st.integers(-(10**40), 10**40),
        st.booleans(), st.text(max_size=30), st.sampled_from(["INFINITY", "a\nb", "\x00", "sphere", "triangles", "x" * 5000]),
        st.just(Raw("1979-05-27T07:32:00Z")), st.just(Raw("9" * 5000)), st.just({}), st.just([]),
    )
    deep = st.one_of(depth.map(lambda d: Raw("[" * d + "]" * d)), depth.map(lambda d: Raw("{a=" * d + "1" + "}" * d)))
    small = st.recursive(leaf, lambda inner: st.lists(inner, max_size=6) | st.dictionaries(st.sampled_from(KEYS), inner, max_size=4),
                         max_leaves=12)
    return st.one_of(small, deep, st.lists(st.sampled_from(NUMBERS), min_size=2, max_size=6))


def like(value) -> st.SearchStrategy:
    """Values of ``value``'s own type, hostile within it."""
    if isinstance(value, bool):
        return st.booleans()
    if isinstance(value, (int, float)):
        return st.one_of(st.sampled_from(NUMBERS), st.floats(-1e6, 1e6), st.floats(width=32), st.integers(-3, 5000))
    if isinstance(value, str):
        return st.one_of(st.text(max_size=40), st.sampled_from(["INFINITY", "main", "two\nlines", "*/ int x; /*", '"\\']))
    if isinstance(value, list) and value and all(isinstance(x, (int, float)) for x in value):
        return st.lists(like(0.0), min_size=len(value), max_size=len(value))
    return hostile()


BASES = ["light", "hw5", "teapots", "two-side", "spotlight", "fails-poles"]


@st.composite
def hostile_docs(draw) -> dict:
    doc = scene_to_dict(load_scene(draw(st.sampled_from(BASES))))
    if draw(st.booleans()):
        doc.setdefault("objects", []).append({"shape": "triangles", "vertices": [[0, 0], [1, 0], [0, 1]]})
    for _ in range(draw(st.integers(1, 3))):
        node = doc
        while True:  # walk down to a container, then replace or add one of its items
            if isinstance(node, dict):
                known = node and draw(st.integers(0, 9))  # mostly a key the file has
                key = draw(st.sampled_from(sorted(node) if known else KEYS))
                child = node.get(key)
            elif isinstance(node, list) and node:
                key = draw(st.integers(0, len(node) - 1))
                child = node[key]
            else:
                break
            if isinstance(child, (dict, list)) and child and draw(st.integers(0, 4)):
                node = child
                continue
            if draw(st.integers(0, 9)) == 0 and isinstance(child, list):
                node[key] = child * draw(st.integers(2, 1200))  # many objects, lights, vertices...
            elif draw(st.integers(0, 3)):
                node[key] = draw(like(child))  # the same type: mostly still a scene, at its edges
            else:
                node[key] = draw(hostile())
            break
    return doc


@pytest.fixture(scope="module")
def offscreen():
    from tutor.render.headless import Offscreen

    off = Offscreen(24, 16)
    yield off
    off.release()


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(doc=hostile_docs())
def test_hostile_files_give_the_scene_or_one_line_problems(offscreen, doc):
    text = toml_text(doc)
    try:
        scene = parse_scene(text, "fuzz.toml")
    except SceneError as e:
        event("refused")
        assert e.problems
        for p in e.problems:
            assert "\n" not in str(p) and "\r" not in str(p) and len(str(p)) < 500, str(p)
        return
    event("loaded")
    for view in ("screen", "world"):
        offscreen.render(scene, view=view)
    program_text(scene)
    snippet_text(scene)
    parse_scene(dumps_scene(scene), "saved.toml")  # what the tutor writes, it reads


@settings(max_examples=200, deadline=None)
@given(base=st.sampled_from(BASES), edits=st.lists(st.tuples(st.floats(0, 1), st.binary(min_size=0, max_size=4)), min_size=1, max_size=4))
def test_damaged_bytes_give_the_scene_or_one_line_problems(base, edits):
    """A saved scene with a few bytes replaced: not UTF-8, NULs, a cut string, a stray bracket."""
    data = bytearray(dumps_scene(load_scene(base)).encode("utf-8"))
    for where, new in edits:
        k = int(where * len(data))
        data[k:k + len(new)] = new
    try:
        scene = parse_scene(bytes(data), "damaged.toml")
    except SceneError as e:
        assert e.problems and all("\n" not in str(p) for p in e.problems)
        return
    program_text(scene)
