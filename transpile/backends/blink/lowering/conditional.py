"""passes/sequence.py, for Blink, also for what a later pass evaluates once into a
temporary: a multi-component swizzle of an expression (passes/swizzle.py reads its
components from a temporary) and a call returning a struct or matrix (members.py: its
leaves come back through out parameters). Inside ?:, the right of && / || or a loop
condition no statement can stand before it, so there the ?: or && / || becomes ifs (one
side evaluated, as GLSL evaluates it) and a loop's test moves into its body, as for an
assignment used as a value; elsewhere nothing changes.
"""
from __future__ import annotations

from .... import ast as A
from ....passes.base import is_simple
from ....passes.sequence import Sequence
from ....typecheck import FunctionInfo


def needs_once(n) -> bool:
    if isinstance(n, A.Member) and n.base.ty is not None and n.base.ty.is_vector \
            and len(n.name) > 1 and not is_simple(n.base):
        return True
    return isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo) and n.ty is not None \
        and (n.ty.is_struct or n.ty.is_matrix)


class Conditional(Sequence):
    def effect(self, n) -> bool:
        return super().effect(n) or needs_once(n)


def run(decls: list, namer, table) -> list:
    return Conditional(namer, table).run(decls)
