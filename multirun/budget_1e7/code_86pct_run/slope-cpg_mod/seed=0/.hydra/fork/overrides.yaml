- task=fork
- fork.source='multirun/ablation_slope/code_86pct_run/slope-cpg_mod/seed=0'
- 'fork.why=''the budget of the run the 86 % file names, 10^7 steps (RESULTS §3, S2):
  ablation_slope code_86pct_run seed 0 extended from its final model, its reward still
  rising at 5·10^6'''
- run_dir='multirun/budget_1e7/code_86pct_run/slope-cpg_mod/seed=0'
