"""Parser, comments and type checker: the front end every back end shares."""
from __future__ import annotations

import pytest
from conftest import ALL_SHADERS

from transpile import ast as A
from transpile.errors import FormaError
from transpile.parser import parse
from transpile.typecheck import check
from transpile.writer import write


@pytest.mark.parametrize("path", ALL_SHADERS, ids=lambda p: p.name)
def test_print_reparse_round_trip(path):
    """print -> reparse gives the same tree: structure, names, literals and comments."""
    unit = parse(path.read_text(encoding="utf-8"))
    printed = write(unit)
    again = parse(printed)
    assert again == unit
    assert write(again) == printed  # and printing is a fixed point


def test_round_trip_sees_a_lost_comment():
    """The equality the round trip relies on does compare comments."""
    a = parse("float f() { return 1.0; } // one\n")
    b = parse("float f() { return 1.0; } // two\n")
    assert a != b


def test_comments_attach_to_what_they_annotate(bulb):
    plate_fn = bulb.function("plate")
    htan = plate_fn.body.stmts[1]
    assert isinstance(htan, A.DeclStmt) and htan.decl.declarators[0].name == "htan"
    assert [c.text for c in htan.trailing] == ["// tan of half a 45 degree field"]
    rt = next(s for s in plate_fn.body.stmts if isinstance(s, A.DeclStmt)
              and s.decl.declarators[0].name == "rt")
    assert rt.comments[0].text.startswith("// The world up axis")
    de = bulb.function("bulb_de")
    assert de.comments[0].text.startswith("// The same march")


def test_every_node_has_a_position(bulb):
    for node in bulb.unit.walk():
        if isinstance(node, (A.Expr, A.Stmt, A.FunctionDef, A.VarDecl, A.Declarator)):
            assert node.pos is not None and node.pos.line > 0, node


def test_every_expression_is_typed(bulb):
    for node in bulb.unit.walk():
        if isinstance(node, A.Expr):
            assert node.ty is not None, node


def types_of(src: str) -> dict:
    unit = parse(src)
    check(unit)
    return {d.name: d.sym.type.name for n in unit.walk() if isinstance(n, A.DeclStmt)
            for d in n.decl.declarators}


def test_types_of_swizzles_matrices_overloads_and_structs():
    t = types_of("""
struct S { vec3 a; float b[2]; };
float g(float x) { return x; }
vec2 g(vec2 x) { return x; }
void main() {
    vec4 v = vec4(1.0);
    mat3x2 m = mat3x2(1.0);
    S s = S(v.xyz, float[2](1.0, 2.0));
    float f = g(v.x);
    vec2 w = g(v.zy);
    vec2 mv = m * v.xyz;
    vec3 vm = v.xy * m;
    mat2 mm = m * mat2x3(1.0);
    float e = s.b[1];
    vec3 a = s.a.zyx;
    bvec3 lt = lessThan(a, vec3(0.5));
    uint u = 3u << 2;
    int n = s.b.length();
    float k[] = float[](1.0, 2.0, 3.0);
    vec2[] c = vec2[](v.xy, v.zw);
}""")
    assert t == {"v": "vec4", "m": "mat3x2", "s": "S", "f": "float", "w": "vec2", "mv": "vec2",
                 "vm": "vec3", "mm": "mat2", "e": "float", "a": "vec3", "lt": "bvec3",
                 "u": "uint", "n": "int", "k": "float", "c": "vec2"}


def test_an_array_declared_without_a_size_takes_its_initialisers():
    """ES 3.00 4.1.9, on the name and on the type: sized on the declarator, for every
    pass and back end after the checker."""
    unit = parse("void main() { float k[] = float[](1.0, 2.0, 3.0); vec2[] c = vec2[](vec2(1.0), "
                 "vec2(2.0)); }")
    check(unit)
    sized = {d.name: (d.sym.type.array, d.array.text, d.unsized) for n in unit.walk()
             if isinstance(n, A.DeclStmt) for d in n.decl.declarators}
    assert sized == {"k": (3, "3", False), "c": (2, "2", False)}
    assert not any(n.type.unsized_array for n in unit.walk() if isinstance(n, A.VarDecl))


