# Plain environment (thesis §3.3.1, Table 4.2): flat floor, 10 s episodes (5000 steps).
name: plain
goal_m: 10.0
time_limit_s: 10.0
eval_time_limit_s: 40.0
max_tilt_rad: 0.5
max_backward_m: 0.5
corridor_half_width_m: null
random_cpg_init: true
vision: false
terrain:
  lateral_friction: null
reward:
  terms:                           # term -> weight (gaitlab.envs.rewards); terms not named keep the schema's (extensions: 0)
    progress: 10.0                 # 10 x forward velocity (Eq 3.3)
    angular: 1.0                   # -(angular_axes . |roll, pitch, yaw rates|)
  angular_axes: [1.0, 0.0, 1.0]    # |roll rate| + |yaw rate|: the thesis code's (the text says roll + pitch); RESULTS.md §1
  falling_pitch_rate_radps: 2.0
  penalty: time
