"""The kitchen scene: the MJCF in ``assets/kitchen.xml``, a story's own objects, their places and grasps.

Object bodies are named as in ``data/action_space.yaml``; a story's objects (``story`` entries of the extended action
space) are added with ``mujoco.MjSpec`` at free, reachable places drawn from the seed (:mod:`robochar.sim.story`).
For every graspable object present the builder adds two welds, both inactive: ``grasp_<name>`` (hand -> object,
switched on when the fingers close on it) and ``handoff_<name>`` (the person's hand -> object, switched on when they
take it). The cabinet door gets ``grasp_cabinet_door``. :meth:`Scene.save_xml` writes the built scene as MJCF.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import mujoco
import numpy as np

from robochar.actions.objects import StoryObject
from robochar.sim import story as story_scene

ASSET_PATH = Path(__file__).resolve().parent / "assets" / "kitchen.xml"

#: Joints driven by the skills, in the order of SkillResult.joint_trajectory columns.
ARM_JOINTS = ("j1_pan", "j2_shoulder", "j3_elbow", "j4_wrist_roll", "j5_wrist_pitch", "j6_tool_roll")
FINGER_JOINTS = ("finger_left", "finger_right")
JOINTS = ARM_JOINTS + FINGER_JOINTS
#: Counter top height (m); placement targets are on it.
COUNTER_Z = 0.9
#: Named places on the counter for pick_and_place targets other than objects (world xy, m).
PLACES = {"counter_front": (0.6, 0.0), "counter_side": (0.18, 0.2)}


@dataclass(frozen=True)
class GraspSpec:
    """How the gripper takes an object (all lengths in metres, in the object's frame at its bottom centre).

    Attributes:
        half_width: Half the object's size along the fingers' closing axis.
        height: Height of the tool point (site ``ee``) above the object's frame origin when grasped.
        approach: "top" (tool pointing down) or "side" (tool horizontal, pointing away from the arm base).
        oriented: The closing axis must be the object's y axis (spouts, handles, boxes); otherwise it is chosen for
            a natural wrist.
        spout: Site the drink leaves from when the object is tilted, or None for a non-pouring object.
    """

    half_width: float
    height: float
    approach: str = "top"
    oriented: bool = False
    spout: str | None = None


GRASPS: dict[str, GraspSpec] = {
    "teapot": GraspSpec(0.06, 0.06, oriented=True, spout="teapot_spout"),
    "kettle": GraspSpec(0.06, 0.08, oriented=True, spout="kettle_spout"),
    "cup": GraspSpec(0.035, 0.045),
    "glass": GraspSpec(0.03, 0.06),
    "jasmine_tea": GraspSpec(0.033, 0.05),
    "sparkling_juice": GraspSpec(0.032, 0.15, spout="sparkling_juice_spout"),
    "flower": GraspSpec(0.006, 0.25, approach="side"),
    "plate": GraspSpec(0.072, 0.02),
    "steak": GraspSpec(0.038, 0.02, oriented=True),
    "spatula": GraspSpec(0.011, 0.02, oriented=True),
    "ice_cream_bowl": GraspSpec(0.048, 0.03),
    "snack_box": GraspSpec(0.025, 0.07, oriented=True),
    "energy_bar": GraspSpec(0.0175, 0.02, oriented=True),
    "student_id": GraspSpec(0.027, 0.014, oriented=True),
}
#: Top of the built-in objects things are poured into or put on, above their frame (m).
BUILTIN_TOPS = {"cup": 0.075, "glass": 0.1, "teapot": 0.11, "plate": 0.018}
#: Extra clearance (m) around a story's container or tall object (taller than TALL, m): room for a tilted vessel.
POUR_ROOM = 0.06
TALL = 0.12
#: Objects that are bodies without a free joint.
FIXTURES = ("vase", "pot", "cabinet", "door")
#: Object -> object it cannot be in the scene without.
DEPENDS_ON = {"flower": "vase"}


@dataclass(frozen=True)
class SceneConfig:
    """Knobs of scene construction.

    Attributes:
        jitter_m: Half-range of the uniform random xy offset of each free object's place (m), drawn from the seed.
        settle_s: Simulated time the scene settles for at reset (s).
        placement: Where a story's objects may be placed.
    """

    jitter_m: float = 0.01
    settle_s: float = 0.2
    placement: story_scene.PlacementConfig = story_scene.PlacementConfig()


@dataclass
class Scene:
    """A compiled kitchen: model, the names of what is in it, how each is grasped, and index lookups.

    Attributes:
        model: The compiled model; spec: the MjSpec it was compiled from (for save_xml).
        objects: Names of the objects present (built-in first, then the story's).
        placements: Object -> (x, y) place on the counter (m).
        grasps: Graspable object present -> GraspSpec (built-in table, or derived from a story object's geometry).
        tops: Object -> height of its top (rim or surface) above its frame (m), where known.
        vessels: Drink -> the object it is poured from.
        story_objects: Names of the objects the story added.
        build_seconds: Wall time of building and compiling (s).
        person: Who the arm serves (the scenario's person; used in motion labels).
    """

    model: mujoco.MjModel
    objects: tuple[str, ...]
    placements: dict[str, tuple[float, float]] = field(default_factory=dict)
    grasps: dict[str, GraspSpec] = field(default_factory=dict)
    tops: dict[str, float] = field(default_factory=dict)
    vessels: dict[str, str] = field(default_factory=dict)
    story_objects: tuple[str, ...] = ()
    spec: mujoco.MjSpec | None = None
    build_seconds: float = 0.0
    person: str = "the person"

    def __post_init__(self) -> None:
        m = self.model
        self.joint_qpos = np.array([m.jnt_qposadr[m.joint(j).id] for j in JOINTS])
        self.joint_dof = np.array([m.jnt_dofadr[m.joint(j).id] for j in JOINTS])
        self.joint_range = np.array([m.jnt_range[m.joint(j).id] for j in JOINTS])
        self.actuator = np.array([m.actuator(j).id for j in JOINTS])
        self.ee_site = m.site("ee").id
        self.hand_body = m.body("hand").id
        self.pad_geoms = (m.geom("finger_left_pad").id, m.geom("finger_right_pad").id)
        self.finger_bodies = (m.body("finger_left").id, m.body("finger_right").id)

    def body_id(self, name: str) -> int:
        return self.model.body(name).id

    def eq_id(self, name: str) -> int:
        return self.model.equality(name).id

    def has(self, name: str) -> bool:
        return name in self.objects

    def grasp(self, name: str) -> GraspSpec:
        """How `name` is grasped (ValueError naming the graspable objects if it is not one)."""
        if name not in self.grasps:
            raise ValueError(f"{name!r} is not a graspable object of this scene; graspable: {sorted(self.grasps)}")
        return self.grasps[name]

    def object_contacts(self, data: mujoco.MjData) -> list[tuple[str, str]]:
        """Pairs of different objects (bodies named as objects) whose geoms touch in `data`."""
        m, names = self.model, set(self.objects)
        out = set()
        for i in range(data.ncon):
            b1, b2 = (mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, int(m.geom_bodyid[g]))
                      for g in (data.contact[i].geom1, data.contact[i].geom2))
            if b1 in names and b2 in names and b1 != b2 and {b1, b2} != {"vase", "flower"}:
                out.add(tuple(sorted((b1, b2))))
        return sorted(out)

    def save_xml(self, path: str | Path) -> Path:
        """Write the built scene (kitchen, story objects, welds) as MJCF that ``python -m mujoco.viewer`` opens."""
        if self.spec is None:
            raise ValueError("this scene was not built from an MjSpec")
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(self.spec.to_xml(), encoding="utf-8")
        return path


def _add_weld(spec: mujoco.MjSpec, name: str, body1: str, body2: str) -> None:
    eq = spec.add_equality()
    eq.type = mujoco.mjtEq.mjEQ_WELD
    eq.objtype = mujoco.mjtObj.mjOBJ_BODY
    eq.name, eq.name1, eq.name2 = name, body1, body2
    eq.active = False
    eq.solref = [0.01, 1.0]


def _story_grasp(name: str, obj: StoryObject) -> tuple[GraspSpec, float, float]:
    """(GraspSpec, top height, footprint radius) of a story object, from its geometry (or the built-in it copies)."""
    spout = f"{name}_spout" if obj.kind in ("drink", "container") else None
    if obj.shape in GRASPS:
        g = GRASPS[obj.shape]
        spout = g.spout.replace(obj.shape, name, 1) if g.spout else None
        top = BUILTIN_TOPS.get(obj.shape, _builtin_footprints()[obj.shape][1])
        return GraspSpec(g.half_width, g.height, g.approach, g.oriented, spout), top, _builtin_footprints()[obj.shape][0]
    geo = story_scene.geometry_of(obj)
    return (GraspSpec(geo.half_width, story_scene.grasp_height(geo.height), oriented=geo.oriented, spout=spout),
            geo.height, geo.footprint)


@lru_cache(maxsize=1)
def _builtin_footprints() -> dict[str, tuple[float, float]]:
    """Built-in free object -> (footprint radius about its frame, height) (m), from the compiled kitchen."""
    model = mujoco.MjSpec.from_file(str(ASSET_PATH)).compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    out = {}
    for name in GRASPS:
        b = model.body(name).id
        geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] == b]
        reach = max(float(np.linalg.norm(data.geom_xpos[g][:2] - data.xpos[b][:2]) + np.hypot(*model.geom_aabb[g, 3:5]))
                    for g in geoms)
        top = max(float(data.geom_xpos[g][2] - data.xpos[b][2] + model.geom_aabb[g, 5]) for g in geoms)
        out[name] = (reach, top)
    return out


def build_scene(all_objects: Mapping[str, dict] | Iterable[str], objects: Iterable[str] | Mapping[str, object] | None = None,
                seed: int = 0, config: SceneConfig = SceneConfig()) -> Scene:
    """Compile the kitchen with a chosen set of objects, a story's objects added at free places.

    Args:
        all_objects: The action space's objects (name -> entry; entries with a "story" shape are a story's objects),
            or just the built-in names.
        objects: None for all objects; an iterable of names to keep; or a mapping name -> None (default place: the
            kitchen's for a built-in object, a free reachable place drawn from the seed for a story object) or
            (x, y) (world position on the counter, m) to keep and place them.
        seed: Seed of the placement jitter and of the story objects' places.
        config: Scene knobs.

    Returns:
        The compiled Scene.

    Raises:
        ValueError: An unknown object name, an object without the object it depends on, or no free place for one.
    """
    import time

    t0 = time.perf_counter()
    entries = dict(all_objects) if isinstance(all_objects, Mapping) else {n: {} for n in all_objects}
    story = {n: StoryObject.model_validate(e["story"]) for n, e in entries.items() if e.get("story")}
    names = tuple(n for n in entries if n not in story)
    if objects is None:
        chosen: dict[str, object] = {n: None for n in entries}
    elif isinstance(objects, Mapping):
        chosen = dict(objects)
    else:
        chosen = {n: None for n in objects}
    unknown = sorted(set(chosen) - set(entries))
    if unknown:
        raise ValueError(f"unknown scene object(s) {unknown}; allowed objects: {sorted(entries)}")
    for obj, needed in DEPENDS_ON.items():
        if obj in chosen and needed not in chosen:
            raise ValueError(f"scene object {obj!r} needs {needed!r} in the scene; add it or drop {obj!r}")
    spec = mujoco.MjSpec.from_file(str(ASSET_PATH))
    for name in names:
        if name not in chosen:
            if name == "vase":
                spec.delete(spec.equality("flower_in_vase"))
            spec.delete(spec.body(name))
    rng = np.random.default_rng(seed)
    placements: dict[str, tuple[float, float]] = {}
    for name in names:  # fixed order: the jitter of an object does not depend on which others are present
        jitter = rng.uniform(-config.jitter_m, config.jitter_m, size=2)
        if name not in chosen:
            continue
        body = spec.body(name)
        pos = np.array(body.pos, dtype=float)
        place = chosen[name]
        if place is not None:
            pos[:2] = _xy(name, place)
        elif name in GRASPS and name != "flower":
            pos[:2] += jitter
        if name == "vase" and "flower" in chosen:
            flower = spec.body("flower")
            flower.pos = [pos[0], pos[1], flower.pos[2]]
        body.pos = pos.tolist()
        placements[name] = (float(pos[0]), float(pos[1]))
    grasps = {n: g for n, g in GRASPS.items() if n in chosen}
    tops = {n: t for n, t in BUILTIN_TOPS.items() if n in chosen}
    vessels = {n: e.get("vessel", n) for n, e in entries.items() if e.get("kind") == "drink"}
    mine = [n for n in story if n in chosen]
    if mine:
        _add_story_objects(spec, {n: story[n] for n in mine}, chosen, placements, grasps, tops, seed, config)
    for name in chosen:
        if name in grasps:
            _add_weld(spec, f"grasp_{name}", "hand", name)
            _add_weld(spec, f"handoff_{name}", "human_hand", name)
    if "cabinet" in chosen:
        _add_weld(spec, "grasp_cabinet_door", "hand", "cabinet_door")
    model = spec.compile()
    scene = Scene(model=model, objects=tuple(n for n in entries if n in chosen), placements=placements,
                  grasps=grasps, tops=tops, vessels=vessels, story_objects=tuple(mine), spec=spec)
    if mine:
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        touching = [p for p in scene.object_contacts(data) if set(p) & set(mine)]
        if touching:
            raise RuntimeError(f"story objects placed in contact: {touching}")
    scene.build_seconds = time.perf_counter() - t0
    return scene


def _xy(name: str, place: object) -> np.ndarray:
    xy = np.asarray(place, dtype=float)
    if xy.shape != (2,):
        raise ValueError(f"place of {name!r} must be (x, y) in metres, got {place!r}")
    return xy


def _add_story_objects(spec: mujoco.MjSpec, story: dict[str, StoryObject], chosen: Mapping[str, object],
                       placements: dict, grasps: dict, tops: dict, seed: int, config: SceneConfig) -> None:
    """Add the story's objects to `spec` at their given places or at free reachable ones (updates the dicts)."""
    radii = {}
    for name, obj in story.items():
        grasp, top, radii[name] = _story_grasp(name, obj)
        if (obj.kind == "container" and obj.graspable) or top > TALL:
            radii[name] += POUR_ROOM  # a vessel is held over it, or a tall object is in the way of one
        tops[name] = top
        if obj.graspable:
            grasps[name] = grasp
    base = spec.compile()
    builtin_present = [n for n in placements if n not in FIXTURES or n in ("vase", "pot", "cabinet")]
    occupied = story_scene.footprints(base, [n for n in builtin_present if n != "door"], ("stove", "board", "id_tray"))
    given = {n: _xy(n, chosen[n]) for n in story if chosen[n] is not None}
    occupied += [(float(xy[0]), float(xy[1]), radii[n]) for n, xy in given.items()]
    from robochar.sim.ik import DiffIK

    arm_qpos = [base.jnt_qposadr[base.joint(j).id] for j in ARM_JOINTS]
    arm_dof = [base.jnt_dofadr[base.joint(j).id] for j in ARM_JOINTS]
    ik = DiffIK(base, base.site("ee").id, arm_qpos, arm_dof, np.array([base.jnt_range[base.joint(j).id]
                                                                        for j in ARM_JOINTS]))
    reach = story_scene.reach_check(ik)
    low = config.placement.fixture_low
    away = frozenset(n for n, o in story.items() if not o.graspable and tops[n] > low)

    def reachable(name: str, xy: np.ndarray) -> bool:
        if name in grasps:
            return reach(xy, COUNTER_Z + grasps[name].height)
        return name in away or reach(xy, COUNTER_Z + tops[name] + 0.04)  # something is put on it

    free = story_scene.choose_places({n: r for n, r in radii.items() if n not in given}, occupied, seed,
                                     config.placement, away, reachable)
    source = mujoco.MjSpec.from_file(str(ASSET_PATH))
    for name, obj in story.items():
        xy = given.get(name, free.get(name))
        yaw = float(np.arctan2(xy[1], xy[0]))  # body y across the reach: the fingers close with a natural wrist
        if obj.shape in GRASPS:
            story_scene.add_builtin_copy(spec, name, obj, xy, yaw, source)
        else:
            story_scene.add_primitive(spec, name, obj, xy, yaw)
        placements[name] = (float(xy[0]), float(xy[1]))
