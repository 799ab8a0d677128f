# @package _global_
# Ablation row (cpg_mod): residuals a in [-1, 1] -> 0.1 a (zero action adds nothing) instead of
# the thesis code's a in [0, 1] -> -0.1 + 0.2 a.
variant: residual_centred
method:
  residual_mapping: centred
