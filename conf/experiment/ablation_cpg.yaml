# @package _global_
# Issue 10's ablation: which difference from the thesis code keeps PPO+CPG from learning?
# Plain env, Table 4.2 hyperparameters, 10^6 timesteps; each `ablation=` row changes one
# switch from the defaults (conf/ablation/*.yaml says which).
#   python -m gaitlab --multirun experiment=ablation_cpg                      # the whole grid
#   python -m gaitlab --multirun experiment=ablation_cpg ablation=mapping_affine method=cpg seed=0
# Runs land in multirun/ablation_cpg_r2/<variant>/plain-<method>/seed=<seed>/;
# python analysis/make_tables.py writes the ablation table, make_figures.py its curves.
defaults:
  - _self_
  - /ablation: default  # after _self_: a row's train.* beats the one-env baseline below
  - override /env: plain
  - override /ppo: plain

# Round 2 writes to multirun/ablation_cpg_r2/. Its baseline is Table 4.3's setup: the code's
# angular axes and one env (DummyVecEnv), as the thesis code trained. Round 1's runs (text axes,
# 8 envs as baseline) stay under multirun/ablation_cpg/ with their own table.
experiment_name: ablation_cpg_r2
train:
  total_timesteps: 1000000
  n_envs: 1
  vec_env: dummy
  n_workers: 1
eval:
  episodes: 20
  extra_policies: [stochastic, expected]
hydra:
  sweep:
    subdir: ${variant}/${env.name}-${method.name}${algo.dir_suffix}/seed=${seed}
  sweeper:
    params:
      ablation: default,angular_text,n_envs_8
      method: cpg,cpg_mod
      seed: 0,1,2
