"""Structs and matrices as their members: a kernel declares no struct.

No public BlinkScript kernel declares a `struct`, and Foundry's type list names
scalars, vectors, matrices and fixed-size arrays only (issue 15, targets.md). So every
value of a struct or matrix type is carried as its leaves, each its own variable:

    SdfHit h = sdf_scene(p);       ->  float h_d; int h_id; sdf_scene(p, h_d, h_id);
    SdfHit sdf_union(SdfHit a, SdfHit b)
                                   ->  void sdf_union(float a_d, int a_id, float b_d,
                                                      int b_id, float& out_d, int& out_id)
    h.d                            ->  h_d
    SdfHit(d, 1)                   ->  its arguments, one per leaf
    mat2 m  (columns c0, c1)       ->  float2 m_c0, m_c1
    SdfHit hits[4]                 ->  float hits_d[4]; int hits_id[4];

A function returning one writes its leaves through out parameters (references, as the
published port's `float& trap`); a call to it becomes a statement before the one that
used it, into fresh leaves (or straight into a declared variable's). Runs after single
exit, so a function's only return is its last statement. What cannot become leaves —
such a call inside `?:` or `&&`/`||` (it must run only when GLSL would run it), a struct
holding an array of structs or matrices — is refused by name and line; an array member
of scalars or vectors is a leaf per element (`s.w[i]` the one i names, as a matrix's
column). (A loop condition that needs such a
call is tested inside the loop's body, passes/base.py.) `a == b` of whole structs or
matrices is every leaf's, component by component, as GLSL defines it. Fixed-size
arrays cross calls element by element the same way (arrays.py, a part of this pass).
"""
from __future__ import annotations

from .... import ast as A
from ....types import BOOL, Type, VOID, vec
from ....typecheck import FunctionInfo
from ....passes.base import Rewriter, all_of, copy_expr, is_simple, refuse, root_symbol
from .arrays import ArrayParts, is_array, lit_int, unconsumed_arrays
from .order import has_effects


def is_aggregate(t) -> bool:
    return t is not None and t.array is None and (t.is_struct or t.is_matrix)


def is_aggregate_array(t) -> bool:
    return t is not None and t.array is not None and is_aggregate(t.element)


def splits(t) -> bool:
    """What a call passes or returns as its parts."""
    return is_aggregate(t) or is_array(t)


def leaves(t: Type) -> list:
    """[(path, Type)] of an aggregate type, in declaration order (columns of a matrix)."""
    if t.is_matrix:
        return [((f"c{i}",), vec("float", t.rows)) for i in range(t.cols)]
    out = []
    for name, ft in t.fields:
        if is_array(ft):  # an array member: a leaf per element (w[3] -> w_0, w_1, w_2)
            out += [((name, str(k)), ft.element) for k in range(ft.array)]
        elif ft.array is not None:
            raise TypeError(name)  # refused where it is declared (Members.check_struct)
        elif is_aggregate(ft):
            out += [((name,) + p, lt) for p, lt in leaves(ft)]
        else:
            out.append(((name,), ft))
    return out


def is_member_array(e) -> bool:
    """`s.w` of a struct's array member (a leaf per element)."""
    return isinstance(e, A.Member) and is_aggregate(e.base.ty) and is_array(e.ty)


def field_index(t: Type, name: str) -> range:
    """Which of t's leaves field `name` covers."""
    paths = [p for p, _ in leaves(t)]
    idx = [i for i, p in enumerate(paths) if p[0] == name]
    return range(idx[0], idx[-1] + 1)


