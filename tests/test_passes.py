"""Each lowering pass on its own: GLSL in, GLSL out (a pass's output is still GLSL)."""
from __future__ import annotations

import textwrap

import pytest

from transpile.backends.blink import table
from transpile.errors import FormaError
from transpile.parser import parse
from transpile.backends.blink.lowering import (aggregates, booleans, comparisons, matrices,
                                                members, order, overloads, single_exit, uint)
from transpile.passes import base, builtins, rename, split_decls, swizzle
from transpile.typecheck import check
from transpile.writer import Writer

PRELUDE = "uniform float u; uniform vec3 w;\n"


def blink_swizzles(decls, namer):
    return swizzle.run(decls, namer, table)


def lowered(src: str, *passes) -> str:
    unit = parse(PRELUDE + textwrap.dedent(src))
    check(unit)
    decls = base.lowered_copy(unit.decls)
    namer = base.Namer(decls)
    for p in passes:
        p(decls, namer)
    w = Writer()
    for d in decls[2:]:
        w.decl(d)
    return w.text()


def body(src: str, *passes) -> str:
    """The statements of the one function in `src`, lowered, dedented."""
    text = lowered(src, *passes)
    lines = text.splitlines()[1:-1]
    return textwrap.dedent("\n".join(lines))


def test_split_declarations_keeps_comments():
    out = body("""
    void f() {
        // two at once
        float a = 1.0, b = a; // and a trailing note
        for (int i = 0, j = 1; i < j; i++) {}
    }""", split_decls.run)
    assert out.splitlines()[:3] == ["// two at once", "float a = 1.0;", "float b = a; // and a trailing note"]
    assert "for (int i = 0, j = 1; i < j; i++)" in out  # a for initialiser stays whole


def test_swizzle_reads_expand():
    out = body("""
    float f() {
        vec3 p = w.zyx;
        vec2 q = p.xz + w.bg;
        return p.g;
    }""", blink_swizzles)
    assert "vec3 p = vec3(w.z, w.y, w.x);" in out
    assert "vec2 q = vec2(p.x, p.z) + vec2(w.z, w.y);" in out
    assert "return p.y;" in out


def test_swizzle_of_an_expression_gets_a_temporary():
    out = body("""
    float f() {
        vec2 q = normalize(w + 1.0).zx;
        return q.x;
    }""", blink_swizzles)
    assert out.splitlines()[:2] == ["vec3 forma_t0 = normalize(w + 1.0);",
                                    "vec2 q = vec2(forma_t0.z, forma_t0.x);"]


def test_swizzle_writes_expand():
    out = body("""
    void f() {
        vec3 p = w;
        p.xz = p.zx * 0.5;
        p.xy += vec2(0.1, -0.2);
        p.yz *= u;
    }""", blink_swizzles)
    lines = out.splitlines()
    assert lines[1:3] == ["vec2 forma_t0 = vec2(p.z, p.x) * 0.5;", "p.x = forma_t0.x;"]
    assert lines[3] == "p.z = forma_t0.y;"
    assert lines[4:6] == ["p.x += 0.1;", "p.y += -0.2;"]  # a constructor's parts, no temporary
    assert lines[6:8] == ["p.y *= u;", "p.z *= u;"]


def test_swizzle_passed_to_out_and_inout():
    out = lowered("""
    void g(out vec2 a, inout vec2 b) { a = b; b += 1.0; }
    void f() {
        vec3 p = w;
        vec3 q = w;
        g(p.xz, q.yx);
    }""", blink_swizzles)
    # (p.xz beside p.yx would write p.x back twice, an order GLSL leaves undefined: the
    # front end refuses it, tests/test_frontend.py)
    body_lines = [l.strip() for l in out.split("vec3 q = w;\n")[1].splitlines()[:-1]]
    assert body_lines == [
        "vec2 forma_t0;",                    # out: starts undefined
        "vec2 forma_t1 = vec2(q.y, q.x);",   # inout: starts as the swizzle
        "g(forma_t0, forma_t1);",
        "p.x = forma_t0.x;", "p.z = forma_t0.y;", "q.y = forma_t1.x;", "q.x = forma_t1.y;"]


