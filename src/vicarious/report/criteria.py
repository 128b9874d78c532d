"""Per experiment: the numbers compared with the paper's, and the coded verdict criteria.

Every verdict comes from an explicit test on the results written here, never from
hand-written conclusions. An experiment without criteria gets a generic table of the
paper values it declares and the verdict "not judged".
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

__all__ = ["COMPARE", "Row", "Verdict", "compare", "verdict"]


@dataclass(frozen=True)
class Row:
    """One quantity: the paper's value beside ours.

    Attributes:
        label: What is measured.
        paper: The paper's value (number or words); None when the paper gives none.
        ours: Our value (number or words); None when not measured.
        sd: Standard deviation over the runs behind ``ours``.
        ci: 95 % bootstrap interval of the mean.
        n: Runs behind ``ours``.
    """

    label: str
    paper: float | str | None
    ours: float | str | None
    sd: float | None = None
    ci: tuple[float, float] | None = None
    n: int | None = None


@dataclass(frozen=True)
class Verdict:
    """``level`` is reproduced, partly, not, n/a or not judged; ``reason`` says why."""

    level: str
    reason: str


Doc = dict[str, Any]


def _stat(
    label: str, paper: float | str | None, summary: dict[str, Any], scale: float = 1.0
) -> Row:
    mean = summary.get("mean")
    if mean is None:
        return Row(label, paper, None, n=summary.get("n"))
    low, high = summary.get("ci_low"), summary.get("ci_high")
    ci = (low * scale, high * scale) if low is not None and high is not None else None
    sd = summary.get("std")
    return Row(label, paper, mean * scale, None if sd is None else sd * scale, ci, summary.get("n"))


def _level(ok: list[bool]) -> str:
    return "reproduced" if all(ok) else "partly" if any(ok) else "not"


# -- GMMH foraging series -------------------------------------------------------------


_FORAGE_EXTRA = (
    ("collected", "food collected"),
    ("learner_steps", "learner steps (mean)"),
    ("teacher_steps", "teacher steps (mean)"),
)


def _forage_rows(doc: Doc) -> list[Row]:
    by_n = doc["metrics"]["by_n"]
    paper = doc["paper_values"]
    rows: list[Row] = []
    for n in sorted({*by_n, *paper}, key=int):
        ours, theirs = by_n.get(n), paper.get(n, {})
        p_score = theirs.get("score", "rising" if theirs == {} and n == "3" else None)
        if ours is None:
            missing = "not run (quick)"
            rows.append(Row(f"n={n}: score", p_score, missing))
            rows += [
                Row(f"n={n}: {label}", theirs[key], missing)
                for key, label in _FORAGE_EXTRA
                if key in theirs
            ]
            continue
        rows.append(_stat(f"n={n}: score", p_score, ours["score"]))
        collected = f"{ours['collected']}/{ours['possible']}"
        found = {"collected": collected, "learner_steps": ours["steps_mean"]}
        found["teacher_steps"] = ours.get("teacher_steps_mean")
        rows += [
            Row(f"n={n}: {label}", theirs.get(key), found[key])
            for key, label in _FORAGE_EXTRA
            if key in theirs or key == "collected"
        ]
        if "steps_minus_teacher" in ours:
            label = f"n={n}: learner's steps minus the teacher's, same scenes"
            rows.append(_stat(label, None, ours["steps_minus_teacher"]))
        paired = ours.get("paired")
        if paired:
            label = f"n={n}: score gain over n={paired['vs_n']} in the same scenes"
            rows.append(_stat(label, None, paired["score_gain"]))
            rows.append(
                Row(
                    f"n={n}: episodes identical to n={paired['vs_n']}'s",
                    None,
                    f"{100 * paired['identical_share']:.0f} %",
                )
            )
    beyond = doc["metrics"].get("beyond")
    if beyond:
        for n, ours in beyond["by_n"].items():
            rows.append(
                _stat(f"beyond, {beyond['vote']} recall, n={n}: score", None, ours["score"])
            )
    variety = doc["metrics"].get("spatial_variety")
    if variety:
        where = f"beyond, training setup {variety['setup']}"
        for n, ours in variety["by_n"].items():
            food = f"{ours['collected']}/{ours['possible']}"
            rows.append(_stat(f"{where}, n={n}: score ({food} food)", None, ours["score"]))
            paired = ours.get("paired")
            if paired:
                label = f"{where}, n={n}: score gain over n={paired['vs_n']}, same scenes"
                rows.append(_stat(label, None, paired["score_gain"]))
    return rows


def _forage_verdict(doc: Doc) -> Verdict:
    by_n = doc["metrics"]["by_n"]
    paper = doc["paper_values"]
    ns = sorted(by_n, key=int)
    first, last = by_n[ns[0]]["score"]["mean"], by_n[ns[-1]]["score"]["mean"]
    gain = by_n[ns[-1]].get("paired", {}).get("score_gain")
    if gain:
        # Same scenes at every n: the rise is real only if its interval clears zero.
        rises = gain["ci_low"] > 0
        why = [
            f"score {'rises' if rises else 'does not rise'} with n ({first:.1f} → {last:.1f}; "
            f"gain in the same scenes {gain['mean']:+.1f}, 95 % CI "
            f"[{gain['ci_low']:+.1f}, {gain['ci_high']:+.1f}])"
        ]
    else:
        rises = len(ns) > 1 and last > first
        why = [f"score {'rises' if rises else 'does not rise'} with n ({first:.1f} → {last:.1f})"]
    variety = doc["metrics"].get("spatial_variety", {}).get("by_n", {})
    beside = variety.get(ns[-1], {}).get("paired", {}).get("score_gain")
    if beside:
        # Shown, not judged: the reproduction keeps GMMH's setups.
        why.append(
            f"trained at random places (beside) the gain is {beside['mean']:+.1f}, 95 % CI "
            f"[{beside['ci_low']:+.1f}, {beside['ci_high']:+.1f}]"
        )
    gaps = [abs(by_n[n]["score"]["mean"] - paper[n]["score"]) for n in paper if n in by_n]
    close = bool(gaps) and max(gaps) <= 10
    why.append(
        f"largest gap to the paper's scores {max(gaps):.1f} points "
        f"({'within' if close else 'beyond'} 10)"
        if gaps
        else "no n in common with the paper"
    )
    return Verdict(_level([rises, close]), "; ".join(why))


# -- CH experiments --------------------------------------------------------------------


def _seg_rows(doc: Doc) -> list[Row]:
    paper = doc["paper_values"].get("tango", {})
    rows = []
    for name in ("arm", "khepera", "sailboat"):
        ours = doc["metrics"].get(name, {}).get("tango")
        tag = f"{name} (PROXY)" if name in ("arm", "sailboat") else name
        for match, words in (("exact", "exact"), ("pm2", "±2")):
            for what in ("precision", "recall"):
                rows.append(
                    Row(
                        f"{tag}, {words}: {what} %",
                        paper.get(name, {}).get(match, {}).get(what),
                        None if ours is None else ours[match][what],
                    )
                )
    # Beyond the paper: every segmenter on every data set, F1 at ±2 and ±1 % and covering.
    for name, by_method in doc["metrics"].items():
        if not isinstance(by_method, dict) or name == "proxies":
            continue
        tag = " (PROXY)" if name in ("arm", "sailboat") else ""
        for method, ours in by_method.items():
            if method == "tango" and name in ("arm", "khepera", "sailboat"):
                continue
            rows.append(
                Row(
                    f"beyond: {method} on {name}{tag}, F1 ±2 / ±1 % / covering",
                    None,
                    f"{ours['f1_pm2']:.2f} / {ours['f1_1pct']:.2f} / {ours['covering']:.2f}",
                )
            )
    return rows


def _seg_verdict(doc: Doc) -> Verdict:
    m = doc["metrics"]
    arm, khep = m["arm"]["tango"]["exact"], m["khepera"]["tango"]["exact"]
    khep2 = m["khepera"]["tango"]["pm2"]
    arm_ok = arm["precision"] >= 90 and arm["recall"] >= 80
    khep_ok = khep["precision"] < 10 and khep["recall"] >= 90
    khep2_ok = khep2["precision"] < 10 and khep2["recall"] >= 95
    return Verdict(
        _level([arm_ok, khep_ok, khep2_ok]),
        f"arm (proxy) exact P {arm['precision']:.1f} / R {arm['recall']:.1f} "
        f"({'meets' if arm_ok else 'misses'} P ≥ 90, R ≥ 80); Khepera exact P "
        f"{khep['precision']:.1f} / R {khep['recall']:.1f} "
        f"({'meets' if khep_ok else 'misses'} P < 10, R ≥ 90) and ±2 P "
        f"{khep2['precision']:.1f} / R {khep2['recall']:.1f} "
        f"({'meets' if khep2_ok else 'misses'} P < 10, R ≥ 95): the paper's over-segmentation",
    )


def _vl_goal_rows(goals: Doc, how: str = "") -> list[Row]:
    """The Figure 3 goals (``vl_curves._goals``) as rows: the claim each reads, and its bar."""
    return [
        Row(
            f"{how}+1 primed ep. 1 / baseline ep. 1 (≤ 1/3)",
            "excellent in episode 1",
            goals["positive_ep1_over_baseline_ep1"],
        ),
        Row(
            f"{how}+1 primed: share of episodes 2 on that reach green (≥ 0.95)",
            "converged by episode 2",
            goals["positive_reached_from_ep2"],
        ),
        Row(
            f"{how}+1 primed: mean of episodes 2 on / final level (≤ 1.2)",
            "converged by episode 2",
            goals["positive_from_ep2_over_final"],
        ),
        Row(
            f"{how}baseline: last episode / first (< 0.5)",
            "learns purely through reinforcement",
            goals["baseline_last_over_first"],
        ),
    ]


def _vl_rows(doc: Doc) -> list[Row]:
    m = doc["metrics"]
    rows = [
        _stat("baseline, episode 1: seconds to green", None, m["baseline"]["steps"][0], 0.1),
        _stat(
            "+1 primed, episode 1: seconds",
            "excellent in episode 1",
            m["positive"]["steps"][0],
            0.1,
        ),
        _stat(
            "+1 and −1 primed, episode 1: seconds",
            "slower than +1, much faster than baseline",
            m["positive+negative"]["steps"][0],
            0.1,
        ),
        *_vl_goal_rows(m["goals"]),
    ]
    beside = m.get("beside")
    if beside:
        how = f"beside, {beside['priming']} priming: "
        rows += [
            _stat(f"{how}+1 primed, episode 1: seconds", None, beside["positive"]["steps"][0], 0.1),
            _stat(
                f"{how}+1 and −1 primed, episode 1: seconds",
                None,
                beside["positive+negative"]["steps"][0],
                0.1,
            ),
            *[Row(r.label, None, r.ours) for r in _vl_goal_rows(beside["goals"], how)],
        ]
    return rows


def _vl_verdict(doc: Doc) -> Verdict:
    g = doc["metrics"]["goals"]
    checks = [
        (
            g["positive_ep1_over_baseline_ep1"] <= 1 / 3,
            f"+1 primed episode 1 takes {g['positive_ep1_over_baseline_ep1']:.2f} of the baseline's"
            " (≤ 1/3)",
        ),
        (
            g["positive_reached_from_ep2"] >= 0.95,
            f"reaches green in {100 * g['positive_reached_from_ep2']:.0f} % of episodes 2 on"
            " (≥ 95 %)",
        ),
        (
            g["positive_from_ep2_over_final"] <= 1.2,
            f"their mean is {g['positive_from_ep2_over_final']:.2f} of its final level (≤ 1.2)",
        ),
        (
            g["baseline_last_over_first"] < 0.5,
            f"the baseline's last episode takes {g['baseline_last_over_first']:.2f} of its first"
            " (< 0.5)",
        ),
        (bool(g["positive+negative_ep1_between"]), "+1/−1 primed episode 1 lies between the two"),
    ]
    reason = "; ".join(("meets: " if ok else "misses: ") + text for ok, text in checks)
    return Verdict(_level([ok for ok, _ in checks]), reason)


#: negative-signal's two measures, each reported without and with the −1 signal.
_NEG_MEASURES = (("avg_distance_cm", "average distance from red, cm"), ("touches", "red touches"))


def _neg_rows(doc: Doc) -> list[Row]:
    m, p = doc["metrics"], doc["paper_values"]
    rows = [
        _stat(f"{what} ({c} −1 signal)", p[key][c], m[key][c])
        for key, what in _NEG_MEASURES
        for c in ("without", "with")
    ]
    if "random_point_distance_cm" in m:
        rows.append(
            _stat(
                "reference: random points of the same scenes, distance from red, cm",
                None,
                m["random_point_distance_cm"],
            )
        )
    beside = m.get("beside")
    if beside:
        rows += [
            _stat(
                f"beside, {beside['priming']} priming: {what} ({c} −1 signal)", None, beside[key][c]
            )
            for key, what in _NEG_MEASURES
            for c in ("without", "with")
        ]
    return rows


def _neg_verdict(doc: Doc) -> Verdict:
    m = doc["metrics"]
    g = m["goals"]
    d = m["avg_distance_cm"]
    diff = m.get("avg_distance_cm_difference")
    where = f" ({d['with']['mean']:.1f} cm against {d['without']['mean']:.1f}"
    if diff is not None:
        where += (
            f"; paired difference {diff['mean']:+.1f} cm, 95 % interval "
            f"[{diff['ci_low']:+.1f}, {diff['ci_high']:+.1f}], judged against 0"
        )
    ref = m.get("random_point_distance_cm", {}).get("mean")
    where += ")" if ref is None else f"; a random point of the same scenes: {ref:.1f} cm)"
    t = m["touches"]
    return Verdict(
        _level([g["farther_with"], g["fewer_touches_with"]]),
        "with the −1 signal the imitator keeps "
        + ("farther from" if g["farther_with"] else "no surely farther from")
        + " red"
        + where
        + " and touches it "
        + ("less" if g["fewer_touches_with"] else "no less")
        + f" often ({t['with']['mean']:.1f} against {t['without']['mean']:.1f} touches)",
    )


def _demo_rows(doc: Doc) -> list[Row]:
    m, paper = doc["metrics"], doc.get("paper_values", {})
    rows = [
        Row(f"{name}: succeeded", "≥ 19/20 (our bar)", f"{e['succeeded']}/{e['runs']}")
        for name, e in m.items()
    ]
    if "ch-wall" in m:
        rows.append(
            _stat(
                "ch-wall demonstrator: seconds",
                paper.get("ch-wall", {}).get("seconds_mean"),
                m["ch-wall"]["steps"],
                0.1,
            )
        )
    if "gmmh-teacher" in m:
        rows.append(
            _stat(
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


def _world_rows(doc: Doc) -> list[Row]:
    return [
        _stat(f"{name}: seconds to cross (ideal {e['ideal_seconds']:.1f})", None, e["seconds"])
        for name, e in doc["metrics"].items()
    ]


def _world_verdict(doc: Doc) -> Verdict:
    bad = [n for n, e in doc["metrics"].items() if e["reached"] < e["runs"]]
    return Verdict(
        "n/a",
        "a world check with no paper number: "
        + ("every crossing reached its goal" if not bad else f"missed goals in {', '.join(bad)}"),
    )


# -- CH planning: operators, plans and the imitator ----------------------------------------

_SPEC_PLANS = {
    "plan1": "Op0 Op1 Op2 Op3",
    "plan2": "Op4 Op8 Op1 Op2 Op3",
    "plan3": "Op4 Op5 Op7 Op8 Op1 Op2 Op3",
}


def _ops_rows(doc: Doc) -> list[Row]:
    m = doc["metrics"]
    rows = [
        Row(
            f"Figure 7 row {name} (implied Near-X aside)",
            "as in Figure 7",
            "matches" if ok else "differs",
        )
        for name, ok in m["row_matches"].items()
    ]
    for key, target in _SPEC_PLANS.items():
        for where in ("plans_on_figure7", "plans_on_learned"):
            got = " ".join(m[where][key]) if m[where].get(key) else "none"
            rows.append(Row(f"{key} on {where[9:]} operators", target, got))
    return rows


def _ops_verdict(doc: Doc) -> Verdict:
    """Judged on the learned operators alone: their rows and the plans made from them."""
    m = doc["metrics"]
    rows = [bool(v) for v in m["row_matches"].values()]
    plans = [" ".join(m["plans_on_learned"].get(k) or []) == t for k, t in _SPEC_PLANS.items()]
    return Verdict(
        _level(rows + plans),
        f"{sum(rows)}/{len(rows)} learned operator rows as in Figure 7; "
        f"{sum(plans)}/{len(plans)} plans on the learned operators as CH §4.4 describes them "
        "(plan 2 from the empty state)",
    )


def _full_rows(doc: Doc) -> list[Row]:
    m, paper = doc["metrics"], doc.get("paper_values", {})
    runs = m["runs"]
    rows = [
        Row(
            "Figure 7 rows matching (implied Near-X aside)",
            "9/9",
            f"{m['figure7_rows_matching']}/9",
        ),
        Row("runs that reached the goal", paper.get("succeeded"), f"{m['succeeded']}/{runs}"),
        _stat(
            "time to complete, simulated s (successful runs)", paper.get("time_s_mean"), m["time_s"]
        ),
    ]
    labels = {
        "plan1_is_op0_op1_op2_op3": "plan 1 = Op0 Op1 Op2 Op3",
        "first_repair_deletes_clear_green_from_op0": "first repair: Clear-Green deleted from Op0",
        "plan2_begins_op4_uses_op8": "plan 2 begins Op4 and uses Op8",
        "plan3_has_op5_op7_before_op8": "plan 3 has Op5 and Op7 before Op8",
        "final_has_op5_op7_before_op8": "final plan has Op5 and Op7 before Op8",
    }
    for key, label in labels.items():
        rows.append(
            Row(f"runs where {label}", "the paper's run", f"{m['plan_targets_met'][key]}/{runs}")
        )
    routes = m.get("routes")
    if routes is not None:
        # CH's imitator moved red and carried green to blue; the goal also holds when
        # blue is brought to green where it stands blocked.
        rows.append(
            Row(
                "runs that carried green to blue (CH's route)",
                f"{runs}/{runs}",
                f"{routes['green carried']}/{runs}",
            )
        )
    beside = (
        ("improved", "improved imitator (guard, safe exploration, action priming)", False),
        ("ch_plans", "imitator that makes CH's plans", True),
    )
    for key, label, with_targets in beside:
        other = m.get(key)
        if other is not None:
            rows += _beside_rows(other, label, labels if with_targets else {}, paper)
    return rows


def _beside_rows(other: Doc, label: str, targets: dict[str, str], paper: Doc) -> list[Row]:
    """An imitator run beside CH's: its goals, its time and the plan targets named."""
    runs = f"/{other['runs']}"
    rows = [
        Row(
            f"{label}: runs that reached the goal",
            paper.get("succeeded"),
            f"{other['succeeded']}{runs}",
        ),
        _stat(f"{label}: time to complete, simulated s", paper.get("time_s_mean"), other["time_s"]),
    ]
    for key, target in targets.items():
        met = other["plan_targets_met"][key]
        rows.append(Row(f"{label}: runs where {target}", "the paper's run", f"{met}{runs}"))
    return rows


