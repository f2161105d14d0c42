"""From comparisons to credit. Pure functions; the numbers are in docs/grading.md."""

from __future__ import annotations

from ..results import Status, TermResult
from ..scene import CreditSpec
from .compare import Comparison

FULL = 1.0 - 1e-9


def curve(match_fraction: float, credit: CreditSpec) -> float:
    """0 at or below `zero`, 1 at or above `full`, linear between."""
    if match_fraction >= credit.full:
        return 1.0
    if match_fraction <= credit.zero:
        return 0.0
    return (match_fraction - credit.zero) / (credit.full - credit.zero)


def status_for(credit: float) -> Status:
    if credit >= FULL:
        return Status.PASS
    return Status.FAIL if credit <= 0 else Status.PARTIAL


def term_result(term: str, comparison: Comparison, *, exercised: bool, present: bool,
                credit: CreditSpec) -> TermResult:
    c = curve(comparison.match_fraction, credit) if exercised else 1.0
    return TermResult(term, exercised, present, comparison.match_fraction, c, status_for(c))


def case_credit(full: Comparison, terms: tuple[TermResult, ...], credit: CreditSpec) -> float:
    """The full render's credit, blended with the mean of the exercised terms' credits.

    A case earns all its points only when the full render and every term match; a student with
    one term wrong keeps the credit of the terms that are right.
    """
    full_credit = curve(full.match_fraction, credit)
    exercised = [t.credit for t in terms if t.exercised]
    if not exercised:
        return full_credit
    w = credit.term_weight
    blended = (1 - w) * full_credit + w * sum(exercised) / len(exercised)
    return 1.0 if full_credit >= FULL and min(exercised) >= FULL else min(blended, 1.0 - 1e-6)
