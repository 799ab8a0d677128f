# The run behind Table 4.7's PPO+CPG+mod row as the thesis code's files name it: the evaluation
# file that gives 86 % / 9.58 m / 22.18 s (performance/slope_smaller_update/
# modulating_slopeEnv_even_bigger_updates_max4freq, IgnacioDassori/Quadruped at 965162e) is named
# after a run whose config.json has Table 4.4's rollout and learning rate but a [200, 100] net,
# not Table 4.6's values (RESULTS.md §3). Trained 10^7 steps with one env, Eq 3.3.
name: slope_86pct_run
n_steps: 65536
batch_size: 8192
learning_rate: 0.0002
total_timesteps: 10000000
activation_fn: tanh
actor_arch: [200, 100]
critic_arch: [200, 100]
