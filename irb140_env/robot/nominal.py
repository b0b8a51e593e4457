"""The nominal IRB 140's numbers (axes 1-3, the wrist locked at zero) and where each
comes from: the DH table, the links' mass properties and joint origins that
`RobotParams.nominal()` builds the project's robot from, and the record of which numbers
are facts and which are assumptions (`FACTS`, `ASSUMPTIONS`, printed by `irb140 info`).
"""

from __future__ import annotations

import numpy as np

__all__ = ["ASSUMPTIONS", "DH_TABLE", "FACTS", "JOINT_ORIGINS", "ROS_LINKS"]

# Standard DH rows (a [m], d [m], alpha [rad], offset [rad]) for axes 1-6; theta_i = q_i + offset_i.
# Source: ABB IRB 140 product specification dimensions (docs/facts.md, "Robot facts").
DH_TABLE = (
    (0.070, 0.352, -np.pi / 2, 0.0),
    (0.360, 0.0, 0.0, -np.pi / 2),
    (0.0, 0.0, -np.pi / 2, 0.0),
    (0.0, 0.380, np.pi / 2, 0.0),
    (0.0, 0.0, -np.pi / 2, 0.0),
    (0.0, 0.065, 0.0, np.pi),
)

# Mesh-volume estimates (uniform density, 98 kg in all) from a public ROS description of
# the IRB 140: mass [kg], COM in the link frame [m], (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) about
# the COM [kg m^2]. No identified values are public (docs/facts.md, "Link inertials").
ROS_LINKS = (
    (34.56, (0.0281, 0.0438, 0.2634), (0.5087, 0.4612, 0.4567, -0.0014, -0.0524, -0.0688)),
    (15.99, (-0.0097, -0.0924, 0.1983), (0.3286, 0.2775, 0.0948, 0.0010, -0.0038, 0.0379)),
    (16.9793, (0.0196, 0.0725, -0.0057), (0.0682, 0.1990, 0.1823, 0.0063, 0.004, 0.0007)),
    (3.7398, (0.0726, -0.0012, -0.0014), (0.0073, 0.0153, 0.0172, 0.0004, -0.0001, 0.0)),
    (0.3039, (-0.0014, 0.0006, -0.0002), (0.001, 0.002, 0.001, 0.0, 0.0, 0.0)),
    (0.0549, (-0.013, 0.0, 0.0), (1e-5, 1e-5, 1e-5, 0.0, 0.0, 0.0)),
)
# Joint origins j1..j6 in the base frame at the zero pose [m] (same ROS description).
_J2 = np.array([0.07, 0.0, 0.352])
_J3 = _J2 + np.array([0.0, -0.065, 0.360])
_J4 = _J3 + np.array([0.239, 0.065, 0.0])
_J5 = _J4 + np.array([0.141, 0.0, 0.0])
_J6 = _J5 + np.array([0.065, 0.0, 0.0])
JOINT_ORIGINS = (np.zeros(3), _J2, _J3, _J4, _J5, _J6)

FACTS: dict[str, str] = {
    "dh": "ABB IRB 140 product specification dimensions (standard DH, ABB signs)",
    "q_min_rad / q_max_rad": "ABB product specification = the paper's Table I",
    "qd_max_rad_s": "ABB product specification = the paper's Table I",
    "total robot mass 98 kg": "ABB product specification",
    "max payload 6 kg": "ABB product specification",
}
ASSUMPTIONS: dict[str, str] = {
    "links (mass, COM, inertia)": "mesh-volume estimates at uniform density from a public "
    "ROS description (no identified values are public); links 4-6 lumped into link 3",
    "tau_max_nm": "not public; axis 1 from the +-250 N m base torque in ABB's foundation "
    "loads, axes 2-3 chosen so that the paper's 0.915 s lap is feasible with a 6 kg payload",
    "coulomb_nm / viscous_nm_s_rad": "not public; small values of the order seen on "
    "comparable arms, for the simulated plant (the controllers know them only if asked)",
    "armature_kg_m2": "not public; reflected rotor inertia of a small servo through ~100:1 gearing",
    "payload": "none by default; the flange frame's z axis points along the forearm",
    "gear_ratio": "not public; 100:1 on every axis, so that the motor speed limits "
    "(Table I x N: 3333, 3333, 4333 rpm) are those of common AC servo motors",
    "rotor inertia (derived)": "armature / N^2 (3e-5, 3e-5, 1e-5 kg m^2), so that the "
    "flexible plant's reflected inertia equals the rigid plant's armature",
    "gear_stiffness_nm_rad": "not public; 5e4, 5e4, 1.5e4 N m/rad put the locked-rotor "
    "eigenfrequencies of the nominal arm on the paper's circle at 13-22 Hz (axis 1), "
    "15-19 Hz (axis 2) and 24 Hz (axis 3), inside 10-30 Hz, the project's assumption of "
    "where the lowest resonances of a 6 kg-class arm lie (no identified values are public; "
    "flexible plant only)",
    "gear_damping_nm_s_rad": "not public; 50, 50, 10 N m s/rad, about 5 % of critical "
    "damping of the locked-rotor modes (flexible plant only)",
    "encoder_resolution_bits": "not public; 17 bits per motor turn, a common servo encoder "
    "(link-side step 4.8e-7 rad through 100:1)",
}
