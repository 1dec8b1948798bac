"""The expressions of harness/progen.py's programs (Csmith's idea, for GLSL ES
3.00): program k of seed s is always the same text. harness/difftest.py renders each
through every port and compares.

What keeps a program's meaning one meaning on every target (the rules, by value class):
- float values are EXACT dyadic rationals: every float expression carries a bound
  (magnitude, fraction bits) and an operation is generated only while magnitude bits plus
  fraction bits stay within BITS (< 24), so + - * and division by a power of two round
  nowhere, on any target, fused or not. A stored float holds at most FLOAT_MAG and
  FRAC bits: a wider value is re-quantised (a floor of a value that is never an integer,
  see `margin`) and clamped on its way in.
- a discontinuity (floor, fract, mod, sign, step, <, int()) is only ever applied to
  `e + margin(e)`, where the margin is half the finest step e can take: a value that is
  never on the edge, by a margin far wider than any ulp.
- inexact builtins (sin, exp, sqrt, ...) feed only the colour (continuously) or a
  comparison against a threshold off the value grid (rarely close; measured by
  difftest's nudge test).
- int values stay within INT_MAG at every statement boundary (no signed overflow, which
  C++ leaves undefined); uint values wrap freely (defined everywhere).
- int / and % only of a non-negative value by a non-zero one; shifts by 0..31; array
  indices masked or clamped; out params written first; locals initialised.
- EVALUATION ORDER: GLSL ES leaves the order of operands undefined, so an expression
  never reads a variable that another of its operands writes (through ++/--, an out
  argument or a called function's global), and never writes one variable twice. Only
  &&, || and ?: sequence their operands, so only there may one side write what the
  other reads. Two out/inout arguments never alias (copy-out order is undefined too),
  though two parts of one variable that share no component may; one `in` and one
  out/inout may.
"""
from __future__ import annotations

import math
import random
from dataclasses import dataclass, field

BITS = 20          # magnitude + fraction bits an exact float may use (float32 has 24)
FLOAT_MAG, FRAC = 16.0, 6    # what a stored float holds
INT_MAG = 4096               # what a stored int holds at a statement boundary
INT_READ = 2 * INT_MAG       # what a read may see (++ in an expression, before the fix-up)
INT_LIMIT = 2 ** 30

VEC = {("f", 1): "float", ("i", 1): "int", ("u", 1): "uint", ("b", 1): "bool",
       **{(k, n): p + f"vec{n}" for k, p in (("f", ""), ("i", "i"), ("u", "u"), ("b", "b"))
          for n in (2, 3, 4)}}
KIND = {v: k for k, v in VEC.items()}
MATS = ["mat2", "mat3", "mat2x3", "mat3x2", "mat4x2", "mat2x4"]


def mat_shape(ty: str) -> tuple[int, int]:
    """(columns, rows)."""
    s = ty[3:]
    return (int(s), int(s)) if "x" not in s else (int(s[0]), int(s[2]))


def mat_name(c: int, r: int) -> str:
    return f"mat{c}" if c == r else f"mat{c}x{r}"


def flit(x: float) -> str:
    """A float literal, exactly the value (every value here is dyadic)."""
    text = repr(float(x))
    return text if ("." in text or "e" in text) else text + ".0"


def bits(mag: float, frac: int) -> int:
    return math.ceil(math.log2(mag + 1)) + frac


@dataclass
class E:
    """A generated expression: its text, type, value bound and what it reads/writes."""
    t: str
    ty: str
    mag: float = 0.0
    frac: int = 0
    exact: bool = True
    reads: frozenset = frozenset()
    writes: frozenset = frozenset()


def margin(e: E) -> str:
    return flit(2.0 ** -(e.frac + 1))


def clash(parts) -> bool:
    """The evaluation-order rule: no operand writes what another reads or writes."""
    for i, a in enumerate(parts):
        for j, b in enumerate(parts):
            if i != j and a.writes & (b.reads | b.writes):
                return True
    return False


def joined(parts) -> dict:
    return {"reads": frozenset().union(*(p.reads for p in parts)),
            "writes": frozenset().union(*(p.writes for p in parts))}


# Matrices whose constant scalar constructor the reference renderer itself builds wrong:
# Mesa 22.3.6's llvmpipe folds mat4x2(s)'s column 3 to (s, 0) where GLSL ES 3.00 (5.4.2)
# says (0, 0) (programs 1703 and 2025 of seed 0; docs/difftest.md). A differing render
# there is the reference's, so the generator spells these out column by column; the
# ports' own constructor is held to the spec by tests/test_wgsl.py.
REFERENCE_WRONG = frozenset({"mat4x2"})

# Constructs a back end has a known bug or refusal for, by name (--avoid-known skips them)
KNOWN = frozenset({"^^", "~", "sign(int)", "ivec min/max/clamp/abs", "uvec<<uvec", "fall-through",
                   "++ swizzle", "global out arg", "ternary side effects", "case temps",
                   "live int",
                   # refusals, not bugs, that would hide the rest of a program from a port:
                   "uint shift overflow",   # WGSL: a constant u32 << that shifts bits out
                   "++ in expr"})           # WGSL: ++/-- as statements only


@dataclass
class Var:
    name: str
    ty: str
    arr: int = 0            # array length, 0 for none
    writable: bool = True
    mag: float = FLOAT_MAG  # read bound (floats/ints)
    frac: int = FRAC
    glob: bool = False


@dataclass
class Fn:
    name: str
    ret: str
    params: list            # [(qual, ty, name)]
    reads: frozenset
    writes: frozenset       # globals


