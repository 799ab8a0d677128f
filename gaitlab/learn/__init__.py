"""Learning: SB3 PPO training with resume, vectorised envs, and evaluation."""
