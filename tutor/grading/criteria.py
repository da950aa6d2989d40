"""The criterion kinds of a rubric: each a function of the scene (and its source lines) that returns a
:class:`Verdict`: passed or not, what it found (English, translated when shown), the line of the program
that says it, and what to do.

The kinds and their parameters are :data:`tutor.grading.rubric.PARAMETERS`; docs/grading.md says what
each measures and why its defaults are what they are.  The picture is measured on the tutor's own
rendered first frame (tutor.lessons.scoring's painter), the rest on the scene's geometry
(:mod:`.placement`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..i18n import N_
from ..scene import Scene
from . import camera_steps, hints, pieces, placement, visibility
from .rubric import PARAMETERS, Criterion, Rubric

WHITE = (1.0, 1.0, 1.0, 1.0)
EXPOSURE_SIDE = 512  # the picture measured: the scene's aspect, its longer side at most this many pixels


@dataclass(frozen=True)
class Verdict:
    name: str
    ok: bool
    what: tuple[str, dict]            # (message, its fields): what was found
    todo: tuple[str, dict] | None     # (message, its fields): what to do, for a fail
    line: int = 0                     # the program's line that says it (0: none)

    def text(self, tr=lambda s: s) -> str:
        return tr(self.what[0]).format(**_named(self.what[1], tr))

    def hint(self, tr=lambda s: s) -> str:
        return "" if self.todo is None else tr(self.todo[0]).format(**_named(self.todo[1], tr))


#: The kind names of the shipped rubric, translated where a message names them (a rubric's own kinds stay as written).
KIND_WORDS = {"teapot": N_("teapot"), "sphere": N_("sphere"), "cube": N_("cube"), "box": N_("box"),
              "cylinder": N_("cylinder")}


def _named(fields: dict, tr) -> dict:
    if "kind" not in fields:
        return fields
    kinds = [tr(KIND_WORDS[k]) if k in KIND_WORDS else k for k in fields["kind"].split(", ")]
    return {**fields, "kind": ", ".join(kinds)}


class Context:
    """One scene as the criteria see it: its objects' boxes, its table, the program's lines."""

    def __init__(self, scene: Scene, lines, rubric: Rubric, painter) -> None:
        self.scene, self.lines, self.rubric, self.painter = scene, lines, rubric, painter
        rows = camera_steps.axes(scene, placement.frame(rubric.up))
        self.boxes = placement.boxes(scene, rubric.up, rows)
        table = next((c for c in rubric.criteria if c.kind == "table"), None)
        p = {**PARAMETERS["table"], **(dict(table.params) if table is not None else {})}
        self.table, top_box = pieces.find_table(scene, self.boxes, rows, rubric.shapes(p["top"]), rubric.shapes(p["legs"]),
                                                p["flat"], p["tall"], p["tolerance"])
        if self.table is not None:  # a table drawn as one object: its box is its top's (tutor.grading.pieces)
            self.boxes[self.table.top] = top_box

    def line(self, index: int) -> int:
        return self.lines.object(index) if self.lines is not None else 0

    def of_kind(self, kind: str) -> list[int]:
        """The objects of ``kind`` that are not the table's parts."""
        shapes = self.rubric.shapes([kind])
        parts = self.table.parts if self.table is not None else frozenset()
        return [i for i, o in enumerate(self.scene.objects) if o.shape in shapes and i not in parts
                and self.boxes[i] is not None]

    def on_table(self, kind: str) -> int | None:
        """The object of ``kind`` nearest to resting on the table's top (any of them without a table)."""
        found = self.of_kind(kind)
        if not found:
            return None
        if self.table is None:
            return found[0]
        top = self.boxes[self.table.top]
        return min(found, key=lambda i: (not top.over(self.boxes[i].center), abs(self.boxes[i].lo[1] - top.hi[1])))


def fmt(x: float) -> str:
    return f"{x:.3f}"


def _table(ctx: Context, c: Criterion) -> Verdict:
    t = ctx.table
    need = c.param("min_legs")
    if t is None:
        return Verdict(c.name, False, (N_("no flat object to be the table top"), {}),
                       (N_("draw the top as a flat box (glutSolidCube scaled thin) on legs"), {}))
    found = {"legs": len(t.legs), "need": need}
    if len(t.legs) < need:
        return Verdict(c.name, False, (N_("the table top has {legs} legs under it, fewer than {need}"), found),
                       (N_("stand the top on at least {need} legs that reach up to its lower face"), found),
                       ctx.line(t.top))
    return Verdict(c.name, True, (N_("a top and {legs} legs"), found), None, ctx.line(t.top))


