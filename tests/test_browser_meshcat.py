"""The exported meshcat HTML opens in headless Chromium (offline) and draws the kitchen."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time

import imageio.v2 as imageio
import pytest

from robochar.actions.motion import MotionParams
from robochar.sim import KitchenArm
from robochar.sim.viewer import MeshcatViewer

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    with open(f"/proc/{pid}/stat") as f:  # a zombie is not running
        return f.read().split()[2] != "Z"


def test_viewer_ends_its_server_by_pid(tmp_path):
    arm = KitchenArm(seed=0, objects=["cup"])
    with MeshcatViewer(arm) as viewer:
        pid = viewer.server_pid
        assert pid is not None and _alive(pid)
    assert not _alive(pid)


KILLED_OWNER = """
import os, signal
from robochar.sim import KitchenArm
from robochar.sim.viewer import MeshcatViewer
viewer = MeshcatViewer(KitchenArm(seed=0, objects=["cup"]))
print(viewer.server_pid, flush=True)
os.kill(os.getpid(), signal.SIGKILL)  # no close(), no atexit: as a kernel killed at shutdown
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the parent death signal is Linux's prctl")
def test_server_ends_when_the_process_that_started_it_is_killed(tmp_path):
    owner = subprocess.run([sys.executable, "-c", KILLED_OWNER], capture_output=True, text=True, timeout=120,
                           cwd=tmp_path)
    assert owner.returncode == -signal.SIGKILL, owner.stderr[-2000:]
    pid = int(owner.stdout.split()[-1])
    deadline = time.monotonic() + 10.0
    while _alive(pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    alive = _alive(pid)
    if alive:
        os.kill(pid, signal.SIGKILL)
    assert not alive, "the meshcat server outlived the process that started it"


@pytest.mark.browser
@pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed (make system installs it)")
def test_exported_html_draws_the_scene_in_headless_chromium(tmp_path):
    arm = KitchenArm(seed=0)
    res = arm.execute("wave", {}, MotionParams(speed=2.0))
    with MeshcatViewer(arm) as viewer:
        html = viewer.export_html(res, tmp_path / "wave.html", fps=10)
    text = html.read_text()
    assert 'src="http' not in text and "<script" in text  # self-contained: three.js and the scene are inline
    shot = tmp_path / "shot.png"
    cmd = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run", f"--user-data-dir={tmp_path / 'profile'}",
           f"--screenshot={shot}", "--window-size=640,480", "--virtual-time-budget=3000", html.as_uri()]
    subprocess.run(cmd, check=True, capture_output=True, timeout=120)
    image = imageio.imread(shot)[..., :3].astype(float)
    assert image.std() > 20  # not blank
    # the arm's white links and blue joints are drawn: enough distinctly blue pixels
    blue = (image[..., 2] > 150) & (image[..., 0] < 120) & (image[..., 2] - image[..., 1] > 40)
    assert blue.sum() > 200
