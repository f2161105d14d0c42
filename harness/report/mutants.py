"""`shadergrade validate --mutants`: what the assignment's scenes make of its reference's mutants,
as a table or as the `mutants` part of validate's JSON."""

from __future__ import annotations

from collections import Counter
from typing import Any

from ..quality.probes import FIELDS
from ..quality.validate import KILL_TARGET, MutantRow, MutationAnalysis


def _row(r: MutantRow) -> dict[str, Any]:
    return {"id": r.mutant.id, "kind": r.mutant.kind, "stage": r.mutant.stage, "line": r.mutant.line,
            "before": r.mutant.before, "after": r.mutant.after,
            "score": None if r.score is None else round(r.score, 6), "where": r.where, "fix": r.fix}


def as_dict(m: MutationAnalysis) -> dict[str, Any]:
    return {
        "generated": len(m.rows), "stillborn": m.count("stillborn"), "equivalent": m.count("equivalent"),
        "blind": m.count("blind"), "killed": m.count("killed"), "kill_rate": round(m.kill_rate, 6),
        "target": KILL_TARGET, "ok": m.ok, "probes": m.probes, "fixed": m.fixed,
        "constant_in_scenes": list(m.constant),
        "survived": [_row(r) for r in m.of("survived")],
        "blind_spots": dict(Counter(r.fix for r in m.of("blind"))),  # held group -> mutants it hides
        "equivalents": [_row(r) for r in m.of("equivalent")],
        "by_kind": {k: dict(Counter(r.outcome for r in m.rows if r.mutant.kind == k))
                    for k in dict.fromkeys(r.mutant.kind for r in m.rows)},
    }


def render(m: MutationAnalysis) -> str:
    k, s = m.count("killed"), m.count("survived")
    lines = [
        f"mutants of the `{m.assignment.id}` reference: {len(m.rows)} generated, {m.count('stillborn')} do not "
        f"compile, {m.count('equivalent')} equivalent, {m.count('blind')} blind, {k} killed, {s} survived",
        f"killed {k} of {k + s} that the scenes could show ({100 * m.kill_rate:.1f} %; target "
        f"{100 * KILL_TARGET:.0f} %): " + ("ok" if m.ok else "NOT ENOUGH: add the scenes suggested below"),
        f"(killed: scores below the passing score; probes: {m.probes} variations of the scenes, holding what the "
        f"assignment fixes: {', '.join(m.fixed) or 'nothing'})",
        "",
        f"{'kind':<10} {'killed':>7} {'survived':>9} {'blind':>6} {'equiv.':>7} {'no GLSL':>8}",
    ]
    kinds = dict.fromkeys(r.mutant.kind for r in m.rows)
    for kind in kinds:
        c = Counter(r.outcome for r in m.rows if r.mutant.kind == kind)
        lines.append(f"{kind:<10} {c['killed']:>7} {c['survived']:>9} {c['blind']:>6} {c['equivalent']:>7} "
                     f"{c['stillborn']:>8}")
    if s:
        lines += ["", "survivors (they pass; the scene change that shows each):"]
        lines += [f"  {r.mutant.description}  [{100 * (r.score or 0):.1f} %]\n      add: {r.fix}"
                  for r in m.of("survived")]
    blind = Counter(r.fix for r in m.of("blind"))
    if blind:
        why = {FIELDS[f]: reason for f, reason in m.fixed.items()}
        lines += ["", "blind spots (only what the assignment fixes would show them):"]
        lines += [f"  {group}: {n} mutant{'s' * (n != 1)}; fixed because {why.get(group, '?')}"
                  for group, n in blind.most_common()]
    if m.count("equivalent"):
        lines += ["", "equivalent (no probe shows a difference: an accepted variant, or no visible change):"]
        lines += [f"  {r.mutant.description}" for r in m.of("equivalent")]
    return "\n".join(lines) + "\n"
