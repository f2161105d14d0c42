"""A disk cache of reference renders, so re-grading (a student iterating) skips the reference:
the frame format, kept in the signed-file store (cache/store.py).

A reference frame depends only on the reference program's source, the scene, the pass (which
term) and the renderer; the key hashes all of them, so a changed shader, scene, OBJ file or Mesa
version never reads a stale frame. Frames are stored as 8-bit planes plus coverage, which is all
that comparing needs; a file that is signed but no frame is never trusted.

Beside the frames, the sketches of frames asked for together (a scene's known mistakes, its
fitting candidates), in one file per request: what tells most of them from the student's render
without reading them (frame.py `Sketch`).

Keys change whenever shadergrade, an assignment or Mesa does, so old frames are never read again:
the folder is pruned back below MAX_BYTES, least recently used first (a hit refreshes a file's
time over ten minutes old), now and then as frames are stored.
"""

from __future__ import annotations

import hashlib
import os
import time
from collections.abc import Sequence

import numpy as np

from .. import limits
from ..frame import SKETCH_BLOCK, Frame, Sketch
from .store import cache_dir, prune, read, seal, unseal, write

_VERSION = "6"  # the file format or what a key leaves out changed (6: masks as bits)
MAX_BYTES = limits.MAX_CACHE_BYTES  # about 3000 frames of 256 x 256
_PRUNE_EVERY = 64  # stores; and on the first store of each process
_TOUCH_S = 600  # a file read is marked used unless it was written or marked this recently
_stored = 0
MAX_SIDE = limits.MAX_TEXTURE_SIDE  # a frame's side, as a texture's


def key(*parts: str) -> str:
    h = hashlib.sha256(_VERSION.encode())
    for p in parts:
        h.update(b"\0" + p.encode())
    return h.hexdigest()[:40]


_HEAD = 7 * 4 + 3  # size, the covered box (top, bottom, left, right), flags, the colour outside it
_NONFINITE = 1  # flag: a NaN mask follows (rare: a reference frame is finite)
_EXACT_BOX = 2  # flag: the stored box is the coverage's (not the whole frame kept for a stray colour)


def load(k: str) -> Frame | None:
    d = cache_dir()
    if d is None:
        return None
    path = d / f"{k}.frame"
    got = read(path, _HEAD + 4 * MAX_SIDE * MAX_SIDE + 256)
    if got is None:
        return None
    data, mtime = got
    body = unseal(k, data)
    if body is None or len(body) < _HEAD:
        return None
    h, w, top, bottom, left, right, flags = (int(x) for x in np.frombuffer(body, dtype="<u4", count=7))
    bh, bw = bottom - top, right - left
    n, bits = bh * bw, (bh * bw + 7) // 8
    size = _HEAD + 3 * n + bits * (2 if flags & _NONFINITE else 1)
    if not (1 <= h <= MAX_SIDE and 1 <= w <= MAX_SIDE and 0 <= top <= bottom <= h and 0 <= left <= right <= w) \
            or flags & ~(_NONFINITE | _EXACT_BOX) or len(body) != size:
        return None  # signed, but not a frame: never trusted
    raw = np.frombuffer(body, dtype=np.uint8, offset=_HEAD)  # read-only views of the bytes read, not copies
    fill = np.frombuffer(body, dtype=np.uint8, count=3, offset=28)
    covered = np.zeros((h, w), bool)
    covered[top:bottom, left:right] = np.unpackbits(raw[3 * n:3 * n + bits], count=n).view(bool).reshape(bh, bw)
    nonfinite = None
    if flags & _NONFINITE:
        nonfinite = np.zeros((h, w), bool)
        nonfinite[top:bottom, left:right] = np.unpackbits(raw[3 * n + bits:], count=n).view(bool).reshape(bh, bw)
    if mtime < time.time() - _TOUCH_S:
        try:
            os.utime(path)  # recently used: the last to be pruned
        except OSError:
            pass
    return Frame.from_window(covered, nonfinite, (top, bottom, left, right), raw[: 3 * n].reshape(3, bh, bw), fill,
                             exact=bool(flags & _EXACT_BOX))


