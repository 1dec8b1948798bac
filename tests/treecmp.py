"""Our type checker against glslang's -i intermediate tree, node for node by line.

glslang prints every node with its type, folded constants as `Constant:`. We compare,
line by line, the multiset of types of the nodes both trees have: every non-constant
expression, plus the symbol and the assignment an initialised declaration makes.
"""
from __future__ import annotations

import re
from collections import Counter

from transpile import ast as A
from transpile.typecheck import Checker, swizzle_indices

NODE = re.compile(r"^0:(\d+) +(.*?) \((.*)\)$")
SKIP = ("Function Definition", "Function Parameters", "Sequence", "Constant", "Linker")


def glslang_type(text: str) -> str | None:
    """'temp highp 3-component vector of float' -> 'vec3'."""
    if "void" in text.split():
        return None
    arr = re.search(r"(\d+)-element array of (.*)", text)
    struct = text.find("structure{")
    if struct >= 0 and (arr is None or struct < arr.start()):
        return "struct"  # a struct, whose members may be arrays
    if arr:
        inner = glslang_type(arr.group(2))
        return f"{inner}[{arr.group(1)}]"
    if "sampler2D" in text.split():
        return "sampler2D"
    m = re.search(r"(\d)-component vector of (float|int|uint|bool)", text)
    if m:
        prefix = {"float": "vec", "int": "ivec", "uint": "uvec", "bool": "bvec"}[m.group(2)]
        return f"{prefix}{m.group(1)}"
    m = re.search(r"(\d)X(\d) matrix of float", text)
    if m:
        c, r = m.groups()
        return f"mat{c}" if c == r else f"mat{c}x{r}"
    m = re.search(r"\b(float|int|uint|bool)\b", text)
    return m.group(1) if m else None


def glslang_nodes(tree: str) -> Counter:
    out: Counter = Counter()
    params_at = const_at = None
    for raw in tree.splitlines():
        if raw.startswith("0:?"):
            if "Linker Objects" in raw:
                break
            continue
        m = re.match(r"^0:(\d+)( +)(.*)$", raw)
        if not m:
            continue
        line, depth, body = int(m.group(1)), len(m.group(2)), m.group(3)
        if const_at is not None and depth > const_at:
            continue  # a folded constant's value lines
        const_at = None
        if params_at is not None and depth > params_at and body.startswith("'"):
            continue  # a parameter's declaration
        params_at = None
        if body.startswith("Function Parameters"):
            params_at = depth
            continue
        if body.startswith("Constant:"):
            const_at = depth
            continue
        if body.startswith(SKIP):
            continue
        tm = re.match(r"^(.*?) \((.*)\)$", body)
        if not tm:
            continue
        t = glslang_type(tm.group(2))
        if t is not None:
            out[(line, t)] += 1
    return out


def our_type(t) -> str:
    if t.is_struct:
        base = "struct"
    else:
        base = t.name
    return base if t.array is None else f"{base}[{t.array}]"


def our_nodes(unit: A.Unit) -> Counter:
    out: Counter = Counter()

    def add(node, t):
        if t.name != "void":
            out[(node.pos.line, our_type(t))] += 1

    for node in unit.walk():
        if isinstance(node, A.Declarator) and node.init is not None and node.sym is not None:
            if node.sym.kind in ("const",) and node.sym.const:
                continue  # a folded constant: no node
            if node.sym.kind == "const" or node.sym.kind in ("global",):
                pass
            add(node, node.sym.type)             # the symbol
            add(node.init, node.sym.type)        # move second child to first child
        if not isinstance(node, A.Expr) or node.const:
            continue
        if isinstance(node, (A.Paren, A.Literal)):
            continue
        if isinstance(node, A.Unary) and node.op == "+":
            continue
        if isinstance(node, A.Member) and node.base.ty.is_vector:
            idx = swizzle_indices(node.name)
            if len(idx) == 1:
                add(node, node.ty)  # direct index
                continue
        add(node, node.ty)
    return out


def compare(unit: A.Unit, tree: str) -> list[str]:
    """Differences as lines 'line N: ours {...} glslang {...}'; empty when they agree."""
    ours, theirs = our_nodes(unit), glslang_nodes(tree)
    lines = sorted({k[0] for k in ours} | {k[0] for k in theirs})
    problems = []
    for line in lines:
        a = Counter({k[1]: v for k, v in ours.items() if k[0] == line})
        b = Counter({k[1]: v for k, v in theirs.items() if k[0] == line})
        if a != b:
            problems.append(f"line {line}: ours {dict(a)} glslang {dict(b)}")
    return problems
