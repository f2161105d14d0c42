"""shadergrade: grade GLSL lighting shaders against reference renders."""

from __future__ import annotations

from typing import Any

__all__ = ["__version__"]


def __getattr__(name: str) -> Any:
    # Read lazily: importlib.metadata costs ~15 ms at start-up, which a grade cannot spare; the
    # build writes _version.py (hatch's version hook, pyproject.toml) so that it is seldom needed.
    if name == "__version__":
        try:
            from ._version import __version__ as written

            return written
        except ImportError:
            pass
        from importlib.metadata import PackageNotFoundError, version

        try:
            return version("shadergrade")
        except PackageNotFoundError:  # a source tree that was never installed
            return "0+unknown"
    raise AttributeError(name)
