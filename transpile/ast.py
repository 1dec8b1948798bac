"""The one typed AST every stage shares.

Positions and the checker's types are left out of equality, so a print -> reparse
round trip compares structure, names, literals and comments, not where they stood.
Comments are part of the tree: `comments` stand before a node, `trailing` after it on
its last line; `blank` records an empty line before it, so a port keeps the plate's
paragraphs.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass, field, fields
from typing import Any, Iterator, Optional

from .errors import Pos
from .types import Type

_IMMUTABLE = {str, int, float, bool, type(None), Pos, Type}


def _meta(default: Any = None) -> Any:
    return field(default=default, compare=False, repr=False, kw_only=True)


@dataclass
class Node:
    pos: Optional[Pos] = field(default=None, compare=False, repr=False, kw_only=True)

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        _NODES.add(cls)

    def __deepcopy__(self, memo: dict) -> "Node":
        return plain_deepcopy(self, memo)

    def children(self) -> Iterator["Node"]:
        return iter(_kids(self))

    def walk(self) -> Iterator["Node"]:
        """Every node below and including this one, in pre-order. A node's children are
        read when it is reached, after the caller has seen it (as a recursive walk reads
        them), on an explicit stack: nested generators cost a frame a level."""
        stack = [self]
        pop, push, extend = stack.pop, stack.append, stack.extend
        nodes, backwards = _NODES, _BACKWARDS
        while stack:
            n = pop()
            yield n
            # _kids(n) pushed last first, inline: this loop is most of every pass's time
            # (a call to _kids instead: a whole emit of the bulb 6 % slower, measured)
            d, cls = n.__dict__, type(n)
            names = backwards.get(cls)
            if names is None:  # not `or`: a leaf's is (), and empty
                names = _backwards(cls)
            for name in names:
                v = d[name]
                t = type(v)
                if t in nodes:
                    push(v)
                elif t is list:
                    if v:
                        extend([x for x in reversed(v) if type(x) in nodes])
                elif t is not str and t not in _IMMUTABLE and isinstance(v, (Node, list)):
                    extend(reversed([v] if isinstance(v, Node) else
                                    [x for x in v if isinstance(x, Node)]))


def plain_deepcopy(obj, memo: dict):
    """copy.deepcopy of an object that is its __dict__ (a node, a Symbol), without the
    generic reduce: a lowering copies whole trees, and Pos and Type values are
    immutable, so shared."""
    new = object.__new__(type(obj))
    memo[id(obj)] = new
    memo.setdefault(id(memo), []).append(obj)
    new.__dict__.update({k: _copied(v, memo) for k, v in obj.__dict__.items()})
    return new


def _copied(v, memo: dict):
    """A deep copy of one field's value: immutable values shared, lists and nodes copied
    once each (memo), anything else (a Symbol, a FunctionInfo) by copy.deepcopy."""
    if type(v) in _IMMUTABLE:
        return v
    got = memo.get(id(v), memo)
    if got is not memo:
        return got
    t = type(v)
    if t is list:
        out = []
        memo[id(v)] = out
        memo.setdefault(id(memo), []).append(v)  # kept alive while the copy runs, as deepcopy does
        out.extend(_copied(x, memo) for x in v)
        return out
    plain = _PLAIN.get(t)
    if plain is None:
        plain = _PLAIN[t] = getattr(t, "__deepcopy__", None) in (Node.__deepcopy__, plain_deepcopy)
    # what copy.deepcopy would call, called: its dispatch was a third of a tree's copy
    return plain_deepcopy(v, memo) if plain else copy.deepcopy(v, memo)


_PLAIN: dict = {}  # type -> whether its deep copy is plain_deepcopy (a node, a Symbol)


def children(node: "Node") -> list:
    """A node's child nodes, in field order (what walk() visits below it)."""
    return _kids(node)


def _kids(node: "Node") -> list:
    out = []
    d = node.__dict__
    cls = type(node)
    names = _HOLDERS.get(cls)
    for name in names if names is not None else holder_fields(cls):
        v = d[name]
        t = type(v)
        if t in _NODES:
            out.append(v)
        elif t is list:
            out.extend([x for x in v if type(x) in _NODES])
        elif t is not str and t not in _IMMUTABLE and isinstance(v, (Node, list)):
            out.extend([v] if isinstance(v, Node) else [x for x in v if isinstance(x, Node)])
    return out


_FIELDS: dict = {}
_NODES: set = {Node}  # every Node class (Node.__init_subclass__): a type test, not isinstance


_HOLDERS: dict = {}
_LEAF_TYPES = {"str", "bool", "int", "float", "Optional[str]", "Optional[bool]"}


_BACKWARDS: dict = {}  # holder_fields, last first (walk's stack)


def _backwards(cls) -> tuple:
    _BACKWARDS[cls] = tuple(reversed(holder_fields(cls)))
    return _BACKWARDS[cls]


def holder_fields(cls) -> tuple:
    """The tree fields that may hold a node (not one declared a string or a flag)."""
    if cls not in _HOLDERS:
        _HOLDERS[cls] = tuple(f.name for f in fields(cls) if f.compare and str(f.type) not in _LEAF_TYPES)
    return _HOLDERS[cls]


def tree_fields(cls) -> tuple:
    """The fields that hold the tree (not positions or types), once per class."""
    if cls not in _FIELDS:
        _FIELDS[cls] = tuple(f.name for f in fields(cls) if f.compare)
    return _FIELDS[cls]


@dataclass
class Layout:
    """What a reader sees around a statement or declaration."""
    comments: list = field(default_factory=list, kw_only=True)   # Comment before
    trailing: list = field(default_factory=list, kw_only=True)   # Comment after, same line
    blank: bool = field(default=False, kw_only=True)
    gap: bool = field(default=False, kw_only=True)   # empty line after the comments


