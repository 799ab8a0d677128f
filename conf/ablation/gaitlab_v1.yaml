# @package _global_
# Ablation row: every switch at gaitlab's first version (the committed runs before issue 10).
variant: gaitlab_v1
method:
  action_mapping: affine
  residual_mapping: centred
cpg:
  init_ranges: null
  phase_offsets_rad: [0.0, 1.5707963267948966, 3.141592653589793, 4.71238898038469]
env:
  clip_observations: true
  reward:
    angular_axes: [1.0, 1.0, 0.0]
train:
  n_envs: 32
