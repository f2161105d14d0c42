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

from . import limits
from .errors import SceneError

M = TypeVar("M")
_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
MAX_YAML_BYTES = limits.MAX_YAML_BYTES


MAX_VALUES = limits.MAX_YAML_VALUES  # every value the document stands for, aliases expanded: scenes have hundreds
MAX_DEPTH = limits.MAX_YAML_DEPTH


def _expanded_size(root: yaml.Node) -> tuple[int, int]:
    """(how many values the document holds, how many it stands for once its aliases are expanded:
    a "billion laughs" file is a few lines that stand for billions), without expanding anything:
    a node's size is worked out once, however many aliases point at it. A cycle (`&a [*a]`) is
    refused."""
    sizes: dict[int, int] = {}
    active: set[int] = set()
    stack: list[tuple[yaml.Node, int]] = [(root, 0)]
    while stack:
        node, depth = stack.pop()
        key = id(node)
        if key in sizes:
            continue
        children = ([v for pair in node.value for v in pair] if isinstance(node, yaml.MappingNode)
                    else node.value if isinstance(node, yaml.SequenceNode) else [])
        if key in active:  # all its children are done now
            active.discard(key)
            sizes[key] = min(1 + sum(sizes[id(c)] for c in children), 10 * MAX_VALUES)
            continue
        if depth > MAX_DEPTH:
            raise ValueError(f"it nests more than {MAX_DEPTH} levels deep")
        active.add(key)
        stack.append((node, depth))
        for child in children:
            if id(child) in active:
                raise ValueError("an alias refers to a value that contains it (a recursive anchor)")
            if id(child) not in sizes:
                stack.append((child, depth + 1))
    return len(sizes), sizes[id(root)]


def _lines(node: yaml.Node, path: tuple[Any, ...], out: dict[tuple[Any, ...], int], seen: set[int]) -> None:
    """Key path -> line, and a duplicate key is an error. An aliased node is walked once: its
    lines are those of its anchor."""
    out.setdefault(path, node.start_mark.line + 1)
    if id(node) in seen:
        return
    seen.add(id(node))
    if isinstance(node, yaml.MappingNode):
        first: dict[Any, int] = {}
        for key, value in node.value:
            k = key.value
            line = key.start_mark.line + 1
            if not isinstance(key, yaml.ScalarNode):
                where = ".".join(str(p) for p in path) or "the top level"
                raise _BadKey(f"line {line}: a key of `{where}` is a list or a mapping; keys are plain names")
            if isinstance(key, yaml.ScalarNode) and k != "<<":
                if k in first:
                    where = ".".join(str(p) for p in (*path, k))
                    raise _BadKey(f"line {line}: `{where}` is given twice (lines {first[k]} and {line}); keep one")
                first[k] = line
            out[path + (k,)] = line
            _lines(value, path + (k,), out, seen)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _lines(item, path + (i,), out, seen)


class _BadKey(Exception):
    """A key given twice, or one that is not a plain name."""


def read_yaml(path: Path) -> tuple[Any, dict[tuple[Any, ...], int]]:
    """Parsed data plus a map from key path to line number."""
    from .safefile import NotRegular, read_regular

    try:
        raw, _ = read_regular(path, MAX_YAML_BYTES)  # a FIFO never blocks; the cap holds while reading
        if len(raw) > MAX_YAML_BYTES:
            raise SceneError(f"{path}: larger than 1 MB; is this really a scene file?")
        text = raw.decode("utf-8")
    except FileNotFoundError:
        raise SceneError(f"{path}: no such file") from None
    except NotRegular as exc:
        raise SceneError(f"{path}: cannot read it ({exc})") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(f"{path}: cannot read it ({exc})") from None
    loader = _Loader(text)
    lines: dict[tuple[Any, ...], int] = {}
    try:
        node = loader.get_single_node()
        if node is None:
            raise SceneError(f"{path}: the file is empty")
        # before anything walks the values: aliases may stand for far more than the file holds
        held, expanded = _expanded_size(node)
        if held > MAX_VALUES:
            raise SceneError(f"{path}: it holds {held:,} values (at most {MAX_VALUES:,}); a scene needs a few "
                             "hundred")
        if expanded > MAX_VALUES:
            raise SceneError(f"{path}: its aliases (`*name`) expand to more than {MAX_VALUES:,} values; a scene "
                             "needs a few hundred (is this a \"billion laughs\" file?)")
        _lines(node, (), lines, set())
        data = loader.construct_document(node)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise SceneError(f"{path}{where}: not valid YAML: {problem}") from None
    except _BadKey as exc:
        raise SceneError(f"{path} {exc}") from None
    except (ValueError, RecursionError) as exc:
        raise SceneError(f"{path}: not a file shadergrade reads: {exc}") from None
    finally:
        loader.dispose()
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
    current: type | None = _dataclass_in(model)  # a catalogue is a tuple of them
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
        valid: M = _adapter(model).validate_python(data)  # type: ignore[arg-type]
        return valid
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
