"""The Blink render path: compile a kernel's own text, exactly as a user pastes it, as
C++ against the strict emulation in harness/blink/, and run it pixelwise on all cores.

The translation unit is blink.h, then `#line 1 "<port>"` and the kernel text, then
runner.h; a compile error therefore points at the port's own line. Its object is linked
with runner.cpp's, compiled once a compiler and flags; a multipass chain's binary links
its passes' objects together (compile_chain). Objects and binaries are cached by the
content hash of everything that goes into them.
"""
from __future__ import annotations

import contextlib
import functools
import hashlib
import os
import platform
import shutil
import subprocess
import tempfile
import threading
from pathlib import Path

from transpile.errors import FormaError, Pos

from transpile.files import write_atomic

from . import cache, kernel_check

HERE = Path(__file__).resolve().parent / "blink"
_LOCK = threading.Lock()  # what compile_chain's threads share: the counts, the cache's room
# -fwrapv: Blink's signed arithmetic is assumed to wrap, as a uint32 hash needs.
# -O3 renders the bulb in about 0.75x the CPU of -O2 for about 1.4x the compile, once a
# kernel text; -fno-math-errno lets sqrt be the instruction, not a call that sets errno
# (nothing reads errno). Neither changes a value: no -ffast-math, no FMA contraction
# (no -march); the images were the same bytes as -O2's on every bundled plate and a
# dozen test and imported ones (blink_bench.py measures the speed).
FLAGS = ["-std=c++17", "-O3", "-fno-math-errno", "-fwrapv", "-pthread"]
# What C++ lets pass silently and Blink would not: a double literal mixed into float
# arithmetic, a float truncated into an int (int2(3, 5) * 0.5f). The headers are system
# headers, so these speak of the kernel's own lines only. Not in the double build, where
# every float is promoted on purpose.
STRICT = ["-Werror=double-promotion", "-Werror=float-conversion", "-Werror=narrowing",
          "-Werror=vla"]  # a variable-length array: Blink's arrays are fixed-size (F 16.1)


def compiler() -> list[str]:
    """The machine's C++ compiler; without one, the `ziglang` package from PyPI carries
    clang (`pip install ziglang`, then it is found here)."""
    for name in (os.environ.get("CXX"), "g++", "clang++", "c++"):
        if name and shutil.which(name):
            return [name]
    try:
        import ziglang  # noqa: F401
        return ["python3", "-m", "ziglang", "c++"]
    except ImportError:
        raise FormaError("no C++ compiler: install g++ or clang++, or `pip install ziglang`")


def translation_unit(kernel_text: str, file: str) -> str:
    """The kernel between the emulation and the runner, both included as system headers
    (-isystem), so warnings turned into errors are the kernel's own."""
    return f'#include <blink.h>\n#line 1 "{file}"\n' + kernel_text + "\n#include <runner.h>\n"


def compile_kernel(kernel_text: str, kernel_name: str, file: str, double: bool = False,
                   port: bool = False) -> Path:
    """The binary a render of this kernel text runs (compiled once per text, flags and
    compiler); a port (`port`) is held to the constructs it may use too
    (kernel_check.check). The text is first compiled as the scalar build, which holds it
    to Blink (its errors are the port's, located); the render is the SIMT build's, eight
    pixels a run (harness/simt.py, blink/simt.h), where that carries the kernel, the same
    bytes as the scalar build's (tests/test_simt.py); else, and in double, the scalar's."""
    if double:
        return scalar_binary(kernel_text, kernel_name, file, port, double=True)
    validate(kernel_text, kernel_name, file, port)
    return _either([(kernel_text, kernel_name, file)], "",
                   lambda: scalar_binary(kernel_text, kernel_name, file, port))


