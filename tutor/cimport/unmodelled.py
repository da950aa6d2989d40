"""GL, GLU and GLUT functions the tutor does not model: one table, so that each call warns and the import goes on.

Every function the stand-ins declare (``include/GL/*.h``, transcribed from
Mesa's and freeglut's headers) and the interpreter does not model (``gl.py``)
is answered here:

- a call that changes what GL draws (blending, textures, stencil, accumulation,
  evaluators, NURBS, text, pixels, selection...) warns once per line, naming its
  kind: ``prog.c:42: warning: glBlendFunc: blending is not modelled; the picture
  ignores it``; the kinds and their first lines go into the import's summary
  (:meth:`Unmodelled.summary`), and a call that draws (``glutBitmapCharacter``,
  ``gluCylinder``, ``glDrawArrays``) counts as a draw the scene does not hold;
- a call with no effect on the picture (GLUT's menus, input, cursor) is silent;
- a call whose result a program uses returns GL's value, or a fresh handle for the
  ``New``/``Gen``/``Create`` functions, or the zero of its declared return type;
- an animated program (an idle or timer callback, ``glutGet(GLUT_ELAPSED_TIME)``)
  is taken at t = 0, and the import says so once.

A helper that models one of these later (a GLU quadric, fog) adds its ``c_`` method
to :class:`.gl.GL`: named methods are found before this table.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from .preprocess import INCLUDE_DIR
from .values import EvalError, FuncRef, Ptr

#: (kind, the functions, whether a call draws), first match wins.  The kind is the warning's words.
KINDS: list[tuple[str, re.Pattern, bool]] = [(kind, re.compile(pattern), draws) for kind, pattern, draws in [
    ("blending", r"glBlend\w*", False),
    ("textures", r"gl(Tex(Image|SubImage|Parameter|Env|Gen)\w*|BindTexture|GenTextures|DeleteTextures|"
                 r"PrioritizeTextures|AreTexturesResident|IsTexture|CopyTex\w*|CompressedTex\w*|ActiveTexture|"
                 r"ClientActiveTexture|GetTex\w*|GetCompressedTexImage)|glu(Build\w*Mipmaps?\w*|ScaleImage)", False),
    ("texture coordinates", r"gl(TexCoord|MultiTexCoord)\w*", False),
    ("the stencil buffer", r"glStencil\w*", False),
    ("the accumulation buffer", r"glAccum", False),
    ("evaluators", r"glEvalMesh\w*|glEvalPoint\w*", True),
    ("evaluators", r"gl(Map[12]\w*|MapGrid\w*|EvalCoord\w*|GetMap\w*)", False),
    ("NURBS", r"glu(NurbsSurface|NurbsCurve)", True),
    ("NURBS", r"glu(NewNurbsRenderer|DeleteNurbsRenderer|\w*NurbsProperty|NurbsCallback\w*|LoadSamplingMatrices|"
              r"BeginCurve|EndCurve|BeginTrim|EndTrim|PwlCurve|BeginSurface|EndSurface)", False),
    ("GLU tessellation", r"glu(TessEndPolygon|EndPolygon)", True),
    ("GLU tessellation", r"glu(NewTess|DeleteTess|Tess\w*|GetTessProperty|BeginPolygon|NextContour)", False),
    ("bitmap and stroke text", r"glut(Bitmap|Stroke)(Character|String)", True),
    ("bitmap and stroke text", r"glut(Bitmap|Stroke)(Width|Length|Height)f?", False),
    ("pixel images", r"gl(Bitmap|DrawPixels|CopyPixels)", True),
    ("pixel images", r"gl(RasterPos\w*|WindowPos\w*|PixelZoom|PixelTransfer\w*|PixelMap\w*|GetPixelMap\w*|"
                     r"ReadPixels)", False),
    ("selection and feedback", r"gl(RenderMode|SelectBuffer|FeedbackBuffer|InitNames|LoadName|PushName|PopName|"
                               r"PassThrough)|gluPickMatrix", False),
    ("fog coordinates", r"glFogCoord\w*", False),
    ("fog", r"glFog\w*", False),
    ("GLU quadrics", r"glu(Cylinder|Disk|PartialDisk|Sphere)", True),
    ("vertex arrays", r"gl(DrawArrays|DrawElements|DrawRangeElements|ArrayElement|MultiDrawArrays|"
                      r"MultiDrawElements)", True),
    ("vertex arrays", r"gl(VertexPointer|NormalPointer|ColorPointer|IndexPointer|TexCoordPointer|EdgeFlagPointer|"
                      r"FogCoordPointer|SecondaryColorPointer|InterleavedArrays|EnableClientState|DisableClientState|"
                      r"PushClientAttrib|PopClientAttrib|GetPointerv)", False),
    ("buffer objects", r"gl(GenBuffers|BindBuffer|BufferData|BufferSubData|DeleteBuffers|IsBuffer|MapBuffer|"
                       r"UnmapBuffer|GetBuffer\w*)", False),
    ("occlusion queries", r"gl(GenQueries|DeleteQueries|IsQuery|BeginQuery|EndQuery|GetQuery\w*)", False),
    ("rectangles (glRect)", r"glRect\w*", True),
    ("freeglut's extra solids", r"glut(Solid|Wire)(Teacup|Teaspoon|SierpinskiSponge)", True),
    ("write masks", r"gl(ColorMask|DepthMask|IndexMask)", False),
    ("stipples", r"gl(LineStipple|PolygonStipple|GetPolygonStipple)", False),
    ("polygon offset", r"glPolygonOffset", False),
    ("the alpha test", r"glAlphaFunc", False),
    ("scissoring", r"glScissor", False),
    ("logic operations", r"glLogicOp", False),
    ("the depth range", r"glDepthRange", False),
    ("color index mode", r"gl(Index\w*|ClearIndex)", False),
    ("the imaging subset", r"gl(ColorTable\w*|ColorSubTable|CopyColor\w*|GetColorTable\w*|\w*Convolution\w*|"
                           r"\w*SeparableFilter\w*|\w*Histogram\w*|\w*Minmax\w*)", False),
    ("multisampling", r"glSampleCoverage", False),
    ("the secondary color", r"glSecondaryColor\w*", False),
    ("edge flags", r"glEdgeFlag\w*", False),
    ("point parameters", r"glPointParameter\w*", False),
    ("GLUT subwindows and overlays", r"glut(CreateSubWindow|\w*Overlay\w*|UseLayer|LayerGet)", False),
    ("GLUT's game mode", r"glut(EnterGameMode|GameModeString)", False),
]]
#: GLUT calls with no effect on the first frame's pixels: menus, input, cursor, window manager, joystick.
SILENT = re.compile(r"glut(CreateMenu\w*|DestroyMenu|SetMenu|GetMenu|AddMenuEntry|AddSubMenu|ChangeTo\w+|"
                    r"RemoveMenuItem|AttachMenu|DetachMenu|SetOption|GetModifiers|WarpPointer|HideWindow|"
                    r"IconifyWindow|PushWindow|PopWindow|PostWindowRedisplay|SetKeyRepeat|DeviceGet|"
                    r"ExtensionSupported|ReportErrors|Joystick\w*|ForceJoystickFunc|InitDisplayString|"
                    r"InitContext\w*|InitErrorFunc|InitWarningFunc|LeaveMainLoop|LeaveFullScreen|"
                    r"FullScreenToggle|SetWindowData|GetWindowData|SetMenuData|GetMenuData|SetMenuFont|"
                    r"MainLoopEvent|Exit|Set(Color|IconTitle)|CopyColormap|GetColor|SetVertexAttrib\w*|"
                    r"GameModeGet|LeaveGameMode|VideoResizeGet|SetupVideoResizing|StopVideoResizing|VideoResize|"
                    r"VideoPan|GetProcAddress|GetModeValues|\w+Func(Ucall)?)$|"
                    r"glu(QuadricCallback|ErrorString|GetString|CheckExtension)$|glGetError$")
#: Callbacks that make a program animated: its picture is the one at t = 0.
ANIMATING = re.compile(r"glut(IdleFunc|TimerFunc)(Ucall)?$")
#: Functions returning an object's name: each call gives a fresh one, as GL does.
_HANDLES = re.compile(r"(gl|glu|glut)(New|Gen|Create)\w*$")
_PROTOTYPE = re.compile(r"^([\w *]+?)\b((?:gl|glu|glut)[A-Z]\w*)\((.*)\);$", re.M)


def _declared() -> tuple[dict[str, str], dict[str, int]]:
    """(name -> declared return type, name -> number of parameters) of every GL, GLU and GLUT function of the
    stand-ins."""
    out: dict[str, str] = {}
    arity: dict[str, int] = {}
    for path in sorted((INCLUDE_DIR / "GL").glob("*.h")):
        for m in _PROTOTYPE.finditer(path.read_text()):
            out.setdefault(m.group(2), " ".join(m.group(1).split()))
            arity.setdefault(m.group(2), _count_parameters(m.group(3)))
    return out, arity


def _count_parameters(params: str) -> int:
    """``GLenum a, void (*f)(int, int)`` -> 2; ``void`` -> 0."""
    if params.strip() in ("", "void"):
        return 0
    depth, n = 0, 1
    for c in params:
        depth += (c == "(") - (c == ")")
        n += c == "," and depth == 0
    return n


DECLARED, ARITY = _declared()


def check_arguments(name: str, args: list) -> None:
    """A declared function called with another number of arguments: refused, as a C compiler refuses it."""
    n = ARITY.get(name)
    if n is not None and len(args) != n:
        raise EvalError(f"takes {n} argument{'s' if n != 1 else ''} (its declaration in <GL/...>), not {len(args)}")


def kind_of(name: str) -> tuple[str, bool] | None:
    """(what the picture leaves out, whether the call draws) for an unmodelled function; None: not in a kind."""
    for kind, pattern, draws in KINDS:
        if pattern.fullmatch(name):
            return kind, draws
    return None


def _verb(kind: str) -> str:
    """"is" or "are" for a kind: "blending is", "textures are", "rectangles (glRect) are"."""
    return "are" if re.sub(r"\s*\(.*\)", "", kind).lower().endswith("s") else "is"


def zero_of(return_type: str):
    """What an unmodelled function returns to the program: the zero of its declared type."""
    if "*" in return_type or return_type == "void":
        return None
    return 0.0 if return_type in ("GLfloat", "GLdouble", "float", "double", "GLclampf", "GLclampd") else 0


@dataclass
class Unmodelled:
    """What the program asked of GL that the picture leaves out, for the warnings and the summary."""

    warn: object  # GL.warn: (line, what) -> None
    kinds: dict[str, list[int]] = field(default_factory=dict)  # kind -> lines, in order
    draws: int = 0  # calls that draw something the scene does not hold
    animated: bool = False
    next_handle: int = 1

    def note(self, kind: str, line: int, draws: bool = False) -> None:
        lines = self.kinds.setdefault(kind, [])
        if line not in lines:
            lines.append(line)
        self.draws += int(draws)

    def call(self, name: str, args: list, line: int):
        """The call of a declared (or GL-named) function the interpreter does not model."""
        if ANIMATING.fullmatch(name):
            if args and args[0] is not None and args[0] != 0:
                self.taken_at_zero(line, f"{name}")
            return None
        if SILENT.fullmatch(name):
            return self.result(name, args)
        found = kind_of(name)
        if found is not None:
            kind, draws = found
            self.note(kind, line, draws)
            self.warn(line, f"{name}: {kind} {_verb(kind)} not modelled; the picture ignores it")
        elif name in DECLARED:
            self.note(name, line)
            self.warn(line, f"{name}: not modelled by the tutor; the picture ignores it")
        else:
            self.note(name, line)
            self.warn(line, f"{name}: not a GL 1.5, GLU 1.3 or freeglut function; ignored")
        return self.result(name, args)

    def result(self, name: str, args: list):
        """GL's value for what an unmodelled call returns: a fresh name for New/Gen/Create, else zero."""
        if name == "glutGetProcAddress" and args and isinstance(args[0], str):
            return FuncRef(args[0])  # the function of that name: a call of it is answered as any other
        if name.startswith("glGen") and len(args) == 2 and isinstance(args[1], Ptr):  # glGenTextures(n, names)
            n, p = args
            if isinstance(n, int) and 0 <= n <= len(p.arr.items) - p.idx:
                for k in range(n):
                    p.arr.items[p.idx + k], self.next_handle = self.next_handle, self.next_handle + 1
            return None
        if _HANDLES.fullmatch(name):
            handle, self.next_handle = self.next_handle, self.next_handle + 1
            return handle
        return zero_of(DECLARED.get(name, "void"))

    def taken_at_zero(self, line: int, why: str) -> None:
        if not self.animated:
            self.animated = True
            self.warn(line, f"{why}: the program is animated; the scene is its first frame, at t = 0")

    def summary(self, modelled: int) -> str:
        """``modelled: 12 of 14 draws; not modelled: blending (line 42), text (line 80)``."""
        total = modelled + self.draws
        text = f"modelled: {modelled} of {total} draw{'s' if total != 1 else ''}"
        if self.kinds:
            parts = [f"{kind} (line{'s' if len(lines) > 1 else ''} {', '.join(map(str, lines[:3]))}"
                     f"{', ...' if len(lines) > 3 else ''})" for kind, lines in self.kinds.items()]
            text += "; not modelled: " + ", ".join(parts)
        if self.animated:
            text += "; animated: taken at t = 0"
        return text
