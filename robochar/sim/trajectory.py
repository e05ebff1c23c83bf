"""Smooth time parameterisations: minimum-jerk scaling, pose interpolation and paths as functions of s in [0, 1]."""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np

#: A path maps progress s in [0, 1] to a tool pose (position (3,), rotation (3, 3)).
PosePath = Callable[[float], tuple[np.ndarray, np.ndarray]]


def min_jerk(s: float | np.ndarray) -> float | np.ndarray:
    """Minimum-jerk time scaling 10 s^3 - 15 s^4 + 6 s^5: zero velocity and acceleration at both ends."""
    s = np.clip(s, 0.0, 1.0)
    return s**3 * (10.0 - 15.0 * s + 6.0 * s**2)


def mat_to_quat(R: np.ndarray) -> np.ndarray:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.asarray(R, dtype=float).reshape(9))
    return q


def quat_to_mat(q: np.ndarray) -> np.ndarray:
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, np.asarray(q, dtype=float))
    return R.reshape(3, 3)


def slerp(q0: np.ndarray, q1: np.ndarray, s: float) -> np.ndarray:
    """Spherical linear interpolation of unit quaternions (w, x, y, z) along the shorter arc."""
    q0 = np.asarray(q0, dtype=float)
    q1 = np.asarray(q1, dtype=float)
    dot = float(np.dot(q0, q1))
    if dot < 0.0:
        q1, dot = -q1, -dot
    if dot > 0.9995:
        q = q0 + s * (q1 - q0)
        return q / np.linalg.norm(q)
    theta = np.arccos(dot)
    return (np.sin((1 - s) * theta) * q0 + np.sin(s * theta) * q1) / np.sin(theta)


def line_path(p0: np.ndarray, R0: np.ndarray, p1: np.ndarray, R1: np.ndarray) -> PosePath:
    """Straight line in position, slerp in orientation."""
    q0, q1 = mat_to_quat(R0), mat_to_quat(R1)
    p0, p1 = np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)

    def path(s: float) -> tuple[np.ndarray, np.ndarray]:
        return p0 + s * (p1 - p0), quat_to_mat(slerp(q0, q1, s))

    return path


def rot_z(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_y(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rotate_about_axis(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix of `angle` (rad) about the unit `axis` (Rodrigues)."""
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * (K @ K)
