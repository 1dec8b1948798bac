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
from ....passes.base import is_simple, root_symbol
from ....passes.sequence import Sequence
from ....typecheck import FunctionInfo
from ....unsequenced import function_effects


def needs_once(n) -> bool:
    if isinstance(n, A.Member) and n.base.ty is not None and n.base.ty.is_vector \
            and len(n.name) > 1 and not is_simple(n.base):
        return True
    return isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo) and n.ty is not None \
        and (n.ty.is_struct or n.ty.is_matrix)


class Conditional(Sequence):
    def __init__(self, namer, table, reads: dict):
        super().__init__(namer, table)
        self.reads = reads  # id(FunctionInfo) -> the file-scope variables it reads, through its calls

    def effect(self, n) -> bool:
        return super().effect(n) or needs_once(n)

    def copied(self, call: A.Call, arg) -> bool:
        """Also a file-scope variable passed to a function that reads it: process()
        makes it a reference the callee is given too (lowering/per_pixel.py), and
        GLSL's copy in and out keeps the callee's read of it the value before the call."""
        if super().copied(call, arg):
            return True
        sym = root_symbol(arg)
        return isinstance(call.fn, FunctionInfo) and sym is not None and \
            sym.kind == "global" and id(sym) in self.reads.get(id(call.fn), ())


def run(decls: list, namer, table) -> list:
    reads = {k: fx.reads for k, fx in function_effects(A.Unit(decls)).items()}
    return Conditional(namer, table, reads).run(decls)
