"""Side effects inside expressions as statements of their own, in GLSL's order.

For a target that has assignment and ++ as statements only (WGSL; its table's SEQUENCE):
`a = b = c`, `float a = pa = 0.0;`, `x += 1.0` or `--i` as a value, the comma operator,
and a call whose out/inout argument goes through a copy (its table's `copy_arg`; a
builtin's too: modf's whole part into a global) become
statements before the statement they were in, their values in temporaries:
- operands are evaluated left to right, each exactly once: ES 3.00 6.1.1 says so of a
  call's arguments, 5.8 puts an assignment's left side before its right, and no order
  is fixed for an operator's operands (WGSL's is left to right); an operand
  evaluated before a side effect is kept in a temporary first, so `x + (x = 2.0)` adds
  the old x. Mesa hoists side effects first instead (`pair(x, x++)`, `a[i] = i++`): the
  port keeps the specification's order, and the canonical render differs there;
- && and || keep their short circuit, and ?: evaluates one side, as nested ifs (a
  target may make ifs of more ?: than those with a side effect: `branched`);
- an out/inout argument that is not a variable the target can point at is copied in
  (inout) and back after the call, which is GLSL's calling convention exactly
  (ES 3.00 6.1.1), its index evaluated once (`f(a[i++])`);
- ++/-- on a float or vector is `+= 1`, so a swizzle's `v.xy++` is a swizzle write.
A do-while whose test has one is a while (true) testing last, and a for's step of several
statements (`i++, j++`, `v.xy++`) ends its body, where no `continue` jumps past them;
where one does, the test's or the step's statements go in a block the loop runs after
its body and after every `continue` (`continuing`, a target's such as WGSL's: the
result is GLSL but for that block). Where no statement can stand before the expression
(a file-scope initialiser) it is refused by name.
"""
from __future__ import annotations

from .. import ast as A
from ..typecheck import FunctionInfo
from ..types import BOOL, Type
from . import split_decls
from .base import Rewriter, arg_quals, copy_expr, decl_stmt, ident, refuse

STEPS = ("++", "--")


def is_step(e) -> bool:
    return isinstance(e, A.Postfix) or (isinstance(e, A.Unary) and e.op in STEPS)


