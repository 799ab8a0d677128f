# @package _global_
# Ablation row, beyond the thesis: Eq 3.3's early-termination penalty five times larger
# (-5000 + 5000 t/t_max instead of -1000 + 1000 t/t_max). Table 4.3's seed 0 runs lunged and
# fell after ~1.6 s for 3,000-5,000 reward, a fall costing only ~840 (RESULTS.md §2); here the
# same fall costs ~4,200, about what the lunge earns.
variant: fall_penalty_x5
env:
  reward:
    penalty_scale: 5000.0
