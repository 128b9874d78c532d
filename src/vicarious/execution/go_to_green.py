"""CH §4.2's go-to-green task: the demonstrator, the primed Q(λ) imitator and its episodes.

Shared by ``vl-curves`` (CH Figure 3) and ``negative-signal`` (CH Figure 4), so that
neither experiment reads the other's module.
"""

from __future__ import annotations

import dataclasses
from collections import deque
from dataclasses import asdict, dataclass
from typing import Any, NamedTuple, Self

import numpy as np
import numpy.typing as npt

from vicarious.behaviours import Approach
from vicarious.behaviours.reactive import nearest_of_colour
from vicarious.envs import GO_TO_GREEN_ACTIONS, GoToGreenEnv
from vicarious.errors import ConfigError
from vicarious.perception import sector_input
from vicarious.reactive import WatkinsQLambda
from vicarious.world import VL_LAYOUTS, Action, Colour, World, ch_vl_scene
from vicarious.world import constants as WC
from vicarious.world.physics import wrap_angle

__all__ = [
    "PATH_INPUTS",
    "PRIMING",
    "SECTOR_INPUTS",
    "SIMILARITY",
    "VL_IMITATORS",
    "GoToGreenConfig",
    "Signal",
    "beside_priming",
    "check_config",
    "demonstrate",
    "greedy_episode",
    "imitator_episode",
    "judged_role",
    "make_env",
    "make_imitator",
    "priming_role",
    "q_at_signal",
    "random_point_distance_cm",
    "seen_action",
]

#: Steps the demonstrator backs away after bumping red (our choice: 12 cm).
_BACK_OFF = 30
#: How a vicarious signal primes the module (``GoToGreenConfig.priming``).
PRIMING = ("action", "point", "path", "similarity")
#: Spec §10's imitators of the go-to-green task (CH §4.2), by how a signal primes: as
#: written, spec §6 revised's seen action; CH, completed, the [P] reading of CH §3.2's
#: "the eligibility trace ... is set with the input state of the model agent" that
#: reaches Figures 3-4 on root seeds 1000-1004 (docs/decisions/ch-completed.md).
VL_IMITATORS = {"as written": "action", "CH, completed": "point"}
#: The sector inputs (``GoToGreenConfig.sector_input``).
SECTOR_INPUTS = ("graded", "binary")
#: ``path`` priming: the demonstrator's inputs, one per decision, before its signal.
PATH_INPUTS = 8
#: ``similarity`` priming: the reward per matching input, times σ.
SIMILARITY = 0.5


class Signal(NamedTuple):
    """A demonstrator's signal as the imitator sees it."""

    x: npt.NDArray[np.float64]
    """The imitator's input at the demonstrator's pose when it signalled."""
    sigma: float
    """+1 or −1."""
    path: list[npt.NDArray[np.float64]]
    """The inputs before it, one per decision of ``decision_steps`` world steps, oldest first."""
    action: int
    """What the demonstrator was seen doing over the last decision before it (an index
    into ``GO_TO_GREEN_ACTIONS``, ``seen_action``)."""


