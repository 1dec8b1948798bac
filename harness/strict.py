"""The canonical source with every variable `precise`: the map's model of one shader
compiler's rewrites against none.

Without `precise`, GLSL lets a compiler rewrite float arithmetic (ES 3.20 4.7.1: the
qualifier exists to forbid it), and llvmpipe's does: NIR factors `50.0 * fract(q.x) +
50.0 * fract(q.y)` as `50.0 * (fract(q.x) + fract(q.y))`, a last bit apart from the sum
as written in a fifth of the cells of iq's `hash(p)` (`p = 50.0 * fract(p * 0.3183099 +
...)`, then `fract(p.x * p.y * (p.x + p.y))`), where the Blink emulation (C++ without
-ffast-math) computes each operation as written: a hash then draws another value. The
map renders the canonical tree once more as GLSL ES 3.20 with every variable and
parameter `precise` (llvmpipe then keeps the order as written, measured), and with our
own asin, acos and atan (harness/own_libm.py) where it calls them: a C compiler's and a
libm near correctly rounded's evaluation, as the Blink kernel's is (iq's Bandlimited fbm
needs both at once: either alone leaves a mean difference its port has). A pixel that
moves is the compilers' freedom, not a port's. The tree is the canonical one
(render.canonical_decls), a copy, printed by the same writer; a text the driver does not
take as ES 3.20 (a name 3.20 reserves, `sample` or `buffer`) has no such render.
"""
from __future__ import annotations

from transpile import ast as A
from transpile.writer import Writer

from . import own_libm
from .gl import ES_VERTEX

VERSION = "#version 320 es"
VERTEX = ES_VERTEX.replace("#version 300 es", VERSION)  # one version a program (ES)
OPAQUE = ("sampler", "isampler", "usampler")


def source(plate, off=frozenset()) -> str:
    """The canonical source, off's features switched off, every variable precise, and
    our own asin, acos and atan for the driver's (own_libm.py): computed as a C compiler
    without -ffast-math computes it, with a libm within ulps of correctly rounded, as
    the Blink kernel's is."""
    _, decls = own_libm.decls(plate, off)
    for d in decls:
        if isinstance(d, A.Preproc) and d.text.lstrip("# \t").split()[:1] == ["version"]:
            d.text = VERSION
        for n in d.walk():
            if isinstance(n, A.VarDecl) and not {"const", "uniform", "in"} & set(n.quals) \
                    or isinstance(n, A.Param) and "const" not in n.quals:
                if n.type.name.startswith(OPAQUE) or "precise" in n.quals:
                    continue
                n.quals = ["precise", *n.quals]
    return Writer().unit(A.Unit(decls, end_comments=plate.unit.end_comments))
