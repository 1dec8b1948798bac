"""Specialise a plate at port time: bake params, switch features off, fold what follows.

- A baked param's every read becomes its value, so the compiler folds it.
- A feature (a `const bool` the plate declares as one) switched off becomes `false`,
  and every branch it guards is removed from the code — not multiplied by zero.
- Conditions that are now constant are folded: `if (false) S` goes, `if (true) S`
  becomes S, `c ? a : b` picks its side. Constant means what constant.py proves: the
  same on every GPU and free of side effects (`f() && false` stays).
- A loop bounded by a baked value gets that as its bound: the plate's idiom
      for (int i = 0; i < 192; i++) { if (float(i) >= p_steps) break; ... }
  becomes `for (int i = 0; i < 160; i++) { ... }`, since float(i) >= K holds exactly
  from i = ceil(K) on, whatever i starts at (the bound may be below zero). A local
  read from a baked value (`float n = floor(p_power + 0.5);`, never written again)
  counts as baked too.
- With `lift` (the harness's reference renders, never a port), a value past the
  loop's constant bound raises the bound to it: that constant only stands in for the
  param's declared range, because GLSL ES needs one.
Reachability runs after this, so a helper only a switched-off branch called is gone.
"""
from __future__ import annotations

import math
from dataclasses import fields

from .. import ast as A
from ..encode import fmt_float
from ..types import BOOL, FLOAT, INT, Type
from .base import note, root_symbol
from .constant import EXACT_INT, is_float, is_int, value_of, writes


def literal(value, ty: Type, pos=None) -> A.Expr:
    if ty == BOOL:
        return A.Literal("bool", "true" if value else "false", ty=BOOL, const=True, pos=pos)
    if ty == INT:
        lit = A.Literal("int", str(abs(int(value))), ty=INT, const=True, pos=pos)
    else:
        lit = A.Literal("float", fmt_float(abs(float(value))), ty=FLOAT, const=True, pos=pos)
    return A.Paren(A.Unary("-", lit, ty=ty, const=True), ty=ty, const=True, pos=pos) \
        if value < 0 else lit