def scalar_binary(kernel_text: str, kernel_name: str, file: str, port: bool = False,
                  double: bool = False) -> Path:
    """The scalar build's binary of a kernel text, a pixel a call (what the SIMT build
    falls back to, and what tests/test_simt.py holds it to)."""
    return linked([kernel_object(kernel_text, kernel_name, file, double, port)], _flags(double), "")


def _either(kernels: list, listing: str, scalar) -> Path:
    """The SIMT binary of these kernels (text, name, file), `scalar()` the scalar one it
    falls back to (at once: one kernel it does not carry; or a run that diverged)."""
    binary = simt_binary(kernels, listing)
    if binary is None or diverged(binary):  # a run of it met what lanes cannot do
        return scalar()
    SCALAR[binary] = scalar
    return binary


def simt_binary(kernels: list, listing: str = "") -> Path | None:
    """The SIMT build's binary of these kernels (text, name, file), or None where it
    does not carry one of them."""
    from concurrent.futures import ThreadPoolExecutor
    if len(kernels) == 1:  # a render's kernel: no thread to start
        objs = [simt_object(*kernels[0])]
    else:
        with ThreadPoolExecutor(min(len(kernels), os.cpu_count() or 1)) as pool:  # side by side
            objs = list(pool.map(lambda k: simt_object(*k), kernels))
    return None if None in objs else linked(objs, _flags(False, simt=True), listing)


SCALAR: dict = {}  # a SIMT binary -> the scalar binary's make, for a run that diverges
DIVERGED = "forma-simt: lanes index apart"  # runner.cpp's forma_simt_diverged()
NOT_CARRIED: dict = {}  # a kernel's text hash -> why the SIMT build does not carry it


def _diverged(binary: Path) -> Path:
    return binary.with_name(binary.name + ".diverged")


def diverged(binary: Path) -> bool:
    """Whether a run of this SIMT binary met lanes it could not run side by side."""
    return cache.cache_hit(_diverged(binary))


def not_carried(kernel_text: str) -> str:
    """Why the SIMT build does not carry this kernel text ("" where it does, or was not
    asked in this process)."""
    return NOT_CARRIED.get(_text_key(kernel_text), "")


def _text_key(kernel_text: str) -> str:
    return hashlib.sha256(kernel_text.encode("utf-8", "surrogatepass")).hexdigest()[:16]


def scalar_of(binary: Path, failed: str | None) -> Path | None:
    """The scalar binary to render with instead, where this run of a SIMT binary stopped
    because its lanes diverged (a marker beside it says so to later runs); else None."""
    if not failed or DIVERGED not in failed or binary not in SCALAR:
        return None
    write_atomic(_diverged(binary), lambda tmp: Path(tmp).write_text(failed))
    return SCALAR[binary]()


def validate(kernel_text: str, kernel_name: str, file: str, port: bool = False) -> None:
    """The scalar build's compile of the text, its front end only (-fsyntax-only: every
    error it finds, in a tenth of the time), once per text: what holds a port to Blink."""
    kernel_check.check(kernel_text, file, port)  # what C++ accepts and Blink would not
    cmd = _flags(False) + [f"-DFORMA_KERNEL={kernel_name}"] + STRICT
    key = _key(cmd[0], translation_unit(kernel_text, "port"), *cmd, "runner.h", "table.h")
    mark = cache.cache_dir() / "blink" / f"{key[:24]}.valid"
    if key in _VALID or cache.cache_hit(mark):
        _VALID.add(key)
        return
    with _LOCK:
        cache.COUNT["compiles"] += 1
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "kernel.cpp"
        src.write_text(translation_unit(kernel_text, file), encoding="utf-8")
        proc = subprocess.run(cmd + ["-fsyntax-only", "-x", "c++", str(src)],
                              capture_output=True, text=True)
    if proc.returncode != 0:
        raise compile_error(proc.stderr, file, kernel_text)
    write_atomic(mark, lambda t: Path(t).write_text(""))
    _VALID.add(key)


_VALID: set = set()


