"""Env steps per second of IRB140/CircleTracking-v0 (rigid plant), -v1 and -v2 (flexible
plant, drive speed clamp), single and batched, against Gymnasium's Reacher-v5 and
against the physics of the same plant, all in this run.

- Reacher-v5: Gymnasium's MuJoCo reference env (frame_skip 2), random actions, single
  and `gym.make_vec("Reacher-v5", 2, "async")` (two subprocesses).
- raw mj_step: `mujoco.mj_step(model, data, nstep=4)` on one of our plants, no
  controller.
- ceiling: `mujoco.rollout` of N of our plants (nstep 4, a persistent pool of the
  usable cores' threads), no controller, no speed clamp: what a batched env built on
  rollout could reach (issue 12's reference).
- our physics: `sim.physics.Physics` (what our loops call: `mujoco.mj_step` on each
  robot's own MjData, the speed clamp before every physics step where the plant has
  it) on N plants, no controller: our own physics cost.
- ours: random actions (gains mode, the version's default robots) through the Gymnasium
  API; the batched env through `gym.make_vec(..., vectorization_mode="vector_entry_point")`.

Steps/s counts robot-steps. Ratios are within this run (absolute numbers vary up to 3x
with the machine's load); each entry is the best of interleaved rounds.

Rendering (`render_benchmark`, skipped with --no-render): `rgb_array` frames per second
(step + render) of ours against Reacher-v5's (480 x 480, Gymnasium's MujocoRenderer),
same run, and against the previous drawing of ours (72 capsules for the circle, shadows
on). Headless: MUJOCO_GL=egl (the default here; Mesa's software EGL on a CPU machine)
or osmesa.

Every rate also goes to a JSON file (default results/speed/benchmark_env.json, written
atomically, with the commit, machine, load and wall time), which
`scripts/render_results.py` renders into docs/benchmark.md.

Run: python scripts/benchmark_env.py [--steps N] [--threads T] [--rounds R] [--no-render]
    [--json FILE]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")  # read when MuJoCo creates its GL context

import gymnasium as gym
import mujoco
import numpy as np
from mujoco import rollout as mj_rollout

import irb140_env  # noqa: F401  (registers the ids)
from irb140_env.files import write_json
from irb140_env.sim.batch import BatchedLoop

VERSIONS = {
    "v0": ("IRB140/CircleTracking-v0", "rigid"),
    "v1": ("IRB140/CircleTracking-v1", "flexible"),
    "v2": ("IRB140/CircleTracking-v2", "flexible"),
}
SIZES = (1, 8, 64, 256)
CEILING_SIZES = (64, 256)
PHYSICS_SIZES = (1, 64, 256)


def single_rate(env: gym.Env, steps: int, seed: int = 0) -> float:
    env.reset(seed=seed)
    env.action_space.seed(seed)
    actions = [env.action_space.sample() for _ in range(256)]
    start = time.perf_counter()
    for k in range(steps):
        _, _, terminated, truncated, _ = env.step(actions[k % 256])
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def vector_rate(env, robot_steps: int, seed: int = 0) -> float:
    env.reset(seed=seed)
    env.action_space.seed(seed)
    actions = [env.action_space.sample() for _ in range(16)]
    steps = max(robot_steps // env.num_envs, 20)
    start = time.perf_counter()
    for k in range(steps):
        env.step(actions[k % 16])
    return steps * env.num_envs / (time.perf_counter() - start)


def _batched_loop(env_id: str, n: int, nthread: int | None) -> tuple[BatchedLoop, np.ndarray]:
    """A batched loop of n nominal plants of env_id and its start state (qpos, qvel)."""
    env = gym.make(env_id).unwrapped
    env.reset(seed=0)
    loop = env.task.make_loop(n, nthread)
    for i in range(n):
        loop.reset(i, env.loop.q[0], env.loop.qd[0])
    return loop, env


def ceiling_rate(env_id: str, n: int, robot_steps: int, nthread: int | None) -> float:
    """mujoco.rollout of n of our plants (no controller), on a pool of nthread threads."""
    loop, _ = _batched_loop(env_id, n, nthread)
    model = loop.models[0]
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.zeros((n, mujoco.mj_stateSize(model, spec)))
    for i, data in enumerate(loop.physics.datas):
        mujoco.mj_getState(model, data, state[i], spec)
    threads = loop.nthread if nthread is None else nthread
    pool = mj_rollout.Rollout(nthread=threads)
    datas = [mujoco.MjData(model) for _ in range(max(threads, 1))]
    control = np.zeros((n, loop.substeps, model.nu))
    states = np.zeros((n, loop.substeps, state.shape[1]))
    sensordata = np.zeros((n, loop.substeps, 0))
    steps = max(robot_steps // n, 20)
    start = time.perf_counter()
    for _ in range(steps):
        pool.rollout(
            loop.models,
            datas,
            state,
            control,
            nstep=loop.substeps,
            state=states,
            sensordata=sensordata,
            control_spec=mujoco.mjtState.mjSTATE_CTRL.value,
            skip_checks=True,
        )
    rate = steps * n / (time.perf_counter() - start)
    pool.close()
    loop.close()
    return rate


def physics_rate(env_id: str, n: int, robot_steps: int, nthread: int | None) -> float:
    """`sim.physics.Physics` of n of our plants (no controller, zero torque), from the
    start state of the ceiling's rollout: restarted every 10 periods (untimed), as the
    rollout restarts every call, so that no robot falls into its joint limits (the
    constraint solver would then cost more than the ceiling's free motion)."""
    loop, _ = _batched_loop(env_id, n, nthread)
    command, rows = np.zeros((n, 3)), np.arange(n)
    start_qpos, start_qvel = loop.qpos.copy(), loop.qvel.copy()
    steps, elapsed = max(robot_steps // n, 20), 0.0
    for block in range(0, steps, 10):
        for i in range(n):
            loop.physics.set_state(i, start_qpos[i], start_qvel[i])
        start = time.perf_counter()
        for _ in range(min(10, steps - block)):
            loop.physics.step(command, rows, loop._drives, loop._bodies)
        elapsed += time.perf_counter() - start
    loop.close()
    return steps * n / elapsed


def raw_rate(env_id: str, steps: int) -> float:
    env = gym.make(env_id).unwrapped
    env.reset(seed=0)
    model, data = env.model, env.data
    start = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(model, data, nstep=env.loop.config.substeps)
    return steps / (time.perf_counter() - start)


def batched_rate(env_id: str, n: int, steps: int, nthread: int | None) -> float:
    vec = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", nthread=nthread)
    rate = vector_rate(vec, steps)
    vec.close()
    return rate


def reacher_async_rate(steps: int) -> float:
    vec = gym.make_vec("Reacher-v5", 2, vectorization_mode="async")
    rate = vector_rate(vec, steps)
    vec.close()
    return rate


# ------------------------------------------------------------------------- rendering
def frames_per_second(env: gym.Env, frames: int, seed: int = 0) -> float:
    """rgb_array frames per second, one env step and one render() per frame (the first
    frame, which creates the GL context, is not timed)."""
    env.reset(seed=seed)
    env.action_space.seed(seed)
    env.render()
    start = time.perf_counter()
    for _ in range(frames):
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        if terminated or truncated:
            env.reset()
        env.render()
    rate = frames / (time.perf_counter() - start)
    env.close()
    return rate


def legacy_frames_per_second(frames: int, seed: int = 0) -> float:
    """Ours drawn as before: 72 capsules for the circle with shadow mapping on."""
    env = gym.make("IRB140/CircleTracking-v0").unwrapped
    env.reset(seed=seed)
    renderer = mujoco.Renderer(env.model, 360, 480)
    camera = env.renderer.make_camera()
    points = env.circle.position(np.linspace(-np.pi, np.pi, 73))
    rgba = np.array([0.1, 0.8, 0.2, 1.0], dtype=np.float32)

    def frame() -> np.ndarray:
        renderer.update_scene(env.data, camera)
        scene = renderer.scene
        for start_m, end_m in zip(points[:-1], points[1:], strict=True):
            geom = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(
                geom, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3), np.zeros(9), rgba
            )
            mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, 0.004, start_m, end_m)
            scene.ngeom += 1
        return renderer.render()

    frame()
    zero = np.zeros(env.action_space.shape, dtype=np.float32)
    start = time.perf_counter()
    for _ in range(frames):
        env.step(zero)
        frame()
    rate = frames / (time.perf_counter() - start)
    renderer.close()
    return rate


