"""The circle-tracking task, once for both drivers: `CircleTask` (what one env id with
its arguments asks: checked arguments, plan, reference, controller, spaces, scales) and
`Episodes` (N robots' episodes on a `sim.batch.BatchedLoop`: reset, step, observation,
reward, termination, info).

The single env (`envs.single`) is `Episodes` at N = 1 with rendering; the batched env
(`envs.vector`) is `Episodes` at N with autoreset. Neither computes anything of the task
itself, so a robot of the batch meets the same numbers as the single env with the same
seed, to the bit.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np
from gymnasium import spaces

from ..control.reference import PathReference
from ..robot.kinematics import arm_geometry
from ..robot.params import RobotParams
from ..sim.batch import BatchedLoop
from ..sim.loop import LoopConfig
from ..sim.loop_controller import make_loop_controller
from ..sim.measurement import MeasurementConfig
from .arguments import check_arguments
from .episode import (
    HISTORY_FRAME_SIZE,
    History,
    Progress,
    actions_to_commands,
    draw_start,
    observations,
    path_state,
)
from .randomization import make_randomization
from .speed import scaled_profile
from .version import EnvVersion

__all__ = ["CircleTask", "Episodes"]


class CircleTask:
    """One env id's task with its arguments: immutable once built.

    Args:
        version: the benchmark version's rules.
        args: every constructor argument of the version's env class (defaults filled
            in), rendering arguments included (ignored here).

    Raises:
        ValueError: a bad argument (named, with what is allowed).

    Attributes (read-only): the checked arguments (`base_controller`, `action_mode`,
    `randomization` (a `Randomization` or mixture) and `randomization_name` (the
    preset's name or None), `init`, `init_error_rad`, `laps`, `kp`, `kd` (3,),
    `gain_range`, `residual_fraction`, `path_error_scale_mm`, `effort_weight`,
    `gain_change_weight`, `path_error_limit_mm`, `speed_scale`, `lag_scale_mm`,
    `termination_penalty`, `history_steps`, `delay_steps`, `controller_options`);
    `nominal` (the controller's robot); `plan` (the planned lap: episode length, lag)
    and `reference` (what the base controller follows: the plan at `speed_scale`),
    `profile`, `circle`; `loop_config`; `controller` (the base controller, which
    knows a one-sample delay: each robot scales it to its own); `dt` [s], `max_steps`;
    `uses_gains`, `uses_residual`, `base_observation_size`, `action_space`,
    `observation_space`; and the observation's scales `center_m` (3,), `geometry`,
    `plan_speed_max` [rad/s], `q_centre_rad`, `q_half_range_rad` (3,).
    """

    def __init__(self, version: EnvVersion, args: dict[str, Any]) -> None:
        checked = check_arguments(version, args)
        self.version = version
        self.base_controller = args["base_controller"]
        self.action_mode = action_mode = args["action_mode"]
        self.randomization = make_randomization(args["randomization"], version.presets)
        spec = args["randomization"]
        self.randomization_name = (
            spec if isinstance(spec, str) and spec in version.presets else None
        )
        self.init = args["init"]
        for name in (
            "init_error_rad", "laps", "kp", "kd", "gain_range", "residual_fraction",
            "path_error_scale_mm", "effort_weight", "gain_change_weight",
            "path_error_limit_mm", "speed_scale", "lag_scale_mm", "termination_penalty",
            "history_steps",
        ):  # fmt: skip
            setattr(self, name, checked[name])
        self.delay_steps = args["delay_steps"]
        if self.delay_steps is not None:
            MeasurementConfig(delay_steps=self.delay_steps)  # validates it
        self.controller_options = version.controller_options(
            self.base_controller, args["controller_options"]
        )

        self.nominal = RobotParams.nominal()
        # `plan`: the planned motion (episode length, the lag); `reference`: what the
        # base controller follows, the plan at `speed_scale` x its path speed.
        self.plan = version.plan(args["planner"], self.nominal)
        self.reference = self.plan
        if self.speed_scale != 1.0:
            profile = scaled_profile(self.plan.profile, self.speed_scale)
            self.reference = PathReference(profile, self.plan.segments)
        self.profile = self.reference.profile
        self.circle = self.reference.joint_path.path
        self.loop_config = LoopConfig(
            control_period_s=checked["control_period_s"],
            plant=args["plant"],
            speed_limits=args["speed_limits"],
        )
        # One controller for every robot: it knows a one-sample delay, which the batched
        # loop scales to each robot's own (0, 1 or 2 samples), as `irb140 simulate`'s
        # controller for that robot's sensors would know it.
        one_sample = replace(self.loop_config, measurement=MeasurementConfig(delay_steps=1))
        self.controller = make_loop_controller(
            self.base_controller, self.reference, one_sample, options=self.controller_options
        )
        self.dt = self.loop_config.control_period_s
        self.max_steps = int(math.ceil(self.laps * self.plan.profile.period_s / self.dt - 1e-9))

        self.center_m = np.array(self.circle.center_m, dtype=float)
        self.geometry = arm_geometry(self.nominal)
        theta = np.linspace(-np.pi, np.pi, 2001)
        self.plan_speed_max = float(self.plan.profile.speed(theta).max())
        self.q_centre_rad = 0.5 * (self.nominal.q_max_rad + self.nominal.q_min_rad)
        self.q_half_range_rad = 0.5 * (self.nominal.q_max_rad - self.nominal.q_min_rad)

        self.uses_gains = action_mode in ("gains", "gains+residual")
        self.uses_residual = action_mode in ("residual", "gains+residual")
        n_action = 6 * self.uses_gains + 3 * self.uses_residual
        self.base_observation_size = 15 + version.tracks_progress + n_action
        n_obs = self.base_observation_size + HISTORY_FRAME_SIZE * self.history_steps
        self.action_space = spaces.Box(-1.0, 1.0, (n_action,), dtype=np.float32)
        self.observation_space = spaces.Box(-np.inf, np.inf, (n_obs,), dtype=np.float32)
        self._frozen = True

    def __setattr__(self, name: str, value: Any) -> None:
        if getattr(self, "_frozen", False):
            raise AttributeError(f"CircleTask is immutable (setting {name!r}); build another")
        super().__setattr__(name, value)

    def gain_multipliers(self, actions: np.ndarray) -> np.ndarray:
        """The gain multipliers (..., 6) of clipped gain actions (..., 6) (the version's
        scale over `gain_range`)."""
        return self.version.gain_multipliers(actions, self.gain_range)

    def make_loop(self, n: int, nthread: int | None = None) -> BatchedLoop:
        """The batched loop of `n` robots that `Episodes` steps (nthread: physics threads,
        None: the usable cores when n >= 8, else this thread)."""
        return BatchedLoop(self.controller, self.circle, n, self.loop_config, nthread)


class Episodes:
    """N robots' episodes of one task on one batched loop.

    Args:
        task: the task.
        loop: its loop of N robots (`CircleTask.make_loop`).

    Attributes: `steps` (N,) int steps taken in each episode, `previous` (N, n) the
    previous clipped actions, `plant_params` (N robots' `RobotParams`), `starts`
    (each robot's last `draw_start`).
    """

    def __init__(self, task: CircleTask, loop: BatchedLoop) -> None:
        n = loop.n
        self.task, self.loop = task, loop
        self.steps = np.zeros(n, dtype=np.int64)
        self.previous = np.zeros((n, task.action_space.shape[0]))
        self.progress = Progress(task, n) if task.version.tracks_progress else None
        self.history = History(n, task.history_steps) if task.history_steps else None
        self.plant_params: list[RobotParams] = [task.nominal] * n
        self.starts: list[dict[str, Any] | None] = [None] * n
        self._everyone = np.ones(n, dtype=bool)

    def reset_robot(self, i: int, rng: np.random.Generator) -> dict[str, Any]:
        """Robot i starts an episode on the robot and start drawn from `rng`
        (`episode.draw_start`); returns that draw."""
        start = draw_start(self.task, rng)
        loop = self.loop
        loop.set_plant(i, start["plant_params"], start["sensors"], start["sensor_seed"])
        loop.reset(i, start["q0"], start["qd0"], start["time0_s"], start["qdd0"])
        self.plant_params[i] = start["plant_params"]
        self.starts[i] = start
        self.steps[i] = 0
        self.previous[i] = 0.0
        if self.progress is not None:
            self.progress.reset(i, start["theta0"], loop.q[i])
        if self.history is not None:
            self.history.restart(i)
        return start

    def step(
        self, actions: np.ndarray, max_steps: int, stepping: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """One control period of the robots `stepping` (bool (N,), default all; the
        others stand still and score 0) with clipped actions (N, n), in episodes of
        `max_steps`. Returns (observations (N, obs), rewards (N,), terminated (N,),
        info of arrays over robots, `termination_reason` masked by
        `_termination_reason`)."""
        task, loop = self.task, self.loop
        stepping = self._everyone if stepping is None else stepping
        standing = ~stepping
        loop.stopped[standing] = True  # the standing robots do not move this period
        kp, kd, residual, gain_change = actions_to_commands(
            task, actions, self.previous, loop.tau_max_nm
        )
        running = loop.step(kp, kd, residual) & stepping
        loop.stopped[standing] = False
        self.steps[stepping] += 1
        self.previous[stepping] = actions[stepping]
        path_error_mm = 1e3 * loop.path_error_m
        not_finite = ~np.isfinite(path_error_mm)
        at_limit = ((loop.q <= loop.q_min_rad) | (loop.q >= loop.q_max_rad)).any(axis=1)
        diverged = stepping & ~running
        too_far = stepping & running & (not_finite | (path_error_mm > task.path_error_limit_mm))
        limit = stepping & running & ~too_far & at_limit
        terminated = diverged | too_far | limit
        path_error_mm = np.where(not_finite, 1e3 * loop.config.max_path_error_m, path_error_mm)
        path = path_state(task, loop.q)  # once a step: the lag and the info share it
        lag_mm = None
        if self.progress is not None:
            lag_mm = self.progress.update(path[0], self.steps, stepping)
        terms = task.version.rewards(
            task,
            actions,
            gain_change,
            path_error_mm,
            terminated,
            np.minimum(self.steps, max_steps),  # no bonus past the end
            max_steps,
            lag_mm,
        )
        reward = task.version.total_reward(terms)
        reward[~stepping] = 0.0
        reasons = np.full(loop.n, None, dtype=object)
        for i in np.flatnonzero(diverged):
            reasons[i] = f"diverged: {loop.stopped_reason[i]}"
        reasons[too_far] = "path_error"
        reasons[limit] = "joint_limit"
        info = self.info(path_error_mm, path)
        info.update(terms)
        info["kp"], info["kd"] = kp, kd
        info["termination_reason"], info["_termination_reason"] = reasons, terminated.copy()
        return self.observe(pushed=stepping), reward, terminated, info

    def observe(self, pushed: np.ndarray | None = None) -> np.ndarray:
        """The observations (N, obs) float32; `pushed` (bool (N,)): the robots that
        stepped since their last observation (their state enters the history)."""
        loop = self.loop
        lag = None if self.progress is None else self.progress.lag_mm
        base = observations(self.task, loop.measured_q, loop.measured_qd, self.previous, lag)
        if self.history is None:
            return base
        if pushed is None:
            pushed = np.zeros(loop.n, dtype=bool)
        return self.history.observe(base, loop.last_torque_nm / loop.tau_max_nm, pushed)

    def info(
        self, path_error_mm: np.ndarray, path: tuple[np.ndarray, np.ndarray] | None = None
    ) -> dict[str, Any]:
        """The step's info, arrays over robots (the env docstrings list the keys); `path`:
        `path_state` of the links now, where the caller has it."""
        task, loop = self.task, self.loop
        theta, sync_error = path_state(task, loop.q) if path is None else path
        lag = {} if self.progress is None else {"lag_mm": self.progress.lag_mm.copy()}
        return {
            **lag,
            "path_error_mm": path_error_mm,
            "sync_error": sync_error,
            "theta": theta,
            "lap": np.floor(loop.time_s / task.profile.period_s).astype(np.int64),
            "time_s": loop.time_s.copy(),
            "torque_nm": loop.last_torque_nm.copy(),
            "torque_saturation": loop.last_saturated.copy(),
            **loop.state_info(),
        }
