"""The physics of N robots for one control period, on MuJoCo's public Python API: each
robot's own MjModel and persistent MjData, stepped by `mujoco.mj_step`, with the drives'
speed clamp (`drive.clamp_one`) evaluated before every physics step when it is on.

A period of one robot is, without the clamp, one `mj_step(m, d, nstep=substeps)` call
holding the command; with it, `substeps` pairs of a compiled clamp call (`_clamp_into`:
the torque from the state at the step's start, written into `d.ctrl`) and
`mj_step(m, d)`. Both are the same physics steps as MuJoCo's own loop, bit for bit
(`tests/test_physics.py`).

Why not `mujoco.rollout`: the clamp acts per physics step from the state at the step's
start, so a period is `substeps` decisions, i.e. `substeps` rollout calls, each copying
every robot's full state in and out and leaving the robots' MjData (which the loops,
the renderer and the tests read) behind. Measured (docs/physics.md): one rollout call
per physics step costs 2.2x the earlier compiled kernel (private addresses) for one
flexible robot and 0.84x for 64; this loop costs 1.03-1.15x of its CPU time per
robot-period (the flexible plant's clamp the most).

Threads: `mujoco.mj_step` releases the GIL (measured: a Python loop keeps running beside
it), so a pool of threads steps disjoint robots at once (MuJoCo is thread-safe across
MjData); the Python between the calls runs one thread at a time.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import mujoco
import numpy as np
from numba import njit

from ..robot.model_layout import PlantIndices
from .drive import clamp_one

__all__ = ["Physics", "usable_cores"]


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


class Physics:
    """The plants of N robots, one persistent MjData each, stepped a period at a time.

    Args:
        models: N compiled plants from `robot.model.build_model` (same plant kind); each
            may be written in place (`apply_params`) between periods.
        index: their `PlantIndices`.
        substeps: physics steps per control period.
        limits_speed: the drives' speed clamp on.
        nthread: threads stepping disjoint robots (<= 1: the calling thread only).

    Attributes: datas (list of MjData), qpos (N, nq), qvel (N, nv) the state after the
    last `step` of each robot (or its `set_state`), applied_nm (N, 3) the mean torque the
    drives applied, clamped (N,) the speed clamp acted, bad_acceleration (N,) MuJoCo
    reset the state for a bad acceleration since the last `set_state`.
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
        # The bindings' arrays (and warning records) are views of each MjData's own
        # buffers, fixed for its life: looked up once, not at every physics step.
        bad = int(mujoco.mjtWarning.mjWARN_BADQACC)
        self._robots = [
            (m, d, d.qpos, d.qvel, d.ctrl, d.warning[bad])
            for m, d in zip(models, self.datas, strict=True)
        ]
        self._totals = np.zeros((n, 3))
        self.dt_s = float(models[0].opt.timestep)
        self.qpos = np.zeros((n, nq))
        self.qvel = np.zeros((n, nv))
        self.applied_nm = np.zeros((n, 3))
        self.clamped = np.zeros(n, dtype=bool)
        self.bad_acceleration = np.zeros(n, dtype=bool)
        self.nthread = max(int(nthread), 1)
        self._pool = ThreadPoolExecutor(self.nthread - 1) if self.nthread > 1 else None

    def set_state(self, i: int, qpos: np.ndarray, qvel: np.ndarray) -> None:
        """Start robot i from (qpos, qvel): its MjData reset (warnings cleared), the state
        written and forwarded (`mj_forward`), as a fresh simulation."""
        model, data = self.models[i], self.datas[i]
        mujoco.mj_resetData(model, data)
        data.qpos[:], data.qvel[:] = qpos, qvel
        mujoco.mj_forward(model, data)
        self.qpos[i], self.qvel[i] = data.qpos, data.qvel
        self.bad_acceleration[i] = False

    def step(
        self, command_nm: np.ndarray, rows: np.ndarray, drives: np.ndarray, bodies: np.ndarray
    ) -> None:
        """Step the robots `rows` (int array) one control period holding command_nm
        (N, 3) [N m] (already within the torque limits), with the drives (N,) `DRIVES`
        and true bodies (N,) `BODIES` records of `drive.drive_params` for the clamp;
        other rows untouched."""
        if self._pool is None or rows.size < 2 * self.nthread:
            self._step_rows(command_nm, rows, drives, bodies)
            return
        chunks = np.array_split(rows, self.nthread)
        futures = [
            self._pool.submit(self._step_rows, command_nm, c, drives, bodies) for c in chunks[1:]
        ]
        self._step_rows(command_nm, chunks[0], drives, bodies)
        for future in futures:
            future.result()

    def _step_rows(self, command_nm, rows, drives, bodies) -> None:
        """One control period of each robot of rows, on the calling thread."""
        index, substeps, dt_s = self.index, self.substeps, self.dt_s
        flexible, limits_speed, totals = index.flexible, self.limits_speed, self._totals
        link_q, drive_q, link_d, drive_d = (
            index.link_qpos, index.drive_qpos, index.link_dof, index.drive_dof,
        )  # fmt: skip
        step = mujoco.mj_step
        for i in rows.tolist():
            model, data, qpos, qvel, ctrl, warning = self._robots[i]
            command = command_nm[i]
            acted = False
            if limits_speed:
                total = totals[i]
                total[:] = 0.0
                for _ in range(substeps):
                    acted |= _clamp_into(
                        flexible, drives, bodies, i, qpos, qvel, link_q, drive_q, link_d,
                        drive_d, command, dt_s, ctrl, total,
                    )  # fmt: skip
                    step(model, data)
            else:
                ctrl[:] = command
                step(model, data, nstep=substeps)
            # unclamped: the command itself, not a rounded mean
            self.applied_nm[i] = totals[i] / substeps if acted else command
            self.clamped[i] = acted
            self.bad_acceleration[i] = warning.number > 0
            self.qpos[i], self.qvel[i] = qpos, qvel

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None