def render_benchmark(frames: int) -> None:
    """Prints rgb_array frames/s: Reacher-v5, ours (default and with shadows), ours as
    drawn before; the target is >= 0.2x Reacher-v5."""
    reacher = frames_per_second(gym.make("Reacher-v5", render_mode="rgb_array"), frames)
    ours = frames_per_second(gym.make("IRB140/CircleTracking-v0", render_mode="rgb_array"), frames)
    shadows = frames_per_second(
        gym.make("IRB140/CircleTracking-v0", render_mode="rgb_array", render_shadows=True),
        frames,
    )
    legacy = legacy_frames_per_second(frames)
    print(f"\nrgb_array rendering (MUJOCO_GL={os.environ.get('MUJOCO_GL')}), step + render:")
    print(f"{'env':<44} {'frames/s':>9} {'vs Reacher-v5':>14} {'vs before':>10}")
    print(f"{'Reacher-v5 (480 x 480)':<44} {reacher:9.1f} {1.0:13.2f}x {'':>10}")
    for label, rate in (
        ("IRB140 (480 x 360, circle as lines)", ours),
        ("IRB140, render_shadows=True", shadows),
        ("IRB140 as before (72 capsules, shadows)", legacy),
    ):
        print(f"{label:<44} {rate:9.1f} {rate / reacher:13.2f}x {rate / legacy:9.2f}x")
    verdict = "met" if ours >= 0.2 * reacher else "NOT met"
    print(f"target: >= 0.2x Reacher-v5's frames/s: {verdict} ({ours / reacher:.2f}x)")