def _full_verdict(doc: Doc) -> Verdict:
    """CH's imitator against the paper: every run reaches the goal, in no more than the
    paper's mean time, and each plan target of spec §7 holds in ≥ 80 % of runs."""
    m, paper = doc["metrics"], doc.get("paper_values", {})
    runs = m["runs"]
    met = m["plan_targets_met"]
    limit = paper.get("time_s_mean")
    mean = m["time_s"].get("mean")
    in_time = limit is not None and mean is not None and mean <= limit
    targets = [met[k] >= 0.8 * runs for k in met]
    ok = [m["succeeded"] == runs, in_time, *targets]
    routes = m.get("routes")
    how = (
        ""
        if routes is None
        else f", {routes['blue brought to green']} of them by bringing blue to the blocked green"
    )
    planned = m.get("ch_plans")
    beside = ""
    if planned is not None:
        held = sum(v >= 0.8 * planned["runs"] for v in planned["plan_targets_met"].values())
        beside = (
            f" (beyond the paper, the imitator that makes CH's plans: "
            f"{planned['succeeded']}/{planned['runs']} reached the goal, targets met in "
            f"≥ 80 % of runs: {held}/{len(planned['plan_targets_met'])})"
        )
    took = "no run finished" if mean is None else f"in {mean:.0f} s on average"
    return Verdict(
        _level(ok),
        f"{m['succeeded']}/{runs} runs reached the goal{how}, {took} (the paper: "
        f"{limit} s); plan-sequence targets met in ≥ 80 % of runs: "
        f"{sum(targets)}/{len(targets)}{beside}",
    )


