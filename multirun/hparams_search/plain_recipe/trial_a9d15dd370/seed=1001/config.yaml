task: train
seed: 1001
env:
  name: plain
  goal_m: 10.0
  time_limit_s: 10.0
  eval_time_limit_s: 40.0
  max_tilt_rad: 0.5
  max_backward_m: 0.5
  corridor_half_width_m: null
  max_base_speed_mps: 20.0
  random_cpg_init: true
  clip_observations: false
  time_limit_terminal: false
  start_pose: pattern
  angular_rate_frame: body
  observe: []
  vision: false
  latent_dim: 16
  latent_every_steps: 50
  terrain:
    lateral_friction: null
    start_pad_m: 2.0
    segment_lengths_m:
    - 2.0
    - 3.0
    - 4.0
    ramp_pitch_deg:
    - 5.0
    - 10.0
    path_width_m: 2.0
    path_length_m: 16.0
    thickness_m: 0.1
    coloring: by_kind
  reward:
    terms:
      progress: 10.0
      angular: 1.0
      energy: 0.0
      action_rate: 0.0
      velocity_tracking: 0.0
    angular_axes:
    - 1.0
    - 0.0
    - 1.0
    falling_pitch_rate_radps: 2.0
    penalty: none
    penalty_scale: 1000.0
    v_max_mps: null
    tracking_velocity_mps: 1.0
    tracking_sigma: 0.25
    only_positive: false
    progress_weight: 10.0
    angular_weights:
    - 1.0
    - 0.0
    - 1.0
    energy_weight: 0.0
  camera:
    width_px: 128
    height_px: 128
    fov_deg: 90.0
    near_m: 0.1
    far_m: 30.0
    forward_offset_m: 0.2
    up_offset_m: 0.0
  noise:
    imu_angle_std_rad: 0.0
    imu_rate_std_radps: 0.0
    joint_angle_std_rad: 0.0
    imu_bias_std_rad: 0.0
    imu_bias_tau_s: 5.0
    motor_target_std_rad: 0.0
    motor_target_clip_rad: 0.1
  randomize:
    friction: null
    base_mass_scale: null
    payload_kg: null
    payload_offset_m: 0.1
    motor_strength_scale: null
    position_gain: null
    latency_steps: null
    ramp_pitch_deg: null
  push:
    impulse_ns: 0.0
    duration_s: 0.1
    time_s:
    - 2.0
    - 6.0
    direction_deg: 90.0
method:
  name: cpg
  residual_rad: 0.1
  action_mapping: clip
  residual_mapping: code
  hip_range_rad:
  - -1.0
  - 1.0
  knee_range_rad:
  - -1.7
  - 0.3
cpg:
  gamma: 10.0
  freq_range:
  - 1.5
  - 4.0
  duty_range:
  - 0.5
  - 0.95
  phase_offsets_rad:
  - 0.0
  - 4.71238898038469
  - 3.141592653589793
  - 1.5707963267948966
  init_ranges:
  - - 1.5
    - 5.0
  - - 0.1
    - 0.5
  - - 0.01
    - 0.2
  - - 0.3
    - 0.7
  - - 0.3
    - 0.7
  - - 0.0
    - 0.0
  - - 0.7
    - 0.7
  knee_phase_shift_rad: 0.0
  hip_direction: -1.0
  knee_direction: -1.0
  rollout_params:
    f: 4.0
    A_h: 0.2
    A_st: 0.05
    A_sw: 0.3
    d: 0.75
    o_h: 0.0
    o_k: 0.7
sim:
  frequency_hz: 500
  solver_iterations: 50
  self_collision: true
  motor_max_force_nm: 30.0
  gravity_mps2: 9.81
  lores_meshes: false
  hold_abduction: true
control:
  action_repeat: 2
ppo:
  name: plain
  n_steps: 8192
  batch_size: 512
  learning_rate: 0.00031153463513382485
  total_timesteps: 10000000
  activation_fn: tanh
  actor_arch:
  - 200
  - 200
  critic_arch:
  - 200
  - 200
  n_epochs: 10
  gamma: 0.995
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  log_std_init: -0.6443669264075398
  residual_std_init: null
  distribution: squashed_gsde
  sde_sample_freq: -1
  lr_schedule: constant
  target_kl: null
