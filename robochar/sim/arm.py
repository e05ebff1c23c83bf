"""KitchenArm: the simulated kitchen robot that executes the character's actions in MuJoCo."""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from robochar.actions.motion import MotionParams
from robochar.sim.action_space import ArmActionSpace, load_arm_action_space
from robochar.sim.controller import ArmController, ControlConfig, SkillFailure, Waypoint
from robochar.sim.ik import IKConfig
from robochar.sim.scene import JOINTS, Scene, SceneConfig, build_scene
from robochar.sim.skills import HOME_TOOL, SKILLS


@dataclass
class SkillResult:
    """What happened when the arm performed one action.

    Attributes:
        action: The action name; args: its resolved arguments; motion: the motion parameters used.
        success: Whether the skill finished; failure: None or a code of controller.FAILURE_CODES; reason: message.
        joint_names: Names of the joint_trajectory columns (6 arm joints, then the 2 fingers).
        joint_trajectory: Joint positions (T, 8) at control rate (rad for the arm, m for the fingers).
        times: Simulated time of each sample (T,) (s), from 0 at the start of the action.
        qpos: Full MuJoCo qpos (T, nq) for replaying the motion in a viewer or renderer.
        ee_positions: Tool-site positions (T, 3) (m).
        waypoints: Tool targets and where the arm got to.
        object_poses: Object name -> final pose (7,) = position (m) and quaternion (w, x, y, z).
        metrics: Skill-specific numbers (e.g. max_tilt_rad, taps, door_angle_rad).
    """

    action: str
    args: dict
    motion: MotionParams
    success: bool
    failure: str | None
    reason: str
    joint_names: tuple[str, ...]
    joint_trajectory: np.ndarray
    times: np.ndarray
    qpos: np.ndarray
    ee_positions: np.ndarray
    waypoints: list[Waypoint] = field(default_factory=list)
    object_poses: dict[str, np.ndarray] = field(default_factory=dict)
    metrics: dict[str, float] = field(default_factory=dict)

    def save(self, path: str | Path) -> Path:
        """Write the result to one .npz (arrays, plus the rest as JSON) that load() reads back."""
        meta = {"action": self.action, "args": self.args, "motion": self.motion.to_dict(), "success": self.success,
                "failure": self.failure, "reason": self.reason, "joint_names": list(self.joint_names),
                "metrics": self.metrics,
                "waypoints": [{"label": w.label, "target": w.target.tolist(), "reached": w.reached.tolist(),
                               "index": w.index} for w in self.waypoints],
                "object_poses": {k: v.tolist() for k, v in self.object_poses.items()}}
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(path, joint_trajectory=self.joint_trajectory, times=self.times, qpos=self.qpos,
                            ee_positions=self.ee_positions, meta=np.array(json.dumps(meta)))
        return path

    @classmethod
    def load(cls, path: str | Path) -> "SkillResult":
        with np.load(path) as z:
            meta = json.loads(str(z["meta"]))
            arrays = {k: z[k] for k in ("joint_trajectory", "times", "qpos", "ee_positions")}
        return cls(action=meta["action"], args=meta["args"], motion=MotionParams(**meta["motion"]),
                   success=meta["success"], failure=meta["failure"], reason=meta["reason"],
                   joint_names=tuple(meta["joint_names"]), metrics=meta["metrics"],
                   waypoints=[Waypoint(w["label"], np.array(w["target"]), np.array(w["reached"]), w["index"])
                              for w in meta["waypoints"]],
                   object_poses={k: np.array(v) for k, v in meta["object_poses"].items()}, **arrays)

    def summary(self) -> dict:
        """JSON-friendly digest: outcome, duration, largest waypoint error and the metrics."""
        return {"action": self.action, "args": self.args, "success": self.success, "failure": self.failure,
                "reason": self.reason, "duration_s": float(self.times[-1]) if len(self.times) else 0.0,
                "samples": int(len(self.times)),
                "max_waypoint_error_m": max((w.error for w in self.waypoints), default=0.0),
                "metrics": dict(self.metrics)}


