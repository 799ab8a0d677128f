# @package _global_
# Robustness evaluation: twice issue 13's IMU noise (0.1 rad, 0.4 rad/s).
eval:
  tag: imu_noise_x2
  noise:
    imu_angle_std_rad: 0.1
    imu_rate_std_radps: 0.4
