"""Fix the order of evaluation where GLSL defines it and C++ does not.

GLSL evaluates a call's arguments from left to right (GLSL ES 3.00, 6.1.1) and a binary
operator's left operand first; C++ leaves both unspecified, and g++ evaluates
arguments right to left. So `vec2(next(s), next(s))`, with `next` advancing `s`
through an inout parameter, swaps its components in a Blink kernel (found by the Gabor
plate). Where two operands of one call or operator have side effects, every operand up
to the last such one is evaluated into a temporary first, in GLSL's order.
"""
from __future__ import annotations

from .. import ast as A
from ..typecheck import FunctionInfo
from .base import Rewriter


def has_effects(e: A.Expr) -> bool:
    for n in e.walk():
        if isinstance(n, A.Assign) or (isinstance(n, (A.Unary, A.Postfix)) and n.op in ("++", "--")):
            return True
        if isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo) and any(
                q != "in" for q in n.fn.param_quals):
            return True
    return False


class Order(Rewriter):
    def before(self, e):
        operands = None
        if isinstance(e, A.Call) and len(e.args) > 1:
            operands = e.args
        elif isinstance(e, A.Binary) and e.op not in ("&&", "||"):
            operands = [e.left, e.right]
        if operands is None:
            return e
        effects = [i for i, a in enumerate(operands) if has_effects(a)]
        if len(effects) < 2:
            return e
        fixed = [self.temp(self.expr(a), "arg") if i <= effects[-1] else a
                 for i, a in enumerate(operands)]
        if isinstance(e, A.Call):
            e.args = fixed
        else:
            e.left, e.right = fixed
        return e


def run(decls: list, namer) -> list:
    return Order(namer).run(decls)
