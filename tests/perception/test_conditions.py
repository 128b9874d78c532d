"""CH planning conditions (Figure 6): Near, Nextto, Facing, Clear, Holding, Collections."""

from __future__ import annotations

import math

import pytest

from vicarious.perception import (
    NEAR_RADIUS,
    PERCEPTION_RADIUS,
    collection_name,
    condition_vocabulary,
    conditions,
    conditions_with_hand,
    is_clear,
    named_colours,
    reach_conditions,
)
from vicarious.world import (
    Action,
    Colour,
    FoodType,
    Kind,
    ObjectSpec,
    World,
    constants,
)
from worlds import room_world

R = constants.ROBOT_RADIUS
OR = constants.OBJECT_RADIUS
G = constants.GRASP_DISTANCE
X0, Y0 = 0.4, 0.4


def scene(objects, robots=((X0, Y0, 0.0),), size=0.8) -> World:
    return room_world(robots, objects, width=size)


def polar(distance: float, bearing_deg: float, x=X0, y=Y0):
    a = math.radians(bearing_deg)
    return x + distance * math.cos(a), y + distance * math.sin(a)


def obj(colour: Colour, distance: float, bearing_deg: float = 0.0, **kw) -> ObjectSpec:
    return ObjectSpec(colour, *polar(distance, bearing_deg), **kw)


def test_radii_are_the_papers_15_cm():
    assert math.isclose(NEAR_RADIUS, 0.15)
    assert math.isclose(PERCEPTION_RADIUS, 0.15)


@pytest.mark.parametrize("bearing", [0.0, 90.0, 180.0, -120.0])
def test_near_within_15_cm_of_the_edge(bearing: float):
    near = conditions(scene([obj(Colour.GREEN, OR + 0.149, bearing)]), 0)
    assert "Near-Green" in near
    far = conditions(scene([obj(Colour.GREEN, OR + 0.151, bearing)]), 0)
    assert "Near-Green" not in far


def test_objects_beyond_15_cm_are_not_perceived_at_all():
    # Dead ahead (would be Facing) and free (would be Clear), but too far.
    assert conditions(scene([obj(Colour.GREEN, OR + 0.16, 0.0)]), 0) == frozenset()
    # The same object within range gives Near, Facing and Clear.
    assert conditions(scene([obj(Colour.GREEN, OR + 0.14, 0.0)]), 0) == {
        "Near-Green",
        "Facing-Green",
        "Clear-Green",
    }


def test_nextto_when_the_centre_is_at_the_grasp_point_and_it_implies_near():
    state = conditions(scene([obj(Colour.RED, G)]), 0)
    assert {"Nextto-Red", "Near-Red", "Facing-Red"} <= state


@pytest.mark.parametrize(
    ("forward", "lateral", "expected"),
    [
        (G, 0.0, True),
        (G + 0.014, 0.0, True),
        (G + 0.016, 0.0, False),
        (G, 0.014, True),
        (G, -0.016, False),
        (0.1, 0.0, False),
    ],
)
def test_nextto_tolerance(forward, lateral, expected):
    world = scene([ObjectSpec(Colour.RED, X0 + forward, Y0 + lateral)])
    state = conditions(world, 0)
    assert ("Nextto-Red" in state) is expected
    assert "Near-Red" in state


def test_nextto_follows_the_heading():
    # Object to the robot's left: not Nextto facing east, Nextto facing north.
    o = ObjectSpec(Colour.BLUE, X0, Y0 + G)
    assert "Nextto-Blue" not in conditions(scene([o], robots=((X0, Y0, 0.0),)), 0)
    assert "Nextto-Blue" in conditions(scene([o], robots=((X0, Y0, math.pi / 2),)), 0)


@pytest.mark.parametrize(
    ("bearing", "facing"),
    [(0.0, True), (14.0, True), (-14.0, True), (16.0, False), (-16.0, False), (180.0, False)],
)
def test_facing_within_15_degrees(bearing: float, facing: bool):
    state = conditions(scene([obj(Colour.YELLOW, 0.1, bearing)]), 0)
    assert ("Facing-Yellow" in state) is facing
    assert "Near-Yellow" in state


def test_facing_across_the_angle_wrap():
    # Robot heading just under π, object just past it: the bearing wraps.
    robot = (X0, Y0, math.radians(175.0))
    o = obj(Colour.YELLOW, 0.1, -175.0)
    assert "Facing-Yellow" in conditions(scene([o], robots=(robot,)), 0)


