"""Carry GLSL's square matrices as columns, with the products written out.

GLSL matrices are column-major: `m * v` sums the columns weighted by v, `v * m` dots v
with each column, and the two differ. Blink's own float3x3/float4x4 are row-major
(Foundry, Matrices Specification Kernel) and it has no 2x2; rather than lean on how
its products read, a matN is carried as its N column vectors (lowering/members.py
makes each a variable) and every product becomes a helper whose body states the
column-major rule. So:
- `mat2(c, s, -s, c)`  -> mat2(vec2(c, s), vec2(-s, c)): its columns, in order
- `mat3(a, b, c)` of vectors -> its columns; `mat2(s)` -> s on the diagonal
- `m * v`, `v * m`, `a * b` -> forma_mat_vec, forma_vec_mat, forma_mat_mat; `m[0]` -> m.c0
- transpose, determinant and inverse, matrixCompMult, outerProduct -> forma_ helpers on
  the columns (GLSL ES 3.00 8.6); `m + n`, `m * s`, `m / s`, `-m` column by column
Any shape, square or not (matCxR: C columns of R rows): a non-square shape's helpers
carry it in their names (forma_mat_vec2x3), so no two overloads of one name differ only
in a vector's width, which Blink's expression templates would make ambiguous.
A column read or written at run time, `m[i]`, is chosen among the columns
(lowering/members.py).
`m += n`, `m *= s` and `v *= m` are `m = m + n`…; determinant and inverse of a mat4 go
through the 3D parts of its columns (Lengyel's form).
"""
from __future__ import annotations

from .... import ast as A
from ....types import Type, mat, vec
from ....passes.base import Rewriter, copy_expr, is_simple, refuse


def is_mat(t) -> bool:
    return t is not None and t.is_matrix


def shape(t: Type) -> str:
    """`3` for a mat3, `2x3` for a mat2x3: what a helper's key and name carry."""
    return str(t.cols) if t.cols == t.rows else f"{t.cols}x{t.rows}"


def suffix(t: Type) -> str:
    """A square matrix's helpers take the plain name; a non-square one's, its shape."""
    return "" if t.cols == t.rows else shape(t)


def helper(name, args, ty, pos=None):
    return A.Call(name, args, ty=ty, fn="helper", pos=pos)


class Matrices(Rewriter):
    def __init__(self, namer):
        super().__init__(namer)
        self.used: set[str] = set()

    def before(self, e):
        if isinstance(e, A.Assign) and e.op != "=" and (is_mat(e.target.ty) or is_mat(e.value.ty)):
            # m += n, m *= s, v *= m: m = m + n ... (v *= m is v * m, a row vector times it)
            e.target = self.indexed_once(e.target, lower=True)  # read and written: `a[t] = a[t] * s`
            if not is_simple(e.target if not isinstance(e.target, A.Member) else e.target.base):
                raise refuse(e, f"'{e.op}' with a matrix on an expression with side effects", "Blink")
            product = A.Binary(e.op[:-1], copy_expr(e.target), e.value, ty=e.target.ty, pos=e.pos)
            return A.Assign("=", e.target, product, ty=e.ty, pos=e.pos)
        return e

    def rewrite(self, e):
        if isinstance(e, A.Call) and e.fn == "ctor" and is_mat(e.ty):
            return self.construct(e)
        if isinstance(e, A.Call) and e.fn == "builtin" and (
                any(is_mat(a.ty) for a in e.args) or is_mat(e.ty)):
            return self.builtin(e)
        if isinstance(e, A.Binary) and (is_mat(e.left.ty) or is_mat(e.right.ty)):
            return self.product(e)
        if isinstance(e, A.Index) and is_mat(e.base.ty) and isinstance(e.index, A.Literal):
            return A.Member(e.base, f"c{int(e.index.text)}", ty=e.ty, pos=e.pos)
        return e

    def construct(self, e: A.Call) -> A.Expr:
        """Any of GLSL's matrix constructors (ES 3.00 5.4.2), as its columns."""
        c, r = e.ty.cols, e.ty.rows
        col = vec("float", r)
        args = e.args
        zero, one = (A.Literal("float", v, ty=Type("float"), const=True) for v in ("0.0", "1.0"))
        if len(args) == 1 and args[0].ty.is_scalar:  # s on the diagonal
            cols = [A.Call(col.name, [args[0] if i == j else zero for i in range(r)], ty=col,
                           fn="ctor", pos=e.pos) for j in range(c)]
        elif len(args) == 1 and is_mat(args[0].ty):  # another shape: its corner, identity beyond
            m = self.once(args[0])
            cols = [A.Call(col.name, [self.element(m, j, i) if j < m.ty.cols and i < m.ty.rows
                                      else (one if i == j else zero) for i in range(r)],
                           ty=col, fn="ctor", pos=e.pos) for j in range(c)]
        elif len(args) == c and all(a.ty == col for a in args):
            cols = args
        else:  # scalars and vectors, their components consumed column by column
            comps = []
            for a in args:
                if a.ty.is_scalar:
                    comps.append(a)
                else:
                    a = self.once(a)
                    comps += [A.Member(copy_expr(a), "xyzw"[k], ty=Type("float"), pos=a.pos)
                              for k in range(a.ty.size)]
            if len(comps) < c * r:
                raise refuse(e, f"this {e.ty} constructor (from {len(comps)} values)", "Blink")
            cols = [A.Call(col.name, comps[j * r:(j + 1) * r], ty=col, fn="ctor", pos=e.pos)
                    for j in range(c)]
        return A.Call(e.ty.name, cols, ty=e.ty, fn="ctor", pos=e.pos)  # its columns

    def element(self, m: A.Expr, col: int, row: int) -> A.Expr:
        """m[col][row] of a matrix: a component of one of its columns."""
        column = A.Member(copy_expr(m), f"c{col}", ty=vec("float", m.ty.rows), pos=m.pos)
        return A.Member(column, "xyzw"[row], ty=Type("float"), pos=m.pos)

    def builtin(self, e: A.Call) -> A.Expr:
        """transpose, determinant, inverse (2x2, 3x3), matrixCompMult, outerProduct."""
        m = e.args[0].ty if is_mat(e.args[0].ty) else e.ty  # outerProduct: its result's
        name = e.name
        if name not in BUILTINS:
            raise refuse(e, f"{name}() of a {m}", "Blink")
        self.used.add(f"forma_{name}{shape(m)}")
        return helper(f"forma_{name}{suffix(m)}", e.args, e.ty, e.pos)

    def product(self, e: A.Binary) -> A.Expr:
        l, r = e.left.ty, e.right.ty
        if e.op in ("==", "!=") and is_mat(l) and is_mat(r):
            return e  # compared column by column once matrices are columns (members.py)
        if e.op in ("+", "-", "/") or l.is_scalar or r.is_scalar:
            # m + n, m - s, m / n, m * s: component by component, so column by column,
            # written out where the columns are variables (members.py)
            return e
        if e.op != "*":
            raise refuse(e, f"'{e.op}' with a matrix", "Blink")
        if l.is_matrix and r.is_matrix:
            key = mm_key(l, r)
            self.used.add(key)
            return helper(mm_name(l, r), [e.left, e.right], e.ty, e.pos)
        m = l if l.is_matrix else r
        kind = "mv" if l.is_matrix else "vm"
        self.used.add(f"forma_mul:{kind}{shape(m)}")
        return helper(KIND[kind] + suffix(m), [e.left, e.right], e.ty, e.pos)


