# @package _global_
# Ablation row: start gaits drawn uniformly over Table 3.5 instead of the thesis code's ranges.
variant: init_table
cpg:
  init_ranges: null
