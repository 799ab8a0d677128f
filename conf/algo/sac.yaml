# SAC (stable-baselines3), an extension (thesis §4.2 names it as future work).
# Values: rl-baselines3-zoo's tuned SAC for the PyBullet locomotion envs (hyperparams/sac.yml,
# "pybullet-defaults": HalfCheetah/Ant/Walker2D/HopperBulletEnv-v0) except where noted.
name: sac
dir_suffix: -sac   # run dirs: <env>-<method>-sac/seed=<s>
learning_rate: 7.3e-4
buffer_size: 300000
batch_size: 256
learning_starts: 10000
tau: 0.02
gamma: 0.99          # zoo: 0.98, a 50-step horizon; at 500 Hz that is 0.1 s, so the thesis's PPO value
train_freq: 8        # zoo: 8 steps of 1 env; here 8 vector steps of train.n_envs envs (64 transitions with 8)
gradient_steps: -1   # -1: one update per transitions_per_gradient_step transitions, at any env count
# zoo: one update per transition, i.e. ~60 per simulated second, as its PyBullet envs act every
# 0.0165 s. At the thesis's 500 Hz one per 8 transitions keeps ~60 per simulated second (62.5).
# Measured here by timing SAC.train(100 steps) in a throwaway script (one core shared with two
# trainings; `task=bench` measures the SAC row end to end): 31 ms per update, so one per transition
# would make 10^6 steps take ~9 h; one per 8 takes ~1 h.
transitions_per_gradient_step: 8
net_arch: [400, 300]
ent_coef: auto
use_sde: true
log_std_init: -3.0
