"""The signed-file store under every cache of shadergrade: where the caches live, files signed
with this user's key, written atomically, pruned least recently used first.

Every file carries its key and an HMAC signature made with a key of this user's, kept outside the
cache folder (`~/.config/shadergrade/cache.key`): a flipped byte, a truncated write, a file
copied under another name or one written by somebody else is simply not read, and what it held
is made again. Nothing in a cache is code (no pickle). `SHADERGRADE_CACHE=off` disables every
cache; `SHADERGRADE_CACHE=DIR` moves them. What a file holds is its cache's own format
(cache/frames.py, cache/validated.py).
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

from ..safefile import read_regular_stat

MAGIC = b"shadergrade-cache/3\n"
_MAC = 32  # HMAC-SHA256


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


@lru_cache(maxsize=1)
def _secret() -> bytes | None:
    """This user's key for the cache's signatures, kept apart from the cache (which may be shared
    or writable by others): a file an attacker wrote into the cache fails its signature. None
    (no caching) when the key cannot be made or is readable by anyone but its owner."""
    folder = Path(os.environ.get("XDG_CONFIG_HOME") or Path.home() / ".config") / "shadergrade"
    path = folder / "cache.key"
    try:
        folder.mkdir(parents=True, exist_ok=True, mode=0o700)
        if not path.exists():
            # written whole under another name, then linked into place (which fails if it exists):
            # the workers of a batch start together, and one that read a key file another had only
            # created would find it empty and cache nothing for the whole batch
            key = secrets.token_bytes(32)
            fd, tmp = tempfile.mkstemp(dir=folder, prefix=".cache.key.")
            try:
                with os.fdopen(fd, "wb") as fh:
                    fh.write(key)
                try:
                    os.link(tmp, path)
                except FileExistsError:
                    pass
                except OSError:  # a file system without hard links: made in place, as it always was
                    try:
                        with os.fdopen(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600), "wb") as fh:
                            fh.write(key)
                    except FileExistsError:
                        pass
            finally:
                os.unlink(tmp)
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


def read(path: Path, limit: int) -> tuple[bytes, float] | None:
    """(the file's bytes, its modification time), or None."""
    try:
        data, st = read_regular_stat(path, limit)
    except OSError:
        return None
    return (data, st.st_mtime) if len(data) <= limit else None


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


def prune(d: Path, limit: int, suffix: str | tuple[str, ...]) -> None:
    """Delete the least recently used files of `suffix` (or of each) until the folder holds at most 80 % of `limit`, and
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
                    elif entry.name.endswith(suffix):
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
