"""Writing outputs: a file is whole or absent, and a set of files lands together.

Every file goes first to a temporary beside its destination (`.tmp-forma-*`, so the
rename stays on one file system), is flushed to disk, then renamed over the old one.
A set of files (the ports of a run) is all written to temporaries before the first is
renamed, so a failed write or an interrupt leaves every destination as it was; the
temporaries are removed on the way out, and the ones a killed run could not remove
are swept up by the next run into that folder. Errors become one FormaError line.
"""
from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Callable

from .errors import FormaError
from .project import active

PREFIX = ".tmp-forma-"


def _fail(path: Path, e: OSError) -> FormaError:
    for above in path.parents:  # the likeliest cause first: a file where a folder must be
        if above.exists():
            if not above.is_dir():
                return FormaError(f"cannot write: {above} is a file, not a folder", file=str(path))
            break
    return FormaError(f"cannot write: {e.strerror or e}", file=str(path))


def _folder(path: Path) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise _fail(path, e)
    if path.is_dir():
        raise FormaError("cannot write: a folder stands there", file=str(path))


def _temporary(path: Path, write: Callable[[str], None], mode: int = 0o666,
               durable: bool = True) -> str:
    """Write through `write(tmp)` to a temporary beside `path`; its name. `durable`: on
    the disk before it is renamed into place, so a power cut leaves the old file or the
    new, never an empty one (a cache entry needs no more than whole or absent)."""
    _folder(path)
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=PREFIX, suffix=path.suffix)
        os.close(fd)
    except OSError as e:
        raise _fail(path, e)
    try:
        write(tmp)
        os.chmod(tmp, mode & ~_umask())  # mkstemp makes it 0600; a written file is not private
        if durable:
            with open(tmp, "rb+") as f:
                os.fsync(f.fileno())
    except BaseException as e:
        _remove(tmp)
        if isinstance(e, OSError):
            raise _fail(path, e)
        raise
    return tmp


def _remove(tmp: str) -> None:
    try:
        os.unlink(tmp)
    except OSError:
        pass


def write_atomic(path: Path, write: Callable[[str], None], mode: int = 0o666,
                 durable: bool = True) -> None:
    """One file, whole or not at all; `write(tmp)` writes it to the path it is given
    (`durable`: _temporary's)."""
    path = Path(path)
    tmp = _temporary(path, write, mode, durable)
    try:
        os.replace(tmp, path)
    except BaseException as e:
        _remove(tmp)
        raise _fail(path, e) if isinstance(e, OSError) else e


def write_text(path: Path, text: str) -> None:
    write_atomic(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8", newline="\n"))


def write_set(files: dict[Path, str]) -> list[Path]:
    """Write these texts together: all to temporaries, then each renamed into place.
    Returns the paths that changed. On any failure before the renames, nothing changed."""
    changed = {Path(p): t for p, t in files.items() if not _same(Path(p), t)}
    for folder in {p.parent for p in changed}:
        sweep(folder)
    temps: dict[Path, str] = {}
    try:
        for path, text in changed.items():
            temps[path] = _temporary(path, lambda tmp, text=text: Path(tmp).write_text(
                text, encoding="utf-8", newline="\n"))
        for path, tmp in temps.items():
            os.replace(tmp, path)
    except OSError as e:
        raise _fail(path, e)
    finally:
        for tmp in temps.values():
            if os.path.exists(tmp):
                _remove(tmp)
    return list(changed)


def write_folder(dest: Path, build: Callable[[Path], None]) -> None:
    """A folder of outputs (a report) built whole in a temporary beside `dest`, then
    moved into its place: an interrupted or failed build leaves `dest` as it was. The
    old folder steps aside by a rename before the new one takes its name."""
    import shutil
    dest = Path(dest)
    try:
        dest.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise _fail(dest, e)
    sweep(dest.parent)
    try:
        staging = Path(tempfile.mkdtemp(dir=dest.parent, prefix=PREFIX))
    except OSError as e:
        raise _fail(dest, e)
    old = None
    try:
        build(staging)
        os.chmod(staging, 0o777 & ~_umask())
        if dest.exists():
            if not dest.is_dir():
                raise FormaError("cannot write: a file stands there, not a folder", file=str(dest))
            old = Path(tempfile.mkdtemp(dir=dest.parent, prefix=PREFIX))
            os.replace(dest, old)
        os.replace(staging, dest)
    except OSError as e:
        raise _fail(dest, e)
    finally:
        for left in (staging, old):
            if left is not None and left.exists():
                shutil.rmtree(left, ignore_errors=True)


def _umask() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return umask


def _same(path: Path, text: str) -> bool:
    try:
        return path.is_file() and path.read_text(encoding="utf-8") == text
    except (OSError, UnicodeDecodeError):
        return False


def sweep(folder: Path) -> None:
    """Remove the temporaries a killed run left in `folder`."""
    try:
        stale = [p for p in folder.iterdir() if p.name.startswith(PREFIX)]
    except OSError:
        return
    for p in stale:
        if p.is_dir():
            import shutil
            shutil.rmtree(p, ignore_errors=True)
        else:
            _remove(str(p))


def cache_dir() -> Path:
    """Where validations, compiles and renders are remembered: FORMA_CACHE, else the
    project's forma.toml `cache`."""
    return Path(os.environ.get("FORMA_CACHE") or active().cache)


def cache_folder(sub: str, nbytes: int = 0) -> Path:
    """A folder of the cache to write into, or one line saying it cannot be. Each call
    is one entry about to be written, of `nbytes`; the cache is trimmed first where it
    would not fit under the bound."""
    d = cache_dir() / sub
    try:
        d.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=d).close()
    except OSError as e:
        raise FormaError(f"the cache {cache_dir()} cannot be written ({e.strerror}): set "
                         "FORMA_CACHE to a writable folder, or FORMA_NO_CACHE=1")
    where = (str(cache_dir()), cache_max())
    need = nbytes + ENTRY_SLACK
    room, writes = _ROOM.get(where, (0, 0))
    if room < need or writes >= TRIM_EVERY:
        room, writes = _trim_for_room(need), 0
    _ROOM[where] = (room - need, writes + 1)
    return d


