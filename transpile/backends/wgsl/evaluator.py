"""What naga's constant evaluator cannot evaluate, and the two places that matters.

1. File-scope values. A WGSL module's `const` and `var<private>` initialisers are constant expressions (W 7.2,
7.3), and naga's constant evaluator carries only some builtins (table.CONST_BUILTINS)
and no function call. A GLSL file-scope initialiser outside that set
(`const vec3 C = mix(a, b, 0.5);`, or one reading such a constant) is declared as a
`var<private>` without one, and set by `forma_globals()` as each pixel starts, in the
plate's order: GLSL gives every invocation its own file-scope variables, and a const's
value is the same whenever it is computed. None sizes an array (the front end folds
array sizes of integer arithmetic only); a switch case labelled by one is refused by
name, as WGSL's selectors are constant expressions.

2. A call of a builtin outside that set whose arguments are all abstract (literals,
operators on them: `smoothstep(0.0, 1.0, 0.25)`): naga leaves its result abstract,
and refuses an abstract value at run time ("Abstract types may only appear in constant
expressions"). Its first argument is converted to its type, `f32(0.0)`, which gives
the call a concrete overload (W 15.1: the rest convert to match).
"""
from __future__ import annotations

from ... import ast as A
from ...passes.base import copy_expr, refuse
from ...typecheck import FunctionInfo
from ...types import Type
from . import table


def evaluable(e: A.Expr, deferred: set) -> bool:
    """naga evaluates `e` when compiling: builtins of its set, constructors, operators,
    and constants that are themselves evaluable."""
    for n in e.walk():
        if isinstance(n, A.Call):
            if isinstance(n.fn, FunctionInfo) or n.fn == "helper":
                return False
            if n.fn == "builtin" and n.name not in table.CONST_BUILTINS:
                return False
        if isinstance(n, A.Ident) and id(n.sym) in deferred:
            return False
    return True


def file_scope(decls: list) -> list:
    """Mark each file-scope declarator whose initialiser naga cannot evaluate
    (`deferred`), in order; the marked ones, for forma_globals()."""
    deferred, out = set(), []
    for d in decls:
        if not isinstance(d, A.VarDecl):
            continue
        for x in d.declarators:
            if x.init is not None and not evaluable(x.init, deferred):
                x.deferred = True
                deferred.add(id(x.sym))
                out.append(x)
    for d in decls:
        for n in d.walk():  # a case's selector is a constant expression (W 9.4.3)
            if isinstance(n, A.Case) and n.value is not None and not evaluable(n.value, deferred):
                raise refuse(n.value, table.CONST_REFUSED["case"], table.NAME)
    return out


def abstract(e: A.Expr) -> bool:
    """WGSL types `e` as an abstract int or float: a literal without a suffix, and
    operators, evaluable builtins and selects of them (every constructor names its type;
    one concrete operand makes the whole concrete)."""
    if e.ty is None or not e.ty.is_scalar or e.ty.scalar not in ("int", "float"):
        return False
    if isinstance(e, A.Literal):
        return e.kind in ("int", "float")
    if isinstance(e, A.Paren):
        return abstract(e.inner)
    if isinstance(e, A.Unary):
        return abstract(e.operand)
    if isinstance(e, A.Binary):
        return abstract(e.left) and abstract(e.right)
    if isinstance(e, A.Ternary):
        return literal_only(e.cond) and abstract(e.then) and abstract(e.other)
    if isinstance(e, A.Call) and e.fn == "builtin" and e.name in table.CONST_BUILTINS:
        return all(abstract(a) or literal_only(a) for a in e.args) and any(
            abstract(a) for a in e.args)
    return False


def literal_only(e: A.Expr) -> bool:
    """Literals and what naga computes of them alone (a bool select's condition)."""
    return all(isinstance(n, (A.Literal, A.Paren, A.Unary, A.Binary)) or (
        isinstance(n, A.Call) and n.fn == "builtin" and n.name in table.CONST_BUILTINS)
        for n in e.walk())


def concrete_arguments(decls: list) -> None:
    """A builtin naga evaluates only at run time, called on abstract arguments alone:
    its first argument converted to its type."""
    for d in decls:
        for n in d.walk():
            if isinstance(n, A.Call) and n.fn == "builtin" and n.args and \
                    n.name not in table.CONST_BUILTINS and all(abstract(a) for a in n.args):
                a = n.args[0]
                n.args[0] = A.Call(a.ty.name, [a], ty=Type(a.ty.name), fn="ctor", pos=a.pos)


def flat_constructors(decls: list) -> None:
    """vec3(vec2(a, b), c) -> vec3(a, b, c), where the inner vector is of the same scalar
    and its own components or a literal splatted: naga 29's constant evaluator panics
    (constant_evaluator.rs:3510, "entered unreachable code") on select() of a constant
    vector built of a vector, which aborted the process; the value is the same."""
    ctors = [n for d in decls for n in d.walk() if isinstance(n, A.Call) and n.fn == "ctor"
             and n.array_ctor is None and n.ty is not None and n.ty.is_vector and len(n.args) > 1]
    for n in reversed(ctors):  # the innermost first: vec4(vec3(vec2(a, b), c), d) flattens
        n.args = [x for a in n.args for x in spliced(a, n.ty.scalar)]


def spliced(a: A.Expr, scalar: str) -> list:
    if not (isinstance(a, A.Call) and a.fn == "ctor" and a.array_ctor is None and
            a.ty is not None and a.ty.is_vector and a.ty.scalar == scalar and
            all(x.ty is not None and x.ty.is_scalar for x in a.args)):
        return [a]
    if len(a.args) == a.ty.size:
        return list(a.args)
    if len(a.args) == 1 and isinstance(a.args[0], A.Literal):
        return [copy_expr(a.args[0]) for _ in range(a.ty.size)]
    return [a]
