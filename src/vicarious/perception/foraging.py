"""GMMH §4 state vector: gripper presence, food and home distances, food type, gripper height."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum, IntEnum

import numpy as np
import numpy.typing as npt

from vicarious.world import Arm, FoodType, Kind, World

__all__ = [
    "D_CLOSE",
    "D_NEXT",
    "FoodDistance",
    "ForagingState",
    "PerceivedFood",
    "StateVariant",
    "foraging_state",
    "perceived_food",
]

#: "Next to food": robot centre within 50 mm of the food's centre (spec §3, our choice).
D_NEXT = 0.050
#: "Close to food": within 120 mm (spec §3, our choice).
D_CLOSE = 0.120


class StateVariant(Enum):
    """GMMH §6: Euclidean distances (series 1–3) or discretised ones (series 4)."""

    EUCLIDEAN = "euclidean"
    DISCRETISED = "discretised"


class FoodDistance(IntEnum):
    """GMMH series 4 relative food distance."""

    FAR = 0
    CLOSE = 1
    NEXT = 2


class PerceivedFood(IntEnum):
    """Food type as the robot knows it: unknown until EXPLORE_FOOD identifies it (spec §2.3)."""

    UNKNOWN = 0
    LIFTABLE = 1
    PUSHABLE = 2
    POISONOUS = 3


def perceived_food(food_type: FoodType | None) -> PerceivedFood:
    """The perceived type for an identified food type (``None``: not identified)."""
    return PerceivedFood.UNKNOWN if food_type is None else PerceivedFood(int(food_type) + 1)


@dataclass(frozen=True, slots=True)
class ForagingState:
    """One GMMH state vector with both distance forms, so either variant can be read off.

    Attributes:
        object_in_gripper: The gripper holds food or its optical barrier is broken.
        food_distance: Metres from the robot to the nearest food on the floor
            (the room's diagonal when there is none).
        home_distance: Metres from the robot to the centre of its home.
        at_home: The robot's centre is inside its home ellipse.
        food_type: The food type as far as the robot knows it.
        gripper_up: The arm is up.
        diagonal: The room's diagonal, the scale of normalised distances.
    """

    object_in_gripper: bool
    food_distance: float
    home_distance: float
    at_home: bool
    food_type: PerceivedFood
    gripper_up: bool
    diagonal: float

    @property
    def food_level(self) -> FoodDistance:
        """The discretised food distance (series 4)."""
        if self.food_distance <= D_NEXT:
            return FoodDistance.NEXT
        if self.food_distance <= D_CLOSE:
            return FoodDistance.CLOSE
        return FoodDistance.FAR

    def vector(
        self, variant: StateVariant = StateVariant.EUCLIDEAN, scale: float | None = None
    ) -> npt.NDArray[np.float64]:
        """The state as numbers for nearest-neighbour recall (spec §8 normalisation).

        Euclidean: [in gripper, food distance ÷ scale, home distance ÷ scale, food type
        one-hot (4), gripper up], ``scale`` being the room's diagonal unless given (give
        one fixed scale when vectors from rooms of different sizes are compared).
        Discretised: the two distances become [food level ÷ 2, at home].
        """
        one_hot = [0.0] * len(PerceivedFood)
        one_hot[int(self.food_type)] = 1.0
        if variant is StateVariant.EUCLIDEAN:
            norm = self.diagonal if scale is None else scale
            d_food = self.food_distance / norm
            d_home = self.home_distance / norm
        else:
            d_food = int(self.food_level) / 2.0
            d_home = float(self.at_home)
        return np.array(
            [float(self.object_in_gripper), d_food, d_home, *one_hot, float(self.gripper_up)],
            dtype=np.float64,
        )


def foraging_state(
    world: World,
    robot: int,
    identified: FoodType | None = None,
    *,
    use_camera: bool = True,
) -> ForagingState:
    """The GMMH state vector of robot ``robot``.

    Positions come from the overhead camera's last (stale, quantised) view when the
    world runs one and ``use_camera`` is set, which is where GMMH's noisy experience
    vectors come from (§7); otherwise from the true positions.

    Args:
        world: The world.
        robot: The robot's index.
        identified: The food type the robot has identified by exploring, if any.
        use_camera: Read positions from the camera rather than the world.
    """
    me = world.robots[robot]
    room = world.arena.rooms[me.room]
    if use_camera and world.config.camera:
        view = world.camera[robot]
        x, y, _ = view.pose
        foods = [(ox, oy) for j, ox, oy in view.objects if _is_floor_food(world, j, robot)]
    else:
        x, y = me.x, me.y
        foods = [
            (world.objects[j].x, world.objects[j].y)
            for j in world.objects_in_room(me.room)
            if _is_floor_food(world, j, robot)
        ]
    d_food = min((math.hypot(fx - x, fy - y) for fx, fy in foods), default=room.diagonal)
    home = room.home
    d_home = home.distance(x, y) if home is not None else room.diagonal
    at_home = home.contains(x, y) if home is not None else False
    return ForagingState(
        object_in_gripper=me.object_in_gripper,
        food_distance=d_food,
        home_distance=d_home,
        at_home=at_home,
        food_type=perceived_food(identified),
        gripper_up=me.arm is Arm.UP,
        diagonal=room.diagonal,
    )


def _is_floor_food(world: World, j: int, robot: int) -> bool:
    o = world.objects[j]
    return o.kind is Kind.FOOD and not o.collected and o.held_by != robot
