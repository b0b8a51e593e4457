"""Stable-Baselines3's `VecEnv` over the batched env (`CircleTrackingVectorEnv`): N robots
in this process, stepped as one batch.

SB3 resets a finished env in the same step and expects its last observation in
`infos[i]["terminal_observation"]` and `infos[i]["TimeLimit.truncated"]` for an episode
cut by the time limit; the batched env runs in Gymnasium's same-step autoreset mode
and this adapter moves its `final_obs` there. `seed(s)` seeds robot i with s + i at
the next reset, as SB3's own VecEnvs do.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from .telemetry import OPTIONAL_INFO as _OPTIONAL_INFO

__all__ = ["BatchedVecEnv"]

_TASK_INFO = ("path_error_mm", "sync_error", "torque_saturation", "kp", "kd")
# and `_OPTIONAL_INFO`, passed on where the batched env reports them (v1: lag, reward terms)


class BatchedVecEnv(VecEnv):
    """SB3 VecEnv of a `CircleTrackingVectorEnv` made with autoreset_mode="same_step"."""

    def __init__(self, env) -> None:
        from gymnasium.vector import AutoresetMode

        if env.metadata.get("autoreset_mode") != AutoresetMode.SAME_STEP:
            raise ValueError("BatchedVecEnv needs the batched env in autoreset_mode='same_step'")
        self.venv = env
        self.render_mode = None
        super().__init__(env.num_envs, env.single_observation_space, env.single_action_space)
        self._actions: np.ndarray | None = None

    def reset(self) -> np.ndarray:
        seeds = None if self._seeds[0] is None else [int(s) for s in self._seeds]
        observation, info = self.venv.reset(seed=seeds)
        self.reset_infos = [{"start": start} for start in info["starts"]]
        self._reset_seeds()
        return observation

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions)

    def step_wait(self):
        observation, reward, terminated, truncated, info = self.venv.step(self._actions)
        done = terminated | truncated
        # Per robot, as a single env's info (what SB3 callbacks such as the task
        # telemetry read); values of the step just taken, before any autoreset.
        keys = [*_TASK_INFO, *(key for key in _OPTIONAL_INFO if key in info)]
        speed = getattr(getattr(self.venv, "loop", None), "last_speed_saturated", None)
        infos: list[dict[str, Any]] = [
            {key: info[key][i] for key in keys} for i in range(self.num_envs)
        ]
        if speed is not None:  # the drives' speed clamp acted (telemetry)
            for i, value in enumerate(np.asarray(speed, dtype=bool)):
                infos[i]["speed_saturation"] = bool(value)
        for i in np.flatnonzero(done):
            infos[i]["terminal_observation"] = info["final_obs"][i]
            infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
            if terminated[i]:
                infos[i]["termination_reason"] = info["termination_reason"][i]
        return observation, reward.astype(np.float32), done, infos

    def close(self) -> None:
        self.venv.close()

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        if attr_name == "render_mode":
            return [None] * len(self._indices(indices))
        return [getattr(self.venv.task, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        """Refused: the robots share one immutable task (`CircleTask`)."""
        raise AttributeError(
            f"set_attr({attr_name!r}) is not supported: the batched env's robots share one "
            "immutable task; build another env with the argument changed"
        )

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs):
        """Refused: the robots are rows of one batch, not envs with methods of their own."""
        raise AttributeError(
            f"env_method({method_name!r}) is not supported: the batched env's robots are rows "
            "of one batch, not separate envs (call the batched env itself, e.g. reset(seed=...))"
        )

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return [False] * len(self._indices(indices))

    def _indices(self, indices) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        return [indices] if isinstance(indices, int) else list(indices)
