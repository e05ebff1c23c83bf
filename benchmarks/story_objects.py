"""A story's own objects in the arm: scene build time, and skill success on every new object, per seed.

Run: ``python benchmarks/story_objects.py [--scenario-file data/scenarios/birthday.yaml] [--seeds 0,1,2,3,4]
[--quick]``. For each seed it builds the story's kitchen (the built-in objects plus the story's, placed from the seed),
then runs from a reset scene: hand_over of every graspable story object, fetch / serve_dish / slide_plate / hold_up /
pick_and_place of one, and brew_drink and pour of each story drink. Prints one line per seed and a JSON summary on
the last line (success counts with a Wilson 95% interval over all runs). Nothing here asserts a speed.
"""

from __future__ import annotations

import argparse
import json
import math
import time

from robochar.experiments.world.scenarios import load_scenario_file
from robochar.actions.motion import MotionParams


def cases(arm) -> list[tuple[str, dict]]:
    """The object skills to run on the story's own objects of this arm's scene."""
    scene = arm.scene
    mine = [n for n in scene.story_objects if n in scene.grasps]
    args = arm.action_space.arguments
    drinks = [d for d in args["brew_drink"]["drink"][0] if d in scene.story_objects]
    containers = [c for c in args["pour"]["container"][0] if c in scene.objects]
    servable = [o for o in args["serve_dish"]["object"][0] if o in scene.story_objects]
    targets = [t for t in args["pick_and_place"]["target"][0] if t in scene.story_objects]
    out = [("hand_over", {"object": n}) for n in mine]
    if mine:
        out += [("fetch", {"object": mine[0]}), ("hold_up", {"object": mine[-1]}),
                ("pick_and_place", {"object": mine[0], "target": targets[0] if targets else "counter_side"})]
    for s in servable[:1]:
        out += [("serve_dish", {"object": s}), ("slide_plate", {"object": s})]
    for d in drinks:
        out += [("brew_drink", {"drink": d}), ("pour", {"drink": d, "container": containers[-1]})]
    return out


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre, half = (p + z * z / (2 * n)) / (1 + z * z / n), z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return round(centre - half, 3), round(centre + half, 3)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--scenario-file", default="data/scenarios/birthday.yaml")
    parser.add_argument("--seeds", default="0,1,2,3,4")
    parser.add_argument("--quick", action="store_true", help="one seed, hand-overs only (CI)")
    args = parser.parse_args()
    story = load_scenario_file(args.scenario_file)
    seeds = [int(s) for s in args.seeds.split(",")][: 1 if args.quick else None]
    summary = {"scenario_file": story.name, "seeds": {}, "build_s": {}}
    ok = total = 0
    for seed in seeds:
        t0 = time.perf_counter()
        arm = story.make_arm(seed=seed)
        init = time.perf_counter() - t0
        todo = [c for c in cases(arm) if not args.quick or c[0] == "hand_over"]
        results = {}
        for action, a in todo:
            arm.reset()
            res = arm.execute(action, a, MotionParams(speed=1.5))
            results[f"{action}({','.join(map(str, a.values()))})"] = res.success or res.reason
        k = sum(v is True for v in results.values())
        ok, total = ok + k, total + len(results)
        summary["seeds"][seed] = results
        summary["build_s"][seed] = {"scene": round(arm.scene.build_seconds, 3), "arm_init": round(init, 3)}
        failed = {n: r for n, r in results.items() if r is not True}
        print(f"seed {seed}: {k}/{len(results)} skills succeeded; scene build {arm.scene.build_seconds:.3f} s "
              f"(arm ready {init:.2f} s){'; failed: ' + json.dumps(failed) if failed else ''}", flush=True)
    summary["success"] = {"k": ok, "n": total, "rate": round(ok / max(1, total), 3), "wilson95": wilson(ok, total)}
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