def _present(ctx: Context, c: Criterion) -> Verdict:
    kinds = c.param("shapes")
    missing = [k for k in kinds if not ctx.of_kind(k)]
    names = {"kind": ", ".join(kinds), "shapes": ", ".join(sorted(ctx.rubric.shapes(missing)))}
    if missing:
        return Verdict(c.name, False, (N_("no {kind} in the scene (shapes: {shapes})"), names),
                       (N_("draw a {kind}"), names))
    return Verdict(c.name, True, (N_("a {kind}"), names), None, ctx.line(ctx.of_kind(kinds[0])[0]))


def _on_table(ctx: Context, c: Criterion) -> Verdict:
    verdicts = [_rests(ctx, c, k) for k in c.param("shapes")]
    bad = [v for v in verdicts if not v.ok]
    if bad:
        return bad[0]
    if len(verdicts) == 1:
        return verdicts[0]
    return Verdict(c.name, True, (N_("each rests on the table top"), {}), None)


def _rests(ctx: Context, c: Criterion, kind: str) -> Verdict:
    i = ctx.on_table(kind)
    if i is None:
        return Verdict(c.name, False, (N_("no {kind} to rest on the table"), {"kind": kind}), (N_("draw a {kind}"), {"kind": kind}))
    if ctx.table is None:
        return Verdict(c.name, False, (N_("no table top for the {kind} to rest on"), {"kind": kind}),
                       (N_("draw the top as a flat box (glutSolidCube scaled thin) on legs"), {}), ctx.line(i))
    top, b = ctx.boxes[ctx.table.top], ctx.boxes[i]
    tol = c.param("tolerance") * top.sides[1]
    gap = float(b.lo[1] - top.hi[1])
    f = {"kind": kind, "gap": fmt(abs(gap)), "tol": fmt(tol), "bottom": fmt(float(b.lo[1])), "face": fmt(float(top.hi[1]))}
    if not top.over(b.center):
        return Verdict(c.name, False, (N_("the {kind} is not over the table top"), f),
                       (N_("move the {kind} over the table top"), f), ctx.line(i))
    if gap > tol:
        return Verdict(c.name, False, (N_("the {kind} floats {gap} above the table top (tolerance {tol})"), f),
                       (N_("move the {kind} down by {gap}: its lowest point is at {bottom}, the top's upper face at {face}"), f),
                       ctx.line(i))
    if gap < -tol:
        return Verdict(c.name, False, (N_("the {kind} sinks {gap} into the table top (tolerance {tol})"), f),
                       (N_("move the {kind} up by {gap}: its lowest point is at {bottom}, the top's upper face at {face}"), f),
                       ctx.line(i))
    return Verdict(c.name, True, (N_("the {kind} rests on the table top ({gap} off, tolerance {tol})"), f), None, ctx.line(i))


def _fits(ctx: Context, c: Criterion) -> Verdict:
    if ctx.table is None:
        return Verdict(c.name, False, (N_("no table top to measure against"), {}),
                       (N_("draw the top as a flat box (glutSolidCube scaled thin) on legs"), {}))
    short, long_ = ctx.boxes[ctx.table.top].sides
    total = 0.0
    for kind in c.param("shapes"):
        i = ctx.on_table(kind)
        if i is None:
            continue
        wide = ctx.boxes[i].sides[1]
        total += wide
        f = {"kind": kind, "share": f"{wide / short:.2f}", "lo": f"{c.param('min'):.2f}", "hi": f"{c.param('max'):.2f}"}
        if wide < c.param("min") * short:
            return Verdict(c.name, False, (N_("the {kind} is {share} of the table's depth wide, smaller than {lo}"), f),
                           (N_("make the {kind} larger"), f), ctx.line(i))
        if wide > c.param("max") * short:
            return Verdict(c.name, False, (N_("the {kind} is {share} of the table's depth wide, larger than {hi}"), f),
                           (N_("make the {kind} smaller"), f), ctx.line(i))
    f = {"share": f"{total / long_:.2f}", "hi": f"{c.param('together'):.2f}"}
    if total > c.param("together") * long_:
        return Verdict(c.name, False, (N_("together the objects are {share} of the table's width, more than {hi}"), f),
                       (N_("make the objects smaller, or the table larger"), f))
    return Verdict(c.name, True, (N_("each fits the table (together {share} of its width)"), f), None)


def _lighting(ctx: Context, c: Criterion) -> Verdict:
    s = ctx.scene
    on = [light for light in s.lights if light.enabled]
    state_line = ctx.lines.state.get("lighting", 0) if ctx.lines is not None else 0
    f = {"n": len(on), "need": c.param("min_lights")}
    if not s.state.lighting:
        return Verdict(c.name, False, (N_("GL_LIGHTING is not enabled"), f), (N_("call glEnable(GL_LIGHTING)"), f), state_line)
    if len(on) < c.param("min_lights"):
        return Verdict(c.name, False, (N_("{n} lights enabled, fewer than {need}"), f),
                       (N_("set a light with glLightfv and enable it with glEnable(GL_LIGHT0)"), f), state_line)
    line = ctx.lines.light(on[0].id, "enabled") if ctx.lines is not None else 0
    return Verdict(c.name, True, (N_("GL_LIGHTING enabled, {n} lights enabled"), f), None, line or state_line)


