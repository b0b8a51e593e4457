"""`CircleTrackingBase`: the single env of every version, the task's `Episodes` at N = 1
(one robot on a `sim.batch.BatchedLoop` of one) with rendering and copying.

A version's env class (`circle_tracking.CircleTrackingEnv` for v0,
`circle_tracking_v1.CircleTrackingEnvV1`, ...) is this with its `EnvVersion` and a
constructor whose signature holds the version's defaults.
"""

from __future__ import annotations

import copy
import inspect
from typing import Any, ClassVar

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium.error import ResetNeeded
from gymnasium.utils import EzPickle

from ..robot.params import RobotParams
from ..sim.batch import BatchedLoop
from ..sim.measurement import MeasurementConfig
from .rendering import RENDER_MODES, CircleRenderer, check_render_arguments
from .task import CircleTask, Episodes
from .validation import check_action, check_seed
from .version import EnvVersion

__all__ = ["CircleTrackingBase", "TASK_ATTRIBUTES", "constructor_arguments", "first_row"]

TASK_ATTRIBUTES = (
    "base_controller", "action_mode", "randomization", "randomization_name", "init",
    "init_error_rad", "laps", "kp", "kd", "gain_range", "residual_fraction",
    "path_error_scale_mm", "effort_weight", "gain_change_weight", "path_error_limit_mm",
    "speed_scale", "lag_scale_mm", "termination_penalty", "history_steps", "delay_steps",
    "controller_options", "nominal", "plan", "reference", "profile", "circle",
    "controller", "dt", "max_steps", "base_observation_size", "gain_multipliers",
)  # fmt: skip
"""The task's attributes that the envs show as their own (read-only)."""


def constructor_arguments(local_variables: dict[str, Any]) -> dict[str, Any]:
    """A version's constructor arguments from its `locals()` (for `_build`)."""
    return {k: v for k, v in local_variables.items() if k not in ("self", "__class__")}


def first_row(info: dict[str, Any]) -> dict[str, Any]:
    """The single robot's info from the batch's (arrays over N = 1 robots): numbers as
    Python scalars, vectors as (k,) arrays; `termination_reason` only when it ended."""
    row: dict[str, Any] = {}
    for key, value in info.items():
        if key in ("termination_reason", "_termination_reason"):
            continue
        value = value[0]
        if isinstance(value, np.ndarray):
            row[key] = value.copy()
        elif isinstance(value, np.bool_):
            row[key] = bool(value)
        elif isinstance(value, np.integer):
            row[key] = int(value)
        else:
            row[key] = float(value)
    ended = info.get("_termination_reason")
    if ended is not None and ended[0]:
        row["termination_reason"] = info["termination_reason"][0]
    return row


