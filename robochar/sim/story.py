"""A story's objects in the MuJoCo kitchen: bodies added with ``mujoco.MjSpec``, grasps from their geometry, and
free, reachable places on the counter chosen from the seed.

A story object (:class:`robochar.actions.objects.StoryObject`) becomes a free body named like the object, with its frame at
the bottom centre: one collision geom of its shape (box, cylinder, sphere), or copies of a built-in body's geoms and
sites. Drinks and graspable containers get a ``<name>_spout`` site at the top centre to pour from. The body's y axis
is the box's narrow side, turned across the arm's reach so the fingers close on it with a natural wrist.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import mujoco
import numpy as np

from robochar.actions.objects import StoryObject

#: Counter top height (m).
COUNTER_Z = 0.9


@dataclass(frozen=True)
class PlacementConfig:
    """Where story objects may go (world xy, m).

    Attributes:
        reach: Distance range from the arm's base where top grasps, hand-overs and pours succeed (m).
        fixture_reach: Distance range for objects the arm does not pick up that are taller than `fixture_low` (m):
            out of the way of the arm's work in front of it.
        fixture_low: Height up to which an object the arm does not pick up (a tray) stays in `reach` (m).
        work_zone: (x min, x max, |y| max) (m) of the counter in front of the arm where it pours, carries and hands
            over; no out-of-the-way object reaches into it.
        x_range, y_range: The part of the counter used (m); the person stands beyond x = 0.75.
        y_range_fixture: The y range for the out-of-the-way objects (m).
        grid: Spacing of the candidate places (m).
        margin: Clearance between an object's footprint and any other (m): room for the open fingers.
        keep_clear: Discs (x, y, radius) kept free: the arm's base, the places objects are brought to, the hand-over.
    """

    reach: tuple[float, float] = (0.3, 0.6)
    fixture_reach: tuple[float, float] = (0.62, 0.9)
    fixture_low: float = 0.05
    work_zone: tuple[float, float, float] = (0.2, 0.75, 0.5)
    x_range: tuple[float, float] = (-0.3, 0.7)
    y_range_fixture: tuple[float, float] = (-0.9, 0.9)
    y_range: tuple[float, float] = (-0.75, 0.75)
    grid: float = 0.02
    margin: float = 0.05
    keep_clear: tuple[tuple[float, float, float], ...] = ((0.0, 0.0, 0.22), (0.6, 0.0, 0.16), (0.18, 0.2, 0.1),
                                                          (0.7, 0.0, 0.12))


@dataclass(frozen=True)
class StoryGeometry:
    """What the skills need of a story object (m, in the body frame at its bottom centre)."""

    half_width: float     # half the size along the fingers' closing axis (body y)
    height: float         # top of the object above its frame
    footprint: float      # radius of a disc holding its horizontal outline
    oriented: bool        # the closing axis must be the body's y axis (boxes)


def geometry_of(obj: StoryObject) -> StoryGeometry:
    """Grasp-relevant geometry of a primitive-shaped story object."""
    narrow, wide, height = obj.extents
    if obj.shape == "box":
        return StoryGeometry(narrow / 2, height, float(np.hypot(narrow, wide)) / 2, True)
    return StoryGeometry(narrow / 2, height, wide / 2, False)


def grasp_height(height: float) -> float:
    """Height of the tool point above an object's bottom when grasped (m): 60% up a tall object, and never so low
    that the finger pads (which reach 15 mm past the tool point) touch the counter."""
    return float(np.clip(0.6 * height, 0.02, 0.15))


def _geom_type(shape: str) -> mujoco.mjtGeom:
    return {"box": mujoco.mjtGeom.mjGEOM_BOX, "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
            "sphere": mujoco.mjtGeom.mjGEOM_SPHERE}[shape]


def _rgba(colour: list[float] | None) -> list[float]:
    c = list(colour) if colour is not None else [0.6, 0.6, 0.6]
    return c + [1.0] if len(c) == 3 else c


def add_primitive(spec: mujoco.MjSpec, name: str, obj: StoryObject, pos: np.ndarray, yaw: float) -> StoryGeometry:
    """Add a free body with one collision geom of the object's shape; returns its geometry."""
    geo = geometry_of(obj)
    narrow, wide, height = obj.extents
    body = spec.worldbody.add_body(name=name, pos=[float(pos[0]), float(pos[1]), COUNTER_Z],
                                   quat=[np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])
    body.add_freejoint(name=name)
    body.sleep = mujoco.mjtSleepPolicy.mjSLEEP_NEVER  # island sleeping can freeze a light object let go mid-tip
    if obj.shape == "box":
        size, centre = [wide / 2, narrow / 2, height / 2], height / 2
    elif obj.shape == "cylinder":
        size, centre = [narrow / 2, height / 2, 0.0], height / 2
    else:
        size, centre = [narrow / 2, 0.0, 0.0], narrow / 2
    geom = body.add_geom(name=f"{name}_geom", type=_geom_type(obj.shape), size=size, pos=[0.0, 0.0, centre],
                         rgba=_rgba(obj.colour))
    geom.contype, geom.conaffinity, geom.condim = 1, 3, (6 if obj.shape == "sphere" else 4)
    geom.friction = [1.0, 0.01, 0.002 if obj.shape == "sphere" else 0.001]
    geom.solref = [0.01, 1.0]
    geom.mass = float(obj.resolved_mass)
    if obj.kind in ("drink", "container"):
        body.add_site(name=f"{name}_spout", pos=[0.0, 0.0, height + 0.005], size=[0.006, 0.006, 0.006])
    return geo


