# @package _global_
# Robustness evaluation: Gaussian noise of 0.03 rad on every motor target at each 2-ms step, cut at
# the ±0.1 rad of PPO+CPG+mod's residuals.
eval:
  tag: motor_noise_003
  noise:
    motor_target_std_rad: 0.03
