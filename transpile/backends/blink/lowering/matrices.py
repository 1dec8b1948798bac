"""Carry GLSL's square matrices as columns, with the products written out.

GLSL matrices are column-major: `m * v` sums the columns weighted by v, `v * m` dots v
with each column, and the two differ. Blink's own float3x3/float4x4 are row-major
(Foundry, Matrices Specification Kernel) and it has no 2x2; rather than lean on how
its products read, a matN is carried as a struct of N column vectors (forma_matN,
declared in the kernel) and every product becomes a forma_mul helper whose body
states the column-major rule. So:
- `mat2(c, s, -s, c)`  -> forma_mat2_of(vec2(c, s), vec2(-s, c)) (columns, in order)
- `mat3(a, b, c)` of vectors -> its columns; `mat2(s)` -> s on the diagonal
- `m * v`, `v * m`, `a * b` -> forma_mul(...); `m[0]` -> m.c0
- transpose, determinant and inverse (2x2, 3x3), matrixCompMult, outerProduct and a
  matrix times a scalar -> forma_ helpers on the columns (GLSL ES 3.00 8.6)
Non-square matrices, determinant and inverse of a mat4, a dynamic column index and
compound `*=` on a matrix are refused by name and line.
"""
from __future__ import annotations

from .... import ast as A
from ....types import Type, vec
from ....passes.base import Rewriter, copy_expr, is_simple, refuse


def is_mat(t) -> bool:
    return t is not None and t.is_matrix


def square(t: Type, node) -> int:
    if t.rows != t.cols:
        raise refuse(node, f"a non-square matrix ({t})", "Blink")
    return t.cols


def helper(name, args, ty, pos=None):
    return A.Call(name, args, ty=ty, fn="helper", pos=pos)


class Matrices(Rewriter):
    def __init__(self, namer):
        super().__init__(namer)
        self.used: set[str] = set()

    def before(self, e):
        if isinstance(e, A.Assign) and e.op != "=" and is_mat(e.target.ty):
            raise refuse(e, f"'{e.op}' on a matrix", "Blink")
        if isinstance(e, A.Assign) and e.op == "*=" and is_mat(e.value.ty):
            # v *= m is v = v * m, a row vector times the matrix (ro.yz *= rot(a))
            if not is_simple(e.target if not isinstance(e.target, A.Member) else e.target.base):
                raise refuse(e, "'*=' by a matrix on an expression with side effects", "Blink")
            product = A.Binary("*", copy_expr(e.target), e.value, ty=e.target.ty, pos=e.pos)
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
        if isinstance(e, A.Index) and is_mat(e.base.ty):
            if not isinstance(e.index, A.Literal):
                raise refuse(e, "a matrix column chosen at run time", "Blink")
            return A.Member(e.base, f"c{int(e.index.text)}", ty=e.ty, pos=e.pos)
        return e

    def construct(self, e: A.Call) -> A.Expr:
        n = square(e.ty, e)
        self.used.add(f"forma_mat{n}")
        col = vec("float", n)
        args = e.args
        if len(args) == 1 and args[0].ty.is_scalar:  # s on the diagonal
            zero = A.Literal("float", "0.0", ty=Type("float"), const=True)
            cols = [A.Call(col.name, [args[0] if r == c else zero for r in range(n)], ty=col,
                           fn="ctor") for c in range(n)]
        elif len(args) == n and all(a.ty == col for a in args):
            cols = args
        elif len(args) == n * n and all(a.ty.is_scalar for a in args):
            cols = [A.Call(col.name, args[c * n:(c + 1) * n], ty=col, fn="ctor") for c in range(n)]
        else:
            raise refuse(e, f"this {e.ty} constructor (from {len(args)} values)", "Blink")
        return helper(f"forma_mat{n}_of", cols, e.ty, e.pos)

    def use(self, key: str):
        self.used.add(key)
        self.used.add(f"forma_mat{key[-1]}")

    def builtin(self, e: A.Call) -> A.Expr:
        """transpose, determinant, inverse (2x2, 3x3), matrixCompMult, outerProduct."""
        m = e.ty if is_mat(e.ty) else e.args[0].ty
        n = square(m, e)
        name = e.name
        if name not in BUILTINS or (name in ("inverse", "determinant") and n == 4):
            raise refuse(e, f"{name}() of a {m}", "Blink")
        self.use(f"forma_{name}{n}")
        return helper(f"forma_{name}", e.args, e.ty, e.pos)

    def product(self, e: A.Binary) -> A.Expr:
        if e.op in ("+", "-") and is_mat(e.left.ty) and is_mat(e.right.ty):
            n = square(e.left.ty, e)
            name = "forma_add" if e.op == "+" else "forma_sub"
            self.use(f"{name}{n}")
            return helper(name, [e.left, e.right], e.ty, e.pos)
        if e.op != "*":
            raise refuse(e, f"'{e.op}' with a matrix", "Blink")
        l, r = e.left.ty, e.right.ty
        if l.is_scalar or r.is_scalar:
            m, s = (e.right, e.left) if l.is_scalar else (e.left, e.right)
            n = square(m.ty, e)
            self.use(f"forma_scale{n}")
            return helper("forma_scale", [m, s], m.ty, e.pos)
        n = square(l if l.is_matrix else r, e)
        kind = "mm" if l.is_matrix and r.is_matrix else "mv" if l.is_matrix else "vm"
        self.used.add(f"forma_mul:{kind}{n}")
        self.used.add(f"forma_mat{n}")
        return helper("forma_mul", [e.left, e.right], e.ty, e.pos)