class Members(ArrayParts, Rewriter):
    target = "Blink"

    def __init__(self, namer):
        super().__init__(namer)
        self.leaf_syms: dict = {}   # (variable key, path) -> (name, Symbol)
        self.outs: list = []        # the current function's out leaves
        self.locals_: set = set()   # the current function's own variables (own_local)
        self.globals: set = set()   # file-scope names: no leaf may shadow one
        self.scope: set = namer.taken  # names a new leaf must not take

    # ---- names -----------------------------------------------------------------------
    def leaf(self, key, base: str, path: tuple, ty: Type):
        """The one variable standing for leaf `path` of variable `key`."""
        k = (key, path)
        if k not in self.leaf_syms:
            name = "_".join((base,) + path)
            if name in self.scope:
                name = self.namer.fresh(name + "_")
            self.scope.add(name)
            self.namer.taken.add(name)
            self.leaf_syms[k] = (name, self.namer.symbol(name, ty))
        return self.leaf_syms[k]

    def leaf_idents(self, key, base: str, t: Type, pos=None) -> list:
        elem = t.element if t.array is not None else t
        out = []
        for path, lt in leaves(elem):
            lt = Type(lt.name, t.array) if t.array is not None else lt
            name, sym = self.leaf(key, base, path, lt)
            out.append(A.Ident(name, ty=lt, sym=sym, pos=pos))
        return out

    def fresh_leaves(self, stem: str, t: Type, pos=None) -> list:
        base = self.namer.fresh(stem)
        return self.leaf_idents(("fresh", base), base, t, pos)

    # ---- declarations ----------------------------------------------------------------
    def run(self, decls: list) -> list:
        for d in decls:
            if isinstance(d, A.FunctionDef):
                self.globals.add(d.name)
            elif isinstance(d, A.VarDecl):
                self.globals |= {x.name for x in d.declarators}
        out = []
        for d in decls:
            self.scope = self.namer.taken  # a file-scope leaf must clash with nothing
            if isinstance(d, A.VarDecl) and d.type.struct is not None and not d.declarators:
                self.check_struct(d)
                continue  # the struct itself: its fields live on as leaves
            if isinstance(d, A.VarDecl) and self.aggregate_decl(d):
                out += self.file_scope(d)
                continue
            self.declaration(d)
            out.append(d)
        return out

    def check_struct(self, d: A.VarDecl):
        for f in d.type.struct.fields:
            plain = f.type.name.rstrip("234") in ("float", "int", "uint", "bool", "vec", "ivec",
                                                  "uvec", "bvec")
            for x in f.names:
                if (x.array is not None or f.type.array is not None) and not plain:
                    raise refuse(x, f"a struct holding an array of structs or matrices "
                                 f"({d.type.struct.name}.{x.name})",
                                 "Blink (a kernel declares no struct, so a struct travels as "
                                 "its members)")

    def aggregate_decl(self, d: A.VarDecl) -> bool:
        return any(x.sym is not None and (is_aggregate(x.sym.type) or
                                          is_aggregate_array(x.sym.type)) for x in d.declarators)

    def file_scope(self, d: A.VarDecl) -> list:
        """A file-scope struct or matrix constant: a constant per leaf."""
        self.hoistable = False
        out = []
        for x in d.declarators:
            t = x.sym.type
            names = self.leaf_idents(id(x.sym), x.name, t, x.pos)
            if x.init is None:
                values = [None] * len(names)
            elif isinstance(x.init, A.Call) and x.init.array_ctor is not None:
                per = [self.flatten(self.expr(a)) for a in x.init.args]
                values = [A.Call(n.ty.name, [p[i] for p in per], ty=n.ty, fn="ctor",
                                 array_ctor=A.TypeSpec(n.ty.name, unsized_array=True))
                          for i, n in enumerate(names)]
            else:
                values = self.flatten(self.expr(x.init))
            for n, v in zip(names, values):
                out.append(self.leaf_decl(d, n, v, global_=True))
                self.globals.add(n.name)
        self.hoistable = True
        out[0].comments, out[0].blank, out[-1].trailing = d.comments, d.blank, d.trailing
        return out

    def leaf_decl(self, d: A.VarDecl, n: A.Ident, value, global_=False):
        t = n.ty
        x = A.Declarator(n.name, init=value, pos=n.pos)
        x.sym = n.sym
        if t.array is not None:
            x.array = lit_int(t.array)
        v = A.VarDecl(list(d.quals) if global_ else [q for q in d.quals if q == "const"],
                      A.TypeSpec(t.name, pos=n.pos), [x], pos=n.pos)
        return v

    def function(self, fn: A.FunctionDef):
        # a local's leaf may reuse a name another function's leaf took
        self.scope = self.globals | {n.name for n in fn.walk()
                                     if isinstance(n, (A.Declarator, A.Param)) and n.name}
        self.locals_ = set()  # ids of the symbols of the variables declared in the body
        params, arrays = [], []
        for p in fn.params:
            t = p.sym.type if p.sym is not None else None
            if is_aggregate_array(t):
                raise refuse(p, "an array of structs or matrices as a parameter", "Blink")
            if is_array(t):  # its elements; the body rebuilds the array (rebuild)
                names = self.elements(id(p.sym), p.name, t, p.pos)
                arrays.append((p, names))
                leaves_ = names
            elif is_aggregate(t):
                leaves_ = self.leaf_idents(id(p.sym), p.name, t, p.pos)
            else:
                params.append(p)
                continue
            for n in leaves_:
                q = A.Param(list(p.quals), A.TypeSpec(n.ty.name, pos=p.pos), n.name, pos=p.pos)
                q.sym = n.sym
                params.append(q)
        self.outs = []
        ret = fn.info.ret
        if is_array(ret):
            self.outs = self.elements(("out", id(fn.info)), "out", ret, fn.pos)
        elif is_aggregate(ret):
            self.outs = self.leaf_idents(("out", id(fn.info)), "out", ret, fn.pos)
        if self.outs:
            for n in self.outs:
                q = A.Param(["out"], A.TypeSpec(n.ty.name, pos=fn.pos), n.name, pos=fn.pos)
                q.sym = n.sym
                params.append(q)
            fn.ret = A.TypeSpec("void", pos=fn.ret.pos)
        fn.params = params
        fn.info.params = [p.sym.type if p.sym is not None else None for p in params]
        fn.info.param_quals = [next((q for q in p.quals if q in ("out", "inout")), "in")
                               for p in params]
        fn.info.ret = VOID if splits(ret) else ret
        super().function(fn)
        for p, names in arrays:
            self.rebuild(fn, p, names)

    # ---- statements ------------------------------------------------------------------
    def visit(self, s: A.Stmt) -> list:
        if isinstance(s, A.DeclStmt):
            self.locals_ |= {id(x.sym) for x in s.decl.declarators if x.sym is not None}
        if isinstance(s, A.For) and s.step is not None and splits(s.step.ty):
            raise refuse(s.step, f"a whole {s.step.ty} assigned in a for loop's step (write it "
                         "at the end of the body)", "Blink")
        if isinstance(s, A.ExprStmt) and isinstance(s.expr, A.Assign) and isinstance(
                s.expr.target, A.Index) and (is_aggregate(s.expr.target.base.ty) or (
                    is_member_array(s.expr.target.base) and
                    not isinstance(s.expr.target.index, A.Literal))):
            return self.keep_layout(s, [self.write_column(s.expr)])
        if isinstance(s, A.DeclStmt) and self.aggregate_decl(s.decl):
            return self.keep_layout(s, self.declare(s))
        if isinstance(s, A.DeclStmt) and any(x.init is not None and is_array(x.sym.type)
                                             for x in s.decl.declarators if x.sym is not None):
            return self.keep_layout(s, self.declare_array(s))
        if isinstance(s, A.ExprStmt) and isinstance(s.expr, A.Assign) and splits(s.expr.target.ty):
            return self.keep_layout(s, self.assign(s))
        if isinstance(s, A.ExprStmt) and splits(s.expr.ty):
            self.flatten(self.expr(s.expr))  # a call for its effects: its result unread
            return self.keep_layout(s, [])
        if isinstance(s, A.Return) and s.value is not None and splits(s.value.ty):
            values = self.flatten(self.expr(s.value))
            return self.keep_layout(s, [self.set_stmt(o, v, s.pos) for o, v in zip(self.outs, values)])
        return super().visit(s)

    def keep_layout(self, s: A.Stmt, out: list) -> list:
        """The statement's comments before what it became, its trailing one after."""
        stmts = self.pre + out
        self.pre = []
        if not stmts:
            stmts = [A.Empty(pos=s.pos)] if (s.comments or s.trailing) else []
        if stmts:
            stmts[0].comments, stmts[0].blank = s.comments + stmts[0].comments, s.blank
            stmts[-1].trailing = stmts[-1].trailing + s.trailing
        return stmts

    def declare(self, s: A.DeclStmt) -> list:
        out = []
        for x in s.decl.declarators:
            t = x.sym.type
            names = self.leaf_idents(id(x.sym), x.name, t, x.pos)
            self.locals_ |= {id(n.sym) for n in names}
            init = self.expr(x.init) if x.init is not None else None
            if init is not None and t.array is not None:
                raise refuse(x, "an array of structs or matrices built in its declaration", "Blink")
            if self.is_call(init):  # straight into the declared leaves
                out += self.pre + [A.DeclStmt(self.leaf_decl(s.decl, n, None)) for n in names]
                self.pre = []
                out.append(A.ExprStmt(self.call_into(init, names), pos=s.pos))
                continue
            values = self.flatten(init) if init is not None else [None] * len(names)
            out += self.pre + [A.DeclStmt(self.leaf_decl(s.decl, n, v)) for n, v in zip(names, values)]
            self.pre = []
        return out

    def assign(self, s: A.ExprStmt) -> list:
        e = s.expr
        if e.op != "=":
            raise refuse(e, f"'{e.op}' on a whole {e.target.ty}", "Blink")
        value = self.expr(e.value)
        targets = self.flatten(self.expr(e.target))
        if self.is_call(value) and not self.writes_through(value) and all(
                self.own_local(t) for t in targets):
            return [A.ExprStmt(self.call_into(value, targets), pos=s.pos)]
        values = self.flatten(value)
        # `p = P(p.y, p.x)`: a value that reads a leaf written before it is taken first
        for j, v in enumerate(values):
            written = {id(root_symbol(t)) for t in targets[:j]}
            if any(isinstance(n, A.Ident) and id(n.sym) in written for n in v.walk()):
                values[j] = self.temp(v, "v")
        return [self.set_stmt(t, v, s.pos) for t, v in zip(targets, values)]

    def own_local(self, target: A.Expr) -> bool:
        """A variable the current function declared: no callee can read it, so a call
        may write its result straight into it (a global or a reference it may read)."""
        sym = root_symbol(target)
        return sym is not None and id(sym) in self.locals_

    def set_stmt(self, target: A.Expr, value: A.Expr, pos) -> A.ExprStmt:
        return A.ExprStmt(A.Assign("=", target, value, ty=target.ty, pos=pos), pos=pos)

    # ---- expressions -----------------------------------------------------------------
    def is_call(self, e) -> bool:
        return isinstance(e, A.Call) and e.fn != "ctor" and e.array_ctor is None

    def writes_through(self, call: A.Call) -> bool:
        """Whether the call writes through an out/inout argument of its own (then a
        target it also reads must not be written until it returns)."""
        return isinstance(call.fn, FunctionInfo) and any(
            q != "in" for _, q in zip(call.args, call.fn.param_quals))

    def call_into(self, call: A.Call, outs: list) -> A.Call:
        """A call to a function returning an aggregate, writing into `outs`."""
        return A.Call(call.name, call.args + outs, ty=VOID, fn=call.fn, pos=call.pos)

    def rewrite(self, e):
        if isinstance(e, A.Index) and is_aggregate(e.base.ty) and e.base.ty.is_matrix:
            return self.column(e)
        if isinstance(e, A.Index) and is_array(e.base.ty) and self.is_call(e.base):
            return self.column(e)  # f(x)[i]: the element of what the call wrote
        if isinstance(e, A.Index) and is_member_array(e.base):
            return self.column(e)  # s.w[i]: the element's leaf, or the one i names at run time
        if isinstance(e, A.Member) and is_aggregate(e.base.ty) and not splits(e.ty):
            r = field_index(e.base.ty, e.name)
            return self.pick(self.flatten(e.base), r)[0]
        if isinstance(e, A.Call) and e.fn != "ctor" and e.array_ctor is None and any(
                splits(a.ty) for a in e.args):
            args = []
            for a in e.args:
                args += self.flatten(a) if splits(a.ty) else [a]
            e.args = args
        if isinstance(e, A.Binary) and e.op in ("==", "!=") and splits(e.left.ty):
            return self.equal(e)
        return e

    def write_column(self, e: A.Assign) -> A.Stmt:
        """`m[i] = v` (or `+=` …) with i known at run time: the column it names,
        `if (i == 0) m_c0 = v; else if ...`, v and i evaluated once."""
        value = self.expr(e.value)
        value = value if is_simple(value) else self.temp(value, "v")
        cols = self.flatten(self.expr(e.target.base))
        i = self.expr(e.target.index)
        i = i if is_simple(i) else self.temp(i, "i")
        out = A.ExprStmt(A.Assign(e.op, cols[-1], value, ty=e.ty, pos=e.pos), pos=e.pos)
        for k in range(len(cols) - 2, -1, -1):
            test = A.Binary("==", copy_expr(i), lit_int(k), ty=BOOL)
            then = A.ExprStmt(A.Assign(e.op, cols[k], copy_expr(value), ty=e.ty, pos=e.pos), pos=e.pos)
            out = A.If(test, then, out, same_line=True, pos=e.pos)
        return out

    def column(self, e: A.Index) -> A.Expr:
        """`m[i]` read at run time: the column it names, `i == 0 ? m_c0 : ...` (each
        column a variable; GLSL leaves an index out of range undefined). Likewise an
        element of the array a call returns."""
        cols = self.flatten(e.base)
        if isinstance(e.index, A.Literal):
            k = int(e.index.text.rstrip("uU"), 0)
            return self.pick(cols, range(k, k + 1))[0]
        cols = self.pick(cols, range(len(cols)), every=True)
        i = e.index if is_simple(e.index) else self.temp(e.index, "i")
        out = cols[-1]
        for k in range(len(cols) - 2, -1, -1):
            test = A.Binary("==", copy_expr(i), lit_int(k), ty=BOOL)
            out = A.Ternary(test, cols[k], out, ty=e.ty, pos=e.pos)
        return A.Paren(out, ty=e.ty, pos=e.pos)

    def pick(self, parts: list, keep: range, every: bool = False) -> list:
        """The leaves in `keep` of an aggregate's leaves. GLSL evaluates every argument of
        `S(x, f(), y).a` or `mat2(a, f())[0]`, in order: where a leaf left out (or, with
        `every`, any leaf: one of them is chosen at run time) has a side effect, each
        leaf is evaluated into a temporary first, in order, and the kept ones read."""
        dropped = parts if every else [p for i, p in enumerate(parts) if i not in keep]
        if any(has_effects(p) for p in dropped):
            parts = [p if isinstance(p, A.Literal) else self.temp(p, "part") for p in parts]
        return parts[keep.start:keep.stop]

    def equal(self, e: A.Binary) -> A.Expr:
        """Whole structs or matrices equal when every component of every leaf is."""
        parts = []
        for a, b in zip(self.flatten(e.left), self.flatten(e.right)):
            if a.ty.is_vector:
                ca, cb = self.components(a), self.components(b)
                parts += [A.Binary("==", x, y, ty=BOOL) for x, y in zip(ca, cb)]
            else:
                parts.append(A.Binary("==", a, b, ty=BOOL))
        return all_of(parts, e.op == "!=", e.pos)

    def components(self, v: A.Expr) -> list:
        """A vector's components, each read once: a constructor's own arguments, or
        members of it evaluated once."""
        if isinstance(v, A.Call) and v.fn == "ctor" and len(v.args) == v.ty.size:
            return v.args
        v = self.once(v)
        return [A.Member(copy_expr(v), c, ty=Type(v.ty.scalar)) for c in "xyzw"[:v.ty.size]]

    def where(self) -> str:
        """Where no statement can go before the expression being lowered."""
        return "inside ?: or && / ||" if self.conditional else \
            "inside a do-while condition or a for loop's step"

    def flatten(self, e: A.Expr) -> list:
        """The leaves of an aggregate-valued expression whose inner parts are lowered."""
        if isinstance(e, A.Paren):
            return self.flatten(e.inner)
        if is_member_array(e):  # an array member: its element leaves
            return self.pick(self.flatten(e.base), field_index(e.base.ty, e.name))
        if is_array(e.ty):
            return self.flatten_array(e)
        if isinstance(e, A.Ident):
            return self.leaf_idents(id(e.sym) if e.sym is not None else e.name, e.name, e.ty, e.pos)
        if isinstance(e, A.Member):
            r = field_index(e.base.ty, e.name)
            return self.pick(self.flatten(e.base), r)
        if isinstance(e, A.Index) and is_aggregate_array(e.base.ty):
            # once, before any leaf is written: `qs[qs[0].k] = Q(...)` reads what it writes
            i = e.index if isinstance(e.index, (A.Literal, A.Ident)) else self.temp(e.index, "i")
            return [A.Index(b, i, ty=b.ty.element, pos=e.pos) for b in self.flatten(e.base)]
        if isinstance(e, A.Call) and e.fn == "ctor":
            if len(e.args) == 1 and is_aggregate(e.args[0].ty):  # mat3(m) of a mat3, S(s)
                return self.flatten(e.args[0])
            out = []
            for a in e.args:
                out += self.flatten(a) if splits(a.ty) else [a]
            if len(out) != len(leaves(e.ty)):
                raise refuse(e, f"this {e.ty} constructor", "Blink")
            return out
        if self.is_call(e):
            outs = self.fresh_leaves(e.name if e.fn != "helper" else "m", e.ty, e.pos)
            if not self.can_hoist():
                raise refuse(e, f"a call returning {e.ty} {self.where()}",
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
            return [A.Ternary(c, x, y, ty=x.ty, pos=e.pos) for x, y in zip(a, b)]
        if isinstance(e, A.Binary) and e.op in ("+", "-", "*", "/") and e.ty.is_matrix:
            return self.componentwise(e)  # m + s, m / s, s - m, m / n (matrices.py)
        if isinstance(e, A.Unary) and e.op in ("-", "+") and e.ty.is_matrix:
            return [A.Unary(e.op, x, ty=x.ty, pos=e.pos) for x in self.flatten(e.operand)]
        raise refuse(e, f"this {e.ty} expression", "Blink (structs and matrices travel as members)")

    def componentwise(self, e: A.Binary) -> list:
        """A matrix with a scalar, or two matrices component by component: each column's."""
        n = e.ty.cols

        def side(x):
            if is_aggregate(x.ty):
                return self.flatten(x)
            x = x if is_simple(x) else self.temp(x, "s")
            return [copy_expr(x) for _ in range(n)]
        return [A.Binary(e.op, a, b, ty=vec("float", e.ty.rows), pos=e.pos)
                for a, b in zip(side(e.left), side(e.right))]


def run(decls: list, namer) -> list:
    decls = Members(namer).run(decls)
    unconsumed_arrays(decls)
    return decls
