"""PNG artifacts per case: student, reference, diff heat map and a side-by-side strip."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path
from typing import Any

import numpy as np

from ..results import Artifacts, GradeResult


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]", "_", name)[:80] or "case"


def _save(image: Any, path: Path) -> None:
    """Pillow's save, with the file named when the file system refuses it (a full disk)."""
    try:
        image.save(path, optimize=False, compress_level=1)
    except OSError as exc:
        raise OSError(exc.errno, exc.strerror or str(exc), str(path)) from None


def write_artifacts(result: GradeResult, images: dict[str, dict[str, np.ndarray]], out: Path,
                    prefix: str = "") -> GradeResult:
    """Write the PNGs and return the result with artifact paths relative to `out` (after `prefix`,
    when the paths are to be read from a folder above it)."""
    from PIL import Image  # only when PNGs are asked for

    out.mkdir(parents=True, exist_ok=True)
    cases = []
    for case in result.cases:
        pics = images.get(case.id)
        if pics is None:
            cases.append(case)
            continue
        stem = _safe(case.id)
        paths = {}
        for kind in ("student", "reference", "diff"):
            rel = f"{stem}.{kind}.png"
            _save(Image.fromarray(pics[kind], "RGB"), out / rel)
            paths[kind] = rel
        gap = np.full((pics["student"].shape[0], 4, 3), 255, np.uint8)
        strip = np.concatenate([pics["student"], gap, pics["reference"], gap, pics["diff"]], axis=1)
        _save(Image.fromarray(strip, "RGB"), out / f"{stem}.strip.png")
        paths["strip"] = f"{stem}.strip.png"
        cases.append(dataclasses.replace(case, artifacts=Artifacts(**{k: prefix + v for k, v in paths.items()})))
    return dataclasses.replace(result, cases=tuple(cases))
