"""One description, three uses: a frozen dataclass's fields, their type hints and their `shape()`
marks give its JSON, reading that JSON back, and its JSON Schema (draft 2020-12).

The rules, the same in all three:
- a field is a key of its name (or `shape(name=...)`), in the order the fields are declared;
- an enum is its member's name in lower case (`Status.PASS` is "pass");
- a tuple is an array, or with `shape(keyed_by=attr)` an object of its items by that attribute;
- `shape(older=k)` reads key k where the field's own is missing (a file of an earlier version);
- `shape(none_as=x)` writes None as x (and reads x as None); `shape(omit=x)` leaves the key out
  when the value is x; `shape(optional=True)` may be missing (older files), read as the default;
- a field with `init=False` is derived: written and in the schema, never read (its class works it
  out again from the others); `shape(written=False)` keeps one out of the JSON (it is there
  already in another form);
- a class with its own `Codec` (`register`) is written, read and described by it (Phrase);
- `extra` adds keys worked out by a caller (the reporters' words); reading ignores them, and any
  other key it does not know.

Reading checks every value's type as the schema does, so a file that was edited, forged or cut
short is a ValueError, never a half-built result. It imports nothing of shadergrade's.
"""

from __future__ import annotations

import dataclasses
import enum
import types
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Literal, Union

_MISSING: Any = dataclasses.MISSING
_KEY = "jsonshape"


def shape(*, name: str | None = None, keyed_by: str | None = None, none_as: Any = _MISSING, omit: Any = _MISSING,
          optional: bool = False, older: str | None = None, written: bool = True) -> dict[str, Any]:
    """A field's JSON marks, for `dataclasses.field(metadata=...)`."""
    return {_KEY: {"name": name, "keyed_by": keyed_by, "none_as": none_as, "omit": omit, "optional": optional,
                   "older": older, "written": written}}


@dataclass(frozen=True)
class Codec:
    write: Callable[[Any], Any]
    read: Callable[[Any], Any]  # raises ValueError for data it cannot read
    schema: dict[str, Any]


_CODECS: dict[type, Codec] = {}


def register(cls: type, codec: Codec) -> None:
    _CODECS[cls] = codec


Extra = Mapping[type, tuple[str, Callable[[Any], dict[str, Any]]]]  # class -> (the key they follow, keys)


# -- the description -----------------------------------------------------------------------------------

@dataclass(frozen=True)
class _Field:
    attr: str
    key: str
    hint: Any
    init: bool
    keyed_by: str | None
    none_as: Any
    omit: Any
    optional: bool
    older: str | None
    default: Any  # _MISSING when the field has none


@lru_cache(maxsize=None)
def _fields(cls: type) -> tuple[_Field, ...]:
    hints = typing.get_type_hints(cls)
    out = []
    for f in dataclasses.fields(cls):
        marks = f.metadata.get(_KEY, {})
        if not marks.get("written", True):
            continue
        factory: Any = f.default_factory
        default = f.default if f.default is not _MISSING else (factory() if factory is not _MISSING else _MISSING)
        out.append(_Field(f.name, marks.get("name") or f.name, hints[f.name], f.init, marks.get("keyed_by"),
                          marks.get("none_as", _MISSING), marks.get("omit", _MISSING), marks.get("optional", False),
                          marks.get("older"), default))
    return tuple(out)


def _strip(tp: Any) -> Any:
    while typing.get_origin(tp) is typing.Annotated:
        tp = typing.get_args(tp)[0]
    return tp


def _is_union(tp: Any) -> bool:
    return typing.get_origin(tp) in (Union, types.UnionType)


def _item(tp: Any) -> Any:
    """The item type of tuple[X, ...] (or of X | None around it)."""
    tp = _strip(tp)
    if _is_union(tp):
        tp = next(a for a in typing.get_args(tp) if a is not type(None))
    return typing.get_args(tp)[0]


