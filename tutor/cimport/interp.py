"""A small evaluator of C, over pycparser's syntax tree, with a step budget.

It follows what a GLUT program does at start-up: its own functions and their
arguments, local and global variables and arrays, arithmetic and casts,
``if``/``else``, ``switch``, loops, ``#define``d constants (the preprocessor's
work).  Calls it does not define itself go to ``library`` (a dict of name ->
function(args, line)), where the GL state machine and a few C library functions
live.  Every statement and expression costs one step, and work done in bulk
(copying a structure, replaying a display list, ``sizeof`` of an array) a step
an element (:meth:`Evaluator.charge`); past :data:`MAX_STEPS`, or past
:data:`MAX_DEPTH` nested calls, or past :data:`MAX_CALL_NESTING` levels of
statements and expressions in a chain of calls (each function's depth from
:func:`.bounds.nesting`), or an array over :data:`MAX_ELEMENTS`, or all arrays
allocated past :data:`MAX_ALLOCATED` elements or :data:`MAX_STRUCTS`
structures, it stops with :class:`~.errors.CImportError` naming the line and
the limit.
"""

from __future__ import annotations

import ast as pyast
import re

from pycparser import c_ast

from ..scene import progress
from ..scene.numtext import NumberTextError, parse_c_uint, parse_float, shown
from .errors import CImportError
from .plainc import array_type, function_address, variadic
from .values import (SIZEOF, CArray, CStruct, EvalError, F32, FuncRef, Ptr, binary, convert, describe, f32,
                     string_array, truth)

#: An exported triangle list costs about 34 steps a vertex (the largest program :data:`.bounds.MAX_TOKENS`
#: lets in, about 7,000 vertices, 240,000 steps); a 64 x 64 grid of quads computed with sin and cos,
#: about 650,000.  A loop that does nothing reaches the limit in about 1 s on an idle 2-core machine
#: (3.5 s with 8 other processes on it).
MAX_STEPS = 1_000_000
MAX_DEPTH = 100
#: Statements and expressions nested in a chain of calls, all together (the evaluator recurses
#: through them: about 3 Python frames a level, under the 20,000 it sets).
MAX_CALL_NESTING = 4_000
MAX_ELEMENTS = 1_000_000
#: Array elements all declarations together may allocate (a big local array in a loop): 8 bytes each.
MAX_ALLOCATED = 10_000_000
#: Structures all declarations together may allocate (each costs about 20 steps' time and 400 bytes
#: to make, its fields apart).
MAX_STRUCTS = 20_000
#: Characters of one string constant (a title; the C library's string functions read them whole).
MAX_STRING = 65_536


class _Break(Exception):
    pass


class _Continue(Exception):
    pass


class _Return(Exception):
    def __init__(self, value):
        self.value = value


_FLOAT_NAMES = {"float": "float", "double": "double"}
_UNSET = object()