def _wall_rows(doc: Doc) -> list[Row]:
    m, paper = doc["metrics"], doc.get("paper_values", {})
    walls = f"{paper['runs']}/{paper['runs']}" if "runs" in paper else None
    rows = [
        _stat(
            "demonstrator: time to build the wall, s",
            paper.get("demonstrator", {}).get("time_s_mean"),
            m["demonstrator"]["time_s"],
        ),
        Row(
            "demonstrator: walls completed",
            walls,
            f"{m['demonstrator']['succeeded']}/{m['demonstrator']['runs']}",
        ),
    ]
    for name, label in (("faithful", "imitator (CH)"), ("improved", "imitator, improved")):
        c = m[name]
        faithful = name == "faithful"
        rows += [
            Row(
                f"{label}: walls completed",
                walls if faithful else None,
                f"{c['succeeded']}/{c['runs']}",
            ),
            _stat(
                f"{label}: time to build the wall, s (completed runs)",
                paper.get("imitator", {}).get("time_s_mean") if faithful else None,
                c["time_s"],
            ),
            Row(
                f"{label}: time / demonstrator's",
                paper.get("ratio") if faithful else None,
                c["ratio_to_demonstrator"],
            ),
        ]
    for name, c in m.items():
        if name.startswith("improved-"):
            beside = name.startswith("improved-watched-") or name == "improved-nearest"
            kind = "beside" if beside else "ablation"
            ratio = c.get("ratio_to_demonstrator")
            times = "—" if ratio is None else f"{ratio:.2f}×"
            rows.append(
                Row(
                    f"{kind} {name}: walls completed; median s (unfinished at the cap); "
                    "mean time / demonstrator's",
                    None,
                    f"{c['succeeded']}/{c['runs']}; {c['median_s_failures_at_cap']:.0f}; {times}",
                )
            )
    held = m.get("demonstrator-primitives")
    if held is not None:
        same = held.get("ratio_same_runs")
        rows.append(
            Row(
                "beside demonstrator-primitives (its own policy held to the imitator's motor "
                "primitives): walls completed; time / demonstrator's on the runs both finished",
                None,
                f"{held['succeeded']}/{held['runs']}; " + ("—" if same is None else f"{same:.2f}×"),
            )
        )
    return rows


