"""One skill per action of ``data/action_space.yaml``, each taking that action's argument names.

A skill is ``skill(ctl, **arguments) -> dict`` of metrics: it drives the ArmController (physics runs inside), raises
SkillFailure when it cannot finish, and returns numbers the tests and notebooks check (tilts, tap counts, ...).
Expressive sizes scale with ``ctl.motion.amplitude``; durations with ``ctl.motion.speed``; pauses with hesitation.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from robochar.sim.controller import ArmController, SkillFailure
from robochar.sim.manipulation import Manipulator, horizontal, natural_closing_axis, top_down
from robochar.sim.scene import COUNTER_Z, PLACES
from robochar.sim.trajectory import line_path, min_jerk, rotate_about_axis

#: Joints (rad) of the resting pose: tool 0.35 m in front of the base, pointing down, ~0.4 m above the counter.
HOME_TOOL = (np.array([0.35, 0.0, 1.3]), top_down(np.array([0.0, 1.0, 0.0])))
#: Tool positions (m) of the gestures.
TAP_SPOT = np.array([0.5, 0.04])
SHOW_SPOT = np.array([0.45, 0.0, 1.45])
GATE_SPOT = np.array([0.35, -0.74, 1.22])
PLATING_SPOT = np.array([0.5, 0.0, 1.2])

Skill = Callable[..., dict]


def go_home(ctl: ArmController, nominal_s: float = 1.5) -> None:
    """Joint-space move back to the resting pose."""
    ctl.move_joints(ctl.home_q, nominal_s)
    ctl.check_waypoint("home", ctl.ik.fk(ctl.home_q)[0])


def _envelope(s: float) -> float:
    """Smooth 0 -> 1 -> 0 window for oscillations that start and end at rest."""
    return float(np.sin(np.pi * s) ** 2)


# ------------------------------------------------------------------------------------------- manipulation skills
def speak_only(ctl: ArmController) -> dict:
    """No motion at all: the answer is speech only."""
    return {}


def brew_drink(ctl: ArmController, drink: str) -> dict:
    """Pour the drink's vessel into the cup, then put the cup on the counter in front of the person."""
    vessel = ctl.scene.vessels.get(drink, drink)
    man = Manipulator(ctl)
    man.require(vessel, "cup")
    tilt = man.pour(vessel, "cup")
    ctl.hesitate()
    man.pick("cup")
    man.place("cup", man.free_spot("cup", np.array(PLACES["counter_front"])))
    go_home(ctl)
    return {"max_tilt_rad": tilt}


def pour(ctl: ArmController, drink: str, container: str) -> dict:
    """Pour the drink into the cup or glass, then slide the container toward the person."""
    vessel = ctl.scene.vessels.get(drink, drink)
    man = Manipulator(ctl)
    man.require(vessel, container)
    tilt = man.pour(vessel, container)
    ctl.hesitate()
    man.slide(container, man.free_spot(container, np.array(PLACES["counter_front"])))
    go_home(ctl)
    return {"max_tilt_rad": tilt}


def fetch(ctl: ArmController, object: str) -> dict:  # noqa: A002 - the action space's argument name
    """Bring an object to the counter in front of the person."""
    man = Manipulator(ctl)
    man.pick(object)
    man.place(object, man.free_spot(object, np.array(PLACES["counter_front"])))
    go_home(ctl)
    return {}


def pick_and_place(ctl: ArmController, object: str, target: str) -> dict:  # noqa: A002
    """Pick an object and put it at a named place or on top of an object (the plate, or a story's tray)."""
    man = Manipulator(ctl)
    man.require(object)
    if target not in PLACES:
        if target == object:
            raise ValueError(f"pick_and_place: target {target!r} cannot be the object itself; "
                             f"allowed targets for it: {sorted(PLACES)}")
        man.require(target)
        p_on, _ = ctl.body_pose(target)
        xy, surface = p_on[:2], p_on[2] + ctl.scene.tops[target]
    else:
        xy, surface = man.free_spot(object, np.array(PLACES[target])), COUNTER_Z
    man.pick(object)
    man.place(object, xy, surface_z=surface)
    go_home(ctl)
    return {}


