"""`render()` of the single env: the arm and its circle, off-screen (`"rgb_array"`) or in
MuJoCo's passive viewer (`"human"`), with the camera chosen as Gymnasium's `MujocoEnv`
chooses it (`camera_name` or `camera_id`; -1 or None: the free camera, placed by
`default_camera_config` over `DEFAULT_CAMERA_CONFIG`)."""

from __future__ import annotations

import os
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np

from ..planning.paths import ClosedPath
from .validation import check_choice, check_integer

__all__ = [
    "CircleRenderer",
    "DEFAULT_CAMERA_CONFIG",
    "RENDER_MODES",
    "MAX_IMAGE_SIZE",
    "check_render_arguments",
]

RENDER_MODES = ("rgb_array", "human")
# The free camera of `render()` (MjvCamera fields); `default_camera_config` overrides keys.
DEFAULT_CAMERA_CONFIG = {
    "lookat": (0.45, 0.0, 0.45),
    "distance": 2.0,
    "azimuth": 135.0,
    "elevation": -25.0,
}
MAX_IMAGE_SIZE = 8192
_CIRCLE_RGBA = np.array([0.1, 0.8, 0.2, 1.0], dtype=np.float32)
_CIRCLE_SEGMENTS = 72
_CIRCLE_LINE_WIDTH_PX = 3.0


def check_render_arguments(args: dict[str, Any]) -> dict[str, Any]:
    """The rendering arguments of `args` checked (types and ranges; the camera against
    the model in `CircleRenderer`): width and height as ints.

    Raises:
        ValueError: naming the first bad argument and what is allowed.
    """
    if args["render_mode"] is not None:
        check_choice("render_mode", args["render_mode"], RENDER_MODES)
    checked = {
        "width": check_integer("width", args["width"], 1, MAX_IMAGE_SIZE),
        "height": check_integer("height", args["height"], 1, MAX_IMAGE_SIZE),
    }
    if args["camera_id"] is not None:
        check_integer("camera_id", args["camera_id"], low=-1)
    if args["camera_name"] is not None and not isinstance(args["camera_name"], str):
        raise ValueError(f"camera_name must be a string or None, got {args['camera_name']!r}")
    config = args["default_camera_config"]
    if config is not None and not isinstance(config, dict):
        raise ValueError(f"default_camera_config must be a dict or None, got {config!r}")
    if not isinstance(args["render_shadows"], bool | np.bool_):
        raise ValueError(f"render_shadows must be True or False, got {args['render_shadows']!r}")
    return checked