@dataclass(frozen=True)
class GoToGreenConfig:
    """Settings of the go-to-green task of CH §4.2 (``vl-curves``, ``negative-signal``)."""

    seed: int = 0
    """Root seed; run k draws the demonstration, the learner and the scenes from (seed, k)."""
    quick: bool = False
    """Shrink the experiment for tests: 2 runs of 3 episodes."""
    runs: int = 10
    """Runs per condition (CH Fig. 3: ten)."""
    episodes: int = 10
    """Episodes per run (our choice: CH's curves flatten well within ten)."""
    max_steps: int = 6000
    """Step cap of one episode (0.1 s steps: 600 simulated seconds). Our choice: at 300 s
    most of the baseline's first episodes end at the cap, so its curve would measure the
    cap rather than learning (docs/decisions/vl-learner.md)."""
    decision_steps: int = 5
    """World steps (0.1 s each) one chosen action is held for (our choice: CH gives no
    control rate; at 0.5 s a turn is 30°, half a sector of the sector input, and forward
    is 2 cm; chosen on root seeds 1000-1003 against 1 s, docs/decisions/vl-learner.md)."""
    demonstrations: int = 1
    """Demonstrations watched before the first episode (our choice: one, as CH §4.2)."""
    bump_red: bool = True
    """The demonstrator first drives into red, so there is a −1 signal to prime with; the
    same demonstration is shown in every primed condition, only the signals used differ."""
    epsilon: float = 0.1
    """ε of the imitator's ε-greedy exploration (spec §6), constant."""
    sector_input: str = "graded"
    """The sector input (``SECTOR_INPUTS``): ``graded``, each entry 1 − d/R for the
    nearest object of that colour in the sector (R the room's diagonal), or ``binary``,
    its presence alone. CH §4.2 says each value "indicated the presence" of an object and
    gives no grading; with binary entries green ahead at 1 m and at 5 cm are one input
    and the learnt module gets worse after its first episode (docs/decisions/vl-learner.md)."""
    bias: bool = False
    """Whether φ has the constant feature: False is CH §3.5's weighted linear function of
    the input; True, spec §6's first φ = [1, x], carries the credit of driving at green to
    driving forward everywhere (docs/decisions/vl-learner.md)."""
    priming: str = VL_IMITATORS["CH, completed"]
    """How a signal primes (``PRIMING``), the imitator judged (``VL_IMITATORS``; CH,
    completed): ``action``, spec §6's trace at the input, set for
    the action the demonstrator was seen taking (``seen_action``; CH §3.2: observing "both
    the actions of and rewards to the other agent"); ``point``, the same trace set for
    every action alike (spec §6's first form); beyond the paper, ``path``, a trajectory
    trace along the demonstrator's last ``PATH_INPUTS`` observed inputs, or
    ``similarity``, a reward of ``SIMILARITY`` × σ whenever the imitator's input matches a
    primed one."""
    beside: str | None = VL_IMITATORS["as written"]
    """Also run the primed conditions with this priming on the same runs and scenes,
    reported under ``metrics["beside"]`` and drawn dashed (default: the imitator as
    written; None: ``priming`` alone)."""
    scene: str = "random"
    """The scenes' layout (``world.VL_LAYOUTS``): ``random``, every object drawn at random
    ≥ 15 cm apart (spec §1); or ``red-on-way``, CH Figure 4's scene (spec §1 revised),
    red on the robot's way to green. The demonstrations are watched in the same layout."""
    scene_beside: str | None = None
    """``vl-curves``: also run every curve in this layout, reported under
    ``metrics["scene_beside"]`` (spec §1 revised: Figure 3 runs in both scenes); None
    runs ``scene`` alone."""
    greedy_evaluation: bool = True
    """After each learning episode, run one greedy episode (ε = 0, no learning) in a scene
    of its own and record its time as ``greedy_seconds``: what the module has learnt, apart
    from its exploration."""

    @property
    def n_runs(self) -> int:
        """Runs per condition after the quick flag."""
        return min(self.runs, 2) if self.quick else self.runs

    @property
    def n_episodes(self) -> int:
        """Episodes per run after the quick flag."""
        return min(self.episodes, 3) if self.quick else self.episodes

    def scaled(self) -> Self:
        """The config after the quick flag: the fields hold what the run used."""
        return dataclasses.replace(self, runs=self.n_runs, episodes=self.n_episodes)


def _touching(world: World, colour: Colour) -> bool:
    return any(world.objects[j].colour is colour for j in world.touching[0])


def seen_action(
    before: tuple[float, float, float], after: tuple[float, float, float], seconds: float = 1.0
) -> int:
    """The VL action a robot was seen taking between two poses ``seconds`` apart.

    A turn (left for a heading that grew) when the heading changed by at least half of
    what turning for that long at 60°/s turns, forward otherwise: the imitator reads
    the demonstrator's motion in its own action set (CH §3.2: vicarious learning
    observes "both the actions of and rewards to the other agent").
    """
    turned = wrap_angle(after[2] - before[2])
    if abs(turned) >= WC.MAX_TURN_RATE * seconds / 2.0:
        return GO_TO_GREEN_ACTIONS.index("turn-left" if turned > 0 else "turn-right")
    return GO_TO_GREEN_ACTIONS.index("forward")


