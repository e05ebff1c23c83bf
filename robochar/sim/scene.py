"""The kitchen scene: the MJCF in ``assets/kitchen.xml``, the objects chosen for a run, their places and grasps.

Object bodies are named as in ``data/action_space.yaml``. For every graspable object present the builder adds two
welds, both inactive: ``grasp_<name>`` (hand -> object, switched on when the fingers close on it) and
``handoff_<name>`` (Ella's hand -> object, switched on when she takes it). The cabinet door gets ``grasp_cabinet_door``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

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
    """

    jitter_m: float = 0.01
    settle_s: float = 0.2


@dataclass
class Scene:
    """A compiled kitchen: model, the names of what is in it, and index lookups."""

    model: mujoco.MjModel
    objects: tuple[str, ...]
    placements: dict[str, tuple[float, float]] = field(default_factory=dict)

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


def _add_weld(spec: mujoco.MjSpec, name: str, body1: str, body2: str) -> None:
    eq = spec.add_equality()
    eq.type = mujoco.mjtEq.mjEQ_WELD
    eq.objtype = mujoco.mjtObj.mjOBJ_BODY
    eq.name, eq.name1, eq.name2 = name, body1, body2
    eq.active = False
    eq.solref = [0.01, 1.0]


def build_scene(all_objects: Iterable[str], objects: Iterable[str] | Mapping[str, object] | None = None,
                seed: int = 0, config: SceneConfig = SceneConfig()) -> Scene:
    """Compile the kitchen with a chosen set of objects.

    Args:
        all_objects: Every object name of the action space (the bodies ``kitchen.xml`` defines).
        objects: None for all objects; an iterable of names to keep; or a mapping name -> None (default place) or
            (x, y) (world position on the counter, m) to keep and place them.
        seed: Seed of the placement jitter.
        config: Scene knobs.

    Returns:
        The compiled Scene.

    Raises:
        ValueError: An unknown object name, or an object without the object it depends on.
    """
    names = tuple(all_objects)
    if objects is None:
        chosen: dict[str, object] = {n: None for n in names}
    elif isinstance(objects, Mapping):
        chosen = dict(objects)
    else:
        chosen = {n: None for n in objects}
    unknown = sorted(set(chosen) - set(names))
    if unknown:
        raise ValueError(f"unknown scene object(s) {unknown}; allowed objects: {sorted(names)}")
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
            xy = np.asarray(place, dtype=float)
            if xy.shape != (2,):
                raise ValueError(f"place of {name!r} must be (x, y) in metres, got {place!r}")
            pos[:2] = xy
        elif name in GRASPS and name != "flower":
            pos[:2] += jitter
        if name == "vase" and "flower" in chosen:
            flower = spec.body("flower")
            flower.pos = [pos[0], pos[1], flower.pos[2]]
        body.pos = pos.tolist()
        placements[name] = (float(pos[0]), float(pos[1]))
    for name in chosen:
        if name in GRASPS:
            _add_weld(spec, f"grasp_{name}", "hand", name)
            _add_weld(spec, f"handoff_{name}", "human_hand", name)
    if "cabinet" in chosen:
        _add_weld(spec, "grasp_cabinet_door", "hand", "cabinet_door")
    model = spec.compile()
    return Scene(model=model, objects=tuple(n for n in names if n in chosen), placements=placements)
