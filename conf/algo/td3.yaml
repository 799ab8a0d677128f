# TD3 (stable-baselines3), an extension (thesis §4.2 names it as future work).
# Values: rl-baselines3-zoo's TD3 for the PyBullet locomotion envs (hyperparams/td3.yml:
# Walker2D/Hopper/AntBulletEnv-v0) except where noted; policy_delay and the target noise are
# SB3's defaults.
name: td3
dir_suffix: -td3   # run dirs: <env>-<method>-td3/seed=<s>
learning_rate: 1.0e-3
buffer_size: 1000000
batch_size: 100
learning_starts: 10000
tau: 0.005           # SB3 default (the zoo file leaves it)
gamma: 0.99
train_freq: 125      # zoo: 1000 steps of 1 env; here 125 vector steps (1000 transitions with 8 envs)
gradient_steps: -1   # -1: one update per transitions_per_gradient_step transitions, at any env count
# zoo: one update per transition at its envs' 0.0165 s step (~60 per simulated second); at 500 Hz
# one per 8 transitions keeps that rate (as conf/algo/sac.yaml; 15 ms per update measured here).
transitions_per_gradient_step: 8
net_arch: [400, 300]
action_noise_std: 0.1  # Gaussian exploration noise, in units of the action Box's half-range
policy_delay: 2
target_policy_noise: 0.2
target_noise_clip: 0.5
