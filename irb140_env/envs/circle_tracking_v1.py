"""`IRB140/CircleTracking-v1`: the circle-tracking benchmark on the realistic plant."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..control.base import PAPER_KD, PAPER_KP
from ..sim.loop import DEFAULT_CONTROL_PERIOD_S
from .arguments import MAX_HISTORY_STEPS, check_bounded_reward
from .gain_scale import DEFAULT_GAIN_RANGE_V1, gain_multipliers
from .randomization import PRESETS_V1, Randomization
from .single import CircleTrackingBase, constructor_arguments
from .validation import check_gain_range, check_integer, check_real
from .version import EnvVersion

__all__ = ["CircleTrackingEnvV1", "V1"]


class V1(EnvVersion):
    """v1's rules: the v1 presets (25 draws a robot), log-scale gains over (lo, hi), the
    lag behind the plan observed and rewarded, the bounded reward
    path x lag x (1 + effort + gain_change) + termination."""

    number = 1
    presets = PRESETS_V1
    tuning_presets = ("nominal", "paper", "wide", "industrial")
    fallback_preset = "industrial"
    extended_sampling = True
    tracks_progress = True

    def check_arguments(self, checked: dict[str, Any], args: dict[str, Any]) -> dict[str, Any]:
        check_bounded_reward(checked, "v1")
        return {
            "gain_range": check_gain_range(args["gain_range"]),
            "speed_scale": check_real(
                "speed_scale", args["speed_scale"], 0.0, 1.0, strict_low=True
            ),
            "lag_scale_mm": check_real(
                "lag_scale_mm", args["lag_scale_mm"], 0.0, strict_low=True, unit="mm"
            ),
            "termination_penalty": check_real(
                "termination_penalty", args["termination_penalty"], 0.0
            ),
            "history_steps": check_integer(
                "history_steps", args["history_steps"], 0, MAX_HISTORY_STEPS
            ),
        }

    def gain_multipliers(self, actions: np.ndarray, gain_range: Any) -> np.ndarray:
        return gain_multipliers(actions, *gain_range)

    def rewards(
        self, task, actions, gain_change, path_error_mm, terminated, steps, max_steps, lag_mm
    ):
        return {
            "reward_path": 1.0 / (1.0 + path_error_mm / task.path_error_scale_mm),
            "reward_lag": 1.0 / (1.0 + np.abs(lag_mm) / task.lag_scale_mm),
            "reward_effort": -task.effort_weight
            * np.einsum("ij,ij->i", actions, actions)
            / actions.shape[1],
            # gain_change: the mean squared change of the gain actions, in [0, 2**2]
            "reward_gain_change": -task.gain_change_weight * gain_change / 4.0,
            "reward_termination": np.where(terminated, -task.termination_penalty, 0.0),
        }

    def total_reward(self, terms: dict[str, np.ndarray]) -> np.ndarray:
        quality = terms["reward_path"] * terms["reward_lag"]
        calm = 1.0 + terms["reward_effort"] + terms["reward_gain_change"]
        return quality * calm + terms["reward_termination"]


class CircleTrackingEnvV1(CircleTrackingBase):
    r"""
    ## Description

    The task of `CircleTracking-v0` (the ABB IRB 140, axes 1-3, drives its flange around
    the paper's circle, r = 0.2 m, along the time-optimal profile, lap 0.8508 s, under a
    base controller inside `step()`) on the realistic plant: the flexible-joint plant
    (motor, gear spring and damper, link per axis) with the drives' speed limits,
    quantised motor-side encoders and a computational delay of one sample or more (the
    v1 presets). The agent schedules the base controller's gains and/or adds residual
    joint torques; the zero action is the base controller unchanged. One step is one
    control period `dt` = `control_period_s` (4 ms); the physics runs at 1 ms inside.

    ## Action Space

    `Box(-1, 1, (n,), float32)`; values outside [-1, 1] are clipped; NaN or inf raise
    `ValueError`. With `gain_range` = (lo, hi) (default (1/16, 64)):

    | mode | index | meaning | scaling |
    |---|---|---|---|
    | `"gains"` | 0-2 | Kp multiplier, joints 1-3 | m(a) = hi^a for a >= 0, lo^(-a) for a < 0 |
    | `"gains"` | 3-5 | Kd multiplier, joints 1-3 | m(a), the same |
    | `"residual"` | 0-2 | residual torque, joints 1-3 | `a * residual_fraction * tau_max` (±20 %) |
    | `"gains+residual"` | 0-5, 6-8 | both of the above | |

    The gain scale is logarithmic on each side of zero (`envs.gain_scale`): a = 0 is the
    base gains `kp`, `kd` exactly (scalars or one value per joint), a = -1 is lo x, +1
    is hi x, and ln m is linear in a between. `gain_scale.gain_actions` inverts it.

    ## Observation Space

    `Box(-inf, inf, (16 + n,), float32)`: v0's 15 entries, then the lag, then the
    previous action:

    | index | observation | unit / scale |
    |---|---|---|
    | 0, 1 | sin θ, cos θ with θ = Pr(q) the projected path position (eq. 6) | - |
    | 2 | reference path speed h(θ) / max h of the plan | - |
    | 3-5 | sync error y = q − Φ(θ) (eq. 14) | rad / 5e-3 |
    | 6-8 | ẏ = q̇ − Φ′(θ) h(θ) | rad/s / 5e-2 |
    | 9-11 | joint position, (q − centre of range) / half range | - |
    | 12-14 | joint velocity q̇ / q̇_max | - |
    | 15 | lag behind the planned progress (`info["lag_mm"]`) | mm / 100 |
    | 16 ... | the previous (clipped) action | - |

    Positions and velocities are the measured ones (motor-side encoders / N on the
    flexible plant, quantised, noisy as randomised). The lag is the true flange's; it is
    observed because the reward depends on it (without it the reward would not be a
    function of the observation). Size: 22 (gains), 19 (residual), 25 (gains+residual).

    With `history_steps` = k > 0, 9 k entries follow: the last k frames, newest (the
    current step) first, each (y / 5e-3 rad, ẏ / 5e-2 rad/s, applied torque / τ_max),
    so that a feed-forward policy sees how the robot answers its torques (how heavy,
    how soft, how late it is). At an episode's start every frame is the first state's
    with zero torque. Size: 22 + 9 k (gains).

    ## Rewards

    `reward = reward_path · reward_lag · (1 + reward_effort + reward_gain_change) +
    reward_termination`, each term in `info`:

    | term | value | range |
    |---|---|---|
    | `reward_path` | 1 / (1 + e / `path_error_scale_mm`) | (0, 1] |
    | `reward_lag` | 1 / (1 + abs(lag) / `lag_scale_mm`) | (0, 1] |
    | `reward_effort` | −`effort_weight` · mean(a²) | [−weight, 0] |
    | `reward_gain_change` | −`gain_change_weight` · mean((Δa_gains / 2)²) | [−weight, 0] |
    | `reward_termination` | −`termination_penalty` on a terminating step | [−penalty, 0] |

    e: the true flange's path error after the step [mm]; Δa_gains: the change of the gain
    actions from the previous step (each in [-2, 2]).
    lag = r (θ_plan(t) − θ(t)) [mm], the arc length by which the flange's progress θ(t)
    (unwrapped, true links) trails the plan's θ_plan(t) = θ*(t0 + t) − θ*(t0) + θ0 at
    its planned, unscaled speed (negative: ahead of the plan, penalised the same).

    Bounds: with `effort_weight + gain_change_weight <= 1` (checked), every step's
    reward lies in [0, 1], the terminating step's in [−`termination_penalty`, 1].

    Why this shape. (1) Slowing down must not pay: the orbital law does not hold the
    clock, and a slower lap is an easier one, so v0's reward (path error alone) let a
    policy buy accuracy with time. Here a steady speed deficit makes the lag grow
    without bound, and the lag factor falls as 1 / lag: driving 5 % slower than the
    plan (`speed_scale=0.95`) scores lower than at plan speed with the same policy
    (tested): on 20 "paper" robots at the zero action, a return of 16.5 against 26.8
    (−38 %) at the same RMS path error (29.3 against 29.1 mm). (2) Ending early must
    never pay,
    with a bounded penalty: every step's reward is >= 0, so a termination forfeits
    whatever the remaining steps would have earned, and costs `termination_penalty`
    (default 1, one perfect step) on top, also in the last steps. (v0 charged the
    remaining steps x 100 at once: up to −64 000 in one step.) (3) The qualities
    1 / (1 + x) are never flat: far from the path they fall as 1 / e, so halving a
    large error doubles the reward, at 25 mm as at 2 mm; near it they saturate at 1
    below the scale (1 mm: the paper's 1.1 mm on the real robot, ABB's ISO path
    accuracy 0.67 mm). (4) The product asks for both at once: a robot on the path but
    late, or on time but off the path, earns little. The effort and gain-change terms
    discount the quality by at most their weights.

    ## Starting State

    As v0: a plant and sensors drawn from `randomization` at every reset (the v1
    presets, a fixed 25 uniform draws per robot), θ0 uniform over the lap, on the orbit
    of the base controller's reference (`init="orbit"`) or off it by up to
    ±`init_error_rad` (`"perturbed"`).

    ## Episode End

    - Truncation by Gymnasium's `TimeLimit` at `max_steps` = ceil(`laps` x planned lap
      period / `dt`): 639 by default (3 laps at 4 ms), applied by every registered v1
      id's entry point at the env's own `max_steps`, so `gym.make(id, laps=5)` and
      `gym.make_vec(id, n, laps=5)` end at 1 064 steps (the planned lap counts, whatever
      `speed_scale`). The env itself never truncates.
    - Termination (`info["termination_reason"]`): path error above
      `path_error_limit_mm` ("path_error"), a joint at its position limit
      ("joint_limit"), or a divergent simulation ("diverged: ...").

    ## Arguments

    | argument | default | meaning |
    |---|---|---|
    | `base_controller` | `"orbital"` | `"orbital"` (eq. 16), `"pdplus"` (eq. 11), |
    |   |   | `"computed-torque"`, `"orbital-computed-torque"`, `"pid"`, `"orbital-pid"`, |
    |   |   | `"adaptive"`, `"orbital-adaptive"` (README, controllers) |
    | `action_mode` | `"gains"` | `"gains"`, `"residual"` or `"gains+residual"` |
    | `randomization` | `"paper"` | a v1 preset (below), a mixture ("paper+wide+industrial" |
    |   |   | or {"mixture": {preset: weight}}), a dict of ranges or a `Randomization` |
    | `init` | `"orbit"` | `"orbit"` or `"perturbed"` |
    | `init_error_rad` | 0.01 | joint error bound for `init="perturbed"` [rad] |
    | `laps` | 3 | episode length in planned laps |
    | `planner` | `"topp"` | velocity profile: `"topp"`, `"bezier"`, `"velocity-bound"` |
    | `kp`, `kd` | 250, 50 | the base gains [N m/rad, N m s/rad]: one number or 3 per joint |
    | `gain_range` | (1/16, 64) | (lo, hi) gain multipliers, 0 < lo <= 1 <= hi; g: (1/g, g) |
    | `residual_fraction` | 0.2 | residual torque bound, fraction of the torque limits |
    | `path_error_scale_mm` | 1.0 | path error at which `reward_path` = 1/2 [mm] |
    | `lag_scale_mm` | 10.0 | lag at which `reward_lag` = 1/2 [mm] (7 ms at the mean |
    |   |   | flange speed of the plan, 1.48 m/s) |
    | `effort_weight` | 0.01 | weight of the action penalty |
    | `gain_change_weight` | 0.01 | weight of the gain-change penalty |
    | `termination_penalty` | 1.0 | penalty of the terminating step, >= 0 |
    | `path_error_limit_mm` | 100.0 | termination bound [mm] |
    | `speed_scale` | 1.0 | fraction (0, 1] of the planned path speed that the base |
    |   |   | controller's reference asks for (the lag still measures the plan's) |
    | `control_period_s` | 0.004 | control period = `dt` [s] |
    | `plant` | `"flexible"` | `"flexible"` (motor + gear + link, motor-side encoders) or |
    |   |   | `"rigid"` (the paper's; link encoders, unquantised) |
    | `speed_limits` | None | the drives' speed clamp: None = on for flexible, off for rigid |
    | `delay_steps` | None | computational delay 0, 1 or 2 samples (None: the preset's) |
    | `controller_options` | None | the base controller's extra settings (as v0's) |
    | `history_steps` | 0 | frames of sync error and torque history in the observation |
    |   |   | (0 to 64; above) |
    | `render_mode`, `width`, `height`, `camera_id`, `camera_name`, | as v0 | |
    | `default_camera_config`, `render_shadows` |   | `metadata["render_fps"]` = round(1 / `dt`) |

    Presets (`randomization.PRESETS_V1`; a v0 name resolves to v0's table only in v0):

    | preset | ranges (uniform; delay in samples) |
    |---|---|
    | `"nominal"` | no variation; delay 1 |
    | `"paper"` | link-3 mass and COM ×[0.9, 1.1]; delay 1 |
    | `"wide"` | link masses and COMs ×[0.8, 1.2], payload 0–6 kg, friction ×[0.5, 1.5], |
    |   | armature ×[0.8, 1.2], noise σ <= 2e-5 rad; delay 1 |
    | `"industrial"` | payload 0–6 kg, COM x, y ±0.03 m, z 0–0.10 m; link masses ×[0.85, 1.15], |
    |   | gear stiffness ×[0.7, 1.3], friction ×[0.5, 1.5], noise σ <= 2e-5 rad; delay 1–2 |
    | `"held-out"` | payload 6–8 kg, COM x, y ±0.05 m, z 0.10–0.15 m; gear stiffness |
    |   | ×[0.5, 0.7], friction ×[1.5, 2]; masses, noise, delay as industrial. Evaluation only |

    ## Version History

    - v1: the realistic plant by default (flexible joints, drive speed limits, quantised
      motor-side encoders, a delay of at least one sample through the v1 presets;
      `plant="rigid"` remains), since tuned on the rigid, delay-free plant a policy or
      gain meets none of the effects that bound the gains of a real arm. The gain
      actions on a log scale over 1/16x-64x (v0: 1/4x-4x, where the best constant gains
      of several robots sat at the cap), the zero action still the base gains, which may
      now be per joint. The bounded reward above, with a lag term against the plan
      (v0: −path error per step, nothing against lagging, −(remaining steps) x 100 on a
      termination); the lag in the observation. The v1 presets (`nominal`, `paper`,
      `wide`, `industrial`, `held-out`). `speed_scale`. The same episode length (639 steps
      by default) as v0.
    - v0: see `CircleTrackingEnv` (unchanged, still registered).
    """

    version_spec = V1()
    version = 1
    presets: dict[str, Randomization] = PRESETS_V1

    def __init__(
        self,
        base_controller: str = "orbital",
        action_mode: str = "gains",
        randomization: str | dict | Randomization = "paper",
        init: str = "orbit",
        init_error_rad: float = 0.01,
        laps: int = 3,
        planner: str = "topp",
        kp: float | tuple[float, float, float] = PAPER_KP,
        kd: float | tuple[float, float, float] = PAPER_KD,
        gain_range: float | tuple[float, float] = DEFAULT_GAIN_RANGE_V1,
        residual_fraction: float = 0.2,
        path_error_scale_mm: float = 1.0,
        lag_scale_mm: float = 10.0,
        effort_weight: float = 0.01,
        gain_change_weight: float = 0.01,
        termination_penalty: float = 1.0,
        path_error_limit_mm: float = 100.0,
        speed_scale: float = 1.0,
        control_period_s: float = DEFAULT_CONTROL_PERIOD_S,
        render_mode: str | None = None,
        width: int = 480,
        height: int = 360,
        camera_id: int | None = None,
        camera_name: str | None = None,
        default_camera_config: dict[str, Any] | None = None,
        render_shadows: bool = False,
        plant: str = "flexible",
        speed_limits: bool | None = None,
        delay_steps: int | None = None,
        controller_options: dict | None = None,
        history_steps: int = 0,
    ) -> None:
        self._build(constructor_arguments(locals()))