class Evaluator:
    def __init__(self, ast: c_ast.FileAST, program: str, library: dict, depths: dict[str, int] | None = None):
        self.program, self.library = program, library
        self.steps, self.depth, self.elements, self.struct_count = 0, 0, 0, 0
        self.depths = depths or {}  # function -> its nesting depth (bounds.nesting)
        self.nesting = 0  # the depths of the functions being called, all together
        self.typedefs: dict[str, c_ast.Node] = {}
        self.functions: dict[str, c_ast.FuncDef] = {}
        self.globals: dict[str, CArray] = {}
        self.scopes: list[dict[str, CArray]] = []
        self.statics: dict[int, CArray] = {}
        self.line = 0
        self._statements: dict[type, object] = {}
        self._expressions: dict[type, object] = {}
        self._constants: dict[int, object] = {}  # id(Constant node) -> its value (the tree outlives the run)
        self._ast = ast
        self.array_names: dict[int, str] = {}  # id(array) -> the variable it was declared as
        self.structs: dict[str, list] = {}  # struct tag -> its field declarations
        self._element_type: c_ast.Node | None = None

    # -- errors and the budget -------------------------------------------------------
    def fail(self, what: str, node: c_ast.Node | None = None) -> CImportError:
        line = node.coord.line if node is not None and node.coord is not None else self.line
        return CImportError(self.program, line, what)

    def step(self, node: c_ast.Node) -> None:
        if node.coord is not None:
            self.line = node.coord.line
        self.steps += 1
        if self.steps & 4095 == 0:
            progress.check("following the program", self.steps, MAX_STEPS)
        if self.steps > MAX_STEPS:
            self._out_of_steps()

    def charge(self, n: int) -> None:
        """Work of ``n`` steps done at once (a copy, a display list replayed), at the current line."""
        self.steps += n
        if self.steps > MAX_STEPS:
            self._out_of_steps()

    def _out_of_steps(self):
        raise self.fail(f"stopped after {MAX_STEPS:,} evaluation steps (the limit): a loop that does not end "
                        "at start-up (or one bounded by something known only at run time)?")

    # -- the program --------------------------------------------------------------------
    def load(self) -> None:
        """Typedefs, functions and global variables, in file order."""
        for ext in self._ast.ext:
            if isinstance(ext, (c_ast.Typedef, c_ast.Decl)):
                self.enumerators(ext, self.globals)
            if isinstance(ext, c_ast.Typedef):
                self.typedefs[ext.name] = ext.type
            elif isinstance(ext, c_ast.FuncDef):
                self.functions[ext.decl.name] = ext
            elif isinstance(ext, c_ast.Decl):
                self.declare(ext, self.globals)
            elif isinstance(ext, c_ast.Pragma):
                continue
            else:
                raise self.fail(f"{type(ext).__name__} at file scope is not followed", ext)

    def call(self, name: str, args: list, node: c_ast.Node | None = None):
        fn = self.functions.get(name)
        if fn is None:
            impl = self.library.get(name)
            if impl is None:
                raise self.fail(f"calls {name}(), which the program does not define and the importer does not "
                                "know", node)
            try:
                return impl(args, self.line)
            except EvalError as e:
                raise self.fail(f"{name}: {e}", node) from None
        if self.depth >= MAX_DEPTH:
            raise self.fail(f"recursion deeper than {MAX_DEPTH} calls (the limit), in {name}: a recursion that "
                            "does not end?", node)
        nesting = self.depths.get(name, 0)
        if self.nesting + nesting > MAX_CALL_NESTING:
            raise self.fail(f"calls nested too deeply: {self.depth + 1} calls whose statements and expressions "
                            f"nest over {MAX_CALL_NESTING:,} levels in all (the limit), in {name}", node)
        params = self._params(fn)
        if len(params) != len(args) and not (fn.decl.type.args is None and not args) \
                and not (variadic(fn) and len(args) > len(params)):
            raise self.fail(f"{name}() takes {len(params)} arguments, called with {len(args)}", node)
        scope: dict[str, CArray] = {}
        for (pname, kind), value in zip(params, args):
            scope[pname] = CArray(kind, [self._store(value, kind)], scalar=True)
        saved, self.scopes = self.scopes, [scope]
        self.depth += 1
        self.nesting += nesting
        try:
            self.run(fn.body)
            result = None
        except _Return as r:
            result = r.value
        finally:
            self.depth -= 1
            self.nesting -= nesting
            self.scopes = saved
        kind = self.kind_of(fn.decl.type.type)
        return None if kind == "void" or result is None else self._store(result, kind)

    def parameters(self, name: str) -> list[tuple[str, str]]:
        """(name, kind) of each parameter of the program's function ``name``."""
        return self._params(self.functions[name])

    def enumerators(self, node: c_ast.Node, scope: dict[str, CArray]) -> None:
        """An enum's constants declared in ``node``, as int constants in ``scope``."""
        t = getattr(node, "type", None)
        while t is not None and not isinstance(t, c_ast.Enum):
            t = getattr(t, "type", None)
        if t is None or t.values is None:
            return
        value = 0
        for e in t.values.enumerators:
            if e.value is not None:
                value = self.eval(e.value)
                if not isinstance(value, int):
                    raise self.fail(f"the enum constant {e.name} is not an integer", e)
            scope[e.name] = CArray("int", [value], scalar=True)
            value += 1

    def _params(self, fn: c_ast.FuncDef) -> list[tuple[str, str]]:
        plist = fn.decl.type.args
        out = []
        for p in (plist.params if plist is not None else []):
            if isinstance(p, c_ast.EllipsisParam):
                continue  # the arguments after it are read by va_arg, which gives 0 (the stdarg.h stand-in)
            kind = self.kind_of(p.type)
            if kind == "void" and p.name is None:
                continue
            out.append((p.name or "_", "ptr" if kind in ("array", "func") else kind))
        return out

    def _store(self, value, kind: str):
        if isinstance(value, CArray):
            value = Ptr(value, 0)
        if kind == "struct" and isinstance(value, CStruct):
            self.charge(struct_size(value))  # the copy C makes
        try:
            return convert(value, kind)
        except EvalError as e:
            raise self.fail(str(e)) from None

    # -- types ----------------------------------------------------------------------------
    def kind_of(self, t: c_ast.Node) -> str:
        """"int", "float", "double", "ptr", "array", "func" or "void" for a declared type."""
        if isinstance(t, c_ast.PtrDecl):
            return "ptr"
        if isinstance(t, c_ast.ArrayDecl):
            return "array"
        if isinstance(t, c_ast.FuncDecl):
            return "func"
        if isinstance(t, c_ast.TypeDecl):
            return self.kind_of(t.type)
        if isinstance(t, c_ast.Typename):
            return self.kind_of(t.type)
        if isinstance(t, c_ast.IdentifierType):
            names = t.names
            if len(names) == 1 and names[0] in self.typedefs:
                return self.kind_of(self.typedefs[names[0]])
            if "void" in names:
                return "void"
            for n in names:
                if n in _FLOAT_NAMES:
                    return _FLOAT_NAMES[n]
            return "int"
        if isinstance(t, c_ast.Struct):
            self.struct_fields(t)
            return "struct"
        if isinstance(t, c_ast.Union):
            raise self.fail("unions are not followed", t)
        if isinstance(t, c_ast.Enum):
            return "int"
        raise self.fail(f"the type {type(t).__name__} is not followed", t)

    # -- structures -------------------------------------------------------------------------
    def struct_fields(self, t: c_ast.Node) -> list:
        """The field declarations of a structure type (a tag declared before is looked up)."""
        while not isinstance(t, c_ast.Struct):
            if isinstance(t, c_ast.IdentifierType) and len(t.names) == 1 and t.names[0] in self.typedefs:
                t = self.typedefs[t.names[0]]
            elif isinstance(t, (c_ast.TypeDecl, c_ast.Typename)):
                t = t.type
            else:
                raise self.fail("a structure type was expected", t)
        if t.decls is not None:
            if t.name:
                self.structs[t.name] = t.decls
            return t.decls
        if t.name not in self.structs:
            raise self.fail(f"struct {t.name} is used before it is defined", t)
        return self.structs[t.name]

    def new_struct(self, t: c_ast.Node) -> CStruct:
        self.struct_count += 1
        if self.struct_count > MAX_STRUCTS:
            raise self.fail(f"the program allocates over {MAX_STRUCTS:,} structures at start-up (the limit)", t)
        fields: dict[str, CArray] = {}
        self.charge(10)
        for d in self.struct_fields(t):
            self.charge(1)
            plain = c_ast.Decl(d.name, [], [], [], [], d.type, None, None, coord=d.coord)
            self.declare_storage(plain, fields)
        return CStruct(fields)

    def _init_struct(self, st: CStruct, init) -> None:
        if not isinstance(init, c_ast.InitList):
            value = self.eval(init)
            if not isinstance(value, CStruct):
                raise self.fail("a structure needs a brace initializer", init)
            self.charge(struct_size(value))
            st.fields.update(value.copy().fields)
            return
        names = list(st.fields)
        k = 0
        for e in init.exprs:
            if isinstance(e, c_ast.NamedInitializer):
                k = names.index(e.name[0].name) if isinstance(e.name[0], c_ast.ID) and e.name[0].name in names else -1
                if k < 0:
                    raise self.fail("a designated initializer the importer does not follow", e)
                e = e.expr
            if k >= len(names):
                raise self.fail("too many initializers", init)
            self._init_cell(st.fields[names[k]], e)
            k += 1

    def _init_cell(self, cell: CArray, e) -> None:
        if cell.scalar and cell.kind == "struct":
            self._init_struct(cell.items[0], e)
        elif cell.scalar:
            cell.items[0] = self._store(self.eval(e), cell.kind)
        else:
            self._init_array(cell, e)

    def e_StructRef(self, node: c_ast.StructRef):
        cell, k = self.lvalue(node)
        value = cell.items[k]
        return value if cell.scalar else Ptr(cell, 0)

    def _struct_field(self, node: c_ast.StructRef) -> CArray:
        base = self.eval(node.name)
        if node.type == "->":
            p = self._pointer(base, node)
            arr, k = self._check(p.arr, p.idx, node)
            base = arr.items[k]
        if not isinstance(base, CStruct):
            raise self.fail(f"{node.type}{node.field.name} of {describe(base)}", node)
        field = base.fields.get(node.field.name)
        if field is None:
            raise self.fail(f"the structure has no field {node.field.name}", node)
        return field

    def _array_shape(self, t: c_ast.Node, init) -> tuple[list[int], str]:
        dims: list[int] = []
        while isinstance(t, c_ast.ArrayDecl):
            if t.dim is None:
                n = len(init.exprs) if isinstance(init, c_ast.InitList) else (
                    len(init.value) if isinstance(init, c_ast.Constant) and init.type == "string" else 0)
                if dims:
                    raise self.fail("an inner array size must be given (C needs it)", t)
                dims.append(n)
            else:
                n = self.eval(t.dim)
                if not isinstance(n, int) or n < 0:
                    raise self.fail(f"array size {describe(n)} is not a known positive integer", t)
                dims.append(n)
            t = array_type(self, t.type)  # an element that is a typedef'd array is that array (plainc.py)
        kind = self.kind_of(t)
        if kind in ("array", "func", "void"):
            kind = "ptr"
        self._element_type = t
        return dims, kind

    def _new_array(self, dims: list[int], kind: str, node) -> CArray:
        total, cells = 1, 0
        for d in dims:
            total *= d
            cells += total  # each row is made too: int a[1000][1000][0] holds no element but 10^6 rows
        self.charge(cells - total)  # a row costs about a step's time to make
        self.elements += cells
        if total > MAX_ELEMENTS:
            raise self.fail(f"arrays of over {MAX_ELEMENTS:,} elements are larger than the importer follows "
                            "(the limit)", node)
        if self.elements > MAX_ALLOCATED:
            raise self.fail(f"the program allocates over {MAX_ALLOCATED:,} array elements at start-up (the limit)",
                            node)

        element = self._element_type

        def build(k: int) -> CArray:
            if k == len(dims) - 1:
                if kind == "struct":
                    return CArray(kind, [self.new_struct(element) for _ in range(dims[k])])
                zero = 0 if kind in ("int",) else (None if kind == "ptr" else convert(0, kind))
                return CArray(kind, [zero] * dims[k])
            return CArray("array", [build(k + 1) for _ in range(dims[k])])

        return build(0)

    # -- declarations ---------------------------------------------------------------------
    def declare(self, decl: c_ast.Decl, scope: dict[str, CArray]) -> None:
        t = decl.type
        if decl.name is None and isinstance(t, c_ast.Struct) and t.decls is not None:
            self.struct_fields(t)  # a struct tag's definition (``struct B;`` alone only names the tag)
        if decl.name is None or isinstance(t, c_ast.FuncDecl):
            return  # a struct tag or a prototype
        if "static" in (decl.storage or []) and scope is not self.globals:
            held = self.statics.get(id(decl))
            if held is None:
                own: dict[str, CArray] = {}
                self.declare_storage(decl, own)
                held = self.statics[id(decl)] = own[decl.name]
            scope[decl.name] = held
            return
        self.declare_storage(decl, scope)

    def declare_storage(self, decl: c_ast.Decl, scope: dict[str, CArray]) -> None:
        t = array_type(self, decl.type)  # ``point p;`` of ``typedef float point[4];`` is an array
        if isinstance(t, c_ast.ArrayDecl):
            dims, kind = self._array_shape(t, decl.init)
            arr = self._new_array(dims, kind, decl)
            self.array_names[id(arr)] = decl.name
            if decl.init is not None:
                self._init_array(arr, decl.init)
            scope[decl.name] = arr
            return
        kind = self.kind_of(t)
        if kind == "struct":
            cell = scope[decl.name] = CArray(kind, [self.new_struct(t)], scalar=True)
            if decl.init is not None:
                self._init_struct(cell.items[0], decl.init)
            return
        value = self.eval(decl.init) if decl.init is not None else (None if kind == "ptr" else 0)
        if isinstance(decl.init, c_ast.InitList):
            raise self.fail(f"a brace initializer for the scalar {decl.name}", decl)
        scope[decl.name] = CArray(kind, [self._store(value, kind)], scalar=True)

    def _init_array(self, arr: CArray, init) -> None:
        if isinstance(init, c_ast.Constant) and init.type == "string":
            text = _unescape(init.value)
            for k, ch in enumerate(text[: len(arr.items)]):
                arr.items[k] = ord(ch)
            return
        if not isinstance(init, c_ast.InitList):
            raise self.fail("an array needs a brace initializer", init)
        if all(not isinstance(e, c_ast.InitList) for e in init.exprs) and arr.kind == "array":
            flat = _leaves(arr)
            self.charge(len(flat))
            if len(init.exprs) > len(flat):
                raise self.fail("too many initializers", init)
            for (row, k), e in zip(flat, init.exprs):
                row.items[k] = self._store(self.eval(e), row.kind)
            return
        if len(init.exprs) > len(arr.items):
            raise self.fail("too many initializers", init)
        for k, e in enumerate(init.exprs):
            if arr.kind == "array":
                self._init_array(arr.items[k], e)
            elif arr.kind == "struct":
                self._init_struct(arr.items[k], e)
            else:
                arr.items[k] = self._store(self.eval(e), arr.kind)

    # -- statements ------------------------------------------------------------------------
    def run(self, node: c_ast.Node) -> None:
        self.step(node)
        method = self._statements.get(type(node))
        if method is None:
            method = getattr(self, "s_" + type(node).__name__, None) or self.s_expression
            self._statements[type(node)] = method
        method(node)

    def s_expression(self, node) -> None:
        self.eval(node)

    def s_Compound(self, node: c_ast.Compound) -> None:
        self.scopes.append({})
        try:
            for item in node.block_items or []:
                self.run(item)
        finally:
            self.scopes.pop()

    def s_Decl(self, node: c_ast.Decl) -> None:
        self.enumerators(node, self.scopes[-1])
        self.declare(node, self.scopes[-1])

    def s_DeclList(self, node: c_ast.DeclList) -> None:
        for d in node.decls:
            self.declare(d, self.scopes[-1])

    def s_Typedef(self, node: c_ast.Typedef) -> None:
        self.enumerators(node, self.scopes[-1])
        self.typedefs[node.name] = node.type

    def s_EmptyStatement(self, node) -> None:
        return

    def s_If(self, node: c_ast.If) -> None:
        if truth(self.eval(node.cond)):
            self.run(node.iftrue)
        elif node.iffalse is not None:
            self.run(node.iffalse)

    def _loop_body(self, body) -> bool:
        """Run one pass of a loop's body; False when it breaks."""
        try:
            if body is not None:
                self.run(body)
        except _Break:
            return False
        except _Continue:
            pass
        return True

    def s_For(self, node: c_ast.For) -> None:
        self.scopes.append({})
        try:
            if node.init is not None:
                self.run(node.init)
            while node.cond is None or truth(self.eval(node.cond)):
                self.step(node)
                if not self._loop_body(node.stmt):
                    break
                if node.next is not None:
                    self.eval(node.next)
        finally:
            self.scopes.pop()

    def s_While(self, node: c_ast.While) -> None:
        while truth(self.eval(node.cond)):
            self.step(node)
            if not self._loop_body(node.stmt):
                break

    def s_DoWhile(self, node: c_ast.DoWhile) -> None:
        while True:
            self.step(node)
            if not self._loop_body(node.stmt) or not truth(self.eval(node.cond)):
                break

    def s_Switch(self, node: c_ast.Switch) -> None:
        value = self.eval(node.cond)
        items = node.stmt.block_items or [] if isinstance(node.stmt, c_ast.Compound) else [node.stmt]
        start = None
        for k, item in enumerate(items):
            if isinstance(item, c_ast.Case) and start is None and self.eval(item.expr) == value:
                start = k
        if start is None:
            start = next((k for k, item in enumerate(items) if isinstance(item, c_ast.Default)), None)
        if start is None:
            return
        try:
            for item in items[start:]:
                for stmt in (item.stmts or []) if isinstance(item, (c_ast.Case, c_ast.Default)) else [item]:
                    self.run(stmt)
        except _Break:
            pass

    def s_Break(self, node) -> None:
        raise _Break()

    def s_Continue(self, node) -> None:
        raise _Continue()

    def s_Return(self, node: c_ast.Return) -> None:
        raise _Return(None if node.expr is None else self.eval(node.expr))

    def s_Goto(self, node) -> None:
        raise self.fail("goto is not followed", node)

    def s_Label(self, node) -> None:
        raise self.fail("labels (goto) are not followed", node)

    # -- expressions -------------------------------------------------------------------------
    def eval(self, node: c_ast.Node):
        self.step(node)
        method = self._expressions.get(type(node))
        if method is None:
            method = getattr(self, "e_" + type(node).__name__, None)
            if method is None:
                raise self.fail(f"{type(node).__name__} is not followed", node)
            self._expressions[type(node)] = method
        return method(node)

    def lookup(self, name: str, node) -> CArray:
        for scope in reversed(self.scopes):
            if name in scope:
                return scope[name]
        if name in self.globals:
            return self.globals[name]
        raise KeyError(name)

    def e_ID(self, node: c_ast.ID):
        try:
            cell = self.lookup(node.name, node)
        except KeyError:
            if node.name in self.functions or node.name in self.library:
                return FuncRef(node.name)
            raise self.fail(f"{node.name} is not declared", node) from None
        return cell.items[0] if cell.scalar else Ptr(cell, 0)

    def e_Constant(self, node: c_ast.Constant):
        value = self._constants.get(id(node), _UNSET)
        if value is _UNSET:
            if node.type == "string" and len(node.value) > MAX_STRING:
                raise self.fail(f"a string constant of over {MAX_STRING:,} characters (the limit)", node)
            value = self._constants[id(node)] = constant(node.type, node.value, lambda what: self.fail(what, node))
        return value

    def e_Cast(self, node: c_ast.Cast):
        value = self.eval(node.expr)
        kind = self.kind_of(node.to_type)
        if kind == "void":
            return None
        if kind in ("func", "array"):
            kind = "ptr"
        return self._store(value, kind)

    def e_TernaryOp(self, node: c_ast.TernaryOp):
        return self.eval(node.iftrue) if truth(self.eval(node.cond)) else self.eval(node.iffalse)

    def e_ExprList(self, node: c_ast.ExprList):
        value = None
        for e in node.exprs:
            value = self.eval(e)
        return value

    def e_BinaryOp(self, node: c_ast.BinaryOp):
        if node.op == "&&":
            return int(truth(self.eval(node.left)) and truth(self.eval(node.right)))
        if node.op == "||":
            return int(truth(self.eval(node.left)) or truth(self.eval(node.right)))
        try:
            return binary(node.op, self.eval(node.left), self.eval(node.right))
        except EvalError as e:
            raise self.fail(str(e), node) from None

    def lvalue(self, node) -> tuple[CArray, int]:
        if isinstance(node, c_ast.ID):
            try:
                cell = self.lookup(node.name, node)
            except KeyError:
                raise self.fail(f"{node.name} is not declared", node) from None
            return cell, 0
        if isinstance(node, c_ast.ArrayRef):
            p = self._pointer(self.eval(node.name), node)
            k = self.eval(node.subscript)
            if not isinstance(k, int):
                raise self.fail(f"an array index must be an integer, not {describe(k)}", node)
            return self._check(p.arr, p.idx + k, node)
        if isinstance(node, c_ast.UnaryOp) and node.op == "*":
            p = self._pointer(self.eval(node.expr), node)
            return self._check(p.arr, p.idx, node)
        if isinstance(node, c_ast.StructRef):
            return self._struct_field(node), 0
        raise self.fail("this cannot be assigned to", node)

    def _pointer(self, value, node) -> Ptr:
        if isinstance(value, CArray):
            return Ptr(value, 0)
        if isinstance(value, str):
            return Ptr(string_array(value), 0)  # *s, s[k] of a string: its characters (values.py)
        if not isinstance(value, Ptr):
            raise self.fail(f"{describe(value)} is used as a pointer", node)
        return value

    def _check(self, arr: CArray, k: int, node) -> tuple[CArray, int]:
        if not 0 <= k < len(arr.items):
            raise self.fail(f"index {k} is outside the array (of {len(arr.items)})", node)
        return arr, k

    def e_ArrayRef(self, node: c_ast.ArrayRef):
        arr, k = self.lvalue(node)
        value = arr.items[k]
        return Ptr(value, 0) if isinstance(value, CArray) else value

    def e_Assignment(self, node: c_ast.Assignment):
        arr, k = self.lvalue(node.lvalue)
        value = self.eval(node.rvalue)
        if node.op != "=":
            try:
                value = binary(node.op[:-1], arr.items[k], value)
            except EvalError as e:
                raise self.fail(str(e), node) from None
        arr.items[k] = self._store(value, arr.kind)
        return arr.items[k]

    def e_UnaryOp(self, node: c_ast.UnaryOp):
        op = node.op
        if op == "sizeof":
            return self._sizeof(node.expr)
        if op == "&":
            ref = function_address(self, node.expr)  # &display: the function (plainc.py)
            if ref is not None:
                return ref
            arr, k = self.lvalue(node.expr)
            return Ptr(arr, k)
        if op in ("++", "--", "p++", "p--"):
            arr, k = self.lvalue(node.expr)
            old = arr.items[k]
            try:
                new = binary("+" if "+" in op else "-", old, 1)
            except EvalError as e:
                raise self.fail(f"{op.lstrip('p')}: {e}", node) from None
            arr.items[k] = self._store(new, arr.kind)
            return old if op.startswith("p") else arr.items[k]
        value = self.eval(node.expr)
        if op == "*":
            p = self._pointer(value, node)
            arr, k = self._check(p.arr, p.idx, node)
            v = arr.items[k]
            return Ptr(v, 0) if isinstance(v, CArray) else v
        if op == "!":
            return int(not truth(value))
        if op == "-" and isinstance(value, (int, float)):
            return type(value)(-value) if isinstance(value, float) else -value
        if op == "+" and isinstance(value, (int, float)):
            return value
        if op == "~" and isinstance(value, int):
            return ~value
        raise self.fail(f"operator {op} is not followed", node)

    def _sizeof(self, expr) -> int:
        if isinstance(expr, c_ast.Typename):
            kind = self.kind_of(expr.type)
            return SIZEOF.get(kind, 8)
        if isinstance(expr, c_ast.ID):
            try:
                cell = self.lookup(expr.name, expr)
            except KeyError:
                raise self.fail(f"{expr.name} is not declared", expr) from None
            return SIZEOF.get(cell.kind, 8) if cell.scalar else self._bytes(cell)
        value = self.eval(expr)
        if isinstance(value, Ptr) and isinstance(expr, c_ast.ArrayRef):
            return self._bytes(value.arr)
        if isinstance(value, F32):
            return 4
        return 8 if isinstance(value, (float, Ptr)) or value is None else 4

    def _bytes(self, arr: CArray) -> int:
        rows = _rows(arr)
        self.charge(rows)
        return _bytes(arr)

    def e_FuncCall(self, node: c_ast.FuncCall):
        if not isinstance(node.name, c_ast.ID):
            fn = self.eval(node.name)
            if not isinstance(fn, FuncRef):
                raise self.fail("a call through something that is not a function", node)
            name = fn.name
        else:
            name = node.name.name
            try:
                held = self.lookup(name, node)
                fn = held.items[0]
                if isinstance(fn, FuncRef):
                    name = fn.name
            except KeyError:
                pass
        args = [self.eval(a) for a in (node.args.exprs if node.args is not None else [])]
        return self.call(name, args, node)

    def e_InitList(self, node):
        raise self.fail("a brace initializer outside a declaration", node)

    def e_CompoundLiteral(self, node):
        raise self.fail("compound literals are not followed", node)


