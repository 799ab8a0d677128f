# @package _global_
# Ablation row: the thesis code's angular penalty axes, |roll rate| + |yaw rate|, instead of the
# text's |roll rate| + |pitch rate|.
variant: angular_code
env:
  reward:
    angular_weights: [1.0, 0.0, 1.0]
