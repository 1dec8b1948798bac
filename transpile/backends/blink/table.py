"""What is known about BlinkScript, in one place (../shared/docs/targets.md; F =
learn.foundry.com/nuke/developers/<version>/BlinkUserGuide). Facts marked UNVERIFIED
are choices a user report may overturn: change them here."""
from __future__ import annotations

from ... import ast as A

NAME = "Blink"
# what has no ++: Blink's vectors document none (F 16.1 Arithmetic operators), and
# the emulation's have none; passes/steps writes `v += 1` instead
STEPLESS = frozenset({"vector"})

# C++ has assignment, ++ and the comma operator as values, but a vector's ++ is written
# `v += 1` (STEPLESS) and a multi-component swizzle is expanded a component at a time,
# which a value cannot be: an assignment or step used as a value becomes statements
# before its statement, in GLSL's order (passes/sequence.py), and a loop condition,
# ?: or && / || holding one, or what a later pass takes a temporary for (a swizzle of
# a call, a call returning a struct: lowering/conditional.py), becomes ifs there too.
SEQUENCE = True


def copy_arg(arg) -> bool:
    """An out/inout argument passes/sequence.py copies in and back around the call
    (GLSL's own convention, ES 3.00 6.1.1): a multi-component swizzle and a component of
    a bool vector, which no C++ reference binds (the swizzle pass expands the copies,
    lowering/booleans.py carries the bool). Others bind one: a variable, member, element
    or component (COMPONENT_REFS); a global a callee also reads is copied by Blink's
    sequencing pass too (lowering/conditional.py; lowering/per_pixel.py copies any it
    left)."""
    t = getattr(getattr(arg, "base", None), "ty", None)
    if t is None or not t.is_vector:
        return False
    return (isinstance(arg, A.Member) and len(arg.name) > 1) or t.scalar == "bool"


# Multi-component swizzles fail in Blink ("no member named 'xyz'", targets.md): every
# one is expanded, read or written (passes/swizzle.py). A component is a reference in
# C++, so `f(v.x)` binds an out parameter to it directly.
SWIZZLE_READS = False
COMPONENT_REFS = True

# GLSL type -> Blink type. F 16.1 Types: int, float, bool, int1..4, float1..4,
# float3x3, float4x4. Foundry documents no unsigned type (F 16.1), though a public
# kernel uses one (O random.h: `inline uint wangHash(uint seed)`, Nuke 12-13): uint
# travels as int (lowering/uint.py), so a port does not lean on the undocumented type.
TYPES = {
    "void": "void", "float": "float", "int": "int", "bool": "bool", "uint": "int",
    "vec2": "float2", "vec3": "float3", "vec4": "float4",
    "ivec2": "int2", "ivec3": "int3", "ivec4": "int4",
    "uvec2": "int2", "uvec3": "int3", "uvec4": "int4",
}
# No struct: a GLSL struct and a matrix of any shape travel as their members, a variable each
# (lowering/members.py); no public kernel declares a `struct` (2026-12 search of
# greenvfx/BlinkScripts, TomMinor/Nuke-Blinkscripts, MrLixm/AgXc, obulka/blink_raymarch;
# ../shared/docs/targets.md), and Foundry's type list (F 16.1 Types) names scalars,
# vectors, matrices and fixed-size arrays only. Blink's own float3x3/float4x4 are
# row-major (Foundry, Matrices Specification Kernel) and it has no 2x2, so matrices are
# carried as columns rather than as Blink's matrix types.
# Types refused, with the reason a user reads: none now. (bvecN travels as intN of 0
# and 1, lowering/booleans.py; every matrix as its columns, lowering/members.py.)
REFUSED_TYPES: dict = {}
# Forms refused, with the reason a user reads. A vector's min/max/clamp (NaN as GL
# gives it, BOUNDS) and an int vector's abs/sign are written a component at a time, so
# an operand that is neither a variable nor its own components is evaluated once first,
# into a temporary (inside ?: or && / ||, the ?: or && / || becomes ifs so it runs only
# where GLSL runs it: passes/base.Rewriter.branching); where no statement can go first at
# all, an operand with a side effect (which each component would repeat) is refused.
PER_COMPONENT_REFUSED = ("{name}() of a vector expression with a side effect where no "
                         "statement can go before it (give it a variable first)")