def test_clear_for_a_free_object():
    world = scene([obj(Colour.GREEN, 0.1)])
    assert is_clear(world, 0, 0)
    assert "Clear-Green" in conditions(world, 0)


def boxed_in_corner() -> World:
    """Green in the lower-left corner: walls take 5 of the 8 grasp poses, blue the other 3."""
    green = ObjectSpec(Colour.GREEN, 0.03, 0.03)
    blue = ObjectSpec(Colour.BLUE, 0.065, 0.065)
    return scene([green, blue], robots=((0.15, 0.05, math.pi),))


def test_clear_false_when_every_approach_collides():
    world = boxed_in_corner()
    room = world.arena.rooms[0]
    green, blue = world.objects
    # Check the construction: each of the 8 grasp poses hits a wall or the blue object.
    for k in range(8):
        a = 2 * math.pi * k / 8
        x, y = green.x + G * math.cos(a), green.y + G * math.sin(a)
        hits_wall = not room.contains_disc(x, y, R)
        hits_blue = math.hypot(x - blue.x, y - blue.y) < R + blue.radius
        assert hits_wall or hits_blue, k
    assert not is_clear(world, 0, 0)
    assert is_clear(world, 1, 0)
    state = conditions(world, 0)
    assert {"Near-Green", "Near-Blue", "Clear-Blue"} <= state
    assert "Clear-Green" not in state


def test_clear_needs_room_for_the_fingers_too():
    """Green 3 mm from the wall between two blocks 3 mm away along it.

    The only collision-free grasp pose faces green from the open side, and there the
    fingers would close into its neighbours.
    """
    x, y, gap = OR + 0.003, 0.4, 2 * OR + 0.003
    green = ObjectSpec(Colour.GREEN, x, y)
    blues = [ObjectSpec(Colour.BLUE, x, y + gap), ObjectSpec(Colour.BLUE, x, y - gap)]
    world = scene([green, *blues], robots=((0.3, 0.4, math.pi),))
    assert not is_clear(world, 0, 0)
    assert is_clear(scene([green], robots=((0.3, 0.4, math.pi),)), 0, 0)


def test_conditions_with_hand_add_hand_empty_only_to_an_empty_gripper():
    world = scene([obj(Colour.GREEN, G)])
    assert conditions_with_hand(world, 0) == conditions(world, 0) | {"Hand-Empty"}
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(fingers=1.0)])
    assert world.robots[0].held == 0
    assert conditions_with_hand(world, 0) == conditions(world, 0) == {"Holding-Green"}


@pytest.mark.parametrize(("ahead", "expected"), [(0.08, {"Reach-Blue"}), (0.14, set())])
def test_reach_names_what_a_held_block_would_stand_with(ahead: float, expected: set[str]):
    world = scene([obj(Colour.GREEN, G), obj(Colour.BLUE, ahead, 30.0)])
    assert reach_conditions(world, 0) == set()  # nothing held: nothing to set down
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(fingers=1.0)])
    assert world.robots[0].held == 0
    world.objects[1].x, world.objects[1].y = polar(ahead, 0.0)  # blue now dead ahead
    assert reach_conditions(world, 0) == expected
    assert named_colours("Reach-Blue") == {Colour.BLUE}


def test_clear_again_once_the_blocker_is_gone():
    green = ObjectSpec(Colour.GREEN, 0.03, 0.03)
    world = scene([green], robots=((0.15, 0.05, math.pi),))
    assert is_clear(world, 0, 0)


def test_another_robot_blocks_a_grasp_pose_but_the_observer_does_not():
    green = ObjectSpec(Colour.GREEN, 0.03, 0.03)
    # Walls take five grasp poses, red and blue the 0° and 90° ones; the 45° pose is free.
    red = ObjectSpec(Colour.RED, 0.1, 0.02)
    blue = ObjectSpec(Colour.BLUE, 0.02, 0.1)
    pose = (0.03 + G * math.cos(math.pi / 4), 0.03 + G * math.sin(math.pi / 4))
    robot0 = (*pose, -3 * math.pi / 4)  # standing on the free pose, facing green
    alone = scene([green, red, blue], robots=(robot0,))
    assert is_clear(alone, 0, 0)  # the observer itself does not block
    assert "Clear-Green" in conditions(alone, 0)
    both = scene([green, red, blue], robots=(robot0, (0.3, 0.3, 0.0)))
    # Robot 1 observes: robot 0 stands on the only free pose.
    assert not is_clear(both, 0, 1)
    assert is_clear(both, 0, 0)


