"""The standard scenes of both papers."""

from __future__ import annotations

import math
from itertools import combinations

import numpy as np
import pytest

from vicarious.errors import ConfigError
from vicarious.world import (
    VL_COLOURS,
    Colour,
    FoodType,
    Kind,
    World,
    ch_vl_scene,
    constants,
    gmmh_recall_scene,
    gmmh_training_scene,
    random_free_point,
)


@pytest.mark.parametrize("seed", range(8))
def test_ch_vl_scene_five_colours_apart_inside_the_arena(seed: int):
    config = ch_vl_scene(np.random.default_rng(seed))
    side = 4 * 0.3048
    room = config.arena.rooms[0]
    assert (room.width, room.height) == (pytest.approx(side), pytest.approx(side))
    assert len(config.objects) == 5
    assert {o.colour for o in config.objects} == set(VL_COLOURS)
    assert set(VL_COLOURS) == {
        Colour.GREEN,
        Colour.RED,
        Colour.BLUE,
        Colour.YELLOW,
        Colour.WHITE,
    }
    for o in config.objects:
        assert o.kind is Kind.BLOCK
        assert o.radius <= o.x <= side - o.radius
        assert o.radius <= o.y <= side - o.radius
    for a, b in combinations(config.objects, 2):
        assert math.hypot(a.x - b.x, a.y - b.y) >= 0.15
    assert len(config.robots) == 1
    World(config, seed=seed)  # the scene validates


def test_ch_vl_scene_same_seed_same_scene_other_seed_other_scene():
    a = ch_vl_scene(np.random.default_rng(4))
    b = ch_vl_scene(np.random.default_rng(4))
    c = ch_vl_scene(np.random.default_rng(5))
    assert a == b
    assert a.objects != c.objects


def test_ch_vl_scene_options():
    config = ch_vl_scene(np.random.default_rng(0), motor_noise=0.0, ir=True)
    assert config.motor_noise == 0.0
    assert config.ir


@pytest.mark.parametrize("food_type", list(FoodType))
def test_gmmh_training_scene_a_and_b_swap_robot_and_food(food_type):
    a = gmmh_training_scene("A", food_type=food_type)
    b = gmmh_training_scene("B", food_type=food_type)
    assert len(a.arena.rooms) == 2
    assert [r.name for r in a.robots] == ["teacher", "learner"]
    for k in range(2):
        room = a.arena.rooms[k]
        assert (room.width, room.height) == (pytest.approx(0.23), pytest.approx(0.65))
        assert room.home is not None
        ra, fa = a.robots[k], a.objects[k]
        rb, fb = b.robots[k], b.objects[k]
        assert ra.room == fa.room == k
        assert fa.kind is Kind.FOOD
        assert fa.food_type is food_type
        assert (ra.x, ra.y) == pytest.approx((fb.x, fb.y))
        assert (fa.x, fa.y) == pytest.approx((rb.x, rb.y))
        # Setup A: home, then robot mid-corridor, then food at the far end.
        assert room.home.cy < ra.y < fa.y
        assert ra.y == pytest.approx(room.y0 + room.height / 2)
        assert ra.theta == pytest.approx(math.pi / 2)
    assert a.camera and b.camera
    # The two corridors are identical up to a shift.
    shift = a.arena.rooms[1].x0 - a.arena.rooms[0].x0
    assert a.robots[1].x - a.robots[0].x == pytest.approx(shift)
    assert a.robots[1].y == a.robots[0].y
    World(a, seed=0)
    World(b, seed=0)


def test_gmmh_training_scene_bad_setup():
    with pytest.raises(ConfigError, match="'C'"):
        gmmh_training_scene("C")
    with pytest.raises(ConfigError, match="pass rng"):
        gmmh_training_scene("R")


@pytest.mark.parametrize("seed", range(6))
def test_gmmh_training_setup_r_draws_places_apart_and_repeats_them_in_the_twin(seed: int):
    config = gmmh_training_scene("R", rng=np.random.default_rng(seed))
    for k in range(2):
        room = config.arena.rooms[k]
        assert room.home is not None
        robot, food = config.robots[k], config.objects[k]
        assert robot.room == food.room == k
        assert room.x0 < robot.x < room.x1 and room.y0 < robot.y < room.y1
        assert room.x0 < food.x < room.x1 and room.y0 < food.y < room.y1
        home = (room.home.cx, room.home.cy)
        for a, b in combinations([home, (robot.x, robot.y), (food.x, food.y)], 2):
            assert math.dist(a, b) >= 0.100
    shift = config.arena.rooms[1].x0 - config.arena.rooms[0].x0
    r0, r1 = config.robots
    assert (r1.x - shift, r1.y, r1.theta) == pytest.approx((r0.x, r0.y, r0.theta))
    other = gmmh_training_scene("R", rng=np.random.default_rng(seed + 100))
    assert (other.robots[0].x, other.robots[0].y) != (r0.x, r0.y)
    World(config, seed=0)


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("corridor", [False, True])
def test_gmmh_recall_scene_spacing(seed: int, corridor: bool):
    config = gmmh_recall_scene(np.random.default_rng(seed), corridor=corridor, n_food=2)
    room = config.arena.rooms[0]
    assert room.home is not None
    expected = (0.23, 0.65) if corridor else (0.6, 0.65)
    assert (room.width, room.height) == (pytest.approx(expected[0]), pytest.approx(expected[1]))
    points = [(room.home.cx, room.home.cy)]
    points += [(o.x, o.y) for o in config.objects]
    points += [(r.x, r.y) for r in config.robots]
    assert len(points) == 4
    for (ax, ay), (bx, by) in combinations(points, 2):
        assert math.hypot(ax - bx, ay - by) >= 0.100
    assert all(o.kind is Kind.FOOD for o in config.objects)
    World(config, seed=seed)


def test_gmmh_recall_scene_same_seed_same_scene():
    a = gmmh_recall_scene(np.random.default_rng(9))
    b = gmmh_recall_scene(np.random.default_rng(9))
    c = gmmh_recall_scene(np.random.default_rng(10))
    assert a == b
    assert a.objects != c.objects


def test_gmmh_recall_scene_food_types_are_drawn_from_the_given_ones():
    types = (FoodType.PUSHABLE, FoodType.POISONOUS)
    seen = set()
    for seed in range(10):
        config = gmmh_recall_scene(np.random.default_rng(seed), n_food=3, food_types=types)
        seen |= {o.food_type for o in config.objects}
    assert seen == set(types)


def test_gmmh_recall_scene_bad_food_count():
    with pytest.raises(ConfigError, match="n_food"):
        gmmh_recall_scene(np.random.default_rng(0), n_food=-1)


def test_random_free_point_gives_up_in_a_crowded_room():
    room = ch_vl_scene(np.random.default_rng(0)).arena.rooms[0]
    rng = np.random.default_rng(0)
    x, y = random_free_point(rng, room, constants.OBJECT_RADIUS, [], 0.1)
    assert room.contains_disc(x, y, constants.OBJECT_RADIUS)
    with pytest.raises(ConfigError, match="cannot place"):
        random_free_point(rng, room, constants.OBJECT_RADIUS, [(0.6, 0.6)], 5.0)
