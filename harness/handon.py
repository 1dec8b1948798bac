"""The float16 hand-on of a GL chain (harness/glchain.py), in GLSL: each channel of a
pass's output rounded to float16 (to nearest, ties to even, overflow to infinity, in
exact arithmetic: numpy's astype(float16)) and held as float32. Not the driver's
conversion on writing a float to RGBA16F, whose rounding GL leaves to the implementation
(llvmpipe's truncates toward zero: about half of all values would hand on another
float16); a value this makes is a float16, so that write keeps it.

Two ways to draw it, the same function either way:
- `in_draw(fragment)`: in the pass's own draw, so a frame is a draw a pass, not two.
  The pass's text is compiled token for token as it is; the GL preprocessor renames its
  `main` (a `#define` after the `#version` line, a `#line` putting the driver's line
  numbers back), and a `main` appended after it calls that and rounds the output. None
  where the text's one vec4 output is not found among its tokens, or a directive of its
  names `main` (then the second way). The pass's macros are undefined before the code
  appended, which they would otherwise rewrite.
- `ROUND`: a program of its own, a draw after the pass's, reading its RGBA32F target.
tests/test_multipass.py holds the function to numpy over the values where rounding is
decided, and both ways to the per-pass chain (each pass drawn alone, numpy rounding its
output) bit for bit.
"""
from __future__ import annotations

from functools import lru_cache

from transpile.errors import FormaError
from transpile.lexer import tokenize

# Every operand highp (the defaults set after the pass's code, where they reach this
# alone): llvmpipe runs mediump in 16 bits. Without branches: llvmpipe runs both sides.
# Short: it is compiled into every pass (llvmpipe's JIT took 14 ms more a pass for the
# all-integer form this replaced, 7 for this).
HALF = """precision highp float;
precision highp int;
// each channel rounded to float16 (to nearest, ties to even) and back, in exact
// arithmetic: the hand-on between the passes of a chain (harness/handon.py)
vec4 NAME(vec4 v)
{
    highp uvec4 b = floatBitsToUint(v);
    highp uvec4 a = b & 0x7fffffffu;
    // a normal float16: the low 13 of float32's 23 bits rounded off
    highp uvec4 x = (a + 0xfffu + ((a >> 13) & 1u)) & ~0x1fffu;
    // under 2^-14 a float16 is a whole number of 2^-24s: that number rounded as a whole
    // number (the scalings by powers of two are exact)
    highp uvec4 small = floatBitsToUint(roundEven(uintBitsToFloat(a) * 16777216.0)
                                        * 5.9604644775390625e-8);
    highp uvec4 under = uvec4(0) - uvec4(lessThan(a, uvec4(0x38800000u)));
    x = (small & under) | (x & ~under);
    highp uvec4 huge = uvec4(0) - uvec4(greaterThanEqual(a, uvec4(0x477ff000u)));  // 65520 up
    x = (0x7f800000u & huge) | (x & ~huge);
    highp uvec4 nonfinite = uvec4(0) - uvec4(greaterThanEqual(a, uvec4(0x7f800000u)));
    x = (a & nonfinite) | (x & ~nonfinite);                                  // as they are
    return uintBitsToFloat((b & 0x80000000u) | x);
}
"""
ROUND = ("#version 300 es\n" + HALF.replace("NAME", "forma_half") + """uniform highp sampler2D src;
out vec4 o;
void main()
{
    o = forma_half(texelFetch(src, ivec2(gl_FragCoord.xy), 0));
}
""")
QUALIFIERS = {"highp", "mediump", "lowp", "smooth", "flat", "centroid", "invariant"}


@lru_cache(maxsize=256)
def in_draw(fragment: str) -> str | None:
    """`fragment` drawing its output rounded to float16, or None (module docstring).
    Kept a text: tokenizing a pass is 4 ms, and a check builds its chain a run a path
    (the canonical, each port's, each of the map's)."""
    version, sep, rest = fragment.partition("\n")
    try:
        tokens = tokenize(fragment)
    except FormaError:
        return None
    output = the_output(tokens)
    directives = [t for t in tokens if t.kind == "preproc"]
    macros = sorted(defined(directives))
    # the rename needs a #version line to follow (not one opening a comment), and no
    # directive naming main (an #undef main would undo it); the rounding, a named output
    if not version.startswith("#version") or "/*" in version or not sep or output is None \
            or "main" in words(directives) or output in macros:
        return None
    names = words(tokens)
    entry, half = free("forma_pass_main", names), free("forma_half", names)
    # a blank line first, should the pass's last line end in a backslash; then its macros
    # undone, so none reaches the rounding's words (its locals, builtins, precisions)
    return (f"{version}\n#define main {entry}\n#line 2\n{rest}\n\n#undef main\n"
            + "".join(f"#undef {m}\n" for m in macros)
            + HALF.replace("NAME", half)
            + f"void main()\n{{\n    {entry}();\n    {output} = {half}({output});\n}}\n")


def defined(directives: list) -> set:
    """The names the `#define`s among these directives define."""
    out = set()
    for t in directives:
        parts = t.text[1:].split(None, 1)
        if len(parts) == 2 and parts[0] == "define":
            name = ""
            for ch in parts[1]:
                if not (ch.isascii() and (ch.isalnum() or ch == "_")):
                    break
                name += ch
            out.add(name)
    return out - {""}


def the_output(tokens: list) -> str | None:
    """The name of the one `out vec4 NAME;` at file scope, or None: none, several (an
    #if choosing between them), or another shape."""
    found, depth = [], 0
    for i, t in enumerate(tokens):
        if t.kind == "punct" and t.text in ("(", "{", "["):
            depth += 1
        elif t.kind == "punct" and t.text in (")", "}", "]"):
            depth -= 1
        elif depth == 0 and t.kind == "ident" and t.text == "out":
            j = i + 1
            while tokens[j].kind == "ident" and tokens[j].text in QUALIFIERS:
                j += 1
            shape = [x.text for x in tokens[j:j + 3]]
            if len(shape) == 3 and shape[0] == "vec4" and shape[2] == ";" \
                    and tokens[j + 1].kind == "ident":
                found.append(shape[1])
            else:
                return None
    return found[0] if len(found) == 1 else None


def words(tokens) -> set:
    """Every identifier the text spells, its directives' included."""
    out = set()
    for t in tokens:
        if t.kind == "ident":
            out.add(t.text)
        elif t.kind == "preproc":  # a directive's runs of identifier characters
            run = ""
            for ch in t.text + " ":
                if ch.isascii() and (ch.isalnum() or ch == "_"):
                    run += ch
                elif run:
                    out.add(run)
                    run = ""
    return out


def free(name: str, taken: set) -> str:
    while name in taken:
        name += "_"
    return name
