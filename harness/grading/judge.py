"""What a case's frames say: pure steps from the student's and the references' frames to a result.

grade.grade_case fetches the frames each step needs and runs the steps in order: the accepted
variant the student matches best, the terms, the verdict, the story (no lighting shows, or a
known mistake), the explanation, the result. Nothing here renders, caches or touches GL, so each
step is tested on frames alone.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np

from ..contract import BindingPlan
from ..diagnosis import fitting
from ..diagnosis import rules as diagnose_rules
from ..diagnosis.catalogue import Mistake
from ..frame import Frame, Look, flat_look, is_shared
from ..reference import Variant
from ..results import CaseResult, Diagnosis, Phrase, Status, TermResult
from ..scene import CreditSpec, SceneSpec
from . import compare as cmp
from . import phrases, score
from .compare import Comparison


@dataclass(frozen=True)
class Rules:
    """How a scene's frames are compared and credited: the assignment's, for this scene."""

    tolerance: float  # 8-bit units, per channel
    silhouette: bool  # excuse coverage differences along the outline
    credit: CreditSpec


@dataclass(frozen=True)
class Unlit:
    """The student's render shows no lighting where the reference does."""

    look: Look | None  # empty or one flat colour; None when it is only that no lit term shows


def compare_full(frame: Frame, reference: Frame, rules: Rules) -> Comparison:
    return cmp.compare(frame, reference, tolerance=rules.tolerance, silhouette=rules.silhouette)


def best_variant(frame: Frame, first: Comparison, references: Sequence[Frame], rules: Rules
                 ) -> tuple[int, Comparison]:
    """The index of the accepted variant's render the student's matches best, and that comparison.
    `references[0]` is the default's, already compared as `first`; the others are ranked by exact
    matches and only the best is compared fully. Ties go to the default."""
    fractions = cmp.match_fractions(frame, references, tolerance=rules.tolerance)
    k = max(range(len(references)), key=lambda i: fractions[i])
    if k > 0:
        candidate = compare_full(frame, references[k], rules)
        if candidate.matched > first.matched:
            return k, candidate
    return 0, first


def term_results(terms: tuple[str, ...], student: Sequence[Frame], references: Sequence[Frame], rules: Rules
                 ) -> tuple[TermResult, ...]:
    """Each term's render against the reference's, over the pixels either lights.

    A NaN or Inf the student wrote is in every comparison it shows in, as a pixel that does not
    match: leaving any out (one term's NaN shows in every term render, since 0 x NaN is NaN)
    would let a NaN earn what a wrong colour there does not."""
    out = []
    for term, st, rt in zip(terms, student, references, strict=True):
        ct = cmp.compare(st, rt, tolerance=rules.tolerance, silhouette=rules.silhouette, active_only=True,
                         stats=False)
        lit, present = rt.lights(rules.tolerance), st.lights(rules.tolerance)
        out.append(score.term_result(term, ct, exercised=lit, present=present, credit=rules.credit))
    return tuple(out)


@dataclass(frozen=True)
class Unlike:
    """The student's term renders differ in kind from the student's full render: what a shader
    does only when some terms are switched off (it can tell the term renders apart), which the
    reference's own renders of the scene do not do."""

    kind: Literal["nonfinite", "coverage", "brighter"]
    pixels: int  # beyond what the reference's renders show of the same kind


def unlike_terms(frame: Frame, term_frames: Sequence[Frame], reference: Frame, reference_terms: Sequence[Frame],
                 rules: Rules) -> Unlike | None:
    """Whether the student's term renders are not what the full render is made of, in a way the
    reference's are not either: NaN/Inf only in term renders, pixels drawn or discarded only
    there, or a full render brighter than its terms add up to. Each term render is the same
    program with some coefficients 0, so an honest shader's terms add up to at least its full
    render (more where the total is clamped; a negative term, an unclamped N.L, only makes the
    full render darker)."""
    if not term_frames:
        return None
    limit = max(8, int(0.002 * max(reference.covered_count, frame.covered_count)))
    for kind, count in _UNLIKE_COUNTS:
        excess = count(frame, term_frames, rules.tolerance)
        if excess > limit:  # then only: what the reference shows of the kind is the model's own
            excess -= count(reference, reference_terms, rules.tolerance)
        if excess > limit:
            return Unlike(kind, excess)
    return None


def _nonfinite_only_in_terms(frame: Frame, terms: Sequence[Frame], tolerance: float) -> int:
    if all(is_shared(t.nonfinite) for t in terms):
        return 0
    return int(np.count_nonzero(np.logical_or.reduce([t.nonfinite for t in terms]) & ~frame.nonfinite))


def _coverage_unlike(frame: Frame, terms: Sequence[Frame], tolerance: float) -> int:
    if all(np.array_equal(t.covered, frame.covered) for t in terms):
        return 0
    return int(np.count_nonzero(np.logical_or.reduce([t.covered != frame.covered for t in terms])))


def _brighter_than_terms(frame: Frame, terms: Sequence[Frame], tolerance: float) -> int:
    if frame.box is None:
        return 0
    top, bottom, left, right = frame.box
    inside = (slice(top, bottom), slice(left, right))
    total = np.zeros((3, bottom - top, right - left), np.uint16)
    valid = frame.valid[inside].copy()
    for t in terms:
        total += t.planes[(slice(None), *inside)]
        valid &= t.valid[inside]
    # each 8-bit value is rounded once: the terms' sum may fall short of the total by 1.5 steps
    over = frame.planes[(slice(None), *inside)] > np.minimum(total, 255) + (int(tolerance) + 2)
    return int(np.count_nonzero(valid & (over[0] | over[1] | over[2])))