# -- writing -------------------------------------------------------------------------------------------

def to_json(obj: Any, extra: Extra | None = None) -> Any:
    """`obj` as JSON-ready data (dicts, lists, text, numbers, booleans, None)."""
    codec = _CODECS.get(type(obj))
    if codec is not None:
        return codec.write(obj)
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return _write_object(obj, extra)
    if isinstance(obj, enum.Enum):
        return obj.name.lower()
    if isinstance(obj, (tuple, list)):
        return [to_json(x, extra) for x in obj]
    if isinstance(obj, dict):
        return {str(k): to_json(v, extra) for k, v in obj.items()}
    if obj is None or isinstance(obj, (str, int, float, bool)):
        return obj
    raise TypeError(f"{type(obj).__name__} is not data")


def _write_object(obj: Any, extra: Extra | None) -> dict[str, Any]:
    cls: Any = type(obj)
    after, keys = (extra or {}).get(cls, ("", None))
    out: dict[str, Any] = {}
    if keys is not None and after == "":
        out.update(keys(obj))
    for f in _fields(cls):
        value = getattr(obj, f.attr)
        if f.omit is not _MISSING and value == f.omit:
            pass
        elif value is None and f.none_as is not _MISSING:
            out[f.key] = f.none_as
        elif f.keyed_by is not None:
            out[f.key] = {getattr(x, f.keyed_by): to_json(x, extra) for x in value}
        else:
            out[f.key] = to_json(value, extra)
        if keys is not None and f.key == after:
            out.update(keys(obj))
    return out


# -- reading -------------------------------------------------------------------------------------------

def from_json(tp: Any, data: Any) -> Any:
    """The value of type `tp` that `to_json` wrote as `data`; ShapeError (a ValueError) where it does not fit."""
    return _reader(tp)(data)


Reader = Callable[[Any], Any]


@lru_cache(maxsize=None)
def _reader(tp: Any) -> Reader:
    """The function that reads a `tp`, worked out once per type (a class of results is read
    thousands of times by a report)."""
    tp = _strip(tp)
    origin = typing.get_origin(tp)
    codec = _CODECS.get(tp) if isinstance(tp, type) else None
    if codec is not None:
        return _codec_reader(codec)
    if _is_union(tp):
        return _union_reader(tp)
    if tp is Any:
        return _identity
    if tp is type(None):
        return _checker(lambda d: d is None, "null")
    if origin is Literal:
        allowed = typing.get_args(tp)
        return _checker(lambda d: d in allowed, " or ".join(map(repr, allowed)))
    if tp is bool:
        return _checker(lambda d: isinstance(d, bool), "true or false")
    if tp is int:
        return _checker(lambda d: isinstance(d, int) and not isinstance(d, bool), "an integer")
    if tp is float:
        number = _checker(lambda d: isinstance(d, (int, float)) and not isinstance(d, bool) and d == d, "a number")
        return lambda d: float(number(d))
    if tp is str:
        return _checker(lambda d: isinstance(d, str), "text")
    if isinstance(tp, type) and issubclass(tp, enum.Enum):
        return _enum_reader(tp)
    if origin is tuple:
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return _array_reader(args[0])
        return _fixed_array_reader(args)
    if origin is dict:
        return _dict_reader(*typing.get_args(tp))
    if isinstance(tp, type) and dataclasses.is_dataclass(tp):
        return _object_reader(tp)
    raise TypeError(f"cannot read a {tp}")  # a type of ours no rule covers: a bug


def _identity(data: Any) -> Any:
    return data


def _checker(ok: Callable[[Any], bool], what: str) -> Reader:
    def read(data: Any) -> Any:
        if not ok(data):
            raise ShapeError(f"{_show(data)} is not {what}")
        return data

    return read


def _codec_reader(codec: Codec) -> Reader:
    def read(data: Any) -> Any:
        try:
            return codec.read(data)
        except ShapeError:
            raise
        except ValueError as exc:
            raise ShapeError(str(exc)) from None

    return read


