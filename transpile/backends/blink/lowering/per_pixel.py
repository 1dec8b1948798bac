"""File-scope variables a function writes: one a pixel, declared in process(), passed down.

GLSL gives every invocation its own copy of a global, set from its initialiser before
main() runs. A Blink kernel's locals are set once, in init(), and a thread renders many
pixels with them, so a plate's `float gf = 0.4;` that plate() changes would carry one
pixel's value into the next (found by review: `gf += 0.1` grew along each row). So a
file-scope variable any function writes is declared in process() for each pixel, from
its initialiser, and passed by reference, under its own name, to every function that
reads or writes it and to their callers:

    float gf = 0.4;                 ->  process(): float gf = 0.4f; ... plate(uv, gf);
    void bump() { gf += 0.1; }      ->  void bump(float& gf) { gf += 0.1f; }
    vec3 plate(vec2 uv) { bump(); } ->  float3 plate(float2 uv, float& gf) { bump(gf); ...

A written file-scope array is declared in process() the same way and passed down as
its elements, each by reference (a reference to a whole array, `float (&a)[4]`, is no
documented Blink type; `float&` is): a function that needs it declares the array it
was from them on entry and writes them back before its end, as arrays.py rebuilds an
array parameter:

    float h[2] = float[2](..);      ->  process(): float h[2]; h[0] = ..; plate(uv, h[0], h[1]);
    void put(float v) { h[1] = v; } ->  void put(float v, float& h_0, float& h_1) {
                                            float h[2]; h[0] = h_0; h[1] = h_1;
                                            h[1] = v; h_0 = h[0]; h_1 = h[1]; }
"""
from __future__ import annotations

from .... import ast as A
from ....typecheck import FunctionInfo
from ....passes.base import (Rewriter, copy_expr, decl_stmt, ident, is_simple, refuse,
                             root_symbol, written)
from .arrays import lit_int


def written_by_functions(decls: list) -> set:
    """ids of the symbols the plate's function bodies write."""
    return set().union(*(written(d.body) for d in decls
                         if isinstance(d, A.FunctionDef) and d.body is not None))


def needs(decls: list, syms: dict) -> dict:
    """{id(FunctionInfo): [symbol ids]}: the threaded variables each function touches,
    itself or through the functions it calls, in declaration order."""
    fns = [d for d in decls if isinstance(d, A.FunctionDef) and d.body is not None]
    direct = {id(f.info): {id(n.sym) for n in f.body.walk()
                           if isinstance(n, A.Ident) and id(n.sym) in syms} for f in fns}
    calls = {id(f.info): {id(n.fn) for n in f.body.walk()
                          if isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo)} for f in fns}
    changed = True
    while changed:  # to a fixed point: GLSL has no recursion, so it ends
        changed = False
        for k in direct:
            more = set().union(*(direct.get(c, set()) for c in calls[k])) - direct[k]
            if more:
                direct[k] |= more
                changed = True
    order = list(syms)
    return {k: [s for s in order if s in v] for k, v in direct.items()}


# the names process() itself declares
PROCESS_NAMES = {"pos", "uv", "c", "dst"}


def rename_clashing(decls: list, syms: dict, namer) -> None:
    """A threaded variable becomes a parameter beside the function's own names and a
    local of process(): where one of those already has its name (a local `acc` that
    shadows the global, a parameter `acc`, a global `c`), it takes a fresh one."""
    taken = set(PROCESS_NAMES)
    for d in decls:
        if isinstance(d, A.FunctionDef):
            taken |= {n.name for n in d.walk() if isinstance(n, (A.Declarator, A.Param)) and n.name}
    new = {}
    for s, (x, _) in syms.items():
        if x.name in taken:
            new[s] = namer.fresh(x.name + "_")
            x.name = new[s]
    for d in decls:
        for n in d.walk():
            if isinstance(n, A.Ident) and id(n.sym) in new:
                n.name = new[id(n.sym)]


class Aliases(Rewriter):
    """GLSL copies an inout argument in and out; C++ binds a reference. Where the callee
    also receives the threaded variable that argument is (`f(acc)` when f reads acc),
    the two references would be one: the argument goes through a copy, written back
    after the statement, as GLSL's copy-out is."""
    target = "Blink"

    def __init__(self, namer, need: dict):
        super().__init__(namer)
        self.need = need   # callee -> threaded ids

    def rewrite(self, e):
        if isinstance(e, A.Call) and isinstance(e.fn, FunctionInfo) and self.need.get(id(e.fn)):
            own = len(e.args) - getattr(e, "threaded", 0)
            for k, (a, q) in enumerate(zip(e.args[:own], e.fn.param_quals)):
                if q != "in" and id(root_symbol(a)) in self.need[id(e.fn)]:
                    e.args[k] = self.copy(a, q)
        return e

    def copy(self, a: A.Expr, qual: str) -> A.Ident:
        if not (self.can_hoist() and self.post_ok):
            raise refuse(a, f"a file-scope variable passed to an {qual} parameter of a function "
                         "that reads it, inside a condition", "Blink")
        name = self.namer.fresh("copy")
        self.pre.append(decl_stmt(name, a.ty, copy_expr(a) if qual == "inout" else None,
                                  a.pos, self.namer))
        self.post.append(A.ExprStmt(A.Assign("=", copy_expr(a), ident(name, a.ty, a.pos, self.namer),
                                             ty=a.ty), pos=a.pos))
        return ident(name, a.ty, a.pos, self.namer)


