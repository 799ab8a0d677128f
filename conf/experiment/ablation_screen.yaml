# @package _global_
# A cheap screen of which setups escape the lunge basin (RESULTS.md §2): ablation round 2's
# baseline (Table 4.3's setup, one env) cut to 5·10^5 steps over many seeds. By then every
# run of the thesis code's own env had passed 3,700 mean training reward and every gaitlab run
# that later walked had passed 10,000, while the runs that never walked sat below 1,500.
# Evaluation is light (10 trials, the expected action): the training curve is the measurement.
#   python -m gaitlab --multirun experiment=ablation_screen hydra/launcher=joblib hydra.launcher.n_jobs=2
defaults:
  - ablation_cpg
  - _self_

experiment_name: ablation_screen
train:
  total_timesteps: 500000
eval:
  episodes: 10
  deterministic: false
  extra_policies: [expected]
hydra:
  sweeper:
    params:
      ablation: default,start_stand,fall_penalty_x5,code_start
      method: cpg
      seed: 10,11,12,13,14,15
