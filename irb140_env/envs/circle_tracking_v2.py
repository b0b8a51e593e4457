"""`IRB140/CircleTracking-v2`: the circle-tracking benchmark on the realistic plant with a
lap the arm can drive, encoder-derived velocity, feasible presets and the benchmark's
configuration as its defaults. Frozen: v2's rules (`V2`) and its env class."""

from __future__ import annotations

from typing import Any

from ..control.reference import PathReference, make_reference
from ..planning import PLAN_V2
from ..robot.params import RobotParams
from ..sim.loop import DEFAULT_CONTROL_PERIOD_S
from .circle_tracking_v1 import V1
from .feasibility import plan_reference
from .randomization import PRESETS_V2, Randomization
from .score import SCORE_V2
from .single import CircleTrackingBase, constructor_arguments

__all__ = ["CircleTrackingEnvV2", "V2", "KP_V2", "KD_V2", "OPTIONS_V2", "RANDOMIZATION_V2"]

# The benchmark's base controller: spong-adaptive with the values tuned for it on the v1
# `industrial` training robots (irb140_agents/configs/baselines_v1.yaml, 16 robots x 3 laps,
# CMA-ES), rounded to 6 significant digits. Fixed for v2: a later tuning on v2 is a
# baseline of its own, not a change of these defaults.
DEFAULT_BASE_CONTROLLER = "spong-adaptive"
KP_V2 = (3019.70, 3806.55, 3130.39)
"""Base Kp per joint [N m/rad]."""
KD_V2 = (13.1319, 25.6823, 3.13963)
"""Base Kd per joint [N m s/rad]."""
OPTIONS_V2: dict[str, Any] = {
    "ki": (0.241688, 14.3034, 69.6306),
    "smoothing_s": 0.00486863,
    "adaptation_rate": 1.0,
}
"""The default base controller's options: integral gain per joint [N m/(rad s)], the
timing law's smoothing [s], the adaptation rate [1/s] (what `controller_options=None`
gives spong-adaptive; another base controller gets its own defaults)."""
RANDOMIZATION_V2: dict[str, Any] = {"mixture": {"paper": 2.0, "wide": 1.0, "industrial": 1.0}}
"""The training robots of the shipped agents: paper, wide and industrial, 2:1:1."""


class V2(V1):
    """v2's rules: v1's (arguments, gain scale, lag, reward) with the v2 presets, the lap
    planned by `planning.PLAN_V2` and the v2 score."""

    number = 2
    presets = PRESETS_V2
    score_rule = SCORE_V2

    def controller_options(self, base_controller: str, options: dict | None) -> dict | None:
        if options is None and base_controller == DEFAULT_BASE_CONTROLLER:
            return dict(OPTIONS_V2)
        return options

    def plan(self, planner: str, nominal: RobotParams) -> PathReference:
        if planner == "topp":
            return plan_reference(PLAN_V2, nominal)
        return make_reference(planner, nominal)


