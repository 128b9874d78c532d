"""REAL data sets for segmenters: BasicMotions (UEA archive), GunPoint and ElectricDevices.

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

GunPoint and ElectricDevices are the two time-series segmentation problems that ship
inside aeon (``aeon.datasets.load_gun_point_segmentation`` and
``load_electric_devices_segmentation``, aeon 1.6.0, BSD-3-Clause): series of the UCR
archive's GunPoint and ElectricDevices classification sets grouped by class and joined,
with the joins as the change points that the loaders return (GunPoint 1,875 samples, one
change point; ElectricDevices 11,532 samples, four). They are univariate series of
repeated patterns, the regime ClaSP was built for. The values are stored unchanged, with
the loaders' change points and annotated period length (10), in
``data/gun_point_segmentation.npz`` and ``data/electric_devices_segmentation.npz``
(sha256 of aeon's CSV files: GunPoint ``08d6b47b…``, ElectricDevices ``f4c69c88…``).
"""

from __future__ import annotations

from functools import cache
from importlib import resources

import numpy as np
import numpy.typing as npt

from vicarious.segmentation._checks import SegmentationError

__all__ = [
    "BASIC_MOTIONS_CHANNELS",
    "SERIES",
    "basic_motions",
    "basic_motions_recordings",
    "electric_devices",
    "gun_point",
]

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


#: The univariate segmentation series bundled with aeon, by name, and their files.
SERIES = {
    "gunpoint": "gun_point_segmentation.npz",
    "electric-devices": "electric_devices_segmentation.npz",
}


@cache
def _load_series(name: str) -> Stream:
    path = resources.files("vicarious.segmentation") / "data" / SERIES[name]
    try:
        with resources.as_file(path) as file, np.load(file, allow_pickle=False) as data:
            series = np.asarray(data["series"], dtype=np.float64)[:, None]
            change_points = np.asarray(data["change_points"], dtype=np.int64)
    except (OSError, KeyError, ValueError) as exc:
        raise SegmentationError(f"{path}: cannot read the {name} series ({exc})") from exc
    series.flags.writeable = False
    change_points.flags.writeable = False
    return series, change_points


def gun_point() -> Stream:
    """REAL: aeon's GunPoint segmentation series, (1875, 1), and its one change point."""
    x, cps = _load_series("gunpoint")
    return x.copy(), cps.copy()


def electric_devices() -> Stream:
    """REAL: aeon's ElectricDevices segmentation series, (11532, 1), and its four change points."""
    x, cps = _load_series("electric-devices")
    return x.copy(), cps.copy()