def simt_object(kernel_text: str, kernel_name: str, file: str) -> Path | None:
    """The SIMT build's object of a kernel text, or None where it does not carry it: a
    construct harness/simt.py refuses, or a compile that fails (a gap of simt.h's, said
    in NOT_CARRIED, never the port's: the scalar build validated the text)."""
    from . import simt
    which = _text_key(kernel_text)
    try:
        tu = simt.translation_unit(kernel_text)
    except simt.Unsupported as e:
        NOT_CARRIED[which] = str(e)
        return None
    cmd = _flags(False, simt=True) + [f"-DFORMA_KERNEL={kernel_name}"]
    key = _key(cmd[0], tu, *cmd, "simt.h", "simt_runner.h", "table.h")
    obj = cache.cache_dir() / "blink" / f"{key[:24]}.o"
    failed = obj.with_suffix(".not-carried")
    for _ in range(2):
        if cache.cache_hit(obj):
            return obj
        if cache.cache_hit(failed):
            NOT_CARRIED[which] = failed.read_text()[:2000]
            return None
        with cache.making(key):
            if cache.cache_hit(obj) or cache.cache_hit(failed):
                continue
            try:
                return _compile(cmd, tu, obj, file, kernel_text)
            except FormaError as e:
                write_atomic(failed, lambda t: Path(t).write_text(str(e)))
    return None


def compile_chain(kernels: list, double: bool = False) -> Path:
    """One binary of several kernels, (text, kernel name, file) each, in order: a
    multipass chain's passes, run by `runner --chain` (harness/blinkchain.py). Each is
    the object its binary alone is linked from (SIMT where every pass's is, as
    compile_kernel); the list of them is a few lines of C++ naming each kernel's table
    (runner.h)."""
    from concurrent.futures import ThreadPoolExecutor
    order = [name for _, name, _ in kernels]  # the list: a table a pass, in order
    kernels = list({(t, n): (t, n, f) for t, n, f in kernels}.values())
    names = [name for _, name, _ in kernels]  # a pass plate used twice: one object
    for name in names:
        if not name.isidentifier():  # the back end's own name for the kernel
            raise FormaError(f"not a kernel name: {name!r}")
    if len(set(names)) < len(names):  # two kernel classes of one name: C++ links one
        raise RuntimeError(f"two kernels named {sorted(n for n in names if names.count(n) > 1)[0]} "
                           "in one binary")
    tables = ", ".join(f"&forma_table_{name}" for name in order)
    listing = ("#define FORMA_BLINK_API_ONLY\n#include <blink.h>\n#include <table.h>\n" +
               "".join(f"extern const forma_runner::Table forma_table_{name};\n"
                       for _, name, _ in kernels) +
               f"extern const forma_runner::Table* const forma_kernels[] = {{{tables}}};\n"
               f"extern const int forma_kernel_count = {len(order)};\n")

    def scalar():
        with ThreadPoolExecutor(min(len(kernels), os.cpu_count() or 1)) as pool:  # side by side
            objs = list(pool.map(lambda k: kernel_object(k[0], k[1], k[2], double, True), kernels))
        return linked(objs, _flags(double), listing)
    if double:
        return scalar()
    for text, name, file in kernels:
        validate(text, name, file, True)
    return _either(kernels, listing, scalar)


def _flags(double: bool, simt: bool = False) -> list:
    return (compiler() + FLAGS + ["-isystem", str(HERE)] + (["-DFORMA_BLINK_DOUBLE"] if double else [])
            + (_vector_flags() if simt else []))


@functools.lru_cache(maxsize=None)
def _vector_flags() -> list:
    """The SIMT build's eight lanes as one 256-bit register where the CPU has AVX2 (no
    -mfma, so nothing is fused); elsewhere the compiler splits them, the same values."""
    if platform.machine().lower() not in ("x86_64", "amd64"):
        return []
    try:
        flags = next((l for l in Path("/proc/cpuinfo").read_text().splitlines()
                      if l.startswith("flags")), "")
    except OSError:
        return []
    return ["-mavx2"] if "avx2" in flags.split() else []


