"""jsonshape: a dataclass's fields are its JSON, read back with every type checked, and its schema."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field

import jsonschema
import pytest

from shadergrade import jsonshape
from shadergrade.jsonshape import ShapeError, shape


class Colour(enum.Enum):
    RED = 1
    DARK_BLUE = 2


@dataclass(frozen=True)
class Item:
    name: str
    size: float


@dataclass(frozen=True)
class Box:
    label: str
    colour: Colour
    items: tuple[Item, ...] = field(default=(), metadata=shape(keyed_by="name"))
    lid: Item | None = field(default=None, metadata=shape(none_as={}))
    note: str = field(default="", metadata=shape(omit=""))
    old: int = field(default=7, metadata=shape(optional=True))
    count: int = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "count", len(self.items))


BOX = Box("b", Colour.DARK_BLUE, (Item("x", 1.5), Item("y", 2.0)))


def test_a_value_is_written_by_its_fields_and_read_back_equal():
    data = jsonshape.to_json(BOX)
    assert data == {"label": "b", "colour": "dark_blue", "items": {"x": {"name": "x", "size": 1.5},
                    "y": {"name": "y", "size": 2.0}}, "lid": {}, "old": 7, "count": 2}
    assert jsonshape.from_json(Box, data) == BOX
    noted = Box("b", Colour.RED, note="n", lid=Item("l", 0))
    assert jsonshape.from_json(Box, jsonshape.to_json(noted)) == noted


def test_a_derived_field_is_worked_out_again_and_unknown_keys_are_ignored():
    data = {**jsonshape.to_json(BOX), "count": 99, "later": "a newer writer's key"}
    assert jsonshape.from_json(Box, data).count == 2
    del data["old"]  # optional: older files lack it
    assert jsonshape.from_json(Box, data).old == 7


@pytest.mark.parametrize(("change", "message"), [
    ({"label": 3}, "`label`: 3 is not text"),
    ({"colour": "green"}, "`colour`: 'green' is not one of red, dark_blue"),
    ({"items": {"x": {"name": "x", "size": "big"}}}, "`items.x.size`: 'big' is not a number"),
    ({"items": {"x": {"name": "x", "size": math.nan}}}, "`items.x.size`: nan is not a number"),
    ({"items": [1]}, "`items`: [1] is not an object"),
    ({"lid": {"name": "l"}}, "`lid.size`: missing"),
    ({"count": "derived, never read"}, None),
])
def test_data_of_another_shape_is_a_shape_error_that_says_where(change, message):
    data = {**jsonshape.to_json(BOX), **change}
    if message is None:
        assert jsonshape.from_json(Box, data) == BOX
        return
    with pytest.raises(ShapeError) as caught:
        jsonshape.from_json(Box, data)
    assert str(caught.value) == message
    with pytest.raises(ShapeError, match="`label`: missing"):
        jsonshape.from_json(Box, {k: v for k, v in jsonshape.to_json(BOX).items() if k != "label"})


def test_the_schema_is_made_from_the_same_description_and_holds_what_is_written():
    schema = {"$schema": "https://json-schema.org/draft/2020-12/schema", **jsonshape.json_schema(Box)}
    jsonschema.Draft202012Validator.check_schema(schema)
    v = jsonschema.Draft202012Validator(schema)
    v.validate(jsonshape.to_json(BOX))
    v.validate(jsonshape.to_json(Box("b", Colour.RED, note="n", lid=Item("l", 0))))
    assert set(schema["required"]) == {"label", "colour", "items", "lid", "count"}  # note: omitted; old: optional
    for bad in ({"colour": "green"}, {"items": {"x": {"name": "x"}}}, {"lid": {"size": 1}}):
        assert not v.is_valid({**jsonshape.to_json(BOX), **bad}), bad


@dataclass(frozen=True)
class Tagged:
    text: str
    words: tuple[str, ...] = field(init=False, metadata=shape(written=False))  # held in `text` already

    def __post_init__(self) -> None:
        object.__setattr__(self, "words", tuple(self.text.split()))


def test_a_field_kept_out_of_the_json_is_neither_written_read_nor_in_the_schema():
    t = Tagged("a b")
    assert jsonshape.to_json(t) == {"text": "a b"}
    assert jsonshape.from_json(Tagged, {"text": "a b", "words": 3}) == t and t.words == ("a", "b")
    assert set(jsonshape.json_schema(Tagged)["properties"]) == {"text"}
