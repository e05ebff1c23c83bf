"""KitchenArm's contract: bad input is a ValueError before anything moves, failures carry a reason, runs replay."""

from __future__ import annotations

import numpy as np
import pytest

from robochar.actions.motion import MotionParams
from robochar.sim import FAILURE_CODES, KitchenArm
from robochar.sim.ik import DiffIK


@pytest.fixture(scope="module")
def arm() -> KitchenArm:
    return KitchenArm(seed=0)


@pytest.mark.parametrize("action,args,needle", [
    ("juggle", {}, "allowed actions"),
    ("fetch", {"object": "unicorn"}, "allowed values"),
    ("fetch", {"thing": "cup"}, "allowed arguments"),
    ("fetch", {}, "needs argument 'object'"),
    ("dance", {"style": "tango"}, "sway_and_twirl"),
    ("tap_counter", {"times": 7}, "allowed values"),
])
def test_bad_input_is_a_value_error_before_anything_moves(arm, action, args, needle):
    arm.reset()
    qpos, t = arm.data.qpos.copy(), arm.data.time
    with pytest.raises(ValueError, match=needle):
        arm.execute(action, args)
    assert arm.data.time == t and np.array_equal(arm.data.qpos, qpos)


def test_unknown_scene_object_is_a_value_error_listing_the_allowed():
    with pytest.raises(ValueError, match="allowed objects"):
        KitchenArm(objects=["cup", "toaster"])
    with pytest.raises(ValueError, match="needs 'vase'"):
        KitchenArm(objects=["flower"])


def test_object_not_in_the_scene_is_a_failure_not_an_error():
    small = KitchenArm(seed=0, objects=["plate", "cup"])
    res = small.execute("fetch", {"object": "snack_box"})
    assert not res.success and res.failure == "object_not_found" and "snack_box" in res.reason
    res = small.execute("brew_drink", {"drink": "jasmine_tea"})
    assert res.failure == "object_not_found" and "teapot" in res.reason
    res = small.execute("pick_and_place", {"object": "cup", "target": "plate"})
    assert res.success, res.reason


def test_unreachable_object_is_a_failure_with_reason():
    far = KitchenArm(seed=0, objects={"cup": (0.74, 0.92)})
    res = far.execute("fetch", {"object": "cup"})
    assert not res.success and res.failure == "unreachable" and "cup" in res.reason
    assert res.failure in FAILURE_CODES


def test_grasp_lost_when_the_object_is_taken_away(monkeypatch):
    from robochar.sim import controller

    lost = KitchenArm(seed=0, objects=["cup"])
    original = controller.ArmController.grasp

    def grasp_after_theft(self, name, body=None, half_width=None):
        """The cup vanishes from between the open fingers right before they close."""
        adr = self.model.jnt_qposadr[self.model.joint(name).id]
        self.data.qpos[adr:adr + 2] += 0.3
        return original(self, name, body, half_width)

    monkeypatch.setattr(controller.ArmController, "grasp", grasp_after_theft)
    res = lost.execute("fetch", {"object": "cup"})
    assert not res.success and res.failure == "grasp_lost" and "cup" in res.reason


def test_same_seed_same_trajectory_and_seed_changes_the_scene():
    a, b, c = KitchenArm(seed=3), KitchenArm(seed=3), KitchenArm(seed=4)
    ra = a.execute("fetch", {"object": "cup"}, MotionParams(speed=2.0))
    rb = b.execute("fetch", {"object": "cup"}, MotionParams(speed=2.0))
    rc = c.execute("fetch", {"object": "cup"}, MotionParams(speed=2.0))
    assert np.array_equal(ra.joint_trajectory, rb.joint_trajectory)
    assert np.array_equal(ra.qpos, rb.qpos)
    assert not np.array_equal(ra.joint_trajectory[-200:-100], rc.joint_trajectory[-200:-100])
    a.reset()
    ra2 = a.execute("fetch", {"object": "cup"}, MotionParams(speed=2.0))
    assert np.array_equal(ra.joint_trajectory, ra2.joint_trajectory)  # reset() restores the same start


def test_ik_reaches_poses_of_random_reachable_joints(arm):
    """Reference check: DLS recovers the pose of forward kinematics (MuJoCo's) from a nearby start."""
    s = arm.scene
    ik = DiffIK(arm.model, s.ee_site, s.joint_qpos[:6], s.joint_dof[:6], s.joint_range[:6])
    rng = np.random.default_rng(0)
    for _ in range(10):
        q_true = arm.home_q + rng.uniform(-0.5, 0.5, 6)
        pos, R = ik.fk(q_true)
        sol = ik.solve(arm.home_q, pos, R)
        assert sol.converged, (sol.pos_error, sol.rot_error)
        p2, R2 = ik.fk(sol.q)
        assert np.linalg.norm(p2 - pos) < 1e-3 and np.linalg.norm(R2 - R) < 2e-2


def test_summary_is_json_friendly(arm):
    import json

    arm.reset()
    res = arm.execute("tap_counter", {"times": 1})
    summary = res.summary()
    json.dumps(summary)
    assert summary["success"] and summary["metrics"]["taps"] == 1


def test_result_round_trips_through_a_file(arm, tmp_path):
    from robochar.sim import SkillResult

    arm.reset()
    res = arm.execute("tap_counter", {"times": 2})
    back = SkillResult.load(res.save(tmp_path / "r.npz"))
    assert np.array_equal(back.qpos, res.qpos) and back.metrics == res.metrics
    assert [w.label for w in back.waypoints] == [w.label for w in res.waypoints]
    assert back.waypoints[-1].index == res.waypoints[-1].index


def test_actions_chain_and_placements_avoid_occupied_spots():
    arm = KitchenArm(seed=0)
    first = arm.execute("fetch", {"object": "cup"}, MotionParams(speed=2.0))
    second = arm.execute("fetch", {"object": "snack_box"}, MotionParams(speed=2.0))
    assert first.success and second.success, (first.reason, second.reason)
    cup, box = second.object_poses["cup"], second.object_poses["snack_box"]
    assert np.linalg.norm(cup[:2] - first.object_poses["cup"][:2]) < 0.005  # the cup was not disturbed
    assert np.linalg.norm(box[:2] - cup[:2]) > 0.035 + 0.025 + 0.02  # the box went next to it, not onto it
    assert abs(box[2] - 0.9) < 0.006