def demonstrate(
    rng: np.random.Generator,
    bump_red: bool = True,
    max_steps: int = 4000,
    decision_steps: int = 10,
    graded: bool = False,
    layout: str = "random",
) -> list[Signal]:
    """One demonstration in a scene of its own; the signals the imitator sees.

    The hand-coded demonstrator (``Approach``, then creeping on until contact) goes to
    red first when ``bump_red``, backs off, then goes to green. At the onset of touching
    red it signals −1, on touching green +1 (spec §3). The input paired with a signal is
    the imitator's own sensor model placed at the demonstrator's pose (CH §3.2); so are
    the inputs of its path, read every ``decision_steps`` world steps of each approach.
    ``graded`` reads the graded sector input (``GoToGreenConfig.sector_input``);
    ``layout`` is the scene's (``GoToGreenConfig.scene``).
    """

    def sense(pose: tuple[float, float, float] | None = None) -> npt.NDArray[np.float64]:
        return sector_input(world, 0, pose=pose, continuous=graded)

    world = World(ch_vl_scene(rng, layout=layout), seed=int(rng.integers(2**63 - 1)))
    events: list[Signal] = []
    was_red = _touching(world, Colour.RED)
    for colour in (Colour.RED, Colour.GREEN) if bump_red else (Colour.GREEN,):
        target = nearest_of_colour(world, 0, colour)
        if target is None:
            raise ConfigError(f"vl-curves: the scene has no {colour.name.lower()} object")
        behaviour = Approach(0, target)
        path: list[npt.NDArray[np.float64]] = []
        poses: deque[tuple[float, float, float]] = deque(maxlen=decision_steps)
        for step in range(max_steps):
            if step % decision_steps == 0:
                path.append(sense())
            poses.append(world.robots[0].pose)
            creep = Action(WC.SLOW_SPEED, WC.SLOW_SPEED)
            world.step([creep if behaviour.finished(world) else behaviour.act(world)])
            red = _touching(world, Colour.RED)
            pose = world.robots[0].pose
            seen = seen_action(poses[0], pose, len(poses) * WC.DT)
            if red and not was_red:
                events.append(Signal(sense(pose), -1.0, list(path), seen))
            was_red = red
            if colour is Colour.RED and red:
                break
            if _touching(world, Colour.GREEN):
                events.append(Signal(sense(pose), 1.0, list(path), seen))
                break
        if colour is Colour.RED:
            for _ in range(_BACK_OFF):
                world.step([Action(-WC.FAST_SPEED, -WC.FAST_SPEED)])
            was_red = _touching(world, Colour.RED)
    return events


def make_imitator(
    config: GoToGreenConfig, signals: tuple[float, ...], seed: int, rng: np.random.Generator
) -> WatkinsQLambda:
    """A fresh Q(λ) module with the paper's constants, primed by watching demonstrations.

    Args:
        config: The experiment settings.
        signals: Which signals to prime with (+1, −1); empty for the baseline.
        seed: The learner's exploration seed.
        rng: The demonstrations' generator.
    """
    reward = SIMILARITY if config.priming == "similarity" else 0.0
    agent = WatkinsQLambda(
        6, 3, epsilon=config.epsilon, bias=config.bias, seed=seed, similarity_reward=reward
    )
    agent.initialize()
    graded = config.sector_input == "graded"
    if signals:
        for _ in range(config.demonstrations):
            for event in demonstrate(
                rng,
                config.bump_red,
                decision_steps=config.decision_steps,
                graded=graded,
                layout=config.scene,
            ):
                if event.sigma in signals:
                    path = event.path[-PATH_INPUTS:] if config.priming == "path" else None
                    action = event.action if config.priming == "action" else None
                    agent.prime(event.x, event.sigma, path=path, action=action)
    return agent


#: Random points drawn per scene for the reference distance from red.
_REFERENCE_POINTS = 2000


def random_point_distance_cm(world: World, rng: np.random.Generator) -> float:
    """Mean distance from red (cm, to its edge) of robot-sized points drawn uniformly in the room.

    The distance a robot would keep from red if where it went had nothing to do with
    red: the reference against which CH Figure 4's distances read.
    """
    room = world.arena.rooms[world.robots[0].room]
    margin = WC.ROBOT_RADIUS
    x = rng.uniform(room.x0 + margin, room.x0 + room.width - margin, _REFERENCE_POINTS)
    y = rng.uniform(room.y0 + margin, room.y0 + room.height - margin, _REFERENCE_POINTS)
    reds = [o for o in world.objects if o.colour is Colour.RED]
    if not reds:
        raise ConfigError("vl-curves: the scene has no red object")
    d = np.min([np.hypot(x - o.x, y - o.y) - o.radius for o in reds], axis=0)
    return float(100.0 * d.mean())


