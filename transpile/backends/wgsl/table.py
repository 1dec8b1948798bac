"""What is known about WGSL, in one place. W = the WebGPU Shading Language
(www.w3.org/TR/WGSL, Candidate Recommendation, the version naga implements in
wgpu-native 29 as wgpu-py 0.32 carries it, ../shared/docs/runtimes.md). WGSL is a
specification with a reference validator, so nothing here is UNVERIFIED: naga checks
every port in the tests."""
from __future__ import annotations

from ... import ast as A

NAME = "WGSL"

# GLSL type -> WGSL type (W 6.2 plain types). Matrices are column-major as in GLSL
# (W 6.2.7), so products and constructors carry as written.
TYPES = {
    "void": None, "float": "f32", "int": "i32", "uint": "u32", "bool": "bool",
    **{f"vec{n}": f"vec{n}<f32>" for n in (2, 3, 4)},
    **{f"ivec{n}": f"vec{n}<i32>" for n in (2, 3, 4)},
    **{f"uvec{n}": f"vec{n}<u32>" for n in (2, 3, 4)},
    **{f"bvec{n}": f"vec{n}<bool>" for n in (2, 3, 4)},
    **{f"mat{n}": f"mat{n}x{n}<f32>" for n in (2, 3, 4)},
    **{f"mat{c}x{r}": f"mat{c}x{r}<f32>" for c in (2, 3, 4) for r in (2, 3, 4)},
}
REFUSED_TYPES: dict = {}

# Reserved words and keywords (W 15.1, 15.2): a plate's name that is one gets a
# trailing underscore (passes/rename.py). Includes the names the port declares itself.
RESERVED = set("""
alias break case const const_assert continue continuing default diagnostic discard
else enable false fn for if let loop override requires return struct switch true var
while NULL Self abstract active alignas alignof as asm asm_fragment async attribute
auto await become binding_array cast catch class co_await co_return co_yield coherent
column_major common compile compile_fragment concept const_cast consteval constexpr
constinit crate debugger decltype delete demote demote_to_helper do dynamic_cast enum
explicit export extends extern external fallthrough filter final finally friend from
fxgroup get goto groupshared highp impl implements import inline instanceof interface
layout lowp macro macro_rules match mediump meta mod module move mut mutable namespace
new nil noexcept noinline nointerpolation noperspective null nullptr of operator
package packoffset partition pass patch pixelfragment precise precision premerge priv
protected pub public readonly ref regardless register reinterpret_cast require
resource restrict self set shared sizeof smooth snorm static static_assert static_cast
std subroutine super target template this thread_local throw trait try type typedef
typeid typename typeof union unless unorm unsafe unsized use using varying virtual
volatile wgsl where with writeonly yield
f32 f16 i32 u32 bool vec2 vec3 vec4 mat2x2 mat3x3 mat4x4 array atomic ptr sampler
bitcast select params forma_pixel forma_globals fs_main vs_main Params
""".split()) | {"_"}  # W 15.1: a single underscore is no identifier (the phony assignment's)

# GLSL builtin -> WGSL (W 17 built-in functions). The same name and meaning:
SAME = set("""
abs sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log exp2 log2
sqrt floor ceil fract trunc sign min max clamp mix step smoothstep length distance dot
cross normalize reflect refract faceForward radians degrees transpose determinant any
all fma fwidth
""".split())
# Another name for the same function (W 17.5): inverseSqrt; GLSL's two-argument atan
# is atan2; GLSL's round leaves halfway cases to the implementation and WGSL's rounds
# them to even (W 17.5.32), which GLSL's roundEven is; the bit casts are bitcast<T>.
RENAMED = {"inversesqrt": "inverseSqrt", "roundEven": "round", "round": "round",
           "faceforward": "faceForward", "packUnorm2x16": "pack2x16unorm",
           "packSnorm2x16": "pack2x16snorm", "packHalf2x16": "pack2x16float",
           "unpackUnorm2x16": "unpack2x16unorm", "unpackSnorm2x16": "unpack2x16snorm",
           "unpackHalf2x16": "unpack2x16float"}
RENAMED_BY_ARITY = {("atan", 2): "atan2"}
RENAMED_FOR_FLOAT: dict = {}
BITCASTS = {"floatBitsToInt": "i32", "floatBitsToUint": "u32", "intBitsToFloat": "f32",
            "uintBitsToFloat": "f32"}
