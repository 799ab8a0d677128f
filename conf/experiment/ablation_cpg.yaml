# @package _global_
# Issue 10's ablation: which difference from the thesis code keeps PPO+CPG from learning?
# Plain env, Table 4.2 hyperparameters, 10^6 timesteps; each `ablation=` row changes one
# switch from the defaults (conf/ablation/*.yaml says which).
#   python -m gaitlab --multirun experiment=ablation_cpg                      # the whole grid
#   python -m gaitlab --multirun experiment=ablation_cpg ablation=mapping_affine method=cpg seed=0
# Runs land in multirun/ablation_cpg_r2/<variant>/plain-<method>/seed=<seed>/;
# python analysis/make_tables.py writes the ablation table, make_figures.py its curves.
defaults:
  - /ablation: default
  - override /env: plain
  - override /ppo: plain

# Round 2 (the code's angular axes as default) writes to multirun/ablation_cpg_r2/; round 1's
# runs (the text's axes as default) stay under multirun/ablation_cpg/ with their own table.
experiment_name: ablation_cpg_r2
train:
  total_timesteps: 1000000
eval:
  episodes: 20
  extra_policies: [stochastic, expected]
hydra:
  sweep:
    subdir: ${variant}/${env.name}-${method.name}/seed=${seed}
  sweeper:
    params:
      ablation: default,angular_text,n_envs_1
      method: cpg,cpg_mod
      seed: 0,1,2