def _own_look(scene: Scene, o) -> bool:
    """Whether the program gave the object a material or a color of its own (not GL's defaults)."""
    if not scene.state.lighting:
        return tuple(o.color) != WHITE
    if scene.state.color_material is not None and tuple(o.color) != WHITE:
        return True
    return o.material is not None


def _look(scene: Scene, o):
    """What decides an object's colors: its material, and its color where GL uses it."""
    uses_color = not scene.state.lighting or scene.state.color_material is not None
    return (o.material, tuple(o.color) if uses_color else None)


def _materials(ctx: Context, c: Criterion) -> Verdict:
    chosen = [ctx.on_table(k) for k in c.param("shapes")]
    parts = sorted(ctx.table.parts) if ctx.table is not None else []
    look = [i for i in [*parts, *chosen] if i is not None]
    bare = [i for i in dict.fromkeys(look) if not _own_look(ctx.scene, ctx.scene.objects[i])]
    if bare:
        i = bare[0]
        f = {"what": f"objects[{i}] ({ctx.scene.objects[i].shape})", "n": len(bare)}
        return Verdict(c.name, False, (N_("{what} has no material or color of its own ({n} objects without)"), f),
                       (N_("set glMaterialfv (or glColor with GL_COLOR_MATERIAL) before drawing it"), f), ctx.line(i))
    looks = {_look(ctx.scene, ctx.scene.objects[i]) for i in look}
    if len(looks) < c.param("min_looks"):
        i = next((j for j in chosen if j is not None), look[0] if look else None)
        f = {"n": len(look), "looks": len(looks), "need": c.param("min_looks")}
        return Verdict(c.name, False, (N_("the {n} objects have {looks} material or color among them, fewer than {need}"), f),
                       (N_("give each object its own material: call glMaterialfv (or glColor with GL_COLOR_MATERIAL) "
                           "again before drawing each one"), f), ctx.line(i) if i is not None else 0)
    return Verdict(c.name, True, (N_("each object has its material or color ({n} objects)"), {"n": len(look)}), None)


def graded_objects(ctx: Context, kinds) -> list[int]:
    """The objects ``kinds`` names: "table" is the table's parts, a kind the object of that kind on the
    table (as the other criteria take it); no kinds: every object."""
    if not kinds:
        return list(range(len(ctx.scene.objects)))
    out = sorted(ctx.table.parts) if "table" in kinds and ctx.table is not None else []
    out += [ctx.on_table(k) for k in kinds if k != "table"]
    return [i for i in dict.fromkeys(out) if i is not None]


def _in_view(ctx: Context, c: Criterion) -> Verdict:
    cut = []
    for i in graded_objects(ctx, c.param("shapes")):
        share, sides = placement.cut_sides(ctx.scene, i, c.param("margin"))
        if share > 0.0:
            cut.append((i, share, sides))
    if cut:
        i, share, sides = cut[0]
        names = ", ".join(f"objects[{j}] ({ctx.scene.objects[j].shape}" + (f", line {ctx.line(j)})" if ctx.line(j) else ")")
                          for j, _, _ in cut)
        f = {"objects": names, "share": f"{share:.0%}", "sides": ", ".join(sides), "first": f"objects[{i}]"}
        return Verdict(c.name, False, (N_("the camera cuts {objects}; {share} of {first} is outside the window ({sides})"), f),
                       (N_("move the camera back (gluLookAt's eye) or widen gluPerspective's fovy until every object "
                           "is whole in the window"), f), _camera_line(ctx) or ctx.line(i))
    n = len(graded_objects(ctx, c.param("shapes")))
    return Verdict(c.name, True, (N_("each of the {n} objects graded is whole in the first frame"), {"n": n}), None)


def _visible(ctx: Context, c: Criterion) -> Verdict:
    whole = visibility.id_picture(ctx.painter, ctx.scene)
    shares = []
    for kind in c.param("shapes"):
        i = ctx.on_table(kind)
        if i is None:
            continue
        share, alone = visibility.visible_share(ctx.painter, ctx.scene, i, whole)
        f = {"kind": kind, "share": f"{share:.0%}", "min": f"{c.param('min_share'):.0%}"}
        if alone == 0:
            return Verdict(c.name, False, (N_("the {kind} covers no pixel of the first frame"), f),
                           (N_("move the camera or the {kind} so that it is seen"), f), ctx.line(i))
        if share < c.param("min_share"):
            return Verdict(c.name, False, (N_("only {share} of the {kind} is seen, less than {min}: other objects hide "
                                              "the rest"), f),
                           (N_("move the camera or the objects so that the {kind} is not hidden behind another"), f),
                           ctx.line(i))
        shares.append(share)
    f = {"share": f"{min(shares):.0%}" if shares else "-"}
    return Verdict(c.name, True, (N_("each is seen, at least {share} of it"), f), None)


