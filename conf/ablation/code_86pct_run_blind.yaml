# @package _global_
# Ablation row (slope): row code_86pct_run without the VAE latent (env.vision=false), the vision
# ablation of issue 11 on the one slope setup that walks here (RESULTS.md §3): does the latent buy
# success over the blind policy when the policy has a gait at all?
defaults:
  - code_86pct_run
  - _self_

variant: code_86pct_run_blind
env:
  vision: false
