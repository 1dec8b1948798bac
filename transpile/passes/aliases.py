"""A builtin a target takes as another builtin (its table's ALIASES): GLSL's `round` as
`roundEven` on Blink, where the GLSL builtin leaves a choice to the implementation and
the target's own function of that name makes another one than the page's engines do.
The call keeps what it was in `builtin`; the target's builtin table then carries the
other name as it carries it anywhere (a helper, a vector a component at a time).
"""
from __future__ import annotations

from .. import ast as A


def run(decls: list, aliases: dict) -> list:
    for d in decls:
        for n in d.walk():
            if isinstance(n, A.Call) and n.fn == "builtin" and n.name in aliases:
                n.builtin = n.builtin or n.name
                n.name = aliases[n.name]
    return decls