def _leaves(arr: CArray) -> list[tuple[CArray, int]]:
    if arr.kind != "array":
        return [(arr, k) for k in range(len(arr.items))]
    return [leaf for row in arr.items for leaf in _leaves(row)]


def _rows(arr: CArray) -> int:
    """The rows (1-D arrays) an array holds: the work of walking it row by row."""
    return sum(_rows(row) for row in arr.items) if arr.kind == "array" else 1


def struct_size(st: CStruct) -> int:
    """Elements a structure holds (its copy copies them all), its rows counted once each."""
    n = 0
    for arr in st.fields.values():
        n += _cells(arr)
    return n


def _cells(arr: CArray) -> int:
    if arr.kind == "array":
        return 1 + sum(_cells(row) for row in arr.items)
    if arr.kind == "struct":
        return 1 + sum(struct_size(x) for x in arr.items)
    return len(arr.items)


def _bytes(arr: CArray) -> int:
    if arr.kind == "array":
        return sum(_bytes(row) for row in arr.items)
    return len(arr.items) * SIZEOF.get(arr.kind, 8)


_INT = re.compile(r"(0[xX][0-9a-fA-F]+|0[0-7]*|[1-9][0-9]*)([uUlL]*)")


def constant(ctype: str, text: str, fail):
    if ctype == "string":
        return _unescape(text)
    if ctype == "char":
        s = _unescape(text)
        if len(s) != 1:
            raise fail(f"the character constant {text} is not followed")
        return ord(s)
    if ctype in ("int", "unsigned int", "long int", "unsigned long int", "long long int", "unsigned long long int"):
        m = _INT.fullmatch(text)
        if m is None:
            raise fail(f"the constant {shown(text)} is not followed")
        if len(m.group(1)) > 24:  # over 64 bits in any base
            raise fail(f"the integer constant {text[:24]}... does not fit 64 bits (C's widest integer, the limit)")
        try:
            value = parse_c_uint(m.group(1))
        except NumberTextError as e:
            raise fail(f"the constant {shown(text)}: {e}") from None
        if value >= 1 << 64:
            raise fail(f"the integer constant {text} does not fit 64 bits (C's widest integer, the limit)")
        return value
    t = text.rstrip("fFlL")
    try:
        value = float.fromhex(t) if t.lower().startswith("0x") else parse_float(t, finite=False)
    except ValueError:
        raise fail(f"the constant {text} is not followed") from None
    return f32(value) if text[-1] in "fF" else value


def _unescape(literal: str) -> str:
    body = literal[1:-1] if literal[:1] in "\"'" else literal
    try:
        return pyast.literal_eval('"' + body.replace('"', '\\"').replace('\\\\"', '\\"') + '"')
    except (ValueError, SyntaxError):
        return body
