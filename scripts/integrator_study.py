"""Which MuJoCo integrator and physics step the plant needs: accuracy against a fine
reference, and cost, of each setting on the rigid and flexible plants.

Settings: RK4 at 1 ms (every env version so far), `implicitfast` and `implicit` at 1, 2
and 4 ms, RK4 at 2 ms and 0.5 ms, and the reference, RK4 at 0.1 ms. Measured per
setting, in one run:

- the paper's scenarios (`experiments.scenarios`, orbital PD+ with the paper's gains, LAPS laps,
  `run_experiment`) on both plants: the path-error RMS [mm] after the first lap, the
  RMS over time of its difference to the reference run's [mm], the lap period [s] and
  the drive speed ratio max |q̇_drive| / q̇_max over the control samples (the rigid
  plant, as the paper's reproduction, runs without the drives' speed clamp; the
  flexible plant with it and, to tell integration error from the clamp's own
  dependence on dt, once more without it);
- `IRB140/CircleTracking-v1` (flexible plant, speed clamp on) on ROBOTS robots of each v1
  preset drawn by the env's own randomisation (evaluation seeds), under the tuned
  `spong-adaptive` and `best-fixed-gains` baselines and the shipped
  `pretrained:gains-residual-v1` agent: per preset and policy the mean path-error RMS
  [mm], the mean speed/plan ratio, terminations, the benchmark score [mm] and the
  drive speed ratio max, and the policies' ranking by score;
- the energy drift of free motion: both plants with no damping, friction, joint
  limits or torque, gravity on, from a moving pose, DRIFT_S seconds:
  max |E(t) - E(0)| [J] (MuJoCo's own kinetic + potential energy, gear springs
  included) beside the motion's kinetic energy scale;
- the raw physics cost of one 4 ms control period of one robot (`sim.physics.Physics`,
  the speed clamp as each plant runs it) in CPU time, best of REPEATS rounds that
  interleave the settings, and its ratio to RK4 at 1 ms;
- the speed limit held by MuJoCo's own actuators instead of the clamp: one flexible
  axis with two one-sided velocity servos, RK4 and `implicitfast` (`servo_limits`).

A setting passes when, on every scenario and preset, its path-error RMS lies within
max(2 %, 0.05 mm) of the reference's, its lap period / speed ratio within 2 %, its drive
speed ratio max no more than 0.5 % above the limit where the reference's is not, and the
policies' ranking is the reference's. The recommendation is the cheapest passing
setting. Every figure goes to a JSON file (default results/physics/integrator.json,
written atomically, with the commit and machine), which `scripts/render_results.py`
renders into docs/physics.md; stdout gets each setting's verdict.

Run: nice python scripts/integrator_study.py [--robots N] [--laps L] [--json FILE]
"""

from __future__ import annotations

import os

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from dataclasses import dataclass, field, replace  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from irb140_env.control import make_reference  # noqa: E402
from irb140_env.envs.task import Episodes  # noqa: E402
from irb140_env.experiments import Experiment, run_experiment  # noqa: E402
from irb140_env.files import write_json  # noqa: E402
from irb140_env.robot import RobotParams, build_model  # noqa: E402
from irb140_env.robot.model import INTEGRATORS  # noqa: E402
from irb140_env.robot.model_layout import plant_indices  # noqa: E402
from irb140_env.robot.model_update import plant_state  # noqa: E402
from irb140_env.sim import LoopConfig  # noqa: E402
from irb140_env.sim.batch import BatchedLoop  # noqa: E402
from irb140_env.sim.drive import drive_params  # noqa: E402
from irb140_env.sim.physics import Physics  # noqa: E402

