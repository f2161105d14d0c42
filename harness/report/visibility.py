"""When Gradescope shows students the hidden scenes' tests and the total (report/gradescope.py has
the spec's rules): the setting, checked. Light on purpose: the CLI builds its options from it."""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError

HIDDEN_TESTS = ("after_due_date", "after_published", "hidden")  # when the hidden scenes' tests are shown
TOTALS = ("after_due_date", "after_published", "visible")  # when the total is
WHEN = {"after_due_date": "after the due date", "after_published": "when the grades are published"}


@dataclass(frozen=True)
class Visibility:
    hidden_tests: str = "after_due_date"
    total: str | None = None  # None: as the hidden tests, or after_published where they stay hidden

    def __post_init__(self) -> None:
        if self.hidden_tests not in HIDDEN_TESTS:
            raise InputError(f"hidden tests' visibility {self.hidden_tests!r}: give one of {', '.join(HIDDEN_TESTS)}")
        if self.total is not None and self.total not in TOTALS:
            raise InputError(f"the total's visibility {self.total!r}: give one of {', '.join(TOTALS)}")
        if self.total == "visible" and self.hidden_tests != "hidden":
            raise InputError(f"the total cannot be visible while the hidden scenes' tests are {self.hidden_tests}: "
                             "Gradescope withholds the total until every test is shown",
                             hint="give the hidden tests 'hidden' (the total then shows the hidden scenes' points "
                                  "to anyone who subtracts), or the total 'after_due_date' or 'after_published'")

    def when_total(self) -> str:
        """When the total is shown, while hidden points exist: the later of the total's own
        setting and the hidden tests' (which withhold it too, unless they stay `hidden`)."""
        withheld = "visible" if self.hidden_tests == "hidden" else self.hidden_tests
        own = self.total or ("after_published" if self.hidden_tests == "hidden" else self.hidden_tests)
        return max(own, withheld, key=("visible", "after_due_date", "after_published").index)


DEFAULT = Visibility()
