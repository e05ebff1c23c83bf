"""Every skill of the arm, run in MuJoCo: targets reached, objects where they should end, no NaNs, within limits."""

from __future__ import annotations

import inspect

import mujoco
import numpy as np
import pytest

from robochar.actions.motion import MotionParams
from robochar.sim import SKILLS, KitchenArm
from robochar.sim.action_space import load_arm_action_space
from robochar.sim.scene import GRASPS, JOINTS, PLACES

#: One run of every action (with non-default arguments where they matter).
CASES = {
    "speak_only": {},
    "brew_drink": {"drink": "jasmine_tea"},
    "pour": {"drink": "sparkling_juice", "container": "glass"},
    "fetch": {"object": "snack_box"},
    "pick_and_place": {"object": "cup", "target": "plate"},
    "hand_over": {"object": "student_id"},
    "serve_dish": {"object": "plate"},
    "slide_plate": {"object": "ice_cream_bowl"},
    "offer_flower": {},
    "hold_up": {"object": "steak"},
    "open_cabinet": {},
    "stir_pot": {},
    "raise_spatula": {},
    "tap_counter": {"times": 3},
    "block_door": {},
    "wave": {},
    "dance": {"style": "sway_and_twirl"},
}
TOOL_TOL = 0.015  # m


@pytest.fixture(scope="module")
def arm() -> KitchenArm:
    return KitchenArm(seed=0)


@pytest.fixture(scope="module")
def results(arm):
    out = {}
    for action, args in CASES.items():
        arm.reset()
        out[action] = arm.execute(action, args, MotionParams(speed=1.5))
    return out


def replay(arm: KitchenArm, qpos: np.ndarray):
    """Yield MjData posed at each recorded qpos (kinematics only)."""
    d = mujoco.MjData(arm.model)
    for q in qpos:
        d.qpos[:] = q
        mujoco.mj_kinematics(arm.model, d)
        yield d


def test_every_action_has_a_skill_and_vice_versa():
    space = load_arm_action_space()
    assert set(space.actions) == set(SKILLS)
    assert set(CASES) == set(SKILLS)
    for action, skill in SKILLS.items():
        params = inspect.signature(skill).parameters
        required = [n for n, p in list(params.items())[1:] if p.default is inspect.Parameter.empty]
        assert set(required) == set(space.arguments[action]), action


@pytest.mark.parametrize("action", sorted(CASES))
def test_skill_succeeds_within_limits_and_reaches_targets(arm, results, action):
    res = results[action]
    assert res.success, res.reason
    assert res.joint_names == JOINTS
    assert res.joint_trajectory.shape == (len(res.times), len(JOINTS))
    assert res.qpos.shape == (len(res.times), arm.model.nq)
    assert np.all(np.isfinite(res.qpos)) and np.all(np.isfinite(res.joint_trajectory))
    lo, hi = arm.scene.joint_range[:, 0], arm.scene.joint_range[:, 1]
    assert np.all(res.joint_trajectory >= lo - 1e-3) and np.all(res.joint_trajectory <= hi + 1e-3)
    assert np.all(np.diff(res.times) > 0)
    if action == "speak_only":
        assert len(res.times) == 1 and not res.waypoints
        return
    assert res.waypoints, "a moving skill records its tool targets"
    errors = [w.error for w in res.waypoints]
    assert max(errors) < TOOL_TOL, [(w.label, round(w.error, 4)) for w in res.waypoints]
    # the measured trajectory really passes through each waypoint
    for w in res.waypoints:
        assert np.min(np.linalg.norm(res.ee_positions - w.target, axis=1)) < TOOL_TOL, w.label


def uprightness(pose: np.ndarray) -> float:
    """z component of the object's z axis from its pose (pos, quat w x y z): 1 when standing upright."""
    _, x, y, _ = pose[3:7]
    return 1.0 - 2.0 * (x * x + y * y)


def test_cup_placed_on_the_plate_is_on_the_plate(results):
    res = results["pick_and_place"]
    cup, plate = res.object_poses["cup"], res.object_poses["plate"]
    assert np.linalg.norm(cup[:2] - plate[:2]) < 0.072 - 0.035  # cup footprint inside the plate
    assert abs(cup[2] - (plate[2] + 0.018)) < 0.006  # resting on the plate's top
    assert uprightness(cup) > 0.99


@pytest.mark.parametrize("action,name", [("fetch", "snack_box"), ("serve_dish", "plate"),
                                         ("slide_plate", "ice_cream_bowl"), ("brew_drink", "cup"),
                                         ("pour", "glass")])
def test_object_ends_on_the_counter_in_front_of_ella(results, action, name):
    pose = results[action].object_poses[name]
    assert np.linalg.norm(pose[:2] - np.array(PLACES["counter_front"])) < 0.02
    assert abs(pose[2] - 0.9) < 0.006


