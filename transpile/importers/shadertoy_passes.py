"""`forma import shadertoy EXPORT.json` of a multipass shader: a manifest
(transpile/multipass.py) and one plate per pass.

Shadertoy runs Buffer A, B, C, D, then Image, each frame; its Common tab is compiled
before each pass (so each pass plate begins with it, as one Common-tab import does). A
channel of type buffer reads a buffer by its output id: this frame's output of a pass
earlier in that order, else (the pass itself, or a later one) its previous frame's, as
Shadertoy's double-buffered buffers give. Cube maps, sound, keyboard, video, webcam and
microphone are refused by name, and so is a filter a plate's image input cannot read;
a buffer's alpha is carried by an alpha pass where it counts (importers/passes_carry.py)."""
from __future__ import annotations

from pathlib import Path

from ..errors import FormaError, Pos
from . import formats, passes_alpha, passes_carry, shadertoy, source

# Shadertoy's ids of Buffer A-D's outputs: the API's (older exports) and the numbers newer
# exports give
BUFFER_IDS = {"4dXGR8": "Buffer A", "XsXGR8": "Buffer B", "4sXGR8": "Buffer C",
              "XdfGR8": "Buffer D", "257": "Buffer A", "258": "Buffer B", "259": "Buffer C",
              "260": "Buffer D"}
ORDER = ("Buffer A", "Buffer B", "Buffer C", "Buffer D", "Image")
# iFrame counted to the nearest frame: frames stand at u_t = f / 60 exactly as float64,
# and floor(float32(f / 60) * 60) may be f - 1
FRAMES = dict(shadertoy.INPUTS, iFrame=("int(floor(u_t * 60.0 + 0.5))",
                                        "iFrame is u_t times 60, to the nearest frame"))
FPS = 60


def is_multipass(path: Path) -> bool:
    """Whether the file is a Shadertoy export with a buffer pass (read again by import)."""
    if path.suffix.lower() != ".json":
        return False
    text, _ = source.read(path)
    doc, _ = formats.load(text, str(path), "shadertoy", "a Shadertoy export")
    shader = doc["Shader"] if "Shader" in doc else doc
    return any(p["type"] == "buffer" for p in shader["renderpass"])


def pass_name(host: str) -> str:
    return host.lower().replace(" ", "_")


def import_passes(path: Path, name: str, given: dict) -> tuple[dict, list]:
    """(the manifest, [(plate file name, Imported)]) in the order Shadertoy runs them."""
    text, notes = source.read(path)
    file = str(path)
    doc, where = formats.load(text, file, "shadertoy", "a Shadertoy export")
    top = ("Shader",) if "Shader" in doc else ()
    shader = doc["Shader"] if top else doc
    info, rp = shader.get("info", {}), shader["renderpass"]
    hosts = pass_hosts(rp, file, where, top)
    common_pass = next((p for p in rp if p["type"] == "common"), None)
    common = common_pass["code"] if common_pass else ""
    placers = {}  # pass name: its errors' places (shadertoy.in_pass)
    ids = output_ids(rp, hosts)
    order = sorted(hosts, key=lambda i: ORDER.index(hosts[i]))
    manifest = {"FORMA_PASSES": 1, "TITLE": given.get("title") or info.get("name") or name,
                "FPS": FPS, "OUTPUT": "image", "COMMON": bool(common), "PASSES": []}
    for key, value in (("CREDIT", given.get("author") or info.get("username")),
                       ("LICENCE", given.get("licence")),
                       ("SOURCE", given.get("source") or shadertoy.found(info, name)["source"])):
        if value:
            manifest[key] = value
    out = []
    for k, i in enumerate(order):
        p, host = rp[i], hosts[i]
        at = where(*top, "renderpass", i)
        chans, bound = channels_of(p, host, ids, order, hosts, file, at)
        placed = {"image": where.code(file, host, *top, "renderpass", i, "code")}
        if common:  # each pass's errors in the Common tab at its place in the export
            placed["common"] = where.code(file, "Common", *top, "renderpass",
                                          rp.index(common_pass), "code")
        info_k = dict(info, channels=bound, common=common, what=f"{host} pass",
                      name=f"{info.get('name') or name}: {host}", placed=placed)
        placers[pass_name(host)] = shadertoy.in_pass(info_k, file)
        plate = f"{name}_{pass_name(host)}.glsl"
        imp = shadertoy.import_shader(path, f"{name}_{pass_name(host)}",
                                      dict(given, number=given["number"] + k,
                                           title=(given.get("title") + f": {host}")
                                           if given.get("title") else None),
                                      pre=(shadertoy.with_common(common, p["code"], f"{host} pass"), info_k,
                                           notes if k == 0 else []), table=FRAMES)
        imp.intro.append(f"Shadertoy's {host} pass of a multipass shader: {name}.passes.json "
                         "says what each channel reads.")
        refuse_filters(bound, imp, host, placers[pass_name(host)])
        manifest["PASSES"].append({"NAME": pass_name(host), "PLATE": plate, "HOST": host,
                                   "CHANNELS": [c for c in chans if c["INPUT"] in
                                                {im.name for im in imp.images}]})
        out.append((plate, imp))
    passes_carry.carry(manifest, out, placers)
    passes_carry.renumber(out, given["number"])
    return manifest, out


