# Table 4.2: plain environment experiments.
name: plain
n_steps: 16384
batch_size: 2048
learning_rate: 0.0003
total_timesteps: 10000000
activation_fn: tanh
actor_arch: [200, 200]
critic_arch: [200, 200]
