"""The hit distance as an output (an AOV), for the harness's measurements; never a port.

A marched plate names the function that returns where its ray stopped (header
QUALITY.DEPTH; the bulb's is bulb_march: the distance along the ray at a hit, -1 at a
miss). This pass keeps the value of every call plate() makes to it and makes plate()
return that value in all three channels instead of the colour, so a render of the
result is the depth map: -1 where the ray missed or the march never ran. The shading
after the march is dead code then, and each compiler drops it.
"""
from __future__ import annotations

from dataclasses import fields

from .. import ast as A
from ..errors import FormaError
from ..parser import parse

KEEP = "forma_keep"
DEPTH = "forma_depth"
_SNIPPET = f"""
// harness only: hands a value back unchanged and keeps a copy of it
float {KEEP}(float x, out float kept){{ kept = x; return x; }}
void forma_snippet(){{
    float {DEPTH} = -1.0;
    return vec3({DEPTH});
}}
"""


def run(decls: list, function: str) -> list:
    """`decls` (a copy: it is changed) with plate() returning the depth map."""
    names = [d.name for d in decls if isinstance(d, A.FunctionDef) and d.body is not None]
    if function not in names:
        raise FormaError(f"QUALITY.DEPTH names '{function}', which is not a function of the plate")
    keep, snippet = parse(_SNIPPET).decls
    local, ret = snippet.body.stmts
    plate = next(d for d in decls if isinstance(d, A.FunctionDef) and d.name == "plate"
                 and d.body is not None)
    if _wrap_calls(plate.body, function) == 0:
        raise FormaError(f"plate() never calls '{function}', so it has no depth to give")
    _replace_returns(plate.body, ret)
    plate.body.stmts.insert(0, local)
    decls.insert(decls.index(plate), keep)
    return decls


def _wrap_calls(node, function: str) -> int:
    """Every call `f(...)` under `node` becomes `forma_keep(f(...), forma_depth)`."""
    count = 0
    for f in fields(node):
        if not f.compare:
            continue
        v = getattr(node, f.name)
        items = v if isinstance(v, list) else [v]
        for i, x in enumerate(items):
            if not isinstance(x, A.Node):
                continue
            count += _wrap_calls(x, function)
            if isinstance(x, A.Call) and x.name == function:
                wrapped = A.Call(KEEP, [x, A.Ident(DEPTH)], pos=x.pos)
                if isinstance(v, list):
                    v[i] = wrapped
                else:
                    setattr(node, f.name, wrapped)
                count += 1
    return count


def _replace_returns(node, ret: A.Return):
    """Every `return colour;` becomes `return vec3(forma_depth);`."""
    for f in fields(node):
        if not f.compare:
            continue
        v = getattr(node, f.name)
        items = v if isinstance(v, list) else [v]
        for i, x in enumerate(items):
            if isinstance(x, A.Return):
                r = A.Return(ret.value, pos=x.pos, comments=x.comments, blank=x.blank)
                if isinstance(v, list):
                    v[i] = r
                else:
                    setattr(node, f.name, r)
            elif isinstance(x, A.Node):
                _replace_returns(x, ret)
