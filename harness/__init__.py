"""shadergrade: grade GLSL lighting shaders against reference renders."""

from __future__ import annotations

from typing import Any

__all__ = ["__version__"]


def __getattr__(name: str) -> Any:
    if name == "__version__":
        from .version import tool_version

        return tool_version()
    raise AttributeError(name)
