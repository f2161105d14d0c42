"""What the GitHub Actions runner reads as a workflow command in a step's output, and text made so
that it reads none: every line shadergrade prints on Actions, its own annotations apart."""

from __future__ import annotations

import io
from typing import TextIO


def inert(text: str) -> str:
    """Text printed on GitHub Actions that the runner cannot take for a workflow command.

    The runner reads every line of a step's output (split at LF, CR or CRLF) as a command when,
    after its leading whitespace, it starts with `::`, or when it holds `##[` anywhere
    (actions/runner, src/Runner.Common/ActionCommand.cs, TryParseV2 and TryParse). Our own
    annotations are printed apart; everything else goes through here.
    """
    lines = []
    for line in text.replace("\r\n", "\n").replace("\r", "\n").split("\n"):
        line = line.replace("##[", "## [")
        stripped = line.lstrip()
        if stripped.startswith("::"):
            line = line[: len(line) - len(stripped)] + ": :" + stripped[2:]
        lines.append(line)
    return "\n".join(lines)


class InertStream(io.TextIOBase):
    """A text stream that passes every line through `inert` on its way to the runner's log: for
    the commands whose output holds students' names but no annotation of ours (`batch`, `report`,
    `merge`), so that a folder named `::add-mask::x` or `##[error]x` is a name, not a command. A
    line is written when it is complete (the runner reads whole lines); `flush` writes the rest."""

    def __init__(self, inner: TextIO) -> None:
        super().__init__()
        self._inner = inner
        self._partial = ""

    def write(self, text: str) -> int:
        lines = (self._partial + text).replace("\r\n", "\n").replace("\r", "\n").split("\n")
        self._partial = lines.pop()
        if lines:
            self._inner.write("".join(inert(line) + "\n" for line in lines))
        return len(text)

    def flush(self) -> None:
        if self._partial:
            self._inner.write(inert(self._partial))
            self._partial = ""
        self._inner.flush()

    def writable(self) -> bool:
        return True

    def isatty(self) -> bool:
        return self._inner.isatty()

    def fileno(self) -> int:
        return self._inner.fileno()

    @property
    def encoding(self) -> str:  # type: ignore[override]
        return getattr(self._inner, "encoding", "utf-8")
