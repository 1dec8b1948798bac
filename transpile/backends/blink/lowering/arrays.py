"""Fixed-size arrays across a call, element by element (the part of members.py that is
about arrays): C++ passes no array by value and returns none, so an array parameter
is its elements and the body rebuilds the array, a returned one comes back through
out parameters, and a declaration or assignment from a call or another array takes
the elements one by one. A variable stays an array (its elements indexed at run time).
"""
from __future__ import annotations

from .... import ast as A
from ....types import INT, Type
from ....passes.base import copy_expr, is_simple, refuse


def is_array(t) -> bool:
    """A fixed-size array of scalars or vectors: an array as a variable, element by
    element across a call (C++ passes no array by value, and returns none)."""
    return t is not None and t.array is not None and t.element.fields is None and \
        not t.element.is_matrix


def lit_int(n: int) -> A.Literal:
    return A.Literal("int", str(n), ty=INT, const=True)


class ArrayParts:
    """Members' methods for arrays (a mixin: it uses Members' leaf, flatten, is_call,
    call_into, set_stmt, leaf_decl and the Rewriter's temporaries)."""

    def elements(self, key, base: str, t: Type, pos=None) -> list:
        """The variables standing for an array's elements across a call: base_0, ..."""
        out = []
        for k in range(t.array):
            name, sym = self.leaf(key, base, (str(k),), t.element)
            out.append(A.Ident(name, ty=t.element, sym=sym, pos=pos))
        return out

    def rebuild(self, fn: A.FunctionDef, p: A.Param, names: list):
        """An array parameter is its elements; the body reads and writes the array it
        was, declared first (`float w[3]; w[0] = w_0; ...`) and, for out and inout,
        written back before the function's end."""
        t = p.sym.type
        x = A.Declarator(p.name, array=lit_int(t.array), pos=p.pos)
        x.sym = p.sym
        head = [A.DeclStmt(A.VarDecl([], A.TypeSpec(t.name, pos=p.pos), [x], pos=p.pos), pos=p.pos)]
        array = A.Ident(p.name, ty=t, sym=p.sym, pos=p.pos)
        items = [A.Index(copy_expr(array), lit_int(k), ty=t.element) for k in range(t.array)]
        if "out" not in p.quals:
            head += [self.set_stmt(i, copy_expr(n), p.pos) for i, n in zip(items, names)]
        fn.body.stmts[:0] = head
        if "out" in p.quals or "inout" in p.quals:
            back = [self.set_stmt(copy_expr(n), copy_expr(i), p.pos) for n, i in zip(names, items)]
            body = fn.body.stmts
            at = len(body) - 1 if body and isinstance(body[-1], A.Return) else len(body)
            body[at:at] = back

    def declare_array(self, s: A.DeclStmt) -> list:
        """`float b[3] = a;` or `= f();`: the array, then its elements from the value."""
        out = []
        for x in s.decl.declarators:
            init, x.init = (self.expr(x.init) if x.init is not None else None), None
            t = x.sym.type
            if x.array is None and s.decl.type.array is None:
                x.array = lit_int(t.array)
            # not const, even where GLSL's is: its elements are set below, one by one
            decl = A.VarDecl([], A.TypeSpec(t.name, pos=x.pos), [x], pos=x.pos)
            out += self.pre + [A.DeclStmt(decl, pos=s.pos)]
            self.pre = []
            if init is None:
                continue
            targets = self.flatten(A.Ident(x.name, ty=t, sym=x.sym, pos=x.pos))
            if self.is_call(init):
                out.append(A.ExprStmt(self.call_into(init, targets), pos=s.pos))
                continue
            values = self.flatten(init)
            out += self.pre + [self.set_stmt(a, v, s.pos) for a, v in zip(targets, values)]
            self.pre = []
        return out

    def flatten_array(self, e: A.Expr) -> list:
        """An array value's elements: a variable's, a constructor's arguments, or those a
        call writes into fresh variables."""
        t = e.ty
        if isinstance(e, A.Call) and e.array_ctor is not None:
            return list(e.args)
        if self.is_call(e):
            outs = self.elements(("fresh", id(e)), self.namer.fresh(e.name), t, e.pos)
            if not self.can_hoist():
                raise refuse(e, f"a call returning {t} {self.where()}",
                             "Blink (it returns through out parameters, a statement of its own)")
            for n in outs:
                self.pre.append(A.DeclStmt(self.leaf_decl(A.VarDecl([], A.TypeSpec(n.ty.name), []), n, None)))
            self.pre.append(A.ExprStmt(self.call_into(e, outs), pos=e.pos))
            return [A.Ident(n.name, ty=n.ty, sym=n.sym, pos=e.pos) for n in outs]
        if isinstance(e, A.Ternary):
            c = e.cond if is_simple(e.cond) else self.temp(e.cond, "c")
            self.conditional += 1
            a, b = self.flatten(e.then), self.flatten(e.other)
            self.conditional -= 1
            return [A.Ternary(copy_expr(c), x, y, ty=x.ty, pos=e.pos) for x, y in zip(a, b)]
        if not is_simple(e):
            raise refuse(e, f"this {t} expression", "Blink (an array travels element by element)")
        return [A.Index(copy_expr(e), lit_int(k), ty=t.element, pos=e.pos) for k in range(t.array)]


def unconsumed_arrays(decls: list) -> None:
    """An array constructor left inside a function was not an argument, a value
    assigned or returned: C++ has no array value to stand for it."""
    for d in decls:
        if isinstance(d, A.FunctionDef) and d.body is not None:
            for n in d.body.walk():
                if isinstance(n, A.Call) and n.array_ctor is not None:
                    raise refuse(n, "an array built inside an expression", "Blink")
