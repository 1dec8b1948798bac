"""Rename identifiers that collide with a target's reserved words, consistently.

A plate may name a variable `local`, `new` or `lerp` (all valid GLSL); in a Blink kernel
each is a keyword or one of Blink's own names. Every declaration of such a name gets a
trailing underscore (more, until free), and every use follows its declaration through
the checker's symbols, so shadowing and overloads stay right. A name in a prefix a port
keeps for its own helpers (forma_, TouchDesigner's TD...) is moved out of it instead
(`forma_mod` -> `plate_forma_mod`): an underscore would leave it in the family.
Struct names and fields are renamed where they are written (the printers print them
from the tree).
"""
from __future__ import annotations

from .. import ast as A
from ..typecheck import FunctionInfo, Symbol

# Every port's helpers and temporaries are named forma_* (passes/base.py's Namer, the
# back ends' helper tables): a plate's own forma_ name would capture their calls.
HELPER_PREFIX = "forma_"
MOVED = "plate_"  # what a name in a kept prefix is moved under


class Reserved:
    """Words a port cannot use for a plate's name, and prefixes it keeps for its own."""

    def __init__(self, words=(), prefixes=()):
        self.words = frozenset(words)
        self.prefixes = tuple(prefixes)

    def __contains__(self, name) -> bool:
        return name in self.words or name.startswith(self.prefixes)

    def prefixed(self, name: str) -> bool:
        return bool(self.prefixes) and name.startswith(self.prefixes)


def helper_names(decls: list, namer) -> dict:
    """Move a plate's forma_ names out of the helpers' family, before any pass makes a
    forma_ name of its own (found by review: a plate's forma_mod took every mod())."""
    return run(decls, Reserved(prefixes=(HELPER_PREFIX,)), namer, structs_too=False)


def run(decls: list, reserved, namer, structs_too: bool = True) -> dict:
    """Rename in place (`reserved`: a set of words, or a Reserved); returns {old name:
    new name} for the record. Struct names and fields are renamed in the tree only, not
    in the types the passes read (`structs_too` is off before lowering: Blink's members
    pass finds a field by its type's name; no helper is a struct, nor named like a field)."""
    renames: dict = {}   # id(Symbol or FunctionInfo) -> new name
    taken = set(namer.taken)
    done = {}
    prefixed = getattr(reserved, "prefixed", lambda name: False)

    def new_name(old: str) -> str:
        if old not in done:
            # `_` alone (WGSL reserves it) cannot take a trailing `_`: WGSL reserves `__` too
            n = MOVED + old if prefixed(old) else "_1" if old == "_" else old + "_"
            while n in taken or n in reserved:
                n += "_"
            taken.add(n)
            done[old] = n
        return done[old]

    nodes = [n for d in decls for n in d.walk()]
    for n in nodes:
        if isinstance(n, (A.Declarator, A.Param)) and n.name in reserved and n.sym is not None:
            renames[id(n.sym)] = new_name(n.name)
        elif isinstance(n, A.FunctionDef) and n.name in reserved:
            renames[id(n.info)] = new_name(n.name)
    for n in nodes:
        if isinstance(n, (A.Declarator, A.Param)) and id(n.sym) in renames:
            n.name = renames[id(n.sym)]
        elif isinstance(n, A.Ident) and isinstance(n.sym, Symbol) and id(n.sym) in renames:
            n.name = renames[id(n.sym)]
        elif isinstance(n, A.FunctionDef) and id(getattr(n, "info", None)) in renames:
            n.name = renames[id(n.info)]
        elif isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo) and id(n.fn) in renames:
            n.name = renames[id(n.fn)]
    if structs_too:
        structs(nodes, reserved, new_name)
    namer.taken |= set(done.values())
    return done


def structs(nodes: list, reserved, new_name) -> None:
    """A struct's name where it is declared, written as a type and called as a
    constructor; a field's where it is declared and read (a member of a struct value)."""
    names = {n.name for n in nodes if isinstance(n, A.StructSpec) and n.name in reserved}
    fields = {x.name for n in nodes if isinstance(n, A.Field) for x in n.names
              if x.name in reserved}
    if not names and not fields:
        return
    for n in nodes:
        if isinstance(n, (A.StructSpec, A.TypeSpec)) and n.name in names:
            n.name = new_name(n.name)
        elif isinstance(n, A.Call) and n.fn == "ctor" and n.name in names:
            n.name = new_name(n.name)
        elif isinstance(n, A.Field):
            for x in n.names:
                if x.name in fields:
                    x.name = new_name(x.name)
        elif (isinstance(n, A.Member) and n.name in fields and n.base.ty is not None
              and n.base.ty.is_struct):
            n.name = new_name(n.name)


def self_initialised(decls: list, namer) -> None:
    """`float t = t + 0.2;` inside a scope with an outer `t`, or `vec4 bg = bg(uv);` with a
    function bg: GLSL's new name begins after its initialiser (ES 3.00 4.2.2), so the
    initialiser reads the outer t or calls bg; C++'s begins at its declarator, so it
    would read the new, uninitialised one, or call a float4. The new variable takes a
    fresh name, at its declaration and every use (found by review; the call, by a
    sweep of public shaders)."""
    nodes = [n for d in decls for n in d.walk()]
    renames = {}
    for n in nodes:
        if isinstance(n, A.Declarator) and n.init is not None and n.sym is not None and any(
                (isinstance(i, A.Ident) and i.name == n.name and i.sym is not n.sym)
                or (isinstance(i, A.Call) and i.name == n.name) for i in n.init.walk()):
            renames[id(n.sym)] = namer.fresh(n.name + "_")
    if not renames:
        return
    for n in nodes:
        if isinstance(n, (A.Declarator, A.Ident)) and id(getattr(n, "sym", None)) in renames:
            n.name = renames[id(n.sym)]
