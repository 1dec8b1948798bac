"""A generator of random valid, deterministic, finite plates over the language the front
end accepts, in the spirit of Csmith: `program(seed, k)` is always the same text.
harness/difftest.py renders each canonical and through every port and compares.

The value rules that keep each program one meaning on every target (exact floats, int
bounds, guarded division, shifts and indices, and the evaluation-order rule) are in
harness/progen_expr.py's docstring; this file lays out statements and the plate.
"""
from __future__ import annotations

import json
import random

from transpile.plate import kit_text

from .progen_expr import (FLOAT_MAG, FRAC, INT_MAG, INT_READ, KIND, MATS, E, Fn, Gen, Var, clash,
                          flit, joined)

SCALARS = ["float", "vec2", "vec3", "vec4", "int", "ivec2", "ivec3", "uint", "uvec2",
           "bool", "bvec2", "bvec3"]
SIZE = 16   # the largest render side the value rules allow for uv (FRAC bits of 1/size)
FEATURES = ["glow", "tint", "fold"]


def header(seed: int, k: int, number: int) -> str:
    h = {"FORMA": 1, "PLATE": number, "TITLE": f"Generated program {k} of seed {seed}",
         "CREDIT": "FORMA test plate",
         "STANDING": "A test of the transpiler, not a plate of the atlas.",
         "FORMULA": ["a random program of harness/progen.py: exact arithmetic, guarded "
                     "division, shifts and indices, no evaluation-order dependence"],
         "PALETTE": "GEOMETRY", "PHASE": 0.5, "CHECK": {"DRAWS": 0}}
    return "/*" + json.dumps(h, indent=2, ensure_ascii=False) + "*/"


# the types a precision qualifier may stand before (not bool, a struct, void)
PRECISE = frozenset({"float", "int", "uint", "vec2", "vec3", "vec4", "ivec2", "ivec3",
                     "ivec4", "uvec2", "uvec3", "uvec4"})

