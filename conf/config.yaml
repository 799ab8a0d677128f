# gaitlab: primary config. Values live in the groups; the schema (gaitlab/config.py)
# types every key, so a typo or a wrong type fails before anything runs.
defaults:
  - gaitlab_schema
  - env: plain
  - method: cpg
  - _self_

task: rollout
seed: 0

hydra:
  job:
    name: gaitlab
    chdir: false
  run:
    dir: outputs/${env.name}-${method.name}/seed=${seed}
  sweep:
    dir: multirun/default
    subdir: ${env.name}-${method.name}/seed=${seed}
