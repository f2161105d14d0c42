"""YAML with line numbers, validated by pydantic, and errors a person can act on.

The only module that imports pydantic: it validates the frozen dataclasses of scene.py against
the constraints in their annotations. Every error names the file, the key path and the line; no
traceback ever reaches the user.
"""

from __future__ import annotations

import dataclasses
import difflib
import typing
from functools import lru_cache
from pathlib import Path
from typing import Any, TypeVar

import yaml

from harness.errors import SceneError

M = TypeVar("M")
_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
MAX_YAML_BYTES = 1024 * 1024


def _lines(node: yaml.Node, path: tuple[Any, ...], out: dict[tuple[Any, ...], int]) -> None:
    out.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        for key, value in node.value:
            k = key.value
            out[path + (k,)] = key.start_mark.line + 1
            _lines(value, path + (k,), out)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _lines(item, path + (i,), out)


def read_yaml(path: Path) -> tuple[Any, dict[tuple[Any, ...], int]]:
    """Parsed data plus a map from key path to line number."""
    try:
        if path.stat().st_size > MAX_YAML_BYTES:
            raise SceneError(f"{path}: larger than 1 MB; is this really a scene file?")
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SceneError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(f"{path}: cannot read it ({exc})") from None
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise SceneError(f"{path}: the file is empty")
        data = loader.construct_document(node)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise SceneError(f"{path}{where}: not valid YAML: {problem}") from None
    finally:
        loader.dispose()
    lines: dict[tuple[Any, ...], int] = {}
    _lines(node, (), lines)
    return data, lines


def _line_for(loc: tuple[Any, ...], lines: dict[tuple[Any, ...], int]) -> int | None:
    for n in range(len(loc), -1, -1):
        if loc[:n] in lines:
            return lines[loc[:n]]
    return None


def _dataclass_in(annotation: Any) -> type | None:
    """The dataclass inside `X`, `X | None`, `Annotated[X, ...]` or `X | Literal[...]`."""
    if dataclasses.is_dataclass(annotation):
        return annotation  # type: ignore[return-value]
    for arg in typing.get_args(annotation):
        found = _dataclass_in(arg)
        if found is not None:
            return found
    return None


def _field_names(model: type, loc: tuple[Any, ...]) -> list[str]:
    """The keys allowed where `loc` points, for 'did you mean' suggestions."""
    current: type | None = model
    for part in loc[:-1]:
        if current is None:
            return []
        hints = typing.get_type_hints(current)
        current = _dataclass_in(hints.get(part)) if isinstance(part, str) else current
    return [f.name for f in dataclasses.fields(current)] if current is not None else []


def _data_path(data: Any, loc: tuple[Any, ...]) -> tuple[Any, ...]:
    """The part of pydantic's error location that names keys in the file.

    pydantic also puts union members (`CameraSpec`, `literal['identity']`) and validator names in
    a location; they are not in the file and are left out.
    """
    path: list[Any] = []
    node = data
    for part in loc:
        if isinstance(node, dict) and part in node or isinstance(node, list) and isinstance(part, int):
            node = node[part] if isinstance(node, dict) or part < len(node) else None
            path.append(part)
        elif isinstance(node, dict) and isinstance(part, str) and part.isidentifier() and part[:1].islower():
            path.append(part)  # a missing key: name it; it has no line of its own
            break
    return tuple(path)


@lru_cache(maxsize=None)
def _adapter(model: type) -> Any:
    from pydantic import TypeAdapter  # here only: pydantic is slow to import and needed only here

    return TypeAdapter(model)


def validate(model: type[M], data: Any, lines: dict[tuple[Any, ...], int], path: Path) -> M:
    from pydantic import ValidationError

    try:
        return _adapter(model).validate_python(data)  # type: ignore[no-any-return]
    except ValidationError as exc:
        messages = []
        for err in exc.errors():
            loc = _data_path(data, tuple(err["loc"]))
            key = ".".join(str(p) for p in loc) or "(top level)"
            line = _line_for(loc, lines)
            where = f"{path} line {line}" if line else str(path)
            msg = err["msg"].removeprefix("Value error, ")
            if err["type"] in ("extra_forbidden", "unexpected_keyword_argument"):
                close = difflib.get_close_matches(str(loc[-1]), _field_names(model, loc), n=1)
                msg = "unknown key" + (f" (did you mean `{close[0]}`?)" if close else "")
            messages.append(f"{where}: `{key}`: {msg}")
        raise SceneError("\n".join(dict.fromkeys(messages))) from None


def load(model: type[M], path: Path) -> M:
    data, lines = read_yaml(path)
    return validate(model, data, lines, path)
