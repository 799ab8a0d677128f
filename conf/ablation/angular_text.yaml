# @package _global_
# Ablation row: the thesis text's angular penalty, |roll rate| + |pitch rate|, instead of the
# code's |roll rate| + |yaw rate| (the default since round 2; RESULTS.md §1).
variant: angular_text
env:
  reward:
    angular_axes: [1.0, 1.0, 0.0]
