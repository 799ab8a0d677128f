"""Everything that touches pybullet."""