class Sequence(Rewriter):
    def __init__(self, namer, table):
        super().__init__(namer)
        self.target = table.NAME
        self.copy_arg = table.copy_arg  # (arg expr) -> whether an out argument is copied

    # ---- what needs it ---------------------------------------------------------------
    def copies(self, e) -> bool:
        return isinstance(e, A.Call) and any(
            q != "in" and self.copied(e, a) for a, q in zip(e.args, arg_quals(e)))

    def copied(self, call: A.Call, arg) -> bool:
        """Whether `call`'s out/inout argument `arg` goes through a copy."""
        return self.copy_arg(arg)

    def effect(self, n) -> bool:
        return isinstance(n, (A.Assign, A.Comma)) or is_step(n) or self.copies(n)

    def effectful(self, e) -> bool:
        return e is not None and any(self.effect(n) for n in e.walk())

    # ---- statements ------------------------------------------------------------------
    def stmt(self, s) -> list:
        return lead_comments(s, super().stmt(s))

    def visit(self, s):
        if isinstance(s, A.ExprStmt) and self.effectful(s.expr):
            return self.expr_stmt(s)
        if isinstance(s, A.For) and s.step is not None:
            step = s.step
            if self.effectful(step) and not self.one_statement(step):
                if continues(s.body):  # the step where a continue reaches it
                    return self.visit(continuing_loop(s))
                stepped_last(s)  # the step's statements end the body, where no continue skips them
                return self.visit(s)
            step = self.stepped(step) if is_step(step) else step
            s.step = None  # a statement already: not lowered as a value
            out = super().visit(s)
            s.step = step
            return out
        if isinstance(s, A.DoWhile) and self.effectful(s.cond):
            if not continues(s.body):
                return self.visit(tested_last(s))
            return self.continuing_test(s)
        return super().visit(s)

    def continuing_test(self, s: A.DoWhile) -> list:
        """A do-while whose test has side effects and which a continue reaches: the
        test's statements in the loop's continuing block, which a continue runs."""
        saved, self.pre, self.hoistable = self.pre, [], True
        s.cond = self.lin(s.cond)
        before, self.pre, self.hoistable = self.pre, saved, False
        out = super().visit(s)
        body = s.body.stmts if isinstance(s.body, A.Block) else [s.body]
        s.body = A.Block(body + [continuing(before, s.cond.pos)], pos=s.body.pos)
        return out

    def for_init(self, s: A.For) -> list:
        """`for (int i = 0, j = 3; ...)`: each declaration its own statement, before the
        loop in a block of their own (where the first has a side effect in its
        initialiser, or the target, like WGSL, declares one variable a for)."""
        if isinstance(s.init, A.DeclStmt) and len(s.init.decl.declarators) > 1:
            out = [x for d in split_decls.split(s.init) for x in self.stmt(d)]
            s.init = None
            return out
        return super().for_init(s)

    def one_statement(self, step) -> bool:
        """A for's step that stays one: an assignment or a step of one place, nothing
        inside it with a side effect (a multi-component swizzle's becomes several)."""
        if not (isinstance(step, A.Assign) or is_step(step)):
            return isinstance(step, A.Call) and not self.copies(step) and not any(
                self.effectful(a) for a in step.args)
        target = step.target if isinstance(step, A.Assign) else step.operand
        parts = (target, step.value) if isinstance(step, A.Assign) else (target,)
        swizzled = isinstance(target, A.Member) and target.base.ty is not None and \
            target.base.ty.is_vector and len(target.name) > 1
        return not swizzled and not any(self.effectful(p) for p in parts)

    def expr_stmt(self, s: A.ExprStmt) -> list:
        e = s.expr
        while isinstance(e, A.Paren):
            e = e.inner
        if isinstance(e, A.Assign):
            if self.effectful(e.value) or self.effectful(e.target):
                e.target = self.place(e.target, self.effectful(e.value))
                e.value = self.lin(e.value)
            s.expr = e
        elif is_step(e):
            if self.effectful(e.operand):
                e.operand = self.place(e.operand)
            s.expr = self.stepped(e)
        elif isinstance(e, A.Call):
            s.expr = self.call(e, top=True)
        elif isinstance(e, A.Ternary) and e.ty.name == "void" and self.branched(e):
            # `c ? f() : g();` of void calls: no value to hold, each side a statement
            cond = self.lin(e.cond)
            then, other = (A.Block(self.stmt(A.ExprStmt(x, pos=x.pos)), pos=x.pos)
                           for x in (e.then, e.other))
            if len(other.stmts) == 1 and isinstance(other.stmts[0], A.If):
                other = other.stmts[0]
            out = A.If(cond, then, other, pos=s.pos)
            out.comments, out.blank, out.gap = s.comments, s.blank, s.gap
            out.trailing = s.trailing
            return [out]
        else:  # a value unused: only its side effects stay
            value = self.lin(e)
            if self.impure(value):
                self.freeze(value)
            return []
        return [s]

    def stepped(self, e):
        """x++ as a statement: `x += 1` for a float or a vector (WGSL has ++ on integer
        scalars only; a swizzle's `+=` is then a swizzle write the swizzle pass splits)."""
        if not is_step(e) or (e.ty.is_scalar and e.ty.scalar in ("int", "uint")):
            return e
        scalar = e.ty.scalar
        text = {"float": "1.0", "uint": "1u"}.get(scalar, "1")
        one = A.Literal(scalar, text, ty=Type(scalar), const=True, pos=e.pos)
        return A.Assign(e.op[0] + "=", e.operand, one, ty=e.ty, pos=e.pos)

    # ---- expressions -----------------------------------------------------------------
    def expr(self, e):
        if not self.effectful(e):
            return e
        if not self.hoistable:
            raise refuse(e, "an assignment, ++/-- or copied out argument used as a value "
                         "here (no statement can stand before it: a file-scope initialiser)",
                         self.target)
        return self.lin(e)

    def lin(self, e):
        """`e` with its side effects moved into statements (self.pre), in order; what
        remains reads only temporaries, or what nothing later in the statement writes."""
        if not self.effectful(e):
            return e
        if isinstance(e, A.Paren):
            inner = self.lin(e.inner)
            return inner if isinstance(inner, A.Ident) else A.Paren(inner, ty=e.ty, pos=e.pos)
        if isinstance(e, A.Assign):
            target = self.place(e.target, self.effectful(e.value))
            value = self.lin(e.value)
            self.pre.append(A.ExprStmt(A.Assign(e.op, target, value, ty=e.ty, pos=e.pos), pos=e.pos))
            return self.freeze(copy_expr(target))
        if is_step(e):
            target = self.place(e.operand)
            step = self.stepped(A.Postfix(e.op, target, ty=e.ty, pos=e.pos))
            if isinstance(step, A.Postfix) and isinstance(e, A.Unary):
                step = A.Postfix(e.op, target, ty=e.ty, pos=e.pos)
            if isinstance(e, A.Postfix):  # the value before the step
                old = self.freeze(copy_expr(target))
                self.pre.append(A.ExprStmt(step, pos=e.pos))
                return old
            self.pre.append(A.ExprStmt(step, pos=e.pos))
            return self.freeze(copy_expr(target))
        if isinstance(e, A.Comma):
            left = self.lin(e.left)
            if isinstance(left, A.Call) and isinstance(left.fn, FunctionInfo):
                self.pre.append(A.ExprStmt(left, pos=left.pos))  # its value is dropped
            elif self.impure(left):
                self.freeze(left)  # a call inside an expression: kept for its effects
            return self.lin(e.right)
        if isinstance(e, A.Binary) and e.op in ("&&", "||"):
            return self.short_circuit(e)
        if isinstance(e, A.Ternary):
            return self.ternary(e)
        if isinstance(e, A.Call):
            return self.call(e)
        return self.operands(e)

    def operands(self, e):
        """Each child lowered in turn; one evaluated before a later one's side effect
        is kept in a temporary first."""
        names = [f.name for f in _fields(e)]
        done = []  # (setter, value)
        for name in names:
            v = getattr(e, name)
            if isinstance(v, A.Expr):
                setattr(e, name, self.after(done, v, lambda x, n=name: setattr(e, n, x)))
            elif isinstance(v, list):
                for i, x in enumerate(v):
                    if isinstance(x, A.Expr):
                        v[i] = self.after(done, x, lambda y, lst=v, k=i: lst.__setitem__(k, y))
        return e

    def after(self, done: list, x, setter, lower=None):
        """Lower `x`; if it made statements, the operands before it go into temporaries
        ahead of them."""
        mark = len(self.pre)
        x = (lower or self.lin)(x)
        if len(self.pre) > mark:
            held = self.pre[mark:]
            del self.pre[mark:]
            for set_, value in done:
                if not self.stable(value):
                    set_(self.freeze(value))
            done.clear()
            self.pre.extend(held)
        done.append((setter, x))
        return x

    def short_circuit(self, e: A.Binary):
        left = self.lin(e.left)
        if not self.effectful(e.right):
            e.left = left
            return e
        name = self.namer.fresh("c")
        self.pre.append(decl_stmt(name, BOOL, left, e.pos, self.namer))
        test = ident(name, BOOL, e.pos, self.namer)
        if e.op == "||":
            test = A.Unary("!", test, ty=BOOL, pos=e.pos)
        self.pre.append(A.If(test, self.branch(name, BOOL, e.right, e.pos), pos=e.pos))
        return ident(name, BOOL, e.pos, self.namer)

    def branched(self, e: A.Ternary) -> bool:
        """The ?: becomes an if/else into a temporary (a target may say so of more than
        a side with a side effect: WGSL's of a side that calls a function)."""
        return self.effectful(e.then) or self.effectful(e.other)

    def ternary(self, e: A.Ternary, into: str | None = None):
        """`into`: the variable a ?: around this one sets, which this one's branches
        set instead of a temporary of its own."""
        cond = self.lin(e.cond)
        if not self.branched(e):
            e.cond = cond
            return e
        name = into or self.namer.fresh("t")
        if into is None:
            self.pre.append(decl_stmt(name, e.ty, None, e.pos, self.namer))
        then = self.branch(name, e.ty, e.then, e.pos)
        other = self.branch(name, e.ty, e.other, e.pos)
        if len(other.stmts) == 1 and isinstance(other.stmts[0], A.If):
            other = other.stmts[0]  # `else if`, as a chain of ?: reads
        self.pre.append(A.If(cond, then, other, pos=e.pos))
        return ident(name, e.ty, e.pos, self.namer)

    def branch(self, name: str, ty: Type, e, pos) -> A.Block:
        """A block evaluating `e` into the variable `name`: its statements its own."""
        saved, self.pre = self.pre, []
        inner = e
        while isinstance(inner, A.Paren):
            inner = inner.inner
        if isinstance(inner, A.Ternary) and inner.ty == ty and self.branched(inner):
            self.ternary(inner, into=name)  # a ?: as the whole side: its ifs set `name`
            stmts = self.pre
        else:
            value = self.lin(inner)  # a whole right side needs no parentheses
            stmts = self.pre + [A.ExprStmt(A.Assign("=", ident(name, ty, pos, self.namer), value,
                                                    ty=ty, pos=pos), pos=pos)]
        self.pre = saved
        return A.Block(stmts, pos=pos)

    def call(self, e: A.Call, top: bool = False):
        """The arguments in order, each once; an argument copied in and back around the
        call, which then stands as a statement of its own."""
        quals = arg_quals(e)
        done, backs = [], []
        for i, (a, q) in enumerate(zip(e.args, quals)):
            def set_(x, k=i):
                e.args[k] = x
            if q == "in":
                e.args[i] = self.after(done, a, set_)
                continue
            strict = any(self.effectful(b) for b in e.args[i + 1:])
            place = self.after(done, a, set_, lambda x, k=strict: self.place(x, k))
            if self.copied(e, a):
                # the arguments before it are evaluated before it is copied in
                for s, value in done[:-1]:
                    if self.impure(value):
                        s(self.freeze(value))
                name = self.namer.fresh("p")
                init = copy_expr(place) if q == "inout" else None
                self.pre.append(decl_stmt(name, a.ty, init, a.pos, self.namer))
                backs.append(A.ExprStmt(A.Assign("=", place, ident(name, a.ty, a.pos, self.namer),
                                                 ty=a.ty, pos=a.pos), pos=a.pos))
                place = ident(name, a.ty, a.pos, self.namer)
                done[-1] = (set_, place)
            e.args[i] = place
        if top:
            self.post[:0] = backs
            return e
        if not backs:
            return e
        if e.ty is None or e.ty.name == "void":
            raise refuse(e, "a void call used as a value", self.target)
        result = self.freeze(e)
        self.pre.extend(backs)
        return result

    def place(self, e, strict: bool = False):
        """An lvalue whose indices are evaluated now, once: `a[i++].x` -> `a[t].x`; a
        local variable's index is kept as it is unless `strict` (something evaluated
        after it may write it)."""
        if isinstance(e, A.Paren):
            return self.place(e.inner, strict)
        if isinstance(e, A.Member):
            e.base = self.place(e.base, strict)
        elif isinstance(e, A.Index):
            e.base = self.place(e.base, strict)
            index = self.lin(e.index)
            kept = self.stable(index) or (not strict and self.local_only(index))
            e.index = index if kept else self.freeze(index)
        return e

    # ---- temporaries -----------------------------------------------------------------
    def stable(self, e) -> bool:
        """Nothing later in the statement can change its value: a literal, a constant,
        a uniform, or one of this pass's temporaries."""
        if isinstance(e, A.Literal):
            return True
        if isinstance(e, A.Paren):
            return self.stable(e.inner)
        if isinstance(e, A.Unary) and e.op in ("-", "+", "!", "~"):
            return self.stable(e.operand)
        if isinstance(e, A.Ident):
            kind = getattr(e.sym, "kind", None)
            return kind in ("const", "uniform") or e.sym is self.namer.symbols.get(e.name)
        return False

    def local_only(self, e) -> bool:
        """Reads only the function's own variables, calls nothing and writes nothing: no
        callee can change its value."""
        for n in e.walk():
            if isinstance(n, A.Ident) and getattr(n.sym, "kind", None) not in (
                    "local", "param", "const", "uniform"):
                return False
            if (isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo)) or self.effect(n):
                return False
        return True

    def impure(self, e) -> bool:
        return any(isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo) for n in e.walk())

    def freeze(self, e) -> A.Ident:
        name = self.namer.fresh("v")
        self.pre.append(decl_stmt(name, e.ty, e, e.pos, self.namer))
        return ident(name, e.ty, e.pos, self.namer)


