"""`forma check PLATE --mutants N [--seed S]`: would the check see a wrong port?

Each mutant is the plate's tree with one change — an operator swapped, a float
constant nudged, a statement dropped, a swizzle permuted — made on a lowered copy of
its declarations (transpile/passes/base.py), never on text; each target's back end
then writes its port from that tree. The mutant's port is rendered at the plate's
tuples against the canonical render of the unmutated plate, judged as `forma check`
judges (on the stable pixels of the tuple's sensitivity map, harness/sensitivity.py):

  caught              some tuple fails;
  caught by validation the back end refuses it, or its validation or its render fails;
  equivalent          every tuple renders what the unmutated port renders, on the
                      stable pixels (no channel more than 1 level apart): no check
                      could tell it, so it is left out of the share and counted;
  survived            passes, though it renders something else: what the share counts
                      against the check.
"""
from __future__ import annotations

import dataclasses
import random
from dataclasses import dataclass, field

import numpy as np

from transpile import ast as A
from transpile.encode import fmt_float
from transpile.errors import FormaError
from transpile.passes.base import lowered_copy
from transpile.plate import Plate
from transpile.writer import Writer

from . import images, render, sensitivity

SWAPS = {"+": "-", "-": "+", "*": "/", "/": "*", "<": ">", ">": "<", "<=": ">=", ">=": "<=",
         "==": "!=", "!=": "==", "&&": "||", "||": "&&",
         "+=": "-=", "-=": "+=", "*=": "/=", "/=": "*="}
ARITHMETIC = {"*", "/", "*=", "/="}  # swapped only on floats: an int / 0 is undefined
SWIZZLE = set("xyzwrgbastpq")


@dataclass(frozen=True)
class Site:
    kind: str     # operator, constant, statement, swizzle
    index: int    # the site's place among the plate's sites, in walk order
    what: str     # the change, to read
    line: int | None = None  # where in the plate

    def __str__(self) -> str:
        return f"{self.kind} at line {self.line}: {self.what}"


def _float_typed(*exprs) -> bool:
    return all(e.ty is not None and e.ty.scalar == "float" and not e.ty.is_matrix
               and e.ty.array is None for e in exprs)


def _swizzle(e: A.Member) -> bool:
    b = e.base.ty
    return (b is not None and b.is_vector and len(e.name) > 1 and set(e.name) <= SWIZZLE
            and len(set(e.name)) == len(e.name))


def _changes(node, parent) -> list[tuple[str, str]]:
    """(kind, what) for each way this node can be mutated."""
    if isinstance(node, A.Binary) and node.op in SWAPS:
        if node.op in ARITHMETIC and not _float_typed(node.left, node.right):
            return []
        if node.op in ("+", "-") and (node.left.ty is None or node.left.ty.is_matrix):
            return []
        return [("operator", f"{node.op} -> {SWAPS[node.op]}")]
    if isinstance(node, A.Assign) and node.op in SWAPS and _float_typed(node.target, node.value):
        return [("operator", f"{node.op} -> {SWAPS[node.op]}")]
    if isinstance(node, A.Literal) and node.kind == "float":
        return [("constant", f"{node.text} -> {fmt_float(_nudged(node.text))}")]
    if isinstance(node, A.Member) and _swizzle(node):
        return [("swizzle", f".{node.name} -> .{node.name[::-1]}")]
    if isinstance(node, A.ExprStmt) and isinstance(parent, A.Block):
        return [("statement", "dropped")]
    return []


def _nudged(text: str) -> float:
    v = float(text.rstrip("fF"))
    return v * 1.25 if v else 0.25


def _walk(node, parent=None):
    """Every node but a loop's control: a mutated for header or while loop may never
    end, and a GPU driver waits for it (a for body is walked: its counter is the
    header's)."""
    if isinstance(node, (A.While, A.DoWhile)):
        return
    yield node, parent
    for c in ([node.body] if isinstance(node, A.For) else node.children()):
        yield from _walk(c, node)


def _nodes(plate: Plate, decls: list):
    """(node, parent) of the plate's own functions, in order: the kit is the host's."""
    for d in decls:
        if isinstance(d, A.FunctionDef) and d.body is not None and not plate.is_kit(d):
            yield from _walk(d.body, d)


