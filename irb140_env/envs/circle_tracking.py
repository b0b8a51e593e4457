"""Gymnasium environment: the IRB 140 driving the paper's circle at the time-optimal speed
under orbital PD+ (or PD+), with actions that schedule its gains and/or add torques."""

from __future__ import annotations

import copy
import math
import os
from dataclasses import replace
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces
from gymnasium.error import ResetNeeded
from gymnasium.utils import EzPickle

from ..control.base import PAPER_KD, PAPER_KP
from ..control.factory import CONTROLLERS
from ..control.reference import PathReference, make_reference
from ..planning.planners import PLANNERS
from ..robot.kinematics import arm_geometry
from ..robot.model import PLANTS
from ..robot.params import RobotParams
from ..sim.loop import DEFAULT_CONTROL_PERIOD_S, ClosedLoop, LoopConfig
from ..sim.measurement import DELAY_STEPS, MeasurementConfig
from ..sim.scenarios import make_loop_controller
from .episode import (
    HISTORY_FRAME_SIZE,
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
from .gain_scale import gain_multipliers
from .randomization import PRESETS, Randomization, make_randomization
from .speed import scaled_profile
from .validation import (
    check_action,
    check_choice,
    check_gain_range,
    check_gains,
    check_integer,
    check_real,
    check_seed,
)

__all__ = [
    "CircleTrackingEnv",
    "ACTION_MODES",
    "INITS",
    "BASE_CONTROLLERS",
    "DEFAULT_CAMERA_CONFIG",
    "DEFAULT_MAX_EPISODE_STEPS",
]

BASE_CONTROLLERS = CONTROLLERS  # orbital PD+, PD+ and the two computed-torque variants
ACTION_MODES = ("gains", "residual", "gains+residual")
INITS = ("orbit", "perturbed")
# The default episode length: 3 laps of the time-optimal lap (0.8508 s) at 4 ms,
# ceil(3 * 0.8508 / 0.004) = 639 (tested equal to `CircleTrackingEnv().max_steps`).
DEFAULT_MAX_EPISODE_STEPS = 639
# The free camera of `render()` (MjvCamera fields); `default_camera_config` overrides keys.
DEFAULT_CAMERA_CONFIG = {
    "lookat": (0.45, 0.0, 0.45),
    "distance": 2.0,
    "azimuth": 135.0,
    "elevation": -25.0,
}
_CIRCLE_RGBA = np.array([0.1, 0.8, 0.2, 1.0], dtype=np.float32)
_CIRCLE_SEGMENTS = 72
_CIRCLE_LINE_WIDTH_PX = 3.0


class CircleTrackingEnv(gym.Env, EzPickle):
    r"""
    ## Description

    The ABB IRB 140 (axes 1-3, MuJoCo) drives its flange around the circle of Pchelkin et
    al. (r = 0.2 m, centre (0.65, 0, 0.3) m) along the time-optimal velocity profile
    (`topp`: joint speed and torque limits, lap ≈ 0.85 s). A base controller runs inside
    `step()`: orbital PD+ (eq. 16) by default, or PD+ (eq. 11), with M̂, Ĉ, Ĝ from the
    nominal robot while the plant's parameters are randomised at every reset. The agent
    schedules the base controller's gains and/or adds residual joint torques. With the
    zero action the environment is exactly the closed loop of `irb140 simulate`.

    One step is one control period of `control_period_s` = 0.004 s (`dt`), the IRC5's
    sample time; the physics runs at 1 ms inside (zero-order hold of the torque).

    ## Action Space

    `Box(-1, 1, (n,), float32)`; values outside [-1, 1] are clipped; NaN or inf raise
    `ValueError`. The zero action is the base controller unchanged.

    | mode | index | meaning | scaling |
    |---|---|---|---|
    | `"gains"` | 0-2 | Kp multiplier, joints 1-3 | `gain_range ** a` (1/4x ... 4x by default) |
    | `"gains"` | 3-5 | Kd multiplier, joints 1-3 | `gain_range ** a` |
    | `"residual"` | 0-2 | residual torque, joints 1-3 | `a * residual_fraction * tau_max` (±20 %) |
    | `"gains+residual"` | 0-5, 6-8 | both of the above | |

    ## Observation Space

    `Box(-inf, inf, (15 + n,), float32)`, all scaled to order one:

    | index | observation | unit / scale |
    |---|---|---|
    | 0, 1 | sin θ, cos θ with θ = Pr(q) the projected path position (eq. 6) | - |
    | 2 | reference path speed h(θ) / max h | - |
    | 3-5 | sync error y = q − Φ(θ) (eq. 14) | rad / 5e-3 |
    | 6-8 | ẏ = q̇ − Φ′(θ) h(θ) | rad/s / 5e-2 |
    | 9-11 | joint position, (q − centre of range) / half range | - |
    | 12-14 | joint velocity q̇ / q̇_max | - |
    | 15 ... | the previous (clipped) action | - |

    Positions and velocities are the measured ones (encoder noise and velocity estimate
    as randomised). Total size 15 + n: 21 (gains), 18 (residual), 24 (gains+residual).

    ## Rewards

    `reward = path + effort + gain_change + termination`, each term in `info`:

    - `reward_path` = −path_error_mm / `path_error_scale_mm` (true flange, after the step);
    - `reward_effort` = −`effort_weight` · mean(a²);
    - `reward_gain_change` = −`gain_change_weight` · mean((a_gains − a_gains,prev)²);
    - `reward_termination` = on termination, −(remaining steps) · `path_error_limit_mm` /
      `path_error_scale_mm`: ending early never pays.

    ## Starting State

    At every reset a plant is drawn from `randomization`; the path position θ0 is uniform
    over the lap. `init="orbit"`: q = Φ(θ0), q̇ = Φ′(θ0)h(θ0) exactly on the orbit;
    `init="perturbed"`: plus a uniform joint error in ±`init_error_rad` and a velocity
    error in ±10 × that [rad/s].

    ## Episode End

    - Truncation by Gymnasium's `TimeLimit` after `max_steps` = ceil(`laps` x lap period /
      `dt`) steps: 639 by default (3 laps of the 0.8508 s time-optimal lap at 4 ms), 1 064
      with `laps=5`. Every registered id's entry point applies it at the env's own
      `max_steps`, so `gym.make(id, laps=5)`, `gym.make_vec(id, n, laps=5)` and
      `irb140_env.make(id, laps=5)` all end there (`control_period_s` and `planner` as
      well). The env itself never truncates; one stepped past `max_steps` (built without
      `gym.make`) warns once.
    - Termination (`terminated`, with `info["termination_reason"]`): path error above
      `path_error_limit_mm` ("path_error"), a joint at its position limit ("joint_limit"),
      or a divergent simulation ("diverged: ...").

    ## Arguments

    | argument | default | meaning |
    |---|---|---|
    | `base_controller` | `"orbital"` | `"orbital"` (eq. 16), `"pdplus"` (eq. 11), |
    |   |   | `"computed-torque"`, `"orbital-computed-torque"`, `"pid"`, `"orbital-pid"`, |
    |   |   | `"adaptive"`, `"orbital-adaptive"` (README, controllers) |
    | `action_mode` | `"gains"` | `"gains"`, `"residual"` or `"gains+residual"` |
    | `randomization` | `"paper"` | `"none"`, `"paper"`, `"wide"`, a dict or a `Randomization` |
    | `init` | `"orbit"` | `"orbit"` or `"perturbed"` |
    | `init_error_rad` | 0.01 | joint error bound for `init="perturbed"` [rad] |
    | `laps` | 3 | episode length in laps |
    | `planner` | `"topp"` | velocity profile: `"topp"`, `"bezier"`, `"velocity-bound"` |
    | `kp`, `kd` | 250, 50 | the base gains (the paper's): one number or 3 per joint |
    | `gain_range` | 4.0 | gain multipliers span [1/gain_range, gain_range] |
    | `residual_fraction` | 0.2 | residual torque bound, fraction of the torque limits |
    | `path_error_scale_mm` | 1.0 | reward scale of the path error [mm] |
    | `effort_weight` | 0.01 | weight of the action penalty |
    | `gain_change_weight` | 0.01 | weight of the gain-change penalty |
    | `path_error_limit_mm` | 100.0 | termination bound [mm] (orbital PD+, paper gains: <= 35 mm |
    |   |   | on the worst "paper" robot) |
    | `control_period_s` | 0.004 | control period = `dt` [s] |
    | `render_mode` | None | `"rgb_array"` or `"human"`; `metadata["render_fps"]` = 1 / `dt` |
    | `width`, `height` | 480, 360 | image size for `"rgb_array"` |
    | `camera_id` | None | as MujocoEnv's: -1 (or None) the free camera, >= 0 a model camera |
    | `camera_name` | None | a model camera by name (not together with `camera_id`) |
    | `default_camera_config` | None | free-camera fields over `DEFAULT_CAMERA_CONFIG` |
    |   |   | (`lookat` [m], `distance` [m], `azimuth`, `elevation` [deg]) |
    | `render_shadows` | False | shadow mapping (4-7x the cost of a frame on a CPU) |
    | `plant` | `"rigid"` | `"rigid"` (the paper's) or `"flexible"` (motor + gear + link per |
    |   |   | axis, motor-side encoders; the reward scores the true flange) |
    | `speed_limits` | None | the drives' speed clamp: None = on for flexible, off for rigid |
    | `delay_steps` | None | computational delay 0, 1 or 2 samples (None: the randomization's) |
    | `controller_options` | None | the base controller's extra settings: `pid`: `ki`, |
    |   |   | `anti_windup`, `integral_limit_nm`, `tracking_time_s`; `adaptive`: `form`, |
    |   |   | `gamma`, `payload_max_kg`, `mass_scale_range` (README, controllers) |

    ## Version History

    - v1: `CircleTrackingEnvV1` (`IRB140/CircleTracking-v1`): the realistic plant, a
      bounded reward with a lag term, log-scale gains over 1/16x-64x, the v1 presets.
    - v0: initial release (irb140-env 0.1). Within v0: truncation moved from the env to
      a TimeLimit (same 639-step episode), registered at the env's own `max_steps` (it was
      a fixed 639, which cut `laps` > 3 short under `gym.make`), `render_fps` = 1 / `dt`, the
      camera arguments and `render_shadows`; `kp`, `kd` may be given per joint.
    """

    # render_fps of the default 4 ms step; each instance sets round(1 / dt).
    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 250}
    version = 0
    """The benchmark version this class implements (`CircleTrackingEnvV1`: 1)."""
    presets: dict[str, Randomization] = PRESETS
    """The randomization presets the names of this version resolve to."""

    def __init__(
        self,
        base_controller: str = "orbital",
        action_mode: str = "gains",
        randomization: str | dict | Randomization = "paper",
        init: str = "orbit",
        init_error_rad: float = 0.01,
        laps: int = 3,
        planner: str = "topp",
        kp: float = PAPER_KP,
        kd: float = PAPER_KD,
        gain_range: float = 4.0,
        residual_fraction: float = 0.2,
        path_error_scale_mm: float = 1.0,
        effort_weight: float = 0.01,
        gain_change_weight: float = 0.01,
        path_error_limit_mm: float = 100.0,
        control_period_s: float = DEFAULT_CONTROL_PERIOD_S,
        render_mode: str | None = None,
        width: int = 480,
        height: int = 360,
        camera_id: int | None = None,
        camera_name: str | None = None,
        default_camera_config: dict[str, Any] | None = None,
        render_shadows: bool = False,
        plant: str = "rigid",
        speed_limits: bool | None = None,
        delay_steps: int | None = None,
        controller_options: dict | None = None,
    ) -> None:
        EzPickle.__init__(
            self,
            base_controller,
            action_mode,
            randomization,
            init,
            init_error_rad,
            laps,
            planner,
            kp,
            kd,
            gain_range,
            residual_fraction,
            path_error_scale_mm,
            effort_weight,
            gain_change_weight,
            path_error_limit_mm,
            control_period_s,
            render_mode,
            width,
            height,
            camera_id,
            camera_name,
            default_camera_config,
            render_shadows,
            plant,
            speed_limits,
            delay_steps,
            controller_options,
        )
        self._build(
            base_controller=base_controller,
            action_mode=action_mode,
            randomization=randomization,
            init=init,
            init_error_rad=init_error_rad,
            laps=laps,
            planner=planner,
            kp=kp,
            kd=kd,
            gain_range=gain_range,
            residual_fraction=residual_fraction,
            path_error_scale_mm=path_error_scale_mm,
            effort_weight=effort_weight,
            gain_change_weight=gain_change_weight,
            path_error_limit_mm=path_error_limit_mm,
            control_period_s=control_period_s,
            render_mode=render_mode,
            width=width,
            height=height,
            camera_id=camera_id,
            camera_name=camera_name,
            default_camera_config=default_camera_config,
            render_shadows=render_shadows,
            plant=plant,
            speed_limits=speed_limits,
            delay_steps=delay_steps,
            controller_options=controller_options,
        )

    def _build(self, **args: Any) -> None:
        """Everything the constructor does after EzPickle: the arguments of this version
        checked, the reference, controller, loop, spaces. v1 adds `speed_scale`,
        `lag_scale_mm` and `termination_penalty` to v0's arguments."""
        checked = _check_arguments(self.version, **args)
        control_period_s = checked["control_period_s"]
        render_mode, planner = args["render_mode"], args["planner"]
        delay_steps, base_controller = args["delay_steps"], args["base_controller"]
        action_mode, plant, speed_limits = args["action_mode"], args["plant"], args["speed_limits"]

        self.base_controller = base_controller
        self.action_mode = action_mode
        self.randomization = make_randomization(args["randomization"], self.presets)
        spec = args["randomization"]
        self.randomization_name = spec if isinstance(spec, str) and spec in self.presets else None
        self.init = args["init"]
        self.init_error_rad = checked["init_error_rad"]
        self.laps = checked["laps"]
        self.kp, self.kd = checked["kp"], checked["kd"]
        self.gain_range = checked["gain_range"]
        self.residual_fraction = checked["residual_fraction"]
        self.path_error_scale_mm = checked["path_error_scale_mm"]
        self.effort_weight = checked["effort_weight"]
        self.gain_change_weight = checked["gain_change_weight"]
        self.path_error_limit_mm = checked["path_error_limit_mm"]
        self.render_mode = render_mode
        self._width, self._height = checked["width"], checked["height"]

        self.nominal = RobotParams.nominal()
        # The same reference, controller and loop as `irb140 simulate` (run_experiment).
        # `plan`: the planned motion (episode length, v1's lag); `reference`: what the
        # base controller follows, the plan at v1's `speed_scale` x its path speed.
        self.plan = make_reference(planner, self.nominal)
        self.reference = self.plan
        if self.version >= 1:
            self.speed_scale = checked["speed_scale"]
            self.lag_scale_mm = checked["lag_scale_mm"]
            self.termination_penalty = checked["termination_penalty"]
            if self.speed_scale != 1.0:
                self.reference = PathReference(
                    scaled_profile(self.plan.profile, self.speed_scale), self.plan.segments
                )
        self.profile = self.reference.profile
        self.circle = self.reference.joint_path.path
        if delay_steps is not None:
            MeasurementConfig(delay_steps=delay_steps)  # validates it
        self.delay_steps = delay_steps
        config = LoopConfig(
            control_period_s=control_period_s, plant=plant, speed_limits=speed_limits
        )
        self.controller_options = controller_options = args["controller_options"]
        self.controller = make_loop_controller(
            base_controller, self.reference, config, options=controller_options
        )
        self._controllers = {0: self.controller}  # by the sensors' delay_steps
        self.loop = ClosedLoop(self.controller, self.circle, self.nominal, config)
        self._center = np.array(self.circle.center_m, dtype=float)
        self._geometry = arm_geometry(self.nominal)
        self.dt = self.loop.period_s
        self._init_episode_length()
        self._init_rendering(
            args["camera_id"],
            args["camera_name"],
            args["default_camera_config"],
            args["render_shadows"],
        )
        if render_mode is not None:
            _check_image_size(self._width, self._height, self.loop.model)
        theta = np.linspace(-np.pi, np.pi, 2001)
        self._speed_scale = float(self.plan.profile.speed(theta).max())
        self._q_centre = 0.5 * (self.nominal.q_max_rad + self.nominal.q_min_rad)
        self._q_half = 0.5 * (self.nominal.q_max_rad - self.nominal.q_min_rad)

        self._uses_gains = action_mode in ("gains", "gains+residual")
        self._uses_residual = action_mode in ("residual", "gains+residual")
        n_action = 6 * self._uses_gains + 3 * self._uses_residual
        self.history_steps = checked["history_steps"] if self.version >= 1 else 0
        self.base_observation_size = 15 + (self.version >= 1) + n_action  # v1: the lag
        n_obs = self.base_observation_size + HISTORY_FRAME_SIZE * self.history_steps
        self.action_space = spaces.Box(-1.0, 1.0, (n_action,), dtype=np.float32)
        self.observation_space = spaces.Box(-np.inf, np.inf, (n_obs,), dtype=np.float32)
        self._previous_action = np.zeros(n_action)
        self._progress = Progress(self, 1) if self.version >= 1 else None
        self._history = History(1, self.history_steps) if self.history_steps else None
        self.plant_params = self.nominal
        self.sensors = MeasurementConfig()
        self._steps = 0
        self._reset_done = False
        self._episode_rng: np.random.Generator | None = None  # np_random at this episode's draw
        self._episode_actions: list[np.ndarray] = []  # the clipped actions since its reset

    # ------------------------------------------------------------------------ gym API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        # a NumPy integer as the batch takes it; a float or a bool refused (ValueError)
        super().reset(seed=None if seed is None else check_seed(seed))
        self._episode_rng = copy.deepcopy(self.np_random)
        self._episode_actions = []
        start = draw_start(self, self.np_random)
        self.plant_params, self.sensors = start["plant_params"], start["sensors"]
        self.loop.set_plant(self.plant_params, self.sensors, start["sensor_seed"])
        self._use_controller_for_sensors()
        self.loop.reset(start["q0"], start["qd0"], start["time0_s"], start["qdd0"])
        self._steps = 0
        self._reset_done = True
        self._previous_action[:] = 0.0
        if self._progress is not None:
            self._progress.reset(0, start["theta0"], self.loop.q)
        if self._history is not None:
            self._history.restart(0)
        return self._observe(), {**self._info(0.0), **start}

    def step(self, action):
        if not self._reset_done:
            raise ResetNeeded("call reset() before step() (the episode has no robot yet)")
        action = self._clip_action(action)
        kp, kd, residual, gain_change = actions_to_commands(
            self, action[None], self._previous_action[None], self.plant_params.tau_max_nm[None]
        )
        running = self.loop.step(kp[0], kd[0], None if residual is None else residual[0])
        self._steps += 1
        self._episode_actions.append(action)
        self._previous_action[:] = action
        path_error_mm = 1e3 * self.loop.path_error_m  # computed once, by the loop
        reason = self._termination_reason(running, path_error_mm)
        terminated = reason is not None
        truncated = False  # Gymnasium's TimeLimit truncates (see _init_episode_length)
        if self._steps == self.max_steps + 1:
            self._warn_past_episode_end()
        if self._progress is not None:
            self._progress.update(self.loop.q[None], np.array([self._steps]), np.array([True]))
        reward, terms = self._reward(action, gain_change[0], path_error_mm, terminated)
        info = {**self._info(path_error_mm), **terms, "kp": kp[0], "kd": kd[0]}
        if terminated:
            info["termination_reason"] = reason
        if self.render_mode == "human":
            self.render()
        return self._observe(pushed=True), reward, terminated, truncated, info

    # --------------------------------------------------------------- pickle and copy
    def __getstate__(self) -> dict[str, Any]:
        """What `pickle` and `copy.deepcopy` keep: the constructor's arguments (EzPickle)
        and the episode so far, as the random generator at its reset and the clipped
        actions (k, n) since. The simulation state itself is never copied: the compiled
        physics reaches each robot's MjData by address, so a copied MjData would still be
        stepped through the original's memory."""
        state = EzPickle.__getstate__(self)
        if self._reset_done:
            state["_episode"] = {
                "rng": self._episode_rng,
                "actions": [action.copy() for action in self._episode_actions],
                "np_random_seed": self._np_random_seed,
                "warned_past_end": self._warned_past_end,
            }
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        """A new env from the constructor's arguments that replays the episode (the same
        reset draw, the same actions): it continues bit-identically to the original
        (observations, rewards, infos). Costs the episode's steps so far (~1 ms each)."""
        state = dict(state)
        episode = state.pop("_episode", None)
        EzPickle.__setstate__(self, state)
        if episode is not None:
            self._replay(episode)

    def _replay(self, episode: dict[str, Any]) -> None:
        render_mode, self.render_mode = self.render_mode, None  # no frames while replaying
        try:
            self.np_random = copy.deepcopy(episode["rng"])
            self.reset()
            self._warned_past_end = True  # the original warned already, or will
            for action in episode["actions"]:
                self.step(action)
        finally:
            self.render_mode = render_mode
        self._np_random_seed = episode["np_random_seed"]
        self._warned_past_end = episode["warned_past_end"]

    # ----------------------------------------------------------------------- helpers
    def _clip_action(self, action) -> np.ndarray:
        return np.clip(check_action(action, self.action_space.shape), -1.0, 1.0)

    def gain_multipliers(self, actions: np.ndarray) -> np.ndarray:
        """The gain multipliers of clipped gain actions (..., 6) (v0: `gain_range ** a`;
        v1: the log scale of `gain_scale.gain_multipliers` over `gain_range`)."""
        if self.version == 0:
            return self.gain_range**actions
        return gain_multipliers(actions, *self.gain_range)

    def controller_for(self, delay_steps: int):
        """The controller `irb140 simulate` builds for sensors with `delay_steps` (0 or 1;
        a delay is known to it, see `make_loop_controller`)."""
        if delay_steps not in self._controllers:
            self._controllers[delay_steps] = make_loop_controller(
                self.base_controller,
                self.reference,
                replace(self.loop.config, measurement=MeasurementConfig(delay_steps=delay_steps)),
                options=self.controller_options,
            )
        return self._controllers[delay_steps]

    def _use_controller_for_sensors(self) -> None:
        """This episode's controller, in the loop before its reset resets it."""
        self.controller = self.loop.controller = self.controller_for(self.sensors.delay_steps)

    def _termination_reason(self, running: bool, path_error_mm: float) -> str | None:
        if not running:
            return f"diverged: {self.loop.stopped_reason}"
        if not np.isfinite(path_error_mm) or path_error_mm > self.path_error_limit_mm:
            return "path_error"
        q = self.loop.q
        if ((q <= self.plant_params.q_min_rad) | (q >= self.plant_params.q_max_rad)).any():
            return "joint_limit"
        return None

    def _reward(
        self, action: np.ndarray, gain_change: float, path_error_mm: float, terminated: bool
    ) -> tuple[float, dict[str, float]]:
        if not np.isfinite(path_error_mm):
            path_error_mm = 1e3 * self.loop.config.max_path_error_m
        if self.version == 0:
            terms = rewards(
                self,
                action[None],
                np.array([gain_change]),
                np.array([path_error_mm]),
                np.array([terminated]),
                np.array([min(self._steps, self.max_steps)]),  # no bonus past the end
                self.max_steps,
            )
        else:
            terms = rewards_v1(
                self,
                action[None],
                np.array([gain_change]),
                np.array([path_error_mm]),
                self._progress.lag_mm,
                np.array([terminated]),
            )
        reward = float(total_reward(self, terms)[0])
        return reward, {key: float(value[0]) for key, value in terms.items()}

    # ---------------------------------------------------------------- episode length
    def _init_episode_length(self) -> None:
        """`max_steps`: the episode in steps, ceil(laps x lap period / dt), for the
        TimeLimit that truncates it; and `metadata["render_fps"]` = round(1 / dt), so that
        a recorded video plays in real time."""
        self.max_steps = int(math.ceil(self.laps * self.plan.profile.period_s / self.dt - 1e-9))
        self.metadata = {**type(self).metadata, "render_fps": round(1.0 / self.dt)}
        self._warned_past_end = False

    def _warn_past_episode_end(self) -> None:
        if self._warned_past_end:
            return
        self._warned_past_end = True
        gym.logger.warn(
            f"CircleTrackingEnv stepped past its episode end: max_steps={self.max_steps} "
            f"(laps={self.laps}, dt={self.dt} s). gym.make(id, ...) truncates there; a bare "
            f"env needs TimeLimit(env, max_episode_steps={self.max_steps})."
        )

    def _observe(self, pushed: bool = False) -> np.ndarray:
        """The observation; `pushed`: after a step, which enters the history."""
        q_m, qd_m = self.loop.measured
        lag = None if self._progress is None else self._progress.lag_mm
        base = observations(self, q_m[None], qd_m[None], self._previous_action[None], lag)
        if self._history is None:
            return base[0]
        torque = self.loop.last_torque_nm[None] / self.plant_params.tau_max_nm[None]
        return self._history.observe(base, torque, np.array([pushed]))[0]

    def _info(self, path_error_mm: float) -> dict[str, Any]:
        theta, sync_error = path_state(self, self.loop.q[None])
        info = {} if self._progress is None else {"lag_mm": float(self._progress.lag_mm[0])}
        return {
            **info,
            "path_error_mm": path_error_mm,
            "sync_error": float(sync_error[0]),
            "theta": float(theta[0]),
            "lap": int(self.loop.time_s // self.profile.period_s),
            "time_s": self.loop.time_s,
            "torque_nm": self.loop.last_torque_nm.copy(),
            "torque_saturation": bool(self.loop.last_saturated),
            **self.controller.info(),
        }

    # ----------------------------------------------------------------------- render
    def _init_rendering(
        self,
        camera_id: int | None,
        camera_name: str | None,
        default_camera_config: dict[str, Any] | None,
        render_shadows: bool,
    ) -> None:
        """The camera as Gymnasium's MujocoEnv chooses it: `camera_name` or `camera_id`
        (-1 or None: the free camera, placed by `default_camera_config`)."""
        model = self.loop.model
        if camera_id is not None and camera_name is not None:
            raise ValueError(
                f"give camera_id or camera_name, not both (got {camera_id!r}, {camera_name!r})"
            )
        names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_CAMERA, i) for i in range(model.ncam)]
        if camera_name is not None:
            camera_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera_name)
            if camera_id < 0:
                raise ValueError(f"unknown camera_name {camera_name!r}; the model has {names}")
        camera_id = -1 if camera_id is None else camera_id
        if int(camera_id) != camera_id or not -1 <= camera_id < model.ncam:
            raise ValueError(
                f"camera_id must be -1 (free camera) or a model camera 0..{model.ncam - 1} "
                f"{names}, got {camera_id!r}"
            )
        config = dict(default_camera_config or {})
        unknown = sorted(set(config) - set(DEFAULT_CAMERA_CONFIG))
        if unknown:
            raise ValueError(
                f"unknown default_camera_config key(s) {unknown}; "
                f"allowed: {sorted(DEFAULT_CAMERA_CONFIG)}"
            )
        self.camera_id = int(camera_id)
        self.camera_config = {**DEFAULT_CAMERA_CONFIG, **config}
        self.render_shadows = bool(render_shadows)
        # The circle, drawn as line segments: unlit, no shadow, a few µs each.
        self._circle_points = self.circle.position(np.linspace(-np.pi, np.pi, _CIRCLE_SEGMENTS + 1))
        self._renderer = None
        self._viewer = None

    def _make_camera(self) -> mujoco.MjvCamera:
        camera = mujoco.MjvCamera()
        if self.camera_id >= 0:
            camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
            camera.fixedcamid = self.camera_id
            return camera
        camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        camera.fixedcamid = -1
        config = self.camera_config
        camera.lookat[:] = config["lookat"]
        camera.distance = float(config["distance"])
        camera.azimuth = float(config["azimuth"])
        camera.elevation = float(config["elevation"])
        return camera

    def render(self):
        """`"rgb_array"`: a (height, width, 3) uint8 image of the arm and the circle;
        `"human"`: the passive MuJoCo viewer."""
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode=...")
            return None
        if self.render_mode == "rgb_array":
            if self._renderer is None:
                self._renderer = _opengl(
                    mujoco.Renderer, self.loop.model, self._height, self._width
                )
                self._camera = self._make_camera()
            self._renderer.update_scene(self.loop.data, self._camera)
            scene = self._renderer.scene
            scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = self.render_shadows
            self._draw_circle(scene)
            return self._renderer.render()
        from mujoco import viewer

        if self._viewer is None:
            self._viewer = _opengl(viewer.launch_passive, self.loop.model, self.loop.data)
        with self._viewer.lock():
            self._viewer.user_scn.ngeom = 0
            self._draw_circle(self._viewer.user_scn)
        self._viewer.sync()
        return None

    def _draw_circle(self, scene: mujoco.MjvScene) -> None:
        points = self._circle_points
        for start, end in zip(points[:-1], points[1:], strict=True):
            if scene.ngeom >= scene.maxgeom:
                break
            geom = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(
                geom,
                mujoco.mjtGeom.mjGEOM_LINE,
                np.zeros(3),
                np.zeros(3),
                np.zeros(9),
                _CIRCLE_RGBA,
            )
            mujoco.mjv_connector(
                geom, mujoco.mjtGeom.mjGEOM_LINE, _CIRCLE_LINE_WIDTH_PX, start, end
            )
            scene.ngeom += 1

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None