def continues(s) -> bool:
    """A `continue` of this loop (not of one inside it) in the statements."""
    if isinstance(s, A.Continue):
        return True
    if isinstance(s, (A.For, A.While, A.DoWhile)):
        return False
    kids = s.stmts if isinstance(s, A.Block) else [s.then, s.other] if isinstance(s, A.If) \
        else s.body.stmts if isinstance(s, A.Switch) else []
    return any(continues(k) for k in kids if k is not None)


def step_statements(step) -> list:
    """A for's step as statements: the comma's operands left to right."""
    parts, todo = [], [step]
    while todo:
        e = todo.pop()
        if isinstance(e, A.Comma):
            todo += [e.right, e.left]
        else:
            parts.append(A.ExprStmt(e, pos=e.pos))
    return parts


def shadows(body: list, later: list) -> bool:
    """The statements declare a name that the nodes run after them read: where GLSL's
    scope of the body ended before those (a do-while's test, a for's step), a target's
    must too."""
    declared = {x.name for st in body if isinstance(st, A.DeclStmt) for x in st.decl.declarators}
    return any(isinstance(n, A.Ident) and n.name in declared for x in later for n in x.walk())


def scoped(body: list, later: list) -> list:
    """The body, in a block of its own where it shadows a name `later` reads."""
    return [A.Block(body, pos=body[0].pos)] if body and shadows(body, later) else body


