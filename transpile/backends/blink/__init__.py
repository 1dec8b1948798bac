"""Nuke BlinkScript back end: a kernel to paste into a BlinkScript node.

The plate's reached declarations are copied and lowered by passes, each doing one
thing: the target-neutral ones of transpile/passes/ driven by this folder's table
(split declarations, expand swizzles and constructors, map builtins to Blink's or to
forma_ helpers, rename), and Blink's own in lowering/ (fix the order of evaluation C++
leaves open, structs and matrices as their members, GLSL's integer forms and min/max/clamp
a component at a time, a float's geometric builtins written out, uint as int, single
exit, a vector expression passed to an overload set constructed first). Then
the kernel is laid out as the published port is: knobs (`param:`), locals set in
init(), the helpers the port uses, the plate's functions, process().
"""
from __future__ import annotations

from ... import ast as A
from ...encode import cpp_string, line_comment, plate_comment
from ...errors import FormaError
from ...passes import (aliases, array_names, base, builtins, prototypes, rename, split_decls,
                       steps, swizzle)
from ...plate import Plate
from ..common import (Options, Prepared, baked_line, body_decls, check_interface_names,
                      fmt_float, fmt_range, interface,
                      header_lines, kit_constants, prepare, reached_images, reached_kit_uniforms,
                      reached_params, reads_time, wrapped, input_list)
from ... import valid
from .. import memo
from ..target import Backend, Port
from . import table
from .rules import RULES
from .lowering import (aggregates, booleans, comparisons, conditional, constants, control, images,
                       integers, matrices, members, order, overloads, per_pixel, scalars,
                       single_exit, uint, undefined)
from .writer import BlinkWriter

HOW = [
    "Nuke port — a BlinkScript kernel. Paste into a BlinkScript node's Kernel",
    "Source and press Recompile (or paste the .nk beside this file into the node",
    "graph). Every param arrives as a knob at its published value (the comment",
    "gives the live range).",
]
HOW_TIMED = ["u_t is a knob too — animate it with the expression frame/24; 0 is the still frame."]
HOW_STILL = ["This plate does not read time, so it has no u_t knob."]
HOW_LOWERED = [
    "Transpiled from the shader this plate runs on the page (GLSL ES 3.00): vec ->",
    "float2/3/4, swizzles expanded, GLSL builtins Blink lacks written out as",
    "forma_ functions, float literals suffixed, uint carried as int, structs",
    "and matrices carried as their members (a variable each).",
    "",
    "Every function is written to a single exit: Blink drops a conditional early",
    "return from a called function while Vectorize is on, which is the node",
    "default, with no warning and no error.",
]
HOW_INPUTS = ("Its image inputs, in the node's input order: {inputs}; each is read at any pixel, "
              "bilinear between pixel centres, clamped to the edge or repeating, as the page "
              "samples it.")
PROCESS_HEAD = [
    "void process(int2 pos) {",
    "    // FORMA's uv runs y-down like its canvas; Nuke's rows run up",
    "    float2 uv = float2((float(pos.x) + 0.5f) / u_res.x, 1.0f - (float(pos.y) + 0.5f) / u_res.y);",
]
PROCESS_TAIL = [
    "    dst() = float4(c.x, c.y, c.z, 1.0f);",
    "}",
]
PER_PIXEL = "the file-scope variables the plate writes: a pixel's own, as in GLSL"


def kernel_name(plate: Plate) -> str:
    return f"Forma_{plate.name}"


def image_members(prep: Prepared) -> dict:
    """Each image input's member name in the kernel, and how it wraps."""
    return {im.name: (images.member_name(im.name, table.RESERVED), im.wrap) for im in prep.images}