def test_constructors_from_vectors_expand():
    out = body("""
    void f() {
        vec4 a = vec4(w.xy, u, 1.0);
        ivec2 c = ivec2(w.xy * 3.0);
        float s = float(w);
    }""", blink_swizzles)
    assert "vec4 a = vec4(w.x, w.y, u, 1.0);" in out
    assert "vec2 forma_t0 = vec2(w.x, w.y) * 3.0;" in out
    assert "ivec2 c = ivec2(int(forma_t0.x), int(forma_t0.y));" in out
    assert "float s = w.x;" in out


def test_swizzle_assignment_inside_an_expression_is_refused():
    with pytest.raises(FormaError) as e:
        lowered("void f() { vec3 p = w; float x = (p.xy = vec2(1.0)).x; }", blink_swizzles)
    assert "cannot be carried to Blink" in e.value.message and e.value.pos.line == 2


def test_uint_lowering():
    out = body("""
    uint f(uint x, uint y) {
        x ^= x >> 16u;
        x *= 0x846ca68bu;
        x = x / y + x % 7u + 0x80000000u;
        y >>= 3u;
        float big = x > y ? float(x) : 0.0;
        return x < y ? uint(big) : x;
    }""", uint.run)
    assert "x ^= forma_shr(x, 16);" in out
    assert "x *= (-2073254261);" in out  # 0x846ca68b, same bits as an int
    assert "x = forma_udiv(x, y) + forma_umod(x, 7) + (-2147483647 - 1);" in out
    assert "y = forma_shr(y, 3);" in out
    assert "float big = forma_ult(y, x) ? forma_u2f(x) : 0.0;" in out
    assert "return forma_ult(x, y) ? forma_f2u(big) : x;" in out


def test_uint_vector_arithmetic_is_carried_and_its_order_refused():
    out = lowered("uvec2 f(uvec2 a) { return (a >> 1u) + a * 3u; }", uint.run)
    assert "uvec2(forma_shr(a.x, 1), forma_shr(a.y, 1))" in out  # unsigned, per component
    assert "+ a * 3" in out  # the same bits as the int vector's
    with pytest.raises(FormaError) as e:
        lowered("bool f(uvec2 a) { return any(lessThan(a, uvec2(1u))); } "
                "bvec2 g(uvec2 a) { return lessThan(a, a); }", uint.run)
    assert "Blink" in e.value.message


def test_builtins_map_to_blink_or_helpers():
    src = """
    vec3 f(float x) {
        float a = abs(x) + inversesqrt(x) + atan(x, 1.0) + fract(x) + abs(2.0);
        int i = abs(-3) + min(2, 3);
        return mix(w, vec3(a), 0.5) + clamp(w, 0.0, 1.0) + smoothstep(0.0, 1.0, w);
    }"""
    unit = parse(PRELUDE + textwrap.dedent(src))
    check(unit)
    decls = base.lowered_copy(unit.decls)
    used = builtins.run(decls, table)
    w = Writer()
    w.decl(decls[2])
    text = w.text()
    assert "float a = fabs(x) + rsqrt(x) + atan2(x, 1.0) + forma_fract(x) + fabs(2.0);" in text
    assert "int i = abs(-3) + forma_min(2, 3);" in text
    # forma_clamp of a float is min(max(v, lo), hi) of the NaN-aware forma_min/forma_max
    assert used == {"forma_fract", "forma_min:int", "forma_mix", "forma_clamp", "forma_smoothstep",
                    "forma_min", "forma_max"}


def test_a_builtin_blink_cannot_carry_is_refused():
    unit = parse(PRELUDE + "float f(float x) { return dFdx(x); }")
    check(unit)
    with pytest.raises(FormaError) as e:
        builtins.run(base.lowered_copy(unit.decls), table)
    assert e.value.message == "the GLSL builtin dFdx() cannot be carried to Blink"
    assert e.value.pos.line == 2


def test_single_exit_leaves_a_single_exit_function_alone():
    src = "float f(float x) { float y = x * 2.0; return y; }"
    assert lowered(src, single_exit.run) == lowered(src)


def test_single_exit_rewrites_early_returns():
    text = lowered("""
    float f(float x) {
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) {
                if (x > float(i + j)) return float(j);
            }
        }
        if (x < 0.0) return -1.0;
        return x;
    }""", single_exit.run)
    assert textwrap.dedent("""\
        float f(float x) {
            float forma_r0;
            bool forma_ret0 = false;
            // single exit: the loop that runs once (Blink drops a conditional early return)
            for (int forma_once0 = 0; forma_once0 < 1; forma_once0++) {
                for (int i = 0; i < 4; i++) {
                    for (int j = 0; j < 4; j++) {
                        if (x > float(i + j)) { forma_r0 = float(j); forma_ret0 = true; break; }
                    }
                    if (forma_ret0) break;
                }
                if (forma_ret0) break;
                if (x < 0.0) { forma_r0 = -1.0; forma_ret0 = true; break; }
                forma_r0 = x;
                forma_ret0 = true;
                break;
            }
            return forma_r0;
        }
        """) == text


