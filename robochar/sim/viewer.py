"""meshcat view of the kitchen: geometry built from the MJCF, poses from MuJoCo, animations of skill results.

``MeshcatViewer`` starts meshcat's zmq server as a subprocess and, because meshcat's own ``close()`` does not stop it,
ends that server by its PID when the viewer is closed (use it as a context manager). On Linux the server also ends
when the process that started it dies without closing the viewer (a notebook kernel killed at shutdown), by a parent
death signal set before the server's Python starts. In JupyterLab show
``viewer.jupyter_cell()`` as a cell's last expression; ``export_html`` writes a self-contained animation that plays
offline in a browser.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import meshcat
import meshcat.geometry as mg
import meshcat.transformations as mtf
import mujoco
import numpy as np
from meshcat.animation import Animation
from meshcat.servers.zmqserver import match_web_url, match_zmq_url

from robochar.sim.arm import KitchenArm, SkillResult
from robochar.sim.render import sample_indices

#: Geom groups drawn (MuJoCo's default visible groups); planes are drawn as a square of this half size (m).
VISIBLE_GROUPS = (0, 1, 2)
PLANE_HALF_SIZE = 2.5
#: Camera of the exported view: looked-at point and camera offset from it, world frame (m).
CAMERA_TARGET = (0.25, 0.0, 1.0)
CAMERA_OFFSET = (0.35, 1.9, 0.8)


#: Runs in the server's process before meshcat's server starts: SIGTERM when the starting thread's process dies
#: (Linux prctl PR_SET_PDEATHSIG = 1, kept across exec), and exit at once if it already died (ppid changed).
_SERVER_LAUNCHER = (
    "import ctypes, os, signal, sys\n"
    "parent = int(sys.argv[1])\n"
    "if sys.platform.startswith('linux'):\n"
    "    ctypes.CDLL(None).prctl(1, int(signal.SIGTERM), 0, 0, 0)\n"
    "if os.getppid() != parent:\n"
    "    sys.exit(0)\n"
    "os.execv(sys.executable, [sys.executable, '-u', '-m', 'meshcat.servers.zmqserver'])\n"
)


def start_server(timeout_s: float = 30.0) -> tuple[subprocess.Popen, str, str]:
    """Start meshcat's zmq server as meshcat does, but tied to this process's life.

    Call it from the thread that lives as long as the viewer (a notebook's main thread): the parent death signal
    follows the thread that started the server.

    Args:
        timeout_s: How long to wait for the output of a server that exited before printing its URLs, seconds.

    Returns:
        (the server process, its zmq URL, its web URL).

    Raises:
        RuntimeError: The server exited before printing its URLs (its output is in the message).
    """
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (os.path.dirname(os.path.dirname(meshcat.__file__)),
                                                    env.get("PYTHONPATH", "")) if p)
    proc = subprocess.Popen([sys.executable, "-u", "-c", _SERVER_LAUNCHER, str(os.getpid())], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env=env, start_new_session=True)
    line = ""
    while "zmq_url" not in line:
        raw = proc.stdout.readline()
        line = raw.decode("utf-8").strip()
        if not raw and proc.poll() is not None:
            out, err = proc.communicate(timeout=timeout_s)
            raise RuntimeError(f"the meshcat server exited with code {proc.returncode} before printing its URL: "
                               f"{(out + err).decode('utf-8', 'replace')[-2000:]}")
    web_url = match_web_url(proc.stdout.readline().decode("utf-8").strip())
    return proc, match_zmq_url(line), web_url


def _color(rgba: np.ndarray) -> tuple[int, float]:
    r, g, b = (np.clip(rgba[:3], 0, 1) * 255).astype(int)
    return int(r) << 16 | int(g) << 8 | int(b), float(rgba[3])


def _geom_rgba(model: mujoco.MjModel, g: int) -> np.ndarray:
    mat = model.geom_matid[g]
    return model.mat_rgba[mat] if mat >= 0 else model.geom_rgba[g]


def _local_transform(model: mujoco.MjModel, g: int) -> np.ndarray:
    T = np.eye(4)
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, model.geom_quat[g])
    T[:3, :3] = R.reshape(3, 3)
    T[:3, 3] = model.geom_pos[g]
    return T


def geom_shapes(model: mujoco.MjModel, g: int) -> list[tuple[mg.Geometry, np.ndarray]]:
    """meshcat geometries and their transforms in the geom's frame for MuJoCo geom `g` (empty if unsupported)."""
    size = model.geom_size[g]
    kind = model.geom_type[g]
    cyl_to_z = mtf.rotation_matrix(np.pi / 2, [1, 0, 0])  # meshcat cylinders run along y, MuJoCo's along z
    if kind == mujoco.mjtGeom.mjGEOM_BOX:
        return [(mg.Box(2 * size), np.eye(4))]
    if kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        return [(mg.Sphere(size[0]), np.eye(4))]
    if kind == mujoco.mjtGeom.mjGEOM_ELLIPSOID:
        return [(mg.Ellipsoid(size[:3]), np.eye(4))]
    if kind == mujoco.mjtGeom.mjGEOM_CYLINDER:
        return [(mg.Cylinder(2 * size[1], size[0]), cyl_to_z)]
    if kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
        r, h = size[0], size[1]
        return [(mg.Cylinder(2 * h, r), cyl_to_z), (mg.Sphere(r), mtf.translation_matrix([0, 0, h])),
                (mg.Sphere(r), mtf.translation_matrix([0, 0, -h]))]
    if kind == mujoco.mjtGeom.mjGEOM_PLANE:
        return [(mg.Box([2 * PLANE_HALF_SIZE, 2 * PLANE_HALF_SIZE, 0.002]), np.eye(4))]
    return []


def body_transform(data: mujoco.MjData, b: int) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = data.xmat[b].reshape(3, 3)
    T[:3, 3] = data.xpos[b]
    return T


class MeshcatViewer:
    """A meshcat scene of a KitchenArm; the zmq server it starts is ended by PID in close()/__exit__.

    Args:
        arm: The arm whose model is shown.
        prefix: meshcat path under which the kitchen is drawn.
    """

    def __init__(self, arm: KitchenArm, prefix: str = "kitchen") -> None:
        self.model = arm.model
        self.data = mujoco.MjData(arm.model)
        self.prefix = prefix
        self._server: subprocess.Popen | None
        self._server, zmq_url, _ = start_server()
        self.server_pid: int | None = self._server.pid
        try:
            self.vis = meshcat.Visualizer(zmq_url=zmq_url)
        except BaseException:
            self._server.kill()
            self._server.wait(timeout=5)
            raise
        self.bodies = self._build()
        self.moving = [b for b in self.bodies if self.model.body_weldid[b] != 0]
        self._setup_camera()
        self.show_qpos(arm.data.qpos)

    def _node(self, b: int):
        return self.vis[self.prefix][f"b{b}_{self.model.body(b).name or 'world'}"]

    def _build(self) -> list[int]:
        m = self.model
        bodies = []
        for g in range(m.ngeom):
            rgba = _geom_rgba(m, g)
            if m.geom_group[g] not in VISIBLE_GROUPS or rgba[3] <= 0.01:
                continue
            b = int(m.geom_bodyid[g])
            color, opacity = _color(rgba)
            material = mg.MeshPhongMaterial(color=color, opacity=opacity, transparent=opacity < 1.0)
            for k, (shape, T_shape) in enumerate(geom_shapes(m, g)):
                node = self._node(b)[f"g{g}_{k}"]
                node.set_object(shape, material)
                node.set_transform(_local_transform(m, g) @ T_shape)
            if b not in bodies:
                bodies.append(b)
        return bodies

    def _setup_camera(self) -> None:
        self.vis["/Grid"].set_property("visible", False)
        self.vis["/Axes"].set_property("visible", False)
        self.vis["/Cameras/default"].set_transform(mtf.translation_matrix(CAMERA_TARGET))
        dx, dy, dz = CAMERA_OFFSET  # the camera's "rotated" frame is y-up: (x, z, -y) in world terms
        self.vis["/Cameras/default/rotated/<object>"].set_property("position", [dx, dz, -dy])

    def show_qpos(self, qpos: np.ndarray) -> None:
        """Pose every body as MuJoCo places it at `qpos` (nq,)."""
        self.data.qpos[:] = qpos
        mujoco.mj_kinematics(self.model, self.data)
        for b in self.bodies:
            self._node(b).set_transform(body_transform(self.data, b))

    def animate(self, result: SkillResult, fps: float = 25.0, play: bool = True, repetitions: int = 1) -> Animation:
        """Load a result's motion as a meshcat animation (keyframes at `fps` per simulated second)."""
        anim = Animation(default_framerate=fps)
        for frame, i in enumerate(sample_indices(result.times, fps)):
            self.data.qpos[:] = result.qpos[i]
            mujoco.mj_kinematics(self.model, self.data)
            with anim.at_frame(self.vis, frame) as f:
                for b in self.moving:
                    f[self.prefix][f"b{b}_{self.model.body(b).name}"].set_transform(body_transform(self.data, b))
        if len(result.qpos):
            self.show_qpos(result.qpos[0])
        self.vis.set_animation(anim, play=play, repetitions=repetitions)
        return anim

    def export_html(self, result: SkillResult, path: str | Path, fps: float = 25.0) -> Path:
        """Write a standalone HTML file (scene + animation, no network needed) of a result."""
        self.animate(result, fps=fps, play=True, repetitions=1000)
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(self.vis.static_html(), encoding="utf-8")
        return path

    def jupyter_cell(self, height: int = 500):
        """IPython HTML that embeds the live viewer in a notebook cell (make it the cell's last expression)."""
        return self.vis.jupyter_cell(height=height)

    def close(self) -> None:
        """End the zmq server subprocess by its PID (meshcat's close() leaves it running)."""
        try:
            self.vis.window.zmq_socket.close(linger=0)
        except Exception:  # noqa: BLE001 - closing a socket that is already gone is fine
            pass
        if self._server is None or self._server.poll() is not None:
            return
        os.kill(self.server_pid, signal.SIGTERM)
        try:
            self._server.wait(timeout=5)
        except subprocess.TimeoutExpired:
            os.kill(self.server_pid, signal.SIGKILL)
            self._server.wait(timeout=5)

    def __enter__(self) -> "MeshcatViewer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def export_html(arm: KitchenArm, result: SkillResult, path: str | Path, fps: float = 25.0) -> Path:
    """Export one result as a standalone HTML animation, starting and ending a meshcat server for it."""
    with MeshcatViewer(arm) as viewer:
        return viewer.export_html(result, path, fps=fps)
