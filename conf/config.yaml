# gaitlab: primary config. Values live in the groups; the schema (gaitlab/config/)
# types every key, so a typo or a wrong type fails before anything runs.
defaults:
  - gaitlab_schema
  - env: plain
  - method: cpg
  - ppo: ${env}          # Table 4.2 on plain, Table 4.4 on slope
  - algo: ppo            # ppo (the thesis) | sac | td3 (extensions, conf/algo/)
  - vae: default         # vision: Table 3.1 VAE, Table 3.2 hyperparameters
  - collect: default     # vision: task=collect image dataset
  - recipe: thesis       # the training recipe (conf/recipe/): thesis = the thesis code's setup
  - _self_
  - experiment: null     # a thesis-table preset: experiment=table_4_3 | table_4_5 | table_4_7 | smoke
  - policy: null         # a shipped policy (conf/policy/): task=evaluate|video policy=plain_cpg_mod
  - perturb: null        # a robustness evaluation (conf/perturb/): task=evaluate perturb=imu_noise
  - hparams_search: null # a hyperparameter search (conf/hparams_search/): --multirun hparams_search=plain_cpg

task: train              # train (then evaluate) | evaluate | rollout | bench | collect | vae | probe | video | fork
seed: 0
experiment_name: default
run_dir: outputs/${env.name}-${method.name}${algo.dir_suffix}/seed=${seed}
overwrite: false

hydra:
  job:
    name: gaitlab
    chdir: false
  output_subdir: .hydra/${task}
  run:
    dir: ${run_dir}
  sweep:
    dir: multirun/${experiment_name}
    subdir: ${env.name}-${method.name}${algo.dir_suffix}/seed=${seed}
