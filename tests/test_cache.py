"""No work done twice: a warm check renders and compiles nothing; a change re-renders
exactly what it affects. Counted, not timed."""
from __future__ import annotations

from conftest import ROOT

from harness.check import Checker
from harness import cache, sensitivity
from harness.targets import TARGETS
from transpile.backends.common import Options
from transpile.plate import load_plate


def check(plates, ports, tmp_path):
    before = dict(cache.COUNT)
    checker = Checker(tmp_path / "out", ports=ports, quiet=True)
    for p in plates:
        checker.plate(p, list(TARGETS.values()))
    assert checker.report.ok
    out = {k: cache.COUNT[k] - before[k] for k in before}
    # a tuple's sensitivity map, where some port differs: a render per nudge
    out["maps"] = len(checker.maps) * len(sensitivity.NUDGES)
    out["maps of the last"] = sum(k[0] == str(plates[-1].path) for k in checker.maps) * \
        len(sensitivity.NUDGES)
    return out


def write_ports(plate, ports):
    ports.mkdir(exist_ok=True)
    for t in TARGETS.values():
        t.path(plate, ports).write_text(t.emit(plate, Options()), encoding="utf-8")


def test_warm_check_renders_nothing_and_a_change_renders_what_it_affects(tmp_path, monkeypatch):
    monkeypatch.setenv("FORMA_CACHE", str(tmp_path / "cache"))
    ports = tmp_path / "ports"
    src = (ROOT / "tests" / "plates" / "early_returns.glsl").read_text(encoding="utf-8")
    a_path, b_path = tmp_path / "a.glsl", tmp_path / "b.glsl"
    a_path.write_text(src, encoding="utf-8")
    b_path.write_text(src.replace("vec3(m * 0.5, classify(uv.x), 0.2)",
                                  "vec3(m * 0.5, classify(uv.x), 0.3)"), encoding="utf-8")
    a, b = load_plate(a_path), load_plate(b_path)
    write_ports(a, ports)
    write_ports(b, ports)
    n = len(a.tuples())
    cold = check([a, b], ports, tmp_path)
    paths = sum(1 for t in TARGETS.values() if t.render is not None) + 1  # and canonical
    # 2 kernels, each validated (the scalar build's front end) and compiled (the SIMT build)
    assert cold["renders"] == 2 * paths * n + cold["maps"] and cold["compiles"] == 2 * 2
    assert cold["maps"] <= 2 * n * len(sensitivity.NUDGES)
    warm = check([a, b], ports, tmp_path)
    assert (warm["renders"], warm["compiles"]) == (0, 0)
    # change b's plate: b renders again on every path, a renders nothing
    b_path.write_text(b_path.read_text(encoding="utf-8").replace("0.3)", "0.35)"), encoding="utf-8")
    b = load_plate(b_path)
    write_ports(b, ports)
    changed = check([a, b], ports, tmp_path)
    # a's maps are as before, and cached
    assert (changed["renders"], changed["compiles"]) == (paths * n + changed["maps of the last"], 2)
    # a change to the harness invalidates every render
    monkeypatch.setattr(cache, "harness_version", lambda: "another harness")
    again = check([a, b], ports, tmp_path)
    assert again["renders"] == 2 * paths * n + again["maps"]


def test_a_transpiler_change_that_keeps_the_text_renders_nothing(tmp_path, monkeypatch):
    """The key is what was drawn: a port whose text did not change needs no render."""
    monkeypatch.setenv("FORMA_CACHE", str(tmp_path / "cache"))
    ports = tmp_path / "ports"
    plate = load_plate(ROOT / "tests" / "plates" / "swizzles.glsl")
    write_ports(plate, ports)
    check([plate], ports, tmp_path)
    assert check([plate], ports, tmp_path)["renders"] == 0


