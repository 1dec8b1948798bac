"""The encoders, on any text: a comment stays one comment, a literal reads back equal
(Python by its own parser, Tcl by tclsh, C++ by g++)."""
from __future__ import annotations

import ast
import subprocess

from hypothesis import HealthCheck, given, settings, strategies as st

from transpile.backends.blink import nk
from transpile.encode import (comment_text, cpp_string, line_comment, py_string, tcl_variable,
                              tcl_word)

BREAKS = "\n\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"
# any code point, lone surrogates included (JSON's \ud800 reads as one)
TEXT = st.text(st.characters(min_codepoint=0, max_codepoint=0x10FFFF), max_size=60)
SETTINGS = settings(max_examples=300, derandomize=True, database=None, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


@SETTINGS
@given(TEXT)
def test_a_comment_is_one_line_that_nothing_continues(text):
    c = line_comment(text)
    assert c.startswith("//")
    assert not any(b in c for b in BREAKS) and "\x00" not in c
    assert not c.rstrip().endswith("\\")
    assert len((c + "\n").splitlines()) == 1  # Python's idea of a line break too
    c.encode("utf-8")  # no lone surrogate survives


@SETTINGS
@given(TEXT)
def test_a_python_literal_reads_back_equal(text):
    for t in (text, text + "\nsecond line"):
        lit = py_string(t)
        assert ast.literal_eval(lit) == t
        assert "\r" not in lit and "\x00" not in lit


@SETTINGS
@given(st.text(st.characters(max_codepoint=0x7F), max_size=60))
def test_an_ascii_python_literal_is_the_general_one(text):
    """py_string's ASCII path (one translate) writes what its loop writes: the loop's
    output for the same text with one visible non-ASCII letter after it, less that
    letter."""
    t = "first line\n" + text
    lit = py_string(t)
    assert ast.literal_eval(lit) == t
    assert lit == py_string(t + "\u00e9")[:-4] + '"""'
    assert not any(ord(c) < 0x20 and c not in "\n\t" or c == "\x7f" for c in lit)


@SETTINGS
@given(st.text(st.characters(max_codepoint=0x7F), max_size=60))
def test_an_ascii_comment_shows_what_the_character_loop_shows(text):
    """encode._shown's ASCII path (one translate) is its loop, for each set of kept
    characters the comment encoders keep."""
    from transpile import encode
    for keep in ("", "\n\t", "\t"):
        assert encode._shown(text, keep) == "".join(c if c in keep else encode._visible(c)
                                                    for c in text)


@settings(max_examples=1, deadline=None, database=None, derandomize=True)
@given(st.lists(TEXT, min_size=200, max_size=200))
def test_tcl_and_cpp_words_read_back_equal(texts):
    bmp = [t for t in texts if all(ord(c) < 0x10000 for c in t)]  # Tcl 8.6 is UCS-2 inside
    node = "BlinkScript {\n" + "".join(f" k{i} {tcl_word(t)}\n" for i, t in enumerate(bmp)) + "}\n"
    knobs = nk.read_back(node)
    assert [knobs[f"k{i}"] for i in range(len(bmp))] == bmp

    program = "#include <cstdio>\nconst char* S[] = {" + ", ".join(
        cpp_string(t) for t in texts) + "};\nint main() { for (const char* s : S) { " \
        "for (const char* c = s; *c; ++c) std::printf(\"%02x\", (unsigned char)*c); " \
        "std::printf(\"\\n\"); } }\n"
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        src, exe = f"{tmp}/s.cpp", f"{tmp}/s"
        open(src, "w", encoding="ascii").write(program)  # the literals are pure ASCII
        subprocess.run(["g++", "-std=c++17", "-Wall", "-Werror", "-o", exe, src], check=True)
        out = subprocess.run([exe], capture_output=True, check=True).stdout.decode().split("\n")
    want = [t.encode("utf-8", "surrogatepass").split(b"\0")[0] for t in texts]
    assert [bytes.fromhex(line) for line in out[:-1]] == want


def test_comment_examples():
    assert comment_text("a\nb") == "a\\x0ab"
    assert comment_text("ends \\  ") == "ends \\x5c"
    assert comment_text("θ — n = 8") == "θ — n = 8"  # readable text stays as it is



def test_a_tcl_variable_name_is_one_that_dollar_reads_whole_or_refused():
    """`set NAME [stack 0]` then `push $NAME` reads back the name set, whole (tclsh);
    a name `$` would read in part, or as an array element, is refused."""
    import pytest
    names = ["N_blur_buffer_a", "N841b6d0", "_", "x9"]
    text = "".join(f"set {tcl_variable(n)} [stack 0]\npush ${tcl_variable(n)}\n" for n in names)
    assert nk.read_nodes(text) == [s for n in names for s in (("set", n, "stack:0"), ("push", f"var:{n}"))]
    for bad in ["", "a b", "a$b", "a(b)", "a::b", "a-b", "é", "a\n", "a]"]:
        with pytest.raises(ValueError, match="is not a Tcl variable name"):
            tcl_variable(bad)