# Names a kernel cannot use for its own things: C++ keywords and alternative tokens,
# Blink's own names (F; targets.md), the kernel's members, and the emulation's
# internals (so the harness compiles what Nuke would).
CPP_KEYWORDS = set("""
alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t
char16_t char32_t class compl concept const consteval constexpr constinit const_cast
continue co_await co_return co_yield decltype default delete do double dynamic_cast else
enum explicit export extern false float for friend goto if inline int long mutable
namespace new noexcept not not_eq nullptr operator or or_eq private protected public
register reinterpret_cast requires return short signed sizeof static static_assert
static_cast struct switch template this thread_local throw true try typedef typeid
typename union unsigned using virtual void volatile wchar_t while xor xor_eq
""".split())
BLINK_NAMES = set("""
kernel param local Image ImageComputationKernel ePixelWise eComponentWise eRead eWrite
eReadWrite eAccessPoint eAccessRanged1D eAccessRanged2D eAccessRandom eEdgeNone
eEdgeClamped eEdgeConstant float1 float2 float3 float4 int1 int2 int3 int4 float3x3
float4x4 lerp fabs rsqrt rcp atan2 fmod modf median log10 defineParam define init
process dst bounds
forma_blink forma_real Vec VecData only_if same Knob Registry registry Bounds
KernelGranularity ImageAccess uint
""".split())
RESERVED = CPP_KEYWORDS | BLINK_NAMES

# Every C++ keyword and kernel word a port is written with, and where Blink is shown to
# take it (a test holds every emitted kernel to this list). P = the published port,
# checked in Nuke 17.1 (../shared/reference/mandelbulb.blink); O = obulka/blink_raymarch
# (src/blink/, Nuke 12-13); G = greenvfx/BlinkScripts STMap.nk; T = TomMinor
# sdf_test.nk; F 16.1 = Foundry's Blink Language Features.
UNVERIFIED = "UNVERIFIED: no public kernel found uses it (2026-12 search of O, G, T, AgXc)"
EVIDENCE = {
    **{w: "P, G, O: the kernel's frame" for w in (
        "kernel", "ImageComputationKernel", "ePixelWise", "Image", "eWrite", "param", "local",
        "define", "defineParam", "init", "process", "dst", "bounds", "width", "height")},
    **{w: "O hdri_irradiance.blink, minMax.blink: an input read anywhere, its bounds"
       for w in ("eRead", "eAccessRandom", "eEdgeClamped", "eEdgeNone", "x1", "y1", "x2", "y2")},
    **{w: "F 16.1 Types; P" for w in ("float", "int", "bool", "void")},
    **{w: "P: if, for, break, return" for w in ("if", "for", "break", "return")},
    **{w: "O ray_march.blink, lights.h" for w in ("else", "while", "continue", "true", "false")},
    "const": "O aovs.h: const parameters",
    "template": "P: member templates (forma_ helpers)", "class": "P: template <class T>",
    # C++'s own statements, which Blink is based on (F 16.1: "based on C++", with a Flow
    # Control section); no public kernel seen uses them, so no kernel is written with
    # them: switch is an if-chain and do-while a while (lowering/control.py)
    **{w: UNVERIFIED for w in ("switch", "case", "default", "do")},
}

