"""amlgym's verdict, on results documents built by its own ``collect``.

The experiments module imports without the amlgym extra (``planning.amlgym`` loads the
package only when a task runs), so these tests need neither amlgym nor Fast Downward.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from vicarious.experiments.amlgym import EXPERIMENT, QUICK_DOMAINS, AMLGymConfig, collect
from vicarious.report import verdict
from vicarious.runner.results import to_json


def _record(
    learner: str, domain: str, precision: float, recall: float, solving: float, false: float
) -> dict[str, Any]:
    """One task's record as ``planning.amlgym.evaluate`` returns it (times and model aside)."""

    def components(value: float) -> dict[str, float]:
        return {k: value for k in ("precs_pos", "precs_neg", "eff_pos", "eff_neg", "mean")}

    return {
        "learner": learner,
        "domain": domain,
        "precision": components(precision),
        "recall": components(recall),
        "solving": {
            "solving_ratio": solving,
            "false_plans_ratio": false,
            "unsolvable_ratio": 1.0 - solving - false,
            "timed_out": 0.0,
            "other_ratio": 0.0,
        },
        "model": "(define (domain learned))",
        "condition": f"{learner}/{domain}",
        "seed": 0,
    }


def _doc(ours: tuple[float, float, float, float], sam: tuple[float, float, float, float]) -> Any:
    """The results document of a quick run (both quick domains) whose learners scored so."""
    config = AMLGymConfig(quick=True, learners=("ours", "SAM"), our_planner=False)
    records = [
        _record(name, domain, *scores)
        for name, scores in (("ours", ours), ("SAM", sam))
        for domain in QUICK_DOMAINS
    ]
    result = collect(config, records)
    return to_json(
        {
            "experiment": EXPERIMENT.name,
            "paper": EXPERIMENT.paper,
            "config": dataclasses.asdict(config.scaled()),
            "metrics": result.metrics,
            "paper_values": result.paper_values,
            "runtime_s": 0.0,
        }
    )


def test_a_learner_that_misses_every_goal_is_not_reproduced() -> None:
    # Below every goal (precision .95, recall .98, solving > .9, no false plan), and
    # below SAM in both precision and solving on every domain.
    doc = _doc(ours=(0.5, 0.6, 0.2, 0.3), sam=(0.8, 0.9, 0.7, 0.0))
    assert not any(v for v in doc["metrics"]["goals"].values() if isinstance(v, bool))
    assert doc["metrics"]["goals"]["worse_than_sam_in_both"] == list(QUICK_DOMAINS)
    judged = verdict(doc)
    assert judged.level == "not"
    assert "precision 0.500" in judged.reason and "blocksworld, grippers" in judged.reason


def test_a_learner_that_meets_every_goal_is_reproduced() -> None:
    doc = _doc(ours=(1.0, 1.0, 1.0, 0.0), sam=(0.9, 0.9, 0.8, 0.0))
    judged = verdict(doc)
    assert judged.level == "reproduced" and "no domain" in judged.reason


def test_without_our_learner_there_is_nothing_to_judge() -> None:
    config = AMLGymConfig(quick=True, learners=("SAM",))
    records = [_record("SAM", d, 0.9, 0.9, 0.8, 0.0) for d in QUICK_DOMAINS]
    doc = to_json(
        {"experiment": "amlgym", "metrics": collect(config, records).metrics, "paper_values": {}}
    )
    assert verdict(doc).level == "not judged"
