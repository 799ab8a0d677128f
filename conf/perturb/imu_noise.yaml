# @package _global_
# Robustness evaluation: IMU noise of issue 13's target, 0.05 rad on roll/pitch, 0.2 rad/s on the rates.
eval:
  tag: imu_noise
  noise:
    imu_angle_std_rad: 0.05
    imu_rate_std_radps: 0.2
