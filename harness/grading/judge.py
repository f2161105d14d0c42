"""What a case's frames say: from the student's and the references' frames to a result.

`judge_case(inputs, rules)` runs the steps in order: the accepted variant the student matches
best, the terms, the verdict, the story (no lighting shows, or a known mistake), the explanation,
the result. Its `CaseInputs` come from the session (grading/session.py `Session.case_inputs`):
the student's frames, and the references as a `References`, which hands out the default's and
the variants' renders, their term renders and the known mistakes' renders, each made the first
time a step asks for it (a passing case never makes a mistake's). Nothing here renders, caches,
times or touches GL: a test hands `judge_case` frames in a dict, and each step is tested alone.
Fitting (diagnosis/fitting.py) is the optional second fetch, grading/run.py's.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Literal, Protocol

import numpy as np

from ..contract import BindingPlan
from ..diagnosis import describe, fitting
from ..diagnosis import rules as diagnose_rules
from ..diagnosis.catalogue import Mistake
from ..frame import Frame, Look, flat_look, is_shared
from ..reference import Variant
from ..results import CaseResult, Diagnosis, Phrase, Status, TermResult, phrase
from ..scene import CreditSpec, SceneSpec
from . import compare as cmp
from . import phrases, score
from .compare import Comparison, Deferred


@dataclass(frozen=True)
class Rules:
    """How a scene's frames are compared and credited: the assignment's, for this scene."""

    tolerance: float  # 8-bit units, per channel
    silhouette: bool  # excuse coverage differences along the outline
    credit: CreditSpec


class References(Protocol):
    """A case's reference renders, each fetched on first ask (then kept)."""

    def full(self, variant: Variant) -> Frame:
        """The variant's full render (the default's comes with its term renders)."""

    def terms(self, variant: Variant) -> Sequence[Frame]:
        """The variant's term renders, in the order of `CaseInputs.terms`."""

    def mistakes(self, variant: Variant, mistakes: Sequence[Mistake]) -> Sequence[Frame | Deferred]:
        """The known mistakes' full renders (all asked for at once), each maybe still unread: only
        ever matched against the student's with diagnosis's floor (compare.py `Deferred`)."""


@dataclass(frozen=True)
class CaseInputs:
    """Everything judging one case reads: what the session resolved for it."""

    scene: SceneSpec
    frame: Frame  # the student's full render
    term_frames: tuple[Frame, ...]  # the student's term renders, in the order of `terms`
    variants: tuple[Variant, ...]  # accepted, the default first
    terms: tuple[str, ...]  # the term checks, () when off
    plan: BindingPlan  # how the student's names bind
    mistakes: tuple[Mistake, ...]  # the assignment's catalogue
    references: References


@dataclass(frozen=True)
class Judged:
    """A case's result (no timing), and what fitting, the optional second step, starts from."""

    result: CaseResult
    variant: Variant  # the accepted variant the student matched best
    reference: Frame  # its full render
    terms: tuple[TermResult, ...]
    suspected: bool  # a failing case some known story may explain: worth fitting


