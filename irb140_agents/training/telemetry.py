"""Task telemetry for training: what the circle-tracking env reports in `info`, averaged
per rollout and logged through the SB3 logger (TensorBoard tags `task/*`).

Per rollout (the steps of all training envs since the previous rollout):

- `task/path_error_mm`: mean path error of the true flange [mm] (`info["path_error_mm"]`);
- `task/sync_error_rad`: mean synchronisation error |q − Φ(θ)| [rad] (`info["sync_error"]`);
- `task/torque_saturation`: fraction of steps with a torque at its limit
  (`info["torque_saturation"]`);
- `task/speed_saturation`: fraction of steps in which the drives' speed clamp acted
  (`info["speed_saturation"]`, added by the training envs of `irb140_agents.training.factory` and
  `irb140_agents.training.vec_env`; 0 with the clamp off);
- `task/kp_multiplier_j<i>`, `task/kd_multiplier_j<i>`: mean applied gain over the base
  gain per joint (`info["kp"]`, `info["kd"]` over the env's `kp`, `kd`; 1 in residual mode).

Where the env reports them (v1: `OPTIONAL_TAGS`), per rollout too:

- `task/lag_mm`: mean lag behind the planned progress along the path [mm]
  (`info["lag_mm"]`, > 0 behind the plan);
- `task/reward_path`, `task/reward_lag`, `task/reward_effort`, `task/reward_gain_change`,
  `task/reward_termination`: the mean of each term of the step reward (`info[<term>]`,
  dimensionless; the env's docstring gives how they combine).

Per finished episode: `task/termination_rate`, the fraction of episodes that ended by
termination (path-error bound, joint limit, divergence) rather than by truncation after
the configured laps. SB3 averages each tag over the calls between two of its log dumps
(`Logger.record_mean`).
"""

from __future__ import annotations

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

__all__ = ["TaskTelemetryCallback", "TASK_TAGS", "OPTIONAL_TAGS"]

TASK_TAGS = (
    "task/path_error_mm",
    "task/sync_error_rad",
    "task/torque_saturation",
    "task/speed_saturation",
    "task/termination_rate",
    *(f"task/{gain}_multiplier_j{j}" for gain in ("kp", "kd") for j in (1, 2, 3)),
)
"""The tags of every training run."""
OPTIONAL_INFO = (
    "lag_mm",
    "reward_path",
    "reward_lag",
    "reward_effort",
    "reward_gain_change",
    "reward_termination",
)
"""`info` keys averaged per rollout where present, each as `task/<key>`."""
OPTIONAL_TAGS = tuple(f"task/{key}" for key in OPTIONAL_INFO)
"""The tags of a v1 run besides `TASK_TAGS` (v0 reports no lag nor `reward_lag`)."""


class TaskTelemetryCallback(BaseCallback):
    """Logs the env's task metrics per rollout (see the module docstring)."""

    def _on_training_start(self) -> None:
        # Base gains per env, (n_envs, 3) [N m/rad] and [N m s/rad].
        self._kp0 = np.asarray(self.training_env.get_attr("kp"), dtype=float).reshape(-1, 3)
        self._kd0 = np.asarray(self.training_env.get_attr("kd"), dtype=float).reshape(-1, 3)
        self._clear()

    def _clear(self) -> None:
        self._steps = 0
        self._path_mm = 0.0
        self._sync_rad = 0.0
        self._saturated = 0
        self._speed_saturated = 0
        self._optional = dict.fromkeys(OPTIONAL_INFO, 0.0)
        self._optional_steps = dict.fromkeys(OPTIONAL_INFO, 0)
        self._kp = np.zeros(3)
        self._kd = np.zeros(3)

    def _on_step(self) -> bool:
        infos = self.locals["infos"]
        dones = self.locals["dones"]
        for index, info in enumerate(infos):
            if "path_error_mm" not in info:
                continue
            self._steps += 1
            self._path_mm += float(info["path_error_mm"])
            self._sync_rad += float(info["sync_error"])
            self._saturated += bool(info["torque_saturation"])
            self._speed_saturated += bool(info.get("speed_saturation", False))
            for key in OPTIONAL_INFO:
                if key in info:
                    self._optional[key] += float(info[key])
                    self._optional_steps[key] += 1
            self._kp += np.asarray(info["kp"], dtype=float) / self._kp0[index]
            self._kd += np.asarray(info["kd"], dtype=float) / self._kd0[index]
            if dones[index]:
                terminated = not info.get("TimeLimit.truncated", False)
                self.logger.record_mean("task/termination_rate", float(terminated))
        return True

    def _on_rollout_end(self) -> None:
        if self._steps == 0:
            return
        n = self._steps
        self.logger.record_mean("task/path_error_mm", self._path_mm / n)
        self.logger.record_mean("task/sync_error_rad", self._sync_rad / n)
        self.logger.record_mean("task/torque_saturation", self._saturated / n)
        self.logger.record_mean("task/speed_saturation", self._speed_saturated / n)
        for key, count in self._optional_steps.items():
            if count:
                self.logger.record_mean(f"task/{key}", self._optional[key] / count)
        for j in range(3):
            self.logger.record_mean(f"task/kp_multiplier_j{j + 1}", self._kp[j] / n)
            self.logger.record_mean(f"task/kd_multiplier_j{j + 1}", self._kd[j] / n)
        self._clear()
