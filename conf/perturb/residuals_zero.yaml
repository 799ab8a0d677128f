# @package _global_
# PPO+CPG+mod at test time without its residuals: the policy's 7 CPG parameters alone drive the legs
# (its 8 residual entries replaced by the ones that command 0 rad). cpg_mod runs only. Does the gait
# the policy learned walk without them, or do the residuals carry it?
eval:
  tag: residuals_zero
  residuals: zero
