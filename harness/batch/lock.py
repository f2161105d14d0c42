"""One writer per output folder: a second batch, merge or report on the same `--out` is refused.

An advisory lock (flock) on `OUT/.shadergrade.lock`: the kernel drops it when the holder dies,
however it dies, so a batch killed with SIGKILL never leaves a stale lock behind. The forked
workers (and their render servers) share the parent's lock and die with it, a moment after it:
a lock whose writer is gone is waited for, briefly, rather than refused.
"""

from __future__ import annotations

import fcntl
import os
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from ..errors import OutputError

LOCK_NAME = ".shadergrade.lock"
_DYING_S = 10.0  # how long the helpers of a writer that is gone may take to die


def _locked(fd: int) -> bool:
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return False
    return True


def _alive(pid: str) -> bool:
    """Whether the process that wrote the lock is there (a pid not written, or unreadable: yes)."""
    if not pid.isdigit():
        return True
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return False
    except OSError:  # another user's: there
        return True
    return True


@contextmanager
def lock(out: Path) -> Iterator[None]:
    path = out / LOCK_NAME
    fd = os.open(path, os.O_RDWR | os.O_CREAT | getattr(os, "O_CLOEXEC", 0), 0o644)
    try:
        deadline = time.monotonic() + _DYING_S
        while not _locked(fd):
            holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "?"
            if _alive(holder) or time.monotonic() > deadline:
                raise OutputError(f"another shadergrade run (process {holder}) is writing {out}",
                                  hint="wait for it to finish, or give this run another --out")
            time.sleep(0.05)  # its writer is gone: its helpers are dying with it
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield
    finally:
        os.close(fd)  # closing the last descriptor releases the lock