def test_the_cache_keeps_to_its_bound_least_recently_used_first(tmp_path, monkeypatch):
    """Entries past FORMA_CACHE_MAX go, the least recently used first: a hit keeps its
    entry, and `forma cache` says the size and the bound, and --clear empties it."""
    import numpy as np
    from forma.cli import main
    from transpile import files
    monkeypatch.setenv("FORMA_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("FORMA_CACHE_MAX", "200K")
    img = np.zeros((16, 16, 4), np.float32)            # 4 KiB and a header an entry
    kept = ["first"]
    cache.image(kept, lambda: img)
    for i in range(120):                                # ~500 KiB written in all
        cache.image([i], lambda: img + i)
        assert cache.image(kept, lambda: img - 1)[0, 0, 0] == 0  # a hit, never recomputed
        size = sum(s for _, s, _ in files.cache_entries())
        assert size <= 200 * 1024  # never past it: a trim comes before the room is used up
    assert cache.image([0], lambda: img - 1)[0, 0, 0] == -1      # the oldest went
    assert main(["cache"]) == 0
    assert main(["cache", "--clear"]) == 0 and files.cache_entries() == []


def test_a_cache_bound_that_is_not_a_size_is_one_line(monkeypatch):
    import pytest
    from transpile import files
    from transpile.errors import FormaError
    monkeypatch.setenv("FORMA_CACHE_MAX", "lots")
    with pytest.raises(FormaError, match="FORMA_CACHE_MAX takes a size"):
        files.cache_max()


def test_the_bound_holds_when_entries_grow_past_any_before(tmp_path, monkeypatch):
    """Room is counted in bytes: small markers first, then renders 400 times larger, from
    an empty cache and after; the cache never passes its bound at any write."""
    import numpy as np
    from transpile import files
    monkeypatch.setenv("FORMA_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("FORMA_CACHE_MAX", "200K")
    small, big = np.zeros((2, 2, 4), np.float32), np.zeros((64, 64, 4), np.float32)  # 64 B, 64 KiB
    for i in range(20):
        cache.image(["small", i], lambda: small + i)
        assert sum(s for _, s, _ in files.cache_entries()) <= 200 * 1024
    for i in range(40):
        cache.image(["big", i], lambda: big + i)
        assert sum(s for _, s, _ in files.cache_entries()) <= 200 * 1024


def _make_slowly(args):
    """A worker's render: counted in a file, so the test sees how often it ran."""
    import time

    import numpy as np
    log, parts = args
    def compute():
        with open(log, "a") as f:
            f.write("drawn\n")
        time.sleep(0.5)
        return np.ones((2, 2, 4), np.float32)
    return float(cache.image(parts, compute).sum())


def test_two_workers_wanting_one_image_draw_it_once(tmp_path, monkeypatch):
    """A check's workers run a plate's targets side by side: the second waits for the
    first's canonical render (cache.making) instead of drawing it again."""
    import multiprocessing
    monkeypatch.setenv("FORMA_CACHE", str(tmp_path / "cache"))
    log = tmp_path / "log"
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(2) as pool:
        got = pool.map(_make_slowly, [(str(log), ["one image"])] * 2 + [(str(log), ["another"])])
    assert got == [16.0, 16.0, 16.0]
    assert log.read_text().count("drawn") == 2  # "one image" once, "another" once


def _hold_briefly(args):
    """In a worker process: hold the entry's stripe a while."""
    import time
    name, held = args
    with cache.making(name):
        open(held, "w").close()
        time.sleep(1.0)
    return time.monotonic()


def test_an_entry_made_inside_another_of_its_stripe_waits_for_no_one(tmp_path, monkeypatch):
    """A render whose SIMT build diverged links the scalar build inside the render's own
    entry, and a chain compiles its kernels on threads inside its run's: an entry in a
    stripe this process holds is made at once, by this thread or another of this
    process's (flock alone made it wait LOCK_PATIENCE for itself: a CI run stood 300 s)."""
    import threading
    monkeypatch.setenv("FORMA_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(cache, "LOCK_PATIENCE", 10 ** 6)
    same = [f"{k * cache.LOCKS:08x}" + "0" * 24 for k in range(3)]  # one stripe
    assert len({int(n[:8], 16) % cache.LOCKS for n in same}) == 1
    made = []

    def nested():
        with cache.making(same[0]):
            with cache.making(same[1]):            # this thread
                inner = threading.Thread(target=lambda: made.append(_in(same[2])))
                inner.start()                      # another of this process's
                inner.join()
                made.append("inner")
        made.append("outer")

    def _in(name):
        with cache.making(name):
            return "thread"
    t = threading.Thread(target=nested, daemon=True)
    t.start()
    t.join(timeout=30)
    assert made == ["thread", "inner", "outer"]
    assert not cache._HELD  # every stripe let go


def test_another_process_still_waits_for_a_stripe_this_one_holds(tmp_path, monkeypatch):
    import multiprocessing
    import time
    monkeypatch.setenv("FORMA_CACHE", str(tmp_path / "cache"))
    held = tmp_path / "held"
    name = "0" * 32
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(1) as pool:
        ended = pool.map_async(_hold_briefly, [(name, str(held))])
        while not held.exists():
            time.sleep(0.01)
        with cache.making(name[:7] + "1" + name[8:]):  # another entry, another stripe
            quick = time.monotonic()
        with cache.making(f"{cache.LOCKS:08x}" + name[8:]):  # its stripe: after it
            waited = time.monotonic()
        assert quick < ended.get()[0] <= waited


def test_a_cache_that_cannot_be_written_says_so_through_a_render(tmp_path, monkeypatch):
    """The wait for another worker's entry needs a lock file; where none can be made the
    render goes on without one, and the cache's own error says what to do."""
    import numpy as np
    import pytest
    from transpile.errors import FormaError
    blocker = tmp_path / "a file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("FORMA_CACHE", str(blocker / "cache"))
    with pytest.raises(FormaError) as e:
        cache.image(["an image"], lambda: np.zeros((2, 2, 4), np.float32))
    assert "FORMA_CACHE" in e.value.headline()


def test_a_cached_render_left_empty_or_cut_short_is_drawn_again(tmp_path, monkeypatch):
    """Render entries are not synced to the disk (a cold check writes hundreds), so a
    power cut may leave one empty or short: it is read as absent, drawn again and
    replaced, never loaded as an image."""
    import numpy as np
    monkeypatch.setenv("FORMA_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv("FORMA_NO_CACHE", raising=False)
    img = np.arange(24, dtype=np.float32).reshape(2, 3, 4)
    assert np.array_equal(cache.image(["torn"], lambda: img), img)
    (entry,) = (tmp_path / "cache" / "renders").glob("*.npy")
    whole = entry.read_bytes()
    for torn in (b"", whole[:len(whole) - 8]):
        entry.write_bytes(torn)
        drawn = []
        got = cache.image(["torn"], lambda: drawn.append(1) or img + 1)
        assert drawn == [1] and np.array_equal(got, img + 1)
        assert np.array_equal(np.load(entry), img + 1)  # replaced whole
        entry.write_bytes(whole)
