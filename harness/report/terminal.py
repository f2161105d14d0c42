"""The table a student reads in their terminal."""

from __future__ import annotations

import os
import sys
from typing import TextIO

from ..results import GradeResult, Status
from ..safefile import shown
from . import points
from .words import detail_words, reason_words, story_words

_COLOURS = {Status.HIDDEN: "0", Status.PASS: "32", Status.PARTIAL: "33", Status.FAIL: "31", Status.ERROR: "31;1"}


def _colour(text: str, status: Status, enabled: bool) -> str:
    return f"\x1b[{_COLOURS[status]}m{text}\x1b[0m" if enabled else text


def render(result: GradeResult, *, colour: bool = False, verbose: bool = False, width: int = 100) -> str:
    lines: list[str] = []
    name_w = max([4] + [len(c.id) for c in result.cases])
    t = shown  # student-made text (names, compiler messages) never carries an escape sequence to the terminal
    lines.append(f"shadergrade: {t(result.submission)} against `{result.assignment}`")
    lines.append("")
    header = f"{'case':<{name_w}}  {'status':<7}  {'match':>7}  {'points':>11}  reason"
    lines.append(header)
    lines.append("-" * min(width, len(header) + 40))
    for c in result.cases:
        match = "—" if c.status in (Status.ERROR, Status.HIDDEN) else f"{100 * c.match_fraction:.1f}%"
        pts = "" if c.status is Status.HIDDEN else f"{points(c.points)}/{points(c.max_points)}"
        words = reason_words(c)
        reason = t(words) if len(words) < width else t(words[: width - 1]) + "…"
        label = "—" if c.status is Status.HIDDEN else c.status.label
        lines.append(f"{c.id:<{name_w}}  {_colour(f'{label:<7}', c.status, colour)}  {match:>7}  "
                     f"{pts:>11}  {reason}")
    lines.append("-" * min(width, len(header) + 40))
    verdict = "PASSED" if result.passed else "NOT PASSED"
    lines.append(f"total: {points(result.points)}/{points(result.max_points)} points ({100 * result.score:.1f} %), "
                 f"{verdict} (passing score {100 * result.passing_score:.0f} %)")
    story = story_words(result)
    if story:
        lines += ["", "what it looks like:", *(f"  {t(s)}" for s in story)]
    if result.errors:
        lines.append("")
        lines.append("errors:")
        for e in result.errors:
            where = f"{e.file}:{e.line}" if e.line else e.file
            lines.append(f"  {t(where)}: {t(e.message)}")
    if result.warnings:
        lines.append("")
        lines.append("warnings (likely bugs):")
        for w in result.warnings:
            where = f"{w.file}:{w.line}" if w.line else w.file
            lines.append(f"  {t(where)}: {t(w.message)}")
    told = [f"  {c.id}: {t(m)}" for c in result.cases if c.details and (verbose or c.status is not Status.PASS)
            for m in dict.fromkeys(detail_words(c, diagnosis=False))]  # the mistakes are summed up above
    if told:  # a section is printed only with something in it
        lines += ["", "details:", *told]
    if result.notes:
        lines += ["", "notes:"] + [f"  {t(n)}" for n in result.notes]
    if result.bindings and verbose:
        renamed = ", ".join(f"{b.role}={t(b.name)}" + (f" ({b.type})" if b.adapted else "")
                            for b in result.bindings if b.alias or b.adapted)
        lines += ["", f"bound: {renamed}" if renamed else "bound: canonical names only"]
    return "\n".join(lines) + "\n"


def print_result(result: GradeResult, stream: TextIO | None = None, *, verbose: bool = False,
                 inert: bool = False) -> None:
    """`inert`: on GitHub Actions, where a line of output can be a workflow command."""
    stream = stream or sys.stdout
    colour = stream.isatty() and os.environ.get("NO_COLOR") is None
    text = render(result, colour=colour, verbose=verbose)
    if inert:
        from .runner import inert as make_inert

        text = make_inert(text)
    stream.write(text)
