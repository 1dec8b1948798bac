"""Compose plates into one GLSL ES 3.00 unit, as a page that shows several at once would.

The kit goes in once; each plate's own declarations follow, its `plate()` renamed
`plate_<name>`; a `main()` calls every entry. A declaration that two plates make
identically (the same param, the same helper: a plate composed with itself) is
shared. The same name declared differently is a clash, reported with both places —
never resolved by guessing which one was meant.
"""
from __future__ import annotations

from dataclasses import dataclass

from . import ast as A
from .errors import FormaError
from .passes.base import lowered_copy
from .plate import Plate, kit_text
from .writer import Writer

HEAD = "#version 300 es\nprecision highp float;\nprecision highp int;\n\n"


@dataclass
class Clash:
    name: str
    first: str    # file:line
    second: str

    def __str__(self) -> str:
        return f"{self.second}: error: '{self.name}' clashes with the declaration at {self.first}"


def names(d) -> list[str]:
    if isinstance(d, A.FunctionDef):
        return [d.name + "(" + ",".join(p.type.name for p in d.params) + ")"]
    if isinstance(d, A.VarDecl):
        out = [x.name for x in d.declarators]
        if d.type.struct is not None:
            out.append("struct " + d.type.struct.name)
        return out
    return []


def text_of(d) -> str:
    """What two copies of a declaration must agree on: its code, and for a param or a
    feature its metadata too (one shared uniform cannot have two defaults)."""
    w = Writer()
    d = lowered_copy([d])[0]
    keep_trailing = isinstance(d, A.VarDecl) and ("uniform" in d.quals or "const" in d.quals)
    for n in d.walk():
        for attr in ("comments", "trailing"):
            if hasattr(n, attr) and not (attr == "trailing" and n is d and keep_trailing):
                setattr(n, attr, [])
    w.decl(d)
    return w.text()


def compose(plates: list[Plate]) -> tuple[str, list[Clash]]:
    seen: dict = {}        # name -> (code, where)
    body: list[str] = []
    clashes: list[Clash] = []
    entries: list[str] = []
    for plate in plates:
        entry = f"plate_{plate.name}"
        for d in lowered_copy(plate.unit.decls):
            if plate.is_kit(d) or isinstance(d, (A.Precision, A.Preproc)):
                continue
            if isinstance(d, A.FunctionDef) and d.name == "plate":
                d.name = entry
            where = f"{plate.path}:{d.pos.line}"
            code = text_of(d)
            fresh = []
            for n in names(d):
                if n in seen and seen[n][0] != code:
                    clashes.append(Clash(n.split("(")[0], seen[n][1], where))
                elif n not in seen:
                    seen[n] = (code, where)
                    fresh.append(n)
            if fresh:
                body.append(code)
        if entry not in entries:
            entries.append(entry)
    mix = " + ".join(f"{e}(uv)" for e in entries)
    main = ("out vec4 fragColor;\nvoid main(){\n"
            "    vec2 uv = vec2(gl_FragCoord.x / u_res.x, 1.0 - gl_FragCoord.y / u_res.y);\n"
            f"    fragColor = vec4(({mix}) / {float(len(entries))!r}, 1.0);\n}}\n")
    head = kit_text("head")
    return HEAD + head + "\n" + "\n".join(body) + "\n" + main, clashes


def check_composition(plates: list[Plate], file: str = "<composition>") -> str:
    """The composed text, validated by our front end and glslang; clashes are errors."""
    from . import glslang
    from .parser import parse
    from .typecheck import check
    text, clashes = compose(plates)
    if clashes:
        raise FormaError("; ".join(str(c) for c in clashes))
    check(parse(text))
    glslang.check_es(text, file)
    return text
