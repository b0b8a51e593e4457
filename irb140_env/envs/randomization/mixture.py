"""Training distributions over presets and the one way a randomisation is given.

Mixtures (`RandomizationMixture`): a training distribution over several presets, given as
"paper+wide+industrial" (equal weights) or {"mixture": {"paper": 1, "industrial": 2}}
(weights, normalised). Each robot first draws its preset (one uniform, before the
preset's own draws), then its plant from that preset; the start's `preset` says which.

`make_randomization` turns what an env takes (a preset name, a mixture, a dict of
ranges or a `Randomization`) into a `Randomization` or a `RandomizationMixture`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ...robot.params import RobotParams
from ...sim.measurement import MeasurementConfig
from ..validation import check_real
from .presets import PRESETS
from .ranges import Randomization

__all__ = ["RandomizationMixture", "make_randomization", "preset_names"]


@dataclass(frozen=True)
class RandomizationMixture:
    """A weighted mixture of named presets: each robot draws its preset, then its plant.

    Attributes:
        components: ((name, Randomization), ...), at least two, names distinct.
        weights: one probability per component (> 0, summing to 1).
    """

    components: tuple[tuple[str, Randomization], ...]
    weights: tuple[float, ...]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(name for name, _ in self.components)

    @property
    def extended(self) -> bool:
        return any(r.extended for _, r in self.components)

    def draw(self, rng: np.random.Generator) -> tuple[str, Randomization]:
        """One preset (its name and ranges) from one uniform of `rng`."""
        u = rng.uniform()
        index = int(np.searchsorted(np.cumsum(self.weights), u, side="right"))
        return self.components[min(index, len(self.components) - 1)]

    def sample(
        self,
        rng: np.random.Generator,
        nominal: RobotParams | None = None,
        extended: bool | None = None,
    ) -> tuple[RobotParams, MeasurementConfig]:
        """A plant and sensors from a drawn preset (`Randomization.sample`)."""
        _, randomization = self.draw(rng)
        return randomization.sample(rng, nominal, extended)


def _mixture(
    weights_by_name: dict[Any, Any], presets: dict[str, Randomization], spec: Any
) -> RandomizationMixture:
    names = list(weights_by_name)
    if len(names) < 2:
        raise ValueError(f"a randomization mixture needs at least two presets, got {spec!r}")
    unknown = [n for n in names if not isinstance(n, str) or n not in presets]
    if unknown:
        raise ValueError(
            f"unknown preset(s) {unknown} in the randomization mixture {spec!r}; "
            f"choose from {sorted(presets)}"
        )
    weights = [
        check_real(f"mixture weight of {name!r}", w, 0.0, strict_low=True)
        for name, w in weights_by_name.items()
    ]
    total = float(sum(weights))
    return RandomizationMixture(
        tuple((n, presets[n]) for n in names), tuple(w / total for w in weights)
    )


def preset_names(spec: Any) -> list[str]:
    """The preset names a randomization spec refers to (none for ranges)."""
    if isinstance(spec, RandomizationMixture):
        return list(spec.names)
    if isinstance(spec, dict) and isinstance(spec.get("mixture"), dict):
        return [str(name) for name in spec["mixture"]]
    if isinstance(spec, str):
        return [name.strip() for name in spec.split("+")]
    return []


def make_randomization(
    spec: str | dict | Randomization | RandomizationMixture,
    presets: dict[str, Randomization] | None = None,
) -> Randomization | RandomizationMixture:
    """A preset name (of `presets`, default the v0 `PRESETS`; `PRESETS_V1` for v1), a
    dict of ranges, a `Randomization`, or a mixture of presets ("paper+wide" or
    {"mixture": {"paper": 1, "wide": 2}}) -> `Randomization` or `RandomizationMixture`.

    Raises:
        ValueError: an unknown preset (listing the choices of `presets`), bad ranges or
            mixture weights.
    """
    presets = PRESETS if presets is None else presets
    if isinstance(spec, Randomization | RandomizationMixture):
        return spec
    if isinstance(spec, dict) and "mixture" in spec:
        if len(spec) != 1 or not isinstance(spec["mixture"], dict):
            raise ValueError(
                f"a randomization mixture is {{'mixture': {{preset: weight, ...}}}}, got {spec!r}"
            )
        return _mixture(spec["mixture"], presets, spec)
    if isinstance(spec, dict):
        return Randomization.from_dict(spec)
    if isinstance(spec, str) and "+" in spec:
        names = [name.strip() for name in spec.split("+")]
        if len(set(names)) != len(names):
            raise ValueError(f"a preset appears twice in the randomization mixture {spec!r}")
        return _mixture(dict.fromkeys(names, 1.0), presets, spec)
    if isinstance(spec, str) and spec in presets:
        return presets[spec]
    raise ValueError(
        f"unknown randomization {spec!r}; choose from {sorted(presets)} or pass a dict of ranges"
    )
