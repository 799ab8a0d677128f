# @package _global_
# Optuna search for the slope recipe: PPO+CPG+mod with vision on the thesis's ramp path, on the
# plain recipe's search (seeds 1000-1002, lower quartile of mean final x, pruning, two trials side
# by side) plus what the ramps may need: a terrain curriculum, heading cost and observations, the
# angular-rate frame and the residuals' start.
#   python -m gaitlab --multirun hparams_search=slope_recipe
# Evaluation always walks the thesis's path (5-10 degree ramps), whatever the curriculum.
defaults:
  - plain_recipe
  - override /env: slope
  - override /method: cpg_mod
  - override /ppo: slope
  - _self_

experiment_name: hparams_search/slope_recipe
env:
  vision: true
search:
  physics_steps: 1000000

hydra:
  sweeper:
    study_name: slope_recipe
    storage: sqlite:///multirun/hparams_search/slope_recipe/study.db
    params:
      env.terrain.curriculum_levels: choice(0, 5, 10)
      env.reward.terms.heading: choice(0.0, 0.5, 2.0)
      env.angular_rate_frame: choice(body, world)
      ppo.residual_std_init: choice(null, 0.3)
      ppo.distribution: choice(gaussian)  # the residual start sets the Gaussian's std
      env.latent_every_steps: choice(10, 50)
