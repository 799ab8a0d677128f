# @package _global_
# Optuna search for plain PPO+CPG over the switches gaitlab has (control rate, env count, PPO values,
# the action distribution's starting std): python -m gaitlab --multirun hparams_search=plain_cpg
# Each trial trains search.seeds (search seeds only, disjoint from reporting seeds 100-109) for
# search.physics_steps physics steps and scores the lower quartile over seeds of the deterministic
# policy's mean final x on search.episodes trials. Two trials train side by side, one core each
# (joblib n_jobs=2, one-process training and evaluation). The study lives in SQLite beside its runs,
# so the same command resumes it; trials a killed sweep left running are trained again.
defaults:
  - override /env: plain
  - override /method: cpg
  - override /hydra/sweeper: optuna
  - override /hydra/sweeper/sampler: tpe
  - override /hydra/launcher: joblib

task: search
experiment_name: hparams_search/plain_cpg
train:
  vec_env: dummy        # one core per trial
  update_threads: 1
  progress_bar: false
  checkpoint_every: 100000
eval:
  n_workers: 1
search:
  seeds: [1000, 1001, 1002]
  physics_steps: 500000
  episodes: 10
  quantile: 0.25
  study_name: ${hydra:sweeper.study_name}
  storage: ${hydra:sweeper.storage}

hydra:
  sweep:
    dir: multirun/${experiment_name}
    subdir: trial_${digest:${hydra.job.override_dirname}}  # .hydra/overrides.yaml names the setting
  job:
    config:
      override_dirname:
        exclude_keys: [hparams_search]
  launcher:
    n_jobs: 2
  callbacks:
    resume_study:
      _target_: gaitlab.search.ResumeStudy
      storage: ${hydra.sweeper.storage}
      study_name: ${hydra.sweeper.study_name}
  sweeper:
    direction: maximize
    study_name: plain_cpg
    storage: sqlite:///multirun/hparams_search/plain_cpg/study.db
    n_trials: 40
    n_jobs: 2
    sampler:
      seed: 0
      n_startup_trials: 8
    params:
      control.action_repeat: choice(1, 2, 5, 10)
      train.n_envs: choice(1, 4, 8, 16)
      ppo.n_steps: choice(4096, 8192, 16384)
      ppo.batch_size: choice(256, 1024, 4096)
      ppo.n_epochs: choice(5, 10, 20)
      ppo.learning_rate: tag(log, interval(0.00003, 0.001))
      ppo.gamma: choice(0.99, 0.995, 0.999)
      ppo.gae_lambda: choice(0.9, 0.95)
      ppo.clip_range: choice(0.1, 0.2, 0.4)
      ppo.log_std_init: interval(-2.0, 0.0)