# ---- types ---------------------------------------------------------------------------

@dataclass
class TypeSpec(Node):
    name: str                            # float, vec3, a struct's name, ...
    array: Optional["Expr"] = None       # float[3] written on the type
    unsized_array: bool = False          # float[] (array constructors)
    struct: Optional["StructSpec"] = None  # struct S { ... } written in place


@dataclass
class Field(Node):
    type: TypeSpec
    names: list                          # [Declarator] without initialisers
    comments: list = field(default_factory=list)
    trailing: list = field(default_factory=list)
    precision: Optional[str] = None      # highp / mediump / lowp, as written


@dataclass
class StructSpec(Node):
    name: str
    fields: list                         # [Field]


# ---- expressions ---------------------------------------------------------------------

@dataclass
class Expr(Node):
    ty: Any = _meta()                    # set by the type checker
    const: bool = _meta(False)           # a constant expression (glslang folds these)
    # the comment the plate wrote after it on its line, as an argument of a call
    # (`0.2126,  // red`): printed beside it, the call's arguments a line each
    after: list = field(default_factory=list, compare=False, repr=False, kw_only=True)


@dataclass
class Literal(Expr):
    kind: str                            # float, int, uint, bool
    text: str                            # as written; printers keep it


@dataclass
class Ident(Expr):
    name: str
    sym: Any = _meta()                   # the declaration it resolves to


@dataclass
class Binary(Expr):
    op: str
    left: Expr
    right: Expr
    wrap: bool = False                   # the operator began a new line in the source


@dataclass
class Unary(Expr):
    op: str                              # - + ! ~ ++ -- (prefix)
    operand: Expr


@dataclass
class Postfix(Expr):
    op: str                              # ++ --
    operand: Expr


@dataclass
class Assign(Expr):
    op: str                              # = += -= ...
    target: Expr
    value: Expr


@dataclass
class Ternary(Expr):
    cond: Expr
    then: Expr
    other: Expr


@dataclass
class Call(Expr):
    name: str                            # function, builtin or constructor type name
    args: list
    array_ctor: Optional[TypeSpec] = None  # float[3](...) / float[](...)
    fn: Any = _meta()                    # resolved FunctionDef, "builtin" or "ctor"
    builtin: Optional[str] = _meta()     # the GLSL builtin a renamed call stands for


@dataclass
class Member(Expr):
    base: Expr
    name: str                            # a struct field or a swizzle


@dataclass
class Index(Expr):
    base: Expr
    index: Expr


@dataclass
class Method(Expr):
    base: Expr
    name: str                            # only .length() exists in ES 3.00


@dataclass
class Paren(Expr):
    """Parentheses as written: kept so a port reads like the plate."""
    inner: Expr


@dataclass
class Comma(Expr):
    left: Expr
    right: Expr


# ---- declarations --------------------------------------------------------------------

@dataclass
class Declarator(Node):
    name: str
    array: Optional[Expr] = None
    init: Optional[Expr] = None
    sym: Any = _meta()
    unsized: bool = False                # `float a[] = ...`: the checker sizes it (array)


@dataclass
class VarDecl(Layout, Node):
    quals: list                          # storage, precision, layout(...) as written
    type: TypeSpec
    declarators: list                    # [Declarator]; empty for a bare struct


@dataclass
class Param(Node):
    quals: list                          # in / out / inout / const / precision
    type: TypeSpec
    name: Optional[str] = None
    array: Optional[Expr] = None
    sym: Any = _meta()


@dataclass
class FunctionDef(Layout, Node):
    ret: TypeSpec
    name: str
    params: list                         # [Param]
    body: Optional["Block"] = None       # None for a prototype
    ret_quals: list = field(default_factory=list)


@dataclass
class Precision(Layout, Node):
    precision: str
    type: TypeSpec


@dataclass
class Preproc(Layout, Node):
    text: str


@dataclass
class Unit(Node):
    decls: list
    end_comments: list = field(default_factory=list)


# ---- statements ----------------------------------------------------------------------

@dataclass
class Stmt(Layout, Node):
    pass


@dataclass
class Block(Stmt):
    stmts: list
    inline: bool = False                 # written on one line, and printable so (one_line)
    end_comments: list = field(default_factory=list)


def one_line(stmts: list) -> bool:
    """Statements a block can keep on one line: simple ones without comments. The parser
    marks a block inline only then, so what it prints on several lines reparses the same."""
    simple = (ExprStmt, DeclStmt, Return, Break, Continue, Discard, Empty)
    return all(isinstance(s, simple) and not s.comments and not s.trailing for s in stmts)


@dataclass
class DeclStmt(Stmt):
    decl: VarDecl


@dataclass
class ExprStmt(Stmt):
    expr: Expr


@dataclass
class If(Stmt):
    cond: Expr
    then: Stmt
    other: Optional[Stmt] = None
    same_line: bool = False              # `if (c) stmt;` on one line


@dataclass
class For(Stmt):
    init: Optional[Stmt]
    cond: Optional[Expr]
    step: Optional[Expr]
    body: Stmt
    same_line: bool = False


@dataclass
class While(Stmt):
    cond: Expr
    body: Stmt
    same_line: bool = False


@dataclass
class DoWhile(Stmt):
    body: Stmt
    cond: Expr


@dataclass
class Return(Stmt):
    value: Optional[Expr] = None


@dataclass
class Break(Stmt):
    pass


@dataclass
class Continue(Stmt):
    pass


@dataclass
class Discard(Stmt):
    pass


@dataclass
class Switch(Stmt):
    expr: Expr
    body: Block


@dataclass
class Case(Stmt):
    value: Optional[Expr] = None         # None is `default:`


@dataclass
class Empty(Stmt):
    pass