def imitator_episode(
    agent: WatkinsQLambda, env: GoToGreenEnv, config: GoToGreenConfig, seed: int
) -> dict[str, Any]:
    """One learning episode; steps, whether green was reached, red touches, mean distance.

    Also the scene's ``random_distance_to_red_cm`` (``random_point_distance_cm``).
    """
    obs, info = env.reset(seed=seed)
    assert env.world is not None  # reset made it
    reference = random_point_distance_cm(env.world, np.random.default_rng([seed, 7]))
    action: int | None = agent.start(obs)
    steps = touches = 0
    terminated = False
    distance = 0.0
    while action is not None:
        reward = 0.0
        truncated = False
        for _ in range(config.decision_steps):
            obs, r, terminated, truncated, info = env.step(action)
            steps += 1
            reward += r
            distance += float(info["distance_to_red"])
            touches += r < 0.0 or (terminated and r < 1.0)
            if steps >= config.max_steps:
                truncated = True
            if terminated or truncated:
                break
        action = agent.step(reward, obs, terminated=terminated, truncated=truncated)
    return {
        "steps": steps,
        "seconds": steps * WC.DT,
        "reached": bool(terminated),
        "red_touches": int(touches),
        "mean_distance_to_red_cm": 100.0 * distance / steps,
        "random_distance_to_red_cm": reference,
    }


def make_env(config: GoToGreenConfig) -> GoToGreenEnv:
    """The GoToGreen-v0 task with the experiment's episode cap and sector input."""
    return GoToGreenEnv(
        max_steps=config.max_steps,
        continuous=config.sector_input == "graded",
        layout=config.scene,
    )


def greedy_episode(
    agent: WatkinsQLambda, env: GoToGreenEnv, config: GoToGreenConfig, seed: int
) -> dict[str, Any]:
    """One episode of the module's greedy policy, learning nothing: seconds and success.

    Ties among the best actions are broken at random, as the learner breaks them.
    """
    obs, _ = env.reset(seed=seed)
    ties = np.random.default_rng([seed, 11])
    steps, terminated, truncated = 0, False, False
    while not (terminated or truncated):
        q = agent.q_values(obs)
        best = np.flatnonzero(q == q.max())
        action = int(best[ties.integers(best.size)])
        for _ in range(config.decision_steps):
            obs, _, terminated, truncated, _ = env.step(action)
            steps += 1
            if terminated or truncated:
                break
    return {"greedy_seconds": steps * WC.DT, "greedy_reached": bool(terminated)}


def q_at_signal(agent: WatkinsQLambda) -> list[float] | None:
    """Q(x_m, ·) at the demonstrator's input at its +1 signal, or None if unprimed."""
    for phi_m, sigma in agent.primed_:
        if sigma > 0:
            return [float(v) for v in agent.weights_ @ phi_m]
    return None


def priming_role(priming: str) -> str:
    """The role of the imitator primed so (``VL_IMITATORS``), named by its priming."""
    role = next((r for r, p in VL_IMITATORS.items() if p == priming), "beside")
    return f"{role} ({priming} priming)"


def judged_role(doc: dict[str, Any]) -> str:
    """``priming_role`` of the priming a results document judged: its metrics' own, else
    its config's."""
    priming = doc["metrics"].get("priming", doc.get("config", {}).get("priming", "?"))
    return priming_role(str(priming))


def beside_priming(priming: str, beside: str | None) -> str | None:
    """The priming to run beside ``priming``: ``beside``, unless it is None or the same."""
    return None if beside in (None, priming) else beside


def check_config(config: GoToGreenConfig, name: str = "vl-curves") -> None:
    """Raise ``ConfigError`` for settings no run can use."""
    if (
        config.runs < 1
        or config.episodes < 1
        or config.max_steps < 1
        or config.decision_steps < 1
        or config.demonstrations < 0
        or not 0.0 <= config.epsilon <= 1.0
    ):
        raise ConfigError(f"{name}: invalid config {asdict(config)}")
    for field, value in (("priming", config.priming), ("beside", config.beside)):
        if value not in PRIMING and not (field == "beside" and value is None):
            raise ConfigError(f"{name}: {field} must be one of {PRIMING}, got {value!r}")
    for field in ("scene", "scene_beside"):
        layout = getattr(config, field)
        if layout not in VL_LAYOUTS and not (field == "scene_beside" and layout is None):
            raise ConfigError(f"{name}: {field} must be one of {VL_LAYOUTS}, got {layout!r}")
    if config.sector_input not in SECTOR_INPUTS:
        raise ConfigError(
            f"{name}: sector_input must be one of {SECTOR_INPUTS}, got {config.sector_input!r}"
        )
    for field in ("bias", "greedy_evaluation", "bump_red", "quick"):
        if not isinstance(getattr(config, field), bool):
            raise ConfigError(f"{name}: {field} must be true or false")
