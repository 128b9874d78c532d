"""The exception family and the seed check every seeded entry point shares."""

from __future__ import annotations

import numpy as np
import pytest

from vicarious.behaviours import scenario_seeds
from vicarious.errors import ConfigError, VicariousError, check_seed
from vicarious.execution import observe
from vicarious.foraging import training_pool


def test_check_seed_takes_whole_numbers_from_zero() -> None:
    assert check_seed(0, "x") == 0 and check_seed(np.int64(3), "x") == 3
    for bad in (-1, True, 1.5, "2", None):
        with pytest.raises(ConfigError, match="here: seed must be a whole number"):
            check_seed(bad, "here")
    assert issubclass(ConfigError, VicariousError) and issubclass(ConfigError, ValueError)


def test_seeded_entry_points_refuse_a_negative_seed() -> None:
    for name, call in (
        ("scenario_seeds", lambda: scenario_seeds(-1)),
        ("training_pool", lambda: training_pool(-1, 1)),
        ("observe", lambda: observe([], (), seed=-1)),
    ):
        with pytest.raises(ConfigError, match=f"{name}: seed"):
            call()
