"""A REAL multivariate sensor data set for segmenters: BasicMotions (UEA archive).

Everything else the segmentation experiment measures on is our own: streams from our
simulated demonstrator, and generated proxies for CH's unpublished data. BasicMotions
was recorded by others: four people wearing a smart watch (3-D accelerometer and
3-D gyroscope, 10 Hz, the rate of CH's streams) each recorded five 10-second bouts of
four activities — standing, walking, running, badminton. Source: the UEA & UCR Time
Series Classification Repository (timeseriesclassification.com), via the copy bundled
with the aeon toolkit; the 80 recordings (train and test splits together) are stored
unchanged in ``data/basic_motions.npz``.

A stream is a sequence of recordings, each of a different activity from the one before
and cut to a random length, joined end to end: its true boundaries are the joins. The
signals are real; the joins are the one constructed thing (the usual construction of
activity-segmentation benchmarks), and every result on them says so.
"""

from __future__ import annotations

from functools import cache
from importlib import resources

import numpy as np
import numpy.typing as npt

from vicarious.segmentation._checks import SegmentationError

__all__ = ["BASIC_MOTIONS_CHANNELS", "basic_motions", "basic_motions_recordings"]

#: The six channels of a BasicMotions recording.
BASIC_MOTIONS_CHANNELS = ("acc_x", "acc_y", "acc_z", "gyro_x", "gyro_y", "gyro_z")
_FILE = "basic_motions.npz"

Stream = tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]


@cache
def _load() -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int8], tuple[str, ...]]:
    path = resources.files("vicarious.segmentation") / "data" / _FILE
    try:
        with resources.as_file(path) as file, np.load(file, allow_pickle=False) as data:
            recordings = np.asarray(data["recordings"], dtype=np.float64)
            activity = np.asarray(data["activity"], dtype=np.int8)
            names = tuple(str(v) for v in data["activities"])
    except (OSError, KeyError, ValueError) as exc:
        raise SegmentationError(f"{path}: cannot read the BasicMotions data ({exc})") from exc
    recordings.flags.writeable = False
    activity.flags.writeable = False
    return recordings, activity, names


def basic_motions_recordings() -> tuple[
    npt.NDArray[np.float64], npt.NDArray[np.int8], tuple[str, ...]
]:
    """All 80 recordings (80, 6, 100), their activity index, and the activity names."""
    return _load()


def basic_motions(seed: int, *, recordings: int = 12, min_length: int = 50) -> Stream:
    """A REAL sensor stream: ``recordings`` BasicMotions bouts joined end to end.

    Each bout is drawn without replacement, of an activity other than the previous
    one's, and cut to a random window of ``min_length``-100 samples, so that segments
    have irregular lengths.

    Returns:
        (stream (n_samples, 6), boundaries): a new segment starts at each join.

    Raises:
        SegmentationError: for a bad seed, count or length.
    """
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise SegmentationError(f"basic_motions: seed must be a whole number ≥ 0, got {seed!r}")
    data, activity, _ = _load()
    n_rec, _, length = data.shape
    if isinstance(recordings, bool) or not 2 <= recordings <= n_rec // 2:
        raise SegmentationError(
            f"basic_motions: recordings must be in [2, {n_rec // 2}], got {recordings!r}"
        )
    if isinstance(min_length, bool) or not 2 <= min_length <= length:
        raise SegmentationError(
            f"basic_motions: min_length must be in [2, {length}], got {min_length!r}"
        )
    rng = np.random.default_rng(int(seed))
    pool = [int(j) for j in rng.permutation(n_rec)]
    parts: list[npt.NDArray[np.float64]] = []
    last = -1
    for _ in range(recordings):
        j = next(j for j in pool if activity[j] != last)
        pool.remove(j)
        last = int(activity[j])
        n = int(rng.integers(min_length, length + 1))
        start = int(rng.integers(0, length - n + 1))
        parts.append(data[j, :, start : start + n].T)
    starts = np.cumsum([len(p) for p in parts])[:-1]
    return np.vstack(parts), starts.astype(np.int64)
