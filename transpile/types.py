"""GLSL ES 3.00 types and the builtin function overloads (GLSL ES 3.00 spec, ch. 8)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

# name -> (scalar, rows, columns): a vector is rows x 1, a matCxR is R rows x C columns
BASIC_TYPES: dict[str, tuple[str, int, int]] = {"void": ("void", 0, 0),
                                              # an image input (a plate's uniform only)
                                              "sampler2D": ("sampler2D", 0, 0)}
for _s, _p in (("float", "vec"), ("int", "ivec"), ("uint", "uvec"), ("bool", "bvec")):
    BASIC_TYPES[_s] = (_s, 1, 1)
    for _n in (2, 3, 4):
        BASIC_TYPES[f"{_p}{_n}"] = (_s, _n, 1)
for _c in (2, 3, 4):
    BASIC_TYPES[f"mat{_c}"] = ("float", _c, _c)
    for _r in (2, 3, 4):
        BASIC_TYPES[f"mat{_c}x{_r}"] = ("float", _r, _c)
VEC_PREFIX = {"float": "vec", "int": "ivec", "uint": "uvec", "bool": "bvec"}


@dataclass(frozen=True)
class Type:
    name: str                      # basic type name or struct name
    array: Optional[int] = None    # element count of an array type
    fields: Optional[tuple] = None  # ((name, Type), ...) for a struct

    def __str__(self) -> str:
        return self.name + (f"[{self.array}]" if self.array is not None else "")

    @property
    def element(self) -> "Type":
        return Type(self.name, None, self.fields)

    @property
    def is_struct(self) -> bool:
        return self.fields is not None

    @property
    def basic(self) -> Optional[tuple[str, int, int]]:
        return None if self.array is not None else BASIC_TYPES.get(self.name)

    @property
    def scalar(self) -> Optional[str]:
        b = self.basic
        return b[0] if b else None

    @property
    def size(self) -> int:
        """Components of a scalar or vector; rows * columns of a matrix."""
        b = self.basic
        return b[1] * b[2] if b else 0

    @property
    def is_scalar(self) -> bool:
        b = self.basic
        return bool(b) and b[1] == 1 and b[2] == 1

    @property
    def is_vector(self) -> bool:
        b = self.basic
        return bool(b) and b[1] > 1 and b[2] == 1

    @property
    def is_matrix(self) -> bool:
        b = self.basic
        return bool(b) and b[2] > 1

    @property
    def cols(self) -> int:
        return self.basic[2]

    @property
    def rows(self) -> int:
        return self.basic[1]


def vec(scalar: str, n: int) -> Type:
    return Type(scalar if n == 1 else f"{VEC_PREFIX[scalar]}{n}")


def mat(cols: int, rows: int) -> Type:
    return Type(f"mat{cols}" if cols == rows else f"mat{cols}x{rows}")


FLOAT, INT, UINT, BOOL, VOID = (Type(n) for n in ("float", "int", "uint", "bool", "void"))

# Builtins, by family letter: T genType (float..vec4), I genIType, U genUType,
# B bvec of the same width; f i u b the scalars; M any matrix, S a square one.
# A family letter stands for one width throughout a signature.
_GEN = "T(T)"
BUILTINS: dict[str, list[str]] = {
    **{n: [_GEN] for n in (
        "radians degrees sin cos tan asin acos sinh cosh tanh asinh acosh atanh exp log "
        "exp2 log2 sqrt inversesqrt floor trunc round roundEven ceil fract normalize "
        "dFdx dFdy fwidth").split()},
    "atan": ["T(T,T)", "T(T)"],
    "pow": ["T(T,T)"],
    "abs": ["T(T)", "I(I)"],
    "sign": ["T(T)", "I(I)"],
    "mod": ["T(T,f)", "T(T,T)"],
    "modf": ["T(T,T)"],
    "min": ["T(T,T)", "T(T,f)", "I(I,I)", "I(I,i)", "U(U,U)", "U(U,u)"],
    "max": ["T(T,T)", "T(T,f)", "I(I,I)", "I(I,i)", "U(U,U)", "U(U,u)"],
    "clamp": ["T(T,T,T)", "T(T,f,f)", "I(I,I,I)", "I(I,i,i)", "U(U,U,U)", "U(U,u,u)"],
    "mix": ["T(T,T,T)", "T(T,T,f)", "T(T,T,B)"],
    "step": ["T(T,T)", "T(f,T)"],
    "smoothstep": ["T(T,T,T)", "T(f,f,T)"],
    "isnan": ["B(T)"], "isinf": ["B(T)"],
    "floatBitsToInt": ["I(T)"], "floatBitsToUint": ["U(T)"],
    "intBitsToFloat": ["T(I)"], "uintBitsToFloat": ["T(U)"],
    "packSnorm2x16": ["u(vec2)"], "unpackSnorm2x16": ["vec2(u)"],
    "packUnorm2x16": ["u(vec2)"], "unpackUnorm2x16": ["vec2(u)"],
    "packHalf2x16": ["u(vec2)"], "unpackHalf2x16": ["vec2(u)"],
    "length": ["f(T)"], "distance": ["f(T,T)"], "dot": ["f(T,T)"],
    "cross": ["vec3(vec3,vec3)"],
    "faceforward": ["T(T,T,T)"], "reflect": ["T(T,T)"], "refract": ["T(T,T,f)"],
    "matrixCompMult": ["M(M,M)"], "determinant": ["f(S)"], "inverse": ["S(S)"],
    "lessThan": ["B(T,T)", "B(I,I)", "B(U,U)"], "lessThanEqual": ["B(T,T)", "B(I,I)", "B(U,U)"],
    "greaterThan": ["B(T,T)", "B(I,I)", "B(U,U)"],
    "greaterThanEqual": ["B(T,T)", "B(I,I)", "B(U,U)"],
    "equal": ["B(T,T)", "B(I,I)", "B(U,U)", "B(B,B)"],
    "notEqual": ["B(T,T)", "B(I,I)", "B(U,U)", "B(B,B)"],
    "any": ["b(B)"], "all": ["b(B)"], "not": ["B(B)"],
    # image inputs (ES 3.00 §8.8), for sampler2D: the forms a plate's image reads take
    "texture": ["vec4(sampler2D,vec2)", "vec4(sampler2D,vec2,f)"],  # the last with a bias
    "textureLod": ["vec4(sampler2D,vec2,f)"],
    "texelFetch": ["vec4(sampler2D,ivec2,i)"], "textureSize": ["ivec2(sampler2D,i)"],
}
# Builtins that write through an argument, by the argument's index: a call to one is a
# write of that argument (ES 3.00 has modf; the rest are ES 3.10 and GLSL 4, listed so
# that a pass that learns them later still counts their writes).
OUT_PARAMS: dict[str, tuple] = {"modf": (1,), "frexp": (1,), "uaddCarry": (2,),
                                "usubBorrow": (2,), "umulExtended": (2, 3),
                                "imulExtended": (2, 3)}
SAMPLER = "sampler2D"
TEXTURE_FUNCTIONS = {"texture", "textureLod", "texelFetch", "textureSize"}
# ES 3.00's other texture lookups (8.8): not carried, said by name (a pasted shader's
# textureGrad was "no function named 'textureGrad' is declared")
UNCARRIED_TEXTURE = {"textureGrad", "textureOffset", "textureLodOffset", "textureGradOffset",
                     "textureProj", "textureProjLod", "textureProjGrad", "textureProjOffset",
                     "textureProjLodOffset", "textureProjGradOffset", "texelFetchOffset"}
VECTOR_ONLY = {"lessThan", "lessThanEqual", "greaterThan", "greaterThanEqual", "equal",
               "notEqual", "any", "all", "not"}
_FAMILY = {"T": "float", "I": "int", "U": "uint", "B": "bool"}
_SCALAR = {"f": "float", "i": "int", "u": "uint", "b": "bool"}
_MATRICES = [Type(n) for n, b in BASIC_TYPES.items() if b[2] > 1]


def _split(sig: str) -> tuple[str, list[str]]:
    ret, rest = sig.split("(", 1)
    return ret, [a for a in rest.rstrip(")").split(",") if a]


def _instantiate(letter: str, n: int, m: Optional[Type]) -> Type:
    if letter in _FAMILY:
        return vec(_FAMILY[letter], n)
    if letter in _SCALAR:
        return Type(_SCALAR[letter])
    if letter in ("M", "S"):
        return m
    return Type(letter)


def resolve_builtin(name: str, args: list[Type]) -> Optional[Type]:
    """The return type of builtin `name` called with exactly these argument types."""
    for sig in BUILTINS.get(name, []):
        ret, params = _split(sig)
        if len(params) != len(args):
            continue
        widths = range(2, 5) if name in VECTOR_ONLY else range(1, 5)
        mats = [t for t in _MATRICES if "S" not in params or t.rows == t.cols]
        for n in widths:
            for m in (mats if any(p in ("M", "S") for p in params) else [None]):
                if all(_instantiate(p, n, m) == a for p, a in zip(params, args)):
                    return _instantiate(ret, n, m)
    if name == "transpose" and len(args) == 1 and args[0].is_matrix:
        return mat(args[0].rows, args[0].cols)
    if name == "outerProduct" and len(args) == 2 and all(
            a.is_vector and a.scalar == "float" for a in args):
        return mat(args[1].size, args[0].size)
    return None


def is_builtin(name: str) -> bool:
    return name in BUILTINS or name in ("transpose", "outerProduct")


BUILTIN_VARIABLES = {
    "gl_FragCoord": Type("vec4"), "gl_FrontFacing": BOOL, "gl_PointCoord": Type("vec2"),
    "gl_FragDepth": FLOAT,
}
SWIZZLE_SETS = ("xyzw", "rgba", "stpq")
