"""Run a TouchDesigner setup script against a fake `td` module, in a subprocess.

TouchDesigner does not run here, so a setup script is checked by running it against
the little of TouchDesigner's Python API it uses (OP.create, par, custom pages; the
calls are cited in transpile/backends/td_setup.py's TABLE). It runs in a child Python
with an empty working directory, never in the process that made it, and what it built
comes back as JSON: every operator with its parameters and custom pages.

    python -m harness.setup_run SCRIPT [new|old]
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import types

from transpile.errors import FormaError, Pos


class Par:
    def __init__(self, name):
        self.name, self.val, self.expr = name, None, None
        self.default = self.normMin = self.normMax = self.label = None

    def eval(self):
        return self.val

    def as_dict(self) -> dict:
        val = self.val.path if isinstance(self.val, OP) else self.val
        return {"val": val, "expr": self.expr, "default": self.default, "normMin": self.normMin,
                "normMax": self.normMax, "label": self.label}


class Pars:
    """An operator's parameters: assignment sets a value; attribute access gives the Par
    (only for parameters the operator has, as in TouchDesigner)."""

    def __init__(self, names):
        object.__setattr__(self, "_pars", {n: Par(n) for n in names})

    def __getattr__(self, name):
        try:
            return self._pars[name]
        except KeyError:
            raise AttributeError(name)

    def __setattr__(self, name, value):
        if name not in self._pars:
            raise AttributeError(f"no parameter named {name}")
        self._pars[name].val = value


class Page:
    def __init__(self, op, name):
        self.op, self.name, self.pars = op, name, []

    def appendFloat(self, name, label=None):
        p = Par(name)
        p.label = label
        self.pars.append(p)
        self.op.par._pars[name] = p
        return [p]


class Sequence:
    """A GLSL TOP's Vectors sequence: entry i's parameters exist for i < numBlocks."""

    def __init__(self, op):
        self.op, self._n = op, 0
        self.numBlocks = 1

    @property
    def numBlocks(self):
        return self._n

    @numBlocks.setter
    def numBlocks(self, n):
        for i in range(self._n, n):
            for name in (f"vec{i}name", f"vec{i}valuex"):
                self.op.par._pars[name] = Par(name)
        self._n = max(self._n, n)


class Connector:
    def __init__(self, op):
        self.op, self.source = op, None

    def connect(self, other):
        self.source = other
        ins = self.op.inputConnectors
        if self.op.kind == "glslTOP" and ins[-1] is self:  # a free one follows, as in TD
            ins.append(Connector(self.op))


# the parameters each kind has, as far as a setup script touches them
PARS = {"glslTOP": ["pixeldat", "outputresolution", "resolutionw", "resolutionh", "format"],
        "outTOP": [], "inTOP": [], "baseCOMP": [], "textDAT": []}


class OP:
    vectors = "new"

    def __init__(self, kind, name, path, parent=None):
        self.kind, self.name, self.path, self.text = kind, name, path, None
        self.parent_op, self.pages, self.children = parent, [], {}
        self.par = Pars(PARS.get(kind, []))
        self.inputConnectors = [Connector(self)] if kind.endswith("TOP") else []
        if kind == "glslTOP":
            if OP.vectors == "new":
                self.seq = type("Seqs", (), {})()
                self.seq.vec = Sequence(self)
            else:  # older builds: a fixed set of uniname/value entries, no sequence
                for i in range(8):
                    for n in (f"uniname{i}", f"value{i}x"):
                        self.par._pars[n] = Par(n)

    def create(self, kind, name):
        if self.kind != "baseCOMP":
            raise AttributeError(f"{self.kind} has no attribute create")
        if name in self.children:
            raise ValueError(f"{self.path} already has an operator named {name}")
        child = OP(kind, name, f"{self.path}/{name}", self)
        self.children[name] = child
        if kind == "glslTOP":  # TouchDesigner docks three DATs beside a new GLSL TOP
            for suffix in ("pixel", "info", "compute"):
                self.children[f"{name}_{suffix}"] = OP("textDAT", f"{name}_{suffix}",
                                                       f"{self.path}/{name}_{suffix}", self)
            child.par.pixeldat = self.children[f"{name}_pixel"]
        return child

    def appendCustomPage(self, name):
        if not self.kind.endswith("COMP"):  # custom pages live on COMPs
            raise AttributeError(f"{self.kind} has no attribute appendCustomPage")
        page = Page(self, name)
        self.pages.append(page)
        return page

    def as_dict(self) -> dict:
        src = [c.source.path for c in self.inputConnectors if c.source is not None]
        return {"kind": self.kind, "path": self.path, "text": self.text, "inputs": src,
                "par": {n: p.as_dict() for n, p in self.par._pars.items()},
                "pages": [{"name": g.name, "pars": [p.name for p in g.pars]} for g in self.pages],
                "children": {n: c.as_dict() for n, c in self.children.items()}}


def fake_td(root: OP) -> types.ModuleType:
    td = types.ModuleType("td")
    td.op = lambda path: root if path == root.path else None
    td.glslTOP, td.textDAT, td.baseCOMP, td.outTOP = "glslTOP", "textDAT", "baseCOMP", "outTOP"
    td.inTOP = "inTOP"
    return td


def _child(script: str, vectors: str) -> None:
    OP.vectors = vectors
    root = OP("baseCOMP", "project1", "/project1")
    sys.modules["td"] = fake_td(root)
    with open(script, encoding="utf-8") as f:
        code = compile(f.read(), script, "exec")
    exec(code, {"__name__": "__main__"})
    sys.stdout.write("\n" + json.dumps(root.as_dict()))


def run(text: str, file: str, vectors: str = "new") -> dict:
    """What the script builds, as a dict of operators; a FormaError if it fails."""
    return run_child(text, file, "harness.setup_run", "td", vectors)


def run_child(text: str, file: str, module: str, what: str, *args: str) -> dict:
    """Run a setup script in a child Python, with an empty working directory, against
    the fake module that `module`'s _child installs; the JSON it prints last."""
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, os.path.basename(file) or "setup.py")
        with open(script, "w", encoding="utf-8") as f:
            f.write(text)
        path = os.pathsep.join(sys.path)
        env = {"PATH": os.environ.get("PATH", ""), **{k: v for k, v in os.environ.items()
                                                       if k.startswith("FORMA_")}}
        proc = subprocess.run([sys.executable, "-I", "-c",
                               "import sys; sys.path[:0] = sys.argv[1].split(sys.argv[2]); "
                               f"from {module} import _child; _child(*sys.argv[3:])",
                               path, os.pathsep, script, *args],
                              capture_output=True, cwd=tmp, env=env, timeout=300)
    if proc.returncode != 0:
        last = proc.stderr.decode("utf-8", "replace").strip().split("\n")[-1]
        raise FormaError(f"the setup script fails against the fake {what} module: {last}", file,
                         Pos(1, 0))
    return json.loads(proc.stdout.decode("utf-8").rsplit("\n", 1)[-1])


if __name__ == "__main__":
    _child(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "new")
