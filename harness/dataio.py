"""Frozen dataclasses to JSON-ready data and back, by their type hints: caches hold data, not pickles.

`from_data` rebuilds only what the type hints allow (dataclasses, tuples, dicts, unions,
literals, paths, numbers, text), running each dataclass's own checks; anything else is a
ValueError. A cache file that an attacker wrote can at worst fail to load: it cannot run code.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from functools import lru_cache
from pathlib import Path
from typing import Any, Literal, Union


def to_data(obj: Any) -> Any:
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: to_data(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, (tuple, list)):
        return [to_data(x) for x in obj]
    if isinstance(obj, dict):
        return {str(k): to_data(v) for k, v in obj.items()}
    if isinstance(obj, Path):
        return str(obj)
    if obj is None or isinstance(obj, (str, int, float, bool)):
        return obj
    raise TypeError(f"{type(obj).__name__} is not data")


@lru_cache(maxsize=None)
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _strip(tp: Any) -> Any:
    while typing.get_origin(tp) is typing.Annotated:
        tp = typing.get_args(tp)[0]
    return tp


def _fits(tp: Any, data: Any) -> bool:
    """Whether `data` has the shape of `tp` (to pick a member of a union)."""
    tp = _strip(tp)
    origin = typing.get_origin(tp)
    if tp is type(None):
        return data is None
    if origin is Literal:
        return data in typing.get_args(tp)
    if origin in (Union, types.UnionType):
        return any(_fits(a, data) for a in typing.get_args(tp))
    if tp is bool:
        return isinstance(data, bool)
    if tp is int:
        return isinstance(data, int) and not isinstance(data, bool)
    if tp is float:
        return isinstance(data, (int, float)) and not isinstance(data, bool)
    if tp in (str, Path):
        return isinstance(data, str)
    if origin in (tuple, list) or tp in (tuple, list):
        return isinstance(data, list)
    if origin is dict or dataclasses.is_dataclass(tp):
        return isinstance(data, dict)
    return False


def from_data(tp: Any, data: Any) -> Any:
    tp = _strip(tp)
    origin = typing.get_origin(tp)
    if origin in (Union, types.UnionType):
        for member in typing.get_args(tp):
            if _fits(member, data):
                return from_data(member, data)
        raise ValueError(f"{data!r} fits none of {tp}")
    if not _fits(tp, data):
        raise ValueError(f"{data!r} is not a {tp}")
    if tp is type(None) or origin is Literal or tp in (bool, int, str):
        return data
    if tp is float:
        return float(data)
    if tp is Path:
        return Path(data)
    if origin is tuple:
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(from_data(args[0], x) for x in data)
        if len(args) != len(data):
            raise ValueError(f"{data!r} is not a {tp}")
        return tuple(from_data(a, x) for a, x in zip(args, data, strict=True))
    if origin is list:
        return [from_data(typing.get_args(tp)[0], x) for x in data]
    if origin is dict:
        key_type, value_type = typing.get_args(tp)
        return {from_data(key_type, k): from_data(value_type, v) for k, v in data.items()}
    hints = _hints(tp)
    names = {f.name for f in dataclasses.fields(tp) if f.init}
    if not set(data) <= names:
        raise ValueError(f"unknown fields {sorted(set(data) - names)} for {tp.__name__}")
    return tp(**{k: from_data(hints[k], v) for k, v in data.items()})
