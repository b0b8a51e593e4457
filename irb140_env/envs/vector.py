"""`CircleTrackingVectorEnv`: N robots of `CircleTrackingEnv` in one process, stepped as one
batch (`sim.batch.BatchedLoop`: one compiled controller call, one compiled period of all
robots' plants, `sim.plants`).

`gym.make_vec(id, num_envs=N, vectorization_mode="vector_entry_point", **kwargs)` builds
it for every registered id (the default mode for these ids). Robot i draws its robots
and starts from its own stream, seeded `seed + i` by `reset(seed=seed)` and continued
across its episodes, exactly as a `CircleTrackingEnv` reset with that seed and then
reset without one: robot i of the batch follows the single env's trajectory.

Autoreset (Gymnasium's `AutoresetMode`): `"next_step"` (Gymnasium 1.x's default) by
default: the step that ends robot i's episode returns its last observation; the next
`step` resets robot i (its action is ignored) and returns the first observation of its
new episode, with reward 0 and terminated = truncated = False. `"same_step"` resets at
once and returns the new episode's first observation, the last one in
`info["final_obs"]` and the last step's info in `info["final_info"]` (masked by
`info["_final_obs"]`), which is what Stable-Baselines3's `VecEnv` adapter
(`agents.vec_env.BatchedVecEnv`) needs.

`info` holds arrays over robots: path_error_mm, sync_error, theta, time_s, torque_nm,
torque_saturation, the reward terms, kp, kd, and termination_reason (masked by
`_termination_reason`); v1 also lag_mm.

`CircleTrackingVectorEnvV1` is the same for `CircleTrackingEnvV1` (the v1 ids'
`vector_entry_point`): its observation, lag and reward are v1's.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.error import ClosedEnvironmentError, ResetNeeded
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from ..sim.batch import BatchedLoop
from .circle_tracking import CircleTrackingEnv
from .circle_tracking_v1 import CircleTrackingEnvV1
from .episode import (
    History,
    Progress,
    actions_to_commands,
    draw_start,
    observations,
    path_state,
    rewards,
    rewards_v1,
    total_reward,
)
from .validation import check_action, check_integer, check_known, check_seed

__all__ = ["CircleTrackingVectorEnv", "CircleTrackingVectorEnvV1", "AUTORESET_MODES"]

MAX_NTHREAD = 256
"""Bound on `nthread`: more physics threads than any machine's cores only cost memory."""

AUTORESET_MODES = {"next_step": AutoresetMode.NEXT_STEP, "same_step": AutoresetMode.SAME_STEP}


