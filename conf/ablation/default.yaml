# @package _global_
# Ablation row: the defaults (the thesis code's semantics, DESIGN §4.9, §4.13).
variant: default