def _wall_verdict(doc: Doc) -> Verdict:
    """CH's imitator against the paper: its 10 walls, at most its ratio to the
    demonstrator (1596.9 s / 1015.2 s = 1.57) in the same scenes."""
    m, paper = doc["metrics"], doc["paper_values"]
    faithful, improved = m["faithful"], m["improved"]
    ratio = faithful["ratio_to_demonstrator"]
    bar = paper["ratio"]
    ok = [
        m["demonstrator"]["succeeded"] == m["demonstrator"]["runs"],
        faithful["succeeded"] >= 0.9 * faithful["runs"],
        ratio is not None and ratio <= bar,
    ]
    best = improved["ratio_to_demonstrator"]
    at = "" if ratio is None else f", at {ratio:.2f}× the demonstrator's time"
    return Verdict(
        _level(ok),
        f"CH's imitator completed {faithful['succeeded']}/{faithful['runs']} walls within "
        f"{m['max_time_s']:.0f} s{at} (the paper: {paper['runs']}/{paper['runs']} at "
        f"{bar:.2f}×); beyond the paper, the improved one "
        f"{improved['succeeded']}/{improved['runs']}"
        + (f", at {best:.2f}×" if best is not None else ""),
    )


# -- registry and fallbacks --------------------------------------------------------------