# The constructs a kernel can be written with beyond its words: (what, the public source,
# verified). Verified: a kernel a real Nuke compiled shows it (P, measured in Nuke 17.1;
# O, G, T: kernels published as working). harness/kernel_check.py finds each in a
# kernel's tokens and refuses one marked unverified; AVOIDED are verified only by P's
# text, and no port is written with them either (issue 22). tests/test_blink.py holds
# every committed kernel to both.
CONSTRUCTS = {
    "template": ("a function template (template <class T>)",
                 "P: the forma_ helpers, Nuke 17.1", True),
    "template-beside-function": (
        "a template beside a non-template function of the same name",
        "P compiles one (template forma_min beside int forma_min(int, int)) but calls the "
        "int one nowhere, so how Blink resolves such a call is unmeasured; no other kernel "
        "has one. Each forma_ helper is a template or a function, never both", True),
    "overload": ("non-template functions of one name overloaded on their parameter types",
                 "O conversion.h floatToInt(float2 | float3 | float4), math.h "
                 "degreesToRadians(float2 | float3)", True),
    "reference": ("a reference parameter (float& r)",
                  "P bulb_de(float3 pos, float& trap); T sdf_test.nk; O colour.h "
                  "ACESToneMap(const float3 &colour)", True),
    "inline": ("inline on a function", "O math.h, random.h (inline uint wangHash(uint seed))", True),
    "array": ("a fixed-size array (float w[3]), local or in local:",
              "O ray_march.blink: int __perm[512], float parentStack[N][M]; F 16.1 Types", True),
    "uint": ("the unsigned type uint",
             "O random.h: inline uint wangHash(uint seed) with ^, >> and *= (Nuke 12-13); "
             "Foundry's type list names none (F 16.1). Public, so the comment that Blink has "
             "no unsigned type was wrong; a port still carries uint as int "
             "(lowering/uint.py), which needs no more than int's wrap-around", True),
    "conditional": ("the conditional operator a ? b : c",
                    "O noise.h: const float u = h < 4 ? x : y", True),
    "switch": ("switch / case", UNVERIFIED + "; an if-chain instead (lowering/control.py)", False),
    "do": ("do ... while", UNVERIFIED + "; a while instead (lowering/control.py)", False),
    "non-ascii": ("a character outside printable ASCII, comments included",
                  "P's header comment has some (-- and the like, as published); no other "
                  "public kernel or .nk found has one (targets.md), and a .nk is Tcl text; "
                  "a port's comments are transliterated (encode.py)", True),
}
AVOIDED = {"template-beside-function", "non-ascii"}

# GLSL builtin -> Blink. Present in Blink (F 15.1 MathsFunctions; abs is abs(int)):
MATHS = set("sin cos tan asin acos atan atan2 exp log log2 log10 pow sqrt rsqrt floor ceil "
            "round fabs abs sign rcp fmod modf min max clamp dot cross length normalize "
            "median".split())
SAME = set("sin cos tan asin acos atan exp log log2 sqrt floor ceil pow length "
           "normalize dot cross abs sign".split())  # abs here is abs(int): a float's is fabs
RENAMED = {"inversesqrt": "rsqrt"}
# GLSL's round leaves a half's direction to the implementation (ES 3.00 8.3); the
# reference rounds it to even (llvmpipe, measured), as WGSL's round does (W 17.5.32), and
# Blink's round is C's, away from zero: mrange's Hex cogs, whose cells sit on exact
# halves, drew the other cog in half its cells (tests/plates/round_halves.glsl)
ALIASES = {"round": "roundEven"}
RENAMED_BY_ARITY = {("atan", 2): "atan2"}  # GLSL's two-argument atan (F 15.1)
RENAMED_FOR_FLOAT = {"abs": "fabs"}         # abs of a float can be ambiguous (GOTCHAS.md)
# abs of a float is fabs: abs can be ambiguous for a float (GOTCHAS.md in targets.md)
# min/max/clamp always go through forma_ templates, as the published port does: Blink's
# own take no scalar bound against a vector, and its expression templates make
# overloads ambiguous (measured in Nuke 17.1).
HELPED = {"fract", "mod", "mix", "step", "smoothstep", "distance", "radians", "degrees",
          "tanh", "sinh", "cosh", "exp2", "trunc", "reflect", "faceforward", "refract", "min", "max",
          "clamp", "modf", "roundEven", "isnan", "isinf", "asinh", "acosh", "atanh"}
# written for a scalar: a vector's is written component by component (passes/builtins),
# but for a boolean vector, which Blink has not
SCALAR_ONLY = {"roundEven", "isnan", "isinf", "asinh", "acosh", "atanh"}
# helpers written for a float alone whose vector form goes a component at a time, as a
# float vector's min/max/clamp do (lowering/integers.py): a scalar's must be the float
# function (at an infinity v * 0.0f is NaN, see BOUNDS), and a template beside a
# same-name function is a form no public kernel is shown calling (CONSTRUCTS), so each
# is one float function
FLOAT_PER_COMPONENT = {"min", "max", "clamp", "smoothstep", "exp2", "step"}
# GLSL's bit casts (ES 3.00 8.3). Blink documents none (F 15.1 lists no as_int, no
# union, and memory cannot be reinterpreted in a kernel): they are written in exact
# arithmetic, scaling by powers of two to find the exponent and the mantissa.
BITCASTS = {"floatBitsToInt", "floatBitsToUint", "intBitsToFloat", "uintBitsToFloat"}
# GLSL's packing (ES 3.00 8.4), in int arithmetic on the 32 bits (a uint travels as int)
PACKING = {"packUnorm2x16", "packSnorm2x16", "packHalf2x16", "unpackUnorm2x16",
           "unpackSnorm2x16", "unpackHalf2x16"}