@pytest.mark.parametrize("src, message", [
    ("void main() { float x = 1; }", "no implicit conversions"),
    ("void main() { float x = 1.0 + 2; }", "operator '+' cannot take float and int"),
    ("void main() { vec3 v = vec3(1.0); vec2 w = v.xq; }", "not a swizzle"),
    ("void main() { float x = max(vec3(1.0), 2); }", "no overload of 'max' takes (vec3, int)"),
    ("void main() { float x = y; }", "'y' is not declared"),
    ("float f(out float a) { a = 1.0; return a; } void main() { float x = f(2.0); }",
     "cannot be the target of an out argument"),
    ("uniform float u; void main() { u = 1.0; }", "cannot be the target"),
    ("float f() { return 1; } void main() {}", "returns float, but this returns int"),
    ("void main() { vec3 v = vec3(1.0, 2.0); }", "2 components for 3"),
    ("void main() { if (1.0) {} }", "a condition must be a bool"),
    ("void main() { float a[]; }", "declared without a size or an initialiser"),
    ("void main() { float a[] = vec2[](vec2(1.0)); }", "cannot initialise the array 'a' of float"),
    ("void main() { float[] a = 1.0; }", "cannot initialise the array 'a' of float"),
    ("struct S { float a[]; }; void main() {}", "the field 'a' is an array without a size"),
    ("uniform sampler2D s; void main() { vec4 c = textureGrad(s, vec2(0.5), vec2(0.0), "
     "vec2(0.0)); }", "textureGrad() is a GLSL ES 3.00 texture lookup forma does not carry"),
])
def test_type_errors_are_located(src, message):
    with pytest.raises(FormaError) as e:
        check(parse(src))
    assert message in e.value.message
    assert e.value.pos is not None and e.value.pos.line == 1 and e.value.pos.col > 0


@pytest.mark.parametrize("src, message", [
    ("void main() { float x = ; }", "expected an expression, found ';'"),
    ("void main() { float x = 1.0 }", "expected ';' after a declaration, found '}'"),
    ("void main() {", "expected '}' to close the block"),
    ("#define X(a 1\nvoid main() {}", "a macro parameter is a name"),
    ("void main() { float x = 1.0; /* open", "unterminated /* comment"),
    ("void main() { double d; }", "'double' is reserved in GLSL ES 3.00"),
])
def test_syntax_errors_are_located(src, message):
    with pytest.raises(FormaError) as e:
        parse(src)
    assert message in e.value.message
    assert e.value.pos.line >= 1


# ---- what GLSL ES leaves undefined: a binary operator's order (transpile/unsequenced.py)
TICK = "float g = 0.0; float tick() { g += 1.0; return g; } "


@pytest.mark.parametrize("src, message", [
    # Mesa calls tick() first; the Blink and WGSL ports read g first
    (TICK + "void main() { bool b = g >= tick(); }", "'g' is read and written by tick()"),
    (TICK + "float twice() { return tick() * 2.0; } void main() { float x = g + twice(); }",
     "'g' is read and written by twice()"),
    (TICK + "void main() { float x = tick() - tick(); }", "'g' is written twice by tick()"),
    ("void main() { int i = 1; int j = i++ * i; }", "'i' is read and written in one"),
    ("void put(inout float x) { x += 1.0; } float id(float x) { put(x); return x; } "
     "void main() { float a = 1.0; float r = a + id(a); put(a); float s = a * (put(a), 1.0); }",
     "'a' is read and written by put()"),
    ("void main() { vec2 v = vec2(1.0); float i; float f = modf(v.x, i) + i; }",
     "'i' is read and written by modf()"),
    # the generator's program 6935: the WGSL port read l before modf wrote it, Mesa after
    ("void main() { vec4 l = vec4(0.25); l *= modf(vec4(0.5), l); float w = l.w; }",
     "'l' is read by the assignment's target and written by modf()"),
    (TICK + "void main() { g += tick(); float w = g; }",
     "'g' is read by the assignment's target and written by tick()"),
    ("int k = 0; int bump() { k += 1; return k; } "
     "void main() { float a[4]; a[k & 3] = float(bump()); float w = a[0]; }",
     "'k' is read by the assignment's target and written by bump()"),
    ("int k = 0; int idx() { return k & 3; } int bump() { k += 1; return k; } "
     "void main() { float a[4]; a[idx()] = float(bump()); float w = a[0]; }",
     "'k' is read by the assignment's target and written by bump()"),
])
def test_an_order_glsl_leaves_undefined_is_refused_by_name(src, message):
    with pytest.raises(FormaError) as e:
        check(parse(src))
    assert message in e.value.message and "non-portable" in e.value.message
    assert "GLSL ES leaves undefined" in e.value.message
    assert e.value.pos is not None and e.value.pos.line == 1 and e.value.pos.col > 0


@pytest.mark.parametrize("src", [
    TICK + "void main() { float t = tick(); bool b = g >= t; }",      # split: sequenced
    TICK + "void main() { bool b = g > 1.0 && tick() > 0.0; }",       # && runs left first
    TICK + "void main() { float x = g > 0.0 ? tick() : g; }",         # ?: likewise
    TICK + "void main() { vec2 v = vec2(tick(), g); }",               # arguments: left to right
    "float next(inout float s) { s += 1.0; return s; } "             # inout: in its turn
    "void main() { float s = 0.0; vec2 v = vec2(next(s), next(s)); }",
    # the value reads the target: the store comes after it
    "void main() { vec3 p3 = vec3(0.5); p3 += dot(p3, p3.yzx + 19.19); float w = p3.x; }",
    TICK + "void main() { g = tick(); float w = g; }",                 # written, then stored
    # written on both sides but read nowhere: the order cannot matter
    "float de(float p, out float t) { t = p; return p * 2.0; } "
    "void main() { float tr; float d = de(1.0, tr) - de(2.0, tr); }",
])
def test_an_order_glsl_defines_passes(src):
    check(parse(src))


