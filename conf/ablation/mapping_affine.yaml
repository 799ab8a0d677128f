# @package _global_
# Ablation row: gaitlab's first action mapping ([-1, 1] rescaled onto Table 3.5; an untrained
# policy commands mid-range parameters) instead of the thesis code's clipped Box.
variant: mapping_affine
method:
  action_mapping: affine
