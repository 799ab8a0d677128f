# @package _global_
# Ablation row: every episode starts as in the thesis code (hips 0, knees -0.7, base 0.47 m),
# not with the joints at the CPG's first targets.
variant: start_stand
env:
  start_pose: stand
