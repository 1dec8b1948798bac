"""What the lowering passes share: a rewriter that walks statements and expressions,
lets a rewrite put statements before or after the statement it is in, and a namer for
the temporaries it makes.

A pass works on its own copy of the reached declarations (`lowered_copy`), so the
plate's tree, which the TD back end prints as written, is never changed.
"""
from __future__ import annotations

import copy
from dataclasses import fields

from .. import ast as A
from ..encode import line_comment
from ..errors import FormaError
from ..types import BOOL, OUT_PARAMS, Type


def lowered_copy(decls: list) -> list:
    """A deep copy of declarations (symbols and function infos copied consistently)."""
    return copy.deepcopy(decls)


class Namer:
    """Fresh names that collide with nothing the plate declares."""

    def __init__(self, decls: list):
        self.taken = {v for d in decls for n in d.walk()
                      if isinstance(v := n.__dict__.get("name"), str)}
        self.count = {}
        self.symbols: dict = {}

    def symbol(self, name: str, ty: Type):
        """The one Symbol of a temporary this namer made, so every reference to it is
        known as the same variable (as the checker's references to a plate's are)."""
        from ..typecheck import Symbol
        if name not in self.symbols:
            self.symbols[name] = Symbol(name, ty, "local")
        return self.symbols[name]

    def state(self) -> tuple:
        return set(self.taken), dict(self.count), dict(self.symbols)

    def restore(self, state: tuple) -> None:
        self.taken, self.count, self.symbols = (type(x)(x) for x in state)

    def fresh(self, stem: str) -> str:
        while True:
            i = self.count.get(stem, 0)
            self.count[stem] = i + 1
            name = f"forma_{stem}{i}"
            if name not in self.taken:
                self.taken.add(name)
                return name


def refuse(node: A.Node, construct: str, target: str) -> FormaError:
    """A construct a target cannot carry: a transpile error naming construct, target
    and line — never a port that silently differs."""
    return FormaError(f"{construct} cannot be carried to {target}", pos=node.pos)


def ident(name: str, ty: Type, pos=None, namer: "Namer | None" = None) -> A.Ident:
    e = A.Ident(name, ty=ty, pos=pos)
    if namer is not None:
        e.sym = namer.symbol(name, ty)
    return e


def decl_stmt(name: str, ty: Type, init: A.Expr | None, pos=None,
              namer: "Namer | None" = None) -> A.DeclStmt:
    x = A.Declarator(name, init=init, pos=pos)
    if namer is not None:
        x.sym = namer.symbol(name, ty)
    if ty.array is not None:  # a temporary of an array type is an array (float t[2])
        x.array = A.Literal("int", str(ty.array), ty=Type("int"), const=True, pos=pos)
    d = A.VarDecl([], A.TypeSpec(ty.name, pos=pos), [x], pos=pos)
    return A.DeclStmt(d, pos=pos)


def writes(node: A.Node):
    """Every lvalue `node` writes: assignments, ++ and --, the out and inout arguments of
    calls, the builtins' (modf's whole part) included, and an address taken (how the WGSL
    lowering passes a builtin helper's out argument). The one account of writes that the
    specialiser, the Blink and the WGSL lowerings each read."""
    for n in node.walk():
        if isinstance(n, A.Assign):
            yield n.target
        elif isinstance(n, (A.Unary, A.Postfix)) and n.op in ("++", "--"):
            yield n.operand
        elif isinstance(n, A.Unary) and n.op == "&":
            yield n.operand
        elif isinstance(n, A.Call):
            yield from (a for a, q in zip(n.args, arg_quals(n)) if q != "in")


def arg_quals(e: A.Call) -> list:
    """Each argument's qualifier: a function's own, or out where a builtin (or the helper
    a target renamed it to) writes through the argument (modf's whole part,
    types.OUT_PARAMS); in for a constructor's."""
    if e.fn is not None and not isinstance(e.fn, str):
        return list(e.fn.param_quals)
    outs = OUT_PARAMS.get(e.builtin or e.name, ()) if e.fn in ("builtin", "helper") else ()
    return ["out" if i in outs else "in" for i in range(len(e.args))]


