"""The physics of N robots for one control period, on MuJoCo's public Python API, with
the drives' speed clamp (`drive.clamp_one`) evaluated before every physics step when it
is on.

Two ways to step, the same physics steps:

- **One robot** (the single env and `ClosedLoop`): its own persistent MjData, stepped by
  `mujoco.mj_step`. Without the clamp a period is one `mj_step(m, d, nstep=substeps)`
  call holding the command; with it, `substeps` pairs of a compiled clamp call
  (`_clamp_into`: the torque from the state at the step's start, written into `d.ctrl`)
  and `mj_step(m, d)`. The robot's MjData stays live for rendering and kinematics.
- **Several robots** (the batched loops): `mujoco.rollout` on a persistent pool of
  threads, each robot on its own MjModel, from the robots' states (`state`, MuJoCo's
  `mjSTATE_FULLPHYSICS` layout). Without the clamp a period is one rollout call of
  `substeps` steps; with it, `substeps` pairs of one compiled clamp call for all robots
  (`_clamp_rows`) and one rollout call of one step. The whole period runs in C with the
  GIL released, where stepping MjData robot by robot from Python held it between every
  call (measured: 2 threads stepped 64 robots 1.0-1.2x as fast as one, rollout 1.6-1.8x).

Both are MuJoCo's own loop bit for bit (`tests/test_physics.py`), also where a joint
limit's constraint acts: the plant's constraint solver runs cold (`build_model` disables
MuJoCo's warm start), so a step depends on the state and the torque only, not on what
the MjData that ran it held before, which is what lets a stateless rollout match.

Why the clamp is still hand-written and not a MuJoCo mechanism: docs/physics.md.
"""

from __future__ import annotations

import os

import mujoco
import numpy as np
from mujoco import rollout as mj_rollout
from numba import njit

from ..robot.model_layout import PlantIndices
from .drive import clamp_one

__all__ = ["Physics", "usable_cores"]

_STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS
_CONTROL = int(mujoco.mjtState.mjSTATE_CTRL)
_RESET_WARNINGS = tuple(
    int(w)
    for w in (
        mujoco.mjtWarning.mjWARN_BADQPOS,
        mujoco.mjtWarning.mjWARN_BADQVEL,
        mujoco.mjtWarning.mjWARN_BADQACC,
    )
)
"""The warnings with which MuJoCo resets a simulation (`mj_step`'s checks)."""
CLOCK_START_S = 1.0
"""The physics clock of every robot stepped by rollout starts here, not at 0: MuJoCo
resets a simulation whose position, velocity or acceleration is bad (clock back to 0),
and the clock running backwards is how a rollout shows that reset (the dynamics do not
depend on the clock)."""


