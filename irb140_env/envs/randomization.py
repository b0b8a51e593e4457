"""Domain randomisation of the simulated robot: presets and user-given ranges.

A `Randomization` holds one (low, high) range per quantity; `sample(rng)` draws a plant
(`RobotParams`) and a sensor model (`MeasurementConfig`) uniformly within them. Scales
multiply the nominal value; the controller keeps the nominal estimates throughout.

Presets:

| preset | what varies |
|---|---|
| "none" | nothing: the nominal robot, ideal sensors |
| "paper" | link-3 mass and COM, each ×[0.9, 1.1] (the paper's Fig. 10 study) |
| "wide" | every link's mass and COM ×[0.8, 1.2], payload 0–6 kg, Coulomb and viscous |
|        | friction ×[0.5, 1.5], armature ×[0.8, 1.2], encoder noise σ ∈ [0, 2e-5] rad, |
|        | a one-sample control delay with probability 0.5 |
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..robot.params import RobotParams
from ..sim.measurement import MeasurementConfig

__all__ = ["Randomization", "PRESETS", "make_randomization"]

Range = tuple[float, float]
_ONE: Range = (1.0, 1.0)


@dataclass(frozen=True)
class Randomization:
    """Uniform ranges of the randomised quantities (all default to "no change").

    Attributes:
        link_mass_scale: per link 1..3, factor on mass and inertia.
        link_com_scale: per link 1..3, factor on the COM vector in the link frame.
        payload_kg: payload at the flange [kg] (COM at the flange).
        coulomb_scale, viscous_scale, armature_scale: factors on the nominal values,
            one draw per joint.
        encoder_noise_rad: standard deviation of the encoder noise [rad].
        delay_probability: probability of a one-sample control delay in an episode.
        velocity_filter_hz: cut-off of the differentiated-encoder velocity [Hz], or None
            for the true velocity (not randomised).
    """

    link_mass_scale: tuple[Range, Range, Range] = (_ONE, _ONE, _ONE)
    link_com_scale: tuple[Range, Range, Range] = (_ONE, _ONE, _ONE)
    payload_kg: Range = (0.0, 0.0)
    coulomb_scale: Range = _ONE
    viscous_scale: Range = _ONE
    armature_scale: Range = _ONE
    encoder_noise_rad: Range = (0.0, 0.0)
    delay_probability: float = 0.0
    velocity_filter_hz: float | None = None

    def __post_init__(self) -> None:
        for name in ("link_mass_scale", "link_com_scale"):
            ranges = getattr(self, name)
            if len(ranges) != 3:
                raise ValueError(f"{name} needs one (low, high) range per link, got {ranges!r}")
            for link_range in ranges:
                _check_range(name, link_range, low_bound=1e-3 if "mass" in name else None)
        _check_range("payload_kg", self.payload_kg, low_bound=0.0)
        for name in ("coulomb_scale", "viscous_scale", "armature_scale"):
            _check_range(name, getattr(self, name), low_bound=0.0)
        _check_range("encoder_noise_rad", self.encoder_noise_rad, low_bound=0.0)
        if not 0.0 <= self.delay_probability <= 1.0:
            raise ValueError(f"delay_probability must be in [0, 1], got {self.delay_probability}")

    @classmethod
    def from_dict(cls, ranges: dict[str, Any]) -> Randomization:
        """Build from a user dict; per-link entries accept one range for all three links.

        Raises:
            ValueError: an unknown key (listing the allowed ones) or a bad range.
        """
        fields = {f.name for f in dataclasses.fields(cls)}
        unknown = set(ranges) - fields
        if unknown:
            raise ValueError(
                f"unknown randomization key(s) {sorted(unknown)}; choose from {sorted(fields)}"
            )
        values = dict(ranges)
        for name in ("link_mass_scale", "link_com_scale"):
            if name in values and np.ndim(values[name]) == 1:
                values[name] = (tuple(values[name]),) * 3
            if name in values:
                values[name] = tuple(tuple(map(float, r)) for r in values[name])
        for name in (
            "payload_kg",
            "coulomb_scale",
            "viscous_scale",
            "armature_scale",
            "encoder_noise_rad",
        ):
            if name in values:
                values[name] = tuple(map(float, values[name]))
        return cls(**values)

    def sample(
        self, rng: np.random.Generator, nominal: RobotParams | None = None
    ) -> tuple[RobotParams, MeasurementConfig]:
        """Draw a plant and a sensor model. The number of draws is fixed, so that the same
        generator state gives the same robot whatever the ranges."""
        nominal = nominal or RobotParams.nominal()
        draws = rng.uniform(size=18)
        take = iter(draws)

        def uniform(value_range: Range) -> float:
            low, high = value_range
            return low + (high - low) * next(take)

        params = nominal
        for link in (1, 2, 3):
            mass = uniform(self.link_mass_scale[link - 1])
            com = uniform(self.link_com_scale[link - 1])
            if mass != 1.0 or com != 1.0:
                params = params.with_link_scaled(link, mass, com)
        payload = uniform(self.payload_kg)
        coulomb = np.array([uniform(self.coulomb_scale) for _ in range(3)])
        viscous = np.array([uniform(self.viscous_scale) for _ in range(3)])
        armature = np.array([uniform(self.armature_scale) for _ in range(3)])
        noise = float(uniform(self.encoder_noise_rad))
        delay = int(next(take) < self.delay_probability)
        params = params.replace(
            coulomb_nm=nominal.coulomb_nm * coulomb,
            viscous_nm_s_rad=nominal.viscous_nm_s_rad * viscous,
            armature_kg_m2=nominal.armature_kg_m2 * armature,
        )
        if payload > 0:
            params = params.with_payload(payload)
        sensors = MeasurementConfig(
            encoder_noise_rad=noise, velocity_filter_hz=self.velocity_filter_hz, delay_steps=delay
        )
        return params, sensors


def _check_range(name: str, value_range: Any, low_bound: float | None = None) -> None:
    try:
        low, high = (float(v) for v in value_range)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a (low, high) pair, got {value_range!r}") from None
    if not (np.isfinite(low) and np.isfinite(high) and low <= high):
        raise ValueError(f"{name} must satisfy low <= high (finite), got {value_range!r}")
    if low_bound is not None and low < low_bound:
        raise ValueError(f"{name} must be >= {low_bound}, got {value_range!r}")


PRESETS: dict[str, Randomization] = {
    "none": Randomization(),
    "paper": Randomization(
        link_mass_scale=(_ONE, _ONE, (0.9, 1.1)), link_com_scale=(_ONE, _ONE, (0.9, 1.1))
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


def make_randomization(spec: str | dict | Randomization) -> Randomization:
    """A preset name, a dict of ranges, or a `Randomization` -> `Randomization`.

    Raises:
        ValueError: an unknown preset (listing the choices) or bad ranges.
    """
    if isinstance(spec, Randomization):
        return spec
    if isinstance(spec, dict):
        return Randomization.from_dict(spec)
    if isinstance(spec, str) and spec in PRESETS:
        return PRESETS[spec]
    raise ValueError(
        f"unknown randomization {spec!r}; choose from {sorted(PRESETS)} or pass a dict of ranges"
    )
