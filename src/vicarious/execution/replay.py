"""Vicarious replay (beyond CH): learn from the demonstrator's own steps, its primitives inferred.

CH §3.2 defines vicarious learning as "learning by an agent from another agent by
observing both the actions of and rewards to the other agent", but its priming uses
only the input at the signal: the model's action is not observed, so every action is
moved alike (spec §6) and the greedy policy does not change. Replay reads the actions
off the demonstrator's motion instead: its path is cut into the imitator's own motor
primitives (a turn each time its heading has changed by a turn primitive's angle, a
forward move each time it has gone a forward primitive's distance, a grasp or release
when its gripper closes or opens), and the segment is fed to the module's Watkins
Q(λ) as an off-policy episode, reward +1 at the segment's end. Off by default.
"""

from __future__ import annotations

import itertools
import math

from vicarious.demonstration import Trace
from vicarious.execution.modules import DECISION_STEPS, PRIMITIVES, TURN_STEPS, ReactiveModule
from vicarious.world import World
from vicarious.world import constants as WC
from vicarious.world.physics import wrap_angle

__all__ = ["FORWARD_DISTANCE", "TURN_ANGLE", "infer_primitives", "replay_segment"]

#: How far one forward primitive drives, metres.
FORWARD_DISTANCE = WC.FAST_SPEED * DECISION_STEPS * WC.DT
#: How far one turn primitive turns, radians.
TURN_ANGLE = WC.MAX_TURN_RATE * TURN_STEPS * WC.DT
_FORWARD, _LEFT, _RIGHT = (PRIMITIVES.index(p) for p in ("forward", "turn-left", "turn-right"))
_GRASP, _RELEASE = PRIMITIVES.index("grasp"), PRIMITIVES.index("release")


def infer_primitives(trace: Trace, span: range) -> list[tuple[int, int]]:
    """The demonstrator's motion over ``span`` as (frame, primitive) decisions, in order.

    A decision's frame is where the primitive began; its input is read there.
    """
    r = trace.demonstrator_robot
    pose = trace.robot_pose[:, r, :]
    action = trace.action[:, r, :]
    out: list[tuple[int, int]] = []
    anchor = span[0]
    gripping = 0  # sign of the gripper command under way, so a run counts once
    last = span[-1]
    for t in span:
        # The action of a segment's last frame leads out of it (the demonstrator does
        # not stop to signal: it is the next step's), so only motion up to it counts.
        fingers, arm = (float(action[t, 3]), float(action[t, 2])) if t < last else (0.0, 0.0)
        grip = 1 if fingers > 0 else (-1 if fingers < 0 or arm < 0 else 0)
        if grip not in (0, gripping):
            out.append((t, _GRASP if grip > 0 else _RELEASE))
            anchor = t
        gripping = grip
        if grip != 0:
            continue
        turned = wrap_angle(float(pose[t, 2] - pose[anchor, 2]))
        moved = math.hypot(float(pose[t, 0] - pose[anchor, 0]), float(pose[t, 1] - pose[anchor, 1]))
        if abs(turned) >= TURN_ANGLE:
            out.append((anchor, _LEFT if turned > 0 else _RIGHT))
            anchor = t
        elif moved >= FORWARD_DISTANCE:
            out.append((anchor, _FORWARD))
            anchor = t
    return out


def replay_segment(
    module: ReactiveModule, trace: Trace, span: range, world: World, passes: int
) -> int:
    """Feed the segment to ``module`` ``passes`` times as an off-policy episode.

    Each decision's reward is −1 if the demonstrator signalled displeasure during it,
    else 0; the last decision is rewarded +1 and ends the episode (the step's end).

    Returns:
        The number of decisions replayed per pass (0: nothing to replay).
    """
    # A module that does not drive a primitive cannot be shown it: such decisions drop out.
    decisions = [
        (f, a) for f, p in infer_primitives(trace, span) if (a := module.action_of(p)) is not None
    ]
    if not decisions or passes <= 0:
        return 0
    robot = trace.demonstrator_robot
    frames = [f for f, _ in decisions] + [span[-1]]
    inputs = []
    for f in frames:
        trace.world_at(f, world)
        inputs.append(module.sense(world, robot))
    rewards = [
        -1.0 if bool((trace.signal[a + 1 : b + 1] < 0).any()) else 0.0
        for a, b in itertools.pairwise(frames)
    ]
    learner = module.learner
    for _ in range(passes):
        learner.start(inputs[0], action=decisions[0][1])
        for k in range(1, len(decisions)):
            learner.step(rewards[k - 1], inputs[k], next_action=decisions[k][1])
        learner.step(rewards[-1] + 1.0, inputs[-1], terminated=True)
    return len(decisions)
