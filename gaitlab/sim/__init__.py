"""Everything that touches pybullet: world, robot, terrain, camera."""

import ctypes

import pybullet  # noqa: F401  (prints its build banner through C stdio)

try:  # push the banner out now, so it never lands after a task's own output
    ctypes.CDLL(None).fflush(None)
except (OSError, AttributeError):
    pass
