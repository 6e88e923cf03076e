"""terraclean.experiments and `python -m terraclean compare`: the table,
its determinism across executors, the sweeps, and the paper's guarantee on
the gap >= 2 R_MR part of the comparison."""

from __future__ import annotations

import math

import numpy as np
import pytest

pd = pytest.importorskip("pandas")

import terraclean  # noqa: E402
from terraclean import experiments  # noqa: E402
from terraclean.commands import compare  # noqa: E402
from terraclean.experiments import runner  # noqa: E402
from terraclean.policies import PrimitivePolicy  # noqa: E402

R_MR = experiments.MANEUVER_RADIUS
SMALL = {"objects": 4, "territory": "circle:0.8", "min_gap": 0.22, "boundary_gap": 0.22, "robot_gap": 0.02}


def _primitive(env, argument):
    return PrimitivePolicy(env)


# The policies under test are registered by terraclean.policies; a checkout
# without them still tests the harness (serially: these factories live here).
if "primitive" not in terraclean.policies.names():  # pragma: no cover
    terraclean.policies.register("primitive", "macro", _primitive, "the paper's model")
if "primitive-velocity" not in terraclean.policies.names():  # pragma: no cover
    terraclean.policies.register("primitive-velocity", "velocity", _primitive, "the paper's model, wheel speeds")


def _without_timing(table: pd.DataFrame) -> pd.DataFrame:
    return table.drop(columns=list(experiments.TIMING_COLUMNS)).sort_values(["policy", "scenario", "seed"]).reset_index(
        drop=True
    )


class Idle:
    """A velocity policy that stands still: every episode times out."""

    def reset(self, seed=None):
        pass

    def act(self, observation, info):
        return np.zeros(2, dtype=np.float32)


# -- the table ----------------------------------------------------------------


@pytest.fixture(scope="module")
def serial_table() -> pd.DataFrame:
    return experiments.evaluate(
        ["primitive", "primitive-velocity"], scenarios=["kegelring", SMALL], episodes=3, seed=7, executor="serial",
        progress=False,
    )


def test_columns_and_dtypes(serial_table):
    table = serial_table
    assert list(table.columns) == list(experiments.COLUMNS)
    assert {c: str(t) for c, t in table.dtypes.items()} == {
        c: str(pd.Series([], dtype=t).dtype) for c, t in experiments.COLUMNS.items()
    }
    assert len(table) == 2 * 2 * 3
    assert list(dict.fromkeys(table["policy"])) == ["primitive", "primitive-velocity"]
    assert set(table["action_mode"]) == {"macro", "velocity"}
    assert (table.groupby("policy")["action_mode"].nunique() == 1).all()
    assert set(table["outcome"]) <= {"cleared", "timeout"}
    assert table["removed_fraction"].between(0, 1).all()
    assert (table["removed"] == (table["removed_fraction"] * table["object_count"]).round().astype(int)).all()
    assert (table["steps"] >= 1).all() and (table["sim_time"] > 0).all() and (table["path_length"] > 0).all()
    assert (table["decision_cpu_time"] >= 0).all() and (table["wall_time"] > 0).all()
    macro = table[table["action_mode"] == "macro"]
    assert macro["pushes_attempted"].notna().all() and (macro["pushes_succeeded"] <= macro["pushes_attempted"]).all()
    # The cleared macro episodes of the paper's model push each object once.
    assert (macro.loc[macro["outcome"] == "cleared", "pushes_succeeded"] == macro["object_count"]).all()


def test_scenario_columns(serial_table):
    fixed = serial_table[serial_table["scenario"] == "kegelring"]
    assert fixed["objects"].isna().all() and fixed["gap_fraction"].isna().all() and fixed["territory"].isna().all()
    assert fixed["layout"].isna().all()
    assert (fixed["object_count"] == 8).all() and (fixed["time_limit"] == 120).all()
    generated = serial_table[serial_table["scenario"] != "kegelring"]
    assert (generated["objects"] == 4).all() and (generated["object_count"] == 4).all()
    assert (generated["layout"] == "uniform").all()
    assert (generated["territory"] == "circle:0.8").all()
    assert (generated["gap_fraction"] == 1.0).all() and (generated["maneuver_radius"] == R_MR).all()
    assert (generated["radius_min"] == 0.035).all() and (generated["radius_max"] == 0.035).all()
    assert (generated["smallest_gap"] >= 0.22 - 1e-9).all()


