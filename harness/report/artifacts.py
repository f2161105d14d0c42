"""PNG artifacts per case: student, reference, diff heat map and a labelled side-by-side strip
with the heat map's legend; and for each term check that cost points, that term's render, the
reference's and their difference."""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..results import Artifacts, GradeResult, TermPictures


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]", "_", name)[:80] or "case"


def _save(image: Any, path: Path) -> None:
    """Pillow's save, with the file named when the file system refuses it (a full disk)."""
    try:
        image.save(path, optimize=False, compress_level=1)
    except OSError as exc:
        raise OSError(exc.errno, exc.strerror or str(exc), str(path)) from None


def write_artifacts(result: GradeResult, images: dict[str, dict[str, np.ndarray]], out: Path,
                    prefix: str = "", *, threads: int = 1) -> GradeResult:
    """Write the PNGs and return the result with artifact paths relative to `out` (after `prefix`,
    when the paths are to be read from a folder above it). `threads` > 1 encodes that many at once
    (zlib lets go of the GIL): for `watch`, where the machine's other core is idle."""
    from PIL import Image  # only when PNGs are asked for

    out.mkdir(parents=True, exist_ok=True)
    writes: list[tuple[Any, Path]] = []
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
            writes.append((Image.fromarray(pics[kind], "RGB"), out / rel))
            paths[kind] = rel
        writes.append((strip(pics), out / f"{stem}.strip.png"))
        paths["strip"] = f"{stem}.strip.png"
        terms = []
        for t in case.terms:  # the term checks that cost points, in the case's order
            if f"{t.term}.student" not in pics:
                continue
            shown = {}
            for kind in ("student", "reference", "diff"):
                rel = f"{stem}.{t.term}.{kind}.png"
                writes.append((Image.fromarray(pics[f"{t.term}.{kind}"], "RGB"), out / rel))
                shown[kind] = rel
            terms.append(TermPictures(t.term, **shown))
        found = Artifacts(**paths, terms=tuple(terms))
        cases.append(dataclasses.replace(case, artifacts=found.mapped(lambda rel: prefix + rel)))
    if threads > 1:
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(threads) as pool:
            for done in [pool.submit(_save, image, path) for image, path in writes]:
                done.result()  # a full disk is an OSError here as it is below
    else:
        for image, path in writes:
            _save(image, path)
    return dataclasses.replace(result, cases=tuple(cases))


LABELS = ("your render", "reference", "difference")


@dataclass(frozen=True)
class Swatch:
    """One entry of the difference picture's key."""

    colour: tuple[int, int, int] | None  # None: the ramp of the pixels that cost points
    name: str  # the colour in words, for a reader that shows no picture of it (Gradescope's text)
    words: str


def legend() -> list[Swatch]:
    """The difference picture's key, the same in the strip, the pages and Gradescope."""
    from ..grading.compare import COVERAGE, HEAT_FULL, MATCHED, NONFINITE

    return [Swatch(MATCHED, "grey", "costs nothing (matches, or close enough for full marks)"),
            Swatch(None, "vermillion to yellow",
                   f"costs points: from just over the tolerance to {HEAT_FULL}/255 off and more"),
            Swatch(COVERAGE, "blue", "drawn by one render only"), Swatch(NONFINITE, "purple", "NaN or Inf")]


_GAP, _HEAD, _FOOT = 4, 18, 34


def strip(pics: dict[str, np.ndarray]) -> Any:
    """The three pictures side by side, each labelled, over the difference picture's legend."""
    from PIL import Image, ImageDraw, ImageFont

    from ..grading.compare import HEAT_FULL, heat

    h, w, _ = pics["student"].shape
    font = ImageFont.load_default()
    key = legend()
    need = 8 + sum(26 + int(font.getlength(k.words)) for k in key) + 60
    width = max(3 * w + 2 * _GAP, need)
    canvas = Image.new("RGB", (width, _HEAD + h + _FOOT), (255, 255, 255))
    draw = ImageDraw.Draw(canvas)
    for i, (kind, label) in enumerate(zip(("student", "reference", "diff"), LABELS, strict=True)):
        x = i * (w + _GAP)
        canvas.paste(Image.fromarray(pics[kind], "RGB"), (x, _HEAD))
        draw.text((x + 2, 3), label, fill=(0, 0, 0), font=font)
    x, y = 4, _HEAD + h + 10
    for k in key:
        if k.colour is None:  # the heat scale, from just above the tolerance to full
            ramp = heat(np.linspace(5, HEAT_FULL, 60).astype(np.uint8)[None, :], 4.0)
            canvas.paste(Image.fromarray(np.repeat(ramp, 12, axis=0), "RGB"), (x, y))
            x += 64
        else:
            draw.rectangle((x, y, x + 11, y + 11), fill=k.colour, outline=(0, 0, 0))
            x += 16
        draw.text((x, y), k.words, fill=(0, 0, 0), font=font)
        x += int(font.getlength(k.words)) + 18
    return canvas
