"""``demonstrators``: do the hand-coded demonstrators and the foraging teacher do their jobs?

Anchors: CH §4.3 — the demonstrator built the wall in 1015.2 s on average (10 runs);
GMMH §7 — the teacher needed 540 steps on average to clear the arena of 2 foods.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Self

import numpy as np

from vicarious.behaviours import (
    SCENARIOS,
    Demonstrator,
    PlanDemonstrator,
    run_demonstration,
    wall_complete,
)
from vicarious.errors import ConfigError
from vicarious.runner.base import Experiment, ExperimentResult, register
from vicarious.runner.judging import Doc, Row, Verdict, stat_row
from vicarious.runner.stats import summarise
from vicarious.world import World

__all__ = ["SCENARIOS", "DemonstratorsConfig", "run"]

#: The scenarios measured here (``vicarious.behaviours.SCENARIOS``).
MEASURED = ("ch-demo1", "ch-demo2", "ch-wall", "gmmh-teacher")


@dataclass(frozen=True)
class DemonstratorsConfig:
    """Settings of ``demonstrators``."""

    seed: int = 0
    """Root seed; run k of scenario s uses the stream (seed, s, k)."""
    quick: bool = False
    """Shrink the experiment for tests: 3 runs per scenario."""
    runs: int = 20
    """Runs per scenario (the issue's bar: at least 19 of 20 succeed)."""
    max_steps: int = 12_000
    """Step cap of one demonstration (1,200 simulated seconds)."""

    @property
    def n_runs(self) -> int:
        """Runs per scenario after the quick flag."""
        return min(self.runs, 3) if self.quick else self.runs

    def scaled(self) -> Self:
        """The config after the quick flag: the fields hold what the run used."""
        return dataclasses.replace(self, runs=self.n_runs)


def _succeeded(name: str, world: World, demonstrator: Demonstrator) -> bool:
    if name == "ch-wall":
        return wall_complete(world)
    if isinstance(demonstrator, PlanDemonstrator):
        return demonstrator.step_index >= len(demonstrator.steps) and not demonstrator.failed
    return all(o.collected for o in world.objects)


def run(config: DemonstratorsConfig) -> ExperimentResult:
    """Run every scenario ``n_runs`` times; count successes, summarise steps and seconds."""
    if config.runs < 1 or config.max_steps < 1:
        raise ConfigError(f"demonstrators: runs and max_steps must be ≥ 1, got {config}")
    stats_rng = np.random.default_rng(np.random.SeedSequence([config.seed, 99]))
    records: list[dict[str, Any]] = []
    metrics: dict[str, Any] = {}
    for s, name in enumerate(MEASURED):
        entry = SCENARIOS[name]
        steps: list[float] = []
        ok = 0
        for k in range(config.n_runs):
            rng = np.random.default_rng(np.random.SeedSequence([config.seed, s, k]))
            world_seed = int(rng.integers(2**63 - 1))
            demonstrator = entry.demonstrator()
            world, n_steps = run_demonstration(
                entry.scene(rng), demonstrator, world_seed, config.max_steps
            )
            success = _succeeded(name, world, demonstrator)
            ok += success
            if success:
                steps.append(float(n_steps))
            records.append({"condition": name, "seed": k, "steps": n_steps, "success": success})
        metrics[name] = {
            "succeeded": ok,
            "runs": config.n_runs,
            "steps": summarise(steps, stats_rng),
            "seconds_mean": float(np.mean(steps)) * 0.1 if steps else None,
        }
    paper = {
        "ch-wall": {"seconds_mean": 1015.2, "note": "CH §4.3, demonstrator building the wall"},
        "gmmh-teacher": {"steps_mean": 540, "note": "GMMH §7, teacher clearing the arena"},
    }
    return ExperimentResult(metrics=metrics, paper_values=paper, records=records)


# -- the comparison with the paper (report) ----------------------------------------


def _demo_rows(doc: Doc) -> list[Row]:
    m, paper = doc["metrics"], doc.get("paper_values", {})
    rows = [
        Row(f"{name}: succeeded", "≥ 19/20 (our bar)", f"{e['succeeded']}/{e['runs']}")
        for name, e in m.items()
    ]
    if "ch-wall" in m:
        rows.append(
            stat_row(
                "ch-wall demonstrator: seconds",
                paper.get("ch-wall", {}).get("seconds_mean"),
                m["ch-wall"]["steps"],
                0.1,
            )
        )
    if "gmmh-teacher" in m:
        rows.append(
            stat_row(
                "gmmh-teacher: steps to clear the arena",
                paper.get("gmmh-teacher", {}).get("steps_mean"),
                m["gmmh-teacher"]["steps"],
            )
        )
    return rows


def _demo_verdict(doc: Doc) -> Verdict:
    """Our own bar, not the paper's: shown as "n/a", with what it found."""
    ok = {n: e["succeeded"] >= 0.95 * e["runs"] for n, e in doc["metrics"].items()}
    bad = [n for n, good in ok.items() if not good]
    return Verdict(
        "n/a",
        "our own bar, no paper number: "
        + (
            "every demonstrator succeeds in ≥ 95 % of runs (19/20)"
            if not bad
            else f"below 95 % success: {', '.join(bad)}"
        ),
    )


EXPERIMENT = register(
    Experiment(
        compare=_demo_rows,
        judge=_demo_verdict,
        name="demonstrators",
        paper="CH §4.3 (wall demonstrator 1015.2 s), GMMH §7 (teacher 540 steps)",
        summary="Success rate and duration of each CH demonstrator and the GMMH teacher.",
        config_type=DemonstratorsConfig,
        run=run,
    )
)