def kernel_object(kernel_text: str, kernel_name: str, file: str, double: bool = False,
                  port: bool = False) -> Path:
    """The kernel's translation unit compiled (once per text, flags and compiler)."""
    kernel_check.check(kernel_text, file, port)  # what C++ accepts and Blink would not
    tu = translation_unit(kernel_text, file)
    base = _flags(double)
    cmd = base + [f"-DFORMA_KERNEL={kernel_name}"] + ([] if double else STRICT)
    # the file name only labels diagnostics, and a failed compile caches nothing
    key = _key(cmd[0], translation_unit(kernel_text, "port"), *cmd, "runner.h", "table.h")
    obj = cache.cache_dir() / "blink" / f"{key[:24]}.o"
    if cache.cache_hit(obj):
        return obj
    with cache.making(key):  # the kernel, .nk and Nuke script units compile one text
        if cache.cache_hit(obj):
            return obj
        return _compile(cmd, tu, obj, file, kernel_text)


def linked(objs: list, base: list, listing: str) -> Path:
    """The binary of these kernel objects, runner.cpp's and `listing` (C++, or ""),
    linked once."""
    runner = runner_object(base)
    key = _key(base[0], *base, *[o.name for o in objs], runner.name, listing, "table.h")
    binary = cache.cache_dir() / "blink" / key[:24]
    if cache.cache_hit(binary):
        return binary
    with cache.making(key):
        if cache.cache_hit(binary):
            return binary
        with tempfile.TemporaryDirectory() as tmp:
            extra = []
            if listing:
                (Path(tmp) / "kernels.cpp").write_text(listing, encoding="utf-8")
                extra = ["-x", "c++", str(Path(tmp) / "kernels.cpp"), "-x", "none"]
            out = Path(tmp) / "kernel"
            proc = subprocess.run(base + extra + [str(o) for o in objs] + [str(runner), "-o", str(out)],
                                  capture_output=True, text=True)
            if proc.returncode != 0:  # ours, not a port's: its object compiled
                raise RuntimeError(f"a Blink binary does not link: {proc.stderr[:2000]}")
            _store(out, binary)
    return binary


# runner.cpp is the loop over the pixels, the knobs and the files: -O1 compiles it in
# 0.65x the time of -O3 (0.9 s against 1.4, once a set of flags), the bulb's frame the
# same (blink_bench.py: 69.9 and 70.3 ms against 71.0); no level changes a value
RUNNER_LEVEL = "-O1"


def runner_object(base: list) -> Path:
    """runner.cpp compiled once a compiler and flags: the part of every kernel's binary
    that is not the kernel (its standard headers were most of a small kernel's compile)."""
    base = [RUNNER_LEVEL if f.startswith("-O") else f for f in base]
    key = _key(base[0], *base, "runner.cpp", "table.h")
    obj = cache.cache_dir() / "blink" / f"runner-{key[:24]}.o"
    if cache.cache_hit(obj):
        return obj
    with cache.making(key):
        if not cache.cache_hit(obj):
            with tempfile.TemporaryDirectory() as tmp:
                out = Path(tmp) / "runner.o"
                proc = subprocess.run(base + ["-c", str(HERE / "runner.cpp"), "-o", str(out)],
                                      capture_output=True, text=True)
                if proc.returncode != 0:  # ours, not the port's
                    raise RuntimeError(f"runner.cpp does not compile: {proc.stderr[:2000]}")
                _store(out, obj)
    return obj


def _key(exe: str, *parts: str) -> str:
    """A hash of these strings (the name of an emulation file: its text), every header
    of the emulation (one includes another) and the compiler's version: what a binary is
    made of."""
    files = _files()
    headers = [files[n] for n in sorted(files) if n.endswith(".h")]
    texts = [files.get(p, p) for p in parts] + headers + [_compiler_version(exe)]
    return hashlib.sha256("\0".join(texts).encode()).hexdigest()


