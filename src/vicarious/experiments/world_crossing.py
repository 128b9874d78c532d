"""``world-crossing``: how long the hand-driven robot takes to cross each arena.

Neither paper reports this; it exercises the world end to end (arenas, motor noise,
walls) and anchors the time scale that the papers' step limits rest on: at the
behaviours' fast speed of 40 mm/s, the GMMH arena's 650 mm take about 16 s.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import asdict, dataclass
from typing import Any, Self

import numpy as np

from vicarious.behaviours import steer_to
from vicarious.errors import ConfigError
from vicarious.runner.base import Experiment, ExperimentResult, register
from vicarious.runner.judging import Doc, Row, Verdict, stat_row
from vicarious.runner.stats import summarise
from vicarious.world import (
    Arena,
    RobotSpec,
    World,
    WorldConfig,
    ch_arena,
    gmmh_arena,
    gmmh_corridor,
)
from vicarious.world import constants as WC

__all__ = ["ARENAS", "WorldCrossingConfig", "cross_once", "run"]

#: The arenas crossed, by name.
ARENAS: dict[str, Arena] = {
    "ch": ch_arena(),
    "gmmh-corridor": gmmh_corridor(),
    "gmmh-arena": gmmh_arena(),
}
#: Distance from the start and goal walls, metres (our choice: one body length).
_WALL_MARGIN = 0.06
#: The goal counts as reached within this distance, metres (our choice).
_REACHED = 0.02


@dataclass(frozen=True)
class WorldCrossingConfig:
    """Settings of ``world-crossing``."""

    seed: int = 0
    """Root seed; every (arena, run) draws its own stream from it."""
    quick: bool = False
    """Shrink the experiment for tests: 3 runs per arena."""
    runs: int = 10
    """Crossings per arena."""
    speed: float = WC.FAST_SPEED
    """Commanded forward speed in m/s (the behaviours' "fast" speed)."""
    motor_noise: float = WC.MOTOR_NOISE_SIGMA
    """Multiplicative wheel noise (spec §1: 5 %)."""
    heading_spread_deg: float = 20.0
    """Initial heading is drawn within ± this of the goal direction."""
    max_steps: int = 3000
    """Give up after this many steps."""

    @property
    def n_runs(self) -> int:
        """Runs per arena after the quick flag."""
        return min(self.runs, 3) if self.quick else self.runs

    def scaled(self) -> Self:
        """The config after the quick flag: the fields hold what the run used."""
        return dataclasses.replace(self, runs=self.n_runs)


def cross_once(
    arena: Arena, config: WorldCrossingConfig, seed: np.random.SeedSequence
) -> dict[str, float | int | bool]:
    """Drive from one end of ``arena``'s first room to the other; return what it took."""
    rng = np.random.default_rng(seed)
    room = arena.rooms[0]
    long_x = room.width >= room.height
    if long_x:
        start = (room.x0 + _WALL_MARGIN, room.y0 + room.height / 2.0)
        goal = (room.x1 - _WALL_MARGIN, start[1])
    else:
        start = (room.x0 + room.width / 2.0, room.y0 + _WALL_MARGIN)
        goal = (start[0], room.y1 - _WALL_MARGIN)
    direction = math.atan2(goal[1] - start[1], goal[0] - start[0])
    theta = direction + math.radians(float(rng.uniform(-1.0, 1.0)) * config.heading_spread_deg)
    world = World(
        WorldConfig(arena, (RobotSpec(*start, theta),), motor_noise=config.motor_noise, ir=False),
        seed=int(rng.integers(2**63 - 1)),
    )
    robot = world.robots[0]
    path = 0.0
    reached = False
    while world.t < config.max_steps:
        x, y = robot.x, robot.y
        world.step([steer_to(robot.pose, *goal, config.speed)])
        path += math.hypot(robot.x - x, robot.y - y)
        if math.hypot(robot.x - goal[0], robot.y - goal[1]) <= _REACHED:
            reached = True
            break
    straight = math.hypot(goal[0] - start[0], goal[1] - start[1])
    return {
        "steps": world.t,
        "seconds": world.time,
        "path_m": path,
        "straight_m": straight,
        "reached": reached,
    }


def run(config: WorldCrossingConfig) -> ExperimentResult:
    """Cross every arena ``n_runs`` times; summarise the seconds taken."""
    if config.runs < 1 or config.max_steps < 1 or not 0 < config.speed <= WC.MAX_WHEEL_SPEED:
        raise ConfigError(f"world-crossing: invalid config {asdict(config)}")
    root = np.random.SeedSequence(config.seed)
    stats_rng = np.random.default_rng(root.spawn(1)[0])
    records: list[dict[str, Any]] = []
    metrics: dict[str, Any] = {}
    for a, (name, arena) in enumerate(ARENAS.items()):
        seconds = []
        paths = []
        reached = 0
        for k in range(config.n_runs):
            seed = np.random.SeedSequence([config.seed, a, k])
            out = cross_once(arena, config, seed)
            records.append({"condition": name, "seed": k, **out})
            seconds.append(float(out["seconds"]))
            paths.append(float(out["path_m"]))
            reached += bool(out["reached"])
        straight = float(records[-1]["straight_m"])
        metrics[name] = {
            "seconds": summarise(seconds, stats_rng),
            "path_m_mean": float(np.mean(paths)),
            "straight_m": straight,
            "ideal_seconds": straight / config.speed,
            "reached": reached,
            "runs": config.n_runs,
        }
    return ExperimentResult(metrics=metrics, paper_values={}, records=records)


# -- the comparison with the paper (report) ----------------------------------------


def _world_rows(doc: Doc) -> list[Row]:
    return [
        stat_row(f"{name}: seconds to cross (ideal {e['ideal_seconds']:.1f})", None, e["seconds"])
        for name, e in doc["metrics"].items()
    ]


def _world_verdict(doc: Doc) -> Verdict:
    bad = [n for n, e in doc["metrics"].items() if e["reached"] < e["runs"]]
    return Verdict(
        "n/a",
        "a world check with no paper number: "
        + ("every crossing reached its goal" if not bad else f"missed goals in {', '.join(bad)}"),
    )


EXPERIMENT = register(
    Experiment(
        compare=_world_rows,
        judge=_world_verdict,
        name="world-crossing",
        paper="none (a world check): time to cross the CH arena and the GMMH corridor and arena",
        summary="Hand-driven robot crosses each arena; seconds against distance / speed.",
        config_type=WorldCrossingConfig,
        run=run,
    )
)
