"""`scripts/agent_report.py` (`irb140_agents.reports.agent_report`): three tiny training runs of the
v1 gains config evaluated on 3 robots x 1 lap of two presets against small hand-written
baseline files whose best baseline and mean score are known; the statistics on
synthetic numbers; the refusals."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

pytest.importorskip("stable_baselines3")

from irb140_agents.reports import agent_report  # noqa: E402
from irb140_agents.reports.agent_report import (  # noqa: E402
    compare_preset,
    main,
    median_run,
    ratio_interval,
    report_scores,
)
from irb140_agents.resources import CONFIGS, shipped_file  # noqa: E402
from irb140_agents.training.config import TrainConfig, load_config  # noqa: E402
from tests.shared import built_once  # noqa: E402

SEEDS = (0, 1, 2)
EVAL_SEED = 100_000
ROBOTS = 3
PENALTY_MM = 100.0  # the v1 env's path_error_limit_mm
# Hand-written baselines on the robots 100000..100002. paper: best-fixed-gains has the
# lowest raw RMS but loses a robot (score 100 mm), orbital is lowest of all but not a
# tuned baseline: the best is pid at a mean score of 6 mm. wide: every tuned baseline
# loses robots; computed-torque scores (100 + 100 + 70) / 3 = 90 mm and is the best.
BASELINES = {
    "paper": {
        "orbital": ([0.1, 0.1, 0.1], [False] * 3),
        "best-fixed-gains": ([1.0, 1.0, 1.0], [False, False, True]),
        "pid": ([5.0, 6.0, 7.0], [False] * 3),
        "adaptive": ([8.0, 8.0, 8.0], [False] * 3),
    },
    "wide": {
        "pid": ([1.0, 2.0, 3.0], [True] * 3),
        "computed-torque": ([50.0, 60.0, 70.0], [True, True, False]),
    },
}
BEST = {"paper": ("pid", 6.0, 0.0), "wide": ("computed-torque", 90.0, 2 / 3)}


def tiny_config() -> dict:
    """The shipped v1 gains config shrunk to seconds (4 robots, 512 steps, 1-lap
    episodes, a 16x16 network); the periodic evaluation keeps its robots."""
    data = load_config(shipped_file(CONFIGS, "ppo_gains_v1.yaml")).to_dict()
    data["env_kwargs"]["laps"] = 1
    data.update(
        n_envs=4,
        timesteps=512,
        eval={"episodes": 1, "seed": 10_000, "freq": 10**6, "laps": 1},
        checkpoint_freq=10**6,
        policy_kwargs={**data["policy_kwargs"], "net_arch": [16, 16]},
    )
    data["hyperparameters"] = {**data["hyperparameters"], "n_steps": 64, "n_epochs": 2}
    data["hyperparameters"]["batch_size"] = 128
    return data


def write_baselines(folder: Path, seed: int = EVAL_SEED, laps: int = 1) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for preset, policies in BASELINES.items():
        entries = [
            {
                "policy": name,
                "tuned_on": None if name == "orbital" else preset,
                "episodes": ROBOTS,
                "path_error_rms_mm_per_episode": rms,
                "terminated_per_episode": ended,
                "path_error_rms_mm_mean": float(np.mean(rms)),
                "termination_rate": float(np.mean(ended)),
                "path_speed_ratio_mean": 1.0,
            }
            for name, (rms, ended) in policies.items()
        ]
        report = {
            "env_id": "IRB140/CircleTracking-v1",
            "episodes": ROBOTS,
            "randomization": preset,
            "seed": seed,
            "seeds": [seed, seed + ROBOTS - 1],
            "laps": laps,
            "policies": entries,
            "paired": {"pid vs best-fixed-gains": {"penalty_mm": PENALTY_MM}},
        }
        (folder / f"evaluation_v1_{preset}.json").write_text(json.dumps(report))
    return folder


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> list[Path]:
    """One tiny training a seed, once per test run (`tests.shared.built_once`)."""
    from irb140_agents.training.train import train

    def build(root: Path) -> None:
        config = TrainConfig.from_dict(tiny_config())
        for seed in SEEDS:
            train(config, root / f"seed{seed}", seed=seed, progress_bar=False)

    root = built_once(tmp_path_factory, "agent-report-runs", build)
    return [root / f"seed{seed}" for seed in SEEDS]


def cli(runs, baselines: Path, *extra: str) -> list[str]:
    return [
        "--name",
        "tiny-v1",
        "--runs",
        *map(str, runs),
        "--presets",
        "paper",
        "wide",
        "--episodes",
        str(ROBOTS),
        "--seed",
        str(EVAL_SEED),
        "--laps",
        "1",
        "--baselines",
        str(baselines),
        "--quiet",
        *extra,
    ]


@pytest.fixture(scope="module")
def bundled(runs, tmp_path_factory):
    """One full report run with --bundle-median: (report, out folder, stdout)."""
    import contextlib
    import io

    root = tmp_path_factory.mktemp("report")
    baselines = write_baselines(root / "baselines")
    out = root / "out"
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        code = main(cli(runs, baselines, "--out", str(out), "--bundle-median"))
    assert code == 0
    report = json.loads((out / "evaluation_tiny-v1.json").read_text())
    return report, out, stdout.getvalue()


# ----------------------------------------------------------- the report end to end
def test_best_baseline_is_the_lowest_penalized_tuned_one(bundled):
    report, _, _ = bundled
    for preset, (name, score, termination) in BEST.items():
        best = report["presets"][preset]["best_baseline"]
        assert best["policy"] == name
        assert best["score_mean_mm"] == pytest.approx(score, abs=1e-12)
        assert best["termination_rate"] == pytest.approx(termination)
        assert "orbital" not in best["candidates_score_mean_mm"]  # not a tuned baseline
    assert report["presets"]["paper"]["best_baseline"]["candidates_score_mean_mm"] == {
        "best-fixed-gains": pytest.approx(34.0),
        "pid": pytest.approx(6.0),
        "adaptive": pytest.approx(8.0),
    }
    assert "100 mm" in report["score_rule"] and "lowest mean score" in report["best_baseline_rule"]


def test_ratio_is_the_agents_mean_score_over_the_baselines(bundled):
    report, _, _ = bundled
    for preset, (_, baseline_score, _) in BEST.items():
        entry = report["presets"][preset]
        per_seed = []
        for seed in SEEDS:
            summary = report["evaluations"][str(seed)][preset]
            assert summary["episodes"] == ROBOTS and summary["batched"]
            scores = report_scores(summary, PENALTY_MM)
            per_seed.append(scores)
        per_seed = np.array(per_seed)
        agent = entry["agent"]
        assert agent["ratio"] == pytest.approx(per_seed.mean() / baseline_score, rel=1e-12)
        low, high = agent["ratio_ci95"]
        assert low <= agent["ratio"] <= high
        # IQM over seeds x robots: scipy's 25 % trimmed mean of the 9 scores
        assert agent["score_iqm_mm"] == pytest.approx(stats.trim_mean(per_seed.ravel(), 0.25))
        assert (
            agent["score_iqm_ci95_mm"][0] <= agent["score_iqm_mm"] <= agent["score_iqm_ci95_mm"][1]
        )
        b = np.array(entry["best_baseline"]["scores_mm"])
        assert agent["win_rate"] == pytest.approx(np.mean(per_seed.mean(axis=0) < b))
        for row, scores in zip(entry["per_seed"], per_seed, strict=True):
            assert row["ratio"] == pytest.approx(scores.mean() / baseline_score, rel=1e-12)
        bar = entry["bar"]
        assert bar["holds"] == (
            agent["ratio"] <= 0.75
            and agent["termination_rate"] <= entry["best_baseline"]["termination_rate"]
            and agent["path_speed_ratio_mean"] >= 0.99
        )


def test_the_final_agent_is_evaluated_on_the_given_robots(runs, bundled):
    from irb140_agents.evaluation.loop import evaluate_policy
    from irb140_agents.policies import resolve_policy

    report, _, _ = bundled
    policy = resolve_policy(str(runs[1]))
    summary, _ = evaluate_policy(
        policy, range(EVAL_SEED, EVAL_SEED + ROBOTS), randomization="wide", laps=1
    )
    ours = report["evaluations"][str(SEEDS[1])]["wide"]
    assert ours["path_error_rms_mm_per_episode"] == summary["path_error_rms_mm_per_episode"]


def test_median_seed_is_bundled_with_report_and_card(runs, bundled):
    from irb140_agents.policies import resolve_policy

    report, out, stdout = bundled
    overall = {
        seed: np.mean([report["presets"][p]["per_seed"][i]["score_mean_mm"] for p in BEST])
        for i, seed in enumerate(SEEDS)
    }
    median_seed = sorted(overall, key=overall.get)[1]
    assert report["median_run"]["seed"] == median_seed
    source = runs[SEEDS.index(median_seed)] / "agent.zip"
    assert (out / "tiny-v1.zip").read_bytes() == source.read_bytes()
    assert resolve_policy(str(out / "tiny-v1.zip")).config.seed == median_seed

    card = (out / "tiny-v1.md").read_text()
    assert agent_report.format_table(report) in card  # the table, from the data
    assert stdout.startswith(agent_report.format_table(report))
    for text in (
        "IRB140/CircleTracking-v1",
        "history_steps: 8",
        "path_error_limit_mm: 100.0",  # the full constructor arguments
        "`paper`, `wide`, `industrial`",  # the training mixture
        "n_steps: 64",
        f"training seed {median_seed}, the median seed",
        "summary.json wall_time_s",
    ):
        assert text in card, text
    limits = card.split("## Known limits", 1)[1]
    for preset in BEST:
        failing = not report["presets"][preset]["bar"]["holds"]
        assert (f"`{preset}`: bar not met" in limits) == failing
        if failing:
            ratio = report["presets"][preset]["agent"]["ratio"]
            assert f"{ratio:.3f}" in limits
    assert "not evaluated on the preset(s) nominal, industrial, held-out" in limits


# ------------------------------------------------------------ statistics, synthetic
def synthetic(scores: np.ndarray, speed: float = 1.0, ended=None) -> dict:
    ended = np.zeros_like(scores, dtype=bool) if ended is None else ended
    return {
        "path_error_rms_mm_per_episode": list(scores),
        "terminated_per_episode": list(ended),
        "path_error_rms_mm_mean": float(np.mean(scores)),
        "termination_rate": float(np.mean(ended)),
        "path_speed_ratio_mean": speed,
    }


def baseline_entry(scores, termination_rate=0.0) -> dict:
    return {"scores_mm": list(scores), "termination_rate": termination_rate}


def test_bar_and_intervals_on_known_numbers():
    rng = np.random.default_rng(0)
    b = rng.uniform(5.0, 15.0, 20)
    half = compare_preset([synthetic(0.5 * b)] * 3, [0, 1, 2], baseline_entry(b), PENALTY_MM, 500)
    agent = half["agent"]
    # three identical seeds at half the baseline on every robot: every resample is 0.5
    assert agent["ratio"] == pytest.approx(0.5) and agent["ratio_ci95"] == pytest.approx([0.5, 0.5])
    assert agent["score_iqm_ci95_mm"] == pytest.approx([agent["score_iqm_mm"]] * 2)
    assert agent["win_rate"] == 1.0 and half["bar"]["holds"] and half["bar"]["ratio_ci_high_ok"]

    slow = compare_preset([synthetic(0.5 * b, speed=0.98)], [0], baseline_entry(b), PENALTY_MM, 500)
    assert not slow["bar"]["speed_ok"] and not slow["bar"]["holds"]
    ended = np.zeros(20, dtype=bool)
    ended[0] = True
    lost = compare_preset(
        [synthetic(0.5 * b, ended=ended)], [0], baseline_entry(b), PENALTY_MM, 500
    )
    assert lost["agent"]["ratio"] == pytest.approx((0.5 * b[1:].sum() + PENALTY_MM) / b.sum())
    assert not lost["bar"]["termination_ok"]
    close = compare_preset([synthetic(0.8 * b)], [0], baseline_entry(b), PENALTY_MM, 500)
    assert not close["bar"]["ratio_ok"] and close["bar"]["termination_ok"]


def test_ratio_interval_covers_the_bootstrap_spread():
    rng = np.random.default_rng(1)
    b = rng.uniform(5.0, 15.0, 50)
    a = 0.7 * b * rng.lognormal(0.0, 0.3, 50)
    result = ratio_interval(a, b)
    assert result["ratio"] == pytest.approx(a.mean() / b.mean())
    # a plain percentile bootstrap of the same statistic agrees to Monte-Carlo error
    index = rng.integers(0, 50, (4000, 50))
    plain = np.percentile(a[index].mean(axis=1) / b[index].mean(axis=1), [2.5, 97.5])
    assert result["ci_low"] == pytest.approx(plain[0], abs=0.02)
    assert result["ci_high"] == pytest.approx(plain[1], abs=0.02)


def test_median_run_takes_the_lower_middle_for_an_even_count():
    def report(values):
        runs = [{"seed": i, "folder": f"r{i}"} for i in range(len(values))]
        rows = [{"score_mean_mm": v} for v in values]
        return {"runs": runs, "presets": {"paper": {"per_seed": rows}}}

    assert median_run(report([3.0, 1.0, 2.0]))["seed"] == 2
    assert median_run(report([4.0, 1.0, 3.0, 2.0]))["seed"] == 3  # 1, [2], 3, 4


# ------------------------------------------------------------------------ refusals
def refused(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("agent_report.py: error: ")
    return err


def test_refuses_runs_of_different_configs(runs, tmp_path, capsys):
    import yaml

    other = tmp_path / "other"
    shutil.copytree(runs[1], other)
    config = yaml.safe_load((other / "config.yaml").read_text())
    config["env_kwargs"]["history_steps"] = 4
    config["hyperparameters"]["n_epochs"] = 3
    (other / "config.yaml").write_text(yaml.safe_dump(config))
    err = refused(capsys, cli([runs[0], other], write_baselines(tmp_path / "b")))
    assert "differ in more than seed" in err
    assert "env_kwargs.history_steps (8 vs 4)" in err and "hyperparameters.n_epochs" in err
    assert "seed(s) [0]" in refused(capsys, cli([runs[0], runs[0]], tmp_path / "b"))


def test_refuses_evaluation_seeds_seen_in_training(runs, tmp_path, capsys):
    baselines = write_baselines(tmp_path / "b")
    argv = cli(runs, baselines)
    at = argv.index("--seed") + 1
    argv[at] = "2"  # seed 2's training streams are 2..5
    assert "overlap the training seeds 0..3" in refused(capsys, argv)
    argv[at] = "10000"
    assert "overlap the periodic evaluation seeds 10000..10000" in refused(capsys, argv)


def test_refuses_baselines_of_other_robots_or_laps(runs, tmp_path, capsys):
    shifted = write_baselines(tmp_path / "shifted", seed=EVAL_SEED + 1)
    err = refused(capsys, cli(runs, shifted))
    assert "seeds 100001..100003" in err and "--seed 100001" in err
    argv = cli(runs, write_baselines(tmp_path / "b"))
    argv[argv.index("--episodes") + 1] = "4"
    assert "give --seed 100000 --episodes 3" in refused(capsys, argv)
    three_laps = write_baselines(tmp_path / "laps", laps=3)
    assert "ran 3 laps" in refused(capsys, cli(runs, three_laps))
    argv = cli(runs, tmp_path / "b")
    argv[argv.index("wide")] = "industrial"
    assert "no baseline evaluation of preset 'industrial'" in refused(capsys, argv)
    argv[argv.index("industrial")] = "bumpy"
    assert "unknown randomization 'bumpy'" in refused(capsys, argv)


def test_refuses_bad_folders_and_names(runs, tmp_path, capsys):
    baselines = write_baselines(tmp_path / "b")
    assert "not a run folder" in refused(capsys, cli([tmp_path / "missing"], baselines))
    partial = tmp_path / "partial"
    shutil.copytree(runs[0], partial)
    (partial / "agent.zip").unlink()
    err = refused(capsys, cli([partial], baselines, "--bundle-median", "--out", str(tmp_path)))
    assert "no agent.zip" in err
    argv = cli(runs, baselines)
    argv[argv.index("--name") + 1] = "../x"
    assert "--name '../x'" in refused(capsys, argv)


def test_wall_time_and_seed_ranges_from_the_runs_own_records(tmp_path):
    import os

    from irb140_agents.reports.agent_report import TrainingRun
    from irb140_agents.training.train import _continuation_seed

    config = {"seed": 5, "n_envs": 4, "env_id": "IRB140/CircleTracking-v1"}
    config["eval"] = {"seed": 10_000, "episodes": 12}
    (tmp_path / "config.yaml").write_text("seed: 5\n")
    (tmp_path / "model.zip").write_bytes(b"")
    os.utime(tmp_path / "config.yaml", (1000.0, 1000.0))
    os.utime(tmp_path / "model.zip", (1000.0, 1750.0))
    bare = TrainingRun(tmp_path, config, None)
    assert bare.wall_time() == (750.0, pytest.approx(bare.wall_time()[1]))
    assert bare.wall_time()[1].startswith("file mtimes")
    assert bare.seed_ranges() == [
        ("training", 5, 8),
        ("periodic evaluation", 10_000, 10_011),
    ]
    resumed = TrainingRun(
        tmp_path, config, {"wall_time_s": 60.0, "resumed_from": {"timesteps": 4096}}
    )
    assert resumed.wall_time()[0] == 60.0 and "last session only" in resumed.wall_time()[1]
    first = _continuation_seed(5, 4096)
    assert resumed.seed_ranges()[-1] == ("resumed training", first, first + 3)


def _evaluation(preset: str, policies: dict, seed: int = EVAL_SEED, laps: int = 1) -> dict:
    """An evaluation report of hand-written per-robot RMS errors (no termination)."""
    return {
        "env_id": "IRB140/CircleTracking-v1",
        "episodes": ROBOTS,
        "randomization": preset,
        "seed": seed,
        "seeds": [seed, seed + ROBOTS - 1],
        "laps": laps,
        "policies": [
            {
                "policy": name,
                "path_error_rms_mm_per_episode": rms,
                "terminated_per_episode": [False] * ROBOTS,
                "path_speed_ratio_per_episode": [1.0] * ROBOTS,
                "path_speed_ratio_mean": 1.0,
            }
            for name, rms in policies.items()
        ],
    }


def test_the_oracle_is_the_floor_not_a_baseline_and_the_gap_closed_is_measured():
    # the oracle scores lowest but is no baseline: the best is spong (4 mm), the oracle
    # 1 mm; an agent at 2 mm on every robot closes (4 - 2) / (4 - 1) = 2/3 of the gap
    report = _evaluation("paper", {"oracle": [1.0] * 3, "spong": [4.0] * 3, "pid": [9.0] * 3})
    best = agent_report.best_baseline(report, PENALTY_MM)
    assert best["policy"] == "spong" and "oracle" not in best["candidates_score_mean_mm"]
    assert best["oracle_score_mean_mm"] == pytest.approx(1.0)
    preset = compare_preset([synthetic(np.full(3, 2.0))], [0], best, PENALTY_MM, 200)
    assert preset["agent"]["gap_closed"] == pytest.approx(2 / 3)
    assert preset["per_seed"][0]["gap_closed"] == pytest.approx(2 / 3)
    # without an oracle in the report there is no gap to close
    no_oracle = agent_report.best_baseline(_evaluation("paper", {"pid": [9.0] * 3}), PENALTY_MM)
    assert (
        compare_preset([synthetic(np.full(3, 2.0))], [0], no_oracle, PENALTY_MM, 200)["agent"][
            "gap_closed"
        ]
        is None
    )


def test_a_benchmark_report_serves_as_the_baselines(tmp_path):
    """The agent report reads the benchmark's own table (`irb140 benchmark --json`): per
    preset the same robots, best baseline and oracle as an evaluation file of them."""
    presets = {
        "paper": {"oracle": [1.0, 1.0, 1.0], "spong": [4.0, 5.0, 6.0], "pid": [7.0] * 3},
        "wide": {"oracle": [2.0] * 3, "adaptive": [8.0] * 3, "spong": [9.0] * 3},
    }
    benchmark = {
        "env_id": "IRB140/CircleTracking-v1",
        "episodes": ROBOTS,
        "seeds": [EVAL_SEED, EVAL_SEED + ROBOTS - 1],
        "laps": 1,
        "presets": {p: {"policies": _evaluation(p, v)["policies"]} for p, v in presets.items()},
    }
    path = tmp_path / "benchmark_v1.json"
    path.write_text(json.dumps(benchmark))
    seeds = list(range(EVAL_SEED, EVAL_SEED + ROBOTS))
    env_id = "IRB140/CircleTracking-v1"
    for preset, best_name, oracle in (("paper", "spong", 1.0), ("wide", "adaptive", 2.0)):
        assert agent_report.baseline_file(path, env_id, preset) == path
        report = agent_report.load_baseline_report(path, env_id, preset, seeds, 1)
        best = agent_report.best_baseline(report, PENALTY_MM)
        assert (best["policy"], best["oracle_score_mean_mm"]) == (best_name, oracle)
    with pytest.raises(ValueError, match="no preset 'industrial'"):
        agent_report.load_baseline_report(path, env_id, "industrial", seeds, 1)
    with pytest.raises(ValueError, match="seeds"):
        agent_report.load_baseline_report(path, env_id, "paper", [s + 1 for s in seeds], 1)


@pytest.mark.parametrize(
    "agent, config",
    [("gains-residual-v2", "ppo_gains_residual_v2"), ("residual-v2", "ppo_residual_v2_1mm")],
)
def test_a_card_names_the_shipped_config_its_recipe_came_from(agent, config):
    """A shipped agent's report records its training config; the card names the shipped
    file with that description and those env arguments, and a changed env argument
    matches no shipped config."""
    import copy
    import json

    from irb140_agents.policies import PRETRAINED_DIR
    from irb140_agents.reports.tables import model_card
    from irb140_agents.resources import shipped_config_for

    report = json.loads((Path(PRETRAINED_DIR) / f"evaluation_{agent}.json").read_text())
    assert shipped_config_for(report["config"]) == config
    assert f"Training config: `configs/{config}.yaml`" in model_card(report)
    changed = copy.deepcopy(report["config"])
    changed["env_kwargs"]["history_steps"] = 3
    assert shipped_config_for(changed) is None