class KitchenArm:
    """The arm on the kitchen counter.

    Args:
        seed: Seed of the objects' placement jitter (same seed -> same scene -> same trajectories).
        objects: None for every object of the action space; names to include; or name -> None | (x, y) place.
        scene_config, control_config, ik_config: Knobs of the scene, controller and IK.
        action_space: Defaults to data/action_space.yaml; a story's space (``load_arm_action_space().extended(...)``)
            adds its objects, which are built into the scene at free, reachable places drawn from the seed.
        person: Who the arm serves (the scenario's person), used in the labels of the motions.

    Raises:
        ValueError: An unknown object (the message lists the allowed ones), or no free place for a story object.
    """

    def __init__(self, seed: int = 0, objects: Iterable[str] | Mapping[str, object] | None = None,
                 scene_config: SceneConfig = SceneConfig(), control_config: ControlConfig = ControlConfig(),
                 ik_config: IKConfig = IKConfig(), action_space: ArmActionSpace | None = None,
                 person: str = "the person") -> None:
        self.seed = seed
        self.action_space = action_space or load_arm_action_space()
        missing = sorted(set(self.action_space.actions) ^ set(SKILLS))
        if missing:
            raise RuntimeError(f"actions and skills disagree on {missing}")
        self.scene: Scene = build_scene(self.action_space.objects, objects, seed=seed, config=scene_config)
        self.scene.person = person
        self.model = self.scene.model
        self.data = mujoco.MjData(self.model)
        self.scene_config, self.control_config, self.ik_config = scene_config, control_config, ik_config
        self._eq_data0 = self.model.eq_data.copy()
        ctl = ArmController(self.scene, self.data, MotionParams(), control_config, ik_config)
        ctl.q_ref = np.array([0.0, 0.4, 1.5, 0.0, 1.2, 0.0])
        self.home_q = ctl.solve(*HOME_TOOL, "home").q
        self.reset()

    @property
    def objects(self) -> tuple[str, ...]:
        return self.scene.objects

    def reset(self) -> None:
        """Put everything back: arm at home with open fingers, objects at their places, door closed; let it settle."""
        m, d, s = self.model, self.data, self.scene
        mujoco.mj_resetData(m, d)
        m.eq_data[:] = self._eq_data0
        d.qpos[s.joint_qpos[:6]] = self.home_q
        d.qpos[s.joint_qpos[6:]] = 0.04
        d.ctrl[s.actuator[:6]] = self.home_q
        d.ctrl[s.actuator[6:]] = 0.04
        mujoco.mj_forward(m, d)
        for _ in range(round(self.scene_config.settle_s / m.opt.timestep)):
            mujoco.mj_step(m, d)
        d.time = 0.0

    def object_poses(self) -> dict[str, np.ndarray]:
        poses = {}
        for name in self.scene.objects:
            b = self.scene.body_id(name)
            poses[name] = np.concatenate([self.data.xpos[b], self.data.xquat[b]])
        if self.scene.has("cabinet"):
            b = self.scene.body_id("cabinet_door")
            poses["cabinet_door"] = np.concatenate([self.data.xpos[b], self.data.xquat[b]])
        return poses

    def execute(self, action: str, args: dict | None = None, motion: MotionParams | None = None) -> SkillResult:
        """Perform an action in simulation, continuing from the current state.

        Args:
            action: An action of the action space.
            args: Its arguments (defaults filled in from the file).
            motion: Speed, amplitude and hesitation (default MotionParams()).

        Returns:
            A SkillResult; a missing object, an unreachable pose or a lost grasp is a failure with a reason.

        Raises:
            ValueError: Unknown action, argument or value (nothing has moved).
        """
        resolved = self.action_space.resolve(action, args)
        motion = motion or MotionParams()
        if not isinstance(motion, MotionParams):
            raise ValueError(f"motion must be a robochar.actions.motion.MotionParams, got {type(motion).__name__}")
        t_start = float(self.data.time)
        ctl = ArmController(self.scene, self.data, motion, self.control_config, self.ik_config, self.home_q)
        success, failure, reason, metrics = True, None, "ok", {}
        missing = [o for o in self.action_space.requires[action] if not self.scene.has(o)]
        try:
            if missing:
                raise SkillFailure("object_not_found", f"object not found: {action} needs {missing} in the scene "
                                                       f"(present: {list(self.scene.objects)})")
            metrics = SKILLS[action](ctl, **resolved)
        except SkillFailure as exc:
            if ctl.held is not None:
                ctl.release()
            success, failure, reason = False, exc.code, str(exc)
        rec = ctl.rec
        return SkillResult(
            action=action, args=resolved, motion=motion, success=success, failure=failure, reason=reason,
            joint_names=JOINTS, joint_trajectory=np.array(rec.joints), times=np.array(rec.times) - t_start,
            qpos=np.array(rec.qpos), ee_positions=np.array(rec.ee), waypoints=list(ctl.waypoints),
            object_poses=self.object_poses(), metrics={k: float(v) for k, v in metrics.items()})
