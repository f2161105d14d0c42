"""`shadergrade watch`: grade again each time a shader file is saved, with everything warm.

One render server, the assignment and the reference frames stay loaded between grades, so a save
costs the student's own compile and renders and the comparison, not the start-up. The folder is
polled (a few small files, every POLL_S): a save is seen within that time, and whatever the
editor does (write in place, write a temporary file and rename it) shows as a new size, mtime or
inode. A change is graded once the files have stood still for SETTLE_S, so a save in two writes
is one grade.

A shader that hangs or crashes the driver is that grade's result; the render server is started
again for the next one, as in a batch. Ctrl-C stops the server before the watcher exits.
`--out DIR` writes the page of `grade --out` with a script that reloads it when a newer grade
is written (it polls DIR/stamp.js, which works from the file system: no server).
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

if TYPE_CHECKING:
    from .grading.worker import Images
    from .results import GradeResult

POLL_S = 0.02
SETTLE_S = 0.03
MAX_FILES = 200  # a folder of shaders, not a home directory: only this many entries are looked at


@dataclass(frozen=True)
class Graded:
    count: int  # the how-many-th grade of this watch
    points: float
    max_points: float
    elapsed_s: float  # from the save seen to the result shown


def snapshot(folder: Path, ignore: Path | None = None) -> tuple[tuple[str, int, int, int], ...]:
    """What a save changes: each regular file's name, size, mtime and inode (sub-folders one level
    down too: an upload of the folder itself). `ignore`: a folder left out, the page's own (`--out`
    inside the watched folder: its writes are no save)."""
    seen: list[tuple[str, int, int, int]] = []
    _scan(folder, "", 0, ignore.resolve() if ignore is not None else None, seen)
    return tuple(sorted(seen))


def _scan(d: Path, prefix: str, depth: int, skip: Path | None, seen: list[tuple[str, int, int, int]]) -> None:
    """`snapshot`'s walk, a module function: a nested one that calls itself is a reference cycle,
    garbage for the cyclic collector on every poll."""
    try:
        with os.scandir(d) as it:
            for i, entry in enumerate(it):
                if i >= MAX_FILES:
                    break
                if entry.name.startswith("."):
                    continue
                try:
                    st = entry.stat(follow_symlinks=False)
                except OSError:
                    continue
                if entry.is_file(follow_symlinks=False):
                    seen.append((prefix + entry.name, st.st_size, st.st_mtime_ns, st.st_ino))
                elif entry.is_dir(follow_symlinks=False) and depth == 0 and Path(entry.path).resolve() != skip:
                    _scan(Path(entry.path), f"{prefix}{entry.name}/", depth + 1, skip, seen)
    except OSError:
        pass


def changes(folder: Path, *, poll_s: float = POLL_S, settle_s: float = SETTLE_S, ignore: Path | None = None,
            stop: Callable[[], bool] = lambda: False) -> Iterator[float]:
    """Yields (the time the change was seen) at the start and after each save that has settled."""
    last = snapshot(folder, ignore)
    yield time.perf_counter()
    while not stop():
        time.sleep(poll_s)
        now = snapshot(folder, ignore)
        if now == last:
            continue
        seen = time.perf_counter()
        while True:  # until the files stand still
            time.sleep(settle_s)
            again = snapshot(folder, ignore)
            if again == now:
                break
            now = again
        last = now
        yield seen


def stamp_script(count: int) -> str:
    return f"window.shadergradeStamp = {count};\n"


def run(folder: Path, assignment: str, *, out: Path | None = None, software: bool = False, verbose: bool = False,
        stream: TextIO | None = None, rounds: int | None = None) -> int:
    """Watch `folder` until Ctrl-C (or `rounds` grades, for tests and the benchmark)."""
    from .assignment import load_assignment
    from .errors import HarnessError, SubmissionError
    from .grading.worker import Worker
    from .report import points, terminal
    from .submission import load_submission

    stream = stream or sys.stdout
    tty = stream.isatty()
    spec = load_assignment(assignment)
    worker = Worker(software=software).start()
    done = [0]  # grades so far (a list: the stop test reads it while the loop counts)
    try:
        for seen in changes(folder, ignore=out, stop=lambda: rounds is not None and done[0] >= rounds):
            done[0] += 1
            count = done[0]
            try:
                sub = load_submission(folder, spec.spec.files)
            except SubmissionError as exc:  # the folder went away, or is a file now: say so, keep watching
                stream.write(f"watch: {exc}\n")
                stream.flush()
                continue
            try:
                result, images = worker.grade(spec, sub, images=out is not None)
            except HarnessError as exc:  # the machine's (GL gone, the server killed): said; the next save tries again
                stream.write(f"watch: could not grade: {exc}\n")
                stream.flush()
                continue
            if tty:
                stream.write("\x1b[2J\x1b[H")  # a fresh screen for each grade
            terminal.print_result(result, stream, verbose=verbose)
            took = time.perf_counter() - seen
            stream.write(f"watch: grade {count}: {points(result.points)}/{points(result.max_points)} points, "
                         f"{took:.2f} s after the save; save a shader to grade again, Ctrl-C to stop\n")
            stream.flush()
            if out is not None:  # after the terminal, which the student reads first
                _page(result, images, out, count)
    except KeyboardInterrupt:
        stream.write("\nwatch: stopped\n")
    finally:
        worker.close(wait=True)  # the render server goes with the watcher, whatever stopped it
    return 0


def _page(result: GradeResult, images: Images, out: Path, count: int) -> None:
    """The page of `grade --out`, which reloads itself when stamp.js says a newer grade is there:
    written after the page and its pictures, so a reload finds them all."""
    from .report import page
    from .report.artifacts import write_artifacts

    out.mkdir(parents=True, exist_ok=True)
    page.write(write_artifacts(result, images, out, threads=2), out, reload_stamp=count)
    (out / "stamp.js").write_text(stamp_script(count), encoding="utf-8")