def add_builtin_copy(spec: mujoco.MjSpec, name: str, obj: StoryObject, pos: np.ndarray, yaw: float,
                     source: mujoco.MjSpec) -> None:
    """Add a free body with copies of the geoms and sites of the built-in body ``obj.shape`` (from `source`)."""
    src = source.body(obj.shape)
    body = spec.worldbody.add_body(name=name, pos=[float(pos[0]), float(pos[1]), COUNTER_Z],
                                   quat=[np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])
    body.add_freejoint(name=name)
    body.sleep = mujoco.mjtSleepPolicy.mjSLEEP_NEVER  # island sleeping can freeze a light object let go mid-tip
    for i, g in enumerate(src.find_all(mujoco.mjtObj.mjOBJ_GEOM)):
        geom = body.add_geom(name=f"{name}_geom{i}", type=g.type, size=list(g.size), pos=list(g.pos),
                             quat=list(g.quat), fromto=list(g.fromto), rgba=list(g.rgba))
        geom.contype, geom.conaffinity, geom.condim, geom.group = g.contype, g.conaffinity, g.condim, g.group
        geom.friction, geom.solref, geom.density, geom.mass = list(g.friction), list(g.solref), g.density, g.mass
        if g.material:
            geom.material = g.material
        if obj.colour is not None and g.contype:
            geom.rgba, geom.material = _rgba(obj.colour), ""
    if obj.mass is not None:
        geoms = [g for g in body.find_all(mujoco.mjtObj.mjOBJ_GEOM) if g.contype]
        for g in geoms:
            g.mass = float(obj.mass) / len(geoms)
    for s in src.find_all(mujoco.mjtObj.mjOBJ_SITE):
        body.add_site(name=s.name.replace(obj.shape, name, 1) if s.name.startswith(obj.shape) else f"{name}_{s.name}",
                      pos=list(s.pos), size=list(s.size))


def footprints(model: mujoco.MjModel, bodies: list[str], world_geoms: tuple[str, ...]) -> list[tuple[float, float, float]]:
    """Discs (x, y, radius) (m) covering every geom of `bodies` (and their children) and the named world geoms,
    from the compiled model's bounding boxes at the initial pose."""
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    roots = {model.body(b).id for b in bodies}
    discs = []
    for g in range(model.ngeom):
        b = int(model.geom_bodyid[g])
        root = b
        while root not in roots and root != 0:
            root = int(model.body_parentid[root])
        named = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) in world_geoms
        if root not in roots and not named:
            continue
        centre, half = model.geom_aabb[g, :3], model.geom_aabb[g, 3:]
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half + centre
        world = corners @ data.geom_xmat[g].reshape(3, 3).T + data.geom_xpos[g]
        lo, hi = world[:, :2].min(axis=0), world[:, :2].max(axis=0)
        discs.append((float((lo[0] + hi[0]) / 2), float((lo[1] + hi[1]) / 2), float(np.linalg.norm(hi - lo) / 2)))
    return discs


