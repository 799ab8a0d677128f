# Slope environment (thesis §3.3.3): 2 m wide path of alternating ramps (5-10 deg uphill)
# and platforms (2, 3 or 4 m), friction 0.5; leaving the path sideways ends the episode.
name: slope
goal_m: 10.0
time_limit_s: 20.0
eval_time_limit_s: 40.0
max_tilt_rad: 0.5
max_backward_m: 0.5
corridor_half_width_m: 1.0
random_cpg_init: true
vision: true    # the frozen VAE encoder's mu (vae.checkpoint) as the last 16 observations (Table 4.1)
latent_dim: 16
latent_every_steps: 50
terrain:
  lateral_friction: 0.5
  start_pad_m: 2.0
  segment_lengths_m: [2.0, 3.0, 4.0]
  ramp_pitch_deg: [5.0, 10.0]
  path_width_m: 2.0
  path_length_m: 16.0
reward:
  terms:                           # term -> weight (gaitlab.envs.rewards); terms not named keep the schema's (extensions: 0)
    progress: 10.0                 # 10 x forward velocity (Eq 3.3)
    angular: 1.0                   # -(angular_axes . |roll, pitch, yaw rates|)
  angular_axes: [1.0, 0.0, 1.0]    # |roll rate| + |yaw rate|: the thesis code's (the text says roll + pitch); RESULTS.md §1
  falling_pitch_rate_radps: 2.5
  penalty: time
