"""The kitchen robot arm in MuJoCo: scene, skills for every action, viewing and rendering.

``MUJOCO_GL`` is chosen here (EGL, else OSMesa; a value already set is kept) before MuJoCo is imported, because
MuJoCo reads it once at import.

Example:
    >>> from robochar.sim import KitchenArm
    >>> from robochar.actions.motion import MotionParams
    >>> arm = KitchenArm(seed=0)
    >>> res = arm.execute("brew_drink", {"drink": "jasmine_tea"}, MotionParams(speed=1.2))
    >>> res.success, res.joint_trajectory.shape
"""

from robochar.sim.gl import configure_gl

GL_BACKEND = configure_gl()

from robochar.sim.arm import KitchenArm, SkillResult  # noqa: E402  (after MUJOCO_GL is set)
from robochar.sim.controller import FAILURE_CODES, SkillFailure  # noqa: E402
from robochar.sim.skills import SKILLS  # noqa: E402

__all__ = ["KitchenArm", "SkillResult", "SkillFailure", "FAILURE_CODES", "SKILLS", "GL_BACKEND"]
