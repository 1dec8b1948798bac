"""A buffer's alpha carried between passes as a pass of its own.

A pass plate returns RGB (the kit writes alpha 1), where a Shadertoy buffer holds the
four channels its pass wrote. So a pass P whose alpha can reach some pass's RGB (its
samples read whole, not as .rgb: passes_alpha.read_kinds), and which need not write
alpha 1, gets an alpha pass beside it: P's own code, drawing colour.a as RGB. Each
sample of P read whole becomes vec4(S(K, ...).rgb, S(K_alpha, ...).r), K_alpha being a
new image input that reads the alpha pass at the same frame. A sample written straight
to a pass's colour hands P's alpha to that pass's alpha only, so it counts only where
that pass's alpha counts (a fixed point over the passes)."""
from __future__ import annotations

import copy

from . import passes_alpha
from .plate_text import ImportedImage

ENTRY_ALPHA = """// Shadertoy's entry point, as in the pass's own plate, but drawing the colour's
// alpha as RGB: a plate returns RGB, so this pass carries its pass's alpha to the passes
// that read it.
vec3 plate(vec2 uv){
    vec2 fragCoord = floor(vec2(uv.x, 1.0 - uv.y) * u_res) + 0.5;
    vec4 colour = vec4(0.0, 0.0, 0.0, 1.0);
    mainImage(colour, fragCoord);
    return vec3(colour.a);
}
"""


def carry(manifest: dict, out: list, placers: dict) -> None:
    """Add the alpha passes the manifest needs, in place (manifest and [(plate, Imported)]);
    `placers`: {pass name: (message, pos) -> the error at its place in the export}."""
    passes = {m["NAME"]: (m, imp) for m, (_, imp) in zip(manifest["PASSES"], out)}
    reads = [(m, c, passes_alpha.read_kinds(passes[m["NAME"]][1].decls, c["INPUT"],
                                            m["NAME"] == manifest["OUTPUT"]))
             for m in manifest["PASSES"] for c in m["CHANNELS"] if "PASS" in c]
    matters: set = set()
    while True:
        more = {c["PASS"] for m, c, kinds in reads if c["PASS"] not in matters and any(
            k == "alpha" or (k == "out" and m["NAME"] in matters) for _, k in kinds)}
        if not more:
            break
        matters |= more
    carried = [n for n in passes if n in matters
               and not passes_alpha.writes_alpha_one(passes[n][1].decls)]
    for m, c, kinds in reads:
        if c["PASS"] in carried:
            _split_channel(m, c, kinds, passes[m["NAME"]][1], placers[m["NAME"]])
    for name in carried:
        _add_alpha_pass(manifest, out, name)


def _split_channel(m: dict, c: dict, kinds: list, imp, at) -> None:
    alpha = c["INPUT"] + "_alpha"
    calls = {}
    for call, kind in kinds:
        if kind == "rgb":
            continue
        if getattr(call.fn, "defs", None):  # a function of the shader, not a builtin
            raise at(f"{m['HOST']} hands {c['INPUT']} to {call.name}(), whose result may be a "
                     f"sample of it with its alpha: a sample is split into its alpha pass only "
                     f"where the shader calls texture() or texelFetch() itself", call.pos)
        bad = passes_alpha.effects(call)
        if bad is not None:
            raise at(f"{m['HOST']} reads {c['INPUT']} whole ({call.name}()) with an argument "
                     "that has an effect: its alpha comes from a second read of the same texel, "
                     "which would run it twice", bad.pos)
        calls[id(call)] = alpha
    if not calls:
        return
    passes_alpha.split(imp.decls, calls)
    rgb = next(im for im in imp.images if im.name == c["INPUT"])
    label = rgb.meta["LABEL"].replace(")", ": its alpha, from its alpha pass)", 1) \
        if rgb.meta["LABEL"].endswith(")") else rgb.meta["LABEL"] + " (its alpha)"
    imp.images.append(ImportedImage(alpha, dict(rgb.meta, LABEL=label),
                                    f"{c['INPUT']}'s alpha: the alpha pass of {c['PASS']}, "
                                    "which draws that pass's alpha as RGB"))
    m["CHANNELS"].append({"INPUT": alpha, "PASS": c["PASS"] + "_alpha", "FRAME": c["FRAME"]})


def _add_alpha_pass(manifest: dict, out: list, name: str) -> None:
    i = next(k for k, m in enumerate(manifest["PASSES"]) if m["NAME"] == name)
    m, (plate, imp) = manifest["PASSES"][i], out[i]
    twin = copy.deepcopy(imp)
    twin.name = imp.name + "_alpha"
    twin.entry = ENTRY_ALPHA
    twin.header["TITLE"] = f"{imp.header['TITLE']} (its alpha)"
    twin.intro.append(f"This pass draws {m['HOST']}'s alpha as RGB, for the passes that read it.")
    out.insert(i + 1, (plate[:-len(".glsl")] + "_alpha.glsl", twin))
    manifest["PASSES"].insert(i + 1, {"NAME": name + "_alpha", "PLATE": out[i + 1][0],
                                      "HOST": f"{m['HOST']} (its alpha)",
                                      "CHANNELS": copy.deepcopy(m["CHANNELS"])})


def renumber(out: list, first: int) -> None:
    """Plate numbers (and check seeds) in the manifest's order, from `first`."""
    for k, (_, imp) in enumerate(out):
        imp.header["PLATE"] = first + k
        imp.header["CHECK"]["SEED"] = first + k
