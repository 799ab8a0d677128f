# @package _global_
# Round 1's row for the thesis code's angular axes, |roll rate| + |yaw rate| (the text says roll +
# pitch). The code's axes are the default since round 2, so this row equals `default` there;
# it stays so the round-1 runs under multirun/ablation_cpg/angular_code/ reproduce.
variant: angular_code
env:
  reward:
    angular_axes: [1.0, 0.0, 1.0]
