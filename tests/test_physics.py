"""`sim.physics.Physics`: the period of N robots is MuJoCo's own `mj_step` (bit for bit,
with every allowed integrator and step), for one robot on its own MjData as for several
through `mujoco.rollout`; the speed clamp is the one of `drive.clamp_one` evaluated
before every physics step, threads change nothing, a reset of MuJoCo's is reported, the
loop configuration validates its integrator and step, and the package uses no private
MuJoCo API."""

import os
from pathlib import Path

import mujoco
import numpy as np
import pytest

import irb140_env
from irb140_env.planning.paths import Circle
from irb140_env.robot import RobotParams, build_model
from irb140_env.robot.model import INTEGRATORS
from irb140_env.robot.model_layout import plant_indices
from irb140_env.robot.model_update import plant_state
from irb140_env.sim import LoopConfig
from irb140_env.sim.drive import clamp_one, drive_params
from irb140_env.sim.physics import Physics
from irb140_env.sim.plants import Plants

POSE = np.array([0.1, 0.4249, 0.5985])
SUBSTEPS = 4


def robots(plant: str, n: int, seed: int = 0):
    """n plants of slightly different robots, each near POSE at 0.97 of its joint speed
    limits and a command within the torque limits that pushes on (so the clamp acts)."""
    rng = np.random.default_rng(seed)
    nominal = RobotParams.nominal()
    models, states, params, commands = [], [], [], []
    for _ in range(n):
        robot = nominal.with_link_scaled(3, mass_factor=float(rng.uniform(0.9, 1.1)))
        model = build_model(robot, 0.001, "rk4", plant=plant)
        data = mujoco.MjData(model)
        q0 = POSE + rng.normal(0.0, 0.05, 3)
        direction = rng.choice([-1.0, 1.0], 3)
        qd0 = 0.97 * direction * robot.motor_speed_limit_rad_s / robot.gear_ratio
        states.append(plant_state(model, q0, qd0, None, data))
        models.append(model)
        params.append(robot)
        commands.append(direction * rng.uniform(0.5, 1.0, 3) * robot.tau_max_nm)
    return models, states, params, np.array(commands)


def rows_of(params, flexible):
    pairs = [drive_params(p, flexible) for p in params]
    return np.array([a for a, _ in pairs]), np.array([b for _, b in pairs])


def started(plant, n, seed, limits_speed, nthread=0):
    """(Physics of `robots(plant, n, seed)` at their start states, its states, commands,
    drive rows, dynamics)."""
    models, states, params, command = robots(plant, n, seed)
    index = plant_indices(models[0])
    drive, dyn = rows_of(params, index.flexible)
    physics = Physics(models, index, SUBSTEPS, limits_speed, nthread)
    for i, (qpos, qvel) in enumerate(states):
        physics.set_state(i, qpos, qvel)
    return physics, states, command, drive, dyn


@pytest.mark.parametrize("n", [1, 5])  # its own MjData; rollout
@pytest.mark.parametrize("plant", ["rigid", "flexible"])
def test_one_period_is_mujoco_mj_step_bit_for_bit(plant, n):
    models, states, params, command = robots(plant, n)
    index = plant_indices(models[0])
    drive, dyn = rows_of(params, index.flexible)
    physics = Physics(models, index, SUBSTEPS, limits_speed=False)
    assert physics.uses_rollout == (n > 1)
    for i, (qpos, qvel) in enumerate(states):
        physics.set_state(i, qpos, qvel)
    for _ in range(25):
        physics.step(command, np.arange(n), drive, dyn)
    for i, (qpos, qvel) in enumerate(states):
        data = mujoco.MjData(models[i])
        data.qpos[:], data.qvel[:] = qpos, qvel
        mujoco.mj_forward(models[i], data)
        data.ctrl[:] = command[i]
        mujoco.mj_step(models[i], data, nstep=25 * SUBSTEPS)
        np.testing.assert_array_equal(physics.qpos[i], data.qpos)
        np.testing.assert_array_equal(physics.qvel[i], data.qvel)
        np.testing.assert_array_equal(physics.applied_nm[i], command[i])
    assert not physics.clamped.any()