def size(x: A.Declarator):
    """The length of a threaded array, or None for a scalar or vector."""
    return x.sym.type.array


def threaded_params(x: A.Declarator, d: A.VarDecl, names: dict) -> list:
    """The parameters standing for threaded variable x: itself, or an array's elements."""
    n = size(x)
    ty = x.sym.type
    if n is None:
        p = A.Param(["inout"], A.TypeSpec(d.type.name, pos=x.pos), x.name, pos=x.pos)
        p.sym = x.sym
        return [p]
    out = []
    for k, name in enumerate(names[id(x.sym)]):
        p = A.Param(["inout"], A.TypeSpec(ty.element.name, pos=x.pos), name, pos=x.pos)
        p.sym = names[(id(x.sym), k)]
        out.append(p)
    return out


def threaded_args(x: A.Declarator, pos) -> list:
    """What a call passes for threaded variable x: itself, or an array's elements."""
    var = A.Ident(x.name, ty=x.sym.type, sym=x.sym, pos=pos)
    if size(x) is None:
        return [var]
    return [A.Index(copy_expr(var), lit_int(k), ty=x.sym.type.element, pos=pos)
            for k in range(size(x))]


def element_names(syms: dict, kept: list, namer) -> dict:
    """Each threaded array's element parameters: `h_0`, ... (fresh where taken)."""
    taken = set(namer.taken)
    out = {}
    for s, (x, _) in syms.items():
        if size(x) is None:
            continue
        names = []
        for k in range(size(x)):
            name = f"{x.name}_{k}"
            name = namer.fresh(name + "_") if name in taken else name
            namer.taken.add(name)
            names.append(name)
            out[(s, k)] = namer.symbol(name, x.sym.type.element)
        out[s] = names
    return out


def rebuild(f: A.FunctionDef, x: A.Declarator, names: list, namer) -> None:
    """A threaded array inside a function: declared from its element parameters on
    entry, written back to them before the end (the value returned taken first, so a
    call in it writes the array before the write-back)."""
    t = x.sym.type
    decl = A.Declarator(x.name, array=lit_int(t.array), pos=x.pos)
    decl.sym = x.sym
    array = A.Ident(x.name, ty=t, sym=x.sym, pos=x.pos)
    items = [A.Index(copy_expr(array), lit_int(k), ty=t.element) for k in range(t.array)]

    def param(k):
        return ident(names[k], t.element, x.pos, namer)

    def set_(a, b):
        return A.ExprStmt(A.Assign("=", a, b, ty=a.ty, pos=x.pos), pos=x.pos)
    head = [A.DeclStmt(A.VarDecl([], A.TypeSpec(t.element.name, pos=x.pos), [decl], pos=x.pos))]
    head += [set_(i, param(k)) for k, i in enumerate(items)]
    body = f.body.stmts
    body[:0] = head
    back = [set_(param(k), copy_expr(i)) for k, i in enumerate(items)]
    last = body[-1] if body else None
    if isinstance(last, A.Return) and last.value is not None and not is_simple(last.value):
        value = decl_stmt(namer.fresh("result"), last.value.ty, last.value, last.pos, namer)
        last.value = ident(value.decl.declarators[0].name, value.decl.declarators[0].init.ty,
                           last.pos, namer)
        body[-1:-1] = [value]
    at = len(body) - 1 if isinstance(last, A.Return) else len(body)
    body[at:at] = back


def run(decls: list, namer) -> tuple[list, list]:
    """The declarations without the threaded variables, and those variables' VarDecls
    (one declarator each), for process() to declare a pixel at a time."""
    writes = written_by_functions(decls)
    threaded, syms, kept = [], {}, []
    for d in decls:
        if isinstance(d, A.VarDecl) and "uniform" not in d.quals and any(
                x.sym is not None and id(x.sym) in writes for x in d.declarators):
            for x in d.declarators:
                syms[id(x.sym)] = (x, d)
            threaded.append(d)
        else:
            kept.append(d)
    if not syms:
        return decls, []
    rename_clashing(kept, syms, namer)
    names = element_names(syms, kept, namer)
    need = needs(kept, syms)
    for f in (d for d in kept if isinstance(d, A.FunctionDef) and d.body is not None):
        extra = need.get(id(f.info), [])
        for n in f.body.walk():
            if isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo):
                more = [a for s in need.get(id(n.fn), []) for a in threaded_args(syms[s][0], n.pos)]
                n.args += more
                n.threaded = len(more)  # on the node, so a copy of it knows them too
        for s in extra:
            x, d = syms[s]
            for p in threaded_params(x, d, names):
                f.params.append(p)
                f.info.params.append(p.sym.type)
                f.info.param_quals.append("inout")
            if size(x) is not None:
                rebuild(f, x, names[s], namer)
    Aliases(namer, {k: set(v) for k, v in need.items()}).run(kept)
    return kept, threaded