def test_every_policy_meets_the_same_episodes(serial_table):
    seeds = serial_table.pivot(index=["scenario", "episode"], columns="policy", values="seed")
    assert (seeds["primitive"] == seeds["primitive-velocity"]).all()
    assert seeds["primitive"].nunique() == len(seeds)
    # The same seed resets the same scenario: the generated one is reproducible from the row.
    row = serial_table[serial_table["scenario"] != "kegelring"].iloc[0]
    import gymnasium

    env = gymnasium.make("terraclean/TerritoryCleaningMacro-v0", generator=SMALL, disable_env_checker=True)
    env.reset(seed=int(row["seed"]))
    assert env.unwrapped.scenario.smallest_gap == row["smallest_gap"]


def test_velocity_policy_without_counters_and_timeouts():
    table = experiments.evaluate(
        {"idle": ("velocity", lambda env: Idle())}, scenarios="kegelring", episodes=1, executor="serial", progress=False
    )
    row = table.iloc[0]
    assert row["outcome"] == "timeout" and row["removed"] == 0 and row["sim_time"] >= 120 - 1e-6
    assert pd.isna(row["pushes_attempted"]) and pd.isna(row["pushes_succeeded"])
    assert row["steps"] == 1200


def test_bad_arguments():
    with pytest.raises(experiments.PolicyError, match="unknown policy 'no-such-policy'"):
        experiments.evaluate(["no-such-policy"], progress=False)
    with pytest.raises(ValueError, match="unknown scenario 'no-such-sweep'.*gap"):
        experiments.evaluate(["primitive"], scenarios="no-such-sweep", progress=False)
    with pytest.raises(ValueError, match="unknown generator argument.*'min_gapp'"):
        experiments.evaluate(["primitive"], scenarios=[{"objects": 3, "min_gapp": 0.1}], progress=False)
    with pytest.raises(ValueError, match="territory"):
        experiments.evaluate(["primitive"], scenarios=[{"territory": "triangle:1"}], progress=False)
    with pytest.raises(ValueError, match="executor"):
        experiments.evaluate(["primitive"], executor="dask", progress=False)
    with pytest.raises(ValueError, match="episodes"):
        experiments.evaluate(["primitive"], episodes=0, progress=False)
    with pytest.raises(ValueError, match="cannot be sent to a worker"):
        experiments.evaluate({"idle": ("velocity", lambda env: Idle())}, workers=2, progress=False)


def test_scenario_objects_are_studied_by_name_on_workers_too():
    # A Scenario object goes to worker processes as its JSON text: the same table as serially.
    ring = terraclean.Scenario.load("fig10")
    by_workers = experiments.evaluate(["extended-macro"], scenarios=ring, episodes=2, seed=3, workers=2,
                                      progress=False)
    serially = experiments.evaluate(["extended-macro"], scenarios=[ring], episodes=2, seed=3, executor="serial",
                                    progress=False)
    assert by_workers["scenario"].tolist() == [ring.name] * 2
    assert (by_workers["outcome"] == "cleared").all(), "the extended policy clears the paper's Example 2"
    pd.testing.assert_frame_equal(_without_timing(by_workers), _without_timing(serially))
    with pytest.raises(ValueError, match="given twice"):
        experiments.evaluate(["primitive"], scenarios=[ring, terraclean.Scenario.load("fig10")], progress=False)
    with pytest.raises(TypeError, match="terraclean.Scenario"):
        experiments.evaluate(["primitive"], scenarios=[3.5], progress=False)


def test_episode_seeds_are_pinned():
    # Changing the derivation would silently change every published table.
    assert experiments.episode_seed(0, '{"scenario": "kegelring"}', 0) == 355233300
    assert experiments.episode_seed(0, "k", 1) != experiments.episode_seed(0, "k", 2)
    assert experiments.episode_seed(0, "k", 1) != experiments.episode_seed(1, "k", 1)


# -- determinism across executors ---------------------------------------------


