"""shadergrade: grade GLSL lighting shaders against reference renders.

The public API is `grade` and `grade_class` (api.py) and the result model they return
(results.py: `GradeResult`, `CaseResult`, `BatchRow`). Everything is read on first use: importing
shadergrade costs nothing a grade does not need.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from . import dataclass_code

dataclass_code.install()  # before any of our data classes is made: their methods come compiled

if TYPE_CHECKING:
    from .api import grade, grade_class
    from .results import BatchRow, CaseResult, GradeResult

__all__ = ["__version__", "grade", "grade_class", "GradeResult", "CaseResult", "BatchRow"]


def __getattr__(name: str) -> Any:
    if name == "__version__":
        from .version import tool_version

        return tool_version()
    if name in ("grade", "grade_class"):
        from . import api

        return getattr(api, name)
    if name in ("GradeResult", "CaseResult", "BatchRow"):
        from . import results

        return getattr(results, name)
    raise AttributeError(name)
