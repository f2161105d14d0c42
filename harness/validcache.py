"""Validated YAML kept as signed JSON data, so a re-run skips pydantic (its import and schema
build cost more than a whole warm grade's rendering).

A key hashes the path, size and modification time of every file the data was read from, and
of shadergrade's own modules, so an edit anywhere means a fresh validation. Files are signed
like the reference cache's (refcache.seal) and rebuilt by dataio: data only, never code.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, TypeVar, cast

from . import dataio
from .refcache import cache_dir, seal, unseal, write
from .safefile import read_regular

MAX_BYTES = 16 * 2**20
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


def key(files: Iterable[Path]) -> str | None:
    """The key of data read from `files` by this shadergrade; None when one cannot be stat'ed."""
    code = Path(__file__).parent
    try:
        stamp = [f"{f.resolve()}:{f.stat().st_size}:{f.stat().st_mtime_ns}" for f in files]
        stamp += [f"{m.name}:{m.stat().st_mtime_ns}" for m in sorted(code.glob("*.py"))]
    except OSError:
        return None
    return hashlib.sha256("\n".join(stamp).encode()).hexdigest()[:40]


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
