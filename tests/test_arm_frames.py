"""The arm's keyframes a run records (``arm_frames.npz``) and Fig. 5 drawn from them: a real MuJoCo run records the
states the simulation went through, they are the sim's own states, and rendering them gives images that change
along the action; a run without frames fails naming the file."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from test_experiments import fake_run

from robochar.actions.motion import MotionParams
from robochar.experiments.results import fig_actions as FA
from robochar.experiments.running.run import arm_summary
from robochar.experiments.running.runfolder import load_run, scenario_file_of
from robochar.sim.frames import FRAMES_FILE, KEYFRAMES, FrameRecorder, check_scene, keyframe_indices, load_frames


@pytest.fixture(scope="module")
def arm_run(tmp_path_factory):
    """One real run with the arm (scripted LLM, scenario III: the tea is brewed), loaded."""
    return load_run(fake_run(tmp_path_factory.mktemp("runs"), scenarios=["III"], arm=True))


def test_keyframes_are_evenly_spaced_with_first_and_last():
    assert keyframe_indices(2063).tolist() == [0, 295, 589, 884, 1178, 1473, 1767, 2062]
    assert keyframe_indices(1).tolist() == [0] and keyframe_indices(3).tolist() == [0, 1, 2]
    assert keyframe_indices(0).size == 0


def test_the_run_records_the_states_the_sim_went_through(arm_run):
    row = arm_run["trace"][0]
    assert row["arm"]["frames"] == {"file": FRAMES_FILE, "key": "turn_00"}
    path = arm_run["dir"] / FRAMES_FILE
    assert path.stat().st_size < 100_000 / 12  # a run of 12 turns stays under 100 kB
    frames = load_frames(path)
    turn = frames.turn(0)
    assert turn.action == "brew_drink" and turn.qpos.dtype == np.float32 and turn.qpos.shape[0] == KEYFRAMES
    # the same action again in a fresh kitchen of the run: the file holds exactly what the sim reports
    arm = scenario_file_of(arm_run).make_arm(seed=arm_run["config"]["seed"])
    check_scene(frames, arm.model)
    arm.reset()
    result = arm.execute(row["step"]["action"]["name"], row["step"]["action"]["args"],
                         MotionParams(**row["step"]["motion"]))
    assert {k: v for k, v in row["arm"].items() if k != "frames"} == arm_summary(result)
    assert turn.index[-1] == len(result.times) - 1
    np.testing.assert_array_equal(turn.qpos, result.qpos[turn.index].astype(np.float32))
    np.testing.assert_allclose(turn.qpos[-1], arm.data.qpos, atol=1e-6)  # the state execute ended in
    np.testing.assert_allclose(turn.times, result.times[turn.index], atol=1e-5)
    assert np.abs(turn.qpos[len(turn.qpos) // 2] - turn.qpos[0]).max() > 0.1  # the arm moved


def test_the_file_has_the_same_bytes_for_the_same_run(arm_run, tmp_path):
    arm = scenario_file_of(arm_run).make_arm(seed=0)
    arm.reset()
    result = arm.execute("wave", {}, MotionParams(speed=2.0))
    written = []
    for name in ("a.npz", "b.npz"):
        rec = FrameRecorder(tmp_path / name, arm.model)
        assert rec.add(3, result) == {"file": name, "key": "turn_03"}
        written.append((tmp_path / name).read_bytes())
    assert written[0] == written[1]


def test_a_recorded_frame_renders_and_changes_along_the_action(arm_run):
    images = FA.render_recorded(arm_run, 0, view="tea", width=160, height=120)
    assert len(images) == KEYFRAMES and images[0].shape == (120, 160, 3) and images[0].dtype == np.uint8
    assert all(im.std() > 20 for im in images)  # a scene, not a blank image
    changes = [np.abs(images[k].astype(int) - images[0].astype(int)).mean() for k in range(1, KEYFRAMES - 1)]
    assert max(changes) > 3.0, changes  # the pour is visible between keyframes


def test_frames_are_drawn_only_in_the_runs_own_kitchen(arm_run):
    frames = load_frames(arm_run["dir"] / FRAMES_FILE)
    other = scenario_file_of(arm_run).make_arm(seed=1)  # another seed: the objects sit elsewhere
    with pytest.raises(ValueError, match="from the run's"):
        check_scene(frames, other.model)


def test_runs_without_frames_fail_naming_the_missing_file(arm_run, tmp_path):
    copy = tmp_path / arm_run["dir"].name
    shutil.copytree(arm_run["dir"], copy)
    (copy / FRAMES_FILE).unlink()
    run = load_run(copy)
    with pytest.raises(FileNotFoundError, match=f"no arm frames file .*{FRAMES_FILE}"):
        FA.check_frames([run])
    with pytest.raises(FileNotFoundError, match=FRAMES_FILE):
        FA.recorded_frames(run, 0)
    no_arm = load_run(fake_run(tmp_path / "noarm", scenarios=["III"], arm=False))
    assert FA.check_frames([no_arm]) == []  # nothing executed on the arm: nothing to draw, nothing missing


def test_most_chosen_actions_are_counted_over_every_run(arm_run):
    def run(robot, actions, seed=0):
        cfg = {**arm_run["config"], "robot": robot, "seed": seed, "ablations": [], "run_id": f"{robot}-s{seed}",
               "profile": {"name": robot.capitalize()}}
        trace = [{"step": {"action": {"name": n, "args": a}}, "arm": {"success": ok}} for n, a, ok in actions]
        return {"config": cfg, "trace": trace, "dir": arm_run["dir"]}

    plate = ("slide_plate", {"object": "plate"})
    runs = [run("adam", [(*plate, True), ("speak_only", {}, True), ("dance", {"style": "happy_wiggle"}, True)]),
            run("bella", [(*plate, False), (*plate, True), ("speak_only", {}, True)]),
            run("bella", [("dance", {"style": "happy_wiggle"}, True)], seed=1)]
    chosen = FA.chosen_actions(runs, top=3)
    assert [(c["label"], c["count"]) for c in chosen] == [("slide_plate(object=plate)", 3),
                                                          ("dance(style=happy_wiggle)", 2)]  # speech only: not drawn
    assert dict(chosen[0]["robots"]) == {"Adam": 1, "Bella": 2}
    assert (chosen[0]["run"]["config"]["run_id"], chosen[0]["turn"]) == ("adam-s0", 0)
    bella_first = FA.chosen_actions(runs[1:2])[0]
    assert bella_first["turn"] == 1  # the first turn whose arm execution succeeded is drawn
    caption = FA.captions(runs)["fig5_robot_actions"]
    assert "slide_plate(object=plate) x3 (Adam 1, Bella 2)" in caption
    assert "not from a run" in FA.captions(runs)["fig5_paper_actions"]
    assert json.loads(FA.summary(runs).splitlines()[0])["count"] == 3
