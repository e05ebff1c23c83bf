"""Keyframes of what the arm did: a few recorded MuJoCo states of a SkillResult, small enough to commit with a run.

A run keeps, per turn the arm executed, the full ``qpos`` (arm joints, fingers, door hinges and every free object)
at :data:`KEYFRAMES` evenly spaced samples of the simulation, first and last included, as float32, plus the scene's
body layout, so the frames can be drawn again exactly as simulated (:func:`check_scene`, then
:class:`robochar.sim.render.FrameRenderer`) without simulating anything. Keyframes are taken from the states the
controller recorded while it stepped the physics (``SkillResult.qpos``), so recording them changes no motion.

The file (``arm_frames.npz``) is a NumPy ``.npz`` written with fixed zip timestamps, so the same run gives the same
bytes. Its arrays: ``<key>/qpos`` (K, nq) float32, ``<key>/times`` (K,) float32 (s from the start of the action),
``<key>/index`` (K,) int32 (sample of the recording), per turn key (``turn_00``, ...); ``scene/body_pos``
(nbody, 3) float32 and ``meta`` (JSON: nq, the body names, each key's action and arguments).
"""

from __future__ import annotations

import io
import json
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

#: Samples kept per executed action: evenly spaced over the recording, the first and the last included.
KEYFRAMES = 8
#: File of a run folder holding every turn's keyframes.
FRAMES_FILE = "arm_frames.npz"
#: Largest difference (m) between a body's place in the run's scene and in the scene rebuilt to draw it.
SCENE_TOLERANCE_M = 1e-4
_ZIP_TIME = (1980, 1, 1, 0, 0, 0)


def turn_key(turn: int) -> str:
    """The file key of turn `turn` (0-based index of the trace row): ``turn_00``."""
    return f"turn_{int(turn):02d}"


def keyframe_indices(n_samples: int, count: int = KEYFRAMES) -> np.ndarray:
    """Indices of `count` evenly spaced samples of a recording of `n_samples`, first and last included (fewer,
    without repeats, when the recording is shorter)."""
    if n_samples <= 0:
        return np.zeros(0, dtype=np.int32)
    return np.unique(np.round(np.linspace(0, n_samples - 1, count)).astype(np.int32))


def body_names(model: mujoco.MjModel) -> list[str]:
    return [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) or f"body{b}" for b in range(model.nbody)]


@dataclass
class TurnFrames:
    """The keyframes of one executed action.

    Attributes:
        qpos: (K, nq) MuJoCo states; times: (K,) simulated seconds from the action's start; index: (K,) samples.
        action: The action name; args: its resolved arguments.
    """

    qpos: np.ndarray
    times: np.ndarray
    index: np.ndarray
    action: str = ""
    args: dict = field(default_factory=dict)

    @classmethod
    def from_result(cls, result: Any, count: int = KEYFRAMES) -> "TurnFrames":
        """Keyframes of a :class:`robochar.sim.SkillResult` (its recorded ``qpos`` and ``times``)."""
        idx = keyframe_indices(len(result.times), count)
        return cls(qpos=np.asarray(result.qpos)[idx].astype(np.float32),
                   times=np.asarray(result.times)[idx].astype(np.float32), index=idx,
                   action=result.action, args=dict(result.args))


