# @package _global_
# Robustness evaluation: Gaussian noise of 0.08 rad on every motor target at each 2-ms step, cut at
# ±0.1 rad (std 0.065 rad after the cut).
eval:
  tag: motor_noise_008
  noise:
    motor_target_std_rad: 0.08