def test_rename_reserved_names_consistently():
    text = lowered("""
    float lerp(float new, float local) { return new + local; }
    float f() {
        float kernel = lerp(1.0, 2.0);
        float kernel_ = 3.0;
        return kernel + kernel_;
    }""", lambda d, n: rename.run(d, table.RESERVED, n))
    assert "float lerp_(float new_, float local_) { return new_ + local_; }" in text
    assert "float kernel__ = lerp_(1.0, 2.0);" in text  # kernel_ was taken
    assert "return kernel__ + kernel_;" in text


def test_order_of_evaluation_is_fixed_where_cpp_leaves_it_open():
    """GLSL evaluates arguments left to right; C++ does not say (g++ goes right to left)."""
    out = lowered("""
    float next(inout float s) { s = s * 3.0 + 1.0; return s; }
    vec2 f(float s) {
        vec2 a = vec2(next(s), next(s));
        return vec2(next(s), s) + vec2(u);
    }""", order.run)
    assert "vec2(1.0, next(s))" in lowered("""
    float next(inout float s) { s += 1.0; return s; }
    vec2 g(float s) { return vec2(1.0, next(s)); }""", order.run)  # a constant cannot care
    # a variable only ever written (out, never read) cannot make the order matter
    kept = lowered("""
    float de(vec3 p, out float t) { t = p.x; return length(p); }
    float g(vec3 p) { float tr; return de(p + 1.0, tr) - de(p - 1.0, tr); }""", order.run)
    assert "return de(p + 1.0, tr) - de(p - 1.0, tr);" in kept
    lines = [l.strip() for l in out.split("vec2 f(float s) {\n")[1].splitlines()]
    assert lines[:2] == ["float forma_arg0 = next(s);", "vec2 a = vec2(forma_arg0, next(s));"]
    # (a binary operator's operands that interact, `next(s) - next(s)`, are refused by
    # the front end: GLSL ES leaves their order undefined, transpile/unsequenced.py)
    # one effect, but s is read after it in GLSL: the effect goes first
    assert lines[2:4] == ["float forma_arg1 = next(s);", "return vec2(forma_arg1, s) + vec2(u);"]


def run_blink_passes(src: str):
    unit = parse(PRELUDE + textwrap.dedent(src))
    check(unit)
    decls = base.lowered_copy(unit.decls)
    namer = base.Namer(decls)
    aggregates.run(decls, namer)
    matrices.run(decls, namer)
    return decls


def test_matrices_become_columns_and_products():
    decls = run_blink_passes("""
    vec2 f(float c, float s, vec2 v) {
        mat2 m = mat2(c, s, -s, c);
        mat2 d = mat2(2.0);
        return m * v + v * m + (m * d)[1];
    }""")
    w = Writer()
    w.decl(decls[2])
    text = w.text()
    assert "mat2 m = mat2(vec2(c, s), vec2(-s, c));" in text  # its columns, in order
    assert "mat2 d = mat2(vec2(2.0, 0.0), vec2(0.0, 2.0));" in text
    assert "return forma_mat_vec(m, v) + forma_vec_mat(v, m) + (forma_mat_mat(m, d)).c1;" in text


def members_of(src: str) -> list[str]:
    """The function's lines once structs and matrices are their members."""
    unit = parse(PRELUDE + textwrap.dedent(src))
    check(unit)
    decls = base.lowered_copy(unit.decls)
    namer = base.Namer(decls)
    matrices.run(decls, namer)
    decls = members.run(single_exit.run(decls, namer), namer)
    w = Writer()
    for d in decls[2:]:
        w.decl(d)
    return [l.strip() for l in w.text().splitlines()]


