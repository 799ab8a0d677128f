# @package _global_
# Screen row (experiment=ablation_slope_screen): code_env_slope without the VAE latent, the
# screen-budget form of experiment=vision_ablation_code_env (whose seed-0 run stands in for this
# row's seed 0, cut to the budget). Blind runs are about 1.4x faster (no rendering), so the
# screen measures on more seeds whether the latent decides if a seed leaves the fall basin.
#   python -m gaitlab --multirun experiment=ablation_slope_screen ablation=code_env_slope_blind seed=1
# A screen run can be carried on to 5e6 steps as a vision_ablation_code_env run with
#   python -m gaitlab --multirun experiment=vision_ablation_code_env seed=1 task=fork fork.adopt=true \
#     fork.source='<run>' fork.why='<why>'   (then the experiment's training command resumes it)
defaults:
  - code_env_slope
  - _self_

variant: code_env_slope_blind
env:
  vision: false
