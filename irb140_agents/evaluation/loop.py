"""Evaluate policies on the same seeded robots: per-episode metrics and their summary.

`evaluate_policy(policy, seeds, randomization, env_id=...)` runs one episode per seed
with `reset(seed=s)`, so every policy meets the same robots (the env draws the plant
first from its seeded `np_random`, identically in every action mode and base
controller). The env is `env_id`'s (default: the policy's own, else the latest
registered version), built from the policy's `env_kwargs` (its base controller, action
mode, gains) with the evaluation's randomisation, start (`init`) and length (`laps`).

The robots run as one batch (`CircleTrackingVectorEnv`, `vectorization_mode=
"vector_entry_point"`): robot i of the batch follows the single env reset with seed i
exactly (both run the task's one `Episodes` code; `tests/test_evaluate_batch.py`),
several times faster for 8 robots; `batch=False` runs them one after the other in one
single env, through the same loop (`run_episode` is `run_batch` over a batch of one;
`summary["batched"]` says which ran).

Numpy only: a trained policy brings its own torch.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any, Protocol

import numpy as np

from irb140_env.envs.score import (
    CHATTER_LIMIT,
    SCORE_V1,
    ScoreRule,
    episode_scores,
    speed_ratio,
)
from irb140_env.robot.kinematics import forward_kinematics

__all__ = [
    "Policy",
    "EpisodeMetrics",
    "run_episode",
    "run_batch",
    "run_robots",
    "RobotRunner",
    "evaluate_policy",
    "summarize",
    "make_env",
    "make_batch_env",
    "policy_env_id",
    "EnvScore",
    "env_score",
]


class Policy(Protocol):
    name: str
    env_kwargs: dict[str, Any]

    def predict(
        self, observation, state=None, episode_start=None, deterministic=True
    ) -> tuple[np.ndarray, Any]: ...


@dataclass
class EpisodeMetrics:
    """One episode: path error [mm], sync error [rad], torques [N m]."""

    seed: int
    steps: int
    path_error_rms_mm: float
    path_error_max_mm: float
    sync_error_rms: float
    torque_rms_nm: float
    torque_max_ratio: float  # max_t,i |tau_i| / tau_max_i (plant limits); <= 1 within limits
    torque_saturation: float  # fraction of steps with a saturated torque
    # Progress along the circle over the planned progress in the same time: 1 = the
    # time-optimal speed; < 1 means accuracy bought by driving slower.
    path_speed_ratio: float
    terminated: bool
    termination_reason: str | None
    # Fraction of steps in which the drives' speed clamp acted (0 with the clamp off).
    speed_saturation: float = 0.0
    # RMS torque change per control period as a share of τ_max (`envs.score`): chatter.
    torque_increment: float = 0.0
    trace_m: np.ndarray | None = field(default=None, repr=False)  # flange xyz (steps, 3)
    # `run_batch(record=...)`: the recorded info arrays, each (steps, ...), and "start":
    # the robot's `info["starts"]` entry (plant_params, sensors, theta0, ...).
    recorded: dict[str, Any] | None = field(default=None, repr=False)

    def to_dict(self) -> dict[str, Any]:
        data = asdict(self)
        data.pop("trace_m")
        data.pop("recorded")
        return data


def policy_env_id(policy: Any, env_id: str | None = None) -> str:
    """The env id to evaluate `policy` on: `env_id` if given, else the policy's own
    (`policy.env_id`, or its training config's), else the latest registered version."""
    from ..env_versions import bare_id, check_env_id, latest_env_id

    if env_id is None:
        env_id = getattr(policy, "env_id", None)
    if env_id is None:
        env_id = getattr(getattr(policy, "config", None), "env_id", None)
    return check_env_id(bare_id(env_id)) if env_id is not None else latest_env_id()


_ENV_CACHE: dict[str, Any] = {}


def make_env(env_kwargs: dict[str, Any], cache: bool = True, env_id: str | None = None):
    """The unwrapped env of `env_id` (default: the latest version) for these kwargs
    (cached: building one plans the lap)."""
    import irb140_env

    env_id = policy_env_id(None, env_id)
    key = repr((env_id, sorted(env_kwargs.items())))
    if cache and key in _ENV_CACHE:
        return _ENV_CACHE[key]
    env = irb140_env.make(env_id, max_episode_steps=-1, **env_kwargs).unwrapped
    if cache:
        _ENV_CACHE[key] = env
    return env


def make_batch_env(env_kwargs: dict[str, Any], num_envs: int, env_id: str | None = None):
    """`num_envs` robots of `env_id` in one `CircleTrackingVectorEnv` (episodes end at
    the env's own `max_steps`; "next_step" autoreset)."""
    import irb140_env

    return irb140_env.make_vec_env(
        policy_env_id(None, env_id), num_envs, "vector_entry_point", env_kwargs
    )


def _speed_saturated(info: dict[str, Any], loop: Any) -> Any:
    if "speed_saturation" in info:
        return info["speed_saturation"]
    return getattr(loop, "last_speed_saturated", False)


class _BatchOfOne:
    """A single env (wrapped or not) as `run_batch` reads a batched env: a batch of one
    robot, reset with a list of one seed, stepped with (1, n) actions, its info as
    arrays of one (SB3's `evaluate_policy` pattern: one loop for both)."""

    num_envs = 1

    def __init__(self, env: Any) -> None:
        self.env = env
        unwrapped = env.unwrapped
        self.task, self.loop, self.max_steps = unwrapped.task, unwrapped.loop, unwrapped.max_steps

    def reset(self, seed: list[int]):
        observation, info = self.env.reset(seed=int(seed[0]))
        return observation[None], {"starts": [info]}

    def step(self, actions: np.ndarray):
        observation, reward, terminated, truncated, info = self.env.step(actions[0])
        batch = {key: np.asarray([value]) for key, value in info.items()}
        batch["termination_reason"] = np.array([info.get("termination_reason")], dtype=object)
        ended = (np.array([terminated]), np.array([truncated]))
        return observation[None], np.array([reward]), *ended, batch


def run_episode(env, policy: Policy, seed: int, record_trace: bool = False) -> EpisodeMetrics:
    """One deterministic episode of a single env on the robot drawn by
    `reset(seed=seed)`: `run_batch` over a batch of one (the same metrics as robot i of
    a batch reset with that seed)."""
    return run_batch(_BatchOfOne(env), policy, [seed], record_traces=record_trace)[0]


def _metrics(
    seed: int,
    env: Any,
    path: np.ndarray,
    sync: np.ndarray,
    torque_sq: np.ndarray,
    ratio: float,
    saturated: int,
    speed_saturated: int,
    progress_rad: float,
    theta0: float,
    increment_sq: float,
    terminated: bool,
    reason: str | None,
    trace: np.ndarray | None,
) -> EpisodeMetrics:
    """The metrics of one episode from its per-step path error [mm], sync error [rad],
    mean squared torque [N² m²] (each (steps,)), counts, the progress [rad] from the
    start's plan position θ0 [rad] and the sum of squared torque increments (share of
    τ_max, over steps and joints)."""
    steps = len(path)
    return EpisodeMetrics(
        seed=int(seed),
        steps=steps,
        path_error_rms_mm=float(np.sqrt(np.mean(path**2))),
        path_error_max_mm=float(path.max()),
        sync_error_rms=float(np.sqrt(np.mean(np.square(sync)))),
        torque_rms_nm=float(np.sqrt(np.mean(torque_sq))),
        torque_max_ratio=float(ratio),
        torque_saturation=float(saturated / steps),
        path_speed_ratio=speed_ratio(progress_rad, env.plan, theta0, steps * env.dt),
        terminated=bool(terminated),
        termination_reason=reason,
        speed_saturation=float(speed_saturated / steps),
        torque_increment=float(np.sqrt(increment_sq / (3 * max(steps - 1, 1)))),
        trace_m=trace,
    )


def run_batch(
    vec_env,
    policy: Policy,
    seeds: Sequence[int],
    record: Sequence[str] = (),
    record_traces: bool = False,
) -> list[EpisodeMetrics]:
    """One deterministic episode per robot of the batched env, robot i on the robot
    drawn by `reset(seed=seeds[i])`: the same metrics as `run_episode` on each.

    `policy.predict` gets the (N, obs) batch. A robot whose episode has ended keeps
    being stepped with the others (its autoreset starts a new episode) until the last
    one ends; its later steps are not counted.

    `record`: info keys of the batched env (e.g. "kp", "kd" (N, 3) [N m/rad, N m s/rad],
    "theta" (N,) [rad]) to keep per step; episode i's `recorded` then holds each as an
    array (steps_i, ...) of its own steps, and "start", its reset's `info["starts"][i]`.
    `record_traces`: each episode's `trace_m` (steps_i, 3), the true flange [m] after
    each step. Recording changes nothing else.
    """
    n = vec_env.num_envs
    if len(seeds) != n:
        raise ValueError(f"need {n} seeds for {n} robots, got {len(seeds)}")
    env, loop = vec_env.task, vec_env.loop
    observation, info = vec_env.reset(seed=[int(s) for s in seeds])
    starts = info["starts"]
    tau_max = np.array([s["plant_params"].tau_max_nm for s in starts], dtype=float)
    theta_previous = np.array([float(s["theta0"]) for s in starts])
    theta0 = theta_previous.copy()
    progress_rad = np.zeros(n)
    increment_sq, torque_previous = np.zeros(n), None
    path, sync, torque_sq = [], [], []
    ratio, saturated, speed_saturated = np.zeros(n), np.zeros(n, int), np.zeros(n, int)
    steps = np.zeros(n, dtype=int)
    active = np.ones(n, dtype=bool)
    terminated, reasons = np.zeros(n, dtype=bool), [None] * n
    state, start = None, np.ones(n, dtype=bool)
    recorded: dict[str, list[np.ndarray]] = {key: [] for key in record}
    traces: list[np.ndarray] = []
    while active.any():
        actions, state = policy.predict(
            observation, state=state, episode_start=start, deterministic=True
        )
        start = np.zeros(n, dtype=bool)
        observation, _, term, trunc, info = vec_env.step(np.asarray(actions).reshape(n, -1))
        for key, values in recorded.items():
            values.append(np.array(info[key]))
        if record_traces:  # the kinematic dimensions are facts, shared by every robot
            traces.append(forward_kinematics(loop.q, env.nominal))
        path.append(np.asarray(info["path_error_mm"], dtype=float))
        sync.append(np.asarray(info["sync_error"], dtype=float))
        theta = np.asarray(info["theta"], dtype=float)
        step = (theta - theta_previous + np.pi) % (2 * np.pi) - np.pi
        progress_rad += np.where(active, step, 0.0)
        theta_previous = theta
        torque = np.asarray(info["torque_nm"], dtype=float)
        torque_sq.append(np.mean(torque**2, axis=1))
        if torque_previous is not None:
            change = np.sum(((torque - torque_previous) / tau_max) ** 2, axis=1)
            increment_sq += np.where(active, change, 0.0)
        torque_previous = torque
        ratio = np.where(active, np.maximum(ratio, np.max(np.abs(torque) / tau_max, axis=1)), ratio)
        saturated += active & np.asarray(info["torque_saturation"], dtype=bool)
        speed_saturated += active & np.asarray(_speed_saturated(info, loop), dtype=bool)
        steps += active
        ended = active & (np.asarray(term) | np.asarray(trunc) | (steps >= vec_env.max_steps))
        for i in np.flatnonzero(ended & np.asarray(term)):
            terminated[i] = True
            reasons[i] = info["termination_reason"][i]
        active &= ~ended
    path_a, sync_a, torque_a = np.array(path), np.array(sync), np.array(torque_sq)
    recorded_a = {key: np.array(values) for key, values in recorded.items()}  # (steps, N, ...)
    episodes = [
        _metrics(
            seeds[i],
            env,
            path_a[: steps[i], i],
            sync_a[: steps[i], i],
            torque_a[: steps[i], i],
            ratio[i],
            saturated[i],
            speed_saturated[i],
            progress_rad[i],
            theta0[i],
            increment_sq[i],
            terminated[i],
            reasons[i],
            np.array(traces)[: steps[i], i] if record_traces else None,
        )
        for i in range(n)
    ]
    if record:
        for i, episode in enumerate(episodes):
            episode.recorded = {key: a[: steps[i], i] for key, a in recorded_a.items()}
            episode.recorded["start"] = starts[i]
    return episodes


class RobotRunner:
    """Runs one episode of a policy per seed on `env_id`: as one batch (`batch=True`,
    the default: every base controller runs as one), or one episode after the other in a
    single env. Both run the same task code (`irb140_env.envs.task.Episodes`), so they
    give the same metrics.

    It keeps the last env it built and reuses it while the env kwargs and the number of
    robots stay the same (a tuner scoring many constant actions on one env plans the lap
    once); `close()` releases it.
    """

    def __init__(self, env_id: str | None = None, batch: bool = True) -> None:
        self.env_id = policy_env_id(None, env_id)
        self.batch = batch
        self._key: str | None = None
        self._env: Any = None

    def run(
        self, policy: Policy, seeds: Sequence[int], env_kwargs: dict[str, Any]
    ) -> tuple[list[EpisodeMetrics], bool]:
        """(metrics in the order of `seeds`, whether they ran as one batch).

        Raises:
            ValueError: a bad env argument.
        """
        seeds = [int(s) for s in seeds]
        key = repr((self.batch, len(seeds), sorted(env_kwargs.items())))
        if key != self._key:
            self.close()
            if self.batch:
                self._env = make_batch_env(env_kwargs, len(seeds), self.env_id)
            else:
                self._env = make_env(env_kwargs, cache=False, env_id=self.env_id)
            self._key = key
        if self.batch:
            return run_batch(self._env, policy, seeds), True
        return [run_episode(self._env, policy, seed) for seed in seeds], False

    def close(self) -> None:
        if self._env is not None:
            self._env.close()
        self._env, self._key = None, None


def run_robots(
    policy: Policy,
    seeds: Sequence[int],
    env_kwargs: dict[str, Any],
    env_id: str | None = None,
    batch: bool = True,
) -> tuple[list[EpisodeMetrics], bool]:
    """One episode of `policy` per seed on `env_id` built with `env_kwargs` (see
    `RobotRunner`); returns (metrics in the order of `seeds`, whether it ran as a batch)."""
    runner = RobotRunner(policy_env_id(policy, env_id), batch)
    try:
        return runner.run(policy, seeds, env_kwargs)
    finally:
        runner.close()


def summarize(name: str, episodes: Sequence[EpisodeMetrics]) -> dict[str, Any]:
    """The JSON entry of one policy (without `improvement_vs_orbital`)."""
    rms = np.array([e.path_error_rms_mm for e in episodes])
    return {
        "policy": name,
        "episodes": len(episodes),
        "path_error_rms_mm_mean": float(rms.mean()),
        "path_error_rms_mm_std": float(rms.std()),
        "path_error_rms_mm_median": float(np.median(rms)),
        "path_error_max_mm_worst": float(max(e.path_error_max_mm for e in episodes)),
        "sync_error_rms_mean": float(np.mean([e.sync_error_rms for e in episodes])),
        "torque_rms_mean": float(np.mean([e.torque_rms_nm for e in episodes])),
        "torque_max_ratio_worst": float(max(e.torque_max_ratio for e in episodes)),
        "torque_saturation_mean": float(np.mean([e.torque_saturation for e in episodes])),
        "speed_saturation_mean": float(np.mean([e.speed_saturation for e in episodes])),
        "path_speed_ratio_mean": float(np.mean([e.path_speed_ratio for e in episodes])),
        "path_speed_ratio_min": float(min(e.path_speed_ratio for e in episodes)),
        "torque_increment_mean": float(np.mean([e.torque_increment for e in episodes])),
        "chattering_rate": float(np.mean([e.torque_increment > CHATTER_LIMIT for e in episodes])),
        "termination_rate": float(np.mean([e.terminated for e in episodes])),
        "path_error_rms_mm_per_episode": [round(float(v), 6) for v in rms],
        "terminated_per_episode": [bool(e.terminated) for e in episodes],
        "path_speed_ratio_per_episode": [round(float(e.path_speed_ratio), 6) for e in episodes],
        "torque_increment_per_episode": [round(float(e.torque_increment), 6) for e in episodes],
        "termination_reasons": sorted(
            {e.termination_reason for e in episodes if e.termination_reason}
        ),
    }


@dataclass(frozen=True)
class EnvScore:
    """How an env scores its episodes: `penalty_mm` [mm], the score of a terminated
    episode (the env's `path_error_limit_mm`), and `rule`, its version's `ScoreRule`."""

    penalty_mm: float
    rule: ScoreRule

    def of(self, summary: dict[str, Any]) -> np.ndarray:
        """(episodes,) scores [mm] of a policy's summary (`summary_scores`)."""
        return summary_scores(summary, self.penalty_mm, self.rule)

    def statement(self) -> str:
        return self.rule.statement(self.penalty_mm)


def env_score(env_kwargs: dict[str, Any] | None = None, env_id: str | None = None) -> EnvScore:
    """The score of `env_id` (default: the latest version) built with `env_kwargs`: the
    termination cost from the built env, the rule from its version
    (`irb140_agents.env_versions.score_rule_for`)."""
    from ..env_versions import score_rule_for

    env_id = policy_env_id(None, env_id)
    env = make_env({**(env_kwargs or {}), "laps": 1}, env_id=env_id)
    return EnvScore(float(env.path_error_limit_mm), score_rule_for(env_id))


def summary_scores(
    summary: dict[str, Any], penalty_mm: float, rule: ScoreRule = SCORE_V1
) -> np.ndarray:
    """(episodes,) scores [mm] of one policy's summary (`summarize`'s, or a JSON report's
    entry): the benchmark's score (`irb140_env.envs.score`, by `rule`, the env version's)
    from its per-episode RMS path error, termination flags and, where recorded, speed
    ratios and torque increments.

    Raises:
        ValueError: lists of different lengths.
    """
    return episode_scores(
        summary["path_error_rms_mm_per_episode"],
        summary["terminated_per_episode"],
        summary.get("path_speed_ratio_per_episode"),
        penalty_mm=penalty_mm,
        torque_increments=summary.get("torque_increment_per_episode"),
        rule=rule,
    )


def evaluate_policy(
    policy: Policy,
    seeds: Sequence[int],
    randomization: Any = "paper",
    laps: int = 3,
    init: str = "orbit",
    record_traces: int = 0,
    progress: Callable[[], None] | None = None,
    env_id: str | None = None,
    batch: bool = True,
) -> tuple[dict[str, Any], list[EpisodeMetrics]]:
    """Run `policy` on the robots `reset(seed=s)`, s in `seeds`.

    Args:
        randomization: the preset (or dict) for every policy; None keeps the policy's.
        record_traces: record the flange trace of the first N episodes (these run in
            the single env, the others as one batch).
        progress: called once per finished episode (a progress bar's update; a batch's
            episodes finish together).
        env_id: the env (default: the policy's own, else the latest version).
        batch: run the robots as one batch where the base controller allows it.

    Returns:
        (summary dict, per-episode metrics in the order of `seeds`).
    """
    env_id = policy_env_id(policy, env_id)
    env_kwargs = {**policy.env_kwargs, "laps": laps, "init": init}
    if randomization is not None:
        env_kwargs["randomization"] = randomization
    seeds = [int(s) for s in seeds]
    traced = seeds[: max(0, record_traces)]
    episodes = []
    if traced:
        env = make_env(env_kwargs, env_id=env_id)
        for seed in traced:
            episodes.append(run_episode(env, policy, seed, record_trace=True))
            if progress is not None:
                progress()
    batched = False
    rest = seeds[len(traced) :]
    if rest:
        metrics, batched = run_robots(policy, rest, env_kwargs, env_id, batch=batch)
        episodes += metrics
        if progress is not None:
            for _ in metrics:
                progress()
    summary = summarize(policy.name, episodes)
    summary["batched"] = batched
    return summary, episodes
