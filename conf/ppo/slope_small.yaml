# Table 4.6: slope environment experiments with smaller policy updates.
name: slope_small
n_steps: 16384
batch_size: 1024
learning_rate: 0.0003
total_timesteps: 10000000
activation_fn: tanh
actor_arch: [200, 200]
critic_arch: [200, 200]
