"""Arrays as C++ (and so Blink) can hold them.

Blink has fixed-size arrays (Foundry, Blink Language Features) but C++ has no array
constructor and no `.length()`. So:
- `float w[3] = float[3](a, b, c);` -> `float w[3];` then `w[0] = a; w[1] = b; w[2] = c;`
- `w.length()` -> the size, a constant
An array passed to or returned from a function, assigned whole or compared travels
element by element, as structs and matrices travel as their members, later
(lowering/members.py): C++ would pass a pointer.
"""
from __future__ import annotations

from .... import ast as A
from ....types import INT
from ....passes.base import Rewriter


class Aggregates(Rewriter):
    def run(self, decls: list) -> list:
        for d in decls:
            if isinstance(d, A.VarDecl):  # a file-scope array: init() assigns its elements
                for x in d.declarators:
                    if isinstance(x.init, A.Call) and x.init.array_ctor is not None:
                        x.init.args = [self.expr(a) for a in x.init.args]
                    elif x.init is not None:
                        x.init = self.expr(x.init)
            elif isinstance(d, A.FunctionDef) and d.body is not None:
                self.function(d)
        return decls

    def visit(self, s):
        if isinstance(s, A.DeclStmt) and any(isinstance(d.init, A.Call) and d.init.array_ctor
                                             for d in s.decl.declarators):
            return self.split(s)
        return super().visit(s)

    def split(self, s: A.DeclStmt) -> list:
        out = [s]
        for d in s.decl.declarators:
            init, d.init = d.init, None
            if isinstance(init, A.Call) and init.array_ctor:
                if d.array is None and s.decl.type.array is None:
                    d.array = A.Literal("int", str(len(init.args)), ty=INT, const=True)
                    s.decl.type.unsized_array = False
                array = d.sym.type if d.sym is not None else init.ty
                for i, a in enumerate(init.args):
                    target = A.Index(A.Ident(d.name, ty=array, sym=d.sym),
                                     A.Literal("int", str(i), ty=INT, const=True), ty=a.ty)
                    out.append(A.ExprStmt(A.Assign("=", target, self.expr(a), ty=a.ty), pos=s.pos))
            else:
                d.init = init
        if len(out) > 1:  # not const, even where GLSL's is: its elements are set one by one
            s.decl.quals = [q for q in s.decl.quals if q != "const"]
        out[-1].trailing, s.trailing = s.trailing, []
        return out

    def rewrite(self, e):
        if isinstance(e, A.Method) and e.name == "length":
            return A.Literal("int", str(e.base.ty.array), ty=INT, const=True, pos=e.pos)
        return e


def run(decls: list, namer) -> list:
    return Aggregates(namer).run(decls)
