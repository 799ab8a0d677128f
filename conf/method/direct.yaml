# PPO picks the 8 hip/knee targets directly (Table 4.1 "PPO"), within Table 3.4's ranges.
name: direct
hip_range_rad: [-1.0, 1.0]
knee_range_rad: [-1.7, 0.3]
# [-1, 1] rescaled onto the ranges: reproduces the thesis's failing baseline (2.97 m vs 2.85 m).
# action_mapping=clip is the thesis code's (the action is the target angle, so an untrained
# policy commands hip 0, knee 0: straight legs).
action_mapping: affine
