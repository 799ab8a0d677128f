# PPO picks the 7 CPG parameters (Table 4.1 "PPO+CPG"), smoothed by Eq 3.2.
name: cpg
# The thesis code's semantics (DESIGN §4.9): the action is the parameter, inside a Box with
# Table 3.5's bounds (f as a fraction of cpg.freq_range); an untrained policy commands the low
# corner and explores upward. action_mapping=affine restores gaitlab's [-1, 1] rescaling.
action_mapping: clip
