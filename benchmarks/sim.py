"""Arm simulation speed: physics real-time factor while skills run, and offscreen frames per second at 640x480.

Run: ``python benchmarks/sim.py [--skills wave,fetch,...] [--frames 60]``. Prints one line per measurement and a JSON
summary on the last line. Numbers depend on the machine's load; nothing here asserts a speed.
"""

from __future__ import annotations

import argparse
import json
import time

from robochar.actions.motion import MotionParams
from robochar.sim import GL_BACKEND, KitchenArm
from robochar.sim.render import VIEWS, FrameRenderer

DEFAULT_SKILLS = {
    "wave": {},
    "fetch": {"object": "cup"},
    "brew_drink": {"drink": "jasmine_tea"},
    "open_cabinet": {},
    "dance": {"style": "sway_and_twirl"},
}


def real_time_factor(arm: KitchenArm, action: str, args: dict) -> tuple[float, float, float]:
    """(simulated seconds, wall seconds, simulated / wall) of one execution from a reset scene."""
    arm.reset()
    start = time.perf_counter()
    res = arm.execute(action, args, MotionParams())
    wall = time.perf_counter() - start
    if not res.success:
        raise RuntimeError(f"{action} failed: {res.reason}")
    sim = float(res.times[-1])
    return sim, wall, sim / wall


def render_fps(arm: KitchenArm, frames: int, width: int = 640, height: int = 480, quality: bool = True) -> float:
    """Offscreen frames per second (kinematics + mujoco.Renderer) over a recorded wave.

    quality: antialiasing and shadows as in the figures; False is the fast setting used for videos.
    """
    arm.reset()
    res = arm.execute("wave", {}, MotionParams())
    with FrameRenderer(arm, width, height, antialias=quality, shadows=quality) as renderer:
        renderer.frame(res.qpos[0], VIEWS["scene"])  # warm-up: context and textures
        step = max(1, len(res.qpos) // frames)
        picks = list(range(0, len(res.qpos), step))[:frames]
        start = time.perf_counter()
        for i in picks:
            renderer.frame(res.qpos[i], VIEWS["scene"])
        return len(picks) / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--skills", default=",".join(DEFAULT_SKILLS), help="comma-separated actions to time")
    parser.add_argument("--frames", type=int, default=60, help="frames rendered for the frames/s figure")
    parser.add_argument("--quick", action="store_true", help="two skills and 10 frames (CI)")
    args = parser.parse_args()
    if args.quick:
        args.skills, args.frames = ",".join(list(DEFAULT_SKILLS)[:2]), 10
    arm = KitchenArm(seed=0)
    summary = {"gl_backend": GL_BACKEND, "timestep_s": arm.model.opt.timestep, "skills": {}}
    for action in args.skills.split(","):
        sim, wall, rtf = real_time_factor(arm, action, DEFAULT_SKILLS.get(action, {}))
        summary["skills"][action] = {"sim_s": round(sim, 2), "wall_s": round(wall, 3),
                                     "real_time_factor": round(rtf, 1)}
        print(f"physics {action:14s} sim {sim:6.2f} s  wall {wall:6.3f} s  real-time factor {rtf:6.1f}x")
    for quality, key in ((True, "figure"), (False, "fast")):
        fps = render_fps(arm, args.frames, quality=quality)
        summary[f"render_fps_640x480_{key}"] = round(fps, 1)
        print(f"offscreen render 640x480 ({GL_BACKEND}, {key}: antialias+shadows={quality}): {fps:.1f} frames/s")
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