ENV_ID = "IRB140/CircleTracking-v1"
DEFAULT_JSON = Path("results/physics/integrator.json")
PRESETS = ("paper", "wide", "industrial")
POLICIES = ("spong-adaptive", "best-fixed-gains", "pretrained:gains-residual-v1")
SCENARIOS = ("nominal", "initial-error", "link3-mass")
PLANTS = ("rigid", "flexible")
# The scenario plants: the flexible plant once more without the drives' speed clamp,
# which separates the integration error from the clamp's own dependence on dt.
SCENARIO_PLANTS = {
    "rigid": {"plant": "rigid"},
    "flexible": {"plant": "flexible"},
    "flexible, no clamp": {"plant": "flexible", "speed_limits": False},
}
REPEATS = 3
COST_PERIODS = 1000
DRIFT_S = 2.0
RELATIVE_TOLERANCE = 0.02
ABSOLUTE_TOLERANCE_MM = 0.05
SPEED_TOLERANCE = 0.005  # the drives' clamp holds the speed limit to 0.5 %
POSE = np.array([0.1, 0.4249, 0.5985])


@dataclass(frozen=True)
class Setting:
    """An integrator and physics step [s]."""

    integrator: str
    timestep_s: float

    @property
    def name(self) -> str:
        return f"{self.integrator} {self.timestep_s * 1e3:g} ms"

    def loop(self, config: LoopConfig) -> LoopConfig:
        return replace(config, integrator=self.integrator, physics_timestep_s=self.timestep_s)


REFERENCE = Setting("rk4", 1e-4)
TODAY = Setting("rk4", 1e-3)
CANDIDATES = (
    TODAY,
    *(Setting(i, dt) for i in ("implicitfast", "implicit") for dt in (1e-3, 2e-3, 4e-3)),
    Setting("rk4", 2e-3),  # beyond the list: is a longer RK4 step enough?
    Setting("rk4", 5e-4),  # and how far is RK4 at 1 ms from converged?
)


@dataclass
class Result:
    """Every figure of one setting."""

    setting: Setting
    scenarios: dict[tuple[str, str], dict[str, Any]] = field(default_factory=dict)
    presets: dict[tuple[str, str], dict[str, Any]] = field(default_factory=dict)
    drift_j: dict[str, float] = field(default_factory=dict)
    energy_scale_j: dict[str, float] = field(default_factory=dict)
    cost_us: dict[str, float] = field(default_factory=dict)


# -------------------------------------------------------------------------- scenarios
def run_scenarios(setting: Setting, laps: float, result: Result) -> None:
    reference = make_reference()
    for plant, options in SCENARIO_PLANTS.items():
        loop = setting.loop(LoopConfig(**options))
        for scenario in SCENARIOS:
            run = run_experiment(Experiment("orbital", scenario, laps, loop=loop), reference)
            m = run.metrics
            result.scenarios[plant, scenario] = {
                "rms_mm": m.path_error_rms_mm,
                "lap_s": m.lap_period_s,
                "speed_ratio": m.drive_speed_ratio_max,
                "error_mm": 1e3 * run.log.path_error_m,
                "stopped": run.stopped_reason,
            }


# ---------------------------------------------------------------------------- presets
class Watched:
    """A policy that also records each robot's drive speed ratio before every step
    (the state the previous step left), for the batched env `loop`."""

    def __init__(self, policy: Any, loop: BatchedLoop) -> None:
        self.policy, self.loop = policy, loop
        self.name, self.env_kwargs = policy.name, policy.env_kwargs
        self.speed_ratio = np.zeros(loop.n)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        loop = self.loop
        limit = np.array([p.motor_speed_limit_rad_s / p.gear_ratio for p in loop.plant_params])
        ratio = np.abs(loop.qvel[:, loop.index.drive_dof]) / limit
        ratio[loop.stopped] = 0.0
        np.maximum(self.speed_ratio, ratio.max(axis=1), out=self.speed_ratio)
        return self.policy.predict(
            observation, state=state, episode_start=episode_start, deterministic=deterministic
        )