class Program(Gen):
    """Statements, functions and the plate around Gen's expressions."""

    # ---- declarations --------------------------------------------------------------
    def pick_type(self, structs: bool = True, mats: bool = True) -> str:
        roll = self.rnd.random()
        if structs and self.structs and roll < 0.12:
            return self.rnd.choice(sorted(self.structs))
        if mats and roll < 0.22:
            return self.rnd.choice(MATS)
        return self.rnd.choice(SCALARS)

    def init_of(self, ty: str, d: int = 2) -> str:
        return self.init_expr(ty, d).t

    def init_expr(self, ty: str, d: int = 2, pure: bool = False) -> E:
        """What a variable of `ty` starts as, fitted to its class, with its effects."""
        if ty in MATS:
            e = self.expr(ty, d, True)
            return e if e.mag <= FLOAT_MAG and e.frac <= FRAC else self.literal(ty)
        if ty in self.structs:
            return self.struct_fit(ty, d, pure)
        e = self.expr(ty, d, pure)
        return E(self.fit(e), ty, reads=e.reads, writes=e.writes)

    def items(self, ty: str, n: int, d: int, pure: bool = False) -> list[E]:
        """n initialisers of one constructor, none writing what another reads or writes:
        a constructor's arguments are evaluated in order, as an operator's operands."""
        got = [self.init_expr(ty, d, pure) for _ in range(n)]
        return got if not clash(got) else [self.init_expr(ty, d, True) for _ in range(n)]

    def struct_fit(self, ty: str, d: int, pure: bool = False) -> E:
        parts = []
        for fty, _, arr in self.structs[ty]:
            if arr:
                its = self.items(fty, arr, d - 1, pure)
                parts.append(E(f"{fty}[{arr}]({', '.join(i.t for i in its)})", fty, **joined(its)))
            else:
                parts.append(self.init_expr(fty, d - 1, pure))
        if clash(parts):
            return self.struct_fit(ty, d, True)
        self.uses.add("struct")
        return E(f"{ty}({', '.join(p.t for p in parts)})", ty, **joined(parts))

    def local(self):
        ty = self.pick_type()
        name = self.fresh("l")
        if self.chance(0.15) and ty not in MATS:
            n = self.rnd.randint(2, 4)
            items = self.items(ty, n, 1)
            init = f"{ty}[{n}]({', '.join(i.t for i in items)})"
            if self.chance(0.3):  # GLSL ES also writes the size on the type (4.1.9)
                self.emit(f"{ty}[{n}] {name} = {init};")
                self.uses.add("float[n] x")
            else:
                self.emit(f"{ty} {name}[{n}] = {init};")
            self.uses.add("local array")
            self.declare(Var(name, ty, arr=n, mag=self.mag_of(ty)))
            return
        self.emit(f"{ty} {name} = {self.init_of(ty)};")
        self.declare(Var(name, ty, mag=self.mag_of(ty)))

    def mag_of(self, ty: str) -> float:
        return INT_READ if KIND.get(ty, ("", 0))[0] == "i" else FLOAT_MAG

    # ---- statements ----------------------------------------------------------------
    def flush(self, *es: E):
        """After a statement: any int its ++/-- pushed past INT_MAG comes back in range."""
        for text in sorted(self.bumped):
            self.emit(f"{text} = clamp({text}, {-INT_MAG}, {INT_MAG});")
        self.bumped.clear()

    def assign(self):
        places = [p for p in self.paths(True) if p[1] not in self.structs or self.chance(0.3)]
        if not places:
            return self.local()
        text, ty, root, v = self.rnd.choice(places)
        if self.nested(text):
            self.uses.add("nested swizzle lvalue")
        indexed = self.chance(0.1) and self.dynamic_index(text, v)
        text = indexed or text
        # what the target reads (itself, an index) no operand may write: a dynamic index's
        # and a compound assignment's reads are unsequenced against the value's writes
        e = self.expr(ty, 2, bool(indexed)) if ty not in MATS else None
        if e is not None and root in e.writes:
            return
        k = KIND.get(ty, ("m", 0))[0]
        if k == "m" or ty in self.structs:
            init = self.init_expr(ty, 2, bool(indexed))
            if root in init.writes:
                return
            self.emit(f"{text} = {init.t};")
        elif self.chance(0.45) and k != "b":
            self.compound(text, ty, k, e)
        else:
            self.emit(f"{text} = {self.fit(e)};")
        self.note_write(v)
        self.flush()

    def dynamic_index(self, text: str, v: Var):
        """`a[2]...` as `a[<int> & 3]`-like: an index in range whatever the int is."""
        if not v.arr or not text.startswith(v.name + "["):
            return None
        i = self.expr("int", 1, True)
        idx = f"({i.t}) & {v.arr - 1}" if v.arr in (2, 4) else f"clamp({i.t}, 0, {v.arr - 1})"
        self.uses.add("dynamic index")
        rest = text[text.index("]") + 1:]
        return f"{v.name}[{idx}]{rest}"

    def compound(self, text: str, ty: str, k: str, e: E):
        self.uses.add("compound assignment")
        if k == "f":
            op = self.rnd.choice(["+=", "-=", "*="])
            if op == "*=":  # pure: the target's own value is read beside it
                e = self.expr(self.rnd.choice([ty, "float"]), 1, True)
                mag, frac = FLOAT_MAG * e.mag, FRAC + e.frac
            else:
                mag, frac = FLOAT_MAG + e.mag, max(FRAC, e.frac)
            if not e.exact or mag * 2 ** frac > 2 ** 20 or e.ty != ty:
                return self.emit(f"{text} = {self.fit(self.expr(ty, 1))};")
            self.emit(f"{text} {op} {e.t};")
            return self.emit(f"{text} = {self.fit(E(text, ty, mag, frac))};")
        if k == "i":
            op = self.rnd.choice(["+=", "-=", "*=", "&=", "|=", "^=", "<<=", ">>="])
            if op in ("<<=", ">>="):
                self.emit(f"{text} {op} ({e.t}) & {self.cast(ty, '7')};")
            elif op == "*=":
                self.emit(f"{text} {op} ({e.t}) & {self.cast(ty, '15')};")
            else:
                self.emit(f"{text} {op} {self.fit(e)};")
            return self.emit(f"{text} = {self.fit(E(text, ty, 2 ** 24))};")
        op = self.rnd.choice(["+=", "-=", "*=", "&=", "|=", "^=", "<<=", ">>=", "/=", "%="])
        if op in ("<<=", ">>="):
            if "uvec<<uvec" in self.avoid and KIND[ty][1] > 1:
                return self.emit(f"{text} {op} ({self.expr('uint', 1, True).t}) & 31u;")
            return self.emit(f"{text} {op} ({e.t}) & {self.cast(ty, '31u')};")
        if op in ("/=", "%="):
            return self.emit(f"{text} {op} (({e.t}) & {self.cast(ty, '15u')}) + "
                             f"{self.cast(ty, '1u')};")
        self.emit(f"{text} {op} {e.t};")

    def note_write(self, v: Var):
        if v.glob and self.in_fn is not None:
            self.fn_writes.add(v.name)

    def call_stmt(self):
        ty = self.rnd.choice([f.ret for f in self.fns]) if self.fns else None
        e = self.call(ty, 2, False) if ty else None
        if e is None:
            return self.incdec()
        for w in e.writes:
            if any(v.glob and v.name == w for v in self.vars()) and self.in_fn is not None:
                self.fn_writes.add(w)
        self.emit(f"{e.t};")
        self.flush()

    def incdec(self):
        cands = [p for p in self.paths(True) if p[1] == "int" and not p[3].glob
                 and ("++ swizzle" not in self.avoid or "." not in p[0])]
        if not cands:
            return self.local()
        text = self.rnd.choice(cands)[0]
        op = self.rnd.choice(["++", "--"])
        self.emit(f"{op}{text};" if self.chance(0.5) else f"{text}{op};")
        self.bumped.add(text)
        self.flush()

    def cond(self, pure: bool = False) -> str:
        c = self.expr("bool", 2, pure)
        if c.writes:
            self.note_fn_writes(c)
        return c.t

    def note_fn_writes(self, e: E):
        if self.in_fn is not None:
            self.fn_writes |= {w for w in e.writes if any(v.glob and v.name == w
                                                           for v in self.vars())}

    def block(self, n: int, d: int):
        self.scopes.append([])
        self.indent += 1
        for _ in range(n):
            self.stmt(d)
        self.indent -= 1
        self.scopes.pop()

    def if_stmt(self, d: int):
        c = self.expr("bool", 2)
        self.note_fn_writes(c)
        self.emit(f"if ({c.t}) {{")  # a ++ in c is put back in range after the whole if
        self.block(self.rnd.randint(1, 2), d - 1)
        if self.chance(0.5):
            self.emit("} else {")
            self.block(self.rnd.randint(1, 2), d - 1)
        self.emit("}")
        self.flush()

    def loop_exit(self):
        if self.loop_depth and self.chance(0.3):
            word = self.rnd.choice(["break", "continue"])
            self.uses.add(word)
            self.emit(f"if ({self.expr('bool', 1, True).t}) {word};")

    def for_stmt(self, d: int):
        i = self.fresh("i")
        start = self.rnd.choice([0, 0, 1, -2])
        ints = [v for v in self.vars() if v.name.startswith("p_") and v.ty == "int"]
        if ints and self.chance(0.4):
            end, bound = f"min({ints[0].name}, {start + 5})", abs(start) + 6
        else:
            n = self.rnd.randint(1, 5)
            end, bound = str(start + n), abs(start) + n + 1
        if self.chance(0.2):
            self.emit(f"for (int {i} = {end}; {i} > {start}; --{i}) {{")
        else:
            self.emit(f"for (int {i} = {start}; {i} < {end}; {i}++) {{")
        self.loop_body(Var(i, "int", writable=False, mag=bound), d)
        self.emit("}")
        self.uses.add("for")

    def loop_body(self, counter: Var, d: int, first: str | None = None):
        self.loop_depth += 1
        self.scopes.append([counter])
        self.indent += 1
        if first:
            self.emit(first)
        for _ in range(self.rnd.randint(1, 3)):
            self.stmt(d - 1)
            self.loop_exit()
        self.indent -= 1
        self.scopes.pop()
        self.loop_depth -= 1

    def while_stmt(self, d: int):
        k = self.fresh("k")
        n = self.rnd.randint(1, 4)
        self.emit(f"int {k} = 0;")
        extra = ""
        side = None
        for _ in range(3 if self.chance(0.7) else 0):
            side = side or self.call("bool", 1, False)
            made = None if side else self.call("int", 1, False)
            side = side or (made and E(f"({made.t} > 2)", "bool", reads=made.reads,
                                       writes=made.writes))
        if side is not None and not side.writes & {k}:
            self.note_fn_writes(side)
            extra = f" && {side.t}"
            self.uses.add("call in loop condition")
        if self.chance(0.5):
            self.emit(f"while ({k} < {n}{extra}) {{")
            self.loop_body(Var(k, "int", writable=False, mag=n + 1), d, f"{k}++;")
            self.emit("}")
            self.uses.add("while")
        else:
            self.emit("do {")
            self.loop_body(Var(k, "int", writable=False, mag=n + 1), d, f"{k}++;")
            self.emit(f"}} while ({k} < {n}{extra});")
            self.uses.add("do-while")
        self.flush()

    def switch_stmt(self, d: int):
        if self.chance(0.5):
            sel, lab = f"({self.expr('int', 1, True).t}) & 3", ""
        else:
            sel, lab = f"({self.expr('uint', 1, True).t}) % 4u", "u"
        self.emit(f"switch ({sel}) {{")
        cases = sorted(self.rnd.sample(range(4), self.rnd.randint(1, 3)))
        labels = [f"case {c}{lab}:" for c in cases] + (["default:"] if self.chance(0.6) else [])
        for j, label in enumerate(labels):
            braced = "case temps" in self.avoid
            self.emit(label + (" {" if braced else ""))
            self.scopes.append([])
            self.indent += 1
            self.stmt(0, decl=False)
            last = j == len(labels) - 1
            if braced:
                self.indent -= 1
                self.emit("}")
                self.indent += 1
            if last or self.chance(0.85) or "fall-through" in self.avoid:
                self.emit("break;")
            else:
                self.uses.add("fall-through")
            self.indent -= 1
            self.scopes.pop()
        self.emit("}")
        self.uses.add("switch")

    def colour(self):
        """col takes a value: the only place an inexact value may go."""
        c = self.rnd.choice("xyz")
        roll = self.rnd.random()
        if roll < 0.35:
            e = self.expr("int", 2, True)
            self.emit(f"col.{c} += float(({e.t}) & 255) / 255.0;")
        elif roll < 0.5:
            e = self.expr("uint", 2, True)
            self.emit(f"col.{c} += float(({e.t}) >> 24u) / 255.0;")
        elif roll < 0.75:
            e = self.expr(self.rnd.choice(["float", "vec3"]), 2, True)
            self.emit(f"col += vec3({e.t}) * 0.0625;")
        else:
            e = self.inexact("float", 2) or self.expr("float", 1, True)
            self.emit(f"col.{c} += ({e.t}) * 0.25;")

    def stmt(self, d: int, decl: bool = True):
        self.one_stmt(d, decl)
        self.flush()

    def one_stmt(self, d: int, decl: bool = True):
        roll = self.rnd.random()
        if decl and roll < 0.2:
            return self.local()
        if roll < 0.45:
            return self.assign()
        if roll < 0.52:
            return self.call_stmt()
        if roll < 0.56:
            return self.incdec()
        if self.in_fn is None and roll < 0.65:
            return self.colour()
        if d > 0 and decl and roll < 0.75:
            return self.if_stmt(d)
        if d > 0 and decl and self.loop_depth < 2 and roll < 0.88:
            return self.rnd.choice([self.for_stmt, self.while_stmt])(d)
        if d > 0 and decl and roll < 0.96:
            return self.switch_stmt(d)
        return self.assign()

    # ---- functions -----------------------------------------------------------------
    def function(self, globs: list):
        name = self.fresh("h")
        ret = self.rnd.choice(["float", "int", "uint", "bool", "vec2", "vec3", "ivec2",
                               "void", "bool"])
        params = []
        for _ in range(self.rnd.randint(1, 3)):
            q = self.rnd.choice(["in", "in", "out", "inout", "inout"])
            params.append((q, self.pick_type(structs=bool(self.structs), mats=False),
                           self.fresh("a")))
        self.indent = 0
        # every function states highp on its return type and its first parameter,
        # as GLSL ES allows (a port once copied it into C++): decided without a draw, so a
        # seed's programs are the ones they were, a qualifier added
        prec = "highp " if ret in PRECISE else ""
        if prec:
            self.uses.add("precision on a return")
        heads = [f"{q} {prec if k == 0 and t in PRECISE else ''}{t} {n}"
                 for k, (q, t, n) in enumerate(params)]
        self.emit(f"{prec}{ret} {name}({', '.join(heads)}) {{")
        self.indent = 1
        self.in_fn, self.fn_writes = Fn(name, ret, params, frozenset(), frozenset()), set()
        self.scopes.append([Var(n, t, mag=self.mag_of(t)) for q, t, n in params if q != "out"])
        for q, t, n in params:  # an out param is written before anything can return
            if q == "out":
                self.emit(f"{n} = {self.init_of(t, 1)};")
                self.flush()
                self.declare(Var(n, t, mag=self.mag_of(t)))
        for _ in range(self.rnd.randint(1, 4)):
            self.stmt(1)
        if ret != "void":
            if self.chance(0.3):
                self.uses.add("early return")
                self.emit(f"if ({self.expr('bool', 1, True).t}) return {self.ret_value(ret)};")
            self.stmt(0)
            self.emit(f"return {self.ret_value(ret)};")
        self.indent = 0
        self.emit("}")
        self.scopes.pop()
        fn = Fn(name, ret, params, frozenset(v.name for v in globs), frozenset(self.fn_writes))
        self.in_fn = None
        self.fns.append(fn)

    def ret_value(self, ty: str) -> str:
        e = self.expr(ty, 2, True)
        return self.fit(e)