# ---- the pass ------------------------------------------------------------------------
class Specialise:
    def __init__(self, values: dict, lift: bool = False):
        self.values = values  # global name -> baked value (params, features)
        self.lift = lift
        self.known: dict = {}

    def run(self, decls: list) -> list:
        # only the file-scope declarations are baked: a local or a parameter may be
        # named like a param or a feature and is another variable
        self.globals = {id(x) for d in decls if isinstance(d, A.VarDecl) for x in d.declarators}
        for d in decls:
            if isinstance(d, A.FunctionDef) and d.body is not None:
                self.known = {}
                self.substitute(d)
                self.propagate(d)
                d.body.stmts = self.stmts(d.body.stmts)
        return decls

    def substitute(self, node):
        """Every read of a baked global becomes its value."""
        for f in fields(node):
            if not f.compare:
                continue
            v = getattr(node, f.name)
            if isinstance(v, A.Ident) and self._baked(v):
                setattr(node, f.name, literal(self.values[v.name], v.ty, v.pos))
            elif isinstance(v, A.Node):
                self.substitute(v)
            elif isinstance(v, list):
                for i, x in enumerate(v):
                    if isinstance(x, A.Ident) and self._baked(x):
                        v[i] = literal(self.values[x.name], x.ty, x.pos)
                    elif isinstance(x, A.Node):
                        self.substitute(x)

    def _baked(self, e: A.Ident) -> bool:
        return (e.name in self.values and e.sym is not None and
                e.sym.kind in ("uniform", "const") and id(e.sym.decl) in self.globals)

    def propagate(self, fn):
        """Locals initialised from constants and never written again are constants."""
        written = {id(root_symbol(t)) for t in writes(fn)}
        for n in fn.walk():
            if isinstance(n, A.Declarator) and n.init is not None and n.sym is not None:
                if id(n.sym) in written:
                    continue
                v = value_of(n.init, self.known)
                if v is not None:
                    self.known[id(n.sym)] = v

    # ---- statements ------------------------------------------------------------------
    def stmts(self, stmts: list) -> list:
        out = []
        for s in stmts:
            out.extend(self.stmt(s))
        return out

    def stmt(self, s) -> list:
        if isinstance(s, A.If):
            c = value_of(s.cond, self.known)
            if c is True or c is False:
                branch = s.then if c else s.other
                if branch is None:
                    return []
                kept = self.stmt(branch)
                if isinstance(branch, A.Block) and len(kept) == 1 and not any(
                        isinstance(x, A.DeclStmt) for x in kept[0].stmts):
                    # the block's statements take the if's place; a declaration keeps
                    # its block, whose scope may shadow a name read after it
                    kept = kept[0].stmts
                if kept:
                    kept[0].comments = s.comments + kept[0].comments
                    kept[0].blank = s.blank
                return kept
            s.then = self.one(s.then)
            s.other = self.one(s.other) if s.other is not None else None
        elif isinstance(s, A.Block):
            s.stmts = self.stmts(s.stmts)
        elif isinstance(s, A.For):
            self.bound(s)
            s.body = self.one(s.body)
        elif isinstance(s, (A.While, A.DoWhile)):
            s.body = self.one(s.body)
        elif isinstance(s, A.Switch):
            s.body.stmts = self.stmts(s.body.stmts)
        self.fold_ternaries(s)
        return [s]

    def one(self, s):
        out = self.stmt(s)
        if len(out) == 1:
            return out[0]
        return A.Block(out, pos=s.pos)

    def fold_ternaries(self, s):
        for n in s.walk():
            for f in fields(n):
                v = getattr(n, f.name) if f.compare else None
                if isinstance(v, A.Ternary):
                    c = value_of(v.cond, self.known)
                    if c is True or c is False:
                        setattr(n, f.name, v.then if c else v.other)

    def bound(self, loop: A.For):
        """for (...; i < N; ...) { if (float(i) >= K) break; ... } with K known.

        Each pass tests `i < N` and then, with nothing between, `float(i) >= K`, and
        leaves on either: that is `i < min(N, stop)` for the first int `stop` with
        float(i) >= K, whatever i starts at, steps by or the body does to it. float(i)
        is exact up to 2**24 and rounds monotonically past it, so stop is ceil(K) (for
        >, floor(K) + 1) while |K| and N stay inside that."""
        found = self.bound_test(loop)
        if found is None:
            return
        first, op, k = found
        stop = math.ceil(float(k)) if op == ">=" else math.floor(float(k)) + 1
        ceiling = value_of(loop.cond.right, {})
        n = stop if self.lift else min(ceiling, stop)
        loop.cond.right = literal(n, INT)
        loop.comments = loop.comments + [note(
            f"specialised: the bound is baked at {n} "
            f"(the loop left at float(i) {op} {float(k):g})")]
        body = loop.body
        rest = body.stmts[1:]
        if rest:
            rest[0].comments = first.comments + rest[0].comments
        body.stmts = rest

    def bound_test(self, loop: A.For):
        """(the if, its operator, K) where `bound` may rewrite the loop, else None."""
        body, cond = loop.body, loop.cond
        if not (isinstance(body, A.Block) and body.stmts and isinstance(body.stmts[0], A.If)
                and isinstance(cond, A.Binary) and cond.op == "<"
                and isinstance(cond.left, A.Ident) and cond.left.ty == INT
                and isinstance(cond.right, A.Literal) and cond.right.kind == "int"):
            return None
        first = body.stmts[0]
        c = first.cond
        if not (isinstance(first.then, A.Break) and first.other is None and
                isinstance(c, A.Binary) and c.op in (">=", ">") and
                isinstance(c.left, A.Call) and c.left.fn == "ctor" and c.left.ty == FLOAT and
                len(c.left.args) == 1 and isinstance(c.left.args[0], A.Ident) and
                c.left.args[0].sym is cond.left.sym and cond.left.sym is not None):
            return None
        k, ceiling = value_of(c.right, self.known), value_of(cond.right, {})
        if not (is_float(k) and abs(float(k)) < EXACT_INT // 2 and is_int(ceiling)
                and abs(ceiling) <= EXACT_INT):
            return None
        return first, c.op, k


def run(decls: list, values: dict, lift: bool = False) -> list:
    return Specialise(values, lift).run(decls) if values else decls
