"""A host's inputs replaced, on the checked tree, by the plate's own expressions.

An importer declares its host's uniforms (Shadertoy's iTime, ISF's TIME, …) so the
foreign shader type-checks, then gives a table: input name -> (the plate's expression,
why), and for some inputs the swizzles that read as plain names (iResolution.xy ->
u_res). An identifier is replaced only where the checker resolved it to that uniform,
so a local of the same name is left alone. Each declaration remembers why it changed,
for the comment the importer writes above it.
"""
from __future__ import annotations

from typing import Callable, Optional

from .. import ast as A
from ..passes.base import Rewriter
from .plate_text import expression


class Mapper(Rewriter):
    def __init__(self, table: dict, swizzles: dict, special: Optional[Callable] = None):
        super().__init__()
        self.table = table            # name -> (expression text, why)
        self.swizzles = swizzles      # name -> {swizzle: expression text}
        self.special = special        # node -> (name, text, why) or None, before the rest
        self.changed: dict = {}       # id(declaration) -> [why, ...]
        self.decl = None

    def input_of(self, e) -> Optional[str]:
        sym = getattr(e, "sym", None) if isinstance(e, A.Ident) else None
        if sym is not None and sym.name in self.table and sym.kind == "uniform":
            return sym.name
        return None

    def before(self, e):
        if self.special is not None:
            hit = self.special(e)
            if hit is not None:
                return self.replace(e, hit[1], hit[2])
        name = self.input_of(e.base) if isinstance(e, A.Member) else None
        if name in self.swizzles and e.name in self.swizzles[name]:
            return self.replace(e, self.swizzles[name][e.name], self.table[name][1])
        return e

    def rewrite(self, e):
        name = self.input_of(e)
        return self.replace(e, *self.table[name]) if name else e

    def replace(self, e, text: str, why: str):
        whys = self.changed.setdefault(id(self.decl), [])
        if why not in whys:
            whys.append(why)
        out = expression(text)
        out.pos = e.pos
        return out

    def map(self, decls: list) -> dict:
        for d in decls:
            self.decl = d
            self.run([d])
        return self.changed


LICENCE_WORDS = ("license", "licence", "public domain", "cc0", "creative commons", "unlicense")


def licence_hint(unit: A.Unit, file: str, place=None) -> str | None:
    """Where the shader's own comments name a licence, for the note when none was
    given: it is read, never taken as given (it may cover a borrowed snippet only).
    `place(line)`: where the tree's line is in the file given (a Shadertoy export's tab)."""
    comments = [c for d in unit.decls for n in d.walk() for c in getattr(n, "comments", [])]
    for c in comments + list(unit.end_comments):
        for i, line in enumerate(c.text.split("\n")):
            if any(w in line.lower() for w in LICENCE_WORDS):
                from ..encode import comment_text
                at = place(c.pos.line + i) if place else f"{file}:{c.pos.line + i}"
                return (f"its own comments name one at {at} "
                        f"({comment_text(line.strip()[:60])!r}): if it covers the shader, give it")
    return None


def used_inputs(decls: list, table: dict) -> set:
    """The host inputs the shader reads, as the checker resolved them."""
    return {n.sym.name for d in decls for n in d.walk()
            if isinstance(n, A.Ident) and getattr(n, "sym", None) is not None
            and n.sym.name in table and n.sym.kind == "uniform"}


def declares(d: A.Node, name: str) -> bool:
    return any(getattr(n, "name", None) == name and isinstance(n, (A.Declarator, A.FunctionDef, A.Param))
               for n in d.walk())


def annotate(decls: list, changed: dict, renamed: dict, prefix: str = "forma import: ") -> None:
    """A comment above each declaration the import changed, saying what and why."""
    from ..passes.base import note
    for d in decls:
        whys = list(changed.get(id(d), []))
        whys += [f"{old} is {new} here: the plate's kit has its own {old}"
                 for old, new in renamed.items() if declares(d, new)]
        if whys:
            d.comments = list(d.comments) + [note(prefix + "; ".join(whys))]


def refuse_own_uniforms(decls: list, file: str, code: str, host: str) -> None:
    """A uniform the shader declares itself: the host never sets it, and a plate's
    uniforms are the kit's and its params, each with metadata the host does not give."""
    from ..errors import FormaError
    for d in decls:
        if isinstance(d, A.VarDecl) and "uniform" in d.quals:
            x = d.declarators[0] if d.declarators else d
            raise FormaError(f"the shader declares its own uniform '{getattr(x, 'name', '?')}', "
                             f"which {host} never sets: not carried (make it a const)", file,
                             x.pos, code)