TWO = ("void f(inout float a, inout float b) { a += 0.25; b *= 0.5; } "
       "void g(inout vec2 v, inout float c) { v *= 0.5; c += 0.5; } "
       "void h(out float a, out float b) { a = 1.0; b = 2.0; } ")


@pytest.mark.parametrize("call, name", [
    ("float x = 1.0; f(x, x);", "x"),
    ("vec2 w = vec2(1.0); g(w, w.x);", "w"),                 # a part of the other
    ("float a[3]; int i = 0; int j = 1; h(a[i], a[j]);", "a"),  # not told apart
    ("vec3 v = vec3(0.0); h(v.x, v[0]);", "v"),
])
def test_two_out_arguments_writing_one_place_are_refused_by_name(call, name):
    # "the order in which output parameters are copied back to the caller is undefined"
    # (§6.1.1); a C++ reference or a WGSL pointer a parameter would make them alias
    # inside the function too, where GLSL gives each its own copy
    with pytest.raises(FormaError) as e:
        check(parse(TWO + "void main() { " + call + " }"))
    assert f"'{name}' is written back by two out/inout arguments" in e.value.message
    assert "non-portable" in e.value.message and "§6.1.1" in e.value.message
    assert e.value.pos.line == 1 and e.value.pos.col > len(TWO)


@pytest.mark.parametrize("call", [
    "float a[3]; h(a[0], a[1]);",
    "vec3 v = vec3(0.0); h(v.x, v.y);",
    "vec4 v = vec4(0.0); g(v.xy, v.z);",
    "float x = 1.0; float y = x; f(x, y);",
    "S s = S(1.0, 2.0); f(s.a, s.b);",
])
def test_out_arguments_in_places_apart_pass(call):
    check(parse("struct S { float a; float b; }; " + TWO + "void main() { " + call + " }"))


def test_a_read_before_a_later_arguments_write_is_refused():
    """Arguments run left to right (§6.1.1), but Mesa read g after tick() in
    `vec2(g, tick())` where the WGSL port read it first: no one right port."""
    with pytest.raises(FormaError) as e:
        check(parse(TICK + "void main() { vec2 v = vec2(g, tick()); }"))
    assert "'g' is read in one argument of vec2() and written by tick() in a later one" \
        in e.value.message
    assert e.value.pos.col == len(TICK + "void main() { vec2 v = vec2(") + 1


def test_td_keywords_are_names_in_es_and_words_in_vulkan_glsl():
    """Each keyword the TD port renames (td/table.py) is a valid name in GLSL ES 3.00
    and refused as one by GLSL 4.60 for Vulkan (glslang -V), as TouchDesigner compiles."""
    from transpile import glslang
    from transpile.backends.td import table
    wrong = []
    for w in sorted(table.GLSL460_KEYWORDS | table.VULKAN_KEYWORDS):
        body = f"precision highp float;\nout vec4 o;\nfloat {w} = 1.0;\nvoid main() {{ o = vec4({w}); }}\n"
        es = glslang.run(["-S", "frag"], "#version 300 es\n" + body).returncode == 0
        vk = glslang.run(["-S", "frag", "-V", "-R", "-o", "/dev/null"], "#version 460\n" + body)
        if not es or vk.returncode == 0:
            wrong.append(w)
    assert wrong == [], f"not ES names refused by Vulkan GLSL: {wrong}"


def test_walk_is_the_recursive_pre_order_of_children_on_every_shader():
    """ast.walk, on its explicit stack with children pushed inline, visits what a
    recursive pre-order over ast.children visits, in that order, on every shader here
    (a lowered copy too, whose lists and nodes are fresh)."""
    from transpile.passes.base import lowered_copy

    def pre_order(n):
        yield n
        for k in A.children(n):
            yield from pre_order(k)
    for path in ALL_SHADERS:
        unit = parse(path.read_text(encoding="utf-8"))
        check(unit)
        for tree in (unit, A.Unit(lowered_copy(unit.decls))):
            assert [id(n) for n in tree.walk()] == [id(n) for n in pre_order(tree)], path.name


def test_a_lowered_copy_is_the_tree_again_sharing_no_node_and_no_symbol():
    """passes/base.lowered_copy (ast.plain_deepcopy, called directly where deepcopy would
    call it): an equal tree, no node of the original in it, and each symbol copied once,
    so two names of one variable still name one (copied) variable."""
    from transpile.passes.base import lowered_copy
    for path in ALL_SHADERS:
        unit = parse(path.read_text(encoding="utf-8"))
        check(unit)
        copied = A.Unit(lowered_copy(unit.decls))
        assert copied.decls == unit.decls, path.name
        old = list(unit.walk())
        new = list(copied.walk())
        assert not {id(n) for n in old} & {id(n) for n in new}, path.name
        pairs = {}
        for a, b in zip(old, new):
            sym_a, sym_b = getattr(a, "sym", None), getattr(b, "sym", None)
            if sym_a is not None:
                assert sym_b is not sym_a and pairs.setdefault(id(sym_a), sym_b) is sym_b, path.name
