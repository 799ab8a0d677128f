# @package _global_
# Shipped policy: plain PPO+CPG, the committed run below (its best model by training reward):
# the thesis code's setup (roll + yaw penalty, one env), 10^6 steps, seed 0.
#   python -m gaitlab task=evaluate policy=plain_cpg      # -> outputs/policies/plain_cpg/
#   python -m gaitlab task=video policy=plain_cpg         # -> outputs/policies/plain_cpg/trial3-deterministic.mp4
# Its deterministic policy walks: 19/20 trials reach 10 m (RESULTS.md §1, round 2).
run_dir: multirun/ablation_cpg/code_reward_n1/plain-cpg/seed=0
eval:
  deterministic: true
  extra_policies: [stochastic, expected]
  out_dir: outputs/policies/plain_cpg
video:
  policy: deterministic
  trial: 3             # a trial that reaches the goal (eval/trials.csv)
  max_seconds: 8       # a quick look (under a minute on 2 cores); null plays the whole trial
  fps: 15
  width_px: 400
  height_px: 224
  out: outputs/policies/plain_cpg/trial${video.trial}-${video.policy}.${video.format}
hydra:
  run:
    dir: outputs/policies/plain_cpg    # Hydra's own .hydra/ files too: the committed run stays untouched
