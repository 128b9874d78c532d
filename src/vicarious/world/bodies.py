"""Bodies in the world: robots with their gripper, and objects that answer capability questions."""

from __future__ import annotations

import math
from typing import NamedTuple

from vicarious.world import constants as C
from vicarious.world.types import Arm, Colour, Fingers, FoodType, Kind

__all__ = ["Action", "Robot", "WorldObject"]


class Action(NamedTuple):
    """One step's command to a robot.

    Attributes:
        left: Left wheel speed, m/s, within ±``MAX_WHEEL_SPEED``.
        right: Right wheel speed, m/s, within ±``MAX_WHEEL_SPEED``.
        arm: Arm speed in [-1, 1]: negative lowers the arm, positive raises it.
        fingers: Finger speed in [-1, 1]: negative opens, positive closes.
    """

    left: float = 0.0
    right: float = 0.0
    arm: float = 0.0
    fingers: float = 0.0


#: A robot standing still with its gripper untouched.
IDLE = Action()


class WorldObject:
    """A cylinder on the floor: a CH building block or a GMMH food item (spec §1).

    Immutable identity (colour, kind, food type, radius, room) and mutable place
    (position, who holds it, whether it was collected at a home).
    """

    __slots__ = ("collected", "colour", "food_type", "held_by", "kind", "radius", "room", "x", "y")

    def __init__(
        self,
        colour: Colour,
        kind: Kind,
        food_type: FoodType | None,
        x: float,
        y: float,
        room: int = 0,
        radius: float = C.OBJECT_RADIUS,
    ) -> None:
        self.colour = colour
        self.kind = kind
        self.food_type = food_type
        self.radius = radius
        self.room = room
        self.x = x
        self.y = y
        self.held_by = -1
        self.collected = False

    @property
    def can_lift(self) -> bool:
        """Whether a gripper closing on this object picks it up (blocks and liftable food)."""
        return self.kind is Kind.BLOCK or self.food_type is FoodType.LIFTABLE

    @property
    def can_push(self) -> bool:
        """Whether a robot pushing this object moves it (pushable food only)."""
        return self.kind is Kind.FOOD and self.food_type is FoodType.PUSHABLE

    @property
    def is_poisonous(self) -> bool:
        """Whether this is poisonous food, to be avoided."""
        return self.food_type is FoodType.POISONOUS

    @property
    def active(self) -> bool:
        """On the floor and taking part in contacts: neither held nor collected."""
        return self.held_by < 0 and not self.collected

    def __repr__(self) -> str:
        food = f", {self.food_type.name.lower()}" if self.food_type is not None else ""
        return (
            f"WorldObject({self.colour.name.lower()} {self.kind.name.lower()}{food} "
            f"at ({self.x:.3f}, {self.y:.3f}), room {self.room})"
        )


class Robot:
    """A differential-drive Khepera with a gripper turret (spec §1).

    The gripper's states are discrete: the arm is UP or DOWN, the fingers OPEN,
    CLOSED or HOLDING an object. They move at a finite speed (spec §1): ``arm_travel``
    and ``finger_travel`` are the shares of the move toward the other state done so
    far, in [0, 1); ``arm`` and ``fingers`` are the states last reached, and change
    when a move completes. ``barrier`` is the optical barrier: the index of the object
    whose centre lies in the claw box while the arm is down and the fingers open,
    else -1.
    """

    __slots__ = (
        "arm",
        "arm_travel",
        "barrier",
        "finger_travel",
        "fingers",
        "held",
        "ir",
        "name",
        "room",
        "theta",
        "x",
        "y",
    )

    def __init__(self, x: float, y: float, theta: float, room: int = 0, name: str = "") -> None:
        self.name = name
        self.room = room
        self.x = x
        self.y = y
        self.theta = theta
        self.arm = Arm.DOWN
        self.fingers = Fingers.OPEN
        self.arm_travel = 0.0
        self.finger_travel = 0.0
        self.held = -1
        self.barrier = -1
        self.ir: tuple[float, ...] = (0.0,) * len(C.IR_DIRECTIONS_DEG)

    @property
    def pose(self) -> tuple[float, float, float]:
        """(x, y, heading) in metres and radians."""
        return self.x, self.y, self.theta

    @property
    def grasp_point(self) -> tuple[float, float]:
        """The point ``GRASP_DISTANCE`` ahead of the centre where a held object sits."""
        return (
            self.x + C.GRASP_DISTANCE * math.cos(self.theta),
            self.y + C.GRASP_DISTANCE * math.sin(self.theta),
        )

    @property
    def gripper_moving(self) -> bool:
        """Whether the arm or the fingers are part-way through a move."""
        return self.arm_travel > 0.0 or self.finger_travel > 0.0

    @property
    def holding(self) -> bool:
        """Whether the fingers hold an object."""
        return self.held >= 0

    @property
    def object_in_gripper(self) -> bool:
        """GMMH §3 "object presence of the gripper": holding, or the optical barrier broken."""
        return self.held >= 0 or self.barrier >= 0

    def __repr__(self) -> str:
        return (
            f"Robot({self.name or '?'} at ({self.x:.3f}, {self.y:.3f}, "
            f"{math.degrees(self.theta):.0f}°), arm {self.arm.name}, fingers {self.fingers.name})"
        )
