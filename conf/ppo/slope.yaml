# Table 4.4: slope environment experiments ("funnelling" networks, large updates).
name: slope
n_steps: 65536
batch_size: 8192
learning_rate: 0.0002
total_timesteps: 10000000
activation_fn: tanh
actor_arch: [256, 128]
critic_arch: [256, 128]
