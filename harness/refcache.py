"""A disk cache of reference renders, so re-grading (a student iterating) skips the reference.

A reference frame depends only on the reference program's source, the scene, the pass (which
term) and the renderer; the key hashes all of them, so a changed shader, scene, OBJ file or Mesa
version never reads a stale frame. Frames are stored as 8-bit planes plus coverage, which is all
that comparing needs. `SHADERGRADE_CACHE=off` disables it; `SHADERGRADE_CACHE=DIR` moves it.

Keys change whenever shadergrade, an assignment or Mesa does, so old frames are never read again:
the folder is pruned back below MAX_BYTES, least recently used first (a hit refreshes the file's
time), now and then as frames are stored.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from harness.frame import Frame

_VERSION = "2"
MAX_BYTES = 1 << 30  # about 3000 frames of 256 x 256
_PRUNE_EVERY = 64  # stores; and on the first store of each process
_stored = 0


def cache_dir(kind: str = "references") -> Path | None:
    """Where shadergrade keeps `kind` (references, assignments); None when caching is off."""
    where = os.environ.get("SHADERGRADE_CACHE", "")
    if where.lower() in ("off", "0", "no", "false"):
        return None
    root = Path(where) if where else Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "shadergrade"
    return root / kind


def key(*parts: str) -> str:
    h = hashlib.sha256(_VERSION.encode())
    for p in parts:
        h.update(b"\0" + p.encode())
    return h.hexdigest()[:40]


def load(k: str) -> Frame | None:
    d = cache_dir()
    if d is None:
        return None
    path = d / f"{k}.frame"
    try:
        raw = np.fromfile(path, dtype=np.uint8)
        h, w = int(raw[:4].view(np.uint32)[0]), int(raw[4:8].view(np.uint32)[0])
        body = raw[8:]
        if body.size != 5 * h * w:
            return None
        masks = body[3 * h * w:]
        if masks.max(initial=0) > 1:  # damaged: a view as bool needs exactly 0 and 1
            return None
        planes = body[: 3 * h * w].reshape(3, h, w)
        covered, nonfinite = masks.view(bool).reshape(2, h, w)  # views of the one read: no copies
    except (OSError, ValueError, IndexError):
        return None
    try:
        os.utime(path)  # recently used: the last to be pruned
    except OSError:
        pass
    return Frame.from_planes(planes, covered, nonfinite)


def store(k: str, frame: Frame) -> None:
    """Raw bytes (a size header, the 8-bit planes, coverage, NaN mask): reading it back is one read."""
    d = cache_dir()
    if d is None:
        return
    h, w = frame.covered.shape
    data = b"".join((np.array([h, w], np.uint32).tobytes(), frame.planes.tobytes(),
                     frame.covered.astype(np.uint8).tobytes(), frame.nonfinite.astype(np.uint8).tobytes()))
    tmp = None
    try:
        d.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=d, suffix=".tmp")
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, d / f"{k}.frame")  # atomic: parallel workers never read half a file
    except OSError:  # a read-only home or a full disk is no reason to fail a grade
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        return
    global _stored
    _stored += 1
    if _stored % _PRUNE_EVERY == 1:
        prune(d)


def prune(d: Path, limit: int = MAX_BYTES) -> None:
    """Delete the least recently used frames until the folder holds at most 80 % of `limit`, and
    the leftovers of writes that were interrupted an hour or more ago. Never raises: another
    worker may be pruning the same folder."""
    frames = []
    try:
        with os.scandir(d) as entries:
            for entry in entries:
                try:
                    st = entry.stat()
                    if entry.name.endswith(".tmp") and st.st_mtime < time.time() - 3600:
                        os.unlink(entry.path)
                    elif entry.name.endswith(".frame"):
                        frames.append((st.st_mtime, st.st_size, entry.path))
                except OSError:
                    continue
    except OSError:
        return
    total = sum(size for _, size, _ in frames)
    if total <= limit:
        return
    for _, size, path in sorted(frames):
        if total <= 0.8 * limit:
            break
        try:
            os.unlink(path)
        except OSError:
            continue
        total -= size
