"""The named randomisation presets of each env version.

Presets of `CircleTracking-v0` (`PRESETS`):

| preset | what varies |
|---|---|
| "none" | nothing: the nominal robot, ideal sensors |
| "paper" | link-3 mass and COM, each ×[0.9, 1.1] (the paper's Fig. 10 study) |
| "wide" | every link's mass and COM ×[0.8, 1.2], payload 0–6 kg, Coulomb and viscous |
|        | friction ×[0.5, 1.5], armature ×[0.8, 1.2], encoder noise σ ∈ [0, 2e-5] rad, |
|        | a one-sample control delay with probability 0.5 |

Presets of `CircleTracking-v1` (`PRESETS_V1`; the same names may mean other ranges: each
env version resolves names in its own table). Every v1 preset has the v1 sensors: a
computational delay of at least one sample (the IRC5 applies the torque computed from
a sample one period later), and, on the flexible plant, the quantised motor-side
encoders (17 bits per motor turn through 100:1).

| preset | what varies |
|---|---|
| "nominal" | nothing: the nominal robot; delay 1 sample, no noise |
| "paper" | link-3 mass and COM, each ×[0.9, 1.1]; delay 1 sample |
| "wide" | every link's mass and COM ×[0.8, 1.2], payload 0–6 kg (COM at the flange), |
|        | Coulomb and viscous friction ×[0.5, 1.5], armature ×[0.8, 1.2], encoder |
|        | noise σ ∈ [0, 2e-5] rad; delay 1 sample |
| "industrial" | payload 0–6 kg with its COM at (x, y, z) ∈ [−0.03, 0.03]² × [0, 0.10] m |
|              | in the flange frame (z along the tool), link masses ×[0.85, 1.15], gear |
|              | stiffness ×[0.7, 1.3], Coulomb and viscous friction ×[0.5, 1.5], delay 1–2 |
|              | samples, encoder noise σ ∈ [0, 2e-5] rad |
| "held-out" | outside every training range: payload 6–8 kg (above ABB's rated 6 kg) |
|            | with its COM at (x, y) ∈ [−0.05, 0.05]², z ∈ [0.10, 0.15] m, gear |
|            | stiffness ×[0.5, 0.7], Coulomb and viscous friction ×[1.5, 2.0]; link |
|            | masses ×[0.85, 1.15], delay 1–2 samples, noise σ ∈ [0, 2e-5] rad as |
|            | "industrial". For evaluation only (`EVALUATION_ONLY_PRESETS`) |

Presets of the benchmark's next version (`PRESETS_V2`; wired by the v2 env): the v1
training ranges, every robot feasible on the v2 lap (`planning.PLAN_V2`, planned for the
rated 6 kg payload with a drive speed margin) for >= 95 % of its draws under
`feasibility.RULE_V2` (`irb140_agents/pretrained/feasibility_v2.json`), and the v2 sensors:
velocity from the quantised encoders as a drive computes it, a backward difference
through a first-order low-pass at `VELOCITY_FILTER_HZ_V2` = 100 Hz (why: that
constant's docstring), besides v1's delay and noise.

| preset | what varies (v2 sensors on every preset) |
|---|---|
| "nominal", "paper", "wide", "industrial" | as in v1 |
| "held-out" | outside every training range, inside the arm's rated envelope: payload |
|            | 4-6 kg (ABB's rating is 6 kg) with its COM at (x, y) ∈ [−0.05, 0.05]², |
|            | z ∈ [0.10, 0.15] m, gear stiffness ×[0.5, 0.7], Coulomb and viscous |
|            | friction ×[1.5, 2.0], delay 2 samples (the top of `industrial`'s 1-2: the |
|            | loops model no longer delay); link masses ×[0.85, 1.15] and noise as |
|            | "industrial". For evaluation only |
"""

from __future__ import annotations

import dataclasses
from typing import Any

from .ranges import ONE, Randomization

__all__ = [
    "EVALUATION_ONLY_PRESETS",
    "PRESETS",
    "PRESETS_V1",
    "PRESETS_V2",
    "VELOCITY_FILTER_HZ_V2",
]

PRESETS: dict[str, Randomization] = {
    "none": Randomization(),
    "paper": Randomization(
        link_mass_scale=(ONE, ONE, (0.9, 1.1)), link_com_scale=(ONE, ONE, (0.9, 1.1))
    ),
    "wide": Randomization(
        link_mass_scale=((0.8, 1.2),) * 3,
        link_com_scale=((0.8, 1.2),) * 3,
        payload_kg=(0.0, 6.0),
        coulomb_scale=(0.5, 1.5),
        viscous_scale=(0.5, 1.5),
        armature_scale=(0.8, 1.2),
        encoder_noise_rad=(0.0, 2e-5),
        delay_probability=0.5,
    ),
}


