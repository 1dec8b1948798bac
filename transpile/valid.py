"""The validation stage between lowering and writing (naga's `valid/`).

A lowered tree is re-checked before a writer prints it: every expression still has a
type (a pass that built a node and forgot its type is caught here, not by a C++ or
WGSL compiler three steps later), and the target's own rules hold — what its lowering
promised its writer (Blink: no multi-component swizzle, one exit a function; WGSL:
every ?: became select or an if, assignments only as statements, a default in every
switch). A rule is a function of a node returning what is wrong with it, or None; a
broken rule is a bug in forma, reported as an internal error at the node.
"""
from __future__ import annotations

from typing import Callable, Iterable, Optional

from . import ast as A
from .errors import InternalError

Rule = Callable[[A.Node], Optional[str]]


def typed(n: A.Node) -> Optional[str]:
    if isinstance(n, A.Expr) and n.ty is None:
        return f"an untyped {type(n).__name__}"
    return None


def check(decls: list, rules: Iterable[Rule], target: str) -> list:
    """`decls` if every node keeps every rule (and `typed`); else an internal error."""
    rules = [typed, *rules]
    for d in decls:
        for n in d.walk():
            for rule in rules:
                why = rule(n)
                if why is not None:
                    raise InternalError(f"internal error: the tree lowered for {target} has {why} "
                                     "(a bug in forma's lowering; please report it)", pos=n.pos)
    return decls