def test_same_table_serially_and_on_two_worker_processes(serial_table):
    again = experiments.evaluate(
        ["primitive", "primitive-velocity"], scenarios=["kegelring", SMALL], episodes=3, seed=7, executor="serial",
        progress=False,
    )
    pd.testing.assert_frame_equal(_without_timing(again), _without_timing(serial_table))
    pooled = experiments.evaluate(
        ["primitive", "primitive-velocity"], scenarios=["kegelring", SMALL], episodes=3, seed=7, executor="process",
        workers=2, chunk_size=2, progress=False,
    )
    pd.testing.assert_frame_equal(_without_timing(pooled), _without_timing(serial_table))
    other = experiments.evaluate(["primitive"], scenarios=["kegelring"], episodes=3, seed=8, executor="serial",
                                 progress=False)
    assert set(other["seed"]).isdisjoint(serial_table["seed"])


def test_same_table_on_ray(serial_table):
    ray = pytest.importorskip("ray", reason='Ray is not installed (pip install "terraclean[ray]")')
    started = not ray.is_initialized()
    if started:
        ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        on_ray = experiments.evaluate(
            ["primitive", "primitive-velocity"], scenarios=["kegelring", SMALL], episodes=3, seed=7, executor="ray",
            chunk_size=2, progress=False,
        )
    finally:
        if started:
            ray.shutdown()
    pd.testing.assert_frame_equal(_without_timing(on_ray), _without_timing(serial_table))


