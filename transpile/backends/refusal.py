"""A refusal by name as an outcome of its own: a port is right or refused by name,
never emitted wrong. A target whose emit raises a FormaError located in the plate
(fwidth() for Blink, a name the target keeps) refuses the plate; the other targets
still port it. The refusal is committed beside the ports as a golden file of one line,
`PLATE<ext>.refused` (ext: the family's port, `.blink`, `.td.glsl`, `.wgsl`), so
`forma check` can hold it as it holds a port: the same refusal, or a failing row.

A family is a port and the files made from it (Backend.follows: the TD setup script
from the TD shader, the .nk and the Nuke script from the kernel): they are refused with
it, under its one record. An error with no place in the plate (an option naming no
param) or an InternalError (forma's own mistake) is no refusal: it stays an error."""
from __future__ import annotations

from pathlib import Path

from ..errors import FormaError, InternalError
from . import registry
from .common import Options, source_name

SUFFIX = ".refused"


def root(name: str):
    """The Backend heading `name`'s family: its own, or the one it follows."""
    backends = registry()
    return backends[backends[name].follows or name]


def family(name: str) -> list[str]:
    """Every target of `name`'s family, the port first (the registry's order)."""
    head = root(name).name
    return [n for n, b in registry().items() if (b.follows or n) == head]


def record(plate, ports: Path, name: str) -> Path:
    """Where the refusal of `name`'s family for `plate` is committed."""
    return Path(ports) / f"{plate.name}{root(name).ext}{SUFFIX}"


def line(plate, e: FormaError) -> str | None:
    """The refusal as its record holds it, the plate named as its project names it (the
    same text on every machine); None where `e` is no refusal of the plate."""
    if isinstance(e, InternalError) or e.pos is None:
        return None
    if e.file is not None and Path(e.file).resolve() != Path(plate.path).resolve():
        return None
    return FormaError(e.message, source_name(plate), e.pos).headline()


def refusal(name: str, plate, options: Options | None = None) -> str | None:
    """The located line of the refusal of `name`'s family for `plate` (its port's), or
    None where it ports; any other error is raised (memo.py emits the port once)."""
    try:
        root(name).emit(plate, options)
    except FormaError as e:
        why = line(plate, e)
        if why is None:
            raise
        return why
    return None


def of_chain(mp, name: str):
    """(the first pass whose port on `name` is refused by name, its refusal), or None:
    a chain drawn on a target, or its files made of the passes' ports, needs every one."""
    return next(((p, why) for p in mp.passes if (why := refusal(name, p.plate)) is not None),
                None)
