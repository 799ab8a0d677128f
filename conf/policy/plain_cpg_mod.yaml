# @package _global_
# Shipped policy: plain PPO+CPG+mod, the committed run below (its best model by training reward).
#   python -m gaitlab task=evaluate policy=plain_cpg_mod  # -> outputs/policies/plain_cpg_mod/
#   python -m gaitlab task=video policy=plain_cpg_mod     # -> outputs/policies/plain_cpg_mod/trial1-stochastic.mp4
# The best PPO+CPG+mod run so far: Table 4.3's seed 3 (the thesis code's setup, one env, 3·10^6 steps).
# Of 50 trials its sampled policy reaches 10 m in 48 (96 %), its expected one in 50, its deterministic
# one in 41 (RESULTS.md §2; thesis: 78 %). It drifts: its sampled trials end 3.9 m to the right on average.
run_dir: multirun/table_4_3/plain-cpg_mod/seed=3
eval:
  deterministic: false
  extra_policies: [deterministic, expected]
  out_dir: outputs/policies/plain_cpg_mod
video:
  policy: stochastic
  trial: 1            # a trial that reaches the goal (eval_stochastic/trials.csv)
  max_seconds: 8       # a quick look (under a minute on 2 cores); null plays the whole trial
  fps: 15
  width_px: 400
  height_px: 224
  out: outputs/policies/plain_cpg_mod/trial${video.trial}-${video.policy}.${video.format}
hydra:
  run:
    dir: outputs/policies/plain_cpg_mod    # Hydra's own .hydra/ files too: the committed run stays untouched