def struct_decls(g: Program) -> list[str]:
    lines = []
    if g.chance(0.6):
        g.structs["S1"] = [("float", "a", 0), ("ivec2", "b", 0), ("vec2", "c", 0)]
        lines.append("struct S1 { float a; ivec2 b; vec2 c; };")
        if g.chance(0.6):
            g.structs["S2"] = [("S1", "s", 0), ("float", "w", 2), ("uint", "u", 0)]
            lines.append("struct S2 { S1 s; float w[2]; uint u; };")
    return lines


def file_scope(g: Program) -> list[str]:
    """Params, features, const arrays and globals, declared in the outer scope."""
    lines, globs = [], []
    for name, lo, hi, dv in [("p_a", 0.0, 1.0, 0.5), ("p_b", -2.0, 2.0, 0.25)][:g.rnd.randint(0, 2)]:
        meta = {"LABEL": name[2:], "DEFAULT": dv, "MIN": lo, "MAX": hi}
        lines.append(f"uniform float {name};  // {json.dumps(meta)}")
        g.declare(Var(name, "float", writable=False, mag=max(abs(lo), abs(hi)), frac=3))
    if g.chance(0.5):
        meta = {"LABEL": "n", "DEFAULT": 3, "MIN": 0, "MAX": 6}
        lines.append(f"uniform int p_n;  // {json.dumps(meta)}")
        g.declare(Var("p_n", "int", writable=False, mag=6))
    for key in FEATURES[:g.rnd.randint(0, 2)]:
        meta = {"FEATURE": key, "LABEL": f"switch {key}"}
        lines.append(f"const bool F_{key} = true;  // {json.dumps(meta)}")
        g.declare(Var(f"F_{key}", "bool", writable=False))
    if g.chance(0.5):
        n = g.rnd.choice([3, 4])
        ty = g.rnd.choice(["float", "int"])
        items = [flit(g.rnd.randint(-12, 12) / 4) if ty == "float" else str(g.rnd.randint(-9, 99))
                 for _ in range(n)]
        lines.append(f"const {ty} K{n}[{n}] = {ty}[{n}]({', '.join(items)});")
        g.declare(Var(f"K{n}", ty, arr=n, writable=False, mag=99.0 if ty == "int" else 3.0, frac=2))
        g.uses.add("const array")
    for _ in range(g.rnd.randint(1, 3)):
        ty = g.rnd.choice(["float", "int", "uint", "vec2", "ivec2"])
        name = g.fresh("g")
        lines.append(f"{ty} {name} = {g.literal(ty).t};")
        v = Var(name, ty, glob=True, mag=g.mag_of(ty))
        globs.append(v)
        g.declare(v)
    return lines, globs


