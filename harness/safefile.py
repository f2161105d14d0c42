"""Untrusted files and their names: read only regular files, capped while reading; show names safely.

A submission can hold anything a file system can: a FIFO (opening it for reading blocks until
someone writes), a device, a socket, a name that is not UTF-8 or that carries a terminal escape
sequence or a newline. Every read of a student's file goes through `read_regular`, and every
student-made name through `shown`, before it reaches any output.
"""

from __future__ import annotations

import os
import stat
import unicodedata
from pathlib import Path

_KINDS = ((stat.S_ISFIFO, "a FIFO"), (stat.S_ISSOCK, "a socket"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISLNK, "a link"), (stat.S_ISDIR, "a folder"))


def special_kind(mode: int) -> str | None:
    """What a file of this mode is, when it is not a regular file ("a FIFO", ...)."""
    if stat.S_ISREG(mode):
        return None
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


class NotRegular(OSError):
    """The path is no regular file; `kind` says what it is."""

    def __init__(self, path: Path, kind: str) -> None:
        super().__init__(f"{shown(path.name)} is {kind}, not a regular file")
        self.kind = kind


def read_regular(path: Path, limit: int) -> tuple[bytes, int]:
    """(up to limit + 1 bytes of the file, its size as fstat says): a FIFO never blocks, a link is
    not followed, and a file that grows while it is read is cut at the cap all the same."""
    data, st = read_regular_stat(path, limit)
    return data, st.st_size


def read_regular_stat(path: Path, limit: int) -> tuple[bytes, os.stat_result]:
    """`read_regular`, with the whole fstat of the file read."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        if exc.errno == 40 or os.path.islink(path):  # ELOOP: O_NOFOLLOW met a link
            raise NotRegular(path, "a link") from None
        raise
    try:
        st = os.fstat(fd)
        kind = special_kind(st.st_mode)
        if kind:
            raise NotRegular(path, kind)
        chunks, got = [], 0
        while got <= limit:
            chunk = os.read(fd, min(max(st.st_size + 1 - got, 65536), limit + 1 - got))  # one read mostly
            if not chunk:
                break
            chunks.append(chunk)
            got += len(chunk)
        return b"".join(chunks), st
    finally:
        os.close(fd)


def shown(name: str) -> str:
    """A name fit for every output: bytes that are not UTF-8 as `\\xff`, control and format
    characters (escape sequences, newlines, right-to-left overrides) as `\\x1b` / `\\u202e`."""
    text = os.fsencode(name).decode("utf-8", "backslashreplace") if isinstance(name, str) else str(name)
    out = []
    for c in text:
        if unicodedata.category(c) in ("Cc", "Cf", "Cs", "Co", "Cn", "Zl", "Zp"):
            out.append(f"\\x{ord(c):02x}" if ord(c) < 256 else f"\\u{ord(c):04x}")
        else:
            out.append(c)
    return "".join(out)
