"""PNG artifacts per case: student, reference, diff heat map and a side-by-side strip."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import numpy as np

from harness.results import Artifacts, GradeResult


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]", "_", name)[:80] or "case"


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
            Image.fromarray(pics[kind], "RGB").save(out / rel, optimize=False, compress_level=1)
            paths[kind] = rel
        gap = np.full((pics["student"].shape[0], 4, 3), 255, np.uint8)
        strip = np.concatenate([pics["student"], gap, pics["reference"], gap, pics["diff"]], axis=1)
        Image.fromarray(strip, "RGB").save(out / f"{stem}.strip.png", compress_level=1)
        paths["strip"] = f"{stem}.strip.png"
        cases.append(dataclasses.replace(case, artifacts=Artifacts(**{k: prefix + v for k, v in paths.items()})))
    return dataclasses.replace(result, cases=tuple(cases))