class CircleTrackingVectorEnv(gym.vector.VectorEnv):
    """N robots of `CircleTrackingEnv` (same arguments), stepped as one batch.

    Args:
        num_envs: N, >= 1.
        autoreset_mode: "next_step" (default) or "same_step" (see the module docstring).
        nthread: physics threads (None: the usable cores when N >= 8, else this thread).
        max_episode_steps: truncate episodes after this many steps (default: the env's
            `laps` laps).
        **kwargs: the arguments of `CircleTrackingEnv` (render_mode is not supported).
    """

    env_class: type[CircleTrackingEnv] = CircleTrackingEnv
    """The single env whose robots this batch steps."""

    def __init__(
        self,
        num_envs: int = 1,
        autoreset_mode: str | AutoresetMode = "next_step",
        nthread: int | None = None,
        max_episode_steps: int | None = None,
        **kwargs: Any,
    ) -> None:
        num_envs = check_integer("num_envs", num_envs, low=1)
        if nthread is not None:  # 0: this thread (sim.batch.BatchedLoop)
            nthread = check_integer("nthread", nthread, low=0, high=MAX_NTHREAD)
        if max_episode_steps is not None:
            max_episode_steps = check_integer("max_episode_steps", max_episode_steps, low=1)
        check_known(
            self.env_class, kwargs, ("num_envs", "autoreset_mode", "nthread", "max_episode_steps")
        )
        known = isinstance(autoreset_mode, str | AutoresetMode)
        mode = AUTORESET_MODES.get(autoreset_mode, autoreset_mode) if known else None
        if mode not in AUTORESET_MODES.values():
            raise ValueError(
                f"unknown autoreset_mode {autoreset_mode!r}; choose from {list(AUTORESET_MODES)}"
            )
        if kwargs.get("render_mode") is not None:
            raise ValueError("the batched env does not render; use CircleTrackingEnv")
        self.env = env = self.env_class(**kwargs)  # validation, reference, controller
        self.num_envs = n = int(num_envs)
        self.metadata = {**env.metadata, "autoreset_mode": mode}
        self.render_mode = None
        self.single_observation_space = env.observation_space
        self.single_action_space = env.action_space
        self.observation_space = batch_space(env.observation_space, n)
        self.action_space = batch_space(env.action_space, n)
        self.max_steps = env.max_steps if max_episode_steps is None else int(max_episode_steps)
        # One kernel for all robots: a delayed robot's mask turns on the one-sample delay
        # compensation of the delay-aware controller, as the single env's swap does.
        self.loop = BatchedLoop(env.controller_for(1), env.circle, n, env.loop.config, nthread)
        self.dt = env.dt
        self._rngs: list[np.random.Generator] = [seeding.np_random(None)[0] for _ in range(n)]
        self._steps = np.zeros(n, dtype=np.int64)
        self._previous = np.zeros((n, env.action_space.shape[0]))
        self._autoreset = np.zeros(n, dtype=bool)
        self._progress = Progress(env, n) if env.version >= 1 else None
        self._history = History(n, env.history_steps) if env.history_steps else None
        self.plant_params = [env.nominal] * n
        self.starts: list[dict[str, Any] | None] = [None] * n
        self._reset_done = self._closed = False

    # ------------------------------------------------------------------------ gym API
    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None):
        """Reset every robot; seed s seeds robot i with s + i (a list: one seed each).
        info["starts"] lists each robot's drawn plant, sensors and start."""
        if self._closed:
            raise ClosedEnvironmentError(f"{type(self).__name__} is closed; make another")
        if seed is not None:
            if isinstance(seed, list | tuple):
                seeds = [check_seed(s, f"seed[{i}]") for i, s in enumerate(seed)]
            else:
                seeds = [check_seed(seed) + i for i in range(self.num_envs)]
            if len(seeds) != self.num_envs:
                raise ValueError(f"need {self.num_envs} seeds, got {len(seeds)}")
            self._rngs = [seeding.np_random(s)[0] for s in seeds]
        for i in range(self.num_envs):
            self._reset_robot(i)
        self._autoreset[:] = False
        self._reset_done = True
        info = {"starts": list(self.starts)}
        return self._observe(), info

    def step(self, actions):
        if self._closed:
            raise ResetNeeded(f"{type(self).__name__} is closed; make another")
        if not self._reset_done:
            raise ResetNeeded("call reset() before step() (the batch has no robots yet)")
        # the single env's check (complex, string and object arrays refused)
        actions = np.clip(check_action(actions, self.action_space.shape), -1.0, 1.0)
        loop, env = self.loop, self.env
        restarting = self._autoreset.copy()
        for i in np.flatnonzero(restarting):
            self._reset_robot(i)
        loop.stopped[restarting] = True  # the restarting robots do not move this step
        kp, kd, residual, gain_change = actions_to_commands(
            env, actions, self._previous, loop.tau_max_nm
        )
        running = loop.step(kp, kd, residual)
        loop.stopped[restarting] = False
        running &= ~restarting
        stepping = ~restarting
        self._steps[stepping] += 1
        self._previous[stepping] = actions[stepping]
        path_error_mm = 1e3 * loop.path_error_m
        not_finite = ~np.isfinite(path_error_mm)
        at_limit = ((loop.q <= loop.q_min_rad) | (loop.q >= loop.q_max_rad)).any(axis=1)
        diverged = stepping & ~running
        too_far = stepping & running & (not_finite | (path_error_mm > env.path_error_limit_mm))
        limit = stepping & running & ~too_far & at_limit
        terminated = diverged | too_far | limit
        truncated = stepping & ~terminated & (self._steps >= self.max_steps)
        path_error_mm = np.where(not_finite, 1e3 * loop.config.max_path_error_m, path_error_mm)
        if self._progress is None:
            terms = rewards(
                env, actions, gain_change, path_error_mm, terminated, self._steps, self.max_steps
            )
        else:
            lag_mm = self._progress.update(loop.q, self._steps, stepping)
            terms = rewards_v1(env, actions, gain_change, path_error_mm, lag_mm, terminated)
        reward = total_reward(env, terms)
        reward[restarting] = 0.0
        reasons = np.full(self.num_envs, None, dtype=object)
        for i in np.flatnonzero(diverged):
            reasons[i] = f"diverged: {loop.stopped_reason[i]}"
        reasons[too_far] = "path_error"
        reasons[limit] = "joint_limit"
        info = self._info(path_error_mm)
        info.update(terms)
        info["kp"], info["kd"] = kp, kd
        info["termination_reason"], info["_termination_reason"] = reasons, terminated.copy()
        observation = self._observe(pushed=stepping)
        done = terminated | truncated
        if self.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP:
            self._autoreset = done
        elif done.any():
            final_info = {k: v.copy() if isinstance(v, np.ndarray) else v for k, v in info.items()}
            info["final_obs"], info["_final_obs"] = observation.copy(), done
            info["final_info"] = final_info
            for i in np.flatnonzero(done):
                self._reset_robot(i)
            observation = np.where(done[:, None], self._observe(), observation)
        return observation, reward, terminated, truncated, info

    def __getstate__(self) -> dict[str, Any]:
        """Refused: `pickle` and `copy.deepcopy` would copy the robots' MjData, which the
        compiled physics keeps stepping through the original's addresses (the copy would
        move the original's robots, or freed memory)."""
        raise TypeError(
            f"{type(self).__name__} cannot be pickled or copied (its compiled physics reaches "
            "each robot's MjData by address); build another with gym.make_vec(id, num_envs, "
            "**kwargs) and reset it with the same seed, or copy single envs (CircleTrackingEnv "
            "pickles mid-episode)"
        )

    def close_extras(self, **kwargs: Any) -> None:
        self._closed = True
        self.loop.close()
        self.env.close()

    # ----------------------------------------------------------------------- helpers
    def _reset_robot(self, i: int) -> None:
        start = draw_start(self.env, self._rngs[i])
        self.loop.set_plant(i, start["plant_params"], start["sensors"], start["sensor_seed"])
        self.loop.reset(i, start["q0"], start["qd0"], start["time0_s"], start["qdd0"])
        self.plant_params[i] = start["plant_params"]
        self.starts[i] = start
        self._steps[i] = 0
        self._previous[i] = 0.0
        if self._progress is not None:
            self._progress.reset(i, start["theta0"], self.loop.q[i])
        if self._history is not None:
            self._history.restart(i)

    def _observe(self, pushed: np.ndarray | None = None) -> np.ndarray:
        """The observations; `pushed` (bool (N,)): the robots that stepped since their
        last observation (their state enters the history)."""
        lag = None if self._progress is None else self._progress.lag_mm
        loop = self.loop
        base = observations(self.env, loop.measured_q, loop.measured_qd, self._previous, lag)
        if self._history is None:
            return base
        if pushed is None:
            pushed = np.zeros(self.num_envs, dtype=bool)
        return self._history.observe(base, loop.last_torque_nm / loop.tau_max_nm, pushed)

    def _info(self, path_error_mm: np.ndarray) -> dict[str, Any]:
        env, loop = self.env, self.loop
        theta, sync_error = path_state(env, loop.q)
        lag = {} if self._progress is None else {"lag_mm": self._progress.lag_mm.copy()}
        return {
            **lag,
            "path_error_mm": path_error_mm,
            "sync_error": sync_error,
            "theta": theta,
            "lap": np.floor(loop.time_s / env.profile.period_s).astype(np.int64),
            "time_s": loop.time_s.copy(),
            "torque_nm": loop.last_torque_nm.copy(),
            "torque_saturation": loop.last_saturated.copy(),
            **loop.state_info(),
        }


class CircleTrackingVectorEnvV1(CircleTrackingVectorEnv):
    """N robots of `CircleTrackingEnvV1` (same arguments), stepped as one batch; see
    `CircleTrackingVectorEnv` for the arguments and conventions."""

    env_class = CircleTrackingEnvV1
