"""The simulated Khepera world: bodies, one seeded generator, stepping, and replayable state."""

from __future__ import annotations

import copy
import math
from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt

from vicarious.errors import ActionError
from vicarious.world import constants as C
from vicarious.world import render as _render
from vicarious.world.arena import Arena, Room
from vicarious.world.bodies import Action, Robot, WorldObject
from vicarious.world.config import WorldConfig
from vicarious.world.physics import (
    apply_gripper,
    claw_object,
    drive,
    resolve_contacts,
    separate_robots,
    wrap_angle,
)
from vicarious.world.sensors import camera_quantise, ir_distances, ir_response
from vicarious.world.state import ROBOT_FIELDS, check_state
from vicarious.world.types import Arm, Fingers, Kind

__all__ = ["CameraView", "World", "WorldState"]

#: A world state as returned by ``World.get_state()``: plain arrays and the generator state.
WorldState = dict[str, Any]

_STATE_VERSION = 2
_N_IR = len(C.IR_DIRECTIONS_DEG)


class CameraView(NamedTuple):
    """What the overhead camera last told one robot (GMMH §3), positions on a 1 mm grid.

    Attributes:
        step: The world step at which the view was taken.
        pose: The robot's own (x, y, heading).
        objects: (index, x, y) of every object on the floor of the robot's room.
    """

    step: int
    pose: tuple[float, float, float]
    objects: tuple[tuple[int, float, float], ...]