def test_matrices_and_structs_travel_as_their_members():
    lines = members_of("""
    struct Hit { float d; int id; };
    Hit nearer(Hit a, Hit b) { if (b.d < a.d) return b; return a; }
    vec2 f(float c, float s, vec2 v) {
        mat2 m = mat2(c, s, -s, c);
        mat2 r = m * m;
        Hit h = nearer(Hit(v.x, 1), Hit(v.y, 2));
        h = Hit(h.d * 2.0, h.id);
        return r * v + vec2(h.d, float(h.id));
    }""")
    assert not any(l.startswith("struct") for l in lines)  # no struct is declared
    assert "void nearer(float a_d, int a_id, float b_d, int b_id, out float out_d, out int out_id) {" in lines
    assert "out_d = forma_r0_d;" in lines and "out_id = forma_r0_id;" in lines
    assert ["vec2 m_c0 = vec2(c, s);", "vec2 m_c1 = vec2(-s, c);", "vec2 r_c0;", "vec2 r_c1;",
            "forma_mat_mat(m_c0, m_c1, m_c0, m_c1, r_c0, r_c1);"] == lines[lines.index("vec2 m_c0 = vec2(c, s);"):][:5]
    assert "nearer(v.x, 1, v.y, 2, h_d, h_id);" in lines  # straight into the declared leaves
    assert ["h_d = h_d * 2.0;", "h_id = h_id;"] == lines[lines.index("h_d = h_d * 2.0;"):][:2]
    assert "return forma_mat_vec(r_c0, r_c1, v) + vec2(h_d, float(h_id));" in lines


def test_a_struct_assignment_that_reads_itself_goes_through_temporaries():
    lines = members_of("""
    struct P { float x; float y; };
    float f(float a) { P p = P(a, 2.0); p = P(p.y, p.x); return p.x - p.y; }""")
    assert lines == ["float f(float a) { float p_x = a; float p_y = 2.0; float forma_v0 = p_x; "
                     "p_x = p_y; p_y = forma_v0; return p_x - p_y; }"]  # p.x read before it is written


@pytest.mark.parametrize("src, construct", [
    ("struct T { float v; }; struct S { T a[2]; }; float f() { S s; return s.a[0].v; }",
     "a struct holding an array of structs or matrices (S.a)"),
    ("struct St { float v; }; float f() { float k = 0.0; St s = St(0.0); "
     "for (; s.v < 1.0; s = St(s.v + 0.1)) k += 1.0; return k; }",
     "a whole St assigned in a for loop's step"),
    ("struct S { float a; }; S g(float x) { return S(x); } float f(float x) { "
     "float r = 0.0; do { r += 1.0; } while (g(r).a < x); return r; }",
     "a call returning S inside a do-while condition or a for loop's step"),
])
def test_what_cannot_become_members_is_refused_by_name_and_line(src, construct):
    with pytest.raises(FormaError) as e:
        members_of(src)
    assert e.value.message.startswith(construct)
    assert e.value.pos is not None and e.value.pos.line >= 2


def test_a_call_returning_a_struct_inside_a_side_of_a_conditional_runs_only_there():
    """Its leaves come back through out parameters, which need a statement: the ?: or
    && becomes ifs, so the call runs only where GLSL runs it (a refusal before)."""
    head = "struct S { float a; }; S g(float x) { return S(x); } float f(float x, bool c) { "
    assert members_of(head + "return c ? g(x).a : 0.0; }")[1:] == [
        "float f(float x, bool c) {", "float forma_t0;", "if (c) {", "float forma_g0_a;",
        "g(x, forma_g0_a);", "forma_t0 = forma_g0_a;", "} else {", "forma_t0 = 0.0;", "}",
        "return forma_t0;", "}"]
    assert members_of(head + "return c && g(x).a > 0.0 ? 1.0 : 0.0; }")[1:] == [
        "float f(float x, bool c) {", "bool forma_c0 = c;", "if (forma_c0) {",
        "float forma_g0_a;", "g(x, forma_g0_a);", "forma_c0 = forma_g0_a > 0.0;", "}",
        "return forma_c0 ? 1.0 : 0.0;", "}"]


