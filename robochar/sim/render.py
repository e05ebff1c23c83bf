"""Offscreen rendering of skill results with ``mujoco.Renderer``: PNG frames, MP4 clips and the Fig. 7 panels.

Import through :mod:`robochar.sim`, which sets ``MUJOCO_GL`` (EGL or OSMesa) before MuJoCo loads. Frames are
re-created from a SkillResult's recorded ``qpos`` (kinematics only), so rendering never changes the simulation.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import imageio.v2 as imageio
import mujoco
import numpy as np

from robochar.sim.arm import KitchenArm, SkillResult


@dataclass(frozen=True)
class CameraView:
    """A free camera: the point looked at (m), distance (m), azimuth and elevation (degrees)."""

    lookat: tuple[float, float, float] = (0.3, 0.0, 1.05)
    distance: float = 2.1
    azimuth: float = -140.0
    elevation: float = -22.0

    def to_mjv(self) -> mujoco.MjvCamera:
        cam = mujoco.MjvCamera()
        cam.lookat[:] = self.lookat
        cam.distance, cam.azimuth, cam.elevation = self.distance, self.azimuth, self.elevation
        return cam


#: Views of the figure panels: the whole scene, and close-ups of the tea and the flower.
VIEWS = {
    "scene": CameraView(),
    "tea": CameraView(lookat=(0.35, 0.1, 1.05), distance=1.5, azimuth=-125.0, elevation=-20.0),
    "flower": CameraView(lookat=(0.5, 0.15, 1.15), distance=1.6, azimuth=-150.0, elevation=-12.0),
    "dance": CameraView(lookat=(0.2, 0.0, 1.25), distance=2.0, azimuth=-150.0, elevation=-10.0),
}


class FrameRenderer:
    """Renders frames of a KitchenArm's model at a given size (pixels). Use as a context manager or call close()."""

    def __init__(self, arm: KitchenArm, width: int = 640, height: int = 480) -> None:
        self.model = arm.model
        self.data = mujoco.MjData(arm.model)
        self.renderer = mujoco.Renderer(arm.model, height=height, width=width)
        self._opt = mujoco.MjvOption()

    def frame(self, qpos: np.ndarray, view: CameraView = VIEWS["scene"]) -> np.ndarray:
        """RGB image (height, width, 3) uint8 of the scene at `qpos` (nq,)."""
        self.data.qpos[:] = qpos
        mujoco.mj_forward(self.model, self.data)
        self.renderer.update_scene(self.data, view.to_mjv(), self._opt)
        return self.renderer.render().copy()

    def frames(self, result: SkillResult, fps: float = 30.0, view: CameraView = VIEWS["scene"]) -> list[np.ndarray]:
        """Frames of a result resampled at `fps` frames per simulated second."""
        return [self.frame(result.qpos[i], view) for i in sample_indices(result.times, fps)]

    def close(self) -> None:
        self.renderer.close()

    def __enter__(self) -> "FrameRenderer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def sample_indices(times: np.ndarray, fps: float) -> np.ndarray:
    """Indices of the samples nearest to a regular grid of `fps` per second over `times` (s)."""
    if len(times) == 0:
        return np.zeros(0, dtype=int)
    grid = np.arange(times[0], times[-1] + 1e-9, 1.0 / fps)
    return np.clip(np.searchsorted(times, grid), 0, len(times) - 1)


def save_png(image: np.ndarray, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    imageio.imwrite(path, image)
    return path


def save_mp4(frames: list[np.ndarray], path: str | Path, fps: float = 30.0) -> Path:
    """Write frames as an H.264 MP4 (imageio-ffmpeg)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with imageio.get_writer(path, fps=fps, codec="libx264", quality=7, macro_block_size=8) as writer:
        for f in frames:
            writer.append_data(f)
    return path


def key_frame(result: SkillResult, metric: str = "max_tilt") -> int:
    """Index of the most telling sample of a result: by default the middle of the motion."""
    return len(result.times) // 2
