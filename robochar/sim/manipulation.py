"""Manipulation building blocks on top of ArmController: grasp poses, pick, place, slide, pour, give.

All positions are world coordinates in metres; object frames sit at the object's bottom centre and objects start
upright. Tool orientations are rotation matrices whose z column is the approach direction and whose y column is the
fingers' closing axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robochar.sim.controller import ArmController, SkillFailure
from robochar.sim.scene import COUNTER_Z
from robochar.sim.trajectory import rot_y, rot_z



@dataclass(frozen=True)
class ManipConfig:
    """Heights (m), tilts (rad) and nominal durations (s) of the manipulation blocks.

    Attributes:
        pregrasp_up: Height above the grasp pose the tool comes down from.
        side_backoff: Distance the tool stays back, radially, before a side grasp.
        carry_clearance: Height of the object's bottom above the counter while carried.
        place_clearance: Gap below the object's bottom when it is let go.
        pour_clearance: Height of the spout above the rim while pouring.
        pour_tilt: Tilt of each built-in pouring vessel (rad).
        story_pour_tilt: Tilt of a story's vessel (rad; spout at its top centre, like a bottle).
        pour_hold_s: Time the vessel is held tilted.
        slide_lift: Height of the object's bottom above the counter while slid.
        approach_s: Nominal time of a move to a pre-grasp or pre-place pose.
        descend_s: Nominal time of a short vertical move.
        transport_s: Nominal time of carrying an object across the counter.
    """

    pregrasp_up: float = 0.12
    side_backoff: float = 0.1
    carry_clearance: float = 0.22
    place_clearance: float = 0.004
    pour_clearance: float = 0.035
    pour_tilt: tuple[tuple[str, float], ...] = (("teapot", 1.15), ("kettle", 1.15), ("sparkling_juice", 1.4))
    story_pour_tilt: float = 1.4
    pour_hold_s: float = 1.0
    slide_lift: float = 0.003
    approach_s: float = 1.3
    descend_s: float = 0.8
    transport_s: float = 1.6


def natural_closing_axis(position: np.ndarray) -> np.ndarray:
    """The closing axis of a wrist at rest over `position`: horizontal, perpendicular to the arm's plane."""
    phi = np.arctan2(position[1], position[0])
    return np.array([-np.sin(phi), np.cos(phi), 0.0])


def top_down(closing_axis: np.ndarray) -> np.ndarray:
    """Tool rotation pointing straight down with the fingers closing along `closing_axis` (made horizontal)."""
    y = np.array([closing_axis[0], closing_axis[1], 0.0])
    y /= np.linalg.norm(y)
    z = np.array([0.0, 0.0, -1.0])
    return np.column_stack([np.cross(y, z), y, z])


def horizontal(approach: np.ndarray) -> np.ndarray:
    """Tool rotation pointing horizontally along `approach`, fingers closing horizontally."""
    z = np.array([approach[0], approach[1], 0.0])
    z /= np.linalg.norm(z)
    y = np.array([-z[1], z[0], 0.0])
    return np.column_stack([np.cross(y, z), y, z])