def test_a_vector_expression_passed_to_an_overload_set_is_constructed_first():
    """Blink's expression templates make mod289(x * 34.0 + 1.0) ambiguous between the
    vec3 and vec4 overloads (the published port's measurement); vec4(...) names one."""
    unit = parse(PRELUDE + textwrap.dedent("""
    vec3 m(vec3 x) { return x - 1.0; }
    vec4 m(vec4 x) { return x - 1.0; }
    float k(float x) { return x; }
    float k(vec2 x) { return x.x; }
    vec4 f(vec4 x, vec3 y) { return m(x * 34.0 + 1.0) + m(x) + vec4(m(y + 1.0), k(x.x + 1.0)); }"""))
    check(unit)
    decls = base.lowered_copy(unit.decls)
    overloads.run(decls, base.Namer(decls))
    w = Writer()
    w.decl(decls[-1])
    text = w.text()
    # the widths differ: constructed; a variable stays; a scalar position of k is left alone
    assert "return m(vec4(x * 34.0 + 1.0)) + m(x) + vec4(m(vec3(y + 1.0)), k(x.x + 1.0));" in text
    # overloads on float, vec2 and vec3: a scalar expression resolves as it is
    unit = parse(PRELUDE + textwrap.dedent("""
    float h(float x) { return x; }
    float h(vec2 x) { return x.y; }
    float h(vec3 x) { return x.z; }
    float f(vec2 uv) { return h(uv.x * 2.0) + h(uv * 2.0); }"""))
    check(unit)
    decls = base.lowered_copy(unit.decls)
    overloads.run(decls, base.Namer(decls))
    w = Writer()
    w.decl(decls[-1])
    assert "return h(uv.x * 2.0) + h(vec2(uv * 2.0));" in w.text()


def booleans_of(src: str) -> str:
    unit = parse(PRELUDE + textwrap.dedent(src))
    check(unit)
    decls = base.lowered_copy(unit.decls)
    namer = base.Namer(decls)
    decls = booleans.run(comparisons.run(decls, namer), namer)
    w = Writer()
    for d in decls[2:]:
        w.decl(d)
    return w.text()


def test_a_boolean_vector_kept_as_a_value_travels_as_ints():
    out = booleans_of("""
    bvec2 f(vec2 p, bool s) {
        bvec2 b = lessThan(p, vec2(0.5));
        b.y = s;
        if (b.x && all(b)) b = not(b);
        return bvec2(b.x, p.y);
    }""")
    assert "ivec2 f(vec2 p, bool s) {" in out
    # vec2(0.5) is its own components: no temporary
    assert "ivec2 b = ivec2((p.x < 0.5) ? 1 : 0, (p.y < 0.5) ? 1 : 0);" in out
    assert "b.y = s ? 1 : 0;" in out                       # a component written
    assert "if (b.x != 0 && (b.x != 0 && b.y != 0)) b = (ivec2(1) - b);" in out
    assert "return ivec2(b.x, (p.y != 0.0) ? 1 : 0);" in out  # 0/1 kept, a number tested


def test_a_boolean_component_bound_to_an_out_bool_goes_through_a_bool():
    out = booleans_of("void g(out bool r) { r = true; } void h(inout bool r) { r = !r; } "
                      "float f(vec2 p) { bvec2 b = lessThan(p, p); g(b.x); h(b.y); return 0.0; }")
    assert "bool forma_b0; g(forma_b0); b.x = forma_b0 ? 1 : 0;" in out
    assert "bool forma_b1 = b.y != 0; h(forma_b1); b.y = forma_b1 ? 1 : 0;" in out
    with pytest.raises(FormaError) as e:  # a write-back has no place after a condition
        booleans_of("bool g(out bool r) { r = true; return r; } float f(vec2 p) { "
                    "bvec2 b = lessThan(p, p); if (g(b.x)) return 1.0; return 0.0; }")
    assert "inside a condition" in e.value.message and e.value.pos.line >= 2


def test_a_loop_condition_that_needs_statements_is_tested_in_the_body():
    """A call returning a struct in a while or for condition: its statements run before
    every test, the test moves into the body, and a continue still reaches it."""
    lines = members_of("""
    struct S { float a; };
    S g(float x) { return S(x); }
    float f(float x) {
        float r = 0.0;
        while (g(r).a < x) { r += 1.0; if (r > 5.0) continue; r += 0.5; }
        for (int i = 0; g(float(i)).a < x; i++) r += 1.0;
        return r;
    }""")
    at = lines.index("while (true) {")
    assert lines[at:at + 7] == ["while (true) {", "float forma_g0_a;", "g(r, forma_g0_a);",
                                "if (!(forma_g0_a < x)) break;", "r += 1.0;",
                                "if (r > 5.0) continue;", "r += 0.5;"]
    at = lines.index("for (int i = 0; ; i++) {")
    assert lines[at + 1:at + 5] == ["float forma_g1_a;", "g(float(i), forma_g1_a);",
                                    "if (!(forma_g1_a < x)) break;", "r += 1.0;"]


