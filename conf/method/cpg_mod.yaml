# PPO picks the 7 CPG parameters plus 8 motor residuals (Table 4.1 "PPO+CPG+mod").
name: cpg_mod
residual_rad: 0.1
# The thesis code's semantics (DESIGN §4.9): CPG entries as in method=cpg; residual entries
# a in [0, 1] -> -0.1 + 0.2 a rad. affine / centred restore gaitlab's [-1, 1] versions.
action_mapping: clip
residual_mapping: code
