"""The TouchDesigner setup script, run against a small fake of the td module."""
from __future__ import annotations

import sys
import types

import pytest

from transpile.backends import td, td_setup
from transpile.backends.common import Options


class Par:
    def __init__(self, name):
        self.name, self.val, self.expr = name, None, None
        self.default = self.normMin = self.normMax = None


class Pars:
    """A TOP's parameters: assignment sets a value; attribute access gives the Par."""

    def __init__(self, names):
        object.__setattr__(self, "_pars", {n: Par(n) for n in names})

    def __getattr__(self, name):
        try:
            return self._pars[name]
        except KeyError:
            raise AttributeError(name)

    def __setattr__(self, name, value):
        self._pars.setdefault(name, Par(name)).val = value


class Page:
    def __init__(self, op, name):
        self.op, self.name, self.pars = op, name, []

    def appendFloat(self, name, label=None):
        p = Par(name)
        p.label = label
        self.pars.append(p)
        self.op.par._pars[name] = p
        return [p]


class OP:
    def __init__(self, kind, name, path, vectors):
        self.kind, self.name, self.path, self.text = kind, name, path, None
        self.pages = []
        old = [f"uniname{i}" for i in range(4)] + [f"value{i}x" for i in range(4)]
        new = [f"vec{i}name" for i in range(4)] + [f"vec{i}valuex" for i in range(4)]
        self.par = Pars(new if vectors == "new" else old)
        self.children = {}

    def create(self, kind, name):
        child = OP(kind, name, f"{self.path}/{name}", self.vectors)
        self.children[name] = child
        return child

    def appendCustomPage(self, name):
        page = Page(self, name)
        self.pages.append(page)
        return page


def run_script(text: str, vectors: str):
    fake = types.ModuleType("td")
    root = OP("baseCOMP", "project1", "/project1", vectors)
    OP.vectors = vectors
    fake.op = lambda path: root if path == "/project1" else None
    fake.glslTOP, fake.textDAT = "glslTOP", "textDAT"
    saved = sys.modules.get("td")
    sys.modules["td"] = fake
    try:
        exec(compile(text, "setup.td.py", "exec"), {"__name__": "__main__"})
    finally:
        if saved is None:
            del sys.modules["td"]
        else:
            sys.modules["td"] = saved
    return root


@pytest.mark.parametrize("vectors", ["new", "old"])
def test_setup_builds_the_top_and_binds_live_params(bulb, vectors):
    options = Options(live=frozenset({"p_az", "p_power"}))
    root = run_script(td_setup.emit(bulb, options), vectors)
    dat, top = root.children["mandelbulb_pixel"], root.children["mandelbulb"]
    assert dat.kind == "textDAT" and top.kind == "glslTOP"
    assert dat.text == td.emit(bulb, options)  # the pixel shader is the TD port, whole
    assert top.par.pixeldat.val is dat
    assert (top.par.outputresolution.val, top.par.resolutionw.val, top.par.resolutionh.val) == \
        ("custom", 318, 256)
    assert top.par.format.val == "rgba32float"
    page = top.pages[0]
    assert page.name == "Plate" and [p.name for p in page.pars] == ["Ppower", "Paz"]
    power = page.pars[0]
    assert (power.label, power.default, power.normMin, power.normMax) == \
        ("n — power of the triplex map", 8.0, 2.0, 12.0)
    name = "vec{i}name" if vectors == "new" else "uniname{i}"
    value = "vec{i}valuex" if vectors == "new" else "value{i}x"
    assert getattr(top.par, name.format(i=0)).val == "p_power"
    assert getattr(top.par, value.format(i=0)).expr == "me.par.Ppower"
    assert getattr(top.par, name.format(i=1)).val == "p_az"


def test_setup_wires_time_only_when_the_plate_reads_it(bulb, tmp_path):
    root = run_script(td_setup.emit(bulb), "new")
    top = root.children["mandelbulb"]
    assert top.par.vec0name.val is None and not top.pages  # a still, all consts
    src = bulb.source.replace("float DEG = 0.017453292519943295;",
                              "float DEG = 0.017453292519943295 + 0.0 * cycle(u_t, 4.0);")
    p = tmp_path / "timed.glsl"
    p.write_text(src, encoding="utf-8")
    from transpile.plate import load_plate
    root = run_script(td_setup.emit(load_plate(p)), "new")
    top = root.children["timed"]
    assert top.par.vec0name.val == "u_t" and top.par.vec0valuex.expr == "absTime.seconds"