def sites(plate: Plate) -> list[Site]:
    out = []
    for node, parent in _nodes(plate, plate.unit.decls):
        for kind, what in _changes(node, parent):
            out.append(Site(kind, len(out), what, node.pos.line if node.pos else None))
    return out


def mutate(plate: Plate, site: Site) -> Plate:
    """The plate with `site` changed, on a copy of its tree; its source is the mutated
    tree printed, so every cache keyed by the source tells the mutant apart."""
    decls = lowered_copy(plate.unit.decls)
    i = 0
    for node, parent in _nodes(plate, decls):
        for _ in _changes(node, parent):
            if i == site.index:
                _apply(node, parent)
                unit = A.Unit(decls, plate.unit.end_comments)
                return dataclasses.replace(plate, unit=unit, source=Writer().unit(unit))
            i += 1
    raise ValueError(f"{plate.name} has no mutation site {site.index}")


def _apply(node, parent) -> None:
    if isinstance(node, (A.Binary, A.Assign)):
        node.op = SWAPS[node.op]
    elif isinstance(node, A.Literal):
        node.text = fmt_float(_nudged(node.text))
    elif isinstance(node, A.Member):
        node.name = node.name[::-1]
    else:
        parent.stmts.remove(node)


@dataclass
class Tally:
    caught: int = 0
    validation: int = 0
    equivalent: int = 0
    survived: list = field(default_factory=list)  # the sites

    @property
    def judged(self) -> int:
        return self.caught + self.validation + len(self.survived)

    @property
    def share(self) -> float:
        """% of the non-equivalent mutants caught, by the render or by validation."""
        return 100.0 * (self.caught + self.validation) / self.judged if self.judged else 100.0

    def line(self, target: str) -> str:
        return (f"{target:<6} caught {self.share:.1f} % of {self.judged} non-equivalent "
                f"mutants ({self.caught} by the render, {self.validation} by validation or "
                f"refusal); {self.equivalent} equivalent left out; {len(self.survived)} survived")


def choose(plate: Plate, n: int, seed: int) -> list[Site]:
    every = sites(plate)
    return sorted(random.Random(seed).sample(every, min(n, len(every))), key=lambda s: s.index)


def run(checker, plate: Plate, targets: list, n: int, seed: int, limits: dict,
        progress=None) -> dict:
    """{target name: Tally} over `n` mutants of the plate (the same sites for each)."""
    chosen = choose(plate, n, seed)
    tuples = _tuples(plate)
    refs = [_reference(checker, plate, values, t) for values, t in tuples]
    out = {}
    for target in targets:
        tally = out[target.name] = Tally()
        for site in chosen:
            verdict = judge(checker, plate, target, site, tuples, refs, limits)
            if progress:
                progress(target.name, site, verdict)
            if verdict == "survived":
                tally.survived.append(site)
            else:
                setattr(tally, verdict, getattr(tally, verdict) + 1)
    return out


def _tuples(plate: Plate) -> list:
    out = []
    for values in plate.tuples():
        t = values.pop("u_t", 0.0)
        out.append((values, t))
    return out


def _reference(checker, plate: Plate, values: dict, t: float):
    canon, _ = render.render_canonical(plate, values, render.CARD, t, inputs=checker.images(plate))
    return canon, checker.sensitivity(plate, values, t, canon)


def judge(checker, plate: Plate, target, site: Site, tuples: list, refs: list,
          limits: dict) -> str:
    """caught, validation, equivalent or survived."""
    mutant = mutate(plate, site)
    try:
        text = target.emit(mutant)
        target.validate(text, str(target.path(plate)), mutant)
    except FormaError:
        return "validation"
    same = True
    for (values, t), (canon, smap) in zip(tuples, refs):
        if smap.share > sensitivity.MOST_UNSTABLE:
            continue  # a tuple that judges no port judges no mutant either
        try:
            img = _draw(checker, target, mutant, values, t)
        except FormaError:
            return "validation"
        agreement = images.compare(canon, img, where=smap.stable)
        if agreement.failures(limits):
            return "caught"
        if same:
            port = _draw(checker, target, plate, values, t)
            same = not (images.differing(port, img) & smap.stable).any()
    return "equivalent" if same else "survived"


def _draw(checker, target, plate: Plate, values: dict, t: float) -> np.ndarray:
    return target.render(plate, values, render.CARD, t, inputs=checker.images(plate))[0]