def helpers(n: int) -> dict:
    """The struct and the products for matN, as Blink text."""
    f = f"float{n}"
    cols = [f"c{i}" for i in range(n)]
    xyzw = "xyzw"
    struct = (f"struct forma_mat{n} {{ {f} {', '.join(cols)}; }};  // a mat{n}, by columns\n"
              f"forma_mat{n} forma_mat{n}_of({', '.join(f'{f} {c}' for c in cols)}){{ forma_mat{n} m; "
              + " ".join(f"m.{c} = {c};" for c in cols) + " return m; }")
    mv = (f"{f} forma_mul(forma_mat{n} m, {f} v){{ return "
          + " + ".join(f"m.c{i} * v.{xyzw[i]}" for i in range(n)) + "; }")
    vm = (f"{f} forma_mul({f} v, forma_mat{n} m){{ return {f}("
          + ", ".join(f"dot(v, m.c{i})" for i in range(n)) + "); }")
    mm = (f"forma_mat{n} forma_mul(forma_mat{n} a, forma_mat{n} b){{ return forma_mat{n}_of("
          + ", ".join(f"forma_mul(a, b.c{i})" for i in range(n)) + "); }")
    out = {f"forma_mat{n}": (struct, ()), f"forma_mul:mv{n}": (mv, (f"forma_mat{n}",)),
           f"forma_mul:vm{n}": (vm, (f"forma_mat{n}",)),
           f"forma_mul:mm{n}": (mm, (f"forma_mat{n}", f"forma_mul:mv{n}"))}
    out.update(builtins(n))
    return out


BUILTINS = {"transpose", "determinant", "inverse", "matrixCompMult", "outerProduct"}


def builtins(n: int) -> dict:
    """GLSL's matrix builtins on matN by columns (ES 3.00 8.6), and a matrix times a scalar."""
    f, M, xyzw = f"float{n}", f"forma_mat{n}", "xyzw"
    cols = range(n)
    of = f"{M}_of"
    out = {
        f"forma_transpose{n}": (f"{M} forma_transpose({M} m){{ return {of}(" + ", ".join(
            f"{f}(" + ", ".join(f"m.c{c}.{xyzw[r]}" for c in cols) + ")" for r in cols) + "); }", ()),
        f"forma_matrixCompMult{n}": (f"{M} forma_matrixCompMult({M} a, {M} b){{ return {of}(" + ", ".join(
            f"a.c{c} * b.c{c}" for c in cols) + "); }", ()),
        f"forma_outerProduct{n}": (f"{M} forma_outerProduct({f} c, {f} r){{ return {of}(" + ", ".join(
            f"c * r.{xyzw[i]}" for i in cols) + "); }", ()),
        f"forma_scale{n}": (f"{M} forma_scale({M} m, float s){{ return {of}(" + ", ".join(
            f"m.c{c} * s" for c in cols) + "); }", ()),
        f"forma_add{n}": (f"{M} forma_add({M} a, {M} b){{ return {of}(" + ", ".join(
            f"a.c{c} + b.c{c}" for c in cols) + "); }", ()),
        f"forma_sub{n}": (f"{M} forma_sub({M} a, {M} b){{ return {of}(" + ", ".join(
            f"a.c{c} - b.c{c}" for c in cols) + "); }", ()),
    }
    if n == 2:
        out["forma_determinant2"] = (f"float forma_determinant({M} m){{ return m.c0.x * m.c1.y - m.c1.x * m.c0.y; }}", ())
        out["forma_inverse2"] = (
            f"{M} forma_inverse({M} m){{ float d = forma_determinant(m); return {of}("
            "float2(m.c1.y, -m.c0.y) / d, float2(-m.c1.x, m.c0.x) / d); }", ("forma_determinant2",))
    if n == 3:
        out["forma_determinant3"] = (f"float forma_determinant({M} m){{ return dot(m.c0, cross(m.c1, m.c2)); }}", ())
        out["forma_inverse3"] = (
            "/* the rows of the inverse are the columns' cross products over the determinant */\n"
            f"{M} forma_inverse({M} m){{ float d = forma_determinant(m); return forma_transpose({of}("
            "cross(m.c1, m.c2) / d, cross(m.c2, m.c0) / d, cross(m.c0, m.c1) / d)); }",
            ("forma_determinant3", "forma_transpose3"))
    return {k: (v[0], v[1] + ((f"forma_mat{n}",) if f"forma_mat{n}" not in v[1] else ())) for k, v in out.items()}


HELPERS = {k: v for n in (2, 3, 4) for k, v in helpers(n).items()}
NOTE = """/* GLSL matrices are column-major and Blink has no 2x2, so a matN travels as its
   columns; m * v sums the columns weighted by v, v * m dots v with each column. */"""


def run(decls: list, namer) -> set:
    m = Matrices(namer)
    m.run(decls)
    return m.used
