"""How far a batch has got, on stderr.

On a terminal: a live bar with the count, elapsed time and an ETA (rich). Anywhere else (a CI
log, a file, a pipe) a bar would be thousands of carriage returns, so a plain line is written
after every tenth of the class instead. Student names are untrusted text: never markup.
"""

from __future__ import annotations

import sys
import time
from types import TracebackType
from typing import Any, TextIO


class Progress:
    def __init__(self, total: int, *, stream: TextIO | None = None, enabled: bool = True) -> None:
        self.total = total
        self.stream = stream or sys.stderr
        self.enabled = enabled and total > 0
        self.done = 0
        self._t0 = time.monotonic()
        self._step = max(1, total // 10)
        self._bar: Any = None  # rich.progress.Progress, on a terminal
        self._task: Any = None

    def __enter__(self) -> Progress:
        if self.enabled and self.stream.isatty():
            import rich.progress as rp
            from rich.console import Console

            self._bar = rp.Progress(rp.TextColumn("grading"), rp.BarColumn(), rp.MofNCompleteColumn(),
                                    rp.TimeElapsedColumn(), rp.TextColumn("eta"), rp.TimeRemainingColumn(),
                                    rp.TextColumn("{task.fields[student]}", markup=False),
                                    console=Console(file=self.stream))
            self._bar.start()
            self._task = self._bar.add_task("grading", total=self.total, student="")
        return self

    def advance(self, student: str) -> None:
        self.done += 1
        if not self.enabled:
            return
        if self._bar is not None:
            self._bar.update(self._task, advance=1, student=student[:40])
        elif self.done % self._step == 0 or self.done == self.total:
            elapsed = time.monotonic() - self._t0
            left = elapsed / self.done * (self.total - self.done)
            self.stream.write(f"graded {self.done}/{self.total} ({100 * self.done // self.total} %) "
                              f"in {elapsed:.0f} s, about {left:.0f} s left\n")
            self.stream.flush()

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if self._bar is not None:
            self._bar.stop()
