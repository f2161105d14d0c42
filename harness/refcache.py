"""A disk cache of reference renders, so re-grading (a student iterating) skips the reference.

A reference frame depends only on the reference program's source, the scene, the pass (which
term) and the renderer; the key hashes all of them, so a changed shader, scene, OBJ file or Mesa
version never reads a stale frame. Frames are stored as 8-bit planes plus coverage, which is all
that comparing needs. `SHADERGRADE_CACHE=off` disables it; `SHADERGRADE_CACHE=DIR` moves it.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

import numpy as np

from harness.frame import Frame

_VERSION = "1"


def cache_dir() -> Path | None:
    where = os.environ.get("SHADERGRADE_CACHE", "")
    if where.lower() in ("off", "0", "no", "false"):
        return None
    if where:
        return Path(where)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "shadergrade" / "references"


def key(*parts: str) -> str:
    h = hashlib.sha256(_VERSION.encode())
    for p in parts:
        h.update(b"\0" + p.encode())
    return h.hexdigest()[:40]


def load(k: str) -> Frame | None:
    d = cache_dir()
    if d is None:
        return None
    try:
        with np.load(d / f"{k}.npz") as z:
            planes = z["planes"].astype(np.int16)
            covered, nonfinite = z["covered"], z["nonfinite"]
    except (OSError, KeyError, ValueError):
        return None
    return Frame.from_planes(planes, covered, nonfinite)


def store(k: str, frame: Frame) -> None:
    d = cache_dir()
    if d is None:
        return
    try:
        d.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=d, suffix=".tmp")
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, planes=frame.planes.astype(np.uint8), covered=frame.covered, nonfinite=frame.nonfinite)
        os.replace(tmp, d / f"{k}.npz")  # atomic: parallel workers never read half a file
    except OSError:
        pass  # a read-only home is no reason to fail a grade