# the builtins that take a uint as its 32 bits, which the int carrying it holds as they are
READS_BITS = {"uintBitsToFloat", "unpackUnorm2x16", "unpackSnorm2x16", "unpackHalf2x16"}

# The forma_ helpers, written as templates so an expression argument deduces its own
# type. Each: (text, helpers it calls). Emitted only when the port uses them.
TEMPLATES = """/* GLSL builtins Blink lacks, written as templates rather than overload sets.
   Blink's operators return expression templates (Swizzle<float,N>), so a call
   passing an expression cannot resolve against an overload set on float2
   against float3 — measured in Nuke 17.1: a float2 expression is ambiguous
   between the two, while scalar-against-vector resolves. A template deduces
   the expression's own type, so the ambiguity cannot arise. A helper is a
   template or a float function, never both: smoothstep, step and exp2 are
   float functions, a vector's written a component at a time. */"""
# Each operand has its own template parameter, so a literal (always float) beside a
# value of the kernel's own precision deduces: the double-precision reference build
# (harness/blink/blink.h, FORMA_BLINK_DOUBLE) failed on forma_smoothstep(0.0f, p_wall, x).
# What Blink's own min/max give where an operand is NaN is UNVERIFIED: Foundry lists
# min, max and clamp (F 15.1) and says nothing of NaN; targets.md has no measurement.
# GL (llvmpipe), the page and naga behave as IEEE 754 minNum/maxNum: the operand that
# is not NaN, so a ray direction with an exact zero component (0/0 in a slab test)
# still hits. So the kernel does not lean on Blink's: a float's min and max are
# written as comparisons that give minNum/maxNum whatever Blink's own does, and GLSL's
# clamp is min(max(v, lo), hi) of those (ES 3.00 8.3). The emulation's min is C++'s
# std::min (`b < a ? b : a`, the NaN operand when it is the first), the reading under
# which leaning on Blink's own would be wrong (harness/blink/blink.h).
BOUNDS = """/* GLSL's min/max/clamp, as GL gives them: the operand that is not NaN (IEEE
   minNum/maxNum), written as comparisons so as not to depend on what Blink's own
   give for a NaN; a vector's go component by component. */"""
UINT = """/* Foundry documents no unsigned type (one public kernel uses uint): a uint
   travels as an int with the same 32 bits (signed arithmetic wraps), and these
   give the operations whose meaning differs for an unsigned value. */"""
BITS = """/* GLSL's float bit casts in arithmetic: Blink documents no way to reinterpret a
   float's bits, and scaling by a power of two is exact, so the exponent is found by
   halving or doubling into [1, 2) and the mantissa read off as a whole number. A NaN
   gives 0x7fc00000, the quiet NaN; GLSL leaves a NaN's own bits to the hardware. */"""
_STEPS = ((64, "18446744073709551616.0f", "5.421010862427522e-20f"), (32, "4294967296.0f", "2.3283064365386963e-10f"),
          (16, "65536.0f", "1.52587890625e-05f"), (8, "256.0f", "0.00390625f"), (4, "16.0f", "0.0625f"),
          (2, "4.0f", "0.25f"), (1, "2.0f", "0.5f"))
# Each returns once, last: Blink drops a conditional early return from a called
# function while Vectorize is on (the published port, Nuke 17.1; kernel_check refuses
# one in a port), so the special cases are a chain of ifs setting the result.
F2BITS = ("int forma_f2bits(float x){\n"
          "    int sign = (x < 0.0f || (x == 0.0f && 1.0f / x < 0.0f)) ? (-2147483647 - 1) : 0;\n"
          "    float a = fabs(x);\n"
          "    int r = 0;\n"
          "    if (x != x) r = 2143289344;  // NaN: 0x7fc00000\n"
          "    else if (a == 0.0f) r = sign;\n"
          "    else if (a - a != a - a) r = sign | 2139095040;  // infinity: 0x7f800000\n"
          "    else if (a < 1.1754943508222875e-38f) r = sign | int(a * 8.507059173023462e+37f * 8388608.0f);  // subnormal\n"
          "    else {\n"
          "        int e = 0;\n"
          + "".join(f"        if (a >= {up}) {{ a *= {down}; e += {k}; }}\n" for k, up, down in _STEPS)
          + "".join(f"        if (a * {up} < 2.0f) {{ a *= {up}; e -= {k}; }}\n" for k, up, down in _STEPS)
          + "        r = sign | ((e + 127) << 23) | int((a - 1.0f) * 8388608.0f);\n"
          "    }\n"
          "    return r;\n}")
