"""Validated YAML kept as signed JSON data, so a re-run skips pydantic (its import and schema
build cost more than a whole warm grade's rendering).

A key hashes the contents of every file the data was read from (an edit that keeps a file's size
and modification time is still an edit), and shadergrade's own code (an installed wheel's
RECORD, or in a source tree the modification times of its modules), so an edit anywhere means a
fresh validation. Files are signed
by the signed-file store (cache/store.py) and rebuilt by dataio: data only, never code.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, TypeVar, cast

from .. import dataio
from ..safefile import read_regular
from .store import cache_dir, seal, unseal, write

MAX_BYTES = 16 * 2**20
MAX_HASHED_BYTES = 64 * 2**20  # an assignment's file (meshes and textures have their own, lower caps)
T = TypeVar("T")


def through(kind: str, k: str | None, tp: Any, validate: Callable[[], T]) -> T:
    """The data stored under `k` when it loads, else `validate()`'s, stored (`k` None: uncached)."""
    if k is not None:
        cached = load(kind, k, tp)
        if cached is not None:
            return cast(T, cached)
    value = validate()
    if k is not None:
        store(kind, k, value)
    return value


def digest(files: Iterable[Path], root: Path | None = None) -> str | None:
    """SHA-256 of the files' contents and names (relative to `root` when under it, so the same
    folder elsewhere hashes the same); None when one cannot be read. Read as student files are
    (safefile.read_regular): a FIFO or a device among them never blocks, it fails."""
    h = hashlib.sha256()
    try:
        for f in files:
            data, _ = read_regular(f, MAX_HASHED_BYTES)
            if len(data) > MAX_HASHED_BYTES:
                return None
            name = os.path.relpath(f, root) if root is not None else str(f.resolve())
            h.update(f"{name}\0{len(data)}\0".encode())
            h.update(data)
    except (OSError, ValueError):
        return None
    return h.hexdigest()


def key(files: Iterable[Path], *, known: str | None = None) -> str | None:
    """The key of data read from `files` by this shadergrade (`known`: their digest, worked out
    already); None when one cannot be read."""
    code = Path(__file__).parent.parent  # the package: the model and its validation live in several wings
    content = known if known is not None else digest(files)
    if content is None:
        return None
    try:
        stamp = [content, *_code(code)]
    except OSError:
        return None
    return hashlib.sha256("\n".join(stamp).encode()).hexdigest()[:40]


def _code(code: Path) -> list[str]:
    """What this shadergrade's code is: an installed wheel's RECORD (every file's sha256: the same on
    each install of that wheel, as on a CI runner that installs it every run), else, in a source
    tree, each module's modification time."""
    records = list(code.parent.glob("shadergrade-*.dist-info/RECORD"))
    if len(records) == 1:
        return [hashlib.sha256(records[0].read_bytes()).hexdigest()]
    return [f"{m.relative_to(code)}:{m.stat().st_mtime_ns}" for m in sorted(code.rglob("*.py"))]


def load(kind: str, k: str, tp: Any) -> Any | None:
    """The data stored under `k`, rebuilt as `tp`; None when absent, damaged, forged or stale."""
    d = cache_dir(kind)
    if d is None:
        return None
    try:
        data, _ = read_regular(d / f"{k}.json", MAX_BYTES)
        body = unseal(k, data)
        return dataio.from_data(tp, json.loads(bytes(body))) if body is not None else None
    except (OSError, ValueError, TypeError, KeyError, RecursionError):
        return None  # validate afresh


def store(kind: str, k: str, obj: Any) -> None:
    d = cache_dir(kind)
    if d is not None:
        write(d / f"{k}.json", seal(k, json.dumps(dataio.to_data(obj)).encode()))
