"""What a back end is: its Backend record, and the Tools a validation may be given."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional


@dataclass(frozen=True)
class Tools:
    """The compilers and runners a validation may use, injected by the harness; one
    that is None is skipped, and the back end checks only what it can by itself.
    compile_kernel(text, kernel_name, file): the strict C++ emulation of Blink
    run_setup(text, file): a TouchDesigner setup script against the fake td module
    run_nuke(text, file): a Nuke setup script against the fake nuke module
    paste_nk(text, file): a .nk pasted into the fake nuke module, its onCreate run
    wgsl(text, file): naga's front end and validator (through wgpu-native)"""
    compile_kernel: Optional[Callable[[str, str, str], Any]] = None
    run_setup: Optional[Callable[[str, str], Any]] = None
    run_nuke: Optional[Callable[[str, str], Any]] = None
    paste_nk: Optional[Callable[[str, str], Any]] = None
    wgsl: Optional[Callable[[str, str], Any]] = None


@dataclass(frozen=True)
class Interface:
    """What a host binds a port by, so nothing downstream lowers a plate again to learn
    it: the live params (TD uniforms, Blink knobs, WGSL Params members) as (name, GLSL
    type) in the port's order; whether u_t is one too; the image inputs it reads as
    (index, name), in the host's input order; the name the host calls it by."""
    params: tuple = ()
    timed: bool = False
    inputs: tuple = ()
    entry: str = "main"

    @property
    def names(self) -> tuple:
        """Every value a host sets: u_t first where the port reads it, then the params."""
        return (("u_t",) if self.timed else ()) + tuple(n for n, _ in self.params)


@dataclass(frozen=True)
class Port:
    """A port's text and its interface, emitted together (transpile/backends/memo.py
    keeps one per plate and options)."""
    text: str
    interface: Interface


@dataclass(frozen=True)
class Backend:
    name: str                 # what --target takes
    title: str
    ext: str                  # the port's file name: <plate><ext>, in ports/
    default_mode: str         # how a param travels unless told: "const" (edit it) or "live"
    table: Any                # the target's facts, each with its source
    emit: Callable            # (plate, options) -> text (port(...).text)
    validate: Callable        # (text, file, plate, tools) -> None, or a FormaError
    renders: bool = True      # False: a companion file, checked as text only
    entry: Callable = lambda plate: "main"  # the name a host calls the port by
    port: Optional[Callable] = None  # (plate, options) -> Port: the text and its Interface
    # the back end whose port this file is made from (the TD setup script from the TD
    # shader; the .nk and the Nuke script from the kernel): it is refused with it
    # (refusal.py); None for a port of its own
    follows: Optional[str] = None

    def path(self, plate, ports: Path) -> Path:
        return Path(ports) / f"{plate.name}{self.ext}"
