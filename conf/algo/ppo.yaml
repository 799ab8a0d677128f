# PPO (stable-baselines3), the thesis's algorithm: hyperparameters from the ppo group
# (Tables 4.2 / 4.4 / 4.6); nothing here is read.
name: ppo
