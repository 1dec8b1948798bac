"""`forma check --report DIR`: the check as a page a person looks at.

Per plate, per target, per tuple: the canonical, port and diff images and the
sensitivity map (magenta: pixels float32 cannot hold still, harness/sensitivity.py)
side by side (thumbnails, each a link to the full-size PNG), the metrics and the verdict,
failures first; a scale saying what a diff pixel's brightness means in levels; the bench
plot of a plate where `forma bench` left one. Plain HTML and CSS, no script and nothing
fetched, so it opens from the folder anywhere. Every string in it goes through
transpile.encode.html_text.
"""
from __future__ import annotations

import shutil
from pathlib import Path

from transpile.encode import html_text as h

from .images import DIFF_GAIN
from .rows import PASSING, Row

STYLE = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 24px; color: #1c1c1c; background: #fafafa; }
h1 { font-size: 20px; margin: 0 0 4px; } h2 { font-size: 16px; margin: 28px 0 8px; }
.meta { color: #555; margin: 0; }
table { border-collapse: collapse; width: 100%; background: #fff; }
th, td { border-bottom: 1px solid #e3e3e3; padding: 6px 8px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; position: sticky; top: 0; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.FAIL { color: #fff; background: #b3261e; font-weight: 600; }
.ok { color: #1b5e20; }
.refused { color: #5d4037; }
td.images { white-space: nowrap; }
figure { display: inline-block; margin: 0 6px 0 0; }
figure img { width: 120px; height: auto; border: 1px solid #ccc; }
.scale { margin: 12px 0; font-size: 12px; color: #444; }
.bar { position: relative; width: 320px; height: 14px; border: 1px solid #999; margin: 4px 0 16px;
       background: linear-gradient(to right, #000, #fff); }
.tick { position: absolute; top: 16px; transform: translateX(-50%); font-size: 11px; white-space: nowrap; }
figcaption { font-size: 11px; color: #666; text-align: center; }
.note { min-width: 18em; max-width: 36em; white-space: pre-wrap; overflow-wrap: anywhere; font-size: 12px; }
.values { font-size: 12px; color: #444; margin-bottom: 4px; }
.plot img { max-width: 720px; border: 1px solid #ccc; }
"""
METRICS = (("mean", "mean"), ("ch1", "ch&gt;1 %"), ("px16", "px&gt;16 %"), ("max", "max"),
           ("nonfinite", "nan"), ("unstable", "unstable %"))


def ordered(rows: list[Row]) -> list[Row]:
    """Failures first; otherwise the order the check ran them in."""
    return sorted(rows, key=lambda r: r.verdict in PASSING)


def write_index(folder: Path, rows: list[Row], lines: list[str], bench: Path | None) -> Path:
    """DIR/index.html for the rows whose images the check left in `folder`; a plate's
    bench plot (bench/PLATE.png) is copied in beside them."""
    bad = sum(r.verdict not in PASSING for r in rows)
    out = ["<!doctype html>", '<html lang="en"><head><meta charset="utf-8">',
           "<title>forma check</title>", f"<style>{STYLE}</style></head><body>",
           "<h1>forma check</h1>"]
    out += [f'<p class="meta">{h(line)}</p>' for line in lines]
    out.append(f'<p class="meta"><b>{len(rows) - bad} passed, {bad} failed</b></p>')
    out.append(scale())
    out.append(_table(ordered(rows)))
    out += _plots(folder, rows, bench)
    out.append("</body></html>")
    index = folder / "index.html"
    index.write_text("\n".join(out) + "\n", encoding="utf-8", newline="\n")
    return index


def scale() -> str:
    """The diff images' key: a channel's brightness is its difference times DIFF_GAIN
    levels, full at DIFF_GAIN levels and beyond (harness/images.py diff_image)."""
    ticks = "".join(f'<span class="tick" style="left: {100 * v / DIFF_GAIN:g}%">'
                    f'{v if v < DIFF_GAIN else f"&ge; {v}"}</span>'
                    for v in range(0, DIFF_GAIN + 1, 4))
    return (f'<div class="scale" id="diff-scale"><b>diff</b>: each channel&#39;s difference '
            f'between canonical and port, in levels of 255: black is none, one level is '
            f'1/{DIFF_GAIN} of full brightness, {DIFF_GAIN} levels or more full; a colour names '
            f'the channels that differ (red: R only, white: all three). <b>map</b>: magenta '
            f'pixels are those float32 cannot hold still, left out of the metrics.'
            f'<div class="bar" title="levels of 255">{ticks}</div>levels of 255</div>')


def _table(rows: list[Row]) -> str:
    head = "".join(f"<th>{x}</th>" for x in ("plate", "target", "tuple", "verdict")) + \
        "".join(f'<th class="num">{label}</th>' for _, label in METRICS) + \
        "<th>images: canonical, port, diff, sensitivity map</th><th>values and note</th>"
    body = [f"<tr>{head}</tr>"]
    for r in rows:
        nums = "".join(f'<td class="num">{_num(r.metrics.get(k))}</td>' for k, _ in METRICS)
        values = ", ".join(f"{k} = {v:g}" for k, v in r.values.items())
        body.append(f"<tr><td>{h(r.plate)}</td><td>{h(r.target)}</td><td>{h(r.tuple)}</td>"
                    f'<td class="{h(r.verdict)}">{h(r.verdict)}</td>{nums}'
                    f'<td class="images">{_figures(r)}</td><td class="note">'
                    f'<div class="values">{h(values)}</div>{h(r.note)}</td></tr>')
    return "<table>\n" + "\n".join(body) + "\n</table>"


def _num(v) -> str:
    if v is None:
        return ""
    return f"{v:d}" if isinstance(v, int) else f"{v:.4f}"


def _figures(r: Row) -> str:
    out = []
    for what in ("canonical", "port", "diff", "map"):
        if what in r.images:
            full, thumb = h(r.images[what]), h(r.thumbs.get(what, r.images[what]))
            # the page's row compares the page, not a port, with the canonical render
            label = "page" if what == "port" and r.target.startswith("page/") else what
            out.append(f'<figure><a href="{full}"><img src="{thumb}" alt="{h(label)}"></a>'
                       f"<figcaption>{h(label)}</figcaption></figure>")
    return "".join(out)


def _plots(folder: Path, rows: list[Row], bench: Path | None) -> list[str]:
    out = []
    for plate in dict.fromkeys(r.plate for r in rows):
        src = bench / f"{plate}.png" if bench is not None else None
        if src is None or not src.is_file():
            continue
        (folder / "bench").mkdir(exist_ok=True)
        shutil.copyfile(src, folder / "bench" / f"{plate}.png")
        rel = h(f"bench/{plate}.png")
        out += [f"<h2>{h(plate)}: error against time (forma bench)</h2>",
                f'<p class="plot"><a href="{rel}"><img src="{rel}" alt="bench plot of '
                f'{h(plate)}"></a></p>']
    return out
