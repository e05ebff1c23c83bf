"""The arm controller: runs MuJoCo while the arm follows smooth references, and records what happened.

Every primitive advances physics in control ticks of ``ControlConfig.control_dt``: the reference joints come from
differential IK on a tool-pose path (or from a joint path), position servos track them, and each tick records the
joints, the full ``qpos`` (for replay in meshcat and the renderer) and the tool position. Grasping switches a weld
on only after both finger pads touch the object.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from robochar.actions.motion import MotionParams
from robochar.sim.ik import DiffIK, IKConfig, IKSolution
from robochar.sim.scene import Scene
from robochar.sim.trajectory import PosePath, line_path, min_jerk


class SkillFailure(Exception):
    """A skill could not finish. ``code`` is one of FAILURE_CODES; the message says what and where."""

    def __init__(self, code: str, message: str) -> None:
        super().__init__(message)
        self.code = code


#: object_not_found: not in the scene; unreachable: IK cannot reach a needed pose; grasp_lost: the fingers closed on
#: nothing or the object slipped away while carried; unstable: the simulation produced a non-finite state.
FAILURE_CODES = ("object_not_found", "unreachable", "grasp_lost", "unstable")


@dataclass(frozen=True)
class ControlConfig:
    """Controller knobs (seconds, metres, radians).

    Attributes:
        control_dt: Time between reference updates and recorded samples (s).
        settle_s: Time the reference is held at a waypoint before its error is measured (s).
        reach_tol: Tool position error (m) allowed at a waypoint; larger fails the skill as unreachable.
        plan_tol_pos: IK residual (m) above which a target pose counts as unreachable.
        plan_tol_rot: IK orientation residual (rad) above which a target pose counts as unreachable.
        grip_squeeze: How far inside the object's half width the fingers are commanded (m).
        grip_open_margin: Clearance added to the half width when opening around an object (m).
        grip_close_s: Duration of closing the fingers at nominal speed (s).
        grasp_drift: Distance (m) a held object may move away from its grasp offset before the grasp counts as lost.
    """

    control_dt: float = 0.01
    settle_s: float = 0.15
    reach_tol: float = 0.015
    plan_tol_pos: float = 0.004
    plan_tol_rot: float = 0.03
    grip_squeeze: float = 0.006
    grip_open_margin: float = 0.025
    grip_close_s: float = 0.5
    grasp_drift: float = 0.03


@dataclass
class Waypoint:
    """A tool target of a skill and how close the simulated arm came to it (positions in m)."""

    label: str
    target: np.ndarray
    reached: np.ndarray
    index: int = -1  # sample of the recording at which it was measured

    @property
    def error(self) -> float:
        return float(np.linalg.norm(self.reached - self.target))


@dataclass
class Recording:
    """Samples at control rate: times (T,), joints (T, 8), qpos (T, nq), tool positions (T, 3)."""

    times: list[float] = field(default_factory=list)
    joints: list[np.ndarray] = field(default_factory=list)
    qpos: list[np.ndarray] = field(default_factory=list)
    ee: list[np.ndarray] = field(default_factory=list)


def pose_of_body(data: mujoco.MjData, body: int) -> tuple[np.ndarray, np.ndarray]:
    return data.xpos[body].copy(), data.xmat[body].reshape(3, 3).copy()


class ArmController:
    """Primitives the skills are written in: move, follow, grip, grasp, release, hand over, wait.

    Args:
        scene: The compiled kitchen.
        data: Its simulation state (advanced in place).
        motion: Personality's motion style: durations are divided by speed, pauses last `hesitation` seconds.
        config: Controller knobs.
        ik_config: IK solver settings.
        home_q: Resting joints (6,) (rad); default: the joints at construction.
    """

    def __init__(self, scene: Scene, data: mujoco.MjData, motion: MotionParams,
                 config: ControlConfig = ControlConfig(), ik_config: IKConfig = IKConfig(),
                 home_q: np.ndarray | None = None) -> None:
        self.scene, self.model, self.data = scene, scene.model, data
        self.motion, self.config = motion, config
        self.ik = DiffIK(self.model, scene.ee_site, scene.joint_qpos[:6], scene.joint_dof[:6],
                         scene.joint_range[:6], ik_config)
        self.n_sub = max(1, round(config.control_dt / self.model.opt.timestep))
        self.q_ref = data.qpos[scene.joint_qpos[:6]].copy()
        self.home_q = self.q_ref.copy() if home_q is None else np.asarray(home_q, dtype=float)
        self.grip_ref = float(data.qpos[scene.joint_qpos[6]])
        self.held: str | None = None
        self._held_offset: np.ndarray | None = None
        self.waypoints: list[Waypoint] = []
        self.rec = Recording()
        self.metrics: dict[str, float] = {}
        self._record()

    # ----------------------------------------------------------------------------------------------- timing
    def duration(self, nominal_s: float) -> float:
        """Nominal duration (s) scaled by the motion speed."""
        return nominal_s / self.motion.speed

    def hesitate(self) -> None:
        """Pause for the motion's hesitation (s); nothing when it is zero."""
        if self.motion.hesitation > 0:
            self.wait(self.motion.hesitation)

    # ----------------------------------------------------------------------------------------------- physics
    def _record(self) -> None:
        d, s = self.data, self.scene
        self.rec.times.append(float(d.time))
        self.rec.joints.append(d.qpos[s.joint_qpos].copy())
        self.rec.qpos.append(d.qpos.copy())
        self.rec.ee.append(d.site_xpos[s.ee_site].copy())

    def _tick(self) -> None:
        d, s = self.data, self.scene
        d.ctrl[s.actuator[:6]] = self.q_ref
        d.ctrl[s.actuator[6:]] = self.grip_ref
        for _ in range(self.n_sub):
            mujoco.mj_step(self.model, d)
        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            raise SkillFailure("unstable", f"the simulation diverged at t={d.time:.3f} s")
        if self.held is not None and self._held_offset is not None:
            drift = np.linalg.norm(self._object_in_hand(self.held) - self._held_offset)
            if drift > self.config.grasp_drift:
                raise SkillFailure("grasp_lost", f"{self.held!r} slipped {drift:.3f} m out of the gripper")
        self._record()

    def wait(self, seconds: float) -> None:
        for _ in range(max(1, round(seconds / self.config.control_dt))):
            self._tick()

    # ----------------------------------------------------------------------------------------------- poses
    def tool_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """The reference tool pose (FK of the reference joints)."""
        return self.ik.fk(self.q_ref)

    def measured_tool_position(self) -> np.ndarray:
        return self.data.site_xpos[self.scene.ee_site].copy()

    def body_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        return pose_of_body(self.data, self.scene.body_id(name))

    def site_position(self, name: str) -> np.ndarray:
        return self.data.site_xpos[self.model.site(name).id].copy()

    def _object_in_hand(self, name: str) -> np.ndarray:
        p_h, R_h = pose_of_body(self.data, self.scene.hand_body)
        p_o, _ = self.body_pose(name)
        return R_h.T @ (p_o - p_h)

    def tool_in_object(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """The tool pose in the frame of object `name` (position (3,), rotation (3, 3))."""
        p_o, R_o = self.body_pose(name)
        d = self.data
        p_t, R_t = d.site_xpos[self.scene.ee_site], d.site_xmat[self.scene.ee_site].reshape(3, 3)
        return R_o.T @ (p_t - p_o), R_o.T @ R_t

    # ----------------------------------------------------------------------------------------------- planning
    def _seeds(self, pos: np.ndarray) -> list[np.ndarray]:
        """Starting joints for a full solve: the reference, then standard postures turned toward the target."""
        phi = float(np.arctan2(pos[1], pos[0]))
        postures = [self.home_q, np.array([0.0, 0.5, 1.0, 0.0, 0.0, 0.0]), np.array([0.0, 0.2, 1.2, 0.0, 1.5, 0.0]),
                    np.array([0.0, 0.9, 0.6, 0.0, 0.1, 0.0])]
        seeds = [self.q_ref]
        for q in postures:
            q = q.copy()
            q[0] = phi
            seeds.append(q)
        return seeds

    def solve(self, pos: np.ndarray, R: np.ndarray, label: str) -> IKSolution:
        """Full IK solve for a pose; of the converged solutions the one nearest the reference joints.

        Raises:
            SkillFailure: unreachable, when no seed converges within the planning tolerances.
        """
        cfg = self.config
        best: IKSolution | None = None
        found: list[IKSolution] = []
        for q0 in self._seeds(pos):
            sol = self.ik.solve(q0, pos, R)
            if sol.pos_error < cfg.plan_tol_pos and sol.rot_error < cfg.plan_tol_rot:
                found.append(sol)
                if q0 is self.q_ref and np.max(np.abs(sol.q - self.q_ref)) < 1.0:
                    break
            elif best is None or sol.pos_error + 0.1 * sol.rot_error < best.pos_error + 0.1 * best.rot_error:
                best = sol
        if found:
            return min(found, key=lambda s: float(np.sum(np.abs(s.q - self.q_ref))))
        assert best is not None
        raise SkillFailure("unreachable", f"{label}: the tool cannot reach {np.round(pos, 3).tolist()} "
                                          f"(IK residual {best.pos_error:.3f} m, {best.rot_error:.2f} rad)")

    # ----------------------------------------------------------------------------------------------- motion
    def follow(self, path: PosePath, nominal_s: float, label: str | None = None, on_tick=None) -> None:
        """Follow a tool-pose path with minimum-jerk progress; `label` records the end as a waypoint.

        on_tick: optional callable run after every control tick (e.g. to watch contacts).
        """
        T = self.duration(nominal_s)
        n = max(2, round(T / self.config.control_dt))
        for k in range(1, n + 1):
            pos, R = path(float(min_jerk(k / n)))
            self.q_ref = self.ik.track(self.q_ref, pos, R)
            self._tick()
            if on_tick is not None:
                on_tick()
        if label is not None:
            pos, R = path(1.0)
            sol = self.ik.solve(self.q_ref, pos, R)
            self.q_ref = sol.q
            self.check_waypoint(label, pos)

    def check_waypoint(self, label: str, pos: np.ndarray) -> None:
        """Hold still for the settle time, record the tool's distance to `pos`; unreachable if beyond tolerance."""
        self.wait(self.config.settle_s)
        self.waypoints.append(Waypoint(label, np.asarray(pos, dtype=float).copy(), self.measured_tool_position(),
                                       index=len(self.rec.times) - 1))
        if self.waypoints[-1].error > self.config.reach_tol:
            raise SkillFailure("unreachable", f"{label}: the tool stopped {self.waypoints[-1].error:.3f} m "
                                              f"from its target {np.round(pos, 3).tolist()}")

    def transit(self, pos: np.ndarray, R: np.ndarray, nominal_s: float, label: str) -> None:
        """Joint-space minimum-jerk move to the IK solution of (pos, R): for large moves through free space."""
        sol = self.solve(pos, R, label)
        self.move_joints(sol.q, nominal_s)
        self.check_waypoint(label, pos)

    def move_to(self, pos: np.ndarray, R: np.ndarray, nominal_s: float, label: str) -> None:
        """Straight-line tool motion to (pos, R), checked for reachability before moving."""
        self.solve(pos, R, label)
        p0, R0 = self.tool_pose()
        self.follow(line_path(p0, R0, pos, R), nominal_s, label)

    def move_joints(self, q_target: np.ndarray, nominal_s: float) -> None:
        """Minimum-jerk motion in joint space to q_target (6,) (rad), clipped inside the limits."""
        q0 = self.q_ref.copy()
        q1 = np.clip(q_target, self.ik.lower, self.ik.upper)
        T = self.duration(nominal_s)
        n = max(2, round(T / self.config.control_dt))
        for k in range(1, n + 1):
            self.q_ref = q0 + float(min_jerk(k / n)) * (q1 - q0)
            self._tick()

    def joint_path(self, fn, nominal_s: float) -> None:
        """Follow q = fn(s) (6,), s the linear time fraction in [0, 1]; fn supplies its own smoothness."""
        T = self.duration(nominal_s)
        n = max(2, round(T / self.config.control_dt))
        for k in range(1, n + 1):
            self.q_ref = np.clip(fn(k / n), self.ik.lower, self.ik.upper)
            self._tick()

    # ----------------------------------------------------------------------------------------------- gripper
    def gripper(self, half_width: float, nominal_s: float = 0.3) -> None:
        """Move the fingers to `half_width` (m from the centre line each) with a min-jerk ramp."""
        lo, hi = self.scene.joint_range[6]
        g0, g1 = self.grip_ref, float(np.clip(half_width, lo, hi))
        n = max(2, round(self.duration(nominal_s) / self.config.control_dt))
        for k in range(1, n + 1):
            self.grip_ref = g0 + float(min_jerk(k / n)) * (g1 - g0)
            self._tick()

    def open_for(self, name: str) -> None:
        self.gripper(self.scene.grasp(name).half_width + self.config.grip_open_margin)

    def in_contact(self, geom: int, bodies: tuple[int, ...]) -> bool:
        """Whether geom `geom` touches any geom of `bodies` now."""
        d, m = self.data, self.model
        for i in range(d.ncon):
            g1, g2 = d.contact[i].geom1, d.contact[i].geom2
            if (g1 == geom and m.geom_bodyid[g2] in bodies) or (g2 == geom and m.geom_bodyid[g1] in bodies):
                return True
        return False

    def _pads_touch(self, body: int) -> tuple[bool, bool]:
        d, m = self.data, self.model
        left = right = False
        for i in range(d.ncon):
            c = d.contact[i]
            g1, g2 = c.geom1, c.geom2
            for pad, other in ((g1, g2), (g2, g1)):
                if m.geom_bodyid[other] == body:
                    left |= pad == self.scene.pad_geoms[0]
                    right |= pad == self.scene.pad_geoms[1]
        return left, right

    def _activate_weld(self, weld: str, body1: int, body2: int) -> None:
        p1, R1 = pose_of_body(self.data, body1)
        p2, R2 = pose_of_body(self.data, body2)
        eq = self.scene.eq_id(weld)
        q_rel = np.zeros(4)
        mujoco.mju_mat2Quat(q_rel, (R1.T @ R2).reshape(9))
        self.model.eq_data[eq, 0:3] = 0.0
        self.model.eq_data[eq, 3:6] = R1.T @ (p2 - p1)
        self.model.eq_data[eq, 6:10] = q_rel
        self.model.eq_data[eq, 10] = 1.0
        self.data.eq_active[eq] = 1

    def grasp(self, name: str, body: str | None = None, half_width: float | None = None) -> None:
        """Close the fingers; when both pads touch `body` (default: the object) weld it to the hand.

        Raises:
            SkillFailure: grasp_lost when the fingers close without touching it from both sides.
        """
        body_name = body or name
        body_id = self.scene.body_id(body_name)
        width = self.scene.grasp(name).half_width if half_width is None else half_width
        self.gripper(width - self.config.grip_squeeze, self.config.grip_close_s)
        touching = self._pads_touch(body_id)
        for _ in range(20):
            if all(touching):
                break
            self._tick()
            touching = self._pads_touch(body_id)
        if not all(touching):
            raise SkillFailure("grasp_lost", f"the fingers closed without holding {name!r} "
                                             f"(left pad touching: {touching[0]}, right: {touching[1]})")
        self._activate_weld(f"grasp_{body_name}", self.scene.hand_body, body_id)
        if name == "flower" and self.scene.has("vase"):
            self.data.eq_active[self.scene.eq_id("flower_in_vase")] = 0
        self.held = body_name
        self._held_offset = self._object_in_hand(body_name)

    def release(self, open_to: float | None = None) -> None:
        """Switch the grasp weld off and open the fingers."""
        if self.held is None:
            return
        name = self.held
        self.data.eq_active[self.scene.eq_id(f"grasp_{name}")] = 0
        self.held, self._held_offset = None, None
        held = self.scene.grasps.get(name)
        width = open_to if open_to is not None else (held.half_width if held else 0.035) + 0.02
        self.gripper(width, 0.3)

    def hand_over(self) -> None:
        """Give the held object to the person: their hand's weld takes it, then the gripper lets go."""
        if self.held is None:
            return
        name = self.held
        self._activate_weld(f"handoff_{name}", self.scene.body_id("human_hand"), self.scene.body_id(name))
        self.release()