class CircleTrackingEnvV2(CircleTrackingBase):
    r"""
    ## Description

    The task of `CircleTracking-v1` (the ABB IRB 140, axes 1-3, drives its flange around
    the paper's circle, r = 0.2 m, on the flexible-joint plant with the drives' speed
    limits, quantised motor-side encoders and a computational delay, under a base
    controller inside `step()`) with three changes that make it a fair benchmark:

    - the lap is planned for the arm the presets draw: time-optimal for the nominal arm
      carrying ABB's rated 6 kg payload (COM 0.10 m along the tool), within 78 % of the
      torque limits and 3 % below the joint speed limits, so the drives keep room to
      outrun the links (`planning.PLAN_V2`: lap 0.9030 s, +6.1 % on v1's);
    - velocities come from the encoders as a drive computes them: the backward
      difference of the quantised angle, low-passed at 100 Hz (v1: the exact rotor speed);
    - every preset's robots can drive the lap (>= 95 % of the draws within 90 % of the
      torque limits and 99 % of the speed clamp, `irb140_agents/pretrained/feasibility_v2.json`),
      and `held-out` stays inside the arm's rated payload.

    With no arguments the env is the benchmark's configuration: the base controller is
    Spong's flexible-joint feed-forward with online adaptation (`spong-adaptive`, the
    strongest analytic baseline) at the gains tuned for it on v1's `industrial` robots,
    the robots are a 2:1:1 mixture of `paper`, `wide` and `industrial`, the observation
    carries the last 8 frames of sync error and torque, the reward's path scale is 5 mm
    and the gain actions span 1/4x-4x. The agent schedules the base controller's gains
    and/or adds residual joint torques; the zero action is the base controller
    unchanged. One step is one control period `dt` = `control_period_s` (4 ms); the
    physics runs at 1 ms inside. Episodes are scored by the benchmark's v2 score
    (`envs.score.SCORE_V2`: RMS path error, the speed rule, termination, and a charge on
    torque chatter above 0.25 of τ_max per step).

    ## Action Space

    `Box(-1, 1, (n,), float32)`; values outside [-1, 1] are clipped; NaN or inf raise
    `ValueError`. With `gain_range` = (lo, hi) (default (1/4, 4)):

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
    flexible plant, quantised, noisy as randomised; velocities differentiated from them
    and low-passed at 100 Hz). The lag is the true flange's; it is
    observed because the reward depends on it (without it the reward would not be a
    function of the observation). Size: 22 (gains), 19 (residual), 25 (gains+residual).

    With `history_steps` = k > 0, 9 k entries follow: the last k frames, newest (the
    current step) first, each (y / 5e-3 rad, ẏ / 5e-2 rad/s, applied torque / τ_max),
    so that a feed-forward policy sees how the robot answers its torques (how heavy,
    how soft, how late it is). At an episode's start every frame is the first state's
    with zero torque. Size: 22 + 9 k (gains); 94 with the default k = 8.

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

    As v1: a plant and sensors drawn from `randomization` at every reset (the v2
    presets, a fixed 25 uniform draws per robot), θ0 uniform over the lap, on the orbit
    of the base controller's reference (`init="orbit"`) or off it by up to
    ±`init_error_rad` (`"perturbed"`).

    ## Episode End

    - Truncation by Gymnasium's `TimeLimit` at `max_steps` = ceil(`laps` x planned lap
      period / `dt`): 678 by default (3 laps of 0.9030 s at 4 ms), applied by every
      registered v2 id's entry point at the env's own `max_steps`, so `gym.make(id,
      laps=5)` and `gym.make_vec(id, n, laps=5)` end at 1 129 steps (the planned lap
      counts, whatever `speed_scale`). The env itself never truncates.
    - Termination (`info["termination_reason"]`): path error above
      `path_error_limit_mm` ("path_error"), a joint at its position limit
      ("joint_limit"), or a divergent simulation ("diverged: ...").

    ## Arguments

    | argument | default | meaning |
    |---|---|---|
    | `base_controller` | `"spong-adaptive"` | any controller of `control.factory` |
    |   |   | (`"orbital"`, `"pdplus"`, `"computed-torque"`, `"pid"`, `"adaptive"`, |
    |   |   | `"spong"`, `"spong-adaptive"`, ...; README, controllers) |
    | `action_mode` | `"gains"` | `"gains"`, `"residual"` or `"gains+residual"` |
    | `randomization` | 2:1:1 | {"mixture": {"paper": 2, "wide": 1, "industrial": 1}}; a |
    |   |   | v2 preset (below), a mixture ("paper+wide" or {"mixture": {preset: weight}}), |
    |   |   | a dict of ranges or a `Randomization` |
    | `init` | `"orbit"` | `"orbit"` or `"perturbed"` |
    | `init_error_rad` | 0.01 | joint error bound for `init="perturbed"` [rad] |
    | `laps` | 3 | episode length in planned laps |
    | `planner` | `"topp"` | velocity profile: `"topp"` (the v2 lap above), `"bezier"`, |
    |   |   | `"velocity-bound"` |
    | `kp`, `kd` | `KP_V2`, `KD_V2` | the base gains [N m/rad, N m s/rad]: one number or 3 per |
    |   |   | joint (default: spong-adaptive's tuning on v1 `industrial`, module constants) |
    | `gain_range` | (1/4, 4) | (lo, hi) gain multipliers, 0 < lo <= 1 <= hi; g: (1/g, g) |
    | `residual_fraction` | 0.2 | residual torque bound, fraction of the torque limits |
    | `path_error_scale_mm` | 5.0 | path error at which `reward_path` = 1/2 [mm] |
    | `lag_scale_mm` | 10.0 | lag at which `reward_lag` = 1/2 [mm] (7 ms at the mean |
    |   |   | flange speed of the v2 plan, 1.39 m/s) |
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
    | `controller_options` | None | the base controller's extra settings; None: for |
    |   |   | spong-adaptive its tuned ki, smoothing_s, adaptation_rate (`OPTIONS_V2`), |
    |   |   | for another controller its own defaults |
    | `history_steps` | 8 | frames of sync error and torque history in the observation |
    |   |   | (0 to 64; above) |
    | `render_mode`, `width`, `height`, `camera_id`, `camera_name`, | as v0 | |
    | `default_camera_config`, `render_shadows` |   | `metadata["render_fps"]` = round(1 / `dt`) |

    Presets (`randomization.PRESETS_V2`): v1's training ranges with encoder-derived
    velocity (100 Hz), and a `held-out` inside the rated payload:

    | preset | ranges (uniform; delay in samples) |
    |---|---|
    | `"nominal"` | no variation; delay 1 |
    | `"paper"` | link-3 mass and COM ×[0.9, 1.1]; delay 1 |
    | `"wide"` | link masses and COMs ×[0.8, 1.2], payload 0–6 kg, friction ×[0.5, 1.5], |
    |   | armature ×[0.8, 1.2], noise σ <= 2e-5 rad; delay 1 |
    | `"industrial"` | payload 0–6 kg, COM x, y ±0.03 m, z 0–0.10 m; link masses ×[0.85, 1.15], |
    |   | gear stiffness ×[0.7, 1.3], friction ×[0.5, 1.5], noise σ <= 2e-5 rad; delay 1–2 |
    | `"held-out"` | payload 4–6 kg, COM x, y ±0.05 m, z 0.10–0.15 m; gear stiffness |
    |   | ×[0.5, 0.7], friction ×[1.5, 2]; link masses ×[0.85, 1.15], noise as industrial; |
    |   | delay 2. Evaluation only |

    ## Version History

    - v2: the lap planned for the rated payload with a drive speed margin (0.9030 s);
      encoder-derived velocity; presets whose robots can drive the lap, `held-out`
      within the rated payload; the benchmark's configuration as the defaults (base
      controller `spong-adaptive` at its tuned gains, the 2:1:1 training mixture, 8
      history frames, 5 mm path scale, gains 1/4x-4x); the v2 score, which charges
      torque chatter. Reward, observation layout and action scales as v1's.
    - v1: see `CircleTrackingEnvV1` (unchanged, still registered).
    - v0: see `CircleTrackingEnv` (unchanged, still registered).
    """

    version_spec = V2()
    version = 2
    presets: dict[str, Randomization] = PRESETS_V2

    def __init__(
        self,
        base_controller: str = DEFAULT_BASE_CONTROLLER,
        action_mode: str = "gains",
        randomization: str | dict | Randomization = RANDOMIZATION_V2,
        init: str = "orbit",
        init_error_rad: float = 0.01,
        laps: int = 3,
        planner: str = "topp",
        kp: float | tuple[float, float, float] = KP_V2,
        kd: float | tuple[float, float, float] = KD_V2,
        gain_range: float | tuple[float, float] = (0.25, 4.0),
        residual_fraction: float = 0.2,
        path_error_scale_mm: float = 5.0,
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
        history_steps: int = 8,
    ) -> None:
        self._build(constructor_arguments(locals()))