def judge_case(inputs: CaseInputs, rules: Rules) -> Judged:
    """The case's verdict, story and explanation from its frames."""
    frame, term_frames, refs = inputs.frame, inputs.term_frames, inputs.references
    ref_frame = refs.full(inputs.variants[0])
    full, k = compare_full(frame, ref_frame, rules), 0
    if full.matched < full.pixels and len(inputs.variants) > 1:
        candidates = [ref_frame, *(refs.full(v) for v in inputs.variants[1:])]
        k, full = best_variant(frame, full, candidates, rules)
        ref_frame = candidates[k]
    variant = inputs.variants[k]
    ref_terms = refs.terms(variant)
    terms = term_results(inputs.terms, term_frames, ref_terms, rules)
    unlike = unlike_terms(frame, term_frames, ref_frame, ref_terms, rules)
    credit, status = verdict(full, terms, rules, unlike)
    if status is not Status.PASS and _flat_against_lit(frame, ref_frame, rules):
        credit, status = 0.0, Status.FAIL  # black or one colour: whatever share of pixels it matches, no lighting
    unlit = no_lighting(frame, ref_frame, status, terms, inputs.plan, rules, unlike)
    suspected = suspects(inputs.mistakes, status, terms, unlit)
    unset = _missing_from_unset(terms, inputs.plan)
    if unset is not None:  # a term that reads a name nothing sets is 0: no render tells it from one left out
        suspected = ()
    found = diagnosis(frame, ref_frame, suspected, _mistake_frames(frame, refs, variant, inputs.variants, suspected,
                                                                   rules), terms, rules)
    scene = inputs.scene
    why, details = explanation(full, terms, status, inputs.plan, rules, unlit, unlike,
                               places_with_matrices=unlit is not None and not scene.matrices_are_identity())
    # what differs, in the picture's terms (terms that add up to less than the full render: which one)
    if status is not Status.PASS and unlit is None and (unlike is None or unlike.kind == "brighter"):
        details = (*details, *described(frame, ref_frame, terms, term_frames, ref_terms, scene, rules))
        fed = describe.fed_elsewhere(terms, frame, term_frames, ref_terms, tolerance=rules.tolerance) if terms else ()
        if fed:  # in the full render, but fed by another term's input: not missing
            details = (*details, *(phrase("term-fed-elsewhere", term=t) for t in fed))
            if why.kind == "terms-wrong" and why.get("missing") and set(why.get("terms")) <= set(fed):
                why = phrase("terms-wrong", terms=why.get("terms"), missing=False, fraction=why.get("fraction"))
    if unset is not None and unlit is None and why.kind == "terms-wrong" and why.get("missing"):
        why = phrase("missing-unset", terms=why.get("terms"), names=unset, fraction=why.get("fraction"))
    result = case_result(scene, credit=credit, status=status, full=full, variant=variant, terms=terms, why=why,
                         details=details, found=found)
    return Judged(result, variant, ref_frame, terms, bool(suspected))


def described(frame: Frame, reference: Frame, terms: tuple[TermResult, ...], term_frames: Sequence[Frame],
              ref_terms: Sequence[Frame], scene: SceneSpec, rules: Rules) -> tuple[Phrase, ...]:
    """What differs in the wrong terms (or, without term checks, in the render), from the pictures."""
    if terms:
        return describe.describe(terms, term_frames, ref_terms, shininess=scene.material.shininess,
                                 tolerance=rules.tolerance)
    return describe.describe_render(frame, reference, tolerance=rules.tolerance)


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
    matching, k, best = cmp.Matching.of(frame, tolerance=rules.tolerance), 0, 0.0
    for i, r in enumerate(references):  # a frame below the best so far is only told to be below it
        f = matching.fraction(r, floor=best)
        if f > best or i == 0:
            k, best = i, f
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


def _missing_from_unset(terms: tuple[TermResult, ...], plan: BindingPlan) -> tuple[str, ...] | None:
    """The names nothing sets (they read 0), where every wrong term is missing altogether: such a
    term may be in the code, multiplied by one of them."""
    wrong = [t for t in terms if t.exercised and t.status is not Status.PASS]
    names = tuple(u.name for u in plan.unbound if u.why == "unknown")
    return names if names and wrong and all(not t.present for t in wrong) else None


def _flat_against_lit(frame: Frame, reference: Frame, rules: Rules) -> bool:
    """The student's render is empty or one colour where the reference's is not: it earns no
    lighting points, though a dark scene's black may match most of its pixels."""
    return flat_look(frame, tolerance=rules.tolerance) is not None and flat_look(reference,
                                                                                tolerance=rules.tolerance) is None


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


