hydra:
  run:
    dir: ${run_dir}
  sweep:
    dir: multirun/${experiment_name}
    subdir: trial_${digest:${hydra.job.override_dirname}}
  launcher:
    _target_: hydra_plugins.hydra_joblib_launcher.joblib_launcher.JoblibLauncher
    n_jobs: 2
    backend: null
    prefer: processes
    require: null
    verbose: 0
    timeout: null
    pre_dispatch: 2*n_jobs
    batch_size: auto
    temp_folder: null
    max_nbytes: null
    mmap_mode: r
  sweeper:
    sampler:
      _target_: optuna.samplers.TPESampler
      seed: 0
      consider_prior: true
      prior_weight: 1.0
      consider_magic_clip: true
      consider_endpoints: false
      n_startup_trials: 8
      n_ei_candidates: 24
      multivariate: false
      warn_independent_sampling: true
    _target_: hydra_plugins.hydra_optuna_sweeper.optuna_sweeper.OptunaSweeper
    direction: maximize
    storage: sqlite:///multirun/hparams_search/plain_recipe/study.db
    study_name: plain_recipe
    n_trials: 40
    n_jobs: 2
    max_failure_rate: 0.0
    search_space: null
    params:
      control.action_repeat: choice(2, 5, 10)
      train.n_envs: choice(1, 4, 8, 16)
      ppo.n_steps: choice(2048, 4096, 8192, 16384)
      ppo.batch_size: choice(128, 512, 2048)
      ppo.n_epochs: choice(5, 10, 20)
      ppo.learning_rate: tag(log, interval(0.00003, 0.001))
      ppo.gamma: choice(0.99, 0.995, 0.999)
      ppo.gae_lambda: choice(0.9, 0.95)
      ppo.clip_range: choice(0.1, 0.2, 0.4)
      ppo.log_std_init: interval(-2.0, 0.0)
      ppo.distribution: choice(gaussian, squashed_gsde)
      ppo.lr_schedule: choice(constant, linear)
      env.reward.penalty: choice(time, none)
      env.reward.only_positive: choice(false, true)
      env.observe: choice("[]", "[yaw,lateral_offset]")
    custom_search_space: null
  help:
    app_name: ${hydra.job.name}
    header: '${hydra.help.app_name} is powered by Hydra.

      '
    footer: 'Powered by Hydra (https://hydra.cc)

      Use --hydra-help to view Hydra specific help

      '
    template: '${hydra.help.header}

      == Configuration groups ==

      Compose your configuration from those groups (group=option)


      $APP_CONFIG_GROUPS


      == Config ==

      Override anything in the config (foo.bar=value)


      $CONFIG


      ${hydra.help.footer}

      '
  hydra_help:
    template: 'Hydra (${hydra.runtime.version})

      See https://hydra.cc for more info.


      == Flags ==

      $FLAGS_HELP


      == Configuration groups ==

      Compose your configuration from those groups (For example, append hydra/job_logging=disabled
      to command line)


      $HYDRA_CONFIG_GROUPS


      Use ''--cfg hydra'' to Show the Hydra config.

      '
    hydra_help: ???
  hydra_logging:
    version: 1
    formatters:
      simple:
        format: '[%(asctime)s][HYDRA] %(message)s'
    handlers:
      console:
        class: logging.StreamHandler
        formatter: simple
        stream: ext://sys.stdout
    root:
      level: INFO
      handlers:
      - console
    loggers:
      logging_example:
        level: DEBUG
    disable_existing_loggers: false
  job_logging:
    version: 1
    formatters:
      simple:
        format: '[%(asctime)s][%(name)s][%(levelname)s] - %(message)s'
    handlers:
      console:
        class: logging.StreamHandler
        formatter: simple
        stream: ext://sys.stdout
      file:
        class: logging.FileHandler
        formatter: simple
        filename: ${hydra.runtime.output_dir}/${hydra.job.name}.log
    root:
      level: INFO
      handlers:
      - console
      - file
    disable_existing_loggers: false
  env: {}
  mode: MULTIRUN
  searchpath: []
  callbacks:
    resume_study:
      _target_: gaitlab.search.ResumeStudy
      storage: ${hydra.sweeper.storage}
      study_name: ${hydra.sweeper.study_name}
  output_subdir: .hydra/${task}
  overrides:
    hydra:
    - hydra.mode=MULTIRUN
    task:
    - control.action_repeat=5
    - train.n_envs=1
    - ppo.n_steps=2048
    - ppo.batch_size=512
    - ppo.n_epochs=20
    - ppo.learning_rate=0.0006031231172810335
    - ppo.gamma=0.999
    - ppo.gae_lambda=0.95
    - ppo.clip_range=0.2
    - ppo.log_std_init=-0.41260459328515875
    - ppo.distribution=squashed_gsde
    - ppo.lr_schedule=constant
    - env.reward.penalty=none
    - env.reward.only_positive=False
    - env.observe=[yaw,lateral_offset]
    - hparams_search=plain_recipe
  job:
    name: gaitlab
    chdir: false
    override_dirname: control.action_repeat=5,env.observe=[yaw,lateral_offset],env.reward.only_positive=False,env.reward.penalty=none,ppo.batch_size=512,ppo.clip_range=0.2,ppo.distribution=squashed_gsde,ppo.gae_lambda=0.95,ppo.gamma=0.999,ppo.learning_rate=0.0006031231172810335,ppo.log_std_init=-0.41260459328515875,ppo.lr_schedule=constant,ppo.n_epochs=20,ppo.n_steps=2048,train.n_envs=1
    id: gaitlab_4
    num: 4
    config_name: config
    env_set: {}
    env_copy: []
    config:
      override_dirname:
        kv_sep: '='
        item_sep: ','
        exclude_keys:
        - hparams_search
  runtime:
    version: 1.3.8
    version_base: '1.3'
    cwd: /work/search_wt2
    config_sources:
    - path: hydra.conf
      schema: pkg
      provider: hydra
    - path: /work/search_wt2/conf
      schema: file
      provider: main
    - path: ''
      schema: structured
      provider: schema
    output_dir: /work/search_wt2/multirun/hparams_search/plain_recipe/trial_080bc2ead8
    choices:
      hparams_search: plain_recipe
      perturb: null
      policy: null
      experiment: null
      collect: default
      vae: default
      algo: ppo
      method: cpg
      env: plain
      ppo: plain
      hydra/env: default
      hydra/callbacks: null
      hydra/job_logging: default
      hydra/hydra_logging: default
      hydra/hydra_help: default
      hydra/help: default
      hydra/sweeper: optuna
      hydra/sweeper/sampler: tpe
      hydra/launcher: joblib
      hydra/output: default
  verbose: false
