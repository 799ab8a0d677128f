- method=cpg_mod
- seed=0
- experiment=table_4_7_code_env
- task=fork
- fork.adopt=True
- fork.source='multirun/ablation_slope/code_env_slope/slope-cpg_mod/seed=0'
- 'fork.why=''Table 4.7 in the code env, PPO+CPG+mod seed 0: ablation_slope code_env_slope
  seed 0 is this preset run (same training config); evaluated again with the preset
  50 trials'''
