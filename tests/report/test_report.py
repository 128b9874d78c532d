"""The reproduction report: coded verdicts, the table of every spec §9 number, both formats."""

from __future__ import annotations

import copy
import json
import re
from pathlib import Path
from typing import Any

import pytest

from registry_cases import quick_cases
from vicarious.cli import main
from vicarious.experiments import EXPERIMENTS, make_config
from vicarious.report import Row, compare, verdict
from vicarious.report.model import difference
from vicarious.report.paper import DEVIATION_SCOPE, DEVIATIONS, PAPER_SUMMARIES, deviations_of
from vicarious.runner.results import run_experiment

#: Every number spec §9 reports, as the report prints it in the paper column.
SPEC_9 = [
    # CH Fig. 2
    "96.8",
    "83.6",
    "100.0",
    "86.3",
    "1.0",
    "95.2",
    "4.0",
    "23.3",
    "13.8",
    "80.0",
    # CH Figs. 3-4, wall building, full planning
    "excellent in episode 1",
    "converged by episode 2",
    "33.83",
    "84.3",
    "3.2",
    "1.6",
    "1015.2",
    "1596.9 s",
    "3496.3 s",
    # GMMH series 1-4
    "53",
    "8/20",
    "68",
    "74",
    "14/20",
    "45",
    "7/24",
    "61",
    "14/24",
    "13/24",
    "69",
    "25/50",
    "rising",
    "85",
    "39/50",
    "87",
    "44/50",
    "88",
    "46/50",
    "504",
    "540",
    "19/50",
    "73",
    "34/50",
    "39/50",
]


#: The experiments that reproduce spec §9's numbers.
PAPER_RESULTS = [
    "demonstrators",
    "segmentation",
    "vl-curves",
    "negative-signal",
    *(f"forage-series{k}" for k in range(1, 5)),
]


def _series3(scores: dict[str, float], food: dict[str, int]) -> dict[str, Any]:
    summary = {"n": 25, "std": 3.0, "ci_low": 0.0, "ci_high": 0.0}
    return {
        "experiment": "forage-series3",
        "config": {"series": 3},
        "paper_values": {"1": {"score": 69, "collected": "25/50"}, "20": {"score": 88}},
        "metrics": {
            "by_n": {
                n: {
                    "score": {**summary, "mean": s},
                    "collected": food[n],
                    "possible": 50,
                    "steps_mean": 500.0,
                }
                for n, s in scores.items()
            }
        },
    }


def test_series3_verdict_has_the_gap_rule_of_the_other_series() -> None:
    good = _series3({"1": 70.0, "20": 90.0}, {"1": 30, "20": 47})
    assert verdict(good).level == "reproduced"
    far = _series3({"1": 70.0, "20": 99.5}, {"1": 30, "20": 40})
    assert verdict(far).level == "partly"
    assert "largest gap to the paper's scores 11.5 points (beyond 10)" in verdict(far).reason
    flat = _series3({"1": 95.0, "20": 80.0}, {"1": 30, "20": 40})
    assert verdict(flat).level == "not"


def test_series_verdict_asks_the_paired_gain_to_clear_zero() -> None:
    doc = _series3({"1": 70.0, "20": 90.0}, {"1": 30, "20": 47})
    gain = {"n": 25, "mean": 20.0, "std": 5.0, "ci_low": 18.0, "ci_high": 22.0}
    doc["metrics"]["by_n"]["20"]["paired"] = {
        "vs_n": 1,
        "score_gain": gain,
        "identical_share": 0.0,
    }
    assert (
        verdict(doc).level == "reproduced"
        and "gain in the same scenes +20.0" in verdict(doc).reason
    )
    # a higher mean whose paired interval reaches zero is not a rise
    gain.update(mean=1.0, ci_low=-0.5, ci_high=2.5)
    assert verdict(doc).level == "partly" and "does not rise" in verdict(doc).reason
    rows = compare(doc)
    assert any(r.label == "n=20: score gain over n=1 in the same scenes" for r in rows)
    assert any(r.label == "n=20: episodes identical to n=1's" and r.ours == "0 %" for r in rows)


def test_the_spatial_variety_pool_is_shown_but_not_judged() -> None:
    doc = _series3({"1": 95.0, "20": 80.0}, {"1": 30, "20": 40})
    gain = {"n": 25, "mean": 15.0, "std": 5.0, "ci_low": 12.0, "ci_high": 19.0}
    variety = copy.deepcopy(doc["metrics"]["by_n"])
    variety["20"]["paired"] = {"vs_n": 1, "score_gain": gain, "identical_share": 0.0}
    doc["metrics"]["spatial_variety"] = {"setup": "R", "vote": "nearest", "by_n": variety}
    # The reproduction is flat: a rise beside it does not change the verdict.
    judged = verdict(doc)
    assert judged.level == "not" and "does not rise" in judged.reason
    assert "random places (beside) the gain is +15.0" in judged.reason
    labels = [r.label for r in compare(doc)]
    assert "beyond, training setup R, n=20: score gain over n=1, same scenes" in labels


def test_every_scoped_deviation_exists_and_names_registered_experiments() -> None:
    titles = {title for title, _ in DEVIATIONS}
    assert set(DEVIATION_SCOPE) <= titles
    assert all(name in EXPERIMENTS for names in DEVIATION_SCOPE.values() for name in names)
    everyone = deviations_of(None)
    assert everyone and all(title not in DEVIATION_SCOPE for title, _ in everyone)