@pytest.mark.parametrize("food_type", [FoodType.PUSHABLE, FoodType.POISONOUS])
def test_clear_never_holds_for_food_that_cannot_be_lifted(food_type):
    world = scene([obj(Colour.GREEN, 0.1, kind=Kind.FOOD, food_type=food_type)])
    assert not is_clear(world, 0, 0)
    assert "Clear-Green" not in conditions(world, 0)


def test_holding_gives_only_holding_for_the_held_object():
    world = scene([obj(Colour.RED, G)])
    assert "Nextto-Red" in conditions(world, 0)
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(fingers=1.0)])
    assert world.robots[0].held == 0
    assert conditions(world, 0) == {"Holding-Red"}
    for _ in range(5):
        world.step([Action(0.03, 0.05)])
    assert conditions(world, 0) == {"Holding-Red"}
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(fingers=-1.0)])
    state = conditions(world, 0)
    assert "Holding-Red" not in state
    assert {"Near-Red", "Nextto-Red", "Facing-Red"} <= state


def test_holding_one_object_and_seeing_another_of_the_same_colour():
    held = obj(Colour.RED, G)
    other = obj(Colour.RED, 0.1, 90.0)
    world = scene([held, other])
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(fingers=1.0)])
    assert conditions(world, 0) == {"Holding-Red", "Near-Red", "Clear-Red"}


def test_collection_naming_follows_colour_order():
    assert collection_name(Colour.GREEN, Colour.BLUE) == "Near-GreenBlue-Collection"
    assert collection_name(Colour.BLUE, Colour.GREEN) == "Near-GreenBlue-Collection"
    assert collection_name(Colour.RED, Colour.WHITE) == "Near-RedWhite-Collection"


@pytest.mark.parametrize(("gap", "expected"), [(0.0, True), (0.019, True), (0.021, False)])
def test_collection_gap_rule(gap: float, expected: bool):
    green = ObjectSpec(Colour.GREEN, X0 + 0.08, Y0)
    blue = ObjectSpec(Colour.BLUE, X0 + 0.08, Y0 + 2 * OR + gap)
    state = conditions(scene([blue, green]), 0)
    assert {"Near-Green", "Near-Blue"} <= state
    assert ("Near-GreenBlue-Collection" in state) is expected
    assert "Near-BlueGreen-Collection" not in state


def test_collection_needs_both_objects_near():
    # Touching pair, but blue lies beyond the 15 cm radius.
    green = ObjectSpec(Colour.GREEN, X0 + OR + 0.14, Y0)
    blue = ObjectSpec(Colour.BLUE, X0 + OR + 0.14 + 2 * OR + 0.005, Y0)
    state = conditions(scene([green, blue]), 0)
    assert "Near-Green" in state
    assert "Near-Blue" not in state
    assert not any(name.endswith("Collection") for name in state)


def test_conditions_of_another_robot():
    # The imitator perceives the demonstrator's conditions: robot 1 is next to red.
    world = scene([ObjectSpec(Colour.RED, 0.7 + G, 0.7)], robots=((0.2, 0.2, 0.0), (0.7, 0.7, 0.0)))
    assert conditions(world, 0) == frozenset()
    assert "Nextto-Red" in conditions(world, 1)


def test_conditions_are_a_frozenset_of_vocabulary_names():
    world = scene([obj(Colour.GREEN, G), obj(Colour.BLUE, 0.09, 30.0)])
    state = conditions(world, 0)
    assert isinstance(state, frozenset)
    vocabulary = set(condition_vocabulary())
    assert state <= vocabulary
    assert "Near-GreenBlue-Collection" in vocabulary
    assert "Near-BlueGreen-Collection" not in vocabulary
    assert len(condition_vocabulary((Colour.GREEN, Colour.RED))) == 5 * 2 + 1


def test_named_colours_reads_every_condition_of_the_vocabulary() -> None:
    assert named_colours("Near-Green") == {Colour.GREEN}
    assert named_colours("Holding-White") == {Colour.WHITE}
    assert named_colours("Near-GreenBlue-Collection") == {Colour.GREEN, Colour.BLUE}
    assert named_colours("Hand-Empty") == named_colours("At-Wall-End") == frozenset()
    for name in condition_vocabulary():
        assert 1 <= len(named_colours(name)) <= 2, name