def store(k: str, frame: Frame) -> None:
    """The 8-bit planes of the box the coverage fills, with the one colour around it (the clear
    colour), and the coverage (and NaN mask, when there are NaNs) as bits, after a size header,
    signed: one read of about 3.1 bytes a pixel of the box brings it back (reading and checking
    the signature are most of a load's cost)."""
    d = cache_dir()
    if d is None:
        return
    h, w = frame.covered.shape
    planes = frame.planes
    top, bottom, left, right = frame.box or (0, 0, 0, 0)
    flags = _EXACT_BOX
    fill = np.zeros(3, np.uint8)
    # around the box: the rows above and below it, and its rows' columns left and right of it
    around = [planes[:, :top], planes[:, bottom:], planes[:, top:bottom, :left], planes[:, top:bottom, right:]]
    around = [a for a in around if a.size]
    if around:
        # the first pixel outside the box, row by row
        y, x = (0, 0) if top > 0 or left > 0 else (0, right) if right < w else (bottom, 0)
        fill = planes[:, y, x].copy()
        if not all((a == fill[:, None, None]).all() for a in around):  # not one colour around it: keep it all
            top, bottom, left, right, flags = 0, h, 0, w, 0
    crop = (slice(top, bottom), slice(left, right))
    nonfinite = frame.nonfinite[crop]
    if nonfinite.any():
        flags |= _NONFINITE
    body = b"".join((np.array([h, w, top, bottom, left, right, flags], "<u4").tobytes(), fill.tobytes(),
                     np.ascontiguousarray(planes[:, crop[0], crop[1]]).tobytes(),
                     np.packbits(frame.covered[crop]).tobytes(),
                     np.packbits(nonfinite).tobytes() if flags & _NONFINITE else b""))
    if not write(d / f"{k}.frame", seal(k, body)):
        return
    global _stored
    _stored += 1
    if _stored % _PRUNE_EVERY == 1:
        prune(d, MAX_BYTES, (".frame", ".sketches"))


# a sketches file: the count, then per frame this head and its blocks (a change of the layout changes _VERSION)
_SKETCH_HEAD = 10 * 4  # kind, the box (top, bottom, left, right), covered pixels, origin (2), blocks (2)
_NO_SKETCH, _EMPTY, _SKETCHED = 0, 1, 2  # a frame with NaN (read whole), one covering nothing, a sketch
_MAX_BLOCKS = -(-MAX_SIDE // SKETCH_BLOCK)


def load_sketches(k: str, n: int) -> tuple[Sketch | None, ...] | None:
    """The `n` sketches `store_sketches` kept under `k` (None for a frame that has none), or None."""
    d = cache_dir()
    got = None if d is None else read(d / f"{k}.sketches", 4 + n * (_SKETCH_HEAD + 8 * _MAX_BLOCKS ** 2))
    body = None if got is None else unseal(k, got[0])
    if body is None or len(body) < 4 or int(np.frombuffer(body, "<u4", count=1)[0]) != n:
        return None
    out: list[Sketch | None] = []
    at = 4
    for _ in range(n):
        if len(body) < at + _SKETCH_HEAD:
            return None
        kind, top, bottom, left, right, count, oy, ox, ny, nx = (int(x) for x in np.frombuffer(body, "<u4", 10, at))
        at += _SKETCH_HEAD
        blocks = ny * nx
        if kind == _NO_SKETCH or kind == _EMPTY:
            if (top, bottom, left, right, count, oy, ox, ny, nx) != (0,) * 9:
                return None
            out.append(None if kind == _NO_SKETCH else Sketch.of_nothing())
            continue
        # signed, but a sketch only if it is one of the box it names: never trusted otherwise
        if kind != _SKETCHED or not (0 <= top < bottom <= MAX_SIDE and 0 <= left < right <= MAX_SIDE) \
                or (oy, ox, oy + ny, ox + nx) != (top // SKETCH_BLOCK, left // SKETCH_BLOCK,
                                                  -(-bottom // SKETCH_BLOCK), -(-right // SKETCH_BLOCK)) \
                or len(body) < at + 8 * blocks:
            return None
        counts = np.frombuffer(body, "<u2", blocks, at).reshape(ny, nx)
        lo = np.frombuffer(body, np.uint8, 3 * blocks, at + 2 * blocks).reshape(3, ny, nx)
        hi = np.frombuffer(body, np.uint8, 3 * blocks, at + 5 * blocks).reshape(3, ny, nx)
        at += 8 * blocks
        if int(counts.sum(dtype=np.int64)) != count or int(counts.max()) > SKETCH_BLOCK ** 2:
            return None
        out.append(Sketch((top, bottom, left, right), count, (oy, ox), counts, lo, hi))
    return tuple(out) if at == len(body) else None


def store_sketches(k: str, sketches: Sequence[Sketch | None]) -> None:
    """Keep the sketches of frames asked for together, in their order, under `k`."""
    d = cache_dir()
    if d is None:
        return
    parts = [np.array([len(sketches)], "<u4").tobytes()]
    for s in sketches:
        if s is None or s.box is None:
            parts.append(np.array([_NO_SKETCH if s is None else _EMPTY] + [0] * 9, "<u4").tobytes())
            continue
        ny, nx = s.counts.shape
        parts += [np.array([_SKETCHED, *s.box, s.covered_count, *s.origin, ny, nx], "<u4").tobytes(),
                  s.counts.astype("<u2").tobytes(), s.lo.tobytes(), s.hi.tobytes()]
    write(d / f"{k}.sketches", seal(k, b"".join(parts)))


