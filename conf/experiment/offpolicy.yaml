# @package _global_
# Issue 14: SAC and TD3 in the thesis's pipeline, 10^6 timesteps per run, eight envs over the
# two worker processes (the global train.* defaults), so one run keeps both cores busy.
#   python -m gaitlab --multirun experiment=offpolicy                                   # plain cpg_mod, seeds 0, 1
#   python -m gaitlab --multirun experiment=offpolicy method=direct seed=0              # plain direct
#   python -m gaitlab --multirun experiment=offpolicy env=slope ppo=slope_small seed=0  # slope cpg_mod, vision on
# The env and ppo groups decide which thesis table a run sits beside in analysis (ppo=slope_small:
# Table 4.7's PPO rows; SAC and TD3 read none of its values). Results land in multirun/offpolicy/.
defaults:
  - override /env: plain
  - override /method: cpg_mod

experiment_name: offpolicy
train:
  total_timesteps: 1000000
hydra:
  sweeper:
    params:
      algo: sac,td3
      seed: 0,1
