# @package _global_
# Ablation row: the abduction joints are never commanded, as in the thesis code (it controls the
# eight hip/knee motors only), so PyBullet's default joint motor is what holds them; gaitlab
# holds them at 0 with POSITION_CONTROL. Untrained-policy episodes did not separate the two
# (RESULTS.md §2, analysis/reference/untrained_episodes.py).
variant: abduction_free
sim:
  hold_abduction: false
