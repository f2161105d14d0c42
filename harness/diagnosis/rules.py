"""Diagnosis: which known mistake explains a failing case? Pure functions over comparisons.

For a case below full credit, the student's frame is compared with the render of every mistake
the assignment counts. A mistake is named when its render matches the student's clearly better
than the reference does:

- it matches at least MIN_MATCH of the pixels, and at least MARGIN more than the reference;
- its confidence, the share of the pixels that differ from the reference which it explains,
  (m_mistake - m_reference) / (1 - m_reference), is at least MIN_CONFIDENCE;
- it changes a term that the term checks found wrong (when they found one), so that the
  diagnosis and the per-term verdicts never contradict each other.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable
from dataclasses import replace

from ..contract import BindingPlan
from ..frame import Look
from ..results import CaseResult, Diagnosis, Status, TermResult
from .catalogue import Mistake

MIN_MATCH = 0.90
MARGIN = 0.01
MIN_CONFIDENCE = 0.5
MAX_PER_CASE = 2


def shows_no_lighting(look: Look | None, ref_look: Look | None, terms: tuple[TermResult, ...],
                      plan: BindingPlan) -> bool:
    """The student's render shows no lighting where the reference does, so that no known mistake
    is the likely story (and none is named): nothing drawn; no term that depends on the light
    present; or one flat colour while something the shader reads is left unset (a name nothing
    sets, a flag, a sampler's placeholder, no normal). A flat render with nothing unset is left to
    diagnosis: a light used as a direction lights a plane evenly. `look`s from frame.flat_look."""
    if look is not None and ref_look is not None and ref_look.kind == look.kind:
        return False  # the reference is as flat: nothing to explain
    if look is not None and look.kind == "empty":
        return True
    lit = [t for t in terms if t.exercised and t.term != "ambient"]
    if lit and not any(t.present for t in lit):
        return True
    unset = plan.unbound or any(not s.textured for s in plan.samplers) \
        or "vNormal" not in {b.role for b in plan.attributes}
    return look is not None and bool(unset)


def wrong_terms(terms: tuple[TermResult, ...]) -> set[str]:
    return {t.term for t in terms if t.exercised and t.status is not Status.PASS}


def confidence(m_ref: float, m: float, changes: Iterable[str], wrong: set[str]) -> float | None:
    """The confidence of a story whose render matches `m` of the student's pixels (the reference
    `m_ref`) and which changes the terms `changes`; None when it does not clear the bar."""
    if m < MIN_MATCH or m - m_ref < MARGIN or (wrong and not wrong & set(changes)):
        return None
    c = (m - m_ref) / (1.0 - m_ref) if m_ref < 1 else 0.0
    return min(c, 1.0) if c >= MIN_CONFIDENCE else None


def bar(m_ref: float) -> float:
    """A fraction below which no story is named against a reference that matches `m_ref`: MIN_MATCH,
    MARGIN above `m_ref`, and the confidence's MIN_CONFIDENCE, which asks for (1 + m_ref) / 2 at
    MIN_CONFIDENCE = 0.5. Held a little low (1e-9, far beyond float64's rounding), so a fraction
    below it fails `confidence` by its own arithmetic: what ranks candidates against it need
    only tell those below it that they are."""
    return max(MIN_MATCH, m_ref + MARGIN, m_ref + MIN_CONFIDENCE * (1.0 - m_ref)) - 1e-9


def candidates(mistakes: tuple[Mistake, ...], terms: tuple[TermResult, ...]) -> tuple[Mistake, ...]:
    """The mistakes worth rendering for a case: those that change a term found wrong (if any was)."""
    wrong = wrong_terms(terms)
    return tuple(m for m in mistakes if not wrong or wrong & set(m.terms))


def diagnose_case(m_ref: float, candidates: Iterable[tuple[Mistake, float]],
                  terms: tuple[TermResult, ...]) -> tuple[Diagnosis, ...]:
    """`m_ref` and each candidate's number: the fraction of pixels the student's render shares with
    the reference's and with the mistake's render, counted the same way."""
    wrong = wrong_terms(terms)
    found = []
    for mistake, m in candidates:
        c = confidence(m_ref, m, mistake.terms, wrong)
        if c is not None:
            found.append(Diagnosis(mistake.id, mistake.title, mistake.hint, round(c, 3), round(m, 4)))
    found.sort(key=lambda d: (-d.match_fraction, -d.confidence))
    return keep(found)


TIE = 0.005  # diagnoses this close to a case's best are equally good explanations


def keep(ordered: list[Diagnosis]) -> tuple[Diagnosis, ...]:
    """The best MAX_PER_CASE, and every other one tied with the best: `reconcile` chooses among
    those by the rest of the submission, then keeps MAX_PER_CASE."""
    if not ordered:
        return ()
    best = ordered[0].match_fraction
    return tuple(d for i, d in enumerate(ordered) if i < MAX_PER_CASE or d.match_fraction >= best - TIE)


def _leaders(case: CaseResult) -> tuple[Diagnosis, ...]:
    if not case.diagnosis:
        return ()
    best = case.diagnosis[0].match_fraction
    return tuple(d for d in case.diagnosis if d.match_fraction >= best - TIE)


def reconcile(cases: tuple[CaseResult, ...]) -> tuple[CaseResult, ...]:
    """Break ties between equally good diagnoses by what the rest of the submission shows.

    A missing highlight and a highlight mirrored off the visible surface look the same on one
    scene; the mistake that explains more scenes of the submission is the likelier one.
    """
    # a visible case counts the visible cases' votes only: what a student reads of it says nothing
    # of the hidden scenes
    votes = Counter(d.mistake for c in cases for d in _leaders(c))
    shown = Counter(d.mistake for c in cases if not c.hidden for d in _leaders(c))
    out = []
    for case in cases:
        leaders = _leaders(case)
        count = votes if case.hidden else shown
        ordered = (tuple(sorted(leaders, key=lambda d: -count[d.mistake])) + case.diagnosis[len(leaders):]
                   )[:MAX_PER_CASE]
        out.append(case if ordered == case.diagnosis else replace(case, diagnosis=ordered))  # words follow
    return tuple(out)

