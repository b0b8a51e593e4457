"""Robot parameters of the ABB IRB 140, axes 1-3, with the wrist locked at zero.

`RobotParams.nominal()` gives the project's nominal robot. Which numbers are facts
(ABB's product specification, the paper's Table I) and which are the project's
assumptions is recorded per field in `robot.nominal` (`FACTS`, `ASSUMPTIONS`), printed
by `irb140 info`; the mass properties are `robot.inertials`.

Frames: every link frame sits at its joint and is parallel to the base frame at the
zero pose (x forward, z up). Joint 1 turns about +z, joints 2 and 3 about +y, so that
positive q2 tilts the arm forward and positive q3 turns the forearm down (ABB signs).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .dh import chain_frames
from .inertials import LinkInertial, Payload, as_vector, lump_inertials
from .nominal import DH_TABLE, JOINT_ORIGINS, ROS_LINKS

__all__ = ["RobotParams"]

GRAVITY_M_S2 = 9.81


@dataclass(frozen=True, eq=False)
class RobotParams:
    """Everything the kinematics, dynamics and MuJoCo model of the arm depend on.

    Vectors are per axis (1, 2, 3). Use `nominal()` for the project's robot and
    `replace(...)`, `with_link_scaled(...)`, `with_payload(...)` for modified copies.

    Attributes:
        dh: standard DH table of axes 1-6, shape (6, 4): a [m], d [m], alpha [rad],
            offset [rad] (theta_i = q_i + offset_i).
        q_min_rad, q_max_rad: joint position limits, shape (3,) [rad].
        qd_max_rad_s: joint speed limits, shape (3,) [rad/s].
        tau_max_nm: joint torque limits, shape (3,) [N m].
        links: mass properties of links 1, 2 and 3 (link 3 with links 4-6 lumped in).
        link_origins_m: origin of link frame i in the frame of link i-1 at the zero pose,
            shape (3, 3) [m] (link 1 relative to the base).
        flange_m: flange position in the link-3 frame, shape (3,) [m].
        payload: payload at the flange.
        coulomb_nm: Coulomb friction torques, shape (3,) [N m].
        viscous_nm_s_rad: viscous friction coefficients, shape (3,) [N m s/rad].
        armature_kg_m2: reflected motor inertia per axis, shape (3,) [kg m^2]: the rotor
            inertia seen from the link side, N^2 J_rotor (see `rotor_inertia_kg_m2`).
        gravity_m_s2: magnitude of gravity along -z [m/s^2].
        gear_ratio: motor turns per link turn N, shape (3,) [-], > 0.
        gear_stiffness_nm_rad: gearbox spring between motor and link, link side, shape (3,)
            [N m/rad], > 0 (used by the flexible plant only).
        gear_damping_nm_s_rad: gearbox damping, link side, shape (3,) [N m s/rad], >= 0
            (flexible plant only).
        encoder_resolution_bits: motor encoder counts per motor turn = 2**bits, in [8, 32].

    The flexible plant is the standard two-mass (Spong) model per joint: a rotor of
    inertia `armature_kg_m2` (link units) that carries the motor torque and the friction,
    coupled to the link by the gear spring and damper. With `gear_stiffness_nm_rad` -> inf
    it becomes the rigid plant, which puts armature and friction on the link joint.
    """

    dh: np.ndarray
    q_min_rad: np.ndarray
    q_max_rad: np.ndarray
    qd_max_rad_s: np.ndarray
    tau_max_nm: np.ndarray
    links: tuple[LinkInertial, LinkInertial, LinkInertial]
    link_origins_m: np.ndarray
    flange_m: np.ndarray
    payload: Payload = field(default_factory=Payload)
    coulomb_nm: np.ndarray = field(default_factory=lambda: np.zeros(3))
    viscous_nm_s_rad: np.ndarray = field(default_factory=lambda: np.zeros(3))
    armature_kg_m2: np.ndarray = field(default_factory=lambda: np.zeros(3))
    gravity_m_s2: float = GRAVITY_M_S2
    gear_ratio: np.ndarray = field(default_factory=lambda: np.full(3, 100.0))
    gear_stiffness_nm_rad: np.ndarray = field(default_factory=lambda: np.full(3, 1e12))
    gear_damping_nm_s_rad: np.ndarray = field(default_factory=lambda: np.zeros(3))
    encoder_resolution_bits: int = 32

    def __post_init__(self) -> None:
        dh = np.array(self.dh, dtype=float)
        if dh.shape != (6, 4) or not np.all(np.isfinite(dh)):
            raise ValueError(f"dh must be a finite (6, 4) table, got shape {dh.shape}")
        dh.flags.writeable = False
        object.__setattr__(self, "dh", dh)
        for name in (
            "q_min_rad",
            "q_max_rad",
            "qd_max_rad_s",
            "tau_max_nm",
            "flange_m",
            "coulomb_nm",
            "viscous_nm_s_rad",
            "armature_kg_m2",
            "gear_ratio",
            "gear_stiffness_nm_rad",
            "gear_damping_nm_s_rad",
        ):
            object.__setattr__(self, name, as_vector(name, getattr(self, name), 3))
        origins = np.array(self.link_origins_m, dtype=float)
        if origins.shape != (3, 3):
            raise ValueError(f"link_origins_m must have shape (3, 3), got {origins.shape}")
        origins.flags.writeable = False
        object.__setattr__(self, "link_origins_m", origins)
        links = tuple(self.links)
        if len(links) != 3 or not all(isinstance(link, LinkInertial) for link in links):
            raise ValueError("links must be three LinkInertial objects (links 1, 2, 3)")
        object.__setattr__(self, "links", links)
        if not isinstance(self.payload, Payload):
            raise ValueError(f"payload must be a Payload, got {type(self.payload).__name__}")
        bad = np.flatnonzero(self.q_min_rad >= self.q_max_rad)
        if bad.size:
            i = bad[0]
            raise ValueError(
                f"q_min_rad[{i}] = {self.q_min_rad[i]} must be below "
                f"q_max_rad[{i}] = {self.q_max_rad[i]}"
            )
        for name in ("qd_max_rad_s", "tau_max_nm", "gear_ratio", "gear_stiffness_nm_rad"):
            value = getattr(self, name)
            if np.any(value <= 0):
                raise ValueError(f"{name} must be positive, got {value.tolist()}")
        for name in ("coulomb_nm", "viscous_nm_s_rad", "armature_kg_m2", "gear_damping_nm_s_rad"):
            value = getattr(self, name)
            if np.any(value < 0):
                raise ValueError(f"{name} must be >= 0, got {value.tolist()}")
        if not np.isfinite(self.gravity_m_s2) or self.gravity_m_s2 < 0:
            raise ValueError(f"gravity_m_s2 must be >= 0, got {self.gravity_m_s2}")
        bits = self.encoder_resolution_bits
        if isinstance(bits, bool) or not isinstance(bits, int | np.integer) or not 8 <= bits <= 32:
            raise ValueError(f"encoder_resolution_bits must be an integer in [8, 32], got {bits!r}")
        object.__setattr__(self, "encoder_resolution_bits", int(bits))

    # ----------------------------------------------------------------------------- factories
    @classmethod
    def nominal(cls) -> RobotParams:
        """The project's nominal IRB 140 (no payload); see FACTS and ASSUMPTIONS."""
        ros = [LinkInertial(m, com, inertia) for m, com, inertia in ROS_LINKS]
        j3 = JOINT_ORIGINS[2]
        # Links 3-6 in the link-3 frame (all frames are parallel at the zero pose).
        forearm = lump_inertials([ros[i].moved(JOINT_ORIGINS[i] - j3) for i in range(2, 6)])
        return cls(
            dh=np.array(DH_TABLE),
            q_min_rad=np.array([-3.1415, -1.5708, -4.0143]),
            q_max_rad=np.array([3.1415, 1.9199, 0.8727]),
            qd_max_rad_s=np.array([3.4907, 3.4907, 4.5379]),
            tau_max_nm=np.array([250.0, 400.0, 120.0]),
            links=(ros[0], ros[1], forearm),
            link_origins_m=np.array([np.zeros(3), JOINT_ORIGINS[1], j3 - JOINT_ORIGINS[1]]),
            flange_m=JOINT_ORIGINS[5] - j3,
            coulomb_nm=np.array([4.0, 4.0, 2.0]),
            viscous_nm_s_rad=np.array([2.0, 2.0, 1.0]),
            armature_kg_m2=np.array([0.3, 0.3, 0.1]),
            gear_ratio=np.array([100.0, 100.0, 100.0]),
            gear_stiffness_nm_rad=np.array([5.0e4, 5.0e4, 1.5e4]),
            gear_damping_nm_s_rad=np.array([50.0, 50.0, 10.0]),
            encoder_resolution_bits=17,
        )

    def replace(self, **changes: Any) -> RobotParams:
        """A validated copy with the given fields replaced (dataclasses.replace)."""
        unknown = set(changes) - {f.name for f in dataclasses.fields(self)}
        if unknown:
            choices = ", ".join(f.name for f in dataclasses.fields(self))
            raise ValueError(
                f"unknown RobotParams field(s) {sorted(unknown)}; choose from {choices}"
            )
        return dataclasses.replace(self, **changes)

    def with_link_scaled(
        self, link: int, mass_factor: float = 1.0, com_factor: float = 1.0
    ) -> RobotParams:
        """A copy with link `link` (1, 2 or 3) scaled: mass and inertia times `mass_factor`,
        COM vector (in the link frame) times `com_factor`."""
        if link not in (1, 2, 3):
            raise ValueError(f"link must be 1, 2 or 3, got {link!r}")
        links = list(self.links)
        links[link - 1] = links[link - 1].scaled(mass_factor, com_factor)
        return self.replace(links=tuple(links))

    def with_payload(
        self, mass_kg: float, com_m: Any = (0.0, 0.0, 0.0), inertia_kg_m2: Any = None
    ) -> RobotParams:
        """A copy carrying a payload at the flange (COM in flange axes, z along the tool)."""
        inertia = np.zeros((3, 3)) if inertia_kg_m2 is None else inertia_kg_m2
        return self.replace(payload=Payload(mass_kg, com_m, inertia))

    # ---------------------------------------------------------------------------- derived
    @property
    def flange_rotation(self) -> np.ndarray:
        """Rotation from flange axes to link-3 axes (constant: the wrist is locked at zero),
        shape (3, 3). The flange z axis is the forearm direction (+x at the zero pose)."""
        frames = chain_frames(np.zeros(3), self.dh)
        return frames[..., 6, :3, :3]

    def link3_with_payload(self) -> LinkInertial:
        """Link 3 (forearm and wrist) with the payload lumped in, in the link-3 frame."""
        if self.payload.mass_kg == 0:
            return self.links[2]
        rotation = self.flange_rotation
        in_link3 = Payload(
            self.payload.mass_kg,
            self.flange_m + rotation @ self.payload.com_m,
            rotation @ self.payload.inertia_kg_m2 @ rotation.T,
        )
        return lump_inertials([self.links[2], in_link3])

    def body_inertials(self) -> tuple[LinkInertial, LinkInertial, LinkInertial]:
        """The three moving rigid bodies as simulated (payload lumped into link 3)."""
        return (self.links[0], self.links[1], self.link3_with_payload())

    @property
    def rotor_inertia_kg_m2(self) -> np.ndarray:
        """Rotor inertia on the motor side, armature / N^2, shape (3,) [kg m^2]. Derived, so
        that the reflected inertia of the flexible plant is the rigid plant's armature."""
        return self.armature_kg_m2 / self.gear_ratio**2

    @property
    def motor_speed_limit_rad_s(self) -> np.ndarray:
        """Motor speed limit on the motor side, qd_max * N, shape (3,) [rad/s]."""
        return self.qd_max_rad_s * self.gear_ratio

    @property
    def encoder_step_rad(self) -> np.ndarray:
        """Smallest measurable link angle, 2 pi / 2**bits / N, shape (3,) [rad]."""
        return 2 * np.pi / 2.0**self.encoder_resolution_bits / self.gear_ratio

    @property
    def moving_mass_kg(self) -> float:
        """Total mass of links 1-3 and the payload [kg]."""
        return float(sum(b.mass_kg for b in self.body_inertials()))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, RobotParams):
            return NotImplemented
        for f in dataclasses.fields(self):
            a, b = getattr(self, f.name), getattr(other, f.name)
            if isinstance(a, np.ndarray):
                if not np.array_equal(a, b):
                    return False
            elif f.name == "payload":
                if not (
                    a.mass_kg == b.mass_kg
                    and np.array_equal(a.com_m, b.com_m)
                    and np.array_equal(a.inertia_kg_m2, b.inertia_kg_m2)
                ):
                    return False
            elif a != b:
                return False
        return True

    __hash__ = None  # type: ignore[assignment]
