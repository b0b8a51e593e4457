"""What a tuned entry reports of its optimum (`irb140_agents.baselines.tuning`): the gains the base
controller gets (`_effective_gains`), each tuned number's distance to its bounds
(`_interior`), and the check that an optimum that must be interior is
(`check_interior`, raising `BoundaryOptimum`)."""

from __future__ import annotations

from typing import Any

import numpy as np

from .tuning_space import SPEED_SCALE, SearchSpace

__all__ = ["MIN_INTERIOR_MARGIN", "BoundaryOptimum", "check_interior"]


MIN_INTERIOR_MARGIN = 0.01
"""An optimum closer than this fraction of a parameter's (log) range to a bound is at
the bound."""


class BoundaryOptimum(RuntimeError):
    """A tuned optimum at a bound of its search range where it must be interior; the
    result is in `.result`."""

    def __init__(self, message: str, result: dict[str, Any]) -> None:
        super().__init__(message)
        self.result = result


def _effective_gains(
    env_id: str, env_kwargs: dict[str, Any], action: np.ndarray
) -> dict[str, list[float]]:
    """The Kp, Kd the base controller gets from `env_kwargs` and the constant `action`
    (the env's own scaling of the gain action), per joint."""
    from ..evaluation.loop import make_env

    env = make_env(env_kwargs, cache=False, env_id=env_id)
    try:
        env.reset(seed=0)
        _, _, _, _, info = env.step(np.asarray(action, dtype=np.float32))
        return {
            "kp": [round(float(v), 6) for v in np.asarray(info["kp"]).reshape(-1)],
            "kd": [round(float(v), 6) for v in np.asarray(info["kd"]).reshape(-1)],
        }
    finally:
        env.close()


def _interior(space: SearchSpace, values: dict[str, Any], per_joint: bool) -> dict[str, Any]:
    """Each tuned number's distance to its nearest bound as a fraction of its (log)
    range; `margin` the least, `at_bound` the names closer than MIN_INTERIOR_MARGIN."""
    margins: dict[str, float] = {}
    for p, j, name in space.trial_names(per_joint):
        value = values[p.name] if p.size(per_joint) == 1 else values[p.name][j]
        f = p.fraction(value)
        margins[name] = round(float(min(f, 1.0 - f)), 6)
    # speed_scale = 1 (the plan's own speed) is a choice, not a range's artefact
    at_bound = [
        name for name, m in margins.items() if m < MIN_INTERIOR_MARGIN and name != SPEED_SCALE.name
    ]
    return {
        "required": space.require_interior,
        "margin": min(margins.values()),
        "margins": margins,
        "at_bound": at_bound,
        "ok": not at_bound,
    }


def check_interior(result: dict[str, Any]) -> dict[str, Any]:
    """`result` if its optimum is interior or need not be.

    Raises:
        BoundaryOptimum: a baseline that must be interior (best-fixed-gains) ended within
            MIN_INTERIOR_MARGIN of a bound; names the parameters and the way out.
    """
    interior = result["interior"]
    if interior["required"] and not interior["ok"]:
        raise BoundaryOptimum(
            f"{result['baseline']} on {result['preset']} ({result['env_id']}): the optimum "
            f"sits at a bound of its range ({', '.join(interior['at_bound'])}, margin "
            f"{interior['margin']:.4f} < {MIN_INTERIOR_MARGIN}); widen the gain action's "
            "range (v0: env kwarg gain_range) and tune again",
            result,
        )
    return result