@pytest.mark.parametrize("n", [1, 6])
@pytest.mark.parametrize("plant", ["rigid", "flexible"])
def test_the_clamp_acts_before_every_physics_step(plant, n):
    """The same period written out in Python: clamp_one on the state at each physics
    step's start, then mj_step; equal to the bit, and the clamp does act."""
    models, states, params, command = robots(plant, n, seed=1 if n > 1 else 0)
    index = plant_indices(models[0])
    drive, dyn = rows_of(params, index.flexible)
    physics = Physics(models, index, SUBSTEPS, limits_speed=True)
    for i, (qpos, qvel) in enumerate(states):
        physics.set_state(i, qpos, qvel)
    physics.step(command, np.arange(n), drive, dyn)
    dt = models[0].opt.timestep
    for i, (qpos, qvel) in enumerate(states):
        data = mujoco.MjData(models[i])
        data.qpos[:], data.qvel[:] = qpos, qvel
        mujoco.mj_forward(models[i], data)
        applied, total, acted = np.zeros(3), np.zeros(3), False
        for _ in range(SUBSTEPS):
            acted |= clamp_one(
                index.flexible, drive[i], dyn[i], data.qpos, data.qvel,
                index.link_qpos, index.drive_qpos, index.link_dof, index.drive_dof,
                command[i], dt, applied,
            )  # fmt: skip
            data.ctrl[:] = applied
            total += applied
            mujoco.mj_step(models[i], data)
        np.testing.assert_array_equal(physics.qpos[i], data.qpos)
        np.testing.assert_array_equal(physics.qvel[i], data.qvel)
        assert physics.clamped[i] == acted
        expected = total / SUBSTEPS if acted else command[i]
        np.testing.assert_array_equal(physics.applied_nm[i], expected)
    assert physics.clamped.any()  # 0.97 of the limit under >= half the torque reaches it


def test_threads_step_the_same_robots_to_the_bit():
    results = []
    for nthread in (0, 3):
        physics, _, command, drive, dyn = started("flexible", 12, 2, True, nthread)
        for _ in range(10):
            physics.step(command, np.arange(12), drive, dyn)
        results.append(physics.qvel.copy())
        physics.close()
    np.testing.assert_array_equal(results[0], results[1])


@pytest.mark.parametrize("limits_speed", [False, True])
def test_only_the_listed_robots_move_and_as_if_alone(limits_speed):
    """Robots 1 and 3 of 4 stepped on their own: the others stay put, and the two move
    to the bit as they do when all four are stepped."""
    physics, _, command, drive, dyn = started("flexible", 4, 3, limits_speed)
    everyone, *_ = started("flexible", 4, 3, limits_speed)
    before = physics.qpos.copy()
    for _ in range(3):
        physics.step(command, np.array([1, 3]), drive, dyn)
        everyone.step(command, np.arange(4), drive, dyn)
    np.testing.assert_array_equal(physics.qpos[[0, 2]], before[[0, 2]])
    assert (physics.qpos[[1, 3]] != before[[1, 3]]).any(axis=1).all()
    for name in ("qpos", "qvel", "applied_nm", "clamped"):
        np.testing.assert_array_equal(getattr(physics, name)[[1, 3]],
                                      getattr(everyone, name)[[1, 3]])  # fmt: skip


@pytest.mark.parametrize("n", [1, 2])
@pytest.mark.parametrize("limits_speed", [False, True])
def test_a_reset_of_mujoco_is_reported_and_cleared_by_set_state(
    tmp_path, monkeypatch, n, limits_speed
):
    """A robot whose acceleration is out of bounds at its very first physics step (the
    hardest case for rollout, whose reset shows only in the clock) is flagged, the
    others not; `set_state` clears the flag."""
    monkeypatch.chdir(tmp_path)  # MuJoCo appends its warning to ./MUJOCO_LOG.TXT
    physics, states, command, drive, dyn = started("rigid", n, 4, limits_speed)
    physics.models[-1].opt.gravity[:] = 1e20  # q̈ > 1e10: MuJoCo resets this robot
    physics.step(command, np.arange(n), drive, dyn)
    assert physics.bad_acceleration.tolist() == [False] * (n - 1) + [True]
    physics.models[-1].opt.gravity[:] = (0.0, 0.0, -9.81)
    physics.set_state(n - 1, *states[n - 1])
    assert not physics.bad_acceleration[n - 1]
    physics.step(command, np.arange(n), drive, dyn)
    assert not physics.bad_acceleration.any()


def test_usable_cores_follow_affinity_and_omp_num_threads(monkeypatch):
    from irb140_env.sim.physics import usable_cores

    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    # The process's cores: its affinity where the OS has one (Linux), else the machine's.
    if hasattr(os, "sched_getaffinity"):
        cores = len(os.sched_getaffinity(0))
    else:
        cores = os.cpu_count() or 1
    assert usable_cores() == cores
    monkeypatch.setenv("OMP_NUM_THREADS", "1")  # what Ray Tune sets for a 1-CPU trial
    assert usable_cores() == 1
    monkeypatch.setenv("OMP_NUM_THREADS", "4096")  # never above the affinity
    assert usable_cores() == cores
    for ignored in ("", "0", "two"):
        monkeypatch.setenv("OMP_NUM_THREADS", ignored)
        assert usable_cores() >= 1
    # A batched plant on one usable core steps its robots on the calling thread.
    monkeypatch.setenv("OMP_NUM_THREADS", "1")
    from irb140_env.planning.paths import Circle
    from irb140_env.sim.plants import Plants

    assert Plants(Circle(), 8).nthread == 0


