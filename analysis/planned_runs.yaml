# The runs the open issues ask for, one entry per grid (every combination of its lists is a cell).
# `python analysis/make_tables.py` writes analysis/out/run_status.md from it: for each cell the run
# directory under multirun/ whose config matches (experiment_name, env.name, method.name,
# algo.name, seed), how far it trained, what its evaluation gave, and the hours of training left at
# the speed measured for such runs here. Keys: issue, title, experiment, env, method, algo (default
# ppo), seed, variant (optional: the ablation row, config.yaml's `variant`; without it any row
# matches); env, method, algo, seed and variant take a value or a list.

- issue: 11
  title: Table 4.7 (Table 4.6 values, vision, 5e6 steps)
  experiment: table_4_7
  env: slope
  method: [cpg, cpg_mod]
  seed: [0, 1, 2]
- issue: 11
  title: Table 4.7 (Table 4.6 values, vision, 5e6 steps)
  experiment: table_4_7
  env: slope
  method: direct
  seed: 0
- issue: 11
  title: Table 4.5 (Table 4.4 values, vision, 5e6 steps)
  experiment: table_4_5
  env: slope
  method: [direct, cpg, cpg_mod]
  seed: 0
- issue: 11
  title: vision ablation (Table 4.7's PPO+CPG+mod, env.vision=false)
  experiment: vision_ablation
  env: slope
  method: cpg_mod
  seed: [0, 1, 2]
- issue: 11
  title: Table 4.7 in the thesis code's slope env (ablation=code_env_slope)
  experiment: table_4_7_code_env
  env: slope
  method: [cpg, cpg_mod]
  seed: [0, 1, 2]
- issue: 11
  title: slope screen, ablation=default (gaitlab's slope env, but env=slope's Table 4.4 PPO values, not the bundle's Table 4.6; run before this was seen)
  experiment: ablation_slope_screen
  env: slope
  method: cpg_mod
  variant: default
  seed: [1, 2, 3, 4, 5, 6]
- issue: 11
  title: slope screen, gaitlab's reference with the bundle's PPO values (ablation=gaitlab_env_slope, Table 4.7's setup; seed 0 is Table 4.7's run)
  experiment: ablation_slope_screen
  env: slope
  method: cpg_mod
  variant: gaitlab_env_slope
  seed: [1, 2, 3, 4, 5, 6, 7]
- issue: 11
  title: slope screen, PPO+CPG+mod's residuals started at zero with std 0.3 (ablation=residual_start, beyond the thesis; against gaitlab_env_slope)
  experiment: ablation_slope_screen
  env: slope
  method: cpg_mod
  variant: residual_start
  seed: [0, 1, 2, 3, 4, 5, 6, 7]
- issue: 11
  title: slope screen, PPO+CPG+mod with its residuals switched off (ablation=residual_off, method.residual_rad=0, beyond the thesis; against gaitlab_env_slope)
  experiment: ablation_slope_screen
  env: slope
  method: cpg_mod
  variant: residual_off
  seed: [0, 1, 2, 3]
- issue: 11
  title: slope screen, PPO+CPG+mod's residuals on the centred mapping (ablation=residual_centred_slope, SB3's start noise without its -0.1 rad offset, beyond the thesis; against gaitlab_env_slope)
  experiment: ablation_slope_screen
  env: slope
  method: cpg_mod
  variant: residual_centred_slope
  seed: [0, 1, 2, 3]
- issue: 11
  title: slope screen, the bundle to ten seeds
  experiment: ablation_slope_screen
  env: slope
  method: cpg_mod
  variant: code_env_slope
  seed: [4, 5, 6, 7, 8, 9]
- issue: 11
  title: slope screen, leave-one-out rows on the seeds where the bundle learned (1.5e6 steps)
  experiment: ablation_slope_screen
  env: slope
  method: cpg_mod
  variant: [code_env_slope_minus_stand, code_env_slope_minus_rates_world, code_env_slope_minus_abduction_free,
            code_env_slope_minus_time_limit_terminal, code_env_slope_minus_segments_2_3]
  seed: [0, 2]
- issue: 11
  title: slope screen, the four leave-one-out rows that act from the first step on two more seeds (a rank test of 2 seeds against the bundle's 7 cannot reach p < 0.05; 4 can)
  experiment: ablation_slope_screen
  env: slope
  method: cpg_mod
  variant: [code_env_slope_minus_stand, code_env_slope_minus_rates_world, code_env_slope_minus_abduction_free,
            code_env_slope_minus_segments_2_3]
  seed: [1, 3]
- issue: 11
  title: slope screen, the bundle blind (env.vision=false; seed 0 is the vision ablation's run cut to 1.5e6 steps)
  experiment: ablation_slope_screen
  env: slope
  method: cpg_mod
  variant: code_env_slope_blind
  seed: [1, 2, 3]
- issue: 11
  title: vision ablation in the thesis code's slope env
  experiment: vision_ablation_code_env
  env: slope
  method: cpg_mod
  seed: [0, 1, 2]
- issue: 14
  title: SAC and TD3, plain PPO+CPG+mod setup (1e6 steps)
  experiment: offpolicy
  env: plain
  method: cpg_mod
  algo: [sac, td3]
  seed: [0, 1]
- issue: 14
  title: SAC and TD3, plain direct (1e6 steps)
  experiment: offpolicy
  env: plain
  method: direct
  algo: [sac, td3]
  seed: 0
- issue: 14
  title: SAC and TD3, slope PPO+CPG+mod setup with vision (1e6 steps)
  experiment: offpolicy
  env: slope
  method: cpg_mod
  algo: [sac, td3]
  seed: 0