def _union_reader(tp: Any) -> Reader:
    members = typing.get_args(tp)
    nullable = type(None) in members
    others = [m for m in members if m is not type(None)]

    def read(data: Any) -> Any:
        if data is None and nullable:
            return None
        errors = []
        for member in others:
            try:
                return _reader(member)(data)
            except ShapeError as exc:
                errors.append(exc)
        if len(errors) == 1:
            raise errors[0]
        raise ShapeError(f"{_show(data)} fits none of {len(members)} shapes")

    return read


def _enum_reader(tp: type[enum.Enum]) -> Reader:
    names = {m.name.lower(): m for m in tp}

    def read(data: Any) -> Any:
        if isinstance(data, str) and data in names:
            return names[data]
        raise ShapeError(f"{_show(data)} is not one of {', '.join(names)}")

    return read


def _array_reader(item: Any) -> Reader:
    def read(data: Any) -> Any:
        _check(isinstance(data, list), data, "a list")
        one = _reader(item)
        return tuple(_at(i, one, x) for i, x in enumerate(data))

    return read


def _fixed_array_reader(args: tuple[Any, ...]) -> Reader:
    def read(data: Any) -> Any:
        _check(isinstance(data, list) and len(data) == len(args), data, f"a list of {len(args)}")
        return tuple(_at(i, _reader(a), x) for i, (a, x) in enumerate(zip(args, data, strict=True)))

    return read


def _dict_reader(key_type: Any, value_type: Any) -> Reader:
    def read(data: Any) -> Any:
        _check(isinstance(data, dict), data, "an object")
        key, value = _reader(key_type), _reader(value_type)
        return {key(k): _at(k, value, v) for k, v in data.items()}

    return read


def _keyed_reader(item: Any) -> Reader:
    """A tuple written as an object of its items (`shape(keyed_by=...)`)."""
    def read(data: Any) -> Any:
        _check(isinstance(data, dict), data, "an object")
        one = _reader(item)
        return tuple(_at(k, one, v) for k, v in data.items())

    return read


def _object_reader(cls: Any) -> Reader:
    read_fields: list[tuple[_Field, Reader]] | None = None  # worked out on first use: a class may hold itself

    def read(data: Any) -> Any:
        nonlocal read_fields
        if read_fields is None:
            read_fields = [(f, _keyed_reader(_item(f.hint)) if f.keyed_by is not None else _reader(f.hint))
                           for f in _fields(cls) if f.init]
        _check(isinstance(data, dict), data, "an object")
        kwargs: dict[str, Any] = {}
        for f, field_reader in read_fields:
            key = f.key if f.key in data or f.older is None else f.older
            if key not in data:
                if f.default is _MISSING or not (f.optional or f.omit is not _MISSING):
                    raise ShapeError("missing", (f.key,))
                continue
            value = data[key]
            if f.none_as is not _MISSING and value == f.none_as:
                kwargs[f.attr] = None
            else:
                kwargs[f.attr] = _at(key, field_reader, value)
        try:
            return cls(**kwargs)
        except (TypeError, ValueError) as exc:
            raise ShapeError(f"not a {cls.__name__}: {exc}") from None

    return read


class ShapeError(ValueError):
    """Data that does not fit the shape: what is wrong, and where (`cases.2.terms.diffuse.status`)."""

    def __init__(self, reason: str, path: tuple[str, ...] = ()) -> None:
        super().__init__(reason, path)
        self.reason, self.path = reason, path

    def __str__(self) -> str:
        return f"`{'.'.join(self.path)}`: {self.reason}" if self.path else self.reason


def _at(where: Any, read: Reader, value: Any) -> Any:
    """`read(value)`, its error placed at `where`."""
    try:
        return read(value)
    except ShapeError as exc:
        raise ShapeError(exc.reason, (str(where), *exc.path)) from None