def _top_down(xy: np.ndarray) -> np.ndarray:
    """Tool rotation pointing down with the fingers closing across the arm's reach at `xy`."""
    phi = float(np.arctan2(xy[1], xy[0]))
    y = np.array([-np.sin(phi), np.cos(phi), 0.0])
    z = np.array([0.0, 0.0, -1.0])
    return np.column_stack([np.cross(y, z), y, z])


def reach_check(ik, heights: tuple[float, ...] = (0.0, 0.12, 0.22), tol: float = 0.004):
    """A test `ok(xy, grasp_z)` that the tool reaches, pointing down, `grasp_z` (m, world) plus each of `heights`
    above (m) over `xy`: the grasp, pre-grasp and carrying poses. `ik` is a :class:`robochar.sim.ik.DiffIK`."""
    postures = [np.array(p, dtype=float) for p in ((0.0, 0.5, 1.0, 0.0, 0.0, 0.0), (0.0, 0.2, 1.2, 0.0, 1.5, 0.0),
                                                     (0.0, 0.9, 0.6, 0.0, 0.1, 0.0), (0.0, 0.4, 1.5, 0.0, 1.2, 0.0))]

    def ok(xy: np.ndarray, grasp_z: float) -> bool:
        R = _top_down(xy)
        for dz in heights:
            pos = np.array([xy[0], xy[1], grasp_z + dz])
            for q0 in postures:
                q0 = q0.copy()
                q0[0] = float(np.arctan2(xy[1], xy[0]))
                sol = ik.solve(q0, pos, R)
                if sol.pos_error < tol and sol.rot_error < 0.03:
                    break
            else:
                return False
        return True
    return ok


def choose_places(radii: Mapping[str, float], occupied: list[tuple[float, float, float]], seed: int,
                  config: PlacementConfig = PlacementConfig(), out_of_the_way: frozenset[str] = frozenset(),
                  reachable=None) -> dict[str, np.ndarray]:
    """A free, reachable place (x, y) for each object of footprint radius `radii[name]`, the largest first.

    Candidates are a grid over the reachable part of the counter (the far part for `out_of_the_way` objects), tried
    in an order drawn from the seed; a place is free when its disc is `margin` clear of every occupied disc (and of
    the places chosen before it), and taken when ``reachable(name, xy)`` (if given) says the arm can grasp it there.

    Raises:
        ValueError: no free place for an object (names it and its size).
    """
    rng = np.random.default_rng([int(seed), 1013])  # its own stream: the built-in objects' jitter is unchanged

    def candidates(reach: tuple[float, float], y_range: tuple[float, float]) -> np.ndarray:
        xs = np.arange(config.x_range[0], config.x_range[1] + 1e-9, config.grid)
        ys = np.arange(y_range[0], y_range[1] + 1e-9, config.grid)
        cand = np.array([(x, y) for x in xs for y in ys])
        r = np.linalg.norm(cand, axis=1)
        cand = cand[(r >= reach[0]) & (r <= reach[1])]
        return cand[rng.permutation(len(cand))]

    near, far = candidates(config.reach, config.y_range), candidates(config.fixture_reach, config.y_range_fixture)
    taken = list(occupied) + [(x, y, rad) for x, y, rad in config.keep_clear]
    places = {}
    for name, radius in sorted(radii.items(), key=lambda kv: -kv[1]):  # the largest first: they need the most room
        for xy in far if name in out_of_the_way else near:
            x0, x1, y1 = config.work_zone
            if name in out_of_the_way and xy[0] + radius > x0 and abs(xy[1]) - radius < y1 and xy[0] - radius < x1:
                continue
            if not all(np.hypot(xy[0] - x, xy[1] - y) > radius + rad + config.margin for x, y, rad in taken):
                continue
            if reachable is not None and not reachable(name, xy):
                continue
            places[name] = xy.copy()
            taken.append((float(xy[0]), float(xy[1]), radius))
            break
        else:
            raise ValueError(f"no free reachable place on the counter for {name!r} ({2 * radius:.2f} m across) "
                             f"next to the other objects; leave some out of scene_objects or make it smaller")
    return places
