- method=cpg_mod
- seed=2
- experiment=table_4_7_code_env
- task=fork
- fork.adopt=True
- fork.source='multirun/ablation_slope_screen/code_env_slope/slope-cpg_mod/seed=2'
- fork.why='the slope screen run of the code env bundle, seed 2, learned by 1.5e6
  steps; extended to the preset budget'
