"""Where the shipped reference shaders and assignments live: inside the wheel, or the source tree."""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from harness.errors import InputError


def data_dir(name: str) -> Path:
    """`reference_shaders` or `cases`: packaged under harness/_data, else the repository root."""
    packaged = Path(str(files("harness"))) / "_data" / name
    if packaged.is_dir():
        return packaged
    source_tree = Path(__file__).resolve().parent.parent / name
    if source_tree.is_dir():
        return source_tree
    raise InputError(f"the shipped folder `{name}` is missing from this installation",
                     hint="reinstall shadergrade (pip install --force-reinstall shadergrade)")


def shipped_assignments() -> list[str]:
    return sorted(p.parent.name for p in data_dir("cases").glob("*/assignment.yaml"))