_OPENGL_FAILURES: dict[str, str] = {}
"""The message of each OpenGL initialisation (by `make`'s name) that failed in this
process: MUJOCO_GL is read once, at `import mujoco`, so a retry cannot succeed, and
retrying GLFW after its failure aborts the interpreter (SIGABRT in libc++)."""


def _opengl(make, *args):
    """`make(*args)` (a renderer or a viewer); a missing OpenGL context becomes one
    RuntimeError that says which `MUJOCO_GL` values to try, raised again without a
    retry at every later call in this process (any env)."""
    key = getattr(make, "__qualname__", repr(make))
    if key in _OPENGL_FAILURES:
        raise RuntimeError(_OPENGL_FAILURES[key])
    try:
        return make(*args)
    except ValueError:  # a bad argument, not a missing context
        raise
    except Exception as error:  # mujoco.FatalError, a GLFW or PyOpenGL error
        backend = os.environ.get("MUJOCO_GL") or "unset (glfw)"
        message = (
            f"rendering needs an OpenGL context and MUJOCO_GL={backend} gave none "
            f"({type(error).__name__}: {error}); set MUJOCO_GL before starting Python to "
            "egl (headless), osmesa (headless, CPU, needs libosmesa6) or glfw (a display)"
        )
        _OPENGL_FAILURES[key] = message
        raise RuntimeError(message) from error


