"""Where each axis lives in a model compiled by `robot.model.build_model`: the names of
its joints, rotors, gear tendons and bodies, and their addresses in `qpos` / `qvel`
(`PlantIndices`, `plant_indices`), for either plant."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

__all__ = [
    "BODY_NAMES",
    "GEAR_NAMES",
    "JOINT_NAMES",
    "ROTOR_NAMES",
    "PlantIndices",
    "plant_indices",
]

JOINT_NAMES = ("q1", "q2", "q3")
ROTOR_NAMES = ("m1", "m2", "m3")
GEAR_NAMES = ("gear1", "gear2", "gear3")
BODY_NAMES = ("link1", "link2", "link3")


@dataclass(frozen=True)
class PlantIndices:
    """Where each axis lives in a model from `build_model`.

    Attributes:
        flexible: True for the flexible plant.
        link_qpos, link_dof: the link joints q1..q3 in qpos / qvel, shape (3,).
        drive_qpos, drive_dof: the joints the motors drive and that carry armature and
            friction: the rotors m1..m3 on the flexible plant, the links on the rigid one.
        gear_tendon: tendon ids of the gear springs, shape (3,) (empty when rigid).
    """

    flexible: bool
    link_qpos: np.ndarray
    link_dof: np.ndarray
    drive_qpos: np.ndarray
    drive_dof: np.ndarray
    gear_tendon: np.ndarray


def plant_indices(model: mujoco.MjModel) -> PlantIndices:
    """The `PlantIndices` of a model compiled by `build_model` (either plant)."""
    flexible = model.nv == 6
    if model.nv not in (3, 6) or model.nu != 3:
        raise ValueError("plant_indices needs a model built by irb140_env.robot.build_model")
    links = [model.joint(name) for name in JOINT_NAMES]
    drives = [model.joint(name) for name in ROTOR_NAMES] if flexible else links
    gears = [model.tendon(name).id for name in GEAR_NAMES] if flexible else []
    return PlantIndices(
        flexible=flexible,
        link_qpos=np.array([int(j.qposadr[0]) for j in links]),
        link_dof=np.array([int(j.dofadr[0]) for j in links]),
        drive_qpos=np.array([int(j.qposadr[0]) for j in drives]),
        drive_dof=np.array([int(j.dofadr[0]) for j in drives]),
        gear_tendon=np.array(gears, dtype=int),
    )
