"""Experience files (GMMH §4): the learner's state vectors paired with the behaviours it heard."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from vicarious.behaviours import Behaviour
from vicarious.errors import DataError
from vicarious.perception import ForagingState, StateVariant
from vicarious.world import constants as WC

__all__ = [
    "DISTANCE_SCALE",
    "VECTOR_NAMES",
    "ExperienceFile",
    "encode",
]

#: Distances in Euclidean state vectors are divided by this one fixed length, the
#: diagonal of the GMMH recall arena (spec §8 "distances ÷ arena diagonal"): training
#: corridor and recall arena then share a scale, so that 5 cm means the same in both.
DISTANCE_SCALE = float(np.hypot(WC.GMMH_ARENA_WIDTH, WC.GMMH_ARENA_LENGTH))
#: Names of the 8 components of a state vector, per variant.
VECTOR_NAMES: dict[StateVariant, tuple[str, ...]] = {
    StateVariant.EUCLIDEAN: (
        "object_in_gripper",
        "food_distance",
        "home_distance",
        "food_unknown",
        "food_liftable",
        "food_pushable",
        "food_poisonous",
        "gripper_up",
    ),
    StateVariant.DISCRETISED: (
        "object_in_gripper",
        "food_level",
        "at_home",
        "food_unknown",
        "food_liftable",
        "food_pushable",
        "food_poisonous",
        "gripper_up",
    ),
}
_DIM = 8


def encode(state: ForagingState, variant: StateVariant) -> npt.NDArray[np.float64]:
    """The state vector of ``state`` as stored and recalled (fixed distance scale)."""
    return state.vector(variant, scale=DISTANCE_SCALE)


@dataclass(frozen=True, eq=False)
class ExperienceFile:
    """One training episode's experience vectors (GMMH §5: "experience file").

    Attributes:
        vectors: (N, 8) state vectors of the learner, in ``variant``'s encoding.
        behaviours: (N,) the behaviour heard with each vector (``Behaviour`` values).
        variant: The state-vector variant.
        setup: Training setup, ``"A"`` or ``"B"`` (GMMH §5), or ``"R"`` (random places,
            beyond the paper).
        complete: Whether the episode ran to the end (setup B's stop at PICK_UP_FOOD).
        seed: The training episode's seed.
        filtered: Whether only unique (vector, behaviour) pairs are kept (GMMH §6, series 3).
        source: Where it came from (a file name, for error messages).
    """

    vectors: npt.NDArray[np.float64]
    behaviours: npt.NDArray[np.int8]
    variant: StateVariant
    setup: str
    complete: bool
    seed: int
    filtered: bool = False
    source: str = field(default="<memory>")

    def __post_init__(self) -> None:
        where = f"experience file {self.source}"
        v, b = self.vectors, self.behaviours
        if v.ndim != 2 or v.shape[1] != _DIM:
            raise DataError(f"{where}: vectors must be (N, {_DIM}), got shape {v.shape}")
        if b.shape != (v.shape[0],):
            raise DataError(f"{where}: {b.shape[0]} behaviours for {v.shape[0]} vectors")
        if v.shape[0] == 0:
            raise DataError(f"{where}: holds no experience vectors")
        bad = np.flatnonzero(~np.isfinite(v).all(axis=1))
        if bad.size:
            raise DataError(f"{where}: row {int(bad[0])} has a NaN or infinite component")
        unknown = np.flatnonzero((b < 0) | (b >= len(Behaviour)))
        if unknown.size:
            row = int(unknown[0])
            raise DataError(f"{where}: row {row} has unknown behaviour {int(b[row])}")
        if self.setup not in ("A", "B", "R"):
            raise DataError(f"{where}: setup must be 'A', 'B' or 'R', got {self.setup!r}")

    def __len__(self) -> int:
        return int(self.vectors.shape[0])

    def unique_rows(self) -> npt.NDArray[np.int64]:
        """The rows ``unique`` keeps: each (vector, behaviour) pair's first, in order."""
        pairs = np.concatenate([self.vectors, self.behaviours[:, None].astype(np.float64)], axis=1)
        _, first = np.unique(pairs, axis=0, return_index=True)
        keep: npt.NDArray[np.int64] = np.sort(first).astype(np.int64)
        return keep

    def unique(self) -> ExperienceFile:
        """Only the unique (state vector, behaviour) pairs, in first-seen order (GMMH §6)."""
        keep = self.unique_rows()
        return ExperienceFile(
            self.vectors[keep],
            self.behaviours[keep],
            self.variant,
            self.setup,
            self.complete,
            self.seed,
            True,
            self.source,
        )
