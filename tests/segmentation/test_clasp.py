"""The ClaSP baseline (aeon, the ``segment`` extra): an adapter that needs the count."""

from __future__ import annotations

import builtins
import importlib.util
from typing import Any

import numpy as np
import pytest

from vicarious.segmentation import ClaSPSegmenter, SegmentationError, first_component, realdata

HAVE_AEON = importlib.util.find_spec("aeon") is not None


def test_a_multivariate_stream_is_read_along_its_first_principal_component() -> None:
    rng = np.random.default_rng(0)
    signal = np.r_[np.zeros(100), np.ones(100)]
    x = np.column_stack([signal, 3.0 * signal + 5.0, rng.normal(0, 0.01, 200)])
    pc = first_component(x)
    assert pc.shape == (200,)
    assert abs(np.corrcoef(pc, signal)[0, 1]) > 0.99
    assert np.array_equal(first_component(x[:, :1]), x[:, 0])


def test_the_count_must_be_given_and_whole() -> None:
    with pytest.raises(SegmentationError, match="n_boundaries"):
        ClaSPSegmenter(n_boundaries=0).fit(np.zeros((50, 1)))


def test_without_aeon_the_error_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    real_import = builtins.__import__

    def no_aeon(name: str, *args: Any, **kwargs: Any) -> Any:
        if name.startswith("aeon"):
            raise ImportError("No module named 'aeon'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_aeon)
    with pytest.raises(SegmentationError, match=r"vicarious\[segment\]"):
        ClaSPSegmenter().fit(np.random.default_rng(1).normal(size=(300, 1)))


@pytest.mark.slow
@pytest.mark.skipif(not HAVE_AEON, reason="aeon (the segment extra) is not installed")
def test_told_the_count_it_finds_gunpoints_change_point() -> None:
    x, truth = realdata.gun_point()
    seg = ClaSPSegmenter(n_boundaries=1, period_length=10).fit(x)
    assert seg.period_length_ == 10
    assert abs(int(seg.predict()[0]) - int(truth[0])) <= 0.01 * len(x)