def _check_image_size(width: int, height: int, model: mujoco.MjModel) -> None:
    buffer = (model.vis.global_.offwidth, model.vis.global_.offheight)
    if width > buffer[0] or height > buffer[1]:
        raise ValueError(
            f"width x height must fit the model's offscreen buffer {buffer[0]} x {buffer[1]}, "
            f"got {width} x {height}"
        )


MAX_GAIN = 1e8
"""Bound on kp · gain_range [N m/rad] and kd · gain_range [N m s/rad]: at 1e8 N m/rad one
microradian of error already asks for more than every torque limit (<= 400 N m)."""
MAX_IMAGE_SIZE = 8192
MAX_CONTROL_PERIOD_S = 0.1
MAX_HISTORY_STEPS = 64
"""Bound on v1's `history_steps`: 64 frames are 0.26 s, 30 % of a lap."""
"""25 x the IRC5's 4 ms, an eighth of the lap: a step longer than that only costs time."""


def _check_arguments(version: int, **args: Any) -> dict[str, Any]:
    """The constructor's arguments of env `version` checked (see the class docstrings
    for what each means): the numbers as floats / ints, kp and kd as (3,) arrays, v1's
    gain_range as (low, high). Raises ValueError naming the first bad argument."""
    check_choice("base_controller", args["base_controller"], BASE_CONTROLLERS)
    check_choice("action_mode", args["action_mode"], ACTION_MODES)
    check_choice("init", args["init"], INITS)
    check_choice("planner", args["planner"], PLANNERS)
    if args["render_mode"] is not None:
        check_choice("render_mode", args["render_mode"], CircleTrackingEnv.metadata["render_modes"])
    checked = {
        "laps": check_integer("laps", args["laps"], low=1),
        "init_error_rad": check_real("init_error_rad", args["init_error_rad"], 0.0, unit="rad"),
        "kp": check_gains("kp", args["kp"], unit="N m/rad"),
        "kd": check_gains("kd", args["kd"], unit="N m s/rad"),
        "gain_range": check_real("gain_range", args["gain_range"], 1.0)
        if version == 0
        else check_gain_range(args["gain_range"]),
        "residual_fraction": check_real("residual_fraction", args["residual_fraction"], 0.0, 1.0),
        "effort_weight": check_real("effort_weight", args["effort_weight"], 0.0),
        "gain_change_weight": check_real("gain_change_weight", args["gain_change_weight"], 0.0),
        "path_error_scale_mm": check_real(
            "path_error_scale_mm", args["path_error_scale_mm"], 0.0, strict_low=True, unit="mm"
        ),
        "path_error_limit_mm": check_real(
            "path_error_limit_mm", args["path_error_limit_mm"], 0.0, strict_low=True, unit="mm"
        ),
        "control_period_s": check_real(
            "control_period_s",
            args["control_period_s"],
            0.0,
            MAX_CONTROL_PERIOD_S,
            strict_low=True,
            unit="s",
        ),
        "width": check_integer("width", args["width"], 1, MAX_IMAGE_SIZE),
        "height": check_integer("height", args["height"], 1, MAX_IMAGE_SIZE),
    }
    check_choice("plant", args["plant"], PLANTS)
    if args["speed_limits"] is not None and not isinstance(args["speed_limits"], bool | np.bool_):
        raise ValueError(f"speed_limits must be True, False or None, got {args['speed_limits']!r}")
    if args["delay_steps"] is not None:
        check_integer("delay_steps", args["delay_steps"], min(DELAY_STEPS), max(DELAY_STEPS))
    if args["camera_id"] is not None:
        check_integer("camera_id", args["camera_id"], low=-1)
    for name in ("camera_name",):
        if args[name] is not None and not isinstance(args[name], str):
            raise ValueError(f"{name} must be a string or None, got {args[name]!r}")
    if args["default_camera_config"] is not None and not isinstance(
        args["default_camera_config"], dict
    ):
        raise ValueError(
            f"default_camera_config must be a dict or None, got {args['default_camera_config']!r}"
        )
    if not isinstance(args["render_shadows"], bool | np.bool_):
        raise ValueError(f"render_shadows must be True or False, got {args['render_shadows']!r}")
    high = checked["gain_range"] if version == 0 else checked["gain_range"][1]
    for gain in ("kp", "kd"):
        base = float(checked[gain].max())
        largest = base * high
        if largest > MAX_GAIN:
            factor = "gain_range" if version == 0 else "gain_range[1]"
            raise ValueError(
                f"{gain} * {factor} must be <= {MAX_GAIN:g}, got {base:g} * {high:g} = {largest:g}"
            )
    if version >= 1:
        checked.update(_check_v1_arguments(checked, **args))
    return checked


def _check_v1_arguments(checked: dict[str, Any], **args: Any) -> dict[str, Any]:
    """v1's own arguments (see `CircleTrackingEnvV1`)."""
    v1 = {
        "speed_scale": check_real("speed_scale", args["speed_scale"], 0.0, 1.0, strict_low=True),
        "lag_scale_mm": check_real(
            "lag_scale_mm", args["lag_scale_mm"], 0.0, strict_low=True, unit="mm"
        ),
        "termination_penalty": check_real("termination_penalty", args["termination_penalty"], 0.0),
        "history_steps": check_integer(
            "history_steps", args["history_steps"], 0, MAX_HISTORY_STEPS
        ),
    }
    # The effort and gain-change penalties scale the tracking quality by
    # 1 - effort - gain_change, which must stay >= 0 (a step's reward is never negative).
    total = checked["effort_weight"] + checked["gain_change_weight"]
    if total > 1.0:
        raise ValueError(
            f"effort_weight + gain_change_weight must be <= 1 in v1, got "
            f"{checked['effort_weight']:g} + {checked['gain_change_weight']:g} = {total:g}"
        )
    return v1
