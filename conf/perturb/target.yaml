# @package _global_
# Robustness evaluation: issue 13's target condition, IMU noise 0.05 rad / 0.2 rad/s with friction U(0.4, 1.0).
eval:
  tag: target
  noise:
    imu_angle_std_rad: 0.05
    imu_rate_std_radps: 0.2
  randomize:
    friction: [0.4, 1.0]