KIND = {"mv": "forma_mat_vec", "vm": "forma_vec_mat"}
XYZW = "xyzw"


def mm_key(a: Type, b: Type) -> str:
    return f"forma_mul:mm{shape(a)}_{shape(b)}"


def mm_name(a: Type, b: Type) -> str:
    same = a.cols == a.rows and b == a
    return "forma_mat_mat" + ("" if same else f"{shape(a)}_{shape(b)}")


def cols(stem: str, n: int, ty: str) -> str:
    """A matrix's columns as parameters: `float2 a0, float2 a1`."""
    return ", ".join(f"{ty} {stem}{i}" for i in range(n))


def names(stem: str, n: int) -> str:
    return ", ".join(f"{stem}{i}" for i in range(n))


def products(c: int, r: int) -> dict:
    """m * v and v * m for matCxR, on its columns, as Blink text."""
    fr, fc, x = f"float{r}", f"float{c}", suffix(mat(c, r))
    mv = (f"{fr} forma_mat_vec{x}({cols('m', c, fr)}, {fc} v){{ return "
          + " + ".join(f"m{i} * v.{XYZW[i]}" for i in range(c)) + "; }")
    vm = (f"{fc} forma_vec_mat{x}({fr} v, {cols('m', c, fr)}){{ return {fc}("
          + ", ".join(f"dot(v, m{i})" for i in range(c)) + "); }")
    key = shape(mat(c, r))
    return {f"forma_mul:mv{key}": (mv, ()), f"forma_mul:vm{key}": (vm, ())}


def matrix_products() -> dict:
    """a * b for every a (CxR) and b (KxC): each column of the result is a * b's."""
    out = {}
    for c in (2, 3, 4):
        for r in (2, 3, 4):
            for k in (2, 3, 4):
                a, b = mat(c, r), mat(k, c)
                fr, fc = f"float{r}", f"float{c}"
                text = (f"void {mm_name(a, b)}({cols('a', c, fr)}, {cols('b', k, fc)}, "
                        f"{cols('o', k, fr + '&')}){{ " + " ".join(
                            f"o{i} = forma_mat_vec{suffix(a)}({names('a', c)}, b{i});" for i in range(k))
                        + " }")
                out[mm_key(a, b)] = (text, (f"forma_mul:mv{shape(a)}",))
    return out


