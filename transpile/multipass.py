"""A multipass plate: a manifest (NAME.passes.json, transpile/schema/passes.schema.json)
and one ordinary plate per pass beside it, each pass reading its channels as image
inputs. Frame f runs every pass in the manifest's order at u_t = f / FPS; a channel
reads this frame's output of an earlier pass, or the previous frame's output of any
pass (itself included: feedback), or one of the check's generated images.

Loading checks what the schema cannot: each pass's channels are its plate's image
inputs in their order, every pass a channel names exists, and "this" frame names an
earlier pass only (a later one has not run yet)."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from .errors import FormaError, Pos

SUFFIX = ".passes.json"
# a chain's own files beside its passes' ports, by their ending, and the target (as
# --target names it) each is: harness/chain_files.py writes and checks them
CHAIN_FILES = {".passes.td.py": "tdsetup", ".passes.nuke.py": "nukesetup", ".passes.nk": "nk"}
DEFAULT_TIMES = [0.0, 0.25]
# the targets whose port of a pass plate opens with the chain's order_header: a WGSL
# module is all a host has of a pass (TD and Nuke have the chain's own network files)
HEADED = ("wgsl",)


def headed(target: str, text: str, header: str) -> str:
    """A target's port of a plate as written: a pass plate's WGSL under its chains'
    header (headers below), every other port as emitted."""
    return header + text if target in HEADED else text


@dataclass
class Channel:
    input: str                 # the pass plate's sampler
    source: str                # "pass" or "image"
    name: str                  # the pass read, or the generated image's name
    previous: bool = False     # the pass's output of the previous frame


@dataclass
class Pass:
    name: str
    plate: object              # transpile.plate.Plate
    channels: list             # [Channel], the plate's image inputs in order
    host: str = ""


@dataclass
class Multipass:
    path: Path
    doc: dict
    passes: list = field(default_factory=list)

    @property
    def name(self) -> str:
        return self.path.name[:-len(SUFFIX)]

    @property
    def fps(self) -> int:
        return self.doc["FPS"]

    @property
    def output(self) -> str:
        return self.doc["OUTPUT"]

    @property
    def times(self) -> list:
        return list(self.doc.get("TIMES", DEFAULT_TIMES))

    @property
    def feedback(self) -> bool:
        """Whether any channel reads a previous frame: then a frame depends on all before it."""
        return any(c.previous for p in self.passes for c in p.channels)

    @property
    def read(self) -> set:
        """The passes some channel reads (this frame or the previous): the others draw
        nothing another pass sees."""
        return {c.name for p in self.passes for c in p.channels if c.source == "pass"}

    def get(self, name: str) -> Pass:
        return next(p for p in self.passes if p.name == name)


def is_manifest(path: Path | str) -> bool:
    return str(path).endswith(SUFFIX)


def load(path: Path | str) -> Multipass:
    from .importers import formats
    from .plate import load_plate, read_source
    path = Path(path)
    if not is_manifest(path):
        raise FormaError(f"a multipass plate's manifest is named NAME{SUFFIX}", str(path))
    text = read_source(path)
    doc, where = formats.load(text, str(path), "passes", "a multipass manifest")
    mp = Multipass(path, doc)
    seen: list = []
    names = [p["NAME"] for p in doc["PASSES"]]
    for i, p in enumerate(doc["PASSES"]):
        at = where("PASSES", i, "NAME")
        if p["NAME"] in seen:
            raise FormaError(f"pass {p['NAME']} is named twice", str(path), at, text)
        plate = load_plate(path.parent / p["PLATE"])
        channels = [_channel(c, seen, names, p["NAME"], str(path), where("PASSES", i, "CHANNELS", k),
                             text) for k, c in enumerate(p["CHANNELS"])]
        inputs = [im.name for im in plate.images]
        if [c.input for c in channels] != inputs:
            raise FormaError(f"pass {p['NAME']}'s CHANNELS are {[c.input for c in channels]}, but "
                             f"its plate {p['PLATE']} reads the image inputs {inputs}, in that "
                             "order", str(path), where("PASSES", i, "CHANNELS"), text)
        seen.append(p["NAME"])
        mp.passes.append(Pass(p["NAME"], plate, channels, p.get("HOST", "")))
    if doc["OUTPUT"] not in names:
        raise FormaError(f"OUTPUT {doc['OUTPUT']} is none of the passes {names}", str(path),
                         where("OUTPUT"), text)
    return mp


def _channel(c: dict, seen: list, names: list, me: str, file: str, at: Pos, text: str) -> Channel:
    if "IMAGE" in c:
        return Channel(c["INPUT"], "image", c["IMAGE"])
    if c["PASS"] not in names:
        raise FormaError(f"channel {c['INPUT']} reads pass {c['PASS']}, which is none of {names}",
                         file, at, text)
    previous = c["FRAME"] == "previous"
    if not previous and c["PASS"] not in seen:
        why = "itself" if c["PASS"] == me else f"{c['PASS']}, which runs after it"
        raise FormaError(f"channel {c['INPUT']} of pass {me} reads this frame of {why}: a pass "
                         "reads this frame of an earlier pass only (FRAME \"previous\" for the "
                         "last frame)", file, at, text)
    return Channel(c["INPUT"], "pass", c["PASS"], previous)


def order_header(mp: Multipass, p: Pass) -> str:
    """Comment lines (// in GLSL, WGSL and C++ alike) saying where the pass stands in the
    chain and what each of its inputs reads."""
    from .encode import line_comment
    k = mp.passes.index(p) + 1
    lines = [f"FORMA multipass {mp.name} ({mp.path.name}): pass {k} of {len(mp.passes)}, {p.name}",
             "each frame runs " + " -> ".join(x.name for x in mp.passes)
             + f"; {mp.output} is the image"]
    for i, c in enumerate(p.channels):
        what = (f"the image {c.name}" if c.source == "image" else
                f"{c.name}'s output of the previous frame (zeros before the first)"
                if c.previous else f"{c.name}'s output of this frame")
        lines.append(f"image input {i} ({c.input}): {what}")
    return "".join(line_comment(line) + "\n" for line in lines)


def headers(paths, tolerant: bool = False) -> dict:
    """{plate path, resolved: the order_header of each pass it draws} for those of
    `paths` that some chain beside them (a NAME.passes.json in the plate's folder) names:
    a pass plate's port is the same text whichever command reaches it, the chain's, the
    plate's own or every plate's. A plate drawn by several passes has each one's header,
    the manifests in name order. A manifest that does not load is an error, or with
    `tolerant` passed over (forma check gives its chain a failing row of its own)."""
    from .importers import formats
    from .plate import read_source
    wanted = {Path(p).resolve() for p in paths}
    out: dict = {}
    for folder in sorted({p.parent for p in wanted}):
        for manifest in sorted(folder.glob("*" + SUFFIX)):
            try:
                # the schema's read first: only a chain naming a plate here is loaded whole
                doc, _ = formats.load(read_source(manifest), str(manifest), "passes",
                                      "a multipass manifest")
                if not any(folder / p["PLATE"] in wanted for p in doc["PASSES"]):
                    continue
                mp = load(manifest)
            except FormaError:
                if tolerant:
                    continue
                raise
            for p in mp.passes:
                key = str(p.plate.path.resolve())
                out[key] = out.get(key, "") + order_header(mp, p)
    return out