def test_segmentation_verdict_needs_arm_and_khepera() -> None:
    def doc(arm: tuple[float, float], khepera: tuple[float, float]) -> dict[str, Any]:
        def pr(p: float, r: float) -> dict[str, Any]:
            cell = {"precision": p, "recall": r}
            return {"tango": {"exact": cell, "pm2": cell}}

        return {
            "experiment": "segmentation",
            "paper_values": {},
            "metrics": {"arm": pr(*arm), "khepera": pr(*khepera), "sailboat": pr(5, 20)},
        }

    assert verdict(doc((96.0, 85.0), (2.0, 95.0))).level == "reproduced"
    assert verdict(doc((96.0, 85.0), (20.0, 95.0))).level == "partly"
    assert verdict(doc((50.0, 50.0), (20.0, 50.0))).level == "not"


def test_unknown_experiment_gets_generic_rows_and_no_verdict() -> None:
    doc = {
        "experiment": "someone-elses",
        "paper_values": {"time_s": 3496.3, "plan": {"length": 7}},
        "metrics": {"time_s": {"mean": 3000.0}, "plan": {"length": 7}},
    }
    rows = compare(doc)
    assert Row("time_s", 3496.3, 3000.0) in rows and Row("plan.length", 7, 7) in rows
    assert verdict(doc).level == "not judged"
    broken = copy.deepcopy(_series3({"1": 1.0}, {"1": 1}))
    del broken["metrics"]["by_n"]
    assert verdict(broken).level == "not judged"


def test_difference_of_numbers_and_shares() -> None:
    assert difference(Row("x", 53, 81.8)) == "+28.8"
    assert difference(Row("x", "8/20", "4/4")) == "+60 pp"
    assert difference(Row("x", "rising", 93.1)) == ""


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A quick reproduction of everything; its report folder."""
    out = tmp_path_factory.mktemp("report")
    args = ["reproduce", "--quick", "--no-progress", "--out", str(out), "--only", *PAPER_RESULTS]
    assert main(args) == 0
    return out


def test_report_shows_every_spec_9_number_in_a_table(quick_report: Path) -> None:
    text = (quick_report / "report" / "REPORT.md").read_text()
    cells = {
        c.strip() for line in text.splitlines() if line.startswith("|") for c in line.split("|")
    }
    missing = [value for value in SPEC_9 if value not in cells and f"{value} s" not in cells]
    assert not missing, missing
    # Registered experiments left out by --only are named, with the command that runs them.
    assert "not in this run: `vicarious reproduce --only" in text
    assert "not implemented" not in text


def test_report_has_deviations_verdicts_stats_and_figures(quick_report: Path) -> None:
    text = (quick_report / "report" / "REPORT.md").read_text()
    # The verdicts lead; each experiment's own deviations follow it; the general ones
    # close the report.
    assert text.index("## Overview") < text.index("## Deviations from the papers")
    vl = text.index("## vl-curves")
    own = text.index("**Vicarious learning: the module's input, features and control rate", vl)
    assert own < text.index("\n## ", vl + 1) < text.index("## Deviations from the papers")
    general = text[text.index("## Deviations from the papers") :]
    assert "A simulated world, not the real robots" in general
    assert "Our concrete form of vicarious priming" not in general
    assert "Khepera" in text and "proxies" in text and "does not stop to signal" in text
    assert "QUICK RUN" in text and "bootstrap" in text
    sections = re.split(r"^## ", text, flags=re.M)
    for section in sections:
        if section.startswith(("forage-series", "vl-curves", "negative-signal", "segmentation")):
            assert "**Verdict: " in section and "![" in section, section[:40]
    for name in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text):
        assert (quick_report / "report" / name).stat().st_size > 1000, name


def test_report_command_rewrites_the_same_report(quick_report: Path) -> None:
    before = (quick_report / "report" / "REPORT.md").read_text()
    assert main(["report", str(quick_report)]) == 0
    assert (quick_report / "report" / "REPORT.md").read_text() == before
    html = (quick_report / "report" / "index.html").read_text()
    assert "data:image/png;base64," in html and 'src="http' not in html and "src='" not in html


def test_two_root_seeds_give_statistics_over_the_seeds(tmp_path: Path) -> None:
    names = ["negative-signal", "world-crossing"]
    args = ["reproduce", "--quick", "--no-progress", "--seeds", "2", "--out", str(tmp_path)]
    assert main([*args, "--only", *names]) == 0
    for name in names:
        for root in (0, 1):
            assert (tmp_path / "results" / name / f"seed-{root}" / "results.json").exists()
    text = (tmp_path / "report" / "REPORT.md").read_text()
    assert "root seed(s) 0, 1" in text
    row = next(line for line in text.splitlines() if line.startswith("| red touches (with"))
    assert row.split("|")[6].strip() == "2"  # n = the two root seeds


@pytest.mark.parametrize("name", quick_cases())
def test_every_experiments_quick_results_get_a_judged_verdict(
    name: str, quick_report: Path
) -> None:
    found = sorted(quick_report.glob(f"**/{name}/results.json"))
    if found:
        doc = json.loads(found[0].read_text())
    else:
        doc = run_experiment(EXPERIMENTS[name], make_config(EXPERIMENTS[name], quick=True), None)
    judged = verdict(doc)
    assert judged.level in ("reproduced", "partly", "not", "n/a"), (name, judged)
    assert judged.reason


def test_every_experiment_says_what_the_paper_did_and_found() -> None:
    # Without an entry a section would read "What it found. see the paper values".
    assert sorted(set(EXPERIMENTS) - set(PAPER_SUMMARIES)) == []