BUILTINS = {"transpose", "determinant", "inverse", "matrixCompMult", "outerProduct"}


def builtins(c: int, r: int) -> dict:
    """GLSL's matrix builtins on matCxR by columns (ES 3.00 8.6); a matrix result
    through out parameters."""
    fr, fc = f"float{r}", f"float{c}"
    key, x = shape(mat(c, r)), suffix(mat(c, r))
    m, a, b = cols("m", c, fr), cols("a", c, fr), cols("b", c, fr)
    o, ot = cols("o", c, fr + "&"), cols("o", r, fc + "&")  # a result of this shape, transposed

    def each(fmt: str) -> str:
        return " ".join(f"o{i} = {fmt.format(i=i)};" for i in range(c))
    out = {
        f"forma_transpose{key}": (f"void forma_transpose{x}({m}, {ot}){{ " + " ".join(
            f"o{j} = {fc}(" + ", ".join(f"m{i}.{XYZW[j]}" for i in range(c)) + ");"
            for j in range(r)) + " }", ()),
        f"forma_matrixCompMult{key}": (f"void forma_matrixCompMult{x}({a}, {b}, {o}){{ "
                                       + each("a{i} * b{i}") + " }", ()),
        f"forma_outerProduct{key}": (f"void forma_outerProduct{x}({fr} c, {fc} r, {o}){{ " + " ".join(
            f"o{i} = c * r.{XYZW[i]};" for i in range(c)) + " }", ()),
    }
    if (c, r) == (2, 2):
        out["forma_determinant2"] = ("float forma_determinant(float2 m0, float2 m1){ "
                                     "return m0.x * m1.y - m1.x * m0.y; }", ())
        out["forma_inverse2"] = (
            f"void forma_inverse({m}, {o}){{ float d = forma_determinant(m0, m1); "
            "o0 = float2(m1.y, -m0.y) / d; o1 = float2(-m1.x, m0.x) / d; }", ("forma_determinant2",))
    if (c, r) == (3, 3):
        out["forma_determinant3"] = ("float forma_determinant(float3 m0, float3 m1, float3 m2){ "
                                     "return dot(m0, cross(m1, m2)); }", ())
        out["forma_inverse3"] = (
            "/* the rows of the inverse are the columns' cross products over the determinant */\n"
            f"void forma_inverse({m}, {o}){{ float d = forma_determinant(m0, m1, m2); "
            "forma_transpose(cross(m1, m2) / d, cross(m2, m0) / d, cross(m0, m1) / d, o0, o1, o2); }",
            ("forma_determinant3", "forma_transpose3"))
    if (c, r) == (4, 4):
        out["forma_determinant4"] = (
            "/* a 4x4 through the 3D parts of its columns (Lengyel, Foundations of Game Engine\n"
            "   Development 1, 1.7): det = s.v + t.u */\n"
            f"float forma_determinant({m}){{ {LENGYEL_PARTS} return dot(s, v) + dot(t, u); }}", ())
        out["forma_inverse4"] = (
            f"void forma_inverse({m}, {o}){{ {LENGYEL_PARTS} "
            "float k = 1.0f / (dot(s, v) + dot(t, u)); s = s * k; t = t * k; u = u * k; v = v * k; "
            "float3 r0 = cross(b, v) + t * y; float3 r1 = cross(v, a) - t * x; "
            "float3 r2 = cross(d, u) + s * w; float3 r3 = cross(u, c) - s * z; "
            "forma_transpose(float4(r0.x, r0.y, r0.z, -dot(b, t)), float4(r1.x, r1.y, r1.z, dot(a, t)), "
            "float4(r2.x, r2.y, r2.z, -dot(d, s)), float4(r3.x, r3.y, r3.z, dot(c, s)), o0, o1, o2, o3); }",
            ("forma_transpose4",))
    return out


# the 3D parts a..d of a mat4's columns, their w components x..w, and s, t, u, v
LENGYEL_PARTS = ("float3 a = float3(m0.x, m0.y, m0.z); float3 b = float3(m1.x, m1.y, m1.z); "
                 "float3 c = float3(m2.x, m2.y, m2.z); float3 d = float3(m3.x, m3.y, m3.z); "
                 "float x = m0.w; float y = m1.w; float z = m2.w; float w = m3.w; "
                 "float3 s = cross(a, b); float3 t = cross(c, d); "
                 "float3 u = a * y - b * x; float3 v = c * w - d * z;")


HELPERS = {k: v for c in (2, 3, 4) for r in (2, 3, 4)
           for k, v in {**products(c, r), **builtins(c, r)}.items()}
HELPERS.update(matrix_products())
NOTE = """/* GLSL matrices are column-major and Blink has no 2x2, so a matrix travels as its
   columns, a variable each; m * v sums the columns weighted by v, v * m dots v
   with each column, and a matrix result comes back through out parameters. */"""


def run(decls: list, namer) -> set:
    m = Matrices(namer)
    m.run(decls)
    return m.used
