# @package _global_
# Ablation row: raw observations clipped to Table 3.4 (gaitlab's first version) instead of
# reaching VecNormalize unclipped as in the thesis code.
variant: obs_clip
env:
  clip_observations: true