def test_whole_structs_and_matrices_compare_leaf_by_leaf():
    lines = members_of("""
    struct S { float a; vec2 v; };
    bool f(S p, S q, mat2 m) { return p == q || m != mat2(1.0); }""")
    assert lines[0].endswith("{ return (p_a == q_a && p_v.x == q_v.x && p_v.y == q_v.y) || "
                         "!(m_c0.x == 1.0 && m_c0.y == 0.0 && m_c1.x == 0.0 && m_c1.y == 1.0); }")


def test_a_matrix_column_written_at_run_time_is_the_one_it_names():
    lines = members_of("""
    mat3 f(mat3 m, int i, vec3 v) { m[i] = v * 2.0; m[i + 1] += v; return m; }""")
    text = " ".join(lines)
    assert ("vec3 forma_v0 = v * 2.0; if (i == 0) m_c0 = forma_v0; else if (i == 1) "
            "m_c1 = forma_v0; else m_c2 = forma_v0;") in text
    assert "int forma_i0 = i + 1; if (forma_i0 == 0) m_c0 += v;" in text


def test_arrays_cross_calls_element_by_element():
    """C++ passes no array by value: an array parameter is its elements (the body
    rebuilds the array), a returned one comes back through out parameters, a whole
    array is assigned and compared element by element, a constructor is its values."""
    lines = members_of("""
    float[2] swap(float a[2]) { return float[2](a[1], a[0]); }
    void bump(inout float a[2]) { a[0] += 1.0; }
    float f(float x) {
        float w[2] = float[2](x, 2.0);
        float v[2] = swap(w);
        bump(v);
        w = v;
        float last = swap(float[2](x, x))[1];
        return w == swap(v) ? w[0] : last;
    }""")
    text = " ".join(lines)
    assert ("void swap(float a_0, float a_1, out float out_0, out float out_1) { float a[2]; "
            "a[0] = a_0; a[1] = a_1; out_0 = a[1]; out_1 = a[0]; }") in text
    assert ("void bump(inout float a_0, inout float a_1) { float a[2]; a[0] = a_0; a[1] = a_1; "
            "a[0] += 1.0; a_0 = a[0]; a_1 = a[1]; }") in text
    assert "float v[2]; swap(w[0], w[1], v[0], v[1]);" in text   # straight into v
    assert "bump(v[0], v[1]);" in text
    assert "w[0] = v[0]; w[1] = v[1];" in text


def test_an_array_built_inside_an_expression_is_refused():
    with pytest.raises(FormaError) as e:
        members_of("float f(int i) { return float[3](1.0, 2.0, 3.0)[i]; }")
    assert e.value.message.startswith("an array built inside an expression")
    assert e.value.pos is not None and e.value.pos.line >= 2


def test_a_for_initialiser_that_becomes_several_statements_stands_in_a_block():
    lines = members_of("""
    struct S { float a; int n; };
    float f(float x) { float k = 0.0; for (S s = S(x, 0); s.n < 4; s.n++) k += s.a; return k; }""")
    at = lines.index("{")
    assert lines[at:at + 6] == ["{", "float s_a = x;", "int s_n = 0;",
                                "for (; s_n < 4; s_n++) k += s_a;", "}", "return k;"]


def test_matrices_with_scalars_and_of_other_shapes_are_built_column_by_column():
    text = " ".join(members_of("""
    mat2 f(mat2 m, mat3 n, vec4 q, float s) {
        mat2 a = -m + s;
        a /= 2.0;
        mat3 c = mat3(m);
        return a / mat2(n) + mat2(q) + mat2(c) - 1.0;
    }"""))
    assert "vec2 a_c0 = -m_c0 + s; vec2 a_c1 = -m_c1 + s;" in text
    assert "a_c0 = a_c0 / 2.0; a_c1 = a_c1 / 2.0;" in text
    # mat3(mat2): the corner, the identity beyond it
    assert "vec3 c_c0 = vec3(m_c0.x, m_c0.y, 0.0); vec3 c_c1 = vec3(m_c1.x, m_c1.y, 0.0); " \
           "vec3 c_c2 = vec3(0.0, 0.0, 1.0);" in text
    assert ("out_c0 = a_c0 / vec2(n_c0.x, n_c0.y) + vec2(q.x, q.y) + vec2(c_c0.x, c_c0.y) - 1.0;"
            in text)