def written(node: A.Node) -> set:
    """id() of every variable `node` writes (writes()), by its root symbol."""
    return {id(s) for s in (root_symbol(t) for t in writes(node)) if s is not None}


def root_symbol(e: A.Expr):
    """The variable an lvalue (`a`, `a.x`, `a[i].y`, `(a)`) writes to, or None."""
    while isinstance(e, (A.Member, A.Index, A.Paren)):
        e = e.inner if isinstance(e, A.Paren) else e.base
    return e.sym if isinstance(e, A.Ident) else None


def is_simple(e: A.Expr) -> bool:
    """Cheap and free of side effects, so it may be written more than once."""
    if isinstance(e, (A.Ident, A.Literal)):
        return True
    if isinstance(e, A.Paren):
        return is_simple(e.inner)
    if isinstance(e, A.Unary) and e.op in ("-", "+", "!", "~"):
        return is_simple(e.operand)
    if isinstance(e, A.Member):
        return is_simple(e.base)
    if isinstance(e, A.Index):
        return is_simple(e.base) and isinstance(e.index, (A.Ident, A.Literal))
    return False


def _contents(obj) -> dict:
    """What a pass holds, its lists, sets and dicts with their contents (_put_back)."""
    return {k: (v, type(v)(v) if type(v) in (list, set, dict) else None)
            for k, v in vars(obj).items()}


def _put_back(obj, state: dict) -> None:
    for k in [k for k in vars(obj) if k not in state]:
        delattr(obj, k)
    for k, (v, contents) in state.items():
        setattr(obj, k, v)
        if isinstance(contents, list):
            v[:] = contents
        elif contents is not None:
            v.clear()
            v.update(contents)


def _effect(n: A.Node) -> bool:
    """A write, or a call of one of the plate's functions (which may write), at `n`."""
    from ..typecheck import FunctionInfo
    if isinstance(n, A.Assign) or (isinstance(n, (A.Unary, A.Postfix)) and n.op in ("++", "--", "&")):
        return True
    return isinstance(n, A.Call) and (isinstance(n.fn, FunctionInfo) or
                                      any(q != "in" for q in arg_quals(n)))


def reads_back(held: list, sides: tuple) -> bool:
    """Whether the sides read what the write-backs `held` write (a plate function's call
    may read anything)."""
    from ..typecheck import FunctionInfo
    if not held:
        return False
    if not all(isinstance(s, A.ExprStmt) and isinstance(s.expr, A.Assign) for s in held):
        return True
    written = {id(root_symbol(s.expr.target)) for s in held}
    return any((isinstance(n, A.Ident) and id(n.sym) in written) or
               (isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo))
               for side in sides for n in side.walk())


def roots(s: A.Stmt) -> list:
    """The expressions a statement evaluates before its own (a loop's test: condition)."""
    if isinstance(s, A.ExprStmt):
        return [s.expr]
    if isinstance(s, A.DeclStmt):
        return [d.init for d in s.decl.declarators if d.init is not None]
    if isinstance(s, A.Return):
        return [s.value] if s.value is not None else []
    if isinstance(s, A.If):
        return [s.cond]
    if isinstance(s, A.Switch):
        return [s.expr]
    return []