# GLSL takes a scalar where WGSL wants the vector (min(v, 0.0), clamp(v, 0.0, 1.0),
# step(0.5, v), smoothstep(0.0, 1.0, v), mod(v, 2.0)): the scalar is splatted. W 17:
# these take operands of one type T.
SPLAT = {"min": (1,), "max": (1,), "clamp": (1, 2), "step": (0,), "smoothstep": (0, 1),
         "mod": (1,)}
# GLSL's mod floors (x - y * floor(x / y), ES 3.00 8.3); WGSL's % truncates (W 8.7):
# a helper, one per type the port uses (WGSL has no overloads of user functions).
# GLSL's modf writes the whole part through an out argument; WGSL's returns a struct.
HELPED = {"mod", "modf", "inverse", "matrixCompMult", "outerProduct", "isnan", "isinf"}
# WGSL has no isnan or isinf, and its floats may assume neither (W 15.7): the helpers
# read the bits, which no such assumption can change (bitcast, W 17.2.1)
CLASSIFY = {"isnan": "> 0x7f800000u", "isinf": "== 0x7f800000u"}
# An image input is a texture_2d<f32> and a sampler (W 6.5, 17.7): texture() is
# textureSampleLevel at level 0 (textureSample needs uniform control flow, W 17.7.12, and
# an input has one level, so a bias, texture()'s third argument, moves nothing),
# textureLod the same at its level, texelFetch textureLoad,
# textureSize textureDimensions, as ivec2.
IMAGE_READS = {"texture": "textureSampleLevel", "textureLod": "textureSampleLevel",
               "texelFetch": "textureLoad", "textureSize": "textureDimensions"}
# Vector comparisons: GLSL's lessThan & co. are WGSL's operators on vectors (W 8.8).
COMPARE = {"lessThan": "<", "lessThanEqual": "<=", "greaterThan": ">",
           "greaterThanEqual": ">=", "equal": "==", "notEqual": "!="}
# Derivatives: WGSL's dpdx, dpdy, fwidth in the fragment stage (W 17.4); in non-uniform
# control flow both GLSL ES (8.13.1) and WGSL leave them undefined.
# GL's window y runs up and WebGPU's framebuffer y down (W 3.3 coordinate systems), so
# GLSL's dFdy is -dpdy; fwidth sums magnitudes, the same either way.
RENAMED.update({"dFdx": "dpdx"})
DERIVATIVE_Y = "dpdy"
# Refused, with the reason a user reads.
REFUSED: dict = {}
# Integer constant expressions: GLSL keeps the low 32 bits of + - * << (ES 3.00 4.1.3)
# where WGSL's constant evaluation refuses a value past i32/u32 (W 8.1), so the port
# writes the 32-bit value (consts.py); what GLSL leaves undefined is refused (naga
# refuses the first two as well, and the machine trapped on INT_MIN / -1):
CONST_UNDEFINED = {
    "shift": "a shift by a constant outside 0..31 (GLSL leaves it undefined)",
    "zero": "an integer division by a constant zero (naga rejects it)",
    "overflow": "an integer division that overflows (GLSL leaves it undefined)",
    # a float one past f32's range, dividing by zero or outside a builtin's domain: GLSL
    # gives an infinity or leaves it undefined, and WGSL's constant evaluation refuses it
    "float": "a float constant expression past f32's range, dividing by zero or outside "
             "its builtin's domain (WGSL evaluates it when compiling and refuses it)",
    "convert": "a float constant converted to an integer outside its range (GLSL leaves "
               "it undefined)",
}

