"""One writer per output folder: a second batch, merge or report on the same `--out` is refused.

An advisory lock (flock) on `OUT/.shadergrade.lock`: the kernel drops it when the holder dies,
however it dies, so a batch killed with SIGKILL never leaves a stale lock behind. The forked
workers share the parent's lock and die with it.
"""

from __future__ import annotations

import fcntl
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from ..errors import OutputError

LOCK_NAME = ".shadergrade.lock"


@contextmanager
def lock(out: Path) -> Iterator[None]:
    path = out / LOCK_NAME
    fd = os.open(path, os.O_RDWR | os.O_CREAT | getattr(os, "O_CLOEXEC", 0), 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "?"
            raise OutputError(f"another shadergrade run (process {holder}) is writing {out}",
                              hint="wait for it to finish, or give this run another --out") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield
    finally:
        os.close(fd)  # closing the last descriptor releases the lock
