"""`IRB140/CircleTracking-v0`: the IRB 140 driving the paper's circle at the time-optimal
speed under orbital PD+ (or PD+), with actions that schedule its gains and/or add
torques. Frozen: v0's rules (`V0`) and its env class (`CircleTrackingEnv`)."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..control.base import PAPER_KD, PAPER_KP
from ..sim.loop import DEFAULT_CONTROL_PERIOD_S
from .arguments import ACTION_MODES, BASE_CONTROLLERS, INITS
from .randomization import PRESETS, Randomization
from .rendering import DEFAULT_CAMERA_CONFIG
from .single import CircleTrackingBase, constructor_arguments
from .validation import check_real
from .version import EnvVersion

__all__ = [
    "CircleTrackingEnv",
    "V0",
    "ACTION_MODES",
    "INITS",
    "BASE_CONTROLLERS",
    "DEFAULT_CAMERA_CONFIG",
    "DEFAULT_MAX_EPISODE_STEPS",
]

# The default episode length: 3 laps of the time-optimal lap (0.8508 s) at 4 ms,
# ceil(3 * 0.8508 / 0.004) = 639 (tested equal to `CircleTrackingEnv().max_steps`).
DEFAULT_MAX_EPISODE_STEPS = 639


class V0(EnvVersion):
    """v0's rules: the paper's presets, gain multipliers `gain_range ** a`, the reward
    −path error per step (and the remaining steps' worst case on a termination)."""

    number = 0
    presets = PRESETS
    tuning_presets = ("paper", "wide")
    fallback_preset = "wide"

    def check_arguments(self, checked: dict[str, Any], args: dict[str, Any]) -> dict[str, Any]:
        return {
            "gain_range": check_real("gain_range", args["gain_range"], 1.0),
            "speed_scale": 1.0,
            "lag_scale_mm": None,
            "termination_penalty": None,
            "history_steps": 0,
        }

    def gain_multipliers(self, actions: np.ndarray, gain_range: Any) -> np.ndarray:
        return gain_range**actions

    def rewards(
        self, task, actions, gain_change, path_error_mm, terminated, steps, max_steps, lag_mm
    ):
        termination = np.where(
            terminated,
            -(max_steps - steps) * task.path_error_limit_mm / task.path_error_scale_mm,
            0.0,
        )
        return {
            "reward_path": -path_error_mm / task.path_error_scale_mm,
            "reward_effort": -task.effort_weight
            * np.einsum("ij,ij->i", actions, actions)
            / actions.shape[1],
            "reward_gain_change": -task.gain_change_weight * gain_change,
            "reward_termination": termination,
        }

    def total_reward(self, terms: dict[str, np.ndarray]) -> np.ndarray:
        reward = terms["reward_path"] + terms["reward_effort"] + terms["reward_gain_change"]
        return reward + terms["reward_termination"]


class CircleTrackingEnv(CircleTrackingBase):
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

    version_spec = V0()
    version = 0
    presets: dict[str, Randomization] = PRESETS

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
        self._build(constructor_arguments(locals()))