def stepped_last(s: A.For) -> None:
    """for (i; c; a, b) body  ->  for (i; c;) { body  a; b; }: the same where no
    `continue` skips the step, and its statements get a place."""
    body = s.body.stmts if isinstance(s.body, A.Block) else [s.body]
    steps = step_statements(s.step)
    s.body, s.step = A.Block(scoped(body, steps) + steps, pos=s.body.pos), None


def continuing(stmts: list, pos) -> A.Block:
    """The statements a loop runs after its body and after every `continue`, before its
    test: the last statement of a do-while's body, marked so (a target with a block for
    them, WGSL's `continuing`, prints it so; GLSL has none)."""
    block = A.Block(stmts, pos=pos)
    block.continuing = True
    return block


def continuing_loop(s: A.For) -> A.Stmt:
    """for (i; c; a, b) body  ->  { i; do { if (!(c)) break; body  continuing { a; b; } }
    while (true); }: a continue reaches the step, as in GLSL."""
    body = s.body.stmts if isinstance(s.body, A.Block) else [s.body]
    test = [] if s.cond is None else [A.If(A.Unary("!", A.Paren(s.cond, ty=BOOL), ty=BOOL,
                                                   pos=s.cond.pos), A.Break(), same_line=True,
                                            pos=s.cond.pos)]
    loop = A.DoWhile(A.Block(test + body + [continuing(step_statements(s.step), s.step.pos)],
                             pos=s.body.pos), A.Literal("bool", "true", ty=BOOL, const=True),
                     pos=s.pos)
    if s.init is None:
        loop.comments, loop.blank, loop.trailing = s.comments, s.blank, s.trailing
        return loop
    block = A.Block([s.init, loop], pos=s.pos)  # the initialiser's scope: the loop's
    block.comments, block.blank, block.trailing = s.comments, s.blank, s.trailing
    return block


