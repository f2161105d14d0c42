"""Where the shipped reference shaders and assignments live: inside the wheel, or the source tree."""

from __future__ import annotations

from pathlib import Path

from .errors import InputError

DEFAULT_ASSIGNMENT = "phong"  # the lecture's: what every command grades against unless told otherwise


def data_dir(name: str) -> Path:
    """`reference_shaders`, `cases` or `student_template`: packaged under shadergrade/_data, else the
    repository root. Found from this file: a package installed on disk is where its modules are
    (importlib.resources would say the same, after importing zipfile and its readers: 6 ms)."""
    packaged = Path(__file__).resolve().parent / "_data" / name
    if packaged.is_dir():
        return packaged
    source_tree = Path(__file__).resolve().parent.parent / name
    if source_tree.is_dir():
        return source_tree
    raise InputError(f"the shipped folder `{name}` is missing from this installation",
                     hint="reinstall shadergrade (pip install --force-reinstall shadergrade)")


def shipped_assignments() -> list[str]:
    return sorted(p.parent.name for p in data_dir("cases").glob("*/assignment.yaml"))


def mesa_packages() -> str:
    """The Debian/Ubuntu packages that give headless EGL and llvmpipe, space-separated (one list:
    harness/mesa-packages.txt)."""
    text = (Path(__file__).parent / "mesa-packages.txt").read_text(encoding="utf-8")
    return " ".join(line.strip() for line in text.splitlines() if line.strip() and not line.startswith("#"))