def usable_cores() -> int:
    """The cores this process may keep busy: those of its CPU affinity (`taskset`,
    SLURM, containers), at most `OMP_NUM_THREADS` where that is set to a positive
    integer (Ray Tune sets it to a trial's CPUs; so do many cluster scripts), >= 1."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    cores = cores or 1
    limit = os.environ.get("OMP_NUM_THREADS", "").strip()
    if limit.isdigit() and int(limit) > 0:
        cores = min(cores, int(limit))
    return max(1, cores)


@njit(cache=True, nogil=True)
def _clamp_into(
    flexible, drives, bodies, i, qpos, qvel, link_q, drive_q, link_d, drive_d, command, dt_s,
    ctrl, total,
):  # fmt: skip
    """The drives' torque of robot i (its rows of drives, bodies (N,)) for the physics
    step starting at (qpos (nq,), qvel (nv,)): `clamp_one` of command (3,) [N m] written
    into ctrl (3,) (the robot's `MjData.ctrl`) and added to total (3,) [N m]; True if
    the clamp changed it. (The whole arrays, not robot i's records, cross into compiled
    code: a record scalar costs ~3 µs more per call to hand over.)"""
    acted = clamp_one(
        flexible, drives[i], bodies[i], qpos, qvel, link_q, drive_q, link_d, drive_d, command,
        dt_s, ctrl,
    )  # fmt: skip
    for j in range(3):
        total[j] += ctrl[j]
    return acted


@njit(cache=True, nogil=True)
def _clamp_rows(
    flexible, drives, bodies, rows, states, qpos_at, qvel_at, nq, nv, link_q, drive_q,
    link_d, drive_d, command, dt_s, control, totals, acted,
):  # fmt: skip
    """The drives' torques of the robots rows (k,) for the physics step starting at
    their states (k, nstate) (`mjSTATE_FULLPHYSICS`: qpos at qpos_at, qvel at qvel_at):
    `clamp_one` of their commands (rows of command (N, 3) [N m]) written into control
    (k, 3), added to their rows of totals (N, 3); acted (N,) set where the clamp changed
    a torque."""
    for k in range(rows.size):
        i = rows[k]
        qpos = states[k, qpos_at : qpos_at + nq]
        qvel = states[k, qvel_at : qvel_at + nv]
        out = control[k]
        if clamp_one(
            flexible, drives[i], bodies[i], qpos, qvel, link_q, drive_q, link_d, drive_d,
            command[i], dt_s, out,
        ):  # fmt: skip
            acted[i] = True
        for j in range(3):
            totals[i, j] += out[j]


class Physics:
    """The plants of N robots stepped a period at a time (module docstring: one robot on
    its own MjData, several through `mujoco.rollout`).

    Args:
        models: N compiled plants from `robot.model.build_model` (same plant kind); each
            may be written in place (`apply_params`) between periods.
        index: their `PlantIndices`.
        substeps: physics steps per control period.
        limits_speed: the drives' speed clamp on.
        nthread: rollout's threads for several robots (<= 1: the calling thread only).

    Attributes: datas (list of MjData: one robot's is its live state; with several
    robots each holds its robot's state at its last `set_state`, the current one being
    `state`), state (N, nstate) each robot's `mjSTATE_FULLPHYSICS` state (several robots;
    None for one), qpos (N, nq), qvel (N, nv) the state after the last `step` of each
    robot (or its `set_state`), applied_nm (N, 3) the mean torque the drives applied,
    clamped (N,) the speed clamp acted, bad_acceleration (N,) MuJoCo reset the robot's
    simulation (bad position, velocity or acceleration) since its last `set_state`.
    """

    def __init__(
        self,
        models: list[mujoco.MjModel],
        index: PlantIndices,
        substeps: int,
        limits_speed: bool,
        nthread: int = 0,
    ) -> None:
        self.models = models
        self.datas = [mujoco.MjData(m) for m in models]
        self.index = index
        self.substeps = int(substeps)
        self.limits_speed = bool(limits_speed)
        n, nq, nv = len(models), models[0].nq, models[0].nv
        self._totals = np.zeros((n, 3))
        self.dt_s = float(models[0].opt.timestep)
        self.qpos = np.zeros((n, nq))
        self.qvel = np.zeros((n, nv))
        self.applied_nm = np.zeros((n, 3))
        self.clamped = np.zeros(n, dtype=bool)
        self.bad_acceleration = np.zeros(n, dtype=bool)
        self.nthread = max(int(nthread), 1)
        self.uses_rollout = n > 1
        self.state = None
        self._rollout = None
        if not self.uses_rollout:
            # The bindings' arrays (and warning records) are views of the MjData's own
            # buffers, fixed for its life: looked up once, not at every physics step.
            data = self.datas[0]
            resets = tuple(data.warning[w] for w in _RESET_WARNINGS)
            self._robot = (models[0], data, data.qpos, data.qvel, data.ctrl, resets)
            return
        model = models[0]
        nstate = mujoco.mj_stateSize(model, _STATE)
        self._qpos_at = mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_TIME)
        self._qvel_at = self._qpos_at + nq
        self.state = np.zeros((n, nstate))
        # Rollout's inputs and outputs, allocated once: a period's steps (no clamp), or
        # one step per call, ping-ponged between two state buffers (clamp).
        self._period_control = np.zeros((n, self.substeps, model.nu))
        self._period_states = np.zeros((n, self.substeps, nstate))
        self._step_control = np.zeros((n, 1, model.nu))
        self._step_states = (np.zeros((n, 1, nstate)), np.zeros((n, 1, nstate)))
        self._scratch = [mujoco.MjData(model) for _ in range(self.nthread)]
        self._rollout = mj_rollout.Rollout(nthread=self.nthread if self.nthread > 1 else 0)

    def set_state(self, i: int, qpos: np.ndarray, qvel: np.ndarray) -> None:
        """Start robot i from (qpos, qvel): its MjData reset (warnings cleared), the state
        written and forwarded (`mj_forward`), as a fresh simulation."""
        model, data = self.models[i], self.datas[i]
        mujoco.mj_resetData(model, data)
        data.qpos[:], data.qvel[:] = qpos, qvel
        mujoco.mj_forward(model, data)
        self.qpos[i], self.qvel[i] = data.qpos, data.qvel
        self.bad_acceleration[i] = False
        if self.state is not None:
            mujoco.mj_getState(model, data, self.state[i], _STATE)
            self.state[i, 0] = CLOCK_START_S

    def step(
        self, command_nm: np.ndarray, rows: np.ndarray, drives: np.ndarray, bodies: np.ndarray
    ) -> None:
        """Step the robots `rows` (int array) one control period holding command_nm
        (N, 3) [N m] (already within the torque limits), with the drives (N,) `DRIVES`
        and true bodies (N,) `BODIES` records of `drive.drive_params` for the clamp;
        other rows untouched."""
        if rows.size == 0:
            return
        if self.uses_rollout:
            self._roll_rows(command_nm, rows, drives, bodies)
        else:
            self._step_one(command_nm, drives, bodies)

    def _step_one(self, command_nm, drives, bodies) -> None:
        """One control period of the one robot, on its own MjData."""
        index, substeps, dt_s = self.index, self.substeps, self.dt_s
        model, data, qpos, qvel, ctrl, (bad_qpos, bad_qvel, bad_qacc) = self._robot
        command = command_nm[0]
        acted = False
        if self.limits_speed:
            total = self._totals[0]
            total[:] = 0.0
            for _ in range(substeps):
                acted |= _clamp_into(
                    index.flexible, drives, bodies, 0, qpos, qvel, index.link_qpos,
                    index.drive_qpos, index.link_dof, index.drive_dof, command, dt_s, ctrl,
                    total,
                )  # fmt: skip
                mujoco.mj_step(model, data)
        else:
            ctrl[:] = command
            mujoco.mj_step(model, data, nstep=substeps)
        # unclamped: the command itself, not a rounded mean
        self.applied_nm[0] = self._totals[0] / substeps if acted else command
        self.clamped[0] = acted
        self.bad_acceleration[0] = bad_qpos.number + bad_qvel.number + bad_qacc.number > 0
        self.qpos[0], self.qvel[0] = qpos, qvel

    def _roll_rows(self, command_nm, rows, drives, bodies) -> None:
        """One control period of the robots rows through `mujoco.rollout`."""
        k, substeps = rows.size, self.substeps
        every = k == len(self.models)
        models = self.models if every else [self.models[i] for i in rows.tolist()]
        start = self.state if every else self.state[rows]
        if not self.limits_speed:
            control, states = self._period_control[:k], self._period_states[:k]
            control[:] = command_nm[rows, None, :]
            self._roll(models, start, control, substeps, states)
            end = states[:, -1]
            self.applied_nm[rows] = command_nm[rows]
            self.clamped[rows] = False
        else:
            index, control = self.index, self._step_control[:k]
            totals, acted = self._totals, self.clamped
            totals[rows] = 0.0
            acted[rows] = False
            current = start
            for s in range(substeps):
                _clamp_rows(
                    index.flexible, drives, bodies, rows, current, self._qpos_at,
                    self._qvel_at, self.qpos.shape[1], self.qvel.shape[1], index.link_qpos,
                    index.drive_qpos, index.link_dof, index.drive_dof, command_nm, self.dt_s,
                    control[:, 0], totals, acted,
                )  # fmt: skip
                following = self._step_states[s % 2][:k]
                self._roll(models, current, control, 1, following)
                current = following[:, 0]
            end = current
            clamped = acted[rows]
            # unclamped: the command itself, not a rounded mean
            self.applied_nm[rows] = np.where(
                clamped[:, None], totals[rows] / substeps, command_nm[rows]
            )
        # A reset anywhere in the period puts the clock back to within one period of 0,
        # below its start (>= CLOCK_START_S): one comparison finds it.
        self.bad_acceleration[rows] |= end[:, 0] < start[:, 0]
        self.state[rows] = end
        self.qpos[rows] = end[:, self._qpos_at : self._qvel_at]
        self.qvel[rows] = end[:, self._qvel_at : self._qvel_at + self.qvel.shape[1]]

    def _roll(self, models, start, control, nstep, states) -> None:
        """One rollout call: the robots of models from start (k, nstate) under control
        (k, nstep, nu), their states after each step written into states (k, nstep,
        nstate). One chunk of robots per thread: the robots cost the same, and MuJoCo's
        default (10 chunks a thread) measured 0.7-0.9x as fast at 64 robots."""
        chunk = -(-len(models) // self.nthread)
        self._rollout.rollout(
            models, self._scratch, start, control, nstep=nstep, state=states,
            control_spec=_CONTROL, skip_checks=True, chunk_size=chunk,
        )  # fmt: skip

    def close(self) -> None:
        if self._rollout is not None:
            self._rollout.close()
            self._rollout = None