def lower(prep: Prepared) -> tuple[list, set, list]:
    """The prepared declarations, lowered for Blink (on a copy: the passes rewrite it);
    the helpers they use; the file-scope variables process() declares a pixel at a time."""
    decls = undefined.run(base.lowered_copy(body_decls(prep)))
    rename.helper_names(decls, base.Namer(decls))
    decls = constants.run(prototypes.run(array_names.run(decls)))
    reads = images.run(decls, image_members(prep))
    decls = steps.run(aliases.run(decls, table.ALIASES), table.STEPLESS)
    namer = base.Namer(decls)
    decls = split_decls.run(control.run(decls, namer), namer)
    if table.SEQUENCE:
        decls = conditional.run(decls, namer, table)  # passes/sequence.py, and more
        # a continue that reaches a step with side effects comes out of sequence as a
        # do-while, which Blink's evidence lacks: lowered again (control.py)
        decls = control.run(decls, namer)
    for p in (order, comparisons, booleans):
        decls = p.run(decls, namer)
    aggregates.run(decls, namer)
    mats = matrices.run(decls, namer)
    decls = integers.run(decls, namer)
    decls = scalars.run(decls, namer)
    decls = swizzle.run(decls, namer, table)
    decls = uint.run(decls, namer)
    used = builtins.run(decls, table) | base.with_dependencies(mats, matrices.HELPERS)
    used |= {f"image:{k}:{m}:{w}" for k, m, w in reads}
    decls = single_exit.run(decls, namer)
    decls = members.run(decls, namer)
    decls = overloads.run(decls, namer)
    decls, pixel_vars = per_pixel.run(decls, namer)
    rename.self_initialised(decls, namer)
    rename.run(decls + pixel_vars, table.RESERVED, namer)
    for d in decls + pixel_vars:
        check_carried(d)
    valid.check(decls + pixel_vars, RULES, table.NAME)
    return decls, used, pixel_vars


def check_carried(decl):
    for n in decl.walk():
        if isinstance(n, A.TypeSpec) and n.name in table.REFUSED_TYPES:
            raise FormaError(f"{table.REFUSED_TYPES[n.name]} cannot be carried to Blink "
                             f"('{n.name}')", pos=n.pos)
        if isinstance(n, A.Binary) and n.op in ("==", "!=") and (
                n.left.ty.is_vector or n.left.ty.is_struct or n.left.ty.array is not None):
            raise FormaError(f"'{n.op}' of whole {n.left.ty} values cannot be carried to Blink "
                             "(compare components)", pos=n.pos)
        if isinstance(n, A.Discard):
            raise FormaError("discard cannot be carried to Blink", pos=n.pos)


def blink_value(value, ty: str) -> str:
    if isinstance(value, (list, tuple)):
        return f"float{len(value)}(" + ", ".join(fmt_float(v) + "f" for v in value) + ")"
    return str(int(value)) if ty == "int" else fmt_float(value) + "f"


@memo.memoised("blink")
def port(plate: Plate, options: Options | None = None) -> Port:
    """The kernel and its interface, lowered once per plate and options: the .nk and the
    Nuke script take this text."""
    options = options or Options()
    # its image inputs it names itself (a member, a texture): only params and features
    check_interface_names(plate, rename.Reserved(table.RESERVED, (rename.HELPER_PREFIX,)),
                          table.NAME, images=False)
    prep = prepare(plate, options, BACKEND.default_mode)
    reach = prep.reach
    members = image_members(prep)
    decls, used, pixel_vars = lower(prep)
    inputs = reached_images(plate, reach)
    timed = reads_time(reach)
    w = BlinkWriter()
    how = HOW + (HOW_TIMED if timed else HOW_STILL) + baked_line(prep) + HOW_LOWERED
    if inputs:
        how += wrapped(HOW_INPUTS.format(inputs=input_list(inputs)))
    for line in header_lines(plate, how):
        w.emit(line)
    w.emit(f"kernel {kernel_name(plate)} : ImageComputationKernel<ePixelWise>")
    w.emit("{")
    w.depth = 1
    for im in inputs:  # Nuke's inputs, in the order declared
        member, wrap = members[im.name]
        w.emit_commented(f"{images.DECLARATION[wrap]} {member};",
                         line_comment(f"input {im.index}: {im.label}"))
    w.emit("Image<eWrite> dst;")
    knobs(w, plate, prep, options, timed)
    locals_(w, plate, prep, decls)
    helpers(w, used)
    for d in decls:
        if isinstance(d, A.FunctionDef):
            w.decl(d)
    w.blank()
    process(w, pixel_vars)
    w.depth = 0
    w.emit("};")
    return Port(w.text(), interface(plate, prep, kernel_name(plate)))