class FrameRecorder:
    """Collects the keyframes of a run's turns and writes them to one file after every turn.

    Args:
        path: The file (``<run folder>/arm_frames.npz``).
        model: The compiled model of the run's scene (its body layout is stored for :func:`check_scene`).
    """

    def __init__(self, path: str | Path, model: mujoco.MjModel) -> None:
        self.path = Path(path)
        self.nq = int(model.nq)
        self.bodies = body_names(model)
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)  # fixtures are placed in the model: their bodies' places name the scene
        self.body_pos = data.xpos.astype(np.float32).copy()
        self.turns: dict[str, TurnFrames] = {}

    def add(self, turn: int, result: Any) -> dict[str, str]:
        """Keep the keyframes of `result` as turn `turn`, rewrite the file, and return the trace's reference to them
        (``{"file": "arm_frames.npz", "key": "turn_03"}``)."""
        key = turn_key(turn)
        self.turns[key] = TurnFrames.from_result(result)
        self.save()
        return {"file": self.path.name, "key": key}

    def save(self) -> Path:
        meta = {"nq": self.nq, "keyframes": KEYFRAMES, "bodies": self.bodies,
                "turns": {k: {"action": t.action, "args": t.args} for k, t in self.turns.items()}}
        arrays: dict[str, np.ndarray] = {"meta": np.array(json.dumps(meta, sort_keys=True)),
                                         "scene/body_pos": self.body_pos}
        for key, t in self.turns.items():
            arrays.update({f"{key}/qpos": t.qpos, f"{key}/times": t.times, f"{key}/index": t.index.astype(np.int32)})
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.path.with_suffix(".tmp")
        with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as zf:
            for name, arr in arrays.items():
                buf = io.BytesIO()
                np.lib.format.write_array(buf, np.asarray(arr), allow_pickle=False)
                zf.writestr(zipfile.ZipInfo(f"{name}.npy", date_time=_ZIP_TIME), buf.getvalue(),
                            compress_type=zipfile.ZIP_DEFLATED)
        tmp.replace(self.path)
        return self.path


@dataclass
class RunFrames:
    """A run's keyframe file, read back.

    Attributes:
        path: The file; meta: its JSON (nq, bodies, turns); body_pos: (nbody, 3) the run's scene's body places.
        turns: Key -> TurnFrames.
    """

    path: Path
    meta: dict
    body_pos: np.ndarray
    turns: dict[str, TurnFrames]

    def turn(self, turn: int | str) -> TurnFrames:
        """One turn's keyframes by trace index or key (KeyError listing the recorded keys)."""
        key = turn if isinstance(turn, str) else turn_key(turn)
        if key not in self.turns:
            raise KeyError(f"{self.path} has no frames {key!r}; recorded: {sorted(self.turns)}")
        return self.turns[key]


def load_frames(path: str | Path) -> RunFrames:
    """Read an ``arm_frames.npz``.

    Raises:
        FileNotFoundError: No such file (the message names it).
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no arm frames file {path}: this run recorded no frames of the arm (made before "
                                f"frames were recorded, or with arm=False); run it again to record them")
    with np.load(path, allow_pickle=False) as z:
        meta = json.loads(str(z["meta"]))
        body_pos = z["scene/body_pos"]
        turns = {k: TurnFrames(qpos=z[f"{k}/qpos"], times=z[f"{k}/times"], index=z[f"{k}/index"],
                               action=v["action"], args=v["args"]) for k, v in meta["turns"].items()}
    return RunFrames(path=path, meta=meta, body_pos=body_pos, turns=turns)


def check_scene(frames: RunFrames, model: mujoco.MjModel, tolerance_m: float = SCENE_TOLERANCE_M) -> None:
    """Check that `model` is the scene the frames were recorded in (same state size, bodies and places).

    Raises:
        ValueError: What differs (the scenario file or its seed no longer builds the run's kitchen).
    """
    if int(model.nq) != frames.meta["nq"] or body_names(model) != frames.meta["bodies"]:
        raise ValueError(f"{frames.path}: the scene rebuilt to draw the frames is not the run's (nq {model.nq} vs "
                         f"{frames.meta['nq']}, bodies differ: "
                         f"{sorted(set(body_names(model)) ^ set(frames.meta['bodies']))})")
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    moved = float(np.max(np.abs(data.xpos - frames.body_pos)))
    if moved > tolerance_m:
        raise ValueError(f"{frames.path}: the rebuilt scene's bodies are up to {moved:.4f} m from the run's; the "
                         f"scenario file or the kitchen changed since the run")


__all__ = ["KEYFRAMES", "FRAMES_FILE", "FrameRecorder", "RunFrames", "TurnFrames", "check_scene", "keyframe_indices",
           "load_frames", "turn_key"]