class Rewriter:
    """Visit every statement and expression; subclasses override `rewrite` (post-order,
    on an expression whose children are done) and `before` (pre-order)."""

    def __init__(self, namer: Namer | None = None):
        self.namer = namer
        self.pre: list = []
        self.post: list = []
        self.conditional = 0    # inside ?:, the right of && or ||: evaluated maybe
        self.hoistable = True   # the statement can take statements before it
        self.post_ok = True     # ... and after it
        self.roots: list = []   # the expressions the statement evaluates (movable)
        self.beside = False     # inside a side left as written beside a side effect

    # ---- declarations ----------------------------------------------------------------
    def run(self, decls: list) -> list:
        for d in decls:
            self.declaration(d)
        return decls

    def declaration(self, d):
        if isinstance(d, A.FunctionDef) and d.body is not None:
            self.function(d)
        elif isinstance(d, A.VarDecl):
            self.hoistable = False  # a file-scope initialiser has no statement before it
            for x in d.declarators:
                if x.init is not None:
                    x.init = self.expr(x.init)
            self.hoistable = True

    def function(self, fn: A.FunctionDef):
        self.block(fn.body)

    # ---- statements ------------------------------------------------------------------
    def block(self, b: A.Block):
        b.stmts = self.stmts(b.stmts)

    def stmts(self, stmts: list) -> list:
        out = []
        for s in stmts:
            out.extend(self.stmt(s))
        return out

    def stmt(self, s: A.Stmt) -> list:
        saved = (self.pre, self.post, self.hoistable, self.post_ok, self.roots)
        self.pre, self.post, self.roots = [], [], roots(s)
        # temporaries go before a statement; write-backs after it, which a return never has
        self.hoistable = isinstance(s, (A.ExprStmt, A.DeclStmt, A.Return))
        self.post_ok = isinstance(s, (A.ExprStmt, A.DeclStmt))
        result = self.visit(s)
        out = self.pre + result + self.post
        self.pre, self.post, self.hoistable, self.post_ok, self.roots = saved
        return out

    def sub(self, s):
        if s is None:
            return None
        out = self.stmt(s)
        if len(out) == 1:
            return out[0]
        return A.Block(out, pos=s.pos)

    def visit(self, s: A.Stmt) -> list:
        if isinstance(s, A.ExprStmt):
            s.expr = self.expr(s.expr)
        elif isinstance(s, A.DeclStmt):
            for d in s.decl.declarators:
                if d.init is not None:
                    d.init = self.expr(d.init)
        elif isinstance(s, A.Return):
            if s.value is not None:
                s.value = self.expr(s.value)
        elif isinstance(s, A.Block):
            self.block(s)
        elif isinstance(s, A.If):
            self.hoistable, self.post_ok = True, False
            s.cond = self.expr(s.cond)
            s.then, s.other = self.sub(s.then), self.sub(s.other)
        elif isinstance(s, (A.For, A.While)):
            self.hoistable = False
            ahead = []
            if isinstance(s, A.For) and s.init is not None:
                ahead = self.for_init(s)
            before = self.condition(s)
            if isinstance(s, A.For):
                s.step = self.expr(s.step) if s.step is not None else None
            s.body = self.sub(s.body)
            if before:
                self.test_in_body(s, before)
            if ahead:  # the initialiser became several statements: a block keeps their scope
                block = A.Block(ahead + [s], pos=s.pos)
                block.comments, block.blank, s.comments, s.blank = s.comments, s.blank, [], False
                return [block]
        elif isinstance(s, A.DoWhile):
            self.hoistable = False
            s.cond = self.expr(s.cond)
            s.body = self.sub(s.body)
        elif isinstance(s, A.Switch):
            self.hoistable, self.post_ok = True, False
            s.expr = self.expr(s.expr)
            self.block(s.body)
        return [s]

    def condition(self, s) -> list:
        """Lower a loop's condition; the statements it needs before it, if any (then the
        test moves into the body, so they run before every test)."""
        if s.cond is None:
            return []
        saved = self.pre, self.roots
        self.pre, self.hoistable, self.roots = [], True, [s.cond]
        s.cond = self.expr(s.cond)
        before, self.hoistable = self.pre, False
        self.pre, self.roots = saved
        return before

    def test_in_body(self, s, before: list):
        """`while (c)` -> `while (true) { before; if (!(c)) break; body }`; a for's test
        likewise, its step left where it is. A `continue` then reaches the step and the
        test again, as before."""
        test = A.If(A.Unary("!", A.Paren(s.cond, ty=BOOL), ty=BOOL), A.Break(), same_line=True)
        if not isinstance(s.body, A.Block):
            s.body = A.Block([s.body], pos=s.body.pos)
        s.body.stmts = before + [test] + s.body.stmts
        s.body.inline = False
        s.cond = (A.Literal("bool", "true", ty=BOOL, const=True) if isinstance(s, A.While)
                  else None)

    def for_init(self, s: A.For) -> list:
        """Lower a for's initialiser; what must stand before the loop if it became
        several statements (`for (S s = S(0.0); ...)` once a struct is its members)."""
        out = self.single(s.init)
        if len(out) == 1:
            s.init = out[0]
            return []
        s.init = None
        return out

    def single(self, s: A.Stmt) -> list:
        return self.stmt(s)

    # ---- expressions -----------------------------------------------------------------
    def expr(self, e: A.Expr) -> A.Expr:
        e = self.before(e)
        if isinstance(e, A.Ternary):
            mark = len(self.post)
            e.cond = self.expr(e.cond)
            how = self.branching(e, (e.then, e.other), mark)
            if how == "ifs":
                (then, e.then), (other, e.other) = self.side(e.then), self.side(e.other)
                return self.ternary_ifs(e, then, other, mark)
            e.then, e.other = self.as_written(e.then, how), self.as_written(e.other, how)
        elif isinstance(e, A.Binary) and e.op in ("&&", "||"):
            mark = len(self.post)
            e.left = self.expr(e.left)
            how = self.branching(e, (e.right,), mark)
            if how == "ifs":
                right, e.right = self.side(e.right)
                return self.logical_ifs(e, right, mark)
            e.right = self.as_written(e.right, how)
        else:
            for name in A.tree_fields(type(e)):
                v = getattr(e, name)
                if isinstance(v, A.Expr):
                    setattr(e, name, self.expr(v))
                elif isinstance(v, list):
                    setattr(e, name, [self.expr(x) if isinstance(x, A.Expr) else x for x in v])
        return self.rewrite(e)

    def before(self, e: A.Expr) -> A.Expr:
        return e

    # ---- what is evaluated maybe: a side of ?:, the right of && or || -----------------
    # A side is lowered as written where the pass can (a pure part read again where a
    # temporary would go). Where it needs a temporary, it gets temporaries of its own,
    # which run only where it does: the ?: or && / || becomes ifs before the statement
    # (`ternary_ifs`, `logical_ifs`), where nothing else in the statement that GLSL would
    # evaluate first has a side effect; else temp() refuses it by name, as before.
    def branching(self, e: A.Expr, sides: tuple, mark: int) -> str:
        """"ifs" where a side needs statements and they may stand before the statement,
        or where the condition (the left of && / ||) left write-backs (`mark`: those
        before it) that a side reads: GLSL writes an out argument back as the call
        returns, before the side runs. "beside" where a side needs statements but
        something else the statement evaluates has a side effect (as written, then:
        temp() refuses, naming that); else "written"."""
        hoist = self.can_hoist() and self.namer is not None
        if reads_back(self.post[mark:], sides):
            if not (hoist and self.movable(e)):
                raise refuse(e, "an out argument's write-back in the condition of ?: or the "
                             "left of && / ||, which what follows reads, where no statement "
                             "can go before it,", self.target)
            return "ifs"
        if not (hoist and any(self.needs_statements(s) for s in sides)):
            return "written"
        return "ifs" if self.movable(e) else "beside"

    def side(self, e: A.Expr) -> tuple[tuple, A.Expr]:
        """((its statements before, after), its value), lowered with its own statements."""
        saved = (self.pre, self.post, self.post_ok, self.roots)
        self.pre, self.post, self.post_ok, self.roots = [], [], True, [e]
        try:
            e = self.expr(e)
            return (self.pre, self.post), e
        finally:
            self.pre, self.post, self.post_ok, self.roots = saved

    def as_written(self, e: A.Expr, how: str = "written") -> A.Expr:
        saved = self.beside
        self.conditional += 1
        self.beside = saved or how == "beside"
        try:
            return self.expr(e)
        finally:
            self.conditional -= 1
            self.beside = saved

    def needs_statements(self, e: A.Expr) -> bool:
        """Whether `e` cannot be lowered as written, with no statement before it: tried
        on a copy, then everything the try changed in the pass put back (its names, its
        statements, what it keeps in lists, sets and dicts); the tree itself is lowered
        once, so what a pass keeps by a node's identity stays true of it. The copy is
        kept, so no later node takes an identity the try recorded."""
        trial = copy_expr(e)
        state, names = _contents(self), self.namer.state()
        self.conditional += 1
        try:
            self.expr(trial)
            return False
        except FormaError:
            return True
        finally:
            self.conditional -= 1
            _put_back(self, state)
            self.namer.restore(names)
            # kept as long as the pass is: it may key a node by id(), and no later node
            # may then take the identity of one the try recorded
            self.__dict__.setdefault("_tried", []).append(trial)

    def movable(self, e: A.Expr) -> bool:
        """Whether statements may stand in the place of `e` before the statement: nothing
        else the statement evaluates writes, or calls one of the plate's functions (what
        GLSL evaluates before `e` would then run after it)."""
        for root in self.roots:
            stack = [root]
            while stack:
                n = stack.pop()
                if n is e:
                    continue
                if n is not root and _effect(n):
                    return False
                stack.extend(A.children(n))
        return True

    def ternary_ifs(self, e: A.Ternary, then: tuple, other: tuple, mark: int) -> A.Expr:
        """`c ? a : b` whose sides need statements: `T t; if (c) { ..; t = a; } else {
        ..; t = b; }` before the statement, one side evaluated as GLSL evaluates it; what
        the condition writes back (`mark`: the write-backs before it) first."""
        if e.ty.array is not None or e.ty.is_struct or e.ty.is_matrix or not (
                e.ty.is_scalar or e.ty.is_vector):
            raise refuse(e, "an expression that must be evaluated once, inside ?: of a "
                         f"{e.ty} value,", self.target)  # its temporary would be one too
        cond = e.cond
        if len(self.post) > mark or any(_effect(n) for n in cond.walk()):
            # a declaration, which a later pass can put a write-back after (an if's
            # condition cannot take one)
            cond = self.temp(e.cond, "c")
            self.written_back(mark)
        name = self.namer.fresh("t")
        self.pre.append(decl_stmt(name, e.ty, None, e.pos, self.namer))
        sides = [self.setting(name, e.ty, made, v) for made, v in ((then, e.then), (other, e.other))]
        self.pre.append(A.If(cond, *sides, pos=e.pos))
        return ident(name, e.ty, e.pos, self.namer)

    def logical_ifs(self, e: A.Binary, right: tuple, mark: int) -> A.Expr:
        """`a && b` whose right needs statements: `bool c = a; if (c) { ..; c = b; }`
        (for ||, `if (!c)`), b evaluated only where GLSL evaluates it; what a writes back
        (`mark`: the write-backs before it) between the two."""
        name = self.namer.fresh("c")
        self.pre.append(decl_stmt(name, BOOL, e.left, e.pos, self.namer))
        self.written_back(mark)
        test = ident(name, BOOL, e.pos, self.namer)
        if e.op == "||":
            test = A.Unary("!", test, ty=BOOL, pos=e.pos)
        self.pre.append(A.If(test, self.setting(name, BOOL, right, e.right), pos=e.pos))
        return ident(name, BOOL, e.pos, self.namer)

    def written_back(self, mark: int) -> None:
        """The write-backs made since `mark` (an out argument's copy, a swizzle's), now:
        the part of the statement they follow has run, in the statements before it."""
        self.pre.extend(self.post[mark:])
        del self.post[mark:]

    def setting(self, name: str, ty: Type, made: tuple, value: A.Expr) -> A.Block:
        """A block: a side's statements before, `name = value;`, its statements after."""
        before, after = made
        target = ident(name, ty, value.pos, self.namer)
        assign = A.ExprStmt(A.Assign("=", target, value, ty=ty, pos=value.pos), pos=value.pos)
        return A.Block(list(before) + [assign] + list(after), pos=value.pos)

    def rewrite(self, e: A.Expr) -> A.Expr:
        return e

    # ---- temporaries -----------------------------------------------------------------
    def can_hoist(self) -> bool:
        return self.hoistable and not self.conditional

    def temp(self, e: A.Expr, stem: str = "t") -> A.Ident:
        """Evaluate `e` once, before the statement, into a fresh variable."""
        if not self.can_hoist():
            raise refuse(e, "an expression that must be evaluated once, inside ?: or && / "
                         "|| in a statement with another side effect," if self.beside else
                         "an expression that must be evaluated once, where no statement "
                         "can go before it (a for loop's step, a do-while's test, a "
                         "file-scope initialiser),", self.target)
        name = self.namer.fresh(stem)
        self.pre.append(decl_stmt(name, e.ty, e, e.pos, self.namer))
        return ident(name, e.ty, e.pos, self.namer)

    def once(self, e: A.Expr) -> A.Expr:
        """`e` itself if it may be written twice, else a temporary holding it."""
        return e if is_simple(e) else self.temp(e)

    def indexed_once(self, e: A.Expr, lower: bool = False) -> A.Expr:
        """An lvalue that may be written twice (read, then written): each index that is
        not a variable or a literal evaluated once first, into a temporary; `lower`: a
        pass calling this before it visits the lvalue (`before`) lowers the index first."""
        if isinstance(e, A.Paren):
            e.inner = self.indexed_once(e.inner, lower)
        elif isinstance(e, A.Member):
            e.base = self.indexed_once(e.base, lower)
        elif isinstance(e, A.Index):
            e.base = self.indexed_once(e.base, lower)
            if not isinstance(e.index, (A.Ident, A.Literal)):
                e.index = self.temp(self.expr(e.index) if lower else e.index, "i")
        return e

    target = "the target"  # a pass for one target names it (its table's NAME)