# what a pass of another type is, for its refusal
PASS_KINDS = {"sound": "a sound pass (Shadertoy's audio output: a plate draws a picture)",
              "cubemap": "a cube map pass (a plate's image inputs are 2D)"}


def pass_hosts(rp: list, file: str, where, top) -> dict:
    """{renderpass index: Buffer A..D or Image}; any other pass refused by name, and so is
    a Common tab, or a pass, given twice."""
    hosts, seen = {}, set()
    if not rp:
        raise FormaError("the export's renderpass list is empty: it has no Image pass to import",
                         file, where(*top, "renderpass"))
    for i, p in enumerate(rp):
        host = {"image": "Image", "common": "Common"}.get(p["type"]) or buffer_host(p)
        if p["type"] not in ("image", "buffer", "common") or host not in (*ORDER, "Common"):
            what = p.get("name") or p["type"]
            kind = PASS_KINDS.get(p["type"], f"a pass of type {p['type']}")
            raise FormaError(f"its pass {what} is {kind}, which is not carried: forma carries a "
                             "Common tab, Buffer A-D and Image", file, where(*top, "renderpass", i))
        if host in seen or "code" not in p:
            why = "twice" if host in seen else "without its code"
            raise FormaError(f"the export has {host} {why}", file, where(*top, "renderpass", i))
        seen.add(host)
        if host != "Common":
            hosts[i] = host
    if "Image" not in seen:
        raise FormaError("the export has no Image pass", file, where(*top, "renderpass"))
    return hosts


def buffer_host(p: dict) -> str:
    """A buffer pass's Buffer A..D: the id of its output, which Shadertoy fixes a buffer
    (older exports name the pass "Buf A"), else its name."""
    for o in p.get("outputs") or []:
        if isinstance(o, dict) and str(o.get("id")) in BUFFER_IDS:
            return BUFFER_IDS[str(o["id"])]
    return p.get("name", "")


def output_ids(rp: list, hosts: dict) -> dict:
    """{output id as a string: Buffer A..D}: the export's outputs, else Shadertoy's ids."""
    ids = dict(BUFFER_IDS)
    for i, host in hosts.items():
        for o in rp[i].get("outputs") or []:
            if isinstance(o, dict) and "id" in o and host != "Image":
                ids[str(o["id"])] = host
    return ids


NOT_CARRIED = {"cubemap": "a cube map", "keyboard": "the keyboard", "music": "sound",
               "musicstream": "sound", "mic": "the microphone", "video": "a video",
               "webcam": "the webcam", "volume": "a 3D texture"}


def channels_of(p: dict, host: str, ids: dict, order: list, hosts: dict, file: str, at) -> tuple:
    """(the manifest's channels, {channel: what the importer labels it})."""
    chans, bound = [], {}
    ranks = [hosts[i] for i in order]
    for inp in sorted(p.get("inputs") or [], key=lambda x: x["channel"]):
        kind = inp.get("ctype", inp.get("type", "?"))
        k = inp["channel"]
        if kind == "texture":
            chans.append({"INPUT": f"iChannel{k}", "IMAGE": "ramp"})
            bound[k] = inp
            continue
        if kind != "buffer":
            raise FormaError(f"{host} reads iChannel{k}, {NOT_CARRIED.get(kind, kind)} ({kind}): "
                             "forma carries buffers and image (texture) inputs only", file, at)
        src = ids.get(str(inp.get("id")))
        if src not in ranks:
            raise FormaError(f"{host}'s iChannel{k} reads buffer id {inp.get('id')!r}, which no "
                             "pass of the export outputs", file, at)
        previous = ranks.index(src) >= ranks.index(host)
        chans.append({"INPUT": f"iChannel{k}", "PASS": pass_name(src),
                      "FRAME": "previous" if previous else "this"})
        sampler = dict(inp.get("sampler") or {})
        sampler.setdefault("wrap", "clamp")  # a buffer clamps unless set to repeat
        bound[k] = dict(inp, sampler=sampler,
                        forma_pass=f"{src}{', its previous frame' if previous else ''}")
    return chans, bound


def refuse_filters(rp_inputs: dict, imp, host: str, at) -> None:
    """A channel filtered nearest or mipmap, read by texture(): a plate reads bilinear
    (`at`: shadertoy.in_pass's, the error at its place)."""
    for k, inp in rp_inputs.items():
        f = (inp.get("sampler") or {}).get("filter", "linear")
        read = passes_alpha.filtered_read(imp.decls, f"iChannel{k}") if f != "linear" else None
        if read is not None:
            raise at(f"{host} reads iChannel{k} (filter {f}) by {read.name}(): a plate's image "
                     "input is read bilinear (texelFetch reads it unfiltered)", read.pos)