@dataclass
class Gen:
    rnd: random.Random
    structs: dict = field(default_factory=dict)   # name -> [(ty, name, arr)]
    scopes: list = field(default_factory=list)
    fns: list = field(default_factory=list)
    lines: list = field(default_factory=list)
    indent: int = 1
    loop_depth: int = 0
    counter: int = 0
    in_fn: Fn | None = None
    uses: set = field(default_factory=set)       # what the program exercises, for coverage
    bumped: set = field(default_factory=set)     # ints ++/-- pushed past INT_MAG this statement
    fn_writes: set = field(default_factory=set)  # globals the function being made writes
    # known bug classes to steer clear of (KNOWN), so a run can find new ones
    avoid: frozenset = frozenset()
    swizzles: dict = field(default_factory=dict)  # a swizzle place -> (its vector, components)

    # ---- names and scopes ------------------------------------------------------------
    def fresh(self, prefix: str) -> str:
        self.counter += 1
        return f"{prefix}{self.counter}"

    def vars(self):
        for scope in self.scopes:
            yield from scope

    def declare(self, v: Var):
        self.scopes[-1].append(v)

    def emit(self, text: str):
        self.lines.append("    " * self.indent + text)

    def chance(self, p: float) -> bool:
        return self.rnd.random() < p

    # ---- places: every readable/writable path of the variables in scope -------------
    def paths(self, writable: bool = False):
        """(text, type, root, var) for each variable, component, member and element."""
        out = []
        for v in self.vars():
            if writable and not v.writable:
                continue
            if v.arr:
                for i in range(v.arr):
                    out += self.sub_paths(f"{v.name}[{i}]", v.ty, v)
            else:
                out += self.sub_paths(v.name, v.ty, v)
        return out

    def sub_paths(self, text: str, ty: str, v: Var):
        out = [(text, ty, v.name, v)]
        if ty in self.structs:
            for fty, fname, arr in self.structs[ty]:
                if arr:
                    for i in range(arr):
                        out += self.sub_paths(f"{text}.{fname}[{i}]", fty, v)
                else:
                    out += self.sub_paths(f"{text}.{fname}", fty, v)
        elif ty in KIND and KIND[ty][1] > 1:
            k, n = KIND[ty]
            for c in "xyzw"[:n]:
                out.append(self.swizzled(text, c, c, k, v))
            if n > 2 and self.chance(0.5):
                sw = "".join(self.rnd.sample("xyzw"[:n], 2))
                out.append(self.swizzled(text, sw, sw, k, v))
            if n > 2 and self.chance(0.25):  # a swizzle of a swizzle: v.zyx.yz is v.yx
                outer = "".join(self.rnd.sample("xyzw"[:n], 3))
                inner = "".join(self.rnd.sample("xyz", self.rnd.choice((1, 2))))
                out.append(self.swizzled(text, f"{outer}.{inner}",
                                         "".join(outer["xyz".index(c)] for c in inner), k, v))
        elif ty in MATS:
            c, r = mat_shape(ty)
            for i in range(c):
                out.append((f"{text}[{i}]", VEC[("f", r)], v.name, v))
        return out

    def swizzled(self, text: str, sw: str, comps: str, k: str, v: Var):
        """The place `text.sw`, which is `comps` of `text` (recorded for apart())."""
        self.swizzles[f"{text}.{sw}"] = (text, comps)
        return (f"{text}.{sw}", VEC[(k, len(comps))], v.name, v)

    def nested(self, text: str) -> bool:
        """Whether a place is a swizzle of a swizzle."""
        return text in self.swizzles and "." in text[len(self.swizzles[text][0]) + 1:]

    def apart(self, p: str, q: str) -> bool:
        """Whether two places share no component: other variables, other elements or
        members, or swizzles of one vector with no component in common (a[0] and a[1],
        v.zyx.yz and v.w); a place and a part of it (s and s.c, v and v.x) are not."""
        (bp, cp), (bq, cq) = self.swizzles.get(p, (p, None)), self.swizzles.get(q, (q, None))
        if bp == bq:
            return cp is not None and cq is not None and not set(cp) & set(cq)
        return not any(b.startswith(a) and b[len(a)] in ".[" for a, b in ((bp, bq), (bq, bp)))

    def read_path(self, ty: str):
        cands = [p for p in self.paths() if p[1] == ty]
        if not cands:
            return None
        text, _, root, v = self.rnd.choice(cands)
        return E(text, ty, v.mag, v.frac, True, frozenset({root}))

    # ---- expressions ---------------------------------------------------------------
    def expr(self, ty: str, d: int, pure: bool = False) -> E:
        """An expression of type `ty` within the value rules; `pure`: no side effects."""
        for _ in range(6):
            bumped = set(self.bumped)
            e = self.try_expr(ty, d, pure)
            if e is not None and (not pure or not e.writes):
                self.note_globals(e.writes)
                return e
            self.bumped = bumped  # a discarded attempt's ++ is not in the program
        return self.literal(ty)

    def note_globals(self, names):
        """A function being made writes the globals its expressions write."""
        if self.in_fn is not None:
            self.fn_writes |= {v.name for v in self.vars() if v.glob and v.name in names}

    def try_expr(self, ty: str, d: int, pure: bool):
        if ty in MATS:
            return self.mat_expr(ty, d, pure)
        if ty in self.structs:
            return self.read_path(ty) or self.struct_ctor(ty, d, pure)
        k, n = KIND[ty]
        if d <= 0 or self.chance(0.25):
            return (self.read_path(ty) if self.chance(0.7) else None) or self.literal(ty)
        pick = self.rnd.choice(getattr(self, f"ops_{k}")(n, pure))
        e = pick(ty, d - 1, pure)
        if e is not None and k == "f" and e.exact and bits(e.mag, e.frac) > BITS:
            return None
        if e is not None and k == "i" and e.mag > INT_LIMIT:
            return None
        return e

    def literal(self, ty: str) -> E:
        if ty in self.structs:
            return self.struct_ctor(ty, 0, True)
        if ty in MATS:
            c, r = mat_shape(ty)
            s = flit(self.rnd.randint(-8, 8) / 4)
            if ty not in REFERENCE_WRONG:
                return E(f"{ty}({s})", ty, 2.0, 2)
            zero = "0.0"
            cols = [f"vec{r}({', '.join(s if i == j else zero for i in range(r))})"
                    for j in range(c)]  # the same matrix, spelled out column by column
            return E(f"{ty}({', '.join(cols)})", ty, 2.0, 2)
        k, n = KIND[ty]
        one = {"f": lambda: flit(self.rnd.randint(-16, 16) / 8),
               "i": lambda: str(self.rnd.randint(-9, 40)),
               "u": lambda: self.rnd.choice(["0u", "1u", "3u", "255u", "747796405u",
                                             "0x9E3779B9u", "2891336453u", "7u"]),
               "b": lambda: self.rnd.choice(["true", "false"])}[k]
        if n == 1:
            t = one()
        else:
            t = f"{ty}({', '.join(one() for _ in range(n))})"
        mag = {"f": 2.0, "i": 40.0}.get(k, 0.0)
        return E(t, ty, mag, 3 if k == "f" else 0)

    def combine(self, text: str, ty: str, parts, **bound) -> E | None:
        if clash(parts):
            return None
        exact = all(p.exact for p in parts)
        return E(text, ty, exact=exact, **bound, **joined(parts))

    def sub2(self, ty, d, pure):
        return self.expr(ty, d, pure), self.expr(ty, d, pure)

    # float -----------------------------------------------------------------------
    def ops_f(self, n, pure):
        ops = [self.f_add, self.f_add, self.f_mul, self.f_neg, self.f_half, self.f_minmax,
               self.f_robust, self.f_ternary, self.f_ctor, self.f_from_int, self.call]
        if n == 1:
            ops += [self.f_dot, self.f_swz]
        else:
            ops += [self.f_matvec, self.f_swz, self.f_mixb]
        if n == 3:
            ops.append(self.f_cross)
        if not pure:
            ops.append(self.f_modf)
        if n > 1:
            ops.append(self.f_faceforward)
        if n == 2:
            ops.append(self.f_half_trip)
        return ops

    def f_faceforward(self, ty, d, pure):
        """faceforward(N, I, Nref): N or -N by the sign of dot(Nref, I), which must be
        exact (in any order, fused or not) for the sign to be every target's."""
        nv, i, ref = (self.expr(ty, d - 1, pure) for _ in range(3))
        n = KIND[ty][1]
        if not (i.exact and ref.exact) or bits(n * i.mag * ref.mag, i.frac + ref.frac) > BITS:
            return None
        self.uses.add("faceforward")
        return self.combine(f"faceforward({nv.t}, {i.t}, {ref.t})", ty, [nv, i, ref],
                            mag=nv.mag, frac=nv.frac)

    def f_half_trip(self, ty, d, pure):
        """unpackHalf2x16(packHalf2x16(v)) of a v float16 holds exactly (a stored value:
        at most 16 with 6 fraction bits, 11 significant bits), so it is v again."""
        a = self.expr(ty, d - 1, pure)
        if not a.exact:
            return None
        self.uses.add("packHalf2x16")
        return E(f"unpackHalf2x16(packHalf2x16({self.fit(a)}))", ty, min(a.mag, FLOAT_MAG),
                 min(a.frac, FRAC), True, a.reads, a.writes)

    def f_modf(self, ty, d, pure):
        """modf(x, v): the fraction, the whole part written through the out argument into
        a variable, a component or an element (a file-scope one too), which it fits."""
        a = self.expr(ty, d - 1, pure)
        cands = [p for p in self.paths(True) if p[1] == ty and p[3].mag >= FLOAT_MAG
                 and p[3].frac >= FRAC and p[2] not in a.reads | a.writes]
        if pure or not a.exact or not cands:
            return None
        text, _, root, _ = self.rnd.choice(cands)
        self.uses.add("modf")
        return E(f"modf({self.fit(a)}, {text})", ty, 1.0, min(a.frac, FRAC), True, a.reads,
                 a.writes | {root})

    def f_add(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        op = self.rnd.choice("+-")
        return self.combine(f"({a.t} {op} {b.t})", ty, [a, b], mag=a.mag + b.mag,
                            frac=max(a.frac, b.frac))

    def f_mul(self, ty, d, pure):
        a = self.expr(ty, d, pure)
        b = self.expr(self.rnd.choice([ty, "float"]), d, pure)
        if self.chance(0.3):
            self.uses.add("compound-expr")
        return self.combine(f"({a.t} * {b.t})", ty, [a, b], mag=a.mag * b.mag,
                            frac=a.frac + b.frac)

    def f_neg(self, ty, d, pure):
        a = self.expr(ty, d, pure)
        t = f"(-({a.t}))" if a.t.startswith("-") else f"(-{a.t})"
        return E(t, ty, a.mag, a.frac, a.exact, a.reads, a.writes)

    def f_half(self, ty, d, pure):
        a = self.expr(ty, d, pure)
        k = self.rnd.choice([2, 4, 8])
        return E(f"({a.t} / {flit(k)})", ty, a.mag / k, a.frac + int(math.log2(k)), a.exact,
                 a.reads, a.writes)

    def f_minmax(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        fn = self.rnd.choice(["min", "max", "abs", "clamp"])
        self.uses.add(fn)
        bound = {"mag": max(a.mag, b.mag), "frac": max(a.frac, b.frac)}
        if fn == "abs":
            return E(f"abs({a.t})", ty, a.mag, a.frac, a.exact, a.reads, a.writes)
        if fn == "clamp":
            lo = self.rnd.randint(-8, 0) / 4
            return self.combine(f"clamp({a.t}, {flit(lo)}, {flit(lo + 2)})", ty, [a],
                                mag=max(abs(lo), abs(lo + 2)), frac=max(a.frac, 2))
        return self.combine(f"{fn}({a.t}, {b.t})", ty, [a, b], **bound)

    def f_robust(self, ty, d, pure):
        """A discontinuity of a value that is never on its edge."""
        a = self.expr(ty, d, pure)
        if not a.exact:
            return None
        m = margin(a)
        fn = self.rnd.choice(["floor", "ceil", "fract", "sign", "mod", "step", "round",
                              "trunc", "roundEven"])
        self.uses.add(fn)
        x = f"({a.t} + {m})"
        if fn == "fract":
            return E(f"fract{x}", ty, 1.0, a.frac + 1, True, a.reads, a.writes)
        if fn == "mod":
            k = self.rnd.choice([1.0, 2.0, 4.0])
            return E(f"mod{x[:-1]}, {flit(k)})", ty, k, a.frac + 1, True, a.reads, a.writes)
        if fn == "sign":
            return E(f"sign{x}", ty, 1.0, 0, True, a.reads, a.writes)
        if fn == "step":
            return E(f"step({m}, {a.t})", ty, 1.0, 0, True, a.reads, a.writes)
        if fn in ("round", "roundEven"):  # x + margin is never halfway either: shift by a quarter
            x = f"({a.t} + {flit(2.0 ** -(a.frac + 2))})"
            return E(f"{fn}{x}", ty, a.mag + 1, 0, True, a.reads, a.writes)
        return E(f"{fn}{x}", ty, a.mag + 1, 0, True, a.reads, a.writes)

    def f_ternary(self, ty, d, pure):
        c = self.expr("bool", d, pure)
        a, b = self.sub2(ty, d, pure or "ternary side effects" in self.avoid)
        self.uses.add("?:")
        if clash([a, c]) or clash([b, c]):
            return None
        # ?: sequences its condition first, and runs one branch only
        return E(f"({c.t} ? {a.t} : {b.t})", ty, max(a.mag, b.mag), max(a.frac, b.frac),
                 a.exact and b.exact and c.exact, *joined([a, b, c]).values())

    def f_ctor(self, ty, d, pure):
        k, n = KIND[ty]
        if n == 1:
            return None
        parts, left = [], n
        while left:
            m = self.rnd.randint(1, min(left, 3))
            parts.append(self.expr(VEC[("f", m)], d, pure))
            left -= m
        if len(parts) == 1 and self.chance(0.5):
            parts = [self.expr("float", d, pure)]
        return self.combine(f"{ty}({', '.join(p.t for p in parts)})", ty, parts,
                            mag=max(p.mag for p in parts), frac=max(p.frac for p in parts))

    def f_from_int(self, ty, d, pure):
        n = KIND[ty][1]
        if self.chance(0.7):
            a = self.expr(VEC[("i", n)], d, pure)
            return E(f"{ty}({a.t})", ty, a.mag, 0, True, a.reads, a.writes)
        a = self.expr(VEC[("u", n)], d, pure)
        mask = self.rnd.choice(["255u", "4095u", "15u"])
        mk = VEC[("u", n)]
        return E(f"{ty}({a.t} & {mk}({mask}))", ty, float(mask[:-1]), 0, True, a.reads, a.writes)

    def f_dot(self, ty, d, pure):
        vt = VEC[("f", self.rnd.randint(1, 4))]  # of floats too: GLSL's genType
        a, b = self.sub2(vt, d, pure)
        self.uses.add("dot" if vt != "float" else "dot(float)")
        return self.combine(f"dot({a.t}, {b.t})", ty, [a, b], mag=4 * a.mag * b.mag,
                            frac=a.frac + b.frac)

    def f_swz(self, ty, d, pure):
        n = KIND[ty][1]
        src = self.rnd.randint(max(2, n), 4) if n < 4 else 4
        a = self.expr(VEC[("f", src)], d, pure)
        sw = "".join(self.rnd.choice("xyzw"[:src]) for _ in range(n))
        self.uses.add("swizzle")
        return E(f"{a.t}.{sw}", ty, a.mag, a.frac, a.exact, a.reads, a.writes)

    def f_mixb(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        c = self.expr(VEC[("b", KIND[ty][1])], d, pure)
        self.uses.add("mix(bvec)")
        return self.combine(f"mix({a.t}, {b.t}, {c.t})", ty, [a, b, c], mag=max(a.mag, b.mag),
                            frac=max(a.frac, b.frac))

    def f_cross(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        self.uses.add("cross")
        return self.combine(f"cross({a.t}, {b.t})", ty, [a, b], mag=2 * a.mag * b.mag,
                            frac=a.frac + b.frac)

    def f_matvec(self, ty, d, pure):
        n = KIND[ty][1]
        cands = [m for m in MATS if mat_shape(m)[1] == n]
        if not cands:
            return None
        m = self.rnd.choice(cands)
        c, _ = mat_shape(m)
        me = self.expr(m, d, pure)
        v = self.expr(VEC[("f", c)], d, pure)
        self.uses.add("mat*vec")
        if self.chance(0.3) and c == n:  # vec * mat: a row vector, the transposed product
            return self.combine(f"({v.t} * {me.t})", ty, [me, v], mag=c * me.mag * v.mag,
                                frac=me.frac + v.frac)
        return self.combine(f"({me.t} * {v.t})", ty, [me, v], mag=c * me.mag * v.mag,
                            frac=me.frac + v.frac)

    def mat_expr(self, ty, d, pure):
        c, r = mat_shape(ty)
        roll = self.rnd.random()
        if d <= 0 or roll < 0.3:
            got = self.read_path(ty)
            if got:
                return got
        if roll < 0.55 or d <= 0:
            cols = [self.expr(VEC[("f", r)], d - 1, pure) for _ in range(c)]
            return self.combine(f"{ty}({', '.join(x.t for x in cols)})", ty, cols,
                                mag=max(x.mag for x in cols), frac=max(x.frac for x in cols))
        if roll < 0.7 and c != r:
            a = self.expr(f"mat{r}x{c}", d - 1, pure)
            self.uses.add("transpose")
            return E(f"transpose({a.t})", ty, a.mag, a.frac, a.exact, a.reads, a.writes)
        if roll < 0.8:
            a, b = self.expr(ty, d - 1, pure), self.expr(ty, d - 1, pure)
            self.uses.add("matrixCompMult")
            return self.combine(f"matrixCompMult({a.t}, {b.t})", ty, [a, b], mag=a.mag * b.mag,
                                frac=a.frac + b.frac)
        if roll < 0.9:
            a = self.expr(VEC[("f", r)], d - 1, pure)
            b = self.expr(VEC[("f", c)], d - 1, pure)
            self.uses.add("outerProduct")
            return self.combine(f"outerProduct({a.t}, {b.t})", ty, [a, b], mag=a.mag * b.mag,
                                frac=a.frac + b.frac)
        ks = [k for k in (2, 3, 4) if mat_name(k, r) in MATS and mat_name(c, k) in MATS]
        if not ks:
            return None
        k = self.rnd.choice(ks)
        a, b = self.expr(mat_name(k, r), d - 1, pure), self.expr(mat_name(c, k), d - 1, pure)
        self.uses.add("mat*mat")
        return self.combine(f"({a.t} * {b.t})", ty, [a, b], mag=k * a.mag * b.mag,
                            frac=a.frac + b.frac)

    # int ---------------------------------------------------------------------------
    def ops_i(self, n, pure):
        ops = [self.i_add, self.i_add, self.i_mul, self.i_bits, self.i_shift, self.i_div,
               self.i_minmax, self.i_from_f, self.i_ternary_any, self.i_ctor, self.call,
               self.i_swz]
        if not pure and n == 1 and "++ in expr" not in self.avoid:
            ops += [self.i_incdec, self.i_incdec]
        return ops

    def i_add(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        op = self.rnd.choice("+-")
        return self.combine(f"({a.t} {op} {b.t})", ty, [a, b], mag=a.mag + b.mag)

    def i_mul(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        return self.combine(f"({a.t} * {b.t})", ty, [a, b], mag=a.mag * b.mag)

    def i_bits(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        op = self.rnd.choice(["&", "|", "^", "&m"] + ([] if "~" in self.avoid else ["~"]))
        self.uses.add("bitop")
        top = 2.0 ** math.ceil(math.log2(max(a.mag, b.mag) + 2))
        if op == "~":
            return E(f"(~{a.t})", ty, a.mag + 1, 0, True, a.reads, a.writes)
        if op == "&m":
            mask = self.rnd.choice([1, 3, 7, 255, 1023])
            return E(f"({a.t} & {self.cast(ty, str(mask))})", ty, float(mask), 0, True,
                     a.reads, a.writes)
        return self.combine(f"({a.t} {op} {b.t})", ty, [a, b], mag=top)

    def cast(self, ty, lit: str) -> str:
        return lit if KIND[ty][1] == 1 else f"{ty}({lit})"

    def i_shift(self, ty, d, pure):
        a, s = self.sub2(ty, d, pure)
        self.uses.add("shift")
        if self.chance(0.5):
            return self.combine(f"(({a.t} & {self.cast(ty, '1023')}) << ({s.t} & "
                                f"{self.cast(ty, '7')}))", ty, [a, s], mag=1023.0 * 128)
        return self.combine(f"({a.t} >> ({s.t} & {self.cast(ty, '31')}))", ty, [a, s],
                            mag=a.mag)

    def i_div(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        op = self.rnd.choice("/%")
        self.uses.add("int" + op)
        return self.combine(f"(({a.t} & {self.cast(ty, '1023')}) {op} (({b.t} & "
                            f"{self.cast(ty, '7')}) + {self.cast(ty, '1')}))", ty, [a, b],
                            mag=1023.0)

    def i_minmax(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        fns = ["min", "max", "abs", "clamp", "sign"]
        if KIND[ty][1] > 1 and self.chance(0.8):
            fns = ["abs", "sign"]  # Blink refuses int vector clamp/min/max: rarely, not always
        if "sign(int)" in self.avoid:
            fns = [f for f in fns if f != "sign"]
        if KIND[ty][1] > 1 and "ivec min/max/clamp/abs" in self.avoid:
            fns = ["sign"] if "sign(int)" not in self.avoid else []
        if not fns:
            return None
        fn = self.rnd.choice(fns)
        self.uses.add(fn + "(int)")
        if fn in ("abs", "sign"):
            return E(f"{fn}({a.t})", ty, a.mag, 0, True, a.reads, a.writes)
        if self.chance(0.15) and KIND[ty][1] == 1:  # an exact float's bits, shifted down
            f = self.expr("float", d, pure)
            if f.exact:
                self.uses.add("floatBitsToInt")
                return E(f"(floatBitsToInt(abs({f.t})) >> 20)", ty, 2048.0, 0, True, f.reads,
                         f.writes)
        if fn == "clamp":
            return E(f"clamp({a.t}, -20, 300)" if KIND[ty][1] == 1 else
                     f"clamp({a.t}, {ty}(-20), {ty}(300))", ty, 300.0, 0, True, a.reads, a.writes)
        return self.combine(f"{fn}({a.t}, {b.t})", ty, [a, b], mag=max(a.mag, b.mag))

    def i_from_f(self, ty, d, pure):
        n = KIND[ty][1]
        if self.chance(0.25):
            a = self.expr(VEC[("u", n)], d, pure)
            return E(f"{ty}({a.t} & {self.cast(VEC[('u', n)], '65535u')})", ty, 65535.0, 0, True,
                     a.reads, a.writes)
        a = self.expr(VEC[("f", n)], d, pure)
        if not a.exact:
            return None
        self.uses.add("int(float)")
        return E(f"{ty}({a.t} + {margin(a)})", ty, a.mag + 1, 0, True, a.reads, a.writes)

    def i_ternary_any(self, ty, d, pure):
        return self.f_ternary(ty, d, pure)

    def i_ctor(self, ty, d, pure):
        k, n = KIND[ty]
        if n == 1:
            return None
        parts = [self.expr(VEC[(k, 1)], d, pure) for _ in range(n)]
        if self.chance(0.3):
            parts = [self.expr(VEC[(k, 1)], d, pure)]
        return self.combine(f"{ty}({', '.join(p.t for p in parts)})", ty, parts,
                            mag=max(p.mag for p in parts))

    def i_swz(self, ty, d, pure):
        k, n = KIND[ty]
        src = self.rnd.randint(max(2, n), 4)
        a = self.expr(VEC[(k, src)], d, pure)
        sw = "".join(self.rnd.choice("xyzw"[:src]) for _ in range(n))
        return E(f"{a.t}.{sw}", ty, a.mag, 0, a.exact, a.reads, a.writes)

    def i_incdec(self, ty, d, pure):
        cands = [p for p in self.paths(True) if p[1] == "int" and "[" not in p[0]
                 and not p[3].glob and ("++ swizzle" not in self.avoid or "." not in p[0])]
        if not cands:
            return None
        text, _, root, v = self.rnd.choice(cands)
        op = self.rnd.choice(["++", "--"])
        self.uses.add("++/-- in expr")
        t = f"({op}{text})" if self.chance(0.5) else f"({text}{op})"
        self.bumped.add(text)
        return E(t, ty, INT_READ + 1, 0, True, frozenset({root}), frozenset({root}))

    # uint --------------------------------------------------------------------------
    def ops_u(self, n, pure):
        return [self.u_arith, self.u_arith, self.u_bits, self.u_shift, self.u_div,
                self.u_from, self.i_ternary_any, self.u_ctor, self.call]

    def u_arith(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        op = self.rnd.choice("+-*")
        return self.combine(f"({a.t} {op} {b.t})", ty, [a, b])

    def u_bits(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        op = self.rnd.choice(["&", "|", "^"] + ([] if "~" in self.avoid else ["~"]))
        self.uses.add("bitop")
        if op == "~":
            return E(f"(~{a.t})", ty, 0, 0, True, a.reads, a.writes)
        return self.combine(f"({a.t} {op} {b.t})", ty, [a, b])

    def u_shift(self, ty, d, pure):
        a, s = self.sub2(ty, d, pure)
        if "uint shift overflow" in self.avoid:  # 16 bits shifted by at most 15: no bit lost
            a = E(f"({a.t} & {self.cast(ty, '65535u')})", ty, 0, 0, a.exact, a.reads, a.writes)
            s = E(f"({s.t} & {self.cast(ty, '15u')})", ty, 0, 0, s.exact, s.reads, s.writes)
        op = self.rnd.choice(["<<", ">>"])
        self.uses.add("shift")
        if self.chance(0.5):  # by an int
            si = self.expr(VEC[("i", KIND[ty][1])], d, pure)
            most = "15" if "uint shift overflow" in self.avoid else "31"
            return self.combine(f"({a.t} {op} ({si.t} & {self.cast(si.ty, most)}))", ty, [a, si])
        if "uvec<<uvec" in self.avoid and KIND[ty][1] > 1:  # a vector by one count
            s = self.expr("uint", d, pure)
            return self.combine(f"({a.t} {op} ({s.t} & 15u))", ty, [a, s])
        return self.combine(f"({a.t} {op} ({s.t} & {self.cast(ty, '31u')}))", ty, [a, s])

    def u_div(self, ty, d, pure):
        a, b = self.sub2(ty, d, pure)
        op = self.rnd.choice("/%")
        return self.combine(f"({a.t} {op} (({b.t} & {self.cast(ty, '15u')}) + "
                            f"{self.cast(ty, '1u')}))", ty, [a, b])

    def u_from(self, ty, d, pure):
        n = KIND[ty][1]
        if self.chance(0.5):
            a = self.expr(VEC[("i", n)], d, pure)
            return E(f"{ty}({a.t} & {self.cast(a.ty, '65535')})", ty, 0, 0, True, a.reads,
                     a.writes)
        a = self.expr(VEC[("f", n)], d, pure)
        if not a.exact:
            return None
        self.uses.add("floatBitsToUint")
        return E(f"floatBitsToUint(abs({a.t}))", ty, 0, 0, True, a.reads, a.writes)

    def u_ctor(self, ty, d, pure):
        return self.i_ctor(ty, d, pure) if KIND[ty][1] > 1 else None

    # bool --------------------------------------------------------------------------
    def ops_b(self, n, pure):
        if n > 1:
            return [self.b_vcmp, self.b_vcmp, self.b_not]
        return [self.b_cmp, self.b_cmp, self.b_logic, self.b_logic, self.b_anyall,
                self.b_feature, self.call, self.b_inexact, self.b_finite]

    def b_cmp(self, ty, d, pure):
        k = self.rnd.choice("fiu")
        op = self.rnd.choice(["<", ">", "<=", ">=", "==", "!="] if k != "f" else ["<", ">"])
        a, b = self.sub2(VEC[(k, 1)], d, pure)
        if k == "f":
            if not (a.exact and b.exact):
                return None
            m = flit(2.0 ** -(max(a.frac, b.frac) + 1))
            return self.combine(f"({a.t} {op} {b.t} + {m})", ty, [a, b])
        return self.combine(f"({a.t} {op} {b.t})", ty, [a, b])

    def b_vcmp(self, ty, d, pure):
        n = KIND[ty][1]
        k = self.rnd.choice("fiu")
        a, b = self.sub2(VEC[(k, n)], d, pure)
        fn = self.rnd.choice(["lessThan", "greaterThan"] if k == "f" else
                             ["lessThan", "greaterThan", "equal", "notEqual",
                              "lessThanEqual", "greaterThanEqual"])
        self.uses.add(fn)
        if k == "f":
            if not (a.exact and b.exact):
                return None
            m = flit(2.0 ** -(max(a.frac, b.frac) + 1))
            return self.combine(f"{fn}({a.t}, {b.t} + {m})", ty, [a, b])
        return self.combine(f"{fn}({a.t}, {b.t})", ty, [a, b])

    def b_finite(self, ty, d, pure):
        """isnan() or isinf() of a value: every value here is finite, so it is false; it
        holds each target's spelling of the test."""
        a = self.expr(self.rnd.choice(["float", "vec2", "vec3"]), d, pure)
        fn = self.rnd.choice(["isnan", "isinf"])
        self.uses.add(fn)
        inner = f"{fn}({a.t})" if a.ty == "float" else f"any({fn}({a.t}))"
        return E(inner, ty, 0, 0, True, a.reads, a.writes)

    def b_not(self, ty, d, pure):
        a = self.expr(ty, d, pure)
        self.uses.add("not")
        return E(f"not({a.t})", ty, 0, 0, True, a.reads, a.writes)

    def b_logic(self, ty, d, pure):
        a, b = self.sub2("bool", d, pure)
        op = self.rnd.choice(["&&", "||", "!", "=="] + ([] if "^^" in self.avoid else ["^^"]))
        self.uses.add(op)
        if op == "!":
            return E(f"(!{a.t})", ty, 0, 0, True, a.reads, a.writes)
        if op in ("&&", "||"):  # sequenced: left first, right maybe not at all
            if a.writes & b.writes:
                return None
            return E(f"({a.t} {op} {b.t})", ty, 0, 0, True, *joined([a, b]).values())
        return self.combine(f"({a.t} {op} {b.t})", ty, [a, b])

    def b_anyall(self, ty, d, pure):
        a = self.expr(VEC[("b", self.rnd.randint(2, 4))], d, pure)
        fn = self.rnd.choice(["any", "all"])
        self.uses.add(fn)
        return E(f"{fn}({a.t})", ty, 0, 0, True, a.reads, a.writes)

    def b_feature(self, ty, d, pure):
        feats = [v for v in self.vars() if v.name.startswith("F_")]
        return E(self.rnd.choice(feats).name, ty) if feats else None

    def b_inexact(self, ty, d, pure):
        """An inexact value against a threshold off its grid: rarely near enough to flip."""
        a = self.inexact("float", d)
        if a is None:
            return None
        t = flit(self.rnd.randint(-8, 8) / 8 + 2.0 ** -9)
        return E(f"({a.t} > {t})", ty, 0, 0, True, a.reads, a.writes)

    # inexact (colour only) -----------------------------------------------------------
    def inexact(self, ty: str, d: int) -> E | None:
        a = self.expr(ty, max(d - 1, 0), True)
        if not a.exact:
            return None
        x = a.t
        fn = self.rnd.choice([
            f"sin({x})", f"cos({x})", f"tan(clamp({x}, -1.0, 1.0))", f"exp(clamp({x}, -4.0, 4.0))",
            f"exp2(clamp({x}, -4.0, 4.0))", f"log(abs({x}) + 1.0)", f"log2(abs({x}) + 0.5)",
            f"sqrt(abs({x}))", f"inversesqrt(abs({x}) + 0.5)",
            f"pow(abs({x}) + 0.25, {self.rnd.choice(['0.5', '1.5', '2.0', '3.0'])})",
            f"asin(clamp({x}, -1.0, 1.0))", f"acos(clamp({x}, -1.0, 1.0))",
            f"atan({x})", f"atan({x}, abs({x}) + 0.5)", f"tanh(clamp({x}, -3.0, 3.0))",
            f"sinh(clamp({x}, -2.0, 2.0))", f"cosh(clamp({x}, -2.0, 2.0))",
            f"smoothstep(-1.0, 2.0, {x})", f"radians({x})", f"degrees({x}) * 0.01",
            f"mix({x}, {x} * 0.5, 0.3)", f"asinh({x})", f"acosh(abs({x}) + 1.0)",
            f"atanh(clamp({x}, -0.5, 0.5))",
            f"intBitsToFloat((floatBitsToInt(abs({x})) & 8388607) | 1065353216)",
            f"uintBitsToFloat((floatBitsToUint(abs({x})) >> 4u) | 1065353216u)"])
        self.uses.add(fn.split("(")[0])
        if ty == "float" and self.chance(0.3):
            v = self.expr("vec3", max(d - 1, 0), True)
            fn = self.rnd.choice([f"length({v.t})", f"distance({v.t}, vec3(0.5))",
                                  f"normalize(abs({v.t}) + vec3(0.25)).y",
                                  f"determinant(mat2({v.t}.xy, {v.t}.zx))",
                                  f"inverse(mat2(2.0, {v.t}.x, 0.0, 2.0))[1].x",
                                  f"reflect({v.t}, vec3(0.0, 1.0, 0.0)).y",
                                  f"refract(normalize(abs({v.t}) + vec3(0.5)), "
                                  "vec3(0.0, 1.0, 0.0), 0.5).x"])
            self.uses.add(fn.split("(")[0])
            a = v
        return E(fn, ty, 0, 0, False, a.reads, a.writes)

    # calls and structs -------------------------------------------------------------
    def call(self, ty, d, pure):
        cands = [f for f in self.fns if f.ret == ty]
        if pure:
            cands = [f for f in cands if not f.writes and all(q == "in" for q, _, _ in f.params)]
        if not cands:
            return None
        fn = self.rnd.choice(cands)
        args, outs, out_places = [], [], []
        for q, pty, _ in fn.params:
            if q == "in":
                args.append(self.expr(pty, d, True))
                continue
            # out/inout: a place; never two aliasing (two parts of one variable may, where
            # they share no component: f(v.x, v.zy)), but an `in` may read the same one
            places = [p for p in self.paths(True) if p[1] == pty
                      and all(self.apart(p[0], o) for o in out_places)
                      and not ("global out arg" in self.avoid and p[3].glob)]
            if not places:
                return None
            read = frozenset().union(*(a.reads for a in args))
            aliased = [p for p in places if p[2] in read]  # what an earlier `in` reads
            text, _, root, v = self.rnd.choice(aliased if aliased and self.chance(0.5)
                                               else places)
            if root in outs:
                self.uses.add("two outs on one variable")
            outs.append(root)
            out_places.append(text)
            if self.nested(text):
                self.uses.add("nested swizzle out")
            args.append(E(text, pty, reads=frozenset({root}), writes=frozenset({root})))
            if any(root in a.reads for a in args[:-1]):
                self.uses.add("aliased args")
        ins = [a for a, (q, _, _) in zip(args, fn.params) if q == "in"]
        if clash(ins) or any(a.writes & set(outs) for a in ins):
            return None
        if fn.writes & (frozenset().union(*(a.reads for a in ins)) | set(outs)):
            return None  # copy-out and the callee's own write of one global: no order
        self.uses.add("call")
        mag, frac = (INT_READ, 0) if KIND.get(ty, ("", 0))[0] == "i" else (FLOAT_MAG, FRAC)
        return E(f"{fn.name}({', '.join(a.t for a in args)})", ty, mag, frac, True,
                 fn.reads | frozenset().union(*(a.reads for a in args)),
                 fn.writes | frozenset(outs))

    def struct_ctor(self, ty, d, pure):
        parts = []
        for fty, _, arr in self.structs[ty]:
            if arr:
                items = [self.expr(fty, d - 1, pure) for _ in range(arr)]
                parts.append(E(f"{fty}[{arr}]({', '.join(i.t for i in items)})", fty,
                               **joined(items)))
                parts[-1].writes = frozenset().union(*(i.writes for i in items))
            else:
                parts.append(self.expr(fty, d - 1, pure))
        self.uses.add("struct")
        return self.combine(f"{ty}({', '.join(p.t for p in parts)})", ty, parts)

    # ---- storing: keep a stored value within its class -----------------------------
    def fit(self, e: E) -> str:
        """The text of `e` made to fit what a variable of its type holds."""
        k = KIND.get(e.ty, ("", 0))[0]
        if k == "f" and e.exact:
            t = e.t
            if e.frac > FRAC:
                t = f"floor({t} * {flit(2.0 ** FRAC)} + {flit(2.0 ** (FRAC - e.frac - 1))}) / " \
                    f"{flit(2.0 ** FRAC)}"
            if e.mag > FLOAT_MAG:
                t = f"clamp({t}, {flit(-FLOAT_MAG)}, {flit(FLOAT_MAG)})"
            return t
        if k == "i" and e.mag > INT_MAG:
            if self.chance(0.5) or KIND[e.ty][1] > 1:
                return f"({e.t}) & {self.cast(e.ty, str(INT_MAG - 1))}"
            lo, hi = self.cast(e.ty, str(-INT_MAG)), self.cast(e.ty, str(INT_MAG))
            return f"clamp({e.t}, {lo}, {hi})"
        return e.t
