# @package _global_
# Shipped policy: plain PPO+CPG+mod, the committed run below (its best model by training reward).
#   python -m gaitlab task=evaluate policy=plain_cpg_mod  # -> outputs/policies/plain_cpg_mod/
#   python -m gaitlab task=video policy=plain_cpg_mod     # -> outputs/policies/plain_cpg_mod/trial1-stochastic.mp4
# The best PPO+CPG+mod run so far: ablation round 1's seed 1 (text axes, 8 envs, 10^6 steps); its sampled
# policy walks best, 10/20 trials reach 10 m (RESULTS.md §1). Table 4.3's seed 0 reached 4/50.
run_dir: multirun/ablation_cpg/default/plain-cpg_mod/seed=1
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