@pytest.mark.parametrize("n", [1, 2])
@pytest.mark.parametrize(
    ("integrator", "timestep_s", "substeps"),
    [("implicitfast", 0.002, 2), ("implicit", 0.004, 1), ("rk4", 0.0005, 8)],
)
def test_other_integrators_and_steps_are_mujoco_mj_step_bit_for_bit(
    integrator, timestep_s, substeps, n
):
    """A plant built with any allowed integrator and step is stepped as MuJoCo's own
    loop steps it: a period is `substeps` of its steps, holding the command."""
    robot = RobotParams.nominal()
    model = build_model(robot, timestep_s, integrator, plant="flexible")
    index = plant_indices(model)
    drive, dyn = rows_of([robot] * n, index.flexible)
    qpos, qvel = plant_state(model, POSE, np.array([0.5, -0.5, 0.5]))
    command = np.tile([20.0, -50.0, 10.0], (n, 1))
    physics = Physics([model] * n, index, substeps, limits_speed=False)
    for i in range(n):
        physics.set_state(i, qpos, qvel)
    for _ in range(10):
        physics.step(command, np.arange(n), drive, dyn)
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:] = qpos, qvel
    mujoco.mj_forward(model, data)
    data.ctrl[:] = command[0]
    mujoco.mj_step(model, data, nstep=10 * substeps)
    assert model.opt.integrator == INTEGRATORS[integrator]
    np.testing.assert_array_equal(physics.qpos[n - 1], data.qpos)
    np.testing.assert_array_equal(physics.qvel[n - 1], data.qvel)


def test_the_loop_config_validates_integrator_and_step():
    for bad in ("verlet", "RK4", None):
        with pytest.raises(ValueError, match=r"unknown integrator .*choose from \['euler', "):
            LoopConfig(integrator=bad)
    with pytest.raises(
        ValueError, match=r"physics_timestep_s must be in \(0, 0.004\] s, got 0.008"
    ):
        LoopConfig(control_period_s=0.008, physics_timestep_s=0.008)
    with pytest.raises(ValueError, match="integer multiple"):  # a step longer than a period
        LoopConfig(control_period_s=0.002, physics_timestep_s=0.004)
    for integrator in INTEGRATORS:
        for timestep_s, substeps in ((0.001, 4), (0.002, 2), (0.004, 1)):
            config = LoopConfig(integrator=integrator, physics_timestep_s=timestep_s)
            assert config.substeps == substeps
    assert LoopConfig().integrator == "rk4"  # every env version's plant so far


def test_a_plant_runs_with_a_selected_integrator():
    plants = Plants(Circle(), 2, LoopConfig(plant="flexible", integrator="implicit",
                                             physics_timestep_s=0.002))  # fmt: skip
    assert all(m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICIT for m in plants.models)
    assert all(m.opt.timestep == 0.002 for m in plants.models) and plants.substeps == 2


def test_the_package_uses_no_private_mujoco_api():
    """No private attribute of the bindings (`_address`) and no ctypes lookup of the
    library: what MuJoCo documents only, so that an upgrade cannot break it silently."""
    package = Path(irb140_env.__file__).parent
    for path in package.rglob("*.py"):
        text = path.read_text(encoding="utf-8")
        assert "_address" not in text and "ctypes" not in text, path


@pytest.mark.parametrize("plant", ["rigid", "flexible"])
def test_rollout_is_mj_step_to_the_bit_where_a_joint_limit_acts(plant):
    """Robots driven into joint 2's upper limit, the limit's constraint acting for many
    steps: rollout (several robots, thread-owned MjData) equals each robot's own MjData
    stepped by `mj_step`, because the plant's solver runs cold."""
    robot = RobotParams.nominal()
    models = [build_model(robot, 0.001, "rk4", plant=plant) for _ in range(3)]
    index = plant_indices(models[0])
    assert models[0].jnt_limited[index.link_qpos[1]]
    q0 = np.array([0.1, robot.q_max_rad[1] - 0.01, 0.3])
    qpos, qvel = plant_state(models[0], q0, np.array([0.0, 2.0, 0.0]))
    command = np.tile([0.0, 0.6, 0.0], (3, 1)) * robot.tau_max_nm
    drive, dyn = rows_of([robot] * 3, index.flexible)
    physics = Physics(models, index, SUBSTEPS, limits_speed=True, nthread=2)
    for i in range(3):
        physics.set_state(i, qpos, qvel)
    data = mujoco.MjData(models[0])
    data.qpos[:], data.qvel[:] = qpos, qvel
    mujoco.mj_forward(models[0], data)
    applied, constrained = np.zeros(3), 0
    for _ in range(20):
        physics.step(command, np.arange(3), drive, dyn)
        for _ in range(SUBSTEPS):
            clamp_one(
                index.flexible, drive[0], dyn[0], data.qpos, data.qvel, index.link_qpos,
                index.drive_qpos, index.link_dof, index.drive_dof, command[0], 0.001, applied,
            )  # fmt: skip
            data.ctrl[:] = applied
            mujoco.mj_step(models[0], data)
            constrained += data.nefc > 0
    assert constrained > 20  # the limit acted in most of the 80 steps
    for i in range(3):
        np.testing.assert_array_equal(physics.qpos[i], data.qpos)
        np.testing.assert_array_equal(physics.qvel[i], data.qvel)
