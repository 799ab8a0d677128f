# @package _global_
# Training perturbations of the robustness study (experiment=robust_plain, robust_slope): IMU noise at the
# robustness target's level (0.05 rad / 0.2 rad/s), small joint noise and a drifting IMU bias;
# per-episode randomisation around the thesis's nominal robot (friction 0.5, 25.6 kg).
env:
  noise:
    imu_angle_std_rad: 0.05
    imu_rate_std_radps: 0.2
    joint_angle_std_rad: 0.01
    imu_bias_std_rad: 0.02
  randomize:
    friction: [0.4, 1.0]
    base_mass_scale: [0.9, 1.1]
    payload_kg: [0.0, 3.0]
    motor_strength_scale: [0.8, 1.0]
    latency_steps: [0, 2]