def hand_over(ctl: ArmController, object: str) -> dict:  # noqa: A002
    """Pick an object and give it to the person's hand."""
    man = Manipulator(ctl)
    man.pick(object)
    man.give(object)
    go_home(ctl)
    return {}


def serve_dish(ctl: ArmController, object: str) -> dict:  # noqa: A002
    """Carry a dish to the counter in front of the person."""
    return fetch(ctl, object)


def slide_plate(ctl: ArmController, object: str) -> dict:  # noqa: A002
    """Slide a dish across the counter to the person, then a small flourish of the wrist."""
    man = Manipulator(ctl)
    man.slide(object, man.free_spot(object, np.array(PLACES["counter_front"])))
    q0 = ctl.q_ref.copy()
    flair = 0.35 * ctl.motion.amplitude
    ctl.joint_path(lambda s: q0 + np.array([0, 0, 0, 0, 0, flair * np.sin(2 * np.pi * s)]) * _envelope(s), 0.8)
    go_home(ctl)
    return {}


def offer_flower(ctl: ArmController) -> dict:
    """Take the flower out of the vase and give it to the person."""
    man = Manipulator(ctl)
    man.require("vase", "flower")
    man.pick("flower", lift=0.45)
    man.give("flower", offset=np.array([-0.06, 0.0, 0.06]))
    go_home(ctl)
    return {}


def hold_up(ctl: ArmController, object: str) -> dict:  # noqa: A002
    """Lift an object high in front of the person, hold it there, put it back."""
    man = Manipulator(ctl)
    man.require(object)
    p_obj, R_obj = ctl.body_pose(object)
    home_xy = p_obj[:2].copy()
    man.pick(object)
    R = top_down(natural_closing_axis(SHOW_SPOT))
    ctl.transit(SHOW_SPOT, R, 1.5, f"hold up {object}")
    ctl.wait(1.0)
    ctl.hesitate()
    shown_z = float(ctl.body_pose(object)[0][2])
    man.place(object, home_xy, R_final=R_obj, label="put back")
    go_home(ctl)
    return {"shown_height_m": shown_z}


def open_cabinet(ctl: ArmController, opening_rad: float = 1.0) -> dict:
    """Pull the cabinet door open by its knob, following the hinge's arc."""
    man = Manipulator(ctl)
    man.require("cabinet")
    knob = ctl.site_position("cabinet_knob")
    p_door, R_door = ctl.body_pose("cabinet_door")
    hinge = p_door.copy()
    closing = R_door[:, 0] if np.dot(R_door[:, 0], natural_closing_axis(knob)) >= 0 else -R_door[:, 0]
    R0 = np.column_stack([np.cross(closing, R_door[:, 1]), closing, R_door[:, 1]])

    def along_arc(alpha: float) -> tuple[np.ndarray, np.ndarray]:
        Rz = rotate_about_axis(np.array([0.0, 0.0, 1.0]), alpha)
        return hinge + Rz @ (knob - hinge), Rz @ R0

    pre = knob - 0.1 * R0[:, 2]
    for alpha in np.linspace(0.0, -opening_rad, 5):
        ctl.solve(*along_arc(alpha), "open the cabinet door")
    ctl.gripper(0.035)
    ctl.transit(pre, R0, 1.3, "before the cabinet knob")
    ctl.hesitate()
    ctl.move_to(knob, R0, 0.8, "cabinet knob")
    ctl.grasp("cabinet", body="cabinet_door", half_width=0.009)
    ctl.follow(lambda s: along_arc(-opening_rad * s), 2.0, "door opened")
    ctl.release(open_to=0.035)
    p_end, R_end = along_arc(-opening_rad)
    back = p_end - 0.12 * R_end[:, 2]
    ctl.move_to(back, R_end, 0.8, "back off the door")
    tucked = ctl.q_ref.copy()
    tucked[1:3] = (-0.3, 2.0)  # fold the arm up at the same pan angle before turning home past the door
    ctl.move_joints(tucked, 1.0)
    go_home(ctl)
    return {"door_angle_rad": float(-ctl.data.qpos[ctl.model.jnt_qposadr[ctl.model.joint("cabinet_hinge").id]])}