# The builtins naga's constant evaluator carries, by their WGSL names: found by trying
# each in a module-scope `const` on the installed wgpu-native (wgpu-py 0.32; naga's
# proc/constant_evaluator.rs), arguments of f32, vec3<f32>, u32 as each takes. Not in it:
# mix, smoothstep, reflect, refract, faceForward, transpose, determinant, extractBits,
# insertBits, bitcast, modf, frexp, ldexp, quantizeToF16, the pack and unpack family
# (naga: "Not implemented as constant expression"). Constructors, swizzles, indexing and
# every operator are carried. A file-scope initialiser that calls anything else is set as
# each pixel starts (evaluator.py).
CONST_BUILTINS = frozenset("""
abs sin cos tan asin acos atan atan2 sinh cosh tanh asinh acosh atanh pow exp log exp2
log2 sqrt inverseSqrt floor ceil fract trunc round sign min max clamp step length
distance dot cross normalize radians degrees any all fma saturate select countOneBits
reverseBits firstLeadingBit firstTrailingBit countLeadingZeros countTrailingZeros
""".split())
DEFERRED_NOTE = "set as each pixel starts, in forma_globals(): naga cannot evaluate it when compiling"
CONST_REFUSED = {
    # WGSL's case selectors are constant expressions (W 9.4.3); this value exists only
    # once a pixel runs
    "case": "a switch case labelled by a constant naga cannot evaluate when compiling (its "
            "value calls a builtin outside naga's constant evaluator)",
}
GLOBALS_NOTE = ["The file-scope values naga cannot evaluate when compiling (a WGSL module's",
                "initialisers are constant expressions), in the plate's order: each pixel",
                "sets its own first, as GLSL gives every invocation its own."]

# Where a multi-component swizzle is written or passed to an out parameter it is
# expanded (W 8.5: a swizzle of several components is not a reference); reads keep it.
# A plate's own function or variable named like a WGSL builtin the port calls (atan2,
# inverseSqrt, select, bitcast...) would shadow it: those names are reserved too.
RESERVED |= SAME | set(RENAMED.values()) | set(RENAMED_BY_ARITY.values()) | {
    "select", "bitcast", "arrayLength", "textureSampleLevel", "textureLoad",
    "textureDimensions", "texture_2d", "dpdx", "dpdy", "countOneBits", "firstLeadingBit",
    "extractBits", "insertBits", "reverseBits", "quantizeToF16", "saturate", "frexp", "ldexp",
    "modf", "pack4x8snorm", "pack4x8unorm", "unpack4x8snorm", "unpack4x8unorm"}

# what has no ++: WGSL increments integer scalars only (WGSL spec, increment and
# decrement statements); passes/steps writes `x += 1.0` instead
STEPLESS = frozenset({"vector", "float"})

# WGSL has assignment, ++ and -- as statements only and no comma operator (W 9.3, 9.4):
# one used as a value becomes statements before its statement (passes/sequence.py).
SEQUENCE = True


def copy_arg(arg) -> bool:
    """An out/inout argument WGSL cannot point at goes through a variable copied in and
    back around the call (GLSL's own convention, ES 3.00 6.1.1): a global (ptr<private>
    parameters need naga's unrestricted_pointer_parameters), a member, element or
    component (W 6.4: a pointer parameter points at a whole function variable)."""
    return not (isinstance(arg, A.Ident) and getattr(arg.sym, "kind", None) in ("local", "param"))


SWIZZLE_READS = True
# WGSL cannot take the address of a vector component (W 6.4.6: a vector component is
# not a memory view a pointer may have), so even `f(v.x)` to an out parameter goes
# through a temporary.
COMPONENT_REFS = False


# GLSL's geometric functions take a float as well as a vector (GLSL ES 8.5, genType);
# WGSL's dot, normalize, reflect, refract and faceForward take vectors only (W 17.5): of
# a float, each is a helper that spells GLSL's definition for one component
SCALAR_FORMS = {
    "dot": "fn forma_dot_f32(x: f32, y: f32) -> f32 { return x * y; }",
    # x / |x|, and 0 at 0 as Mesa gives (GLSL leaves 0 / 0 open): the canonical render's
    "normalize": "fn forma_normalize_f32(x: f32) -> f32 { return sign(x); }",
    "reflect": "fn forma_reflect_f32(i: f32, n: f32) -> f32 { return i - 2.0 * (n * i) * n; }",
    "refract": ("fn forma_refract_f32(i: f32, n: f32, eta: f32) -> f32 { let d = n * i; "
                "let k = 1.0 - eta * eta * (1.0 - d * d); if (k < 0.0) { return 0.0; } "
                "return eta * i - (eta * d + sqrt(k)) * n; }"),
    "faceforward": ("fn forma_faceforward_f32(n: f32, i: f32, nref: f32) -> f32 { "
                    "return select(-n, n, nref * i < 0.0); }"),
}