def _files() -> dict:
    """The emulation's files by name, as they are now: harness/blink/*.h and runner.cpp,
    read again only when one's size or time changes (a render asks four times: a stat
    of each is a tenth of reading them)."""
    paths = [f for f in sorted(HERE.iterdir()) if f.suffix in (".h", ".cpp")]
    state = tuple((f.name, st.st_mtime_ns, st.st_size) for f in paths for st in [f.stat()])
    with _LOCK:
        if state not in _FILES:
            _FILES.clear()
            _FILES[state] = {f.name: f.read_text() for f in paths}
        return _FILES[state]


_FILES: dict = {}  # (name, mtime, size) of each emulation file -> {name: its text}


def _compile(cmd: list, tu: str, obj: Path, file: str, kernel_text: str) -> Path:
    with _LOCK:
        cache.COUNT["compiles"] += 1
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "kernel.cpp"
        src.write_text(tu, encoding="utf-8")
        out = Path(tmp) / "kernel.o"
        proc = subprocess.run(cmd + ["-c", "-x", "c++", str(src), "-o", str(out)],
                              capture_output=True, text=True)
        if proc.returncode != 0:
            raise compile_error(proc.stderr, file, kernel_text)
        _store(out, obj)
    return obj


def _store(built: Path, entry: Path) -> None:
    # a cache entry is whole or absent, and the cache may be on another file system
    with _LOCK:  # compile_chain's threads: the cache's room is counted a process
        cache.cache_folder("blink", built.stat().st_size)
    write_atomic(entry, lambda tmp: shutil.copyfile(built, tmp), mode=0o777)


@functools.lru_cache(maxsize=None)
def _compiler_version(exe: str) -> str:
    try:
        return subprocess.run([exe, "--version"], capture_output=True, text=True).stdout
    except OSError:
        return exe


def compile_error(stderr: str, file: str, text: str) -> FormaError:
    """The first error the compiler reports in the port itself, located."""
    for line in stderr.splitlines():
        if line.startswith(file + ":") and ": error:" in line:
            loc, msg = line[len(file) + 1:].split(": error:", 1)
            parts = loc.split(":")
            pos = Pos(int(parts[0]), int(parts[1]) if len(parts) > 1 else 0)
            return FormaError(f"does not compile as Blink: {msg.strip()}", file, pos, text)
    first = next((l for l in stderr.splitlines() if "error" in l), stderr.strip()[:300])
    return FormaError(f"does not compile as Blink: {first}", file, Pos(1, 0), text)


def run_kernel(binary: Path, size: tuple[int, int], knobs: dict, inputs: list | None = None
               ) -> np.ndarray:
    """Render (or recall the same render); top row first (Nuke's rows run bottom-up).
    `inputs`: the images on the node's inputs, in order, top row first."""
    from .inputs import digest
    inputs = inputs or []
    parts = ["blink", binary.name, list(size), sorted((k, float(v)) for k, v in knobs.items()),
             digest(inputs)]
    return cache.image(parts, lambda: _run(binary, size, knobs, inputs))


def render(binary: Path, size: tuple[int, int], knobs: dict, inputs: list = ()) -> np.ndarray:
    """One render, not cached (run_kernel's, recalled): top row first."""
    return _run(binary, size, knobs, inputs)


