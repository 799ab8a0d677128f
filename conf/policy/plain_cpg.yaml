# @package _global_
# Shipped policy: plain PPO+CPG, the committed run below (its best model by training reward).
#   python -m gaitlab task=evaluate policy=plain_cpg      # -> outputs/policies/plain_cpg/
#   python -m gaitlab task=video policy=plain_cpg         # -> outputs/policies/plain_cpg/trial3-expected.mp4
# The expected clipped action is the policy that walks for this run (RESULTS.md).
run_dir: multirun/ablation_cpg/default/plain-cpg/seed=0
eval:
  deterministic: true
  extra_policies: [stochastic, expected]
  out_dir: outputs/policies/plain_cpg
video:
  policy: expected
  trial: 3             # a trial that reaches the goal (eval_expected/trials.csv)
  max_seconds: 8       # a quick look (under a minute on 2 cores); null plays the whole trial
  fps: 15
  width_px: 400
  height_px: 224
  out: outputs/policies/plain_cpg/trial${video.trial}-${video.policy}.${video.format}
hydra:
  run:
    dir: outputs/policies/plain_cpg    # Hydra's own .hydra/ files too: the committed run stays untouched