def stir_pot(ctl: ArmController, turns: int = 2) -> dict:
    """Dip the closed fingers into the pot, stir in circles, then retract to the plating station."""
    man = Manipulator(ctl)
    man.require("pot")
    p_pot, _ = ctl.body_pose("pot")
    R = top_down(natural_closing_axis(p_pot))
    radius = float(np.clip(0.035 * ctl.motion.amplitude, 0.02, 0.05))
    depth = p_pot + np.array([0.0, 0.0, 0.06])
    start = depth + np.array([radius, 0.0, 0.0])
    ctl.solve(depth + np.array([0.0, 0.0, 0.25]), R, "above the pot")
    ctl.gripper(0.004)
    ctl.transit(depth + np.array([0.0, 0.0, 0.25]), R, 1.3, "above the pot")
    ctl.hesitate()
    ctl.move_to(start, R, 1.0, "into the pot")

    def circle(s: float) -> tuple[np.ndarray, np.ndarray]:
        a = 2 * np.pi * turns * s
        return depth + radius * np.array([np.cos(a), np.sin(a), 0.0]), R

    ctl.follow(circle, 1.6 * turns, "stirred")
    ctl.move_to(start + np.array([0.0, 0.0, 0.25]), R, 0.8, "out of the pot")
    ctl.transit(PLATING_SPOT, top_down(natural_closing_axis(PLATING_SPOT)), 1.5, "plating station")
    return {"stir_radius_m": radius}


def raise_spatula(ctl: ArmController) -> dict:
    """Pick the spatula, raise it with a gentle turn of the wrist, put it back."""
    man = Manipulator(ctl)
    man.require("spatula")
    p_obj, R_obj = ctl.body_pose("spatula")
    man.pick("spatula")
    high = np.array([0.4, -0.25, 1.4])
    ctl.transit(high, top_down(natural_closing_axis(high)), 1.5, "raise the spatula")
    q0 = ctl.q_ref.copy()
    roll = 0.6 * ctl.motion.amplitude
    ctl.joint_path(lambda s: q0 + np.array([0, -0.15, -0.1, 0, 0, roll]) * _envelope(s), 1.6)
    raised = float(ctl.body_pose("spatula")[0][2])
    ctl.hesitate()
    man.place("spatula", p_obj[:2], R_final=R_obj, label="put back")
    go_home(ctl)
    return {"raised_height_m": raised}


def tap_counter(ctl: ArmController, times: int) -> dict:
    """Tilt the tool a little and tap the counter `times` times with the closed fingers."""
    axis = natural_closing_axis(np.r_[TAP_SPOT, 0.0])
    R = rotate_about_axis(axis, 0.3) @ top_down(axis)
    tip = 0.017  # m from the tool site to the fingertips (pads end 0.015 below it, plus a 2 mm press)
    low = np.array([TAP_SPOT[0], TAP_SPOT[1], COUNTER_Z + tip - 0.004])
    high = low + np.array([0.0, 0.0, 0.02 + 0.05 * ctl.motion.amplitude])
    ctl.solve(high, R, "above the counter")
    ctl.gripper(0.004)
    ctl.transit(high, R, 1.4, "above the counter")
    ctl.hesitate()
    counter = ctl.model.geom("counter").id
    taps = {"count": 0, "touching": False}

    def watch() -> None:
        now = ctl.in_contact(counter, ctl.scene.finger_bodies)
        taps["count"] += int(now and not taps["touching"])
        taps["touching"] = now

    for _ in range(times):
        for target in (low, high):
            p0, _ = ctl.tool_pose()
            ctl.follow(line_path(p0, R, target, R), 0.35, on_tick=watch)
    go_home(ctl)
    return {"taps": taps["count"]}


