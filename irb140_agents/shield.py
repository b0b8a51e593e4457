"""A safety layer over an agent: the base controller takes over while the robot is
outside the envelope that the base controller keeps by itself.

The zero action of every action mode is the base controller unchanged (the env
docstrings' action tables: gain multipliers 1, no residual torque), so handing control
back means replacing the agent's action with zeros. The layer reads only what the agent
reads, the observation: its sync error y = q − Φ(θ) (indices 3-5, in units of
`Y_SCALE_RAD`: the measured state, encoder-derived and delayed as the agent sees it).

The envelope is calibrated, not proved: per joint, the largest |y_j| that the base
controller alone reaches on calibration robots (`calibrate_envelope`), times a margin.
A robot whose |y_j| leaves it on any joint gets the zero action for that step and for
`hold_steps` control periods after (so that the base controller has time to pull the
robot back before the agent acts again). Inside it, the agent acts unchanged, so an
agent that never leaves the base's own envelope behaves exactly as without the layer.

| attribute | meaning |
|---|---|
| `Envelope.sync_error_rad` | (3,) bound on \\|y_j\\| [rad] |
| `Envelope.hold_steps` | control periods the base keeps control after a trigger |
| `ShieldedPolicy.robot_steps` | robot-steps the layer has seen (every robot, every call) |
| `ShieldedPolicy.shielded_steps` | of those, the robot-steps the base controller had |
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["Envelope", "ShieldedPolicy", "calibrate_envelope", "SYNC_ERROR_INDEX"]

SYNC_ERROR_INDEX = slice(3, 6)
"""Where the observation holds y / `Y_SCALE_RAD` (every version's observation table)."""


def _y_scale_rad() -> float:
    # Imported on use: `irb140_env.envs` loads the simulator, and importing
    # `irb140_agents` (hence this module) must stay light for `irb140_agents.evaluation.explain`.
    from irb140_env.envs.episode import Y_SCALE_RAD

    return Y_SCALE_RAD


@dataclass(frozen=True)
class Envelope:
    """Per-joint bound on the sync error and the hand-back time.

    Attributes:
        sync_error_rad: (3,) bound on |y_j| [rad], each > 0.
        hold_steps: control periods the base controller keeps control after the last
            step outside the bound (>= 0).
        source: how the bound was found (a report says it).
    """

    sync_error_rad: tuple[float, float, float]
    hold_steps: int = 25
    source: str = ""

    def __post_init__(self) -> None:
        bound = np.asarray(self.sync_error_rad, dtype=float)
        if bound.shape != (3,) or not np.all(np.isfinite(bound)) or np.any(bound <= 0):
            raise ValueError(
                f"sync_error_rad {self.sync_error_rad!r}: need 3 finite bounds > 0 [rad]"
            )
        if int(self.hold_steps) != self.hold_steps or self.hold_steps < 0:
            raise ValueError(f"hold_steps {self.hold_steps!r}: need an integer >= 0")

    def outside(self, observation: np.ndarray) -> np.ndarray:
        """(N,) bool: which rows of the (N, obs) observation are outside the bound."""
        sync_error = np.abs(observation[:, SYNC_ERROR_INDEX]) * _y_scale_rad()
        return np.any(sync_error > np.asarray(self.sync_error_rad), axis=1)

    def to_dict(self) -> dict[str, Any]:
        return {
            "sync_error_rad": [float(v) for v in self.sync_error_rad],
            "hold_steps": int(self.hold_steps),
            "source": self.source,
        }


class ShieldedPolicy:
    """`policy` with the safety layer: its action where the robot is inside `envelope`,
    the zero action (the base controller) where it is not, and for `hold_steps` after.

    SB3's `predict` signature; a single observation (obs,) is a batch of one. The
    layer keeps one hold counter per robot, reset where `episode_start` is true (a
    batch's first call resets every robot). `env_kwargs` and the rest are the
    wrapped policy's, so an evaluation builds the same env.
    """

    def __init__(self, policy: Any, envelope: Envelope, name: str | None = None) -> None:
        self.policy = policy
        self.envelope = envelope
        self.name = name or f"{getattr(policy, 'name', 'policy')}+shield"
        self.env_kwargs = dict(policy.env_kwargs)
        self.env_id = getattr(policy, "env_id", None)
        self.robot_steps = 0
        self.shielded_steps = 0
        self._hold: np.ndarray | None = None

    @property
    def shielded_share(self) -> float:
        """The share of robot-steps the base controller had (0 before any step)."""
        return self.shielded_steps / self.robot_steps if self.robot_steps else 0.0

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        observation = np.asarray(observation)
        single = observation.ndim == 1
        batch = observation.reshape(1, -1) if single else observation
        n = batch.shape[0]
        if self._hold is None or self._hold.shape != (n,):
            self._hold = np.zeros(n, dtype=np.int64)
        if episode_start is not None:
            self._hold[np.asarray(episode_start, dtype=bool).reshape(n)] = 0
        actions, state = self.policy.predict(
            observation, state=state, episode_start=episode_start, deterministic=deterministic
        )
        actions = np.array(actions, dtype=np.float32).reshape(n, -1)
        outside = self.envelope.outside(batch)
        base = outside | (self._hold > 0)
        self._hold = np.where(outside, self.envelope.hold_steps, np.maximum(self._hold - 1, 0))
        actions[base] = 0.0
        self.robot_steps += n
        self.shielded_steps += int(base.sum())
        return (actions[0] if single else actions), state


class _PeakSyncError:
    """A policy that records, per robot, the largest |y_j| its observations show while
    `policy` acts (for the envelope's calibration)."""

    def __init__(self, policy: Any) -> None:
        self.policy = policy
        self.name = policy.name
        self.env_kwargs = policy.env_kwargs
        self.peak_rad: np.ndarray | None = None

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        batch = np.asarray(observation).reshape(-1, np.asarray(observation).shape[-1])
        sync_error = np.abs(batch[:, SYNC_ERROR_INDEX]) * _y_scale_rad()
        self.peak_rad = (
            sync_error if self.peak_rad is None else np.maximum(self.peak_rad, sync_error)
        )
        return self.policy.predict(observation, state, episode_start, deterministic)


def calibrate_envelope(
    base: Any,
    seeds: Sequence[int],
    presets: Sequence[str],
    *,
    env_id: str,
    laps: int = 3,
    margin: float = 1.0,
    hold_steps: int = 25,
) -> Envelope:
    """The envelope of the base controller `base` (a policy whose action is zero, e.g.
    `ConstantPolicy`): per joint, the largest |y_j| its observations show on the robots
    `reset(seed=s)`, s in `seeds`, of each preset in `presets`, times `margin`.

    The robots must be disjoint from those the layer is evaluated on. A robot whose
    episode terminates keeps being stepped by the batch until the others end; its
    observations then belong to its next episode, which is a robot of the same preset.

    Raises:
        ValueError: margin <= 0, or no seeds or presets.
    """
    from .evaluation.loop import evaluate_policy

    if not margin > 0:
        raise ValueError(f"margin {margin!r}: need a number > 0")
    if not seeds or not presets:
        raise ValueError("calibrate_envelope needs at least one seed and one preset")
    peak = np.zeros(3)
    for preset in presets:
        recorder = _PeakSyncError(base)
        evaluate_policy(recorder, list(seeds), preset, laps=laps, env_id=env_id)
        peak = np.maximum(peak, recorder.peak_rad.max(axis=0))
    bound = tuple(float(v) for v in peak * margin)
    source = (
        f"{getattr(base, 'name', 'the base controller')} on reset seeds {seeds[0]}-{seeds[-1]} of "
        f"{', '.join(presets)} ({laps} laps): the largest |y_j| a joint showed x {margin:g}"
    )
    return Envelope(bound, hold_steps, source)  # type: ignore[arg-type]
