"""What every back end shares: the port's header, value formatting, and the walk that
prints the reached declarations of a plate in source order through a dialect writer."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

from .. import ast as A
from ..encode import fmt_float, fmt_num, line_comment  # noqa: F401 (back ends take them from here)
from ..errors import FormaError, did_you_mean
from ..passes import samplers, specialise
from ..passes.base import lowered_copy
from ..passes.reach import Reach, reachable
from ..plate import KIT_UNIFORMS, Plate
from ..project import active
from ..writer import Writer
from .target import Interface


@dataclass
class Options:
    """Port-time choices.
    values: params at other values than the published defaults, where a target writes
            a value (TD consts, Blink knob defaults); the check renders tuples this way.
    live:   the params that stay live (TD uniforms, Blink knobs); None is the target's
            default (TD: none, each a const to edit; Blink: all, each a knob).
    bake:   params folded into the code at these values (the rest, when `live` is set).
    off:    features (scene switches) removed from the code."""
    values: dict = field(default_factory=dict)
    live: Optional[frozenset] = None
    bake: dict = field(default_factory=dict)
    off: frozenset = frozenset()

    @property
    def specialised(self) -> bool:
        return self.live is not None or bool(self.bake) or bool(self.off)


@dataclass
class Prepared:
    """A plate's declarations as a port prints them: copied, specialised, reached."""
    decls: list
    reach: Reach
    modes: dict        # param -> const | baked | live
    baked: dict        # param or feature constant -> the value folded in
    features: list     # the plate's features still in the code
    off: list = field(default_factory=list)  # the features switched off, by key
    images: list = field(default_factory=list)  # the plate's image inputs (ImageInput)


def param_modes(plate: Plate, options: Options, default: str) -> dict:
    names = {p.name for p in plate.params}
    for n in list(options.bake) + list(options.live or ()):
        if n not in names:
            raise FormaError(f"{plate.name} has no param '{n}'{did_you_mean(n, names)} "
                             f"(params: {', '.join(sorted(names))})")
    if options.live is not None:
        return {n: "live" if n in options.live else "baked" for n in names}
    return {n: "baked" if n in options.bake else default for n in names}


def prepare(plate: Plate, options: Options, default_mode: str) -> Prepared:
    """Copy the plate's declarations, fold in what is baked or switched off, and find
    what plate() still reaches: once per plate and options (memo.py), shared by every
    target and file, so read-only, as the plate's own tree is."""
    from . import memo
    return memo.recall("prepare", plate, options, lambda: _prepare(plate, options, default_mode),
                       default_mode)


def _prepare(plate: Plate, options: Options, default_mode: str) -> Prepared:
    keys = {f.key: f for f in plate.features}
    for k in options.off:
        if k not in keys:
            raise FormaError(f"{plate.name} has no feature '{k}'{did_you_mean(k, keys)} (features: "
                             f"{', '.join(sorted(keys)) or 'none'})")
    modes = param_modes(plate, options, default_mode)
    baked = {p.name: options.bake.get(p.name, options.values.get(p.name, p.default))
             for p in plate.params if modes[p.name] == "baked"}
    baked.update({keys[k].name: False for k in options.off})
    # only a specialised port changes the tree; the plain one prints the plate's own
    decls = specialise.run(lowered_copy(plate.unit.decls), baked) if baked else plate.unit.decls
    if samplers.needed(decls):  # every target: a Blink kernel has no sampler values
        decls = samplers.run(decls if baked else lowered_copy(decls))
    reach = reachable(A.Unit(decls))
    features = [f for f in plate.features if f.key not in options.off and reach.has_symbol(f.name)]
    return Prepared(decls, reach, modes, baked, features, sorted(options.off), list(plate.images))


def interface(plate: Plate, prep: Prepared, entry: str = "main") -> Interface:
    """The port's interface as a host binds it (target.py)."""
    live = reached_params(plate, prep.reach, prep.modes, "live")
    return Interface(tuple((p.name, p.type.name) for p in live), reads_time(prep.reach),
                     tuple((im.index, im.name) for im in reached_images(plate, prep.reach)),
                     entry)


def check_interface_names(plate: Plate, reserved, target: str, images: bool = True) -> None:
    """A param's, image's or feature's name is what a host shows and binds (the TD
    uniform and Vectors page entry, the Blink knob, the WGSL Params member, the setup
    scripts'), so a port does not rename it: one the target keeps for itself
    (`reserved`, its table's) is refused where it is declared. A plate's other names
    are renamed in the port, and so are images where the port names them itself
    (`images` False)."""
    for what, items in (("param", plate.params), ("image", plate.images if images else []),
                        ("feature", plate.features)):
        for it in items:
            if it.name in reserved:
                raise FormaError(f"{what} '{it.name}' is a name {target} keeps; a {what}'s name "
                                 "is what a host shows, so no port renames it: give it another",
                                 pos=it.decl.declarators[0].pos)


def fmt_range(p) -> str:
    lo, hi = (fmt_num(p.min), fmt_num(p.max))
    return f"{p.label} · live {lo} .. {hi}"