_V1_SENSORS = {"delay_steps": (1, 1)}
_INDUSTRIAL_NOISE_RAD = (0.0, 2e-5)
PRESETS_V1: dict[str, Randomization] = {
    "nominal": Randomization(**_V1_SENSORS),
    "paper": Randomization(
        link_mass_scale=(ONE, ONE, (0.9, 1.1)),
        link_com_scale=(ONE, ONE, (0.9, 1.1)),
        **_V1_SENSORS,
    ),
    "wide": Randomization(
        link_mass_scale=((0.8, 1.2),) * 3,
        link_com_scale=((0.8, 1.2),) * 3,
        payload_kg=(0.0, 6.0),
        coulomb_scale=(0.5, 1.5),
        viscous_scale=(0.5, 1.5),
        armature_scale=(0.8, 1.2),
        encoder_noise_rad=_INDUSTRIAL_NOISE_RAD,
        **_V1_SENSORS,
    ),
    "industrial": Randomization(
        link_mass_scale=((0.85, 1.15),) * 3,
        payload_kg=(0.0, 6.0),
        payload_com_m=((-0.03, 0.03), (-0.03, 0.03), (0.0, 0.10)),
        gear_stiffness_scale=(0.7, 1.3),
        coulomb_scale=(0.5, 1.5),
        viscous_scale=(0.5, 1.5),
        encoder_noise_rad=_INDUSTRIAL_NOISE_RAD,
        delay_steps=(1, 2),
    ),
    "held-out": Randomization(
        link_mass_scale=((0.85, 1.15),) * 3,
        payload_kg=(6.0, 8.0),
        payload_com_m=((-0.05, 0.05), (-0.05, 0.05), (0.10, 0.15)),
        gear_stiffness_scale=(0.5, 0.7),
        coulomb_scale=(1.5, 2.0),
        viscous_scale=(1.5, 2.0),
        encoder_noise_rad=_INDUSTRIAL_NOISE_RAD,
        delay_steps=(1, 2),
    ),
}
VELOCITY_FILTER_HZ_V2 = 100.0
"""Cut-off of the v2 presets' encoder-derived velocity [Hz]. The controller samples at
T = 4 ms (Nyquist 125 Hz); the backward difference (q_k − q_k−1) / T already lags half a
sample, and the 17-bit encoders' step and the presets' noise (<= 2e-5 rad) make it
rough, not wrong (7e-3 rad/s RMS of noise at most). The filter's task is that roughness;
its cost is lag at the gear resonances the loop acts on, 10-27 Hz on the training robots
(13-24 Hz nominal). At 100 Hz its time constant is 1.6 ms (with the difference, 3.6 ms
of lag in all: less than one more sample of delay) and its phase lag 15° at 27 Hz, 6° at
10 Hz. Measured on `paper` (8 robots, seeds 100000-100007, 3 laps, the v1 lap and
tunings, nothing retuned; RMS error [mm] / torque increment): spong-adaptive 0.87 / 0.069
with the true velocity, 1.10 / 0.072 with the raw difference, 1.06 / 0.046 at 100 Hz,
1.23 at 75 Hz, 1.79 at 50 Hz, 4.23 at 25 Hz; the oracle 0.27, 0.41, 0.51, 0.62, 0.91,
1.96. So 100 Hz removes a third of the torque roughness the raw difference adds at no
cost in error, and any lower cut-off costs error faster than it smooths."""
_V2_SENSORS: dict[str, Any] = {"velocity_filter_hz": VELOCITY_FILTER_HZ_V2}
PRESETS_V2: dict[str, Randomization] = {
    **{
        name: dataclasses.replace(PRESETS_V1[name], **_V2_SENSORS)
        for name in ("nominal", "paper", "wide", "industrial")
    },
    "held-out": Randomization(
        link_mass_scale=((0.85, 1.15),) * 3,
        payload_kg=(4.0, 6.0),
        payload_com_m=((-0.05, 0.05), (-0.05, 0.05), (0.10, 0.15)),
        gear_stiffness_scale=(0.5, 0.7),
        coulomb_scale=(1.5, 2.0),
        viscous_scale=(1.5, 2.0),
        encoder_noise_rad=_INDUSTRIAL_NOISE_RAD,
        delay_steps=(2, 2),
        **_V2_SENSORS,
    ),
}
EVALUATION_ONLY_PRESETS = ("held-out",)
"""v1 presets outside every training range: for evaluation, never for training or tuning."""