def _exposure(ctx: Context, c: Criterion) -> Verdict:
    mean, clipped, count = exposure(ctx.painter, ctx.scene)
    f = {"mean": f"{mean:.2f}", "lo": f"{c.param('min_mean'):.2f}", "hi": f"{c.param('max_mean'):.2f}",
         "clipped": f"{clipped:.0%}", "max": f"{c.param('max_clipped'):.0%}"}
    line = _light_line(ctx)
    if count == 0:
        return Verdict(c.name, False, (N_("nothing is drawn in the first frame"), f), (N_("draw the objects in front of the camera"), f))
    if mean < c.param("min_mean"):
        return Verdict(c.name, False, (N_("too dark: the objects' mean luma is {mean}, below {lo}"), f),
                       (N_("brighten the lights' GL_DIFFUSE or the materials, or add a light"), f), line)
    if mean > c.param("max_mean"):
        return Verdict(c.name, False, (N_("too bright: the objects' mean luma is {mean}, above {hi}"), f),
                       (N_("dim the lights or the materials' GL_AMBIENT and GL_DIFFUSE"), f), line)
    if clipped > c.param("max_clipped"):
        scaled = hints.scaled_unnormalized(ctx.scene)
        if scaled is not None:  # the usual cause in students' programs: glScalef without GL_NORMALIZE
            f = {**f, "what": f"objects[{scaled}] ({ctx.scene.objects[scaled].shape})"}
            return Verdict(c.name, False, (N_("blown out: {clipped} of the objects' pixels are white, over {max}"), f),
                           (N_("call glEnable(GL_NORMALIZE): glScalef also scales the normals of {what}, which makes "
                               "the lighting too bright"), f), ctx.line(scaled))
        return Verdict(c.name, False, (N_("blown out: {clipped} of the objects' pixels are white, over {max}"), f),
                       (N_("dim the lights or the materials' GL_SPECULAR and GL_DIFFUSE"), f), line)
    return Verdict(c.name, True, (N_("the objects' mean luma is {mean}, {clipped} of their pixels white"), f), None)


def _light_line(ctx: Context) -> int:
    """The line of the first enabled light's GL_DIFFUSE, else of any call that set it, else glEnable(GL_LIGHTING)."""
    if ctx.lines is None:
        return 0
    on = [light for light in ctx.scene.lights if light.enabled]
    found = (ctx.lines.light(on[0].id, "diffuse") or ctx.lines.light(on[0].id)) if on else 0
    return found or ctx.lines.state.get("lighting", 0)


def _camera_line(ctx: Context) -> int:
    """The line of the program's gluLookAt, else of its projection call (0: none, or not a program)."""
    if ctx.lines is None:
        return 0
    camera = getattr(ctx.lines, "camera", {})
    return camera.get("view", 0) or camera.get("projection", 0)


def exposure(painter, scene: Scene) -> tuple[float, float, int]:
    """(the objects' mean Rec. 709 luma 0..1, the share of their pixels at 250/255 or more in every channel,
    how many pixels they cover), on the first frame at the scene's aspect (longer side at most
    :data:`EXPOSURE_SIDE`).  The objects' pixels are those the same on two frames cleared black and white."""
    w, h = scene.size
    k = min(1.0, EXPOSURE_SIDE / max(w, h))
    size = (max(8, round(w * k)), max(8, round(h * k)))
    a = painter.picture(dataclasses.replace(scene, clear_color=(0.0, 0.0, 0.0, 1.0)), size)
    b = painter.picture(dataclasses.replace(scene, clear_color=(1.0, 1.0, 1.0, 1.0)), size)
    drawn = np.all(a == b, axis=2)
    count = int(drawn.sum())
    if count == 0:
        return 0.0, 0.0, 0
    px = a[drawn].astype(np.float64)
    luma = (px @ np.array([0.2126, 0.7152, 0.0722])) / 255.0
    return float(luma.mean()), float(np.mean(px.min(axis=1) >= 250.0)), count


KINDS = {"table": _table, "present": _present, "on-table": _on_table, "fits-table": _fits, "lighting": _lighting,
         "materials": _materials, "in-view": _in_view, "visible": _visible,
         "exposure": _exposure}


def judge(ctx: Context, c: Criterion) -> Verdict:
    return KINDS[c.kind](ctx, c)