def helper(name: str, ty: str) -> str:
    """The text of a forma_ helper for one WGSL type."""
    if name == "mod":
        return (f"fn forma_mod_{mangle(ty)}(x: {ty}, y: {ty}) -> {ty} {{ "
                "return x - y * floor(x / y); }")
    if name == "modf":  # WGSL's modf returns both parts in a struct (W 17.5.x)
        return (f"fn forma_modf_{mangle(ty)}(x: {ty}, i: ptr<function, {ty}>) -> {ty} {{ "
                "let r = modf(x); *i = r.whole; return r.fract; }")
    if name in CLASSIFY:  # ty is the argument's: f32 or vecN<f32>
        if ty == "f32":
            return (f"fn forma_{name}_{mangle(ty)}(x: f32) -> bool {{ "
                    f"return (bitcast<u32>(x) & 0x7fffffffu) {CLASSIFY[name]}; }}")
        k = ty[3]
        op, bits = CLASSIFY[name].split()
        return (f"fn forma_{name}_{mangle(ty)}(x: {ty}) -> vec{k}<bool> {{ "
                f"return (bitcast<vec{k}<u32>>(x) & vec{k}<u32>(0x7fffffffu)) {op} vec{k}<u32>({bits}); }}")
    n = int(ty[3]) if ty.startswith("mat") else 0   # matCxR<f32>: C columns of R rows
    rows = int(ty[5]) if ty.startswith("mat") else 0
    cols = range(n)
    v = f"vec{n}<f32>"
    if name == "matrixCompMult":
        return (f"fn forma_matrixCompMult_{mangle(ty)}(a: {ty}, b: {ty}) -> {ty} {{ return {ty}("
                + ", ".join(f"a[{c}] * b[{c}]" for c in cols) + "); }")
    if name == "outerProduct":  # a column vector times a row vector: column i is c * r[i]
        return (f"fn forma_outerProduct_{mangle(ty)}(c: vec{rows}<f32>, r: {v}) -> {ty} {{ "
                f"return {ty}(" + ", ".join(f"c * r[{c}]" for c in cols) + "); }")
    if name == "inverse" and n == 2:  # WGSL has no inverse (W 17.6): the adjugate over det
        return (f"fn forma_inverse_{mangle(ty)}(m: {ty}) -> {ty} {{ let d = determinant(m); "
                f"return {ty}({v}(m[1][1], -m[0][1]) / d, {v}(-m[1][0], m[0][0]) / d); }}")
    if name == "inverse" and n == 4:  # Lengyel's form (Foundations of Game Engine Dev. 1, 1.7)
        return (f"fn forma_inverse_{mangle(ty)}(m: {ty}) -> {ty} {{ "
                "let a = m[0].xyz; let b = m[1].xyz; let c = m[2].xyz; let d = m[3].xyz; "
                "let x = m[0].w; let y = m[1].w; let z = m[2].w; let w = m[3].w; "
                "let k = 1.0 / (dot(cross(a, b), c * w - d * z) + dot(cross(c, d), a * y - b * x)); "
                "let s = cross(a, b) * k; let t = cross(c, d) * k; "
                "let u = (a * y - b * x) * k; let v = (c * w - d * z) * k; "
                f"return transpose({ty}(vec4<f32>(cross(b, v) + t * y, -dot(b, t)), "
                "vec4<f32>(cross(v, a) - t * x, dot(a, t)), vec4<f32>(cross(d, u) + s * w, -dot(d, s)), "
                "vec4<f32>(cross(u, c) - s * z, dot(c, s)))); }")
    if name == "inverse" and n == 3:
        return (f"fn forma_inverse_{mangle(ty)}(m: {ty}) -> {ty} {{ let d = determinant(m); "
                f"return transpose({ty}(cross(m[1], m[2]) / d, cross(m[2], m[0]) / d, "
                "cross(m[0], m[1]) / d)); }")
    raise KeyError(name)


def mangle(ty: str) -> str:
    """vec3<f32> -> vec3f, mat3x3<f32> -> mat3x3f, for a helper's name."""
    return ty.replace("<f32>", "f").replace("<i32>", "i").replace("<u32>", "u").replace(
        "<bool>", "b")
