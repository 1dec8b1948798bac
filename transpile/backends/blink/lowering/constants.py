"""File-scope constants where C++ needs a constant expression.

A plate's file-scope constants live in the kernel's `local:` section, set in init()
(a default value cannot call maths, F 15.1), so in C++ they are members, not
constants: a case label `case K:` or an array size `float a[N];` naming one does not
compile (or, for the size, becomes a variable-length array). Where one stands there,
its literal value is written instead: the plate's `#define N 3` and `const int N = 3;`
alike.

A file-scope initialiser has no statement before it for a temporary, so a swizzle of a
constructor there (`vec3(0.5 / 2.0, 0.2, 1.0).xxx`) is folded into the constructor of
the components it picks (`vec3(0.5 / 2.0, 0.5 / 2.0, 0.5 / 2.0)`), where they call no
function of the plate's (so reading one twice changes nothing).
"""
from __future__ import annotations

import copy

from .... import ast as A
from ....typecheck import FunctionInfo, Symbol
from ....passes.base import Rewriter, copy_expr


XYZW = {c: i for names in ("xyzw", "rgba", "stpq") for i, c in enumerate(names)}


class Picks(Rewriter):
    def rewrite(self, e):
        base = e.base if isinstance(e, A.Member) else None
        if not (base is not None and isinstance(base, A.Call) and base.fn == "ctor"
                and base.ty is not None and base.ty.is_vector and len(e.name) > 1
                and len(base.args) == base.ty.size and all(a.ty.is_scalar for a in base.args)
                and not any(isinstance(n, (A.Assign, A.Postfix)) or (isinstance(n, A.Call) and
                            isinstance(n.fn, FunctionInfo)) for a in base.args for n in a.walk())):
            return e
        args = [copy_expr(base.args[XYZW[c]]) for c in e.name]
        return A.Call(e.ty.name, args, ty=e.ty, fn="ctor", pos=e.pos)


def picks(decls: list) -> list:
    """Every file-scope initialiser's swizzles of a constructor folded."""
    for d in decls:
        if isinstance(d, A.VarDecl):
            Picks().declaration(d)
    return decls


def run(decls: list) -> list:
    picks(decls)
    values = {}
    for d in decls:
        if isinstance(d, A.VarDecl) and "const" in d.quals:
            for x in d.declarators:
                if isinstance(x.init, A.Literal) and x.sym is not None:
                    values[id(x.sym)] = x.init
    if not values:
        return decls

    def fold(e):
        if isinstance(e, A.Ident) and isinstance(e.sym, Symbol) and id(e.sym) in values:
            lit = copy.copy(values[id(e.sym)])
            lit.pos = e.pos
            return lit
        if isinstance(e, A.Paren):
            e.inner = fold(e.inner)
        elif isinstance(e, A.Binary):
            e.left, e.right = fold(e.left), fold(e.right)
        elif isinstance(e, A.Unary):
            e.operand = fold(e.operand)
        return e

    for d in decls:
        for n in d.walk():
            if isinstance(n, A.Case) and n.value is not None:
                n.value = fold(n.value)
            elif isinstance(n, A.Declarator) and n.array is not None:
                n.array = fold(n.array)
            elif isinstance(n, A.TypeSpec) and n.array is not None:
                n.array = fold(n.array)
    return decls