def run_presets(setting: Setting, robots: int, laps: int, policies: dict, result: Result) -> None:
    from irb140_agents.baselines.tuning import EVALUATION_SEED_START, episode_score
    from irb140_agents.evaluation.loop import make_batch_env, run_batch

    seeds = list(range(EVALUATION_SEED_START, EVALUATION_SEED_START + robots))
    for preset in PRESETS:
        for name in POLICIES:
            policy = policies[preset, name]
            kwargs = {**policy.env_kwargs, "randomization": preset, "laps": laps, "init": "orbit"}
            venv = make_batch_env(kwargs, robots, ENV_ID)
            env = venv.task
            venv.loop.close()
            config = setting.loop(env.loop_config)
            venv.loop = BatchedLoop(env.controller, env.circle, robots, config, 0)
            venv.episodes = Episodes(env, venv.loop)  # the task on the setting's plant
            watched = Watched(policy, venv.loop)
            episodes = run_batch(venv, watched, seeds)
            venv.close()
            penalty = env.path_error_limit_mm
            result.presets[preset, name] = {
                "rms_mm": np.array([e.path_error_rms_mm for e in episodes]),
                "speed": np.array([e.path_speed_ratio for e in episodes]),
                "terminated": int(sum(e.terminated for e in episodes)),
                "score_mm": float(np.mean([episode_score(e, penalty) for e in episodes])),
                "speed_ratio": float(watched.speed_ratio.max()),
            }


def load_policies() -> dict[tuple[str, str], Any]:
    from irb140_agents.policies import resolve_policy

    trained = {}
    out = {}
    for preset in PRESETS:
        for name in POLICIES:
            if name.startswith("pretrained:"):
                trained.setdefault(name, resolve_policy(name, ENV_ID))
                out[preset, name] = trained[name]
            else:
                out[preset, name] = resolve_policy(name, ENV_ID, preset)
    return out


# ----------------------------------------------------------------------- energy drift
def energy_drift(setting: Setting, plant: str) -> tuple[float, float]:
    """(max |E(t) - E(0)| [J], max kinetic energy [J]) of free, lossless motion over
    DRIFT_S from POSE at half the joint speed limits."""
    params = RobotParams.nominal()
    model = build_model(params, setting.timestep_s, setting.integrator, plant=plant)
    model.dof_damping[:] = 0.0
    model.dof_frictionloss[:] = 0.0
    model.tendon_damping[:] = 0.0
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    model.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    data = mujoco.MjData(model)
    qd0 = 0.5 * params.motor_speed_limit_rad_s / params.gear_ratio * np.array([1.0, -1.0, 1.0])
    data.qpos[:], data.qvel[:] = plant_state(model, POSE, qd0)
    mujoco.mj_forward(model, data)
    start = float(data.energy.sum())
    drift, kinetic = 0.0, float(data.energy[1])
    for _ in range(int(round(DRIFT_S / setting.timestep_s))):
        mujoco.mj_step(model, data)
        mujoco.mj_energyPos(model, data)
        mujoco.mj_energyVel(model, data)
        drift = max(drift, abs(float(data.energy.sum()) - start))
        kinetic = max(kinetic, float(data.energy[1]))
    return drift, kinetic


# ------------------------------------------------------------------------------- cost
def period_cost_us(setting: Setting, plant: str) -> float:
    """Raw physics of one 4 ms control period of the nominal robot [µs of this process's
    CPU time], COST_PERIODS periods holding the gravity torque from a pose at rest (the
    clamp is evaluated at every physics step where the plant has it, as in a lap)."""
    params = RobotParams.nominal()
    config = setting.loop(LoopConfig(plant=plant))
    model = build_model(params, setting.timestep_s, setting.integrator, plant=plant)
    index = plant_indices(model)
    physics = Physics([model], index, config.substeps, config.limits_speed)
    drives, bodies = (np.array([record]) for record in drive_params(params, index.flexible))
    rows = np.arange(1)
    qpos, qvel = plant_state(model, POSE, np.zeros(3))
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:] = qpos, qvel
    mujoco.mj_inverse(model, data)  # hold the arm: gravity torque, no motion
    command = np.clip(data.qfrc_inverse[index.drive_dof], -100, 100)[None]
    physics.set_state(0, qpos, qvel)
    physics.step(command, rows, drives, bodies)  # compile, warm caches
    start = time.process_time()
    for _ in range(COST_PERIODS):
        physics.step(command, rows, drives, bodies)
    cost = (time.process_time() - start) / COST_PERIODS
    physics.close()
    return 1e6 * cost