class World:
    """A Khepera arena with robots and objects, stepped 0.1 s at a time.

    Every random draw (motor noise, IR noise, camera phases) comes from the one
    generator ``np_random``, seeded at construction or ``reset(seed=...)``.

    Args:
        config: The scene; validated here.
        seed: Seed of the world's generator.

    Raises:
        ConfigError: if the scene does not fit its arena.
    """

    def __init__(self, config: WorldConfig, seed: int | None = None) -> None:
        config.validate()
        self.config = config
        self.arena: Arena = config.arena
        n_rooms = len(self.arena.rooms)
        self._room_objects: list[list[int]] = [[] for _ in range(n_rooms)]
        for j, spec in enumerate(config.objects):
            self._room_objects[spec.room].append(j)
        self._food = [j for j, spec in enumerate(config.objects) if spec.kind is Kind.FOOD]
        self._room_robots: list[list[int]] = [[] for _ in range(n_rooms)]
        for i, rspec in enumerate(config.robots):
            self._room_robots[rspec.room].append(i)
        self.robots: list[Robot] = []
        self.objects: list[WorldObject] = []
        self.np_random = np.random.default_rng(seed)
        self.t = 0
        self.touching: list[tuple[int, ...]] = []
        self.camera: list[CameraView] = []
        self.camera_phase: tuple[int, ...] = ()
        self.reset(seed=seed)

    # -- episode control -----------------------------------------------------
    def reset(self, seed: int | None = None) -> None:
        """Put every body back where the config says; reseed the generator if ``seed`` is given."""
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        cfg = self.config
        self.robots = [Robot(r.x, r.y, r.theta, r.room, r.name) for r in cfg.robots]
        self.objects = [
            WorldObject(o.colour, o.kind, o.food_type, o.x, o.y, o.room, o.radius)
            for o in cfg.objects
        ]
        self.t = 0
        n = len(self.robots)
        self.camera_phase = tuple(
            int(p) for p in self.np_random.integers(0, C.CAMERA_PERIOD, size=n)
        )
        self.touching = [() for _ in range(n)]
        self._sense(self.np_random.standard_normal(n * _N_IR).tolist() if cfg.ir else [])
        self.camera = [self._snapshot(i) for i in range(n)] if cfg.camera else []

    @property
    def time(self) -> float:
        """Simulated seconds since the reset."""
        return self.t * C.DT

    def room_of(self, robot: int) -> Room:
        """The room robot ``robot`` is in."""
        return self.arena.rooms[self.robots[robot].room]

    def objects_in_room(self, room: int) -> list[int]:
        """Indices of the objects that belong to ``room``."""
        return self._room_objects[room]

    def robots_in_room(self, room: int) -> list[int]:
        """Indices of the robots that belong to ``room``."""
        return self._room_robots[room]

    # -- stepping ------------------------------------------------------------
    def step(
        self, actions: Sequence[Action] | Sequence[Sequence[float]] | npt.NDArray[Any]
    ) -> None:
        """Advance the world by one control step (``DT`` seconds).

        Args:
            actions: One (left, right, arm, fingers) per robot, in robot order.

        Raises:
            ActionError: if the count is wrong or any value is NaN or out of range.
        """
        n = len(self.robots)
        if len(actions) != n:
            raise ActionError(f"step: expected {n} actions (one per robot), got {len(actions)}")
        cmds = [_check_action(i, a) for i, a in enumerate(actions)]
        cfg = self.config
        n_noise = n * (2 + (_N_IR if cfg.ir else 0))
        noise = self.np_random.standard_normal(n_noise).tolist()
        sigma = cfg.motor_noise
        vmax = C.MAX_WHEEL_SPEED
        rooms = self.arena.rooms
        objects = self.objects
        for i, robot in enumerate(self.robots):
            left, right, arm, fingers = cmds[i]
            room = rooms[robot.room]
            cand = self._room_objects[robot.room]
            if arm != 0.0 or fingers != 0.0:
                apply_gripper(i, robot, arm, fingers, objects, cand, room)
            left = min(max(left * (1.0 + sigma * noise[2 * i]), -vmax), vmax)
            right = min(max(right * (1.0 + sigma * noise[2 * i + 1]), -vmax), vmax)
            if left != 0.0 or right != 0.0:
                drive(robot, left, right, C.DT)
            self.touching[i] = tuple(resolve_contacts(robot, objects, cand, room))
        for room_index, members in enumerate(self._room_robots):
            for a_i in range(len(members)):
                for b_i in range(a_i + 1, len(members)):
                    separate_robots(
                        self.robots[members[a_i]], self.robots[members[b_i]], rooms[room_index]
                    )
        for robot in self.robots:
            if robot.held >= 0:
                held = objects[robot.held]
                held.x, held.y = robot.grasp_point
        for j in self._food:
            # Food that comes to rest in a home, dropped or pushed there, is collected.
            o = objects[j]
            home = rooms[o.room].home
            if o.active and home is not None and home.contains(o.x, o.y):
                o.collected = True
        self.t += 1
        self._sense(noise[2 * n :])
        if cfg.camera:
            for i, phase in enumerate(self.camera_phase):
                if (self.t + phase) % C.CAMERA_PERIOD == 0:
                    self.camera[i] = self._snapshot(i)

    def _sense(self, ir_noise: list[float]) -> None:
        objects = self.objects
        for i, robot in enumerate(self.robots):
            cand = self._room_objects[robot.room]
            robot.barrier = claw_object(robot, objects, cand)
            if not ir_noise:
                continue
            x, y = robot.x, robot.y
            circles: list[tuple[float, float, float]] = []
            for j in cand:
                o = objects[j]
                if (
                    o.active
                    and math.hypot(o.x - x, o.y - y) <= C.ROBOT_RADIUS + C.IR_RANGE + o.radius
                ):
                    circles.append((o.x, o.y, o.radius))
            for k in self._room_robots[robot.room]:
                other = self.robots[k]
                if (
                    k != i
                    and math.hypot(other.x - x, other.y - y) <= 2 * C.ROBOT_RADIUS + C.IR_RANGE
                ):
                    circles.append((other.x, other.y, C.ROBOT_RADIUS))
            dists = ir_distances(x, y, robot.theta, self.arena.rooms[robot.room], circles)
            sigma = self.config.ir_noise
            base = i * _N_IR
            readings = []
            for k, d in enumerate(dists):
                if d >= C.IR_RANGE:
                    readings.append(0.0)
                    continue
                v = ir_response(d)
                if v > 0.0:
                    v = min(max(v * (1.0 + sigma * ir_noise[base + k]), 0.0), C.IR_MAX)
                readings.append(v)
            robot.ir = tuple(readings)

    def _snapshot(self, i: int) -> CameraView:
        robot = self.robots[i]
        q = camera_quantise
        seen = tuple(
            (j, q(self.objects[j].x), q(self.objects[j].y))
            for j in self._room_objects[robot.room]
            if not self.objects[j].collected
        )
        return CameraView(self.t, (q(robot.x), q(robot.y), robot.theta), seen)

    # -- state ---------------------------------------------------------------
    def get_state(self) -> WorldState:
        """A deep copy of everything that changes: replaying from it is bit for bit."""
        n, m = len(self.robots), len(self.objects)
        robots = np.array(
            [
                (
                    r.x,
                    r.y,
                    r.theta,
                    float(r.arm),
                    float(r.fingers),
                    float(r.held),
                    float(r.barrier),
                    r.arm_travel,
                    r.finger_travel,
                )
                for r in self.robots
            ],
            dtype=np.float64,
        ).reshape(n, ROBOT_FIELDS)
        objects = np.array(
            [(o.x, o.y, float(o.held_by), float(o.collected)) for o in self.objects],
            dtype=np.float64,
        ).reshape(m, 4)
        touching = np.zeros((n, m), dtype=bool)
        for i, touched in enumerate(self.touching):
            touching[i, list(touched)] = True
        cam_pose = np.full((n, 4), np.nan)
        cam_obj = np.full((n, m, 2), np.nan)
        for i, view in enumerate(self.camera):
            cam_pose[i] = (view.step, *view.pose)
            for j, ox, oy in view.objects:
                cam_obj[i, j] = (ox, oy)
        return {
            "version": _STATE_VERSION,
            "t": self.t,
            "robots": robots,
            "ir": np.array([r.ir for r in self.robots], dtype=np.float64).reshape(n, _N_IR),
            "objects": objects,
            "touching": touching,
            "camera_phase": np.array(self.camera_phase, dtype=np.int64),
            "camera_pose": cam_pose,
            "camera_objects": cam_obj,
            "rng": copy.deepcopy(self.np_random.bit_generator.state),
        }

    def set_state(self, state: WorldState) -> None:
        """Restore a state from ``get_state()`` of a world built from the same config.

        Raises:
            StateError: naming the first field that does not fit this world.
        """
        check_state(self, state)
        for r, row in zip(self.robots, state["robots"], strict=True):
            r.x, r.y, r.theta = float(row[0]), float(row[1]), float(row[2])
            r.arm, r.fingers = Arm(int(row[3])), Fingers(int(row[4]))
            r.held, r.barrier = int(row[5]), int(row[6])
            r.arm_travel, r.finger_travel = float(row[7]), float(row[8])
        for r, ir in zip(self.robots, state["ir"], strict=True):
            r.ir = tuple(float(v) for v in ir)
        for o, row in zip(self.objects, state["objects"], strict=True):
            o.x, o.y, o.held_by, o.collected = (
                float(row[0]),
                float(row[1]),
                int(row[2]),
                bool(row[3]),
            )
        self.t = int(state["t"])
        self.touching = [tuple(int(j) for j in np.flatnonzero(row)) for row in state["touching"]]
        self.camera_phase = tuple(int(p) for p in state["camera_phase"])
        if self.config.camera:
            self.camera = []
            for i in range(len(self.robots)):
                p = state["camera_pose"][i]
                seen = tuple(
                    (j, float(xy[0]), float(xy[1]))
                    for j, xy in enumerate(state["camera_objects"][i])
                    if not math.isnan(xy[0])
                )
                self.camera.append(
                    CameraView(int(p[0]), (float(p[1]), float(p[2]), float(p[3])), seen)
                )
        self.np_random.bit_generator.state = copy.deepcopy(state["rng"])

    def nudge(self, robot: int, dx: float, dy: float, dtheta: float) -> None:
        """Shift robot ``robot`` by (dx, dy) and turn it by ``dtheta``, then resolve contacts.

        For small corrections outside the wheels' control (GMMH §5: the learner's
        "small correction step towards the position and the orientation of the
        teacher"). Touching and the optical barrier are updated; IR is not re-read.

        Raises:
            ActionError: for a non-finite shift.
        """
        if not all(math.isfinite(v) for v in (dx, dy, dtheta)):
            raise ActionError(f"nudge of robot {robot}: ({dx}, {dy}, {dtheta}) is not finite")
        r = self.robots[robot]
        r.x += dx
        r.y += dy
        r.theta = wrap_angle(r.theta + dtheta)
        room = self.arena.rooms[r.room]
        cand = self._room_objects[r.room]
        self.touching[robot] = tuple(resolve_contacts(r, self.objects, cand, room))
        if r.held >= 0:
            held = self.objects[r.held]
            held.x, held.y = r.grasp_point
        r.barrier = claw_object(r, self.objects, cand)

    # -- drawing -------------------------------------------------------------
    def render(self, *, scale: float = 500.0, show_ir: bool = False) -> npt.NDArray[np.uint8]:
        """Draw the world as an RGB array (height, width, 3); ``scale`` is pixels per metre."""
        return _render.render_world(self, scale=scale, show_ir=show_ir)