_Count = Callable[[Frame, Sequence[Frame], float], int]
_UNLIKE_COUNTS: tuple[tuple[Literal["nonfinite", "coverage", "brighter"], _Count], ...] = (
    ("nonfinite", _nonfinite_only_in_terms), ("coverage", _coverage_unlike), ("brighter", _brighter_than_terms))


def verdict(full: Comparison, terms: tuple[TermResult, ...], rules: Rules, unlike: Unlike | None = None
            ) -> tuple[float, Status]:
    """The case's credit (0 to 1) and status: with term renders unlike the full render, no more
    than the full render alone earns (the terms cannot be believed)."""
    credit = score.case_credit(full, terms, rules.credit)
    if unlike is not None:
        credit = min(credit, score.curve(full.match_fraction, rules.credit))
    return credit, score.status_for(credit)


def no_lighting(frame: Frame, reference: Frame, status: Status, terms: tuple[TermResult, ...],
                plan: BindingPlan, rules: Rules, unlike: Unlike | None = None) -> Unlit | None:
    """Unlit when a case that does not pass shows no lighting where the reference does (from the
    full render alone when the term renders are unlike it)."""
    if status is Status.PASS:
        return None
    look = flat_look(frame, tolerance=rules.tolerance)
    ref_look = flat_look(reference, tolerance=rules.tolerance) if look else None
    shown = () if unlike is not None else terms
    return Unlit(look) if diagnose_rules.shows_no_lighting(look, ref_look, shown, plan) else None


def suspects(mistakes: tuple[Mistake, ...], status: Status, terms: tuple[TermResult, ...],
             unlit: Unlit | None) -> tuple[Mistake, ...]:
    """The known mistakes whose renders are worth comparing with: none for a case that passes or
    shows no lighting (no known mistake is the story then)."""
    if status is Status.PASS or unlit is not None:
        return ()
    return diagnose_rules.candidates(mistakes, terms)


def diagnosis(frame: Frame, reference: Frame, suspected: tuple[Mistake, ...], mistake_frames: Sequence[Frame],
              terms: tuple[TermResult, ...], rules: Rules) -> tuple[Diagnosis, ...]:
    """The known mistakes the student's render looks like more than it looks like the reference."""
    if not suspected:
        return ()
    # like against like: exact matches for the reference and the mistakes alike
    m_ref, *m_mistakes = cmp.match_fractions(frame, [reference, *mistake_frames], tolerance=rules.tolerance,
                                             nan_matches_nan=True)
    return diagnose_rules.diagnose_case(m_ref, zip(suspected, m_mistakes, strict=True), terms)


def fitted(frame: Frame, reference: Frame, candidates: Sequence[fitting.Candidate], candidate_frames: Sequence[Frame],
           scene: SceneSpec, mistakes: tuple[Mistake, ...], terms: tuple[TermResult, ...], rules: Rules
           ) -> tuple[Diagnosis, ...]:
    """The inputs the student's render behaves as if fixed, with the value (diagnosis/fitting.py)."""
    m_ref, *ms = cmp.match_fractions(frame, [reference, *candidate_frames], tolerance=rules.tolerance,
                                     nan_matches_nan=True)
    return fitting.diagnose_fits(m_ref, list(zip(candidates, ms, strict=True)), scene, mistakes, terms)


def explanation(full: Comparison, terms: tuple[TermResult, ...], status: Status, plan: BindingPlan,
                rules: Rules, unlit: Unlit | None, unlike: Unlike | None = None, *, places_with_matrices: bool
                ) -> tuple[Phrase, tuple[Phrase, ...]]:
    """(the reason, the further messages), as data."""
    why, details = phrases.case_phrases(full, terms, status, bound_roles=plan.roles(), tolerance=rules.tolerance)
    if unlit is not None and not phrases.mostly_nonfinite(full):  # say what keeps the lighting from showing
        why, extra = phrases.unlit_phrases(unlit.look, plan, places_with_matrices=places_with_matrices)
        details = (*extra, *details)
    if unlike is not None:
        if status is not Status.PASS and not phrases.mostly_nonfinite(full):
            why = phrases.unlike_reason(unlike.kind, full.match_fraction)
        details = (phrases.unlike_phrase(unlike.kind, unlike.pixels), *details)
    return why, details


def case_result(scene: SceneSpec, *, credit: float, status: Status, full: Comparison, variant: Variant,
                terms: tuple[TermResult, ...], why: Phrase, details: tuple[Phrase, ...],
                found: tuple[Diagnosis, ...], elapsed_s: float) -> CaseResult:
    # what is reported is what the JSON holds (6 digits), so the model reads back from it unchanged
    return CaseResult(
        id=scene.id, title=scene.title, status=status, points=round(scene.points * credit, 4),
        max_points=scene.points, hidden=scene.hidden, match_fraction=round(full.match_fraction, 6),
        pixels=full.pixels, coverage_errors=full.coverage_errors, nonfinite_pixels=full.nonfinite,
        mean_abs_error=round(full.mean_abs_error, 6), max_abs_error=full.max_abs_error, rmse=round(full.rmse, 6),
        worst_pixel=full.worst, variant=variant.name,
        terms=tuple(replace(t, match_fraction=round(t.match_fraction, 6), credit=round(t.credit, 6)) for t in terms),
        why=why, details=details, diagnosis=found, elapsed_s=round(elapsed_s, 6),
    )


def pictures(frame: Frame, reference: Frame, rules: Rules) -> dict[str, np.ndarray]:
    """The student's render, the reference's and their difference (u8 RGB), for the report: the
    difference shows exactly the pixels scored as wrong."""
    diff = cmp.diff_heatmap(frame, reference, tolerance=rules.tolerance, silhouette=rules.silhouette)
    return {"student": frame.to_u8(), "reference": reference.to_u8(), "diff": diff}