BITS2F = ("float forma_bits2f(int b){\n"
          "    int e = (b >> 23) & 255;\n"
          "    int f = b & 8388607;\n"
          "    float s = b < 0 ? -1.0f : 1.0f;\n"
          "    float zero = 0.0f;\n"
          "    float r = 0.0f;\n"
          "    if (e == 255) r = f != 0 ? zero / zero : s / zero;  // NaN, infinity\n"
          "    else if (e == 0) r = s * (float(f) * 1.1920928955078125e-07f) * 1.1754943508222875e-38f;  // subnormal\n"
          "    else {\n"
          "        float m = 1.0f + float(f) * 1.1920928955078125e-07f;\n"
          "        int k = e - 127;\n"
          + "".join(f"        if (k >= {k}) {{ m *= {up}; k -= {k}; }}\n" for k, up, down in _STEPS)
          + "".join(f"        if (k <= -{k}) {{ m *= {down}; k += {k}; }}\n" for k, up, down in _STEPS)
          + "        r = s * m;\n"
          "    }\n"
          "    return r;\n}")
PACK = """/* GLSL's packing (ES 3.00 8.4): the first component in the low 16 bits, each
   rounded to nearest (ES leaves a half-way case to the implementation); half
   floats rounded to nearest even, as IEEE 754 converts, through the bit casts. */"""
