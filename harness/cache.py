"""Renders cached by the content hash of everything they depend on.

A render's key is what was actually drawn: the exact shader text (or the kernel
binary, itself keyed by its text), the uniforms or knobs, the size, the device, and
the harness's own version (the hash of its source files). So a change to a plate or
to the transpiler reaches the key through the text it changes, and a change to the
harness changes every key. `COUNT` says how much real work a run did; timed renders
(repeat > 1, for benchmarks) are never cached.
"""
from __future__ import annotations

import hashlib
import json
import os
import threading
import time
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path

from transpile.files import cache_dir, cache_folder, cache_hit, write_atomic

HERE = Path(__file__).resolve().parent
COUNT = {"renders": 0, "compiles": 0}


@lru_cache(maxsize=1)
def harness_version() -> str:
    h = hashlib.sha256()
    for f in sorted([*HERE.glob("*.py"), *HERE.glob("*.js"), *(HERE / "blink").glob("*.h")]):
        h.update(f.name.encode() + b"\0" + f.read_bytes())
    return h.hexdigest()


def key(*parts) -> str:
    blob = json.dumps([harness_version(), *parts], sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()


def image(parts: list, compute) -> np.ndarray:
    """The cached image for `parts`, or compute(), store and count it."""
    import numpy as np  # here: the setup scripts' children import this module, not numpy
    if os.environ.get("FORMA_NO_CACHE"):
        COUNT["renders"] += 1
        return compute()
    path = cache_dir() / "renders" / f"{key(*parts)[:32]}.npy"
    img = _load(path)
    if img is not None:
        return img
    with making(path.stem):
        img = _load(path)  # another worker drew it while this one waited
        if img is not None:
            return img
        img = compute()
        COUNT["renders"] += 1
        # not synced to the disk, as a cold check writes hundreds: a power cut may leave
        # one empty, which _load reads as absent
        write_atomic(cache_folder("renders", img.nbytes) / path.name,
                     lambda tmp: np.save(tmp, img), durable=False)  # tmp ends in .npy
    return img


def _load(path: Path):
    """A cached render, or None where there is none or it cannot be read whole."""
    import numpy as np
    if not cache_hit(path):
        return None
    try:
        return np.load(path)
    except (OSError, ValueError, EOFError):
        return None


LOCKS = 64         # stripes: two entries rarely share one, and the files are never removed
LOCK_PATIENCE = 300  # seconds to wait for another process's entry before making it too


@contextmanager
def making(name: str):
    """Held while this process makes the cache entry `name` (a hex key): a check's
    workers run a plate's targets side by side, each needing the same canonical renders,
    maps and kernel binaries; the second waits for the first's instead of making it
    again. An entry may be made inside another's (a render whose SIMT build diverged
    links the scalar build; a chain's run compiles its kernels on threads): a stripe this
    process holds already is not waited for again, by any of its threads (two entries of
    one process in one stripe are two entries; flock would make the second wait for the
    first, which waits for it). Past LOCK_PATIENCE, or without fcntl (Windows), it makes
    the entry anyway: the worst is an entry made twice, never a hang."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not on the platforms CI runs
        yield
        return
    stripe = int(name[:8], 16) % LOCKS
    with _HELD_LOCK:
        if stripe in _HELD:
            _HELD[stripe][1] += 1
            nested = True
        else:
            nested = False
    if nested:
        try:
            yield
        finally:
            _leave(stripe, fcntl)
        return
    try:  # a cache this process cannot write has no locks: the writer says why, after
        folder = cache_dir() / "locks"
        folder.mkdir(parents=True, exist_ok=True)
        # flock needs no write access: another user's lock file serves as well
        fd = os.open(folder / f"{stripe:02d}", os.O_RDONLY | os.O_CREAT, 0o666)
    except OSError:
        yield
        return
    held = _lock(fd, fcntl)
    with _HELD_LOCK:
        _HELD[stripe] = [fd, 1, held]
    try:
        yield
    finally:
        _leave(stripe, fcntl)


_HELD: dict = {}   # stripe -> [its fd, how many of this process's entries are in it, locked]
_HELD_LOCK = threading.Lock()


def _leave(stripe: int, fcntl) -> None:
    """One entry of the stripe made: the last of this process's lets it go."""
    with _HELD_LOCK:
        entry = _HELD[stripe]
        entry[1] -= 1
        if entry[1]:
            return
        del _HELD[stripe]
    fd, _, held = entry
    try:
        if held:
            fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)


def _lock(fd: int, fcntl) -> bool:
    deadline = time.monotonic() + LOCK_PATIENCE
    while True:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return True
        except BlockingIOError:
            if time.monotonic() > deadline:
                return False
            time.sleep(0.01)
