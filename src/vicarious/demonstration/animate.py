"""Animating a recorded demonstration: the world frame by frame, with the step and conditions."""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
import numpy.typing as npt
from tqdm import tqdm

from vicarious.demonstration.trace import Trace
from vicarious.errors import ConfigError
from vicarious.world import Arm, Fingers, with_side_panel, write_gif

__all__ = ["animate", "annotation"]

#: Signals as written beside the animation.
_SIGNAL_TEXT = {1: "+1 (step done)", -1: "-1 (avoid!)", 0: ""}


def annotation(trace: Trace, t: int) -> list[str]:
    """The text lines written beside frame ``t``: time, step or behaviour, signal, conditions."""
    robot = trace.demonstrator_robot
    arm = Arm(int(trace.robot_arm[t, robot])).name.lower()
    fingers = Fingers(int(trace.robot_fingers[t, robot])).name.lower()
    signal = _SIGNAL_TEXT.get(int(trace.signal[t]), str(int(trace.signal[t])))
    lines = [
        f"{trace.scenario}  (seed {trace.seed})",
        f"frame {t} / {len(trace) - 1}   t = {float(trace.timestamp[t]):.1f} s",
        "",
        f"step: {trace.label_at(t)}",
        f"signal: {signal}",
        f"gripper: arm {arm}, fingers {fingers}",
        "",
        "conditions:",
    ]
    conds = sorted(trace.conditions_at(t))
    lines += [f"  {c}" for c in conds] or ["  (none)"]
    return lines


def animate(
    trace: Trace,
    path: str | Path,
    *,
    every: int = 2,
    fps: float = 10.0,
    scale: float | None = None,
    progress: bool = False,
    annotate: Callable[[Trace, int], list[str]] = annotation,
) -> Path:
    """Write an annotated GIF of ``trace``: every ``every``-th frame, and always the last.

    Args:
        trace: The demonstration.
        path: The GIF to write (atomically).
        every: Frame stride.
        fps: Frames per second of the GIF.
        scale: Pixels per metre (default: about 400 px across the arena).
        progress: Show a progress bar on stderr.
        annotate: The text lines beside frame t (default ``annotation``; an imitator
            run adds its plan and events, see ``vicarious.execution.event_panel``).

    Raises:
        ConfigError: if ``every`` or ``fps`` is not positive.
    """
    if every < 1 or not fps > 0:
        raise ConfigError(f"animate: every and fps must be positive, got {every} and {fps}")
    world = trace.world_at(0)
    if scale is None:
        scale = 400.0 / max(world.arena.width, world.arena.height)
    frames: list[npt.NDArray[np.uint8]] = []
    indices = list(range(0, len(trace), every))
    if indices[-1] != len(trace) - 1:
        indices.append(len(trace) - 1)
    for t in tqdm(indices, disable=not progress, file=sys.stderr, desc="frames", unit="frame"):
        trace.world_at(t, world)
        frames.append(with_side_panel(world.render(scale=scale), annotate(trace, t)))
    return write_gif(path, frames, fps=fps)
