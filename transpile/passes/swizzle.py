"""Expand multi-component swizzles and vector-building constructors into components,
as far as the target's table says it needs.

Blink vectors have .x .y .z .w and nothing else (multi-component swizzles fail with
"no member named 'xyz'"), and a constructor takes scalars or one splat; WGSL reads
swizzles but cannot write several components at once or point at one. So:
- read:   `v.xz`             -> `vec2(v.x, v.z)`
- build:  `vec3(v.xy, 1.0)`  -> `vec3(v.x, v.y, 1.0)`; `vec3(iv)` -> `vec3(float(iv.x), ...)`
- write:  `p.xz = e;`        -> `p.x = e.x; p.z = e.y;` (through a temporary unless e is simple;
                                 an index of p not a name or literal, through one first)
          `p.xy += s;`       -> `p.x += s; p.y += s;`
- out:    `f(p.xz)`          -> `vec2 t; f(t); p.x = t.x; p.z = t.y;` (inout: t starts as p.xz)
A temporary holds an operand that has side effects or would be evaluated twice. `.r`,
`.s` and friends become `.x` where reads are expanded. The result is still GLSL.
"""
from __future__ import annotations

from .. import ast as A
from ..typecheck import swizzle_indices
from ..types import Type
from .base import (Rewriter, arg_quals, copy_expr, decl_stmt, ident, is_simple, refuse,
                   root_symbol)

XYZW = "xyzw"


def is_swizzle(e) -> bool:
    return isinstance(e, A.Member) and e.base.ty is not None and e.base.ty.is_vector


def is_multi(e) -> bool:
    return is_swizzle(e) and len(e.name) > 1


def flat(e: A.Expr) -> A.Expr:
    """A swizzle of a swizzle written to (`v.zyx.xy = e`, `f(v.wzy.y)`) as the one swizzle
    of the vector it writes (`v.zy`): the components it names, picked in turn; a
    target cannot write through the inner swizzle, which it reads into a new value."""
    if not is_swizzle(e):
        return e
    base = e.base
    while isinstance(base, A.Paren):
        base = base.inner
    if not is_swizzle(base):
        return e
    inner = flat(base)
    picked = swizzle_indices(inner.name)
    name = "".join(XYZW[picked[i]] for i in swizzle_indices(e.name))
    return A.Member(inner.base, name, ty=e.ty, pos=e.pos)


def scalar_ctor(e: A.Expr) -> bool:
    """vec3(a, b, c) or vec3(s) of simple scalars: its components are its arguments."""
    return (isinstance(e, A.Call) and e.fn == "ctor" and e.ty.is_vector and
            all(a.ty.is_scalar and is_simple(a) for a in e.args) and len(e.args) in (1, e.ty.size))


def component(base: A.Expr, i: int) -> A.Expr:
    """base.x / .y / ...: `base` is simple, or a scalar that stands for every component."""
    if base.ty.is_scalar:
        return copy_expr(base)
    if scalar_ctor(base):
        return copy_expr(base.args[i if len(base.args) > 1 else 0])
    return A.Member(copy_expr(base), XYZW[i], ty=Type(base.ty.scalar), pos=base.pos)


def convert(e: A.Expr, scalar: str) -> A.Expr:
    """`e` as a `scalar`: an int literal for a float is written as the float literal a
    person writes (vec3(1, -1, 1) -> float3(1.0f, -1.0f, 1.0f), not float(1))."""
    if e.ty.scalar == scalar:
        return e
    if scalar == "float":
        lit = e.operand if isinstance(e, A.Unary) and e.op == "-" else e
        if isinstance(lit, A.Literal) and lit.kind == "int" and lit.text.isdigit() and \
                not (len(lit.text) > 1 and lit.text[0] == "0"):
            f = A.Literal("float", lit.text + ".0", ty=Type("float"), const=True, pos=lit.pos)
            return A.Unary("-", f, ty=f.ty, const=True, pos=e.pos) if lit is not e else f
    return A.Call(scalar, [e], ty=Type(scalar), fn="ctor", pos=e.pos)