def _run(binary: Path, size: tuple[int, int], knobs: dict, inputs: list = ()) -> np.ndarray:
    import numpy as np  # here: the setup scripts' children compile kernels, render none
    w, h = size
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out.raw"
        args = [str(w), str(h), str(out)] + [f"{k}={float(v)!r}" for k, v in knobs.items()]
        for i, img in enumerate(inputs):  # Nuke's rows run bottom-up
            raw = Path(tmp) / f"input{i}.raw"
            np.ascontiguousarray(img[::-1], dtype="<f4").tofile(raw)
            args.append(f"--input={raw}:{img.shape[1]}:{img.shape[0]}")
        server = _SERVERS.get(binary) if _SERVERS is not None else None
        if _SERVERS is not None and (server is None or server.ended):
            if server is not None:
                server.close()  # a crashed one is not asked again
            server = _SERVERS[binary] = Server(binary)
        failed = server.render(args) if server else _process(binary, args)
        scalar = scalar_of(binary, failed)
        if scalar is not None:  # the SIMT build's lanes diverged: the scalar build's render
            return _run(scalar, size, knobs, inputs)
        if failed:
            raise FormaError(f"the Blink kernel failed to run: {failed}")
        img = np.fromfile(out, dtype="f4").reshape(h, w, 4)
    return img[::-1].copy()


def _process(binary: Path, args: list) -> str | None:
    """One render, a process of its own: None, or what it said on failing."""
    proc = subprocess.run([str(binary)] + args, capture_output=True, text=True)
    return None if proc.returncode == 0 else proc.stderr.strip() or f"exit {proc.returncode}"


_SERVERS: dict | None = None  # binary -> Server, while serving()


@contextlib.contextmanager
def serving():
    """Every render of a kernel in this block made by one process of that binary
    (`runner --serve`, harness/blink/runner.cpp), the same render a process of its own
    makes, less the process's start: a multipass chain renders a pass a frame, and its
    start was most of that. Each process ends with the block."""
    global _SERVERS
    if _SERVERS is not None:  # already inside one
        yield
        return
    _SERVERS = {}
    try:
        yield
    finally:
        servers, _SERVERS = _SERVERS, None
        for server in servers.values():
            server.close()


class Server:
    """One runner process answering lines (`runner --serve`; `runner --chain W H`,
    harness/blinkchain.py): a request's fields a line in, tab-separated, its exit status
    a line out; what it says on failing goes to a file, read back on a failure."""

    def __init__(self, binary: Path, mode: tuple = ("--serve",)):
        self.ended = False  # it exited (a crash): the next render starts another
        self.log = tempfile.TemporaryFile()
        self.proc = subprocess.Popen([str(binary), *mode], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=self.log)

    def render(self, args: list) -> str | None:
        """None, or what the process said on failing the request."""
        if any("\t" in a or "\n" in a for a in args):  # tabs part the arguments
            raise FormaError(f"a Blink runner's request holds a tab or a line break: {args}")
        start = self.log.tell()
        try:
            self.proc.stdin.write(b"\t".join(map(os.fsencode, args)) + b"\n")
            self.proc.stdin.flush()
            reply = self.proc.stdout.readline()
        except BrokenPipeError:
            reply = b""
        if reply.strip() == b"0":
            return None
        self.log.seek(start)
        said = self.log.read().decode(errors="replace").strip()
        if not reply:  # it ended: a crash, as a process of its own would
            self.ended = True
            return said or f"exit {self.proc.wait()}"
        return said or f"exit {reply.decode().strip()}"

    def close(self) -> None:
        try:
            self.proc.stdin.close()
        except OSError:  # BrokenPipeError: it had ended
            pass
        self.proc.wait()
        self.proc.stdout.close()
        self.log.close()


def run_kernel_timed(binary: Path, size: tuple[int, int], knobs: dict, repeat: int = 1,
                     inputs: list | None = None):
    """Render `repeat` times: the last image and each run's seconds (the process
    included: Nuke's own overhead is not emulated, so these are upper bounds)."""
    import time
    if repeat == 1:
        return run_kernel(binary, size, knobs, inputs), []
    times, img = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        img = _run(binary, size, knobs, inputs or [])
        times.append(time.perf_counter() - t0)
    return img, times