# ---- the cache's bound: least recently used entries go first -----------------------
# Entries are the files of these folders (renders, kernel binaries, validation markers);
# a hit touches its file, so a file's mtime is when it was last used. shadertoy-env (the
# cross-check's own virtual environment) is not an entry: it is never evicted.
CACHE_FOLDERS = ("renders", "blink", "naga", "glslang", "verdicts")
DEFAULT_CACHE_MAX = 1 << 30   # 1 GiB: a full test run writes about twice that unbounded
TRIM_EVERY = 32               # the most writes between two trims (others write too)
ENTRY_SLACK = 512             # bytes an entry may hold past what its writer says (.npy's header)
# per cache and bound: (bytes this process may still write under the bound, writes since
# the last trim); none yet: trim at the first write
_ROOM: dict = {}
_UNITS = {"": 1, "K": 1 << 10, "M": 1 << 20, "G": 1 << 30}


def cache_max() -> int:
    """The bound in bytes: FORMA_CACHE_MAX (a number of bytes, or with K, M or G)."""
    text = os.environ.get("FORMA_CACHE_MAX", "").strip().upper().removesuffix("B")
    if not text:
        return DEFAULT_CACHE_MAX
    unit = text[-1] if text[-1] in _UNITS else ""
    try:
        return int(float(text[:len(text) - len(unit)]) * _UNITS[unit])
    except ValueError:
        raise FormaError(f"FORMA_CACHE_MAX takes a size such as 500M or 2G, not {text!r}")


def cache_hit(path: Path) -> bool:
    """Whether a cache entry exists; a hit marks it as just used."""
    try:
        os.utime(path)
        return True
    except OSError:
        return False


def cache_entries() -> list:
    """(last used, bytes, path) of every entry, oldest first."""
    out = []
    for sub in CACHE_FOLDERS:
        try:
            with os.scandir(cache_dir() / sub) as it:
                for e in it:
                    if e.is_file() and not e.name.startswith(PREFIX):
                        st = e.stat()
                        out.append((st.st_mtime, st.st_size, Path(e.path)))
        except OSError:
            continue
    return sorted(out)


def cache_trim(limit: int | None = None) -> int:
    """Evict the least recently used entries until the cache holds at most 90 % of its
    bound (so a trim is not due again at the next write); the bytes freed."""
    return _trim(cache_max() if limit is None else limit)[0]


def _trim(limit: int, headroom: int = 0) -> tuple[int, int]:
    """(bytes freed, bytes kept): where the cache and `headroom` more would pass `limit`,
    the least recently used entries go until it holds at most 90 % of it, and room for
    `headroom` besides."""
    entries = cache_entries()
    total = sum(size for _, size, _ in entries)
    freed = 0
    if total + headroom > limit:
        for _, size, path in entries:
            if total - freed <= min(limit * 0.9, limit - headroom):
                break
            _remove(str(path))
            freed += size
    return freed, total - freed


HEADROOM = 32  # a trim leaves 1/32 of the bound free for other processes' writes


def _trim_for_room(need: int) -> int:
    """Trim to fit `need` bytes; the bytes left under the bound. Another process writing
    meanwhile can pass what this one trimmed to, by at most what it writes before its own
    next trim, so a trim aims 1/32 of the bound lower: two check workers writing renders
    between their trims reached 1,025 MiB of a 1,024 MiB bound in a test run."""
    target = cache_max() - cache_max() // HEADROOM
    return target - _trim(target, need)[1]
