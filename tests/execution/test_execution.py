"""The CH imitator: monitoring, observation, planning with repair, and its clean stops."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import vicarious.execution.imitator as imitator_module
from vicarious.behaviours import scenario, scenario_seeds
from vicarious.demonstration import Trace, record
from vicarious.errors import ConfigError, DataError
from vicarious.execution import (
    ColourSensor,
    Imitator,
    Observed,
    ObserveOptions,
    StepMonitor,
    StepRules,
    observe,
)
from vicarious.execution.ch_task import COLOURS, distinct_plans
from vicarious.execution.modules import (
    ALL_PRIMITIVES,
    DRIVE_PRIMITIVES,
    PRIMITIVES,
    ReactiveModule,
)
from vicarious.execution.monitor import Timing
from vicarious.execution.observe import goal_conditions
from vicarious.experiments.full_planning import (
    FullPlanningConfig,
    plan_targets,
    route,
    run,
)
from vicarious.planning import Operator
from vicarious.world import World, ch_demo2_scene


@pytest.fixture(scope="module")
def traces() -> list[Trace]:
    out = []
    for name in ("ch-demo1", "ch-demo2"):
        sc = scenario(name)
        rng, seed = scenario_seeds(0)
        out.append(record(sc.scene(rng), sc.demonstrator(), seed=seed, max_steps=sc.max_steps))
    return out


def test_timeout_halves_with_each_new_effect_and_names_suspects() -> None:
    op = Operator("Op0", frozenset(), frozenset({"A", "B", "C"}))
    m = StepMonitor(op, started=0.0, t0=600.0, rho=0.5)
    assert m.update(frozenset(), 10.0) == "running"
    assert m.update(frozenset({"A"}), 20.0) == "running" and m.timeout == 300.0
    assert m.update(frozenset({"A", "B"}), 30.0) == "running" and m.timeout == 150.0
    assert m.update(frozenset({"A"}), 149.0) == "running"  # B seen once counts
    assert m.update(frozenset({"A"}), 151.0) == "failed"
    assert m.suspects == frozenset({"C"})
    assert StepMonitor(op, 0.0).update(frozenset({"A", "B", "C", "D"}), 1.0) == "succeeded"


def test_only_most_but_not_all_effects_seen_name_the_ones_to_remove() -> None:
    # CH §3.6: "most but not all the effects become true" is the clue that the rest are
    # wrong; every effect seen (though never all at once) names none to remove.
    op = Operator("Op0", frozenset(), frozenset({"A", "B", "C", "D"}))
    telling = imitator_module._telling

    def seeing(*seen: str) -> StepMonitor:
        m = StepMonitor(op, started=0.0)
        m.seen = set(seen)
        return m

    assert telling(seeing("A", "B", "C")) and not telling(seeing("A", "B"))
    assert not telling(seeing("A", "B", "C", "D"))


def test_an_effect_true_from_the_start_did_not_become_true() -> None:
    # CH §3.6: the timeout shrinks as an expected effect *becomes* true; one that held
    # when the attempt began (a carrying step's Holding-X) is seen but shrinks nothing.
    op = Operator("Op2", frozenset({"A"}), frozenset({"A", "B", "C"}))
    m = StepMonitor(op, started=0.0, t0=600.0, rho=0.5, held=frozenset({"A", "Z"}))
    assert m.update(frozenset({"A"}), 10.0) == "running" and m.timeout == 600.0
    assert m.update(frozenset({"A", "B"}), 20.0) == "running" and m.timeout == 300.0
    assert m.update(frozenset(), 299.0) == "running"
    assert m.update(frozenset(), 301.0) == "failed" and m.suspects == frozenset({"C"})


def test_observing_both_demonstrators_gives_nine_primed_operators(traces: list[Trace]) -> None:
    observed = observe(traces, COLOURS, seed=0)
    assert [op.name for op in observed.operators] == [f"Op{k}" for k in range(9)]
    assert observed.sources["Op4"] == (traces[1].scenario, "Go-Red")
    for module in observed.modules.values():
        assert module.primed[1] == 1
        assert np.any(module.learner.weights_ != 0.0)


def test_merging_repeats_primes_one_module_on_every_instance(traces: list[Trace]) -> None:
    # The same demonstration twice: each step is seen twice, one operator per step.
    merged = observe([traces[0], traces[0]], COLOURS, seed=0, options=ObserveOptions(merge_every=4))
    single = observe([traces[0]], COLOURS, seed=0)
    assert [op.name for op in merged.operators] == ["Op0", "Op1", "Op2", "Op3"]
    assert merged.operators == single.operators  # identical instances share everything
    for name, module in merged.modules.items():
        assert module.primed[1] == 2 * single.modules[name].primed[1]
    with pytest.raises(ConfigError, match="merge_every=3"):
        observe([traces[0], traces[0]], COLOURS, seed=0, options=ObserveOptions(merge_every=3))


def test_modules_read_the_objects_their_operators_conditions_name(traces: list[Trace]) -> None:
    # Spec §6 revised: a module reads the objects its operator's conditions name.
    named = observe(traces, COLOURS, seed=0)
    every = observe(traces, COLOURS, seed=0, options=ObserveOptions(inputs="every"))
    changed = observe(
        traces, COLOURS, seed=0, options=ObserveOptions(inputs="changed", gamma=0.95, alpha=0.05)
    )
    assert named.operators == every.operators == changed.operators
    sensor = ColourSensor(COLOURS)
    narrower = 0
    for op in named.operators:
        assert named.modules[op.name].sensor == sensor.focused(op.pre | op.add)
        assert every.modules[op.name].sensor == sensor
        module = changed.modules[op.name]
        assert module.sensor == sensor.focused(op.add - op.pre)
        assert module.learner.gamma == 0.95 and named.modules[op.name].learner.gamma == 0.8
        assert module.learner.alpha == 0.05 and named.modules[op.name].learner.alpha == 0.15
        assert module.learner.weights_.shape[1] == module.sensor.n_inputs + 1
        narrower += named.modules[op.name].sensor.n_inputs < sensor.n_inputs
    # Go-Green, Pickup-Green, Drop-Red, … name one or two of the three colours.
    assert narrower >= 3
    with pytest.raises(ConfigError, match="inputs must be one of"):
        ObserveOptions(inputs="some")
    plain = observe(traces, COLOURS, seed=0, options=ObserveOptions(epsilon=0.05, bias=False))
    for module in plain.modules.values():
        assert module.learner.epsilon == 0.05 and not module.learner.bias
        assert module.learner.weights_.shape[1] == module.sensor.n_inputs
    with pytest.raises(ConfigError, match=r"epsilon must be in \[0, 1\]"):
        ObserveOptions(epsilon=1.5)
    with pytest.raises(ConfigError, match="cross_replay reads each step's target"):
        ObserveOptions(inputs="every", cross_replay=1)
    with pytest.raises(ConfigError, match="cross_replay must be ≥ 0"):
        ObserveOptions(cross_replay=-1)


def test_a_steps_goal_is_what_came_true_last() -> None:
    # Instance "one", frames 0-59: A comes true at frame 12, B at 50, C at 45, and D
    # at 20, is lost at 30 and comes back at 58. Instance "two", frames 0-29: B at 5,
    # A at 25.
    start = {"one": {"A": 12, "B": 50, "C": 45}, "two": {"A": 25, "B": 5}}

    def conditions_at(trace: str, t: int) -> frozenset[str]:
        out = {n for n, t0 in start[trace].items() if t >= t0}
        if trace == "one" and (20 <= t < 30 or t >= 58):
            out.add("D")
        return frozenset(out)

    one = [("one", range(0, 60))]
    assert goal_conditions(frozenset("ABC"), one, conditions_at) == {"B", "C"}
    assert goal_conditions(frozenset("AB"), one, conditions_at) == {"B"}
    assert goal_conditions(frozenset("ABD"), one, conditions_at) == {"B", "D"}
    assert goal_conditions(frozenset(), one, conditions_at) == frozenset()
    # Over two instances of a step the goal is what came true last in either.
    both = [*one, ("two", range(0, 30))]
    assert goal_conditions(frozenset("AB"), both, conditions_at) == {"A", "B"}


def test_a_demonstration_without_step_signals_has_no_segments(traces: list[Trace]) -> None:
    silent = dataclasses.replace(traces[0], signal=np.zeros_like(traces[0].signal))
    with pytest.raises(DataError, match="never signalled"):
        observe([silent], COLOURS, seed=0)


def _observed(ops: list[Operator]) -> Observed:
    modules = {op.name: ReactiveModule.create(op.name, COLOURS, k) for k, op in enumerate(ops)}
    return Observed(tuple(ops), modules, {op.name: ("test", op.name) for op in ops})


def test_bad_goals_are_clear_errors() -> None:
    observed = _observed([Operator("Op0", frozenset(), frozenset({"Near-Green"}))])
    with pytest.raises(ConfigError, match="empty"):
        Imitator(observed, frozenset())
    with pytest.raises(ConfigError, match="Holding-Purple"):
        Imitator(observed, frozenset({"Holding-Purple"}))


def test_an_unreachable_goal_stops_cleanly_with_no_plan() -> None:
    ops = [
        Operator("Op0", frozenset(), frozenset({"Near-Green"})),
        Operator("Op1", frozenset({"Holding-Blue"}), frozenset({"Near-Blue"})),
    ]
    world = World(ch_demo2_scene(np.random.default_rng(0)), seed=0)
    out = Imitator(_observed(ops), frozenset({"Holding-Blue"})).run(world)
    assert not out.success and out.plans == ()
    assert out.log.of("no-plan") and world.t == 0


def test_a_module_that_never_succeeds_is_ended_by_its_timeout() -> None:
    ops = [Operator("Op0", frozenset(), frozenset({"Holding-Blue"}))]
    world = World(ch_demo2_scene(np.random.default_rng(1)), seed=1)
    out = Imitator(
        _observed(ops), frozenset({"Holding-Blue"}), timing=Timing(t0=20.0), max_time=60.0
    ).run(world)
    assert not out.success
    assert 60.0 <= out.time < 90.0
    assert len(out.log.of("step-failed")) >= 2 and out.log.of("gave-up")


def test_plan_targets_and_distinct_plans() -> None:
    plans = (("Op0", "Op1", "Op2", "Op3"), ("Op0", "Op1", "Op2", "Op3"), ("Op4", "Op8", "Op1"))
    assert distinct_plans(plans) == [plans[0], plans[2]]
    met = plan_targets(plans, ("Op0", ("Clear-Green",)))
    assert met["plan1_is_op0_op1_op2_op3"] and met["plan2_begins_op4_uses_op8"]
    assert met["first_repair_deletes_clear_green_from_op0"]
    assert not met["final_has_op5_op7_before_op8"] and not met["plan3_has_op5_op7_before_op8"]
    third = (*plans, ("Op4", "Op5", "Op7", "Op8", "Op1"), ("Op2", "Op3"))
    met = plan_targets(third, None)
    assert met["plan3_has_op5_op7_before_op8"] and not met["final_has_op5_op7_before_op8"]


def test_full_planning_quick_is_deterministic_and_repairs_op0() -> None:
    a = run(FullPlanningConfig(quick=True))
    b = run(FullPlanningConfig(quick=True))
    assert a.records == b.records
    assert a.metrics["figure7_rows_matching"] >= 6
    first = a.records[0]
    assert first["plans"][0] == ["Op0", "Op1", "Op2", "Op3"]
    imitators = a.metrics["imitators"]
    names = ("ch-completed", "faithful", "ch-plans", "improved")
    assert {r["condition"] for r in a.records} == set(imitators) == set(names)
    assert a.metrics["judged"] == "ch-completed"
    for name in names:
        assert imitators[name]["runs"] == 2 and sum(imitators[name]["routes"].values()) == 2
    roles = {name: imitators[name]["role"] for name in names}
    assert roles == {
        "ch-completed": "CH, completed",
        "faithful": "as written",
        "ch-plans": "ours",
        "improved": "beside",
    }
    alone = run(FullPlanningConfig(quick=True, beside=()))
    assert "improved" not in alone.metrics["imitators"]
    assert any(r["kind"] == "step-failed" and r["operator"] == "Op0" for r in first["repairs"])


def test_gripper_steps_keep_the_gripper_out_of_steps_shown_without_it(
    traces: list[Trace],
) -> None:
    every = observe(traces, COLOURS, seed=0)
    shown = observe(traces, COLOURS, seed=0, options=ObserveOptions(effectors="gripper-steps"))
    assert all(m.primitives == ALL_PRIMITIVES for m in every.modules.values())
    module = shown.modules["Op0"]
    assert module.learner.n_actions == 3
    world = World(ch_demo2_scene(np.random.default_rng(0)), seed=0)
    chosen = [module.begin(world, 0)]
    for _ in range(200):
        nxt = module.learn(world, 0, 0.0, False)
        assert nxt is not None
        chosen.append(nxt)
    assert set(chosen) <= set(DRIVE_PRIMITIVES)
    with pytest.raises(ConfigError, match="effectors"):
        observe(traces, COLOURS, seed=0, options=ObserveOptions(effectors="some"))


def test_gripper_steps_work_the_gripper_both_ways_where_it_was_worked(
    traces: list[Trace],
) -> None:
    shown = observe(traces, COLOURS, seed=0, options=ObserveOptions(effectors="gripper-steps"))
    by_step = {shown.sources[name][1]: m.primitives for name, m in shown.modules.items()}
    both = (*DRIVE_PRIMITIVES, PRIMITIVES.index("grasp"), PRIMITIVES.index("release"))
    assert by_step["Go-Red"] == DRIVE_PRIMITIVES
    assert by_step["Pickup-Green"] == both and by_step["Drop-Green"] == both


def test_negative_preconditions_plan_pull_away_and_complete_the_imitators_states(
    traces: list[Trace],
) -> None:
    shown = observe(traces, COLOURS, seed=0, options=ObserveOptions(negative_preconditions=True))
    by_step = {shown.sources[op.name][1]: op for op in shown.operators}
    assert "Not-Near-Green" in by_step["Drop-Red"].pre
    assert "Not-Near-Green" in by_step["Pull-Away"].add
    assert "Near-Green" in shown.negated
    imitator = Imitator(shown, frozenset({"Near-GreenBlue-Collection"}))
    world = World(ch_demo2_scene(np.random.default_rng(0)), seed=0)
    state = imitator.perceive(world, 0)
    assert "Not-Holding-Red" in state and "Holding-Red" not in state
    assert observe(traces, COLOURS, seed=0).negated == frozenset()
    with pytest.raises(ConfigError, match="merge_every"):
        observe(
            traces,
            COLOURS,
            seed=0,
            options=ObserveOptions(negative_preconditions=True, merge_every=4),
        )


def test_gripper_replay_replays_only_the_steps_that_worked_the_gripper(
    traces: list[Trace],
) -> None:
    primed = observe(traces, COLOURS, seed=0)
    replayed = observe(traces, COLOURS, seed=0, options=ObserveOptions(gripper_replay=2))
    for name, module in replayed.modules.items():
        step = replayed.sources[name][1]
        same = np.array_equal(module.learner.weights_, primed.modules[name].learner.weights_)
        assert same == (step.startswith("Go-") or step == "Pull-Away"), step
    with pytest.raises(ConfigError, match="gripper_replay"):
        observe(traces, COLOURS, seed=0, options=ObserveOptions(gripper_replay=-1))


def test_action_priming_credits_the_primitive_the_demonstrator_was_seen_taking(
    traces: list[Trace],
) -> None:
    every = observe(traces, COLOURS, seed=0, options=ObserveOptions(priming="point"))
    seen = observe(traces, COLOURS, seed=0)  # spec §6: the seen action, by default
    grasp = PRIMITIVES.index("grasp")
    by_step = {seen.sources[name][1]: name for name in seen.modules}
    for step, primitive in (("Pickup-Green", grasp), ("Go-Green", PRIMITIVES.index("forward"))):
        name = by_step[step]
        w = seen.modules[name].learner.weights_
        moved = np.flatnonzero(np.any(w != 0.0, axis=1))
        assert moved.tolist() == [primitive], step  # only the seen primitive's weights
        assert not w[:, 0].any()  # and not the constant feature's
        w_every = every.modules[name].learner.weights_
        assert np.all(w_every == w_every[0])  # spec §6's first form: every primitive alike
    with pytest.raises(ConfigError, match="priming"):
        observe(traces, COLOURS, seed=0, options=ObserveOptions(priming="telepathy"))


def test_a_module_refuses_primitives_it_cannot_drive() -> None:
    for bad in ((), (0, 0), (0, 9)):
        with pytest.raises(ConfigError, match="primitives"):
            ReactiveModule.create("Op0", COLOURS, 0, primitives=bad)
    module = ReactiveModule.create("Op0", COLOURS, 0, primitives=(0, 4))
    assert module.action_of(4) == 1 and module.action_of(3) is None


def test_route_tells_green_carried_from_blue_brought() -> None:
    assert route(True, held_green=True) == "green carried"
    assert route(True, held_green=False) == "blue brought to green"
    assert route(False, held_green=True) == "not reached"
    for change, message in (
        ("observe.effectors=wheels", "effectors must be one of"),
        ("rules.guard=sometimes", "guard must be one of"),
        ("observe.gamma=1.5", r"gamma must be in \(0, 1\], got 1.5"),
        ("observe.alpha=0", r"alpha must be a positive number, got 0\.0"),
        ("observe.inputs=some", "inputs must be one of"),
        ("timing.rho=0", r"rho must be in \(0, 1\]"),
        ("rules.success=goal", "a planned step waits for all its effects"),
    ):
        with pytest.raises(ConfigError, match=message):
            run(FullPlanningConfig(quick=True, runs=1, changes=(change,)))
    with pytest.raises(ConfigError, match="made for wall-building"):
        run(FullPlanningConfig(quick=True, beside=("improved-wall",)))
    with pytest.raises(ConfigError, match="unknown recipe 'best'"):
        run(FullPlanningConfig(quick=True, beside=("best",)))


def test_the_imitator_hands_its_rules_to_every_step(monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[dict[str, object]] = []
    real = imitator_module.execute_step

    def spy(*args: object, **kwargs: object) -> StepMonitor:
        seen.append(kwargs)
        return real(*args, **kwargs)

    monkeypatch.setattr(imitator_module, "execute_step", spy)
    ops = [Operator("Op0", frozenset(), frozenset({"Holding-Blue"}))]
    world = World(ch_demo2_scene(np.random.default_rng(1)), seed=1)
    rules = StepRules(guard="gripper", safe_exploration=True)
    Imitator(
        _observed(ops),
        frozenset({"Holding-Blue"}),
        timing=Timing(t0=5.0),
        max_time=5.0,
        rules=rules,
    ).run(world)
    assert seen and all(k["rules"] == rules for k in seen)


def test_a_retry_in_the_same_state_reuses_the_plan(monkeypatch: pytest.MonkeyPatch) -> None:
    searches: list[object] = []
    real = imitator_module.dfid

    def spy(*args: object, **kwargs: object) -> object:
        searches.append(args)
        return real(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(imitator_module, "dfid", spy)
    ops = [Operator("Op0", frozenset(), frozenset({"Holding-Blue"}))]
    world = World(ch_demo2_scene(np.random.default_rng(1)), seed=1)
    imitator = Imitator(
        _observed(ops),
        frozenset({"Holding-Blue"}),
        timing=Timing(t0=10.0),
        max_time=40.0,
        perceive=lambda w, robot: frozenset(),
    )
    out = imitator.run(world)
    # Every retry plans again from the same (empty) state with the same operators.
    assert len(out.log.of("step-failed")) >= 3 and len(out.plans) >= 3
    assert len(searches) == 1


@pytest.mark.slow
def test_ch_plans_makes_spec_7s_plans_in_most_runs_of_seed_0() -> None:
    # Ours on planning, on the experiment's default seed (docs/decisions/ours.md).
    config = FullPlanningConfig(beside=())
    m = run(config).metrics["imitators"]["ch-plans"]
    assert m["succeeded"] == m["runs"] == 10
    assert all(met >= 8 for met in m["plan_targets_met"].values())