Rules = tuple[Callable[[Doc], list[Row]], Callable[[Doc], Verdict]]
#: Coded rows and verdicts by experiment name.
COMPARE: dict[str, Rules] = {
    "world-crossing": (_world_rows, _world_verdict),
    "demonstrators": (_demo_rows, _demo_verdict),
    "segmentation": (_seg_rows, _seg_verdict),
    "vl-curves": (_vl_rows, _vl_verdict),
    "negative-signal": (_neg_rows, _neg_verdict),
    "ch-planning-operators": (_ops_rows, _ops_verdict),
    "full-planning": (_full_rows, _full_verdict),
    "wall-building": (_wall_rows, _wall_verdict),
    **{f"forage-series{k}": (_forage_rows, _forage_verdict) for k in range(1, 5)},
}


def _leaves(value: Any, prefix: str = "") -> list[tuple[str, Any]]:
    if isinstance(value, dict):
        return [leaf for k, v in value.items() for leaf in _leaves(v, f"{prefix}{k}.")]
    return [(prefix.rstrip("."), value)]


def _lookup(metrics: Any, path: str) -> Any:
    for part in path.split("."):
        if not isinstance(metrics, dict) or part not in metrics:
            return None
        metrics = metrics[part]
    if isinstance(metrics, dict) and "mean" in metrics:
        return metrics["mean"]
    return metrics if isinstance(metrics, int | float | str) else None


def compare(doc: Doc) -> list[Row]:
    """The rows of ``doc``'s experiment: coded ones, or paper values matched by key path."""
    rules = COMPARE.get(doc["experiment"])
    if rules is not None:
        return rules[0](doc)
    return [
        Row(path, value, _lookup(doc["metrics"], path))
        for path, value in _leaves(doc.get("paper_values", {}))
        if isinstance(value, int | float | str) and path
    ]


def verdict(doc: Doc) -> Verdict:
    """The coded verdict on ``doc``, or "not judged" when no criteria are coded."""
    rules = COMPARE.get(doc["experiment"])
    if rules is None:
        return Verdict("not judged", "no verdict criteria are coded for this experiment")
    try:
        return rules[1](doc)
    except (KeyError, IndexError, TypeError, ZeroDivisionError) as exc:
        return Verdict("not judged", f"its results lack what the criteria test ({exc!r})")
