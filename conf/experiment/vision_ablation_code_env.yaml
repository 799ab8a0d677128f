# @package _global_
# Issue 11's vision ablation in the thesis code's slope env: table_4_7_code_env's PPO+CPG+mod
# without the VAE latent (env.vision=false), seeds 0, 1, 2. With gaitlab's slope defaults both the
# seeing and the blind policy reach no goal, so only this env can say whether vision buys success.
#   python -m gaitlab --multirun experiment=vision_ablation_code_env train.update_threads=1
# Runs land in multirun/vision_ablation_code_env/; analysis puts them in Table 4.7 as a row of their own.
defaults:
  - vision_ablation
  - /ablation: code_env_slope
  - _self_

experiment_name: vision_ablation_code_env
env:
  vision: false
