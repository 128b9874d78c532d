"""BasicMotions: real smart-watch recordings as segmentation streams, and who holds up on them."""

from __future__ import annotations

import numpy as np
import pytest

from vicarious.segmentation import (
    BASELINES,
    SEGMENTERS,
    SegmentationError,
    f1_within_fraction,
    realdata,
)
from vicarious.segmentation.realdata import basic_motions, basic_motions_recordings


def test_the_recordings_are_the_published_set() -> None:
    data, activity, names = basic_motions_recordings()
    assert data.shape == (80, 6, 100) and data.dtype == np.float64
    assert names == ("Badminton", "Running", "Standing", "Walking")
    assert np.bincount(activity).tolist() == [20, 20, 20, 20]
    # The first value of the first training recording, as published.
    assert data[0, 0, 0] == pytest.approx(0.079106, abs=1e-9)
    assert not data.flags.writeable


def test_streams_are_seeded_joins_of_whole_windows() -> None:
    x, starts = basic_motions(3)
    again, starts2 = basic_motions(3)
    assert np.array_equal(x, again) and np.array_equal(starts, starts2)
    assert x.shape[1] == 6 and starts.size == 11
    lengths = np.diff(np.r_[0, starts, len(x)])
    assert lengths.min() >= 50 and lengths.max() <= 100
    other, _ = basic_motions(4)
    assert not np.array_equal(x[:50], other[:50])


@pytest.mark.parametrize(
    ("kwargs", "what"),
    [
        ({"seed": -1}, "seed"),
        ({"seed": 0, "recordings": 1}, "recordings"),
        ({"seed": 0, "recordings": 41}, "recordings"),
        ({"seed": 0, "min_length": 101}, "min_length"),
    ],
)
def test_bad_stream_settings(kwargs: dict[str, int], what: str) -> None:
    with pytest.raises(SegmentationError, match=what):
        basic_motions(**kwargs)


def test_change_holds_up_on_real_recordings_where_the_baselines_do_not() -> None:
    # Loose floors; the measured figures are in the segmentation experiment.
    ours, best_baseline = [], []
    for seed in range(3):
        x, truth = basic_motions(seed)
        ours.append(f1_within_fraction(truth, SEGMENTERS["change"]().fit(x).predict(), len(x)))
        best_baseline.append(
            max(
                f1_within_fraction(truth, SEGMENTERS[b]().fit(x).predict(), len(x))
                for b in BASELINES
            )
        )
    assert np.mean(ours) >= 0.7
    assert np.mean(ours) > np.mean(best_baseline) + 0.2


def test_the_aeon_series_are_stored_with_their_loaders_change_points() -> None:
    x, cps = realdata.gun_point()
    assert x.shape == (1875, 1) and cps.tolist() == [900]
    y, cps = realdata.electric_devices()
    assert y.shape == (11532, 1) and cps.tolist() == [1090, 4436, 5712, 7923]
    # Copies: a caller cannot change the stored series.
    x[0, 0] = 99.0
    assert realdata.gun_point()[0][0, 0] != 99.0