def measure_costs(results: list[Result]) -> None:
    """Each result's `cost_us`: the best of REPEATS rounds that interleave the settings
    (CPU time, so that other processes' load moves it less; interleaved, so that what
    load remains spreads over all settings alike)."""
    for result in results:
        result.cost_us = dict.fromkeys(PLANTS, math.inf)
    for _ in range(REPEATS):
        for result in results:
            for plant in PLANTS:
                cost = period_cost_us(result.setting, plant)
                result.cost_us[plant] = min(result.cost_us[plant], cost)


# ------------------------------------------------------------ the drive as a servo
SERVO_GAINS = (1.0, 2.0, 2.7, 10.0, 100.0)
"""k_v dt / J of the one-sided velocity servos (RK4 is stable below about 2.8)."""


def _servo_axis(integrator: str, timestep_s: float, kv: float) -> mujoco.MjModel:
    """One flexible axis like the nominal robot's axis 2 (rotor armature J, gear spring
    K and damper D to a link of 10 J, no gravity), its motor `motor` and, for kv > 0,
    MuJoCo's own speed limiter: two velocity actuators at ±q̇_max with one-sided force
    ranges, which act only above the limit (k_v (q̇_max - ω) clipped to [-2 τ_max, 0],
    and the mirror)."""
    params = RobotParams.nominal()
    j, tau = params.armature_kg_m2[1], params.tau_max_nm[1]
    spec = mujoco.MjSpec()
    spec.option.timestep = timestep_s
    spec.option.integrator = INTEGRATORS[integrator]
    spec.option.gravity = (0.0, 0.0, 0.0)
    link = spec.worldbody.add_body(name="link", mass=1.0, inertia=(10 * j,) * 3)
    link.explicitinertial = True
    link.add_joint(name="q", type=mujoco.mjtJoint.mjJNT_HINGE, axis=(0, 0, 1))
    rotor = spec.worldbody.add_body(name="rotor", mass=1e-6, inertia=(1e-9,) * 3)
    rotor.explicitinertial = True
    rotor.add_joint(name="m", type=mujoco.mjtJoint.mjJNT_HINGE, axis=(0, 0, 1), armature=j)
    gear = spec.add_tendon(
        name="gear",
        stiffness=params.gear_stiffness_nm_rad[1],
        damping=params.gear_damping_nm_s_rad[1],
        springlength=(0.0, 0.0),
    )
    gear.wrap_joint("q", 1.0)
    gear.wrap_joint("m", -1.0)
    motor = spec.add_actuator(name="motor", target="m", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    motor.set_to_motor()
    if kv > 0:
        for sign in (1.0, -1.0):
            servo = spec.add_actuator(target="m", trntype=mujoco.mjtTrn.mjTRN_JOINT)
            servo.set_to_velocity(kv=kv)
            servo.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
            servo.forcerange = (-2 * tau, 0.0) if sign > 0 else (0.0, 2 * tau)
    return spec.compile()


def servo_limits(integrator: str, timestep_s: float = 1e-3) -> list[tuple[float, float, float]]:
    """(k_v dt / J, peak, held) per SERVO_GAINS: the rotor's speed / q̇_max at its peak and
    held (mean over the last 0.1 s) when the motor pushes at +τ_max against a 100 N m
    link load from 0.9 q̇_max, for 0.3 s."""
    params = RobotParams.nominal()
    j, limit, tau = params.armature_kg_m2[1], params.qd_max_rad_s[1], params.tau_max_nm[1]
    rows = []
    for ratio in SERVO_GAINS:
        model = _servo_axis(integrator, timestep_s, ratio * j / timestep_s)
        data = mujoco.MjData(model)
        data.qvel[:] = 0.9 * limit
        data.qfrc_applied[0] = -100.0
        data.ctrl[:] = (tau, limit, -limit)
        peak, held = 0.0, []
        steps = int(round(0.3 / timestep_s))
        for k in range(steps):
            mujoco.mj_step(model, data)
            peak = max(peak, abs(float(data.qvel[1])) / limit)
            if k >= steps - int(round(0.1 / timestep_s)):
                held.append(float(data.qvel[1]) / limit)
        rows.append((ratio, peak, float(np.mean(held))))
    return rows


# ----------------------------------------------------------------------------- verdict
def _f(value: float | None, digits: int) -> str:
    return "—" if value is None else f"{value:.{digits}f}"


def within(value: float | None, ref: float | None, absolute: float = 0.0) -> bool:
    if value is None or ref is None:
        return value is None and ref is None
    return abs(value - ref) <= max(RELATIVE_TOLERANCE * abs(ref), absolute)


def ranking(result: Result, preset: str) -> list[str]:
    return sorted(POLICIES, key=lambda name: result.presets[preset, name]["score_mm"])


def speed_ok(value: float | None, ref: float | None) -> bool:
    if value is None or ref is None:
        return True
    return value <= max(1.0 + SPEED_TOLERANCE, ref + SPEED_TOLERANCE)


def verdict(result: Result, ref: Result) -> list[str]:
    """The reasons `result` fails against `ref` (empty: it passes)."""
    fails = []
    for key, s in result.scenarios.items():
        if key[0] not in PLANTS:  # a diagnostic, not a figure of the benchmark
            continue
        r = ref.scenarios[key]
        label = "/".join(key)
        if not within(s["rms_mm"], r["rms_mm"], ABSOLUTE_TOLERANCE_MM):
            fails.append(f"{label} path RMS {_f(s['rms_mm'], 4)} vs {_f(r['rms_mm'], 4)} mm")
        if not within(s["lap_s"], r["lap_s"]):
            fails.append(f"{label} lap {_f(s['lap_s'], 5)} vs {_f(r['lap_s'], 5)} s")
        if not speed_ok(s["speed_ratio"], r["speed_ratio"]):
            fails.append(f"{label} speed ratio {s['speed_ratio']:.4f}")
    for key, s in result.presets.items():
        r = ref.presets[key]
        label = "/".join(key)
        if not within(float(s["rms_mm"].mean()), float(r["rms_mm"].mean()), ABSOLUTE_TOLERANCE_MM):
            fails.append(f"{label} path RMS {s['rms_mm'].mean():.4f} vs {r['rms_mm'].mean():.4f}")
        if not within(float(s["speed"].mean()), float(r["speed"].mean())):
            fails.append(f"{label} speed/plan {s['speed'].mean():.4f} vs {r['speed'].mean():.4f}")
        if s["terminated"] != r["terminated"]:
            fails.append(f"{label} terminations {s['terminated']} vs {r['terminated']}")
        if not speed_ok(s["speed_ratio"], r["speed_ratio"]):
            fails.append(f"{label} speed ratio {s['speed_ratio']:.4f}")
    for preset in {p for p, _ in result.presets}:
        if ranking(result, preset) != ranking(ref, preset):
            fails.append(f"{preset} ranking {ranking(result, preset)} vs {ranking(ref, preset)}")
    return fails


# ----------------------------------------------------------------------------- report
def _number(value: float | None) -> float | None:
    return None if value is None else float(value)


def report(results: list[Result], ref: Result) -> dict[str, Any]:
    """Every figure of the study as JSON (what `scripts/render_results.py` renders into
    docs/physics.md): per setting its scenario rows, preset rows, ranking per preset,
    energy drift, physics cost and verdict; the servo rows; the cheapest passing setting."""
    today = next(r for r in results if r.setting == TODAY)
    settings = []
    for result in [ref, *results]:
        scenarios = []
        for (plant, scenario), s in result.scenarios.items():
            r = ref.scenarios[plant, scenario]
            n = min(len(s["error_mm"]), len(r["error_mm"]))
            diff = float(np.sqrt(np.mean((s["error_mm"][:n] - r["error_mm"][:n]) ** 2)))
            delta = (
                None if s["rms_mm"] is None or r["rms_mm"] is None else s["rms_mm"] - r["rms_mm"]
            )
            scenarios.append(
                {
                    "plant": plant,
                    "scenario": scenario,
                    "path_error_rms_mm": _number(s["rms_mm"]),
                    "delta_rms_mm": _number(delta),
                    "error_difference_rms_mm": diff,
                    "lap_period_s": _number(s["lap_s"]),
                    "drive_speed_ratio_max": _number(s["speed_ratio"]),
                }
            )
        presets = []
        for (preset, name), s in result.presets.items():
            r = ref.presets[preset, name]
            presets.append(
                {
                    "preset": preset,
                    "policy": name,
                    "path_error_rms_mm_mean": float(s["rms_mm"].mean()),
                    "delta_rms_mm": float(s["rms_mm"].mean() - r["rms_mm"].mean()),
                    "worst_robot_delta_mm": float(np.max(np.abs(s["rms_mm"] - r["rms_mm"]))),
                    "path_speed_ratio_mean": float(s["speed"].mean()),
                    "terminated": s["terminated"],
                    "score_mm": s["score_mm"],
                    "drive_speed_ratio_max": s["speed_ratio"],
                }
            )
        settings.append(
            {
                "setting": result.setting.name,
                "integrator": result.setting.integrator,
                "timestep_s": result.setting.timestep_s,
                "scenarios": scenarios,
                "presets": presets,
                "ranking": {
                    p: ranking(result, p) for p in PRESETS if (p, POLICIES[0]) in result.presets
                },
                "energy_drift_j": dict(result.drift_j),
                "physics_cost_us": dict(result.cost_us),
                "cost_ratio_to_rk4_1ms": {p: result.cost_us[p] / today.cost_us[p] for p in PLANTS},
                "fails": None if result is ref else verdict(result, ref),
            }
        )
    passing = [r for r in results if not verdict(r, ref)]
    cheapest = (
        min(passing, key=lambda r: r.cost_us["flexible"] + r.cost_us["rigid"]).setting.name
        if passing
        else None
    )
    servo = [
        {
            "integrator": integrator,
            "kv_dt_over_j": ratio,
            "peak": peak,
            "held": held,
        }
        for integrator in ("rk4", "implicitfast")
        for ratio, peak, held in servo_limits(integrator)
    ]
    return {
        "reference": ref.setting.name,
        "settings": settings,
        "energy_scale_j": dict(ref.energy_scale_j),
        "servo": servo,
        "cheapest_passing": cheapest,
        "tolerances": {
            "relative": RELATIVE_TOLERANCE,
            "absolute_mm": ABSOLUTE_TOLERANCE_MM,
            "speed": SPEED_TOLERANCE,
        },
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=8, help="robots per v1 preset")
    parser.add_argument("--laps", type=float, default=2.0, help="laps of the paper scenarios")
    parser.add_argument("--preset-laps", type=int, default=1, help="laps of a v1 episode")
    parser.add_argument("--no-presets", action="store_true", help="skip the v1 presets")
    parser.add_argument(
        "--json", default=str(DEFAULT_JSON), metavar="FILE", help=f"default {DEFAULT_JSON}"
    )
    args = parser.parse_args(argv)
    from irb140_agents.provenance import provenance

    started, load_at_start = time.perf_counter(), os.getloadavg()[0]
    policies = None if args.no_presets else load_policies()
    results = []
    for setting in (REFERENCE, *CANDIDATES):
        start = time.perf_counter()
        result = Result(setting)
        run_scenarios(setting, args.laps, result)
        if policies is not None:
            run_presets(setting, args.robots, args.preset_laps, policies, result)
        for plant in PLANTS:
            result.drift_j[plant], result.energy_scale_j[plant] = energy_drift(setting, plant)
        results.append(result)
        print(f"{setting.name}: {time.perf_counter() - start:.0f} s", file=sys.stderr, flush=True)
    measure_costs(results)
    ref, candidates = results[0], results[1:]
    data = report(candidates, ref)
    for row in data["settings"][1:]:
        word = "pass" if not row["fails"] else f"FAIL ({len(row['fails'])})"
        print(f"{row['setting']:<18} {word}")
    print(f"cheapest passing setting: {data['cheapest_passing']}")
    command = "python scripts/integrator_study.py " + " ".join(
        argv if argv is not None else sys.argv[1:]
    )
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    write_json(
        args.json,
        {
            "command": command.strip(),
            "robots": args.robots,
            "laps": args.laps,
            "preset_laps": args.preset_laps,
            **data,
            "wall_time_s": round(time.perf_counter() - started, 1),
            "load_average_1min": [round(load_at_start, 2), round(os.getloadavg()[0], 2)],
            "provenance": provenance(),
        },
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