def test_ray_missing_names_the_extra(monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` now raises ImportError
    with pytest.raises(ImportError, match=r'pip install "terraclean\[ray\]"'):
        experiments.evaluate(["primitive"], episodes=1, executor="ray", progress=False)


# -- the sweeps ----------------------------------------------------------------


def test_sweeps_are_listed_with_descriptions():
    listed = experiments.sweeps()
    assert {"gap", "count", "kegelring"} <= set(listed)
    assert all(isinstance(text, str) and len(text) > 20 for text in listed.values())
    for name in listed:
        assert experiments.resolve(name), name
    assert experiments.sweep("kegelring") == [{"scenario": "kegelring"}]


def test_the_gap_sweep_spans_counts_and_fractions_of_2_rmr():
    gap = experiments.sweep("gap")
    fractions = sorted({round(s["min_gap"] / (2 * R_MR), 6) for s in gap})
    assert fractions == list(experiments.GAP_FRACTIONS) and fractions[0] == 0.25 and fractions[-1] == 2.0
    counts = sorted({s["objects"] for s in gap})
    assert len(counts) >= 3 and len(gap) == len(counts) * len(fractions)
    assert all(s["boundary_gap"] >= 2 * R_MR for s in gap)  # the planner's property test's settings


@pytest.mark.parametrize("name", ["gap", "count"])
def test_sweep_scenarios_generate_valid_and_as_asked(name):
    """The scenarios the episodes meet (reset through the env, as evaluate does)."""
    import gymnasium

    jitter = 0.02  # the env's default start_position_jitter
    for spec in experiments.resolve(name):
        arguments = dict(spec.generator)
        env = gymnasium.make(runner.ENV_IDS["macro"], disable_env_checker=True, **spec.env_kwargs())
        for episode in range(3):
            for attempt in range(runner.GENERATOR_RETRIES):
                seed = experiments.episode_seed(0, spec.key, episode, attempt)
                try:
                    env.reset(seed=seed)
                    break
                except terraclean.GeneratorError:
                    continue
            else:
                pytest.fail(f"{spec.label}: no seed packs episode {episode}")
            scenario = env.unwrapped.scenario
            where = (spec.label, seed)
            assert len(scenario.objects) == arguments["objects"], where
            assert scenario.smallest_gap >= arguments.get("min_gap", 0.0) - 1e-9, where
            radius = float(arguments["territory"].split(":")[1])
            robot = scenario.robot.pose[:2]
            for o in scenario.objects:
                assert radius - math.hypot(*o.position) - o.radius >= arguments.get("boundary_gap", 0.0) - 1e-9, where
                # F_MR at the (jittered) start stays clear of every object.
                clearance = math.dist(robot, o.position) - o.radius - scenario.robot.maneuver_radius
                assert clearance >= arguments.get("robot_gap", 0.0) - jitter - 1e-9, where
            if spec.columns()["gap_fraction"] >= 1:  # the paper's sufficient condition
                assert scenario.smallest_gap >= 2 * scenario.robot.maneuver_radius - 1e-9, where
        env.close()


def test_the_hard_sweeps_columns_give_its_layouts():
    specs = experiments.resolve("hard")
    assert {spec.columns()["layout"] for spec in specs} == {"ring", "cluster"}
    for spec in specs:
        columns = spec.columns()
        scenario = terraclean.generate(seed=0, **dict(spec.generator))
        assert columns["objects"] == len(scenario.objects), spec.label
        # The layout's gap: the ring's or the cluster's, all below the paper's 2 R_MR.
        assert 0.2 <= columns["gap_fraction"] < 1, spec.label
        gap = columns["gap_fraction"] * 2 * R_MR
        if columns["layout"] == "cluster":
            assert scenario.smallest_gap == pytest.approx(gap, abs=2e-4), spec.label
        elif "inside" not in dict(spec.generator):
            assert scenario.smallest_gap == pytest.approx(gap, abs=2 * 0.002 + 2e-4), spec.label


def test_the_primitive_model_clears_every_gap_at_least_2_rmr():
    """The issue: the primitive model scores 100 % on the gap >= 2 R_MR set."""
    guaranteed = [s for s in experiments.sweep("gap") if s["min_gap"] >= 2 * R_MR - 1e-12]
    assert len(guaranteed) >= 3
    table = experiments.evaluate(["primitive"], scenarios=guaranteed, episodes=25, seed=2024, workers=2,
                                 progress=False)
    failed = table[table["outcome"] != "cleared"]
    assert failed.empty, "the paper's model failed where it must clear:\n" + failed[
        ["scenario", "seed", "removed", "object_count", "sim_time", "pushes_attempted", "pushes_succeeded"]
    ].to_string()


# -- python -m terraclean compare ---------------------------------------------


def test_compare_end_to_end(tmp_path, capsys):
    pytest.importorskip("pyarrow")
    pytest.importorskip("matplotlib")
    out, picture = tmp_path / "results.parquet", tmp_path / "results.png"
    status = compare.main([
        "--policies", "primitive,primitive-velocity", "--sweep", "gap", "--episodes", "1", "--out", str(out),
        "--plot", str(picture), "--workers", "2", "--seed", "3", "--no-progress",
    ])
    printed = capsys.readouterr().out
    assert status == 0, printed
    table = pd.read_parquet(out)
    assert list(table.columns) == ["sweep", *experiments.COLUMNS]
    assert len(table) == 2 * len(experiments.sweep("gap")) and set(table["sweep"]) == {"gap"}
    assert "primitive-velocity" in printed and "success rate per minimum gap" in printed and "0.250" in printed
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results.parquet", "results.png"]  # no temp files left
    data = picture.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
    import matplotlib.image

    pixels = matplotlib.image.imread(str(picture))
    assert pixels.shape[0] > 300 and pixels.shape[1] > 600 and float(pixels[..., :3].std()) > 0.05


def test_compare_writes_csv(tmp_path, capsys):
    out = tmp_path / "results.csv"
    assert compare.main(["--policies", "primitive", "--sweep", "kegelring", "--episodes", "2", "--out", str(out),
                         "--workers", "1", "--no-progress"]) == 0
    table = pd.read_csv(out)
    assert list(table.columns) == ["sweep", *experiments.COLUMNS] and len(table) == 2
    assert "per policy" in capsys.readouterr().out


def test_compare_summarises_each_sweep(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    out, picture = tmp_path / "results.csv", tmp_path / "results.png"
    assert compare.main(["--policies", "primitive,extended-macro", "--sweep", "kegelring,fig10", "--episodes", "2",
                         "--out", str(out), "--plot", str(picture), "--workers", "1", "--no-progress"]) == 0
    printed = capsys.readouterr().out
    assert "== sweep kegelring ==" in printed and "== sweep fig10 ==" in printed
    for column in ("success_low", "mean_time_to_clear", "pushes", "decision_ms_median"):
        assert column in printed
    table = pd.read_csv(out)
    assert table.groupby("sweep").size().to_dict() == {"fig10": 4, "kegelring": 4}
    from terraclean.experiments import report

    summary = report.summary_by(table, ["sweep", "policy"]).set_index(["sweep", "policy"])
    assert summary.loc[("fig10", "primitive"), "success_rate"] == 0.0, "the paper's Example 2"
    assert summary.loc[("fig10", "extended-macro"), "success_rate"] == 1.0
    assert summary.loc[("kegelring", "primitive"), "pushes"] == 8.0
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_paired_times_compare_on_the_episodes_every_policy_cleared():
    from terraclean.experiments import report

    rows = [("a", "s1", 1, "cleared", 10.0), ("b", "s1", 1, "cleared", 20.0),
            ("a", "s1", 2, "cleared", 30.0), ("b", "s1", 2, "time_limit", 120.0),
            ("a", "s2", 1, "cleared", 14.0), ("b", "s2", 1, "cleared", 12.0)]
    table = pd.DataFrame(rows, columns=["policy", "scenario", "seed", "outcome", "sim_time"])
    assert sorted(report.paired_episodes(table)["sim_time"]) == [10.0, 12.0, 14.0, 20.0]
    paired = report.paired_times(table, "a").set_index("policy")
    assert paired["paired_episodes"].tolist() == [2, 2]
    assert paired.loc["a", "paired_mean_time"] == 12.0 and paired.loc["b", "paired_mean_time"] == 16.0
    assert paired.loc["b", "ratio_to_a"] == pytest.approx(16.0 / 12.0)
    assert report.paired_times(table[table["seed"] == 2]).empty, "no episode cleared by both"


def test_compare_defaults_are_the_studys():
    arguments = compare.parser().parse_args([])
    assert arguments.policies == "primitive,extended,ordered,naive,random,ppo"
    assert arguments.sweep == "gap,hard,kegelring"


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--policies", "primitive,no-such-policy"], "unknown policy 'no-such-policy'"),
        (["--policies", " "], "--policies is empty"),
        (["--policies", "primitive", "--sweep", "gap,gap"], "names a sweep twice"),
        (["--policies", "primitive", "--sweep", "gap,,hard"], "has an empty name"),
        (["--policies", "primitive", "--sweep", "no-such-sweep"], "unknown scenario 'no-such-sweep'"),
        (["--policies", "primitive", "--episodes", "0"], "--episodes must be >= 1"),
        (["--policies", "primitive", "--episodes", "many"], "invalid int value"),
        (["--policies", "primitive", "--workers", "0"], "--workers must be >= 1"),
        (["--policies", "primitive", "--out", "results.txt"], "must end in .parquet or .csv"),
        (["--policies", "primitive", "--out", "no/such/dir/r.parquet"], "does not exist"),
        (["--policies", "primitive", "--plot", "figure.gif"], "must end in .png"),
        (["--policies", "primitive", "--executor", "dask"], "invalid choice"),
    ],
)
def test_compare_bad_arguments_exit_2(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert compare.main(argv) == 2
    assert message in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_compare_lists_sweeps_and_policies(capsys):
    assert compare.main(["--list"]) == 0
    printed = capsys.readouterr().out
    assert "gap" in printed and "kegelring" in printed and "primitive" in printed


def test_wilson_interval():
    from terraclean.experiments.report import wilson_interval

    low, high = wilson_interval(10, 10)
    assert high == 1.0 and 0.69 < low < 0.73  # 0.722 for 10 of 10
    low, high = wilson_interval(5, 10)
    assert low == pytest.approx(0.2366, abs=1e-3) and high == pytest.approx(0.7634, abs=1e-3)
    assert all(math.isnan(v) for v in wilson_interval(0, 0))


def test_require_unique_names_every_repeated_label_once():
    from terraclean.experiments.labels import require_unique

    require_unique(["a", "b", "c"], "policy")  # distinct: no error
    with pytest.raises(ValueError, match=r"^policy given twice: a, c$"):
        require_unique(["c", "a", "b", "a", "c", "c"], "policy")
