"""Differential inverse kinematics of the arm's tool site: damped least squares on ``mujoco.mj_jacSite``.

Poses are (position (3,), rotation matrix (3, 3)) in world coordinates. The solver works on its own ``MjData``, so
planning never touches the simulation state. Joint vectors are the six arm joints of :data:`scene.ARM_JOINTS`.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np


@dataclass(frozen=True)
class IKConfig:
    """Damped-least-squares settings.

    Attributes:
        damping: Damping lambda (m); larger is smoother near singularities, slower to converge.
        rot_weight: Metres of position error one radian of orientation error counts as.
        max_step: Largest joint change of one iteration (rad).
        tol_pos: Position error (m) at which a solve has converged.
        tol_rot: Orientation error (rad) at which a solve has converged.
        max_iters: Iterations of a full solve.
        track_iters: Iterations per control tick while tracking a moving target.
        limit_margin: Distance kept from every joint limit (rad).
    """

    damping: float = 0.03
    rot_weight: float = 0.3
    max_step: float = 0.25
    tol_pos: float = 1e-3
    tol_rot: float = 5e-3
    max_iters: int = 150
    track_iters: int = 3
    limit_margin: float = 0.05


@dataclass(frozen=True)
class IKSolution:
    """Result of a solve: joints (6,), remaining position error (m) and orientation error (rad)."""

    q: np.ndarray
    pos_error: float
    rot_error: float
    converged: bool


def rotation_error(R_target: np.ndarray, R_current: np.ndarray) -> np.ndarray:
    """World-frame rotation vector (3,) that turns R_current into R_target (rad)."""
    q_t, q_c, q_c_inv, q_err = np.zeros(4), np.zeros(4), np.zeros(4), np.zeros(4)
    mujoco.mju_mat2Quat(q_t, R_target.reshape(9))
    mujoco.mju_mat2Quat(q_c, R_current.reshape(9))
    mujoco.mju_negQuat(q_c_inv, q_c)
    mujoco.mju_mulQuat(q_err, q_t, q_c_inv)
    if q_err[0] < 0:
        q_err = -q_err
    vel = np.zeros(3)
    mujoco.mju_quat2Vel(vel, q_err, 1.0)
    return vel


class DiffIK:
    """DLS inverse kinematics for one site over a set of joints.

    Args:
        model: The compiled model.
        site_id: Tool site.
        qpos_adr: qpos addresses of the arm joints (n,).
        dof_adr: dof addresses of the arm joints (n,).
        joint_range: Limits (n, 2) (rad).
        config: Solver settings.
    """

    def __init__(self, model: mujoco.MjModel, site_id: int, qpos_adr: np.ndarray, dof_adr: np.ndarray,
                 joint_range: np.ndarray, config: IKConfig = IKConfig()) -> None:
        self.model = model
        self.data = mujoco.MjData(model)
        self.site_id = site_id
        self.qpos_adr = np.asarray(qpos_adr)
        self.dof_adr = np.asarray(dof_adr)
        self.config = config
        self.lower = joint_range[:, 0] + config.limit_margin
        self.upper = joint_range[:, 1] - config.limit_margin
        self._jacp = np.zeros((3, model.nv))
        self._jacr = np.zeros((3, model.nv))

    def fk(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tool pose (position (3,), rotation (3, 3)) at joints q (rad)."""
        self.data.qpos[self.qpos_adr] = q
        mujoco.mj_kinematics(self.model, self.data)
        return self.data.site_xpos[self.site_id].copy(), self.data.site_xmat[self.site_id].reshape(3, 3).copy()

    def step(self, q: np.ndarray, pos: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, float, float]:
        """One DLS iteration toward (pos, R); returns (new q, position error before it, rotation error before it)."""
        cfg = self.config
        p_cur, R_cur = self.fk(q)
        mujoco.mj_comPos(self.model, self.data)
        mujoco.mj_jacSite(self.model, self.data, self._jacp, self._jacr, self.site_id)
        e_pos = pos - p_cur
        e_rot = rotation_error(R, R_cur)
        J = np.vstack([self._jacp[:, self.dof_adr], cfg.rot_weight * self._jacr[:, self.dof_adr]])
        e = np.concatenate([e_pos, cfg.rot_weight * e_rot])
        dq = J.T @ np.linalg.solve(J @ J.T + cfg.damping**2 * np.eye(6), e)
        biggest = np.max(np.abs(dq))
        if biggest > cfg.max_step:
            dq *= cfg.max_step / biggest
        return np.clip(q + dq, self.lower, self.upper), float(np.linalg.norm(e_pos)), float(np.linalg.norm(e_rot))

    def errors(self, q: np.ndarray, pos: np.ndarray, R: np.ndarray) -> tuple[float, float]:
        p_cur, R_cur = self.fk(q)
        return float(np.linalg.norm(pos - p_cur)), float(np.linalg.norm(rotation_error(R, R_cur)))

    def solve(self, q0: np.ndarray, pos: np.ndarray, R: np.ndarray, iters: int | None = None) -> IKSolution:
        """Iterate DLS from q0 until converged or out of iterations."""
        cfg = self.config
        q = np.clip(np.asarray(q0, dtype=float).copy(), self.lower, self.upper)
        for _ in range(cfg.max_iters if iters is None else iters):
            q_next, e_pos, e_rot = self.step(q, pos, R)
            if e_pos < cfg.tol_pos and e_rot < cfg.tol_rot:
                break
            q = q_next
        e_pos, e_rot = self.errors(q, pos, R)
        return IKSolution(q=q, pos_error=e_pos, rot_error=e_rot,
                          converged=e_pos < cfg.tol_pos and e_rot < cfg.tol_rot)

    def track(self, q: np.ndarray, pos: np.ndarray, R: np.ndarray) -> np.ndarray:
        """A few DLS iterations from the previous reference: the per-tick update while following a path."""
        for _ in range(self.config.track_iters):
            q, e_pos, e_rot = self.step(q, pos, R)
            if e_pos < 0.2 * self.config.tol_pos and e_rot < 0.2 * self.config.tol_rot:
                break
        return q
