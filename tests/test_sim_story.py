"""A story's own objects in MuJoCo (data/scenarios/birthday.yaml): built with MjSpec at free, reachable, seeded places
without contact, saved as MJCF, grasped and handed over by every object skill, seen in a rendered frame, and refused
by validation when too big for the gripper; the story also runs end to end with the arm on."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from robochar import DATA_DIR
from robochar.experiments.world.scenarios import load_scenario_file
from robochar.actions.motion import MotionParams
from robochar.actions.objects import StoryObject
from robochar.sim import KitchenArm
from robochar.sim.render import CameraView, FrameRenderer
from robochar.sim.scene import PLACES

STORY = load_scenario_file(DATA_DIR / "scenarios" / "birthday.yaml")
NEW = {n: o for n, o in STORY.objects.items() if isinstance(o, StoryObject)}
GRASPABLE = sorted(n for n, o in NEW.items() if o.graspable)
TOOL_TOL = 0.015  # m
FAST = MotionParams(speed=1.5)


@pytest.fixture(scope="module")
def arm() -> KitchenArm:
    return STORY.make_arm(seed=0)


def uprightness(pose: np.ndarray) -> float:
    _, x, y, _ = pose[3:7]
    return 1.0 - 2.0 * (x * x + y * y)


def test_story_objects_are_placed_free_reachable_and_from_the_seed(arm):
    scene = arm.scene
    assert set(scene.story_objects) == set(NEW) and set(GRASPABLE) <= set(scene.grasps)
    assert "hamper" not in scene.grasps and "hamper" in scene.objects
    for name in NEW:
        r = float(np.hypot(*scene.placements[name]))
        low_or_held = NEW[name].graspable or scene.tops[name] <= 0.05
        assert (0.3 <= r <= 0.6) if low_or_held else (0.62 <= r <= 0.9), (name, scene.placements[name])
    x, y = scene.placements["hamper"]  # the big one stands out of the way of the arm's work in front of it
    assert x < 0.2 or abs(y) > 0.5
    again, other = STORY.make_arm(seed=0), STORY.make_arm(seed=1)
    assert again.scene.placements == scene.placements
    assert any(other.scene.placements[n] != scene.placements[n] for n in NEW)
    # the built-in objects keep the places (and jitter) they have without the story's objects
    plain = KitchenArm(seed=0, objects=[n for n in STORY.all_scene_objects() if n not in NEW])
    assert all(plain.scene.placements[n] == scene.placements[n] for n in plain.scene.placements)
    for a in (arm, other):
        d = mujoco.MjData(a.model)
        mujoco.mj_forward(a.model, d)
        assert a.scene.object_contacts(d) == []  # nothing touches at the start
        a.reset()  # settled: nothing fell over or was pushed
        for name in NEW:
            pose = a.object_poses()[name]
            assert np.linalg.norm(pose[:2] - np.array(a.scene.placements[name])) < 0.005, name
            assert uprightness(pose) > 0.999, name


def test_geometry_gives_the_grasp(arm):
    g = arm.scene.grasps
    assert g["gift_box"].half_width == pytest.approx(0.035) and g["gift_box"].oriented  # the narrow side
    assert g["birthday_cake"].half_width == pytest.approx(0.045) and not g["birthday_cake"].oriented
    assert g["orange"].half_width == pytest.approx(0.035)
    assert g["lemonade"].spout == "lemonade_spout" and arm.scene.tops["lemonade"] == pytest.approx(0.19)
    assert g["mug"].spout is None and arm.scene.tops["mug"] == pytest.approx(0.075)  # a copy of the cup
    assert arm.scene.vessels["cocoa"] == "kettle" and arm.scene.vessels["lemonade"] == "lemonade"
    m = arm.model
    assert m.body_mass[m.body("gift_box").id] == pytest.approx(0.25)
    for name in GRASPABLE:
        assert m.equality(f"grasp_{name}").id >= 0 and m.equality(f"handoff_{name}").id >= 0


def test_built_scene_saves_as_mjcf_that_loads(arm, tmp_path):
    path = arm.scene.save_xml(tmp_path / "birthday_kitchen.xml")
    model = mujoco.MjModel.from_xml_path(str(path))  # what `python -m mujoco.viewer --mjcf=...` loads
    assert (model.nbody, model.ngeom, model.neq) == (arm.model.nbody, arm.model.ngeom, arm.model.neq)
    for name in NEW:
        assert np.allclose(model.body_pos[model.body(name).id], arm.model.body_pos[arm.model.body(name).id])


def _object_pixels(arm: KitchenArm, qpos: np.ndarray, name: str, view: CameraView) -> tuple[int, np.ndarray]:
    """(number of pixels showing `name`'s geoms, their mean RGB) in a 320x240 offscreen render."""
    body = arm.model.body(name).id
    geoms = [g for g in range(arm.model.ngeom) if arm.model.geom_bodyid[g] == body]
    with FrameRenderer(arm, 320, 240) as r:
        rgb = r.frame(qpos, view)
        r.renderer.enable_segmentation_rendering()
        try:
            r.renderer.update_scene(r.data, view.to_mjv(), r._opt)
            seg = r.renderer.render()
        finally:
            r.renderer.disable_segmentation_rendering()
    mask = np.isin(seg[..., 0], geoms) & (seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM))
    return int(mask.sum()), rgb[mask].mean(axis=0) if mask.any() else np.zeros(3)


