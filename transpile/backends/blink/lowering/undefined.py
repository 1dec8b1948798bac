"""A local GLSL reads before anything is written to it (transpile/undefined.py) starts at
its type's zero in the kernel. GLSL leaves its value undefined, so zero is as right as
any; C++ would leave it what the stack held, another value run to run, where WGSL's
`var` is zero (W 6.3): the kernel is then deterministic and draws what the WGSL port
draws. A scalar or vector, or an array of them (its elements, members.py writes them);
other locals are left as written."""
from __future__ import annotations

from .... import ast as A
from ....types import Type
from ....undefined import Flow
from .arrays import lit_int
from .single_exit import zero


def run(decls: list) -> list:
    for fn in decls:
        if not (isinstance(fn, A.FunctionDef) and fn.body is not None):
            continue
        early = Flow(fn).read_early
        if not early:
            continue
        for n in fn.walk():
            if isinstance(n, A.DeclStmt):
                for d in n.decl.declarators:
                    if d.init is None and d.sym is not None and id(d.sym) in early:
                        d.init = zeros(d.sym.type)
    return decls


def zeros(t: Type) -> A.Expr | None:
    """The zero of a scalar or vector, or of an array of them (an array constructor)."""
    if t.array is None:
        return zero(t)
    z = zero(t.element)
    if z is None:
        return None
    spec = A.TypeSpec(t.element.name, array=lit_int(t.array))
    return A.Call(t.element.name, [z] * t.array, array_ctor=spec, ty=t, fn="ctor")