def emit(plate: Plate, options: Options | None = None) -> str:
    return port(plate, options).text


def process(w, pixel_vars: list):
    """process(): the pixel's uv, the plate's per-pixel variables, plate(), dst()."""
    for line in PROCESS_HEAD:
        w.emit(line)
    w.depth = 2
    names = []
    if pixel_vars:
        w.emit(line_comment(PER_PIXEL))
    for d in pixel_vars:
        for x in d.declarators:
            if x.sym.type.array is not None:
                names += pixel_array(w, d, x)
                continue
            value = w.expr(x.init) if x.init is not None else zero_value(d, x)
            w.emit(f"{w.type_name(d.type)} {x.name} = {value};")
            names.append(x.name)
    w.emit(f"float3 c = plate({', '.join(['uv'] + names)});")
    w.depth = 1
    for line in PROCESS_TAIL:
        w.emit(line)


def pixel_array(w, d, x) -> list:
    """A written file-scope array, a pixel's own: declared, each element set from the
    array constructor (C++ has none); what plate() is passed, its elements."""
    t = x.sym.type
    if x.init is None:  # GLSL leaves it undefined: each element starts at 0
        values = [zero_value(d, x, element=True)] * t.array
    elif isinstance(x.init, A.Call) and x.init.array_ctor is not None:
        values = [w.expr(a) for a in x.init.args]
    else:
        values = array_values(w, x)
    w.emit(f"{w.type_name(A.TypeSpec(t.element.name))} {x.name}[{t.array}];")
    for k, v in enumerate(values):
        w.emit(f"{x.name}[{k}] = {v};")
    return [f"{x.name}[{k}]" for k in range(t.array)]


def array_values(w, x) -> list:
    """The elements of another array an array starts from (C++ assigns no array whole)."""
    if isinstance(x.init, A.Ident):
        return [f"{w.expr(x.init)}[{k}]" for k in range(x.init.ty.array)]
    raise FormaError(f"'{x.name}' starts from an array expression Blink has no value for "
                     "(write its elements, or an array constructor)", pos=x.pos)


def knobs(w, plate, prep, options, timed):
    w.blank()
    w.depth = 0
    w.emit("param:")
    w.depth = 1
    params = reached_params(plate, prep.reach, prep.modes, "live")
    if timed:
        w.emit_commented("float u_t;", "// seconds; 0 is the still frame")
    for p in params:
        w.emit_commented(f"{table.TYPES[p.type.name]} {p.name};", line_comment(fmt_range(p)))
    w.blank()
    w.emit("void define() {")
    w.depth = 2
    if timed:
        w.emit('defineParam(u_t, "u_t", 0.0f);')
    for p in params:
        value = options.values.get(p.name, p.default)
        w.emit(f'defineParam({p.name}, {cpp_string(p.name)}, {blink_value(value, p.type.name)});')
    w.depth = 1
    w.emit("}")


