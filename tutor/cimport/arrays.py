"""Vertex arrays as import-c follows them: the client state, and the draws that read it.

``glEnableClientState`` / ``glDisableClientState`` (GL_VERTEX_ARRAY,
GL_NORMAL_ARRAY, GL_COLOR_ARRAY), ``glVertexPointer``, ``glNormalPointer``,
``glColorPointer`` and ``glInterleavedArrays`` (its all-float formats) set
client state, which GL never compiles into a display list.  ``glDrawArrays``,
``glDrawElements`` and ``glArrayElement`` read the program's arrays at the
call (a display list keeps the values read then), as GL 1.5 section 2.8
defines them: ``glArrayElement(i)`` is ``glColor`` / ``glNormal`` of element
``i`` of each enabled array, then its ``glVertex``; ``glDrawArrays(mode, first,
count)`` is ``glBegin(mode)``, ``glArrayElement(first + k)`` for each k,
``glEnd()``; ``glDrawElements`` takes the elements from an index array.  So
the vertices go through the importer's glBegin path (triangle lists, with
the transforms and material at the draw).  After glDrawArrays and
glDrawElements the current color and normal stay what they were (the spec
calls them indeterminate; Mesa keeps them).

The program's pointer is to one of its arrays (rows of a 2-D array are read
in C's order); ``stride`` is in bytes, of the GL type's size.  An array the
importer cannot read as the type says (a GL_FLOAT pointer to doubles, a
pointer into a structure, elements past the array's end) warns, naming the
line, and that draw is left out.
"""
from __future__ import annotations

from .values import CArray, EvalError, Ptr, f32

#: GL's array types: (its size in bytes, the kinds of C array that hold it, the scale of a color).
_TYPES = {
    "GL_FLOAT": (4, ("float",), None), "GL_DOUBLE": (8, ("double",), None),
    "GL_BYTE": (1, ("int", "char"), 127.0), "GL_UNSIGNED_BYTE": (1, ("int", "char"), 255.0),
    "GL_SHORT": (2, ("int",), 32767.0), "GL_UNSIGNED_SHORT": (2, ("int",), 65535.0),
    "GL_INT": (4, ("int",), 2147483647.0), "GL_UNSIGNED_INT": (4, ("int",), 4294967295.0),
}
_CAPS = {"GL_VERTEX_ARRAY": "vertex", "GL_NORMAL_ARRAY": "normal", "GL_COLOR_ARRAY": "color"}
_OTHER_CAPS = ("GL_TEXTURE_COORD_ARRAY", "GL_INDEX_ARRAY", "GL_EDGE_FLAG_ARRAY")
#: glInterleavedArrays' all-float formats (GL 1.5 table 2.5): the arrays in order, with their sizes.
_INTERLEAVED = {
    "GL_V2F": (("vertex", 2),), "GL_V3F": (("vertex", 3),),
    "GL_C3F_V3F": (("color", 3), ("vertex", 3)), "GL_N3F_V3F": (("normal", 3), ("vertex", 3)),
    "GL_C4F_N3F_V3F": (("color", 4), ("normal", 3), ("vertex", 3)),
    "GL_T2F_V3F": (("texture", 2), ("vertex", 3)), "GL_T4F_V4F": (("texture", 4), ("vertex", 4)),
    "GL_T2F_C3F_V3F": (("texture", 2), ("color", 3), ("vertex", 3)),
    "GL_T2F_N3F_V3F": (("texture", 2), ("normal", 3), ("vertex", 3)),
    "GL_T2F_C4F_N3F_V3F": (("texture", 2), ("color", 4), ("normal", 3), ("vertex", 3)),
    "GL_T4F_C4F_N3F_V4F": (("texture", 4), ("color", 4), ("normal", 3), ("vertex", 4)),
}
_INDEX_TYPES = ("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT")
#: Most elements one draw call reads (the scene's triangle lists hold fewer vertices still).
MAX_ELEMENTS = 1_000_000


class _Array:
    """One array's pointer: ``size`` numbers per element, every ``stride`` numbers, from ``offset``."""

    __slots__ = ("size", "type", "stride", "offset", "pointer")

    def __init__(self, size: int, gl_type: str, stride: int, offset: int, pointer):
        self.size, self.type, self.stride, self.offset, self.pointer = size, gl_type, stride, offset, pointer


def _flat(arr: CArray, idx: int) -> tuple[list, str, int] | None:
    """The numbers from ``arr[idx]`` on, in C's memory order: (numbers, their kind, start), or None."""
    if arr.kind != "array":
        return arr.items, arr.kind, idx
    rows = arr.items
    if not rows or not all(isinstance(r, CArray) for r in rows):
        return None
    flat_rows = [_flat(r, 0) for r in rows]
    if any(f is None for f in flat_rows) or len({len(f[0]) for f in flat_rows}) != 1 or len({f[1] for f in flat_rows}) != 1:
        return None
    width = len(flat_rows[0][0])
    return [x for f in flat_rows for x in f[0]], flat_rows[0][1], idx * width