def block_door(ctl: ArmController) -> dict:
    """Stretch the arm across the doorway, hold it like a gate, then come back."""
    man = Manipulator(ctl)
    man.require("door")
    R = horizontal(GATE_SPOT)
    ctl.gripper(0.06)
    ctl.transit(GATE_SPOT, R, 1.6, "across the doorway")
    q0 = ctl.q_ref.copy()
    ctl.joint_path(lambda s: q0 + np.array([0, 0, 0, 0, 0.25 * ctl.motion.amplitude, 0]) * _envelope(s), 1.0)
    ctl.wait(0.8)
    ctl.hesitate()
    go_home(ctl)
    return {}


def wave(ctl: ArmController, cycles: int = 3) -> dict:
    """Raise the hand toward the person and wave it side to side."""
    ctl.move_joints(np.array([0.0, 0.1, 0.5, 0.0, 0.4, 0.0]), 1.3)
    ctl.hesitate()
    q0 = ctl.q_ref.copy()
    a = ctl.motion.amplitude
    sway = np.array([0.12 * a, 0.0, 0.0, 0.5 * a, 0.0, 0.0])
    ctl.joint_path(lambda s: q0 + sway * np.sin(2 * np.pi * cycles * s) * _envelope(s), 0.9 * cycles)
    go_home(ctl)
    return {}


def dance(ctl: ArmController, style: str) -> dict:
    """Sway and twirl, a victory twirl that ends pointing at the person, or a happy wiggle."""
    a = ctl.motion.amplitude
    if style == "sway_and_twirl":
        ctl.move_joints(np.array([0.0, 0.2, 0.7, 0.0, 0.6, 0.0]), 1.2)
        q0 = ctl.q_ref.copy()
        sway = np.array([0.45 * a, 0.12 * a, 0.0, 0.0, 0.25 * a, 0.0])
        ctl.joint_path(lambda s: q0 + sway * np.sin(4 * np.pi * s) * _envelope(s), 3.0)
        twirl = float(np.clip(2.4 * a, 1.0, 2.7))
        ctl.joint_path(lambda s: q0 + np.array([0, 0, 0, twirl, 0, -twirl]) * float(min_jerk(s)), 1.6)
        ctl.move_joints(q0, 1.2)
    elif style == "victory_twirl":
        ctl.move_joints(np.array([0.0, 0.0, 0.35, 0.0, 0.3, 0.0]), 1.2)
        q0 = ctl.q_ref.copy()
        spin = float(np.clip(2.6 * a, 1.0, 2.7))
        ctl.joint_path(lambda s: q0 + np.array([spin, 0, 0, 0, 0, 0]) * np.sin(np.pi * float(min_jerk(s))), 2.2)
        point = np.array([0.55, 0.06, 1.38])
        ctl.transit(point, horizontal(np.array([1.0, 0.0, 0.0])), 1.0, f"point at {ctl.scene.person}")
        ctl.wait(0.6)
    elif style == "happy_wiggle":
        ctl.move_joints(np.array([0.0, 0.25, 0.8, 0.0, 0.5, 0.0]), 1.0)
        q0 = ctl.q_ref.copy()
        wiggle = np.array([0.1, 0.0, 0.12, 0.3, 0.25, 0.4]) * a
        ctl.joint_path(lambda s: q0 + wiggle * np.sin(2 * np.pi * 5 * s) * _envelope(s), 2.0)
    else:
        raise ValueError(f"dance: unknown style {style!r}; allowed: sway_and_twirl, victory_twirl, happy_wiggle")
    ctl.hesitate()
    go_home(ctl)
    return {}


#: action name -> skill; the tests check these keys equal the actions of data/action_space.yaml.
SKILLS: dict[str, Skill] = {f.__name__: f for f in (
    speak_only, brew_drink, pour, fetch, pick_and_place, hand_over, serve_dish, slide_plate, offer_flower, hold_up,
    open_cabinet, stir_pot, raise_spatula, tap_counter, block_door, wave, dance)}

__all__ = ["SKILLS", "SkillFailure", "go_home", "HOME_TOOL"]