def with_dependencies(keys, helpers: dict) -> set:
    """Helper keys and every helper they call, transitively ({key: (text, calls)})."""
    out, todo = set(), list(keys)
    while todo:
        k = todo.pop()
        if k not in out:
            out.add(k)
            todo.extend(helpers[k][1])
    return out


def all_of(parts: list, negate: bool = False, pos=None) -> A.Expr:
    """`(p0 && p1 && ...)`, or its negation: a whole value's == (or !=) from its parts'."""
    out = parts[0]
    for p in parts[1:]:
        out = A.Binary("&&", out, p, ty=BOOL)
    out = A.Paren(out, ty=BOOL, pos=pos)
    return A.Unary("!", out, ty=BOOL, pos=pos) if negate else out


def note(text: str):
    """A comment a pass adds, so a reader of the port knows why the code looks so."""
    from ..errors import Pos
    from ..lexer import Comment
    return Comment(line_comment(text), Pos(0, 1), True, False)


def copy_expr(e: A.Expr) -> A.Expr:
    """A copy of an expression that still refers to the same variables and functions:
    later passes (rename, WGSL's let/var) know a variable by its symbol's identity."""
    memo: dict = {}
    for n in e.walk():
        for attr in ("sym", "fn"):
            v = getattr(n, attr, None)
            if v is not None and not isinstance(v, str):
                memo[id(v)] = v
    return copy.deepcopy(e, memo)


def falls_off(stmts: list) -> bool:
    """Whether control can reach the end of these statements (conservative: a loop is
    taken to end)."""
    if not stmts:
        return True
    last = stmts[-1]
    if isinstance(last, (A.Return, A.Discard)):
        return False
    if isinstance(last, A.Block):
        return falls_off(last.stmts)
    if isinstance(last, A.If) and last.other is not None:
        return falls_off(as_list(last.then)) or falls_off(as_list(last.other))
    return True


def as_list(s: A.Stmt) -> list:
    return s.stmts if isinstance(s, A.Block) else [s]
