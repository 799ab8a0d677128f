# @package _global_
# Optuna search for the plain recipe: plain_cpg's search (same seeds, budget, objective, pruning,
# two trials side by side) plus the levers beyond the thesis: the action distribution, the
# learning-rate schedule, the fall penalty and only-positive rewards, heading observations.
#   python -m gaitlab --multirun hparams_search=plain_recipe
# Control at 500 Hz (action_repeat 1) is left out: at a fixed physics budget it is the slowest
# setting to train and the thesis setup's own row measures it.
defaults:
  - plain_cpg
  - _self_

experiment_name: hparams_search/plain_recipe

hydra:
  sweeper:
    study_name: plain_recipe
    storage: sqlite:///multirun/hparams_search/plain_recipe/study.db
    params:
      control.action_repeat: choice(2, 5, 10)
      ppo.n_steps: choice(2048, 4096, 8192, 16384)
      ppo.batch_size: choice(128, 512, 2048)
      ppo.distribution: choice(gaussian, squashed_gsde)
      ppo.lr_schedule: choice(constant, linear)
      env.reward.penalty: choice(time, none)
      env.reward.only_positive: choice(false, true)
      env.observe: choice("[]", "[yaw,lateral_offset]")