class Manipulator:
    """Pick, place, slide, pour and give objects with one ArmController."""

    def __init__(self, ctl: ArmController, config: ManipConfig = ManipConfig()) -> None:
        self.ctl = ctl
        self.config = config

    def require(self, *names: str) -> None:
        """SkillFailure('object_not_found') for the first name not in the scene."""
        for name in names:
            if not self.ctl.scene.has(name):
                raise SkillFailure("object_not_found", f"object not found: {name!r} is not in the scene "
                                                       f"(present: {list(self.ctl.scene.objects)})")

    # ------------------------------------------------------------------------------------------- grasp poses
    def grasp_pose(self, name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(grasp position, tool rotation, pre-grasp position) for the object where it is now."""
        spec = self.ctl.scene.grasp(name)
        p_obj, R_obj = self.ctl.body_pose(name)
        pos = p_obj + np.array([0.0, 0.0, spec.height])
        natural = natural_closing_axis(pos)
        if spec.approach == "side":
            R = horizontal(np.array([pos[0], pos[1], 0.0]))
            return pos, R, pos - self.config.side_backoff * R[:, 2]
        axis = R_obj[:, 1] if spec.oriented else natural
        if np.dot(axis[:2], natural[:2]) < 0:
            axis = -axis
        return pos, top_down(axis), pos + np.array([0.0, 0.0, self.config.pregrasp_up])

    def pick(self, name: str, lift: float | None = None) -> None:
        """Approach, grasp and lift `name` so its bottom is `lift` (default: carry clearance) above the counter."""
        self.require(name)
        ctl, cfg = self.ctl, self.config
        pos, R, pre = self.grasp_pose(name)
        height = self.ctl.scene.grasp(name).height
        lift_z = COUNTER_Z + height + (cfg.carry_clearance if lift is None else lift)
        up = np.array([pos[0], pos[1], max(lift_z, pos[2] + 0.05)])
        for label, target in (("pre-grasp", pre), ("grasp", pos), ("lift", up)):
            ctl.solve(target, R, f"{label} {name}")
        ctl.open_for(name)
        if self.ctl.scene.grasp(name).approach == "side":  # come down in front of the object, never sweep through it
            ctl.transit(pre + np.array([0.0, 0.0, cfg.pregrasp_up]), R, cfg.approach_s, f"above pre-grasp {name}")
            ctl.move_to(pre, R, cfg.descend_s, f"pre-grasp {name}")
        else:
            ctl.transit(pre, R, cfg.approach_s, f"pre-grasp {name}")
        ctl.hesitate()
        ctl.move_to(pos, R, cfg.descend_s, f"grasp {name}")
        ctl.grasp(name)
        ctl.move_to(up, R, cfg.descend_s, f"lift {name}")

    # ------------------------------------------------------------------------------------------- placing
    def free_spot(self, name: str, xy: np.ndarray, step: float = 0.12, tries: int = 5) -> np.ndarray:
        """`xy`, or the nearest spot along the counter's y axis (steps of `step` m) clear of the other objects."""
        scene = self.ctl.scene
        others = [o for o in scene.objects if o in scene.grasps and o != name and o != "flower"]
        mine = scene.grasp(name).half_width
        for k in range(tries):
            offset = step * ((k + 1) // 2) * (1 if k % 2 else -1) if k else 0.0
            spot = np.asarray(xy, dtype=float) + np.array([0.0, offset])
            clear = all(np.linalg.norm(self.ctl.body_pose(o)[0][:2] - spot) > mine + scene.grasps[o].half_width + 0.02
                        for o in others)
            if clear:
                return spot
        return np.asarray(xy, dtype=float)

    def tool_for_object_pose(self, name: str, p_obj: np.ndarray, R_obj: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tool pose that puts the held object at (p_obj, R_obj), keeping the grasp offset."""
        p_to, R_to = self.ctl.tool_in_object(name)
        return p_obj + R_obj @ p_to, R_obj @ R_to

    def _target_rotation(self, name: str, xy: np.ndarray, R_final: np.ndarray | None) -> np.ndarray:
        if R_final is not None:
            return R_final
        p_obj, R_obj = self.ctl.body_pose(name)
        dphi = np.arctan2(xy[1], xy[0]) - np.arctan2(p_obj[1], p_obj[0])
        upright = rot_z(np.arctan2(R_obj[1, 0], R_obj[0, 0]))
        return rot_z(dphi) @ upright

    def place(self, name: str, xy: np.ndarray, surface_z: float = COUNTER_Z, R_final: np.ndarray | None = None,
              label: str = "place") -> None:
        """Carry the held object over `xy`, lower it onto the surface at height `surface_z`, let go, back off."""
        ctl, cfg = self.ctl, self.config
        xy = np.asarray(xy, dtype=float)
        R_obj = self._target_rotation(name, xy, R_final)
        down_obj = np.array([xy[0], xy[1], surface_z + cfg.place_clearance])
        above_obj = down_obj + np.array([0.0, 0.0, cfg.carry_clearance])
        p_above, R_tool = self.tool_for_object_pose(name, above_obj, R_obj)
        p_down, _ = self.tool_for_object_pose(name, down_obj, R_obj)
        ctl.solve(p_above, R_tool, f"{label} {name} (above)")
        ctl.solve(p_down, R_tool, f"{label} {name}")
        ctl.transit(p_above, R_tool, cfg.transport_s, f"carry {name}")
        ctl.hesitate()
        ctl.move_to(p_down, R_tool, cfg.descend_s, f"{label} {name}")
        ctl.release()
        ctl.move_to(p_down + np.array([0.0, 0.0, cfg.pregrasp_up]), R_tool, cfg.descend_s, f"retreat from {name}")

    def slide(self, name: str, xy: np.ndarray) -> None:
        """Grasp `name` and drag it along the counter to `xy` (its bottom just above the surface), then let go."""
        self.require(name)
        ctl, cfg = self.ctl, self.config
        self.pick(name, lift=cfg.slide_lift)
        p_obj, R_obj = ctl.body_pose(name)
        goal = np.array([xy[0], xy[1], p_obj[2]])
        p_goal, R_tool = self.tool_for_object_pose(name, goal, R_obj)
        ctl.solve(p_goal, R_tool, f"slide {name}")
        ctl.move_to(p_goal, R_tool, cfg.transport_s, f"slide {name}")
        ctl.release()
        ctl.move_to(p_goal + np.array([0.0, 0.0, cfg.pregrasp_up]), R_tool, cfg.descend_s, f"retreat from {name}")

    # ------------------------------------------------------------------------------------------- pouring
    def pour(self, vessel: str, container: str) -> float:
        """Pick `vessel`, tilt it with its spout over `container`, straighten it and put it back where it was.

        Returns:
            The largest tilt of the vessel from upright reached while pouring (rad).
        """
        self.require(vessel, container)
        ctl, cfg = self.ctl, self.config
        tilt = dict(cfg.pour_tilt).get(vessel, cfg.story_pour_tilt)
        spout = ctl.scene.grasp(vessel).spout
        if spout is None or container not in ctl.scene.tops:
            raise ValueError(f"pour: {vessel!r} has no spout or {container!r} no known rim; vessels: "
                             f"{sorted(n for n, g in ctl.scene.grasps.items() if g.spout)}")
        home_xy = ctl.body_pose(vessel)[0][:2].copy()
        R_home = ctl.body_pose(vessel)[1]
        self.pick(vessel)
        p_v, R_v = ctl.body_pose(vessel)
        spout_obj = R_v.T @ (ctl.site_position(spout) - p_v)
        p_c, _ = ctl.body_pose(container)
        target = p_c + np.array([0.0, 0.0, ctl.scene.tops[container] + cfg.pour_clearance])
        toward = float(np.arctan2(p_c[1], p_c[0]))

        # The spout is lowered only as far as keeps the vessel's lowest edge above the rim at every tilt.
        rim_z = p_c[2] + ctl.scene.tops[container]
        radius = ctl.scene.grasp(vessel).half_width
        # The vessel tips along its spout (object x) or, for a side grasp, away from the hand.
        _, R_to = ctl.tool_in_object(vessel)
        side = ctl.scene.grasp(vessel).approach == "side"
        beta = float(np.arctan2(R_to[1, 2], R_to[0, 2])) if side else 0.0

        def vessel_pose(theta: float, heading: float) -> tuple[np.ndarray, np.ndarray]:
            R = rot_z(heading) @ rot_y(theta) @ rot_z(-beta)
            lowest = (R @ spout_obj)[2] + radius * np.sin(theta)
            spout_at = target.copy()
            spout_at[2] = max(target[2], rim_z + cfg.pour_clearance + lowest)
            return spout_at - R @ spout_obj, R

        # Pour from beyond the container toward the arm (the wrist stays extended), else from the arm's side.
        heading, last_error = None, None
        for candidate in ((toward, toward + np.pi) if side else (toward + np.pi, toward)):
            try:
                for theta in np.linspace(0.0, tilt, 5):
                    ctl.solve(*self.tool_for_object_pose(vessel, *vessel_pose(theta, candidate)),
                              f"pour {vessel} into {container}")
            except SkillFailure as exc:
                last_error = exc
                continue
            heading = candidate
            break
        if heading is None:
            raise last_error

        def tool_at(theta: float) -> tuple[np.ndarray, np.ndarray]:
            return self.tool_for_object_pose(vessel, *vessel_pose(theta, heading))

        p0, R0 = tool_at(0.0)
        ctl.transit(p0 + np.array([0.0, 0.0, 0.05]), R0, cfg.transport_s, f"carry {vessel} to {container}")
        ctl.move_to(p0, R0, cfg.descend_s, f"spout over {container}")
        ctl.hesitate()
        ctl.follow(lambda s: tool_at(s * tilt), 1.5, f"tilt {vessel}")
        max_tilt = float(np.arccos(np.clip(ctl.body_pose(vessel)[1][2, 2], -1.0, 1.0)))
        ctl.wait(cfg.pour_hold_s)
        ctl.follow(lambda s: tool_at((1.0 - s) * tilt), 1.2, f"straighten {vessel}")
        self.place(vessel, home_xy, R_final=R_home, label="put back")
        return max_tilt

    # ------------------------------------------------------------------------------------------- giving
    def give(self, name: str, offset: np.ndarray = np.array([-0.05, 0.0, 0.03])) -> None:
        """Bring the held object to the person's hand (the hand-over site plus `offset`), let them take it, back off."""
        ctl, cfg = self.ctl, self.config
        spot = ctl.site_position("handover") + offset
        R = top_down(natural_closing_axis(spot)) if ctl.scene.grasp(name).approach == "top" else horizontal(spot)
        ctl.solve(spot, R, f"hand over {name}")
        ctl.transit(spot, R, cfg.transport_s, f"hand over {name}")
        ctl.hesitate()
        ctl.wait(0.3)
        ctl.hand_over()
        ctl.move_to(spot - 0.12 * R[:, 2], R, cfg.descend_s, f"let go of {name}")