def _check_action(i: int, action: Sequence[float] | npt.NDArray[Any]) -> tuple[float, ...]:
    # Fast path on the hot loop: four finite, in-range numbers (NaN fails every comparison).
    try:
        left, right, arm, fingers = action
        left, right, arm, fingers = float(left), float(right), float(arm), float(fingers)
    except (TypeError, ValueError):
        pass
    else:
        vmax = C.MAX_WHEEL_SPEED + 1e-9
        if abs(left) <= vmax and abs(right) <= vmax and abs(arm) <= 1.0 and abs(fingers) <= 1.0:
            return left, right, arm, fingers
    try:
        left, right, arm, fingers = (float(v) for v in action)
    except (TypeError, ValueError) as exc:
        raise ActionError(
            f"action for robot {i}: expected (left, right, arm, fingers), got {action!r}"
        ) from exc
    vmax = C.MAX_WHEEL_SPEED + 1e-9
    for label, v, bound in (
        ("left", left, vmax),
        ("right", right, vmax),
        ("arm", arm, 1.0),
        ("fingers", fingers, 1.0),
    ):
        if not math.isfinite(v) or abs(v) > bound:
            raise ActionError(
                f"action for robot {i}: {label}={v} is outside [-{bound:g}, {bound:g}]"
                if math.isfinite(v)
                else f"action for robot {i}: {label} is {v}"
            )
    return left, right, arm, fingers