def locals_(w, plate, prep, decls):
    """u_res, phase, palette, features and the plate's file-scope constants: set in
    init(), since a default value cannot call maths (F 15.1)."""
    # process() samples pixel centres with u_res, whether plate() reads it or not
    kit = ["u_res"] + [n for n in reached_kit_uniforms(prep.reach) if n not in ("u_t", "u_res")]
    consts = [d for d in decls if isinstance(d, A.VarDecl)]
    w.blank()
    w.depth = 0
    w.emit("local:")
    w.depth = 1
    kinds = {"u_res": "float2", "u_phase": "float"}
    for n in kit:
        w.emit(f"{kinds.get(n, 'float3')} {n};")
    for d in consts:
        for x in d.declarators:
            size = x.init.ty.array if x.init is not None and x.init.ty.array else None
            w.emit(f"{w.type_name(d.type)} {x.name}{f'[{size}]' if size else w.array_suffix(x.array)};")
    for f in prep.features:
        w.emit(f"bool {f.name};")
    w.blank()
    w.emit("void init() {")
    w.depth = 2
    if "u_res" in kit:
        w.emit("u_res = float2(float(dst.bounds.width()), float(dst.bounds.height()));")
    for note, name, value, trail in kit_constants(plate, kit):
        if note:
            w.emit(note)
        line = f"{name} = {blink_value(value, 'float')};"
        w.emit_commented(line, trail) if trail else w.emit(line)
    for d in consts:
        w.lead(d)
        for x in d.declarators:
            if x.init is None:
                array = x.sym.type.array
                places = [x.name] if array is None else [f"{x.name}[{k}]" for k in range(array)]
                zero = zero_value(d, x, element=array is not None)
                w.emit_commented(f"{places[0]} = {zero};",
                                 line_comment("GLSL leaves it undefined; here it starts at 0"))
                for place in places[1:]:
                    w.emit(f"{place} = {zero};")
            elif isinstance(x.init, A.Call) and x.init.array_ctor is not None:
                for i, a in enumerate(x.init.args):  # C++ has no array constructor
                    line = f"{x.name}[{i}] = {w.expr(a)};"
                    if a.after:  # the plate's comment beside its value
                        w.emit_commented(line, " ".join(plate_comment(c.text) for c in a.after))
                    else:
                        w.emit(line)
            elif x.init.ty is not None and x.init.ty.array is not None:
                for k, v in enumerate(array_values(w, x)):
                    w.emit(f"{x.name}[{k}] = {v};")
            else:
                w.emit_wrapped(w.with_trailing(f"{x.name} = {w.expr(x.init)};", d))
    for f in prep.features:
        w.emit_commented(f"{f.name} = {'true' if f.default else 'false'};",
                         line_comment(f"{f.label} · false switches it off"))
    w.depth = 1
    w.emit("}")


ZEROS = {"float": "0.0f", "int": "0", "uint": "0", "bool": "false"}


def zero_value(d: A.VarDecl, x, element: bool = False) -> str:
    """The value an uninitialised file-scope scalar or vector (with `element`, an array's
    element) starts with in the kernel (C++ would leave a member of the kernel
    undefined, as GLSL does a global)."""
    name = d.type.name
    scalar = name.rstrip("234")
    scalar = {"vec": "float", "ivec": "int", "uvec": "uint", "bvec": "bool"}.get(scalar, scalar)
    if (not element and (x.array is not None or d.type.array is not None)) or scalar not in ZEROS:
        raise FormaError(f"'{x.name}' is declared at file scope without a value: give it one "
                         "(a struct or matrix has no zero to carry to Blink here)",
                         pos=x.pos)
    zero = ZEROS[scalar]
    return zero if name == scalar else f"{BlinkWriter().type_name(d.type)}({zero})"


def helpers(w, used: set):
    for key in sorted(k for k in used if k.startswith("image:")):
        _, kind, member, wrap = key.split(":")
        w.blank()
        for line in images.helper_text(kind, member, wrap).split("\n"):
            w.emit(line)
    mats = [k for k in matrices.HELPERS if k in used]
    if mats:
        w.blank()
        for line in matrices.NOTE.split("\n"):
            w.emit(line)
        for k in mats:
            for line in matrices.HELPERS[k][0].split("\n"):
                w.emit(line)
    for comment, names in table.GROUPS:
        names = [n for n in names if n in used]
        if not names:
            continue
        w.blank()
        for line in comment.split("\n"):
            w.emit(line)
        for n in names:
            for line in table.HELPERS[n][0].split("\n"):
                w.emit(line)


def validate(text: str, file: str, plate: Plate, tools=None) -> None:
    """The strict compile: the kernel's own text against harness/blink/blink.h, by the
    compiler the harness injects (without one, nothing here can judge C++)."""
    if tools is not None and tools.compile_kernel is not None:
        tools.compile_kernel(text, kernel_name(plate), file)


BACKEND = Backend("blink", "Nuke BlinkScript kernel", ".blink", "live", table, emit, validate,
                  entry=kernel_name, port=port)