class CircleTrackingBase(gym.Env, EzPickle):
    """One robot of a version's task; subclasses set `version_spec` and a constructor
    that passes every argument to `_build` (see `CircleTrackingEnv` for the docs)."""

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": 250}
    version_spec: ClassVar[EnvVersion]
    """The rules of this class's benchmark version."""
    version: ClassVar[int]
    """Its number (`version_spec.number`)."""
    presets: ClassVar[dict]
    """The randomisation presets the names of this version resolve to."""

    @classmethod
    def task_arguments(cls, **kwargs: Any) -> dict[str, Any]:
        """Every constructor argument: `kwargs` over the signature's defaults.

        Raises:
            TypeError: an argument the constructor does not take.
        """
        bound = inspect.signature(cls.__init__).bind(None, **kwargs)
        bound.apply_defaults()
        return {key: value for key, value in bound.arguments.items() if key != "self"}

    @classmethod
    def make_task(cls, **kwargs: Any) -> CircleTask:
        """The task of this version with `kwargs` (the batched env's, which renders
        nothing: the rendering arguments are checked here all the same)."""
        arguments = cls.task_arguments(**kwargs)
        check_render_arguments(arguments)
        return CircleTask(cls.version_spec, arguments)

    def _build(self, arguments: dict[str, Any]) -> None:
        """The constructor's work after the signature: EzPickle, the task, its loop of
        one robot, the renderer, the spaces."""
        EzPickle.__init__(self, **arguments)
        rendering = check_render_arguments(arguments)
        self.task = task = CircleTask(self.version_spec, arguments)
        self.loop: BatchedLoop = task.make_loop(1, nthread=0)
        self.episodes = Episodes(task, self.loop)
        self.render_mode = arguments["render_mode"]
        self.renderer = CircleRenderer(
            self.model,
            self.data,
            task.circle,
            self.render_mode,
            rendering["width"],
            rendering["height"],
            arguments["camera_id"],
            arguments["camera_name"],
            arguments["default_camera_config"],
            arguments["render_shadows"],
        )
        self.action_space = task.action_space
        self.observation_space = task.observation_space
        # render_fps = round(1 / dt): a recorded video plays in real time.
        self.metadata = {**type(self).metadata, "render_fps": round(1.0 / task.dt)}
        self._reset_done = False
        self._warned_past_end = False
        self._episode_rng: np.random.Generator | None = None  # np_random at this episode's draw
        self._episode_actions: list[np.ndarray] = []  # the clipped actions since its reset

    # ------------------------------------------------------------------------ gym API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        # a NumPy integer as the batch takes it; a float or a bool refused (ValueError)
        super().reset(seed=None if seed is None else check_seed(seed))
        self._episode_rng = copy.deepcopy(self.np_random)
        self._episode_actions = []
        start = self.episodes.reset_robot(0, self.np_random)
        self._reset_done = True
        info = first_row(self.episodes.info(np.zeros(1)))
        return self.episodes.observe()[0], {**info, **start}

    def step(self, action):
        if not self._reset_done:
            raise ResetNeeded("call reset() before step() (the episode has no robot yet)")
        action = np.clip(check_action(action, self.action_space.shape), -1.0, 1.0)
        observation, reward, terminated, info = self.episodes.step(action[None], self.max_steps)
        self._episode_actions.append(action)
        if self.episodes.steps[0] == self.max_steps + 1:
            self._warn_past_episode_end()
        if self.render_mode == "human":
            self.render()
        # Gymnasium's TimeLimit truncates, at `max_steps` (every registered entry point)
        return observation[0], float(reward[0]), bool(terminated[0]), False, first_row(info)

    def render(self):
        """`"rgb_array"`: a (height, width, 3) uint8 image of the arm and the circle;
        `"human"`: the passive MuJoCo viewer."""
        return self.renderer.render()

    def close(self) -> None:
        self.renderer.close()

    # -------------------------------------------------------------------- the robot
    @property
    def model(self) -> mujoco.MjModel:
        """The robot's MjModel (this episode's plant), as `MujocoEnv.model`."""
        return self.loop.models[0]

    @property
    def data(self) -> mujoco.MjData:
        """The robot's MjData (its state after the last step), as `MujocoEnv.data`."""
        return self.loop.physics.datas[0]

    @property
    def plant_params(self) -> RobotParams:
        """The true robot of this episode (the nominal one before the first reset)."""
        return self.episodes.plant_params[0]

    @property
    def sensors(self) -> MeasurementConfig:
        """The sensor model of this episode (ideal before the first reset)."""
        start = self.episodes.starts[0]
        return MeasurementConfig() if start is None else start["sensors"]

    # --------------------------------------------------------------- pickle and copy
    def __getstate__(self) -> dict[str, Any]:
        """What `pickle` and `copy.deepcopy` keep: the constructor's arguments (EzPickle)
        and the episode so far, as the random generator at its reset and the clipped
        actions (k, n) since. The simulation state itself is never copied: a new env
        replays the episode instead (`__setstate__`)."""
        state = EzPickle.__getstate__(self)
        if self._reset_done:
            state["_episode"] = {
                "rng": self._episode_rng,
                "actions": [action.copy() for action in self._episode_actions],
                "np_random_seed": self._np_random_seed,
                "warned_past_end": self._warned_past_end,
            }
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        """A new env from the constructor's arguments that replays the episode (the same
        reset draw, the same actions): it continues bit-identically to the original
        (observations, rewards, infos). Costs the episode's steps so far (~1 ms each)."""
        state = dict(state)
        episode = state.pop("_episode", None)
        EzPickle.__setstate__(self, state)
        if episode is not None:
            self._replay(episode)

    def _replay(self, episode: dict[str, Any]) -> None:
        render_mode, self.render_mode = self.render_mode, None  # no frames while replaying
        try:
            self.np_random = copy.deepcopy(episode["rng"])
            self.reset()
            self._warned_past_end = True  # the original warned already, or will
            for action in episode["actions"]:
                self.step(action)
        finally:
            self.render_mode = render_mode
        self._np_random_seed = episode["np_random_seed"]
        self._warned_past_end = episode["warned_past_end"]

    def _warn_past_episode_end(self) -> None:
        if self._warned_past_end:
            return
        self._warned_past_end = True
        gym.logger.warn(
            f"{type(self).__name__} stepped past its episode end: max_steps={self.max_steps} "
            f"(laps={self.laps}, dt={self.dt} s). gym.make(id, ...) truncates there; a bare "
            f"env needs TimeLimit(env, max_episode_steps={self.max_steps})."
        )


def _task_property(name: str) -> property:
    return property(lambda self: getattr(self.task, name), doc=f"The task's `{name}`.")


for _name in TASK_ATTRIBUTES:
    setattr(CircleTrackingBase, _name, _task_property(_name))