algo:
  name: ppo
  dir_suffix: ''
  learning_rate: 0.00073
  buffer_size: 300000
  batch_size: 256
  learning_starts: 10000
  tau: 0.02
  gamma: 0.99
  train_freq: 8
  gradient_steps: 64
  transitions_per_gradient_step: 1
  net_arch:
  - 400
  - 300
  ent_coef: auto
  use_sde: true
  log_std_init: -3.0
  action_noise_std: 0.1
  policy_delay: 2
  target_policy_noise: 0.2
  target_noise_clip: 0.5
train:
  total_timesteps: 245760
  n_envs: 16
  vec_env: dummy
  n_workers: 2
  checkpoint_every: 100000
  normalize_obs: true
  normalize_reward: true
  progress_bar: false
  torch_threads: 1
  update_threads: 1
  worker_spin_ms: 5.0
  save_best: true
  video_every: null
  video_seconds: 5.0
  video_fps: 15
  video_width_px: 320
  video_height_px: 180
eval:
  episodes: 10
  deterministic: true
  extra_policies: []
  model: best
  normalizer: own
  seed_base: 1000000
  time_limit_s: null
  ignore_corridor: false
  n_workers: 1
  noise:
    imu_angle_std_rad: 0.0
    imu_rate_std_radps: 0.0
    joint_angle_std_rad: 0.0
    imu_bias_std_rad: 0.0
    imu_bias_tau_s: 5.0
    motor_target_std_rad: 0.0
    motor_target_clip_rad: 0.1
  randomize:
    friction: null
    base_mass_scale: null
    payload_kg: null
    payload_offset_m: 0.1
    motor_strength_scale: null
    position_gain: null
    latency_steps: null
    ramp_pitch_deg: null
  push:
    impulse_ns: 0.0
    duration_s: 0.1
    time_s:
    - 2.0
    - 6.0
    direction_deg: 90.0
  inherit_perturbations: true
  tag: null
  out_dir: null
  latent: live
  residuals: policy
rollout:
  time_limit_s: null
bench:
  steps: 3000
  repeats: 3
  train_timesteps: 32768
  train_settings:
  - 1/dummy/1
  - 8/dummy/1
  - 8/subproc/2
  - 16/subproc/2
  - 32/subproc/2
  algos:
  - ppo
  - sac
  - td3
fork:
  source: null
  why: ''
  adopt: false
video:
  trial: 0
  format: mp4
  fps: 30
  width_px: 640
  height_px: 360
  policy: deterministic
  out: null
  max_seconds: null
  distance_m: 1.8
  yaw_deg: 40.0
  pitch_deg: 20.0
  fov_deg: 60.0
  overlay: true
  progress_bar: true
experiment_name: hparams_search/plain_recipe
variant: default
run_dir: /work/search_wt2/multirun/hparams_search/plain_recipe/trial_a9d15dd370/seed=1001
overwrite: false
collect:
  mode: auto
  images: 512
  images_per_path: 16
  out_dir: data/vae_images
  x_range_m:
  - -0.5
  - 10.5
  lateral_m: 0.9
  base_height_m:
  - 0.4
  - 0.5
  yaw_deg: 25.0
  pitch_jitter_deg: 4.0
  roll_jitter_deg: 4.0
  lookahead_m: 1.0
  progress_bar: true
vae:
  name: default
  checkpoint: models/vae/encoder.pt
  data_dir: data/vae_images
  out_dir: outputs/vae/default/seed=0
  export_dir: null
  latent_dim: 16
  output_activation: tanh
  leaky_relu_slope: 0.01
  train_images: 448
  val_images: 64
  hflip_p: 0.5
  vflip_p: 0.5
  lr: 0.005
  batch_size: 16
  kld_weight: 0.00025
  epochs: 300
  grid_images: 8
  seed_offset: 0
  torch_threads: 1
  progress_bar: true
search:
  seeds:
  - 1000
  - 1001
  - 1002
  physics_steps: 500000
  episodes: 10
  quantile: 0.25
  study_name: plain_recipe
  storage: sqlite:///multirun/hparams_search/plain_recipe/study.db
