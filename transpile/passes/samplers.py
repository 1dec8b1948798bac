"""Carry a sampler2D parameter by specialising its function per image it is passed.

GLSL ES 3.00 lets a function take a sampler2D `in` parameter, whose argument is an
image uniform or another sampler parameter. A Blink kernel has no sampler values (an
image is a kernel member read through its own helpers), so every target gets the same
tree: `bicubic(sampler2D t, vec2 p)` called with i_a and i_b becomes `bicubic_i_a(vec2
p)` and `bicubic_i_b(vec2 p)`, each reading its image by name, the plate's comments on
each copy. A copy that passes its image on to another such function calls that one's
copy in turn (GLSL has no recursion, so this ends). The originals are left out.
"""
from __future__ import annotations

import copy

from .. import ast as A
from ..typecheck import FunctionInfo, Symbol
from .base import Namer

SAMPLER = "sampler2D"


def takes_sampler(info) -> bool:
    return isinstance(info, FunctionInfo) and any(t.name == SAMPLER for t in info.params)


def needed(decls: list) -> bool:
    return any(isinstance(d, A.FunctionDef) and takes_sampler(getattr(d, "info", None))
               for d in decls)


def _image(e: A.Expr) -> Symbol:
    """The image uniform a sampler argument names (the checker allows only a name)."""
    while isinstance(e, A.Paren):
        e = e.inner
    return e.sym


class Samplers:
    def __init__(self, decls: list):
        self.decls = decls
        self.namer = Namer(decls)
        self.copies: dict = {}       # (id(info), image names) -> the copy's FunctionInfo
        self.made: dict = {}         # id(original def) -> [(image order, its copy)]
        # a copy stands where its original stood, the copies in the order of their
        # images' declarations (the host's input order)
        self.order = {x.name: i for i, x in enumerate(
            x for d in decls if isinstance(d, A.VarDecl) for x in d.declarators)}
        # what a copy shares with the plate, not copies: file-scope and builtin names,
        # and functions (a copy's parameters and locals, const ones too, are its own)
        top = {id(x.sym) for d in decls if isinstance(d, A.VarDecl) for x in d.declarators}
        self.keep = {}
        for d in decls:
            for n in d.walk():
                for v in (getattr(n, "sym", None), getattr(n, "fn", None), getattr(n, "info", None)):
                    if isinstance(v, FunctionInfo) or (isinstance(v, Symbol) and (
                            id(v) in top or v.kind == "builtin")):
                        self.keep[id(v)] = v

    def run(self) -> list:
        todo = [d for d in self.decls if isinstance(d, A.FunctionDef) and d.body is not None
                and not takes_sampler(d.info)]
        while todo:
            todo.extend(self.calls(todo.pop()))
        out = []
        for d in self.decls:
            if isinstance(d, A.FunctionDef) and takes_sampler(d.info):
                out.extend(c for _, c in sorted(self.made.get(id(d), []), key=lambda m: m[0]))
            else:
                out.append(d)
        return out

    def calls(self, fn: A.FunctionDef) -> list:
        """Point each call in fn that passes an image at that image's copy; the copies
        made here are returned, to be walked in turn."""
        new = []
        for n in fn.body.walk():
            if isinstance(n, A.Call) and takes_sampler(n.fn):
                images = tuple(_image(a) for a, t in zip(n.args, n.fn.params) if t.name == SAMPLER)
                key = (id(n.fn), tuple(s.name for s in images))
                if key not in self.copies:
                    self.copies[key], made = self.specialise(n.fn, images)
                    new += [d for d in made if d.body is not None]
                info = self.copies[key]
                n.args = [a for a, t in zip(n.args, n.fn.params) if t.name != SAMPLER]
                n.name, n.fn = info.name, info
        return new

    def specialise(self, info: FunctionInfo, images: tuple):
        name = self.name(info.name, images)
        keep = [i for i, t in enumerate(info.params) if t.name != SAMPLER]
        new = FunctionInfo(name, info.ret, [info.params[i] for i in keep],
                           [info.param_quals[i] for i in keep])
        made = []
        for d in info.defs:   # the prototype, if any, and the definition
            memo = dict(self.keep)
            memo[id(info)] = new
            c = copy.deepcopy(d, memo)
            c.name, c.info = name, new
            images_of = {}
            params = iter(images)
            for p in c.params:
                if p.type.name == SAMPLER and p.array is None:
                    images_of[id(p.sym) if p.sym is not None else None] = next(params)
            c.params = [p for p in c.params if p.type.name != SAMPLER]
            if c.body is not None:
                self.read_images(c.body, images_of)
            new.defs.append(c)
            self.made.setdefault(id(d), []).append(
                (tuple(self.order.get(s.name, -1) for s in images), c))
            made.append(c)
        return new, made

    def read_images(self, body: A.Block, images_of: dict):
        """Each read of a sampler parameter reads the image it stands for."""
        for n in body.walk():
            if isinstance(n, A.Ident) and n.sym is not None and id(n.sym) in images_of:
                image = images_of[id(n.sym)]
                n.name, n.sym = image.name, image

    def name(self, stem: str, images: tuple) -> str:
        """fn_image (fn_image_other for two), kept clear of every name the plate has."""
        base = "_".join([stem, *(s.name for s in images)])
        name, i = base, 1
        while name in self.namer.taken:
            name, i = f"{base}_{i}", i + 1
        self.namer.taken.add(name)
        return name


def run(decls: list) -> list:
    """decls with every function that takes a sampler2D specialised per image (decls
    is changed: pass a copy)."""
    return Samplers(decls).run() if needed(decls) else decls