def refuse_varyings(decls: list, file: str, code: str, host: str) -> None:
    """A file-scope `in`: a value a vertex shader hands the pixel (ISF's companion .vs),
    which the page's vertex stage, and every port's host, has none of."""
    from ..errors import FormaError
    for d in decls:
        if isinstance(d, A.VarDecl) and {"in", "varying"} & set(d.quals):
            x = d.declarators[0] if d.declarators else d
            raise FormaError(f"'{getattr(x, 'name', '?')}' is a file-scope in, a value {host}'s "
                             "vertex shader hands on: not carried (a plate has no vertex shader "
                             "of its own)", file, x.pos, code)


def thread_pixel(unit: A.Unit, params: tuple, main: A.FunctionDef | None = None) -> set:
    """A function that reads the pixel (the names of `params`, (name, type) pairs), or
    calls one that does, takes it as parameters, and every call passes it on: a plate
    has no varyings, and a kernel's members are not written per pixel. `main` has them
    already (ISF's, given them by the entry); the names of the functions given any.
    Functions are told apart by their overload where the tree is checked (h(vec2) and
    h(float) are two), else by name."""
    from ..parser import parse
    from ..typecheck import FunctionInfo

    def of_def(f):
        return id(f.info) if getattr(f, "info", None) is not None else f.name

    def of_call(n):
        return id(n.fn) if isinstance(n.fn, FunctionInfo) else n.name
    fns = [d for d in unit.decls if isinstance(d, A.FunctionDef)]
    names = {n for n, _ in params}
    need: dict = {}
    for f in fns:
        if f is not main:
            need.setdefault(of_def(f), set()).update(
                n.name for n in f.walk() if isinstance(n, A.Ident) and n.name in names)
    calls: dict = {}
    for f in fns:
        calls.setdefault(of_def(f), set()).update(of_call(n) for n in f.walk() if isinstance(n, A.Call))
    changed = True
    while changed:  # what a function needs, it needs for every function it calls
        changed = False
        for f in need:
            more = set().union(*(need.get(g, set()) for g in calls[f])) - need[f]
            if more:
                need[f] |= more
                changed = True
    order = [n for n, _ in params]
    for f in fns:
        wanted = [n for n in order if n in need.get(of_def(f), set())]
        if f is not main and wanted:
            shape = parse("void f(" + ", ".join(f"{t} {n}" for n, t in params if n in wanted)
                          + ") {}").decls[0]
            f.params = list(f.params) + shape.params
        for n in f.walk():
            if isinstance(n, A.Call) and need.get(of_call(n)):
                n.args = list(n.args) + [A.Ident(x, pos=n.pos) for x in order
                                         if x in need[of_call(n)]]
    return {f.name for f in fns if need.get(of_def(f))}


RUN_FIRST = ("set first thing in {fn}(): GLSL ES 3.00 takes only a constant expression at "
             "file scope, and WebGL's compiler ran this one before main()")


def run_first(unit: A.Unit, fn: A.FunctionDef) -> None:
    """A file-scope variable whose initialiser is not a constant expression (`float s =
    sin(iTime);`, which WebGL's compilers take): declared without it, and assigned at the
    start of `fn`, in declaration order, as the host runs it before main()."""
    from ..errors import FormaError
    from ..passes.base import note
    first = []
    for d in unit.decls:
        if not isinstance(d, A.VarDecl) or {"const", "uniform"} & set(d.quals):
            continue
        for x in d.declarators:
            if x.init is None or getattr(x.init, "const", False) or x.sym is None:
                continue
            if unit.decls.index(d) > unit.decls.index(fn):
                raise FormaError(f"'{x.name}' is initialised at file scope by a value that is no "
                                 f"constant, after {fn.name}(): not carried (GLSL ES 3.00 takes "
                                 "only a constant there; declare it before, or give it its value "
                                 f"in {fn.name}())", pos=x.pos)
            target = A.Ident(x.name, ty=x.sym.type, sym=x.sym, pos=x.pos)
            first.append(A.ExprStmt(A.Assign("=", target, x.init, ty=x.sym.type, pos=x.pos),
                                    pos=x.pos))
            x.init = None
            d.comments = list(d.comments) + [note("forma import: " + RUN_FIRST.format(fn=fn.name))]
    if first:
        unshadow(fn, first)
        first[0].comments = [note("forma import: the file-scope initialisers, as the host runs "
                                  "them before main()")]
        fn.body.stmts[:0] = first


def unshadow(fn: A.FunctionDef, moved: list) -> None:
    """A parameter of `fn` named as a global the moved statements read or write (`U`
    beside `void mainImage(out vec4 O, in vec2 U)`) would capture them there: it takes
    another name, at its declaration and every use."""
    named = {n.name for s in moved for n in s.walk() if isinstance(n, A.Ident)}
    taken = {n.name for n in fn.walk() if isinstance(n, (A.Ident, A.Declarator, A.Param))
             and getattr(n, "name", None)} | named
    for p in fn.params:
        if p.name in named and p.sym is not None:
            new = p.name + "_"
            while new in taken:
                new += "_"
            taken.add(new)
            for n in fn.walk():
                if isinstance(n, A.Ident) and n.sym is p.sym:
                    n.name = new
            p.name = new