class Swizzles(Rewriter):
    def __init__(self, namer, table):
        super().__init__(namer)
        self.target = table.NAME
        self.reads = not table.SWIZZLE_READS   # expand reads and constructors too
        self.refs = table.COMPONENT_REFS       # a component may bind an out parameter

    # ---- statement level: writes and out arguments ----------------------------------
    def visit(self, s):
        if isinstance(s, A.ExprStmt) and isinstance(s.expr, A.Assign):
            s.expr.target = flat(s.expr.target)
            if is_multi(s.expr.target):
                return self.write(s)
        return super().visit(s)

    def write(self, s: A.ExprStmt) -> list:
        a = s.expr
        target = a.target
        if not is_simple(target.base):
            # `l[i & 3].xy = e;`: each index not a name or a literal into a temporary first,
            # so every component's write finds one element; the target before the value,
            # as GLSL's implementations evaluate an assignment (Mesa's ast_to_hir: the
            # left operand's instructions first); the front end refuses an index the
            # value's side effects could change (transpile/unsequenced.py)
            target.base = self.indexed_once(target.base, lower=True)
        op, value = a.op, a.value
        if op == "*=" and value.ty is not None and value.ty.is_matrix:
            # v.yz *= m is v.yz = v.yz * m, the row vector times the matrix, not a
            # component-wise product: written whole before it is split
            op, value = "=", A.Binary("*", copy_expr(target), value, ty=target.ty, pos=a.pos)
        value = self.expr(value)
        # evaluated once, as GLSL does, however many components it is written to
        # (`col.xy *= f(x)` must not call f twice), and before any is written when it
        # reads the vector it writes (`v.xy = v.yx`)
        root = root_symbol(target)
        reads_target = root is not None and any(
            isinstance(n, A.Ident) and n.sym is root for n in value.walk())
        if reads_target or (not is_simple(value) and not scalar_ctor(value)):
            value = self.temp(value)
        out = []
        for i, c in enumerate(swizzle_indices(target.name)):
            lhs = A.Member(copy_expr(self.expr(target.base)), XYZW[c],
                           ty=Type(target.ty.scalar), pos=target.pos)
            out.append(A.ExprStmt(A.Assign(op, lhs, component(value, i), ty=lhs.ty, pos=a.pos),
                                  pos=s.pos))
        out[0].comments, out[0].blank, out[0].gap = s.comments, s.blank, s.gap
        out[-1].trailing = s.trailing
        return out

    def before(self, e):
        if isinstance(e, A.Assign):
            e.target = flat(e.target)
            if is_multi(e.target):
                raise refuse(e, f"an assignment to .{e.target.name} inside an expression",
                             self.target)
        if isinstance(e, (A.Unary, A.Postfix)) and e.op in ("++", "--"):
            e.operand = flat(e.operand)
        if isinstance(e, A.Call):  # a function's out argument, or a builtin's (modf)
            e.args = [flat(a) if q != "in" else a for a, q in zip(e.args, arg_quals(e))]
            e.args = [self.out_arg(a, q) if q != "in" and self.needs_temp(a) else a
                      for a, q in zip(e.args, arg_quals(e))]
        return e

    def needs_temp(self, arg) -> bool:
        return is_multi(arg) or (is_swizzle(arg) and not self.refs)

    def out_arg(self, arg: A.Member, qual: str) -> A.Ident:
        if not (self.can_hoist() and self.post_ok):
            raise refuse(arg, f"a swizzle .{arg.name} passed to an {qual} parameter here "
                         "(only in a statement of its own or a declaration)", self.target)
        if not is_simple(arg.base):
            raise refuse(arg, f"a swizzle .{arg.name} of an expression with side effects "
                         f"passed to an {qual} parameter", self.target)
        name = self.namer.fresh("t")
        init = (self.read(copy_expr(arg)) if self.reads else copy_expr(arg)) \
            if qual == "inout" else None
        self.pre.append(decl_stmt(name, arg.ty, init, arg.pos, self.namer))
        t = ident(name, arg.ty, arg.pos, self.namer)
        for i, c in enumerate(swizzle_indices(arg.name)):
            lhs = A.Member(copy_expr(arg.base), XYZW[c], ty=Type(arg.ty.scalar), pos=arg.pos)
            self.post.append(A.ExprStmt(A.Assign("=", lhs, component(t, i), ty=lhs.ty)))
        return t

    # ---- expression level: reads and constructors ------------------------------------
    def rewrite(self, e):
        if not self.reads:
            return e
        if is_swizzle(e):
            return self.read(e)
        if isinstance(e, A.Call) and e.fn == "ctor" and e.array_ctor is None and e.ty.basic:
            return self.construct(e)
        return e

    def components_of(self, e: A.Expr) -> A.Expr:
        """Something whose components can be taken: `e`, its constructor, or a temporary."""
        return e if scalar_ctor(e) else self.once(e)

    def read(self, e: A.Member) -> A.Expr:
        idx = swizzle_indices(e.name)
        if len(idx) == 1:
            e.name = XYZW[idx[0]]
            return e
        base = self.components_of(e.base)
        parts = [component(base, i) for i in idx]
        return A.Call(e.ty.name, parts, ty=e.ty, fn="ctor", pos=e.pos)

    def construct(self, e: A.Call) -> A.Expr:
        t = e.ty
        if t.is_matrix or any(a.ty.is_matrix for a in e.args):
            return e  # matrices are another pass's business
        if t.is_scalar:
            a = e.args[0]
            if a.ty.is_vector:  # float(v): the first component
                return convert(component(self.components_of(a), 0), t.scalar)
            return e
        if len(e.args) == 1 and e.args[0].ty.is_scalar:
            e.args = [convert(e.args[0], t.scalar)]  # a splat
            return e
        if all(a.ty.is_scalar and a.ty.scalar == t.scalar for a in e.args):
            return e
        parts = []
        for a in e.args:
            if a.ty.is_scalar:
                parts.append(convert(a, t.scalar))
            else:
                b = self.components_of(a)
                parts.extend(convert(component(b, i), t.scalar) for i in range(a.ty.size))
        e.args = parts[: t.size]
        return e


def run(decls: list, namer, table) -> list:
    """`table` says what the target keeps: SWIZZLE_READS (multi-component reads and
    vector arguments to constructors), COMPONENT_REFS (a component as an out argument)."""
    return Swizzles(namer, table).run(decls)