def _mistake_frames(frame: Frame, refs: References, variant: Variant, variants: Sequence[Variant],
                    suspected: tuple[Mistake, ...], rules: Rules) -> Sequence[Frame | Deferred]:
    """The suspected mistakes' renders with the variant's open choices. Where the assignment accepts
    both stages (LearnOpenGL's Gouraud exercise), each mistake as lit in either, the one nearer the
    student's render: a wrong render is no evidence of where it was lit."""
    if not suspected:
        return ()
    frames = list(refs.mistakes(variant, suspected))
    for stage in dict.fromkeys(v.stage for v in variants if v.stage != variant.stage):
        other = refs.mistakes(replace(variant, stage=stage), suspected)
        # below MIN_MATCH, neither is ever named: which of them is kept is of no consequence
        near = cmp.match_fractions(frame, [*frames, *other], tolerance=rules.tolerance, nan_matches_nan=True,
                                   floor=diagnose_rules.MIN_MATCH)
        n = len(frames)
        frames = [b if near[n + i] > near[i] else a for i, (a, b) in enumerate(zip(frames, other, strict=True))]
    return frames


def diagnosis(frame: Frame, reference: Frame, suspected: tuple[Mistake, ...],
              mistake_frames: Sequence[Frame | Deferred],
              terms: tuple[TermResult, ...], rules: Rules) -> tuple[Diagnosis, ...]:
    """The known mistakes the student's render looks like more than it looks like the reference."""
    if not suspected:
        return ()
    # like against like: exact matches for the reference and the mistakes alike
    matching = cmp.Matching.of(frame, tolerance=rules.tolerance)
    m_ref = matching.fraction(reference, nan_matches_nan=True)
    # a mistake's render below the bar is never named: it is only told to be below it
    bar = diagnose_rules.bar(m_ref)
    m_mistakes = [matching.fraction(f, floor=bar, nan_matches_nan=True) for f in mistake_frames]
    return diagnose_rules.diagnose_case(m_ref, zip(suspected, m_mistakes, strict=True), terms)


def fitted(frame: Frame, reference: Frame, candidates: Sequence[fitting.Candidate],
           candidate_frames: Sequence[Frame | Deferred],
           scene: SceneSpec, mistakes: tuple[Mistake, ...], terms: tuple[TermResult, ...], rules: Rules
           ) -> tuple[Diagnosis, ...]:
    """The inputs the student's render behaves as if fixed, with the value (diagnosis/fitting.py)."""
    matching = cmp.Matching.of(frame, tolerance=rules.tolerance)
    m_ref = matching.fraction(reference, nan_matches_nan=True)
    bar = diagnose_rules.bar(m_ref)  # as in `diagnosis`
    ms = [matching.fraction(f, floor=bar, nan_matches_nan=True) for f in candidate_frames]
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
                found: tuple[Diagnosis, ...], elapsed_s: float = 0.0) -> CaseResult:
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


def pictures(inputs: CaseInputs, judged: Judged, rules: Rules) -> dict[str, np.ndarray]:
    """The student's render, the reference's and their difference (u8 RGB), for the report: the
    difference shows exactly the pixels that cost points, none where the render matches well
    enough for full marks. A term check that cost points adds its own three, as `TERM.student`,
    `TERM.reference` and `TERM.diff`."""
    costs = score.curve(judged.result.match_fraction, rules.credit) < score.FULL
    diff = cmp.diff_heatmap(inputs.frame, judged.reference, tolerance=rules.tolerance, silhouette=rules.silhouette,
                            costs=costs)
    out = {"student": inputs.frame.to_u8(), "reference": judged.reference.to_u8(), "diff": diff}
    ref_terms = inputs.references.terms(judged.variant) if judged.terms else ()
    for t, st, rt in zip(judged.terms, inputs.term_frames, ref_terms, strict=False):
        if t.exercised and t.credit < score.FULL:
            out[f"{t.term}.student"], out[f"{t.term}.reference"] = st.to_u8(), rt.to_u8()
            out[f"{t.term}.diff"] = cmp.diff_heatmap(st, rt, tolerance=rules.tolerance, silhouette=rules.silhouette)
    return out
