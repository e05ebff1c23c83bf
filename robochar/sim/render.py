"""Offscreen rendering of skill results with ``mujoco.Renderer``: PNG frames, MP4 clips and the paper's Fig. 5 actions.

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


#: Views of the figure panels: the whole scene, close-ups of the tea and the flower, the dance, the arm at the counter.
VIEWS = {
    "scene": CameraView(lookat=(0.3, 0.05, 1.05), distance=2.3, azimuth=120.0, elevation=-22.0),
    "tea": CameraView(lookat=(0.45, 0.13, 1.04), distance=1.25, azimuth=80.0, elevation=-17.0),
    "flower": CameraView(lookat=(0.5, 0.1, 1.15), distance=1.6, azimuth=95.0, elevation=-10.0),
    "dance": CameraView(lookat=(0.3, 0.05, 1.25), distance=2.1, azimuth=95.0, elevation=-8.0),
    "counter": CameraView(lookat=(0.4, 0.05, 1.1), distance=1.6, azimuth=105.0, elevation=-22.0),
}


class FrameRenderer:
    """Renders frames of a KitchenArm's model at a given size (pixels). Use as a context manager or call close().

    Args:
        arm: Whose model to draw.
        width, height: Image size (pixels).
        antialias: 4x multisampling (software GL: about 3x slower).
        shadows: Shadow maps from the lights (software GL: about 2.5x slower).
    """

    def __init__(self, arm: KitchenArm, width: int = 640, height: int = 480, antialias: bool = True,
                 shadows: bool = True) -> None:
        self.model = arm.model
        self.data = mujoco.MjData(arm.model)
        samples = self.model.vis.quality.offsamples
        self.model.vis.quality.offsamples = samples if antialias else 0
        try:
            self.renderer = mujoco.Renderer(arm.model, height=height, width=width)
        finally:
            self.model.vis.quality.offsamples = samples
        self.shadows = shadows
        self._opt = mujoco.MjvOption()
        self._opt.sitegroup[:] = 0  # no marker spheres
        self._opt.geomgroup[2] = 0  # no doorway frame and region (group 2)

    def frame(self, qpos: np.ndarray, view: CameraView = VIEWS["scene"]) -> np.ndarray:
        """RGB image (height, width, 3) uint8 of the scene at `qpos` (nq,)."""
        self.data.qpos[:] = qpos
        mujoco.mj_forward(self.model, self.data)
        cast = self.model.light_castshadow.copy()
        if not self.shadows:
            self.model.light_castshadow[:] = 0
        try:
            self.renderer.update_scene(self.data, view.to_mjv(), self._opt)
            return self.renderer.render().copy()
        finally:
            self.model.light_castshadow[:] = cast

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


def waypoint_index(result: SkillResult, label: str) -> int:
    """Sample index at which the waypoint `label` was reached (ValueError listing the labels if absent)."""
    for w in result.waypoints:
        if w.label == label:
            return w.index
    raise ValueError(f"no waypoint {label!r}; waypoints: {[w.label for w in result.waypoints]}")


def max_tilt_index(arm: KitchenArm, result: SkillResult, body: str) -> int:
    """Sample index at which `body` is tilted furthest from upright."""
    d = mujoco.MjData(arm.model)
    b = arm.model.body(body).id
    tilts = []
    for q in result.qpos:
        d.qpos[:] = q
        mujoco.mj_kinematics(arm.model, d)
        tilts.append(-d.xmat[b][8])
    return int(np.argmax(tilts))


#: The paper's Fig. 5 (fig:robot_actions) panels: file stem, title, action, arguments, camera view.
FIG5_PANELS = (
    ("fig5a_making_tea", "(a) Making Tea", "brew_drink", {"drink": "jasmine_tea"}, "tea"),
    ("fig5b_holding_a_flower", "(b) Holding a Flower", "offer_flower", {}, "flower"),
    ("fig5c_sway_and_twirl", "(c) Sway and Twirl", "dance", {"style": "sway_and_twirl"}, "dance"),
)


def panel_image(renderer: FrameRenderer, arm: KitchenArm, result: SkillResult, view: CameraView) -> np.ndarray:
    """The telling image of a Fig. 5 result: the pour at its steepest, the flower held out, a ghosted dance."""
    if result.action in ("brew_drink", "pour"):
        vessel = "teapot" if result.args.get("drink") == "jasmine_tea" else "sparkling_juice"
        return renderer.frame(result.qpos[max_tilt_index(arm, result, vessel)], view)
    if result.action == "offer_flower":
        return renderer.frame(result.qpos[waypoint_index(result, "hand over flower")], view)
    n = len(result.times)
    picks = np.linspace(0.18 * n, 0.72 * n, 6).astype(int)
    frames = np.stack([renderer.frame(result.qpos[i], view).astype(float) for i in picks])
    ghost = frames.mean(axis=0)
    return np.clip(0.55 * ghost + 0.45 * frames[-1], 0, 255).astype(np.uint8)


#: File stem of the three panels side by side: the paper's actions rendered on request (Fig. 5 from the runs is
#: ``fig5_robot_actions``, made by ``notebooks/14_fig_actions.ipynb`` from the frames the runs recorded).
PAPER_ACTIONS = "fig5_paper_actions"


def save_fig5(arm: KitchenArm, results: dict[str, SkillResult], out_dir: str | Path,
              width: int = 640, height: int = 480, name: str = PAPER_ACTIONS) -> dict[str, Path]:
    """Render the paper's three Fig. 5 actions from results keyed by panel stem (see FIG5_PANELS): PNG panels, and
    the three side by side (PNG and PDF, titled as rendered on request, not from a run).

    Returns:
        Stem -> path of every file written (panels, `name` PNG and `name` + "_pdf").
    """
    import matplotlib.pyplot as plt  # the caller's backend: inline in a notebook, Agg headless (no global switch)

    out_dir = Path(out_dir)
    written: dict[str, Path] = {}
    images = []
    with FrameRenderer(arm, width, height) as renderer:
        for stem, title, _, _, view in FIG5_PANELS:
            image = panel_image(renderer, arm, results[stem], VIEWS[view])
            images.append((title, image))
            written[stem] = save_png(image, out_dir / f"{stem}.png")
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.7))
    for ax, (title, image) in zip(axes, images):
        ax.imshow(image)
        ax.set_title(title, fontsize=11)
        ax.axis("off")
    fig.suptitle("The paper's Fig. 5 actions, rendered on request, not from a run", fontsize=11)
    fig.tight_layout()
    written[name] = out_dir / f"{name}.png"
    written[f"{name}_pdf"] = out_dir / f"{name}.pdf"
    fig.savefig(written[name], dpi=150)
    fig.savefig(written[f"{name}_pdf"], metadata={"CreationDate": None})  # same frames, same bytes
    plt.close(fig)
    return written