def _reference(label: str) -> str:
    """The entry `label` is compared with: a single env with our physics of one plant, a
    batched env or our physics of N plants with the rollout ceiling of N plants."""
    version = label.split()[0]
    if label.endswith("single env") and version in VERSIONS:
        return f"{version} our physics of 1 plants"
    size = label.split()[-2] if label.endswith("plants") else label.split()[-1]
    if "batched env" in label or "our physics" in label:
        return f"{version} ceiling: mujoco.rollout of {size} plants"
    return ""


DEFAULT_JSON = Path("results/speed/benchmark_env.json")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000, help="robot-steps per entry")
    parser.add_argument("--threads", type=int, default=None, help="physics threads")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved rounds (best kept)")
    parser.add_argument("--frames", type=int, default=200, help="frames per render timing")
    parser.add_argument("--no-render", action="store_true", help="skip the rendering timing")
    parser.add_argument("--json", default=str(DEFAULT_JSON), metavar="FILE")
    args = parser.parse_args(argv)
    from irb140_agents.provenance import provenance

    started, load_at_start = time.perf_counter(), os.getloadavg()[0]
    steps, threads = args.steps, args.threads
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    entries = {
        "Reacher-v5 single env": lambda: single_rate(gym.make("Reacher-v5"), steps),
        'make_vec("Reacher-v5", 2, "async")': lambda: reacher_async_rate(steps),
    }
    for version, (env_id, plant) in VERSIONS.items():
        entries[f"{version} raw mj_step(nstep=4), {plant} plant"] = lambda e=env_id: raw_rate(
            e, steps
        )
        for n in CEILING_SIZES:
            entries[f"{version} ceiling: mujoco.rollout of {n} plants"] = lambda e=env_id, n=n: (
                ceiling_rate(e, n, steps, threads)
            )
        for n in PHYSICS_SIZES:
            entries[f"{version} our physics of {n} plants"] = lambda e=env_id, n=n: physics_rate(
                e, n, steps, threads
            )
        entries[f"{version} single env"] = lambda e=env_id: single_rate(gym.make(e), steps)
        for n in SIZES:
            entries[f"{version} batched env, N = {n}"] = lambda e=env_id, n=n: batched_rate(
                e, n, steps, threads
            )
    # Rounds interleave the entries and keep each one's best: the machine's load moves
    # between entries, and the best of several is the least disturbed.
    rates = dict.fromkeys(entries, 0.0)
    for _ in range(args.rounds):
        for label, measure in entries.items():
            rates[label] = max(rates[label], measure())
    reacher = rates["Reacher-v5 single env"]
    print(f"{cores} cores; robot-steps/s, best of {args.rounds} interleaved rounds")
    print(f"{'entry':<48} {'steps/s':>9} {'vs Reacher-v5':>14} {'vs own physics':>15}")
    for label, rate in rates.items():
        reference = _reference(label)
        versus = f"{rate / rates[reference]:14.2f}x" if reference in rates else ""
        print(f"{label:<48} {rate:9.0f} {rate / reacher:13.2f}x {versus:>15}")
    print("'own physics': the single env against our physics of 1 plant, a batched env or")
    print("our physics of N plants against the rollout ceiling of N plants")
    print("targets: single env >= 0.8x our physics of 1 plant; batched N = 64 >= 0.9x its ceiling")
    for version in VERSIONS:
        batched = rates[f"{version} batched env, N = 64"]
        ceiling = rates[f"{version} ceiling: mujoco.rollout of 64 plants"]
        single = rates[f"{version} single env"]
        physics = rates[f"{version} our physics of 1 plants"]
        raw = rates[f"{version} raw mj_step(nstep=4), {VERSIONS[version][1]} plant"]
        print(
            f"  {version}: single {single / physics:.2f}x its physics ({single / raw:.2f}x raw "
            f"mj_step), {single / reacher:.2f}x Reacher-v5; batched N = 64 "
            f"{batched / ceiling:.2f}x ceiling, {batched / reacher:.2f}x Reacher-v5"
        )
    if not args.no_render:
        render_benchmark(args.frames)
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    write_json(
        args.json,
        {
            "command": "python scripts/benchmark_env.py "
            + " ".join(argv if argv is not None else sys.argv[1:]),
            "cores": cores,
            "steps": steps,
            "rounds": args.rounds,
            "robot_steps_per_s": rates,
            "references": {
                label: _reference(label) for label in rates if _reference(label) in rates
            },
            "targets": {"single_over_physics": 0.8, "batched_64_over_ceiling": 0.9},
            "wall_time_s": round(time.perf_counter() - started, 1),
            "load_average_1min": [round(load_at_start, 2), round(os.getloadavg()[0], 2)],
            "provenance": provenance(),
        },
    )
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
