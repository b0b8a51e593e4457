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
(`irb140_agents.training.vec_env.BatchedVecEnv`) needs.

`info` holds arrays over robots: path_error_mm, sync_error, theta, time_s, torque_nm,
torque_saturation, the reward terms, kp, kd, and termination_reason (masked by
`_termination_reason`); v1 also lag_mm.

The batched env is the task's `envs.task.Episodes` at N robots with autoreset; the
single env is the same at N = 1. `CircleTrackingVectorEnvV1` and `...V2` are the same
for `CircleTrackingEnvV1` and `CircleTrackingEnvV2` (those ids' `vector_entry_point`).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.error import ClosedEnvironmentError, ResetNeeded
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from ..robot.params import RobotParams
from .circle_tracking import CircleTrackingEnv
from .circle_tracking_v1 import CircleTrackingEnvV1
from .circle_tracking_v2 import CircleTrackingEnvV2
from .single import CircleTrackingBase
from .task import Episodes
from .validation import check_action, check_integer, check_known, check_seed

__all__ = [
    "CircleTrackingVectorEnv",
    "CircleTrackingVectorEnvV1",
    "CircleTrackingVectorEnvV2",
    "AUTORESET_MODES",
]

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

    Attributes: `task` (the `CircleTask`: the arguments, plan, reference, scales),
    `loop` (the `BatchedLoop` of the N robots), `episodes`, `max_steps`, `dt`,
    `plant_params` and `starts` (each robot's current robot and start).
    """

    env_class: type[CircleTrackingBase] = CircleTrackingEnv
    """The single env whose task this batch runs (its signature: the arguments)."""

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
        self.task = task = self.env_class.make_task(**kwargs)
        self.num_envs = n = int(num_envs)
        fps = round(1.0 / task.dt)
        self.metadata = {**self.env_class.metadata, "render_fps": fps, "autoreset_mode": mode}
        self.render_mode = None
        self.single_observation_space = task.observation_space
        self.single_action_space = task.action_space
        self.observation_space = batch_space(task.observation_space, n)
        self.action_space = batch_space(task.action_space, n)
        self.max_steps = task.max_steps if max_episode_steps is None else int(max_episode_steps)
        self.loop = task.make_loop(n, nthread)
        self.episodes = Episodes(task, self.loop)
        self.dt = task.dt
        self._rngs: list[np.random.Generator] = [seeding.np_random(None)[0] for _ in range(n)]
        self._autoreset = np.zeros(n, dtype=bool)
        self._reset_done = self._closed = False

    @property
    def plant_params(self) -> list[RobotParams]:
        """Each robot's true robot in its current episode."""
        return self.episodes.plant_params

    @property
    def starts(self) -> list[dict[str, Any] | None]:
        """Each robot's last draw (`episode.draw_start`)."""
        return self.episodes.starts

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
            self.episodes.reset_robot(i, self._rngs[i])
        self._autoreset[:] = False
        self._reset_done = True
        return self.episodes.observe(), {"starts": list(self.starts)}

    def step(self, actions):
        if self._closed:
            raise ResetNeeded(f"{type(self).__name__} is closed; make another")
        if not self._reset_done:
            raise ResetNeeded("call reset() before step() (the batch has no robots yet)")
        # the single env's check (complex, string and object arrays refused)
        actions = np.clip(check_action(actions, self.action_space.shape), -1.0, 1.0)
        restarting = self._autoreset.copy()  # they restart and stand still this step
        for i in np.flatnonzero(restarting):
            self.episodes.reset_robot(i, self._rngs[i])
        observation, reward, terminated, info = self.episodes.step(
            actions, self.max_steps, stepping=~restarting
        )
        truncated = ~restarting & ~terminated & (self.episodes.steps >= self.max_steps)
        done = terminated | truncated
        if self.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP:
            self._autoreset = done
        elif done.any():
            observation = self._restart_at_once(observation, info, done)
        return observation, reward, terminated, truncated, info

    def __getstate__(self) -> dict[str, Any]:
        """Refused: the batch holds N robots' MuJoCo models and data, their sensor streams
        and the law state, which it does not copy (a single env pickles by replaying its
        episode; a batch would replay every robot's)."""
        raise TypeError(
            f"{type(self).__name__} cannot be pickled or copied (it holds every robot's "
            "MuJoCo state and does not copy it); build another with gym.make_vec(id, "
            "num_envs, **kwargs) and reset it with the same seed, or copy single envs "
            "(CircleTrackingEnv pickles mid-episode)"
        )

    def close_extras(self, **kwargs: Any) -> None:
        self._closed = True
        self.loop.close()

    def _restart_at_once(
        self, observation: np.ndarray, info: dict[str, Any], done: np.ndarray
    ) -> np.ndarray:
        """ "same_step" autoreset: the ended robots' last observation and info go to
        info["final_obs"] and info["final_info"]; they restart now."""
        final_info = {k: v.copy() if isinstance(v, np.ndarray) else v for k, v in info.items()}
        info["final_obs"], info["_final_obs"] = observation.copy(), done
        info["final_info"] = final_info
        for i in np.flatnonzero(done):
            self.episodes.reset_robot(i, self._rngs[i])
        return np.where(done[:, None], self.episodes.observe(), observation)


class CircleTrackingVectorEnvV1(CircleTrackingVectorEnv):
    """N robots of `CircleTrackingEnvV1` (same arguments), stepped as one batch; see
    `CircleTrackingVectorEnv` for the arguments and conventions."""

    env_class = CircleTrackingEnvV1


class CircleTrackingVectorEnvV2(CircleTrackingVectorEnv):
    """N robots of `CircleTrackingEnvV2` (same arguments), stepped as one batch; see
    `CircleTrackingVectorEnv` for the arguments and conventions."""

    env_class = CircleTrackingEnvV2
