"""The one-room worlds that the tests build, from one factory (``room_world``)."""

from __future__ import annotations

from collections.abc import Iterable

from vicarious.world import Arena, Home, ObjectSpec, RobotSpec, Room, World, WorldConfig

__all__ = ["room_world"]

Pose = RobotSpec | tuple[float, float] | tuple[float, float, float]


def room_world(
    robots: Iterable[Pose] = (),
    objects: Iterable[ObjectSpec] = (),
    *,
    width: float = 0.5,
    height: float | None = None,
    home: Home | None = None,
    motor_noise: float = 0.0,
    ir: bool = False,
    ir_noise: float | None = None,
    camera: bool = False,
    seed: int = 0,
) -> World:
    """A world of one ``width`` × ``height`` room (square by default) at the origin.

    Robots are ``RobotSpec``s or (x, y[, heading]) poses. Motor noise and IR are off by
    default, so that a test sees exact kinematics unless it asks otherwise.
    """
    room = Room(0.0, 0.0, width, width if height is None else height, home)
    specs = tuple(r if isinstance(r, RobotSpec) else RobotSpec(*r) for r in robots)
    extra = {} if ir_noise is None else {"ir_noise": ir_noise}
    config = WorldConfig(
        Arena("test", (room,)),
        specs,
        tuple(objects),
        motor_noise=motor_noise,
        ir=ir,
        camera=camera,
        **extra,
    )
    return World(config, seed=seed)