@pytest.mark.parametrize("name", GRASPABLE)
def test_each_story_object_is_grasped_handed_over_and_seen(arm, name):
    arm.reset()
    res = arm.execute("hand_over", {"object": name}, FAST)
    assert res.success, res.reason
    assert max(w.error for w in res.waypoints) < TOOL_TOL
    labels = [w.label for w in res.waypoints]
    assert f"grasp {name}" in labels and f"hand over {name}" in labels
    hand = arm.data.site_xpos[arm.model.site("handover").id]
    assert np.linalg.norm(res.object_poses[name][:3] - hand) < 0.12  # the person's hand holds it
    at = next(w.index for w in res.waypoints if w.label == f"hand over {name}")
    view = CameraView(lookat=tuple(res.ee_positions[at]), distance=0.8, azimuth=90.0, elevation=-15.0)
    n, mean = _object_pixels(arm, res.qpos[at], name, view)
    assert n > 150, f"{name} covers only {n} pixels"
    colour = np.array(NEW[name].colour[:3]) if NEW[name].colour else None
    if colour is not None:  # shaded, but the object's own colour: same brightest channel, close in direction
        cos = float(mean @ colour / (np.linalg.norm(mean) * np.linalg.norm(colour)))
        assert cos > 0.97 and np.argmax(mean) == np.argmax(colour), (name, mean, colour)  # grey scores < 0.95 here


PLACE_CASES = [
    ("fetch", {"object": "gift_box"}, "gift_box", "counter_front"),
    ("serve_dish", {"object": "birthday_cake"}, "birthday_cake", "counter_front"),
    ("slide_plate", {"object": "birthday_cake"}, "birthday_cake", "counter_front"),
    ("pick_and_place", {"object": "orange", "target": "counter_side"}, "orange", "counter_side"),
    ("brew_drink", {"drink": "cocoa"}, "cup", "counter_front"),
    ("brew_drink", {"drink": "lemonade"}, "cup", "counter_front"),
    ("pour", {"drink": "lemonade", "container": "mug"}, "mug", "counter_front"),
    ("pour", {"drink": "cocoa", "container": "glass"}, "glass", "counter_front"),
]


@pytest.mark.parametrize("action,args,name,goal", PLACE_CASES, ids=[f"{a}-{'-'.join(map(str, v.values()))}"
                                                                     for a, v, *_ in PLACE_CASES])
def test_object_skills_work_with_story_objects(arm, action, args, name, goal):
    arm.reset()
    res = arm.execute(action, args, FAST)
    assert res.success, res.reason
    assert max(w.error for w in res.waypoints) < TOOL_TOL
    pose = res.object_poses[name]
    assert np.linalg.norm(pose[:2] - np.array(PLACES[goal])) < 0.02
    if action != "slide_plate":  # known limit (docs/arm.md): a slid dish may drag another object along and lean on it
        assert uprightness(pose) > 0.98
    if action in ("brew_drink", "pour"):
        assert np.degrees(res.metrics["max_tilt_rad"]) > 45.0
        vessel = arm.scene.vessels[args["drink"]]
        assert uprightness(res.object_poses[vessel]) > 0.98  # put back upright


def test_hold_up_and_placing_on_a_story_tray(arm):
    arm.reset()
    res = arm.execute("hold_up", {"object": "birthday_cake"}, FAST)
    assert res.success, res.reason
    assert res.metrics["shown_height_m"] > 1.35
    assert res.object_poses["birthday_cake"][2] < 0.95
    arm.reset()
    res = arm.execute("pick_and_place", {"object": "gift_box", "target": "party_tray"}, FAST)
    assert res.success, res.reason
    box, tray = res.object_poses["gift_box"], res.object_poses["party_tray"]
    assert np.linalg.norm(box[:2] - tray[:2]) < 0.03 and abs(box[2] - (tray[2] + 0.02)) < 0.006


def test_too_big_object_is_refused_by_validation_before_anything_moves(arm):
    arm.reset()
    qpos = arm.data.qpos.copy()
    with pytest.raises(ValueError, match=r"'hamper' cannot be grasped \(0.180 m wide .* wider than"):
        arm.execute("fetch", {"object": "hamper"})
    assert np.array_equal(arm.data.qpos, qpos)
    space = STORY.action_space()
    assert "hamper" not in space.allowed_values("graspable", STORY.all_scene_objects())


def test_the_story_runs_end_to_end_with_the_arm(tmp_path):
    from test_experiments import SchemaChatModel

    from robochar.experiments import RunConfig, load_run, run_experiment

    class StoryChat(SchemaChatModel):
        """The schema fake, but choosing an object skill with one of the story's own objects."""

        def example(self, node, root, name=""):
            for key in ("anyOf", "oneOf"):
                for preferred in ("hand_over", "serve_dish", "fetch", "pour", "brew_drink"):
                    for option in node.get(key, []):
                        target = root["$defs"][option["$ref"].split("/")[-1]] if "$ref" in option else option
                        if target.get("properties", {}).get("name", {}).get("const") == preferred:
                            return super().example(target, root, name)
            if "enum" in node:
                mine = [v for v in node["enum"] if v in NEW]
                if mine:
                    return mine[0]
            return super().example(node, root, name)

    cfg = RunConfig(robot="adam", scenario_file=str(STORY.path), scenarios=[], arm=True, backend="scripted",
                    runs_dir=str(tmp_path), judge_embeddings=False)
    run = load_run(run_experiment(cfg, chat=StoryChat()))
    assert [t["scenario_id"] for t in run["trace"]] == ["morning", "party"]
    for t in run["trace"]:
        assert "birthday_cake" in t["percept"]["scene_objects"]
        args = t["step"]["action"]["args"]
        assert set(args.values()) & set(NEW), t["step"]["action"]
        assert t["arm"]["success"], t["arm"]