class ArrayCalls:
    """The vertex-array functions of :class:`tutor.cimport.gl.GL` (a mixin: it uses GL's glBegin path)."""

    def _client(self) -> dict:
        return self.__dict__.setdefault("client_arrays", {"enabled": set(), "vertex": None, "normal": None,
                                                          "color": None})

    @staticmethod
    def _enum(value) -> set[str]:
        from .gl import NAMES  # gl imports this module

        return NAMES.get(value, set())

    def _client_state(self, name: str, cap, on: bool, line) -> None:
        names = self._enum(cap)
        hit = next((_CAPS[n] for n in names if n in _CAPS), None)
        if hit is not None:
            (self._client()["enabled"].add if on else self._client()["enabled"].discard)(hit)
        elif names & set(_OTHER_CAPS):
            if on:
                self.warn(line, f"{name}({sorted(names & set(_OTHER_CAPS))[0]}): not modelled by the tutor; ignored")
        else:
            self.warn(line, f"{name}: {sorted(names)[0] if names else cap} is not a client array; ignored")

    def c_glEnableClientState(self, cap, line):
        self._client_state("glEnableClientState", cap, True, line)

    def c_glDisableClientState(self, cap, line):
        self._client_state("glDisableClientState", cap, False, line)

    def _pointer(self, name: str, which: str, size, gl_type, stride, pointer, sizes: tuple, line) -> None:
        size, stride = int(self.number(size, name)), int(self.number(stride, name))
        type_name = next((n for n in self._enum(gl_type) if n in _TYPES), None)
        if type_name is None or size not in sizes or stride < 0:
            self.warn(line, f"{name}: size {size}, type {sorted(self._enum(gl_type)) or gl_type}, stride {stride} "
                            f"is not an array GL reads (GL_INVALID_VALUE / GL_INVALID_ENUM); ignored")
            return
        nbytes = _TYPES[type_name][0]
        if stride % nbytes:
            self.warn(line, f"{name}: a stride of {stride} bytes is not a whole number of {type_name} values; "
                            "the array is not read")
            self._client()[which] = None
            return
        self._client()[which] = _Array(size, type_name, stride // nbytes or size, 0, pointer)

    def c_glVertexPointer(self, size, gl_type, stride, pointer, line):
        self._pointer("glVertexPointer", "vertex", size, gl_type, stride, pointer, (2, 3, 4), line)

    def c_glNormalPointer(self, gl_type, stride, pointer, line):
        self._pointer("glNormalPointer", "normal", 3, gl_type, stride, pointer, (3,), line)

    def c_glColorPointer(self, size, gl_type, stride, pointer, line):
        self._pointer("glColorPointer", "color", size, gl_type, stride, pointer, (3, 4), line)

    def c_glInterleavedArrays(self, fmt, stride, pointer, line):
        layout = next((_INTERLEAVED[n] for n in self._enum(fmt) if n in _INTERLEAVED), None)
        if layout is None:
            self.warn(line, f"glInterleavedArrays({sorted(self._enum(fmt)) or fmt}): only the all-float formats "
                            "are followed; ignored")
            return
        stride = int(self.number(stride, "glInterleavedArrays"))
        if stride < 0 or stride % 4:
            self.warn(line, f"glInterleavedArrays: a stride of {stride} bytes; ignored")
            return
        width = sum(n for _, n in layout)
        client = self._client()
        client["enabled"] = set()
        offset = 0
        for which, n in layout:
            if which == "texture":
                self.warn(line, "glInterleavedArrays: texture coordinates are not modelled; ignored")
            else:
                client[which] = _Array(n, "GL_FLOAT", stride // 4 or width, offset, pointer)
                client["enabled"].add(which)
            offset += n

    # -- reading elements ------------------------------------------------------------------------
    def _reader(self, name: str, which: str):
        """A function element -> the attribute's numbers, or None if the array is not read."""
        a = self._client()[which]
        if which not in self._client()["enabled"]:
            return None
        if a is None:
            raise EvalError(f"{name}: the {which} array is enabled but has no pointer")
        p = a.pointer
        if isinstance(p, CArray):
            p = Ptr(p, 0)
        flat = _flat(p.arr, p.idx) if isinstance(p, Ptr) else None
        if flat is None:
            raise EvalError(f"{name}: the {which} array's pointer is not to an array of numbers the importer reads")
        items, kind, start = flat
        if kind not in _TYPES[a.type][1]:
            raise EvalError(f"{name}: the {which} array is read as {a.type} but the program's array holds {kind}s")

        def read(element: int):
            base = start + a.offset + element * a.stride
            values = items[base : base + a.size] if 0 <= base else []
            if len(values) < a.size or any(not isinstance(x, (int, float)) for x in values):
                raise EvalError(f"{name}: element {element} of the {which} array reads past the end of the array")
            return values

        return read

    def _elements(self, name: str, elements) -> list:
        """[(color or None, normal or None, vertex or None)] of the elements, as glArrayElement gives them."""
        readers = {w: self._reader(name, w) for w in ("color", "normal", "vertex")}
        scale = None
        color = self._client()["color"]
        if readers["color"] is not None:
            scale = _TYPES[color.type][2]
        out = []
        for e in elements:
            c = n = v = None
            if readers["color"] is not None:
                raw = readers["color"](e)
                c = tuple(f32(x / scale) if scale else f32(x) for x in raw) + ((f32(1.0),) if len(raw) == 3 else ())
            if readers["normal"] is not None:
                n = tuple(f32(x) for x in readers["normal"](e))
            if readers["vertex"] is not None:
                raw = [f32(x) for x in readers["vertex"](e)]
                v = tuple(raw + [f32(0.0)] * (3 - len(raw))) if len(raw) < 4 else tuple(f32(x / raw[3]) for x in raw[:3])
            out.append((c, n, v))
        return out

    def _apply_element(self, element, line) -> None:
        c, n, v = element
        if c is not None:
            self.color = c
        if n is not None:
            self.normal = n
        if v is not None:
            self._vertex(v, line)

    # -- the draws --------------------------------------------------------------------------------
    def _read_or_warn(self, name: str, elements, line) -> list | None:
        try:
            return self._elements(name, elements)
        except EvalError as e:
            self.warn(line, f"{e}; not drawn")
            return None

    def c_glArrayElement(self, i, line):
        read = self._read_or_warn("glArrayElement", [int(self.number(i, "glArrayElement"))], line)
        if read is not None:
            self.do(self._apply_element, read[0], line)

    def _draw_elements(self, name: str, mode, elements, line) -> None:
        if len(elements) > MAX_ELEMENTS:
            raise EvalError(f"{name} of {len(elements):,} elements (the importer's limit is {MAX_ELEMENTS:,})")
        self.charge(len(elements))
        if "vertex" not in self._client()["enabled"]:
            self.warn(line, f"{name} with GL_VERTEX_ARRAY disabled draws nothing")
            return
        read = self._read_or_warn(name, elements, line)
        if read is not None:
            self.do(self._replay_elements, name, mode, read, line)

    def _replay_elements(self, name: str, mode, elements, line) -> None:
        if self.begin is not None:
            self.warn(line, f"{name} inside glBegin/glEnd (GL_INVALID_OPERATION); ignored")
            return
        color, normal = self.color, self.normal
        self._begin(mode, line)
        for element in elements:
            self._apply_element(element, line)
        self._end(line, from_arrays=True)
        self.color, self.normal = color, normal

    def c_glDrawArrays(self, mode, first, count, line):
        first, count = int(self.number(first, "glDrawArrays")), int(self.number(count, "glDrawArrays"))
        if count < 0 or first < 0:
            self.warn(line, f"glDrawArrays: first {first}, count {count} (GL_INVALID_VALUE); ignored")
            return
        self._draw_elements("glDrawArrays", mode, range(first, first + count), line)

    def c_glDrawRangeElements(self, mode, start, end, count, gl_type, indices, line):
        self._indexed("glDrawRangeElements", mode, count, gl_type, indices, line)

    def c_glDrawElements(self, mode, count, gl_type, indices, line):
        self._indexed("glDrawElements", mode, count, gl_type, indices, line)

    def _indexed(self, name: str, mode, count, gl_type, indices, line) -> None:
        count = int(self.number(count, name))
        type_name = next((n for n in self._enum(gl_type) if n in _INDEX_TYPES), None)
        if type_name is None or count < 0:
            self.warn(line, f"{name}: type {sorted(self._enum(gl_type)) or gl_type}, count {count} "
                            "(GL_INVALID_ENUM / GL_INVALID_VALUE); ignored")
            return
        if count > MAX_ELEMENTS:
            raise EvalError(f"{name} of {count:,} elements (the importer's limit is {MAX_ELEMENTS:,})")
        values = self.vector(indices, count, name) if count else []
        bits = {"GL_UNSIGNED_BYTE": 8, "GL_UNSIGNED_SHORT": 16, "GL_UNSIGNED_INT": 32}[type_name]
        self._draw_elements(name, mode, [int(x) % (1 << bits) for x in values], line)
