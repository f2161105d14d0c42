"""The versioned JSON result (schema shadergrade.grade/1)."""

from __future__ import annotations

import json
from functools import lru_cache
from typing import Any

from ..results import GradeResult, to_dict


@lru_cache(maxsize=1)
def tool_version() -> str:
    from .. import __version__  # importlib.metadata: slow to import, so read once and late

    return str(__version__)


def as_dict(result: GradeResult) -> dict[str, Any]:
    return to_dict(result, tool_version=tool_version())


def dumps(result: GradeResult) -> str:
    return json.dumps(as_dict(result), indent=2, allow_nan=False)
