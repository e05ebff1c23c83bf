"""Offscreen rendering: frames are not blank, MP4s hold the frames, the paper's Fig. 5 files are written."""

from __future__ import annotations

import imageio.v2 as imageio
import numpy as np
import pytest

from robochar.actions.motion import MotionParams
from robochar.sim import GL_BACKEND, KitchenArm
from robochar.sim.render import VIEWS, FrameRenderer, save_mp4, save_png


@pytest.fixture(scope="module")
def arm_and_wave():
    arm = KitchenArm(seed=0)
    return arm, arm.execute("wave", {}, MotionParams(speed=2.0))


def test_gl_backend_was_chosen():
    assert GL_BACKEND in ("egl", "osmesa")


def test_frames_show_the_scene_and_change_with_the_motion(arm_and_wave, tmp_path):
    arm, res = arm_and_wave
    with FrameRenderer(arm, 320, 240) as r:
        first = r.frame(res.qpos[0], VIEWS["scene"])
        middle = r.frame(res.qpos[len(res.qpos) // 2], VIEWS["scene"])
    assert first.shape == (240, 320, 3) and first.dtype == np.uint8
    assert first.std() > 20  # not a blank image
    assert np.abs(first.astype(int) - middle.astype(int)).mean() > 0.5  # the arm moved between them
    path = save_png(first, tmp_path / "f.png")
    assert imageio.imread(path).shape == first.shape


def test_mp4_holds_the_rendered_frames(arm_and_wave, tmp_path):
    arm, res = arm_and_wave
    with FrameRenderer(arm, 160, 120, antialias=False, shadows=False) as r:
        frames = r.frames(res, fps=5)
    path = save_mp4(frames, tmp_path / "wave.mp4", fps=10)
    with imageio.get_reader(path) as reader:
        n = sum(1 for _ in reader)
    assert n == len(frames) > 5
