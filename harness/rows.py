"""A check's rows and how the table prints them: light to import, since a warm check
(every row replayed, harness/verdicts.py) needs nothing more of the harness."""
from __future__ import annotations

from dataclasses import dataclass, field

# the verdicts a check passes with: a port that holds, or a target that refuses the plate
# by name exactly as its committed record says (transpile/backends/refusal.py)
PASSING = ("ok", "refused")


@dataclass
class Row:
    plate: str
    target: str
    tuple: str           # "#3" or "golden", "validate"
    values: dict
    metrics: dict
    verdict: str         # ok / refused / FAIL
    note: str = ""
    images: dict = field(default_factory=dict)  # canonical/port/diff/map PNGs, for --report
    thumbs: dict = field(default_factory=dict)  # the same, small, shared where alike
    cached: bool = False  # replayed from the verdict cache (harness/verdicts.py)
    unit: int | None = None  # its unit's place in the whole run: shards merge by it

    def as_dict(self) -> dict:
        return {"plate": self.plate, "target": self.target, "tuple": self.tuple,
                "values": self.values, "metrics": self.metrics, "verdict": self.verdict,
                "note": self.note, "cached": self.cached, "unit": self.unit}

    @classmethod
    def from_dict(cls, d: dict) -> "Row":
        return cls(d["plate"], d["target"], d["tuple"], d["values"], d["metrics"],
                   d["verdict"], d.get("note", ""), cached=bool(d.get("cached")),
                   unit=d.get("unit"))


@dataclass
class Report:
    rows: list = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return all(r.verdict in PASSING for r in self.rows)


def fmt_row(r: Row) -> str:
    m = r.metrics
    nums = (f"{m['mean']:8.4f} {m['ch1']:7.4f} {m['px16']:7.4f} {m['max']:6.1f} {m['nonfinite']:4d}"
            if m else " " * 37)
    verdict = f"{r.verdict} (cached)" if r.cached else r.verdict
    return f"{r.plate:<14} {r.target:<16} {r.tuple:<9} {nums}  {verdict:<4} {r.note}"


HEAD = f"{'plate':<14} {'target':<16} {'tuple':<9} {'mean':>8} {'ch>1%':>7} {'px>16%':>7} " \
       f"{'max':>6} {'nan':>4}  verdict"