F2H = """int forma_f2h(float x){
    int b = forma_f2bits(x);
    int s = forma_shr(b, 16) & 32768;
    int e = (forma_shr(b, 23) & 255) - 112;
    int m = b & 8388607;
    int r = 0;
    if ((b & 2147483647) > 2139095040) r = s | 32256;  // NaN: 0x7e00
    else if (e >= 31) r = s | 31744;  // too large, or infinite: 0x7c00
    else if (e < -10) r = s;  // under half the least subnormal half
    else if (e <= 0) {  // a subnormal half, or zero
        m = m | 8388608;
        int shift = 14 - e;
        int h = forma_shr(m, shift);
        int rem = m - h * (1 << shift);
        int half = 1 << (shift - 1);
        r = s | (rem > half || (rem == half && (h & 1) != 0) ? h + 1 : h);
    } else {
        int h = e * 1024 + forma_shr(m, 13);
        int rem = m & 8191;
        r = s | (rem > 4096 || (rem == 4096 && (h & 1) != 0) ? h + 1 : h);  // a carry rounds up the exponent
    }
    return r;
}"""
H2F = """float forma_h2f(int h){
    int s = (h & 32768) != 0 ? (-2147483647 - 1) : 0;
    int e = forma_shr(h, 10) & 31;
    int m = h & 1023;
    float r = 0.0f;
    if (e == 0) r = (s != 0 ? -1.0f : 1.0f) * float(m) * 5.9604644775390625e-08f;  // m * 2^-24
    else if (e == 31) r = forma_bits2f(s | 2139095040 | m * 8192);  // infinity, NaN
    else r = forma_bits2f(s | (e + 112) * 8388608 | m * 8192);
    return r;
}"""
PACKERS = {
    "forma_packUnorm2x16": ("int forma_packUnorm2x16(float2 v){ "
                            "return int(floor(clamp(v.x, 0.0f, 1.0f) * 65535.0f + 0.5f)) + "
                            "int(floor(clamp(v.y, 0.0f, 1.0f) * 65535.0f + 0.5f)) * 65536; }", ()),
    "forma_packSnorm2x16": ("int forma_packSnorm2x16(float2 v){ "
                            "return (int(floor(clamp(v.x, -1.0f, 1.0f) * 32767.0f + 0.5f)) & 65535) + "
                            "(int(floor(clamp(v.y, -1.0f, 1.0f) * 32767.0f + 0.5f)) & 65535) * 65536; }", ()),
    "forma_packHalf2x16": ("int forma_packHalf2x16(float2 v){ return forma_f2h(v.x) + forma_f2h(v.y) * 65536; }",
                           ("forma_f2h",)),
    "forma_unpackUnorm2x16": ("float2 forma_unpackUnorm2x16(int p){ "
                              "return float2(float(p & 65535), float(forma_shr(p, 16))) / 65535.0f; }", ("forma_shr",)),
    "forma_snorm16": ("float forma_snorm16(int b){ return clamp(float(b >= 32768 ? b - 65536 : b) / 32767.0f, "
                      "-1.0f, 1.0f); }", ()),
    "forma_unpackSnorm2x16": ("float2 forma_unpackSnorm2x16(int p){ "
                              "return float2(forma_snorm16(p & 65535), forma_snorm16(forma_shr(p, 16))); }",
                              ("forma_snorm16", "forma_shr")),
    "forma_unpackHalf2x16": ("float2 forma_unpackHalf2x16(int p){ "
                             "return float2(forma_h2f(p & 65535), forma_h2f(forma_shr(p, 16))); }",
                             ("forma_h2f", "forma_shr")),
}
HELPERS: dict[str, tuple[str, tuple]] = {
    "forma_fract": ("template <class T> T forma_fract(T v){ return v - floor(v); }", ()),
    "forma_mod": ("template <class T, class S> T forma_mod(T x, S y){ return x - y * floor(x / y); }", ()),
    # (NaN: see BOUNDS) a float's min and max compare in the kernel itself, returning the
    # operand that is not NaN; a float vector's go component by component
    # (lowering/integers.py), so each is a float function, with an int overload beside
    # it where the plate takes an int's (overloads on types: O conversion.h, CONSTRUCTS)
    "forma_min": ("float forma_min(float a, float b){ return b < a || a != a ? b : a; }", ()),
    "forma_max": ("float forma_max(float a, float b){ return a < b || a != a ? b : a; }", ()),
    "forma_clamp": ("float forma_clamp(float v, float lo, float hi){ return forma_min(forma_max(v, lo), hi); }",
                    ("forma_min", "forma_max")),
    "forma_min:int": ("int forma_min(int a, int b){ return min(a, b); }", ()),
    "forma_max:int": ("int forma_max(int a, int b){ return max(a, b); }", ()),
    "forma_clamp:int": ("int forma_clamp(int v, int lo, int hi){ return clamp(v, lo, hi); }", ()),
    "forma_mix": ("/* GLSL mix is x * (1 - a) + y * a, as the spec defines it. */\n"
                  "template <class T, class U, class S> T forma_mix(T x, U y, S a){ return x * (1.0f - a) + y * a; }", ()),
    "forma_step": ("/* GLSL step(edge, x) is 1 where x >= edge, else 0: 0 where either is NaN,\n"
                   "   as WGSL defines it and GL (llvmpipe) and naga give it. */\n"
                   "float forma_step(float e, float x){ return x >= e ? 1.0f : 0.0f; }", ()),
    "forma_smoothstep": ("float forma_smoothstep(float a, float b, float x){\n"
                         "    float t = forma_clamp((x - a) / (b - a), 0.0f, 1.0f);\n"
                         "    return t * t * (3.0f - 2.0f * t);\n}", ("forma_clamp",)),
    "forma_distance": ("template <class T, class U> float forma_distance(T a, U b){ return length(a - b); }", ()),
    "forma_radians": ("template <class T> T forma_radians(T d){ return d * 0.017453292519943295f; }", ()),
    "forma_degrees": ("template <class T> T forma_degrees(T r){ return r * 57.29577951308232f; }", ()),
    "forma_tanh": ("/* exp of -2|x| never overflows, so tanh saturates to +-1 rather than inf/inf. */\n"
                   "template <class T> T forma_tanh(T x){ T e = exp(fabs(x) * -2.0f); "
                   "return sign(x) * (1.0f - e) / (1.0f + e); }", ()),
    "forma_sinh": ("template <class T> T forma_sinh(T x){ return (exp(x) - exp(-x)) * 0.5f; }", ()),
    "forma_cosh": ("template <class T> T forma_cosh(T x){ return (exp(x) + exp(-x)) * 0.5f; }", ()),
    # pow of 2, not exp(x ln 2): 2 to a whole number is then exact, as GLSL's exp2 is on
    # llvmpipe (tests/plates/bit_casts builds its values so), and exp2(inf) = inf
    "forma_exp2": ("float forma_exp2(float x){ return pow(2.0f, x); }", ()),
    "forma_trunc": ("template <class T> T forma_trunc(T x){ return sign(x) * floor(fabs(x)); }", ()),
    "forma_reflect": ("template <class T, class U> T forma_reflect(T i, U n){ return i - n * (2.0f * dot(n, i)); }", ()),
    # no ?: between vectors: Blink's operators return expression templates, so `n` and
    # `-n` (or `i * 0.0f` and a sum) are two types; an if on a variable of T is one
    "forma_faceforward": ("template <class T> T forma_faceforward(T n, T i, T nref){ "
                          "T r = n; if (!(dot(nref, i) < 0.0f)) r = -n; return r; }", ()),
    # GLSL ES 3.00 8.5: past the critical angle (k < 0) the result is a zero vector
    "forma_refract": ("template <class T, class U, class S> T forma_refract(T i, U n, S eta){ "
                      "float d = dot(n, i); float k = 1.0f - eta * eta * (1.0f - d * d); "
                      "T r = i * 0.0f; if (k >= 0.0f) r = i * eta - n * (eta * d + sqrt(k)); "
                      "return r; }", ()),
    "forma_shr": ("/* a logical right shift: the arithmetic shift, with the copies of the sign bit\n"
                  "   masked off */\n"
                  "int forma_shr(int x, int s){ return s == 0 ? x : (x >> s) & (0x7fffffff >> (s - 1)); }", ()),
    "forma_ult": ("/* unsigned a < b: flipping both sign bits turns unsigned order into signed order */\n"
                  "bool forma_ult(int a, int b){ return (a ^ (-2147483647 - 1)) < (b ^ (-2147483647 - 1)); }", ()),
    "forma_udiv": ("/* unsigned division out of signed parts (Hacker's Delight, 9-3) */\n"
                   "int forma_udiv(int a, int b){\n"
                   "    int r = 0;\n"
                   "    if (b < 0) r = forma_ult(a, b) ? 0 : 1;\n"
                   "    else if (a >= 0) r = a / b;\n"
                   "    else {\n"
                   "        int q = (forma_shr(a, 1) / b) << 1;\n"
                   "        r = q + (forma_ult(a - q * b, b) ? 0 : 1);\n"
                   "    }\n"
                   "    return r;\n}", ("forma_ult", "forma_shr")),
    "forma_umod": ("int forma_umod(int a, int b){ return a - forma_udiv(a, b) * b; }", ("forma_udiv",)),
    "forma_u2f": ("/* A uint read back as a float. It travels as an int, so a value past\n"
                  "   2^31 arrives as a negative int and float() of it is negative. The high and\n"
                  "   low halves are exact floats, so the sum is rounded once, as GLSL rounds. */\n"
                  "float forma_u2f(int u){ return float(forma_shr(u, 16)) * 65536.0f + float(u & 65535); }",
                  ("forma_shr",)),
    "forma_f2u": ("int forma_f2u(float f){ return f >= 2147483648.0f ? int(f - 4294967296.0f) : int(f); }", ()),
    "forma_umin": ("int forma_umin(int a, int b){ return forma_ult(b, a) ? b : a; }", ("forma_ult",)),
    "forma_umax": ("int forma_umax(int a, int b){ return forma_ult(a, b) ? b : a; }", ("forma_ult",)),
    "forma_uclamp": ("int forma_uclamp(int v, int lo, int hi){ return forma_umin(forma_umax(v, lo), hi); }",
                     ("forma_umin", "forma_umax")),
    "forma_modf": ("/* GLSL modf: the whole part through i, the fraction returned, both with x's sign */\n"
                   "template <class T> T forma_modf(T x, T& i){ i = forma_trunc(x); return x - i; }",
                   ("forma_trunc",)),
    # NaN is the one value unequal to itself; infinity the one whose difference with
    # itself is NaN while it equals itself (no constant, so the float64 build agrees)
    "forma_isnan": ("bool forma_isnan(float x){ return x != x; }", ()),
    "forma_isinf": ("bool forma_isinf(float x){ return x - x != x - x && x == x; }", ()),
    # GLSL ES 3.00 8.1's inverse hyperbolics (Blink lists none, F 15.1) as their log
    # formulas, each through log1p where its argument is near 1, so asinh and atanh
    # keep their accuracy near 0 and acosh near 1; past 1e18 x*x would overflow, and
    # ln(2x) is asinh and acosh there to float precision
    "forma_log1p": ("/* log(1 + y) accurate for a small y: log(u) scaled by y over what 1 + y\n"
                    "   really added (u - 1), exact where u is 1 (Goldberg, 1991, thm. 4) */\n"
                    "float forma_log1p(float y){ float u = 1.0f + y; float d = u - 1.0f; "
                    "return d == 0.0f ? y : log(u) * (y / d); }", ()),
    "forma_asinh": ("float forma_asinh(float x){ float a = fabs(x); "
                    "float r = a > 1.0e18f ? log(a) + 0.6931471805599453f : "
                    "forma_log1p(a + a * a / (1.0f + sqrt(1.0f + a * a))); "
                    "return x < 0.0f ? -r : r; }", ("forma_log1p",)),
    "forma_acosh": ("float forma_acosh(float x){ float t = x - 1.0f; "
                    "return x > 1.0e18f ? log(x) + 0.6931471805599453f : "
                    "forma_log1p(t + sqrt(t * (t + 2.0f))); }", ("forma_log1p",)),
    "forma_atanh": ("float forma_atanh(float x){ float a = fabs(x); "
                    "float r = 0.5f * forma_log1p(2.0f * a / (1.0f - a)); "
                    "return x < 0.0f ? -r : r; }", ("forma_log1p",)),
    **PACKERS,
    "forma_f2h": (F2H, ("forma_f2bits", "forma_shr")),
    "forma_h2f": (H2F, ("forma_bits2f", "forma_shr")),
    "forma_f2bits": (F2BITS, ()),
    "forma_bits2f": (BITS2F, ()),
    "forma_floatBitsToInt": ("int forma_floatBitsToInt(float x){ return forma_f2bits(x); }", ("forma_f2bits",)),
    "forma_floatBitsToUint": ("int forma_floatBitsToUint(float x){ return forma_f2bits(x); }", ("forma_f2bits",)),
    "forma_intBitsToFloat": ("float forma_intBitsToFloat(int b){ return forma_bits2f(b); }", ("forma_bits2f",)),
    "forma_uintBitsToFloat": ("float forma_uintBitsToFloat(int b){ return forma_bits2f(b); }", ("forma_bits2f",)),
    "forma_roundEven": ("/* round half to even: floor(x + 0.5), one less where x was halfway to an odd\n"
                        "   whole number (GLSL's roundEven; its round may pick either) */\n"
                        "float forma_roundEven(float x){\n"
                        "    float r = floor(x + 0.5f);\n"
                        "    return (r - x == 0.5f && fmod(r, 2.0f) != 0.0f) ? r - 1.0f : r;\n}", ()),
}
GROUPS = [  # the order helpers are emitted in, each group under its comment: every helper
    # after the helpers it calls (forma_smoothstep calls forma_clamp), as the published
    # port defines its clamp/min/max templates before anything that calls them
    (BOUNDS, ["forma_min", "forma_max", "forma_clamp", "forma_min:int", "forma_max:int",
              "forma_clamp:int"]),
    (TEMPLATES, ["forma_fract", "forma_mod", "forma_mix", "forma_step", "forma_smoothstep",
                 "forma_distance", "forma_radians", "forma_degrees", "forma_tanh", "forma_sinh",
                 "forma_cosh", "forma_log1p", "forma_asinh", "forma_acosh", "forma_atanh",
                 "forma_exp2", "forma_trunc", "forma_modf", "forma_roundEven",
                 "forma_isnan", "forma_isinf",
                 "forma_reflect", "forma_faceforward", "forma_refract"]),
    (UINT, ["forma_shr", "forma_ult", "forma_udiv", "forma_umod", "forma_u2f", "forma_f2u",
            "forma_umin", "forma_umax", "forma_uclamp"]),
    (BITS, ["forma_f2bits", "forma_bits2f", "forma_floatBitsToInt", "forma_floatBitsToUint",
            "forma_intBitsToFloat", "forma_uintBitsToFloat"]),
    (PACK, ["forma_f2h", "forma_h2f", *PACKERS]),
]
