"""Domain randomisation of the simulated robot: the ranges (`Randomization`).

A `Randomization` holds one (low, high) range per quantity; `sample(rng)` draws a plant
(`RobotParams`) and a sensor model (`MeasurementConfig`) uniformly within them. Scales
multiply the nominal value; the controller keeps the nominal estimates throughout.

Streams: `sample` draws a fixed number of uniforms, whatever the ranges, so that one
generator state gives the same robot (and the draws after it the same start) under
every preset of a version: 18 for the v0 fields (`DRAWS_V0`), and 7 more for the v1
fields (gear stiffness, payload COM, delay range: `DRAWS_V1` = 25 in all) when
`extended` (always in `CircleTracking-v1`; in v0 only for a `Randomization` that sets a
v1 field, so that every v0 robot is drawn exactly as before).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import numpy as np

from ...argtypes import MAX_PAYLOAD_KG
from ...robot.params import RobotParams
from ...sim.measurement import DELAY_STEPS, MeasurementConfig
from ..validation import check_integer, check_real

__all__ = ["DRAWS_V0", "DRAWS_V1", "ONE", "Randomization"]

Range = tuple[float, float]
ONE: Range = (1.0, 1.0)
"""The range of a factor that does not vary."""
_ORIGIN: tuple[Range, Range, Range] = ((0.0, 0.0),) * 3
DRAWS_V0 = 18
"""Uniform draws per robot of the v0 fields (links 2 x 3, payload, friction and armature
3 x 3, noise, delay)."""
DRAWS_V1 = DRAWS_V0 + 7
"""... and of the v1 fields after them (gear stiffness 3, payload COM 3, delay range)."""
MAX_PAYLOAD_COM_M = 1.0
"""Bound on |payload COM| per axis [m]: more than twice the forearm's reach."""
MAX_SCALE = 10.0
"""Bound on every factor (masses, COMs, friction, armature, gear stiffness): 10x the
nominal value is far beyond any manufacturing spread or model error; 1e9 x a link's COM
or mass makes the simulation diverge instead of testing a controller."""
MAX_ENCODER_NOISE_RAD = 1e-2
"""Bound on the encoder noise's standard deviation [rad]: 0.57 deg, about 8 mm at the
flange at the arm's 0.8 m reach, forty times the paper circle's 0.2 mm errors; a real
encoder's noise is far below that (a 17-bit encoder's step is 4.8e-5 rad a motor turn).
100 rad is no encoder. (`irb140 simulate --encoder-noise` takes up to 0.1 rad: a stress
test of one run, not a training distribution.)"""
MIN_SCALE = 1e-3
"""Floor of the factors that must not vanish: a link mass, the gear stiffness (zero would
uncouple motor and link) and the armature (a rotor without inertia: the simulation
diverged with armature_scale (0, 0))."""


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
        gear_stiffness_scale: factor on the nominal gear stiffness, one draw per joint
            (the flexible plant's; the gear damping keeps its nominal value). v1 field.
        payload_com_m: per flange axis x, y, z, the range of the payload's COM in the
            flange frame [m] (z along the tool axis; a point mass). v1 field.
        delay_steps: (low, high) computational delay in control samples, an integer drawn
            uniformly from low..high (each in 0..2), or None for `delay_probability`'s
            rule; not together with a non-zero `delay_probability`. v1 field.

    Physical bounds (ValueError beyond them): every factor <= MAX_SCALE (10 x nominal),
    link masses, armature and gear stiffness >= MIN_SCALE; payload <= 100 kg (as the
    CLI's `--payload`, 16 x the rated 6 kg), its COM within 1 m of the flange; encoder
    noise <= MAX_ENCODER_NOISE_RAD (0.01 rad). See each constant for why.
    """

    link_mass_scale: tuple[Range, Range, Range] = (ONE, ONE, ONE)
    link_com_scale: tuple[Range, Range, Range] = (ONE, ONE, ONE)
    payload_kg: Range = (0.0, 0.0)
    coulomb_scale: Range = ONE
    viscous_scale: Range = ONE
    armature_scale: Range = ONE
    encoder_noise_rad: Range = (0.0, 0.0)
    delay_probability: float = 0.0
    velocity_filter_hz: float | None = None
    gear_stiffness_scale: Range = ONE
    payload_com_m: tuple[Range, Range, Range] = _ORIGIN
    delay_steps: tuple[int, int] | None = None

    def __post_init__(self) -> None:
        # Checked and normalised to tuples of floats (a YAML config gives lists).
        for name in ("link_mass_scale", "link_com_scale", "payload_com_m"):
            ranges = getattr(self, name)
            items = _items(ranges)
            if items is None or len(items) != 3:
                what = "flange axis (x, y, z)" if name == "payload_com_m" else "link"
                raise ValueError(f"{name} needs one (low, high) range per {what}, got {ranges!r}")
            if name == "payload_com_m":
                bounds = (-MAX_PAYLOAD_COM_M, MAX_PAYLOAD_COM_M)
            else:  # a COM scaled by 0 sits on the joint: allowed; a massless link is not
                bounds = (MIN_SCALE if "mass" in name else 0.0, MAX_SCALE)
            checked = tuple(_check_range(name, r, *bounds) for r in items)
            object.__setattr__(self, name, checked)
        for name, low_bound, high_bound in (
            ("payload_kg", 0.0, MAX_PAYLOAD_KG),
            ("coulomb_scale", 0.0, MAX_SCALE),
            ("viscous_scale", 0.0, MAX_SCALE),
            ("armature_scale", MIN_SCALE, MAX_SCALE),
            ("encoder_noise_rad", 0.0, MAX_ENCODER_NOISE_RAD),
            ("gear_stiffness_scale", MIN_SCALE, MAX_SCALE),
        ):
            value = _check_range(name, getattr(self, name), low_bound, high_bound)
            object.__setattr__(self, name, value)
        if self.delay_steps is not None:
            object.__setattr__(self, "delay_steps", _check_delay_range(self.delay_steps))
        object.__setattr__(
            self,
            "delay_probability",
            check_real("delay_probability", self.delay_probability, 0.0, 1.0),
        )
        if self.velocity_filter_hz is not None:
            hz = check_real(
                "velocity_filter_hz", self.velocity_filter_hz, 0.0, strict_low=True, unit="Hz"
            )
            object.__setattr__(self, "velocity_filter_hz", hz)
        if self.delay_steps is not None and self.delay_probability > 0:
            raise ValueError(
                f"give delay_steps {self.delay_steps!r} or delay_probability "
                f"{self.delay_probability!r}, not both"
            )

    @property
    def extended(self) -> bool:
        """Whether a v1 field (gear stiffness, payload COM, delay range) is set."""
        return (
            self.gear_stiffness_scale != ONE
            or self.payload_com_m != _ORIGIN
            or self.delay_steps is not None
        )

    @classmethod
    def from_dict(cls, ranges: dict[str, Any]) -> Randomization:
        """Build from a user dict; per-link entries accept one range for all three links.

        Raises:
            ValueError: an unknown key (listing the allowed ones) or a bad range.
        """
        fields = {f.name for f in dataclasses.fields(cls)}
        unknown = [key for key in ranges if key not in fields]
        if unknown:
            raise ValueError(
                f"unknown randomization key(s) {sorted(map(str, unknown))}; "
                f"choose from {sorted(fields)}"
            )
        values = dict(ranges)
        for name in ("link_mass_scale", "link_com_scale"):
            items = _items(values.get(name))
            if items is not None and len(items) == 2 and all(_items(v) is None for v in items):
                values[name] = (tuple(items),) * 3  # one range for all three links
        return cls(**values)

    def sample(
        self,
        rng: np.random.Generator,
        nominal: RobotParams | None = None,
        extended: bool | None = None,
    ) -> tuple[RobotParams, MeasurementConfig]:
        """Draw a plant and a sensor model. The number of draws is fixed, so that the same
        generator state gives the same robot whatever the ranges: `DRAWS_V0` uniforms,
        then, when `extended` (None: `self.extended`), `DRAWS_V1 - DRAWS_V0` more for the
        v1 fields (see the module docstring).

        Raises:
            ValueError: `extended=False` for a `Randomization` that sets a v1 field.
        """
        nominal = nominal or RobotParams.nominal()
        extended = self.extended if extended is None else bool(extended)
        if self.extended and not extended:
            raise ValueError("this Randomization sets a v1 field: sample it with extended=True")
        draws = rng.uniform(size=DRAWS_V1 if extended else DRAWS_V0)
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
        com = np.zeros(3)
        if extended:
            stiffness = np.array([uniform(self.gear_stiffness_scale) for _ in range(3)])
            com = np.array([uniform(axis) for axis in self.payload_com_m])
            delay_draw = next(take)
            if self.gear_stiffness_scale != ONE:
                params = params.replace(
                    gear_stiffness_nm_rad=nominal.gear_stiffness_nm_rad * stiffness
                )
            if self.delay_steps is not None:
                low, high = self.delay_steps
                delay = min(low + int(delay_draw * (high - low + 1)), high)
        if payload > 0:
            params = params.with_payload(payload, com)
        sensors = MeasurementConfig(
            encoder_noise_rad=noise, velocity_filter_hz=self.velocity_filter_hz, delay_steps=delay
        )
        return params, sensors


def _items(value: Any) -> list | None:
    """The elements of a list, tuple or 1-D+ array; None for anything else (a string)."""
    if isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim >= 1):
        return list(value)
    return None


def _check_range(
    name: str, value_range: Any, low_bound: float | None = None, high_bound: float | None = None
) -> Range:
    """(low, high) as floats, finite, low <= high, within [low_bound, high_bound]."""
    items = _items(value_range)
    if items is None or len(items) != 2:
        raise ValueError(f"{name} must be a (low, high) pair of numbers, got {value_range!r}")
    low, high = (
        check_real(f"{name} (a (low, high) pair)", v, low_bound, high_bound) for v in items
    )
    if low > high:
        raise ValueError(f"{name} must satisfy low <= high, got {value_range!r}")
    return low, high


def _check_delay_range(value_range: Any) -> tuple[int, int]:
    """(low, high) delays as ints in DELAY_STEPS, low <= high."""
    items = _items(value_range)
    if items is None or len(items) != 2:
        raise ValueError(f"delay_steps must be a (low, high) pair of integers, got {value_range!r}")
    low, high = (
        check_integer("delay_steps (a (low, high) pair)", v, min(DELAY_STEPS), max(DELAY_STEPS))
        for v in items
    )
    if low > high:
        raise ValueError(f"delay_steps must satisfy low <= high, got {value_range!r}")
    return low, high