def tested_last(s: A.DoWhile) -> A.While:
    """do { body } while (c);  ->  while (true) { body  if (!(c)) break; }: the same
    where no `continue` jumps to the test, and the test's statements get a place."""
    test = A.If(A.Unary("!", A.Paren(s.cond, ty=BOOL), ty=BOOL, pos=s.cond.pos), A.Break(),
                same_line=True, pos=s.cond.pos)
    body = s.body.stmts if isinstance(s.body, A.Block) else [s.body]
    loop = A.While(A.Literal("bool", "true", ty=BOOL, const=True), A.Block(scoped(body, [test]) + [test]),
                   pos=s.pos)
    loop.comments, loop.blank, loop.trailing = s.comments, s.blank, s.trailing
    return loop


def lead_comments(s, out: list) -> list:
    """The comments above a statement stay above the statements made before it."""
    if out and out[0] is not s and any(x is s for x in out) and hasattr(out[0], "comments"):
        out[0].comments, s.comments = s.comments + out[0].comments, []
        out[0].blank, s.blank = out[0].blank or s.blank, False
        out[0].gap, s.gap = s.gap, False
    return out


def _fields(e):
    from dataclasses import fields
    return [f for f in fields(e) if f.compare and isinstance(getattr(e, f.name), (A.Expr, list))]


def run(decls: list, namer, table) -> list:
    """`table`: the target's NAME and copy_arg(argument) (an out argument it copies)."""
    return Sequence(namer, table).run(decls)