class CircleRenderer:
    """Images (or the viewer) of one robot's MjModel / MjData with the path drawn.

    Args:
        model, data: the robot's (the single env's `model`, `data`).
        path: the flange path to draw (72 unlit line segments, a few µs each).
        render_mode: "rgb_array", "human" or None (then `render` warns and returns None).
        width, height: image size [px] for "rgb_array" (within the model's offscreen
            buffer when rendering).
        camera_id, camera_name, default_camera_config, render_shadows: as the env's.

    Raises:
        ValueError: both camera_id and camera_name, an unknown camera, an unknown
            default_camera_config key, or an image larger than the offscreen buffer.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        path: ClosedPath,
        render_mode: str | None,
        width: int,
        height: int,
        camera_id: int | None,
        camera_name: str | None,
        default_camera_config: dict[str, Any] | None,
        render_shadows: bool,
    ) -> None:
        self.model, self.data, self.render_mode = model, data, render_mode
        self.width, self.height = width, height
        if camera_id is not None and camera_name is not None:
            raise ValueError(
                f"give camera_id or camera_name, not both (got {camera_id!r}, {camera_name!r})"
            )
        names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_CAMERA, i) for i in range(model.ncam)]
        if camera_name is not None:
            camera_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera_name)
            if camera_id < 0:
                raise ValueError(f"unknown camera_name {camera_name!r}; the model has {names}")
        camera_id = -1 if camera_id is None else camera_id
        if int(camera_id) != camera_id or not -1 <= camera_id < model.ncam:
            raise ValueError(
                f"camera_id must be -1 (free camera) or a model camera 0..{model.ncam - 1} "
                f"{names}, got {camera_id!r}"
            )
        config = dict(default_camera_config or {})
        unknown = sorted(set(config) - set(DEFAULT_CAMERA_CONFIG))
        if unknown:
            raise ValueError(
                f"unknown default_camera_config key(s) {unknown}; "
                f"allowed: {sorted(DEFAULT_CAMERA_CONFIG)}"
            )
        if render_mode is not None:
            buffer = (model.vis.global_.offwidth, model.vis.global_.offheight)
            if width > buffer[0] or height > buffer[1]:
                raise ValueError(
                    f"width x height must fit the model's offscreen buffer "
                    f"{buffer[0]} x {buffer[1]}, got {width} x {height}"
                )
        self.camera_id = int(camera_id)
        self.camera_config = {**DEFAULT_CAMERA_CONFIG, **config}
        self.render_shadows = bool(render_shadows)
        self._points = path.position(np.linspace(-np.pi, np.pi, _CIRCLE_SEGMENTS + 1))
        self._renderer = None
        self._viewer = None
        self._camera: mujoco.MjvCamera | None = None

    def make_camera(self) -> mujoco.MjvCamera:
        """The camera of the arguments: a model camera, or the free one."""
        camera = mujoco.MjvCamera()
        if self.camera_id >= 0:
            camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
            camera.fixedcamid = self.camera_id
            return camera
        camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        camera.fixedcamid = -1
        config = self.camera_config
        camera.lookat[:] = config["lookat"]
        camera.distance = float(config["distance"])
        camera.azimuth = float(config["azimuth"])
        camera.elevation = float(config["elevation"])
        return camera

    def render(self) -> np.ndarray | None:
        """`"rgb_array"`: a (height, width, 3) uint8 image of the arm and the circle;
        `"human"`: the passive MuJoCo viewer (returns None)."""
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode=...")
            return None
        if self.render_mode == "rgb_array":
            if self._renderer is None:
                self._renderer = _opengl(mujoco.Renderer, self.model, self.height, self.width)
                self._camera = self.make_camera()
            self._renderer.update_scene(self.data, self._camera)
            scene = self._renderer.scene
            scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = self.render_shadows
            self._draw_path(scene)
            return self._renderer.render()
        from mujoco import viewer

        if self._viewer is None:
            self._viewer = _opengl(viewer.launch_passive, self.model, self.data)
        with self._viewer.lock():
            self._viewer.user_scn.ngeom = 0
            self._draw_path(self._viewer.user_scn)
        self._viewer.sync()
        return None

    def _draw_path(self, scene: mujoco.MjvScene) -> None:
        points = self._points
        for start, end in zip(points[:-1], points[1:], strict=True):
            if scene.ngeom >= scene.maxgeom:
                break
            geom = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(
                geom,
                mujoco.mjtGeom.mjGEOM_LINE,
                np.zeros(3),
                np.zeros(3),
                np.zeros(9),
                _CIRCLE_RGBA,
            )
            mujoco.mjv_connector(
                geom, mujoco.mjtGeom.mjGEOM_LINE, _CIRCLE_LINE_WIDTH_PX, start, end
            )
            scene.ngeom += 1

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None


_OPENGL_FAILURES: dict[str, str] = {}
"""The message of each OpenGL initialisation (by `make`'s name) that failed in this
process: MUJOCO_GL is read once, at `import mujoco`, so a retry cannot succeed, and
retrying GLFW after its failure aborts the interpreter (SIGABRT in libc++)."""


def _opengl(make, *args):
    """`make(*args)` (a renderer or a viewer); a missing OpenGL context becomes one
    RuntimeError that says which `MUJOCO_GL` values to try, raised again without a
    retry at every later call in this process (any env)."""
    key = getattr(make, "__qualname__", repr(make))
    if key in _OPENGL_FAILURES:
        raise RuntimeError(_OPENGL_FAILURES[key])
    try:
        return make(*args)
    except ValueError:  # a bad argument, not a missing context
        raise
    except Exception as error:  # mujoco.FatalError, a GLFW or PyOpenGL error
        backend = os.environ.get("MUJOCO_GL") or "unset (glfw)"
        message = (
            f"rendering needs an OpenGL context and MUJOCO_GL={backend} gave none "
            f"({type(error).__name__}: {error}); set MUJOCO_GL before starting Python to "
            "egl (headless), osmesa (headless, CPU, needs libosmesa6) or glfw (a display)"
        )
        _OPENGL_FAILURES[key] = message
        raise RuntimeError(message) from error
