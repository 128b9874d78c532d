"""World objects answer capability questions; specs accept names for enums."""

from __future__ import annotations

import pytest

from vicarious.world import (
    Colour,
    FoodType,
    Kind,
    ObjectSpec,
)
from worlds import room_world


def built(spec: ObjectSpec):
    return room_world((), (spec,), width=0.3).objects[0]


@pytest.mark.parametrize(
    ("kind", "food_type", "can_lift", "can_push", "poisonous"),
    [
        (Kind.BLOCK, None, True, False, False),
        (Kind.FOOD, FoodType.LIFTABLE, True, False, False),
        (Kind.FOOD, FoodType.PUSHABLE, False, True, False),
        (Kind.FOOD, FoodType.POISONOUS, False, False, True),
    ],
)
def test_capabilities(kind, food_type, can_lift, can_push, poisonous):
    obj = built(ObjectSpec(Colour.RED, 0.1, 0.1, kind, food_type))
    assert obj.can_lift is can_lift
    assert obj.can_push is can_push
    assert obj.is_poisonous is poisonous
    assert obj.colour is Colour.RED
    assert obj.kind is kind
    assert obj.food_type is food_type
    assert obj.active


def test_names_are_parsed_into_enums_in_any_case():
    spec = ObjectSpec("Yellow", 0.1, 0.1, "food", "PUSHABLE")
    assert spec.colour is Colour.YELLOW
    assert spec.kind is Kind.FOOD
    assert spec.food_type is FoodType.PUSHABLE
    assert built(spec).can_push


def test_food_without_a_type_is_liftable():
    spec = ObjectSpec(Colour.GREEN, 0.1, 0.1, Kind.FOOD)
    assert spec.food_type is FoodType.LIFTABLE


def test_colour_titles_spell_condition_names():
    assert Colour.GREEN.title == "Green"
    assert Colour.WHITE.title == "White"
