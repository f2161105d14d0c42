"""A disk cache of reference renders, so re-grading (a student iterating) skips the reference.

A reference frame depends only on the reference program's source, the scene, the pass (which
term) and the renderer; the key hashes all of them, so a changed shader, scene, OBJ file or Mesa
version never reads a stale frame. Frames are stored as 8-bit planes plus coverage, which is all
that comparing needs. `SHADERGRADE_CACHE=off` disables it; `SHADERGRADE_CACHE=DIR` moves it.

Every file carries its key and an HMAC signature made with a key of this user's, kept outside the
cache folder (`~/.config/shadergrade/cache.key`): a flipped byte, a truncated write, a file
copied under another name or one written by somebody else is simply not read, and the frame is
rendered again. Nothing in the cache is code (no pickle).

Keys change whenever shadergrade, an assignment or Mesa does, so old frames are never read again:
the folder is pruned back below MAX_BYTES, least recently used first (a hit refreshes a file's
time over ten minutes old), now and then as frames are stored.
"""

from __future__ import annotations

import hashlib
import hmac
import os
import secrets
import stat
import tempfile
import time
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import limits
from ..frame import Frame
from ..safefile import read_regular_stat

_VERSION = "6"  # the file format or what a key leaves out changed (6: masks as bits)
MAX_BYTES = limits.MAX_CACHE_BYTES  # about 3000 frames of 256 x 256
_PRUNE_EVERY = 64  # stores; and on the first store of each process
_TOUCH_S = 600  # a file read is marked used unless it was written or marked this recently
_stored = 0
MAGIC = b"shadergrade-cache/3\n"
_MAC = 32  # HMAC-SHA256
MAX_SIDE = limits.MAX_TEXTURE_SIDE  # a frame's side, as a texture's


def cache_dir(kind: str = "references") -> Path | None:
    """Where shadergrade keeps `kind` (references, assignments); None when caching is off."""
    env = os.environ
    return _cache_dir(kind, env.get("SHADERGRADE_CACHE", ""), env.get("XDG_CACHE_HOME"), env.get("HOME"))


@lru_cache(maxsize=16)
def _cache_dir(kind: str, where: str, xdg: str | None, home: str | None) -> Path | None:
    # by the variables it depends on: asked for every frame a grade loads
    if where.lower() in ("off", "0", "no", "false"):
        return None
    root = Path(where) if where else Path(xdg or Path.home() / ".cache") / "shadergrade"
    return root / kind


def key(*parts: str) -> str:
    h = hashlib.sha256(_VERSION.encode())
    for p in parts:
        h.update(b"\0" + p.encode())
    return h.hexdigest()[:40]


@lru_cache(maxsize=1)
def _secret() -> bytes | None:
    """This user's key for the cache's signatures, kept apart from the cache (which may be shared
    or writable by others): a file an attacker wrote into the cache fails its signature. None
    (no caching) when the key cannot be made or is readable by anyone but its owner."""
    folder = Path(os.environ.get("XDG_CONFIG_HOME") or Path.home() / ".config") / "shadergrade"
    path = folder / "cache.key"
    try:
        folder.mkdir(parents=True, exist_ok=True, mode=0o700)
        try:
            fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        except FileExistsError:
            pass
        else:
            with os.fdopen(fd, "wb") as fh:
                fh.write(secrets.token_bytes(32))
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)  # a FIFO planted there never blocks
        with os.fdopen(fd, "rb") as fh:
            st = os.fstat(fh.fileno())
            if not stat.S_ISREG(st.st_mode) or st.st_mode & 0o077 or st.st_uid != os.getuid():
                return None
            secret = fh.read(64)
    except OSError:
        return None
    return secret if len(secret) >= 32 else None


def seal(k: str, body: bytes) -> bytes | None:
    """A cache file: its key and its body, signed (None when there is no key to sign with)."""
    secret = _secret()
    if secret is None:
        return None
    head = MAGIC + k.encode().ljust(64)[:64]
    return head + body + hmac.new(secret, head + body, hashlib.sha256).digest()


def unseal(k: str, data: bytes) -> memoryview | None:
    """The body of a cache file written by `seal` for key `k`, or None: another key, a damaged
    or truncated file, or a signature that does not match (a file somebody else wrote). A view,
    not a copy: a frame's body is most of what a load costs."""
    secret = _secret()
    head = MAGIC + k.encode().ljust(64)[:64]
    if secret is None or len(data) < len(head) + _MAC or not data.startswith(head):
        return None
    view = memoryview(data)
    mac = hmac.new(secret, view[:-_MAC], hashlib.sha256).digest()
    if not hmac.compare_digest(view[-_MAC:], mac):
        return None
    return view[len(head):-_MAC]


def _read(path: Path, limit: int) -> tuple[bytes, float] | None:
    """(the file's bytes, its modification time), or None."""
    try:
        data, st = read_regular_stat(path, limit)
    except OSError:
        return None
    return (data, st.st_mtime) if len(data) <= limit else None


_HEAD = 7 * 4 + 3  # size, the covered box (top, bottom, left, right), flags, the colour outside it
_NONFINITE = 1  # flag: a NaN mask follows (rare: a reference frame is finite)
_EXACT_BOX = 2  # flag: the stored box is the coverage's (not the whole frame kept for a stray colour)


def load(k: str) -> Frame | None:
    d = cache_dir()
    if d is None:
        return None
    path = d / f"{k}.frame"
    read = _read(path, _HEAD + 4 * MAX_SIDE * MAX_SIDE + 256)
    if read is None:
        return None
    data, mtime = read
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
    outside = np.ones((h, w), bool)
    outside[top:bottom, left:right] = False
    if outside.any():
        fill = planes[:, outside][:, 0]
        if not (planes[:, outside] == fill[:, None]).all():  # not one colour around it: keep it all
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
        prune(d)


def write(path: Path, data: bytes | None) -> bool:
    """Write a cache file atomically (parallel workers never read half a file); False on failure:
    a read-only home or a full disk is no reason to fail a grade."""
    if data is None:
        return False
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except OSError:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        return False
    return True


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
