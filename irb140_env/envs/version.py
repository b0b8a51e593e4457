"""What makes one benchmark version: `EnvVersion`, the rules an env id's version fixes.

The task (`envs.task.CircleTask`) and the drivers (the single env, `envs.single`, and the
batched env, `envs.vector`) are the same for every version; everything that differs
between versions lives in one `EnvVersion` subclass, next to that version's env class
in its own frozen file (Gymnasium's rule: a version once released never changes):

| what | `EnvVersion` member |
|---|---|
| the randomisation presets; those tuned on; a baseline's fallback tuning | `presets`, |
|   | `tuning_presets`, `fallback_preset` |
| the draws of a robot (v0's 18 or v1's 25 per robot) | `extended_sampling` |
| the version's own constructor arguments and their checks | `check_arguments` |
| the gain actions' scale | `gain_multipliers` |
| the lag behind the plan (observed, rewarded, in `info`) | `tracks_progress` |
| the reward's terms and how they combine | `rewards`, `total_reward` |
| the planned lap of each planner | `plan` |
| the benchmark's episode score (`envs.score`) | `score_rule` |

The env class's constructor signature holds the version's defaults (the docstring's
Arguments table).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from ..control.reference import PathReference, make_reference
from ..robot.params import RobotParams
from .randomization import Randomization
from .score import SCORE_V1, ScoreRule

if TYPE_CHECKING:
    from .task import CircleTask

__all__ = ["EnvVersion"]


class EnvVersion(ABC):
    """The rules of one benchmark version (a stateless object; one instance a version).

    Class attributes:
        number: the version (the `-vN` of its ids).
        presets: preset name -> `Randomization` (what `randomization="..."` resolves to).
        tuning_presets: the presets the baselines are tuned on (the rest are
            evaluation only).
        fallback_preset: the tuning a baseline uses on a preset without its own.
        extended_sampling: `Randomization.sample`'s `extended` (None: the version's
            original draws; True: v1's 25 draws a robot).
        tracks_progress: the lag behind the plan is observed (after the 15 base entries),
            rewarded and reported (`info["lag_mm"]`).
        score_rule: the benchmark's episode score of this version (the tuner, `irb140
            evaluate`, `irb140 benchmark` and the agent report score by it).
    """

    number: ClassVar[int]
    presets: ClassVar[dict[str, Randomization]]
    tuning_presets: ClassVar[tuple[str, ...]]
    fallback_preset: ClassVar[str]
    extended_sampling: ClassVar[bool | None] = None
    tracks_progress: ClassVar[bool] = False
    score_rule: ClassVar[ScoreRule] = SCORE_V1

    @property
    def evaluation_presets(self) -> tuple[str, ...]:
        """The presets nothing is tuned or trained on."""
        return tuple(name for name in self.presets if name not in self.tuning_presets)

    def plan(self, planner: str, nominal: RobotParams) -> PathReference:
        """The planned lap of `planner` (a name of `planning.PLANNERS`) for the nominal
        robot, tabulated as the reference (v0, v1: `make_reference`)."""
        return make_reference(planner, nominal)

    def controller_options(self, base_controller: str, options: dict | None) -> dict | None:
        """The base controller's options: `options` as given (v2: its tuned options for
        its default base controller when None)."""
        return options

    @abstractmethod
    def check_arguments(self, checked: dict[str, Any], args: dict[str, Any]) -> dict[str, Any]:
        """This version's own arguments of `args` (all the constructor's, with defaults)
        checked, given the shared ones already `checked`: `gain_range` in this version's
        form, and `speed_scale`, `lag_scale_mm`, `termination_penalty`,
        `history_steps` (a version without one gives its neutral value: 1.0, None, None,
        0). Raises ValueError naming the first bad argument."""

    @abstractmethod
    def gain_multipliers(self, actions: np.ndarray, gain_range: Any) -> np.ndarray:
        """The gain multipliers (..., 6) of clipped gain actions (..., 6)."""

    @abstractmethod
    def rewards(
        self,
        task: CircleTask,
        actions: np.ndarray,
        gain_change: np.ndarray,
        path_error_mm: np.ndarray,
        terminated: np.ndarray,
        steps: np.ndarray,
        max_steps: int,
        lag_mm: np.ndarray | None,
    ) -> dict[str, np.ndarray]:
        """The reward terms, each (N,), of N robots' steps: clipped actions (N, n), the
        mean squared gain-action change (N,), the finite path error (N,) [mm],
        terminated (N,) bool, the steps taken in each episode (N,) of `max_steps`, the
        lag behind the plan (N,) [mm] (None unless `tracks_progress`)."""

    @abstractmethod
    def total_reward(self, terms: dict[str, np.ndarray]) -> np.ndarray:
        """The reward (N,) from the terms of `rewards`."""

    def __repr__(self) -> str:
        return f"{type(self).__name__}(number={self.number})"
