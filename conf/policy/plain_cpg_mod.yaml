# @package _global_
# Shipped policy: plain PPO+CPG+mod, the committed run below (its best model by training reward).
#   python -m gaitlab task=evaluate policy=plain_cpg_mod  # -> outputs/policies/plain_cpg_mod/
#   python -m gaitlab task=video policy=plain_cpg_mod     # -> outputs/policies/plain_cpg_mod/trial0-stochastic.mp4
# The sampled policy is the one that walks best for this run (RESULTS.md).
run_dir: multirun/ablation_cpg/default/plain-cpg_mod/seed=0
eval:
  deterministic: false
  extra_policies: [deterministic, expected]
  out_dir: outputs/policies/plain_cpg_mod
video:
  policy: stochastic
  max_seconds: 8       # a quick look (under a minute on 2 cores); null plays the whole trial
  fps: 15
  width_px: 400
  height_px: 224
  out: outputs/policies/plain_cpg_mod/trial${video.trial}-${video.policy}.${video.format}
hydra:
  run:
    dir: outputs/policies/plain_cpg_mod    # Hydra's own .hydra/ files too: the committed run stays untouched
