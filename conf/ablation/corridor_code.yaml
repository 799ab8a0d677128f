# @package _global_
# Ablation row: the thesis code's plain cpg_mod env ended episodes 0.5 m sideways of the start
# line; the thesis text (and gaitlab's default) has no lateral limit on plain.
variant: corridor_code
env:
  corridor_half_width_m: 0.5
