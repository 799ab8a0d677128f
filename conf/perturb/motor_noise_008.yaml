# @package _global_
# Robustness evaluation: Gaussian noise of 0.08 rad on every motor target at each 2-ms step, cut at
# ±0.1 rad (std 0.065 rad after the cut): about what PPO+CPG+mod's sampled residuals add when their
# action std is 0.7, as in Table 4.7's runs after 5·10^6 steps. On a PPO+CPG policy it asks whether a
# residual policy's exploration alone breaks a gait that walks.
eval:
  tag: motor_noise_008
  noise:
    motor_target_std_rad: 0.08
