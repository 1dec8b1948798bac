"""One error type for every stage, so the CLI can print file:line:col and a caret."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Pos:
    line: int
    col: int  # 1-based; 0 when unknown


def did_you_mean(name: str, known) -> str:
    """ (did you mean 'x'?) for a name close to one of `known`, else nothing."""
    import difflib
    close = difflib.get_close_matches(name, sorted(known), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


class FormaError(Exception):
    """A user-facing error: one line, with the place it points at."""

    def __init__(self, message: str, file: str | None = None, pos: Pos | None = None,
                 source: str | None = None, shown: tuple | None = None):
        super().__init__(message)
        self.message = message
        self.file = file
        self.pos = pos
        self.source = source
        # (text, Pos): the line shown under the headline, where the file's own line is no
        # fit to show (code held in a JSON string is one line of the file for all of it)
        self.shown = shown

    def located(self, file: str, source: str | None = None) -> "FormaError":
        """Fill in the file (and source, for the caret) where a stage did not know it."""
        if self.file is None:
            self.file = file
        if self.source is None:
            self.source = source
        return self

    def headline(self) -> str:
        # no file: a located error is in some text; an unlocated one is in the command line
        where = self.file or ("<input>" if self.pos is not None else "forma")
        if self.pos is not None:
            where += f":{self.pos.line}"
            if self.pos.col:
                where += f":{self.pos.col}"
        return f"{where}: error: {self.message}"

    def render(self) -> str:
        """The headline, then the source line and a caret where the column is known."""
        out = [self.headline()]
        source, pos = self.shown or (self.source, self.pos)
        if source is not None and pos is not None and pos.line > 0:
            lines = source.splitlines()
            if pos.line <= len(lines):
                text = lines[pos.line - 1]
                out.append("    " + text)
                if pos.col:
                    pad = "".join(c if c == "\t" else " " for c in text[: pos.col - 1])
                    out.append("    " + pad + "^")
        return "\n".join(out)

    def __str__(self) -> str:
        return self.headline()


class InternalError(FormaError):
    """A bug in forma found at a place in the input (a lowered tree that breaks its
    target's rules, an import that does not load back): located like any error, but
    the CLI's exit 3, not 2 — the input is not what is wrong."""
