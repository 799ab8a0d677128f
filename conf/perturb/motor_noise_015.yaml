# @package _global_
# Robustness evaluation: Gaussian noise of 0.15 rad on every motor target at each 2-ms step, cut at
# ±0.1 rad: std 0.081 rad after the cut, half of the draws on a bound. That is what PPO+CPG+mod's
# sampled residuals add under the code's mapping (0.2·clip(a, 0, 1) − 0.1) when the action std is
# 0.66-0.81, as in Table 4.7's runs after 5·10^6 steps (std 0.079-0.083 rad, a quarter on each
# bound). On a PPO+CPG policy it asks whether a residual policy's exploration alone breaks a gait.
eval:
  tag: motor_noise_015
  noise:
    motor_target_std_rad: 0.15