def plate_line(plate: Plate) -> str:
    return f"FORMA — PL. {plate.number} · {plate.title.upper()} — {plate.header['CREDIT']}"


def header_lines(plate: Plate, how: list[str]) -> list[str]:
    """The comment a user reads first: what the plate is, then how to use the port."""
    lines = [plate_line(plate), *plate.header["FORMULA"], *how]
    if "STANDING" in plate.header:
        lines.append(plate.header["STANDING"])
    lines.append(generated_line(plate))
    return [line_comment(l) for l in lines]


def source_name(plate: Plate) -> str:
    """The plate's file as its project names it (shaders/x.glsl), or its own name when
    it lives elsewhere: the same text on every machine."""
    try:
        return plate.path.resolve().relative_to(active().root).as_posix()
    except ValueError:
        return plate.path.name


def generated_line(plate: Plate) -> str:
    return f"Generated by forma from {source_name(plate)}; edit that, not this."


def is_metadata(c) -> bool:
    """Comments that are the canonical file's machinery, not the plate's prose."""
    return c.text.startswith("/*{") or c.text.startswith("// @kit")


def reads_time(reach: Reach) -> bool:
    return reach.has_symbol("u_t")


def body_decls(prep: Prepared) -> list:
    """The declarations a port prints from the plate: everything reached except the
    uniforms and features (a back end declares those its own way) and main()."""
    out = []
    feature_names = {f.name for f in prep.features} | set(prep.baked)
    reach = prep.reach
    for d in prep.decls:
        if isinstance(d, A.VarDecl) and ("uniform" in d.quals or any(
                x.name in feature_names for x in d.declarators)):
            continue
        if isinstance(d, (A.Precision, A.Preproc)):
            continue
        if reach.keeps(d):
            out.append(d)
    return out


class PortWriter(Writer):
    """A writer that leaves the canonical file's metadata comments behind."""

    def lead(self, node):
        kept = [c for c in getattr(node, "comments", []) if not is_metadata(c)]
        if kept != getattr(node, "comments", []):
            node = _Relaid(node, kept)
        super().lead(node)


@dataclass
class _Relaid:
    """A node's layout with some comments left out (the tree itself is not changed)."""
    node: object
    comments: list

    @property
    def blank(self):
        return self.node.blank

    @property
    def gap(self):
        return self.node.gap and bool(self.comments)


def kit_value(plate: Plate, name: str):
    """The value a kit uniform has on the page, for targets that bake it in."""
    return kit_values(plate)[name]


def kit_values(plate: Plate) -> dict:
    """Every kit uniform's value on the page (the palette file read once)."""
    pal = plate.palette()
    return {"u_phase": plate.header["PHASE"], "u_pal_a": pal["A"], "u_pal_b": pal["B"],
            "u_pal_c": pal["C"], "u_pal_d": pal["D"]}


def kit_constants(plate: Plate, names: list[str]) -> list[tuple]:
    """(note before, name, value, trailing note) for each kit uniform a target writes as
    a value: the grid phase and the palette of the plate's order."""
    out = []
    if "u_phase" in names:
        out.append((None, "u_phase", plate.header["PHASE"], "// this plate's own grid phase, 0..1"))
    pal = [n for n in names if n.startswith("u_pal_")]
    for i, n in enumerate(pal):
        out.append((line_comment(plate.palette()["NOTE"]) if i == 0 else None, n, kit_value(plate, n), None))
    return out


def reached_kit_uniforms(reach: Reach) -> list[str]:
    return [n for n in KIT_UNIFORMS if reach.has_symbol(n)]


def wrapped(text: str) -> list[str]:
    """A long line of a port's header as lines a reader need not scroll."""
    import textwrap
    return textwrap.wrap(text, 76, break_long_words=False, break_on_hyphens=False)


def input_list(images: list) -> str:
    """The header's list of image inputs: index, label, and whether it repeats."""
    return "; ".join(f"{im.index}: {im.label}" + (" (repeats)" if im.wrap == "repeat" else "")
                     for im in images)


def reached_images(plate: Plate, reach: Reach) -> list:
    """The image inputs plate() reads (each keeps its index: the host's input number)."""
    return [im for im in plate.images if reach.has_symbol(im.name)]


def reached_params(plate: Plate, reach: Reach, modes: dict | None = None, mode: str | None = None) -> list:
    return [p for p in plate.params if reach.has_symbol(p.name)
            and (mode is None or modes[p.name] == mode)]


def baked_line(prep: Prepared) -> list[str]:
    """The header line that says what was folded in, so a reader knows the port's
    values are not the live ones."""
    params = [f"{n} = {fmt_num(v)}" for n, v in prep.baked.items() if not isinstance(v, bool)]
    out = []
    if params:
        out.append("Specialised: baked into the code (not adjustable here): " + ", ".join(params) + ".")
    if prep.off:
        out.append("Switched off, its code removed: " + ", ".join(prep.off) + ".")
    return out