def program(seed: int, k: int, number: int = 999, avoid=frozenset()) -> str:
    """Program k of seed `seed`: a whole plate, always the same text."""
    return generate(seed, k, number, avoid)[0]


def generate(seed: int, k: int, number: int = 999, avoid=frozenset()) -> tuple[str, set]:
    """Program k of seed `seed`, and the names of the constructs it exercises; `avoid`:
    constructs (of progen_expr.KNOWN) it leaves out."""
    salt = "" if not avoid else ":" + ",".join(sorted(avoid))
    g = Program(random.Random(f"progen:{seed}:{k}{salt}"), avoid=frozenset(avoid))
    g.scopes.append([])
    g.indent = 0
    top = struct_decls(g)
    decls, globs = file_scope(g)
    top += decls
    g.lines = []
    for _ in range(g.rnd.randint(1, 3)):
        g.function(globs)
        g.lines.append("")
    funcs = g.lines
    g.lines = []
    g.indent = 1
    g.scopes.append([Var("uv", "vec2", writable=False, mag=1.0, frac=FRAC)])
    g.emit("vec3 col = vec3(0.0);")
    for _ in range(g.rnd.randint(5, 10)):
        g.stmt(2)
    for v in [v for s in g.scopes for v in s if v.ty in SCALARS and not v.arr]:
        g.observe(v)
    g.emit("return 0.5 + 0.5 * sin(col);")
    body = g.lines
    parts = ["#version 300 es", "precision highp float;", "precision highp int;",
             header(seed, k, number), "", kit_text("head").rstrip("\n"), "", *top, "",
             *funcs, "vec3 plate(vec2 uv) {", *body, "}", "", kit_text("main").rstrip("\n")]
    return "\n".join(parts) + "\n", g.uses


def _observe(self, v: Var):
    """Every variable reaches the colour: a miscompile anywhere shows."""
    k, n = KIND[v.ty]
    comps = "xyzw"[:n] if n > 1 else [""]
    for c in comps[:2]:
        x = f"{v.name}.{c}" if c else v.name
        if k == "f":
            self.emit(f"col += vec3({x}) * 0.0625;")
        elif k == "i":
            self.emit(f"col.y += float({x} & 255) / 128.0;")
        elif k == "u":
            self.emit(f"col.z += float({x} >> 24u) / 128.0;")
        else:
            self.emit(f"col.x += {x} ? 0.25 : 0.0;")


Program.observe = _observe
