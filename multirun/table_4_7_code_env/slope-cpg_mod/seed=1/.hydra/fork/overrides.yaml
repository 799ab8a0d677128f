- method=cpg_mod
- seed=1
- experiment=table_4_7_code_env
- task=fork
- fork.adopt=True
- fork.source='multirun/ablation_slope_screen/code_env_slope/slope-cpg_mod/seed=1'
- fork.why='seeds 0-2 of the preset all go into Table 4.7 (seed 1 did not learn by
  1.5e6 steps in the slope screen); extended to the preset budget'
