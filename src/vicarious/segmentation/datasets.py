"""Seeded PROXY data sets for CH §4.1's Robix arm and sailboat streams, which are not available.

Neither the Robix arm programs nor the sailboat race log of CH §4.1 was published.
These generators follow the paper's one-line descriptions; they are proxies, and every
result measured on them says so. The Khepera data set needs the simulated world and
lives in ``vicarious.experiments.segmentation_ch``.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from vicarious.segmentation._checks import SegmentationError

__all__ = ["ARM_SERVOS", "SAILBOAT_CHANNELS", "robix_arm", "sailboat"]

#: Servos of the Robix arm stream: 12 rotational velocities (CH §4.1).
ARM_SERVOS = 12
#: The sailboat stream's dimensions (our choice, after CH §4.1's "course changes and
#: adjustment to the sails").
SAILBOAT_CHANNELS = ("course_change_deg", "mainsheet", "jib_sheet", "traveller")

Stream = tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]


def _rng(seed: int) -> np.random.Generator:
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise SegmentationError(f"datasets: seed must be a whole number ≥ 0, got {seed!r}")
    return np.random.default_rng(int(seed))


def _positive(name: str, value: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
        raise SegmentationError(f"datasets: {name} must be a whole number ≥ 1, got {value!r}")
    return int(value)


def robix_arm(seed: int, *, n_programs: int = 4, runs: int = 4, glitch_sd: float = 0.12) -> Stream:
    """A PROXY for CH's Robix arm stream: 12 servo velocities at 10 Hz, one row per 0.1 s.

    A program is 4-8 moves; a move drives 1-4 servos at constant whole-tick velocities
    (3-20 ticks per frame, either sign) for 2-40 frames while the others hold still,
    so velocities are constant within a step (CH §4.1). The stream runs ``runs``
    programs drawn from ``n_programs``, so steps repeat as CH §3.1.2 expects. Sensor
    noise: each reading is the velocity plus N(0, ``glitch_sd``) ticks, rounded to a
    tick, so a reading is now and then one tick off.

    Returns:
        (stream (n_samples, 12), boundaries): a new segment starts at each move but the first.
    """
    rng = _rng(seed)
    n_programs, runs = _positive("n_programs", n_programs), _positive("runs", runs)
    programs = []
    for _ in range(n_programs):
        moves = []
        for _ in range(int(rng.integers(4, 9))):
            v = np.zeros(ARM_SERVOS)
            servos = rng.choice(ARM_SERVOS, size=int(rng.integers(1, 5)), replace=False)
            v[servos] = rng.integers(3, 21, size=servos.size) * rng.choice([-1, 1], servos.size)
            length = int(np.clip(round(rng.gamma(2.0, 8.0)), 2, 40))
            moves.append((v, length))
        programs.append(moves)
    rows: list[npt.NDArray[np.float64]] = []
    starts: list[int] = []
    t = 0
    for p in rng.integers(0, n_programs, size=runs):
        for v, length in programs[int(p)]:
            starts.append(t)
            rows.append(np.repeat(v[None, :], length, axis=0))
            t += length
    clean = np.vstack(rows)
    x = np.round(clean + rng.normal(0.0, glitch_sd, clean.shape))
    return x, np.array(starts[1:], dtype=np.int64)


#: Manoeuvres: (name, weight, course change in degrees, mainsheet, jib sheet, traveller);
#: each number is a typical total magnitude, signed at random per occurrence.
_MANOEUVRES = (
    ("tack", 0.35, 90.0, 3.0, 12.0, 2.0),
    ("gybe", 0.10, 60.0, 10.0, 6.0, 4.0),
    ("mark rounding", 0.15, 45.0, 8.0, 8.0, 3.0),
    ("trim", 0.20, 0.0, 4.0, 4.0, 2.0),
    ("wind shift", 0.20, 18.0, 2.0, 2.0, 1.0),
)


def sailboat(seed: int, *, hours: float = 3.0) -> Stream:
    """A PROXY for CH's sailboat race: crew actions sampled every 30 s, 4 channels.

    A step is a crew manoeuvre (tack, gybe, mark rounding, sail trim, answer to a
    wind shift) spread over 1-3 samples, then steady sailing for 3-20 samples with the
    helm's small corrections (course σ 2°, sheets σ 0.3). Amplitudes vary by a
    log-normal factor (σ 0.3) and ramp unevenly, as a human crew's do. The labels are
    "hand" labels: a new segment starts at each manoeuvre, marked one sample early or
    late 40 % of the time, as a person scrolling a log would.

    Returns:
        (stream (n_samples, 4), labelled boundaries).
    """
    rng = _rng(seed)
    if not 0.25 <= hours <= 48.0:
        raise SegmentationError(f"datasets: hours must be in [0.25, 48], got {hours!r}")
    n_samples = int(hours * 120)  # 120 samples an hour at one per 30 s (CH §4.1)
    noise = np.array([2.0, 0.3, 0.3, 0.3])
    x = rng.normal(0.0, 1.0, (n_samples, 4)) * noise
    weights = np.array([m[1] for m in _MANOEUVRES])
    t = int(rng.integers(2, 7))
    labels: list[int] = []
    while True:
        kind = _MANOEUVRES[int(rng.choice(len(_MANOEUVRES), p=weights / weights.sum()))]
        length = int(rng.integers(1, 4))
        steady = int(rng.integers(3, 21))
        if t + length + 3 > n_samples:
            break
        total = np.array(kind[2:]) * rng.lognormal(0.0, 0.3) * rng.choice([-1, 1], 4)
        share = 0.2 + 0.8 * rng.dirichlet(np.full(length, 2.0))
        share /= share.sum()
        x[t : t + length] += share[:, None] * total[None, :]
        labels.append(t + int(rng.choice([-1, 0, 1], p=[0.2, 0.6, 0.2])))
        t += length + steady
    return x, np.array(labels, dtype=np.int64)