def _check(ok: bool, data: Any, what: str) -> Any:
    if not ok:
        raise ShapeError(f"{_show(data)} is not {what}")
    return data


def _show(data: Any) -> str:
    text = repr(data)
    return text if len(text) <= 40 else text[:37] + "..."


# -- the schema ----------------------------------------------------------------------------------------

def json_schema(tp: Any, extra: Mapping[type, dict[str, dict[str, Any]]] | None = None,
                any_of: Mapping[type, tuple[str, ...]] | None = None) -> dict[str, Any]:
    """The JSON Schema of `tp`'s JSON, its classes in `$defs`. `extra` gives the schemas of the
    keys a caller adds (always written); `any_of` the fields of a class of which at least one is there."""
    defs: dict[str, Any] = {}
    top = _schema(tp, defs, extra or {}, any_of or {})
    return {**defs.pop(tp.__name__), "$defs": defs} if "$ref" in top and tp.__name__ in defs else top


def _schema(tp: Any, defs: dict[str, Any], extra: Mapping[type, dict[str, dict[str, Any]]],
            any_of: Mapping[type, tuple[str, ...]]) -> dict[str, Any]:
    tp = _strip(tp)
    origin = typing.get_origin(tp)
    if isinstance(tp, type) and tp in _CODECS:
        return dict(_CODECS[tp].schema)
    if _is_union(tp):
        return {"anyOf": [_schema(a, defs, extra, any_of) for a in typing.get_args(tp)]}
    if tp is Any:
        return {}
    simple = {type(None): "null", bool: "boolean", int: "integer", float: "number", str: "string"}
    if tp in simple:
        return {"type": simple[tp]}
    if origin is Literal:
        return {"enum": list(typing.get_args(tp))}
    if isinstance(tp, type) and issubclass(tp, enum.Enum):
        return {"enum": [m.name.lower() for m in tp]}
    if origin is tuple:
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return {"type": "array", "items": _schema(args[0], defs, extra, any_of)}
        return {"type": "array", "prefixItems": [_schema(a, defs, extra, any_of) for a in args],
                "minItems": len(args), "maxItems": len(args)}
    if origin is dict:
        return {"type": "object", "additionalProperties": _schema(typing.get_args(tp)[1], defs, extra, any_of)}
    if isinstance(tp, type) and dataclasses.is_dataclass(tp):
        name = tp.__name__
        if name not in defs:
            defs[name] = {}  # taken: a class that holds itself refers to itself
            props: dict[str, Any] = {}
            required: list[str] = []
            for f in _fields(tp):
                s: dict[str, Any]
                if f.keyed_by is not None:
                    s = {"type": "object", "additionalProperties": _schema(_item(f.hint), defs, extra, any_of)}
                else:
                    s = _schema(f.hint, defs, extra, any_of)
                if f.none_as is not _MISSING:  # the value, or what stands for None
                    empty: dict[str, Any] = {"type": "object", "maxProperties": 0} if f.none_as == {} else \
                        {"const": f.none_as}
                    s = {"anyOf": [_strip_null(s), empty]}
                props[f.key] = s
                if not (f.optional or f.omit is not _MISSING):
                    required.append(f.key)
            for key, added in extra.get(tp, {}).items():
                props[key] = added
                required.append(key)
            d: dict[str, Any] = {"title": name, "type": "object", "properties": props, "required": required}
            if tp in any_of:
                d["anyOf"] = [{"required": [k]} for k in any_of[tp]]
            defs[name] = d
        return {"$ref": f"#/$defs/{name}"}
    raise TypeError(f"no schema for {tp}")


def _strip_null(s: dict[str, Any]) -> dict[str, Any]:
    """`s` without its null member (X | None written as {} when None)."""
    members = [m for m in s.get("anyOf", [s]) if m != {"type": "null"}]
    return members[0] if len(members) == 1 else {"anyOf": members}