def test_poured_teapot_tilts_past_threshold_with_spout_over_the_cup(arm, results):
    res = results["brew_drink"]
    m = arm.model
    teapot, spout = m.body("teapot").id, m.site("teapot_spout").id
    cup = m.body("cup").id
    poured = []
    for d in replay(arm, res.qpos):
        tilt = np.degrees(np.arccos(np.clip(d.xmat[teapot].reshape(3, 3)[2, 2], -1, 1)))
        over = np.linalg.norm(d.site_xpos[spout][:2] - d.xpos[cup][:2]) < GRASPS["cup"].half_width
        above = d.site_xpos[spout][2] > d.xpos[cup][2] + 0.075
        poured.append(tilt > 45.0 and over and above)
    assert sum(poured) * 0.01 > 0.5  # more than half a second poured (samples every 10 ms)
    assert np.degrees(res.metrics["max_tilt_rad"]) > 45.0
    # the teapot is put back upright
    assert uprightness(res.object_poses["teapot"]) > 0.99


def test_bottle_pours_into_glass_then_glass_is_slid(results):
    res = results["pour"]
    assert np.degrees(res.metrics["max_tilt_rad"]) > 60.0
    assert uprightness(res.object_poses["sparkling_juice"]) > 0.99


def test_hand_over_ends_in_ellas_hand(arm, results):
    hand = arm.data.site_xpos[arm.model.site("handover").id]
    for action, name in (("hand_over", "student_id"), ("offer_flower", "flower")):
        pos = results[action].object_poses[name][:3]
        assert np.linalg.norm(pos[:2] - hand[:2]) < 0.12, (action, pos)
    flower = results["offer_flower"].object_poses["flower"]
    vase = results["offer_flower"].object_poses["vase"]
    assert np.linalg.norm(flower[:2] - vase[:2]) > 0.2 and uprightness(flower) > 0.95  # out of the vase, upright


def test_hold_up_and_raise_spatula_lift_high(results):
    assert results["hold_up"].metrics["shown_height_m"] > 1.35
    assert results["raise_spatula"].metrics["raised_height_m"] > 1.3
    for action, name in (("hold_up", "steak"), ("raise_spatula", "spatula")):
        assert results[action].object_poses[name][2] < 0.95  # put back down


def test_cabinet_door_opens(results):
    assert results["open_cabinet"].metrics["door_angle_rad"] > 0.6


def test_stir_stays_inside_the_pot(arm, results):
    res = results["stir_pot"]
    pot = arm.data.xpos[arm.model.body("pot").id]
    near_axis = np.linalg.norm(res.ee_positions[:, :2] - pot[:2], axis=1) < 0.06
    inside = near_axis & (res.ee_positions[:, 2] < pot[2] + 0.1)
    assert inside.sum() * 0.01 > 2.0  # seconds of stirring


def test_tap_counter_taps_the_requested_number_of_times(results):
    assert results["tap_counter"].metrics["taps"] == 3


def test_block_door_reaches_into_the_doorway(arm, results):
    m = arm.model
    g = m.geom("door_region").id
    centre, half = arm.data.geom_xpos[g], m.geom_size[g]
    inside = np.all(np.abs(results["block_door"].ee_positions - centre) < half, axis=1)
    assert inside.sum() * 0.01 > 1.0


def test_amplitude_and_speed_shape_the_gesture():
    arm = KitchenArm(seed=0)
    small = arm.execute("wave", {}, MotionParams(amplitude=0.5))
    arm.reset()
    big = arm.execute("wave", {}, MotionParams(amplitude=1.5))
    arm.reset()
    fast = arm.execute("wave", {}, MotionParams(speed=2.0, hesitation=0.0))
    arm.reset()
    hesitant = arm.execute("wave", {}, MotionParams(speed=2.0, hesitation=1.0))
    spread = lambda r: np.ptp(r.ee_positions[:, 1])  # noqa: E731 - side-to-side extent (m)
    assert spread(big) > 2 * spread(small)
    assert fast.times[-1] < 0.6 * big.times[-1]
    assert hesitant.times[-1] == pytest.approx(fast.times[-1] + 1.0, abs=0.05)


@pytest.mark.parametrize("action,args,name,goal", [
    ("dance", {"style": "victory_twirl"}, None, None),
    ("dance", {"style": "happy_wiggle"}, None, None),
    ("brew_drink", {"drink": "sparkling_juice"}, "cup", "counter_front"),
    ("pick_and_place", {"object": "glass", "target": "counter_side"}, "glass", "counter_side"),
    ("hand_over", {"object": "energy_bar"}, None, None),
])
def test_other_argument_values(arm, action, args, name, goal):
    arm.reset()
    res = arm.execute(action, args, MotionParams(speed=2.0))
    assert res.success, res.reason
    assert max(w.error for w in res.waypoints) < TOOL_TOL
    if name is not None:
        pose = res.object_poses[name]
        assert np.linalg.norm(pose[:2] - np.array(PLACES[goal])) < 0.02 and uprightness(pose) > 0.99
