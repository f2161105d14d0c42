"""This shadergrade's version, for results and caches."""

from __future__ import annotations

from functools import lru_cache


@lru_cache(maxsize=1)
def tool_version() -> str:
    # Read lazily: importlib.metadata costs ~15 ms at start-up, which a grade cannot spare; the
    # build writes _version.py (hatch's version hook, pyproject.toml) so that it is seldom needed.
    try:
        from ._version import __version__ as written

        return str(written)
    except ImportError:
        pass
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("shadergrade")
    except PackageNotFoundError:  # a source tree that was never installed
        return "0+unknown"
