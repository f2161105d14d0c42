"""The scene x mistake matrix of `shadergrade validate`, as a table or as JSON."""

from __future__ import annotations

import json
from typing import Any

from ..diagnosis.catalogue import MINOR_COST
from ..quality.validate import SCHEMA, Validation


def as_dict(v: Validation) -> dict[str, Any]:
    scenes = [s.id for s in v.assignment.scenes]
    return {
        "schema": SCHEMA,
        "assignment": v.assignment.id,
        "passing_score": v.assignment.spec.passing_score,
        "reference_score": round(v.reference.score, 6),
        "scenes": scenes,
        "ok": v.ok,
        "mistakes": [{
            "id": r.mistake.id, "title": r.mistake.title, "score": round(r.result.score, 6), "caught": r.caught,
            "minor": r.mistake.minor,
            "scenes": {s: round(r.credit(s), 4) for s in scenes},
            "caught_by": [s for s in scenes if r.credit(s) < 1.0 - 1e-9],
        } for r in v.rows],
        # counted mistakes no scene of this set-up can show (their render is the reference's)
        "cannot_show": [{"id": b.mistake.id, "title": b.mistake.title, "reason": b.reason}
                        for b in v.assignment.blind_spots],
    }


def dumps(v: Validation) -> str:
    return json.dumps(as_dict(v), indent=2)


def render(v: Validation) -> str:
    scenes = [s.id for s in v.assignment.scenes]
    cols = [s.split("-")[0] if s.split("-")[0].isdigit() else s[:6] for s in scenes]
    name_w = max([len("reference")] + [len(r.mistake.id) for r in v.rows])
    lines = [f"shadergrade validate: `{v.assignment.id}` ({len(scenes)} scenes, {len(v.rows)} known mistakes; "
             f"cells are the credit each scene gives, a mistake is caught below the passing score "
             f"{100 * v.assignment.spec.passing_score:.0f} %, a minor one when it costs "
             f"{100 * MINOR_COST:.0f} % of the points)", ""]
    head = f"{'':<{name_w}}  " + " ".join(f"{c:>6}" for c in cols) + "   total  verdict"
    lines += [head, "-" * len(head)]

    def row(name: str, credits: list[float], total: float, verdict: str) -> str:
        cells = " ".join(f"{'·' if c >= 1.0 - 1e-9 else f'{100 * c:.0f}%':>6}" for c in credits)
        return f"{name:<{name_w}}  {cells}  {100 * total:5.1f}%  {verdict}"

    ref_credits = [c.points / c.max_points for c in v.reference.cases]
    lines.append(row("reference", ref_credits, v.reference.score,
                     "ok (100 %)" if v.reference.score >= 1 - 1e-9 else "NOT 100 %: a scene or reference bug"))
    for r in v.rows:
        verdict = "caught" if r.caught else "NOT CAUGHT: add a scene that shows it"
        lines.append(row(r.mistake.id, [r.credit(s) for s in scenes], r.result.score,
                         f"{verdict} (minor)" if r.mistake.minor else verdict))
    lines.append("")
    lines.append("· = full credit (the scene does not show the mistake). Scenes: " +
                 ", ".join(f"{c} {s}" for c, s in zip(cols, scenes, strict=True)))
    missed = [r.mistake.id for r in v.rows if not r.caught]
    lines.append("all known mistakes are caught" if not missed else f"not caught: {', '.join(missed)}")
    if v.assignment.blind_spots:
        lines += ["", "this set-up cannot show (the render equals the reference's whatever the scenes; not graded "
                      "and not diagnosed):"]
        lines += [f"  {b.mistake.id}: {b.reason}" for b in v.assignment.blind_spots]
    return "\n".join(lines) + "\n"
